"""Accurate values of energies, arc lengths and areas, with an error estimate.

The functionals of :mod:`gnurbs.energy` integrate with a *fixed* rule
(Gauss-Legendre, 8 nodes per span for curves, 6 x 6 per patch for surfaces):
the right choice inside the optimizer, whose every step must compile to the
same graph, but not an accurate number (the exact sphere's area comes out
8.5e-8 relative too small, a cubic 3-D GNURBS's arc length 1.4e-3 off).

:func:`measure` answers a *value query*: it evaluates a built-in functional
with composite Gauss-Legendre rules that split every span into ``2**level``
equal pieces, ``level = 0, 1, 2, ...``, until two successive values agree to
``rtol`` (relative; the difference is the error estimate of the coarser one,
so the finer value returned is at least as good), or ``max_levels`` is
reached, and says which happened. Each level is one program compiled with the
fast-compile options (:func:`gnurbs.energy.compiled.compile_options`, level 0),
the geometry as constants, and not cached (a new rule would recompile anyway):
about 1 s CPU for an arc length or an area, where running the levels eagerly
(one small compile per operation and shape) took 10-14 s.

Examples
--------
>>> import gnurbs
>>> from gnurbs import energy
>>> m = energy.measure(energy.area, gnurbs.sphere([0, 0, 0], 1.0))
>>> m.converged, abs(m.value / (4 * 3.141592653589793) - 1) < 1e-13
(True, True)
"""

from __future__ import annotations

import inspect
import math
from dataclasses import dataclass
from typing import Any

import jax
import numpy as np

from .._config import require_x64
from .._errors import ParameterError
from .._guards import bounded_int, expect_type, finite_scalar
from .compiled import compile_options
from .compose import Functional
from .quadrature import Rule, gauss_legendre

__all__ = ["Measurement", "measure", "MAX_LEVELS"]

MAX_LEVELS = 12
"""Largest ``max_levels`` of :func:`measure` (``2**12`` pieces per span)."""


@dataclass(frozen=True)
class Measurement:
    """The result of :func:`measure`.

    Attributes
    ----------
    value : float
        The finest value computed.
    error : float
        Estimated absolute error: the difference between the last two levels.
    converged : bool
        ``error <= rtol * |value|`` (or both zero).
    n_levels : int
        Levels evaluated (level ``k``: ``2**k`` pieces per span).
    rule : str
        The finest rule used.
    """

    value: float
    error: float
    converged: bool
    n_levels: int
    rule: str

    def __float__(self) -> float:
        return self.value


def _split(n_gauss: int, level: int) -> Rule:
    base = gauss_legendre(n_gauss)
    cuts = np.linspace(0.0, 1.0, 2**level + 1)
    lo, hi = cuts[:-1], cuts[1:]
    x = (lo[:, None] + (hi - lo)[:, None] * base.nodes[None, :]).reshape(-1)
    w = ((hi - lo)[:, None] * base.weights[None, :]).reshape(-1)
    return Rule(x, w, f"gauss({n_gauss}) x {2**level} pieces")


def _takes_rule(functional: Any) -> bool:
    impl = getattr(functional, "__wrapped__", None)
    if impl is None:
        return False
    p = inspect.signature(impl).parameters.get("rule")
    return p is not None and p.kind is inspect.Parameter.KEYWORD_ONLY


def measure(
    functional: Functional,
    geometry: Any,
    *,
    rtol: float = 1e-12,
    n_gauss: int = 8,
    max_levels: int = 8,
    options: dict[str, Any] | None = None,
) -> Measurement:
    """Value of a built-in functional to a relative tolerance, with an error estimate.

    Parameters
    ----------
    functional : Primitive
        A built-in functional with a ``rule`` option (``energy.arc_length``,
        ``energy.area``, ``energy.curvature_energy``, ...).
    geometry : Curve or Surface
        A concrete (host) geometry.
    rtol : float, default 1e-12
        Relative tolerance of two successive levels.
    n_gauss : int, default 8
        Gauss nodes per piece (per direction on surfaces).
    max_levels : int, default 8
        Most bisection levels (``<= MAX_LEVELS``, docs/limits.md).
    options : dict, optional
        The functional's other keyword options (``{"measure": "arc_length"}``).

    Returns
    -------
    Measurement
        ``converged`` is False when ``max_levels`` was reached first (an end
        singularity, for instance): ``value`` and ``error`` say how far it got.

    Examples
    --------
    >>> import gnurbs
    >>> from gnurbs import energy
    >>> m = energy.measure(energy.arc_length, gnurbs.circle([0, 0], 2.0))
    >>> m.converged, round(m.value / 3.141592653589793, 12)
    (True, 4.0)
    """
    require_x64()
    if not (isinstance(functional, Functional) and _takes_rule(functional)):
        raise ParameterError(
            "functional must be a built-in gnurbs.energy functional with a rule option "
            f"(e.g. energy.area): got {functional!r}"
        )
    from ..core.curve import Curve
    from ..core.surface import Surface

    expect_type(geometry, "geometry", Curve | Surface, "a gnurbs.Curve or gnurbs.Surface")
    functional._check(geometry)  # a curve energy of a curve, a surface energy of a surface
    opts = dict(options or {})
    if "rule" in opts or "n_gauss" in opts:
        raise ParameterError("options must not hold rule or n_gauss: measure chooses the rule")
    rtol = finite_scalar(rtol, "rtol", low=0.0)
    n = bounded_int(n_gauss, "n_gauss", low=1, high=64, limit_name="MAX_QUADRATURE_POINTS")
    levels = bounded_int(max_levels, "max_levels", low=1, high=MAX_LEVELS, limit_name="MAX_LEVELS")
    impl = getattr(functional, "__wrapped__")  # noqa: B009 (set by functools.update_wrapper)
    prev = math.nan
    value, error, rule = math.nan, math.inf, ""
    fast = compile_options(0)
    for level in range(levels + 1):
        r = _split(n, level)
        # the implementation itself, one program per level with the geometry as constants
        # (fast-compile options; not cached: a new rule would recompile anyway)
        program = jax.jit(lambda r=r: impl(geometry, **opts, rule=r), compiler_options=fast)
        value = float(np.asarray(program()))
        rule = r.name
        if not math.isfinite(value):
            return Measurement(value, math.nan, False, level + 1, rule)
        if level:
            error = abs(value - prev)
            if error <= rtol * abs(value):
                return Measurement(value, error, True, level + 1, rule)
        prev = value
    return Measurement(value, error, False, levels + 1, rule)
