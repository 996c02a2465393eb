"""Knot insertion (A5.1), refinement (A5.4) and the insertion matrix.

The refined geometry is evaluated independently of gnurbs: with SciPy's
B-spline design matrix, with a naive Cox-de Boor recursion written here, and
with exact rational arithmetic. The compiled A5.4 kernel is checked against a
plain-Python transcription of A5.4 below and against repeated A5.1.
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
from gnurbs._errors import KnotVectorError, ParameterError
from gnurbs.algorithms import insertion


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
        b = knots[n_ctrl]
        if u == b:  # the right end of the domain belongs to the last non-empty span
            return 1 if i == max(j for j in range(n_ctrl) if knots[j] < knots[j + 1]) else 0
        return 1 if knots[i] <= u < knots[i + 1] else 0
    out = 0
    if knots[i + p] != knots[i]:
        out += (u - knots[i]) / (knots[i + p] - knots[i]) * cox_de_boor(knots, p - 1, i, u, n_ctrl)
    if knots[i + p + 1] != knots[i + 1]:
        out += (
            (knots[i + p + 1] - u)
            / (knots[i + p + 1] - knots[i + 1])
            * cox_de_boor(knots, p - 1, i + 1, u, n_ctrl)
        )
    return out


def naive_homogeneous(knots, p, h, u):
    """``sum_i N[i, p](u) h[i]`` by Cox-de Boor (works on Fractions)."""
    n_ctrl = len(h)
    return [sum(cox_de_boor(knots, p, i, x, n_ctrl) * h[i] for i in range(n_ctrl)) for x in u]


def scipy_homogeneous(knots, p, h, u):
    """``H(u)`` from SciPy's design matrix, ``h`` of shape ``(n_ctrl, c)``."""
    return design_matrix(u, knots, p) @ h


def reference_refine(p, knots, h, x):
    """Piegl & Tiller A5.4 (RefineKnotVectCurve), transcribed on Python lists.

    Uses only ``+ - * /`` and comparisons, so it runs on fractions too.
    """
    knots = list(knots)
    pw = [np.array(row) for row in h]
    x = sorted(x)
    n = len(pw) - 1
    m = n + p + 1
    r = len(x) - 1

    def span(u):
        if u >= knots[n + 1]:
            return n
        lo, hi = p, n + 1
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if knots[mid] <= u:
                lo = mid
            else:
                hi = mid
        return lo

    a, b = span(x[0]), span(x[r]) + 1
    ubar = [None] * (m + r + 2)
    qw = [None] * (n + r + 2)
    for j in range(a - p + 1):
        qw[j] = pw[j]
    for j in range(b - 1, n + 1):
        qw[j + r + 1] = pw[j]
    for j in range(a + 1):
        ubar[j] = knots[j]
    for j in range(b + p, m + 1):
        ubar[j + r + 1] = knots[j]
    i, k = b + p - 1, b + p + r
    for j in range(r, -1, -1):
        while x[j] <= knots[i] and i > a:
            qw[k - p - 1] = pw[i - p - 1]
            ubar[k] = knots[i]
            k, i = k - 1, i - 1
        qw[k - p - 1] = qw[k - p]
        for ll in range(1, p + 1):
            ind = k - p + ll
            alfa = ubar[k + ll] - x[j]
            if alfa == 0:
                qw[ind - 1] = qw[ind]
            else:
                alfa = alfa / (ubar[k + ll] - knots[i - p + ll])
                qw[ind - 1] = alfa * qw[ind - 1] + (1 - alfa) * qw[ind]
        ubar[k] = x[j]
        k -= 1
    return ubar, np.array(qw)


# -- random geometry ------------------------------------------------------------------


def sample(domain, rng, extra=()):
    """Both ends, random points and ``extra`` points of ``domain``, sorted."""
    a, b = domain
    u = np.concatenate([[a, b], rng.uniform(a, b, 12), np.asarray(extra, float)])
    return np.sort(u)


def assert_curve_geometry(original, p, knots, h, u):
    """The spline ``(p, knots, h)`` traces ``original`` at ``u`` (SciPy evaluation)."""
    got = project(scipy_homogeneous(knots, p, h, u), original.dim)
    np.testing.assert_allclose(got, original.evaluate(u), rtol=0, atol=tol(original.control_points))


