"""The Curve/Surface methods delegate to the toolkit functions (same results, bit for bit)."""

from __future__ import annotations

import numpy as np
import pytest

import gnurbs
from gnurbs.toolkit import (
    derivative_curve,
    derivative_surface,
    parameter_at_length,
    project_curve,
    project_surface,
)


def test_curve_methods() -> None:
    c = gnurbs.circle([0, 0, 0], 1.5)
    q = np.random.default_rng(0).normal(size=(20, 3))
    for a, b in zip(c.project(q), project_curve(c, q), strict=True):
        np.testing.assert_array_equal(a, b)
    assert c.derivative(2).allclose(derivative_curve(c, 2), atol=0)
    s = np.linspace(0, 3 * np.pi, 7)
    np.testing.assert_array_equal(c.parameter_at_length(s), parameter_at_length(c, s))


def test_surface_methods() -> None:
    s = gnurbs.torus([0, 0, 0], 2.0, 0.5)
    q = np.random.default_rng(1).normal(size=(20, 3))
    for a, b in zip(s.project(q), project_surface(s, q), strict=True):
        np.testing.assert_array_equal(a, b)
    d = s.derivative(1, 1)
    u, v = np.array([0.1, 0.7]), np.array([0.3, 0.9])
    np.testing.assert_array_equal(d.evaluate(u, v), derivative_surface(s, 1, 1).evaluate(u, v))


def test_unregistered_method_names_the_toolkit() -> None:
    from gnurbs.core.curve import toolkit_method

    with pytest.raises(gnurbs.OperationError, match="gnurbs.toolkit"):
        toolkit_method("Curve.no_such_method")
