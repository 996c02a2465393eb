"""Bezier decomposition (A5.6) and Bezier extraction operators (Borden et al. 2011).

Segments are evaluated as Bernstein polynomials written here (closed form
``binom(p, j) t^j (1 - t)^(p - j)``), B-spline bases with SciPy's design matrix
and a naive Cox-de Boor recursion; the cubic example of Borden et al. is
checked against the operators printed in the paper.
"""

from __future__ import annotations

from fractions import Fraction as F
from math import comb

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import algorithms_common as common
from algorithms_common import design_matrix, project, tol
from gnurbs import Surface
from gnurbs.algorithms import bezier


def random_knots(rng, p, *, clamped, n_distinct, max_mult=None):
    return common.random_knots(
        rng, p, clamped=clamped, n_distinct=n_distinct, discontinuous=True, max_mult=max_mult
    )


def random_curve(seed, p, dim, kind, clamped):
    return common.random_curve(seed, p, dim, kind, clamped, discontinuous=True)


# -- independent references ---------------------------------------------------------


def bernstein_closed_form(p, t):
    """``B[i, j] = binom(p, j) t_i^j (1 - t_i)^(p - j)``, shape ``(m, p + 1)``."""
    t = np.asarray(t, dtype=float)[:, None]
    j = np.arange(p + 1)
    return np.array([comb(p, int(k)) for k in j]) * t**j * (1 - t) ** (p - j)


def cox_de_boor(knots, p, i, u):
    """``N[i, p](u)`` by the recursive definition (P&T eq. 2.5), half-open spans."""
    if p == 0:
        return 1.0 if knots[i] <= u < knots[i + 1] else 0.0
    out = 0.0
    if knots[i + p] != knots[i]:
        out += (u - knots[i]) / (knots[i + p] - knots[i]) * cox_de_boor(knots, p - 1, i, u)
    if knots[i + p + 1] != knots[i + 1]:
        d = knots[i + p + 1] - knots[i + 1]
        out += (knots[i + p + 1] - u) / d * cox_de_boor(knots, p - 1, i + 1, u)
    return out


def element_params(rng, last):
    """Local parameters in ``[0, 1]``; ``t = 1`` only on the last element, since at an
    interior knot of multiplicity ``p + 1`` the spline is discontinuous and evaluation
    is right-continuous."""
    t = np.concatenate([[0.0], rng.uniform(0, 1, 6)])
    return np.append(t, 1.0) if last else t


def elements(knots, p):
    """Non-empty spans ``[a, b]`` of the domain, in order."""
    k = np.asarray(knots)
    n_ctrl = k.size - p - 1
    return [(k[i], k[i + 1]) for i in range(p, n_ctrl) if k[i] < k[i + 1]]


curves = st.tuples(
    st.integers(0, 2**32 - 1),
    st.integers(1, 5),
    st.integers(1, 4),
    st.sampled_from(["bspline", "nurbs", "gnurbs"]),
    st.booleans(),
)

# -- decompose ----------------------------------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=50)
@given(curves)
def test_decompose_segments_trace_the_curve(args):
    seed, p, dim, kind, clamped = args
    c, rng = random_curve(seed, p, dim, kind, clamped)
    segs = bezier.decompose(p, np.asarray(c.knots), np.asarray(c.homogeneous))
    spans = elements(c.knots, p)
    assert len(segs) == len(spans)
    for e, ((a, b), (k, h)) in enumerate(zip(spans, segs, strict=True)):
        np.testing.assert_array_equal(k, [a] * (p + 1) + [b] * (p + 1))
        assert h.shape == (p + 1, c.homogeneous.shape[1])
        t = element_params(rng, e == len(spans) - 1)
        got = project(bernstein_closed_form(p, t) @ h, dim)
        expected = c.evaluate(np.clip(a + t * (b - a), a, b))
        np.testing.assert_allclose(got, expected, rtol=0, atol=tol(c.control_points))
    # through the public method
    pieces = c.to_bezier()
    assert len(pieces) == len(segs)
    for piece, (k, h) in zip(pieces, segs, strict=True):
        assert piece.degree == p and piece.n_weight_columns == c.n_weight_columns
        np.testing.assert_array_equal(piece.knots, k)
        np.testing.assert_allclose(piece.homogeneous, h, rtol=0, atol=1e-14 * np.abs(h).max())


def test_decompose_linear_and_degree_zero_by_hand():
    # a polyline is its own Bezier decomposition
    pts = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0], [4.0, 4.0]])
    segs = bezier.decompose(1, np.array([0, 0, 0.2, 0.7, 1, 1.0]), pts)
    assert [s[0].tolist() for s in segs] == [
        [0, 0, 0.2, 0.2],
        [0.2, 0.2, 0.7, 0.7],
        [0.7, 0.7, 1, 1],
    ]
    for i, (_, h) in enumerate(segs):
        np.testing.assert_array_equal(h, pts[i : i + 2])
    segs0 = bezier.decompose(0, np.array([0, 0.5, 1.0]), np.array([[1.0], [2.0]]))
    assert [(s[0].tolist(), s[1][:, 0].tolist()) for s in segs0] == [
        ([0.0, 0.5], [1.0]),
        ([0.5, 1.0], [2.0]),
    ]


