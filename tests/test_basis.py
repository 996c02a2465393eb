"""Basis functions, derivatives, design matrices and Bernstein polynomials.

Reference values come from the recursive Cox-de Boor formula and its
derivative formula (``tests/reference.py``, P&T eq. 2.5 and 2.9), exact
rational arithmetic, finite differences, and closed forms.
"""

from __future__ import annotations

from fractions import Fraction
from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gnurbs import basis, knots
from reference import central_difference, cox_de_boor, cox_de_boor_derivative


@st.composite
def knot_vectors(draw, max_degree=5):
    """(degree, knots, u): a knot vector with interior multiplicities up to degree + 1."""
    p = draw(st.integers(0, max_degree))
    n_int = draw(st.integers(0, 5))
    vals = sorted(draw(st.lists(st.integers(1, 19), min_size=n_int, max_size=n_int, unique=True)))
    mults = [draw(st.integers(1, p + 1)) for _ in vals]
    clamped = draw(st.booleans())
    inner = np.repeat(np.array(vals, dtype=float) / 20.0, mults)
    if clamped:
        kv = np.concatenate([[0.0] * (p + 1), inner, [1.0] * (p + 1)])
    else:
        lo = -np.arange(p + 1, 0, -1) / 10.0
        hi = 1.0 + np.arange(1, p + 2) / 10.0
        kv = np.concatenate([lo, [0.0], inner, [1.0], hi])
        # domain of the unclamped vector: [kv[p], kv[n_ctrl]]
    a, b = knots.domain(kv, p)
    fr = draw(st.lists(st.floats(0, 1), min_size=1, max_size=6))
    u = np.concatenate([a + (b - a) * np.array(fr), [a, b]])
    return p, kv, u


SETTINGS = settings(derandomize=True, deadline=None, max_examples=60)


@SETTINGS
@given(knot_vectors())
def test_partition_of_unity_and_nonnegativity(case):
    p, kv, u = case
    vals, _ = basis.basis_functions(kv, p, u)
    assert vals.shape == (u.size, p + 1)
    assert np.all(vals >= 0.0)
    np.testing.assert_allclose(vals.sum(axis=1), 1.0, rtol=0, atol=1e-14)


@SETTINGS
@given(knot_vectors(max_degree=4))
def test_basis_functions_match_cox_de_boor(case):
    p, kv, u = case
    vals, span = basis.basis_functions(kv, p, u)
    kl = list(kv)
    for i, x in enumerate(u):
        for j in range(p + 1):
            want = cox_de_boor(kl, p, span[i] - p + j, float(x))
            assert vals[i, j] == pytest.approx(want, abs=1e-14)


@SETTINGS
@given(knot_vectors(max_degree=4))
def test_local_support(case):
    # N_j is zero outside [knots[j], knots[j + p + 1]]: the non-zero functions
    # at u are among j = span - p .. span, and every other function vanishes.
    p, kv, u = case
    n_ctrl = kv.size - p - 1
    a = basis.design_matrix(kv, p, u).toarray()
    kl = list(kv)
    for i, x in enumerate(u):
        for j in range(n_ctrl):
            if not kv[j] <= x <= kv[j + p + 1]:
                assert a[i, j] == 0.0
                assert cox_de_boor(kl, p, j, float(x)) == 0.0


@SETTINGS
@given(knot_vectors())
def test_design_matrix_rows_and_agreement(case):
    p, kv, u = case
    a = basis.design_matrix(kv, p, u)
    assert a.shape == (u.size, kv.size - p - 1)
    dense = a.toarray()
    np.testing.assert_allclose(dense.sum(axis=1), 1.0, rtol=0, atol=1e-14)
    vals, span = basis.basis_functions(kv, p, u)
    for i in range(u.size):
        np.testing.assert_array_equal(dense[i, span[i] - p : span[i] + 1], vals[i])


