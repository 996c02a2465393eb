"""Periodic curves and surfaces against splipy and OpenCASCADE (cadquery-ocp).

The closed rational cubic of splipy's ``test_periodic_split`` (knots
``[-3, -2, -1, 0, 1, 2, 2.5, 4, 5, 6, 7, 8, 9, 9.5]``, 7 distinct control points,
``C^2`` seam) is built three times: as a gnurbs curve, a periodic splipy basis and
a periodic ``Geom_BSplineCurve``; all three evaluate anywhere on the real line.
"""

from __future__ import annotations

import numpy as np
import pytest
import splipy
import splipy.curve_factory
from hypothesis import given, settings
from hypothesis import strategies as st
from OCP.collections import Array1_double, Array1_gp_Pnt, Array1_int, Array2_double, Array2_gp_Pnt
from OCP.Geom import Geom_BSplineCurve, Geom_BSplineSurface
from OCP.gp import gp_Pnt

import gnurbs

# splipy's homogeneous control points [w x, w y, w] of test_periodic_split (z dropped)
H = np.array(
    [[1, 0, 1], [1, 1, 0.7], [0, 1, 0.89], [-1, 1, 0.5], [-1, 0, 1], [-1, -0.5, 1], [1, -0.5, 1]]
)
KNOTS = [-3, -2, -1, 0, 1, 2, 2.5, 4, 5, 6, 7, 8, 9, 9.5]
PERIOD = [0, 1, 2, 2.5, 4, 5, 6, 7]


def issue_curve():
    return gnurbs.periodic_curve(3, H[:, :2] / H[:, 2:], H[:, 2], knots=PERIOD)


def splipy_curve():
    return splipy.Curve(splipy.BSplineBasis(4, KNOTS, 2), H, rational=True)


def occ_array(values, kind=Array1_double):
    a = kind(1, len(values))
    for i, x in enumerate(values):
        a.SetValue(i + 1, x)
    return a


def distinct(knots, p, n_period):
    """OpenCASCADE's knots and multiplicities of one period (first = last multiplicity)."""
    k = np.asarray(knots)
    j = int(np.searchsorted(k, k[p]))
    t = np.append(k[j : j + n_period], k[k.size - p - 1])
    v, m = np.unique(t, return_counts=True)
    m[-1] = m[0]
    return v.tolist(), m.tolist()


def to_occ_periodic(c):
    """A periodic Geom_BSplineCurve from a periodic gnurbs NURBS curve in the plane z = 0."""
    n_period = c.n_ctrl - (c.seam_continuity + 1)
    poles = Array1_gp_Pnt(1, n_period)
    for i in range(n_period):
        poles.SetValue(i + 1, gp_Pnt(*c.control_points[i], 0.0))
    v, m = distinct(c.knots, c.degree, n_period)
    w = np.ones(n_period) if c.weights is None else c.weights[:n_period]
    return Geom_BSplineCurve(
        poles, occ_array(w), occ_array(v), occ_array(m, Array1_int), c.degree, True
    )


def occ_points(h, u):
    return np.array([[(q := h.Value(float(x))).X(), q.Y()] for x in u])


U_FAR = np.array([7.125, -0.5, -13.875, 21.3, 70.0 + 2.5, 3.0 - 700.0, 0.0, 7.0])


def test_issue_curve_is_periodic_and_matches_splipy_layout():
    c = issue_curve()
    assert c.knots.tolist() == KNOTS
    assert c.is_periodic and c.seam_continuity == 2 and c.n_ctrl == 10
    assert gnurbs.Curve(3, KNOTS, c.control_points, c.weights).is_periodic  # detected
    moved = np.array(c.control_points)
    moved[-1] += 1e-9  # the last wrapped point no longer repeats the third
    assert not gnurbs.Curve(3, KNOTS, moved, c.weights).is_periodic


def test_evaluation_outside_the_period_against_splipy_and_occ():
    c = issue_curve()
    ours = c.evaluate(U_FAR)
    assert np.allclose(ours, splipy_curve()(U_FAR), rtol=0, atol=1e-13)
    assert np.allclose(ours, occ_points(to_occ_periodic(c), U_FAR), rtol=0, atol=1e-13)
    d1 = c.derivatives(U_FAR[:4], 2)
    for k in (1, 2):
        ref = splipy_curve().derivative(U_FAR[:4], d=k)
        assert np.allclose(d1[k], ref, rtol=1e-12, atol=1e-12)


