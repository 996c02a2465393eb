"""optimize: NaN/inf is never convergence, options and constraints are checked first (issue 13)."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

import gnurbs
from gnurbs import GnurbsError, ParameterError, ShapeError
from gnurbs import energy as E
from gnurbs.optimize import minimize

CURVE = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
MIDDLE = {"control_points": np.array([False, True, False])}


def _sag(g):
    return jnp.sum(g.evaluate(jnp.linspace(0.0, 1.0, 5))[:, 1] ** 2)


@pytest.mark.parametrize("method", ["cg", "lbfgs"])
def test_nan_energy_is_not_convergence(method):
    r = minimize(lambda g: _sag(g) * jnp.nan, CURVE, method=method)
    assert not r.converged
    assert r.report.stop_reason == "non-finite energy (nan) after 0 steps: the energy is nan"
    assert r.n_iterations == 0


@pytest.mark.parametrize("method", ["cg", "lbfgs"])
def test_nan_target_stops_at_the_first_outer_iteration_naming_the_constraint(method):
    # a hand-made constraint (point_constraint itself refuses a NaN target, see below)
    nan_point = E.Constraint(lambda g: g.evaluate(jnp.array([0.5]))[0] - jnp.nan, name="nanpoint")
    r = minimize(_sag, CURVE, method=method, constraints=[nan_point], max_outer=30)
    assert not r.converged
    assert r.report.n_outer == 1  # not all 30 outer iterations
    assert r.report.stop_reason.endswith("constraints[0] (nanpoint) residual is nan")


def test_infinite_gradient_stops_with_the_reason():
    # sqrt(y - 0.5) has its minimum 0 at y = 0.5, where the gradient is infinite
    r = minimize(lambda g: jnp.sqrt(g.control_points[1, 1] - 0.5), CURVE, free=MIDDLE)
    assert not r.converged
    assert r.report.stop_reason.startswith("non-finite gradient (entry 1 of 2 is inf)")
    assert r.geometry.control_points[1, 1] == pytest.approx(0.5, abs=1e-12)


def test_lbfgs_trial_point_in_a_nan_region_is_not_convergence():
    r = minimize(
        lambda g: jnp.sqrt(g.control_points[1, 1] - 0.5), CURVE, free=MIDDLE, method="lbfgs"
    )
    assert not r.converged
    assert "non-finite" in r.report.stop_reason


@pytest.mark.parametrize(
    ("options", "error", "pattern"),
    [
        ({"max_iterations": 1.5}, ParameterError, r"^max_iterations must be an integer"),
        ({"max_iterations": -1}, ParameterError, r"^max_iterations must be >= 0: got -1$"),
        ({"max_iterations": 10**12}, ParameterError, r"^max_iterations must be <= 10000000"),
        ({"max_outer": 0}, ParameterError, r"^max_outer must be >= 1"),
        ({"gtol": float("nan")}, ParameterError, r"^gtol must be a finite real number: got nan"),
        ({"ftol": -1.0}, ParameterError, r"^ftol must be >= 0.0: got -1.0"),
        ({"ctol": "1e-9"}, ParameterError, r"^ctol must be a real number: got str"),
        ({"penalty": 0.0}, ParameterError, r"^penalty must be > 0.0: got 0.0"),
        (
            {"weight_floor": np.float64(-1.0)},
            ParameterError,
            r"^weight_floor must be > 0.0: got -1.0$",
        ),
        ({"knot_gap": 1.0}, ParameterError, r"^knot_gap must be in \(0, 1\): got 1.0"),
        ({"method": "newton"}, ParameterError, r"^method must be one of"),
        ({"callback": 3}, ParameterError, r"^callback must be callable"),
        ({"constraints": [3]}, ParameterError, r"^constraints\[0\] must be a callable constraint"),
        (
            {"constraints": E.point_constraint([1.0, 0.0], 0.5)},
            ParameterError,
            "wrap one in a list",
        ),
        (
            {"constraints": [E.point_constraint([1.0, 0.0], 1.5)]},
            ParameterError,
            r"^constraints\[0\]: u must be in the domain \[0.0, 1.0\]: got 1.5$",
        ),
        (
            {"constraints": [E.point_constraint([1.0, 0.0, 0.0], 0.5)]},
            ShapeError,
            r"^constraints\[0\]: target must have the geometry's dimension 2: got 3 values$",
        ),
        (
            {"constraints": [E.point_constraint([1.0, 0.0], 0.5, 0.5)]},
            ParameterError,
            r"^constraints\[0\]: v must be None for a curve",
        ),
    ],
)
def test_bad_options_raise_before_any_work(options, error, pattern):
    with pytest.raises(error, match=pattern):
        minimize(_sag, CURVE, **options)


def test_optimize_refuses_a_non_callable_energy():
    with pytest.raises(ParameterError, match="^energy must be a callable"):
        minimize(3.0, CURVE)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("args", "pattern"),
    [
        (([float("nan"), 0.0], 0.5), r"^target must be finite: target\[0\]=nan$"),
        (([1.0, 0.0], float("inf")), r"^u must be a finite real number: got inf$"),
        (([1.0 + 1j, 0.0], 0.5), r"^target must be real numbers: got a complex value$"),
        (([1.0, 0.0], 0.5, float("nan")), r"^v must be a finite real number: got nan$"),
    ],
)
def test_point_constraint_parameters_are_checked_when_built(args, pattern):
    with pytest.raises(GnurbsError, match=pattern):
        E.point_constraint(*args)


def test_normal_constraint_parameters_are_checked_when_built():
    with pytest.raises(ParameterError, match=r"^target must be a nonzero 3-vector"):
        E.normal_constraint([0.0, 0.0, 0.0], 0.5, 0.5)
    with pytest.raises(ParameterError, match=r"^u must be a finite real number: got nan"):
        E.normal_constraint([0.0, 0.0, 1.0], float("nan"), 0.5)
