"""Shared machinery of the fuzz suite: run one case, check its outcome, tally counts and times.

A case is a zero-argument callable. It passes when it returns a value whose
geometry and arrays are all finite, or raises a :class:`gnurbs.GnurbsError`
(a ``ValueError`` subclass); any other exception, a NaN or infinity in the
result, or a run past ``TIME_BOUND_S`` fails it. ``TALLY`` keeps, per suite,
the number of cases, the number that raised a gnurbs error and the slowest
case; ``tests/fuzz/conftest.py`` prints it at the end of the session.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

import gnurbs
from gnurbs import Curve, GnurbsError, Surface

TIME_BOUND_S = 60.0
"""Wall-clock bound of one case: a hang detector (cases take milliseconds; a first call may
compile a numba kernel for seconds on a loaded 2-core machine)."""


@dataclass
class Suite:
    cases: int = 0
    errors: int = 0
    slowest: tuple[float, str] = (0.0, "")
    by_error: dict[str, int] = field(default_factory=dict)


TALLY: dict[str, Suite] = {}


def finite(value: Any, where: str = "result") -> None:
    """Assert every number reachable in ``value`` (geometry, arrays, tuples, dicts) is finite."""
    if isinstance(value, Curve | Surface):
        finite(value.control_points, f"{where}.control_points")
        finite(value.knots, f"{where}.knots")
        if value.weights is not None:
            finite(value.weights, f"{where}.weights")
        return
    if isinstance(value, list | tuple):
        for i, v in enumerate(value):
            finite(v, f"{where}[{i}]")
        return
    if isinstance(value, dict):
        for k, v in value.items():
            finite(v, f"{where}[{k!r}]")
        return
    if isinstance(value, float):
        assert math.isfinite(value), f"{where} = {value}"
        return
    if isinstance(value, np.ndarray | np.generic):
        if value.dtype.kind in "fc":
            assert np.all(np.isfinite(value)), f"{where} has non-finite entries"


def run_case(suite: str, label: str, fn: Any, *, check: Any = finite) -> Any:
    """Run one fuzz case; return its result (``None`` when it raised a gnurbs error)."""
    tally = TALLY.setdefault(suite, Suite())
    tally.cases += 1
    t0 = time.perf_counter()
    try:
        out = fn()
    except GnurbsError as exc:
        tally.errors += 1
        name = type(exc).__name__
        tally.by_error[name] = tally.by_error.get(name, 0) + 1
        assert str(exc), f"{label}: empty {name} message"
        assert "np.float64(" not in str(exc), f"{label}: numpy scalar repr in message: {exc}"
        out = None
    except Exception as exc:  # the property under test: nothing else escapes
        raise AssertionError(f"{label}: {type(exc).__name__}: {exc}") from exc
    dt = time.perf_counter() - t0
    if dt > tally.slowest[0]:
        tally.slowest = (dt, label)
    assert dt < TIME_BOUND_S, f"{label}: {dt:.1f} s"
    if out is not None:
        check(out, label)
    return out


__all__ = ["TALLY", "Suite", "run_case", "finite", "TIME_BOUND_S", "gnurbs"]
