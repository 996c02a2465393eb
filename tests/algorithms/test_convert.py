"""GNURBS -> equivalent NURBS (Taheri et al. Theorem, eq. 13-26), checked independently."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from exact import F, interpolate, spline
from gnurbs import Curve, Surface
from gnurbs.algorithms.convert import bezier_gnurbs_to_nurbs, gnurbs_to_nurbs, weight_groups


def _knots(rng, p, n_inner, max_mult):
    inner = np.sort(rng.uniform(0.05, 0.95, n_inner))
    mults = rng.integers(1, max_mult + 1, n_inner)
    return np.concatenate([np.zeros(p + 1), np.repeat(inner, mults), np.ones(p + 1)])


def _gnurbs_eval(p, knots, cp, w, u):
    """Independent GNURBS evaluation, coordinate by coordinate as classic NURBS (eq. 8-9)."""
    from scipy.interpolate import BSpline

    out = []
    for d in range(cp.shape[1]):
        num = BSpline(knots, cp[:, d] * w[:, d], p)(u)
        den = BSpline(knots, w[:, d], p)(u)
        out.append(num / den)
    return np.stack(out, axis=-1)


def _weights(rng, n, dim, pattern):
    cols = {}
    w = np.empty((n, dim))
    for d, g in enumerate(pattern):
        if g not in cols:
            cols[g] = rng.uniform(0.2, 5, n)
        w[:, d] = cols[g]
    return w


@settings(derandomize=True, deadline=None, max_examples=60)
@given(
    p=st.integers(1, 5),
    dim=st.integers(2, 4),
    n_inner=st.integers(0, 4),
    seed=st.integers(0, 2**32 - 1),
    data=st.data(),
)
def test_to_nurbs_evaluates_to_the_gnurbs(p, dim, n_inner, seed, data):
    rng = np.random.default_rng(seed)
    pattern = data.draw(st.lists(st.integers(0, dim - 1), min_size=dim, max_size=dim))
    knots = _knots(rng, p, n_inner, p)
    n = knots.size - p - 1
    cp = rng.uniform(-3, 3, (n, dim))
    w = _weights(rng, n, dim, pattern)
    k = len(set(pattern))
    (deg,), (kn,), cp2, w2 = gnurbs_to_nurbs((p,), (knots,), cp, w)
    assert deg == k * p
    assert np.all(w2 > 0)
    u = np.concatenate([rng.uniform(0, 1, 300), knots[p:-p]])
    got = Curve(deg, kn, cp2, w2).evaluate(u)
    ref = _gnurbs_eval(p, knots, cp, w, np.minimum(u, np.nextafter(1, 0)))
    assert np.abs(got - ref).max() <= 1e-12 * max(1.0, np.abs(cp).max())


def test_degrees_of_the_theorem():
    rng = np.random.default_rng(1)
    knots = _knots(rng, 2, 2, 1)
    n = knots.size - 3
    cp = rng.normal(size=(n, 3))
    full = rng.uniform(0.5, 2, (n, 3))
    partial = full.copy()
    partial[:, 1] = partial[:, 0]
    same = np.repeat(full[:, :1], 3, axis=1)
    assert gnurbs_to_nurbs((2,), (knots,), cp[:, :2], full[:, :2])[0] == (4,)  # 2p in 2-D
    assert gnurbs_to_nurbs((2,), (knots,), cp, partial)[0] == (4,)  # 2p, partial decoupling
    assert gnurbs_to_nurbs((2,), (knots,), cp, full)[0] == (6,)  # 3p, full decoupling
    assert gnurbs_to_nurbs((2,), (knots,), cp, same)[0] == (2,)  # NURBS inclusion
    assert weight_groups(partial) == [[0, 1], [2]]


def test_fig4_weights_exact():
    """Fig. 4: knots {0,0,0,.5,1,1,1}, w^x = {1, 2.5, 1.5, 3}, w^y = {1, 1, 2.5, 2}.

    The quartic weights are the B-spline coefficients of W^x * W^y, computed here
    exactly by Fraction collocation: (1, 7/4, 55/24, 51/16, 61/16, 97/24, 21/4, 6).
    The caption prints {1.00, 1.75, 2.30, 3.19, 3.81, 4.04, 5.25, 6.00}; the third
    value 55/24 = 2.2917 rounds to 2.29, not 2.30 (a misprint), the rest agree.
    """
    u_exact = [F(0)] * 3 + [F(1, 2)] + [F(1)] * 3
    wx = [F(1), F(5, 2), F(3, 2), F(3)]
    wy = [F(1), F(1), F(5, 2), F(2)]
    t_exact = [F(0)] * 5 + [F(1, 2)] * 3 + [F(1)] * 5
    exact = interpolate(t_exact, 4, lambda u: spline(u_exact, 2, wx, u) * spline(u_exact, 2, wy, u))
    knots = np.array([0, 0, 0, 0.5, 1, 1, 1.0])
    cp = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, -1.0], [3.0, 1.0]])
    w = np.stack([np.array(wx, float), np.array(wy, float)], axis=1)
    (deg,), (kn,), _, w2 = gnurbs_to_nurbs((2,), (knots,), cp, w)
    assert deg == 4
    np.testing.assert_array_equal(kn, np.array(t_exact, float))
    np.testing.assert_allclose(w2, [float(x) for x in exact], rtol=1e-15, atol=1e-15)
    caption = np.array([1.00, 1.75, 2.30, 3.19, 3.81, 4.04, 5.25, 6.00])
    close = np.abs(np.round(w2, 2) - caption) < 1e-9
    assert close.tolist() == [True, True, False, True, True, True, True, True]


def test_closed_form_bezier_agrees_with_general_route():
    rng = np.random.default_rng(7)
    for p in range(1, 6):
        for pattern in ([0, 1], [0, 0, 1], [0, 1, 2], [0, 1, 0, 2]):
            dim = len(pattern)
            cp = rng.normal(size=(p + 1, dim))
            w = _weights(rng, p + 1, dim, pattern)
            deg, cp1, w1 = bezier_gnurbs_to_nurbs(cp, w)
            knots = np.concatenate([np.zeros(p + 1), np.ones(p + 1)])
            (deg2,), _, cp2, w2 = gnurbs_to_nurbs((p,), (knots,), cp, w)
            assert deg == deg2 == len(set(pattern)) * p
            np.testing.assert_allclose(w1, w2, rtol=1e-14)
            np.testing.assert_allclose(cp1, cp2, rtol=0, atol=1e-13)


def test_converted_nurbs_has_the_convex_hull_property():
    """Every point of a span is a convex combination of that span's control points (LP check)."""
    from scipy.optimize import linprog

    rng = np.random.default_rng(11)
    knots = np.array([0, 0, 0, 0, 1 / 3, 2 / 3, 1, 1, 1, 1.0])
    cp = np.array([[0, 0], [1, 2], [2, -1], [3, 2], [4, 0], [5, 1.0]])
    w = np.ones((6, 2))
    w[1, 0] = 5.0  # Fig. 1(b): w^x = {1, 5, 1, 1, 1, 1}, w^y = 1
    (deg,), (kn,), cp2, w2 = gnurbs_to_nurbs((3,), (knots,), cp, w)
    c = Curve(deg, kn, cp2, w2)
    from gnurbs.knots import find_span

    for u in rng.uniform(0, 1, 40):
        x = c.evaluate([u])[0]
        s = int(find_span(np.asarray(kn), deg, np.array([u]))[0])
        pts = cp2[s - deg : s + 1]
        res = linprog(
            np.zeros(len(pts)),
            A_eq=np.vstack([pts.T, np.ones(len(pts))]),
            b_eq=np.append(x, 1.0),
            bounds=[(0, None)] * len(pts),
        )
        assert res.status == 0


