"""Host evaluation kernels behind ``Curve`` and ``Surface`` (numba, NumPy fallback).

These are the fast paths for concrete float64 inputs. The reference
implementation is the array-namespace-generic code in :mod:`gnurbs.curve`
and :mod:`gnurbs.surface` (also used, with ``jax.numpy``, for differentiable
evaluation); the tests check that both agree to rounding.

Each kernel loops over the parameters in compiled code. Per call it builds
small tables from the knot vector: a bucket table of the domain, so that the
knot span of a parameter (Piegl & Tiller A2.1) costs one look-up and, when a
bucket holds a knot, a short branch-free binary search; and the reciprocal
knot differences of A2.2, so that the basis recurrence multiplies instead of
dividing. Per parameter, the non-zero basis functions (A2.2, A2.3) multiply
the homogeneous coefficients (A3.1/A3.2 for curves, A3.5/A3.6 for surfaces;
curve derivatives through the derivative control points, A3.3/A3.4). Point
kernels keep the four homogeneous coordinates of a point in registers
(``c <= 4`` columns, zero-padded). For curves of degree <= 3 evaluated at
many points, each span is converted once to its Taylor form about the span
midpoint and a point costs one Horner evaluation (A1.1), value and two
derivatives included. The kernels apply the rational quotient rule per point
(A4.2 for curves, A4.4 for surfaces), coordinate by coordinate so that it
also holds for GNURBS (one weight column per coordinate), which saves the
memory passes of a separate NumPy division:

* :func:`curve_hders`, :func:`surface_hders`, :func:`grid_hders` return
  homogeneous derivatives (the contract used by ``curve.py``/``surface.py``);
* :func:`curve_derivatives`, :func:`surface_derivatives`,
  :func:`grid_derivatives` return Cartesian derivatives directly.

When numba cannot be imported every function delegates to the generic NumPy
code, with identical results up to rounding. The numba kernels compile once
per process (``cache=True`` keeps the machine code in ``__pycache__``); the
wrappers pass one array type only (C-contiguous, writable float64; int
scalars), so each kernel has a single signature.
"""

from __future__ import annotations

from math import comb
from typing import Any

import numpy as np

__all__ = [
    "HAVE_NUMBA",
    "curve_hders",
    "surface_hders",
    "grid_hders",
    "curve_derivatives",
    "surface_derivatives",
    "grid_derivatives",
]

try:
    import numba as _numba
except ImportError:  # pragma: no cover - exercised only without numba
    _numba = None

HAVE_NUMBA = _numba is not None


def _jit(fn: Any) -> Any:
    """``numba.njit`` with the project options, or ``fn`` unchanged without numba."""
    if _numba is None:  # pragma: no cover
        return fn
    return _numba.njit(cache=True, fastmath=False, error_model="numpy", nogil=True)(fn)


# ---------------------------------------------------------------------------
# per-point building blocks and per-knot-vector tables
# ---------------------------------------------------------------------------


@_jit
def _span_table(knots: Any, degree: int, n_ctrl: int) -> Any:
    """Span ranges of ``4 (n_ctrl - degree)`` equal buckets of the domain ``[a, b]``.

    ``table[t] = (lo, hi)``: the spans of the first and of the last parameter
    of bucket ``t`` (the largest float below its upper edge), found by one
    sweep through the knots. The last row holds ``(top, top)``, ``top`` the last
    non-empty span (the largest ``i`` with ``knots[i] < b``; ``b`` may be a
    repeated knot of an unclamped vector). Returns ``(table, scale)``; a
    parameter ``x`` falls in bucket ``int((x - a) * scale)``.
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


@_jit
def _find(knots: Any, degree: int, table: Any, scale: float, x: float) -> int:
    """Knot span of ``x`` (P&T A2.1): bucket look-up, then binary search inside the bucket.

    Returns the largest ``i`` in ``[degree, top]`` with ``knots[i] <= x``,
    i.e. :func:`gnurbs.knots.find_span` (the right end of the domain belongs
    to the last non-empty span ``top``, see :func:`_span_table`). The halving
    is branch-free, and it is skipped when the bucket holds no knot (the
    usual case); the two fix-up loops, almost never entered, make the result
    exact whatever the rounding of the bucket index.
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


