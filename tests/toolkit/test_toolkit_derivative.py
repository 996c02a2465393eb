"""Derivative curves and surfaces against the evaluator's derivatives (A3.2/A4.2) and scipy."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

import gnurbs
from gnurbs import Curve, Surface
from gnurbs.toolkit import derivative_curve, derivative_surface


def _curve(seed: int, kind: str) -> Curve:
    rng = np.random.default_rng(seed)
    p = int(rng.integers(1, 5))
    n = p + 4
    inner = np.sort(rng.random(n - p - 1))
    if p >= 2:
        inner[1] = inner[0]  # a double knot
    knots = np.r_[[0.0] * (p + 1), inner, [1.0] * (p + 1)]
    cp = rng.normal(size=(n, 3))
    w = {"bspline": None, "nurbs": rng.uniform(0.3, 3, n), "gnurbs": rng.uniform(0.3, 3, (n, 3))}[
        kind
    ]
    return Curve(p, knots, cp, w)


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
@pytest.mark.parametrize("seed", range(4))
def test_derivative_curve_evaluates_to_the_derivatives(kind: str, seed: int) -> None:
    c = _curve(seed, kind)
    u = np.linspace(0, 1, 57)
    ref = c.derivatives(u, 2)
    d1 = derivative_curve(c)
    scale = np.abs(ref[1]).max()
    np.testing.assert_allclose(d1.evaluate(u), ref[1], atol=1e-11 * scale)
    d2 = derivative_curve(c, 2)
    np.testing.assert_allclose(d2.evaluate(u), ref[2], atol=1e-10 * np.abs(ref[2]).max())
    assert d1.is_gnurbs == (kind == "gnurbs") and d1.is_rational == (kind != "bspline")
    if kind != "bspline":
        assert d1.degree == 2 * c.degree


def test_hodograph_matches_scipy() -> None:
    c = _curve(1, "bspline")
    ref = BSpline(np.asarray(c.knots), np.asarray(c.control_points), c.degree).derivative()
    d = derivative_curve(c)
    np.testing.assert_allclose(d.knots, ref.t, atol=0)
    np.testing.assert_allclose(d.control_points, ref.c[: d.n_ctrl], atol=1e-12)


def test_circle_derivative_is_the_rotated_speed() -> None:
    c = gnurbs.circle([0, 0], 1.5)
    d = derivative_curve(c)
    u = np.linspace(0, 1, 41)
    x, dx = c.evaluate(u), d.evaluate(u)
    np.testing.assert_allclose(np.sum(x * dx, axis=1), 0.0, atol=1e-12)  # tangent _|_ radius


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_surface_partials(kind: str) -> None:
    rng = np.random.default_rng(2)
    degs, n = (2, 3), (5, 6)
    knots = tuple(
        np.r_[[0.0] * (d + 1), np.sort(rng.random(m - d - 1)), [1.0] * (d + 1)]
        for d, m in zip(degs, n, strict=True)
    )
    w = {"bspline": None, "nurbs": rng.uniform(0.5, 2, n), "gnurbs": rng.uniform(0.5, 2, n + (3,))}[
        kind
    ]
    s = Surface(degs, knots, rng.normal(size=n + (3,)), w)
    u, v = rng.random(40), rng.random(40)
    ref = s.derivatives(u, v, 2)
    for a, b in ((1, 0), (0, 1), (1, 1)):
        ds = derivative_surface(s, a, b)
        np.testing.assert_allclose(
            ds.evaluate(u, v), ref[a, b], atol=1e-10 * np.abs(ref[a, b]).max()
        )


def test_bad_order() -> None:
    with pytest.raises(gnurbs.ParameterError, match="order"):
        derivative_curve(gnurbs.line([0, 0], [1, 1]), -1)
