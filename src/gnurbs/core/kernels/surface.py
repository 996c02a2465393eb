"""Surface loops of the host evaluation kernels (:mod:`gnurbs.core.kernels`).

The rational quotient rule per point (P&T A4.4, eq. 4.20) and the loops over
paired parameters (A3.5/A3.6) and over grids (the u direction contracted once
per row of the grid), points on four lanes or derivatives of any order.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .common import (
    basis_ders,
    basis_levels,
    find_in_table,
    inv_table,
    jit_kernel,
    span_table,
    store4,
)


@jit_kernel
def _rational_surface_point(
    hd: Any, n: int, dim: int, k: int, binom: Any, skl: Any, out: Any, i: int, j: int
) -> None:
    """Cartesian surface derivatives at one point (P&T A4.4, eq. 4.20).

    ``hd[a, b, c]`` holds the homogeneous derivatives; results go to
    ``out[a, b, i, j, d]`` (grid; paired evaluation passes ``j = 0``).
    """
    for d in range(dim):
        if k == 0:
            for a in range(n + 1):
                for b in range(n + 1):
                    skl[a, b] = hd[a, b, d]
        else:
            wc = dim if k == 1 else dim + d
            inv_w0 = 1.0 / hd[0, 0, wc]
            for kk in range(n + 1):
                for ll in range(n + 1):
                    val = hd[kk, ll, d]
                    for t in range(1, ll + 1):
                        val -= binom[ll, t] * hd[0, t, wc] * skl[kk, ll - t]
                    for s in range(1, kk + 1):
                        val -= binom[kk, s] * hd[s, 0, wc] * skl[kk - s, ll]
                        v2 = 0.0
                        for t in range(1, ll + 1):
                            v2 += binom[ll, t] * hd[s, t, wc] * skl[kk - s, ll - t]
                        val -= binom[kk, s] * v2
                    skl[kk, ll] = val * inv_w0
        for a in range(n + 1):
            for b in range(n + 1):
                out[a, b, i, j, d] = skl[a, b]


# ---------------------------------------------------------------------------
# loops over the parameters
# ---------------------------------------------------------------------------


@jit_kernel
def surface_points(
    ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, dim: int, k: int, out: Any
) -> None:
    """Surface points at paired ``(u[i], v[i])`` (P&T A3.5, A4.3), four lanes.

    ``h``: (n_u, n_v, 4) zero-padded homogeneous grid; ``out``: (m, 1, dim).

    Parameters
    ----------
    ku, kv : ndarray
    p, q : int
    h : ndarray, shape (n_u, n_v, 4)
    u, v : ndarray, shape (m,)
    dim, k : int
        Dimension and number of weight columns.
    out : ndarray, shape (m, 1, dim)
        Filled with the points.
    """
    n_u, n_v, _ = h.shape
    tu, scu = span_table(ku, p, n_u)
    tv, scv = span_table(kv, q, n_v)
    iu = inv_table(ku, p, n_u)
    iv = inv_table(kv, q, n_v)
    nu, lu, ru = np.empty(p + 1), np.empty(p + 1), np.empty(p + 1)
    nv, lv, rv = np.empty(q + 1), np.empty(q + 1), np.empty(q + 1)
    dummy = np.empty((1, 1))
    for i in range(u.shape[0]):
        su = find_in_table(ku, p, tu, scu, u[i])
        sv = find_in_table(kv, q, tv, scv, v[i])
        basis_levels(iu, ku, p, su, u[i], 0, nu, lu, ru, dummy)
        basis_levels(iv, kv, q, sv, v[i], 0, nv, lv, rv, dummy)
        fu = su - p
        fv = sv - q
        a0 = a1 = a2 = a3 = 0.0
        for ii in range(p + 1):
            b0 = b1 = b2 = b3 = 0.0
            for jj in range(q + 1):
                bv = nv[jj]
                b0 += bv * h[fu + ii, fv + jj, 0]
                b1 += bv * h[fu + ii, fv + jj, 1]
                b2 += bv * h[fu + ii, fv + jj, 2]
                b3 += bv * h[fu + ii, fv + jj, 3]
            bu = nu[ii]
            a0 += bu * b0
            a1 += bu * b1
            a2 += bu * b2
            a3 += bu * b3
        store4(out, i, 0, a0, a1, a2, a3, dim, k)


@jit_kernel
def surface_general(
    ku: Any,
    kv: Any,
    p: int,
    q: int,
    h: Any,
    u: Any,
    v: Any,
    n: int,
    dim: int,
    k: int,
    binom: Any,
    out: Any,
) -> None:
    """Surface derivatives at paired ``(u[i], v[i])`` (P&T A3.6, then A4.4).

    ``h``: (n_u, n_v, c); ``out``: (n + 1, n + 1, m, 1, dim). The v direction
    is contracted first, then u, as in :func:`gnurbs.core.evaluation.surface_hders`.

    Parameters
    ----------
    ku, kv : ndarray
    p, q : int
    h : ndarray, shape (n_u, n_v, c)
    u, v : ndarray, shape (m,)
    n : int
    dim, k : int
        Dimension and number of weight columns.
    binom : ndarray
        :func:`binomial_table`.
    out : ndarray, shape (n + 1, n + 1, m, 1, dim)
        Filled with the derivatives.
    """
    n_u, n_v, c = h.shape
    tu, scu = span_table(ku, p, n_u)
    tv, scv = span_table(kv, q, n_v)
    lu, ru = np.empty(p + 1), np.empty(p + 1)
    lv, rv = np.empty(q + 1), np.empty(q + 1)
    du, dv = np.empty((n + 1, p + 1)), np.empty((n + 1, q + 1))
    ndu_u, ndu_v = np.empty((p + 1, p + 1)), np.empty((q + 1, q + 1))
    au, av = np.empty((2, p + 1)), np.empty((2, q + 1))
    tmp = np.empty((n + 1, p + 1, c))
    hd = np.empty((n + 1, n + 1, c))
    skl = np.empty((n + 1, n + 1))
    for i in range(u.shape[0]):
        su = find_in_table(ku, p, tu, scu, u[i])
        sv = find_in_table(kv, q, tv, scv, v[i])
        basis_ders(ku, p, su, u[i], n, du, ndu_u, au, lu, ru)
        basis_ders(kv, q, sv, v[i], n, dv, ndu_v, av, lv, rv)
        fu = su - p
        fv = sv - q
        for b in range(n + 1):
            for ii in range(p + 1):
                for col in range(c):
                    acc = 0.0
                    for jj in range(q + 1):
                        acc += dv[b, jj] * h[fu + ii, fv + jj, col]
                    tmp[b, ii, col] = acc
        for a in range(n + 1):
            for b in range(n + 1):
                for col in range(c):
                    acc = 0.0
                    for ii in range(p + 1):
                        acc += du[a, ii] * tmp[b, ii, col]
                    hd[a, b, col] = acc
        _rational_surface_point(hd, n, dim, k, binom, skl, out, i, 0)


@jit_kernel
def grid_points(
    ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, dim: int, k: int, out: Any
) -> None:
    """Surface points on the grid ``u x v`` (P&T A3.5, A4.3), four lanes.

    ``h``: (n_u, n_v, 4) zero-padded; ``out``: (m_u, m_v, dim). For each
    ``u[i]`` the u direction is contracted once into a row of v-curves ``r``
    of shape (n_v, 4); a grid point then costs one curve point in v, with the
    v basis computed once per ``v[j]``.

    Parameters
    ----------
    ku, kv : ndarray
    p, q : int
    h : ndarray, shape (n_u, n_v, 4)
    u : ndarray, shape (m_u,)
    v : ndarray, shape (m_v,)
    dim, k : int
        Dimension and number of weight columns.
    out : ndarray, shape (m_u, m_v, dim)
        Filled with the points.
    """
    n_u, n_v, _ = h.shape
    m_v = v.shape[0]
    tu, scu = span_table(ku, p, n_u)
    tv, scv = span_table(kv, q, n_v)
    iu = inv_table(ku, p, n_u)
    iv = inv_table(kv, q, n_v)
    nu, lu, ru = np.empty(p + 1), np.empty(p + 1), np.empty(p + 1)
    lv, rv = np.empty(q + 1), np.empty(q + 1)
    dummy = np.empty((1, 1))
    sv = np.empty(m_v, dtype=np.int64)
    bv = np.empty((m_v, q + 1))
    for j in range(m_v):
        sv[j] = find_in_table(kv, q, tv, scv, v[j])
        basis_levels(iv, kv, q, sv[j], v[j], 0, bv[j], lv, rv, dummy)
    r = np.empty((n_v, 4))
    for i in range(u.shape[0]):
        su = find_in_table(ku, p, tu, scu, u[i])
        basis_levels(iu, ku, p, su, u[i], 0, nu, lu, ru, dummy)
        fu = su - p
        for jv in range(n_v):
            for col in range(4):
                acc = 0.0
                for ii in range(p + 1):
                    acc += nu[ii] * h[fu + ii, jv, col]
                r[jv, col] = acc
        for j in range(m_v):
            fv = sv[j] - q
            a0 = a1 = a2 = a3 = 0.0
            for jj in range(q + 1):
                b = bv[j, jj]
                a0 += b * r[fv + jj, 0]
                a1 += b * r[fv + jj, 1]
                a2 += b * r[fv + jj, 2]
                a3 += b * r[fv + jj, 3]
            store4(out, i, j, a0, a1, a2, a3, dim, k)


@jit_kernel
def grid_general(
    ku: Any,
    kv: Any,
    p: int,
    q: int,
    h: Any,
    u: Any,
    v: Any,
    n: int,
    dim: int,
    k: int,
    binom: Any,
    out: Any,
) -> None:
    """Surface derivatives on the grid ``u x v`` (P&T A3.6, then A4.4).

    ``h``: (n_u, n_v, c); ``out``: (n + 1, n + 1, m_u, m_v, dim). The u
    direction is contracted once per ``u[i]`` (rows ``r[a]`` of shape (n_v,
    c)), then v per grid point, as in :func:`gnurbs.core.evaluation.grid_hders`.

    Parameters
    ----------
    ku, kv : ndarray
    p, q : int
    h : ndarray, shape (n_u, n_v, c)
    u : ndarray, shape (m_u,)
    v : ndarray, shape (m_v,)
    n : int
    dim, k : int
        Dimension and number of weight columns.
    binom : ndarray
        :func:`binomial_table`.
    out : ndarray, shape (n + 1, n + 1, m_u, m_v, dim)
        Filled with the derivatives.
    """
    n_u, n_v, c = h.shape
    m_v = v.shape[0]
    tu, scu = span_table(ku, p, n_u)
    tv, scv = span_table(kv, q, n_v)
    lu, ru = np.empty(p + 1), np.empty(p + 1)
    lv, rv = np.empty(q + 1), np.empty(q + 1)
    ndu_u, ndu_v = np.empty((p + 1, p + 1)), np.empty((q + 1, q + 1))
    au, av = np.empty((2, p + 1)), np.empty((2, q + 1))
    du = np.empty((n + 1, p + 1))
    sv = np.empty(m_v, dtype=np.int64)
    dv = np.empty((m_v, n + 1, q + 1))
    for j in range(m_v):
        sv[j] = find_in_table(kv, q, tv, scv, v[j])
        basis_ders(kv, q, sv[j], v[j], n, dv[j], ndu_v, av, lv, rv)
    r = np.empty((n + 1, n_v, c))
    hd = np.empty((n + 1, n + 1, c))
    skl = np.empty((n + 1, n + 1))
    for i in range(u.shape[0]):
        su = find_in_table(ku, p, tu, scu, u[i])
        basis_ders(ku, p, su, u[i], n, du, ndu_u, au, lu, ru)
        fu = su - p
        for a in range(n + 1):
            for jv in range(n_v):
                for col in range(c):
                    acc = 0.0
                    for ii in range(p + 1):
                        acc += du[a, ii] * h[fu + ii, jv, col]
                    r[a, jv, col] = acc
        for j in range(m_v):
            fv = sv[j] - q
            for a in range(n + 1):
                for b in range(n + 1):
                    for col in range(c):
                        acc = 0.0
                        for jj in range(q + 1):
                            acc += dv[j, b, jj] * r[a, fv + jj, col]
                        hd[a, b, col] = acc
            _rational_surface_point(hd, n, dim, k, binom, skl, out, i, j)
