"""gnurbs.optimize: circle recovery, point moves, convex quadratic minima, tuning, invariants.

Independent checks: the exact circle radius (closed form), the minimum-norm
least-motion solution ``dP = N^T r / |N|^2`` built from the naive Cox-de Boor
basis of tests/reference.py, and the direct linear solve of the membrane
energy's normal equations assembled from that naive basis at Gauss points
(exact quadrature for the polynomial integrand) and solved by NumPy.
"""

from __future__ import annotations

import functools

import jax.numpy as jnp
import numpy as np
import pytest

import gnurbs
from gnurbs.optimize import minimize
from gnurbs.optimize.cg import step_bound, tune_direction
from gnurbs.optimize.freedom import Freedom
from reference import basis_derivative_matrix, basis_matrix, nurbs_surface_derivatives

METHODS = ["cg", "lbfgs"]


# ---------------------------------------------------------------------------
# (1) circle from 60 samples, control points and weights free, start non-rational
# ---------------------------------------------------------------------------
R = 2.0
_EXACT_ARC = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[R, 0], [R, R], [0, R]], [1, 2**-0.5, 1])
_U60 = np.linspace(0.0, 1.0, 60)


@functools.cache
def _samples() -> np.ndarray:
    """The arc's 60 samples, computed on first use: at import (collection) it made every xdist
    worker compile, or wait for, the evaluation kernels before any test could run."""
    return np.asarray(_EXACT_ARC.evaluate(_U60))


def _misfit(curve):
    return jnp.sum((curve.evaluate(jnp.asarray(_U60)) - _samples()) ** 2)


@pytest.mark.parametrize("method", METHODS)
def test_circle_recovered_from_samples(method):
    # the samples lie on the circle of radius R (closed form, independent of gnurbs)
    assert np.max(np.abs(np.hypot(_samples()[:, 0], _samples()[:, 1]) - R)) < 1e-14
    rng = np.random.default_rng(3)
    cp = np.array([[R, 0], [R, R], [0, R]]) + 0.1 * rng.standard_normal((3, 2))
    start = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], cp, [1.0, 1.0, 1.0])
    res = minimize(_misfit, start, method=method, free={"control_points": True, "weights": True})
    assert res.converged
    u = np.linspace(0, 1, 2001)
    pts = np.asarray(res.geometry.evaluate(u))
    radius_error = np.max(np.abs(np.hypot(pts[:, 0], pts[:, 1]) - R))
    start_error = np.max(np.abs(np.hypot(*np.asarray(start.evaluate(u)).T) - R))
    assert start_error > 1e-2
    assert radius_error < 1e-6
    assert res.report.energy_history[-1] <= res.report.energy_history[0]
    assert res.geometry.is_rational


# ---------------------------------------------------------------------------
# (2) a surface point moved to a target, least motion, equality constraint
# ---------------------------------------------------------------------------
_KU = [0, 0, 0, 0, 0.5, 1, 1, 1, 1]
_KV = [0, 0, 0, 0.4, 1, 1, 1]
_I, _J = np.meshgrid(np.arange(5), np.arange(4), indexing="ij")
_CP = np.stack([_I, _J, 0.3 * np.sin(_I + _J)], axis=-1).astype(float)
_SURF = gnurbs.Surface((3, 2), (_KU, _KV), _CP, np.ones((5, 4)))
_U0, _V0 = 0.37, 0.61


@functools.cache
def _target() -> np.ndarray:
    """The moved point's target, computed on first use (see :func:`_samples`)."""
    return np.asarray(_SURF.evaluate([_U0], [_V0]))[0] + np.array([0.1, -0.2, 0.5])


def _least_motion(s):
    return jnp.sum((s.control_points - _CP) ** 2) + jnp.sum((s.weights - 1.0) ** 2)


def _point(s):
    return s.evaluate(jnp.asarray([_U0]), jnp.asarray([_V0]))[0] - _target()


