"""Quadrature rules on the reference interval ``[0, 1]`` and per-span integration.

Energies integrate over knot spans whose ends are themselves variables, so a
rule is stored on ``[0, 1]`` once (nodes ``x`` and weights ``w`` summing to 1)
and mapped to a span ``[a, b]`` as ``t = a + (b - a) x``: the integral
``(b - a) * sum_g w_g f(t_g)`` is differentiable in the span ends ``a`` and
``b`` (Xie & Qin, eq. 9-10). A zero-length span contributes nothing.

Gauss-Legendre is the default (exact for polynomials of degree ``2 n - 1``).
It samples only the interior of a span; when the integrand is singular at the
span ends (Xie & Qin, Sec. 5.1 and Fig. 3) use a composite rule graded
towards both ends (:func:`graded`), composite Simpson (:func:`simpson`, which
samples the ends too), or, for a host-side value, adaptive subdivision
(:func:`adaptive`).
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._errors import ParameterError
from .._guards import (
    MAX_GRADED_LEVELS,
    MAX_QUADRATURE_POINTS,
    MAX_SIMPSON_INTERVALS,
    bounded_int,
    finite_scalar,
    plain,
)
from ..core.knots import Array

__all__ = ["Rule", "gauss_legendre", "graded", "simpson", "as_rule", "integrate", "adaptive"]


@dataclass(frozen=True, eq=False)
class Rule:
    """A quadrature rule on ``[0, 1]``.

    Attributes
    ----------
    nodes : ndarray, shape (n_points,)
        Nodes in ``[0, 1]``.
    weights : ndarray, shape (n_points,)
        Weights, summing to 1.
    name : str
    """

    nodes: NDArray[np.float64]
    weights: NDArray[np.float64]
    name: str = "rule"

    @property
    def n_points(self) -> int:
        """Number of nodes."""
        return int(self.nodes.size)


def _n_gauss(n_gauss: Any) -> int:
    """``n_gauss`` in ``1 .. MAX_QUADRATURE_POINTS`` (docs/limits.md)."""
    return bounded_int(
        n_gauss, "n_gauss", low=1, high=MAX_QUADRATURE_POINTS, limit_name="MAX_QUADRATURE_POINTS"
    )


def gauss_legendre(n_gauss: int) -> Rule:
    """Gauss-Legendre rule with ``n_gauss`` nodes mapped to ``[0, 1]``.

    Parameters
    ----------
    n_gauss : int
        Number of nodes, ``1 .. MAX_QUADRATURE_POINTS`` (64, docs/limits.md); exact
        for polynomials of degree ``2 n_gauss - 1``.

    Returns
    -------
    Rule
        Nodes and weights, each of shape ``(n_gauss,)``; the weights sum to 1.

    Raises
    ------
    ParameterError
        When ``n_gauss`` is not an integer in ``1 .. 64``.

    Examples
    --------
    >>> r = gauss_legendre(2)
    >>> bool(np.isclose(np.sum(r.weights * r.nodes**3), 0.25))
    True
    """
    n = _n_gauss(n_gauss)
    x, w = np.polynomial.legendre.leggauss(n)
    return Rule(0.5 * (x + 1.0), 0.5 * w, f"gauss({n})")


def graded(n_gauss: int, n_levels: int, *, ratio: float = 0.2) -> Rule:
    """Composite Gauss rule on sub-intervals shrinking geometrically towards both ends.

    The interval ``[0, 1]`` is split at ``ratio**k / 2`` and ``1 - ratio**k / 2``
    for ``k = 1..n_levels`` and each piece gets ``n_gauss`` Gauss nodes. Integrable
    end singularities (``x**-0.5``, ``log x``) then converge geometrically in
    ``n_levels``, where a single Gauss rule converges slowly (Xie & Qin, Fig. 3).

    Parameters
    ----------
    n_gauss : int
        Gauss nodes per piece, ``1 .. MAX_QUADRATURE_POINTS`` (64).
    n_levels : int
        Graded pieces towards each end, ``0 .. MAX_GRADED_LEVELS`` (64, docs/limits.md).
    ratio : float, default 0.2
        Ratio of successive piece widths, in ``(0, 1)``.

    Returns
    -------
    Rule
        ``n_gauss * (2 n_levels + 2)`` nodes and weights; the weights sum to 1.

    Raises
    ------
    ParameterError
        When a count is not an integer in its range or ``ratio`` not in ``(0, 1)``.

    Examples
    --------
    >>> r = graded(8, 16)
    >>> exact = 4.0  # int_0^1 x^-1/2 + (1 - x)^-1/2 dx
    >>> f = r.nodes**-0.5 + (1 - r.nodes) ** -0.5
    >>> bool(abs(np.sum(r.weights * f) - exact) < 1e-6)
    True
    """
    n = _n_gauss(n_gauss)
    levels = bounded_int(
        n_levels, "n_levels", low=0, high=MAX_GRADED_LEVELS, limit_name="MAX_GRADED_LEVELS"
    )
    ratio = finite_scalar(ratio, "ratio", low=0.0, low_open=True)
    if not ratio < 1.0:
        raise ParameterError(f"ratio must lie in (0, 1): got {ratio}")
    left = 0.5 * ratio ** np.arange(levels, 0, -1, dtype=np.float64)
    cuts = np.concatenate([[0.0], left, [0.5], 1.0 - left[::-1], [1.0]])
    return _composite(gauss_legendre(n), cuts, f"graded({n}, {levels})")


def simpson(n_intervals: int) -> Rule:
    """Composite Simpson rule with ``n_intervals`` (even) sub-intervals; samples the ends.

    Parameters
    ----------
    n_intervals : int
        Even number of sub-intervals, ``2 .. MAX_SIMPSON_INTERVALS`` (4096, docs/limits.md).

    Returns
    -------
    Rule
        ``n_intervals + 1`` equally spaced nodes (0 and 1 included) and their weights.

    Raises
    ------
    ParameterError
        When ``n_intervals`` is not an even integer in ``2 .. 4096``.

    Examples
    --------
    >>> r = simpson(2)
    >>> r.nodes.tolist(), (r.weights * 6).tolist()
    ([0.0, 0.5, 1.0], [1.0, 4.0, 1.0])
    """
    m = bounded_int(
        n_intervals,
        "n_intervals",
        low=2,
        high=MAX_SIMPSON_INTERVALS,
        limit_name="MAX_SIMPSON_INTERVALS",
    )
    if m % 2:
        raise ParameterError(f"n_intervals must be even for Simpson's rule: got {m}")
    x = np.linspace(0.0, 1.0, m + 1)
    w = np.ones(m + 1)
    w[1:-1:2] = 4.0
    w[2:-1:2] = 2.0
    return Rule(x, w / (3.0 * m), f"simpson({m})")


def _composite(base: Rule, cuts: NDArray[np.float64], name: str) -> Rule:
    lo, hi = cuts[:-1], cuts[1:]
    x = (lo[:, None] + (hi - lo)[:, None] * base.nodes[None, :]).reshape(-1)
    w = ((hi - lo)[:, None] * base.weights[None, :]).reshape(-1)
    return Rule(x, w, name)


def as_rule(rule: Rule | None, n_gauss: int) -> Rule:
    """``rule`` if given, else the Gauss-Legendre rule with ``n_gauss`` nodes.

    Parameters
    ----------
    rule : Rule or None
        A rule on ``[0, 1]``; ``None`` selects Gauss-Legendre.
    n_gauss : int
        Nodes of the Gauss-Legendre rule when ``rule`` is None, checked against
        ``MAX_QUADRATURE_POINTS`` (64, docs/limits.md).

    Returns
    -------
    Rule
        ``rule``, or ``gauss_legendre(n_gauss)``.
    """
    if rule is None:
        return gauss_legendre(n_gauss)
    if not isinstance(rule, Rule):
        raise ParameterError(f"rule must be a gnurbs.energy.quadrature.Rule: got {rule!r}")
    return rule


def integrate(f: Callable[[Any], Any], breaks: Any, rule: Rule, xp: Any = np) -> Array:
    """``int f`` over the pieces ``[breaks[i], breaks[i + 1]]``, ``rule`` on each piece.

    ``breaks`` may be traced; a zero-length piece contributes nothing.

    Parameters
    ----------
    f : callable
        ``f(t)`` of parameters of shape ``(n_pieces, n_points)``, returning values of
        the same shape.
    breaks : array_like, shape (n_pieces + 1,)
        Nondecreasing piece ends (NumPy or JAX).
    rule : Rule
        The rule applied on every piece.
    xp : module, default numpy
        The array module (``numpy`` or ``jax.numpy``).

    Returns
    -------
    Array
        The integral, a 0-d array (NumPy or JAX, as ``xp``).

    Examples
    --------
    >>> round(float(integrate(lambda t: t**2, np.array([0.0, 0.5, 1.0]), gauss_legendre(2))), 15)
    0.333333333333333
    """
    a, b = breaks[:-1], breaks[1:]
    length = b - a
    t = a[:, None] + length[:, None] * xp.asarray(rule.nodes)[None, :]
    return xp.sum(length[:, None] * xp.asarray(rule.weights)[None, :] * f(t))


def adaptive(
    f: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    a: float,
    b: float,
    *,
    tol: float = 1e-10,
    n_gauss: int = 7,
    max_depth: int = 44,
    max_intervals: int = 100_000,
) -> float:
    """Globally adaptive Gauss-Legendre quadrature by interval bisection (host only).

    The strategy of QUADPACK's QAG (Piessens et al. 1983, Sec. 2.2.2): every
    interval carries its estimate (the ``n_gauss`` rule summed over its two
    halves) and an error estimate (the difference from the rule on the whole
    interval); the interval of largest error is bisected until the errors sum
    to at most ``tol``. An interval ``max_depth`` bisections deep is not split
    again (the default keeps every node representable next to ``b``). ``f``
    takes an array of parameters and returns an array of values; it is never
    called at ``a`` or ``b``, so integrable singularities at the ends are
    handled: the refinement concentrates there.

    Parameters
    ----------
    f : callable
        ``f(t)`` of parameters of shape ``(n_gauss,)``, returning values of that shape.
    a, b : float
        Interval ends.
    tol : float, default 1e-10
        Absolute tolerance on the sum of the intervals' error estimates.
    n_gauss : int, default 7
        Gauss nodes per interval, ``1 .. 64``.
    max_depth : int, default 44
        Most bisections of one interval.
    max_intervals : int, default 100000
        Most intervals (``1 .. 10**7``); each costs ``2 n_gauss`` calls' worth of nodes.

    Returns
    -------
    float
        The integral.

    Raises
    ------
    ParameterError
        When ``tol`` is not a finite number ``>= 0``, or the error estimates of the intervals
        that may still be split sum to more than ``tol`` with ``max_intervals`` intervals
        (intervals ``max_depth`` deep are accepted with the estimate they have).

    Examples
    --------
    >>> bool(abs(adaptive(lambda x: x**-0.5, 0.0, 1.0, tol=1e-9) - 2.0) < 1e-7)
    True
    """
    rule = gauss_legendre(n_gauss)
    limit = bounded_int(max_intervals, "max_intervals", low=1, high=10**7)
    tol = finite_scalar(tol, "tol", low=0.0)

    def one(lo: float, hi: float) -> float:
        t = lo + (hi - lo) * rule.nodes
        return float((hi - lo) * np.sum(rule.weights * np.asarray(f(t), dtype=np.float64)))

    def piece(lo: float, hi: float, whole: float, depth: int) -> tuple[float, ...]:
        mid = 0.5 * (lo + hi)
        left, right = one(lo, mid), one(mid, hi)
        return -abs(left + right - whole), lo, hi, left, right, depth

    heap: list[tuple[float, ...]] = []  # the intervals that may still be split
    frozen: list[float] = []  # the estimates of intervals max_depth deep (accepted as they are)
    error = 0.0  # the sum of the heap's error estimates

    def add(p: tuple[float, ...]) -> None:
        nonlocal error
        if p[5] >= max_depth:
            frozen.append(p[3] + p[4])
        else:
            heapq.heappush(heap, p)
            error -= p[0]

    add(piece(float(a), float(b), one(float(a), float(b)), 0))
    while heap and error > tol:
        if len(heap) + len(frozen) >= limit:
            raise ParameterError(
                f"adaptive: the error estimate {error:.3g} is above tol={plain(tol)} with "
                f"max_intervals={limit} intervals: raise max_intervals or tol"
            )
        neg, lo, hi, left, right, depth = heapq.heappop(heap)
        error += neg
        mid = 0.5 * (lo + hi)
        add(piece(lo, mid, left, int(depth) + 1))
        add(piece(mid, hi, right, int(depth) + 1))
        if error <= tol:  # the running sum drifts: confirm it with an exact one
            error = -math.fsum(p[0] for p in heap)
    return math.fsum([*frozen, *(p[3] + p[4] for p in heap)])
