"""Degree elevation of B-spline, NURBS and GNURBS coefficients along an axis.

Raising the degree of a spline from ``p`` to ``p + t`` without changing it is
a linear map on the coefficients. For the homogeneous coefficients
``H = [W * P, W]`` (:mod:`gnurbs.core.homogeneous`) it is the same map for
B-splines, NURBS and GNURBS, curves and surfaces (along ``axis``). Every
distinct interior knot has its multiplicity raised by ``t``, and so have the
end knots.

* :func:`elevate_bezier` elevates one Bezier segment by the closed form of
  Piegl & Tiller eq. 5.36.
* :func:`elevate_degree` runs Piegl & Tiller A5.9 (DegreeElevateCurve:
  Bezier decomposition, eq. 5.36 on each segment and knot removal on the fly)
  in compiled code for clamped knot vectors. Unclamped ends are clamped
  first (A5.1), elevated, and unclamped again by solving the small
  triangular system of the inverse knot insertion.
* :func:`elevation_matrix` gives the map as a sparse matrix.
"""

from __future__ import annotations

from math import comb
from typing import Any

import numpy as np
import scipy.sparse as sp
from numpy.typing import ArrayLike, NDArray

from .._errors import DegreeError

__all__ = ["elevate_degree", "elevate_bezier", "elevation_matrix", "bezier_elevation_coefficients"]

import numba as _numba  # a required dependency (pyproject.toml): no fallback


def _jit(fn: Any, *, inline: bool = False) -> Any:
    """``numba.njit(cache=True)``.

    ``inline``: a step of a larger kernel, inlined into its caller (numba
    ``inline="always"``), so splitting a kernel into named steps costs no calls.
    """
    return _numba.njit(cache=True, nogil=True, inline="always" if inline else "never")(fn)


def _check_times(times: Any) -> int:
    if isinstance(times, bool) or not isinstance(times, int | np.integer):
        raise DegreeError(f"times must be a non-negative integer: got {times!r}")
    if times < 0:
        raise DegreeError(f"times must be non-negative (degree elevation only): times={times}")
    return int(times)


def _columns(h: NDArray[Any], axis: int) -> tuple[NDArray[np.float64], tuple[int, ...]]:
    """``h`` as a C-contiguous ``(n_ctrl, n_cols)`` block with ``axis`` first."""
    if h.ndim == 2 and axis in (0, -2) and h.flags.c_contiguous:  # a curve: no copy
        return h, (h.shape[1],)
    moved = np.moveaxis(h, axis, 0)
    rest = moved.shape[1:]
    return np.ascontiguousarray(moved.reshape(moved.shape[0], -1), dtype=np.float64), rest


def _writable(a: NDArray[Any]) -> NDArray[np.float64]:
    """``a`` itself when C-contiguous and writable, else a copy: one numba signature."""
    if a.flags.writeable and a.flags.c_contiguous:
        return a
    return np.array(a, dtype=np.float64, order="C")


def _uncolumns(block: NDArray[Any], rest: tuple[int, ...], axis: int) -> NDArray[np.float64]:
    if len(rest) == 1 and axis in (0, -2):
        return block
    return np.moveaxis(block.reshape((block.shape[0], *rest)), 0, axis)


# ---------------------------------------------------------------------------
# Bezier segments (eq. 5.36)
# ---------------------------------------------------------------------------
def bezier_elevation_coefficients(degree: int, times: int) -> NDArray[np.float64]:
    """Matrix of Piegl & Tiller eq. 5.36 for one Bezier segment.

    ``Q_i = sum_j C(p, j) C(t, i - j) / C(p + t, i) P_j`` for
    ``max(0, i - t) <= j <= min(p, i)``.

    Parameters
    ----------
    degree : int
        Degree ``p`` of the segment.
    times : int
        Elevation ``t >= 0``.

    Returns
    -------
    ndarray, shape (degree + times + 1, degree + 1)

    >>> bezier_elevation_coefficients(1, 1).tolist()
    [[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]]
    """
    p, t = int(degree), _check_times(times)
    out = np.zeros((p + t + 1, p + 1))
    for i in range(p + t + 1):
        for j in range(max(0, i - t), min(p, i) + 1):
            out[i, j] = comb(p, j) * comb(t, i - j) / comb(p + t, i)
    return out


