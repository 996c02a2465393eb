"""Periodic kernels (gnurbs.algorithms.periodic) against SciPy on the stored window.

The reference evaluates the stored window with SciPy's ``BSpline`` on the domain
``[a, b]``; a periodic spline evaluated at ``u`` outside is the window at
``a + (u - a) mod T``. Every operation must return a periodic window (cyclic
knots, wrapped rows) whose function equals the input's, and keep the seam
``C^r``: derivatives ``0..r`` at ``a`` from the right equal those at ``b`` from
the left.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from gnurbs.algorithms import periodic
from gnurbs.knots import cyclic_structure, periodic_window

SETTINGS = settings(max_examples=25, deadline=None)


def evaluate(p, knots, h, u, nu=0):
    """The window's function (SciPy) on its domain; ``u == b`` from the left."""
    t = np.asarray(knots, dtype=float)
    n = t.size - p - 1
    u = np.asarray(u, dtype=float)
    out = BSpline(t, h, p, extrapolate=False)(u, nu)
    end = u == t[n]
    if end.any():
        mirrored = BSpline(-t[::-1], h[::-1], p, extrapolate=False)(-u[end], nu)
        out[end] = mirrored * (-1) ** nu
    return out


def random_periodic(rng, p, m, n_period):
    a = float(rng.uniform(-1, 1))
    period = float(rng.uniform(0.5, 3))
    inner = np.sort(rng.uniform(a, a + period, n_period - m))
    t = np.concatenate([np.full(m, a), inner, [a + period]])
    knots = periodic_window(t, p)
    rows = rng.normal(size=(n_period, 3))
    n = knots.size - p - 1
    return knots, rows[np.arange(n) % n_period]


@st.composite
def periodic_splines(draw):
    p = draw(st.integers(1, 4))
    m = draw(st.integers(1, p))
    n_period = draw(st.integers(p + 1, p + 5))
    seed = draw(st.integers(0, 2**31 - 1))
    knots, h = random_periodic(np.random.default_rng(seed), p, m, n_period)
    return p, knots, h, seed


def same_function(p1, k1, h1, p2, k2, h2, rng):
    a, b = k1[p1], k1[k1.size - p1 - 1]
    u = np.concatenate([[a, b], rng.uniform(a, b, 40)])
    f1, f2 = evaluate(p1, k1, h1, u), evaluate(p2, k2, h2, u)
    assert np.max(np.abs(f1 - f2)) <= 1e-11 * max(1.0, np.abs(h1).max())


def check_seam(p, knots, h, continuity):
    a, b = knots[p], knots[knots.size - p - 1]
    scale = max(1.0, np.abs(h).max())
    for nu in range(continuity + 1):
        right = evaluate(p, knots, h, np.array([a]), nu)
        left = evaluate(p, knots, h, np.array([b]), nu)
        period = b - a
        assert np.allclose(right, left, rtol=0, atol=1e-9 * scale * (1 + 1 / period) ** nu)


def check_periodic(p, knots, h, continuity):
    s = periodic.seam(p, knots, h)
    assert s is not None, "the result must still be periodic"
    assert s.continuity == continuity
    check_seam(p, knots, h, continuity)
    return s


@given(periodic_splines())
@SETTINGS
def test_generated_windows_are_periodic_and_continuous(spline):
    p, knots, h, _ = spline
    m = int(np.count_nonzero(knots == knots[p]))
    check_periodic(p, knots, h, p - m)


@given(periodic_splines(), st.lists(st.floats(-5, 5), min_size=1, max_size=3))
@SETTINGS
def test_refine_keeps_function_and_periodicity(spline, values):
    p, knots, h, seed = spline
    s = periodic.seam(p, knots, h)
    a, b = knots[p], knots[knots.size - p - 1]
    x = a + np.mod(np.asarray(values) - a, b - a)  # distinct new values, off the old knots
    gaps = np.abs(np.concatenate([knots, x])[:, None] - x[None, :])
    assume(np.sum(gaps < 1e-6) == len(values) and np.all(np.abs(x - b) > 1e-6))
    k2, h2 = periodic.refine(p, knots, h, values, s)
    s2 = check_periodic(p, k2, h2, s.continuity)
    assert s2.n_period == s.n_period + len(values)
    same_function(p, knots, h, p, k2, h2, np.random.default_rng(seed))


def test_seam_insertion_lowers_continuity():
    knots, h = random_periodic(np.random.default_rng(5), 3, 1, 6)
    s = periodic.seam(3, knots, h)
    for times, expect in ((1, 1), (2, 0)):
        k2, h2 = periodic.insert_knot(3, knots, h, knots[3] - 2 * s.period, times, s)
        check_periodic(3, k2, h2, expect)
        same_function(3, knots, h, 3, k2, h2, np.random.default_rng(0))