def test_scalar_and_curvature_evaluation_wrap():
    c = issue_curve()
    assert np.array_equal(c.evaluate(7.125), c.evaluate(0.125))
    assert np.allclose(c.curvature([0.3 + 7 * 5]), c.curvature([0.3]), rtol=1e-13)


def test_open_curves_keep_their_domain_check():
    c = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]])
    assert not c.is_periodic
    with pytest.raises(gnurbs.ParameterError, match="domain"):
        c.evaluate(1.5)


def test_split_facts_of_splipy():
    # splipy test_periodic_split: 7 control points; 10 after a split at a knot, 11 between
    c = issue_curve()
    at_knot = c.split(1.0)
    between = c.split(6.5)
    s2, s3 = splipy_curve().split(1.0), splipy_curve().split(6.5)
    assert (at_knot.n_ctrl, between.n_ctrl) == (len(s2), len(s3)) == (10, 11)
    assert not at_knot.is_periodic and not between.is_periodic
    assert at_knot.domain == (1.0, 8.0) and between.domain == (6.5, 13.5)
    t = np.linspace(6.5, 8, 13)
    for ours, theirs in ((at_knot, s2), (between, s3)):
        assert np.allclose(ours.evaluate(t), theirs(t), rtol=0, atol=1e-13)
        assert np.allclose(ours.knots, theirs.knots(0, with_multiplicities=True), atol=1e-14)
    pieces = c.split([2.0, 9.25, -1.0])  # 2, 2.25 and 6 modulo 7
    assert [p.domain for p in pieces] == [(2.0, 2.25), (2.25, 6.0), (6.0, 9.0)]


def test_insertion_against_splipy_and_occ():
    c = issue_curve()
    ours = c.insert_knot(3.3 + 14)  # two periods away
    theirs = splipy_curve()
    theirs.insert_knot(3.3)
    occ = to_occ_periodic(c)
    occ.InsertKnot(3.3, 1)
    assert ours.is_periodic and ours.n_ctrl == c.n_ctrl + 1
    assert len(theirs) == occ.NbPoles() == ours.n_ctrl - 3
    assert np.allclose(ours.knots, theirs.knots(0, with_multiplicities=True), atol=1e-13)
    h = np.asarray(ours.homogeneous)[:8]
    assert np.allclose(h, theirs.controlpoints, atol=1e-13)
    assert np.allclose(ours.evaluate(U_FAR), occ_points(occ, U_FAR), atol=1e-13)


def test_elevation_against_occ_and_splipy():
    c = issue_curve()
    ours = c.elevate_degree(1)
    occ = to_occ_periodic(c)
    occ.IncreaseDegree(4)
    assert ours.is_periodic and ours.seam_continuity == 2
    assert ours.n_ctrl - (ours.seam_continuity + 1) == occ.NbPoles() == 14
    assert np.allclose(ours.evaluate(U_FAR), occ_points(occ, U_FAR), atol=1e-13)
    theirs = splipy_curve()
    theirs.raise_order(1)
    assert np.allclose(ours.knots, theirs.knots(0, with_multiplicities=True), atol=1e-13)


def test_splipy_periodic_raise_order_knots():
    # splipy test/basis_test.py::test_raise_order, the periodic basis (order 5, C^1)
    knots = [-1, 0, 1, 1, 1, 3, 9, 10, 11, 11, 11, 13, 19]
    cp = np.random.default_rng(0).normal(size=(6, 2))
    c = gnurbs.periodic_curve(4, cp, knots=[1, 1, 1, 3, 9, 10, 11])
    assert c.knots.tolist() == knots and c.seam_continuity == 1
    e = c.elevate_degree(1)
    assert e.knots.tolist() == [0, 0, 1, 1, 1, 1, 3, 3, 9, 9, 10, 10, 11, 11, 11, 11, 13, 13]
    assert e.seam_continuity == 1


