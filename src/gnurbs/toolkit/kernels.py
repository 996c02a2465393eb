"""Compiled loops of the curve tolerance fit: banded normal equations and foot points.

The tolerance fit of :func:`gnurbs.toolkit.fit_curve` solves many least-squares
problems on the same samples with changing parameters. For a B-spline curve
every row of the collocation matrix holds the ``p + 1`` consecutive basis
values of its span, so the normal matrix ``A^T W A`` is banded with ``p``
super-diagonals; these kernels assemble it directly in LAPACK's upper band
storage (``ab[p + i - j, j] = (A^T W A)[i, j]``, :func:`scipy.linalg.solveh_banded`)
from the parameters, one pass over the samples with the basis of P&T A2.2, without
a sparse matrix; and they move each parameter to the foot of its perpendicular
on a B-spline curve by safeguarded Newton steps (Hoschek's parameter correction).
Loops over the samples are compiled (numba, :func:`gnurbs.core.kernels.common.jit_kernel`).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..core.kernels.common import basis_ders, jit_kernel, read_only_view

__all__ = ["banded_normal_equations", "banded_least_squares", "curve_feet"]


@jit_kernel
def _span(knots: Any, p: int, n: int, x: float) -> int:
    """Knot span of ``x`` in ``[knots[p], knots[n]]`` (P&T A2.1, the last span at the end)."""
    if x >= knots[n]:
        return n - 1
    lo, hi = p, n
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if x < knots[mid]:
            hi = mid
        else:
            lo = mid
    return lo


@jit_kernel
def _assemble(knots: Any, p: int, n: int, t: Any, q: Any, w: Any, ab: Any, rhs: Any) -> None:
    ders = np.zeros((1, p + 1))
    ndu = np.zeros((p + 1, p + 1))
    a = np.zeros((2, p + 1))
    left = np.zeros(p + 1)
    right = np.zeros(p + 1)
    for k in range(t.size):
        s = _span(knots, p, n, t[k])
        basis_ders(knots, p, s, t[k], 0, ders, ndu, a, left, right)
        f = s - p
        for i in range(p + 1):
            bi = ders[0, i] * w[k]
            for c in range(q.shape[1]):
                rhs[f + i, c] += bi * q[k, c]
            for j in range(i, p + 1):
                ab[p + i - j, f + j] += bi * ders[0, j]


def banded_normal_equations(
    knots: NDArray[np.float64],
    degree: int,
    t: NDArray[np.float64],
    q: NDArray[np.float64],
    w: NDArray[np.float64] | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Normal equations ``A^T W A x = A^T W q`` of a B-spline least squares, banded.

    Parameters
    ----------
    knots : ndarray, shape (n + degree + 1,)
        Clamped knot vector (validated by the caller).
    degree : int
    t : ndarray, shape (m,)
        Sample parameters in the domain.
    q : ndarray, shape (m, r)
    w : ndarray, shape (m,), optional
        Per-sample weights (the squares of the row scales).

    Returns
    -------
    ab : ndarray, shape (degree + 1, n)
        Upper band storage of ``A^T W A``.
    rhs : ndarray, shape (n, r)

    Examples
    --------
    >>> ab, rhs = banded_normal_equations(np.array([0.0, 0, 1, 1]), 1, np.array([0.0, 1.0]),
    ...                                   np.array([[1.0], [3.0]]))
    >>> ab.tolist(), rhs[:, 0].tolist()
    ([[0.0, 0.0], [1.0, 1.0]], [1.0, 3.0])
    """
    p = int(degree)
    n = knots.size - p - 1
    ab = np.zeros((p + 1, n))
    rhs = np.zeros((n, q.shape[1]))
    ww = np.ones(t.size) if w is None else np.ascontiguousarray(w, dtype=np.float64)
    _assemble(
        read_only_view(np.ascontiguousarray(knots, dtype=np.float64)),
        p,
        n,
        read_only_view(np.ascontiguousarray(t, dtype=np.float64)),
        read_only_view(np.ascontiguousarray(q, dtype=np.float64)),
        read_only_view(ww),
        ab,
        rhs,
    )
    return ab, rhs


@jit_kernel
def _point(knots: Any, p: int, s: int, cp: Any, ders: Any, out: Any) -> None:
    """``out[k] = C^(k)`` from the basis derivatives ``ders`` of span ``s``."""
    for k in range(out.shape[0]):
        for c in range(out.shape[1]):
            acc = 0.0
            for j in range(p + 1):
                acc += ders[k, j] * cp[s - p + j, c]
            out[k, c] = acc


@jit_kernel
def _feet(
    knots: Any, p: int, n: int, cp: Any, q: Any, t: Any, iters: int, lo: float, hi: float, d: Any
) -> None:
    dim = cp.shape[1]
    ders = np.zeros((3, p + 1))
    ndu = np.zeros((p + 1, p + 1))
    a = np.zeros((2, p + 1))
    left = np.zeros(p + 1)
    right = np.zeros(p + 1)
    c = np.zeros((3, dim))
    tiny = 4e-16 * max(abs(hi - lo), 1.0)
    small = 1e-13 * abs(hi - lo)  # a converged step: no safeguard trials below it
    for k in range(t.size):
        x = t[k]
        basis_ders(knots, p, _span(knots, p, n, x), x, 2, ders, ndu, a, left, right)
        _point(knots, p, _span(knots, p, n, x), cp, ders, c)
        f = 0.0
        for i in range(dim):
            f += (c[0, i] - q[k, i]) ** 2
        scale = 1.0
        for _ in range(iters):
            g, gn, h2 = 0.0, 0.0, 0.0
            for i in range(dim):
                r = c[0, i] - q[k, i]
                g += r * c[1, i]
                gn += c[1, i] * c[1, i]
                h2 += r * c[2, i]
            h = gn + h2 if gn + h2 > 0.0 else gn  # Gauss-Newton where not convex
            if h <= 0.0 or f == 0.0:
                break
            step = -g / h
            if abs(step) <= small:
                break
            moved = False
            while scale > 1e-6:  # safeguard: shorten a step that does not decrease
                y = min(max(x + scale * step, lo), hi)
                if abs(y - x) <= tiny:
                    break
                s = _span(knots, p, n, y)
                basis_ders(knots, p, s, y, 2, ders, ndu, a, left, right)
                _point(knots, p, s, cp, ders, c)
                f1 = 0.0
                for i in range(dim):
                    f1 += (c[0, i] - q[k, i]) ** 2
                if f1 <= f:
                    x, f, moved, scale = y, f1, True, 1.0
                    break
                scale *= 0.25
            if not moved:
                break
        t[k] = x
        d[k] = np.sqrt(f)


