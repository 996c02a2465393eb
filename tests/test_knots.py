"""Knot vectors: span search, constructors, parameterizations, periodic vectors.

Every expected value comes from a naive loop (``reference.naive_span``), a
hand computation of the textbook formula (Piegl & Tiller eq. 9.4-9.8) or a
geometric identity checked by evaluation.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gnurbs import Curve, knots
from gnurbs.knots import find_span
from reference import cox_de_boor, naive_span

# ---------------------------------------------------------------------------
# span search
# ---------------------------------------------------------------------------
SPAN_VECTORS = [
    (2, [0, 0, 0, 0.5, 1, 1, 1]),  # clamped
    (3, [0, 0, 0, 0, 0.3, 0.3, 0.3, 0.7, 1, 1, 1, 1]),  # interior knot of multiplicity p
    (2, [0, 1, 2, 3, 4, 5, 6, 7]),  # unclamped uniform
    (2, [0, 1, 2, 3, 3, 4, 5]),  # unclamped, repeated knot at the right end of the domain
    (2, [0, 1, 1, 1, 2, 3, 4]),  # unclamped, repeated knot at the left end of the domain
    (1, [0, 0, 0.5, 0.5, 1, 1]),  # multiplicity p + 1 (discontinuous)
    (3, list(knots.periodic_knots(5, 3))),  # periodic
    (0, [0, 0.25, 0.5, 1]),  # degree 0
]


@pytest.mark.parametrize(("degree", "kv"), SPAN_VECTORS)
def test_find_span_matches_naive_loop(degree, kv):
    kv = np.asarray(kv, dtype=float)
    a, b = knots.domain(kv, degree)
    inside = np.unique(kv[(kv >= a) & (kv <= b)])
    u = np.concatenate([np.linspace(a, b, 23), inside, [b, a]])
    got = find_span(kv, degree, u)
    want = [naive_span(list(kv), degree, float(x)) for x in u]
    assert got.tolist() == want
    # the span found contains the parameter and is not empty
    assert np.all(kv[got] <= u) and np.all(kv[got] < kv[got + 1])


def test_find_span_right_end_repeated_knot_is_last_nonempty_span():
    # domain [2, 3]; knots[3] == knots[4] == 3, so span 3 is empty: the end
    # belongs to span 2 (by hand).
    kv = np.array([0, 1, 2, 3, 3, 4, 5.0])
    assert find_span(kv, 2, np.array([3.0])).tolist() == [2]


@settings(derandomize=True, deadline=None, max_examples=60)
@given(
    degree=st.integers(0, 5),
    mults=st.lists(st.integers(1, 6), min_size=1, max_size=6),
    data=st.data(),
)
def test_find_span_property(degree, mults, data):
    mults = [min(m, degree + 1) for m in mults]
    vals = np.cumsum(
        data.draw(st.lists(st.integers(1, 4), min_size=len(mults), max_size=len(mults)))
    )
    kv = np.concatenate(
        [[0.0] * (degree + 1), np.repeat(vals[:-1], mults[:-1]), [vals[-1]] * (degree + 1)]
    )
    kv = kv.astype(float)
    a, b = knots.domain(kv, degree)
    u = np.concatenate([np.linspace(a, b, 9), np.unique(kv)])
    want = [naive_span(list(kv), degree, float(x)) for x in u]
    assert find_span(kv, degree, u).tolist() == want


# ---------------------------------------------------------------------------
# multiplicities and constructors
# ---------------------------------------------------------------------------
def test_unique_multiplicity_breakpoints():
    kv = [0, 0, 0, 0.25, 0.25, 0.5, 1, 1, 1]
    v, m = knots.unique_knots(kv)
    assert v.tolist() == [0, 0.25, 0.5, 1] and m.tolist() == [3, 2, 1, 3]
    assert knots.multiplicity(kv, 0.25) == 2 and knots.multiplicity(kv, 0.3) == 0
    assert knots.breakpoints(kv, 2).tolist() == [0, 0.25, 0.5, 1]
    assert knots.is_clamped(kv, 2) and not knots.is_clamped(np.arange(8.0), 2)


def test_clamped_uniform_by_hand():
    kv = knots.clamped_uniform(6, 2, (1.0, 5.0))
    # 6 - 2 = 4 spans of length 1 on [1, 5]
    assert kv.tolist() == [1, 1, 1, 2, 3, 4, 5, 5, 5]
    assert not kv.flags.writeable


def test_greville_by_hand():
    kv = [0, 0, 0, 0, 1, 2, 4, 4, 4, 4]
    g = knots.greville(kv, 3)
    want = [sum(Fraction(x) for x in kv[i + 1 : i + 4]) / 3 for i in range(6)]
    assert g.tolist() == pytest.approx([float(x) for x in want], abs=1e-15)


def test_greville_reproduces_linear_functions():
    # sum_i greville_i N_i(u) = u (linear precision of B-splines)
    kv = np.array([0, 0, 0, 0, 0.2, 0.5, 0.5, 0.9, 1, 1, 1, 1])
    g = knots.greville(kv, 3)
    c = Curve(3, kv, g[:, None])
    u = np.linspace(0, 1, 17)
    np.testing.assert_allclose(c.evaluate(u)[:, 0], u, rtol=0, atol=1e-15)


def test_averaging_knots_by_hand():
    t = [0.0, 0.1, 0.35, 0.5, 0.8, 1.0]
    p = 3
    kv = knots.averaging_knots(t, p)
    # P&T eq. 9.8: u_{j+p} = (t_j + ... + t_{j+p-1}) / p, j = 1..m-p-1 (m = 6)
    inner = [(0.1 + 0.35 + 0.5) / 3, (0.35 + 0.5 + 0.8) / 3]
    want = [0.0] * 4 + inner + [1.0] * 4
    np.testing.assert_allclose(kv, want, rtol=0, atol=1e-15)


def test_chord_length_parameters_by_hand():
    pts = [[0, 0], [3, 4], [3, 5], [0, 1]]
    d = [5.0, 1.0, 5.0]
    want = np.concatenate([[0], np.cumsum(d) / sum(d)])
    np.testing.assert_allclose(knots.chord_length_parameters(pts), want, rtol=0, atol=1e-15)


def test_centripetal_parameters_by_hand():
    pts = [[0, 0, 0], [0, 0, 4], [0, 9, 4], [1, 9, 4]]
    d = [2.0, 3.0, 1.0]  # square roots of the chord lengths 4, 9, 1
    want = [0, 2 / 6, 5 / 6, 1]
    assert d == [np.sqrt(4), np.sqrt(9), np.sqrt(1)]
    np.testing.assert_allclose(knots.centripetal_parameters(pts), want, rtol=0, atol=1e-15)


def test_uniform_parameters():
    np.testing.assert_array_equal(knots.uniform_parameters(5, (2, 4)), [2, 2.5, 3, 3.5, 4])


# ---------------------------------------------------------------------------
# reparameterization
# ---------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("degree", "kv"),
    [(3, [0, 0, 0, 0, 0.3, 0.3, 0.8, 1, 1, 1, 1]), (2, [0, 1, 2, 3, 4, 5, 6, 7])],
)
def test_reparameterize_traces_the_same_geometry(degree, kv):
    kv = np.asarray(kv, dtype=float)
    rng = np.random.default_rng(3)
    n_ctrl = kv.size - degree - 1
    pts = rng.normal(size=(n_ctrl, 3))
    w = rng.uniform(0.2, 5, n_ctrl)
    c = Curve(degree, kv, pts, w)
    new = knots.reparameterize(kv, degree, (-2.0, 5.0))
    c2 = Curve(degree, new, pts, w)
    assert c2.domain == (-2.0, 5.0)
    a, b = c.domain
    u = np.linspace(a, b, 31)
    u2 = -2.0 + (u - a) * 7.0 / (b - a)
    u2[-1] = 5.0
    scale = np.abs(pts).max()
    np.testing.assert_allclose(c2.evaluate(u2), c.evaluate(u), rtol=0, atol=1e-12 * scale)
    # derivatives scale by the chain rule: d/du2 = (b - a) / 7 d/du
    d1, d2 = c.derivatives(u[1:-1], 1)[1], c2.derivatives(u2[1:-1], 1)[1]
    np.testing.assert_allclose(d2, d1 * (b - a) / 7.0, rtol=1e-11, atol=1e-11 * scale)


# ---------------------------------------------------------------------------
# periodic vectors
# ---------------------------------------------------------------------------
@pytest.mark.parametrize(("n_unique", "degree"), [(4, 1), (5, 2), (6, 3), (7, 4), (8, 5)])
def test_periodic_knots_cyclic_relation(n_unique, degree):
    kv = knots.periodic_knots(n_unique, degree, (1.0, 3.0))
    n_ctrl = n_unique + degree
    assert kv.size == n_ctrl + degree + 1
    assert knots.domain(kv, degree) == pytest.approx((1.0, 3.0), abs=1e-15)
    period = 2.0
    np.testing.assert_allclose(kv[n_unique:] - kv[:-n_unique], period, rtol=0, atol=1e-14)
    assert knots.is_periodic(kv, degree)
    assert not knots.is_periodic(knots.clamped_uniform(n_ctrl, degree), degree)


@pytest.mark.parametrize(("n_unique", "degree"), [(5, 2), (6, 3), (7, 4)])
def test_periodic_curve_is_smooth_at_the_seam(n_unique, degree):
    kv = knots.periodic_knots(n_unique, degree)
    rng = np.random.default_rng(n_unique)
    base = rng.normal(size=(n_unique, 3))
    pts = np.concatenate([base, base[:degree]])  # wrapped control points
    wb = rng.uniform(0.2, 5, n_unique)
    w = np.concatenate([wb, wb[:degree]])
    c = Curve(degree, kv, pts, w)
    a, b = c.domain
    d_a = c.derivatives(np.array([a]), degree - 1)[:, 0]
    d_b = c.derivatives(np.array([b]), degree - 1)[:, 0]
    scale = np.abs(pts).max()
    for k in range(degree):
        # derivative k has magnitude ~ scale * n_unique**k
        tol = 1e-11 * scale * max(1.0, float(n_unique)) ** k
        np.testing.assert_allclose(d_b[k], d_a[k], rtol=0, atol=tol, err_msg=f"order {k}")
    assert c.is_closed


def test_basis_on_periodic_vector_matches_naive():
    kv = knots.periodic_knots(5, 3)
    u = np.linspace(0, 1, 11)
    c = Curve(3, kv, np.eye(8))
    got = c.evaluate(u)
    want = np.array([[cox_de_boor(list(kv), 3, j, float(x)) for j in range(8)] for x in u])
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-14)


def test_knot_gap_floor_is_a_fraction_of_the_domain_or_the_starting_gap():
    from gnurbs.knots import knot_gap_floor

    # unclamped cubic: domain (knots[3], knots[-4]) = (3, 6), length 3; 0.1 * 3 = 0.3
    k = [0, 1, 2, 3, 3.2, 4, 6, 7, 8, 9]
    gaps = [1, 1, 1, 0.2, 0.8, 2, 1, 1, 1]
    assert knot_gap_floor(k, 3, 0.1).tolist() == pytest.approx(
        [min(0.3, g) for g in gaps], abs=1e-15
    )