def test_removal_reversal_reparameterization_and_to_nurbs_keep_periodicity():
    c = issue_curve()
    u = np.linspace(-10, 20, 61)
    r, n = c.insert_knot(4.5, 2).remove_knot(4.5 - 7, 2, return_count=True)
    assert n == 2 and r.is_periodic and r.allclose(c, atol=1e-12)
    rev = c.reverse()
    assert rev.is_periodic and np.allclose(rev.evaluate(7 - u), c.evaluate(u), atol=1e-13)
    rep = c.reparameterize((0.0, 1.0))
    assert rep.is_periodic and np.allclose(rep.evaluate(u / 7), c.evaluate(u), atol=1e-13)
    g = gnurbs.periodic_curve(2, H[:5, :2], np.array([[1, 2], [0.5, 1], [1, 1], [2, 1], [1, 0.5]]))
    n_ = g.to_nurbs()
    assert g.is_gnurbs and n_.is_periodic and n_.degree == 4 and n_.seam_continuity == 1
    assert np.allclose(n_.evaluate(u), g.evaluate(u), atol=1e-13)


def test_make_periodic_of_a_circle_matches_splipy_circle():
    circle = gnurbs.circle([0, 0], 2.0)
    c = gnurbs.make_periodic(circle)
    ref = splipy.curve_factory.circle(r=2.0)  # periodic=0 basis on [0, 2 pi]
    assert c.is_periodic and c.seam_continuity == 0
    assert c.n_ctrl - 1 == len(ref)
    assert np.allclose(c.evaluate([1.3, 1.3 + 1, -0.2]), circle.evaluate([0.3, 0.3, 0.8]))


# -- surfaces ---------------------------------------------------------------------------------
def torus_like(rng):
    cp = rng.normal(size=(7, 5, 3))
    w = rng.uniform(0.6, 1.4, size=(7, 5))
    return gnurbs.periodic_surface((3, 2), cp, w, knots=(PERIOD, None))


def to_occ_surface(s):
    (p, q), (n_u, n_v) = s.degrees, s.n_ctrl
    L = n_u - (s.seam_continuity[0] + 1)
    poles = Array2_gp_Pnt(1, L, 1, n_v)
    w = Array2_double(1, L, 1, n_v)
    for i in range(L):
        for j in range(n_v):
            poles.SetValue(i + 1, j + 1, gp_Pnt(*s.control_points[i, j]))
            w.SetValue(i + 1, j + 1, float(s.weights[i, j]))
    vu, mu = distinct(s.knots[0], p, L)
    vv, mv = np.unique(s.knots[1], return_counts=True)
    return Geom_BSplineSurface(
        poles,
        w,
        occ_array(vu),
        occ_array(vv.tolist()),
        occ_array(mu, Array1_int),
        occ_array(mv.tolist(), Array1_int),
        p,
        q,
        True,
        False,
    )


def test_surface_evaluation_outside_the_period_against_occ():
    s = torus_like(np.random.default_rng(2))
    assert s.is_periodic == (True, False) and s.seam_continuity == (2, None)
    occ = to_occ_surface(s)
    assert occ.IsUPeriodic() and not occ.IsVPeriodic()
    u = np.array([7.125, -0.5, -13.875, 21.3, 3.0])
    v = np.array([0.1, 0.5, 0.9, 0.0, 1.0])
    ref = np.array([[(q := occ.Value(a, b)).X(), q.Y(), q.Z()] for a, b in zip(u, v, strict=True)])
    assert np.allclose(s.evaluate(u, v), ref, rtol=0, atol=1e-13)
    with pytest.raises(gnurbs.ParameterError, match="v must lie"):
        s.evaluate([0.5], [1.5])


def test_surface_operations_keep_periodicity():
    s = torus_like(np.random.default_rng(3))
    u = np.linspace(-8, 15, 9)
    v = np.linspace(0, 1, 9)
    ref = s.evaluate_grid(u, v)
    for t in (
        s.insert_knot(u=3.3 + 7),
        s.refine(u=[0.5, 8.5 - 14]),
        s.elevate_degree(1, 1),
        s.reverse(u=True).reverse(u=True),
        s.insert_knot(u=1.5).remove_knot(u=1.5),
    ):
        assert t.is_periodic == (True, False)
        assert t.seam_continuity[0] == 2
        assert np.allclose(t.evaluate_grid(u, v), ref, atol=1e-12)
    opened = s.split(u=2.0)
    assert opened.is_periodic == (False, False) and opened.domain[0] == (2.0, 9.0)
    assert np.allclose(
        opened.evaluate_grid(u[u > 2] % 7 + 7 * (u[u > 2] % 7 < 2), v),
        s.evaluate_grid(u[u > 2], v),
        atol=1e-12,
    )


