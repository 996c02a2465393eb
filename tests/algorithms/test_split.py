"""Splitting and reversal: exact, checked by independent evaluation.

Pieces are evaluated with SciPy's design matrix and, in exact rational
arithmetic, with a naive Cox-de Boor recursion; de Casteljau subdivision
gives a closed form for a Bezier curve.
"""

from __future__ import annotations

from fractions import Fraction as F

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import algorithms_common as common
from algorithms_common import design_matrix, project, tol
from gnurbs import Curve, Surface
from gnurbs._errors import ParameterError
from gnurbs.algorithms import split as split_mod


def random_knots(rng, p, *, clamped, n_distinct, max_mult=None):
    return common.random_knots(
        rng, p, clamped=clamped, n_distinct=n_distinct, discontinuous=False, max_mult=max_mult
    )


def random_curve(seed, p, dim, kind, clamped):
    return common.random_curve(seed, p, dim, kind, clamped, discontinuous=False)


# -- independent references ---------------------------------------------------------


def cox_de_boor(knots, p, i, u, n_ctrl):
    """``N[i, p](u)`` by the recursive definition (P&T eq. 2.5), right end closed."""
    if p == 0:
        if u == knots[n_ctrl]:
            return 1 if i == max(j for j in range(n_ctrl) if knots[j] < knots[j + 1]) else 0
        return 1 if knots[i] <= u < knots[i + 1] else 0
    out = 0
    if knots[i + p] != knots[i]:
        out += (u - knots[i]) / (knots[i + p] - knots[i]) * cox_de_boor(knots, p - 1, i, u, n_ctrl)
    if knots[i + p + 1] != knots[i + 1]:
        d = knots[i + p + 1] - knots[i + 1]
        out += (knots[i + p + 1] - u) / d * cox_de_boor(knots, p - 1, i + 1, u, n_ctrl)
    return out


def naive_homogeneous(knots, p, h, u):
    n_ctrl = len(h)
    return [sum(cox_de_boor(knots, p, i, x, n_ctrl) * h[i] for i in range(n_ctrl)) for x in u]


def points(a, b, rng, n=10):
    return np.sort(np.concatenate([[a, b], rng.uniform(a, b, n)]))


def cut_point(rng, c):
    """A parameter strictly inside the domain, half the time an interior knot."""
    a, b = c.domain
    k = np.asarray(c.knots)
    inner = np.unique(k[(k > a) & (k < b)])
    if inner.size and rng.uniform() < 0.5:
        return float(rng.choice(inner))
    return float(rng.uniform(a, b))


curves = st.tuples(
    st.integers(0, 2**32 - 1),
    st.integers(1, 5),
    st.integers(1, 4),
    st.sampled_from(["bspline", "nurbs", "gnurbs"]),
    st.booleans(),
)

# -- split --------------------------------------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=50)
@given(curves)
def test_split_pieces_trace_the_curve(args):
    seed, p, dim, kind, clamped = args
    c, rng = random_curve(seed, p, dim, kind, clamped)
    a, b = c.domain
    u = cut_point(rng, c)
    k0, h0 = np.asarray(c.knots), np.asarray(c.homogeneous)
    (k1, h1), (k2, h2) = split_mod.split(p, k0, h0, u)
    # clamped at the cut, the outer ends keep their knots
    np.testing.assert_array_equal(k1, np.concatenate([k0[k0 < u], [u] * (p + 1)]))
    np.testing.assert_array_equal(k2, np.concatenate([[u] * (p + 1), k0[k0 > u]]))
    assert h1.shape[0] == k1.size - p - 1 and h2.shape[0] == k2.size - p - 1
    np.testing.assert_allclose(h1[-1], h2[0], rtol=0, atol=1e-14 * np.abs(h0).max())
    atol = tol(c.control_points)
    for kk, hh, (lo, hi) in ((k1, h1, (a, u)), (k2, h2, (u, b))):
        t = points(lo, hi, rng)
        got = project(design_matrix(t, kk, p) @ hh, dim)
        np.testing.assert_allclose(got, c.evaluate(t), rtol=0, atol=atol)
    # through the public method
    c1, c2 = c.split(u)
    assert c1.domain == (a, u) and c2.domain == (u, b)
    assert c1.n_weight_columns == c2.n_weight_columns == c.n_weight_columns
    for piece in (c1, c2):
        t = points(*piece.domain, rng)
        np.testing.assert_allclose(piece.evaluate(t), c.evaluate(t), rtol=0, atol=atol)


