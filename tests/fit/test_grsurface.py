"""2nd GNURBS over surfaces: tensor-product generalized order elevation and the GR fit."""

from __future__ import annotations

from math import comb
from typing import Literal

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from fit_helpers import arc_points, dense_fixed_lstsq
from numpy.typing import ArrayLike
from scipy import sparse

from compile_options import quick_jit
from gnurbs import Curve, OperationError, Surface, WeightError
from gnurbs.fit import fit_surface_linear
from gnurbs.fit.grsolve import gr_problem
from gnurbs.fit.grsurface import (
    elevate_surface_with_multiplier,
    fit_gr_surface,
    surface_elevation_operator,
)
from reference import basis_matrix


def _annulus(refined: bool = False) -> Surface:
    """Quarter annulus 1 <= r <= 2: the rational quarter arc in u, linear in v (r = 1 + v)."""
    w = np.sqrt(0.5)
    cp = np.array([[[1, 0], [2, 0]], [[1, 1], [2, 2]], [[0, 1], [0, 2]]], dtype=float)
    wt = np.array([[1, 1], [w, w], [1, 1]])
    s = Surface((2, 1), ([0, 0, 0, 1, 1, 1], [0, 0, 1, 1]), cp, wt)
    return s.refine(u=[0.4], v=[0.5]) if refined else s


