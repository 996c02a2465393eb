"""Knot removal (P&T A5.8) with the Cartesian tolerance of P&T eq. 5.30.

The references are independent of gnurbs: knot insertion by Boehm's formula
(P&T eq. 5.10) written here, a Cox-de Boor table written here for measuring
how far the geometry moved, and OpenCASCADE's ``Geom_BSplineCurve.RemoveKnot``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gnurbs import Curve, Surface
from gnurbs._errors import ParameterError
from gnurbs.algorithms import removal

# -- independent references ---------------------------------------------------------


def boehm_insert(p, knots, h, x, axis=0):
    """Insert ``x`` once (Boehm, P&T eq. 5.10): ``Q_i = a_i P_i + (1 - a_i) P_{i-1}``."""
    knots = np.asarray(knots, dtype=float)
    h = np.moveaxis(np.asarray(h, dtype=float), axis, 0)
    k = int(np.searchsorted(knots, x, side="right")) - 1
    n = h.shape[0]
    q = np.empty((n + 1,) + h.shape[1:])
    for i in range(n + 1):
        if i <= k - p:
            q[i] = h[i]
        elif i > k:
            q[i] = h[i - 1]
        else:
            a = (x - knots[i]) / (knots[i + p] - knots[i])
            q[i] = a * h[i] + (1 - a) * h[i - 1]
    return np.insert(knots, k + 1, x), np.moveaxis(q, 0, axis)


def basis_table(knots, p, x):
    """All ``N[i, p](x)`` by the Cox-de Boor recursion (P&T eq. 2.5), shape (m, n_ctrl)."""
    knots = np.asarray(knots, dtype=float)
    n_ctrl = knots.size - p - 1
    last = max(j for j in range(n_ctrl) if knots[j] < knots[j + 1])
    nb = np.zeros((x.size, knots.size - 1))
    for i in range(knots.size - 1):
        nb[:, i] = (knots[i] <= x) & (x < knots[i + 1])
    nb[x == knots[n_ctrl], :] = 0.0
    nb[x == knots[n_ctrl], last] = 1.0
    for d in range(1, p + 1):
        new = np.zeros((x.size, knots.size - 1 - d))
        for i in range(knots.size - 1 - d):
            if knots[i + d] > knots[i]:
                new[:, i] += (x - knots[i]) / (knots[i + d] - knots[i]) * nb[:, i]
            if knots[i + d + 1] > knots[i + 1]:
                new[:, i] += (
                    (knots[i + d + 1] - x) / (knots[i + d + 1] - knots[i + 1]) * nb[:, i + 1]
                )
        nb = new
    return nb


def points(c, x):
    """Cartesian points of a Curve from its homogeneous coefficients, per coordinate."""
    s = basis_table(c.knots, c.degree, x) @ np.asarray(c.homogeneous)
    return s if c.weights is None else s[:, : c.dim] / s[:, c.dim :]


def samples(knots):
    """Dense parameters: 40 per knot span, ends and knots included."""
    v = np.unique(knots)
    return np.unique(
        np.concatenate([np.linspace(a, b, 41) for a, b in zip(v[:-1], v[1:], strict=True)])
    )


def deviation(c1, c2):
    x = samples(np.concatenate([c1.knots, c2.knots]))
    return float(np.abs(np.linalg.norm(points(c1, x) - points(c2, x), axis=1)).max())


def make_curve(p, knots, dim, kind, rng):
    n = len(knots) - p - 1
    cp = rng.normal(size=(n, dim))
    w = {"bspline": None, "nurbs": rng.uniform(0.5, 2, n), "gnurbs": rng.uniform(0.5, 2, (n, dim))}
    return Curve(p, knots, cp, w[kind])


def same(c1, c2, *, atol):
    """Equal degree, knots and homogeneous coefficients (a 1-D GNURBS is a NURBS)."""
    h1, h2 = np.asarray(c1.homogeneous), np.asarray(c2.homogeneous)
    return (
        c1.degree == c2.degree
        and np.array_equal(c1.knots, c2.knots)
        and h1.shape == h2.shape
        and bool(np.abs(h1 - h2).max() <= atol)
    )


def with_homogeneous(c, knots, h):
    return Curve._from_homogeneous(c.degree, knots, h, c.dim, c.n_weight_columns)


@st.composite
def curve_and_knot(draw):
    """A random clamped curve and a knot value ``x`` with room for ``r >= 1`` insertions."""
    p = draw(st.integers(1, 5))
    dim = draw(st.integers(1, 4))
    kind = draw(st.sampled_from(["bspline", "nurbs", "gnurbs"]))
    cells = sorted(draw(st.lists(st.integers(1, 15), min_size=0, max_size=3, unique=True)))
    mults = [draw(st.integers(1, p)) for _ in cells]
    inner = [c / 16 for c, m in zip(cells, mults, strict=True) for _ in range(m)]
    knots = np.array([0.0] * (p + 1) + inner + [1.0] * (p + 1))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    c = make_curve(p, knots, dim, kind, rng)
    x = draw(st.sampled_from(sorted(set([i / 16 for i in range(1, 16)]))))
    room = p + 1 - int(np.count_nonzero(knots == x))
    r = draw(st.integers(1, room))
    return c, x, r


# -- removal is the inverse of insertion ------------------------------------------------


@settings(derandomize=True, deadline=None, max_examples=60)
@given(case=curve_and_knot())
def test_removal_undoes_insertion(case):
    c, x, r = case
    knots, h = np.asarray(c.knots), np.asarray(c.homogeneous)
    for _ in range(r):
        knots, h = boehm_insert(c.degree, knots, h, x)
    inserted = with_homogeneous(c, knots, h)
    # ask for one more removal than was inserted: the original knot (if any) stays
    back, n_removed = inserted.remove_knot(x, times=r + 1, tol=1e-9, return_count=True)
    assert n_removed == r
    assert np.array_equal(back.knots, c.knots)
    scale = max(1.0, float(np.abs(c.control_points).max()))
    assert same(back, c, atol=1e-12 * scale)


@settings(derandomize=True, deadline=None, max_examples=40)
@given(case=curve_and_knot())
def test_non_removable_knot_is_kept(case):
    c, x, _ = case
    if not np.any(c.knots == x):
        c = with_homogeneous(c, *boehm_insert(c.degree, c.knots, np.asarray(c.homogeneous), x))
        # perturb the coefficient that the insertion created: now x is not removable
        h = np.array(c.homogeneous)
        i = int(np.searchsorted(c.knots, x, side="right")) - 1 - c.degree + 1
        h[i, : c.dim] += 0.5 * h[i, c.dim :] if c.weights is not None else 0.5
        c = with_homogeneous(c, c.knots, h)
    m = int(np.count_nonzero(c.knots == x))
    c2, n_removed = c.remove_knot(x, times=m, tol=1e-9, return_count=True)
    assert n_removed == 0
    assert same(c2, c, atol=0)


@settings(derandomize=True, deadline=None, max_examples=40)
@given(case=curve_and_knot(), log_tol=st.floats(-3, 0.5), eps=st.floats(-4, -1))
def test_removal_respects_tolerance(case, log_tol, eps):
    """Insert, perturb by ~10**eps, remove within tol: the geometry moves by at most tol."""
    c, x, r = case
    knots, h = np.asarray(c.knots), np.asarray(c.homogeneous)
    for _ in range(r):
        knots, h = boehm_insert(c.degree, knots, h, x)
    rng = np.random.default_rng(len(knots))
    h = h.copy()
    h[:, : c.dim] += (
        10**eps
        * rng.normal(size=(h.shape[0], c.dim))
        * (h[:, c.dim :] if c.weights is not None else 1.0)
    )
    noisy = with_homogeneous(c, knots, h)
    tol = 10**log_tol
    out, n_removed = noisy.remove_knot(x, times=r, tol=tol, return_count=True)
    assert 0 <= n_removed <= r
    assert out.n_ctrl == noisy.n_ctrl - n_removed
    assert deviation(noisy, out) <= tol


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
@pytest.mark.parametrize("offset", [0.0, 100.0])
def test_tolerance_is_cartesian(kind, offset):
    """A removal that moves the geometry: allowed by a loose tol, refused by a tight one.

    The offset makes ``|P|_max`` large: the bound must still hold in Cartesian units.
    """
    rng = np.random.default_rng(7)
    p = 3
    c = make_curve(p, np.array([0, 0, 0, 0, 0.5, 1, 1, 1, 1.0]), 3, kind, rng).translate(
        [offset, 0, 0]
    )
    c = with_homogeneous(c, *boehm_insert(p, c.knots, np.asarray(c.homogeneous), 0.25))
    h = np.array(c.homogeneous)
    h[2, :3] += 1e-3 * (h[2, 3:] if kind != "bspline" else 1.0)
    c = with_homogeneous(c, c.knots, h)
    tight, n_tight = c.remove_knot(0.25, 1, tol=1e-7, return_count=True)
    assert n_tight == 0 and tight.allclose(c, atol=0)
    loose, n_loose = c.remove_knot(0.25, 1, tol=0.5, return_count=True)
    assert n_loose == 1
    dev = deviation(c, loose)
    assert 1e-6 < dev <= 0.5


def test_repeated_removal_budget_is_shared():
    """Successive removals add their errors: the total stays within tol."""
    rng = np.random.default_rng(2)
    p = 3
    c = make_curve(p, np.array([0, 0, 0, 0, 1, 1, 1, 1.0]), 2, "nurbs", rng)
    knots, h = np.asarray(c.knots), np.asarray(c.homogeneous)
    for _ in range(3):
        knots, h = boehm_insert(p, knots, h, 0.4)
    h = h + 1e-3 * rng.normal(size=h.shape) * np.array([1, 1, 0])
    noisy = with_homogeneous(c, knots, h)
    for tol in (1e-4, 3e-3, 1e-2, 0.1, 1.0):
        out, n = noisy.remove_knot(0.4, 3, tol=tol, return_count=True)
        assert deviation(noisy, out) <= tol
    assert noisy.remove_knot(0.4, 3, tol=1.0, return_count=True)[1] == 3


# -- discontinuities, unconditional removal, all knots ---------------------------------


def test_full_multiplicity_and_discontinuity():
    rng = np.random.default_rng(4)
    p = 2
    # C0 knot (multiplicity p): removable only if the curve is smoother there
    c = make_curve(p, np.array([0, 0, 0, 1, 1, 1.0]), 2, "nurbs", rng)
    k, h = np.asarray(c.knots), np.asarray(c.homogeneous)
    for _ in range(p + 1):
        k, h = boehm_insert(p, k, h, 0.5)
    d = with_homogeneous(c, k, h)  # multiplicity p + 1: a removable "discontinuity"
    back, n = d.remove_knot(0.5, p + 1, tol=1e-10, return_count=True)
    assert n == p + 1 and back.allclose(c, atol=1e-13)
    # a real jump cannot be removed
    cp = np.array([[0, 0], [1, 1], [2, 0], [2, 1], [3, 2], [4, 0.0]])
    jump = Curve(2, [0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1], cp)
    kept, n = jump.remove_knot(0.5, 1, tol=0.1, return_count=True)
    assert n == 0 and kept.allclose(jump, atol=0)
    # ... unless the tolerance covers the jump (the gap is |(2,1) - (2,0)| = 1)
    closed, n = jump.remove_knot(0.5, 1, tol=1.01, return_count=True)
    assert n == 1 and np.count_nonzero(closed.knots == 0.5) == 2


def test_infinite_tolerance_removes_unconditionally():
    rng = np.random.default_rng(8)
    c = make_curve(3, np.array([0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1.0]), 2, "bspline", rng)
    k, h, n = removal.remove_knot(
        3, c.knots, np.asarray(c.homogeneous), 0.5, 2, tol=math.inf, dim=2, n_weight_columns=0
    )
    assert n == 2 and k.tolist() == [0, 0, 0, 0, 0.5, 1, 1, 1, 1] and h.shape == (5, 2)


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_remove_all_removable_undoes_refinement(kind):
    rng = np.random.default_rng(9)
    p = 3
    c = make_curve(p, np.array([0, 0, 0, 0, 0.5, 1, 1, 1, 1.0]), 3, kind, rng)
    k, h = np.asarray(c.knots), np.asarray(c.homogeneous)
    for x in (0.125, 0.25, 0.25, 0.5, 0.5, 0.75, 0.875):
        k, h = boehm_insert(p, k, h, x)
    k2, h2, total = removal.remove_all_removable(
        p, k, h, tol=1e-9, dim=3, n_weight_columns=c.n_weight_columns
    )
    assert total == 7
    assert np.array_equal(k2, c.knots)
    np.testing.assert_allclose(h2, c.homogeneous, rtol=0, atol=1e-12)
    # with a 1-D (scalar) coefficient array as well
    k3, h3, total = removal.remove_all_removable(p, k, h[:, 0], tol=1e-9, dim=1, n_weight_columns=0)
    assert k3.size < k.size and h3.ndim == 1


# -- surfaces ----------------------------------------------------------------------


@pytest.mark.parametrize("axis", [0, 1])
@pytest.mark.parametrize("kind", [0, 1, 3])
def test_surface_removal(axis, kind):
    rng = np.random.default_rng(10 + axis + kind)
    p, q = 3, 2
    ku = np.array([0.0] * 4 + [0.5] + [1.0] * 4)
    kv = np.array([0.0] * 3 + [0.4] + [1.0] * 3)
    nu, nv = ku.size - p - 1, kv.size - q - 1
    cp = rng.normal(size=(nu, nv, 3))
    w = {0: None, 1: rng.uniform(0.5, 2, (nu, nv)), 3: rng.uniform(0.5, 2, (nu, nv, 3))}[kind]
    s = Surface((p, q), (ku, kv), cp, w)
    deg, kn = (p, q)[axis], (ku, kv)[axis]
    k2, h2 = kn, np.asarray(s.homogeneous)
    for _ in range(2):
        k2, h2 = boehm_insert(deg, k2, h2, 0.75, axis=axis)
    knots = (k2, kv) if axis == 0 else (ku, k2)
    s2 = Surface._from_homogeneous((p, q), knots, h2, 3, s.n_weight_columns)
    kw = {"u": 0.75} if axis == 0 else {"v": 0.75}
    back, n = s2.remove_knot(**kw, times=2, tol=1e-9, return_count=True)
    assert n == 2
    np.testing.assert_array_equal(back.knots[axis], kn)
    np.testing.assert_allclose(back.homogeneous, s.homogeneous, rtol=0, atol=1e-12)
    # spoil one row of the other direction: the knot is then not removable at all
    h3 = np.array(h2)
    idx = [slice(None)] * 3
    idx[axis] = 3  # a coefficient created by the insertion
    idx[1 - axis] = 1
    h3[tuple(idx)] *= 1.01
    s3 = Surface._from_homogeneous((p, q), knots, h3, 3, s.n_weight_columns)
    kept, n = s3.remove_knot(**kw, times=2, tol=1e-9, return_count=True)
    assert n == 0
    np.testing.assert_array_equal(kept.homogeneous, s3.homogeneous)


# -- errors and a peer ------------------------------------------------------------


def test_errors():
    c = Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 2], [2, 1], [3, 3]])
    with pytest.raises(ParameterError, match=r"u=0\.3 .*interior knots are \[0\.5\]"):
        c.remove_knot(0.3)
    with pytest.raises(ParameterError, match="u=1"):
        c.remove_knot(1.0)
    with pytest.raises(ParameterError, match="times"):
        c.remove_knot(0.5, times=0)
    with pytest.raises(ParameterError, match="tol"):
        c.remove_knot(0.5, tol=-1.0)


def test_matches_opencascade():
    geom = pytest.importorskip("OCP.Geom")
    coll = pytest.importorskip("OCP.OCP.collections")
    gp = pytest.importorskip("OCP.gp")
    rng = np.random.default_rng(12)
    p = 3
    c = make_curve(p, np.array([0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1.0]), 3, "nurbs", rng)
    k, h = boehm_insert(p, c.knots, np.asarray(c.homogeneous), 0.45)
    ins = with_homogeneous(c, k, h)
    n = ins.n_ctrl
    poles, ws = coll.Array1_gp_Pnt(1, n), coll.Array1_double(1, n)
    for i in range(n):
        poles.SetValue(i + 1, gp.gp_Pnt(*ins.control_points[i]))
        ws.SetValue(i + 1, float(ins.weights[i]))
    vals, mult = np.unique(k, return_counts=True)
    ks, ms = coll.Array1_double(1, vals.size), coll.Array1_int(1, vals.size)
    for i, (v, m) in enumerate(zip(vals, mult, strict=True)):
        ks.SetValue(i + 1, float(v))
        ms.SetValue(i + 1, int(m))
    occ = geom.Geom_BSplineCurve(poles, ws, ks, ms, p)
    assert occ.RemoveKnot(3, 0, 1e-9)  # knot 0.45 is the third distinct value
    ours, n_removed = ins.remove_knot(0.45, 1, tol=1e-9, return_count=True)
    assert n_removed == 1 and ours.n_ctrl == occ.NbPoles()
    occ_pts = np.array(
        [[occ.Pole(i).X(), occ.Pole(i).Y(), occ.Pole(i).Z()] for i in range(1, occ.NbPoles() + 1)]
    )
    np.testing.assert_allclose(ours.control_points, occ_pts, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("p", "knots", "x"),
    [
        (3, np.arange(10.0), 4.5),  # uniform unclamped
        (3, np.arange(10.0), 5.0),  # an existing knot: multiplicity 1 -> 3 -> 1
        (2, np.array([0, 0, 0, 1, 2, 3, 4, 5.0]), 2.5),  # clamped left only
    ],
)
def test_unclamped_removal_undoes_insertion(p, knots, x):
    rng = np.random.default_rng(13)
    c = make_curve(p, knots, 2, "nurbs", rng)
    k, h = np.asarray(c.knots), np.asarray(c.homogeneous)
    for _ in range(2):
        k, h = boehm_insert(p, k, h, x)
    back, n = with_homogeneous(c, k, h).remove_knot(x, 3, tol=1e-9, return_count=True)
    assert n == 2
    assert same(back, c, atol=1e-12)


@pytest.mark.parametrize("kind", [0, 1, 3])
def test_surface_removal_respects_tolerance(kind):
    """A perturbed surface: removal along v happens with a loose tol, and moves the
    surface (measured on a grid by the Cox-de Boor table) by at most tol."""
    rng = np.random.default_rng(20 + kind)
    p, q = 2, 3
    ku = np.array([0.0] * 3 + [0.5] + [1.0] * 3)
    kv = np.array([0.0] * 4 + [1.0] * 4)
    nu, nv = 4, 4
    cp = rng.normal(size=(nu, nv, 2))
    w = {0: None, 1: rng.uniform(0.5, 2, (nu, nv)), 3: rng.uniform(0.5, 2, (nu, nv, 2))}[kind]
    s = Surface((p, q), (ku, kv), cp, w)
    k2, h2 = boehm_insert(q, kv, np.asarray(s.homogeneous), 0.3, axis=1)
    h2 = h2 + 1e-3 * rng.normal(size=h2.shape) * (h2[..., 2:].mean() if kind else 1.0)
    noisy = Surface._from_homogeneous((p, q), (ku, k2), h2, 2, s.n_weight_columns)
    tight, n = noisy.remove_knot(v=0.3, times=1, tol=1e-6, return_count=True)
    assert n == 0
    out, n = noisy.remove_knot(v=0.3, times=1, tol=0.5, return_count=True)
    assert n == 1 and out.knots[1].tolist() == kv.tolist()
    x = samples(np.array([0.0, 0.3, 0.5, 1.0]))

    def grid(surf):
        bu = basis_table(surf.knots[0], surf.degrees[0], x)
        bv = basis_table(surf.knots[1], surf.degrees[1], x)
        hh = np.einsum("ai,bj,ijc->abc", bu, bv, np.asarray(surf.homogeneous))
        return hh if kind == 0 else hh[..., :2] / hh[..., 2:]

    dev = np.linalg.norm(grid(noisy) - grid(out), axis=-1).max()
    assert 1e-6 < dev <= 0.5


def test_exact_recomposition_uses_the_same_a58():
    # the linear-time exact removal of the product code runs the one A5.8 kernel with an
    # infinite budget: knots inserted by Boehm's formula (written above) come back out,
    # for a NURBS-like 4-column block and several knots of different multiplicity
    from gnurbs.algorithms._recompose import remove_exact_sorted

    rng = np.random.default_rng(8)
    p = 3
    knots = np.array([0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1.0])
    h = rng.normal(size=(6, 4))
    h[:, 3] = rng.uniform(0.5, 2.0, 6)
    k2, h2 = knots, h
    for x in (0.2, 0.3, 0.3, 0.7, 0.7, 0.7):
        k2, h2 = boehm_insert(p, k2, h2, x)
    xs, times = np.array([0.2, 0.3, 0.7]), np.array([1, 2, 3])
    kr, hr = remove_exact_sorted(p, k2, h2, xs, times)
    np.testing.assert_array_equal(kr, knots)
    np.testing.assert_allclose(hr, h, rtol=0, atol=1e-12)
    # the tolerance-checked path through the same kernel agrees
    kt, ht, n = removal.remove_knot(p, k2, h2, 0.7, 3, tol=1e-9, dim=3, n_weight_columns=1)
    assert n == 3
    kk, hh = remove_exact_sorted(p, k2, h2, np.array([0.7]), np.array([3]))
    np.testing.assert_array_equal(kt, kk)
    np.testing.assert_allclose(ht, hh, rtol=0, atol=1e-13)