def _check_invariants(g, floor=1e-4) -> bool:
    for k in g.knots:
        assert np.all(np.diff(k) >= 0)
    if g.weights is not None:
        assert np.all(np.asarray(g.weights) >= floor)
    return True


@pytest.mark.parametrize("method", METHODS)
def test_surface_point_moved_to_target(method):
    seen = []
    res = minimize(
        _least_motion,
        _SURF,
        free={"control_points": True, "weights": True},
        constraints=[_point],
        method=method,
        callback=lambda g: seen.append(_check_invariants(g)),
    )
    assert seen
    g = res.geometry
    # independent evaluation: brute-force rational surface (tests/reference.py)
    p = nurbs_surface_derivatives(
        (_KU, _KV), (3, 2), np.asarray(g.control_points), np.asarray(g.weights), [_U0], [_V0], 0
    )[0, 0, 0]
    assert np.max(np.abs(p - _target())) < 1e-9
    assert res.report.constraint_violation < 1e-9
    assert res.converged
    for k0, k in zip(_SURF.knots, g.knots, strict=True):
        assert np.array_equal(k0, k)


@pytest.mark.parametrize("method", METHODS)
def test_point_move_matches_minimum_norm_solution(method):
    # weights fixed: the constraint is linear, N . dP = r per coordinate, and the
    # least-motion solution is dP = N r / |N|^2 (minimum norm)
    nu = basis_matrix(_KU, 3, [_U0])[0]
    nv = basis_matrix(_KV, 2, [_V0])[0]
    n = np.outer(nu, nv)
    r = _target() - np.einsum("ij,ijd->d", n, _CP)
    expected = _CP + n[..., None] * r / np.sum(n**2)
    res = minimize(
        _least_motion, _SURF, free={"control_points": True}, constraints=[_point], method=method
    )
    assert np.max(np.abs(np.asarray(res.geometry.control_points) - expected)) < 1e-8


# ---------------------------------------------------------------------------
# (3) convex quadratic: membrane energy, boundary fixed, knots fixed
# ---------------------------------------------------------------------------
_MKU = [0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1]
_MKV = [0, 0, 0, 0.5, 1, 1, 1]
_MI, _MJ = np.meshgrid(np.linspace(0, 1, 6), np.linspace(0, 1, 4), indexing="ij")
_MCP = np.stack([_MI, _MJ, np.cos(3 * _MI) * _MJ + 0.2 * np.sin(7 * _MI * _MJ)], -1)
_MSURF = gnurbs.Surface((3, 2), (_MKU, _MKV), _MCP)
_GU, _GW = np.polynomial.legendre.leggauss(4)


def _gauss(knots):
    k = np.unique(knots)
    a, b = k[:-1, None], k[1:, None]
    return ((b - a) / 2 * _GU + (a + b) / 2).ravel(), ((b - a) / 2 * _GW).ravel()


_UQ, _WU = _gauss(_MKU)
_VQ, _WV = _gauss(_MKV)
_UU, _VV = (a.ravel() for a in np.meshgrid(_UQ, _VQ, indexing="ij"))
_WW = np.outer(_WU, _WV).ravel()


def _reference_minimum(interior, kind):
    """Direct solve of E = sum_d P_d^T K P_d over the interior (naive basis, Gauss points).

    membrane: K = Bu^T W Bu + Bv^T W Bv; thin plate: Buu, 2 Buv, Bvv likewise.
    """
    nu = [basis_derivative_matrix(_MKU, 3, list(_UU), k) for k in (0, 1, 2)]
    nv = [basis_derivative_matrix(_MKV, 2, list(_VV), k) for k in (0, 1, 2)]

    def b(i, j):
        return np.einsum("qi,qj->qij", nu[i], nv[j]).reshape(len(_UU), -1)

    terms = (
        [(1.0, b(1, 0)), (1.0, b(0, 1))]
        if kind == "membrane"
        else [(1.0, b(2, 0)), (2.0, b(1, 1)), (1.0, b(0, 2))]
    )
    k = np.zeros((_MCP.shape[0] * _MCP.shape[1],) * 2)
    for c, m in terms:
        k = k + c * m.T @ (_WW[:, None] * m)
    f = interior.ravel()
    p = _MCP.reshape(-1, 3).copy()
    p[f] = np.linalg.solve(k[np.ix_(f, f)], -k[np.ix_(f, ~f)] @ p[~f])
    return p.reshape(_MCP.shape), float(np.einsum("id,ij,jd->", p, k, p)), k[np.ix_(f, f)]


