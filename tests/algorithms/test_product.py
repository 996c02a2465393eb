"""B-spline products (Taheri et al. Lemma 1 and 2): checked by exact arithmetic and by scipy."""

from __future__ import annotations

from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from exact import F, interpolate, spline
from gnurbs.algorithms.product import (
    bezier_product,
    bezier_product_tensor,
    multiply,
    multiply_tensor,
    product_knots,
)


def _random_knots(rng, degree, n_inner_distinct, max_mult, domain=(0.0, 1.0)):
    a, b = domain
    inner = np.sort(rng.uniform(a, b, n_inner_distinct))
    mults = rng.integers(1, max_mult + 1, n_inner_distinct)
    return np.concatenate([np.full(degree + 1, a), np.repeat(inner, mults), np.full(degree + 1, b)])


def test_lemma1_matches_exact_rationals():
    rng = np.random.default_rng(0)
    for p in range(0, 7):
        for q in range(0, 7):
            f = [F(int(x), 7) for x in rng.integers(-20, 20, p + 1)]
            g = [F(int(x), 5) for x in rng.integers(-20, 20, q + 1)]
            exact = [
                sum(
                    (
                        F(comb(p, j) * comb(q, k - j), comb(p + q, k)) * f[j] * g[k - j]
                        for j in range(max(0, k - q), min(p, k) + 1)
                    ),
                    F(0),
                )
                for k in range(p + q + 1)
            ]
            got = bezier_product(np.array([float(x) for x in f]), np.array([float(x) for x in g]))
            assert np.allclose(got, [float(x) for x in exact], rtol=1e-15, atol=1e-15)


def test_lemma1_tensor_rows_are_convex_weights():
    for p, q in [(1, 1), (2, 3), (5, 4)]:
        lam = bezier_product_tensor(p, q)
        # f = g = 1 gives h = 1: every output coefficient is a convex combination
        assert np.allclose(lam.sum(axis=(0, 1)), 1.0, rtol=0, atol=1e-15)


def test_product_knots_follow_continuity():
    # f: p=2 knot .3 (C1) and .5 twice (C0); g: q=3 knot .5 once (C2) and .7 twice (C1)
    kf = np.array([0, 0, 0, 0.3, 0.5, 0.5, 1, 1, 1.0])
    kg = np.array([0, 0, 0, 0, 0.5, 0.7, 0.7, 1, 1, 1, 1.0])
    k = product_knots(2, kf, 3, kg)
    r = 5
    expect = {0.0: r + 1, 0.3: r - 1, 0.5: r - 0, 0.7: r - 1, 1.0: r + 1}
    vals, counts = np.unique(k, return_counts=True)
    assert dict(zip(vals.tolist(), counts.tolist(), strict=True)) == expect


@settings(derandomize=True, deadline=None, max_examples=60)
@given(
    p=st.integers(1, 6),
    q=st.integers(1, 6),
    seed=st.integers(0, 2**32 - 1),
    n_f=st.integers(0, 4),
    n_g=st.integers(0, 4),
    shared=st.booleans(),
)
def test_product_evaluates_to_pointwise_product(p, q, seed, n_f, n_g, shared):
    rng = np.random.default_rng(seed)
    kf = _random_knots(rng, p, n_f, p)
    kg = kf.copy() if shared and p == q else _random_knots(rng, q, n_g, q)
    cf = rng.uniform(-2, 2, kf.size - p - 1)
    cg = rng.uniform(-2, 2, kg.size - q - 1)
    kh, ch = multiply(p, kf, cf, q, kg, cg)
    np.testing.assert_array_equal(kh, product_knots(p, kf, q, kg))
    u = np.concatenate([rng.uniform(0, 1, 200), np.unique(np.concatenate([kf, kg]))])
    # scipy evaluates right-continuously; compare away from discontinuities only: none here
    # because interior multiplicities are at most the degree (C0 or better)
    fu = BSpline(kf, cf, p, extrapolate=False)(np.minimum(u, np.nextafter(1.0, 0)))
    gu = BSpline(kg, cg, q, extrapolate=False)(np.minimum(u, np.nextafter(1.0, 0)))
    hu = BSpline(kh, ch, p + q, extrapolate=False)(np.minimum(u, np.nextafter(1.0, 0)))
    scale = max(1.0, float(np.abs(fu * gu).max()))
    assert np.abs(hu - fu * gu).max() <= 1e-13 * scale


