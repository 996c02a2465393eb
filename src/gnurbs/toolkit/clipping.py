"""Bezier clipping of the stationary points of the distance to a curve (Sederberg & Nishita 1990).

For a query point ``Q`` and one Bezier element of a curve, the stationary
points of ``|C(s) - Q|^2`` on the element are the roots of the scalar
function ``g(s) = (C(s) - Q) . C'(s)`` times a positive factor, a polynomial
in Bernstein form on the element's parameter ``s in [0, 1]``:

* B-spline element ``C = A``: ``g = sum_j (A_j - Q_j) A_j'``, degree ``2p - 1``;
* NURBS element ``C = A / W``: ``g W^3 = sum_j (A_j - Q_j W)(A_j' W - A_j W')``,
  degree ``3p - 1`` (the leading terms of ``A' W - A W'`` cancel; the
  representation is kept at ``2p - 1`` for it, not reduced);
* GNURBS: the element of the exact equivalent NURBS (:meth:`Curve.to_nurbs`,
  the common denominator of the coordinates' weight functions).

Products and derivatives are exact Bernstein-basis operations (Farouki &
Rajan 1988). Every root of ``g`` on an interval lies where the convex hull of
the control polygon ``(i / N, g_i)`` meets the axis (the convex-hull
property), so the interval is *clipped* to that range and ``g`` re-expressed
on it by de Casteljau subdivision; an interval that the clip shortens by less
than 20 % is halved instead (Sederberg & Nishita's rule for multiple roots);
an interval whose hull does not meet the axis holds no stationary point and
is dropped. The intervals left after the rounds (narrower than
``WIDTH``, or at the split limit ``MAX_SPLITS``: a ``g`` that vanishes
identically, as at the centre of a circle) hold every stationary point; the
projection starts one safeguarded Newton descent in each.

Everything is vectorized over the (query, element) pairs: one array per round.
"""

from __future__ import annotations

from math import comb
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["distance_derivative", "clip_roots", "bernstein_multiply", "bernstein_subdivide"]

#: an interval narrower than this (in the element's parameter in [0, 1]) is done
WIDTH = 1e-10
#: halvings of one interval at most (a vanishing ``g``: 2**MAX_SPLITS pieces)
MAX_SPLITS = 6
#: clipping rounds at most
MAX_ROUNDS = 60
#: the hull's axis range is widened by this much (the hull's rounding)
PAD = 1e-12


def _binomials(n: int) -> NDArray[np.float64]:
    return np.array([comb(n, i) for i in range(n + 1)], dtype=np.float64)


