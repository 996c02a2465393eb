"""Height fits over a fixed tensor-product surface."""

from __future__ import annotations

import numpy as np

from gnurbs import Surface
from gnurbs.domains import lift_surface
from gnurbs.fit import fit_surface_linear, fit_surface_ma, surface_design_matrix
from gnurbs.knots import clamped_uniform
from reference import basis_matrix


def _annulus_patch() -> Surface:
    # quarter annulus: quadratic arc in u (rational), linear in v
    w = np.sqrt(0.5)
    cp = np.array([[[1, 0], [2, 0]], [[1, 1], [2, 2]], [[0, 1], [0, 2]]], dtype=float)
    wt = np.array([[1, 1], [w, w], [1, 1]])
    s = Surface((2, 1), ([0, 0, 0, 1, 1, 1], [0, 0, 1, 1]), cp, wt)
    return s.refine(u=[0.5], v=[1 / 3, 2 / 3]).elevate_degree(0, 1)


def _samples(m: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    u, v = rng.uniform(0, 1, m), rng.uniform(0, 1, m)
    u[:4], v[:4] = [0, 0, 1, 1], [0, 1, 0, 1]
    return u, v


def _naive(base: Surface, u: np.ndarray, v: np.ndarray, rational: bool) -> np.ndarray:
    (p, q), (ku, kv) = base.degrees, base.knots
    nu = basis_matrix(list(ku), p, list(u))
    nv = basis_matrix(list(kv), q, list(v))
    a = (nu[:, :, None] * nv[:, None, :]).reshape(u.size, -1)
    if rational:
        a = a * np.asarray(base.weights).reshape(-1)
        a /= a.sum(axis=1, keepdims=True)
    return a


def test_design_matrix_against_naive_products() -> None:
    base = _annulus_patch()
    u, v = _samples(50)
    for rational in (True, False):
        a = surface_design_matrix(base, u, v, rational=rational).toarray()
        assert np.allclose(a, _naive(base, u, v, rational), atol=1e-14)


def test_linear_surface_fit_reproduces_spline_heights() -> None:
    base = _annulus_patch()
    grid = base.n_ctrl
    zc = np.random.default_rng(1).normal(size=grid)
    u, v = _samples(400)
    z = _naive(base, u, v, True) @ zc.reshape(-1)
    res = fit_surface_linear(base, u, v, z, fix_corners=True)
    assert np.allclose(res.surface.control_points[..., 2], zc, atol=1e-9)
    pts = np.asarray(res.surface.evaluate(u, v))
    assert np.allclose(pts[:, :2], np.asarray(base.evaluate(u, v)), atol=1e-13)


def test_ma_surface_recovers_decoupled_weights() -> None:
    base = Surface(
        (2, 2),
        (clamped_uniform(4, 2), clamped_uniform(3, 2)),
        np.stack(np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 2, 3), indexing="ij"), axis=-1),
    )
    rng = np.random.default_rng(3)
    wz = np.exp(rng.uniform(-0.7, 0.7, base.n_ctrl))
    zc = rng.normal(size=base.n_ctrl)
    u, v = _samples(300, seed=4)
    target = lift_surface(base, zc, height_weights=wz)
    z = np.asarray(target.evaluate(u, v))[:, 2]
    res = fit_surface_ma(base, u, v, z)
    w = res.height_weights
    assert np.allclose(w / w.sum(), wz / wz.sum(), rtol=1e-7)
    assert np.allclose(res.surface.control_points[..., 2], zc, atol=1e-7)
    pol = fit_surface_ma(base, u, v, z + 1e-3 * np.sin(9 * u), polish=True, max_nfev=20)
    assert np.all(pol.height_weights > 0) and pol.report.method == "ma+polish"