# -- properties -------------------------------------------------------------------------------
@st.composite
def periodic_curves(draw):
    p = draw(st.integers(1, 4))
    r = draw(st.integers(0, p - 1))
    n = draw(st.integers(p + 1, p + 5))
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    m = p - r
    a, period = float(rng.uniform(-2, 2)), float(rng.uniform(0.5, 4))
    inner = np.sort(rng.uniform(a, a + period, n - m))
    t = np.concatenate([np.full(m, a), inner, [a + period]])
    kind = draw(st.sampled_from(["bspline", "nurbs", "gnurbs"]))
    w = {"bspline": None, "nurbs": rng.uniform(0.5, 2, n), "gnurbs": rng.uniform(0.5, 2, (n, 2))}
    return gnurbs.periodic_curve(p, rng.normal(size=(n, 2)), w[kind], knots=t), seed


def seam_derivatives_match(c):
    a, b = c.domain
    r = c.seam_continuity
    right, left = c.derivatives([a], r), c.derivatives([b], r)
    scale = np.abs(c.control_points).max() * (1 + 1 / (b - a)) ** r
    return np.allclose(right, left, rtol=0, atol=1e-8 * scale)


@given(periodic_curves(), st.integers(-5, 5))
@settings(max_examples=30, deadline=None)
def test_evaluation_is_periodic(curve, k):
    c, seed = curve
    a, b = c.domain
    u = np.random.default_rng(seed).uniform(a, b, 20)
    assert np.allclose(c.evaluate(u + k * (b - a)), c.evaluate(u), rtol=0, atol=1e-11)


@given(periodic_curves(), st.floats(0.01, 0.99), st.integers(-3, 3))
@settings(max_examples=30, deadline=None)
def test_every_operation_returns_equal_periodic_curves(curve, where, k):
    c, seed = curve
    a, b = c.domain
    period = b - a
    x = a + where * period + k * period
    u = np.random.default_rng(seed).uniform(a - period, b + 2 * period, 30)
    results = [
        c.insert_knot(x),
        c.refine([x, x + 0.37 * period]),
        c.elevate_degree(1),
        c.insert_knot(x).remove_knot(x),
        c.reverse().reverse(),
    ]
    if c.is_gnurbs:
        results.append(c.to_nurbs())
    scale = max(1.0, np.abs(c.control_points).max())
    for r in results:
        assert r.is_periodic
        assert r.seam_continuity == c.seam_continuity
        assert np.allclose(r.evaluate(u), c.evaluate(u), rtol=0, atol=1e-10 * scale)
        assert seam_derivatives_match(r)


# -- exchange ---------------------------------------------------------------------------------
def test_occ_interop_keeps_the_periodic_flag():
    from gnurbs import interop

    c = issue_curve()
    h = interop.to_occ(c)
    assert h.IsPeriodic() and h.NbPoles() == 7
    assert np.allclose(occ_points(h, U_FAR), c.evaluate(U_FAR), rtol=0, atol=1e-13)
    back = interop.from_occ(h)
    assert back.is_periodic and back.allclose(c, atol=0)
    s = torus_like(np.random.default_rng(4))
    hs = interop.to_occ(s)
    assert hs.IsUPeriodic() and not hs.IsVPeriodic()
    u, v = np.array([-3.2, 9.9]), np.array([0.25, 0.75])
    ref = np.array([[(q := hs.Value(a, b)).X(), q.Y(), q.Z()] for a, b in zip(u, v, strict=True)])
    assert np.allclose(s.evaluate(u, v), ref, rtol=0, atol=1e-13)
    assert interop.from_occ(hs).is_periodic == (True, False)