def test_split_cubic_bezier_is_de_casteljau():
    rng = np.random.default_rng(4)
    pts = rng.normal(size=(4, 3))
    t = 0.6
    (k1, h1), (k2, h2) = split_mod.split(3, np.array([0, 0, 0, 0, 1, 1, 1, 1.0]), pts, t)
    lerp = lambda x, y: (1 - t) * x + t * y  # noqa: E731
    b1 = [lerp(pts[i], pts[i + 1]) for i in range(3)]
    b2 = [lerp(b1[0], b1[1]), lerp(b1[1], b1[2])]
    b3 = lerp(b2[0], b2[1])
    np.testing.assert_allclose(h1, [pts[0], b1[0], b2[0], b3], rtol=0, atol=1e-15)
    np.testing.assert_allclose(h2, [b3, b2[1], b1[2], pts[3]], rtol=0, atol=1e-15)
    assert k1.tolist() == [0] * 4 + [t] * 4 and k2.tolist() == [t] * 4 + [1] * 4


def test_split_at_a_discontinuity_and_degree_zero():
    # degree 1 with a knot of multiplicity 2: the polyline jumps at 0.5; no point is shared
    pts = np.array([[0.0], [1.0], [5.0], [6.0]])
    (k1, h1), (k2, h2) = split_mod.split(1, np.array([0, 0, 0.5, 0.5, 1, 1.0]), pts, 0.5)
    assert k1.tolist() == [0, 0, 0.5, 0.5] and h1[:, 0].tolist() == [0.0, 1.0]
    assert k2.tolist() == [0.5, 0.5, 1, 1] and h2[:, 0].tolist() == [5.0, 6.0]
    # degree 0: a step function, cut inside a step and at a jump
    (k1, h1), (k2, h2) = split_mod.split(0, np.array([0, 0.5, 1.0]), np.array([[1.0], [2.0]]), 0.25)
    assert (k1.tolist(), h1[:, 0].tolist()) == ([0, 0.25], [1.0])
    assert (k2.tolist(), h2[:, 0].tolist()) == ([0.25, 0.5, 1], [1.0, 2.0])
    (k1, h1), (k2, h2) = split_mod.split(0, np.array([0, 0.5, 1.0]), np.array([[1.0], [2.0]]), 0.5)
    assert (k1.tolist(), h1[:, 0].tolist()) == ([0, 0.5], [1.0])
    assert (k2.tolist(), h2[:, 0].tolist()) == ([0.5, 1], [2.0])


def test_split_and_reverse_exact_fractions():
    p = 2
    knots = np.array([F(-1, 2), F(-1, 4), F(0), F(1, 3), F(1, 3), F(1), F(5, 4), F(3, 2)], object)
    h = np.array(
        [[F(1), F(2)], [F(-3, 2), F(1, 2)], [F(5), F(3)], [F(2, 7), F(1)], [F(0), F(4)]],
        dtype=object,
    )
    (k1, h1), (k2, h2) = split_mod.split(p, knots, h, F(1, 2))
    left = [F(0), F(1, 7), F(1, 3), F(1, 2)]
    right = [F(1, 2), F(2, 3), F(1)]
    same(naive_homogeneous(list(k1), p, list(h1), left), naive_homogeneous(knots, p, h, left))
    same(naive_homogeneous(list(k2), p, list(h2), right), naive_homogeneous(knots, p, h, right))
    kr, hr = split_mod.reverse(p, knots, h)
    u = [F(0), F(1, 5), F(1, 3), F(4, 5), F(1)]
    mirrored = [1 - t for t in u]  # a + b - t with (a, b) = (0, 1)
    same(naive_homogeneous(list(kr), p, list(hr), u), naive_homogeneous(knots, p, h, mirrored))


def same(xs, ys):
    """Exact equality of two lists of object arrays of fractions."""
    assert len(xs) == len(ys)
    for x, y in zip(xs, ys, strict=True):
        assert np.array_equal(x, y), (x, y)


def test_split_errors():
    c = Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 1], [2, 0], [3, 1]])
    k, h = np.asarray(c.knots), np.asarray(c.homogeneous)
    for u in (0.0, 1.0, -0.5, 2.0, float("nan")):
        with pytest.raises(ParameterError, match="strictly inside"):
            split_mod.split(2, k, h, u)
    with pytest.raises(ParameterError):
        c.split(1.0)