curves = st.tuples(
    st.integers(0, 2**32 - 1),
    st.integers(1, 5),
    st.integers(1, 4),
    st.sampled_from(["bspline", "nurbs", "gnurbs"]),
    st.booleans(),
)


def _insertable(rng, curve, limit):
    """A parameter in the domain (often an existing knot) and a legal ``times``."""
    a, b = curve.domain
    knots = np.asarray(curve.knots)
    cands = [float(x) for x in np.unique(knots) if a <= x <= b]
    for _ in range(4):
        u = float(rng.choice(cands)) if rng.uniform() < 0.5 else float(rng.uniform(a, b))
        s = int(np.count_nonzero(knots == u))
        if s < limit:
            return u, int(rng.integers(1, limit - s + 1))
    return float(rng.uniform(a, b)), 1


def _refinement(rng, curve, limit, n):
    """``n``-ish knots to insert (with repeats and existing knots) under the multiplicity limit."""
    a, b = curve.domain
    knots = np.asarray(curve.knots)
    cands = np.concatenate([np.unique(knots[(knots >= a) & (knots <= b)]), rng.uniform(a, b, n)])
    out = []
    for x in rng.choice(cands, n):
        total = np.count_nonzero(knots == x) + out.count(float(x))
        if total < limit:
            out.append(float(x))
    if not out:
        out.append(float(rng.uniform(a, b)))
    rng.shuffle(out)
    return np.array(out)


# -- insert_knot ------------------------------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=50)
@given(curves)
def test_insert_knot_keeps_geometry(args):
    seed, p, dim, kind, clamped = args
    c, rng = random_curve(seed, p, dim, kind, clamped)
    u, times = _insertable(rng, c, p)
    knots, h = insertion.insert_knot(p, np.asarray(c.knots), np.asarray(c.homogeneous), u, times)
    np.testing.assert_array_equal(knots, np.sort(np.concatenate([c.knots, [u] * times])))
    assert h.shape == (c.n_ctrl + times, c.homogeneous.shape[1])
    assert_curve_geometry(c, p, knots, h, sample(c.domain, rng, [u]))
    c2 = c.insert_knot(u, times)
    assert c2.n_ctrl == c.n_ctrl + times and c2.n_weight_columns == c.n_weight_columns
    np.testing.assert_allclose(c2.homogeneous, h, rtol=0, atol=1e-15 * np.abs(h).max())
    uu = sample(c.domain, rng)
    np.testing.assert_allclose(c2.evaluate(uu), c.evaluate(uu), rtol=0, atol=tol(c.control_points))


def test_insert_knot_cubic_bezier_is_de_casteljau():
    # inserting t three times into a cubic Bezier gives the de Casteljau points (closed form)
    rng = np.random.default_rng(3)
    pts = rng.normal(size=(4, 2))
    t = 0.3
    _, h = insertion.insert_knot(3, np.array([0, 0, 0, 0, 1, 1, 1, 1.0]), pts, t, 3)
    lerp = lambda x, y: (1 - t) * x + t * y  # noqa: E731
    b1 = [lerp(pts[i], pts[i + 1]) for i in range(3)]
    b2 = [lerp(b1[i], b1[i + 1]) for i in range(2)]
    b3 = lerp(b2[0], b2[1])
    expected = np.array([pts[0], b1[0], b2[0], b3, b2[1], b1[2], pts[3]])
    np.testing.assert_allclose(h, expected, rtol=0, atol=1e-15)