@pytest.mark.parametrize("kind", ["membrane", "thin_plate"])
@pytest.mark.parametrize("method", METHODS)
def test_quadratic_minimum_matches_linear_solve(method, kind):
    from gnurbs import energy

    interior = np.zeros((6, 4), dtype=bool)
    interior[1:-1, 1:-1] = True
    p_star, e_star, k_ff = _reference_minimum(interior, kind)
    assert np.min(np.linalg.eigvalsh(k_ff)) > 0  # convex: a unique minimizer
    fn = energy.membrane_energy if kind == "membrane" else energy.thin_plate_energy
    res = minimize(
        fn, _MSURF, free={"control_points": interior}, method=method, max_iterations=2000
    )
    assert res.converged
    assert np.max(np.abs(np.asarray(res.geometry.control_points) - p_star)) < 1e-8
    assert abs(res.energy - e_star) < 1e-10 * max(1.0, abs(e_star))


# ---------------------------------------------------------------------------
# the paper's direction tuning and step bound, against brute force
# ---------------------------------------------------------------------------
def _curve_with_knots(knots):
    n = len(knots) - 3
    return gnurbs.Curve(2, knots, np.c_[np.arange(n), np.zeros(n)], np.ones(n))


def test_step_bound_matches_brute_force():
    c = _curve_with_knots([0, 0, 0, 0.2, 0.3, 0.6, 1, 1, 1])
    fr = Freedom(c, {"knots": True, "weights": True})
    x = fr.pack(c)
    rng = np.random.default_rng(1)
    for _ in range(20):
        d = rng.standard_normal(fr.n_free)
        s = step_bound(fr, x, d, weight_floor=0.1, knot_gap=0.0)
        # brute force: the first sampled step that breaks order or the floor
        ts = np.linspace(0, 50, 200001)
        xs = x[None] + ts[:, None] * d[None]
        knots = np.concatenate(
            [np.zeros((len(ts), 3)), xs[:, fr.block(2)], np.ones((len(ts), 3))], 1
        )
        ok = np.all(np.diff(knots, axis=1) >= 0, axis=1) & np.all(xs[:, fr.block(1)] >= 0.1, 1)
        first_bad = ts[np.argmin(ok)] if not ok.all() else np.inf
        assert s <= first_bad + 1e-12
        assert first_bad - s <= ts[1] + 1e-12 or first_bad == np.inf and s == np.inf


def test_tuning_averages_colliding_knots_and_zeroes_weights():
    c = _curve_with_knots([0, 0, 0, 0.3, 0.3, 0.6, 1, 1, 1])
    fr = Freedom(c, {"knots": True, "weights": True})
    x = fr.pack(c)
    x[fr.block(1).start + 1] = 0.1  # weight 1 at its floor
    d = np.zeros(fr.n_free)
    d[fr.block(1)] = [-1, -1, 0, 0, 0, 0]  # weight 1 at the floor, pushed down
    d[fr.block(2)] = [1.0, -1.0, 0.5]  # knots 3, 4 collide (gap 0) and close
    t = tune_direction(fr, x, d, weight_floor=0.1, knot_gap=0.0)
    assert np.array_equal(t[fr.block(1)], [-1, 0, 0, 0, 0, 0])
    assert np.array_equal(t[fr.block(2)], [0.0, 0.0, 0.5])  # averaged (1 - 1) / 2
    d[fr.block(2)] = [-1.0, 1.0, 0.5]  # separating: inverse movement, left alone
    t = tune_direction(fr, x, d, weight_floor=0.1, knot_gap=0.0)
    assert np.array_equal(t[fr.block(2)], [-1.0, 1.0, 0.5])
    d[fr.block(2)] = [3.0, 2.0, 0.5]  # the pair and then knot 5 (gap 0.3 inactive)
    t = tune_direction(fr, x, d, weight_floor=0.1, knot_gap=0.0)
    assert np.array_equal(t[fr.block(2)], [2.5, 2.5, 0.5])


