"""Degree elevation (P&T A5.9, eq. 5.36) and the elevation matrix.

Every check is independent of gnurbs' own evaluators: a Cox-de Boor table
written here, exact rational arithmetic (``fractions.Fraction``) for Bezier
segments and for B-splines with dyadic knots, and peers (splipy's
``raise_order``, geomdl's Bezier ``degree_elevation``, OpenCASCADE's
``Geom_BSplineCurve.IncreaseDegree``).
"""

from __future__ import annotations

from fractions import Fraction as F
from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from exact import interpolate, spline
from gnurbs import Curve, Surface
from gnurbs._errors import DegreeError, ParameterError, ShapeError
from gnurbs.algorithms import degree

# -- independent references ---------------------------------------------------------


def basis_table(knots, p, x):
    """All ``N[i, p](x)`` by the Cox-de Boor recursion (P&T eq. 2.5), shape (m, n_ctrl).

    Degree-0 functions are the indicators of ``[knots[i], knots[i+1])``, the
    right end of the domain belonging to the last non-empty span inside it.
    """
    knots = np.asarray(knots, dtype=float)
    x = np.asarray(x, dtype=float)
    n_ctrl = knots.size - p - 1
    b = knots[n_ctrl]
    last = max(j for j in range(n_ctrl) if knots[j] < knots[j + 1])
    nb = np.zeros((x.size, knots.size - 1))
    for i in range(knots.size - 1):
        nb[:, i] = (knots[i] <= x) & (x < knots[i + 1])
    nb[x == b, :] = 0.0
    nb[x == b, last] = 1.0
    for d in range(1, p + 1):
        new = np.zeros((x.size, knots.size - 1 - d))
        for i in range(knots.size - 1 - d):
            den1 = knots[i + d] - knots[i]
            den2 = knots[i + d + 1] - knots[i + 1]
            if den1 > 0:
                new[:, i] += (x - knots[i]) / den1 * nb[:, i]
            if den2 > 0:
                new[:, i] += (knots[i + d + 1] - x) / den2 * nb[:, i + 1]
        nb = new
    return nb


def rational_points(knots, p, h, dim, k, x):
    """Cartesian points of the spline with homogeneous coefficients ``h`` (n_ctrl, dim + k)."""
    s = basis_table(knots, p, x) @ h
    if k == 0:
        return s
    return s[:, :dim] / s[:, dim:]


def counts(knots):
    v, m = np.unique(np.asarray(knots), return_counts=True)
    return dict(zip(v.tolist(), m.tolist(), strict=True))


# -- random geometry ------------------------------------------------------------------


@st.composite
def curves(draw, max_degree=5):
    p = draw(st.integers(1, max_degree))
    dim = draw(st.integers(1, 4))
    kind = draw(st.sampled_from(["bspline", "nurbs", "gnurbs"]))
    n_int = draw(st.integers(0, 3))
    cells = sorted(draw(st.lists(st.integers(1, 15), min_size=n_int, max_size=n_int, unique=True)))
    mults = [draw(st.integers(1, p + 1)) for _ in cells]
    inner = [c / 16 for c, m in zip(cells, mults, strict=True) for _ in range(m)]
    knots = np.array([0.0] * (p + 1) + inner + [1.0] * (p + 1))
    n_ctrl = knots.size - p - 1
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    cp = rng.normal(size=(n_ctrl, dim))
    w = None
    if kind == "nurbs":
        w = rng.uniform(0.5, 2.0, n_ctrl)
    elif kind == "gnurbs":
        w = rng.uniform(0.5, 2.0, (n_ctrl, dim))
    return Curve(p, knots, cp, w)


SAMPLES = np.linspace(0.0, 1.0, 97)


def net_scale(c):
    return max(1.0, float(np.abs(c.control_points).max()))


# -- Bezier segments: eq. 5.36 ---------------------------------------------------------


@pytest.mark.parametrize(("p", "t"), [(0, 1), (1, 1), (2, 3), (3, 2), (4, 1), (5, 4)])
def test_bezier_coefficients_are_exact(p, t):
    """The float matrix is the exact one: Bernstein identity checked in rationals."""
    a = degree.bezier_elevation_coefficients(p, t)
    assert a.shape == (p + t + 1, p + 1)
    # B_j^p(x) = sum_i a[i, j] B_i^{p+t}(x) exactly, with a[i, j] rounded from rationals
    for x in (F(0), F(1, 3), F(2, 7), F(1)):
        for j in range(p + 1):
            lhs = comb(p, j) * x**j * (1 - x) ** (p - j)
            exact_coef = [
                F(comb(p, j) * comb(t, i - j), comb(p + t, i)) if 0 <= i - j <= t else F(0)
                for i in range(p + t + 1)
            ]
            rhs = sum(
                c * comb(p + t, i) * x**i * (1 - x) ** (p + t - i) for i, c in enumerate(exact_coef)
            )
            assert lhs == rhs
            assert np.array_equal(a[:, j], [float(c) for c in exact_coef])