def test_insert_knot_exact_fractions_against_cox_de_boor():
    # exact rational arithmetic: object arrays of fractions, geometry equal exactly
    p = 3
    knots = np.array([F(0)] * 4 + [F(1, 3), F(1, 3), F(3, 4)] + [F(1)] * 4, dtype=object)
    rng = np.random.default_rng(7)
    h = np.array([[F(int(v), 7) for v in row] for row in rng.integers(-20, 20, (7, 3))], object)
    h[:, 2] = [F(int(v), 5) for v in rng.integers(3, 10, 7)]  # a positive weight column
    u_test = [F(0), F(1, 10), F(1, 3), F(2, 5), F(3, 4), F(9, 10), F(1)]
    before = naive_homogeneous(list(knots), p, list(h), u_test)
    for u, times in ((F(1, 2), 3), (F(1, 3), 1), (F(0), 0), (F(1, 5), 2)):
        k2, h2 = insertion.insert_knot(p, knots, h, u, times)
        assert k2.dtype == object and h2.dtype == object
        after = naive_homogeneous(list(k2), p, list(h2), u_test)
        assert all(np.array_equal(x, y) for x, y in zip(before, after, strict=True))
    # refinement through the exact (pure Python) A5.4 path, equal to the reference exactly
    x = np.array([F(1, 2), F(1, 5), F(1, 2), F(1, 3)], dtype=object)
    k3, h3 = insertion.refine(p, knots, h, x)
    kr, hr = reference_refine(p, list(knots), list(h), list(x))
    assert list(k3) == kr and np.array_equal(h3, hr)
    after = naive_homogeneous(list(k3), p, list(h3), u_test)
    assert all(np.array_equal(x, y) for x, y in zip(before, after, strict=True))


def test_insert_knot_at_unclamped_ends_and_degree_zero():
    rng = np.random.default_rng(11)
    p = 3
    knots = np.array([-0.6, -0.3, -0.1, 0.0, 0.4, 0.7, 1.0, 1.2, 1.5, 1.6])
    h = rng.normal(size=(6, 2))
    u = sample((0.0, 1.0), rng, [0.4])
    ref = np.array(naive_homogeneous(list(knots), p, list(h), u))
    for end in (0.0, 1.0):
        k2, h2 = insertion.insert_knot(p, knots, h, end, 2)
        got = np.array(naive_homogeneous(list(k2), p, list(h2), u))
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-13)
        with pytest.raises(KnotVectorError, match="multiplicity"):
            insertion.insert_knot(p, k2, h2, end, 1)
    # refinement of a vector whose unclamped ends are already repeated
    k1, h1 = insertion.insert_knot(p, knots, h, 1.0, 1)
    k1, h1 = insertion.insert_knot(p, k1, h1, 0.0, 1)
    for x in ([1.0], [0.0, 1.0, 0.3], [0.7, 0.0]):
        k2, h2 = insertion.refine(p, k1, h1, x)
        kr, hr = reference_refine(p, list(k1), list(h1), x)
        assert k2.tolist() == kr
        np.testing.assert_allclose(h2, hr, rtol=0, atol=1e-15)
        got = np.array(naive_homogeneous(list(k2), p, list(h2), u))
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-13)
    # degree 0: inserting a new knot duplicates a coefficient
    k0, h0 = insertion.insert_knot(0, np.array([0.0, 0.5, 1.0]), np.array([[1.0], [2.0]]), 0.25)
    assert k0.tolist() == [0.0, 0.25, 0.5, 1.0] and h0[:, 0].tolist() == [1.0, 1.0, 2.0]


def test_insert_knot_errors():
    c = Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 1], [2, 0], [3, 1]])
    k, h = np.asarray(c.knots), np.asarray(c.homogeneous)
    with pytest.raises(ParameterError, match="domain"):
        insertion.insert_knot(2, k, h, 1.5)
    with pytest.raises(ParameterError, match="domain"):
        insertion.insert_knot(2, k, h, float("nan"))
    with pytest.raises(KnotVectorError, match="non-negative"):
        insertion.insert_knot(2, k, h, 0.25, -1)
    with pytest.raises(KnotVectorError, match="integer"):
        insertion.insert_knot(2, k, h, 0.25, 1.5)
    with pytest.raises(KnotVectorError, match="from 1 to 3 > degree = 2"):
        insertion.insert_knot(2, k, h, 0.5, 2)
    with pytest.raises(KnotVectorError, match="multiplicity"):
        c.insert_knot(0.0)  # clamped end already has multiplicity degree + 1
    with pytest.raises(ParameterError):
        c.insert_knot(-0.1)
    k0, h0 = insertion.insert_knot(2, k, h, 0.25, 0)
    assert k0 is k and h0 is h


