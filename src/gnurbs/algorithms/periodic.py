"""Periodic (closed) splines: their structure and exact operations that keep it.

A periodic direction of degree ``p`` is a window of an infinite spline whose
knots and coefficients repeat: ``tau_{i+L} = tau_i + T``, ``c_{i+L} = c_i``
(de Boor, *A Practical Guide to Splines*, ch. IX; the layout of splipy's
periodic bases). gnurbs stores the window ``knots[0 .. n_ctrl + p]`` whose
domain ``[a, b] = [knots[p], knots[n_ctrl]]`` is one period ``T = b - a``;
the seam ``a`` has multiplicity ``m`` (``1 <= m <= p``), so the spline is
``C^(p - m)`` across it, and the last ``n_ctrl - L`` coefficient rows repeat
the first (canonically ``n_ctrl = L + p - m + 1``).

Every operation here runs on the *extended* spline: the window continued by
its period over ``[a - 2T, b + 2T]`` and clamped at ``a - T`` and ``b + T``
(knot insertion, Piegl & Tiller A5.1, so the function is unchanged). There
the ordinary exact kernel acts on every cyclic copy alike (insertion A5.4,
removal A5.8, elevation A5.9, splitting), and :func:`extract` cuts the
canonical window of the result back out, re-wrapping the copied rows
exactly. The coefficients of a basis function are fixed by the spline on
its support (de Boor-Fix dual functionals), so the window of the result is
that of the periodic spline, whatever the clamped far ends do.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import OperationError, ParameterError
from ..core.knots import cyclic_structure, periodic_window
from . import degree as _degree
from . import insertion, removal, split

__all__ = [
    "Seam",
    "seam",
    "knot_seam",
    "gnurbs_to_nurbs",
    "canonical",
    "elevate_with_multiplier",
    "extend",
    "extract",
    "wrap_knots",
    "refine",
    "insert_knot",
    "remove_knot",
    "elevate_degree",
    "split_periodic",
    "close",
    "from_period",
    "period_knots",
]

_RTOL = 1e-12


class Seam(NamedTuple):
    """Structure of a periodic direction.

    Attributes
    ----------
    n_period : int
        ``L``: knots (and distinct coefficient rows) per period.
    period : float
        ``T = b - a``.
    continuity : int
        ``r = p - m``: the spline is ``C^r`` across the seam ``a``.
    n_wrapped : int
        ``n_ctrl - L``: the last rows repeating the first.
    """

    n_period: int
    period: float
    continuity: int
    n_wrapped: int


def _take(h: NDArray[Any], index: Any, axis: int) -> NDArray[Any]:
    return np.take(h, index, axis=axis)


def _arrays(
    degree: int, knots: ArrayLike, h: ArrayLike, axis: int
) -> tuple[int, NDArray[np.float64], NDArray[np.float64], int]:
    """``(degree, knots, h, n_ctrl)`` as an int, float arrays and ``n_ctrl`` along ``axis``."""
    a = np.asarray(h, dtype=np.float64)
    return int(degree), np.asarray(knots, dtype=np.float64), a, a.shape[axis]


def _tol(period: float) -> float:
    return _RTOL * max(abs(period), 1.0)


def _count_near(k: NDArray[np.float64], x: float, tol: float) -> int:
    return int(np.count_nonzero(np.abs(k - x) <= tol))


def knot_seam(degree: int, knots: ArrayLike, n_ctrl: int, *, rtol: float = _RTOL) -> Seam | None:
    """The :class:`Seam` the knots alone give (the rows are not checked), or None.

    Parameters
    ----------
    degree : int
    knots : array_like
    n_ctrl : int
        Number of coefficient rows.
    rtol : float
        Relative tolerance of the cyclic-knot test.

    Returns
    -------
    Seam or None

    >>> knot_seam(2, [-1, 0, 0, 1, 2, 3, 4, 4, 5], 6)
    Seam(n_period=5, period=4.0, continuity=0, n_wrapped=1)
    """
    k = np.asarray(knots, dtype=np.float64)
    cs = cyclic_structure(k, degree, rtol=rtol)
    if cs is None or k.size != n_ctrl + degree + 1:
        return None
    n_period, period = cs
    tol = rtol * max(abs(period), 1.0)
    m = max(_count_near(k, float(k[degree]), tol), _count_near(k, float(k[n_ctrl]), tol))
    return Seam(n_period, float(period), degree - m, n_ctrl - n_period)


def seam(
    degree: int, knots: ArrayLike, h: ArrayLike, *, axis: int = 0, rtol: float = _RTOL
) -> Seam | None:
    """The :class:`Seam` of a direction, or None when it is not periodic.

    Periodic means: cyclic knots (:func:`gnurbs.knots.cyclic_structure`) and
    the last ``n_ctrl - L`` coefficient rows *equal* to the first (the
    homogeneous rows, so weights are compared too).

    Parameters
    ----------
    degree : int
    knots : array_like, shape (n_ctrl + degree + 1,)
    h : array_like, shape (..., n_ctrl, ...)
    axis : int

    Returns
    -------
    Seam or None

    >>> k = [-3, -2, -1, 0, 1, 2, 2.5, 4, 5, 6, 7, 8, 9, 9.5]
    >>> rows = np.arange(7.0)[[0, 1, 2, 3, 4, 5, 6, 0, 1, 2]][:, None]
    >>> seam(3, k, rows)
    Seam(n_period=7, period=7.0, continuity=2, n_wrapped=3)
    >>> seam(3, k, rows + np.arange(10.0)[:, None]) is None
    True
    """
    a = np.asarray(h)
    n = a.shape[axis]
    s = knot_seam(degree, knots, n, rtol=rtol)
    if s is None:
        return None
    head = _take(a, np.arange(s.n_wrapped), axis)
    if not np.array_equal(head, _take(a, np.arange(s.n_period, n), axis)):
        return None
    return s


def extend(
    degree: int, knots: ArrayLike, h: ArrayLike, s: Seam, *, axis: int = 0
) -> tuple[NDArray[np.float64], NDArray[Any], float, float]:
    """The window continued by its period, clamped at ``a - T`` and ``b + T``.

    Parameters
    ----------
    degree : int
    knots : array_like
    h : array_like
        Homogeneous coefficients, the periodic direction on ``axis``.
    s : Seam
    axis : int

    Returns
    -------
    knots : ndarray
        Clamped knots of the extended spline on ``[a - T, b + T]``.
    h : ndarray
        Its coefficients along ``axis``.
    lo, hi : float
        ``a - T`` and ``b + T``, the clamped ends.
    """
    p = int(degree)
    k = np.asarray(knots, dtype=np.float64)
    a = np.asarray(h)
    n = a.shape[axis]
    L, period = s.n_period, s.period
    last = n + p
    margin = 2 * L
    idx = np.arange(-margin, last + margin + 1)
    shift = np.zeros(idx.size, dtype=np.int64)
    neg, pos = idx < 0, idx > last
    shift[neg] = (-idx[neg] + L - 1) // L
    shift[pos] = -((idx[pos] - last + L - 1) // L)
    kext = k[idx + shift * L] - shift * period
    hext = _take(a, np.arange(-margin, n + margin) % L, axis)
    lo = float(k[p] - period)  # the copy of the seam one period back, as computed above
    hi = float(k[n] + period)
    _, (kr, hr) = split.split(p, kext, hext, lo, axis=axis)
    (kc, hc), _ = split.split(p, kr, hr, hi, axis=axis)
    return kc, hc, lo, hi


def extract(
    degree: int, knots: NDArray[np.float64], h: NDArray[Any], a: float, b: float, *, axis: int = 0
) -> tuple[NDArray[np.float64], NDArray[Any]]:
    """Cut the canonical periodic window out of an extended spline.

    The window starts ``degree`` knots before the last copy of the seam ``a``
    and holds ``n_ctrl = L + p - m + 1`` rows, ``L`` the knots in ``[a, b)``
    and ``m`` the multiplicity of ``a``; its last ``p - m + 1`` rows are set
    to the first (they agree up to rounding).

    Parameters
    ----------
    degree : int
    knots : ndarray
        Knots of the extended spline.
    h : ndarray
        Its coefficients, the direction on ``axis``.
    a, b : float
        The domain of the window.
    axis : int

    Returns
    -------
    knots : ndarray
    h : ndarray

    Raises
    ------
    OperationError
        If the seam became a discontinuity (multiplicity above ``degree``).
    """
    p = int(degree)
    k = np.asarray(knots, dtype=np.float64)
    tol = _tol(b - a)
    m = int(np.count_nonzero(k == a))
    if not 1 <= m <= p:
        raise OperationError(
            f"the seam u={float(a)!r} of a periodic direction would have multiplicity {m}: "
            f"it must stay between 1 and degree = {p}"
        )
    j = int(np.searchsorted(k, a, side="right")) - 1
    L = int(np.count_nonzero((k >= a) & (k < b - tol)))
    n = L + p - m + 1
    start = j - p
    kw = np.array(k[start : start + n + p + 1])
    hw = np.array(_take(h, np.arange(start, start + n), axis))
    w = n - L
    index: list[Any] = [slice(None)] * hw.ndim
    src = list(index)
    index[axis] = slice(L, n)
    src[axis] = slice(0, w)
    hw[tuple(index)] = hw[tuple(src)]
    return kw, hw


def wrap_knots(
    values: ArrayLike, knots: NDArray[np.float64], degree: int, n_ctrl: int
) -> NDArray[np.float64]:
    """Parameters mapped into ``[a, b)``, snapped to an existing knot within ``1e-12 T``.

    Parameters
    ----------
    values : array_like
    knots : ndarray
        Periodic knot vector.
    degree : int
    n_ctrl : int

    Returns
    -------
    ndarray
        The values in ``[a, b)``.

    Raises
    ------
    ParameterError
        If a value is NaN or infinite.
    """
    x = np.atleast_1d(np.asarray(values, dtype=np.float64)).ravel()
    if not np.all(np.isfinite(x)):
        i = int(np.flatnonzero(~np.isfinite(x))[0])
        raise ParameterError(f"knot values must be finite: got {float(x[i])!r}")
    a, b = float(knots[degree]), float(knots[n_ctrl])
    period = b - a
    y = a + np.mod(x - a, period)
    y = _snap(y, knots, _tol(period))
    y[y >= b] = a
    return y


def _snap(x: NDArray[np.float64], knots: NDArray[np.float64], tol: float) -> NDArray[np.float64]:
    """Each value replaced by the nearest knot when it lies within ``tol`` of it."""
    k = np.asarray(knots, dtype=np.float64)
    i = np.clip(np.searchsorted(k, x), 1, k.size - 1)
    near = np.where(np.abs(k[i - 1] - x) <= np.abs(k[i] - x), k[i - 1], k[i])
    return np.where(np.abs(near - x) <= tol, near, x)


def _copies(x: NDArray[np.float64], kext: NDArray[np.float64], period: float, lo: float, hi: float):
    """The cyclic copies ``x - T, x, x + T`` strictly inside ``(lo, hi)``, snapped to knots."""
    c = np.concatenate([x - period, x, x + period])
    c = _snap(c, kext, _tol(period))
    return np.sort(c[(c > lo) & (c < hi)])


def refine(
    degree: int, knots: ArrayLike, h: ArrayLike, new_knots: ArrayLike, s: Seam, *, axis: int = 0
) -> tuple[NDArray[np.float64], NDArray[Any]]:
    """Insert knots and all their cyclic copies (Piegl & Tiller A5.4 on the extended spline).

    Parameters
    ----------
    degree : int
    knots : array_like, shape (n_ctrl + degree + 1,)
    h : array_like, shape (..., n_ctrl, ...)
    new_knots : array_like, shape (k,)
        Any real values: each is mapped into the period ``[a, b)``.
    s : Seam
    axis : int

    Returns
    -------
    knots, h : the periodic window with ``L + k`` knots per period.

    Examples
    --------
    A uniform periodic quadratic with 4 distinct rows: inserting 1.25 (the
    copy of 0.25) adds one knot per period and keeps the rows wrapped:

    >>> from gnurbs.knots import periodic_knots
    >>> k = periodic_knots(4, 2)
    >>> h = np.array([[0.0], [1.0], [0.0], [-1.0], [0.0], [1.0]])
    >>> k2, h2 = refine(2, k, h, [1.25], seam(2, k, h))
    >>> k2.tolist()
    [-0.5, -0.25, 0.0, 0.25, 0.25, 0.5, 0.75, 1.0, 1.25, 1.25]
    >>> h2[:2, 0].tolist() == h2[-2:, 0].tolist()
    True
    """
    p, k, a, n = _arrays(degree, knots, h, axis)
    x = wrap_knots(new_knots, k, p, n)
    if x.size == 0:
        return k.copy(), a.copy()
    kext, hext, lo, hi = extend(p, k, a, s, axis=axis)
    k2, h2 = insertion.refine(p, kext, hext, _copies(x, kext, s.period, lo, hi), axis=axis)
    return extract(p, k2, h2, float(k[p]), float(k[n]), axis=axis)


def insert_knot(
    degree: int,
    knots: ArrayLike,
    h: ArrayLike,
    u: float,
    times: int,
    s: Seam,
    *,
    axis: int = 0,
) -> tuple[NDArray[np.float64], NDArray[Any]]:
    """Insert ``u`` (any real value, taken modulo the period) ``times`` times with its copies.

    Parameters
    ----------
    degree : int
    knots : array_like
    h : array_like
        Homogeneous coefficients, the periodic direction on ``axis``.
    u : float
    times : int
    s : Seam
    axis : int

    Returns
    -------
    knots : ndarray
    h : ndarray

    >>> from gnurbs.knots import periodic_knots
    >>> k = periodic_knots(5, 3)
    >>> h = np.arange(5.0)[[0, 1, 2, 3, 4, 0, 1, 2]][:, None]
    >>> k2, h2 = insert_knot(3, k, h, 0.0, 2, seam(3, k, h))
    >>> seam(3, k2, h2)
    Seam(n_period=7, period=1.0, continuity=0, n_wrapped=1)
    """
    if isinstance(times, bool) or not isinstance(times, int | np.integer) or times < 0:
        raise ParameterError(f"times must be a non-negative integer: got {times!r}")
    return refine(degree, knots, h, np.full(int(times), float(u)), s, axis=axis)


def elevate_degree(
    degree: int, knots: ArrayLike, h: ArrayLike, times: int, s: Seam, *, axis: int = 0
) -> tuple[int, NDArray[np.float64], NDArray[Any]]:
    """Raise the degree by ``times`` (Piegl & Tiller A5.9 on the extended spline).

    Every knot's multiplicity, the seam's too, grows by ``times``, so the seam
    continuity ``C^r`` is kept.

    Parameters
    ----------
    degree : int
    knots : array_like
    h : array_like
        Homogeneous coefficients, the periodic direction on ``axis``.
    times : int
    s : Seam
    axis : int

    Returns
    -------
    degree : int
    knots : ndarray
    h : ndarray

    >>> from gnurbs.knots import periodic_knots
    >>> k = periodic_knots(4, 2)
    >>> h = np.array([[0.0], [1.0], [0.0], [-1.0], [0.0], [1.0]])
    >>> p, k2, h2 = elevate_degree(2, k, h, 1, seam(2, k, h))
    >>> p, seam(p, k2, h2)
    (3, Seam(n_period=8, period=1.0, continuity=1, n_wrapped=2))
    """
    p, k, a, n = _arrays(degree, knots, h, axis)
    kext, hext, _, _ = extend(p, k, a, s, axis=axis)
    p2, k2, h2 = _degree.elevate_degree(p, kext, hext, times, axis=axis)
    kw, hw = extract(p2, k2, h2, float(k[p]), float(k[n]), axis=axis)
    return p2, kw, hw


def remove_knot(
    degree: int,
    knots: ArrayLike,
    h: ArrayLike,
    u: float,
    times: int,
    s: Seam,
    *,
    tol: float,
    dim: int,
    n_weight_columns: int,
    axis: int = 0,
) -> tuple[NDArray[np.float64], NDArray[Any], int]:
    """Remove the knot ``u`` (modulo the period) and its copies up to ``times`` times (A5.8).

    The copy inside the period decides how many removals stay within ``tol``;
    the other copies are then removed as many times. The seam keeps at least
    one copy: it starts the domain.

    Parameters
    ----------
    degree : int
    knots : array_like
    h : array_like
        Homogeneous coefficients, the periodic direction on ``axis``.
    u : float
    times : int
        Most removals.
    s : Seam
    tol : float
        Largest deviation of a removal (A5.8).
    dim, n_weight_columns : int
        Layout of the homogeneous columns.
    axis : int

    Returns
    -------
    knots, h, n_removed

    >>> from gnurbs.knots import periodic_knots
    >>> k = periodic_knots(4, 2)
    >>> h = np.array([[0.0], [1.0], [0.0], [-1.0], [0.0], [1.0]])
    >>> k2, h2 = insert_knot(2, k, h, 0.6, 1, seam(2, k, h))
    >>> k3, h3, n = remove_knot(2, k2, h2, 0.6, 1, seam(2, k2, h2), tol=1e-12, dim=1,
    ...                         n_weight_columns=0)
    >>> n, bool(np.allclose(k3, k)), bool(np.allclose(h3, h))
    (1, True, True)
    """
    p, k, a, n = _arrays(degree, knots, h, axis)
    lo_dom, hi_dom = float(k[p]), float(k[n])
    x = float(wrap_knots([u], k, p, n)[0])
    if x == lo_dom:
        times = min(int(times), p - s.continuity - 1)
        if times < 1:
            return k.copy(), a.copy(), 0
    kext, hext, lo, hi = extend(p, k, a, s, axis=axis)
    opts = {"dim": dim, "n_weight_columns": n_weight_columns, "axis": axis}
    k2, h2, done = removal.remove_knot(p, kext, hext, x, times, tol=tol, **opts)
    if done == 0:
        return k.copy(), a.copy(), 0
    others = _copies(np.array([x]), kext, s.period, lo, hi)
    for c in others[others != x]:
        k2, h2, got = removal.remove_knot(p, k2, h2, float(c), done, tol=math.inf, **opts)
        assert got == done
    kw, hw = extract(p, k2, h2, lo_dom, hi_dom, axis=axis)
    return kw, hw, done


def split_periodic(
    degree: int, knots: ArrayLike, h: ArrayLike, params: ArrayLike, s: Seam, *, axis: int = 0
) -> list[tuple[NDArray[np.float64], NDArray[Any]]]:
    """Open a periodic direction at one or more parameters (exact).

    One parameter ``u`` gives one open, clamped spline on ``[u, u + T]`` (a
    full period starting there, as splipy's ``split``); ``k`` parameters
    ``u_1 < ... < u_k`` (taken modulo the period) give the ``k`` pieces
    ``[u_1, u_2], ..., [u_k, u_1 + T]``.

    Parameters
    ----------
    degree : int
    knots : array_like
    h : array_like
        Homogeneous coefficients, the periodic direction on ``axis``.
    params : array_like
        Split parameters.
    s : Seam
    axis : int

    Returns
    -------
    list of (knots, h)
        Each piece clamped at both ends.

    Examples
    --------
    splipy's periodic split facts (``test_periodic_split``): a periodic cubic
    with 7 distinct rows has 10 rows after opening at a knot, 11 between knots:

    >>> k = np.array([-3, -2, -1, 0, 1, 2, 2.5, 4, 5, 6, 7, 8, 9, 9.5])
    >>> h = np.arange(7.0)[[0, 1, 2, 3, 4, 5, 6, 0, 1, 2]][:, None]
    >>> [len(hh) for _, hh in split_periodic(3, k, h, [1.0], seam(3, k, h))]
    [10]
    >>> ((kk, hh),) = split_periodic(3, k, h, [6.5], seam(3, k, h))
    >>> float(kk[0]), float(kk[-1]), len(hh)
    (6.5, 13.5, 11)
    """
    p, k, a, n = _arrays(degree, knots, h, axis)
    x = np.unique(wrap_knots(params, k, p, n))
    if x.size == 0:
        raise ParameterError("split needs at least one parameter")
    kext, hext, _, _ = extend(p, k, a, s, axis=axis)
    end = float(_snap(np.array([x[0] + s.period]), kext, _tol(s.period))[0])
    _, (rk, rh) = split.split(p, kext, hext, float(x[0]), axis=axis)
    pieces = []
    for e in [*x[1:].tolist(), end]:
        piece, (rk, rh) = split.split(p, rk, rh, e, axis=axis)
        pieces.append(piece)
    return pieces


def period_knots(degree: int, knots: ArrayLike, n_period: int) -> NDArray[np.float64]:
    """The knots of one period ``[a, b)`` followed by ``b`` (inverse of
    :func:`gnurbs.knots.periodic_window`).

    Parameters
    ----------
    degree : int
    knots : array_like
    n_period : int
        Number of knots in one period.

    Returns
    -------
    ndarray, shape (n_period + 1,)

    >>> period_knots(2, [-1, 0, 0, 1, 2, 3, 4, 4, 5], 5).tolist()
    [0.0, 0.0, 1.0, 2.0, 3.0, 4.0]
    """
    k = np.asarray(knots, dtype=np.float64)
    j = int(np.searchsorted(k, k[degree], side="left"))
    return np.concatenate([k[j : j + n_period], [k[k.size - degree - 1]]])


def from_period(
    degree: int, period_knots_: ArrayLike, rows: ArrayLike, *, axis: int = 0
) -> tuple[NDArray[np.float64], NDArray[Any]]:
    """The periodic window from the knots of one period and its ``L`` distinct rows.

    Parameters
    ----------
    degree : int
    period_knots_ : array_like, shape (L + 1,)
        See :func:`gnurbs.knots.periodic_window`; the seam multiplicity ``m``
        sets the continuity ``C^(p - m)``.
    rows : array_like, shape (..., L, ...)
        The distinct coefficient rows along ``axis``.

    Returns
    -------
    knots : ndarray, shape (L + 2p - m + 2,)
    h : ndarray, shape (..., L + p - m + 1, ...)
        ``rows`` followed by its first ``p - m + 1`` rows.

    >>> k, h = from_period(2, [0, 0, 1, 2, 3, 4], np.arange(5.0)[:, None])
    >>> k.tolist(), h[:, 0].tolist()
    ([-1.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 5.0], [0.0, 1.0, 2.0, 3.0, 4.0, 0.0])
    """
    kw = periodic_window(period_knots_, degree)
    a = np.asarray(rows, dtype=np.float64)
    L = np.asarray(period_knots_).size - 1
    if a.shape[axis] != L:
        from .._errors import ShapeError

        raise ShapeError(
            f"rows must hold one row per knot of the period: {L} along axis {axis}, got "
            f"{a.shape[axis]}"
        )
    n = kw.size - degree - 1
    return kw, _take(a, np.arange(n) % L, axis)


def close(
    degree: int,
    knots: ArrayLike,
    h: ArrayLike,
    *,
    continuity: int,
    tol: float,
    dim: int,
    n_weight_columns: int,
    axis: int = 0,
) -> tuple[NDArray[np.float64], NDArray[Any]]:
    """A clamped closed spline (first row = last row) as a ``C^continuity`` periodic one.

    The clamped ends ``a`` and ``b`` become the seam with multiplicity
    ``degree`` (``C^0``, exact: only the two outer knots change); the seam is
    then removed ``continuity`` times by A5.8 within ``tol``.

    Parameters
    ----------
    degree : int
    knots : array_like
        Clamped knots.
    h : array_like
        Homogeneous coefficients, the direction on ``axis``.
    continuity : int
        Seam continuity to reach.
    tol : float
        Largest deviation of a removal.
    dim, n_weight_columns : int
        Layout of the homogeneous columns.
    axis : int

    Returns
    -------
    knots : ndarray
    h : ndarray

    Raises
    ------
    OperationError
        If the knots are not clamped, the end rows differ by more than
        ``tol``, or the seam is not ``C^continuity`` within ``tol``.

    >>> k, h = close(2, [0, 0, 0, 1, 2, 3, 3, 3], np.array([[0.0], [1], [2], [1], [0.0]]),
    ...              continuity=0, tol=1e-9, dim=1, n_weight_columns=0)
    >>> k.tolist()
    [-1.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 4.0]
    """
    p = int(degree)
    k = np.asarray(knots, dtype=np.float64)
    a = np.array(h, dtype=np.float64)
    n = a.shape[axis]
    if not (np.all(k[: p + 1] == k[0]) and np.all(k[-p - 1 :] == k[-1])):
        raise OperationError("close needs clamped knots (both ends of multiplicity degree + 1)")
    first, last = _take(a, [0], axis), _take(a, [n - 1], axis)
    gap = float(np.max(np.abs(first - last)))
    if not gap <= tol:
        raise OperationError(
            f"close needs a closed spline: the first and last control rows differ by {gap} > "
            f"tol={tol}"
        )
    t = np.concatenate([k[1:n], [k[n]]])  # [a]*p, interior, b
    kw, hw = from_period(p, t, _take(a, np.arange(n - 1), axis), axis=axis)
    for _ in range(int(continuity)):
        s = seam(p, kw, hw, axis=axis)
        assert s is not None
        kw, hw, got = remove_knot(
            p,
            kw,
            hw,
            float(kw[p]),
            1,
            s,
            tol=tol,
            dim=dim,
            n_weight_columns=n_weight_columns,
            axis=axis,
        )
        if got == 0:
            raise OperationError(
                f"close: the seam is not C^{continuity} within tol={tol} "
                f"(continuity C^{seam(p, kw, hw, axis=axis).continuity} reached)"  # type: ignore[union-attr]
            )
    return kw, hw


def gnurbs_to_nurbs(
    degrees: tuple[int, ...],
    knots: tuple[NDArray[np.float64], ...],
    h: NDArray[np.float64],
    seams: tuple[Seam | None, ...],
    *,
    dim: int,
) -> tuple[tuple[int, ...], tuple[NDArray[np.float64], ...], NDArray[np.float64]]:
    """The exact NURBS of a GNURBS with periodic directions (Taheri et al. Sec. 2.1).

    The product of the weight columns (:func:`gnurbs.algorithms.convert.gnurbs_to_nurbs`)
    is built on the extended spline of every periodic direction, then the
    periodic windows are cut out: the seam keeps its continuity ``C^r`` at
    degree ``k p``.

    Parameters
    ----------
    degrees : tuple of int
    knots : tuple of ndarray
    h : ndarray
        Homogeneous coefficients (``dim`` weight columns).
    seams : tuple of Seam or None
        Per direction.
    dim : int

    Returns
    -------
    degrees, knots, h
        ``h`` holds ``[w P, w]`` with one weight column.
    """
    from .convert import gnurbs_to_nurbs as _convert

    kn = [np.asarray(k, dtype=np.float64) for k in knots]
    ends = []
    for ax, s in enumerate(seams):
        n = h.shape[ax]
        ends.append((float(kn[ax][degrees[ax]]), float(kn[ax][n])))
        if s is not None:
            kn[ax], h, _, _ = extend(degrees[ax], kn[ax], h, s, axis=ax)
    cp, w = h[..., :dim] / h[..., dim:], h[..., dim:]
    degs, kn2, cp2, w2 = _convert(tuple(degrees), tuple(kn), cp, w)
    out = np.concatenate([cp2 * w2[..., None], w2[..., None]], axis=-1)
    kn_out = [np.asarray(k, dtype=np.float64) for k in kn2]
    for ax, s in enumerate(seams):
        if s is not None:
            kn_out[ax], out = extract(degs[ax], kn_out[ax], out, *ends[ax], axis=ax)
    return tuple(int(d) for d in degs), tuple(kn_out), out


def canonical(
    degree: int, knots: ArrayLike, h: ArrayLike, s: Seam, *, axis: int = 0
) -> tuple[NDArray[np.float64], NDArray[Any]]:
    """The canonical window (``n_ctrl = L + r + 1``: exactly ``r + 1`` wrapped rows).

    A window with more wrapped rows stores the same periodic spline; splipy's
    and OpenCASCADE's periodic layouts are the canonical one.

    Parameters
    ----------
    degree : int
    knots : array_like
    h : array_like
    s : Seam
    axis : int

    Returns
    -------
    knots : ndarray
    h : ndarray

    >>> k = [-1, 0, 0, 1, 2, 3, 3, 4, 5]  # degree 2, C^0 seam, one wrapped row too many
    >>> h = np.array([[0.0], [1.0], [2.0], [3.0], [0.0], [1.0]])
    >>> k2, h2 = canonical(2, k, h, seam(2, k, h))
    >>> k2.tolist(), h2[:, 0].tolist()
    ([-1.0, 0.0, 0.0, 1.0, 2.0, 3.0, 3.0, 4.0], [0.0, 1.0, 2.0, 3.0, 0.0])
    """
    k = np.asarray(knots, dtype=np.float64)
    a = np.asarray(h)
    if s.n_wrapped == s.continuity + 1:
        return k, a
    n = a.shape[axis]
    kext, hext, _, _ = extend(degree, k, a, s, axis=axis)
    return extract(degree, kext, hext, float(k[degree]), float(k[n]), axis=axis)


def elevate_with_multiplier(
    degree: int,
    knots: ArrayLike,
    h: ArrayLike,
    q: int,
    multiplier_knots: ArrayLike,
    multiplier: ArrayLike,
    s: Seam,
    s_f: Seam,
    *,
    axis: int = 0,
) -> tuple[int, NDArray[np.float64], NDArray[np.float64]]:
    """Generalized order elevation (Taheri et al. Sec. 3) by a *periodic* multiplier ``f``.

    Both the spline and ``f`` (same domain, seam ``s_f``) are extended, multiplied
    (:func:`gnurbs.algorithms.generalized.elevate_with_multiplier`, Lemma 2) and the
    periodic window of the product is cut out: ``C^min(r, r_f)`` at the seam.

    Parameters
    ----------
    degree : int
    knots : array_like
    h : array_like
        Homogeneous coefficients, the direction on ``axis``.
    q : int
        Degree of the multiplier.
    multiplier_knots : array_like
    multiplier : array_like
        Coefficients of the multiplier ``f``.
    s, s_f : Seam
        Seams of the spline and of ``f``.
    axis : int

    Returns
    -------
    degree : int
        ``degree + q``.
    knots : ndarray
    h : ndarray
    """
    from .generalized import elevate_with_multiplier as _elevate

    p, k, a, n = _arrays(degree, knots, h, axis)
    kext, hext, _, _ = extend(p, k, a, s, axis=axis)
    fk, fc, _, _ = extend(q, np.asarray(multiplier_knots), np.asarray(multiplier)[:, None], s_f)
    p2, k2, h2 = _elevate(p, kext, hext, q, fk, fc[:, 0], axis=axis)
    kw, hw = extract(p2, k2, h2, float(k[p]), float(k[n]), axis=axis)
    return p2, kw, hw
