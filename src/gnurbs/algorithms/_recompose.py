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
def _recompose(r, knots, coefs, xs, times):  # pragma: no cover - compiled
    """Gap-buffer splicing: the current arrays are ``out[:nk] ++ input[ik:]`` (knots and
    coefficients aligned index by index); each removal runs on a window around its knot and
    the window's part right of the knot is pushed back in front of the suffix."""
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
        wk[:lk] = out_k[nk - lk : nk]
        wk[lk:] = knots[ik:ke]
        wp = np.empty((lk + mp, c))
        wp[:lk] = out_p[nk - lk : nk]
        wp[lk:] = coefs[ik : ik + mp]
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
        out_k[g0 : g0 + sp] = wk[:sp]
        out_p[g0 : g0 + sp] = wp[:sp]
        nk = g0 + sp
        back_k = nwk - sp
        back_p = nwp - sp
        ik = ke - back_k
        knots[ik:ke] = wk[sp:nwk]
        coefs[ik : ik + back_p] = wp[sp:nwp]
    rk = nkn - ik
    rp = ncf - ik
    res_k = np.empty(nk + rk)
    res_k[:nk] = out_k[:nk]
    res_k[nk:] = knots[ik:]
    res_p = np.empty((nk + rp, c))
    res_p[:nk] = out_p[:nk]
    res_p[nk:] = coefs[ik:]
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
