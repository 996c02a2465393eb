"""The public API's entry points and deprecated aliases (CHANGELOG.md, docs/architecture.md)."""

from __future__ import annotations

import importlib

import jax.numpy as jnp
import numpy as np
import pytest

import gnurbs


def _problem() -> tuple[object, gnurbs.Curve, dict[str, np.ndarray]]:
    """Quadratic with its middle control point pulled to the x axis: the minimum is y = 0."""
    c = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]])

    def energy(g: gnurbs.Curve) -> object:
        return jnp.sum(g.evaluate(jnp.linspace(0, 1, 9))[:, 1] ** 2)

    return energy, c, {"control_points": np.array([False, True, False])}


def test_optimize_is_a_module_with_minimize() -> None:
    import gnurbs.optimize as opt

    assert isinstance(opt, type(importlib))
    assert gnurbs.optimize is opt
    assert gnurbs.minimize is opt.minimize
    assert opt.OptimizeResult.__name__ == "OptimizeResult"
    energy, c, free = _problem()
    r = gnurbs.minimize(energy, c, free=free)
    assert isinstance(r, opt.OptimizeResult)
    # the minimum of sum(y^2) with the ends on y = 0 has the middle control point on y = 0
    assert abs(float(r.geometry.control_points[1, 1])) < 1e-8


def test_calling_the_module_is_deprecated_and_gives_the_same_result() -> None:
    energy, c, free = _problem()
    want = gnurbs.minimize(energy, c, free=free)
    with pytest.warns(DeprecationWarning, match="gnurbs.minimize"):
        got = gnurbs.optimize(energy, c, free=free)  # type: ignore[operator]
    np.testing.assert_array_equal(got.geometry.control_points, want.geometry.control_points)
    from gnurbs.optimize import optimize as old  # the old function's name

    with pytest.warns(DeprecationWarning, match="gnurbs.minimize"):
        got = old(energy, c, free=free)
    np.testing.assert_array_equal(got.geometry.control_points, want.geometry.control_points)


def test_missing_optimize_attribute_raises_attribute_error() -> None:
    with pytest.raises(AttributeError, match="no_such_name"):
        _ = gnurbs.optimize.no_such_name  # type: ignore[attr-defined]


def test_precision_error_is_exported() -> None:
    from gnurbs._config import PrecisionError

    assert gnurbs.PrecisionError is PrecisionError
    assert issubclass(gnurbs.PrecisionError, gnurbs.GnurbsError)


def test_knots_and_basis_stay_public_modules() -> None:
    import gnurbs.basis
    import gnurbs.knots
    from gnurbs.core import basis as core_basis
    from gnurbs.core import knots as core_knots

    assert set(gnurbs.knots.__all__) == set(core_knots.__all__)
    assert set(gnurbs.basis.__all__) == set(core_basis.__all__)
    for name in core_knots.__all__:
        assert getattr(gnurbs.knots, name) is getattr(core_knots, name)
    # clamped uniform knots of 4 coefficients, degree 2: [0, 0, 0, 0.5, 1, 1, 1]
    np.testing.assert_array_equal(gnurbs.knots.clamped_uniform(4, 2), [0, 0, 0, 0.5, 1, 1, 1])
