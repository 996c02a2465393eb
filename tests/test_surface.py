"""Surface evaluation, differential geometry and isocurves.

References: brute-force tensor sums of recursive Cox-de Boor functions with
the bivariate Leibniz quotient rule (``tests/reference.py``), and closed forms
for the hyperbolic paraboloid ``z = xy`` and a rational circular cylinder.
"""

from __future__ import annotations

import numpy as np
import pytest

from gnurbs import Curve, Surface
from reference import nurbs_surface_derivatives


def random_surface(seed, *, kind, degrees=None, dim=3):
    rng = np.random.default_rng(seed)
    degs = tuple(int(x) for x in rng.integers(1, 5, 2)) if degrees is None else degrees
    kvs, ns = [], []
    for p in degs:
        n = p + 1 + int(rng.integers(0, 4))
        inner = np.sort(rng.uniform(0.05, 0.95, n - p - 1))
        if inner.size >= 2 and p >= 2:
            inner[1] = inner[0]
        kvs.append(np.concatenate([[0.0] * (p + 1), inner, [1.0] * (p + 1)]))
        ns.append(n)
    pts = rng.normal(size=(ns[0], ns[1], dim))
    w = {
        "bspline": None,
        "nurbs": rng.uniform(0.2, 5, (ns[0], ns[1])),
        "gnurbs": rng.uniform(0.2, 5, (ns[0], ns[1], dim)),
    }[kind]
    return Surface(degs, tuple(kvs), pts, w)


def surface_params(s, m, seed=0):
    rng = np.random.default_rng(seed + 100)
    (u0, u1), (v0, v1) = s.domain
    u = np.concatenate([rng.uniform(u0, u1, m), [u0, u1, u0]])
    v = np.concatenate([rng.uniform(v0, v1, m), [v0, v1, v1]])
    return u, v


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
@pytest.mark.parametrize("seed", range(4))
def test_paired_derivatives_match_brute_force(kind, seed):
    s = random_surface(seed, kind=kind)
    u, v = surface_params(s, 4, seed)
    n = 2
    got = s.derivatives(u, v, n)
    want = nurbs_surface_derivatives(s.knots, s.degrees, s.control_points, s.weights, u, v, n)
    assert got.shape == (n + 1, n + 1, u.size, s.dim)
    for a in range(n + 1):
        for b in range(n + 1):
            scale = max(1.0, np.abs(want[a, b]).max())
            np.testing.assert_allclose(got[a, b], want[a, b], rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(
        s.evaluate(u, v), got[0, 0], rtol=0, atol=1e-14 * np.abs(got[0, 0]).max()
    )


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_grid_equals_paired(kind):
    s = random_surface(7, kind=kind)
    u = np.linspace(0, 1, 5)
    v = np.array([0.0, 0.13, 0.5, 0.77, 1.0, 0.2])
    grid = s.derivatives_grid(u, v, 2)
    assert grid.shape == (3, 3, 5, 6, 3)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    paired = s.derivatives(uu.ravel(), vv.ravel(), 2).reshape(3, 3, 5, 6, 3)
    for a in range(3):
        for b in range(3):
            scale = max(1.0, np.abs(paired[a, b]).max())
            np.testing.assert_allclose(grid[a, b], paired[a, b], rtol=0, atol=1e-13 * scale)
    np.testing.assert_allclose(
        s.evaluate_grid(u, v), grid[0, 0], rtol=0, atol=1e-14 * np.abs(grid[0, 0]).max()
    )


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_isocurve_equals_evaluation(kind):
    s = random_surface(11, kind=kind)
    t = np.linspace(0, 1, 13)
    for x in (0.0, 0.37, 1.0):
        cu = s.isocurve(u=x)
        assert isinstance(cu, Curve) and cu.degree == s.degrees[1]
        np.testing.assert_allclose(cu.evaluate(t), s.evaluate(np.full_like(t, x), t), atol=1e-13)
        cv = s.isocurve(v=x)
        assert cv.degree == s.degrees[0]
        np.testing.assert_allclose(cv.evaluate(t), s.evaluate(t, np.full_like(t, x)), atol=1e-13)
        # derivatives along the isocurve are the partial derivatives
        np.testing.assert_allclose(
            cu.derivatives(t, 1)[1], s.derivatives(np.full_like(t, x), t, 1)[0, 1], atol=1e-11
        )


def test_properties():
    s = random_surface(3, kind="gnurbs", degrees=(2, 3), dim=2)
    assert s.is_gnurbs and s.n_weight_columns == 2 and s.dim == 2
    assert random_surface(3, kind="nurbs").n_weight_columns == 1
    assert random_surface(3, kind="bspline").n_weight_columns == 0
    assert s.domain == ((0.0, 1.0), (0.0, 1.0))
    with pytest.raises(AttributeError):
        s.degrees = (1, 1)  # type: ignore[misc]
    assert "GNURBS" in repr(s)


# ---------------------------------------------------------------------------
# differential geometry (closed forms)
# ---------------------------------------------------------------------------
def hyperbolic_paraboloid():
    # z = xy on [-1, 1]^2; bilinear interpolation of corner values is exact for xy
    pts = [[[-1, -1, 1], [-1, 1, -1]], [[1, -1, -1], [1, 1, 1]]]
    return Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), pts)


