"""Per-element Bezier extraction against scipy's B-splines and host evaluation."""

from __future__ import annotations

import numpy as np
import pytest
from energy_helpers import random_curve, random_surface
from scipy.interpolate import BSpline

from gnurbs.energy import elements, quadrature


def _bernstein(p, x):
    from math import comb

    return np.array([[comb(p, i) * t**i * (1 - t) ** (p - i) for i in range(p + 1)] for t in x])


@pytest.mark.parametrize("degree", [1, 2, 3, 4])
def test_extraction_reproduces_each_span(degree):
    rng = np.random.default_rng(degree)
    n_ctrl = degree + 4
    inner = np.sort(rng.uniform(0.1, 0.9, n_ctrl - degree - 1))
    knots = np.concatenate([[0.0] * (degree + 1), inner, [1.0] * (degree + 1)])
    coef = rng.normal(size=(n_ctrl, 2))
    m = np.asarray(elements.extraction_matrices(degree, knots, xp=np))
    sp = BSpline(knots, coef, degree)  # independent evaluation (de Boor in scipy)
    x = np.linspace(0, 1, 7)
    for e in range(n_ctrl - degree):
        a, b = knots[e + degree], knots[e + degree + 1]
        q = m[e] @ coef[e : e + degree + 1]
        np.testing.assert_allclose(_bernstein(degree, x) @ q, sp(a + (b - a) * x), atol=1e-13)


def test_extraction_of_a_bezier_is_identity():
    m = np.asarray(elements.extraction_matrices(3, np.array([0, 0, 0, 0, 2, 2, 2, 2.0]), xp=np))
    np.testing.assert_allclose(m[0], np.eye(4), atol=1e-14)


def test_bernstein_table_against_finite_differences():
    x = np.array([0.1, 0.45, 0.9])
    t = elements.bernstein_table(3, x, 2)
    np.testing.assert_allclose(t[0], _bernstein(3, x), atol=1e-15)
    h = 1e-5
    d1 = (_bernstein(3, x + h) - _bernstein(3, x - h)) / (2 * h)
    np.testing.assert_allclose(t[1], d1, atol=1e-8)


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_curve_samples_match_host_derivatives(kind):
    c = random_curve(2, degree=3, n_ctrl=7, dim=2, kind=kind)
    s = elements.curve_samples(c, quadrature.gauss_legendre(4), 3)
    u = np.asarray(s.u).ravel()
    ref = c.derivatives(u, 3)  # host path: searched spans, A2.3 + A4.2
    got = np.asarray(s.ders).reshape(ref.shape)
    for k in range(4):
        scale = np.abs(ref[k]).max()
        np.testing.assert_allclose(got[k], ref[k], atol=1e-13 * scale)
    assert float(np.sum(s.weights)) == pytest.approx(1.0, abs=1e-15)


@pytest.mark.parametrize("kind", ["nurbs", "gnurbs"])
def test_surface_samples_match_host_derivatives(kind):
    srf = random_surface(3, degrees=(3, 2), n_ctrl=(5, 4), kind=kind)
    s = elements.surface_samples(srf, quadrature.gauss_legendre(3), quadrature.gauss_legendre(2), 2)
    u, v, _ = np.broadcast_arrays(np.asarray(s.u), np.asarray(s.v), np.asarray(s.weights))
    ref = srf.derivatives(u.ravel(), v.ravel(), 2)
    got = np.asarray(s.ders).reshape(3, 3, -1, 3)
    for a in range(3):
        for b in range(3 - a):
            scale = np.abs(ref[a, b]).max()
            np.testing.assert_allclose(got[a, b], ref[a, b], atol=1e-12 * scale)
    assert float(np.sum(s.weights)) == pytest.approx(1.0, abs=1e-15)
