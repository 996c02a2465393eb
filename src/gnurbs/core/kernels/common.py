"""Shared pieces of the host evaluation kernels (:mod:`gnurbs.core.kernels`).

The numba switch and decorator, the per-knot-vector tables (bucketed span
search, P&T A2.1; reciprocal knot differences of A2.2), the per-point basis
functions (A2.2, A2.3), the four-lane helpers of the point kernels, and the
argument normalization of the entry points. Curve loops live in
:mod:`gnurbs.core.kernels.curve`, surface loops in :mod:`gnurbs.core.kernels.surface`.
"""

from __future__ import annotations

from collections.abc import Callable
from math import comb
from typing import TYPE_CHECKING, Any

import numba as numba_module  # a required dependency (pyproject.toml): no fallback
import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from numba.core.dispatcher import Dispatcher

#: Always True: numba is required (kept for code that tested it).
HAVE_NUMBA = True


def jit_kernel(fn: Callable[..., Any]) -> Dispatcher[Any]:
    """``numba.njit`` with the project options.

    Two rules keep the compile of a fresh install short (each kernel's first call
    compiles it): copy arrays inside a kernel with loops, not slice assignments
    from arrays (numba compiles a formatted shape-mismatch error for each), and
    pass input-only arrays through :func:`read_only_view` (one signature per kernel).

    Parameters
    ----------
    fn : callable

    Returns
    -------
    callable
        The compiled dispatcher.
    """
    return numba_module.njit(cache=True, fastmath=False, error_model="numpy", nogil=True)(fn)


def read_only_view(a: NDArray[Any]) -> NDArray[Any]:
    """``a`` if it is read-only, else a read-only view of it (no copy).

    Numba compiles a kernel once per argument signature, and an array's
    writability is part of it: a kernel fed the read-only arrays of a geometry
    value in one call and fresh writable ones in another compiles twice (2-6 s
    each for the insertion and fitting kernels). Input-only arrays passed
    through this keep one signature.

    Parameters
    ----------
    a : ndarray

    Returns
    -------
    ndarray
        The same data, not writeable.
    """
    if not a.flags.writeable:
        return a
    view = a.view()
    view.flags.writeable = False
    return view


# ---------------------------------------------------------------------------
# per-point building blocks and per-knot-vector tables
# ---------------------------------------------------------------------------


@jit_kernel
def span_table(knots: Any, degree: int, n_ctrl: int) -> tuple[NDArray[np.int64], float]:
    """Span ranges of ``4 (n_ctrl - degree)`` equal buckets of the domain ``[a, b]``.

    ``table[t] = (lo, hi)``: the spans of the first and of the last parameter
    of bucket ``t`` (the largest float below its upper edge), found by one
    sweep through the knots. The last row holds ``(top, top)``, ``top`` the last
    non-empty span (the largest ``i`` with ``knots[i] < b``; ``b`` may be a
    repeated knot of an unclamped vector). Returns ``(table, scale)``; a
    parameter ``x`` falls in bucket ``int((x - a) * scale)``.

    Parameters
    ----------
    knots : ndarray
    degree : int
    n_ctrl : int

    Returns
    -------
    table : ndarray of int64, shape (4 (n_ctrl - degree) + 1, 2)
    scale : float
        Buckets per unit parameter, for :func:`find_in_table`.
    """
    a = knots[degree]
    b = knots[n_ctrl]
    top = n_ctrl - 1
    while knots[top] >= b:
        top -= 1
    n_buckets = 4 * (n_ctrl - degree)
    table = np.empty((n_buckets + 1, 2), dtype=np.int64)
    step = (b - a) / n_buckets
    s = degree
    for t in range(n_buckets):
        lo = a + t * step
        while s < top and knots[s + 1] <= lo:
            s += 1
        table[t, 0] = s
        hi = a + (t + 1) * step  # spans of the floats below hi: knots strictly below
        while s < top and knots[s + 1] < hi:
            s += 1
        table[t, 1] = s
    table[n_buckets, 0] = top
    table[n_buckets, 1] = top
    return table, n_buckets / (b - a)