@settings(derandomize=True, deadline=None, max_examples=20)
@given(p=st.integers(1, 3), q=st.integers(1, 3), seed=st.integers(0, 2**32 - 1))
def test_surface_to_nurbs(p, q, seed):
    rng = np.random.default_rng(seed)
    ku = _knots(rng, p, 1, p)
    kv = _knots(rng, q, 1, q)
    n_u, n_v = ku.size - p - 1, kv.size - q - 1
    cp = rng.normal(size=(n_u, n_v, 3))
    w = rng.uniform(0.3, 3, (n_u, n_v, 3))
    w[..., 1] = w[..., 0]  # partial decoupling: shared in-plane weights
    degs, kn, cp2, w2 = gnurbs_to_nurbs((p, q), (ku, kv), cp, w)
    assert degs == (2 * p, 2 * q)
    s = Surface((p, q), (ku, kv), cp, w)
    s2 = Surface(degs, kn, cp2, w2)
    u, v = rng.uniform(0, 1, 100), rng.uniform(0, 1, 100)
    ref = s.evaluate(u, v)
    assert np.abs(s2.evaluate(u, v) - ref).max() <= 1e-12 * max(1.0, np.abs(cp).max())


def test_nurbs_input_is_returned_as_is():
    knots = np.array([0, 0, 1, 1.0])
    cp = np.array([[0, 0], [1, 1.0]])
    w = np.array([[1, 1], [2, 2.0]])
    degs, _, cp2, w2 = gnurbs_to_nurbs((1,), (knots,), cp, w)
    assert degs == (1,)
    np.testing.assert_array_equal(w2, [1, 2])


@pytest.mark.parametrize("dim", [2, 3])
def test_gnurbs_evaluation_uses_one_kernel(dim):
    """GNURBS evaluation equals the coordinate-wise NURBS evaluation (eq. 8-9)."""
    rng = np.random.default_rng(dim)
    knots = _knots(rng, 3, 3, 2)
    n = knots.size - 4
    cp = rng.normal(size=(n, dim))
    w = rng.uniform(0.2, 5, (n, dim))
    u = rng.uniform(0, 0.999, 200)
    got = Curve(3, knots, cp, w).evaluate(u)
    np.testing.assert_allclose(got, _gnurbs_eval(3, knots, cp, w, u), rtol=0, atol=1e-12)
