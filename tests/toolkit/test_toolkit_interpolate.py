"""Interpolation against geomdl (A9.1 / A9.4), scipy and OCC (same knots), closed forms."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import make_interp_spline

import gnurbs
from gnurbs.toolkit import curve_parameters, grid_parameters, interpolate, interpolate_surface


def _walk(seed: int, m: int, dim: int = 3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.cumsum(rng.normal(size=(m, dim)) + 0.5, axis=0)


@pytest.mark.parametrize("centripetal", [False, True])
@pytest.mark.parametrize("degree", [1, 2, 3, 4])
def test_curve_matches_geomdl(degree: int, centripetal: bool) -> None:
    fitting = pytest.importorskip("geomdl.fitting")
    q = _walk(degree, 11)
    g = fitting.interpolate_curve(q.tolist(), degree, centripetal=centripetal)
    c = interpolate(q, degree, parameters="centripetal" if centripetal else "chord")
    np.testing.assert_allclose(c.knots, g.knotvector, atol=1e-14)
    np.testing.assert_allclose(c.control_points, g.ctrlpts, atol=1e-10 * np.abs(q).max())


@pytest.mark.parametrize("degree", [2, 3, 5])
def test_curve_matches_scipy_with_its_knots(degree: int) -> None:
    q = _walk(10 + degree, 30)
    t = curve_parameters(q)
    ref = make_interp_spline(t, q, k=degree)  # not-a-knot knots
    c = interpolate(q, degree, knots=ref.t)
    np.testing.assert_allclose(c.control_points, ref.c, atol=1e-10 * np.abs(q).max())


def test_end_derivatives_match_scipy() -> None:
    q = _walk(3, 20)
    t = curve_parameters(q)
    d0, d1 = np.array([1.0, -2.0, 0.5]), np.array([0.0, 3.0, 1.0])
    ref = make_interp_spline(t, q, k=3, bc_type=([(1, d0)], [(1, d1)]))
    c = interpolate(q, 3, knots=ref.t, end_derivatives=(d0, d1))
    np.testing.assert_allclose(c.control_points, ref.c, atol=1e-10 * np.abs(q).max())
    # default knots (eq. 9.22): the conditions hold too
    c2 = interpolate(q, 3, end_derivatives=(d0, d1))
    der = c2.derivatives(np.array([0.0, 1.0]), 1)
    np.testing.assert_allclose(der[1], [d0, d1], atol=1e-10)
    np.testing.assert_allclose(c2.evaluate(t), q, atol=1e-12 * np.abs(q).max())


@pytest.mark.parametrize("degree", [2, 3, 4, 5])
@pytest.mark.parametrize("parameters", ["chord", "uniform", "centripetal"])
def test_periodic_matches_scipy(degree: int, parameters: str) -> None:
    rng = np.random.default_rng(degree)
    a = np.linspace(0, 2 * np.pi, 13)[:-1]
    r = 1 + 0.3 * rng.random(12)
    q = np.c_[r * np.cos(a), r * np.sin(a)]
    c = interpolate(q, degree, periodic=True, parameters=parameters)
    t = curve_parameters(q, parameters, closed=True)
    ref = make_interp_spline(t, np.r_[q, q[:1]], k=degree, bc_type="periodic")
    np.testing.assert_allclose(c.knots, ref.t, atol=1e-15)
    np.testing.assert_allclose(c.control_points, ref.c, atol=1e-12)
    assert gnurbs.knots.is_periodic(c.knots, degree)
    # C^(degree-1) across the seam
    a0, a1 = c.derivatives(np.array([0.0, 1.0]), degree - 1)[:, :, :].transpose(1, 0, 2)
    np.testing.assert_allclose(a0, a1, atol=1e-9)


def test_surface_matches_geomdl() -> None:
    fitting = pytest.importorskip("geomdl.fitting")
    rng = np.random.default_rng(5)
    u, v = np.meshgrid(np.linspace(0, 1, 7), np.linspace(0, 1, 6), indexing="ij")
    g = np.stack([3 * u + 0.05 * rng.random(u.shape), 2 * v, rng.normal(size=u.shape)], -1)
    s = interpolate_surface(g, (3, 2))
    ref = fitting.interpolate_surface(g.reshape(-1, 3).tolist(), 7, 6, 3, 2)
    np.testing.assert_allclose(s.control_points, np.reshape(ref.ctrlpts, (7, 6, 3)), atol=1e-10)
    tu, tv = grid_parameters(g)
    np.testing.assert_allclose(s.evaluate_grid(tu, tv), g, atol=1e-12 * np.abs(g).max())


@settings(max_examples=30)
@given(
    seed=st.integers(0, 2**31),
    m=st.integers(2, 40),
    degree=st.integers(1, 6),
    method=st.sampled_from(["chord", "centripetal", "uniform"]),
)
def test_interpolation_is_exact_at_the_data(seed: int, m: int, degree: int, method: str) -> None:
    degree = min(degree, m - 1)
    q = _walk(seed, m)
    c = interpolate(q, degree, parameters=method)
    t = curve_parameters(q, method)
    np.testing.assert_allclose(c.evaluate(t), q, atol=1e-11 * max(1.0, np.abs(q).max()))


@pytest.mark.parametrize("degree", [2, 3, 4])
def test_circle_interpolation_converges_at_order_degree_plus_one(degree: int) -> None:
    """Points of the unit circle: the radial error falls like h^(degree + 1) (even: h^degree+2)."""

    def error(n: int) -> float:
        a = np.linspace(0, 2 * np.pi, n + 1)[:-1]
        c = interpolate(np.c_[np.cos(a), np.sin(a)], degree, periodic=True)
        x = c.evaluate(np.linspace(0, 1, 4001))
        return float(np.abs(np.linalg.norm(x, axis=1) - 1).max())

    rate = np.log2(error(32) / error(64))
    expected = degree + 1 if degree % 2 else degree + 2  # uniform even-degree superconvergence
    assert expected - 0.3 < rate < expected + 0.5, rate


def test_occ_interpolate_same_problem() -> None:
    """GeomAPI_Interpolate with the same parameters and end tangents: the same C2 cubic."""
    pytest.importorskip("OCP.OCP.collections")
    from OCP.GeomAPI import GeomAPI_Interpolate
    from OCP.gp import gp_Pnt, gp_Vec
    from OCP.OCP.collections import HArray1_double, HArray1_gp_Pnt

    a = np.linspace(0, np.pi, 40)
    q = np.c_[np.cos(a), np.sin(a), 0.1 * a**2]
    t = curve_parameters(q)
    d0, d1 = np.array([0.0, 3.0, 0.0]), np.array([-3.0, 0.0, 0.5])
    pts, par = HArray1_gp_Pnt(1, len(q)), HArray1_double(1, len(q))
    for i, (x, ti) in enumerate(zip(q, t, strict=True)):
        pts.SetValue(i + 1, gp_Pnt(*map(float, x)))
        par.SetValue(i + 1, float(ti))
    occ = GeomAPI_Interpolate(pts, par, False, 1e-12)
    occ.Load(gp_Vec(*map(float, d0)), gp_Vec(*map(float, d1)), False)
    occ.Perform()
    oc = occ.Curve()
    idx = range(1, oc.NbKnots() + 1)
    knots = np.repeat([oc.Knot(i) for i in idx], [oc.Multiplicity(i) for i in idx])
    poles = np.array(
        [[oc.Pole(i).X(), oc.Pole(i).Y(), oc.Pole(i).Z()] for i in range(1, oc.NbPoles() + 1)]
    )
    np.testing.assert_allclose(knots, np.r_[[0.0] * 3, t, [1.0] * 3], atol=1e-15)
    c = interpolate(q, 3, knots=knots, end_derivatives=(d0, d1))
    np.testing.assert_allclose(c.control_points, poles, atol=1e-10)


def test_bad_input() -> None:
    with pytest.raises(gnurbs.DegreeError, match="at most"):
        interpolate([[0, 0], [1, 1]], 3)
    with pytest.raises(gnurbs.ParameterError, match="coincide"):
        interpolate([[0, 0], [1, 1], [1, 1], [2, 0]], 2)
    with pytest.raises(gnurbs.ShapeError, match="end_derivatives"):
        interpolate([[0, 0], [1, 1], [2, 0]], 2, end_derivatives=([1, 0, 0], [1, 0]))
    with pytest.raises(gnurbs.ParameterError, match="Schoenberg-Whitney"):
        q = [[0, 0], [1, 1], [2, 0], [3, 3]]
        interpolate(q, 1, parameters="uniform", knots=[0, 0, 0.1, 0.2, 1, 1])