# -- refine -----------------------------------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=50)
@given(curves)
def test_refine_matches_reference_and_repeated_insertion(args):
    seed, p, dim, kind, clamped = args
    c, rng = random_curve(seed, p, dim, kind, clamped)
    x = _refinement(rng, c, p, int(rng.integers(1, 12)))
    k0, h0 = np.asarray(c.knots), np.asarray(c.homogeneous)
    knots, h = insertion.refine(p, k0, h0, x)
    # plain-Python A5.4
    kr, hr = reference_refine(p, list(k0), list(h0), list(x))
    np.testing.assert_array_equal(knots, np.array(kr, dtype=float))
    np.testing.assert_allclose(h, hr, rtol=0, atol=1e-14 * max(1.0, np.abs(h0).max()))
    # repeated A5.1
    k1, h1 = k0, h0
    for xi in x:
        k1, h1 = insertion.insert_knot(p, k1, h1, float(xi))
    np.testing.assert_array_equal(knots, k1)
    np.testing.assert_allclose(h, h1, rtol=0, atol=1e-13 * max(1.0, np.abs(h0).max()))
    assert_curve_geometry(c, p, knots, h, sample(c.domain, rng, x))
    c2 = c.refine(x)
    uu = sample(c.domain, rng)
    np.testing.assert_allclose(c2.evaluate(uu), c.evaluate(uu), rtol=0, atol=tol(c.control_points))


def test_refine_against_naive_cox_de_boor():
    c, rng = random_curve(5, 4, 3, "gnurbs", False)
    x = _refinement(rng, c, 4, 10)
    knots, h = insertion.refine(4, np.asarray(c.knots), np.asarray(c.homogeneous), x)
    u = sample(c.domain, rng, x)
    got = project(np.array(naive_homogeneous(list(knots), 4, list(h), u)), 3)
    np.testing.assert_allclose(got, c.evaluate(u), rtol=0, atol=tol(c.control_points))


def test_refine_against_opencascade():
    pytest.importorskip("OCP.OCP.collections")
    from OCP.Geom import Geom_BSplineCurve
    from OCP.gp import gp_Pnt
    from OCP.OCP.collections import Array1_double, Array1_gp_Pnt, Array1_int

    rng = np.random.default_rng(2)
    p, n = 3, 7
    cp, w = rng.normal(size=(n, 3)), rng.uniform(0.5, 2.0, n)
    breaks = np.array([0.0, 0.2, 0.5, 0.6, 1.0])
    c = Curve(p, np.concatenate([[0.0] * 3, breaks, [1.0] * 3]), cp, w)
    poles, weights = Array1_gp_Pnt(1, n), Array1_double(1, n)
    for i in range(n):
        poles.SetValue(i + 1, gp_Pnt(*cp[i]))
        weights.SetValue(i + 1, float(w[i]))
    kn, mu = Array1_double(1, 5), Array1_int(1, 5)
    for i, x in enumerate(breaks):
        kn.SetValue(i + 1, float(x))
        mu.SetValue(i + 1, 4 if i in (0, 4) else 1)
    occ = Geom_BSplineCurve(poles, weights, kn, mu, p)
    new = [0.1, 0.35, 0.35, 0.8]
    nk, nm = Array1_double(1, 3), Array1_int(1, 3)
    for i, (x, m) in enumerate(((0.1, 1), (0.35, 2), (0.8, 1))):
        nk.SetValue(i + 1, x)
        nm.SetValue(i + 1, m)
    occ.InsertKnots(nk, nm, 0.0, False)
    c2 = c.refine(new)
    assert occ.NbPoles() == c2.n_ctrl
    occ_p = np.array(
        [[occ.Pole(i + 1).X(), occ.Pole(i + 1).Y(), occ.Pole(i + 1).Z()] for i in range(c2.n_ctrl)]
    )
    occ_w = np.array([occ.Weight(i + 1) for i in range(c2.n_ctrl)])
    np.testing.assert_allclose(c2.control_points, occ_p, rtol=0, atol=1e-13)
    np.testing.assert_allclose(c2.weights, occ_w, rtol=0, atol=1e-13)