# -- reverse --------------------------------------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=50)
@given(curves)
def test_reverse_traces_backwards(args):
    seed, p, dim, kind, clamped = args
    c, rng = random_curve(seed, p, dim, kind, clamped)
    a, b = c.domain
    k0, h0 = np.asarray(c.knots), np.asarray(c.homogeneous)
    kr, hr = split_mod.reverse(p, k0, h0)
    assert kr[p] == a and kr[kr.size - p - 1] == b  # the domain, bit for bit
    assert np.all(np.diff(kr) >= 0)
    np.testing.assert_allclose(
        kr, (a + b) - k0[::-1], rtol=0, atol=1e-15 * max(1, np.abs(k0).max())
    )
    np.testing.assert_array_equal(hr, h0[::-1])
    t = points(a, b, rng)
    got = project(design_matrix(t, kr, p) @ hr, dim)
    expected = c.evaluate(np.clip((a + b) - t, a, b))
    np.testing.assert_allclose(got, expected, rtol=0, atol=tol(c.control_points))
    # twice is the identity (up to rounding of the knots) and the public method agrees
    k2, h2 = split_mod.reverse(p, kr, hr)
    np.testing.assert_allclose(k2, k0, rtol=0, atol=1e-15 * max(1, np.abs(k0).max()))
    np.testing.assert_array_equal(h2, h0)
    cr = c.reverse()
    assert cr.domain == c.domain
    np.testing.assert_array_equal(cr.knots, kr)
    np.testing.assert_allclose(cr.evaluate(t), expected, rtol=0, atol=tol(c.control_points))


# -- surfaces ---------------------------------------------------------------------------


def scipy_grid(s, u, v):
    (p, q), (ku, kv) = s.degrees, s.knots
    bu, bv = design_matrix(u, ku, p), design_matrix(v, kv, q)
    return project(np.einsum("ia,jb,abc->ijc", bu, bv, np.asarray(s.homogeneous)), s.dim)


@settings(derandomize=True, deadline=None, max_examples=30)
@given(st.integers(0, 2**32 - 1), st.sampled_from(["bspline", "nurbs", "gnurbs"]))
def test_surface_split_and_reverse(seed, kind):
    rng = np.random.default_rng(seed)
    p, q = (int(d) for d in rng.integers(1, 4, 2))
    dim = int(rng.integers(1, 5))
    ku = random_knots(rng, p, clamped=bool(rng.integers(2)), n_distinct=int(rng.integers(0, 3)))
    kv = random_knots(rng, q, clamped=bool(rng.integers(2)), n_distinct=int(rng.integers(0, 3)))
    n_u, n_v = ku.size - p - 1, kv.size - q - 1
    w = {
        "bspline": None,
        "nurbs": rng.uniform(0.5, 2.0, (n_u, n_v)),
        "gnurbs": rng.uniform(0.5, 2.0, (n_u, n_v, dim)),
    }[kind]
    s = Surface((p, q), (ku, kv), rng.normal(size=(n_u, n_v, dim)), w)
    (u0, u1), (v0, v1) = s.domain
    atol = tol(s.control_points)
    tu, tv = float(rng.uniform(u0, u1)), float(rng.uniform(v0, v1))
    s1, s2 = s.split(u=tu)
    assert s1.domain == ((u0, tu), (v0, v1)) and s2.domain == ((tu, u1), (v0, v1))
    v = points(v0, v1, rng, 5)
    for piece, (lo, hi) in ((s1, (u0, tu)), (s2, (tu, u1))):
        u = points(lo, hi, rng, 5)
        np.testing.assert_allclose(
            scipy_grid(piece, u, v), s.evaluate_grid(u, v), rtol=0, atol=atol
        )
    s3, s4 = s.split(v=tv)
    u = points(u0, u1, rng, 5)
    for piece, (lo, hi) in ((s3, (v0, tv)), (s4, (tv, v1))):
        vv = points(lo, hi, rng, 5)
        np.testing.assert_allclose(
            scipy_grid(piece, u, vv), s.evaluate_grid(u, vv), rtol=0, atol=atol
        )
    for ru, rv in ((True, False), (False, True), (True, True)):
        r = s.reverse(u=ru, v=rv)
        assert r.domain == s.domain
        uu = (u0 + u1) - u if ru else u
        vv = (v0 + v1) - v if rv else v
        expected = s.evaluate_grid(np.clip(uu, u0, u1), np.clip(vv, v0, v1))
        np.testing.assert_allclose(scipy_grid(r, u, v), expected, rtol=0, atol=atol)
    with pytest.raises(ParameterError):
        s.split()
    with pytest.raises(ParameterError):
        s.split(u=u0)