def elevate_bezier(
    degree: int, h: ArrayLike, times: int, *, axis: int = 0
) -> tuple[int, NDArray[np.float64]]:
    """Elevate one Bezier segment by ``times`` (Piegl & Tiller eq. 5.36).

    Parameters
    ----------
    degree : int
        Degree ``p`` of the segment.
    h : array_like, shape (..., degree + 1, ...)
        Coefficients (homogeneous for rational data), along ``axis``.
    times : int
        Elevation ``t >= 0``.
    axis : int

    Returns
    -------
    degree : int
        ``p + t``.
    h : ndarray, shape (..., degree + times + 1, ...)

    >>> elevate_bezier(1, np.array([[0.0], [2.0]]), 1)[1].ravel().tolist()
    [0.0, 1.0, 2.0]
    """
    t = _check_times(times)
    a = np.asarray(h, dtype=np.float64)
    if a.shape[axis] != degree + 1:
        from .._errors import ShapeError

        raise ShapeError(
            f"h must have degree + 1 = {degree + 1} coefficients along axis {axis}: "
            f"got shape {a.shape}"
        )
    block, rest = _columns(a, axis)
    return degree + t, _uncolumns(bezier_elevation_coefficients(degree, t) @ block, rest, axis)


# ---------------------------------------------------------------------------
# A5.9 (compiled)
# ---------------------------------------------------------------------------
def _elevation_alphas_py(p: int, t: int) -> NDArray[np.float64]:
    """The coefficients ``bezalfs[i, j]`` of eq. 5.36 (degree ``p`` to ``p + t``), by the
    binomials up to ``p + t`` (first part of A5.9)."""
    ph = p + t
    bin_ = np.zeros((ph + 1, ph + 1))
    for i in range(ph + 1):
        bin_[i, 0] = 1.0
        for j in range(1, i + 1):
            bin_[i, j] = bin_[i - 1, j - 1] + (bin_[i - 1, j] if j < i else 0.0)
    bezalfs = np.zeros((ph + 1, p + 1))
    bezalfs[0, 0] = 1.0
    bezalfs[ph, p] = 1.0
    for i in range(1, ph // 2 + 1):
        inv = 1.0 / bin_[ph, i]
        for j in range(max(0, i - t), min(p, i) + 1):
            bezalfs[i, j] = inv * bin_[p, j] * bin_[t, i - j]
    for i in range(ph // 2 + 1, ph):
        for j in range(max(0, i - t), min(p, i) + 1):
            bezalfs[i, j] = bezalfs[ph - i, p - j]
    return bezalfs


def _to_bezier_py(
    knots: NDArray[np.float64],
    bpts: NDArray[np.float64],
    nextb: NDArray[np.float64],
    alfs: NDArray[np.float64],
    p: int,
    mul: int,
    a: int,
    ua: float,
    ub: float,
) -> None:
    """Insert ``ub`` ``r = p - mul`` times into the segment ``bpts`` (A5.9's inner A5.1),
    the leftover points of the next segment into ``nextb``."""
    r = p - mul
    numer = ub - ua
    for k in range(p, mul, -1):
        alfs[k - mul - 1] = numer / (knots[a + k] - ua)
    for j in range(1, r + 1):
        save = r - j
        s = mul + j
        for k in range(p, s - 1, -1):
            al = alfs[k - s]
            for c in range(bpts.shape[1]):
                bpts[k, c] = al * bpts[k, c] + (1.0 - al) * bpts[k - 1, c]
        for c in range(bpts.shape[1]):
            nextb[save, c] = bpts[p, c]


def _elevate_segment_py(
    bezalfs: NDArray[np.float64],
    bpts: NDArray[np.float64],
    ebpts: NDArray[np.float64],
    lbz: int,
    t: int,
) -> None:
    """Degree-elevate the Bezier segment ``bpts`` into ``ebpts[lbz:]`` (eq. 5.36)."""
    p = bpts.shape[0] - 1
    for i in range(lbz, ebpts.shape[0]):
        for c in range(bpts.shape[1]):
            ebpts[i, c] = 0.0
        for j in range(max(0, i - t), min(p, i) + 1):
            be = bezalfs[i, j]
            for c in range(bpts.shape[1]):
                ebpts[i, c] += be * bpts[j, c]


def _remove_previous_py(
    qw: NDArray[np.float64],
    uh: NDArray[np.float64],
    ebpts: NDArray[np.float64],
    ua: float,
    ub: float,
    oldr: int,
    kind: int,
    cind: int,
    lbz: int,
) -> None:
    """Remove the knot ``ua`` ``oldr - 1`` times between the last segment (in ``qw``) and the
    elevated one (``ebpts``), as A5.9 does (the inner A5.8)."""
    ph = ebpts.shape[0] - 1
    first = kind - 2
    last = kind
    den = ub - ua
    bet = (ub - uh[kind - 1]) / den
    for tr in range(1, oldr):
        i = first
        j = last
        kj = j - kind + 1
        while j - i > tr:
            if i < cind:
                alf = (ub - uh[i]) / (ua - uh[i])
                for c in range(qw.shape[1]):
                    qw[i, c] = alf * qw[i, c] + (1.0 - alf) * qw[i - 1, c]
            if j >= lbz:
                gam = (ub - uh[j - tr]) / den if j - tr <= kind - ph + oldr else bet
                for c in range(qw.shape[1]):
                    ebpts[kj, c] = gam * ebpts[kj, c] + (1.0 - gam) * ebpts[kj + 1, c]
            i += 1
            j -= 1
            kj -= 1
        first -= 1
        last += 1


_elevation_alphas = _jit(_elevation_alphas_py, inline=True)
_to_bezier = _jit(_to_bezier_py, inline=True)
_elevate_segment = _jit(_elevate_segment_py, inline=True)
_remove_previous = _jit(_remove_previous_py, inline=True)


def _elevate_clamped_py(
    p: int, knots: NDArray[np.float64], pw: NDArray[np.float64], t: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Piegl & Tiller A5.9 on a clamped knot vector, coefficients ``pw`` (n_ctrl, n_cols).

    Segment by segment: extract the Bezier segment (:func:`_to_bezier_py`),
    elevate it (eq. 5.36, :func:`_elevate_segment_py`), remove the shared knot
    with the previous one (:func:`_remove_previous_py`), store. Also handles
    interior knots of multiplicity ``p + 1`` (discontinuities), which the
    book's version does not: the first point of the next Bezier segment is
    kept (``lbz = 0``) when the previous knot was not shared.
    """
    n = pw.shape[0] - 1
    ncol = pw.shape[1]
    m = n + p + 1
    ph = p + t
    s_int = 0  # distinct interior knots
    for i in range(p + 1, m - p):
        if knots[i] != knots[i - 1]:
            s_int += 1
    nh = n + t * (s_int + 1)
    uh = np.empty(nh + ph + 2)
    qw = np.empty((nh + 1, ncol))
    bezalfs = _elevation_alphas(p, t)
    bpts = pw[: p + 1].copy()
    ebpts = np.empty((ph + 1, ncol))
    nextb = np.empty((max(p, 1), ncol))
    alfs = np.empty(max(p, 1))
    kind = ph + 1
    r = 0  # the book's -1; 0 gives the same first pass, and -1 now flags a discontinuity
    a = p
    b = p + 1
    cind = 1
    ua = knots[0]
    for c in range(ncol):  # a loop: a row assignment compiles numba's shape-error formatting
        qw[0, c] = pw[0, c]
    uh[: ph + 1] = ua
    while b < m:
        i = b
        while b < m and knots[b] == knots[b + 1]:
            b += 1
        mul = b - i + 1
        ub = knots[b]
        oldr = r
        r = p - mul
        # lbz: first point kept; 0 when the previous knot had multiplicity p + 1
        lbz = (oldr + 2) // 2 if oldr > 0 else (1 if oldr == 0 else 0)
        rbz = ph - (r + 1) // 2 if r > 0 else ph
        if r > 0:
            _to_bezier(knots, bpts, nextb, alfs, p, mul, a, ua, ub)
        _elevate_segment(bezalfs, bpts, ebpts, lbz, t)
        if oldr > 1:
            _remove_previous(qw, uh, ebpts, ua, ub, oldr, kind, cind, lbz)
        if a != p:  # load the knot ua
            for _ in range(ph - oldr):
                uh[kind] = ua
                kind += 1
        for j in range(lbz, rbz + 1):
            for c in range(ncol):
                qw[cind, c] = ebpts[j, c]
            cind += 1
        if b < m:  # set up the next segment
            for j in range(r):
                for c in range(ncol):
                    bpts[j, c] = nextb[j, c]
            for j in range(max(r, 0), p + 1):
                for c in range(ncol):
                    bpts[j, c] = pw[b - p + j, c]
            a = b
            b += 1
            ua = ub
        else:
            uh[kind : kind + ph + 1] = ub
    return uh, qw


_elevate_clamped = _jit(_elevate_clamped_py)


# ---------------------------------------------------------------------------
# unclamped ends: clamp (A5.1), elevate, unclamp
# ---------------------------------------------------------------------------
def _insert(p: int, knots: NDArray, pw: NDArray, u: float, r: int) -> tuple[NDArray, NDArray]:
    """Insert ``u`` ``r`` times (Piegl & Tiller A5.1) into ``pw`` (n_ctrl, n_cols)."""
    if r <= 0:
        return knots, pw
    n = pw.shape[0] - 1
    k = int(np.searchsorted(knots, u, side="right")) - 1
    k = min(max(k, p), n)
    s = int(np.count_nonzero(knots == u))
    qw = np.empty((n + r + 1, pw.shape[1]))
    qw[: k - p + 1] = pw[: k - p + 1]
    qw[k - s + r :] = pw[k - s :]
    rw = pw[k - p : k - s + 1].copy()
    ll = k - p
    for j in range(1, r + 1):
        ll = k - p + j
        for i in range(p - j - s + 1):
            alpha = (u - knots[ll + i]) / (knots[i + k + 1] - knots[ll + i])
            rw[i] = alpha * rw[i + 1] + (1.0 - alpha) * rw[i]
        qw[ll] = rw[0]
        qw[k + r - j - s] = rw[p - j - s]
    for i in range(ll + 1, k - s):
        qw[i] = rw[i - ll]
    new_knots = np.concatenate([knots[: k + 1], np.full(r, u), knots[k + 1 :]])
    return new_knots, qw


def _clamp_left(p: int, knots: NDArray, pw: NDArray) -> tuple[NDArray, NDArray]:
    """Clamp the left end at ``a = knots[p]`` (insert ``a`` up to multiplicity ``p``)."""
    a = knots[p]
    s = int(np.count_nonzero(knots == a))
    knots, pw = _insert(p, knots, pw, a, max(0, p - s))
    f = int(np.searchsorted(knots, a, side="left"))
    mu = int(np.count_nonzero(knots == a))
    d = f + mu - 1 - p
    knots = knots[d:].copy()
    knots[: p + 1] = a
    return knots, pw[d:]


def _clamp(p: int, knots: NDArray, pw: NDArray) -> tuple[NDArray, NDArray]:
    knots, pw = _clamp_left(p, knots, pw)
    knots, pw = _clamp_left(p, -knots[::-1], pw[::-1])
    return -knots[::-1], np.ascontiguousarray(pw[::-1])


def _is_clamped(p: int, knots: NDArray) -> bool:
    return bool(knots[0] == knots[p] and knots[-1] == knots[-p - 1])


def _target_knots(p: int, knots: NDArray, t: int) -> NDArray[np.float64]:
    """Knots of the elevated spline: every distinct knot gains ``t`` copies.

    Of the outer knots only the ``p + t + 1`` nearest the domain are kept on
    each side, so the domain ``[knots[p], knots[n_ctrl]]`` is preserved.
    """
    ph = p + t
    n_ctrl = knots.size - p - 1
    a, b = knots[p], knots[n_ctrl]
    values, mults = np.unique(knots, return_counts=True)
    e = np.repeat(values, mults + t)
    left = e[e <= a][-(ph + 1) :]
    right = e[e >= b][: ph + 1]
    return np.concatenate([left, e[(e > a) & (e < b)], right])


def _elevate_block(p: int, knots: NDArray, block: NDArray, t: int) -> tuple[NDArray, NDArray]:
    """Elevate a ``(n_ctrl, n_cols)`` block; any knot vector."""
    if p == 0:  # piecewise constant: each piece is its own Bezier segment
        return np.repeat(knots, t + 1), np.repeat(block, t + 1, axis=0)
    if _is_clamped(p, knots):
        return _elevate_clamped(p, _writable(knots), _writable(block), t)
    n_ctrl = block.shape[0]
    target = _target_knots(p, knots, t)
    ph = p + t
    n_new = target.size - ph - 1
    # clamped coefficients of the input, elevated: E_c (n_c_new, n_ctrl) applied to block
    kc, cmat = _clamp(p, knots, np.eye(n_ctrl))
    _, ecmat = _elevate_clamped(p, np.ascontiguousarray(kc), np.ascontiguousarray(cmat), t)
    # the clamping map of the target representation (n_c_new, n_new)
    _, tmat = _clamp(ph, target, np.eye(n_new))
    emat = np.linalg.solve(tmat, ecmat)
    return target, emat @ block


def elevate_degree(
    degree: int, knots: ArrayLike, h: ArrayLike, times: int, *, axis: int = 0
) -> tuple[int, NDArray[np.float64], NDArray[np.float64]]:
    """Raise the degree by ``times`` without changing the spline (Piegl & Tiller A5.9).

    Parameters
    ----------
    degree : int
        Degree ``p``.
    knots : array_like, shape (n_ctrl + degree + 1,)
        Clamped, unclamped or periodic.
    h : array_like, shape (..., n_ctrl, ...)
        Coefficients along ``axis`` (homogeneous ``[w * P, w]`` for rational
        data); the other axes are carried along.
    times : int
        Elevation ``t >= 0``; 0 returns copies.
    axis : int

    Returns
    -------
    degree : int
        ``degree + times``.
    knots : ndarray, shape (n_new + degree + times + 1,)
        Every distinct knot's multiplicity grows by ``times`` (the ends too).
    h : ndarray, shape (..., n_new, ...)
        ``n_new = n_ctrl + times * (n_interior + 1)`` with ``n_interior``
        the number of distinct interior knots.

    Raises
    ------
    DegreeError
        If ``times`` is negative or not an integer.

    Notes
    -----
    Clamped knot vectors run A5.9 compiled with numba, on the
    ``(n_ctrl, n_cols)`` block of coefficients; a knot of multiplicity
    ``degree + 1`` (a discontinuity) is handled as well. An unclamped end is
    clamped by knot insertion (A5.1), elevated, and brought back to the
    target knots (the nearest ``degree + times + 1`` elevated outer knots)
    by inverting the clamping map, a triangular linear system.

    Examples
    --------
    A straight line as a degree-1 segment becomes a quadratic with its middle
    point at the midpoint:

    >>> p, k, h = elevate_degree(1, [0, 0, 1, 1], [[0.0, 0.0], [2.0, 4.0]], 1)
    >>> p, k.tolist(), h.tolist()
    (2, [0.0, 0.0, 0.0, 1.0, 1.0, 1.0], [[0.0, 0.0], [1.0, 2.0], [2.0, 4.0]])
    """
    t = _check_times(times)
    kn = np.asarray(knots, dtype=np.float64)
    a = np.asarray(h, dtype=np.float64)
    if t == 0:
        return degree, kn.copy(), a.copy()
    block, rest = _columns(a, axis)
    new_knots, out = _elevate_block(degree, kn, block, t)
    return degree + t, new_knots, _uncolumns(out, rest, axis)


def elevation_matrix(degree: int, knots: ArrayLike, times: int) -> sp.csr_array:
    """Degree elevation as a sparse matrix ``E``: ``h_new = E @ h``.

    Parameters
    ----------
    degree : int
    knots : array_like, shape (n_ctrl + degree + 1,)
    times : int

    Returns
    -------
    scipy.sparse.csr_array, shape (n_new, n_ctrl)
        Row ``i`` holds the weights of the old coefficients in new coefficient
        ``i``; the new knots are those of :func:`elevate_degree`.

    >>> elevation_matrix(1, [0, 0, 1, 1], 1).toarray().tolist()
    [[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]]
    """
    kn = np.asarray(knots, dtype=np.float64)
    n_ctrl = kn.size - degree - 1
    _, _, e = elevate_degree(degree, kn, np.eye(n_ctrl), times)
    return sp.csr_array(e)
