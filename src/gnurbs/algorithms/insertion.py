"""Knot insertion and knot refinement on homogeneous coefficients.

Both operations are exact and linear: the refined spline has the same
geometry and its coefficients are convex combinations of the old ones. They
act along one axis of the coefficient array, so one implementation serves
curves and both directions of a surface (Piegl & Tiller A5.3, A5.5), and on
homogeneous coefficients ``[w * P, w]``, so it serves B-splines, NURBS and
GNURBS alike.

- :func:`insert_knot`: one knot, ``times`` times (Piegl & Tiller A5.1),
  vectorized over the columns in NumPy; it also runs on object arrays of
  :class:`fractions.Fraction`, giving exact rational results.
- :func:`refine`: many knots at once (Piegl & Tiller A5.4), a compiled
  (numba) kernel on a 2-D block ``(n_ctrl, n_cols)``.
- :func:`insertion_matrix`: the knot insertion operator ``T`` as a sparse
  matrix, ``h_new = T @ h_old``.

The kernels trust the coefficient array; they check the knots to insert
against the domain and the multiplicity limit, because the public methods
pass the user's values straight through.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import KnotVectorError, ParameterError
from .._guards import nonnegative_int
from ..core.kernels.common import read_only_view
from ._axis import as_columns, from_columns

if TYPE_CHECKING:
    from scipy import sparse


__all__ = ["insert_knot", "refine", "refine_cartesian", "insertion_matrix"]


def _max_multiplicity(degree: int) -> int:
    """Largest multiplicity an inserted knot may reach: ``degree`` (1 for degree 0)."""
    return max(degree, 1)


def insert_knot(
    degree: int, knots: NDArray[Any], h: NDArray[Any], u: Any, times: int = 1, *, axis: int = 0
) -> tuple[NDArray[Any], NDArray[Any]]:
    """Insert the knot ``u`` ``times`` times (Piegl & Tiller A5.1, along ``axis``: A5.3).

    Parameters
    ----------
    degree : int
        Degree ``p`` in the direction of ``axis``.
    knots : ndarray, shape (n_ctrl + degree + 1,)
    h : ndarray, shape (..., n_ctrl, ...)
        Coefficients (homogeneous for rational geometry); ``h.shape[axis] == n_ctrl``.
        float64, or an object array of :class:`fractions.Fraction` (with object
        ``knots`` and ``u``) for exact rational arithmetic.
    u : float
        Parameter in the closed domain ``[knots[p], knots[n_ctrl]]``.
    times : int
        How many times to insert ``u``; 0 returns the inputs unchanged.
    axis : int

    Returns
    -------
    knots : ndarray, shape (n_ctrl + degree + 1 + times,)
    h : ndarray, shape of ``h`` with ``n_ctrl + times`` along ``axis``

    Raises
    ------
    KnotVectorError
        If ``times`` is negative or the multiplicity of ``u`` would exceed
        ``degree`` (1 for degree 0).
    ParameterError
        If ``u`` is NaN or outside the domain.

    Examples
    --------
    Inserting 0.5 into a quadratic Bezier curve, by hand: the new points are
    ``P0, (P0 + P1) / 2, (P1 + P2) / 2, P2``.

    >>> k, h = insert_knot(2, np.array([0, 0, 0, 1, 1, 1.0]), np.array([[0.0], [2.0], [4.0]]), 0.5)
    >>> k.tolist(), h[:, 0].tolist()
    ([0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0], [0.0, 1.0, 3.0, 4.0])
    """
    p = int(degree)
    times = nonnegative_int(times, "times", KnotVectorError)
    knots = np.asarray(knots)
    n_ctrl = h.shape[axis]
    lo, hi = knots[p], knots[n_ctrl]
    if not (lo <= u <= hi):
        raise ParameterError(
            f"u must lie in the domain [{float(lo)}, {float(hi)}]: got u={float(u)}"
        )
    if times == 0:
        return knots, h
    s = int(np.count_nonzero(knots == u))
    limit = _max_multiplicity(p)
    if s + times > limit:
        raise KnotVectorError(
            f"inserting u={u!r} times={times} would raise its multiplicity from {s} to "
            f"{s + times} > {'degree' if p else 'max(degree, 1)'} = {limit}"
        )
    block, rest = as_columns(h, axis)
    if not _is_exact(knots, block):
        knots = np.asarray(knots, dtype=np.float64)
        block = block.astype(np.float64, copy=False)
    if u == hi:
        # the right end of an (unclamped) domain: A5.1 wants the copies of u at
        # knots[span - s + 1 .. span] with u < knots[span + 1], so insert -u at the
        # left end of the mirrored spline (negation is exact).
        k2, b2 = _a51(p, -knots[::-1], block[::-1], -u, times, s)
        new_knots, new_block = -k2[::-1], b2[::-1]
    else:
        new_knots, new_block = _a51(p, knots, block, u, times, s)
    return new_knots, from_columns(np.ascontiguousarray(new_block), rest, axis)


def _a51(
    p: int, knots: NDArray[Any], block: NDArray[Any], u: Any, times: int, s: int
) -> tuple[NDArray[Any], NDArray[Any]]:
    """Piegl & Tiller A5.1 on a block ``(n_ctrl, n_cols)``, vectorized over columns.

    Requires ``knots[span] <= u < knots[span + 1]`` for ``span`` the last index with
    ``knots[span] <= u`` (at most ``n_ctrl - 1``), and ``s`` the multiplicity of ``u``.
    """
    n_ctrl = block.shape[0]
    k = min(int(np.searchsorted(knots, u, side="right")) - 1, n_ctrl - 1)
    r = times
    out = np.empty((n_ctrl + r, block.shape[1]), dtype=block.dtype)
    out[: k - p + 1] = block[: k - p + 1]
    out[k - s + r :] = block[k - s :]
    rw = block[k - p : k - s + 1].copy()
    for j in range(1, r + 1):
        left = k - p + j
        m = p - j - s + 1
        if m > 0:
            num = u - knots[left : left + m]
            den = knots[k + 1 : k + 1 + m] - knots[left : left + m]
            alpha = (num / den)[:, None]
            rw[:m] = alpha * rw[1 : m + 1] + (1 - alpha) * rw[:m]
        out[left] = rw[0]
        out[k + r - j - s] = rw[p - j - s]
    left = k - p + r
    if k - s - left > 1:
        out[left + 1 : k - s] = rw[1 : k - s - left]
    ins = np.empty(r, dtype=knots.dtype)
    ins[:] = u
    new_knots = np.concatenate([knots[: k + 1], ins, knots[k + 1 :]])
    return new_knots, out


# -- refinement (A5.4) ------------------------------------------------------------


@numba.njit(cache=True)
def _check_multiplicity(knots: Any, x: Any, limit: int) -> int:  # pragma: no cover - compiled
    """Index in sorted ``x`` of the first knot whose multiplicity would exceed ``limit``, or -1."""
    n = knots.shape[0]
    r = x.shape[0]
    j = 0
    i = 0
    while j < r:
        v = x[j]
        j2 = j
        while j2 < r and x[j2] == v:
            j2 += 1
        while i < n and knots[i] < v:
            i += 1
        i2 = i
        while i2 < n and knots[i2] == v:
            i2 += 1
        if (j2 - j) + (i2 - i) > limit:
            return j
        j = j2
    return -1


@numba.njit(cache=True)
def refine_kernel(
    p: int, knots: Any, h: Any, x: Any, knots_out: Any, h_out: Any
) -> None:  # pragma: no cover - compiled
    """Piegl & Tiller A5.4 (RefineKnotVectCurve) on a block ``h`` of shape ``(n_ctrl, n_cols)``.

    ``x`` is sorted and non-empty; ``knots_out`` (``len(knots) + len(x)``) and ``h_out``
    (``(n_ctrl + len(x), n_cols)``) are filled in place. The pure-Python version
    (``refine_kernel.py_func``) runs on object arrays of fractions.

    Parameters
    ----------
    p : int
        Degree.
    knots : ndarray, shape (n_ctrl + p + 1,)
    h : ndarray, shape (n_ctrl, n_cols)
    x : ndarray, shape (r,)
        Sorted knots to insert.
    knots_out : ndarray, shape (n_ctrl + p + 1 + r,)
        Filled with the refined knots.
    h_out : ndarray, shape (n_ctrl + r, n_cols)
        Filled with the refined coefficients.
    """
    n_ctrl = h.shape[0]
    n_cols = h.shape[1]
    n = n_ctrl - 1
    m = n + p + 1
    r = x.shape[0] - 1
    # spans of x[0] and x[r] (A2.1, binary search; written out so that the
    # pure-Python version runs on fractions)
    spans = [0, 0]
    for e in range(2):
        u = x[0] if e == 0 else x[r]
        if u >= knots[n]:
            spans[e] = n
        else:
            lo = p
            hi = n
            while hi - lo > 1:
                mid = (lo + hi) // 2
                if knots[mid] <= u:
                    lo = mid
                else:
                    hi = mid
            spans[e] = lo
    a = spans[0]
    b = spans[1] + 1
    for j in range(a - p + 1):
        for c in range(n_cols):
            h_out[j, c] = h[j, c]
    for j in range(b - 1, n + 1):
        for c in range(n_cols):
            h_out[j + r + 1, c] = h[j, c]
    for j in range(a + 1):
        knots_out[j] = knots[j]
    for j in range(b + p, m + 1):
        knots_out[j + r + 1] = knots[j]
    i = b + p - 1
    k = b + p + r
    for j in range(r, -1, -1):
        while x[j] <= knots[i] and i > a:
            for c in range(n_cols):
                h_out[k - p - 1, c] = h[i - p - 1, c]
            knots_out[k] = knots[i]
            k -= 1
            i -= 1
        for c in range(n_cols):
            h_out[k - p - 1, c] = h_out[k - p, c]
        for ll in range(1, p + 1):
            ind = k - p + ll
            alfa = knots_out[k + ll] - x[j]
            if alfa == 0:
                for c in range(n_cols):
                    h_out[ind - 1, c] = h_out[ind, c]
            else:
                alfa = alfa / (knots_out[k + ll] - knots[i - p + ll])
                beta = 1 - alfa
                for c in range(n_cols):
                    h_out[ind - 1, c] = alfa * h_out[ind - 1, c] + beta * h_out[ind, c]
        knots_out[k] = x[j]
        k -= 1


def _is_exact(*arrays: NDArray[Any]) -> bool:
    return any(a.dtype == object for a in arrays)


@numba.njit(cache=True)
def _refine_fused(
    p: int, knots: Any, h: Any, new_knots: Any, dim: int, k: int
) -> Any:  # pragma: no cover - compiled
    """Check and refine in one compiled call (A5.4), then leave homogeneous form.

    ``new_knots`` is sorted (:func:`_float_knots`); ``h`` is a float64 block ``(n_ctrl,
    n_cols)``. Returns ``(ok, knots_out, points, weights)``. ``ok`` is False (and the arrays
    empty) when ``new_knots`` is empty, holds a NaN or a value outside the domain, or would
    raise a multiplicity above the limit: the caller then takes the checked path, which raises
    the specific error. With ``k = 0`` ``points`` is the refined block itself (pass ``dim =
    n_cols``); otherwise ``points = h_out[:, :dim] / weights`` (coordinate ``d`` over weight
    column ``dim`` for NURBS, ``dim + d`` for GNURBS) and ``weights`` is ``h_out[:, dim:]``
    flattened row by row, as :func:`gnurbs.core.homogeneous.from_homogeneous`.
    """
    n_ctrl = h.shape[0]
    n_cols = h.shape[1]
    x = new_knots
    r = x.shape[0]
    ok = r > 0
    lo = knots[p]
    hi = knots[n_ctrl]
    for j in range(r):
        if not (x[j] >= lo and x[j] <= hi):
            ok = False
            break
    if ok and _check_multiplicity(knots, x, max(p, 1)) >= 0:
        ok = False
    if not ok:
        return False, np.empty(0), np.empty((0, n_cols)), np.empty(0)
    n_out = n_ctrl + r
    knots_out = np.empty(knots.shape[0] + r)
    h_out = np.empty((n_out, n_cols))
    refine_kernel(p, knots, h, x, knots_out, h_out)
    if k == 0:
        return True, knots_out, h_out, np.empty(0)
    pts = np.empty((n_out, dim))
    w = np.empty(n_out * k)
    for i in range(n_out):
        for d in range(dim):
            pts[i, d] = h_out[i, d] / h_out[i, dim if k == 1 else dim + d]
        for j in range(k):
            w[i * k + j] = h_out[i, dim + j]
    return True, knots_out, pts, w


_F64 = np.dtype(np.float64)


def _float_knots(new_knots: Any) -> Any:
    """``new_knots`` sorted, as a read-only 1-D float64 array, or None for object arrays.

    Sorted here by NumPy, not in :func:`_refine_fused`: numba's ``np.sort`` (a quicksort
    compiled with the kernel) took about 3 s of each of its compiles.
    """
    x = new_knots if type(new_knots) is np.ndarray else np.asarray(new_knots)
    if x.dtype is not _F64:
        if x.dtype == object:
            return None
        x = np.asarray(x, dtype=np.float64)
    x = np.sort(x.reshape(-1))
    x.flags.writeable = False
    return x


def _refine_block(
    p: int, knots: NDArray[Any], block: NDArray[Any], x: NDArray[Any]
) -> tuple[NDArray[Any], NDArray[Any]]:
    """A5.4 on a 2-D block with checked, sorted, non-empty ``x``."""
    exact = _is_exact(knots, block, x)
    dtype = object if exact else np.float64
    if not exact:
        knots = np.ascontiguousarray(knots, dtype=np.float64)
        block = np.ascontiguousarray(block, dtype=np.float64)
    knots_out = np.empty(knots.shape[0] + x.shape[0], dtype=dtype)
    h_out = np.empty((block.shape[0] + x.shape[0], block.shape[1]), dtype=dtype)
    if exact:
        refine_kernel.py_func(p, knots, block, x, knots_out, h_out)
    else:
        refine_kernel(p, knots, block, x, knots_out, h_out)
    return knots_out, h_out


def _show(v: Any) -> str:
    """A knot value for a message: ``0.5`` for floats (not ``np.float64(0.5)``), else repr."""
    return repr(float(v)) if isinstance(v, float | np.floating) else repr(v)


def _checked_new_knots(p: int, knots: NDArray[Any], n_ctrl: int, new_knots: Any) -> NDArray[Any]:
    """Sorted new knots, checked against the domain and the multiplicity limit."""
    x = np.asarray(new_knots)
    if x.dtype != object:
        x = np.asarray(x, dtype=np.float64)
    x = np.sort(x.reshape(-1))
    if x.size == 0:
        return x
    lo, hi = knots[p], knots[n_ctrl]
    if not (x[0] >= lo and x[-1] <= hi):
        bad = x[0] if not x[0] >= lo else x[-1]
        raise ParameterError(
            f"new_knots must lie in the domain [{_show(lo)}, {_show(hi)}]: got {_show(bad)}"
        )
    limit = _max_multiplicity(p)
    if _is_exact(knots, x):
        j = _check_multiplicity.py_func(knots, x, limit)
    else:
        j = _check_multiplicity(knots, x, limit)
    if j >= 0:
        v = x[j]
        total = int(np.count_nonzero(knots == v) + np.count_nonzero(x == v))
        raise KnotVectorError(
            f"new_knots: knot {_show(v)} would reach multiplicity {total} > "
            f"{'degree' if p else 'max(degree, 1)'} = {limit}"
        )
    return x


def refine(
    degree: int, knots: NDArray[Any], h: NDArray[Any], new_knots: ArrayLike, *, axis: int = 0
) -> tuple[NDArray[Any], NDArray[Any]]:
    """Insert many knots at once (Piegl & Tiller A5.4; along ``axis``: A5.5).

    Parameters
    ----------
    degree : int
    knots : ndarray, shape (n_ctrl + degree + 1,)
    h : ndarray, shape (..., n_ctrl, ...)
        float64 (compiled kernel) or object arrays of fractions (exact, slow).
    new_knots : array_like, shape (r,)
        Knots to insert, in any order, repeats allowed, inside the closed
        domain; no knot may end up with multiplicity above ``degree`` (1 for
        degree 0).
    axis : int

    Returns
    -------
    knots : ndarray, shape (n_ctrl + degree + 1 + r,)
    h : ndarray, shape of ``h`` with ``n_ctrl + r`` along ``axis``

    Raises
    ------
    ParameterError
        If a new knot is NaN or outside the domain.
    KnotVectorError
        If a knot would exceed the multiplicity limit.

    Notes
    -----
    float64 input runs as one compiled call (:func:`_refine_fused`: sort,
    checks and A5.4); only empty or invalid ``new_knots`` and exact (object)
    arrays take the step-by-step path, which raises the specific error.

    Examples
    --------
    A straight line stays a line, its control points at the Greville abscissae:

    >>> k, h = refine(1, np.array([0, 0, 1, 1.0]), np.array([[0.0], [1.0]]), [0.75, 0.25])
    >>> k.tolist(), h[:, 0].tolist()
    ([0.0, 0.0, 0.25, 0.75, 1.0, 1.0], [0.0, 0.25, 0.75, 1.0])
    """
    p = int(degree)
    knots = np.asarray(knots)
    direct = axis == 0 and h.ndim == 2
    x = _float_knots(new_knots)
    if x is not None and knots.dtype is _F64 and knots.ndim == 1 and h.dtype is _F64:
        if direct and h.flags.c_contiguous:
            block, rest = h, h.shape[1:]
        else:
            block, rest = as_columns(h, axis)
        kn = knots if knots.flags.c_contiguous else np.ascontiguousarray(knots)
        ok, k2, b2, _ = _refine_fused(
            p, read_only_view(kn), read_only_view(block), x, block.shape[1], 0
        )
        if ok:
            return k2, (b2 if direct else from_columns(b2, rest, axis))
    # exact arithmetic, empty or invalid new knots (raises the specific error)
    n_ctrl = h.shape[axis]
    x = _checked_new_knots(p, knots, n_ctrl, new_knots)
    if x.size == 0:
        return knots, h
    if direct and h.flags.c_contiguous:
        block, rest = h, h.shape[1:]
    else:
        block, rest = as_columns(h, axis)
    k2, b2 = _refine_block(p, knots, block, x)
    return k2, (b2 if direct else from_columns(b2, rest, axis))


def refine_cartesian(
    degree: int,
    knots: NDArray[Any],
    h: NDArray[Any],
    new_knots: ArrayLike,
    *,
    dim: int,
    n_weight_columns: int,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64] | None] | None:
    """Refine a curve and return its new knots, control points and weights (A5.4).

    The fast path of :meth:`gnurbs.Curve.refine`: one compiled call sorts and
    checks ``new_knots``, runs A5.4 on the homogeneous coefficients and divides
    back. The arrays are fresh and read-only.

    Parameters
    ----------
    degree : int
    knots : ndarray, shape (n_ctrl + degree + 1,)
    h : ndarray, shape (n_ctrl, dim + n_weight_columns)
        Homogeneous coefficients ``[w * P, w]``.
    new_knots : array_like, shape (r,)
    dim : int
    n_weight_columns : int
        0 (B-spline), 1 (NURBS) or ``dim`` (GNURBS).

    Returns
    -------
    (knots, control_points, weights) or None
        Shapes ``(n_ctrl + degree + 1 + r,)``, ``(n_ctrl + r, dim)`` and
        ``None`` / ``(n_ctrl + r,)`` / ``(n_ctrl + r, dim)``. None when the
        fast path does not apply (non-float64 data, empty or invalid
        ``new_knots``): use :func:`refine`, which raises the specific error.

    >>> kn, cp, w = refine_cartesian(1, np.array([0, 0, 1, 1.0]),
    ...                              np.array([[0.0, 1.0], [4.0, 2.0]]), [0.5],
    ...                              dim=1, n_weight_columns=1)
    >>> cp[:, 0].tolist(), w.tolist()
    ([0.0, 1.3333333333333333, 2.0], [1.0, 1.5, 2.0])
    """
    x = _float_knots(new_knots)
    if (
        x is None
        or type(knots) is not np.ndarray
        or knots.dtype is not _F64
        or not knots.flags.c_contiguous
        or type(h) is not np.ndarray
        or h.dtype is not _F64
        or h.ndim != 2
        or not h.flags.c_contiguous
    ):
        return None
    k = int(n_weight_columns)
    ok, kn, cp, w = _refine_fused(
        int(degree), read_only_view(knots), read_only_view(h), x, int(dim), k
    )
    if not ok:
        return None
    kn.setflags(write=False)
    cp.setflags(write=False)
    if k == 0:
        return kn, cp, None
    if k > 1:
        w = w.reshape(cp.shape)
    w.setflags(write=False)
    return kn, cp, w


def insertion_matrix(degree: int, knots: ArrayLike, new_knots: ArrayLike) -> sparse.csr_array:
    """The knot insertion operator ``T`` with ``h_new = T @ h_old``.

    Obtained by refining the identity (Piegl & Tiller A5.4 on the unit
    coefficient vectors, i.e. the discrete B-splines of the Oslo algorithm).
    Row ``i`` has at most ``degree + 1`` non-zeros, all in ``[0, 1]`` and
    summing to 1 (partition of unity). Built densely, so it costs
    ``O(n_new * n_ctrl)`` memory.

    Parameters
    ----------
    degree : int
    knots : array_like, shape (n_ctrl + degree + 1,)
    new_knots : array_like, shape (r,)

    Returns
    -------
    scipy.sparse.csr_array, shape (n_ctrl + r, n_ctrl)

    >>> insertion_matrix(1, [0, 0, 1, 1], [0.5]).toarray().tolist()
    [[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]]
    """
    from scipy import sparse

    p = int(degree)
    k = np.asarray(knots, dtype=np.float64)
    n_ctrl = k.shape[0] - p - 1
    _, t = refine(p, k, np.eye(n_ctrl), new_knots)
    return sparse.csr_array(t)