def test_splipy_interop_keeps_periodic_bases():
    from gnurbs import interop

    c = issue_curve()
    sp = interop.to_splipy(c)
    assert sp.periodic(0) and len(sp) == 7
    assert np.allclose(sp.controlpoints, splipy_curve().controlpoints, atol=1e-15)
    assert np.allclose(sp(U_FAR), c.evaluate(U_FAR), rtol=0, atol=1e-13)
    back = interop.from_splipy(splipy_curve())
    assert back.is_periodic and back.allclose(c, atol=1e-15)
    s = torus_like(np.random.default_rng(5))
    ss = interop.to_splipy(s)
    assert ss.periodic(0) and not ss.periodic(1)
    assert interop.from_splipy(ss).is_periodic == (True, False)
    assert np.allclose(ss(-3.2, 0.25).ravel(), s.evaluate([-3.2], [0.25])[0], atol=1e-13)


def test_3dm_closed_curves_come_back_periodic(tmp_path):
    import rhino3dm

    from gnurbs import io as gio

    pts = [(1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0), (0.5, -1, 0)]
    rc = rhino3dm.NurbsCurve.Create(True, 3, [rhino3dm.Point3d(*q) for q in pts])
    assert rc.IsPeriodic
    model = rhino3dm.File3dm()
    model.Objects.AddCurve(rc)
    model.Write(str(tmp_path / "rhino.3dm"), 0)
    (c,) = gio.read(tmp_path / "rhino.3dm").items
    assert c.is_periodic and c.seam_continuity == 2 and c.domain == (0.0, 5.0)
    u = np.linspace(0, 5, 11)
    ref = np.array([[(q := rc.PointAt(x)).X, q.Y, q.Z] for x in u])
    assert np.allclose(c.evaluate(u), ref, rtol=0, atol=1e-13)
    assert np.allclose(c.evaluate(u + 15), ref, rtol=0, atol=1e-13)
    ours = gnurbs.periodic_curve(3, np.array(pts, dtype=float), [1, 2, 1, 0.5, 1])
    gio.save(ours, tmp_path / "ours.3dm")
    (back,) = gio.read(tmp_path / "ours.3dm").items
    g = rhino3dm.File3dm.Read(str(tmp_path / "ours.3dm")).Objects[0].Geometry
    assert back.is_periodic and g.IsClosed and g.IsPeriodic
    assert np.allclose(back.evaluate(u * 0.3 - 2), ours.evaluate(u * 0.3 - 2), atol=1e-14)


def test_lab_scene_marks_the_seam():
    from gnurbs.lab.scene import curve_scene, surface_scene

    c = issue_curve()
    seam = curve_scene(c)["seam"]
    assert seam["u"] == 0.0 and seam["continuity"] == 2
    assert np.allclose(seam["point"], c.evaluate(7.0), atol=1e-15)  # both ends of the period
    assert curve_scene(gnurbs.circle([0, 0], 1.0))["seam"] is None  # closed, clamped: no seam
    assert curve_scene(gnurbs.make_periodic(gnurbs.circle([0, 0], 1.0)))["seam"]["continuity"] == 0
    assert surface_scene(torus_like(np.random.default_rng(6)))["periodic"] == [True, False]


@st.composite
def periodic_surfaces(draw):
    p, q = draw(st.integers(1, 3)), draw(st.integers(1, 3))
    r = draw(st.integers(0, p - 1))
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    n_u, n_v = p + 2, q + 2
    kind = draw(st.sampled_from(["nurbs", "gnurbs"]))
    w = rng.uniform(0.5, 2, (n_u, n_v) if kind == "nurbs" else (n_u, n_v, 3))
    s = gnurbs.periodic_surface(
        (p, q), rng.normal(size=(n_u, n_v, 3)), w, periodic=(True, False), continuity=(r, None)
    )
    return s, seed


def surface_seam_matches(s):
    (a, b), _ = s.domain
    r = s.seam_continuity[0]
    v = np.linspace(0, 1, 5)
    right = s.derivatives(np.full(5, a), v, r)
    left = s.derivatives(np.full(5, b), v, r)
    scale = np.abs(s.control_points).max() * (1 + 1 / (b - a)) ** r
    return all(np.allclose(right[i, 0], left[i, 0], atol=1e-8 * scale) for i in range(r + 1))