def test_refine_errors_and_empty():
    k = np.array([0, 0, 0, 0.5, 1, 1, 1.0])
    h = np.arange(8.0).reshape(4, 2)
    with pytest.raises(ParameterError, match="domain"):
        insertion.refine(2, k, h, [0.2, 1.2])
    with pytest.raises(ParameterError, match="domain"):
        insertion.refine(2, k, h, [float("nan")])
    with pytest.raises(KnotVectorError, match="multiplicity 3"):
        insertion.refine(2, k, h, [0.5, 0.2, 0.5])
    with pytest.raises(KnotVectorError, match="multiplicity 3"):
        insertion.refine(2, k, h, [0.3, 0.3, 0.3])
    with pytest.raises(KnotVectorError):
        insertion.refine(2, k, h, [1.0])
    k0, h0 = insertion.refine(2, k, h, [])
    assert k0 is k and h0 is h


def test_evaluate_at_repeated_end_knot():
    # after inserting the right end b of an unclamped domain, Curve.evaluate(b) must not change
    knots = np.array([-0.6, -0.3, -0.1, 0.0, 0.4, 0.7, 1.0, 1.2, 1.5, 1.6])
    h = np.random.default_rng(0).normal(size=(6, 2))
    c = Curve(3, knots, h)
    c2 = c.insert_knot(1.0, 2)
    expected = naive_homogeneous(list(knots), 3, list(h), [1.0])[0]
    np.testing.assert_allclose(c.evaluate([1.0])[0], expected, rtol=0, atol=1e-13)
    np.testing.assert_allclose(c2.evaluate([1.0])[0], expected, rtol=0, atol=1e-13)


# -- surfaces ---------------------------------------------------------------------------


def random_surface(seed, kind):
    rng = np.random.default_rng(seed)
    p, q = (int(d) for d in rng.integers(1, 4, 2))
    dim = int(rng.integers(1, 5))
    ku = random_knots(rng, p, clamped=bool(rng.integers(2)), n_distinct=int(rng.integers(0, 3)))
    kv = random_knots(rng, q, clamped=bool(rng.integers(2)), n_distinct=int(rng.integers(0, 3)))
    n_u, n_v = ku.size - p - 1, kv.size - q - 1
    cp = rng.normal(size=(n_u, n_v, dim))
    w = {
        "bspline": None,
        "nurbs": rng.uniform(0.5, 2.0, (n_u, n_v)),
        "gnurbs": rng.uniform(0.5, 2.0, (n_u, n_v, dim)),
    }[kind]
    return Surface((p, q), (ku, kv), cp, w), rng


def scipy_surface(s, u, v):
    """Grid points of ``s`` from its homogeneous grid by SciPy design matrices."""
    (p, q), (ku, kv) = s.degrees, s.knots
    bu, bv = design_matrix(u, ku, p), design_matrix(v, kv, q)
    return project(np.einsum("ia,jb,abc->ijc", bu, bv, np.asarray(s.homogeneous)), s.dim)


@settings(derandomize=True, deadline=None, max_examples=30)
@given(st.integers(0, 2**32 - 1), st.sampled_from(["bspline", "nurbs", "gnurbs"]))
def test_surface_insert_and_refine_keep_geometry(seed, kind):
    s, rng = random_surface(seed, kind)
    (p, q), ((u0, u1), (v0, v1)) = s.degrees, s.domain
    u, v = sample((u0, u1), rng), sample((v0, v1), rng)
    expected = s.evaluate_grid(u, v)
    atol = tol(s.control_points)
    tu, tv = float(rng.uniform(u0, u1)), float(rng.uniform(v0, v1))
    s1 = s.insert_knot(u=tu, times=p)
    assert s1.n_ctrl == (s.n_ctrl[0] + p, s.n_ctrl[1])
    np.testing.assert_allclose(scipy_surface(s1, u, v), expected, rtol=0, atol=atol)
    s2 = s.insert_knot(v=tv)
    assert s2.n_ctrl == (s.n_ctrl[0], s.n_ctrl[1] + 1)
    np.testing.assert_allclose(scipy_surface(s2, u, v), expected, rtol=0, atol=atol)
    s3 = s.refine(u=rng.uniform(u0, u1, 4), v=rng.uniform(v0, v1, 3))
    assert s3.n_ctrl == (s.n_ctrl[0] + 4, s.n_ctrl[1] + 3)
    np.testing.assert_allclose(scipy_surface(s3, u, v), expected, rtol=0, atol=atol)
    # the kernel along axis 1 equals the curve kernel on every row
    h = np.asarray(s.homogeneous)
    x = rng.uniform(v0, v1, 3)
    _, hv = insertion.refine(q, np.asarray(s.knots[1]), h, x, axis=1)
    for i in range(h.shape[0]):
        _, row = insertion.refine(q, np.asarray(s.knots[1]), h[i], x)
        np.testing.assert_allclose(hv[i], row, rtol=0, atol=1e-15 * max(1, np.abs(h).max()))