@given(periodic_splines(), st.integers(1, 2))
@SETTINGS
def test_elevation_keeps_function_and_continuity(spline, times):
    p, knots, h, seed = spline
    s = periodic.seam(p, knots, h)
    p2, k2, h2 = periodic.elevate_degree(p, knots, h, times, s)
    assert p2 == p + times
    check_periodic(p2, k2, h2, s.continuity)
    same_function(p, knots, h, p2, k2, h2, np.random.default_rng(seed))


@given(periodic_splines(), st.floats(0.05, 0.95))
@SETTINGS
def test_removal_undoes_insertion(spline, where):
    p, knots, h, _ = spline
    s = periodic.seam(p, knots, h)
    a, b = knots[p], knots[knots.size - p - 1]
    u = a + where * (b - a) + 3 * (b - a)  # three periods away: taken modulo T
    k2, h2 = periodic.insert_knot(p, knots, h, u, 1, s)
    k3, h3, n = periodic.remove_knot(
        p, k2, h2, u, 1, periodic.seam(p, k2, h2), tol=1e-9, dim=3, n_weight_columns=0
    )
    assert n == 1
    assert k3.shape == knots.shape and np.allclose(k3, knots, atol=1e-12)
    assert np.allclose(h3, h, atol=1e-9)
    check_periodic(p, k3, h3, s.continuity)


@given(periodic_splines(), st.lists(st.floats(-3, 3), min_size=1, max_size=3, unique=True))
@SETTINGS
def test_split_pieces_cover_the_periods(spline, params):
    p, knots, h, seed = spline
    s = periodic.seam(p, knots, h)
    pieces = periodic.split_periodic(p, knots, h, params, s)
    a, period = knots[p], s.period
    wrapped = np.unique(periodic.wrap_knots(params, knots, p, knots.size - p - 1))
    assert len(pieces) == wrapped.size
    assert np.isclose(pieces[0][0][0], wrapped[0]) and np.isclose(
        pieces[-1][0][-1], wrapped[0] + period
    )
    rng = np.random.default_rng(seed)
    for kk, hh in pieces:
        lo, hi = kk[0], kk[-1]
        assert np.all(kk[: p + 1] == lo) and np.all(kk[-p - 1 :] == hi)  # clamped
        u = rng.uniform(lo, hi, 20)
        ref = evaluate(p, knots, h, a + np.mod(u - a, period))
        assert np.allclose(evaluate(p, kk, hh, u), ref, atol=1e-10 * max(1, np.abs(h).max()))


def test_splipy_split_counts_and_layout():
    # splipy test/curve_test.py::test_periodic_split: cubic, 7 distinct control points
    knots = np.array([-3, -2, -1, 0, 1, 2, 2.5, 4, 5, 6, 7, 8, 9, 9.5])
    assert cyclic_structure(knots, 3) == (7, 7.0)
    h = np.random.default_rng(1).normal(size=(7, 4))[[0, 1, 2, 3, 4, 5, 6, 0, 1, 2]]
    s = periodic.seam(3, knots, h)
    ((k1, h1),) = periodic.split_periodic(3, knots, h, [1.0], s)
    ((k2, h2),) = periodic.split_periodic(3, knots, h, [6.5], s)
    assert (len(h1), len(h2)) == (10, 11)
    assert periodic.seam(3, k1, h1) is None and periodic.seam(3, k2, h2) is None
    t = np.linspace(6.5, 8, 13)  # where all three agree (splipy's check)
    ref = evaluate(3, knots, h, np.where(t > 7, t - 7, t))
    assert np.allclose(evaluate(3, k1, h1, t), ref, atol=1e-13)
    assert np.allclose(evaluate(3, k2, h2, t), ref, atol=1e-13)


def test_close_and_continuity_of_a_clamped_circle():
    # the 9-point quadratic circle: clamped, first = last; C^0 seam, and only C^0
    s2 = np.sqrt(0.5)
    cp = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]])
    w = np.array([1, s2, 1, s2, 1, s2, 1, s2, 1])
    h = np.column_stack([cp * w[:, None], w])
    knots = np.array([0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4], dtype=float)
    k, hh = periodic.close(2, knots, h, continuity=0, tol=1e-12, dim=2, n_weight_columns=1)
    # splipy's circle basis: BSplineBasis(3, [-1, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5], periodic=0)
    assert k.tolist() == [-1, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5]
    assert periodic.seam(2, k, hh) == periodic.Seam(8, 4.0, 0, 1)
    with pytest.raises(Exception, match="C\\^1"):
        periodic.close(2, knots, h, continuity=1, tol=1e-9, dim=2, n_weight_columns=1)


def test_close_raises_continuity_of_a_smooth_seam():
    rng = np.random.default_rng(3)
    knots, h = random_periodic(rng, 3, 1, 6)  # C^2 seam
    ((kc, hc),) = periodic.split_periodic(3, knots, h, [knots[3]], periodic.seam(3, knots, h))
    k2, h2 = periodic.close(3, kc, hc, continuity=2, tol=1e-9, dim=3, n_weight_columns=0)
    assert np.allclose(k2, knots, atol=1e-12) and np.allclose(h2, h, atol=1e-9)