@given(periodic_surfaces(), st.integers(-4, 4), st.floats(0.05, 0.95))
@settings(max_examples=20, deadline=None)
def test_surfaces_evaluate_periodically_and_operations_keep_it(surface, k, where):
    s, seed = surface
    rng = np.random.default_rng(seed)
    u, v = rng.uniform(0, 1, 10), rng.uniform(0, 1, 10)
    assert np.allclose(s.evaluate(u + k, v), s.evaluate(u, v), rtol=0, atol=1e-11)
    assert surface_seam_matches(s)
    x = where + k
    results = [
        s.insert_knot(u=x),
        s.refine(u=[x, x + 0.31]),
        s.elevate_degree(1, 0),
        s.insert_knot(u=x).remove_knot(u=x),
        s.reverse(u=True).reverse(u=True),
    ]
    if s.is_gnurbs:
        results.append(s.to_nurbs())
    scale = max(1.0, np.abs(s.control_points).max())
    for t in results:
        assert t.is_periodic == (True, False)
        assert t.seam_continuity[0] == s.seam_continuity[0]
        assert np.allclose(t.evaluate(u + k, v), s.evaluate(u, v), rtol=0, atol=1e-10 * scale)
        assert surface_seam_matches(t)


def test_generalized_elevation_by_a_periodic_multiplier_stays_periodic():
    rng = np.random.default_rng(7)
    c = gnurbs.periodic_curve(3, rng.normal(size=(6, 2)), rng.uniform(0.5, 2, 6))
    f = gnurbs.periodic_curve(2, rng.uniform(0.5, 2, (5, 1)))  # C^1 seam
    e = c.elevate_degree(2, multiplier=f)
    u = np.linspace(-2, 3, 41)
    assert e.degree == 5 and e.is_periodic and e.seam_continuity == 1
    assert np.allclose(e.evaluate(u), c.evaluate(u), rtol=0, atol=1e-13)
    # eq. 31: the new denominator is w * f, so the weights follow f: at u, W(u) = w(u) f(u)
    w = gnurbs.Curve(3, c.knots, c.weights[:, None])
    big = gnurbs.Curve(5, e.knots, e.weights[:, None])
    assert np.allclose(big.evaluate(u), w.evaluate(u) * f.evaluate(u), rtol=1e-13)
    assert seam_derivatives_match(e)


def test_surface_generalized_elevation_by_a_periodic_multiplier_stays_periodic():
    s = torus_like(np.random.default_rng(8))
    f = gnurbs.periodic_curve(
        1, np.random.default_rng(9).uniform(0.5, 2, (4, 1)), knots=[0, 2, 3, 5, 7]
    )
    e = s.elevate_degree(1, 0, multiplier_u=f)
    u, v = np.linspace(-3, 10, 7), np.linspace(0, 1, 5)
    assert e.degrees == (4, 2) and e.is_periodic == (True, False) and e.seam_continuity[0] == 0
    assert np.allclose(e.evaluate_grid(u, v), s.evaluate_grid(u, v), rtol=0, atol=1e-12)


def test_split_of_a_periodic_direction_at_one_parameter_is_one_geometry():
    # issue 16: "split with one parameter ... returns one open, clamped geometry"
    c = issue_curve()
    opened = c.split(1.0)
    assert isinstance(opened, gnurbs.Curve) and not opened.is_periodic
    assert opened.domain == (1.0, 8.0)
    t = np.array([1.0, 3.3, 7.125, 8.0])
    assert np.allclose(opened.evaluate(t), c.evaluate(t), rtol=0, atol=1e-13)
    (piece,) = c.split([1.0])  # an array of k parameters: a tuple of k pieces
    assert piece.allclose(opened, atol=1e-15)
    s = gnurbs.torus([0, 0, 0], 2.0, 0.5)
    s = gnurbs.make_periodic(s, direction=0)
    assert s.is_periodic[0]
    opened_s = s.split(u=0.25)
    assert isinstance(opened_s, gnurbs.Surface) and opened_s.is_periodic == (False, False)
    u, v = np.array([0.25, 0.7, 1.1]), np.array([0.1, 0.5, 0.9])
    assert np.allclose(opened_s.evaluate(u, v), s.evaluate(u, v), rtol=0, atol=1e-13)
