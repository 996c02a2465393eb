"""Splitting a spline at a parameter, and reversing its direction.

Both are exact. :func:`split` inserts the cut parameter until it has
multiplicity ``degree`` (Piegl & Tiller A5.1; the subdivision of Sec. 5.3)
and cuts the coefficients there; :func:`reverse` mirrors the knot vector
about the middle of the domain and flips the coefficients (P&T Sec. 6.1,
``C(a + b - u)``).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._errors import ParameterError
from .insertion import insert_knot

__all__ = ["split", "reverse"]


def _take(h: NDArray[Any], start: int, stop: int, axis: int) -> NDArray[Any]:
    index = [slice(None)] * h.ndim
    index[axis] = slice(start, stop)
    return np.ascontiguousarray(h[tuple(index)])


def split(
    degree: int, knots: NDArray[Any], h: NDArray[Any], u: Any, *, axis: int = 0
) -> tuple[tuple[NDArray[Any], NDArray[Any]], tuple[NDArray[Any], NDArray[Any]]]:
    """Split at ``u`` into the pieces on ``[a, u]`` and ``[u, b]``.

    Parameters
    ----------
    degree : int
    knots : ndarray, shape (n_ctrl + degree + 1,)
    h : ndarray, shape (..., n_ctrl, ...)
        Coefficients, ``n_ctrl`` along ``axis``.
    u : float
        Strictly inside the domain ``(a, b) = (knots[degree], knots[n_ctrl])``.
    axis : int

    Returns
    -------
    (knots1, h1), (knots2, h2)
        The two pieces, each clamped at the cut (``u`` repeated ``degree + 1``
        times); the outer ends keep their original knots, clamped or not. Where
        the spline is continuous at ``u``, ``h1``'s last and ``h2``'s first
        coefficients coincide (the point at ``u``).

    Raises
    ------
    ParameterError
        If ``u`` is NaN or not strictly inside the domain.

    Examples
    --------
    Splitting the parabola ``x(u) = 4u`` with control values 0, 2, 4 at 1/2 (de
    Casteljau by hand: 0, 1, 2 and 2, 3, 4):

    >>> knots = np.array([0, 0, 0, 1, 1, 1.0])
    >>> (k1, h1), (k2, h2) = split(2, knots, np.array([[0.0], [2.0], [4.0]]), 0.5)
    >>> k1.tolist(), h1[:, 0].tolist()
    ([0.0, 0.0, 0.0, 0.5, 0.5, 0.5], [0.0, 1.0, 2.0])
    >>> k2.tolist(), h2[:, 0].tolist()
    ([0.5, 0.5, 0.5, 1.0, 1.0, 1.0], [2.0, 3.0, 4.0])
    """
    p = int(degree)
    knots = np.asarray(knots)
    n_ctrl = h.shape[axis]
    a, b = knots[p], knots[n_ctrl]
    if not (a < u < b):
        raise ParameterError(
            f"u must lie strictly inside the domain ({float(a)}, {float(b)}): got u={float(u)}"
        )
    s = int(np.count_nonzero(knots == u))
    k2, h2 = insert_knot(p, knots, h, u, max(p - s, 0), axis=axis)
    j0 = int(np.searchsorted(k2, u, side="left"))
    m = int(np.searchsorted(k2, u, side="right")) - j0
    cut = np.empty(p + 1, dtype=k2.dtype)
    cut[:] = u
    knots1 = np.concatenate([k2[:j0], cut])
    knots2 = np.concatenate([cut, k2[j0 + m :]])
    n2 = h2.shape[axis]
    h_left = _take(h2, 0, j0, axis)
    h_right = _take(h2, j0 + m - p - 1, n2, axis)
    return (knots1, h_left), (knots2, h_right)


def reverse(
    degree: int, knots: NDArray[Any], h: NDArray[Any], *, axis: int = 0
) -> tuple[NDArray[Any], NDArray[Any]]:
    """The same spline traversed backwards on the same domain.

    The reversed spline ``R(t) = S(a + b - t)`` has knots ``a + b - knots[::-1]``
    and the coefficients in reverse order. In floating point the mirrored
    domain ends are set to exactly ``a`` and ``b`` and the other knots are kept
    on the right side of them, so the domain is unchanged bit for bit.

    Parameters
    ----------
    degree : int
    knots : ndarray, shape (n_ctrl + degree + 1,)
    h : ndarray, shape (..., n_ctrl, ...)
    axis : int

    Returns
    -------
    knots : ndarray, shape (n_ctrl + degree + 1,)
    h : ndarray, shape of ``h``

    >>> k, h = reverse(1, np.array([0, 0, 0.25, 1, 1]), np.array([[0.0], [1], [2]]))
    >>> k.tolist(), h[:, 0].tolist()
    ([0.0, 0.0, 0.75, 1.0, 1.0], [2.0, 1.0, 0.0])
    """
    p = int(degree)
    knots = np.asarray(knots)
    n_ctrl = h.shape[axis]
    a, b = knots[p], knots[n_ctrl]
    mirrored = knots[::-1]
    out = (a + b) - mirrored
    out[mirrored == a] = b
    out[mirrored == b] = a
    if out.dtype != object:
        out[:p] = np.minimum(out[:p], a)
        out[p : n_ctrl + 1] = np.clip(out[p : n_ctrl + 1], a, b)
        out[n_ctrl + 1 :] = np.maximum(out[n_ctrl + 1 :], b)
    return out, np.ascontiguousarray(np.flip(h, axis=axis))