def curve_feet(
    knots: NDArray[np.float64],
    degree: int,
    control_points: NDArray[np.float64],
    points: NDArray[np.float64],
    t: NDArray[np.float64],
    *,
    iterations: int,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Foot parameters on a B-spline curve by safeguarded Newton from ``t`` (Hoschek's correction).

    Each step is ``-(C - Q) . C' / (C' . C' + (C - Q) . C'')`` (Gauss-Newton
    ``C' . C'`` in the denominator where that sum is not positive), clipped to
    the domain and shortened by 4 until the distance does not grow; at most
    ``iterations`` steps per sample.

    Parameters
    ----------
    knots : ndarray, shape (n + degree + 1,)
    degree : int
    control_points : ndarray, shape (n, dim)
    points : ndarray, shape (m, dim)
    t : ndarray, shape (m,)
        Starting parameters in the domain.
    iterations : int

    Returns
    -------
    t : ndarray, shape (m,)
    distance : ndarray, shape (m,)
        ``|C(t) - Q|`` at the returned parameters.

    Examples
    --------
    >>> k, cp = np.array([0.0, 0, 1, 1]), np.array([[0.0, 0.0], [1.0, 0.0]])
    >>> t, d = curve_feet(k, 1, cp, np.array([[0.3, 2.0]]), np.array([0.9]), iterations=5)
    >>> np.round(t, 14).tolist(), np.round(d, 14).tolist()
    ([0.3], [2.0])
    """
    p = int(degree)
    n = knots.size - p - 1
    k = np.ascontiguousarray(knots, dtype=np.float64)
    out = np.array(t, dtype=np.float64)
    d = np.empty(out.size)
    _feet(
        read_only_view(k),
        p,
        n,
        read_only_view(np.ascontiguousarray(control_points, dtype=np.float64)),
        read_only_view(np.ascontiguousarray(points, dtype=np.float64)),
        out,
        int(iterations),
        float(k[p]),
        float(k[n]),
        d,
    )
    return out, d


def banded_least_squares(
    knots: NDArray[np.float64],
    degree: int,
    t: NDArray[np.float64],
    q: NDArray[np.float64],
    *,
    fix_ends: bool,
    w: NDArray[np.float64] | None = None,
) -> NDArray[np.float64] | None:
    """Control points of the B-spline least squares by a banded Cholesky factorization.

    The normal equations of :func:`banded_normal_equations`, the end control
    points fixed to ``q[0]`` and ``q[-1]`` when ``fix_ends`` (their columns
    moved to the right-hand side), solved by :func:`scipy.linalg.solveh_banded`
    in ``O(m p^2 + n p^2)``. The normal equations square the condition number
    of the collocation matrix, which is small for B-splines with samples in
    every span (the fit's accuracy of ``~1e-12`` relative is far below any
    tolerance it serves).

    Parameters
    ----------
    knots : ndarray, shape (n + degree + 1,)
    degree : int
    t : ndarray, shape (m,)
    q : ndarray, shape (m, r)
    fix_ends : bool
    w : ndarray, shape (m,), optional
        Per-sample weights.

    Returns
    -------
    ndarray, shape (n, r), or None
        None when the normal matrix is not positive definite (a span without
        samples): the caller falls back to :func:`gnurbs.fit.lstsq_fixed`.

    Examples
    --------
    >>> t = np.linspace(0, 1, 5)
    >>> banded_least_squares(np.array([0.0, 0, 1, 1]), 1, t, np.c_[2 * t + 1],
    ...                      fix_ends=False).round(12).tolist()
    [[1.0], [3.0]]
    """
    from scipy.linalg import LinAlgError, solveh_banded

    p = int(degree)
    ab, rhs = banded_normal_equations(knots, p, t, q, w)
    n = ab.shape[1]
    if not fix_ends:
        lo, hi = 0, n
        x = np.zeros_like(rhs)
    else:
        lo, hi = 1, n - 1
        x = np.zeros_like(rhs)
        x[0], x[-1] = q[0], q[-1]
        for j in range(1, min(p, n - 1) + 1):  # columns of the fixed ends (a loop over the degree)
            rhs[j] -= ab[p - j, j] * x[0]
            i = n - 1 - j
            if i > 0:
                rhs[i] -= ab[p - j, n - 1] * x[-1]
        if hi <= lo:
            return x
    if hi - lo == 1:  # one unknown: scipy's banded solver refuses a 1 x 1 system
        d = ab[p, lo]  # the diagonal (upper form, row p)
        if not d > 0:
            return None
        x[lo] = rhs[lo] / d
        return x
    try:
        x[lo:hi] = solveh_banded(ab[:, lo:hi], rhs[lo:hi], check_finite=False)
    except LinAlgError:
        return None
    return x
