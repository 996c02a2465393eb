"""Checks of :func:`gnurbs.optimize.optimize`'s arguments and of non-finite terms.

:func:`validate_options` refuses bad options before anything is traced or
compiled (limits in ``docs/limits.md``); :func:`validate_constraints` refuses
objects that are not constraints and lets a :class:`~gnurbs.energy.Constraint`
check its parameters against the geometry (a point constraint outside the
domain, of the wrong dimension); :func:`diagnose` names the term (the energy,
or constraint ``i``) whose value is NaN or infinite when the optimizer stops
on a non-finite value.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .._errors import ParameterError
from .._guards import MAX_ITERATIONS, bounded_int, finite_scalar

__all__ = ["validate_options", "validate_constraints", "diagnose", "MAX_OUTER"]

MAX_OUTER = 10**4
"""Largest ``max_outer`` (augmented Lagrangian outer iterations)."""

_METHODS = ("cg", "lbfgs")


def validate_options(
    *,
    energy: Any,
    method: Any,
    max_iterations: Any,
    gtol: Any,
    ftol: Any,
    weight_floor: Any,
    knot_gap: Any,
    ctol: Any,
    max_outer: Any,
    penalty: Any,
    callback: Any,
) -> None:
    """Raise :class:`~gnurbs.ParameterError` naming the first bad option.

    Parameters
    ----------
    energy, method, max_iterations, gtol, ftol, weight_floor, knot_gap : Any
        The options of :func:`gnurbs.optimize.minimize`, as given.
    ctol, max_outer, penalty, callback : Any
        The same.

    Examples
    --------
    >>> validate_options(energy=abs, method="cg", max_iterations=-1, gtol=1e-10, ftol=0.0,
    ...     weight_floor=1e-4, knot_gap=1e-6, ctol=1e-10, max_outer=30, penalty=10.0,
    ...     callback=None)
    Traceback (most recent call last):
    ...
    gnurbs._errors.ParameterError: max_iterations must be >= 0: got -1

    """
    if not callable(energy):
        raise ParameterError(
            f"energy must be a callable energy(geometry) -> scalar: got {type(energy).__name__}"
        )
    if method not in _METHODS:
        raise ParameterError(f"method must be one of {_METHODS}: got {method!r}")
    bounded_int(max_iterations, "max_iterations", high=MAX_ITERATIONS, limit_name="MAX_ITERATIONS")
    bounded_int(max_outer, "max_outer", low=1, high=MAX_OUTER, limit_name="MAX_OUTER")
    for name, value in (("gtol", gtol), ("ftol", ftol), ("ctol", ctol)):
        finite_scalar(value, name, low=0.0)
    finite_scalar(weight_floor, "weight_floor", low=0.0, low_open=True)
    finite_scalar(penalty, "penalty", low=0.0, low_open=True)
    gap = finite_scalar(knot_gap, "knot_gap", low=0.0, low_open=True)
    if not gap < 1:
        raise ParameterError(f"knot_gap must be in (0, 1): got {gap}")
    if callback is not None and not callable(callback):
        raise ParameterError(f"callback must be callable or None: got {type(callback).__name__}")


def validate_constraints(constraints: Any, geometry: Any) -> tuple[Callable[[Any], Any], ...]:
    """The constraints as a tuple, each callable; each constraint's own ``check`` runs first.

    Parameters
    ----------
    constraints : sequence of callable
    geometry : Curve or Surface

    Returns
    -------
    tuple of callable
    """
    if callable(constraints) or isinstance(constraints, str | bytes):
        raise ParameterError(
            "constraints must be a sequence of constraints (wrap one in a list): got "
            f"{type(constraints).__name__}"
        )
    try:
        items = tuple(constraints)
    except TypeError:
        raise ParameterError(
            f"constraints must be a sequence of callables: got {type(constraints).__name__}"
        ) from None
    for i, c in enumerate(items):
        if not callable(c):
            raise ParameterError(
                f"constraints[{i}] must be a callable constraint (e.g. "
                f"gnurbs.energy.point_constraint): got {type(c).__name__} {c!r:.60}"
            )
        check = getattr(c, "check", None)
        if callable(check):
            check(geometry, name=f"constraints[{i}]")
    return items


def _describe(value: Any) -> str:
    a = np.asarray(value, dtype=np.float64)
    bad = a[~np.isfinite(a)]
    return str(float(bad.reshape(-1)[0])) if bad.size else ""


def diagnose(energy: Any, constraints: Sequence[Any], geometry: Any) -> str:
    """Which term is not finite at ``geometry``: ``"energy is nan"``, ``"constraints[1] ..."``.

    Evaluates each term once, eagerly (only after the optimizer stopped).
    Returns ``""`` when every value is finite (then a gradient was not).

    Parameters
    ----------
    energy : callable
    constraints : sequence of callable
    geometry : Curve or Surface
        Where the run stopped.

    Returns
    -------
    str
        The first non-finite term, or ``""``.
    """
    try:
        bad = _describe(energy(geometry))
    except Exception as exc:  # noqa: BLE001 - a diagnosis must not raise
        return f"energy raised {type(exc).__name__}"
    if bad:
        return f"the energy is {bad}"
    for i, c in enumerate(constraints):
        try:
            bad = _describe(c(geometry))
        except Exception as exc:  # noqa: BLE001
            return f"constraints[{i}] raised {type(exc).__name__}"
        if bad:
            name = getattr(c, "name", None) or getattr(c, "__name__", type(c).__name__)
            return f"constraints[{i}] ({name}) residual is {bad}"
    return ""