def test_elevate_bezier_matches_exact_polynomial():
    """A cubic Bezier with rational points, elevated by 2, against exact collocation."""
    pts = [F(1), F(-2), F(5, 2), F(3)]
    knots3 = [F(0)] * 4 + [F(1)] * 4
    knots5 = [F(0)] * 6 + [F(1)] * 6
    exact = interpolate(knots5, 5, lambda u: spline(knots3, 3, pts, u))
    q, h = degree.elevate_bezier(3, np.array([[float(v)] for v in pts]), 2)
    assert q == 5
    np.testing.assert_allclose(h[:, 0], [float(v) for v in exact], rtol=0, atol=1e-15)


def test_elevate_bezier_axis_and_geomdl():
    geomdl_helpers = pytest.importorskip("geomdl.helpers")
    rng = np.random.default_rng(3)
    pts = rng.normal(size=(4, 3))
    ref = np.array(geomdl_helpers.degree_elevation(3, pts.tolist(), num=2))
    q, h = degree.elevate_bezier(3, pts, 2)
    np.testing.assert_allclose(h, ref, rtol=0, atol=1e-14)
    # along axis 1 of a (2, 4, 3) grid: both rows elevated
    grid = np.stack([pts, 2 * pts])
    _, hg = degree.elevate_bezier(3, grid, 2, axis=1)
    assert hg.shape == (2, 6, 3)
    np.testing.assert_allclose(hg[1], 2 * ref, rtol=0, atol=1e-14)
    with pytest.raises(ShapeError, match="degree \\+ 1 = 4"):
        degree.elevate_bezier(3, pts[:3], 1)


# -- B-splines: exact rationals and peers -----------------------------------------------


def test_elevate_degree_exact_rationals():
    """Dyadic knots and integer coefficients: the elevated coefficients are exact."""
    knots = [0, 0, 0, 0, F(1, 4), F(1, 2), F(1, 2), F(3, 4), 1, 1, 1, 1]
    coefs = [F(v) for v in (3, -1, 4, 1, -5, 9, 2, -6)]
    p, t = 3, 2
    q, k2, h2 = degree.elevate_degree(p, np.array(knots, float), np.array(coefs, float), t)
    expected_knots = [0] * 6 + [F(1, 4)] * 3 + [F(1, 2)] * 4 + [F(3, 4)] * 3 + [1] * 6
    assert q == 5 and k2.tolist() == [float(v) for v in expected_knots]
    ek = [F(v) for v in expected_knots]
    exact = interpolate(ek, q, lambda u: spline([F(v) for v in knots], p, coefs, u))
    np.testing.assert_allclose(h2, [float(v) for v in exact], rtol=0, atol=1e-13)


@pytest.mark.parametrize("t", [1, 2, 3])
def test_matches_splipy_raise_order(t):
    splipy = pytest.importorskip("splipy")
    rng = np.random.default_rng(t)
    p = 3
    knots = np.array([0, 0, 0, 0, 0.2, 0.5, 0.5, 0.7, 0.7, 0.7, 1, 1, 1, 1])
    cp = rng.normal(size=(knots.size - p - 1, 2))
    ref = splipy.Curve(splipy.BSplineBasis(order=p + 1, knots=knots), cp.copy())
    ref.raise_order(t)
    q, k2, h2 = degree.elevate_degree(p, knots, cp, t)
    assert q == ref.order(0) - 1
    np.testing.assert_array_equal(k2, ref.bases[0].knots)
    np.testing.assert_allclose(h2, ref.controlpoints, rtol=0, atol=1e-12)


