"""GNURBS (Taheri et al. Sec. 2-3): properties, transformations, generalized order elevation."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

import gnurbs
from exact import F, interpolate, spline
from gnurbs import Curve, OperationError, Surface
from gnurbs.domains import lift, lift_surface, quarter_circle
from gnurbs.operations import multiply
from gnurbs.properties import (
    as_nurbs,
    in_bounding_boxes,
    in_convex_hull,
    is_nurbs_inclusion,
    span_bounding_boxes,
    weight_support,
)

FIG1_KNOTS = [0, 0, 0, 0, 1 / 3, 2 / 3, 1, 1, 1, 1]
FIG1_CP = [[0, 0], [1, 3], [3, 4], [5, 3], [6, 0], [7, -1.0]]  # an arch, as in Fig. 1


def _coordinatewise(p, knots, cp, w, u):
    """Independent GNURBS evaluation: every coordinate a classic NURBS (eq. 8-9), by scipy."""
    u = np.minimum(u, np.nextafter(knots[-1], 0))
    return np.stack(
        [
            BSpline(knots, cp[:, d] * w[:, d], p)(u) / BSpline(knots, w[:, d], p)(u)
            for d in range(cp.shape[1])
        ],
        axis=-1,
    )


def _random_gnurbs(rng, p, dim, n_inner=3):
    inner = np.sort(rng.uniform(0.05, 0.95, n_inner))
    mults = rng.integers(1, p + 1, n_inner)
    knots = np.concatenate([np.zeros(p + 1), np.repeat(inner, mults), np.ones(p + 1)])
    n = knots.size - p - 1
    return Curve(p, knots, rng.uniform(-2, 2, (n, dim)), rng.uniform(0.2, 5, (n, dim)))


# -- 1. model and evaluation -------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=40)
@given(p=st.integers(1, 5), dim=st.integers(1, 4), seed=st.integers(0, 2**32 - 1))
def test_gnurbs_evaluation_and_derivatives(p, dim, seed):
    rng = np.random.default_rng(seed)
    c = _random_gnurbs(rng, p, dim)
    k, cp, w = np.asarray(c.knots), np.asarray(c.control_points), np.asarray(c.weights)
    u = rng.uniform(0, 1, 100)
    np.testing.assert_allclose(c.evaluate(u), _coordinatewise(p, k, cp, w, u), atol=1e-12)
    # derivatives by the quotient rule on scipy's numerator and denominator
    d = c.derivatives(u, 2)
    for j in range(dim):
        a = BSpline(k, cp[:, j] * w[:, j], p)
        b = BSpline(k, w[:, j], p)
        x = a(u) / b(u)
        dx = (a.derivative()(u) - x * b.derivative()(u)) / b(u) if p >= 1 else 0 * u
        scale = max(1.0, np.abs(dx).max())
        assert np.abs(d[1][:, j] - dx).max() <= 1e-10 * scale


def test_nurbs_inclusion_equal_columns_equal_nurbs():
    rng = np.random.default_rng(2)
    c = _random_gnurbs(rng, 3, 3)
    w1 = np.asarray(c.weights)[:, 0]
    g = Curve(c.degree, c.knots, c.control_points, np.repeat(w1[:, None], 3, axis=1))
    n = Curve(c.degree, c.knots, c.control_points, w1)
    u = rng.uniform(0, 1, 200)
    np.testing.assert_allclose(g.evaluate(u), n.evaluate(u), rtol=0, atol=1e-14)
    assert is_nurbs_inclusion(g) and not is_nurbs_inclusion(c)
    assert as_nurbs(g).weights.shape == (g.n_ctrl,)
    assert g.to_nurbs().degree == 3
    with pytest.raises(OperationError, match="decoupled"):
        as_nurbs(c)


def test_partial_decoupling_keeps_the_plane_curve():
    """eq. 20-21: changing w^z leaves x, y and their parameterization untouched."""
    base = quarter_circle(1.5, degree=3, n_spans=4)
    z = np.linspace(0, 1, base.n_ctrl)
    a = lift(base, z)
    b = lift(base, z, height_weights=np.linspace(0.3, 4, base.n_ctrl))
    u = np.linspace(0, 1, 301)
    np.testing.assert_allclose(a.evaluate(u)[:, :2], base.evaluate(u), rtol=0, atol=1e-15)
    np.testing.assert_allclose(b.evaluate(u)[:, :2], base.evaluate(u), rtol=0, atol=1e-15)
    assert np.abs(a.evaluate(u)[:, 2] - b.evaluate(u)[:, 2]).max() > 1e-3


# -- 2. exact operations on GNURBS, transformations ----------------------------


@settings(derandomize=True, deadline=None, max_examples=25)
@given(p=st.integers(1, 4), dim=st.integers(2, 3), seed=st.integers(0, 2**32 - 1))
def test_exact_operations_keep_gnurbs_geometry(p, dim, seed):
    rng = np.random.default_rng(seed)
    c = _random_gnurbs(rng, p, dim)
    u = rng.uniform(0, 1, 150)
    ref = _coordinatewise(
        p, np.asarray(c.knots), np.asarray(c.control_points), np.asarray(c.weights), u
    )
    tol = 1e-12 * max(1.0, float(np.abs(c.control_points).max()))
    x = float(rng.uniform(0.1, 0.9))
    for out in (
        c.insert_knot(x),
        c.refine(rng.uniform(0, 1, 5)),
        c.elevate_degree(2),
    ):
        assert out.is_gnurbs
        assert np.abs(out.evaluate(u) - ref).max() <= tol
    left, right = c.split(x)
    m = u <= x
    assert np.abs(left.evaluate(u[m]) - ref[m]).max(initial=0) <= tol
    assert np.abs(right.evaluate(u[~m]) - ref[~m]).max(initial=0) <= tol
    segs = c.to_bezier()
    assert all(s.is_gnurbs for s in segs)
    removed, n = c.insert_knot(x, 1).remove_knot(x, 1, tol=1e-9, return_count=True)
    assert n == 1
    np.testing.assert_allclose(removed.weights, c.weights, rtol=0, atol=1e-9)


def test_translation_and_axis_scaling_act_on_control_points():
    rng = np.random.default_rng(4)
    c = _random_gnurbs(rng, 3, 3)
    u = rng.uniform(0, 1, 100)
    x = c.evaluate(u)
    np.testing.assert_allclose(c.translate([1, -2, 3]).evaluate(u), x + [1, -2, 3], atol=1e-13)
    np.testing.assert_allclose(c.scale([2, 0.5, -1]).evaluate(u), x * [2, 0.5, -1], atol=1e-13)
    diag = np.diag([3.0, 1.0, 2.0])
    np.testing.assert_allclose(c.transform(diag).evaluate(u), x @ diag.T, atol=1e-13)


def test_rotation_of_a_gnurbs_goes_through_the_exact_nurbs():
    rng = np.random.default_rng(5)
    c = _random_gnurbs(rng, 2, 2)
    th = 0.7
    rot = np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
    r = c.transform(rot, [1.0, 2.0])
    assert not r.is_gnurbs and r.degree == 4
    u = rng.uniform(0, 1, 100)
    np.testing.assert_allclose(r.evaluate(u), c.evaluate(u) @ rot.T + [1, 2], atol=1e-12)
    # acting on the control points directly would be wrong: check that it differs
    naive = Curve(c.degree, c.knots, np.asarray(c.control_points) @ rot.T, c.weights)
    assert np.abs(naive.evaluate(u) - r.evaluate(u) + [1, 2]).max() > 1e-3


# -- 5. generalized order elevation --------------------------------------------


def _bezier_function(coefs):
    q = len(coefs) - 1
    return Curve(q, [0] * (q + 1) + [1] * (q + 1), np.asarray(coefs, float)[:, None])


@pytest.mark.parametrize("q", [1, 2, 3])
def test_generalized_elevation_keeps_curve_and_parameterization(q):
    arc = quarter_circle(1.0)
    rng = np.random.default_rng(q)
    f = _bezier_function(rng.uniform(0.5, 3, q + 1))
    e = arc.elevate_degree(q, multiplier=f)
    assert e.degree == 2 + q
    u = np.linspace(0, 1, 501)
    assert np.abs(e.evaluate(u) - arc.evaluate(u)).max() <= 1e-13
    # eq. 31: W_i = sum_j lambda_ij w^xy_j w^z_{i-j}, computed here in exact rationals
    wxy = [F(1), F(0), F(1)]  # placeholder for the exact middle weight below
    s2 = 2**-0.5
    wz = [F(x) for x in np.asarray(f.control_points)[:, 0]]
    from math import comb

    wxy = [1.0, s2, 1.0]
    expect = [
        sum(
            comb(2, j) * comb(q, i - j) / comb(2 + q, i) * wxy[j] * float(wz[i - j])
            for j in range(max(0, i - q), min(2, i) + 1)
        )
        for i in range(q + 3)
    ]
    np.testing.assert_allclose(e.weights, expect, rtol=1e-15)


def test_generalized_elevation_with_unit_multiplier_is_classic_elevation():
    rng = np.random.default_rng(9)
    c = Curve(
        3, [0, 0, 0, 0, 0.4, 0.4, 0.7, 1, 1, 1, 1], rng.normal(size=(7, 2)), rng.uniform(0.3, 3, 7)
    )
    for q in (1, 2, 3):
        one = Curve(q, [0] * (q + 1) + [1] * (q + 1), np.ones((q + 1, 1)))
        a = c.elevate_degree(q, multiplier=one)
        b = c.elevate_degree(q)
        np.testing.assert_array_equal(a.knots, b.knots)
        np.testing.assert_allclose(a.control_points, b.control_points, rtol=0, atol=1e-13)
        np.testing.assert_allclose(a.weights, b.weights, rtol=0, atol=1e-13)


def test_generalized_elevation_of_a_nurbs_is_the_product_spline():
    """For NURBS the new weights are the B-spline product w(xi) * f(xi) (exact rationals)."""
    knots = [F(0)] * 3 + [F(1, 2)] + [F(1)] * 3
    w = [F(1), F(1, 2), F(3, 2), F(1)]
    fk = [F(0)] * 3 + [F(1, 2)] * 2 + [F(1)] * 3  # f of degree 2 on the curve's breakpoints
    fc = [F(1), F(2), F(3, 2), F(1, 2), F(1)]
    c = Curve(2, np.array(knots, float), [[0, 0], [1, 1], [2, 0], [3, 1.0]], np.array(w, float))
    f = Curve(2, np.array(fk, float), np.array(fc, float)[:, None])
    e = c.elevate_degree(2, multiplier=f)
    kh = [F(x).limit_denominator(100) for x in np.asarray(e.knots)]
    exact = interpolate(kh, 4, lambda u: spline(knots, 2, w, u) * spline(fk, 2, fc, u))
    np.testing.assert_allclose(e.weights, [float(x) for x in exact], rtol=1e-14)
    u = np.linspace(0, 1, 201)
    assert np.abs(e.evaluate(u) - c.evaluate(u)).max() <= 1e-13


def test_added_coordinate_is_isoparametric():
    """eq. 33: after elevation a height added with the new weights uses R_{i,p+q}."""
    arc = quarter_circle(1.0)
    e = arc.elevate_degree(2, multiplier=_bezier_function([1, 2.5, 1]))
    z = np.array([0, 0.2, 0.5, 0.7, 1.0])
    h = e.add_coordinate(z)
    u = np.linspace(0, 1, 101)
    np.testing.assert_allclose(h.evaluate(u)[:, :2], arc.evaluate(u), atol=1e-13)
    rb = BSpline(np.asarray(e.knots), np.eye(5) * np.asarray(e.weights), 4)(u)
    rb = rb / rb.sum(axis=1, keepdims=True)
    np.testing.assert_allclose(h.evaluate(u)[:, 2], rb @ z, atol=1e-14)


def test_generalized_elevation_of_surfaces_in_either_direction():
    s = gnurbs.sphere([0, 0, 0], 1.0)
    u, v = np.linspace(0.01, 0.99, 23), np.linspace(0, 1, 19)
    ref = s.evaluate_grid(u, v)
    fu = _bezier_function([1, 3, 0.5])
    fv = Curve(1, [0, 0, 0.5, 1, 1], [[1.0], [2.0], [0.7]])
    a = s.elevate_degree(2, multiplier_u=fu)
    b = s.elevate_degree(times_v=1, multiplier_v=fv)
    assert a.degrees == (4, 2) and b.degrees == (2, 3)
    assert np.abs(a.evaluate_grid(u, v) - ref).max() <= 1e-13
    assert np.abs(b.evaluate_grid(u, v) - ref).max() <= 1e-13


def test_multiplier_validation():
    arc = quarter_circle(1.0)
    with pytest.raises(OperationError, match="degree must equal times"):
        arc.elevate_degree(2, multiplier=_bezier_function([1, 1]))
    with pytest.raises(gnurbs.WeightError, match="positive"):
        arc.elevate_degree(1, multiplier=_bezier_function([1, -1]))
    with pytest.raises(OperationError, match="scalar"):
        arc.elevate_degree(1, multiplier=arc)


# -- 6. properties --------------------------------------------------------------


def test_fig1_gnurbs_span_leaves_the_convex_hull_but_not_the_box():
    w = np.ones((6, 2))
    w[1, 0] = 5.0  # w^x = {1, 5, 1, 1, 1, 1}, w^y = 1 (Fig. 1b)
    g = Curve(3, FIG1_KNOTS, FIG1_CP, w)
    n = Curve(3, FIG1_KNOTS, FIG1_CP, w[:, 0])  # Fig. 1a NURBS with w = {1, 5, 1, 1, 1, 1}
    u = np.linspace(1 / 3, 2 / 3, 41)[:-1]
    assert in_bounding_boxes(g, u).all()
    assert in_convex_hull(n, u).all()
    assert not in_convex_hull(g, u).all()
    spans, boxes = span_bounding_boxes(g)
    assert spans.shape == (3, 2) and boxes.shape == (3, 2, 2)


@settings(derandomize=True, deadline=None, max_examples=30)
@given(p=st.integers(1, 5), dim=st.integers(2, 4), seed=st.integers(0, 2**32 - 1))
def test_bounding_box_property_random(p, dim, seed):
    rng = np.random.default_rng(seed)
    c = _random_gnurbs(rng, p, dim)
    assert in_bounding_boxes(c, rng.uniform(0, 1, 300)).all()


def test_local_modification_moves_one_coordinate_on_the_support():
    rng = np.random.default_rng(8)
    c = _random_gnurbs(rng, 3, 3, n_inner=5)
    i, d = 4, 1
    w = np.array(c.weights)
    w[i, d] *= 3.0
    c2 = Curve(c.degree, c.knots, c.control_points, w)
    a, b = weight_support(c, i)
    u = np.linspace(0, 1, 1001)
    diff = c2.evaluate(u) - c.evaluate(u)
    others = [j for j in range(3) if j != d]
    assert np.abs(diff[:, others]).max() == 0.0  # moves along axis d only
    outside = (u <= a) | (u >= b)
    assert np.abs(diff[outside]).max() <= 1e-15
    assert np.abs(diff[~outside, d]).max() > 1e-6
    # increasing w_i^d pulls coordinate d toward P_i^d
    pd = np.asarray(c.control_points)[i, d]
    inside = ~outside
    moved = np.abs(c2.evaluate(u)[inside, d] - pd) <= np.abs(c.evaluate(u)[inside, d] - pd) + 1e-15
    assert moved.all()


# -- 3/4. public multiply and to_nurbs -----------------------------------------


def test_public_multiply_curves_and_surfaces():
    f = Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[1.0], [2.0], [-1.0], [3.0]])
    g = Curve(3, [0, 0, 0, 0, 0.25, 1, 1, 1, 1], [[1.0], [0.0], [2.0], [1.0], [-1.0]])
    h = multiply(f, g)
    u = np.linspace(0, 1, 301)
    assert h.degree == 5
    assert np.abs(h.evaluate(u) - f.evaluate(u) * g.evaluate(u)).max() <= 1e-13 * 10
    fs = Surface((1, 2), ([0, 0, 1, 1], [0, 0, 0, 1, 1, 1]), np.arange(6.0).reshape(2, 3, 1))
    gs = Surface((2, 1), ([0, 0, 0, 1, 1, 1], [0, 0, 1, 1]), np.ones((3, 2, 1)) * 2)
    hs = multiply(fs, gs)
    assert hs.degrees == (3, 3)
    uu = np.linspace(0, 1, 11)
    np.testing.assert_allclose(
        hs.evaluate_grid(uu, uu), fs.evaluate_grid(uu, uu) * gs.evaluate_grid(uu, uu), atol=1e-13
    )
    with pytest.raises(OperationError, match="scalar"):
        multiply(quarter_circle(), quarter_circle())


def test_surface_to_nurbs_via_lift():
    base = gnurbs.Surface(
        (2, 2),
        ([0, 0, 0, 1, 1, 1], [0, 0, 0, 1, 1, 1]),
        np.random.default_rng(1).normal(size=(3, 3, 2)),
        np.random.default_rng(2).uniform(0.5, 2, (3, 3)),
    )
    g = lift_surface(
        base, np.arange(9.0).reshape(3, 3), height_weights=np.linspace(1, 3, 9).reshape(3, 3)
    )
    n = g.to_nurbs()
    assert n.degrees == (4, 4) and not n.is_gnurbs
    u = np.linspace(0, 1, 13)
    np.testing.assert_allclose(n.evaluate_grid(u, u), g.evaluate_grid(u, u), atol=1e-12)


# -- 7. domains -----------------------------------------------------------------


@pytest.mark.parametrize("degree,n_spans", [(2, 1), (3, 4), (5, 16), (4, 7)])
def test_quarter_circle_any_degree_and_spans_same_parameterization(degree, n_spans):
    c = quarter_circle(2.0, degree=degree, n_spans=n_spans)
    assert c.degree == degree and c.n_ctrl == degree + n_spans
    u = np.linspace(0, 1, 257)
    x = c.evaluate(u)
    assert np.abs(np.linalg.norm(x, axis=1) - 2.0).max() <= 1e-14 * 2
    # closed form of the quadratic rational arc: C(t) = ((1-t)^2 r + 2 t(1-t) s r, ...)/den
    s = 2**-0.5
    den = (1 - u) ** 2 + 2 * s * u * (1 - u) + u**2
    ref = np.stack(
        [((1 - u) ** 2 + 2 * s * u * (1 - u)) * 2.0, (2 * s * u * (1 - u) + u**2) * 2.0], 1
    )
    np.testing.assert_allclose(x, ref / den[:, None], rtol=0, atol=1e-14)
    np.testing.assert_allclose(np.unique(c.knots), np.linspace(0, 1, n_spans + 1), atol=1e-15)