@_jit
def _inv_table(knots: Any, degree: int, n_ctrl: int) -> Any:
    """Reciprocal knot differences of A2.2: ``inv[s, j, r] = 1 / (U[s+r+1] - U[s+r+1-j])``.

    For every span ``s`` in ``[degree, n_ctrl - 1]``, ``1 <= j <= degree`` and
    ``0 <= r < j`` (zero where the difference is zero), so the point loop
    multiplies instead of dividing.
    """
    p = degree
    inv = np.zeros((n_ctrl, p + 1, p + 1))
    for s in range(p, n_ctrl):
        for j in range(1, p + 1):
            for r in range(j):
                den = knots[s + r + 1] - knots[s + r + 1 - j]
                inv[s, j, r] = 1.0 / den if den != 0.0 else 0.0
    return inv


@_jit
def _basis_levels(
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


@_jit
def _basis_ders(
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


@_jit
def _deriv_cpts(knots: Any, degree: int, h: Any, nd: int) -> Any:
    """Control points of the derivative curves (P&T A3.3, eq. 3.8), shape (nd + 1, n_ctrl, c).

    ``pk[k, i] = (p - k + 1) (pk[k-1, i+1] - pk[k-1, i]) / (U[i+p+1] - U[i+k])``
    (zero over a zero-length interval), so that
    ``C^(k)(u) = sum_i N[i+k, p-k](u) pk[k, i]``; rows ``i >= n_ctrl - k`` unused.
    """
    p = degree
    n_ctrl, c = h.shape
    pk = np.zeros((nd + 1, n_ctrl, c))
    pk[0] = h
    for k in range(1, nd + 1):
        tmp = float(p - k + 1)
        for i in range(n_ctrl - k):
            den = knots[i + p + 1] - knots[i + k]
            f = tmp / den if den != 0.0 else 0.0
            for col in range(c):
                pk[k, i, col] = f * (pk[k - 1, i + 1, col] - pk[k - 1, i, col])
    return pk


@_jit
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
        _basis_levels(inv, knots, p, s, mid, p + 1, nb, left, right, levels)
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


@_jit
def _lane(a0: float, a1: float, a2: float, a3: float, i: int) -> float:
    """``(a0, a1, a2, a3)[i]`` without memory traffic."""
    if i == 0:
        return a0
    if i == 1:
        return a1
    if i == 2:
        return a2
    return a3


@_jit
def _store4(
    out: Any, i: int, j: int, a0: float, a1: float, a2: float, a3: float, dim: int, k: int
) -> None:
    """Write the Cartesian point of homogeneous lanes ``a`` to ``out[i, j, :]``.

    ``k = 0``: ``a`` is the point; ``k = 1``: divide by lane ``dim``;
    ``k = dim``: coordinate ``d`` divided by lane ``dim + d`` (GNURBS, so
    ``dim <= 2``). Straight-line code: the branches depend on ``dim`` and
    ``k`` only and are always predicted.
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
        inv = 1.0 / _lane(a0, a1, a2, a3, dim)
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


@_jit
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


@_jit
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


@_jit
def _curve_points(knots: Any, degree: int, h: Any, u: Any, dim: int, k: int, out: Any) -> None:
    """Curve points ``out[i, 0]`` at every ``u[i]`` (P&T A3.1, A4.1), four lanes.

    ``h``: (n_ctrl, 4) homogeneous coefficients (zero-padded); ``out``: (m, 1,
    dim). For degree <= 3 and many points (``m > 4 n_ctrl``) each span is
    first converted to its Taylor form (:func:`_taylor`) and a point costs one
    Horner evaluation; otherwise the basis is computed per point (A2.2).
    """
    p = degree
    n_ctrl = h.shape[0]
    m = u.shape[0]
    table, scale = _span_table(knots, p, n_ctrl)
    inv = _inv_table(knots, p, n_ctrl)
    if p <= 3 and m > 4 * n_ctrl:
        coef = _taylor(knots, p, h, inv)
        for i in range(m):
            x = u[i]
            s = _find(knots, p, table, scale, x)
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
            _store4(out, i, 0, a0, a1, a2, a3, dim, k)
        return
    nb = np.empty(p + 1)
    left = np.empty(p + 1)
    right = np.empty(p + 1)
    dummy = np.empty((1, 1))
    for i in range(m):
        x = u[i]
        s = _find(knots, p, table, scale, x)
        _basis_levels(inv, knots, p, s, x, 0, nb, left, right, dummy)
        f = s - p
        a0 = a1 = a2 = a3 = 0.0
        for jj in range(p + 1):
            b = nb[jj]
            a0 += b * h[f + jj, 0]
            a1 += b * h[f + jj, 1]
            a2 += b * h[f + jj, 2]
            a3 += b * h[f + jj, 3]
        _store4(out, i, 0, a0, a1, a2, a3, dim, k)


@_jit
def _curve_ders_taylor(
    knots: Any, degree: int, h: Any, u: Any, n_derivs: int, dim: int, k: int, binom: Any, out: Any
) -> None:
    """Point and up to two derivatives by Horner's rule on the Taylor form (P&T A1.1, A4.2).

    Degree <= 3, ``n_derivs <= 2``, ``h``: (n_ctrl, 4); ``out``: (n_derivs +
    1, m, dim). Value, first and second derivative of the four homogeneous
    lanes are accumulated in registers, then divided by :func:`_rational_point`.
    """
    p = degree
    n_ctrl = h.shape[0]
    m = u.shape[0]
    table, scale = _span_table(knots, p, n_ctrl)
    coef = _taylor(knots, p, h, _inv_table(knots, p, n_ctrl))
    hd = np.empty((3, 4))
    for i in range(m):
        x = u[i]
        s = _find(knots, p, table, scale, x)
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
            w0 = _lane(p0, p1, p2, p3, dim)
            w1 = _lane(q0, q1, q2, q3, dim)
            w2 = _lane(r0, r1, r2, r3, dim)
            inv = 1.0 / w0
            for d in range(dim):
                c0 = _lane(p0, p1, p2, p3, d) * inv
                c1 = (_lane(q0, q1, q2, q3, d) - w1 * c0) * inv
                out[0, i, d] = c0
                out[1, i, d] = c1
                out[2, i, d] = (_lane(r0, r1, r2, r3, d) - 2.0 * w1 * c1 - w2 * c0) * inv
            continue
        hd[0, 0], hd[0, 1], hd[0, 2], hd[0, 3] = p0, p1, p2, p3
        hd[1, 0], hd[1, 1], hd[1, 2], hd[1, 3] = q0, q1, q2, q3
        hd[2, 0], hd[2, 1], hd[2, 2], hd[2, 3] = r0, r1, r2, r3
        _rational_point(hd, n_derivs, dim, k, binom, out, i)


@_jit
def _curve_general(
    knots: Any, degree: int, h: Any, u: Any, n_derivs: int, dim: int, k: int, binom: Any, out: Any
) -> None:
    """Curve derivatives of any order, any number of columns (P&T A3.3/A3.4, then A4.2).

    ``h``: (n_ctrl, c); ``out``: (n_derivs + 1, m, dim). The derivative
    control points are computed once; per point, the lower-degree basis
    functions come from the same A2.2 triangle (:func:`_basis_levels`).
    ``k = 0`` with ``dim = c`` gives the homogeneous derivatives themselves.
    """
    p = degree
    n_ctrl, c = h.shape
    m = u.shape[0]
    table, scale = _span_table(knots, p, n_ctrl)
    inv = _inv_table(knots, p, n_ctrl)
    nd = min(n_derivs, p)
    pk = _deriv_cpts(knots, p, h, nd)
    nb = np.empty(p + 1)
    left = np.empty(p + 1)
    right = np.empty(p + 1)
    levels = np.zeros((nd + 1, p + 1))
    hd = np.zeros((n_derivs + 1, c))
    for i in range(m):
        x = u[i]
        s = _find(knots, p, table, scale, x)
        _basis_levels(inv, knots, p, s, x, nd + 1, nb, left, right, levels)
        f = s - p
        for kk in range(nd + 1):
            for col in range(c):
                acc = 0.0
                for jj in range(p - kk + 1):
                    acc += levels[kk, jj] * pk[kk, f + jj, col]
                hd[kk, col] = acc
        _rational_point(hd, n_derivs, dim, k, binom, out, i)


@_jit
def _surface_points(
    ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, dim: int, k: int, out: Any
) -> None:
    """Surface points at paired ``(u[i], v[i])`` (P&T A3.5, A4.3), four lanes.

    ``h``: (n_u, n_v, 4) zero-padded homogeneous grid; ``out``: (m, 1, dim).
    """
    n_u, n_v, _ = h.shape
    tu, scu = _span_table(ku, p, n_u)
    tv, scv = _span_table(kv, q, n_v)
    iu = _inv_table(ku, p, n_u)
    iv = _inv_table(kv, q, n_v)
    nu, lu, ru = np.empty(p + 1), np.empty(p + 1), np.empty(p + 1)
    nv, lv, rv = np.empty(q + 1), np.empty(q + 1), np.empty(q + 1)
    dummy = np.empty((1, 1))
    for i in range(u.shape[0]):
        su = _find(ku, p, tu, scu, u[i])
        sv = _find(kv, q, tv, scv, v[i])
        _basis_levels(iu, ku, p, su, u[i], 0, nu, lu, ru, dummy)
        _basis_levels(iv, kv, q, sv, v[i], 0, nv, lv, rv, dummy)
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
        _store4(out, i, 0, a0, a1, a2, a3, dim, k)


@_jit
def _surface_general(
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
    is contracted first, then u, as in :func:`gnurbs.surface._surface_hders`.
    """
    n_u, n_v, c = h.shape
    tu, scu = _span_table(ku, p, n_u)
    tv, scv = _span_table(kv, q, n_v)
    lu, ru = np.empty(p + 1), np.empty(p + 1)
    lv, rv = np.empty(q + 1), np.empty(q + 1)
    du, dv = np.empty((n + 1, p + 1)), np.empty((n + 1, q + 1))
    ndu_u, ndu_v = np.empty((p + 1, p + 1)), np.empty((q + 1, q + 1))
    au, av = np.empty((2, p + 1)), np.empty((2, q + 1))
    tmp = np.empty((n + 1, p + 1, c))
    hd = np.empty((n + 1, n + 1, c))
    skl = np.empty((n + 1, n + 1))
    for i in range(u.shape[0]):
        su = _find(ku, p, tu, scu, u[i])
        sv = _find(kv, q, tv, scv, v[i])
        _basis_ders(ku, p, su, u[i], n, du, ndu_u, au, lu, ru)
        _basis_ders(kv, q, sv, v[i], n, dv, ndu_v, av, lv, rv)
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


@_jit
def _grid_points(
    ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, dim: int, k: int, out: Any
) -> None:
    """Surface points on the grid ``u x v`` (P&T A3.5, A4.3), four lanes.

    ``h``: (n_u, n_v, 4) zero-padded; ``out``: (m_u, m_v, dim). For each
    ``u[i]`` the u direction is contracted once into a row of v-curves ``r``
    of shape (n_v, 4); a grid point then costs one curve point in v, with the
    v basis computed once per ``v[j]``.
    """
    n_u, n_v, _ = h.shape
    m_v = v.shape[0]
    tu, scu = _span_table(ku, p, n_u)
    tv, scv = _span_table(kv, q, n_v)
    iu = _inv_table(ku, p, n_u)
    iv = _inv_table(kv, q, n_v)
    nu, lu, ru = np.empty(p + 1), np.empty(p + 1), np.empty(p + 1)
    lv, rv = np.empty(q + 1), np.empty(q + 1)
    dummy = np.empty((1, 1))
    sv = np.empty(m_v, dtype=np.int64)
    bv = np.empty((m_v, q + 1))
    for j in range(m_v):
        sv[j] = _find(kv, q, tv, scv, v[j])
        _basis_levels(iv, kv, q, sv[j], v[j], 0, bv[j], lv, rv, dummy)
    r = np.empty((n_v, 4))
    for i in range(u.shape[0]):
        su = _find(ku, p, tu, scu, u[i])
        _basis_levels(iu, ku, p, su, u[i], 0, nu, lu, ru, dummy)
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
            _store4(out, i, j, a0, a1, a2, a3, dim, k)


@_jit
def _grid_general(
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
    c)), then v per grid point, as in :func:`gnurbs.surface._grid_hders`.
    """
    n_u, n_v, c = h.shape
    m_v = v.shape[0]
    tu, scu = _span_table(ku, p, n_u)
    tv, scv = _span_table(kv, q, n_v)
    lu, ru = np.empty(p + 1), np.empty(p + 1)
    lv, rv = np.empty(q + 1), np.empty(q + 1)
    ndu_u, ndu_v = np.empty((p + 1, p + 1)), np.empty((q + 1, q + 1))
    au, av = np.empty((2, p + 1)), np.empty((2, q + 1))
    du = np.empty((n + 1, p + 1))
    sv = np.empty(m_v, dtype=np.int64)
    dv = np.empty((m_v, n + 1, q + 1))
    for j in range(m_v):
        sv[j] = _find(kv, q, tv, scv, v[j])
        _basis_ders(kv, q, sv[j], v[j], n, dv[j], ndu_v, av, lv, rv)
    r = np.empty((n + 1, n_v, c))
    hd = np.empty((n + 1, n + 1, c))
    skl = np.empty((n + 1, n + 1))
    for i in range(u.shape[0]):
        su = _find(ku, p, tu, scu, u[i])
        _basis_ders(ku, p, su, u[i], n, du, ndu_u, au, lu, ru)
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


# ---------------------------------------------------------------------------
# package-internal entry points
# ---------------------------------------------------------------------------


def _f64(a: Any) -> Any:
    """C-contiguous, writable float64 array (copy only when needed)."""
    a = np.asarray(a, dtype=np.float64)
    if not (a.flags.c_contiguous and a.flags.writeable):
        a = np.array(a, dtype=np.float64, order="C")
    return a


def _lanes(h: Any) -> Any:
    """``h`` zero-padded to four columns (``c <= 4``), or None when it has more."""
    h = np.asarray(h, dtype=np.float64)
    c = h.shape[-1]
    if c > 4:
        return None
    if c == 4:
        return _f64(h)
    out = np.zeros((*h.shape[:-1], 4))
    out[..., :c] = h
    return out


_BINOM: dict[int, Any] = {}


def _binom(n: int) -> Any:
    """Binomial table ``B[i, j] = comb(i, j)``, shape (n + 1, n + 1), memoized."""
    b = _BINOM.get(n)
    if b is None:
        b = np.array([[comb(i, j) for j in range(n + 1)] for i in range(n + 1)], np.float64)
        _BINOM[n] = b
    return b


def curve_derivatives(
    knots: Any, degree: int, h: Any, u: Any, n_derivs: int, dim: int, n_weight_columns: int
) -> Any:
    """Cartesian curve derivatives (P&T A3.2/A3.4 and A4.2 fused).

    Parameters
    ----------
    knots : ndarray, shape (n_ctrl + degree + 1,)
    degree : int
    h : ndarray, shape (n_ctrl, dim + n_weight_columns)
        Homogeneous coefficients ``[w * P, w]``.
    u : ndarray, shape (m,)
        Parameters inside the domain (not checked).
    n_derivs : int
    dim : int
    n_weight_columns : int
        0 (B-spline), 1 (NURBS) or ``dim`` (GNURBS).

    Returns
    -------
    ndarray, shape (n_derivs + 1, m, dim)
        ``[k, i]`` is the ``k``-th derivative at ``u[i]``.

    Examples
    --------
    The quarter circle of :class:`gnurbs.Curve` at ``u = 1/2``:

    >>> h = np.array([[1, 0, 1], [2 ** -0.5, 2 ** -0.5, 2 ** -0.5], [0, 1, 1]])
    >>> knots = np.array([0, 0, 0, 1, 1, 1.0])
    >>> d = curve_derivatives(knots, 2, h, np.array([0.5]), 1, 2, 1)
    >>> bool(np.isclose(np.hypot(*d[0, 0]), 1.0)), bool(np.isclose(d[0, 0] @ d[1, 0], 0.0))
    (True, True)
    """
    if _numba is None:
        from ._homogeneous import rational_derivatives
        from .curve import _curve_hders

        hd = _curve_hders(knots, degree, h, u, n_derivs, np)
        return rational_derivatives(hd, dim, n_weight_columns, np)
    x = _f64(u)
    shape = x.shape
    x = x.reshape(-1)
    m = x.shape[0]
    n = int(n_derivs)
    p = int(degree)
    k = _f64(knots)
    h4 = _lanes(h) if n <= 2 else None
    if h4 is not None and n == 0:
        out = np.empty((m, 1, dim))
        _curve_points(k, p, h4, x, dim, n_weight_columns, out)
        return out.reshape((1, *shape, dim))
    if h4 is not None and p <= 3 and m > 4 * h4.shape[0]:
        out = np.empty((n + 1, m, dim))
        _curve_ders_taylor(k, p, h4, x, n, dim, n_weight_columns, _binom(n), out)
    else:
        out = np.empty((n + 1, m, dim))
        _curve_general(k, p, _f64(h), x, n, dim, n_weight_columns, _binom(n), out)
    return out.reshape((n + 1, *shape, dim))


def curve_hders(knots: Any, degree: int, h: Any, u: Any, n_derivs: int) -> Any:
    """Homogeneous curve derivatives (P&T A3.2), shape ``(n_derivs + 1, m, c)``.

    Same contract as :func:`gnurbs.curve._curve_hders` with ``xp=numpy``.
    """
    return curve_derivatives(knots, degree, h, u, n_derivs, int(np.shape(h)[-1]), 0)


def surface_derivatives(
    ku: Any,
    kv: Any,
    p: int,
    q: int,
    h: Any,
    u: Any,
    v: Any,
    n: int,
    dim: int,
    n_weight_columns: int,
) -> Any:
    """Cartesian surface derivatives at paired ``(u[i], v[i])`` (P&T A3.6 and A4.4 fused).

    Parameters
    ----------
    ku, kv : ndarray, shapes (n_u + p + 1,), (n_v + q + 1,)
    p, q : int
    h : ndarray, shape (n_u, n_v, dim + n_weight_columns)
    u, v : ndarray, shape (m,)
        Parameters inside the domain (not checked).
    n : int
        Highest derivative order in each direction.
    dim, n_weight_columns : int

    Returns
    -------
    ndarray, shape (n + 1, n + 1, m, dim)
        ``[a, b, i]`` is ``d^(a+b) S / du^a dv^b`` at ``(u[i], v[i])``.
    """
    if _numba is None:
        from ._homogeneous import rational_surface_derivatives
        from .surface import _surface_hders

        hd = _surface_hders(ku, kv, p, q, h, u, v, n, np)
        return rational_surface_derivatives(hd, dim, n_weight_columns, np)
    x = _f64(u).reshape(-1)
    y = _f64(v).reshape(-1)
    n = int(n)
    args = (_f64(ku), _f64(kv), int(p), int(q))
    h4 = _lanes(h) if n == 0 else None
    if h4 is not None:
        out = np.empty((x.shape[0], 1, dim))
        _surface_points(*args, h4, x, y, dim, n_weight_columns, out)
        return out.reshape((1, 1, x.shape[0], dim))
    out = np.empty((n + 1, n + 1, x.shape[0], 1, dim))
    _surface_general(*args, _f64(h), x, y, n, dim, n_weight_columns, _binom(n), out)
    return out[:, :, :, 0]


def surface_hders(ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int) -> Any:
    """Homogeneous surface derivatives at paired parameters, ``(n+1, n+1, m, c)`` (P&T A3.6)."""
    return surface_derivatives(ku, kv, p, q, h, u, v, n, int(np.shape(h)[-1]), 0)


def grid_derivatives(
    ku: Any,
    kv: Any,
    p: int,
    q: int,
    h: Any,
    u: Any,
    v: Any,
    n: int,
    dim: int,
    n_weight_columns: int,
) -> Any:
    """Cartesian surface derivatives on the grid ``u x v`` (P&T A3.6 and A4.4 fused).

    Parameters are those of :func:`surface_derivatives`, with ``u`` of shape
    (m_u,) and ``v`` of shape (m_v,).

    Returns
    -------
    ndarray, shape (n + 1, n + 1, m_u, m_v, dim)
    """
    if _numba is None or np.ndim(u) != 1 or np.ndim(v) != 1:
        from ._homogeneous import rational_surface_derivatives
        from .surface import _grid_hders

        hd = _grid_hders(ku, kv, p, q, h, u, v, n, np)
        return rational_surface_derivatives(hd, dim, n_weight_columns, np)
    x = _f64(u)
    y = _f64(v)
    n = int(n)
    args = (_f64(ku), _f64(kv), int(p), int(q))
    h4 = _lanes(h) if n == 0 else None
    if h4 is not None:
        out = np.empty((x.shape[0], y.shape[0], dim))
        _grid_points(*args, h4, x, y, dim, n_weight_columns, out)
        return out[None, None]
    out = np.empty((n + 1, n + 1, x.shape[0], y.shape[0], dim))
    _grid_general(*args, _f64(h), x, y, n, dim, n_weight_columns, _binom(n), out)
    return out


def grid_hders(ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int) -> Any:
    """Homogeneous surface derivatives on a grid, ``(n+1, n+1, m_u, m_v, c)`` (P&T A3.6)."""
    return grid_derivatives(ku, kv, p, q, h, u, v, n, int(np.shape(h)[-1]), 0)
