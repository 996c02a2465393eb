"""Knot removal for B-spline, NURBS and GNURBS coefficients along an axis.

Knot removal (Piegl & Tiller Sec. 5.4, A5.8 RemoveCurveKnot) is the inverse
of knot insertion: it finds coefficients for the knot vector without one
copy of ``u`` and succeeds when the spline is (within a tolerance) still in
the smaller space. It runs on the host (the result's shape depends on the
data), as one compiled kernel (:func:`remove_curve_knot`, shared with the exact
recomposition of :mod:`gnurbs.algorithms._recompose`), on the homogeneous
coefficients ``H = [W * P, W]`` (:mod:`gnurbs.core.homogeneous`), along one
axis, so one implementation serves curves and both directions of surfaces: a
surface knot is removed only when every row of the other direction passes the
same test.

The tolerance is on the Cartesian geometry. A5.8 compares homogeneous
coefficients, whose difference ``d`` bounds the change of the homogeneous
spline; the Cartesian change is then at most
``(1 + |P|_max) d / (w_min - d)`` (the exact form of P&T eq. 5.30, whose
first-order version is ``TOL = tol w_min / (1 + |P|_max)``). For a GNURBS the
bound is taken per coordinate (each coordinate has its own weight column)
and the coordinate bounds are combined in the Euclidean norm. Successive
removals add their bounds, so the total change stays below ``tol``.

Each removal step runs the removal equations (P&T eq. 5.28) from both ends of
the affected coefficients and compares the two estimates that meet in the
middle. The comparison of a surface is made for every row of the other
direction and the worst row decides. The steps' bounds add up and removal
stops before their sum exceeds ``tol``, a slightly stricter rule than the
book's per-step test. Knots of multiplicity ``degree`` and ``degree + 1`` are
handled as in A5.8 (for ``degree + 1`` the test is that the two coefficients
on each side of the discontinuity coincide).
"""

from __future__ import annotations

import math
from typing import Any

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import ParameterError

__all__ = ["remove_knot", "remove_all_removable"]


