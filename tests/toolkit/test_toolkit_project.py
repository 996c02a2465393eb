"""Closest points: brute force refined by scipy, closed forms, inversion, GNURBS = its NURBS."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.optimize import minimize

import gnurbs
from gnurbs import Curve, Surface
from gnurbs.toolkit import invert_curve, invert_surface, project_curve, project_surface


def _random_curve(seed: int, *, gnurbs_weights: bool = False) -> Curve:
    rng = np.random.default_rng(seed)
    p = int(rng.integers(1, 5))
    n = int(rng.integers(p + 1, p + 8))
    knots = np.r_[[0.0] * (p + 1), np.sort(rng.random(n - p - 1)), [1.0] * (p + 1)]
    cp = rng.normal(size=(n, 3))
    w = None
    if gnurbs_weights:
        w = rng.uniform(0.3, 3.0, size=(n, 3))
    elif rng.random() < 0.5:
        w = rng.uniform(0.3, 3.0, size=n)
    return Curve(p, knots, cp, w)


def _random_surface(seed: int, *, gnurbs_weights: bool = False) -> Surface:
    rng = np.random.default_rng(seed)
    degs = (int(rng.integers(1, 4)), int(rng.integers(1, 4)))
    n = tuple(int(rng.integers(d + 1, d + 4)) for d in degs)
    knots = tuple(
        np.r_[[0.0] * (d + 1), np.sort(rng.random(m - d - 1)), [1.0] * (d + 1)]
        for d, m in zip(degs, n, strict=True)
    )
    u, v = np.meshgrid(np.linspace(0, 1, n[0]), np.linspace(0, 1, n[1]), indexing="ij")
    cp = np.stack([2 * u, 2 * v, rng.normal(size=u.shape) * 0.5], -1)
    w = None
    if gnurbs_weights:
        w = rng.uniform(0.3, 3.0, size=n + (3,))
    elif rng.random() < 0.5:
        w = rng.uniform(0.3, 3.0, size=n)
    return Surface(degs, knots, cp, w)


def _brute_curve(c: Curve, q: np.ndarray) -> np.ndarray:
    s = np.linspace(0, 1, 4001)
    x = c.evaluate(s)
    out = []
    for p in q:  # reference, point by point
        j = int(np.argmin(np.sum((x - p) ** 2, axis=1)))
        r = minimize(
            lambda u, p=p: float(np.sum((c.evaluate(np.clip(u, 0, 1))[0] - p) ** 2)),
            [s[j]],
            bounds=[(0, 1)],
            method="L-BFGS-B",
            options={"ftol": 1e-15, "gtol": 1e-12},
        )
        out.append(np.sqrt(min(r.fun, np.sum((x[j] - p) ** 2))))
    return np.array(out)


def _brute_surface(s: Surface, q: np.ndarray) -> np.ndarray:
    t = np.linspace(0, 1, 161)
    x = s.evaluate_grid(t, t).reshape(-1, s.dim)
    uu, vv = (a.reshape(-1) for a in np.meshgrid(t, t, indexing="ij"))
    out = []
    for p in q:  # reference, point by point
        j = int(np.argmin(np.sum((x - p) ** 2, axis=1)))

        def f(z, p=p):
            z = np.clip(z, 0, 1)
            return float(np.sum((s.evaluate(z[:1], z[1:])[0] - p) ** 2))

        r = minimize(
            f,
            [uu[j], vv[j]],
            bounds=[(0, 1), (0, 1)],
            method="L-BFGS-B",
            options={"ftol": 1e-15, "gtol": 1e-12},
        )
        out.append(np.sqrt(min(r.fun, np.sum((x[j] - p) ** 2))))
    return np.array(out)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31), gn=st.booleans())
def test_curve_projection_vs_brute_force(seed: int, gn: bool) -> None:
    c = _random_curve(seed, gnurbs_weights=gn)
    q = np.random.default_rng(seed + 1).normal(size=(12, 3)) * 1.5
    u, x, d = project_curve(c, q)
    ref = _brute_curve(c, q)
    assert np.all(d <= ref + 1e-10), (d - ref).max()  # never worse than the reference
    np.testing.assert_allclose(x, c.evaluate(u), atol=1e-14)
    np.testing.assert_allclose(d, np.linalg.norm(x - q, axis=1), atol=1e-14)


@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 2**31), gn=st.booleans())
@example(seed=756, gn=False)  # one depth-2 pass missed by 5.5e-4 (the piece had two minima)
def test_surface_projection_vs_brute_force(seed: int, gn: bool) -> None:
    s = _random_surface(seed, gnurbs_weights=gn)
    rng = np.random.default_rng(seed + 1)
    q = np.c_[rng.uniform(-0.5, 2.5, (8, 2)), rng.normal(size=8)]
    u, v, x, d = project_surface(s, q)
    ref = _brute_surface(s, q)
    assert np.all(d <= ref + 1e-9), (d - ref).max()
    np.testing.assert_allclose(x, s.evaluate(u, v), atol=1e-14)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_points_on_the_geometry_project_to_themselves(seed: int) -> None:
    rng = np.random.default_rng(seed)
    c = _random_curve(seed)
    x = c.evaluate(rng.random(20))
    _, xc, d = project_curve(c, x)
    assert np.abs(xc - x).max() <= 1e-12 and d.max() <= 1e-12
    s = _random_surface(seed)
    y = s.evaluate(rng.random(20), rng.random(20))
    _, _, ys, ds = project_surface(s, y)
    assert np.abs(ys - y).max() <= 1e-12 and ds.max() <= 1e-12


@pytest.mark.parametrize("seed", range(4))
def test_gnurbs_projection_equals_projection_on_its_nurbs(seed: int) -> None:
    c = _random_curve(seed, gnurbs_weights=True)
    q = np.random.default_rng(seed).normal(size=(50, 3))
    _, x1, d1 = project_curve(c, q)
    _, x2, d2 = project_curve(c.to_nurbs(), q)
    np.testing.assert_allclose(d1, d2, atol=1e-12)
    s = _random_surface(seed, gnurbs_weights=True)
    q = np.c_[np.random.default_rng(seed).uniform(0, 2, (30, 2)), np.zeros(30)]
    *_, e1 = project_surface(s, q)
    *_, e2 = project_surface(s.to_nurbs(), q)
    np.testing.assert_allclose(e1, e2, atol=1e-12)


def test_closed_forms_circle_torus_sphere() -> None:
    rng = np.random.default_rng(0)
    q = rng.normal(size=(500, 3)) * 3
    rho = np.hypot(q[:, 0], q[:, 1])
    _, _, d = project_curve(gnurbs.circle([0, 0, 0], 2.0), q)
    np.testing.assert_allclose(d, np.hypot(rho - 2, q[:, 2]), atol=1e-13)
    *_, d = project_surface(gnurbs.torus([0, 0, 0], 2.0, 0.5), q)
    np.testing.assert_allclose(d, np.abs(np.hypot(rho - 2, q[:, 2]) - 0.5), atol=1e-13)
    *_, d = project_surface(gnurbs.sphere([0, 0, 0], 1.0), q)
    np.testing.assert_allclose(d, np.abs(np.linalg.norm(q, axis=1) - 1), atol=1e-13)


def test_boundary_fallback() -> None:
    """No perpendicular foot inside: the end point / boundary edge / corner is closest."""
    line = gnurbs.line([0, 0], [1, 0])
    u, x, d = project_curve(line, [[2.0, 1.0], [-1.0, 0.0]])
    assert u.tolist() == [1.0, 0.0]
    np.testing.assert_allclose(d, [np.sqrt(2), 1.0])
    plane = Surface(
        (1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]
    )
    u, v, x, d = project_surface(plane, [[2.0, 0.5, 1.0], [2.0, 3.0, 0.0], [0.3, 0.4, -2.0]])
    np.testing.assert_allclose(np.c_[u, v], [[1.0, 0.5], [1.0, 1.0], [0.3, 0.4]], atol=1e-15)
    np.testing.assert_allclose(d, [np.sqrt(2), np.sqrt(5), 2.0], atol=1e-15)


def test_inversion() -> None:
    c = gnurbs.circle([0, 0], 1.0)
    u = np.array([0.1, 0.3, 0.77])
    np.testing.assert_allclose(invert_curve(c, c.evaluate(u)), u, atol=1e-12)
    s = gnurbs.torus([0, 0, 0], 2.0, 0.5)
    iu, iv = invert_surface(s, s.evaluate(u, u[::-1]))
    np.testing.assert_allclose(np.c_[iu, iv], np.c_[u, u[::-1]], atol=1e-12)
    with pytest.raises(gnurbs.ParameterError, match="away from the geometry"):
        invert_curve(c, [[3.0, 0.0]])
    with pytest.raises(gnurbs.ShapeError, match="points"):
        project_curve(c, np.zeros((3, 3)))


@pytest.mark.parametrize("seed", range(3))
def test_never_farther_than_opencascade(seed: int) -> None:
    """GeomAPI_ProjectPointOnCurve / OnSurf on the same NURBS: never closer than gnurbs."""
    pytest.importorskip("OCP.OCP.collections")
    from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve, GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Pnt

    from gnurbs.interop import to_occ

    rng = np.random.default_rng(seed)
    c = _random_curve(seed)
    q = rng.normal(size=(40, 3))
    _, _, d = project_curve(c, q)
    oc = to_occ(c)
    d_occ = []
    for p in q:  # OCC, point by point
        pr = GeomAPI_ProjectPointOnCurve(gp_Pnt(*map(float, p)), oc)
        ends = np.linalg.norm(c.evaluate(np.array([0.0, 1.0])) - p, axis=1).min()
        d_occ.append(min(pr.LowerDistance() if pr.NbPoints() else np.inf, ends))
    assert np.all(d <= np.array(d_occ) + 1e-12)
    s = _random_surface(seed)
    q = np.c_[rng.uniform(0, 2, (40, 2)), rng.normal(size=40) * 0.3]
    *_, e = project_surface(s, q)
    os_ = to_occ(s)
    e_occ = []
    for p in q:
        pr = GeomAPI_ProjectPointOnSurf(gp_Pnt(*map(float, p)), os_)
        e_occ.append(pr.LowerDistance() if pr.NbPoints() else np.inf)
    assert np.all(e <= np.array(e_occ) + 1e-12)
    assert np.median(np.abs(e - np.array(e_occ))) < 1e-12