def test_end_knots_never_free_and_bad_input():
    c = _curve_with_knots([0, 0, 0, 0.3, 0.6, 1, 1, 1])
    fr = Freedom(c, {"knots": np.ones(8, dtype=bool)})
    assert list(fr.knot_index[0]) == [3, 4]
    with pytest.raises(gnurbs.ParameterError):
        minimize(_misfit, c, method="newton")
    with pytest.raises(gnurbs.ShapeError):
        Freedom(c, {"knots": np.ones(3, dtype=bool)})


def test_record_and_iterates_feasible_with_knots_free():
    c = gnurbs.Curve(
        3,
        [0, 0, 0, 0, 0.2, 0.25, 0.3, 1, 1, 1, 1],
        np.c_[np.linspace(0, 1, 7), np.sin(np.arange(7.0))],
        np.ones(7),
    )

    def bend(curve):
        d = curve.derivatives(jnp.linspace(0.0, 1.0, 40), 2)
        return jnp.sum(d[2] ** 2) * 1e-3 + jnp.sum((d[0] - jnp.asarray(_samples()[:40] / 2)) ** 2)

    for method in METHODS:
        res = minimize(
            bend,
            c,
            free={"knots": True, "control_points": True},
            method=method,
            max_iterations=30,
            record=True,
        )
        assert len(res.iterates) == res.n_iterations
        for g in res.iterates:
            k = np.asarray(g.knots)
            assert np.all(np.diff(k) > 0 - 1e-15) and np.array_equal(k[:4], [0, 0, 0, 0])
            assert np.array_equal(k[-4:], [1, 1, 1, 1])
        assert res.report.energy_history[-1] < res.report.energy_history[0]


def test_lbfgs_reparameterization_round_trip_and_pullback():
    from gnurbs.optimize.quasi_newton import Reparameterization

    c = gnurbs.Curve(
        2, [0, 0, 0, 0.2, 0.2, 0.5, 0.9, 1, 1, 1], np.c_[np.arange(7.0), np.ones(7)], np.ones(7)
    )
    fr = Freedom(
        c, {"knots": np.array([0, 0, 0, 1, 1, 0, 1, 0, 0, 0], dtype=bool), "weights": True}
    )
    x0 = fr.pack(c)
    rep = Reparameterization(fr, x0, weight_floor=0.1, knot_gap=1e-3)
    # the double knot 0.2 (floor 0) is opened by 1e-9 of its slack; the rest is exact
    assert np.max(np.abs(rep.x_of_z(rep.z0) - x0)) < 1e-8
    rng = np.random.default_rng(5)
    a = rng.standard_normal(fr.n_free)
    for _ in range(5):
        z = rep.z0 + 0.5 * rng.standard_normal(fr.n_free)
        x = rep.x_of_z(z)
        knots = np.r_[0, 0, 0, x[fr.block(2)][:2], 0.5, x[fr.block(2)][2], 1, 1, 1]
        assert np.all(np.diff(knots) >= 0) and np.all(x[fr.block(1)] > 0.1)
        g = rep.pullback(z, a)
        h = 1e-6
        fd = [
            (a @ rep.x_of_z(z + h * e) - a @ rep.x_of_z(z - h * e)) / (2 * h)
            for e in np.eye(fr.n_free)
        ]
        assert np.max(np.abs(g - np.asarray(fd))) < 1e-7
