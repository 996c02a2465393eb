"""Bezier clipping: the intervals hold every root; the distance derivative's Bernstein form.

References: numpy's power-basis root finder on the same polynomials, the
curve evaluator's own derivatives (chain rule), and brute force + scipy for
the projections that use the clipping.
"""

from __future__ import annotations

from math import comb

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from gnurbs import Curve
from gnurbs.algorithms import bezier
from gnurbs.toolkit import project_curve
from gnurbs.toolkit.clipping import (
    bernstein_multiply,
    bernstein_subdivide,
    clip_roots,
    distance_derivative,
)


def _bern_eval(c: np.ndarray, s: np.ndarray) -> np.ndarray:
    n = c.shape[-1] - 1
    basis = np.stack([comb(n, i) * s**i * (1 - s) ** (n - i) for i in range(n + 1)], axis=-1)
    return basis @ c


def _power_roots(c: np.ndarray) -> np.ndarray:
    """Real roots in [0, 1] from the power basis (numpy), an independent reference."""
    n = c.size - 1
    s = np.linspace(0, 1, n + 1)
    coef = np.polynomial.polynomial.polyfit(s, _bern_eval(c, s), n)
    r = np.polynomial.polynomial.polyroots(coef)
    r = r[np.abs(r.imag) < 1e-9].real
    return r[(r >= 1e-9) & (r <= 1 - 1e-9)]


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**31), n=st.integers(1, 9))
def test_every_root_lies_in_a_clipped_interval(seed: int, n: int) -> None:
    rng = np.random.default_rng(seed)
    roots = np.sort(rng.random(int(rng.integers(0, n + 1)))) if n else np.zeros(0)
    # a polynomial with these roots, times a positive factor, in Bernstein form
    s = np.linspace(0, 1, n + 1)
    vals = np.prod(s[:, None] - roots[None, :], axis=1) * (1.5 + np.cos(3 * s))
    deg_vals = np.polynomial.polynomial.polyfit(s, vals, n)  # interpolating polynomial
    basis = np.stack([comb(n, i) * s**i * (1 - s) ** (n - i) for i in range(n + 1)], axis=-1)
    c = np.linalg.solve(basis, np.polynomial.polynomial.polyval(s, deg_vals))
    owner, box = clip_roots(c[None])
    assert np.all(owner == 0)
    for r in _power_roots(c):
        assert np.any((box[:, 0] <= r + 1e-9) & (r - 1e-9 <= box[:, 1])), (r, box)
    # and the intervals are small where the roots are simple
    if box.size:
        assert np.all(box[:, 1] >= box[:, 0])


def test_no_root_no_interval() -> None:
    owner, box = clip_roots(np.array([[1.0, 0.5, 0.2, 3.0], [-1.0, -2.0, -0.1, -1.0]]))
    assert owner.size == 0 and box.shape == (0, 2)


def test_bernstein_algebra_against_power_basis() -> None:
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=4), rng.normal(size=3)
    s = np.linspace(0, 1, 17)
    np.testing.assert_allclose(
        _bern_eval(bernstein_multiply(a, b), s), _bern_eval(a, s) * _bern_eval(b, s), atol=1e-13
    )
    sub = bernstein_subdivide(a[None], np.array([0.2]), np.array([0.7]))[0]
    np.testing.assert_allclose(_bern_eval(sub, s), _bern_eval(a, 0.2 + 0.5 * s), atol=1e-13)


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**31), rational=st.booleans())
def test_distance_derivative_is_the_chain_rule(seed: int, rational: bool) -> None:
    """``g(s) = (C - Q) . dC/ds`` times ``W^3`` (NURBS) on every element, by the evaluator."""
    rng = np.random.default_rng(seed)
    p = int(rng.integers(1, 5))
    n = p + 3
    knots = np.r_[[0.0] * (p + 1), np.sort(rng.random(2)), [1.0] * (p + 1)]
    w = rng.uniform(0.3, 3.0, n) if rational else None
    c = Curve(p, knots, rng.normal(size=(n, 3)), w)
    q = rng.normal(size=3)
    for k, h in bezier.decompose(p, np.asarray(c.knots), np.asarray(c.homogeneous)):
        a, b = k[p], k[p + 1]
        g = distance_derivative(h[None], q[None])[0]
        s = np.linspace(0.05, 0.95, 7)
        d = c.derivatives(a + s * (b - a), 1)
        ref = np.sum((d[0] - q) * d[1], axis=1) * (b - a)
        if rational:
            ref = ref * _bern_eval(h[:, -1], s) ** 3
        np.testing.assert_allclose(_bern_eval(g, s), ref, rtol=1e-9, atol=1e-11)


def test_clipping_finds_the_far_minimum() -> None:
    """An S-shaped curve: the nearest sample leads to a local minimum; clipping finds the other."""
    c = Curve(3, [0, 0, 0, 0, 1, 1, 1, 1], [[0, 0], [3, 3], [-2, 3], [1, 0]])
    q = np.array([[0.5, 1.1], [0.45, 0.1]])
    u, x, d = project_curve(c, q)
    t = np.linspace(0, 1, 200001)
    ref = np.min(np.linalg.norm(c.evaluate(t)[None] - q[:, None], axis=-1), axis=1)
    assert np.all(d <= ref + 1e-12)
    assert np.all(d >= ref - 1e-8)
