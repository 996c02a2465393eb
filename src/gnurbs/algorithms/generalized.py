"""Generalized order elevation (Taheri et al. Section 3, eq. 27-34).

Multiplying numerator and denominator of a rational curve by an arbitrary
positive spline ``f = sum B_{i,q} w^z_i`` raises the degree by ``q`` without
changing the curve or its parameterization: in homogeneous coordinates every
coefficient column (``w x``, ``w y``, ..., ``w``) is multiplied by ``f``
(Lemma 1 for Bezier input, Lemma 2 otherwise). With ``f = 1`` this is the
classic degree elevation. The new weights ``W`` (eq. 31) depend on the free
``w^z``, the in-plane control points move (eq. 32) so that the geometry is
unchanged, and a coordinate added afterwards with the new weights is carried
isoparametrically (eq. 33).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .product import multiply

__all__ = ["elevate_with_multiplier"]


def elevate_with_multiplier(
    degree: int,
    knots: NDArray,
    h: NDArray,
    q: int,
    multiplier_knots: NDArray,
    multiplier: NDArray,
    *,
    axis: int = 0,
) -> tuple[int, NDArray[np.float64], NDArray[np.float64]]:
    """Multiply every homogeneous column by the spline ``f`` of degree ``q`` (eq. 29-32).

    Parameters
    ----------
    degree : int
    knots : ndarray, shape (n_ctrl + degree + 1,)
    h : ndarray, shape (..., n_ctrl, ...)
        Homogeneous coefficients ``[w P, w]`` along ``axis`` (a B-spline is
        passed with a unit weight column appended).
    q : int
        Degree of the multiplier.
    multiplier_knots : ndarray, shape (n_f + q + 1,)
    multiplier : ndarray, shape (n_f,)
        Coefficients ``w^z`` of ``f``; must be positive so that the new weights are.

    Returns
    -------
    degree : int
        ``degree + q``.
    knots : ndarray
    h : ndarray
    """
    h = np.moveaxis(np.asarray(h, dtype=np.float64), axis, 0)
    f = np.asarray(multiplier, dtype=np.float64).reshape((-1,) + (1,) * (h.ndim - 1))
    kh, out = multiply(degree, knots, h, q, multiplier_knots, f)
    return degree + q, kh, np.moveaxis(out, 0, axis)
