"""Curve loops of the host evaluation kernels (:mod:`gnurbs.core.kernels`).

Derivative control points (P&T A3.3), the Taylor form of the spans for
low-degree curves (Horner, A1.1), the rational quotient rule per point (A4.2)
and the loops over the parameters: points (A3.1, A4.1), up to two derivatives
by Horner's rule, and derivatives of any order (A3.4).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .common import (
    basis_levels,
    find_in_table,
    inv_table,
    jit_kernel,
    lane_value,
    span_table,
    store4,
)


@jit_kernel
def _deriv_cpts(knots: Any, degree: int, h: Any, nd: int) -> Any:
    """Control points of the derivative curves (P&T A3.3, eq. 3.8), shape (nd + 1, n_ctrl, c).

    ``pk[k, i] = (p - k + 1) (pk[k-1, i+1] - pk[k-1, i]) / (U[i+p+1] - U[i+k])``
    (zero over a zero-length interval), so that
    ``C^(k)(u) = sum_i N[i+k, p-k](u) pk[k, i]``; rows ``i >= n_ctrl - k`` unused.
    """
    p = degree
    n_ctrl, c = h.shape
    pk = np.zeros((nd + 1, n_ctrl, c))
    for i in range(n_ctrl):
        for col in range(c):
            pk[0, i, col] = h[i, col]
    for k in range(1, nd + 1):
        tmp = float(p - k + 1)
        for i in range(n_ctrl - k):
            den = knots[i + p + 1] - knots[i + k]
            f = tmp / den if den != 0.0 else 0.0
            for col in range(c):
                pk[k, i, col] = f * (pk[k - 1, i + 1, col] - pk[k - 1, i, col])
    return pk


@jit_kernel
def _taylor(knots: Any, degree: int, h: Any, inv: Any) -> Any:
    """Taylor coefficients of the curve on every span, about the span midpoint.

    ``coef[s, d] = C^(d)(mid_s) / d!`` with ``mid_s = (U[s] + U[s+1]) / 2``
    (P&T A3.3/A3.4 at one point per span), so that on span ``s``
    ``C(u) = sum_d coef[s, d] (u - mid_s)^d`` exactly; evaluated by Horner's
    rule (P&T A1.1). Shape (n_ctrl, p + 1, c); rows of empty spans unused.
    Used for degree <= 3 only, where the monomial form loses at most a few
    more ulps than the B-spline form (the Bezier-to-monomial growth is below
    ``2^p``).
    """
    p = degree
    n_ctrl, c = h.shape
    pk = _deriv_cpts(knots, p, h, p)
    levels = np.zeros((p + 1, p + 1))
    nb = np.empty(p + 1)
    left = np.empty(p + 1)
    right = np.empty(p + 1)
    coef = np.zeros((n_ctrl, p + 1, c))
    for s in range(p, n_ctrl):
        if not knots[s] < knots[s + 1]:
            continue
        mid = 0.5 * (knots[s] + knots[s + 1])
        basis_levels(inv, knots, p, s, mid, p + 1, nb, left, right, levels)
        fac = 1.0
        for d in range(p + 1):
            if d > 0:
                fac *= d
            for col in range(c):
                acc = 0.0
                for jj in range(p - d + 1):
                    acc += levels[d, jj] * pk[d, s - p + jj, col]
                coef[s, d, col] = acc / fac
    return coef


@jit_kernel
def _rational_point(hd: Any, n_derivs: int, dim: int, k: int, binom: Any, out: Any, i: int) -> None:
    """Cartesian ``out[:, i, :]`` from homogeneous ``hd[:, :]`` (P&T A4.2, eq. 4.8).

    Weight column of coordinate ``d``: none (``k = 0``), ``dim`` (``k = 1``)
    or ``dim + d`` (``k = dim``, GNURBS).
    """
    for d in range(dim):
        if k == 0:
            for m in range(n_derivs + 1):
                out[m, i, d] = hd[m, d]
            continue
        wc = dim if k == 1 else dim + d
        inv_w0 = 1.0 / hd[0, wc]
        for m in range(n_derivs + 1):
            val = hd[m, d]
            for s in range(1, m + 1):
                val -= binom[m, s] * hd[s, wc] * out[m - s, i, d]
            out[m, i, d] = val * inv_w0


# ---------------------------------------------------------------------------
# loops over the parameters
# ---------------------------------------------------------------------------


@jit_kernel
def curve_points(knots: Any, degree: int, h: Any, u: Any, dim: int, k: int, out: Any) -> None:
    """Curve points ``out[i, 0]`` at every ``u[i]`` (P&T A3.1, A4.1), four lanes.

    ``h``: (n_ctrl, 4) homogeneous coefficients (zero-padded); ``out``: (m, 1,
    dim). For degree <= 3 and many points (``m > 4 n_ctrl``) each span is
    first converted to its Taylor form (:func:`_taylor`) and a point costs one
    Horner evaluation; otherwise the basis is computed per point (A2.2).

    Parameters
    ----------
    knots : ndarray
    degree : int
    h : ndarray, shape (n_ctrl, 4)
    u : ndarray, shape (m,)
    dim, k : int
        Dimension and number of weight columns.
    out : ndarray, shape (m, 1, dim)
        Filled with the points.
    """
    p = degree
    n_ctrl = h.shape[0]
    m = u.shape[0]
    table, scale = span_table(knots, p, n_ctrl)
    inv = inv_table(knots, p, n_ctrl)
    if p <= 3 and m > 4 * n_ctrl:
        coef = _taylor(knots, p, h, inv)
        for i in range(m):
            x = u[i]
            s = find_in_table(knots, p, table, scale, x)
            t = x - 0.5 * (knots[s] + knots[s + 1])
            a0 = coef[s, p, 0]
            a1 = coef[s, p, 1]
            a2 = coef[s, p, 2]
            a3 = coef[s, p, 3]
            for d in range(p - 1, -1, -1):
                a0 = a0 * t + coef[s, d, 0]
                a1 = a1 * t + coef[s, d, 1]
                a2 = a2 * t + coef[s, d, 2]
                a3 = a3 * t + coef[s, d, 3]
            store4(out, i, 0, a0, a1, a2, a3, dim, k)
        return
    nb = np.empty(p + 1)
    left = np.empty(p + 1)
    right = np.empty(p + 1)
    dummy = np.empty((1, 1))
    for i in range(m):
        x = u[i]
        s = find_in_table(knots, p, table, scale, x)
        basis_levels(inv, knots, p, s, x, 0, nb, left, right, dummy)
        f = s - p
        a0 = a1 = a2 = a3 = 0.0
        for jj in range(p + 1):
            b = nb[jj]
            a0 += b * h[f + jj, 0]
            a1 += b * h[f + jj, 1]
            a2 += b * h[f + jj, 2]
            a3 += b * h[f + jj, 3]
        store4(out, i, 0, a0, a1, a2, a3, dim, k)


@jit_kernel
def curve_ders_taylor(
    knots: Any, degree: int, h: Any, u: Any, n_derivs: int, dim: int, k: int, binom: Any, out: Any
) -> None:
    """Point and up to two derivatives by Horner's rule on the Taylor form (P&T A1.1, A4.2).

    Degree <= 3, ``n_derivs <= 2``, ``h``: (n_ctrl, 4); ``out``: (n_derivs +
    1, m, dim). Value, first and second derivative of the four homogeneous
    lanes are accumulated in registers, then divided by :func:`_rational_point`.

    Parameters
    ----------
    knots : ndarray
    degree : int
    h : ndarray, shape (n_ctrl, 4)
    u : ndarray, shape (m,)
    n_derivs : int
    dim, k : int
        Dimension and number of weight columns.
    binom : ndarray
        :func:`binomial_table`.
    out : ndarray, shape (n_derivs + 1, m, dim)
        Filled with the derivatives.
    """
    p = degree
    n_ctrl = h.shape[0]
    m = u.shape[0]
    table, scale = span_table(knots, p, n_ctrl)
    coef = _taylor(knots, p, h, inv_table(knots, p, n_ctrl))
    hd = np.empty((3, 4))
    for i in range(m):
        x = u[i]
        s = find_in_table(knots, p, table, scale, x)
        t = x - 0.5 * (knots[s] + knots[s + 1])
        p0 = p1 = p2 = p3 = 0.0
        q0 = q1 = q2 = q3 = 0.0
        r0 = r1 = r2 = r3 = 0.0
        for d in range(p, -1, -1):
            r0 = r0 * t + q0
            r1 = r1 * t + q1
            r2 = r2 * t + q2
            r3 = r3 * t + q3
            q0 = q0 * t + p0
            q1 = q1 * t + p1
            q2 = q2 * t + p2
            q3 = q3 * t + p3
            p0 = p0 * t + coef[s, d, 0]
            p1 = p1 * t + coef[s, d, 1]
            p2 = p2 * t + coef[s, d, 2]
            p3 = p3 * t + coef[s, d, 3]
        r0, r1, r2, r3 = 2.0 * r0, 2.0 * r1, 2.0 * r2, 2.0 * r3
        if k == 1 and n_derivs == 2:
            # NURBS: quotient rule of A4.2 on registers
            w0 = lane_value(p0, p1, p2, p3, dim)
            w1 = lane_value(q0, q1, q2, q3, dim)
            w2 = lane_value(r0, r1, r2, r3, dim)
            inv = 1.0 / w0
            for d in range(dim):
                c0 = lane_value(p0, p1, p2, p3, d) * inv
                c1 = (lane_value(q0, q1, q2, q3, d) - w1 * c0) * inv
                out[0, i, d] = c0
                out[1, i, d] = c1
                out[2, i, d] = (lane_value(r0, r1, r2, r3, d) - 2.0 * w1 * c1 - w2 * c0) * inv
            continue
        hd[0, 0], hd[0, 1], hd[0, 2], hd[0, 3] = p0, p1, p2, p3
        hd[1, 0], hd[1, 1], hd[1, 2], hd[1, 3] = q0, q1, q2, q3
        hd[2, 0], hd[2, 1], hd[2, 2], hd[2, 3] = r0, r1, r2, r3
        _rational_point(hd, n_derivs, dim, k, binom, out, i)


@jit_kernel
def curve_general(
    knots: Any, degree: int, h: Any, u: Any, n_derivs: int, dim: int, k: int, binom: Any, out: Any
) -> None:
    """Curve derivatives of any order, any number of columns (P&T A3.3/A3.4, then A4.2).

    ``h``: (n_ctrl, c); ``out``: (n_derivs + 1, m, dim). The derivative
    control points are computed once; per point, the lower-degree basis
    functions come from the same A2.2 triangle (:func:`basis_levels`).
    ``k = 0`` with ``dim = c`` gives the homogeneous derivatives themselves.

    Parameters
    ----------
    knots : ndarray
    degree : int
    h : ndarray, shape (n_ctrl, c)
    u : ndarray, shape (m,)
    n_derivs : int
    dim, k : int
        Dimension and number of weight columns.
    binom : ndarray
        :func:`binomial_table`.
    out : ndarray, shape (n_derivs + 1, m, dim)
        Filled with the derivatives.
    """
    p = degree
    n_ctrl, c = h.shape
    m = u.shape[0]
    table, scale = span_table(knots, p, n_ctrl)
    inv = inv_table(knots, p, n_ctrl)
    nd = min(n_derivs, p)
    pk = _deriv_cpts(knots, p, h, nd)
    nb = np.empty(p + 1)
    left = np.empty(p + 1)
    right = np.empty(p + 1)
    levels = np.zeros((nd + 1, p + 1))
    hd = np.zeros((n_derivs + 1, c))
    for i in range(m):
        x = u[i]
        s = find_in_table(knots, p, table, scale, x)
        basis_levels(inv, knots, p, s, x, nd + 1, nb, left, right, levels)
        f = s - p
        for kk in range(nd + 1):
            for col in range(c):
                acc = 0.0
                for jj in range(p - kk + 1):
                    acc += levels[kk, jj] * pk[kk, f + jj, col]
                hd[kk, col] = acc
        _rational_point(hd, n_derivs, dim, k, binom, out, i)