def test_matches_opencascade_rational():
    geom = pytest.importorskip("OCP.Geom")
    coll = pytest.importorskip("OCP.OCP.collections")
    gp = pytest.importorskip("OCP.gp")
    rng = np.random.default_rng(11)
    p, n = 3, 14
    vals = np.array([0.0, 0.1, 0.25, 0.4, 0.55, 0.6, 0.8, 0.9, 1.0])
    mult = [p + 1, 1, 2, 1, 3, 1, 1, 1, p + 1]
    knots = np.repeat(vals, mult)
    assert knots.size == n + p + 1
    cp = rng.normal(size=(n, 3))
    w = rng.uniform(0.5, 2.0, n)
    poles = coll.Array1_gp_Pnt(1, n)
    ws = coll.Array1_double(1, n)
    for i in range(n):
        poles.SetValue(i + 1, gp.gp_Pnt(*cp[i]))
        ws.SetValue(i + 1, float(w[i]))
    ks = coll.Array1_double(1, vals.size)
    ms = coll.Array1_int(1, vals.size)
    for i, (v, m) in enumerate(zip(vals, mult, strict=True)):
        ks.SetValue(i + 1, float(v))
        ms.SetValue(i + 1, m)
    occ = geom.Geom_BSplineCurve(poles, ws, ks, ms, p)
    occ.IncreaseDegree(p + 2)
    c2 = Curve(p, knots, cp, w).elevate_degree(2)
    assert c2.n_ctrl == occ.NbPoles()
    occ_pts = np.array(
        [[occ.Pole(i).X(), occ.Pole(i).Y(), occ.Pole(i).Z()] for i in range(1, occ.NbPoles() + 1)]
    )
    occ_w = np.array([occ.Weight(i) for i in range(1, occ.NbPoles() + 1)])
    np.testing.assert_allclose(c2.control_points, occ_pts, rtol=0, atol=1e-12)
    # OpenCASCADE may rescale the weights: compare them up to a common factor
    np.testing.assert_allclose(c2.weights / c2.weights[0], occ_w / occ_w[0], rtol=1e-12)
    occ_mults = [occ.Multiplicity(i) for i in range(1, occ.NbKnots() + 1)]
    assert occ_mults == [m + 2 for m in mult]


# -- properties --------------------------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=50)
@given(c=curves(), t=st.integers(0, 3))
def test_elevation_keeps_curve(c, t):
    c2 = c.elevate_degree(t)
    assert c2.degree == c.degree + t
    assert c2.n_weight_columns == c.n_weight_columns
    before, after = counts(c.knots), counts(c2.knots)
    assert before.keys() == after.keys()
    assert all(after[v] == before[v] + t for v in before)
    n_int = len(before) - 2
    assert c2.n_ctrl == c.n_ctrl + t * (n_int + 1)
    h, h2 = np.asarray(c.homogeneous), np.asarray(c2.homogeneous)
    x1 = rational_points(c.knots, c.degree, h, c.dim, c.n_weight_columns, SAMPLES)
    x2 = rational_points(c2.knots, c2.degree, h2, c.dim, c.n_weight_columns, SAMPLES)
    assert np.abs(x1 - x2).max() <= 1e-12 * net_scale(c)
    # the public evaluator agrees as well
    assert np.abs(c.evaluate(SAMPLES) - c2.evaluate(SAMPLES)).max() <= 1e-12 * net_scale(c)


@settings(derandomize=True, deadline=None, max_examples=30)
@given(c=curves(max_degree=4), t=st.integers(1, 2))
def test_elevation_matrix_is_the_map(c, t):
    e = degree.elevation_matrix(c.degree, c.knots, t)
    _, _, h2 = degree.elevate_degree(c.degree, c.knots, np.asarray(c.homogeneous), t)
    assert e.shape == (h2.shape[0], c.n_ctrl)
    np.testing.assert_allclose(e @ np.asarray(c.homogeneous), h2, rtol=0, atol=1e-13)
    # partition of unity: the constant 1 stays the constant 1
    np.testing.assert_allclose(e.sum(axis=1), 1.0, rtol=0, atol=1e-13)
    # locality: at most degree + 1 old coefficients per new one
    assert np.diff(e.indptr).max() <= c.degree + 1


