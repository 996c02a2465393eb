"""Apply a 1-D operator along one axis of a coefficient array.

The exact algorithms of :mod:`gnurbs.algorithms` are 1-D operators on the
coefficients of a spline in one parametric direction. A curve's homogeneous
coefficients have shape ``(n_ctrl, c)``, a surface's ``(n_u, n_v, c)``; an
operator in direction ``axis`` sees the array as a 2-D block
``(n_ctrl, n_cols)`` whose columns are every other index flattened (the
tensor-product structure of Piegl & Tiller A5.3 and A5.5), then the result is
put back in place.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["as_columns", "from_columns", "apply_matrix"]


def as_columns(h: NDArray[Any], axis: int) -> tuple[NDArray[Any], tuple[int, ...]]:
    """View ``h`` as a C-contiguous 2-D block with ``axis`` first.

    Parameters
    ----------
    h : ndarray, shape (..., n_ctrl, ...)
        ``h.shape[axis] == n_ctrl``.
    axis : int

    Returns
    -------
    block : ndarray, shape (n_ctrl, n_cols)
        ``n_cols`` is the product of the other dimensions (a copy only when
        ``h`` is not already laid out this way).
    rest : tuple of int
        The other dimensions, in order, for :func:`from_columns`.

    >>> b, rest = as_columns(np.zeros((2, 3, 4)), 1)
    >>> b.shape, rest
    ((3, 8), (2, 4))
    """
    moved = np.moveaxis(h, axis, 0)
    rest = moved.shape[1:]
    return np.ascontiguousarray(moved.reshape(moved.shape[0], -1)), rest


def from_columns(block: NDArray[Any], rest: tuple[int, ...], axis: int) -> NDArray[Any]:
    """Inverse of :func:`as_columns` for a block with a new number of rows.

    Parameters
    ----------
    block : ndarray, shape (n_new, n_cols)
    rest : tuple of int
        As returned by :func:`as_columns`.
    axis : int

    Returns
    -------
    ndarray
        Shape of the original array with ``n_new`` at position ``axis``.

    >>> from_columns(np.zeros((5, 8)), (2, 4), 1).shape
    (2, 5, 4)
    """
    return np.moveaxis(block.reshape((block.shape[0], *rest)), 0, axis)


def apply_matrix(matrix: Any, h: NDArray[Any], axis: int) -> NDArray[Any]:
    """``matrix @ h`` along ``axis``: ``out[..., i, ...] = sum_j matrix[i, j] h[..., j, ...]``.

    Parameters
    ----------
    matrix : ndarray or scipy.sparse array, shape (n_new, n_ctrl)
    h : ndarray, shape (..., n_ctrl, ...)
    axis : int

    Returns
    -------
    ndarray, shape (..., n_new, ...)

    >>> apply_matrix(np.array([[1.0, 1.0]]), np.eye(2)[None], 1).tolist()
    [[[1.0, 1.0]]]
    """
    block, rest = as_columns(h, axis)
    return from_columns(np.asarray(matrix @ block), rest, axis)
