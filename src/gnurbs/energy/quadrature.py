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


class _Intervals:
    """The subintervals of :func:`adaptive`, by error estimate: the wide, the narrow, the frozen.

    Each interval carries its estimate (the rule summed over its two halves), its error
    estimate (the difference from the rule on the whole interval) and its depth (number of
    bisections from ``[a, b]``). ``wide`` and ``narrow`` are heaps split at the width
    ``small`` (QUADPACK's "large" and "small" intervals); intervals ``max_depth`` deep are
    frozen: never split, their error still counted. ``errsum`` and ``erlarg`` (the wide
    intervals' errors) are running sums, confirmed by exact ones before a decision.
    """

    def __init__(self, one: Callable[[float, float], float], a: float, b: float, max_depth: int):
        self.one, self.max_depth, self.small = one, max_depth, math.inf
        self.wide: list[tuple[float, float, float, float, float, int]] = []
        self.narrow: list[tuple[float, float, float, float, float, int]] = []
        self.frozen: list[tuple[float, float]] = []  # (estimate, error)
        self.errsum = self.erlarg = 0.0
        self.count = 0
        self._add(a, b, one(a, b), 0)

    def _add(self, lo: float, hi: float, whole: float, depth: int) -> None:
        mid = 0.5 * (lo + hi)
        left, right = self.one(lo, mid), self.one(mid, hi)
        err = abs(left + right - whole)
        self.errsum += err
        self.count += 1
        if depth >= self.max_depth:
            self.frozen.append((left + right, err))
        elif abs(hi - lo) > self.small:
            heapq.heappush(self.wide, (-err, lo, hi, left, right, depth))
            self.erlarg += err
        else:
            heapq.heappush(self.narrow, (-err, lo, hi, left, right, depth))

    def narrow_to(self, small: float) -> None:
        """Set the width ``small``: the narrow intervals now wider than it become wide."""
        self.small = small
        moved = [p for p in self.narrow if abs(p[2] - p[1]) > small]
        self.narrow = [p for p in self.narrow if abs(p[2] - p[1]) <= small]
        heapq.heapify(self.narrow)
        for p in moved:
            heapq.heappush(self.wide, p)
        self.exact_sums()

    def split_largest(self) -> bool:
        """Bisect the wide interval of largest error; ``False`` when there is none."""
        if not self.wide:
            return False
        neg, lo, hi, left, right, depth = heapq.heappop(self.wide)
        self.errsum += neg
        self.erlarg += neg
        self.count -= 1
        mid = 0.5 * (lo + hi)
        self._add(lo, mid, left, int(depth) + 1)
        self._add(mid, hi, right, int(depth) + 1)
        return True

    def exact_sums(self) -> None:
        """Replace the running sums by exact ones (they drift)."""
        self.erlarg = math.fsum(-p[0] for p in self.wide)
        narrow = (-p[0] for p in self.narrow)
        self.errsum = math.fsum([self.erlarg, *narrow, *(e for _, e in self.frozen)])

    def area(self) -> float:
        every = [*self.wide, *self.narrow]
        return math.fsum([*(p[3] + p[4] for p in every), *(v for v, _ in self.frozen)])


def _wynn_epsilon(seq: list[float]) -> tuple[float, float]:
    """Extrapolate the limit of ``seq`` by Wynn's epsilon algorithm (QUADPACK's ``dqelg``).

    Builds the epsilon table (Wynn 1956: ``e_{k+1}^{(n)} = e_{k-1}^{(n+1)} + 1 / (e_k^{(n+1)}
    - e_k^{(n)})``, the even columns estimating the limit) and returns the entry of the
    last ascending diagonal whose local change ``|e2 - e1| + |res - e2| + |e1 - e0|`` is the
    smallest (Piessens et al. 1983, Sec. 2.2.3), with that change. A table that breaks (two
    equal entries, an overflow) ends there.
    """
    best, best_err = seq[-1], math.inf
    prev, cur = [0.0] * (len(seq) + 1), list(seq)
    while len(cur) >= 3:
        odd = [prev[i + 1] + _inverse(cur[i + 1] - cur[i]) for i in range(len(cur) - 1)]
        even = [cur[i + 1] + _inverse(odd[i + 1] - odd[i]) for i in range(len(odd) - 1)]
        if not all(map(math.isfinite, [*odd, *even])):
            break
        err = abs(cur[-1] - cur[-2]) + abs(even[-1] - cur[-1]) + abs(cur[-2] - cur[-3])
        if err < best_err:
            best, best_err = even[-1], err
        prev, cur = odd, even
    return best, best_err