@jit_kernel
def find_in_table(knots: Any, degree: int, table: Any, scale: float, x: float) -> int:
    """Knot span of ``x`` (P&T A2.1): bucket look-up, then binary search inside the bucket.

    Returns the largest ``i`` in ``[degree, top]`` with ``knots[i] <= x``,
    i.e. :func:`gnurbs.knots.find_span` (the right end of the domain belongs
    to the last non-empty span ``top``, see :func:`span_table`). The halving
    is branch-free, and it is skipped when the bucket holds no knot (the
    usual case); the two fix-up loops, almost never entered, make the result
    exact whatever the rounding of the bucket index.

    Parameters
    ----------
    knots : ndarray
    degree : int
    table : ndarray
        From :func:`span_table`.
    scale : float
        Buckets per unit parameter.
    x : float

    Returns
    -------
    int
    """
    n_buckets = table.shape[0] - 1
    top = table[n_buckets, 0]
    t = min(max(int((x - knots[degree]) * scale), 0), n_buckets - 1)
    base = table[t, 0]
    n = table[t, 1] - base + 1
    while n > 1:
        half = n >> 1
        mid = base + half
        base = mid if knots[mid] <= x else base
        n -= half
    while base > degree and knots[base] > x:
        base -= 1
    while base < top and knots[base + 1] <= x:
        base += 1
    return base


@jit_kernel
def inv_table(knots: Any, degree: int, n_ctrl: int) -> NDArray[np.float64]:
    """Reciprocal knot differences of A2.2: ``inv[s, j, r] = 1 / (U[s+r+1] - U[s+r+1-j])``.

    For every span ``s`` in ``[degree, n_ctrl - 1]``, ``1 <= j <= degree`` and
    ``0 <= r < j`` (zero where the difference is zero), so the point loop
    multiplies instead of dividing.

    Parameters
    ----------
    knots : ndarray
    degree : int
    n_ctrl : int

    Returns
    -------
    ndarray, shape (n_ctrl, degree + 1, degree + 1)
    """
    p = degree
    inv = np.zeros((n_ctrl, p + 1, p + 1))
    for s in range(p, n_ctrl):
        for j in range(1, p + 1):
            for r in range(j):
                den = knots[s + r + 1] - knots[s + r + 1 - j]
                inv[s, j, r] = 1.0 / den if den != 0.0 else 0.0
    return inv


@jit_kernel
def basis_levels(
    inv: Any,
    knots: Any,
    degree: int,
    span: int,
    x: float,
    n_levels: int,
    nb: Any,
    left: Any,
    right: Any,
    levels: Any,
) -> None:
    """Basis functions of degrees ``p - n_levels + 1 .. p`` at ``x`` (P&T A2.2).

    The triangular recurrence of A2.2 passes through every lower degree;
    ``levels[k, j] = N[span - p + k + j, p - k](x)`` keeps the degrees needed
    by the derivative control points (P&T A3.4). ``nb`` ends as degree ``p``.

    Parameters
    ----------
    inv : ndarray
        From :func:`inv_table`.
    knots : ndarray
    degree : int
    span : int
    x : float
    n_levels : int
    nb, left, right, levels : ndarray
        Work arrays; ``nb`` and ``levels`` hold the result.
    """
    p = degree
    nb[0] = 1.0
    if p < n_levels:
        levels[p, 0] = 1.0
    for j in range(1, p + 1):
        left[j] = x - knots[span + 1 - j]
        right[j] = knots[span + j] - x
        saved = 0.0
        for r in range(j):
            temp = nb[r] * inv[span, j, r]
            nb[r] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        nb[j] = saved
        if p - j < n_levels:
            for r in range(j + 1):
                levels[p - j, r] = nb[r]


@jit_kernel
def basis_ders(
    knots: Any,
    degree: int,
    span: int,
    x: float,
    n_derivs: int,
    ders: Any,
    ndu: Any,
    a: Any,
    left: Any,
    right: Any,
) -> None:
    """Basis functions and derivatives ``ders[k, j]`` for ``k <= n_derivs`` (P&T A2.3).

    Rows ``k > degree`` are zero. Zero denominators (only possible outside
    the support) give zero, as in :func:`gnurbs.basis._basis_derivatives_kernel`.

    Parameters
    ----------
    knots : ndarray
    degree : int
    span : int
    x : float
    n_derivs : int
    ders : ndarray, shape (n_derivs + 1, degree + 1)
        Filled with the result.
    ndu, a, left, right : ndarray
        Work arrays.
    """
    p = degree
    ndu[0, 0] = 1.0
    for j in range(1, p + 1):
        left[j] = x - knots[span + 1 - j]
        right[j] = knots[span + j] - x
        saved = 0.0
        for r in range(j):
            ndu[j, r] = right[r + 1] + left[j - r]
            den = ndu[j, r]
            temp = ndu[r, j - 1] / den if den != 0.0 else 0.0
            ndu[r, j] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        ndu[j, j] = saved
    for j in range(p + 1):
        ders[0, j] = ndu[j, p]
    for k in range(1, n_derivs + 1):
        for j in range(p + 1):
            ders[k, j] = 0.0
    nd = min(n_derivs, p)
    for r in range(p + 1):
        s1 = 0
        s2 = 1
        a[0, 0] = 1.0
        for k in range(1, nd + 1):
            d = 0.0
            rk = r - k
            pk = p - k
            if r >= k:
                den = ndu[pk + 1, rk]
                a[s2, 0] = a[s1, 0] / den if den != 0.0 else 0.0
                d = a[s2, 0] * ndu[rk, pk]
            j1 = 1 if rk >= -1 else -rk
            j2 = k - 1 if r - 1 <= pk else p - r
            for j in range(j1, j2 + 1):
                den = ndu[pk + 1, rk + j]
                a[s2, j] = (a[s1, j] - a[s1, j - 1]) / den if den != 0.0 else 0.0
                d += a[s2, j] * ndu[rk + j, pk]
            if r <= pk:
                den = ndu[pk + 1, r]
                a[s2, k] = -a[s1, k - 1] / den if den != 0.0 else 0.0
                d += a[s2, k] * ndu[r, pk]
            ders[k, r] = d
            s1, s2 = s2, s1
    fac = float(p)
    for k in range(1, nd + 1):
        for j in range(p + 1):
            ders[k, j] *= fac
        fac *= p - k


