"""Least squares against scipy / geomdl on the same problem; tolerance fits against OpenCASCADE."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import make_lsq_spline
from scipy.optimize import minimize_scalar

import gnurbs
import gnurbs.toolkit as TK
from gnurbs import Curve
from gnurbs.toolkit import (
    approximate,
    approximate_surface,
    approximation_knots,
    curve_parameters,
    fit_curve,
    fit_surface,
    grid_parameters,
    least_squares_curve,
)


def _spiral(m: int) -> np.ndarray:
    t = np.linspace(0, 1, m)
    return np.c_[
        np.cos(4 * np.pi * t) * (1 + t), np.sin(4 * np.pi * t) * (1 + t), np.sin(3 * np.pi * t) / 2
    ]


def _walk(seed: int, m: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.cumsum(rng.normal(size=(m, 3)) + 0.3, axis=0)


def _true_distance(curve: Curve, q: np.ndarray) -> np.ndarray:
    """Independent dense projection: nearest of 20001 samples, refined by scipy's minimizer."""
    s = np.linspace(*curve.domain, 20001)
    x = curve.evaluate(s)
    out = np.empty(len(q))
    h = s[1] - s[0]
    for i, p in enumerate(q):  # a reference, point by point
        j = int(np.argmin(np.sum((x - p) ** 2, axis=1)))
        lo, hi = max(s[j] - h, s[0]), min(s[j] + h, s[-1])
        r = minimize_scalar(
            lambda u, p=p: float(np.sum((curve.evaluate([u])[0] - p) ** 2)),
            bounds=(lo, hi),
            method="bounded",
            options={"xatol": 1e-13},
        )
        out[i] = np.sqrt(min(r.fun, np.sum((x[j] - p) ** 2)))
    return out


@pytest.mark.parametrize("degree", [2, 3, 5])
def test_least_squares_matches_scipy(degree: int) -> None:
    q = _walk(degree, 60)
    t = curve_parameters(q)
    knots = approximation_knots(t, degree, 14)
    w = np.random.default_rng(1).random(60) + 0.1
    ref = make_lsq_spline(t, q, knots, k=degree, w=w)
    c = least_squares_curve(q, degree, knots=knots, fix_ends=False, point_weights=w**2)
    np.testing.assert_allclose(c.control_points, ref.c, atol=1e-10 * np.abs(q).max())


@pytest.mark.parametrize("degree", [2, 3])
def test_approximate_matches_geomdl(degree: int) -> None:
    fitting = pytest.importorskip("geomdl.fitting")
    q = _walk(7 + degree, 45)
    ref = fitting.approximate_curve(q.tolist(), degree, ctrlpts_size=11)
    c = approximate(q, degree, n_ctrl=11)
    np.testing.assert_allclose(c.knots, ref.knotvector, atol=1e-14)
    np.testing.assert_allclose(c.control_points, ref.ctrlpts, atol=1e-10 * np.abs(q).max())


def test_approximate_surface_matches_geomdl() -> None:
    fitting = pytest.importorskip("geomdl.fitting")
    rng = np.random.default_rng(3)
    u, v = np.meshgrid(np.linspace(0, 1, 12), np.linspace(0, 1, 10), indexing="ij")
    g = np.stack([3 * u + 0.01 * rng.random(u.shape), 2 * v, np.sin(3 * u) * v], -1)
    ref = fitting.approximate_surface(
        g.reshape(-1, 3).tolist(), 12, 10, 3, 2, ctrlpts_size_u=6, ctrlpts_size_v=5
    )
    s = approximate_surface(g, (3, 2), n_ctrl=(6, 5))
    np.testing.assert_allclose(s.control_points, np.reshape(ref.ctrlpts, (6, 5, 3)), atol=1e-10)


def test_surface_least_squares_is_the_tensor_minimizer() -> None:
    """Without fixed ends the two-stage solve equals the dense Kronecker least squares."""
    rng = np.random.default_rng(4)
    g = rng.normal(size=(9, 8, 2))
    s = gnurbs.toolkit.least_squares_surface(g, (2, 3), n_ctrl=(5, 4), fix_ends=False)
    tu, tv = grid_parameters(g)
    au = gnurbs.basis.design_matrix(s.knots[0], 2, tu).toarray()
    av = gnurbs.basis.design_matrix(s.knots[1], 3, tv).toarray()
    ref, *_ = np.linalg.lstsq(np.kron(au, av), g.reshape(-1, 2), rcond=None)
    np.testing.assert_allclose(s.control_points.reshape(-1, 2), ref, atol=1e-12)


def test_fixed_weights_nurbs_and_gnurbs() -> None:
    """Given weights: the rational least squares, against a dense solve on the basis built
    independently (each R_i evaluated as the NURBS with unit control value i)."""
    q = _walk(2, 40)[:, :2]
    t = curve_parameters(q)
    knots = approximation_knots(t, 2, 8)
    rng = np.random.default_rng(0)
    for w in (rng.random(8) + 0.5, rng.random((8, 2)) + 0.5):
        c = least_squares_curve(q, 2, knots=knots, weights=w, fix_ends=False)
        for j in range(2):
            wj = w if w.ndim == 1 else w[:, j]
            basis = np.stack(
                [Curve(2, knots, np.eye(8)[i][:, None], wj).evaluate(t)[:, 0] for i in range(8)], 1
            )
            ref, *_ = np.linalg.lstsq(basis, q[:, j], rcond=None)
            np.testing.assert_allclose(c.control_points[:, j], ref, atol=1e-10)
        assert c.is_gnurbs == (w.ndim == 2)


