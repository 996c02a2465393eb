"""Linear-time exact knot removal for the recomposition step of B-spline products.

The product of two splines is first assembled in Bezier form (every interior
breakpoint of multiplicity ``r = p + q``) and then brought to its minimal knot
vector by removing each breakpoint a known number of times. Piegl & Tiller's
A5.8 (RemoveCurveKnot) removes one knot in ``O(window)`` work but shifts the
whole tail of the arrays afterwards, so removing all breakpoints of a long
spline that way costs ``O(n^2)``. Here A5.8 runs on a small working window
spliced from a compacted prefix and the untouched suffix, left to right, so
every coefficient is copied O(1) times and the total cost is ``O(n r)``.
The removals are known to be exact (the product lies in the coarse space), so
no tolerance test is made: each one is the package's single A5.8 kernel,
:func:`gnurbs.algorithms.removal._a58`, called with an infinite budget on the
window.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

from .removal import remove_curve_knot

__all__ = ["remove_exact_sorted"]


@njit(cache=True)
def _copy(dst, d0, src, s0, n):  # pragma: no cover - compiled
    """``dst[d0 : d0 + n] = src[s0 : s0 + n]`` as a loop (see :func:`_recompose`)."""
    for i in range(n):
        dst[d0 + i] = src[s0 + i]


@njit(cache=True)
def _copy_rows(dst, d0, src, s0, n):  # pragma: no cover - compiled
    """``dst[d0 : d0 + n] = src[s0 : s0 + n]`` for 2-D arrays, as a loop."""
    for i in range(n):
        for c in range(src.shape[1]):
            dst[d0 + i, c] = src[s0 + i, c]


@njit(cache=True)
def _recompose(r, knots, coefs, xs, times):  # pragma: no cover - compiled
    """Gap-buffer splicing: the current arrays are ``out[:nk] ++ input[ik:]`` (knots and
    coefficients aligned index by index); each removal runs on a window around its knot and
    the window's part right of the knot is pushed back in front of the suffix.

    Array copies are loops (:func:`_copy`, :func:`_copy_rows`), not slice assignments: numba
    compiles a slice assignment from an array with a formatted shape-mismatch error
    (``raise_with_shape_context``: f-strings, ``str`` of integers), which took most of this
    kernel's 7.7 s compile.
    """
    nkn = knots.size
    ncf, c = coefs.shape
    out_k = np.empty(nkn)
    out_p = np.empty((ncf, c))
    nk = 0
    ik = 0
    for b in range(xs.size):
        x = xs[b]
        t = times[b]
        j = ik
        while j < nkn and knots[j] <= x:
            j += 1
        ke = min(nkn, j + r + t + 3)
        lk = min(nk, r + t + 3)
        mk = ke - ik
        mp = max(0, min(ncf - ik, mk))
        wk = np.empty(lk + mk)
        _copy(wk, 0, out_k, nk - lk, lk)
        _copy(wk, lk, knots, ik, mk)
        wp = np.empty((lk + mp, c))
        _copy_rows(wp, 0, out_p, nk - lk, lk)
        _copy_rows(wp, lk, coefs, ik, mp)
        ri = lk + (j - 1 - ik)
        s = 0
        q = ri
        while q >= 0 and wk[q] == x:
            s += 1
            q -= 1
        remove_curve_knot(r, wk, wp, lk + mk, lk + mp, ri, s, t, np.inf, c, 0, c)  # exact: no test
        nwk = lk + mk - t
        nwp = lk + mp - t
        sp = ri - t + 1
        g0 = nk - lk
        _copy(out_k, g0, wk, 0, sp)
        _copy_rows(out_p, g0, wp, 0, sp)
        nk = g0 + sp
        back_k = nwk - sp
        back_p = nwp - sp
        ik = ke - back_k
        _copy(knots, ik, wk, sp, back_k)
        _copy_rows(coefs, ik, wp, sp, back_p)
    rk = nkn - ik
    rp = ncf - ik
    res_k = np.empty(nk + rk)
    _copy(res_k, 0, out_k, 0, nk)
    _copy(res_k, nk, knots, ik, rk)
    res_p = np.empty((nk + rp, c))
    _copy_rows(res_p, 0, out_p, 0, nk)
    _copy_rows(res_p, nk, coefs, ik, rp)
    return res_k, res_p


def remove_exact_sorted(
    degree: int, knots: NDArray, coefs: NDArray, xs: NDArray, times: NDArray
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Remove interior knots ``xs[b]`` exactly ``times[b]`` times each, left to right.

    Parameters
    ----------
    degree : int
    knots : ndarray, shape (n + degree + 1,)
    coefs : ndarray, shape (n, c)
    xs : ndarray, shape (n_b,)
        Increasing interior knots; each must be exactly removable that often.
    times : ndarray of int, shape (n_b,)

    Returns
    -------
    knots : ndarray, shape (n - sum(times) + degree + 1,)
    coefs : ndarray, shape (n - sum(times), c)
    """
    k = np.array(knots, dtype=np.float64)  # copies: the kernel writes into them
    p = np.array(coefs, dtype=np.float64).reshape(np.shape(coefs)[0], -1)
    if xs.size == 0:
        return k.copy(), p.copy()
    return _recompose(
        int(degree),
        k,
        p,
        np.ascontiguousarray(xs, dtype=np.float64),
        np.ascontiguousarray(times, dtype=np.int64),
    )
