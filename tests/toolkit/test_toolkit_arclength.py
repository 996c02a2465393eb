"""Arc length: exact circle, helix (closed form), equally spaced points, unit-speed refit."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

import gnurbs
from gnurbs.toolkit import (
    arc_length_parameterization,
    equally_spaced,
    interpolate,
    parameter_at_length,
)


def test_circle_parameter_at_length_is_the_angle() -> None:
    r = 2.5
    c = gnurbs.circle([0, 0], r)
    assert abs(c.arc_length() - 2 * np.pi * r) < 1e-13
    theta = np.linspace(0, 2 * np.pi, 25)
    u = parameter_at_length(c, r * theta)
    x = c.evaluate(u)
    np.testing.assert_allclose(x, r * np.c_[np.cos(theta), np.sin(theta)], atol=1e-12)


def test_helix_length_closed_form() -> None:
    """A helix interpolated at 400 points: length and parameter at length within 1e-9."""
    a, b = 1.0, 0.3
    t = np.linspace(0, 4 * np.pi, 400)
    c = interpolate(np.c_[a * np.cos(t), a * np.sin(t), b * t], 5)
    speed = np.hypot(a, b)
    assert abs(c.arc_length() - 4 * np.pi * speed) < 1e-9
    s = np.linspace(0, 4 * np.pi * speed, 17)
    x = c.evaluate(parameter_at_length(c, s))
    th = s / speed
    np.testing.assert_allclose(x, np.c_[a * np.cos(th), a * np.sin(th), b * th], atol=1e-8)


def _quad_length(c, a: float, b: float) -> float:
    """Reference arc length by adaptive quadrature (scipy.integrate.quad)."""
    val, _ = quad(
        lambda u: float(np.linalg.norm(c.derivatives([u], 1)[1][0])),
        a,
        b,
        epsabs=1e-13,
        epsrel=1e-12,
        limit=500,
        points=np.unique(c.knots)[1:-1],
    )
    return val


def test_equally_spaced_points_have_equal_arc_lengths() -> None:
    c = interpolate([[0, 0], [1, 2], [3, 3], [4, 0], [6, 1]], 3)
    u, x = equally_spaced(c, 9)
    pieces = [_quad_length(c, u[i], u[i + 1]) for i in range(8)]
    np.testing.assert_allclose(pieces, _quad_length(c, 0, 1) / 8, rtol=1e-9)
    np.testing.assert_allclose(x, c.evaluate(u), atol=0)


def test_arc_length_parameterization_has_unit_speed() -> None:
    c = gnurbs.ellipse([0, 0], 2.0, 1.0)
    d = arc_length_parameterization(c, tolerance=1e-4)
    length = _quad_length(c, 0, 1)
    assert abs(d.domain[1] - length) < 1e-9 * length
    s = np.linspace(0, d.domain[1], 301)
    np.testing.assert_allclose(d.evaluate(s), c.evaluate(parameter_at_length(c, s)), atol=1e-4)
    speed = np.linalg.norm(d.derivatives(s, 1)[1], axis=1)
    assert np.abs(speed - 1).max() < 1e-2


def test_bad_lengths() -> None:
    c = gnurbs.line([0, 0], [1, 0])
    with pytest.raises(gnurbs.ParameterError, match=r"\[0, L\]"):
        parameter_at_length(c, 2.0)
    with pytest.raises(gnurbs.ParameterError, match="n must"):
        equally_spaced(c, 1)
