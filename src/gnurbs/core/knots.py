"""Knot vectors: validation, span search, multiplicities and constructors.

A knot vector of a degree-``p`` B-spline with ``n_ctrl`` coefficients is a
non-decreasing array ``knots`` of length ``n_ctrl + p + 1``; the curve lives on
the domain ``[knots[p], knots[n_ctrl]]``. Clamped (open) vectors repeat the end
knots ``p + 1`` times; unclamped and periodic (cyclic) vectors do not.

All constructors return fresh read-only ``float64`` arrays.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, TypeAlias

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:
    import jax

from .._errors import DegreeError, KnotVectorError, ParameterError, ShapeError
from .._guards import MAX_GRID_POINTS, bounded_int, finite_scalar, nonnegative_int, real_array

Array: TypeAlias = "NDArray[np.float64] | jax.Array"
"""A float64 array of NumPy (host) or JAX (traced) of the ``xp``-generic kernels."""
IndexArray: TypeAlias = "NDArray[np.intp] | jax.Array"
"""An integer array of NumPy or JAX (knot-span indices)."""

__all__ = [
    "validate_degree",
    "validate_knots",
    "domain",
    "find_span",
    "multiplicity",
    "unique_knots",
    "breakpoints",
    "is_clamped",
    "clamped_uniform",
    "clamped",
    "periodic_knots",
    "is_periodic",
    "cyclic_structure",
    "periodic_window",
    "wrap_parameters",
    "uniform_parameters",
    "chord_length_parameters",
    "centripetal_parameters",
    "averaging_knots",
    "greville",
    "reparameterize",
    "knot_gap_floor",
]


def _frozen(a: NDArray[np.float64]) -> NDArray[np.float64]:
    a.setflags(write=False)
    return a


_ANY_LENGTH: Any = object()


def _knot_array(knots: ArrayLike, degree: Any = _ANY_LENGTH) -> NDArray[np.float64]:
    """``knots`` as a finite, non-decreasing 1-D float64 array (long enough for ``degree``)."""
    k = real_array(knots, "knots", error=KnotVectorError, ndim=1)
    dec = np.flatnonzero(k[1:] < k[:-1])
    if dec.size:
        i = int(dec[0]) + 1
        raise KnotVectorError(
            f"knots must be non-decreasing: knots[{i}]={float(k[i])} < "
            f"knots[{i - 1}]={float(k[i - 1])}"
        )
    if degree is not _ANY_LENGTH and k.size < 2 * (validate_degree(degree) + 1):
        raise KnotVectorError(
            f"knots must have at least 2 * (degree + 1) = {2 * (int(degree) + 1)} entries for "
            f"degree {int(degree)}: got {k.size}"
        )
    return k


def _domain_pair(domain: Any) -> tuple[float, float]:
    if not isinstance(domain, tuple | list | np.ndarray) or np.shape(domain) != (2,):
        raise KnotVectorError(f"domain must be a pair (a, b): got {domain!r:.60}")
    a = finite_scalar(domain[0], "domain[0]", error=KnotVectorError)
    b = finite_scalar(domain[1], "domain[1]", error=KnotVectorError)
    if not a < b:
        raise KnotVectorError(f"domain must satisfy a < b: got ({a}, {b})")
    return a, b


def validate_degree(degree: Any, *, name: str = "degree") -> int:
    """Return ``degree`` as an int, or raise :class:`DegreeError`.

    Parameters
    ----------
    degree : int
        ``>= 0`` (NumPy integers accepted, bools refused).
    name : str
        The argument's name in messages.

    Returns
    -------
    int

    >>> validate_degree(3)
    3
    """
    return nonnegative_int(degree, name, DegreeError)


def validate_knots(
    knots: ArrayLike, degree: int, n_ctrl: int | None = None, *, name: str = "knots"
) -> NDArray[np.float64]:
    """Check a knot vector and return it as a read-only float64 array.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
        Candidate knot vector.
    degree : int
        Polynomial degree ``p``.
    n_ctrl : int, optional
        Number of coefficients; when given the length is checked.
    name : str
        Argument name used in error messages.

    Returns
    -------
    ndarray, shape (n_ctrl + degree + 1,)
        Read-only float64 copy.

    Raises
    ------
    KnotVectorError
        If the vector is not 1-D, not finite, decreasing, of the wrong length,
        has a knot of multiplicity above ``degree + 1``, a positive gap below the
        smallest normal float64 (``2.2e-308``) or an empty domain.

    >>> validate_knots([0, 0, 0.5, 1, 1], 1).tolist()
    [0.0, 0.0, 0.5, 1.0, 1.0]
    """
    k = np.array(real_array(knots, name, error=KnotVectorError, finite=False))
    if k.ndim != 1:
        raise KnotVectorError(f"{name} must be one-dimensional: got shape {k.shape}")
    bad = np.flatnonzero(~np.isfinite(k))
    if bad.size:
        i = int(bad[0])
        raise KnotVectorError(f"{name} must be finite: {name}[{i}]={k[i]}")
    dec = np.flatnonzero(k[1:] < k[:-1])  # no subtraction: knots may span all of float64
    if dec.size:
        i = int(dec[0]) + 1
        raise KnotVectorError(
            f"{name} must be non-decreasing: {name}[{i}]={float(k[i])!r} < "
            f"{name}[{i - 1}]={float(k[i - 1])!r}"
        )
    with np.errstate(over="ignore"):  # knots spanning all of float64: an infinite gap is fine
        gaps = np.diff(k)
    tiny = np.flatnonzero((gaps > 0) & (gaps < np.finfo(np.float64).tiny))
    if tiny.size:  # 1 / gap would overflow in the basis recurrences (NaN, not geometry)
        i = int(tiny[0]) + 1
        raise KnotVectorError(
            f"{name}: the gap {name}[{i}] - {name}[{i - 1}] = {float(gaps[i - 1])!r} is below "
            f"the smallest normal float64 {float(np.finfo(np.float64).tiny)!r}: merge the two "
            "knots or space them further apart"
        )
    p = validate_degree(degree)
    if n_ctrl is not None and k.size != n_ctrl + p + 1:
        raise KnotVectorError(
            f"{name} must have n_ctrl + degree + 1 = {n_ctrl} + {p} + 1 = {n_ctrl + p + 1} "
            f"entries: got {k.size}"
        )
    if k.size < 2 * (p + 1):
        raise KnotVectorError(
            f"{name} must have at least 2 * (degree + 1) = {2 * (p + 1)} entries for "
            f"degree {p}: got {k.size}"
        )
    values, mults = unique_knots(k)
    over = np.flatnonzero(mults > p + 1)
    if over.size:
        j = int(over[0])
        raise KnotVectorError(
            f"{name}: knot {float(values[j])!r} has multiplicity {int(mults[j])} > "
            f"degree + 1 = {p + 1}"
        )
    n = k.size - p - 1
    if not k[p] < k[n]:
        raise KnotVectorError(
            f"{name} must span a non-empty domain: {name}[{p}]={float(k[p])!r} == "
            f"{name}[{n}]={float(k[n])!r}"
        )
    return _frozen(k)


def domain(knots: ArrayLike, degree: int) -> tuple[float, float]:
    """Parameter domain ``(knots[p], knots[n_ctrl])`` of a knot vector.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int

    Returns
    -------
    (float, float)
        ``(knots[degree], knots[n_ctrl])``.

    >>> domain([0, 0, 0, 2, 3, 3, 3], 2)
    (0.0, 3.0)
    """
    k = _knot_array(knots, degree)
    return float(k[degree]), float(k[k.size - degree - 1])


def find_span(knots: Any, degree: int, u: Any, *, xp: Any = np) -> IndexArray:
    """Knot-span indices of parameters (Piegl & Tiller A2.1, vectorized).

    Returns ``i`` with ``knots[i] <= u < knots[i + 1]`` and ``degree <= i <= n_ctrl - 1``;
    the right end of the domain belongs to the last non-empty span. Works on
    NumPy and JAX arrays (``xp=jax.numpy``); spans are integers, so they are
    constants for differentiation.

    Parameters
    ----------
    knots : array, shape (n_ctrl + degree + 1,)
    degree : int
    u : array, shape (m,)

    Returns
    -------
    array of int, shape (m,)
        The span index of each parameter.

    >>> find_span(np.array([0, 0, 0, .5, 1, 1, 1.]), 2, np.array([0, .25, .5, 1.])).tolist()
    [2, 2, 3, 3]
    """
    n_ctrl = knots.shape[0] - degree - 1
    i = xp.searchsorted(knots, u, side="right") - 1
    # last non-empty span: the largest i with knots[i] < knots[n_ctrl] (the
    # domain end may be a repeated knot of an unclamped vector)
    last = xp.searchsorted(knots, knots[n_ctrl], side="left") - 1
    return xp.clip(i, degree, last)


def unique_knots(knots: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Distinct knot values and their multiplicities.

    Parameters
    ----------
    knots : array_like, shape (m,)

    Returns
    -------
    values : ndarray, shape (k,)
    counts : ndarray of int, shape (k,)

    >>> v, m = unique_knots([0, 0, 0, .5, 1, 1, 1])
    >>> v.tolist(), m.tolist()
    ([0.0, 0.5, 1.0], [3, 1, 3])
    """
    v, m = np.unique(_knot_array(knots), return_counts=True)
    return v, m.astype(np.int64)


