"""Naive reference implementations, for tests only.

Everything here is written from the textbook definitions, independently of
``gnurbs``, and favours clarity over speed: loops over parameters, the
Cox-de Boor recursion in its recursive form (Piegl & Tiller eq. 2.5), de
Boor's algorithm (the triangular scheme of P&T Sec. 5.2), brute-force rational evaluation and
finite differences. The functions use only ``+ - * /`` and comparisons on the
knots and parameters, so they also run on :class:`fractions.Fraction` inputs
for exact arithmetic.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from math import comb
from typing import Any

import numpy as np

__all__ = [
    "naive_span",
    "cox_de_boor",
    "cox_de_boor_derivative",
    "basis_matrix",
    "basis_derivative_matrix",
    "de_boor",
    "curve_homogeneous_derivatives",
    "rational_curve_derivatives",
    "surface_homogeneous_derivatives",
    "rational_surface_derivatives",
    "nurbs_curve_derivatives",
    "nurbs_surface_derivatives",
    "central_difference",
    "fd_gradient",
]


# ---------------------------------------------------------------------------
# knot spans and the Cox-de Boor recursion
# ---------------------------------------------------------------------------
def naive_span(knots: Sequence[Any], degree: int, u: Any) -> int:
    """Knot span by a linear scan (the convention of P&T A2.1).

    Returns the ``i`` in ``[degree, n_ctrl - 1]`` with ``knots[i] <= u < knots[i + 1]``;
    at the right end of the domain ``u == knots[n_ctrl]`` it returns the last
    non-empty span, i.e. the largest ``i <= n_ctrl - 1`` with
    ``knots[i] < knots[i + 1]``.
    """
    n_ctrl = len(knots) - degree - 1
    if u == knots[n_ctrl]:
        i = n_ctrl - 1
        while knots[i] == knots[i + 1]:
            i -= 1
        return i
    for i in range(degree, n_ctrl):
        if knots[i] <= u < knots[i + 1]:
            return i
    raise ValueError(f"u={u} is outside the domain")


def _basis_rec(knots: Sequence[Any], p: int, j: int, u: Any, span: int) -> Any:
    """Recursive Cox-de Boor with the degree-0 functions fixed by ``span``."""
    one = u - u + 1
    zero = one - one
    if p == 0:
        return one if j == span else zero
    out = zero
    d1 = knots[j + p] - knots[j]
    if d1 != 0:
        out = out + (u - knots[j]) / d1 * _basis_rec(knots, p - 1, j, u, span)
    d2 = knots[j + p + 1] - knots[j + 1]
    if d2 != 0:
        out = out + (knots[j + p + 1] - u) / d2 * _basis_rec(knots, p - 1, j + 1, u, span)
    return out


def cox_de_boor(knots: Sequence[Any], degree: int, j: int, u: Any) -> Any:
    """``N[j, degree](u)`` by the recursive Cox-de Boor formula (P&T eq. 2.5).

    Degree-0 functions are 1 on the half-open span ``[knots[i], knots[i+1])``
    that contains ``u``, the span found by :func:`naive_span` for the
    spline's own degree (so the right end of the domain belongs to the last
    non-empty span: the limit from the left); ``0 / 0`` terms are 0.
    """
    return _basis_rec(knots, degree, j, u, naive_span(knots, degree, u))


def _deriv_rec(knots: Sequence[Any], p: int, j: int, u: Any, k: int, span: int) -> Any:
    """``k``-th derivative of ``N[j, p]`` by P&T eq. 2.9 applied recursively."""
    if k == 0:
        return _basis_rec(knots, p, j, u, span)
    one = u - u + 1
    out = one - one
    if p == 0:
        return out
    d1 = knots[j + p] - knots[j]
    if d1 != 0:
        out = out + p / d1 * _deriv_rec(knots, p - 1, j, u, k - 1, span)
    d2 = knots[j + p + 1] - knots[j + 1]
    if d2 != 0:
        out = out - p / d2 * _deriv_rec(knots, p - 1, j + 1, u, k - 1, span)
    return out


def cox_de_boor_derivative(knots: Sequence[Any], degree: int, j: int, u: Any, k: int) -> Any:
    """``d^k N[j, degree] / du^k`` at ``u`` (P&T eq. 2.9, one-sided from the right)."""
    span = naive_span(knots, degree, u)
    return _deriv_rec(knots, degree, j, u, k, span)


def basis_matrix(knots: Sequence[float], degree: int, u: Sequence[float]) -> np.ndarray:
    """Dense ``A[i, j] = N[j, degree](u[i])``, shape ``(m, n_ctrl)``."""
    return basis_derivative_matrix(knots, degree, u, 0)


def basis_derivative_matrix(
    knots: Sequence[float], degree: int, u: Sequence[float], k: int
) -> np.ndarray:
    """Dense ``A[i, j] = N[j, degree]^(k)(u[i])``, shape ``(m, n_ctrl)``."""
    kn = [float(x) for x in knots]
    n_ctrl = len(kn) - degree - 1
    out = np.zeros((len(u), n_ctrl))
    for i, x in enumerate(u):
        span = naive_span(kn, degree, float(x))
        for j in range(n_ctrl):
            out[i, j] = _deriv_rec(kn, degree, j, float(x), k, span)
    return out


# ---------------------------------------------------------------------------
# de Boor's algorithm
# ---------------------------------------------------------------------------
def de_boor(knots: Sequence[float], degree: int, coefs: np.ndarray, u: float) -> np.ndarray:
    """Point of a (non-rational) spline by de Boor's algorithm (repeated insertion, P&T Sec. 5.2).

    ``coefs`` has shape ``(n_ctrl, c)``; returns shape ``(c,)``.
    """
    p = degree
    s = naive_span(knots, p, u)
    d = [np.array(coefs[j + s - p], dtype=float) for j in range(p + 1)]
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            i = j + s - p
            den = knots[i + 1 + p - r] - knots[i]
            alpha = 0.0 if den == 0 else (u - knots[i]) / den
            d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j]
    return d[p]


# ---------------------------------------------------------------------------
# brute-force curves and surfaces
# ---------------------------------------------------------------------------
def curve_homogeneous_derivatives(
    knots: Sequence[float], degree: int, coefs: np.ndarray, u: Sequence[float], n: int
) -> np.ndarray:
    """``sum_j N_j^(k)(u) coefs[j]`` for ``k = 0..n``, shape ``(n + 1, m, c)``."""
    mats = [basis_derivative_matrix(knots, degree, u, k) for k in range(n + 1)]
    return np.stack([a @ coefs for a in mats])


def rational_curve_derivatives(a: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Quotient rule by Leibniz: ``C^(n) = (A^(n) - sum_i binom(n,i) w^(i) C^(n-i)) / w``.

    ``a``: ``(n + 1, m, dim)`` derivatives of ``w * C``; ``w``: ``(n + 1, m, 1 or dim)``.
    """
    out: list[np.ndarray] = []
    for k in range(a.shape[0]):
        v = a[k].copy()
        for i in range(1, k + 1):
            v -= comb(k, i) * w[i] * out[k - i]
        out.append(v / w[0])
    return np.stack(out)


