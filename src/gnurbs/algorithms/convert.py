"""Exact conversion of a GNURBS to its equivalent classic NURBS (Taheri et al. Sec. 2.1-2.2).

A GNURBS coordinate ``d`` is the NURBS expression ``x_d = A_d / W_d`` with its
own denominator ``W_d = sum N_i w_i^d``. Grouping coordinates with identical
weight columns gives ``k`` distinct denominators ``W_1..W_k``; over the common
denominator ``D = W_1 ... W_k`` coordinate ``d`` of group ``j`` becomes
``A_d prod_{l != j} W_l / D`` (eq. 13-14, 22). Numerators and denominator are
products of ``k`` B-spline functions of degree ``p``, so the equivalent NURBS
has degree ``k * p`` (the Theorem; ``2p`` for 2-D or partial decoupling in 3-D,
``3p`` for full decoupling in 3-D). For tensor-product surfaces each direction
is multiplied in the same way, giving degrees ``(k p, k q)``.
"""

from __future__ import annotations

from math import comb

import numpy as np
from numpy.typing import NDArray

from .product import multiply_tensor

__all__ = ["weight_groups", "gnurbs_to_nurbs", "bezier_gnurbs_to_nurbs"]


def weight_groups(weights: NDArray) -> list[list[int]]:
    """Coordinates grouped by identical weight columns, in order of first appearance.

    Parameters
    ----------
    weights : ndarray, shape (..., dim)
        GNURBS weights, one column per coordinate.

    Returns
    -------
    list of list of int
        The coordinate indices of each group.

    >>> weight_groups(np.array([[1., 1., 2.], [3., 3., 1.]]))
    [[0, 1], [2]]
    """
    dim = weights.shape[-1]
    groups: list[list[int]] = []
    for d in range(dim):
        for grp in groups:
            if np.array_equal(weights[..., grp[0]], weights[..., d]):
                grp.append(d)
                break
        else:
            groups.append([d])
    return groups


def gnurbs_to_nurbs(
    degrees: tuple[int, ...],
    knots: tuple[NDArray, ...],
    control_points: NDArray,
    weights: NDArray,
) -> tuple[tuple[int, ...], tuple[NDArray, ...], NDArray, NDArray]:
    """Equivalent NURBS of a GNURBS curve (one direction) or surface (two).

    Parameters
    ----------
    degrees : tuple of int, length d
    knots : tuple of ndarray, length d
    control_points : ndarray, shape (n_1, ..., n_d, dim)
    weights : ndarray, shape (n_1, ..., n_d, dim)

    Returns
    -------
    degrees : tuple of int
        ``k * p`` per direction, ``k`` the number of distinct weight columns.
    knots : tuple of ndarray
    control_points : ndarray, shape (m_1, ..., m_d, dim)
    weights : ndarray, shape (m_1, ..., m_d)
    """
    # A GNURBS is unchanged by scaling a whole weight column: when a column's weights reach
    # far from 1 (their products would overflow or underflow), bring its largest to 1 first.
    dim = control_points.shape[-1]
    cols = weights.reshape(-1, dim)
    if np.any(cols.max(axis=0) > 1e100) or np.any(cols.min(axis=0) < 1e-100):
        weights = weights / cols.max(axis=0)
    groups = weight_groups(weights)
    k = len(groups)
    w = [weights[..., grp[0]] for grp in groups]
    if k == 1:
        return tuple(degrees), tuple(knots), control_points, w[0]
    numer = control_points * weights
    group_of = {d: j for j, grp in enumerate(groups) for d in grp}
    # factor r of every output column: column 0 is D = W_1 ... W_k, column 1 + d is A_d prod W_l
    factors = []
    for r in range(k):
        cols = [w[r]]
        for d in range(dim):
            j = group_of[d]
            others = [w[l_] for l_ in range(k) if l_ != j]
            cols.append(numer[..., d] if r == 0 else others[r - 1])
        factors.append(np.stack(cols, axis=-1))
    cur_deg = tuple(degrees)
    cur_knots = tuple(np.asarray(kk, dtype=np.float64) for kk in knots)
    cur = factors[0]
    for r in range(1, k):
        cur_knots, cur = multiply_tensor(
            cur_deg, cur_knots, cur, tuple(degrees), tuple(knots), factors[r]
        )
        cur_deg = tuple(a + b for a, b in zip(cur_deg, degrees, strict=True))
    big_w = cur[..., 0]
    return cur_deg, cur_knots, cur[..., 1:] / big_w[..., None], big_w


def bezier_gnurbs_to_nurbs(
    control_points: NDArray, weights: NDArray
) -> tuple[int, NDArray, NDArray]:
    """Closed form for a rational Bezier GNURBS curve (eq. 19 and 25-26).

    For two weight groups ``a`` (e.g. x, or the in-plane x-y) and ``b``
    (y, or z): ``W_i = sum_j lambda_ij w_j^a w_{i-j}^b``, and a coordinate of
    group ``a`` is ``X_i = sum_j lambda_ij x_j w_j^a w_{i-j}^b / W_i`` with
    ``lambda_ij = binom(n, j) binom(n, i - j) / binom(2n, i)``; more groups
    apply the same product again. Written with explicit index loops as printed
    in the paper, as an independent route to :func:`gnurbs_to_nurbs`.

    Parameters
    ----------
    control_points : ndarray, shape (n + 1, dim)
    weights : ndarray, shape (n + 1, dim)

    Returns
    -------
    degree : int
    control_points : ndarray, shape (k n + 1, dim)
    weights : ndarray, shape (k n + 1,)
    """
    groups = weight_groups(weights)
    n = control_points.shape[0] - 1
    dim = control_points.shape[-1]
    w = [weights[:, grp[0]] for grp in groups]
    group_of = {d: j for j, grp in enumerate(groups) for d in grp}

    def prod(f: list[float], g: list[float], nf: int, ng: int) -> list[float]:
        out = []
        for i in range(nf + ng + 1):
            s = 0.0
            for j in range(max(0, i - ng), min(nf, i) + 1):
                s += comb(nf, j) * comb(ng, i - j) / comb(nf + ng, i) * f[j] * g[i - j]
            out.append(s)
        return out

    big_w = list(w[0])
    deg = n
    for r in range(1, len(w)):
        big_w = prod(big_w, list(w[r]), deg, n)
        deg += n
    cols = []
    for d in range(dim):
        j = group_of[d]
        num = list(control_points[:, d] * weights[:, d])
        nd = n
        for l_ in range(len(w)):
            if l_ != j:
                num = prod(num, list(w[l_]), nd, n)
                nd += n
        cols.append(np.array(num) / np.array(big_w))
    return deg, np.stack(cols, axis=-1), np.array(big_w)
