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
no tolerance test is made.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

__all__ = ["remove_exact_sorted"]


@njit(cache=True)
def _a58_forced(p, uk, pw, n_knots, n_coefs, ri, s, num):  # pragma: no cover - compiled
    """P&T A5.8 on the first ``n_knots`` / ``n_coefs`` entries, removing ``num`` times.

    ``ri`` is the index of the last copy of the knot ``u = uk[ri]``, ``s`` its
    multiplicity. Returns nothing; the arrays are shifted in place.
    """
    u = uk[ri]
    c = pw.shape[1]
    n = n_coefs - 1
    m = n_knots - 1
    fout = (2 * ri - s - p) // 2
    last = ri - s
    first = ri - p
    temp = np.empty((2 * p + 1 + 2 * num, c))
    for t in range(num):
        off = first - 1
        temp[0] = pw[off]
        temp[last + 1 - off] = pw[last + 1]
        i = first
        j = last
        ii = 1
        jj = last - off
        while j - i > t:
            alfi = (u - uk[i]) / (uk[i + p + 1 + t] - uk[i])
            alfj = (u - uk[j - t]) / (uk[j + p + 1] - uk[j - t])
            for k in range(c):
                temp[ii, k] = (pw[i, k] - (1.0 - alfi) * temp[ii - 1, k]) / alfi
                temp[jj, k] = (pw[j, k] - alfj * temp[jj + 1, k]) / (1.0 - alfj)
            i += 1
            ii += 1
            j -= 1
            jj -= 1
        i = first
        j = last
        while j - i > t:
            pw[i] = temp[i - off]
            pw[j] = temp[j - off]
            i += 1
            j -= 1
        first -= 1
        last += 1
    for k in range(ri + 1, m + 1):
        uk[k - num] = uk[k]
    j = fout
    i = j
    for k in range(1, num):
        if k % 2 == 1:
            i += 1
        else:
            j -= 1
    for k in range(i + 1, n + 1):
        pw[j] = pw[k]
        j += 1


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
        _a58_forced(r, wk, wp, lk + mk, lk + mp, ri, s, t)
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