def _annulus_points(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    u, v = np.asarray(u, dtype=float), np.asarray(v, dtype=float)
    return (1 + v)[..., None] * arc_points(u.reshape(-1)).reshape(u.shape + (2,))


def _samples(m: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    u, v = rng.uniform(0, 1, m), rng.uniform(0, 1, m)
    u[:4], v[:4] = [0, 0, 1, 1], [0, 1, 0, 1]
    return u, v


def _bezier(qu: int, qv: int, coefs: ArrayLike) -> Surface:
    ku = [0.0] * (qu + 1) + [1.0] * (qu + 1)
    kv = [0.0] * (qv + 1) + [1.0] * (qv + 1)
    return Surface((qu, qv), (ku, kv), np.asarray(coefs, dtype=float)[..., None])


def _tensor(knots: tuple, degrees: tuple, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Naive (Cox-de Boor) N_i(u) N_j(v), columns i * n_v + j."""
    nu = basis_matrix(list(knots[0]), degrees[0], list(u))
    nv = basis_matrix(list(knots[1]), degrees[1], list(v))
    return (nu[:, :, None] * nv[:, None, :]).reshape(u.size, -1)


def _eq50_tensor(wxy: np.ndarray, qu: int, qv: int) -> np.ndarray:
    """Bezier operator W = lam @ w^z from eq. 50 in each direction (closed form)."""
    p, q = wxy.shape[0] - 1, wxy.shape[1] - 1
    lam = np.zeros((p + qu + 1, q + qv + 1, qu + 1, qv + 1))
    for i in range(p + qu + 1):
        for j in range(q + qv + 1):
            for k in range(qu + 1):
                for m in range(qv + 1):
                    if i - p <= k <= i and j - q <= m <= j:
                        lu = comb(p, i - k) * comb(qu, k) / comb(p + qu, i)
                        lv = comb(q, j - m) * comb(qv, m) / comb(q + qv, j)
                        lam[i, j, k, m] = lu * lv * wxy[i - k, j - m]
    return lam.reshape((p + qu + 1) * (q + qv + 1), (qu + 1) * (qv + 1))


# -- generalized order elevation with a tensor-product multiplier --------------------------


@pytest.mark.parametrize("refined", [False, True])
def test_elevation_keeps_geometry_and_multiplies_the_denominator(refined: bool) -> None:
    base = _annulus(refined)
    f = _bezier(2, 1, [[1.0, 2.0], [0.5, 1.5], [3.0, 0.8]])  # not separable
    s = elevate_surface_with_multiplier(base, f)
    u, v = _samples(200, seed=1)
    assert s.degrees == (4, 2)
    assert np.allclose(np.asarray(s.evaluate(u, v)), _annulus_points(u, v), atol=1e-13)
    # the new denominator is (base denominator) * f, from the naive bases
    den_new = _tensor(s.knots, s.degrees, u, v) @ np.asarray(s.weights).reshape(-1)
    den_base = _tensor(base.knots, base.degrees, u, v) @ np.asarray(base.weights).reshape(-1)
    f_val = _tensor(f.knots, (2, 1), u, v) @ np.asarray(f.control_points).reshape(-1)
    assert np.allclose(den_new, den_base * f_val, rtol=1e-13)


@pytest.mark.parametrize("q", [(1, 0), (0, 2), (2, 1)])
def test_unit_multiplier_is_classic_elevation(q: tuple[int, int]) -> None:
    base = _annulus(refined=True)
    s = elevate_surface_with_multiplier(base, _bezier(*q, np.ones((q[0] + 1, q[1] + 1))))
    ref = base.elevate_degree(*q)
    assert s.degrees == ref.degrees
    for a, b in zip(s.knots, ref.knots, strict=True):
        assert np.array_equal(np.asarray(a), np.asarray(b))
    assert np.allclose(s.control_points, ref.control_points, atol=1e-13)
    assert np.allclose(s.weights, ref.weights, atol=1e-13)


def test_separable_multiplier_equals_direction_by_direction_elevation() -> None:
    base = _annulus(refined=True)
    g, h = np.array([1.0, 2.5, 0.7]), np.array([0.6, 1.9])
    s = elevate_surface_with_multiplier(base, _bezier(2, 1, np.outer(g, h)))
    ref = base.elevate_degree(
        multiplier_u=Curve(2, [0, 0, 0, 1, 1, 1], g[:, None]),
        multiplier_v=Curve(1, [0, 0, 1, 1], h[:, None]),
        times_u=2,
        times_v=1,
    )
    assert np.allclose(s.control_points, ref.control_points, atol=1e-13)
    assert np.allclose(s.weights, ref.weights, rtol=1e-13)


def test_bspline_and_gnurbs_bases() -> None:
    u, v = _samples(60, seed=2)
    cp = np.random.default_rng(0).normal(size=(3, 2, 3))
    poly = Surface((2, 1), ([0, 0, 0, 1, 1, 1], [0, 0, 1, 1]), cp)
    f = _bezier(1, 1, [[1.0, 2.0], [3.0, 0.5]])
    s = elevate_surface_with_multiplier(poly, f)
    assert s.n_weight_columns == 1
    assert np.allclose(np.asarray(s.evaluate(u, v)), np.asarray(poly.evaluate(u, v)), atol=1e-13)
    wg = np.exp(np.random.default_rng(1).uniform(-0.5, 0.5, size=(3, 2, 3)))
    gn = Surface(poly.degrees, poly.knots, cp, wg)
    s = elevate_surface_with_multiplier(gn, f)
    assert s.is_gnurbs
    assert np.allclose(np.asarray(s.evaluate(u, v)), np.asarray(gn.evaluate(u, v)), atol=1e-13)


def test_multiplier_with_interior_knots() -> None:
    base = _annulus(refined=True)
    coefs = np.exp(np.random.default_rng(5).uniform(-0.6, 0.6, size=(4, 3)))
    f = Surface((2, 1), ([0, 0, 0, 0.7, 1, 1, 1], [0, 0, 0.2, 1, 1]), coefs[..., None])
    s = elevate_surface_with_multiplier(base, f)
    u, v = _samples(100, seed=3)
    assert np.allclose(np.asarray(s.evaluate(u, v)), _annulus_points(u, v), atol=1e-13)
    den_new = _tensor(s.knots, s.degrees, u, v) @ np.asarray(s.weights).reshape(-1)
    den_base = _tensor(base.knots, base.degrees, u, v) @ np.asarray(base.weights).reshape(-1)
    f_val = _tensor(f.knots, (2, 1), u, v) @ coefs.reshape(-1)
    assert np.allclose(den_new, den_base * f_val, rtol=1e-13)


def test_bad_multipliers() -> None:
    base = _annulus()
    with pytest.raises(WeightError, match="positive"):
        elevate_surface_with_multiplier(base, _bezier(1, 1, [[1.0, -1.0], [1.0, 1.0]]))
    other = Surface((1, 1), ([0, 0, 2, 2], [0, 0, 1, 1]), np.ones((2, 2, 1)))
    with pytest.raises(OperationError, match="domain"):
        elevate_surface_with_multiplier(base, other)
    with pytest.raises(OperationError, match="scalar"):
        elevate_surface_with_multiplier(base, base)


@pytest.mark.parametrize("q", [(0, 0), (1, 1), (2, 1)])
def test_operator_is_eq50_in_tensor_form(q: tuple[int, int]) -> None:
    base = _annulus()
    degrees, _, lam, _ = surface_elevation_operator(base, q)
    assert degrees == (2 + q[0], 1 + q[1])
    assert np.allclose(lam, _eq50_tensor(np.asarray(base.weights), *q), atol=1e-15)


# -- the GR surface fit --------------------------------------------------------------------


def test_q00_equals_the_linear_fit_on_the_base() -> None:
    base = _annulus(refined=True)
    u, v = _samples(300, seed=6)
    xy = _annulus_points(u, v)
    z = np.sin(2 * xy[:, 0]) * np.cos(xy[:, 1])
    gr = fit_gr_surface(base, u, v, z, q=(0, 0), fix_corners=True)
    lin = fit_surface_linear(base, u, v, z, fix_corners=True)
    assert np.allclose(gr.surface.control_points, lin.surface.control_points, atol=1e-10)
    # independent: dense lstsq on the naive rational basis, corners fixed from samples
    a = _tensor(base.knots, base.degrees, u, v) * np.asarray(base.weights).reshape(-1)
    a /= a.sum(axis=1, keepdims=True)
    n_v = base.n_ctrl[1]
    corners = {0: z[0], n_v - 1: z[1], a.shape[1] - n_v: z[2], a.shape[1] - 1: z[3]}
    ref = dense_fixed_lstsq(a, z, corners)
    assert np.allclose(gr.surface.control_points[..., 2].reshape(-1), ref, atol=1e-10)
    assert gr.report.converged and np.all(gr.height_weights == 1)


def test_jacobian_matches_jax_and_central_differences() -> None:
    base = _annulus()
    q = (1, 1)
    u, v = _samples(40, seed=7)
    z = np.exp(u * v) + v
    kh = ([0.0] * 4 + [1.0] * 4, [0.0] * 3 + [1.0] * 3)
    nb = _tensor(kh, (3, 2), u, v)
    lam = _eq50_tensor(np.asarray(base.weights), *q)
    n_new = nb.shape[1]
    fixed = np.array([0, 2, 9, 11])
    free = np.setdiff1d(np.arange(n_new), fixed)
    z_start = np.zeros(n_new)
    z_start[fixed] = [1.0, 2.0, 2.0, 3.0]
    sw = np.sqrt(np.linspace(0.5, 2.0, u.size))
    fun, jac, _, p0 = gr_problem(
        sparse.csr_array(nb), sparse.csr_array(lam), z, sw, z_start, free, dense=True
    )
    nj, lj = jnp.asarray(nb), jnp.asarray(lam)

    def fun_jax(x):
        zz = jnp.asarray(z_start).at[free].set(x[: free.size])
        theta = jnp.concatenate([x[free.size : free.size + 2], jnp.zeros(1), x[free.size + 2 :]])
        w = lj @ jnp.exp(theta)  # gauge: theta of coefficient n_f // 2 = 2 is 0
        return sw * ((nj @ (w * zz)) / (nj @ w) - z)

    x = p0 + np.random.default_rng(8).uniform(-0.5, 0.5, p0.size)
    assert np.allclose(fun(x), fun_jax(jnp.asarray(x)), atol=1e-13)
    j = jac(x)
    jj = np.asarray(quick_jit(jax.jacfwd(fun_jax))(jnp.asarray(x)))
    assert np.allclose(j, jj, atol=1e-12)
    h = 1e-6
    fd = np.stack([(fun(x + h * e) - fun(x - h * e)) / (2 * h) for e in np.eye(x.size)], axis=1)
    assert np.allclose(j, fd, rtol=1e-6, atol=1e-8)


@pytest.mark.parametrize("initial", ["linear", "paper"])
def test_recovers_a_gr_representable_height(initial: Literal["linear", "paper"]) -> None:
    base = _annulus()
    q = (1, 1)
    f = np.array([[1.0, 1.6], [0.7, 1.3]])  # not separable: 1 * 1.3 != 1.6 * 0.7
    lam = _eq50_tensor(np.asarray(base.weights), *q)
    w = lam @ f.reshape(-1)
    zc = np.random.default_rng(9).normal(size=12)
    u, v = _samples(200, seed=10)
    nb = _tensor(([0.0] * 4 + [1.0] * 4, [0.0] * 3 + [1.0] * 3), (3, 2), u, v)
    z = (nb @ (w * zc)) / (nb @ w)
    res = fit_gr_surface(base, u, v, z, q=q, initial=initial, fix_corners=True)
    assert res.rms < 1e-10
    got = res.height_weights
    assert got.shape == (2, 2) and np.allclose(got / got.sum(), f / f.sum(), rtol=1e-10)
    assert np.allclose(res.surface.control_points[..., 2].reshape(-1), zc, atol=1e-10)
    pts = np.asarray(res.surface.evaluate(u, v))
    assert np.allclose(pts[:, :2], _annulus_points(u, v), atol=1e-13)
    assert np.allclose(pts[:, 2], z, atol=1e-9)


def test_smooth_height_beats_the_plain_fit_and_keeps_the_domain() -> None:
    base = _annulus()
    u, v = _samples(400, seed=11)
    xy = _annulus_points(u, v)

    def height(x, y):
        return np.exp(0.5 * x) * np.sin(1.5 * y) + 1.0 / (x + y)

    z = height(xy[:, 0], xy[:, 1])
    q = (2, 1)
    gr = fit_gr_surface(base, u, v, z, q=q, initial="linear", fix_corners=True)
    plain_elevated = fit_surface_linear(base.elevate_degree(*q), u, v, z, fix_corners=True)
    plain = fit_surface_linear(base, u, v, z, fix_corners=True)
    assert gr.report.cost <= plain_elevated.report.cost * (1 + 1e-9)
    assert plain_elevated.report.cost <= plain.report.cost
    assert np.all(gr.height_weights > 0) and np.all(np.asarray(gr.surface.weights) > 0)
    # in-plane geometry and parameterization unchanged (closed form of the annulus)
    uu, vv = _samples(100, seed=12)
    pts = np.asarray(gr.surface.evaluate(uu, vv))
    assert np.allclose(pts[:, :2], _annulus_points(uu, vv), atol=1e-13)
    # the residual is the fitted surface's height minus the samples (naive evaluation)
    s = gr.surface
    a = _tensor(s.knots, s.degrees, u, v) * np.asarray(s.weights).reshape(-1)
    zh = (a @ s.control_points[..., 2].reshape(-1)) / a.sum(axis=1)
    assert np.allclose(gr.residual, zh - z, atol=1e-12)


def test_gr_nurbs_with_internal_knots_and_exact_height() -> None:
    base = _annulus(refined=True)
    u, v = _samples(300, seed=13)

    def exact(s, t):
        p = _annulus_points(s, t)
        return np.cos(p[..., 0]) * p[..., 1] ** 2

    z = exact(u, v)
    res = fit_gr_surface(
        base,
        u,
        v,
        z,
        q=(1, 1),
        multiplier_knots=([0, 0, 0.5, 1, 1], [0, 0, 1, 1]),
        exact=exact,
        fix_corners=True,
        initial="linear",
        max_nfev=200,
    )
    lin = fit_surface_linear(base.elevate_degree(1, 1), u, v, z, exact=exact, fix_corners=True)
    assert res.height_weights.shape == (3, 2) and np.all(res.height_weights > 0)
    assert res.report.cost <= lin.report.cost * (1 + 1e-9)
    assert res.error_kind == "eq52" and np.isfinite(res.error)
    uu, vv = _samples(80, seed=14)
    pts = np.asarray(res.surface.evaluate(uu, vv))
    assert np.allclose(pts[:, :2], _annulus_points(uu, vv), atol=1e-13)


def test_bad_arguments() -> None:
    base = _annulus()
    u, v = _samples(20)
    with pytest.raises(ValueError, match="q must be"):
        fit_gr_surface(base, u, v, u, q=(1, -1))
    with pytest.raises(ValueError, match="initial"):
        fit_gr_surface(base, u, v, u, q=(1, 1), initial="nope")  # type: ignore[arg-type]


def test_sparse_route_matches_dense_route(monkeypatch: pytest.MonkeyPatch) -> None:
    # Levenberg-Marquardt on sparse normal equations (beyond DENSE_LIMIT) against
    # least_squares on the dense route, same problem
    from gnurbs.fit import fit_gr_surface

    base = Surface(
        (1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]]
    )
    rng = np.random.default_rng(5)
    u, v = rng.uniform(0, 1, 200), rng.uniform(0, 1, 200)
    z = np.exp(u * v) + 0.3 * np.sin(3 * u)
    dense = fit_gr_surface(base, u, v, z, q=(1, 1), initial="linear")
    monkeypatch.setattr("gnurbs.fit.grsolve.DENSE_LIMIT", 0)
    sparse_ = fit_gr_surface(base, u, v, z, q=(1, 1), initial="linear")
    assert "sparse" in sparse_.report.method and dense.report.converged
    assert sparse_.report.converged
    assert sparse_.report.cost == pytest.approx(dense.report.cost, rel=1e-8)