def _occ_fit(q: np.ndarray, tol: float, degree: int = 3):
    from OCP.GeomAbs import GeomAbs_C2
    from OCP.GeomAPI import GeomAPI_PointsToBSpline
    from OCP.gp import gp_Pnt
    from OCP.OCP.collections import Array1_gp_Pnt

    arr = Array1_gp_Pnt(1, len(q))
    for i, p in enumerate(q):
        arr.SetValue(i + 1, gp_Pnt(*map(float, p)))
    return GeomAPI_PointsToBSpline(arr, degree, degree, GeomAbs_C2, tol).Curve()


# control-point counts of GeomAPI_PointsToBSpline (degree 3, C2) and of fit_curve, asserted below
@pytest.mark.parametrize("tol", [1e-2, 1e-3, 1e-4])
def test_tolerance_fit_meets_tolerance_with_no_more_points_than_occ(tol: float) -> None:
    pytest.importorskip("OCP.OCP.collections")
    q = _spiral(400)
    res = fit_curve(q, 3, tolerance=tol)
    occ = _occ_fit(q, tol)
    assert res.geometry.n_ctrl <= occ.NbPoles(), (res.geometry.n_ctrl, occ.NbPoles())
    d = _true_distance(res.geometry, q)
    assert d.max() <= tol
    assert res.max_error <= tol
    np.testing.assert_array_less(d, res.max_error * (1 + 1e-9) + 1e-15)  # residual bounds it


def test_parameter_correction_makes_residuals_distances() -> None:
    q = _spiral(300)
    res = fit_curve(q, 3, tolerance=1e-3)
    r = np.linalg.norm(res.geometry.evaluate(res.parameters) - q, axis=1)
    d = _true_distance(res.geometry, q)
    assert np.abs(r - d).max() < 1e-9 * r.max()  # Hoschek: the residual is the distance
    raw = fit_curve(q, 3, tolerance=1e-3, correction_iterations=0)
    assert raw.geometry.n_ctrl >= res.geometry.n_ctrl


def test_insertion_strategy_and_weights() -> None:
    q = _spiral(300)
    res = fit_curve(q, 3, tolerance=1e-3, knot_placement="insert")
    assert _true_distance(res.geometry, q).max() <= 1e-3
    w = np.ones(300)
    w[100:120] = 0.0  # ignored points
    res_w = fit_curve(q, 3, tolerance=1e-3, point_weights=w)
    d = _true_distance(res_w.geometry, q)
    assert d[w > 0].max() <= 1e-3


@pytest.mark.parametrize("tol", [1e-3, 1e-4])
def test_surface_tolerance_fit_vs_occ(tol: float) -> None:
    """Within the tolerance (independent projection), with no more control points than
    GeomAPI_PointsToBSplineSurface (degrees 3, C2) on the same grid."""
    pytest.importorskip("OCP.OCP.collections")
    from OCP.GeomAbs import GeomAbs_C2
    from OCP.GeomAPI import GeomAPI_PointsToBSplineSurface
    from OCP.gp import gp_Pnt
    from OCP.OCP.collections import Array2_gp_Pnt

    u, v = np.meshgrid(np.linspace(0, 1, 40), np.linspace(0, 1, 30), indexing="ij")
    g = np.stack([u, v, np.sin(3 * u) * np.cos(2 * v)], -1)
    res = fit_surface(g, (3, 3), tolerance=tol)
    uu, vv = res.parameters  # the feet of the perpendiculars (Hoschek correction)
    assert uu.shape == vv.shape == (40, 30)
    feet = np.linalg.norm(res.geometry.evaluate(uu.ravel(), vv.ravel()) - g.reshape(-1, 3), axis=1)
    assert feet.max() == pytest.approx(res.max_error, rel=1e-12)
    d = TK.project_surface(res.geometry, g.reshape(-1, 3))[3]
    assert d.max() <= tol
    arr = Array2_gp_Pnt(1, 40, 1, 30)
    for i in range(40):
        for j in range(30):
            arr.SetValue(i + 1, j + 1, gp_Pnt(*map(float, g[i, j])))
    occ = GeomAPI_PointsToBSplineSurface(arr, 3, 3, GeomAbs_C2, tol).Surface()
    ours = res.geometry.n_ctrl[0] * res.geometry.n_ctrl[1]
    assert ours <= occ.NbUPoles() * occ.NbVPoles(), (
        res.geometry.n_ctrl,
        occ.NbUPoles(),
        occ.NbVPoles(),
    )
    assert approximate_surface(g, (3, 3), tolerance=tol).n_ctrl == res.geometry.n_ctrl