def multiplicity(knots: ArrayLike, u: float) -> int:
    """Number of knots exactly equal to ``u``.

    Parameters
    ----------
    knots : array_like, shape (m,)
    u : float

    Returns
    -------
    int

    >>> multiplicity([0, 0, 0, .5, .5, 1, 1, 1], .5)
    2
    """
    x = finite_scalar(u, "u", error=KnotVectorError)
    return int(np.count_nonzero(_knot_array(knots) == x))


def breakpoints(knots: ArrayLike, degree: int) -> NDArray[np.float64]:
    """Distinct knot values inside the domain, ends included.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int

    Returns
    -------
    ndarray, shape (k,)

    >>> breakpoints([0, 0, 0, .5, .5, 1, 1, 1], 2).tolist()
    [0.0, 0.5, 1.0]
    """
    k = _knot_array(knots, degree)
    a, b = domain(k, degree)
    v = np.unique(k)
    return v[(v >= a) & (v <= b)]


def is_clamped(knots: ArrayLike, degree: int) -> bool:
    """True when both end knots have multiplicity ``degree + 1``.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int

    Returns
    -------
    bool

    >>> is_clamped([0, 0, 1, 1], 1), is_clamped([0, 1, 2, 3], 1)
    (True, False)
    """
    k = _knot_array(knots, degree)
    p = degree
    return bool(np.all(k[: p + 1] == k[0]) and np.all(k[-p - 1 :] == k[-1]))