@settings(derandomize=True, deadline=None, max_examples=30)
@given(
    p=st.integers(1, 4),
    q=st.integers(1, 3),
    t_u=st.integers(0, 2),
    t_v=st.integers(0, 2),
    kind=st.sampled_from([0, 1, 3]),
    seed=st.integers(0, 2**32 - 1),
)
def test_elevation_keeps_surface(p, q, t_u, t_v, kind, seed):
    rng = np.random.default_rng(seed)
    ku = np.array([0.0] * (p + 1) + [0.3] * p + [0.6] + [1.0] * (p + 1))
    kv = np.array([0.0] * (q + 1) + [0.5] * 2 + [1.0] * (q + 1))
    nu, nv = ku.size - p - 1, kv.size - q - 1
    cp = rng.normal(size=(nu, nv, 3))
    w = {0: None, 1: rng.uniform(0.5, 2, (nu, nv)), 3: rng.uniform(0.5, 2, (nu, nv, 3))}[kind]
    s = Surface((p, q), (ku, kv), cp, w)
    s2 = s.elevate_degree(times_u=t_u, times_v=t_v)
    assert s2.degrees == (p + t_u, q + t_v)
    uu = np.linspace(0, 1, 13)
    vv = np.linspace(0, 1, 11)
    # independent tensor-product evaluation of the elevated surface
    h2 = np.asarray(s2.homogeneous)
    bu = basis_table(s2.knots[0], s2.degrees[0], uu)
    bv = basis_table(s2.knots[1], s2.degrees[1], vv)
    hh = np.einsum("ai,bj,ijc->abc", bu, bv, h2)
    pts2 = hh if kind == 0 else hh[..., :3] / hh[..., 3:]
    pts = np.stack([s.evaluate(np.full(vv.size, x), vv) for x in uu])
    assert np.abs(pts - pts2).max() <= 1e-12 * max(1.0, np.abs(cp).max())


# -- special knot vectors ----------------------------------------------------------


@pytest.mark.parametrize(
    ("p", "knots"),
    [
        (3, np.arange(8.0)),  # uniform unclamped (periodic-style)
        (2, np.array([0, 0, 0, 1, 2, 3, 4, 5.0])),  # clamped left, unclamped right
        (3, np.array([-0.5, -0.2, 0, 0, 0.4, 0.4, 1, 1.3, 1.5, 2.0])),
        (1, np.array([0.0, 1, 2, 3, 4])),
        (2, np.array([0.0, 1, 2, 2, 3, 4, 5])),  # repeated knot at the domain start
        (2, np.array([0.0, 1, 1, 1, 2, 3, 3, 3, 4])),  # ... and at both ends
    ],
)
@pytest.mark.parametrize("t", [1, 2])
def test_unclamped_knot_vectors(p, knots, t):
    rng = np.random.default_rng(5)
    n = knots.size - p - 1
    c = Curve(p, knots, rng.normal(size=(n, 2)), rng.uniform(0.5, 2, n))
    c2 = c.elevate_degree(t)
    assert c2.domain == c.domain
    a, b = c.domain
    x = np.linspace(a, b, 41)
    pts = rational_points(c.knots, c.degree, np.asarray(c.homogeneous), 2, 1, x)
    pts2 = rational_points(c2.knots, c2.degree, np.asarray(c2.homogeneous), 2, 1, x)
    assert np.abs(pts - pts2).max() <= 1e-12 * net_scale(c)
    # interior knots (inside the domain) gain t copies each
    inner = counts(np.asarray(c.knots)[(c.knots > a) & (c.knots < b)])
    inner2 = counts(np.asarray(c2.knots)[(c2.knots > a) & (c2.knots < b)])
    assert inner2 == {v: m + t for v, m in inner.items()}


def test_degree_zero_and_discontinuous():
    c = Curve(0, [0, 0.25, 0.5, 1], [[1.0], [2.0], [-1.0]])
    c2 = c.elevate_degree(2)
    assert c2.degree == 2 and c2.knots.tolist() == [0] * 3 + [0.25] * 3 + [0.5] * 3 + [1] * 3
    assert c2.control_points.ravel().tolist() == [1, 1, 1, 2, 2, 2, -1, -1, -1]
    # a knot of multiplicity degree + 1 stays a discontinuity of the elevated curve
    d = Curve(2, [0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1], np.arange(12.0).reshape(6, 2))
    d2 = d.elevate_degree(1)
    assert counts(d2.knots)[0.5] == 4
    x = np.array([0.0, 0.2, 0.49, 0.5, 0.51, 1.0])
    ref = rational_points(d.knots, 2, np.asarray(d.homogeneous), 2, 0, x)
    np.testing.assert_allclose(d2.evaluate(x), ref, rtol=0, atol=1e-13)


def test_times_zero_and_errors():
    c = Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 2], [2, 1], [3, 3]], [1, 2, 1, 1])
    assert c.elevate_degree(0).allclose(c, atol=0)
    p, k, h = degree.elevate_degree(2, c.knots, np.asarray(c.homogeneous), 0)
    assert p == 2 and np.array_equal(k, c.knots) and np.array_equal(h, c.homogeneous)
    with pytest.raises(ParameterError, match="times must be >= 0: got -1"):
        c.elevate_degree(-1)
    with pytest.raises(DegreeError, match="integer"):
        degree.elevate_degree(2, c.knots, np.asarray(c.homogeneous), 1.5)