def _inverse(d: float) -> float:
    return 1.0 / d if d != 0.0 else math.inf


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
    """Globally adaptive Gauss-Legendre quadrature with extrapolation (host only).

    The strategy of QUADPACK's QAGS (Piessens et al. 1983, Sec. 2.2.3, ``dqagse``): every
    interval carries its estimate (the ``n_gauss`` rule summed over its two halves) and an
    error estimate (the difference from the rule on the whole interval). Level by level, the
    intervals wider than a width that halves at each level are bisected, largest error
    first, until their errors sum to at most ``tol / 2``; the total after each level enters
    Wynn's epsilon algorithm (:func:`_wynn_epsilon`), which extrapolates the limit of the
    sequence that refinement towards a singularity makes. The result is the plain sum when
    all errors sum to at most ``tol``, else the extrapolated limit once its error estimate
    (its spread against the last three extrapolations, as in QUADPACK) and the wide
    intervals' errors sum to at most ``tol``. ``f`` takes an array of parameters and returns
    an array of values; it is never called at ``a`` or ``b``, so integrable singularities
    at the ends (Xie & Qin, Fig. 3) are handled.

    Parameters
    ----------
    f : callable
        ``f(t)`` of parameters of shape ``(n_gauss,)``, returning values of that shape.
    a, b : float
        Interval ends.
    tol : float, default 1e-10
        Absolute tolerance on the error estimate of the result.
    n_gauss : int, default 7
        Gauss nodes per interval, ``1 .. 64``.
    max_depth : int, default 44
        Most bisections of one interval, ``0 .. 1074`` (the default keeps every node
        representable next to ``b``; float64 widths end at ``2**-1074``).
    max_intervals : int, default 100000
        Most intervals (``1 .. 10**7``); each costs ``2 n_gauss`` calls' worth of nodes.

    Returns
    -------
    float
        The integral.

    Raises
    ------
    ParameterError
        When ``tol`` is not a finite number ``>= 0``, ``max_intervals`` or ``max_depth`` is out
        of its range, or the error estimate is still above ``tol`` with ``max_intervals``
        intervals, or with every interval that matters ``max_depth`` bisections deep (a
        non-integrable singularity, or a ``tol`` below what float64 can resolve).

    Examples
    --------
    >>> bool(abs(adaptive(lambda x: x**-0.5, 0.0, 1.0, tol=1e-9) - 2.0) < 1e-9)
    True
    """
    rule = gauss_legendre(n_gauss)
    limit = bounded_int(max_intervals, "max_intervals", low=1, high=10**7)
    max_depth = bounded_int(max_depth, "max_depth", low=0, high=1074)
    tol = finite_scalar(tol, "tol", low=0.0)

    def one(lo: float, hi: float) -> float:
        t = lo + (hi - lo) * rule.nodes
        return float((hi - lo) * np.sum(rule.weights * np.asarray(f(t), dtype=np.float64)))

    ivs = _Intervals(one, float(a), float(b), max_depth)
    small, sums, extrapolated = 0.375 * abs(float(b) - float(a)), [], []
    best, best_err = math.nan, math.inf
    for _level in range(max_depth + 1):
        ivs.narrow_to(small)
        while ivs.errsum > tol and ivs.erlarg > 0.5 * tol:
            if ivs.count >= limit:
                ivs.exact_sums()
                raise ParameterError(
                    f"adaptive: the error estimate {ivs.errsum:.3g} is above tol={plain(tol)} "
                    f"with max_intervals={limit} intervals: raise max_intervals or tol"
                )
            if not ivs.split_largest():
                break
            if ivs.errsum <= tol or ivs.erlarg <= 0.5 * tol:
                ivs.exact_sums()  # confirm the running sums before deciding on them
        if ivs.errsum <= tol:
            return ivs.area()
        sums = [*sums, ivs.area()][-50:]
        if len(sums) >= 3:
            value, _ = _wynn_epsilon(sums)
            spread = sum(abs(value - r) for r in extrapolated[-3:])
            if len(extrapolated) >= 3 and spread < best_err:
                best, best_err = value, max(spread, 5 * np.finfo(np.float64).eps * abs(value))
            extrapolated.append(value)
            if best_err + ivs.erlarg <= tol:
                return best
        small *= 0.5
    extra = f" (extrapolated: {best_err:.3g})" if math.isfinite(best_err) else ""
    raise ParameterError(
        f"adaptive: the error estimate {ivs.errsum:.3g}{extra} is above tol={plain(tol)} with "
        f"every interval that matters max_depth={max_depth} bisections deep: a non-integrable "
        "singularity, or tol below what float64 resolves"
    )