@SETTINGS
@given(knot_vectors(max_degree=4), st.integers(0, 5))
def test_basis_derivatives_match_recursive_formula(case, n_derivs):
    p, kv, u = case
    ders, span = basis.basis_derivatives(kv, p, u, n_derivs)
    assert ders.shape == (n_derivs + 1, u.size, p + 1)
    kl = list(kv)
    # the smallest span length bounds the size of the derivatives
    h = np.diff(np.unique(kv)).min()
    for k in range(n_derivs + 1):
        scale = max(1.0, (p / h) ** k)
        for i, x in enumerate(u):
            for j in range(p + 1):
                want = cox_de_boor_derivative(kl, p, span[i] - p + j, float(x), k)
                assert ders[k, i, j] == pytest.approx(want, abs=1e-12 * scale)
    if n_derivs > p:
        assert np.all(ders[p + 1 :] == 0.0)


@SETTINGS
@given(knot_vectors(max_degree=4), st.integers(1, 3))
def test_design_matrix_derivative_agrees(case, deriv):
    p, kv, u = case
    dense = basis.design_matrix(kv, p, u, deriv=deriv).toarray()
    ders, span = basis.basis_derivatives(kv, p, u, deriv)
    for i in range(u.size):
        np.testing.assert_array_equal(dense[i, span[i] - p : span[i] + 1], ders[deriv, i])


@pytest.mark.parametrize("p", [1, 2, 3, 5])
def test_basis_derivatives_vs_finite_differences(p):
    kv = np.array([0] * (p + 1) + [0.2, 0.45, 0.45, 0.7] + [1] * (p + 1), dtype=float)
    n_ctrl = kv.size - p - 1
    u = np.array([0.1, 0.3, 0.55, 0.83])  # away from knots: the span is fixed near u

    def full(x, k=0):
        d, s = basis.basis_derivatives(kv, p, np.array([x]), k)
        out = np.zeros(n_ctrl)
        out[s[0] - p : s[0] + 1] = d[k, 0]
        return out

    for x in u:
        for k in range(1, p + 1):
            want = central_difference(lambda t, k=k: full(t, k - 1), x, 1e-4)
            np.testing.assert_allclose(full(x, k), want, rtol=1e-6, atol=1e-6 * (10 * p) ** k)


def test_basis_exact_rational_arithmetic():
    # Fractions through the naive recursion give exact values; the float kernel
    # is within one rounding of them.
    kv = [Fraction(x) for x in (0, 0, 0, 0, 1, 3, 3, 4, 4, 4, 4)]
    p = 3
    kvf = np.array([float(x) for x in kv])
    us = [Fraction(1, 2), Fraction(3, 1), Fraction(7, 2), Fraction(4, 1), Fraction(5, 3)]
    vals, span = basis.basis_functions(kvf, p, np.array([float(x) for x in us]))
    for i, x in enumerate(us):
        exact = [cox_de_boor(kv, p, span[i] - p + j, x) for j in range(p + 1)]
        assert sum(exact) == 1
        np.testing.assert_allclose(vals[i], [float(e) for e in exact], rtol=0, atol=2e-16)


def test_basis_by_hand_quadratic():
    # knots 0,0,0,1,2,3,3,3 (P&T Ex. 2.2 family): on [1,2), N_{2,2} = (-2u^2+6u-3)/2 ...
    kv = [0, 0, 0, 1, 2, 3, 3, 3]
    u = 1.5
    vals, span = basis.basis_functions(kv, 2, [u])
    assert span.tolist() == [3]
    n1 = (2 - u) ** 2 / 2
    n2 = (u * (2 - u) + (3 - u) * (u - 1)) / 2
    n3 = (u - 1) ** 2 / 2
    np.testing.assert_allclose(vals[0], [n1, n2, n3], rtol=0, atol=1e-16)


@SETTINGS
@given(st.integers(0, 12), st.lists(st.floats(0, 1), min_size=1, max_size=8))
def test_bernstein_closed_form(p, ts):
    t = np.array(ts)
    b = basis.bernstein(p, t)
    want = np.array([[comb(p, j) * x**j * (1 - x) ** (p - j) for j in range(p + 1)] for x in t])
    np.testing.assert_allclose(b, want, rtol=0, atol=1e-14 * 2**p)


def test_bernstein_is_bspline_on_bezier_knots():
    p = 4
    t = np.linspace(0, 1, 9)
    vals, _ = basis.basis_functions([0.0] * (p + 1) + [1.0] * (p + 1), p, t)
    np.testing.assert_allclose(basis.bernstein(p, t), vals, rtol=0, atol=1e-15)