def nurbs_curve_derivatives(
    knots: Sequence[float],
    degree: int,
    points: np.ndarray,
    weights: np.ndarray | None,
    u: Sequence[float],
    n: int,
) -> np.ndarray:
    """Brute-force B-spline/NURBS/GNURBS derivatives, shape ``(n + 1, m, dim)``.

    ``weights`` is None, ``(n_ctrl,)`` or ``(n_ctrl, dim)`` (one per coordinate).
    """
    pts = np.asarray(points, dtype=float)
    if weights is None:
        return curve_homogeneous_derivatives(knots, degree, pts, u, n)
    w = np.asarray(weights, dtype=float)
    w = w[:, None] if w.ndim == 1 else w
    num = curve_homogeneous_derivatives(knots, degree, pts * w, u, n)
    den = curve_homogeneous_derivatives(knots, degree, w, u, n)
    return rational_curve_derivatives(num, den)


def surface_homogeneous_derivatives(
    knots_u: Sequence[float],
    knots_v: Sequence[float],
    degrees: tuple[int, int],
    coefs: np.ndarray,
    u: Sequence[float],
    v: Sequence[float],
    n: int,
) -> np.ndarray:
    """Paired-parameter derivatives of a tensor product, shape ``(n+1, n+1, m, c)``."""
    p, q = degrees
    mu = [basis_derivative_matrix(knots_u, p, u, k) for k in range(n + 1)]
    mv = [basis_derivative_matrix(knots_v, q, v, k) for k in range(n + 1)]
    return np.stack(
        [
            np.stack([np.einsum("mi,mj,ijc->mc", mu[a], mv[b], coefs) for b in range(n + 1)])
            for a in range(n + 1)
        ]
    )