def clamped(
    interior: ArrayLike, degree: int, domain: tuple[float, float] = (0.0, 1.0)
) -> NDArray[np.float64]:
    """Clamped knot vector with the given interior knots.

    Parameters
    ----------
    interior : array_like, shape (r,)
        Non-decreasing interior knots (repeats allowed).
    degree : int
    domain : (float, float)

    Returns
    -------
    ndarray, shape (r + 2 degree + 2,)

    >>> clamped([0.5], 2).tolist()
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    """
    p = bounded_int(
        validate_degree(degree),
        "degree",
        high=MAX_GRID_POINTS,
        error=DegreeError,
        limit_name="MAX_GRID_POINTS",
    )
    a, b = _domain_pair(domain)
    inner = real_array(interior, "interior", error=KnotVectorError).reshape(-1)
    k = np.concatenate([np.full(p + 1, a), inner, np.full(p + 1, b)])
    return validate_knots(k, p)


def clamped_uniform(
    n_ctrl: int, degree: int, domain: tuple[float, float] = (0.0, 1.0)
) -> NDArray[np.float64]:
    """Clamped knot vector with uniformly spaced interior knots.

    Parameters
    ----------
    n_ctrl : int
        Number of control points, at least ``degree + 1``.
    degree : int
    domain : (float, float)

    Returns
    -------
    knots : ndarray, shape (n_ctrl + degree + 1,)

    >>> clamped_uniform(5, 2).tolist()
    [0.0, 0.0, 0.0, 0.3333333333333333, 0.6666666666666666, 1.0, 1.0, 1.0]
    """
    p = validate_degree(degree)
    n_ctrl = bounded_int(
        n_ctrl, "n_ctrl", high=MAX_GRID_POINTS, error=KnotVectorError, limit_name="MAX_GRID_POINTS"
    )
    if n_ctrl < p + 1:
        raise KnotVectorError(f"n_ctrl must be at least degree + 1 = {p + 1}: got {n_ctrl}")
    a, b = _domain_pair(domain)
    n_spans = n_ctrl - p
    inner = a + (b - a) * np.arange(1, n_spans) / n_spans
    return clamped(inner, p, (a, b))