@pytest.fixture(scope="module")
def wavy_grid() -> np.ndarray:
    u, v = np.meshgrid(np.linspace(0, 1, 24), np.linspace(0, 1, 18), indexing="ij")
    return np.stack([u + 0.1 * np.sin(2 * v), v, np.sin(3 * u) * np.cos(2 * v)], -1)


def test_surface_fit_error_is_the_true_distance(wavy_grid: np.ndarray) -> None:
    """The reported error equals the point-to-surface distance by OCC GeomAPI_ProjectPointOnSurf
    of every grid point; the correction needs fewer control points than the grid residual."""
    pytest.importorskip("OCP.OCP.collections")
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Pnt

    from gnurbs.interop import to_occ

    tol = 1e-3
    res = fit_surface(wavy_grid, (3, 3), tolerance=tol)
    plain = fit_surface(wavy_grid, (3, 3), tolerance=tol, correction_iterations=0)
    occ = to_occ(res.geometry)
    (u0, u1), (v0, v1) = res.geometry.domain
    proj = GeomAPI_ProjectPointOnSurf()
    proj.Init(occ, u0, u1, v0, v1)
    d = []
    for p in wavy_grid.reshape(-1, 3):  # OCC, point by point
        proj.Perform(gp_Pnt(*map(float, p)))
        d.append(proj.LowerDistance())
    assert max(d) == pytest.approx(res.max_error, rel=1e-9)
    assert max(d) <= tol
    ours, theirs = np.prod(res.geometry.n_ctrl), np.prod(plain.geometry.n_ctrl)
    assert ours < theirs, (res.geometry.n_ctrl, plain.geometry.n_ctrl)


def test_bad_input() -> None:
    q = _walk(0, 20)
    with pytest.raises(gnurbs.ParameterError, match="exactly one"):
        approximate(q, 3)
    with pytest.raises(gnurbs.ParameterError, match="exactly one"):
        approximate(q, 3, n_ctrl=5, tolerance=1e-3)
    with pytest.raises(gnurbs.ParameterError, match="tolerance"):
        approximate(q, 3, tolerance=-1.0)
    with pytest.raises(gnurbs.ParameterError, match="n_ctrl"):
        approximate(q, 3, n_ctrl=30)
    with pytest.raises(gnurbs.WeightError, match="point_weights"):
        approximate(q, 3, n_ctrl=5, point_weights=np.ones(3))
    with pytest.raises(gnurbs.ParameterError, match="exactly one"):
        approximate_surface(np.zeros((5, 5, 3)), (2, 2))


@pytest.mark.parametrize("degree", [2, 3, 4])
def test_interpolation_and_least_squares_match_splipy(degree: int) -> None:
    """splipy's curve_factory.interpolate / least_square_fit on the same basis and parameters."""
    splipy = pytest.importorskip("splipy")
    from splipy import curve_factory

    q = _walk(20 + degree, 30)
    t = curve_parameters(q)
    k_int = gnurbs.toolkit.interpolation_knots(t, degree)
    ref = curve_factory.interpolate(q, splipy.BSplineBasis(degree + 1, k_int), t)
    ours = gnurbs.interpolate(q, degree)
    np.testing.assert_allclose(ours.control_points, ref.controlpoints, atol=1e-10 * np.abs(q).max())
    k_lsq = approximation_knots(t, degree, 12)
    ref = curve_factory.least_square_fit(q, splipy.BSplineBasis(degree + 1, k_lsq), t)
    ours = least_squares_curve(q, degree, knots=k_lsq, fix_ends=False)
    np.testing.assert_allclose(ours.control_points, ref.controlpoints, atol=1e-10 * np.abs(q).max())


def test_periodic_least_squares_and_tolerance_fit() -> None:
    """Closed fits: against a dense solve on scipy's design matrix with the wrapped columns
    folded by hand; C^(p-1) seam; the tolerance by an independent projection."""
    from scipy.interpolate import BSpline

    a = np.linspace(0, 2 * np.pi, 120, endpoint=False)
    r = 1 + 0.2 * np.cos(5 * a)
    q = np.c_[r * np.cos(a), r * np.sin(a)]
    c = approximate(q, 3, n_ctrl=24, periodic=True)
    assert c.n_ctrl == 27 and gnurbs.knots.is_periodic(c.knots, 3)
    t = curve_parameters(q, closed=True)[:-1]
    full = BSpline.design_matrix(t, np.asarray(c.knots), 3).toarray()
    folded = full[:, :24] + np.c_[full[:, 24:], np.zeros((120, 21))]
    ref, *_ = np.linalg.lstsq(folded, q, rcond=None)
    np.testing.assert_allclose(c.control_points[:24], ref, atol=1e-12)
    ends = c.derivatives(np.array([0.0, 1.0]), 2)
    np.testing.assert_allclose(ends[:, 0], ends[:, 1], atol=1e-9)
    res = fit_curve(q, 3, tolerance=1e-3, periodic=True)
    assert _true_distance(res.geometry, q).max() <= 1e-3
    assert res.geometry.n_ctrl < approximate(q, 3, tolerance=1e-3).n_ctrl + 3