# -- extraction operators -------------------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=50)
@given(curves)
def test_extraction_operators_map_bernstein_to_bsplines(args):
    seed, p, dim, kind, clamped = args
    c, rng = random_curve(seed, p, dim, kind, clamped)
    knots = np.asarray(c.knots)
    ops, first = bezier.extraction_operators(p, knots)
    spans = elements(knots, p)
    assert ops.shape == (len(spans), p + 1, p + 1) and first.shape == (len(spans),)
    h = np.asarray(c.homogeneous)
    segs = bezier.decompose(p, knots, h)
    for e, (a, b) in enumerate(spans):
        t = element_params(rng, e == len(spans) - 1)
        u = np.clip(a + t * (b - a), a, b)
        n_all = design_matrix(u, knots, p)
        f = int(first[e])
        # the p + 1 functions supported on the element, and no others
        np.testing.assert_allclose(
            n_all[:, f : f + p + 1], bernstein_closed_form(p, t) @ ops[e].T, rtol=0, atol=1e-13
        )
        assert np.abs(np.delete(n_all, np.s_[f : f + p + 1], axis=1)).max(initial=0) <= 1e-13
        # decompose's Bezier points are C[e].T @ h[first : first + p + 1]
        np.testing.assert_allclose(
            segs[e][1], ops[e].T @ h[f : f + p + 1], rtol=0, atol=1e-13 * np.abs(h).max()
        )
    # the public method returns the same operators
    ops2, first2 = c.bezier_extraction()
    np.testing.assert_array_equal(ops2, ops)
    np.testing.assert_array_equal(first2, first)


def test_extraction_operators_borden_cubic_example():
    # Borden, Scott, Evans, Hughes (2011), Sec. 3.2: U = [0,0,0,0,1,2,3,4,4,4,4], p = 3
    expected = [
        [[1, 0, 0, 0], [0, 1, F(1, 2), F(1, 4)], [0, 0, F(1, 2), F(7, 12)], [0, 0, 0, F(1, 6)]],
        [
            [F(1, 4), 0, 0, 0],
            [F(7, 12), F(2, 3), F(1, 3), F(1, 6)],
            [F(1, 6), F(1, 3), F(2, 3), F(2, 3)],
            [0, 0, 0, F(1, 6)],
        ],
        [
            [F(1, 6), 0, 0, 0],
            [F(2, 3), F(2, 3), F(1, 3), F(1, 6)],
            [F(1, 6), F(1, 3), F(2, 3), F(7, 12)],
            [0, 0, 0, F(1, 4)],
        ],
        [[F(1, 6), 0, 0, 0], [F(7, 12), F(1, 2), 0, 0], [F(1, 4), F(1, 2), 1, 0], [0, 0, 0, 1]],
    ]
    ops, first = bezier.extraction_operators(3, [0, 0, 0, 0, 1, 2, 3, 4, 4, 4, 4])
    np.testing.assert_allclose(ops, np.array(expected, dtype=float), rtol=0, atol=1e-15)
    assert first.tolist() == [0, 1, 2, 3]


def test_extraction_operators_unclamped_against_cox_de_boor():
    # a uniform periodic-style (unclamped) cubic with a double knot: naive basis functions
    knots = np.array([-0.75, -0.5, -0.25, 0.0, 0.25, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75])
    p = 3
    ops, first = bezier.extraction_operators(p, knots)
    spans = elements(knots, p)
    assert len(ops) == len(spans) == 4
    t = np.array([0.0, 0.2, 0.5, 0.9])
    bern = bernstein_closed_form(p, t)
    for e, (a, b) in enumerate(spans):
        u = a + t * (b - a)
        naive = np.array(
            [[cox_de_boor(knots, p, int(first[e]) + j, x) for j in range(p + 1)] for x in u]
        )
        np.testing.assert_allclose(bern @ ops[e].T, naive, rtol=0, atol=1e-14)


# -- surfaces -------------------------------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=30)
@given(st.integers(0, 2**32 - 1), st.sampled_from(["bspline", "nurbs", "gnurbs"]))
def test_surface_to_bezier_patches(seed, kind):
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
    patches = s.to_bezier()
    eu, ev = elements(ku, p), elements(kv, q)
    assert len(patches) == len(eu) and all(len(row) == len(ev) for row in patches)
    for i, (a, b) in enumerate(eu):
        for j, (c, d) in enumerate(ev):
            tu = np.array([0.0, 0.3, 0.8, 1.0][: 4 if i == len(eu) - 1 else 3])
            tv = np.array([0.0, 0.4, 0.9, 1.0][: 4 if j == len(ev) - 1 else 3])
            bu, bv = bernstein_closed_form(p, tu), bernstein_closed_form(q, tv)
            patch = patches[i][j]
            assert patch.degrees == (p, q)
            np.testing.assert_array_equal(patch.knots[0], [a] * (p + 1) + [b] * (p + 1))
            np.testing.assert_array_equal(patch.knots[1], [c] * (q + 1) + [d] * (q + 1))
            h = np.asarray(patch.homogeneous)
            got = project(np.einsum("ia,jb,abc->ijc", bu, bv, h), dim)
            uu = np.clip(a + tu * (b - a), a, b)
            vv = np.clip(c + tv * (d - c), c, d)
            np.testing.assert_allclose(
                got, s.evaluate_grid(uu, vv), rtol=0, atol=tol(s.control_points)
            )