def periodic_knots(
    n_unique: int,
    degree: int,
    domain: tuple[float, float] = (0.0, 1.0),
    *,
    continuity: int | None = None,
) -> NDArray[np.float64]:
    """Uniform unclamped knot vector of a closed (periodic) spline.

    A periodic spline of degree ``p`` with ``n_unique`` distinct control points
    and seam continuity ``C^r`` is stored with ``n_ctrl = n_unique + r + 1``
    control points, the last ``r + 1`` repeating the first ``r + 1``. One
    period holds ``n_unique`` knots: the seam ``domain[0]`` with multiplicity
    ``m = p - r`` and ``n_unique - m`` uniformly spaced simple knots; the
    cyclic relation ``knots[i + n_unique] - knots[i] = period`` holds
    (:func:`periodic_window`). The default ``r = p - 1`` gives the uniform
    vector ``domain[0] + h * (-p .. n_unique + p)``, ``h = period / n_unique``.

    Parameters
    ----------
    n_unique : int
        Number of distinct control points ``L >= degree + 1``.
    degree : int
    domain : (float, float)
        ``(a, a + period)``.
    continuity : int, optional
        Seam continuity ``0 <= r <= degree - 1`` (default ``degree - 1``).

    Returns
    -------
    knots : ndarray, shape (n_unique + r + degree + 2,)

    >>> periodic_knots(4, 2).tolist()
    [-0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5]
    >>> periodic_knots(5, 2, continuity=0).tolist()
    [-0.25, 0.0, 0.0, 0.25, 0.5, 0.75, 1.0, 1.0, 1.25]
    """
    p = validate_degree(degree)
    r = p - 1 if continuity is None else _check_continuity(continuity, p)
    n_unique = bounded_int(
        n_unique,
        "n_unique",
        low=1,
        high=MAX_GRID_POINTS,
        error=KnotVectorError,
        limit_name="MAX_GRID_POINTS",
    )
    if n_unique < max(p, 1) + 1 and not (p == 0 and n_unique >= 1):
        raise KnotVectorError(
            f"n_unique must be at least degree + 1 = {p + 1} for a periodic spline: got {n_unique}"
        )
    a, b = _domain_pair(domain)
    if r == p - 1:
        h = (b - a) / n_unique
        return _frozen(a + h * np.arange(-p, n_unique + p + 1, dtype=np.float64))
    m = p - r
    n_spans = n_unique - m + 1
    inner = a + (b - a) * np.arange(1, n_spans) / n_spans
    return periodic_window(np.concatenate([np.full(m, a), inner, [b]]), p)


def _check_continuity(continuity: Any, degree: int) -> int:
    if isinstance(continuity, bool) or not isinstance(continuity, int | np.integer):
        raise KnotVectorError(f"continuity must be an integer: got {continuity!r}")
    if not 0 <= continuity <= degree - 1:
        raise KnotVectorError(
            f"continuity must satisfy 0 <= continuity <= degree - 1 = {degree - 1}: "
            f"got {int(continuity)}"
        )
    return int(continuity)