def _as_rows(h: NDArray[Any], axis: int) -> tuple[NDArray[np.float64], Any]:
    """``h`` as a float64 copy of shape ``(n_ctrl, n_rows, n_cols)`` and how to undo it."""
    a = np.asarray(h, dtype=np.float64)
    if a.ndim == 1:
        cur = a.reshape(a.shape[0], 1, 1).copy()
        return cur, lambda c: c.reshape(c.shape[0])
    moved = np.moveaxis(a, axis, 0)
    rest = moved.shape[1:]
    cur = moved.reshape(moved.shape[0], -1, moved.shape[-1]).copy()

    def undo(c: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.moveaxis(c.reshape((c.shape[0], *rest)), 0, axis)

    return cur, undo


@numba.njit(cache=True)
def _error_bound(
    diff: Any, pw: Any, n_coefs: int, dim: int, k: int, n_cols: int
) -> float:  # pragma: no cover - compiled
    """Bound on the Cartesian change of a removal whose coefficient mismatch is ``diff``.

    ``diff`` (n_rows * n_cols,) is the difference of homogeneous coefficients found by
    the A5.8 test, row by row; ``pw[:n_coefs]`` (n_coefs, n_rows * n_cols) holds the
    coefficients before this removal (for ``|P|_max`` and ``w_min``). B-spline: the
    largest row norm of ``diff``; NURBS: ``(1 + |P|_max) d / (w_min - d)``; GNURBS: that
    bound per coordinate (its own weight column), combined in the Euclidean norm.
    """
    n_rows = diff.shape[0] // n_cols
    d2 = 0.0
    if k <= 1:
        for row in range(n_rows):
            acc = 0.0
            for c in range(n_cols):
                acc += diff[row * n_cols + c] ** 2
            d2 = max(d2, acc)
        d = np.sqrt(d2)
        if k == 0:
            return d
        pmax2 = 0.0
        wmin = np.inf
        for i in range(n_coefs):
            for row in range(n_rows):
                w = pw[i, row * n_cols + dim]
                wmin = min(wmin, w)
                acc = 0.0
                for c in range(dim):
                    acc += (pw[i, row * n_cols + c] / w) ** 2
                pmax2 = max(pmax2, acc)
        if d >= wmin:
            return np.inf
        return (1.0 + np.sqrt(pmax2)) * d / (wmin - d)
    # GNURBS: coordinate j is the scalar rational (h[.., j], h[.., dim + j])
    total = 0.0
    for j in range(dim):
        pmax = 0.0
        wmin = np.inf
        for i in range(n_coefs):
            for row in range(n_rows):
                w = pw[i, row * n_cols + dim + j]
                wmin = min(wmin, w)
                pmax = max(pmax, abs(pw[i, row * n_cols + j] / w))
        d2 = 0.0
        for row in range(n_rows):
            d2 = max(d2, diff[row * n_cols + j] ** 2 + diff[row * n_cols + dim + j] ** 2)
        d = np.sqrt(d2)
        if d >= wmin:
            return np.inf
        total += ((1.0 + pmax) * d / (wmin - d)) ** 2
    return np.sqrt(total)


@numba.njit(cache=True, inline="always")
def _solve_from_both_ends(
    uk: Any, pw: Any, temp: Any, u: float, first: int, last: int, t: int, order: int
) -> Any:  # pragma: no cover - compiled
    """One A5.8 step: the removal equations (P&T eq. 5.28) from both ends into ``temp``.

    Returns ``(i, j, ii, jj)``: where the two sweeps stopped, in ``pw`` and ``temp``.
    """
    off = first - 1
    for c in range(pw.shape[1]):
        temp[0, c] = pw[off, c]
        temp[last + 1 - off, c] = pw[last + 1, c]
    i = first
    j = last
    ii = 1
    jj = last - off
    while j - i > t:
        alfi = (u - uk[i]) / (uk[i + order + t] - uk[i])
        alfj = (u - uk[j - t]) / (uk[j + order] - uk[j - t])
        for c in range(pw.shape[1]):
            temp[ii, c] = (pw[i, c] - (1.0 - alfi) * temp[ii - 1, c]) / alfi
            temp[jj, c] = (pw[j, c] - alfj * temp[jj + 1, c]) / (1.0 - alfj)
        i += 1
        ii += 1
        j -= 1
        jj -= 1
    return i, j, ii, jj


@numba.njit(cache=True, inline="always")
def _step_error(
    uk: Any,
    pw: Any,
    temp: Any,
    diff: Any,
    u: float,
    ends: Any,
    t: int,
    order: int,
    n_coefs: int,
    dim: int,
    k: int,
    n_cols: int,
) -> float:  # pragma: no cover - compiled
    """The Cartesian error bound of the step whose sweeps ended at ``ends = (i, j, ii, jj)``:
    the mismatch of the two estimates that meet in the middle (A5.8), through
    :func:`_error_bound`."""
    i, j, ii, jj = ends
    if j - i < t:
        for c in range(pw.shape[1]):
            diff[c] = temp[ii - 1, c] - temp[jj + 1, c]
    else:
        alfi = (u - uk[i]) / (uk[i + order + t] - uk[i])
        for c in range(pw.shape[1]):
            diff[c] = pw[i, c] - (alfi * temp[ii + t + 1, c] + (1.0 - alfi) * temp[ii - 1, c])
    return _error_bound(diff, pw, n_coefs, dim, k, n_cols)


@numba.njit(cache=True, inline="always")
def _store_step(pw: Any, temp: Any, first: int, last: int, t: int) -> None:  # pragma: no cover
    """Accept the step: copy the new coefficients from ``temp`` into ``pw`` (A5.8)."""
    off = first - 1
    i = first
    j = last
    while j - i > t:
        for c in range(pw.shape[1]):
            pw[i, c] = temp[i - off, c]
            pw[j, c] = temp[j - off, c]
        i += 1
        j -= 1


@numba.njit(cache=True, inline="always")
def _shift_out(
    uk: Any, pw: Any, r: int, s: int, p: int, n_knots: int, n_coefs: int, t: int
) -> None:
    """Close the gaps after ``t`` removals of ``uk[r]``: shift knots and coefficients (A5.8)."""
    for kk in range(r + 1, n_knots):
        uk[kk - t] = uk[kk]
    j = (2 * r - s - p) // 2  # fout
    i = j
    for kk in range(1, t):
        if kk % 2 == 1:
            i += 1
        else:
            j -= 1
    for kk in range(i + 1, n_coefs):
        for c in range(pw.shape[1]):
            pw[j, c] = pw[kk, c]
        j += 1


@numba.njit(cache=True)
def remove_curve_knot(
    p: int,
    uk: Any,
    pw: Any,
    n_knots: int,
    n_coefs: int,
    r: int,
    s: int,
    num: int,
    budget: float,
    dim: int,
    k: int,
    n_cols: int,
) -> tuple[int, float]:  # pragma: no cover - compiled
    """Piegl & Tiller A5.8 (RemoveCurveKnot) in place on ``uk[:n_knots]``, ``pw[:n_coefs]``.

    The one A5.8 kernel of the package (also behind the exact recomposition of
    :mod:`gnurbs.algorithms._recompose`). ``pw`` has shape (n_ctrl, n_rows * n_cols):
    the rows of the other parametric direction side by side, each with ``n_cols =
    dim + k`` homogeneous columns. ``r`` is the index of the last copy of ``u =
    uk[r]``, ``s`` its multiplicity, ``num <= s`` the number of removals tried. Each
    step solves the removal equations (P&T eq. 5.28) from both ends
    (:func:`_solve_from_both_ends`); unless ``budget`` is infinite (exact removal, no
    test), removal stops at the first step whose error bound (:func:`_step_error`)
    would exceed what is left of ``budget``. Accepted steps are stored
    (:func:`_store_step`) and the arrays shifted in place (:func:`_shift_out`).
    Returns ``(n_removed, error_used)``: the first ``n_knots - n_removed`` knots and
    ``n_coefs - n_removed`` rows are the result.

    Parameters
    ----------
    p : int
        Degree.
    uk : ndarray
        Knots, modified in place.
    pw : ndarray, shape (n_ctrl, n_rows * n_cols)
        Coefficients, modified in place.
    n_knots, n_coefs : int
        Used lengths of ``uk`` and ``pw``.
    r : int
        Index of the last copy of the knot.
    s : int
        Its multiplicity.
    num : int
        Most removals.
    budget : float
        Deviation allowed in total.
    dim, k, n_cols : int
        Layout of the homogeneous columns.

    Returns
    -------
    t : int
        Removals done.
    used : float
        Deviation spent.
    """
    u = uk[r]
    order = p + 1
    last = r - s
    first = r - p
    temp = np.empty((2 * p + 3 + 2 * num, pw.shape[1]))
    diff = np.empty(pw.shape[1])
    exact = np.isinf(budget)
    used = 0.0
    t = 0
    while t < num:
        ends = _solve_from_both_ends(uk, pw, temp, u, first, last, t, order)
        if not exact:
            err = _step_error(uk, pw, temp, diff, u, ends, t, order, n_coefs, dim, k, n_cols)
            if not used + err <= budget:
                break
            used += err
        _store_step(pw, temp, first, last, t)
        first -= 1
        last += 1
        t += 1
    if t == 0:
        return 0, 0.0
    _shift_out(uk, pw, r, s, p, n_knots, n_coefs, t)
    return t, used


def _remove(
    degree: int,
    knots: NDArray[np.float64],
    cur: NDArray[np.float64],
    r: int,
    s: int,
    num: int,
    budget: float,
    dim: int,
    k: int,
) -> tuple[NDArray[np.float64], NDArray[np.float64], int, float]:
    """:func:`remove_curve_knot` on ``cur`` (n_ctrl, n_rows, n_cols), C-contiguous, in place.

    Returns ``(knots, cur, n_removed, error_used)``, the arrays trimmed views.
    """
    n_ctrl, n_rows, n_cols = cur.shape
    flat = cur.reshape(n_ctrl, n_rows * n_cols)
    t, used = remove_curve_knot(
        int(degree),
        knots,
        flat,
        knots.shape[0],
        n_ctrl,
        int(r),
        int(s),
        int(num),
        float(budget),
        int(dim),
        int(k),
        int(n_cols),
    )
    return knots[: knots.shape[0] - t], cur[: n_ctrl - t], int(t), float(used)


def _locate(degree: int, knots: NDArray[np.float64], n_ctrl: int, u: Any) -> tuple[int, int]:
    """``(r, s)``: index of the last copy of the interior knot ``u`` and its multiplicity."""
    a, b = knots[degree], knots[n_ctrl]
    try:
        x = float(u)
    except (TypeError, ValueError):
        raise ParameterError(f"u must be a real number: got {u!r}") from None
    hits = np.flatnonzero(knots == x)
    if hits.size == 0 or not a < x < b:
        interior = np.unique(knots[(knots > a) & (knots < b)])
        raise ParameterError(
            f"u={u!r} must be an interior knot (a knot strictly inside the domain "
            f"[{a}, {b}]): the interior knots are {interior.tolist()}, "
            f"knots={knots.tolist()}"
        )
    return int(hits[-1]), int(hits.size)


def remove_knot(
    degree: int,
    knots: ArrayLike,
    h: ArrayLike,
    u: float,
    times: int,
    *,
    tol: float,
    dim: int,
    n_weight_columns: int,
    axis: int = 0,
) -> tuple[NDArray[np.float64], NDArray[np.float64], int]:
    """Remove the interior knot ``u`` up to ``times`` times (Piegl & Tiller A5.8).

    Parameters
    ----------
    degree : int
        Degree ``p``.
    knots : array_like, shape (n_ctrl + degree + 1,)
    h : array_like, shape (..., n_ctrl, ..., dim + k)
        Homogeneous coefficients ``[w * P, w]`` along ``axis``; the last axis
        holds the ``dim + k`` columns (a 1-D ``h`` is a scalar B-spline).
    u : float
        An existing knot strictly inside the domain.
    times : int
        How many removals to try, ``>= 1``; at most the multiplicity of ``u``
        are attempted.
    tol : float
        Bound on the Cartesian distance between the old and the new geometry
        (``math.inf`` removes unconditionally: the caller knows it is exact).
    dim : int
        Number of Cartesian coordinates.
    n_weight_columns : int
        ``k``: 0 (B-spline), 1 (NURBS) or ``dim`` (GNURBS).
    axis : int
        The parametric direction (0 for curves; 0 = u, 1 = v for surfaces).

    Returns
    -------
    knots : ndarray, shape (n_ctrl - n_removed + degree + 1,)
    h : ndarray, shape (..., n_ctrl - n_removed, ..., dim + k)
    n_removed : int
        How many copies of ``u`` were removed, ``0 <= n_removed <= times``.

    Raises
    ------
    ParameterError
        If ``u`` is not an interior knot or ``times < 1``.

    Notes
    -----
    The steps and their tolerance test are described in the module notes.

    Examples
    --------
    Removing a knot that was inserted gives back the original Bezier curve:

    >>> k, h, n = remove_knot(2, [0, 0, 0, 0.5, 1, 1, 1],
    ...                       [[0.0, 0.0], [0.5, 1.0], [1.5, 1.0], [2.0, 0.0]], 0.5, 1,
    ...                       tol=1e-12, dim=2, n_weight_columns=0)
    >>> n, k.tolist(), h.tolist()
    (1, [0.0, 0.0, 0.0, 1.0, 1.0, 1.0], [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
    """
    if isinstance(times, bool) or not isinstance(times, int | np.integer) or times < 1:
        raise ParameterError(f"times must be an integer >= 1: got {times!r}")
    if not tol >= 0:
        raise ParameterError(f"tol must be non-negative: got {tol!r}")
    kn = np.asarray(knots, dtype=np.float64)
    cur, undo = _as_rows(np.asarray(h), axis)
    r, s = _locate(degree, kn, cur.shape[0], u)
    new_knots, out, t, _ = _remove(
        degree, kn.copy(), cur, r, s, min(int(times), s), float(tol), dim, n_weight_columns
    )  # the kernel shifts the knot copy and ``cur`` (a copy) in place
    return np.array(new_knots), undo(out), t


def remove_all_removable(
    degree: int,
    knots: ArrayLike,
    h: ArrayLike,
    *,
    tol: float,
    dim: int,
    n_weight_columns: int,
    axis: int = 0,
) -> tuple[NDArray[np.float64], NDArray[np.float64], int]:
    """Remove every interior knot as often as the tolerance allows.

    The distinct interior knots are tried from left to right, each as many
    times as its multiplicity, with :func:`remove_knot`'s test; the error
    bounds of all removals share the one budget ``tol``, so the geometry
    moves by at most ``tol`` in total.

    Parameters
    ----------
    degree, knots, h, tol, dim, n_weight_columns, axis
        As in :func:`remove_knot`.

    Returns
    -------
    knots : ndarray
    h : ndarray
        Same layout as the input, fewer coefficients along ``axis``.
    n_removed_total : int

    >>> k, h, n = remove_all_removable(1, [0, 0, 0.25, 0.5, 1, 1],
    ...                                [[0.0], [1.0], [2.0], [4.0]],
    ...                                tol=1e-12, dim=1, n_weight_columns=0)
    >>> n, k.tolist(), h.ravel().tolist()
    (2, [0.0, 0.0, 1.0, 1.0], [0.0, 4.0])
    """
    if not tol >= 0:
        raise ParameterError(f"tol must be non-negative: got {tol!r}")
    kn = np.asarray(knots, dtype=np.float64).copy()
    cur, undo = _as_rows(np.asarray(h), axis)
    p = degree
    a, b = kn[p], kn[kn.size - p - 1]
    budget = float(tol)
    total = 0
    for x in np.unique(kn[(kn > a) & (kn < b)]):
        hits = np.flatnonzero(kn == x)
        kn, cur, t, used = _remove(
            p,
            kn,
            cur,
            int(hits[-1]),
            int(hits.size),
            int(hits.size),
            budget,
            dim,
            n_weight_columns,
        )
        total += t
        if not math.isinf(budget):
            budget = max(budget - used, 0.0)
    return np.array(kn), undo(cur), total
