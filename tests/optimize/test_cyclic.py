"""Cyclic ties of closed curves and surfaces in the optimizer (Xie & Qin Fig. 9, ``u_i = u_{i+n}``).

Independent checks: the closure of the result is measured by evaluating both
sides of the seam (value and every derivative up to ``degree - 1``), the
cyclic knot relation and the wrapped control rows are read off the raw
arrays, and the tied gradient is compared with JAX autodiff through the tied
unpacking (a different code path from :meth:`Freedom.gather`).
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import gnurbs
from compile_options import quick_jit
from gnurbs._errors import ParameterError
from gnurbs.optimize import _leaf_arrays, minimize
from gnurbs.optimize.constraints import compiled_objective
from gnurbs.optimize.freedom import Freedom


def _closed_curve(n=7, degree=3, seed=0):
    rng = np.random.default_rng(seed)
    a = 2 * np.pi * np.arange(n) / n
    cp = np.stack([np.cos(a), 0.6 * np.sin(a)], -1) * (1 + 0.2 * rng.uniform(-1, 1, (n, 1)))
    return gnurbs.periodic_curve(degree, cp, rng.uniform(0.7, 1.5, n))


def _closed_surface(seed=0):
    rng = np.random.default_rng(seed)
    return gnurbs.periodic_surface(
        (3, 2), rng.normal(size=(6, 5, 3)), rng.uniform(0.5, 2, (6, 5)), periodic=(True, False)
    )


def _seam_gap(curve):
    d0 = np.asarray(curve.derivatives(np.array([0.0]), curve.degree - 1))
    d1 = np.asarray(curve.derivatives(np.array([1.0]), curve.degree - 1))
    return float(np.max(np.abs(d0 - d1)))


def test_detection_and_explicit_choice():
    c = _closed_curve()
    assert Freedom(c, None).cyclic == (True,)
    assert Freedom(c, None, cyclic=False).cyclic == (False,)
    s = _closed_surface()
    assert Freedom(s, None).cyclic == (True, False)
    # a moved wrapped point: no longer closed, nothing is tied, and asking for it is an error
    cp = np.array(c.control_points)
    cp[-1] += 0.1
    opened = gnurbs.Curve(c.degree, c.knots, cp, c.weights)
    assert Freedom(opened, None).cyclic == (False,)
    with pytest.raises(ParameterError, match=r"cyclic\[0\]=True"):
        Freedom(opened, None, cyclic=True)
    clamped = gnurbs.Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 1], [2, 0], [0, 0]])
    assert Freedom(clamped, None).cyclic == (False,)


def test_unpack_keeps_the_cyclic_relation_and_wrapped_rows():
    s = _closed_surface()
    fr = Freedom(s, {"control_points": True, "weights": True, "knots": True})
    n_u, p = s.n_ctrl[0], s.degrees[0]
    L = n_u - p
    # free: 6x5 distinct points x 3 coordinates, 6x5 weights, L - 1 cyclic knots, 2 clamped ones
    assert fr.n_free == 6 * 5 * 3 + 6 * 5 + (L - 1) + 2
    rng = np.random.default_rng(3)
    for _ in range(5):
        x = fr.pack(s) + 0.01 * rng.normal(size=fr.n_free)
        g = fr.unpack_np(x)
        k = np.asarray(g.knots[0])
        np.testing.assert_allclose(k[L:] - k[:-L], 1.0, rtol=0, atol=1e-15)
        assert np.array_equal(g.control_points[L:], g.control_points[:p])
        assert np.array_equal(g.weights[L:], g.weights[:p])
        assert k[p] == s.knots[0][p] and k[n_u] == s.knots[0][n_u]  # domain fixed


def test_c0_seam_reads_is_periodic_and_keeps_the_relation():
    # a C^0 seam (multiplicity p): L = n_ctrl - 1 distinct rows, one wrapped; the ties follow
    # the geometry's is_periodic, not a layout guess
    rng = np.random.default_rng(4)
    c = gnurbs.periodic_curve(3, rng.normal(size=(7, 2)), rng.uniform(0.5, 2, 7), continuity=0)
    assert c.is_periodic and c.seam_continuity == 0 and c.n_ctrl == 8
    fr = Freedom(c, {"control_points": True, "weights": True, "knots": True})
    assert fr.cyclic == (True,) and fr.period == (7,)
    assert fr.n_free == 7 * 2 + 7 + (7 - 3)  # distinct points, weights, interior knots
    g = fr.unpack_np(fr.pack(c) + 0.01 * rng.normal(size=fr.n_free))
    k = np.asarray(g.knots)
    np.testing.assert_allclose(k[7:] - k[:-7], 1.0, rtol=0, atol=1e-15)
    assert g.is_periodic and g.seam_continuity == 0


def test_traced_unpack_with_free_knots_evaluates_modulo_the_period():
    # knots free: the traced geometry cannot be inspected, the ties say it stays periodic
    c = _closed_curve()
    fr = Freedom(c, {"control_points": True, "weights": True, "knots": True})
    x = fr.pack(c) + 0.01 * np.random.default_rng(5).normal(size=fr.n_free)
    traced = jax.jit(lambda xx: fr.unpack(xx).evaluate(jnp.array([0.25 + 3.0, -0.5])))(x)
    host = fr.unpack_np(x)
    assert host.is_periodic
    np.testing.assert_allclose(traced, host.evaluate([0.25, 0.5]), rtol=0, atol=1e-13)


def test_gather_matches_autodiff_through_the_ties():
    s = _closed_surface(seed=1)
    fr = Freedom(s, {"control_points": True, "weights": True, "knots": True})
    uv = jnp.linspace(0.0, 1.0, 9)

    def f(g):
        return jnp.sum(jnp.sin(g.evaluate(uv, uv[::-1])))

    x = fr.pack(s) + 0.01 * np.random.default_rng(2).normal(size=fr.n_free)
    # the reference through the ties by autodiff, as one compiled program (op by op it compiles
    # ~290 small ones)
    ref = np.asarray(quick_jit(jax.grad(lambda xx: f(fr.unpack(xx))))(jnp.asarray(x)))
    vg, _ = compiled_objective(f, (), fr.geometry)
    _, grads = vg(_leaf_arrays(fr, x), np.zeros(0), 0.0)
    np.testing.assert_allclose(fr.gather(grads), ref, rtol=1e-12, atol=1e-13)


@pytest.mark.parametrize("method", ["cg", "lbfgs"])
def test_closed_curve_stays_closed_with_knots_free(method):
    c = _closed_curve()
    assert _seam_gap(c) < 1e-13
    u = jnp.linspace(0.0, 1.0, 41)
    target = np.stack([np.cos(2 * np.pi * u), np.sin(2 * np.pi * u)], -1)

    def misfit(g):
        return jnp.sum((g.evaluate(u) - target) ** 2)

    free = {"control_points": True, "weights": True, "knots": True}
    r = minimize(misfit, c, free=free, method=method, max_iterations=40, record=True)
    assert r.energy < 0.5 * float(misfit(c))
    L = c.n_ctrl - c.degree
    for g in [*r.iterates, r.geometry]:
        k = np.asarray(g.knots)
        np.testing.assert_allclose(k[L:] - k[:-L], 1.0, rtol=0, atol=1e-14)
        assert np.all(np.diff(k) > 0)
        assert np.array_equal(g.control_points[L:], g.control_points[: c.degree])
        assert _seam_gap(g) < 1e-11
    assert not np.allclose(r.geometry.knots, c.knots)  # the knots did move


def test_untied_optimization_opens_the_curve():
    # the same run with cyclic=False moves wrapped points independently: the seam opens
    c = _closed_curve()
    u = jnp.linspace(0.0, 1.0, 41)
    target = np.stack([np.cos(2 * np.pi * u) + u, np.sin(2 * np.pi * u)], -1)  # not closed

    def misfit(g):
        return jnp.sum((g.evaluate(u) - target) ** 2)

    tied = minimize(misfit, c, method="lbfgs", max_iterations=30).geometry
    untied = minimize(misfit, c, method="lbfgs", max_iterations=30, cyclic=False).geometry
    assert _seam_gap(tied) < 1e-11
    assert _seam_gap(untied) > 1e-3