def periodic_window(period_knots: ArrayLike, degree: int) -> NDArray[np.float64]:
    """Stored knot vector of a periodic spline from the knots of one period.

    ``period_knots = [t_0, ..., t_L]`` lists the knots of one period
    ``[a, a + T)`` with multiplicity, followed by ``t_L = a + T``; the seam
    ``a = t_0`` appears ``m`` times at the start (``1 <= m <= degree``), giving
    ``C^(p - m)`` continuity across it. The infinite sequence
    ``tau_{i + L} = tau_i + T`` is cut to the window used by :class:`gnurbs.Curve`:
    ``n_ctrl + degree + 1`` knots with ``n_ctrl = L + p - m + 1``, ``tau_p = a``
    the last copy of the seam, domain ``[a, a + T]`` (de Boor's periodic
    splines; the layout of splipy's periodic bases).

    Parameters
    ----------
    period_knots : array_like, shape (L + 1,)
        Non-decreasing, ``t_L > t_0``, ``t_L`` not a knot of the period
        (``t_{L-1} < t_L``).
    degree : int

    Returns
    -------
    knots : ndarray, shape (L + 2 * degree - m + 2,)

    Raises
    ------
    KnotVectorError
        If the period knots are not non-decreasing, the seam multiplicity is
        outside ``[1, degree]``, a knot exceeds multiplicity ``degree``, or
        there are fewer than ``degree + 1`` knots in the period.

    splipy's ``BSplineBasis(3, [-1, 0, 0, 1, 2, 3, 4, 4, 5], periodic=0)``:

    >>> periodic_window([0, 0, 1, 2, 3, 4], 2).tolist()
    [-1.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 5.0]
    """
    p = validate_degree(degree)
    t = _period_knots(period_knots)
    L = t.size - 1
    a, b = float(t[0]), float(t[-1])
    m = int(np.count_nonzero(t == a))
    if t[-2] == b:
        raise KnotVectorError(
            f"period_knots must end with one copy of the period end {b!r} (its copies "
            "belong to the seam at the start)"
        )
    if not 1 <= m <= p:
        raise KnotVectorError(
            f"period_knots: the seam {a!r} has multiplicity {m}; a periodic spline of degree "
            f"{p} needs 1 <= multiplicity <= degree"
        )
    _, mults = unique_knots(t[:-1])
    if mults.max() > p:
        raise KnotVectorError(f"period_knots: a knot exceeds multiplicity degree = {p}")
    if L < p + 1:
        raise KnotVectorError(
            f"period_knots must hold at least degree + 1 = {p + 1} knots of one period: got {L}"
        )
    period = b - a
    s = p - m + 1
    n_ctrl = L + p - m + 1
    j = np.arange(n_ctrl + p + 1) - s
    q, r = np.divmod(j, L)
    out = t[r] + q * period
    inside = (j >= 0) & (j <= L)
    out[inside] = t[j[inside]]
    return _frozen(np.maximum.accumulate(out))