def bernstein_multiply(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Product of Bernstein polynomials on the same interval (Farouki & Rajan 1988, eq. 3).

    Parameters
    ----------
    a : ndarray, shape (..., m + 1)
    b : ndarray, shape (..., n + 1)
        Coefficients (broadcast over the leading axes).

    Returns
    -------
    ndarray, shape (..., m + n + 1)
        ``c_k = sum_{i + l = k} C(m, i) C(n, l) / C(m + n, k) a_i b_l``.

    >>> bernstein_multiply(np.array([0.0, 1.0]), np.array([0.0, 1.0])).tolist()  # s * s
    [0.0, 0.0, 1.0]
    """
    m, n = a.shape[-1] - 1, b.shape[-1] - 1
    sa, sb = a * _binomials(m), b * _binomials(n)
    shape = np.broadcast_shapes(a.shape[:-1], b.shape[:-1]) + (m + n + 1,)
    out = np.zeros(shape)
    for i in range(m + 1):  # a loop over the degree
        out[..., i : i + n + 1] += sa[..., i : i + 1] * sb
    return out / _binomials(m + n)


def _derivative(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """Bernstein coefficients of ``d/ds`` (degree one lower)."""
    return (a.shape[-1] - 1) * (a[..., 1:] - a[..., :-1])


def distance_derivative(hull: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
    """Bernstein coefficients of ``g`` (module docstring) for element hulls and queries.

    Parameters
    ----------
    hull : ndarray, shape (K, p + 1, dim) or (K, p + 1, dim + 1)
        Bezier control points (B-spline) or homogeneous ``[w P, w]`` (NURBS).
    q : ndarray, shape (K, dim)

    Returns
    -------
    ndarray, shape (K, 2p) or (K, 3p)
        ``g`` on ``s in [0, 1]``, up to a positive factor.
    """
    dim = q.shape[1]
    a = np.moveaxis(hull[..., :dim], -1, 1)  # (K, dim, p + 1)
    if hull.shape[-1] == dim:
        return bernstein_multiply(a - q[..., None], _derivative(a)).sum(axis=1)
    w = hull[:, None, :, dim]  # (K, 1, p + 1)
    e = bernstein_multiply(_derivative(a), w) - bernstein_multiply(a, _derivative(w))
    return bernstein_multiply(a - q[..., None] * w, e).sum(axis=1)


def bernstein_subdivide(
    c: NDArray[np.float64], lo: NDArray[np.float64], hi: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Coefficients on ``[lo, hi]`` of polynomials given on ``[0, 1]`` (two de Casteljau steps).

    Parameters
    ----------
    c : ndarray, shape (K, N + 1)
    lo, hi : ndarray, shape (K,)
        ``0 <= lo < hi <= 1``.

    Returns
    -------
    ndarray, shape (K, N + 1)

    >>> bernstein_subdivide(np.array([[0.0, 1.0]]), np.array([0.25]), np.array([0.5])).tolist()
    [[0.25, 0.5]]
    """
    right = _casteljau(c, lo, keep="right")
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(lo < 1.0, (hi - lo) / (1.0 - lo), 1.0)
    return _casteljau(right, np.clip(t, 0.0, 1.0), keep="left")


def _casteljau(c: NDArray[np.float64], t: NDArray[np.float64], *, keep: str) -> NDArray[np.float64]:
    n = c.shape[-1] - 1
    w, tt = c.copy(), t[:, None]
    side = [w[:, 0] if keep == "left" else w[:, -1]]
    for _ in range(n):  # a loop over the degree
        w = (1.0 - tt) * w[:, :-1] + tt * w[:, 1:]
        side.append(w[:, 0] if keep == "left" else w[:, -1])
    return np.stack(side if keep == "left" else side[::-1], axis=1)


def _hull_range(g: NDArray[np.float64]) -> tuple[Any, Any, Any]:
    """Where the convex hull of ``(i / N, g_i)`` meets ``g = 0``: ``(lo, hi, meets)``.

    The hull meets the axis in the convex hull of the crossings of all the
    segments between control points of opposite sign (or zero), so ``lo``,
    ``hi`` are the smallest and largest such crossing.
    """
    n = g.shape[1] - 1
    i, j = np.triu_indices(n + 1, k=1)
    ti, tj = i / n, j / n
    gi, gj = g[:, i], g[:, j]
    cross = gi * gj <= 0
    den = gi - gj
    both = (gi == 0) & (gj == 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(den != 0, ti + (tj - ti) * gi / np.where(den != 0, den, 1.0), ti)
    t_lo = np.where(cross, np.where(both, ti, t), np.inf).min(axis=1)
    t_hi = np.where(cross, np.where(both, tj, t), -np.inf).max(axis=1)
    meets = np.isfinite(t_lo)
    lo = np.clip(t_lo - PAD, 0.0, 1.0)
    hi = np.clip(t_hi + PAD, 0.0, 1.0)
    return np.where(meets, lo, 0.0), np.where(meets, hi, 1.0), meets


def clip_roots(g: NDArray[np.float64]) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """Intervals of ``[0, 1]`` that hold every root of each Bernstein polynomial (clipping).

    Parameters
    ----------
    g : ndarray, shape (K, N + 1)

    Returns
    -------
    owner : ndarray of int, shape (L,)
        The polynomial of each interval.
    box : ndarray, shape (L, 2)
        ``[a, b]`` in ``[0, 1]``, narrower than ``WIDTH`` unless the split
        limit was reached.

    >>> owner, box = clip_roots(np.array([[-1.0, -1.0, 2.0]]))  # (3 s^2 - 1) ... one root
    >>> owner.tolist(), bool(abs(box[0, 0] - 1 / np.sqrt(3)) < 1e-9)
    ([0], True)
    """
    k = g.shape[0]
    owner: Any = np.arange(k)
    box: Any = np.tile([0.0, 1.0], (k, 1))
    splits: Any = np.zeros(k, dtype=np.int64)
    done_o: list[Any] = []
    done_b: list[Any] = []
    scale = np.abs(g).max(axis=1, keepdims=True)
    cur: Any = g / np.where(scale > 0, scale, 1.0)
    for _ in range(MAX_ROUNDS):
        if owner.size == 0:
            break
        lo, hi, meets = _hull_range(cur)
        owner, box, splits, cur = owner[meets], box[meets], splits[meets], cur[meets]
        lo, hi = lo[meets], hi[meets]
        width = box[:, 1] - box[:, 0]
        new = np.stack([box[:, 0] + lo * width, box[:, 0] + hi * width], axis=1)
        cur = bernstein_subdivide(cur, lo, hi)
        finished = (new[:, 1] - new[:, 0] <= WIDTH) | ((hi - lo > 0.8) & (splits >= MAX_SPLITS))
        done_o.append(owner[finished])
        done_b.append(new[finished])
        halve = ~finished & (hi - lo > 0.8)
        keep = ~finished & ~halve
        half = 0.5 * (new[halve, 0] + new[halve, 1])
        zeros, ones, mids = np.zeros(half.size), np.ones(half.size), np.full(half.size, 0.5)
        g_h = cur[halve]
        owner = np.concatenate([owner[keep], owner[halve], owner[halve]])
        box = np.concatenate(
            [new[keep], np.c_[new[halve, 0], half], np.c_[half, new[halve, 1]]], axis=0
        )
        splits = np.concatenate([splits[keep], splits[halve] + 1, splits[halve] + 1])
        cur = np.concatenate(
            [cur[keep], bernstein_subdivide(g_h, zeros, mids), bernstein_subdivide(g_h, mids, ones)]
        )
        # rescale: the coefficients shrink with the interval near a root
        s = np.abs(cur).max(axis=1, keepdims=True)
        cur = cur / np.where(s > 0, s, 1.0)
    done_o.append(owner)
    done_b.append(box)
    return np.concatenate(done_o), np.concatenate(done_b).reshape(-1, 2)
