"""Bezier decomposition and Bezier extraction operators.

- :func:`decompose` splits a spline into one Bezier segment per non-empty
  knot span: the result of Piegl & Tiller A5.6 (DecomposeCurve), computed here
  by refining every breakpoint of the domain to multiplicity ``degree``
  (A5.4), which also covers unclamped ends.
- :func:`extraction_operators` gives the element extraction operators of
  isogeometric analysis (Borden, Scott, Evans & Hughes 2011, "Isogeometric
  finite element data structures based on Bezier extraction of NURBS",
  Algorithm 1): ``N_e(xi) = C[e] @ B(xi)``. Each ``C[e]`` is computed from the
  ``2 degree + 2`` knots that support element ``e`` alone, by refining the
  identity, so it does not depend on the ends being clamped.
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..core.kernels.common import read_only_view
from .insertion import refine, refine_kernel

__all__ = ["decompose", "extraction_operators"]


def _bezier_knots(degree: int, knots: NDArray[Any], n_ctrl: int) -> NDArray[Any]:
    """Knots to insert so every breakpoint of the domain has multiplicity >= ``degree``."""
    p = degree
    inside = knots[p : n_ctrl + 1]
    values = np.unique(inside)
    # multiplicity in the whole vector (the ends of a clamped vector reach p + 1)
    mult = np.searchsorted(knots, values, side="right") - np.searchsorted(knots, values, "left")
    need = np.maximum(p - mult, 0)
    return np.repeat(values, need)


def decompose(
    degree: int, knots: NDArray[Any], h: NDArray[Any], *, axis: int = 0
) -> list[tuple[NDArray[Any], NDArray[Any]]]:
    """Bezier segments, one per non-empty knot span of the domain (Piegl & Tiller A5.6).

    Parameters
    ----------
    degree : int
    knots : ndarray, shape (n_ctrl + degree + 1,)
        Clamped or unclamped.
    h : ndarray, shape (..., n_ctrl, ...)
        Coefficients, ``n_ctrl`` along ``axis``.
    axis : int

    Returns
    -------
    list of (segment_knots, segment_h)
        ``segment_knots = [a] * (degree + 1) + [b] * (degree + 1)`` for the span
        ``[a, b]``; ``segment_h`` has ``degree + 1`` entries along ``axis``. In
        order of increasing parameter.

    Examples
    --------
    A linear spline with an interior knot gives two line segments:

    >>> segs = decompose(1, np.array([0, 0, 0.5, 1, 1.0]), np.array([[0.0], [1.0], [3.0]]))
    >>> [(k.tolist(), s[:, 0].tolist()) for k, s in segs]
    [([0.0, 0.0, 0.5, 0.5], [0.0, 1.0]), ([0.5, 0.5, 1.0, 1.0], [1.0, 3.0])]
    """
    p = int(degree)
    knots = np.asarray(knots)
    n_ctrl = h.shape[axis]
    x = _bezier_knots(p, knots, n_ctrl)
    k2, h2 = refine(p, knots, h, x, axis=axis) if x.size else (knots, h)
    n2 = h2.shape[axis]
    spans = np.flatnonzero(k2[p:n2] < k2[p + 1 : n2 + 1]) + p
    moved = np.moveaxis(h2, axis, 0)
    out = []
    for i in spans.tolist():
        seg_knots = np.concatenate([np.full(p + 1, k2[i]), np.full(p + 1, k2[i + 1])])
        seg = np.ascontiguousarray(np.moveaxis(moved[i - p : i + 1], 0, axis))
        out.append((seg_knots, seg))
    return out


@numba.njit(cache=True)
def _extraction_kernel(p: int, knots: Any, spans: Any, out: Any) -> None:  # pragma: no cover
    """Fill ``out[e] = C[e]`` for the elements whose spans are ``spans``.

    For element ``e`` on span ``i`` the ``p + 1`` functions ``N[i - p .. i]`` are
    a B-spline on the local knots ``knots[i - p : i + p + 2]`` whose domain is the
    element; refining the identity there (A5.4) until both ends have
    multiplicity ``p`` gives their Bernstein coefficients ``T_e`` and
    ``C[e] = T_e.T``.
    """
    eye = np.eye(p + 1)
    for e in range(spans.shape[0]):
        i = spans[e]
        local = knots[i - p : i + p + 2].copy()
        a = knots[i]
        b = knots[i + 1]
        m_left = 0
        for j in range(p + 1):
            if local[j] == a:
                m_left += 1
        m_right = 0
        for j in range(p + 1, 2 * p + 2):
            if local[j] == b:
                m_right += 1
        n_left = max(p - m_left, 0)
        n_right = max(p - m_right, 0)
        r = n_left + n_right
        if r == 0:
            for j in range(p + 1):
                for c in range(p + 1):
                    out[e, j, c] = eye[c, j]
            continue
        x = np.empty(r)
        for j in range(n_left):
            x[j] = a
        for j in range(n_right):
            x[n_left + j] = b
        k_out = np.empty(2 * p + 2 + r)
        t = np.empty((p + 1 + r, p + 1))
        refine_kernel(p, local, eye, x, k_out, t)
        for j in range(p + 1):
            for c in range(p + 1):
                out[e, j, c] = t[n_left + c, j]


def extraction_operators(
    degree: int, knots: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """Element Bezier extraction operators (Borden et al. 2011, Algorithm 1).

    Parameters
    ----------
    degree : int
    knots : array_like, shape (n_ctrl + degree + 1,)
        Clamped or unclamped; the elements are the non-empty spans of the
        domain ``[knots[degree], knots[n_ctrl]]``.

    Returns
    -------
    operators : ndarray, shape (n_elements, degree + 1, degree + 1)
        ``C[e]``: ``N_e(xi) = C[e] @ B(xi)``, where ``N_e`` are the B-splines
        ``N[first[e]] .. N[first[e] + degree]`` and ``B`` the Bernstein
        polynomials of the element mapped to ``[0, 1]``. The Bezier control
        points of element ``e`` are ``C[e].T @ h[first[e] : first[e] + degree + 1]``.
    first : ndarray of int, shape (n_elements,)

    Examples
    --------
    The quadratic with one interior knot at 1/2 (Borden et al., Fig. 4 pattern):

    >>> c, first = extraction_operators(2, [0, 0, 0, 0.5, 1, 1, 1])
    >>> c[0].tolist(), first.tolist()
    ([[1.0, 0.0, 0.0], [0.0, 1.0, 0.5], [0.0, 0.0, 0.5]], [0, 1])
    """
    p = int(degree)
    k = np.ascontiguousarray(np.asarray(knots, dtype=np.float64))
    n_ctrl = k.shape[0] - p - 1
    spans = (np.flatnonzero(k[p:n_ctrl] < k[p + 1 : n_ctrl + 1]) + p).astype(np.int64)
    out = np.empty((spans.shape[0], p + 1, p + 1))
    _extraction_kernel(p, read_only_view(k), read_only_view(spans), out)
    return out, spans - p