def test_product_is_exact_in_rationals():
    """The float product agrees with the exact product coefficients (Fraction collocation)."""
    kf = [F(0)] * 3 + [F(1, 3), F(1, 2), F(1, 2)] + [F(1)] * 3
    kg = [F(0)] * 4 + [F(1, 2), F(3, 4)] + [F(1)] * 4
    cf = [F(1), F(-2, 3), F(5, 7), F(2), F(1, 9), F(-1)]
    cg = [F(3, 2), F(1), F(-1, 4), F(2, 5), F(7, 3), F(1, 2)]
    kh, ch = multiply(
        2, np.array(kf, float), np.array(cf, float), 3, np.array(kg, float), np.array(cg, float)
    )
    kh_exact = [F(x).limit_denominator(1000) for x in kh]
    exact = interpolate(kh_exact, 5, lambda u: spline(kf, 2, cf, u) * spline(kg, 3, cg, u))
    assert np.allclose(ch, [float(x) for x in exact], rtol=1e-14, atol=1e-14)


def test_vector_valued_columns_multiply_independently():
    rng = np.random.default_rng(3)
    kf = _random_knots(rng, 2, 3, 2)
    f = rng.normal(size=(kf.size - 3, 3))
    g = rng.normal(size=(kf.size - 3, 3))
    kh, h = multiply(2, kf, f, 2, kf, g)
    for c in range(3):
        _, hc = multiply(2, kf, f[:, c], 2, kf, g[:, c])
        np.testing.assert_allclose(h[:, c], hc, rtol=0, atol=1e-14)


def test_tensor_product_surfaces():
    rng = np.random.default_rng(5)
    ku = _random_knots(rng, 2, 2, 2)
    kv = _random_knots(rng, 3, 1, 2)
    kg_u = _random_knots(rng, 1, 2, 1)
    kg_v = np.array([0, 0, 1, 1.0])
    f = rng.normal(size=(ku.size - 3, kv.size - 4))
    g = rng.normal(size=(kg_u.size - 2, 2))
    (hu, hv), h = multiply_tensor((2, 3), (ku, kv), f, (1, 1), (kg_u, kg_v), g)
    u = rng.uniform(0, 0.999, 50)
    v = rng.uniform(0, 0.999, 50)

    def tp(ku_, kv_, p, q, c, u, v):
        from scipy.interpolate import NdBSpline

        return NdBSpline((ku_, kv_), c, (p, q))(np.stack([u, v], axis=-1))

    fv = tp(ku, kv, 2, 3, f, u, v)
    gv = tp(kg_u, kg_v, 1, 1, g, u, v)
    hvv = tp(hu, hv, 3, 4, h, u, v)
    assert np.abs(hvv - fv * gv).max() <= 1e-13 * max(1.0, np.abs(fv * gv).max())


def test_unclamped_factors_are_clamped_first():
    from gnurbs.knots import periodic_knots

    kf = np.asarray(periodic_knots(5, 2))
    cf = np.array([1.0, 2.0, -1.0, 0.5, 3.0, 1.0, 2.0])
    kg = np.array([0, 0, 0.5, 1, 1.0])
    cg = np.array([1.0, -1.0, 2.0])
    kh, ch = multiply(2, kf, cf, 1, kg, cg)
    u = np.linspace(0, 1, 101)[:-1]
    expect = BSpline(kf, cf, 2)(u) * BSpline(kg, cg, 1)(u)
    np.testing.assert_allclose(BSpline(kh, ch, 3)(u), expect, rtol=0, atol=1e-13)


def test_mismatched_domains_raise():
    from gnurbs import OperationError

    with pytest.raises(OperationError, match="share their domain"):
        multiply(1, np.array([0, 0, 1, 1.0]), np.ones(2), 1, np.array([0, 0, 2, 2.0]), np.ones(2))