# -- insertion matrix -------------------------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=30)
@given(curves)
def test_insertion_matrix(args):
    seed, p, dim, kind, clamped = args
    c, rng = random_curve(seed, p, dim, kind, clamped)
    x = _refinement(rng, c, p, int(rng.integers(1, 8)))
    k0 = np.asarray(c.knots)
    t = insertion.insertion_matrix(p, k0, x)
    new_knots, h = insertion.refine(p, k0, np.asarray(c.homogeneous), x)
    assert t.shape == (c.n_ctrl + x.size, c.n_ctrl)
    np.testing.assert_allclose(
        t @ np.asarray(c.homogeneous), h, rtol=0, atol=1e-13 * np.abs(h).max()
    )
    # old basis = new basis @ T (SciPy design matrices), rows are convex weights
    u = sample(c.domain, rng, x)
    old, new = design_matrix(u, k0, p), design_matrix(u, new_knots, p)
    np.testing.assert_allclose(new @ t.toarray(), old, rtol=0, atol=1e-13)
    np.testing.assert_allclose(t.sum(axis=1), 1.0, rtol=0, atol=1e-14)
    assert t.toarray().min() >= 0.0 and np.diff(t.indptr).max() <= p + 1


# -- the fused fast path of Curve.refine ----------------------------------------------------


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_curve_refine_fast_path_matches_plain_a54(kind):
    # Curve.refine runs sort + checks + A5.4 + division in one compiled call; compare it with
    # the plain-Python A5.4 of the reference on the homogeneous coefficients, then divided
    c, rng = random_curve(21, 3, 3, kind, False)
    x = _refinement(rng, c, 3, 9)
    shuffled = rng.permutation(x)
    c2 = c.refine(shuffled)
    k0, h0 = np.asarray(c.knots), np.asarray(c.homogeneous)
    kr, hr = reference_refine(3, list(k0), list(h0), sorted(x.tolist()))
    hr = np.array(hr, dtype=float)
    np.testing.assert_array_equal(c2.knots, np.array(kr, dtype=float))
    scale = max(1.0, np.abs(h0).max())
    np.testing.assert_allclose(c2.homogeneous, hr, rtol=0, atol=1e-14 * scale)
    if kind == "bspline":
        assert c2.weights is None
    else:
        k = c.n_weight_columns
        want_w = hr[:, 3] if k == 1 else hr[:, 3:]
        np.testing.assert_allclose(c2.weights, want_w, rtol=0, atol=1e-14 * scale)
        assert c2.weights.shape == ((c2.n_ctrl,) if k == 1 else (c2.n_ctrl, 3))
    for a in (c2.knots, c2.control_points, c2.weights):
        assert a is None or not a.flags.writeable
    # a list, an int array and a 2-D array of the same knots give the same curve
    for alt in (shuffled.tolist(), shuffled.reshape(-1, 1), shuffled[::-1].copy()[::-1]):
        assert c.refine(alt).allclose(c2, atol=0.0)


def test_curve_refine_errors_through_fast_path():
    c = Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 1], [2, 0], [3, 1]], [1, 2, 1, 1])
    with pytest.raises(
        ParameterError, match=r"new_knots must lie in the domain \[0\.0, 1\.0\]: got 1\.2"
    ):
        c.refine(np.array([0.2, 1.2]))
    with pytest.raises(ParameterError, match="domain"):
        c.refine([0.3, float("nan"), 0.1])
    with pytest.raises(KnotVectorError, match=r"knot 0\.5 would reach multiplicity 3 > degree = 2"):
        c.refine([0.5, 0.2, 0.5])
    with pytest.raises(KnotVectorError, match=r"knot 0\.0 would reach multiplicity 4"):
        c.refine([0.0])
    same = c.refine([])
    assert same.n_ctrl == c.n_ctrl and same.allclose(c, atol=0.0)