def test_hyperbolic_paraboloid_fundamental_forms_and_curvatures():
    s = hyperbolic_paraboloid()
    g = np.linspace(0, 1, 6)
    u, v = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
    x, y = 2 * u - 1, 2 * v - 1
    np.testing.assert_allclose(s.evaluate(u, v), np.stack([x, y, x * y], 1), atol=1e-15)
    w = np.sqrt(1 + x**2 + y**2)
    # S_u = (2, 0, 2y), S_v = (0, 2, 2x), S_uv = (0, 0, 4), S_uu = S_vv = 0
    np.testing.assert_allclose(
        s.normal(u, v), np.stack([-y, -x, np.ones_like(x)], 1) / w[:, None], atol=1e-15
    )
    efg = s.first_fundamental_form(u, v)
    np.testing.assert_allclose(efg, [4 * (1 + y**2), 4 * x * y, 4 * (1 + x**2)], atol=1e-14)
    lmn = s.second_fundamental_form(u, v)
    np.testing.assert_allclose(lmn, [0 * x, 4 / w, 0 * x], atol=1e-14)
    k = -1 / (1 + x**2 + y**2) ** 2
    h = -x * y / w**3
    np.testing.assert_allclose(s.gaussian_curvature(u, v), k, rtol=1e-13)
    np.testing.assert_allclose(s.mean_curvature(u, v), h, atol=1e-14)
    k1, k2 = s.principal_curvatures(u, v)
    np.testing.assert_allclose(k1, h + np.sqrt(h * h - k), atol=1e-14)
    np.testing.assert_allclose(k2, h - np.sqrt(h * h - k), atol=1e-14)
    np.testing.assert_allclose(k1 * k2, k, atol=1e-14)


@pytest.mark.parametrize("r", [0.5, 2.0])
def test_rational_cylinder_curvatures(r):
    # quarter circle (rational quadratic) in u, straight line in v
    circ = np.array([[r, 0.0], [r, r], [0.0, r]])
    wc = np.array([1.0, 2**-0.5, 1.0])
    z = np.array([0.0, 3.0])
    pts = np.zeros((3, 2, 3))
    pts[..., :2] = circ[:, None, :]
    pts[..., 2] = z[None, :]
    s = Surface((2, 1), ([0, 0, 0, 1, 1, 1], [0, 0, 1, 1]), pts, np.repeat(wc[:, None], 2, 1))
    g = np.linspace(0, 1, 5)
    u, v = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
    p = s.evaluate(u, v)
    np.testing.assert_allclose(np.linalg.norm(p[:, :2], axis=1), r, rtol=1e-14)
    # S_u x S_v points inwards for this orientation (circle counter-clockwise, v up)
    n = s.normal(u, v)
    np.testing.assert_allclose(n[:, :2], p[:, :2] / r, atol=1e-14)
    np.testing.assert_allclose(n[:, 2], 0.0, atol=1e-15)
    np.testing.assert_allclose(s.gaussian_curvature(u, v), 0.0, atol=1e-12)
    # normal outward => L = S_uu . n = -|S_u|^2 / r, so H = -1 / (2r)
    np.testing.assert_allclose(s.mean_curvature(u, v), -1 / (2 * r), rtol=1e-13)
    k1, k2 = s.principal_curvatures(u, v)
    np.testing.assert_allclose(k1, 0.0, atol=1e-12)
    np.testing.assert_allclose(k2, -1 / r, rtol=1e-13)