def rational_surface_derivatives(a: np.ndarray, w: np.ndarray) -> np.ndarray:
    """Bivariate Leibniz quotient rule (P&T eq. 4.20 written out).

    ``A^(k,l) = sum_{i<=k, j<=l} binom(k,i) binom(l,j) w^(i,j) S^(k-i,l-j)``
    solved for ``S^(k,l)``. ``a``: ``(n+1, n+1, m, dim)``, ``w``: ``(n+1, n+1, m, 1|dim)``.
    """
    n = a.shape[0]
    s = np.zeros(np.broadcast_shapes(a.shape, w.shape))
    for k in range(n):
        for ll in range(n):
            v = a[k, ll].copy()
            for i in range(k + 1):
                for j in range(ll + 1):
                    if i == 0 and j == 0:
                        continue
                    v -= comb(k, i) * comb(ll, j) * w[i, j] * s[k - i, ll - j]
            s[k, ll] = v / w[0, 0]
    return s


def nurbs_surface_derivatives(
    knots: tuple[Sequence[float], Sequence[float]],
    degrees: tuple[int, int],
    points: np.ndarray,
    weights: np.ndarray | None,
    u: Sequence[float],
    v: Sequence[float],
    n: int,
) -> np.ndarray:
    """Brute-force surface derivatives at paired ``(u, v)``, shape ``(n+1, n+1, m, dim)``."""
    pts = np.asarray(points, dtype=float)
    if weights is None:
        return surface_homogeneous_derivatives(knots[0], knots[1], degrees, pts, u, v, n)
    w = np.asarray(weights, dtype=float)
    w = w[..., None] if w.ndim == 2 else w
    num = surface_homogeneous_derivatives(knots[0], knots[1], degrees, pts * w, u, v, n)
    den = surface_homogeneous_derivatives(knots[0], knots[1], degrees, w, u, v, n)
    return rational_surface_derivatives(num, den)


# ---------------------------------------------------------------------------
# finite differences
# ---------------------------------------------------------------------------
def central_difference(
    f: Callable[[float], Any], x: float, h: float = 1e-6, *, order: int = 4
) -> Any:
    """Central difference ``f'(x)`` of order 4 (error O(h^4)) or 2 (error O(h^2))."""
    if order == 2:
        return (f(x + h) - f(x - h)) / (2 * h)
    return (-f(x + 2 * h) + 8 * f(x + h) - 8 * f(x - h) + f(x - 2 * h)) / (12 * h)


def fd_gradient(
    f: Callable[[np.ndarray], float], x: np.ndarray, h: float = 1e-6, *, order: int = 4
) -> np.ndarray:
    """Gradient of a scalar function of an array by central differences (``order`` 2 or 4)."""
    x = np.asarray(x, dtype=float)
    g = np.zeros_like(x)
    for idx in np.ndindex(x.shape):

        def fi(t: float, idx: tuple[int, ...] = idx) -> float:
            y = x.copy()
            y[idx] = t
            return float(f(y))

        g[idx] = central_difference(fi, float(x[idx]), h, order=order)
    return g


def curve_distance(curve: Any, q: np.ndarray, n: int = 20001) -> np.ndarray:
    """Distances of points ``q`` (shape ``(m, dim)``) to ``curve``, shape ``(m,)``: the nearest of
    ``n`` dense samples, refined by scipy's bounded scalar minimizer within one sample spacing
    (point by point; independent of :mod:`gnurbs.toolkit`'s projection)."""
    from scipy.optimize import minimize_scalar

    s = np.linspace(*curve.domain, n)
    x = curve.evaluate(s)
    h = s[1] - s[0]
    d2 = np.sum((q[:, None, :] - x[None, :, :]) ** 2, axis=-1)
    near = np.argmin(d2, axis=1)
    out = np.empty(q.shape[0])
    for i, p in enumerate(q):  # the reference, point by point
        j = int(near[i])
        r = minimize_scalar(
            lambda u, p=p: float(np.sum((curve.evaluate([u])[0] - p) ** 2)),
            bounds=(max(s[j] - h, s[0]), min(s[j] + h, s[-1])),
            method="bounded",
            options={"xatol": 1e-14},
        )
        out[i] = np.sqrt(min(float(r.fun), d2[i, j]))  # pyright: ignore[reportAttributeAccessIssue]
    return out