@jit_kernel
def lane_value(a0: float, a1: float, a2: float, a3: float, i: int) -> float:
    """``(a0, a1, a2, a3)[i]`` without memory traffic.

    Parameters
    ----------
    a0, a1, a2, a3 : float
    i : int

    Returns
    -------
    float
    """
    if i == 0:
        return a0
    if i == 1:
        return a1
    if i == 2:
        return a2
    return a3


@jit_kernel
def store4(
    out: Any, i: int, j: int, a0: float, a1: float, a2: float, a3: float, dim: int, k: int
) -> None:
    """Write the Cartesian point of homogeneous lanes ``a`` to ``out[i, j, :]``.

    ``k = 0``: ``a`` is the point; ``k = 1``: divide by lane ``dim``;
    ``k = dim``: coordinate ``d`` divided by lane ``dim + d`` (GNURBS, so
    ``dim <= 2``). Straight-line code: the branches depend on ``dim`` and
    ``k`` only and are always predicted.

    Parameters
    ----------
    out : ndarray
    i, j : int
        Index in ``out``.
    a0, a1, a2, a3 : float
        The homogeneous lanes.
    dim, k : int
        Dimension and number of weight columns.
    """
    if k == 0:
        out[i, j, 0] = a0
        if dim > 1:
            out[i, j, 1] = a1
        if dim > 2:
            out[i, j, 2] = a2
        if dim > 3:
            out[i, j, 3] = a3
    elif k == 1:
        inv = 1.0 / lane_value(a0, a1, a2, a3, dim)
        out[i, j, 0] = a0 * inv
        if dim > 1:
            out[i, j, 1] = a1 * inv
        if dim > 2:
            out[i, j, 2] = a2 * inv
    elif dim == 1:
        out[i, j, 0] = a0 * (1.0 / a1)
    else:
        out[i, j, 0] = a0 * (1.0 / a2)
        out[i, j, 1] = a1 * (1.0 / a3)


# ---------------------------------------------------------------------------
# argument normalization for the entry points
# ---------------------------------------------------------------------------


def as_f64(a: Any) -> NDArray[np.float64]:
    """C-contiguous, writable float64 array (copy only when needed).

    Parameters
    ----------
    a : array_like

    Returns
    -------
    ndarray
    """
    a = np.asarray(a, dtype=np.float64)
    if not (a.flags.c_contiguous and a.flags.writeable):
        a = np.array(a, dtype=np.float64, order="C")
    return a


def as_lanes(h: Any) -> NDArray[np.float64] | None:
    """``h`` zero-padded to four columns (``c <= 4``), or None when it has more.

    Parameters
    ----------
    h : array_like, shape (..., c)

    Returns
    -------
    ndarray, shape (..., 4), or None
    """
    h = np.asarray(h, dtype=np.float64)
    c = h.shape[-1]
    if c > 4:
        return None
    if c == 4:
        return as_f64(h)
    out = np.zeros((*h.shape[:-1], 4))
    out[..., :c] = h
    return out


_BINOM: dict[int, Any] = {}


def binomial_table(n: int) -> NDArray[np.float64]:
    """Binomial table ``B[i, j] = comb(i, j)``, shape (n + 1, n + 1), memoized.

    Parameters
    ----------
    n : int

    Returns
    -------
    ndarray, shape (n + 1, n + 1)
    """
    b = _BINOM.get(n)
    if b is None:
        b = np.array([[comb(i, j) for j in range(n + 1)] for i in range(n + 1)], np.float64)
        _BINOM[n] = b
    return b