def _period_knots(period_knots: ArrayLike) -> NDArray[np.float64]:
    try:
        t = np.array(period_knots, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise KnotVectorError(f"period_knots must be an array of real numbers: {exc}") from None
    if t.ndim != 1 or t.size < 2:
        raise KnotVectorError(f"period_knots must be one-dimensional with >= 2 entries: {t.shape}")
    if not np.all(np.isfinite(t)):
        raise KnotVectorError("period_knots must be finite")
    dec = np.flatnonzero(np.diff(t) < 0)
    if dec.size:
        i = int(dec[0]) + 1
        raise KnotVectorError(
            f"period_knots must be non-decreasing: period_knots[{i}]={float(t[i])!r} < "
            f"period_knots[{i - 1}]={float(t[i - 1])!r}"
        )
    return t


@np.errstate(over="ignore", invalid="ignore")  # knots may span all of float64
def cyclic_structure(
    knots: ArrayLike, degree: int, *, rtol: float = 1e-12
) -> tuple[int, float] | None:
    """``(L, T)`` when ``knots`` is a window of an ``L``-periodic knot sequence, else None.

    With domain ``[a, b] = [knots[p], knots[n_ctrl]]``, ``T = b - a`` and ``L``
    the number of knots in ``[a, b)``: the relation ``knots[i + L] - knots[i] = T``
    holds for every valid ``i`` (to ``rtol * max(T, 1)``), ``L >= degree + 1``,
    ``n_ctrl > L`` and the seam ``a`` has multiplicity ``1 .. degree``. Whether
    the geometry is periodic also needs its last ``n_ctrl - L`` control rows to
    repeat the first (:attr:`gnurbs.Curve.is_periodic`).

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int
    rtol : float
        Relative tolerance of the period test (keyword-only).

    Returns
    -------
    (int, float) or None
        ``(L, T)``: knots per period and the period.

    >>> cyclic_structure([-3, -2, -1, 0, 1, 2, 2.5, 4, 5, 6, 7, 8, 9, 9.5], 3)
    (7, 7.0)
    >>> cyclic_structure([0, 0, 0, 1, 1, 1], 2) is None
    True

    A decreasing sequence is no window of a periodic one: None, not an error
    (evaluation asks this of every geometry, also of a traced or perturbed one
    built without validation, e.g. a finite-difference step on an end knot).
    """
    k = real_array(knots, "knots", error=KnotVectorError, ndim=1)
    if np.any(k[1:] < k[:-1]):
        return None
    p = validate_degree(degree)
    rtol = finite_scalar(rtol, "rtol", low=0.0)
    n_ctrl = k.size - p - 1
    if n_ctrl < 1 or p < 1:
        return None
    a, b = float(k[p]), float(k[n_ctrl])
    if not 0 < b - a < np.inf:  # an empty domain, or one wider than float64 (no period)
        return None
    period = b - a
    tol = rtol * max(abs(period), 1.0)
    L = int(np.count_nonzero((k >= a - tol) & (k < b - tol)))
    if L < p + 1 or L >= n_ctrl:
        return None
    m = max(
        int(np.count_nonzero(np.abs(k - a) <= tol)), int(np.count_nonzero(np.abs(k - b) <= tol))
    )
    if not 1 <= m <= p:
        return None
    d = k[L:] - k[: k.size - L]
    if not bool(np.all(np.abs(d - period) <= tol)):
        return None
    return L, period


def is_periodic(knots: ArrayLike, degree: int, *, rtol: float = 1e-12) -> bool:
    """True when the knot vector is cyclic with the period of the domain.

    The knots are a window of a periodic sequence ``knots[i + L] - knots[i] = T``
    (:func:`cyclic_structure`), with any seam multiplicity ``1 .. degree``.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int
    rtol : float
        Relative tolerance (keyword-only).

    Returns
    -------
    bool

    >>> is_periodic(periodic_knots(5, 3), 3), is_periodic(periodic_knots(5, 3, continuity=0), 3)
    (True, True)
    """
    return cyclic_structure(knots, degree, rtol=rtol) is not None


def wrap_parameters(
    u: ArrayLike, domain: tuple[Any, Any], *, name: str = "u", xp: Any = np
) -> Array:
    """Map parameters into the period ``[a, b)`` of a periodic direction: ``a + (u - a) mod T``.

    Parameters already in the closed domain ``[a, b]`` are returned unchanged
    (``b`` keeps evaluating as the end of the last span, the left limit).
    NumPy input is checked (finite); with ``xp=jax.numpy`` the same map is
    traced (``domain`` may hold traced knots).

    Parameters
    ----------
    u : array_like, shape (m,)
    domain : (float, float)
    xp : module
        ``numpy`` or ``jax.numpy``.

    Returns
    -------
    ndarray, shape (m,)

    Raises
    ------
    ParameterError
        If a NumPy parameter is NaN or infinite.

    >>> wrap_parameters([7.125, -0.5, 7.0], (0.0, 7.0)).tolist()
    [0.125, 6.5, 7.0]
    """
    if xp is not np:
        a, b = domain
        x = xp.asarray(u, dtype=xp.float64)
        return xp.where((x >= a) & (x <= b), x, a + xp.mod(x - a, b - a))
    a, b = _domain_pair(domain)
    x = real_array(u, name, finite=False)
    if x.size and a <= x.min() and x.max() <= b:
        return x
    bad = ~np.isfinite(x)
    if bad.any():
        i = int(np.flatnonzero(bad.reshape(-1))[0])
        raise ParameterError(f"{name} must be finite: {name}[{i}]={x.reshape(-1)[i]}")
    out = np.minimum(a + np.mod(x - a, b - a), b)
    return np.where((x >= a) & (x <= b), x, out)


def uniform_parameters(m: int, domain: tuple[float, float] = (0.0, 1.0)) -> NDArray[np.float64]:
    """``m`` equally spaced parameters over ``domain``, ends included.

    Parameters
    ----------
    m : int
        Number of parameters, ``>= 1``.
    domain : (float, float)

    Returns
    -------
    ndarray, shape (m,)

    >>> uniform_parameters(3).tolist()
    [0.0, 0.5, 1.0]
    """
    m = bounded_int(m, "m", low=1, high=MAX_GRID_POINTS, limit_name="MAX_GRID_POINTS")
    a, b = _domain_pair(domain)
    return _frozen(np.linspace(a, b, m))


def _parameters_from_distances(d: NDArray[np.float64], name: str) -> NDArray[np.float64]:
    total = d.sum()
    if not total > 0:
        raise ParameterError(f"{name}: all points coincide, so parameters are undefined")
    t = np.concatenate([[0.0], np.cumsum(d) / total])
    t[-1] = 1.0
    return _frozen(t)


def _points(points: ArrayLike) -> NDArray[np.float64]:
    q = real_array(points, "points", finite=False)
    if q.ndim == 1:
        q = q[:, None]
    if q.ndim != 2 or q.shape[0] < 2:
        raise ShapeError(f"points must have shape (m, dim) with m >= 2: got {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ShapeError("points must be finite")
    return q


def chord_length_parameters(points: ArrayLike) -> NDArray[np.float64]:
    """Chord-length parameters in [0, 1] (Piegl & Tiller eq. 9.4-9.5).

    Parameters
    ----------
    points : array_like, shape (m, dim)

    Returns
    -------
    ndarray, shape (m,)

    >>> chord_length_parameters([[0, 0], [1, 0], [3, 0]]).tolist()
    [0.0, 0.3333333333333333, 1.0]
    """
    q = _points(points)
    return _parameters_from_distances(np.linalg.norm(np.diff(q, axis=0), axis=1), "points")


def centripetal_parameters(points: ArrayLike) -> NDArray[np.float64]:
    """Centripetal parameters in [0, 1] (Piegl & Tiller eq. 9.6, exponent 1/2).

    Parameters
    ----------
    points : array_like, shape (m, dim)

    Returns
    -------
    ndarray, shape (m,)

    >>> centripetal_parameters([[0, 0], [1, 0], [5, 0]]).tolist()
    [0.0, 0.3333333333333333, 1.0]
    """
    q = _points(points)
    d = np.sqrt(np.linalg.norm(np.diff(q, axis=0), axis=1))
    return _parameters_from_distances(d, "points")


def averaging_knots(params: ArrayLike, degree: int) -> NDArray[np.float64]:
    """Knot vector for interpolation by averaging (Piegl & Tiller eq. 9.8).

    ``knots[j + p] = (1/p) * sum_{i=j}^{j+p-1} params[i]`` for ``j = 1..m-p-1``
    with clamped ends (``m`` = number of parameters = number of control points).

    Parameters
    ----------
    params : array_like, shape (m,)
        Non-decreasing parameters, ``m >= degree + 1``.

    Returns
    -------
    knots : ndarray, shape (m + degree + 1,)

    >>> averaging_knots([0, .25, .5, 1], 2).tolist()
    [0.0, 0.0, 0.0, 0.375, 1.0, 1.0, 1.0]
    """
    p = validate_degree(degree)
    t = real_array(params, "params", ndim=1)
    m = t.size
    if m < p + 1:
        raise KnotVectorError(f"params must have at least degree + 1 = {p + 1} entries: got {m}")
    if p == 0:
        inner = 0.5 * (t[1:] + t[:-1])
    else:
        c = np.concatenate([[0.0], np.cumsum(t)])
        j = np.arange(1, m - p)
        inner = (c[j + p] - c[j]) / p
    return clamped(inner, p, (float(t[0]), float(t[-1])))


def greville(knots: ArrayLike, degree: int) -> NDArray[np.float64]:
    """Greville abscissae ``(knots[i+1] + ... + knots[i+p]) / p``.

    Returns
    -------
    ndarray, shape (n_ctrl,)

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int

    >>> greville([0, 0, 0, .5, 1, 1, 1], 2).tolist()
    [0.0, 0.25, 0.75, 1.0]
    """
    k = _knot_array(knots, degree)
    p = validate_degree(degree)
    n = k.size - p - 1
    if p == 0:
        return _frozen(0.5 * (k[:-1] + k[1:]))
    c = np.concatenate([[0.0], np.cumsum(k)])
    i = np.arange(n)
    return _frozen((c[i + p + 1] - c[i + 1]) / p)


def reparameterize(
    knots: ArrayLike, degree: int, new_domain: tuple[float, float]
) -> NDArray[np.float64]:
    """Affinely map a knot vector so its domain becomes ``new_domain``.

    The spline with the new knots and the same coefficients traces the same
    geometry with ``u_new = a' + (u - a) * (b' - a') / (b - a)``.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int
    new_domain : (float, float)
        ``a < b``.

    Returns
    -------
    ndarray, shape (n_ctrl + degree + 1,)

    >>> reparameterize([0, 0, 1, 2, 2], 1, (0, 1)).tolist()
    [0.0, 0.0, 0.5, 1.0, 1.0]
    """
    k = _knot_array(knots, degree)
    a, b = domain(k, degree)
    nd = real_array(new_domain, "new_domain", error=KnotVectorError)
    if nd.shape != (2,):
        raise KnotVectorError(f"new_domain must be a pair (a, b): got shape {nd.shape}")
    a2, b2 = float(nd[0]), float(nd[1])
    if not a2 < b2:
        raise KnotVectorError(f"new_domain must satisfy a < b: got ({a2}, {b2})")
    with np.errstate(all="ignore"):
        out = a2 + (k - a) * ((b2 - a2) / (b - a))
    if not np.all(np.isfinite(out)):
        raise KnotVectorError(f"new_domain ({a2}, {b2}) makes the knots overflow float64")
    out[degree] = a2
    out[k.size - degree - 1] = b2
    if is_clamped(k, degree):
        out[: degree + 1] = a2
        out[-degree - 1 :] = b2
    return _frozen(np.maximum.accumulate(out))


def knot_gap_floor(knots: ArrayLike, degree: int, knot_gap: float) -> NDArray[np.float64]:
    """The smallest gap each pair of adjacent knots may keep while knots move: the one rule.

    Free knots must stay ordered with a positive gap (Xie & Qin Sec. 5.3): pair
    ``i`` (``knots[i]``, ``knots[i + 1]``) keeps at least
    ``min(knot_gap * (b - a), knots[i + 1] - knots[i])``, with ``(a, b)`` the
    domain of the *starting* knots: a fraction of the domain, or the starting
    gap where that is smaller (a repeated knot may stay repeated). The
    optimizer's feasibility (:mod:`gnurbs.optimize`), its conjugate gradient's
    active set and its L-BFGS reparameterization all call this function.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
        The starting knot vector.
    degree : int
    knot_gap : float
        Fraction of the domain length, in ``(0, 1)``.

    Returns
    -------
    ndarray, shape (n_ctrl + degree,)
        The floor of each adjacent pair.

    Examples
    --------
    >>> knot_gap_floor([0, 0, 0.5, 0.5, 1, 1], 1, 0.01).tolist()
    [0.0, 0.01, 0.0, 0.01, 0.0]
    """
    k = _knot_array(knots, degree)
    knot_gap = finite_scalar(knot_gap, "knot_gap", low=0.0)
    length = k[k.size - degree - 1] - k[degree]
    return np.minimum(knot_gap * length, np.diff(k))
