"""Homogeneous coordinates shared by NURBS and GNURBS.

A geometry with control points ``P`` of shape ``(..., dim)`` and weights
``W`` is stored for the linear algorithms as one coefficient array

``H = concatenate([W * P, W], axis=-1)``

where ``W`` has ``k`` columns: ``k = 0`` (B-spline, ``H = P``), ``k = 1``
(NURBS, one weight per control point) or ``k = dim`` (GNURBS, one weight per
coordinate, eq. 5-7 of Taheri et al.). Every exact operation that is linear in
the coefficients (knot insertion, refinement, degree elevation, Bezier
extraction, splitting) acts on ``H`` along one axis, so one implementation
serves B-splines, NURBS and GNURBS, curves and surfaces.
"""

from __future__ import annotations

from math import comb
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .knots import Array

__all__ = ["n_weight_columns", "to_homogeneous", "from_homogeneous", "rational_derivatives"]


def n_weight_columns(weights: Any, dim: int, param_ndim: int) -> int:
    """Number of weight columns ``k`` (0, 1 or ``dim``) for weights of a geometry.

    Parameters
    ----------
    weights : array or None
    dim : int
    param_ndim : int
        1 (curve) or 2 (surface).

    Returns
    -------
    int
        0 (B-spline), 1 (NURBS) or ``dim`` (GNURBS).
    """
    if weights is None:
        return 0
    return 1 if weights.ndim == param_ndim else dim


def to_homogeneous(control_points: Any, weights: Any, xp: Any = np) -> Array:
    """``H`` of shape ``(..., dim + k)`` from points ``(..., dim)`` and weights.

    ``weights`` is None, of shape ``control_points.shape[:-1]`` (NURBS) or of
    the same shape as ``control_points`` (GNURBS).

    Parameters
    ----------
    control_points : array, shape grid + (dim,)
    weights : array or None
        Shape ``grid`` (NURBS) or ``grid + (dim,)`` (GNURBS).
    xp : module
        ``numpy`` or ``jax.numpy``.

    Returns
    -------
    array, shape grid + (dim + k,)
        ``[w P, w]``; the control points themselves for a B-spline.
    """
    if weights is None:
        return control_points
    w = weights[..., None] if weights.ndim == control_points.ndim - 1 else weights
    return xp.concatenate([control_points * w, w], axis=-1)


def from_homogeneous(h: Any, dim: int, k: int, xp: Any = np) -> tuple[Any, Any]:
    """Inverse of :func:`to_homogeneous`: ``(control_points, weights)``.

    ``weights`` comes back with shape ``h.shape[:-1]`` for ``k = 1`` and
    ``h.shape[:-1] + (dim,)`` for ``k = dim``.

    Parameters
    ----------
    h : array, shape grid + (dim + k,)
    dim : int
    k : int
        Weight columns: 0, 1 or ``dim``.
    xp : module
        ``numpy`` or ``jax.numpy``.

    Returns
    -------
    control_points : array, shape grid + (dim,)
    weights : array or None
    """
    if k == 0:
        return h, None
    a, w = h[..., :dim], h[..., dim:]
    p = a / w
    return p, (w[..., 0] if k == 1 else w)


def rational_derivatives(ders: Any, dim: int, k: int, xp: Any = np) -> Array:
    """Cartesian derivatives from homogeneous ones (Piegl & Tiller A4.2, eq. 4.8).

    ``C^(n) = (A^(n) - sum_{i=1}^{n} binom(n, i) w^(i) C^(n-i)) / w``, applied
    coordinate by coordinate, so it holds for GNURBS (one ``w`` per
    coordinate) as for NURBS.

    Parameters
    ----------
    ders : array, shape (n_derivs + 1, ..., dim + k)
        Derivatives of the homogeneous curve.

    Returns
    -------
    array, shape (n_derivs + 1, m, dim)
        Cartesian derivatives (Piegl & Tiller A4.2).
    """
    if k == 0:
        return ders
    a = ders[..., :dim]
    w = ders[..., dim:]
    n = ders.shape[0]
    inv_w0 = 1.0 / w[0]
    out = []
    for m in range(n):
        v = a[m]
        for i in range(1, m + 1):
            v = v - comb(m, i) * w[i] * out[m - i]
        out.append(v * inv_w0)
    return xp.stack(out, axis=0)


def rational_surface_derivatives(ders: Any, dim: int, k: int, xp: Any = np) -> Array:
    """Cartesian surface derivatives from homogeneous ones (Piegl & Tiller A4.4, eq. 4.20).

    Parameters
    ----------
    ders : array, shape (d + 1, d + 1, ..., dim + k)
        ``ders[a, b]`` is the homogeneous derivative ``d^(a+b)/du^a dv^b``.

    Returns
    -------
    array, shape (n + 1, n + 1, m, dim)
        Cartesian derivatives (Piegl & Tiller A4.4).
    """
    if k == 0:
        return ders
    a_ = ders[..., :dim]
    w = ders[..., dim:]
    n = ders.shape[0]
    inv_w0 = 1.0 / w[0, 0]
    skl: dict[tuple[int, int], Any] = {}
    for kk in range(n):
        for ll in range(n):
            v = a_[kk, ll]
            for j in range(1, ll + 1):
                v = v - comb(ll, j) * w[0, j] * skl[kk, ll - j]
            for i in range(1, kk + 1):
                v = v - comb(kk, i) * w[i, 0] * skl[kk - i, ll]
                v2 = 0.0
                for j in range(1, ll + 1):
                    v2 = v2 + comb(ll, j) * w[i, j] * skl[kk - i, ll - j]
                v = v - comb(kk, i) * v2
            skl[kk, ll] = v * inv_w0
    return xp.stack([xp.stack([skl[i, j] for j in range(n)]) for i in range(n)])
