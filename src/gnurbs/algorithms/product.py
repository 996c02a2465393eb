"""Products of B-spline functions (Taheri et al. Lemma 1 and Lemma 2).

The product of a degree-``p`` and a degree-``q`` spline on the same domain is
a spline of degree ``p + q``. Following Piegl & Tiller (Sec. 5.6, "the three
step algorithm" of the paper), it is computed by

1. Bezier extraction of both factors on the union of their breakpoints,
2. the product of each pair of Bezier pieces in closed form (Lemma 1, eq. 10-11),
3. recomposition into B-spline form by knot removal, removing each interior
   breakpoint as many times as the continuity of the product allows.

The knot vector of the product follows from the factors' degrees and
continuities: at a breakpoint where ``f`` is ``C^a`` and ``g`` is ``C^b``
(``a = p - m_f``, ``b = q - m_g`` with the multiplicities, ``inf`` when the
breakpoint is not a knot of the factor), the product is ``C^min(a, b)``, so the
breakpoint gets multiplicity ``p + q - min(a, b)``.

All kernels act on coefficient arrays along ``axis`` with arbitrary trailing
axes, so they multiply vector-valued and homogeneous coefficients column by
column, and tensor-product surfaces direction by direction.
"""

from __future__ import annotations

from functools import lru_cache
from math import comb

import numpy as np
from numpy.typing import NDArray

from .._errors import KnotVectorError, OperationError
from ._recompose import remove_exact_sorted

__all__ = [
    "bezier_product_tensor",
    "bezier_product",
    "product_knots",
    "multiply",
    "multiply_tensor",
    "clamp",
]


@lru_cache(maxsize=256)
def _product_tensor(p: int, q: int) -> NDArray[np.float64]:
    lam = np.zeros((p + 1, q + 1, p + q + 1))
    for j in range(p + 1):
        for i in range(q + 1):
            lam[j, i, j + i] = comb(p, j) * comb(q, i) / comb(p + q, j + i)
    lam.setflags(write=False)
    return lam


def bezier_product_tensor(p: int, q: int) -> NDArray[np.float64]:
    """Coefficient tensor of Lemma 1 (eq. 11).

    Parameters
    ----------
    p, q : int
        Degrees of the two factors.

    Returns
    -------
    ndarray, shape (p + 1, q + 1, p + q + 1)
        ``lam[j, i, k] = binom(p, j) binom(q, i) / binom(p + q, k)`` when
        ``i + j = k``, else 0, so ``h_k = sum_{j,i} lam[j, i, k] f_j g_i``.

    >>> bezier_product_tensor(1, 1)[:, :, 1].tolist()
    [[0.0, 0.5], [0.5, 0.0]]
    """
    return _product_tensor(int(p), int(q))


def bezier_product(f: NDArray, g: NDArray, *, axis: int = 0) -> NDArray[np.float64]:
    """Bezier coefficients of the product of two Bezier functions (Lemma 1, eq. 10-11).

    Parameters
    ----------
    f : ndarray, shape (..., p + 1, ...)
        Bezier coefficients along ``axis``.
    g : ndarray, shape (..., q + 1, ...)
        Bezier coefficients along ``axis``; the other axes broadcast with ``f``'s.

    Returns
    -------
    ndarray, shape (..., p + q + 1, ...)

    >>> bezier_product(np.array([1.0, 2.0]), np.array([3.0, 5.0])).tolist()
    [3.0, 5.5, 10.0]
    """
    f = np.moveaxis(np.asarray(f, dtype=np.float64), axis, -1)
    g = np.moveaxis(np.asarray(g, dtype=np.float64), axis, -1)
    lam = _product_tensor(f.shape[-1] - 1, g.shape[-1] - 1)
    h = np.einsum("...j,...i,jik->...k", f, g, lam)
    return np.moveaxis(h, -1, axis)


def _multiplicities(
    p: int, knots_f: NDArray, q: int, knots_g: NDArray
) -> tuple[float, float, NDArray[np.float64], NDArray[np.int64]]:
    """Domain, interior breakpoints of either factor and their multiplicity in the product."""
    a, b = float(knots_f[p]), float(knots_f[knots_f.size - p - 1])
    vf, mf = np.unique(knots_f, return_counts=True)
    vg, mg = np.unique(knots_g, return_counts=True)
    brk = np.union1d(vf, vg)
    inner = brk[(brk > a) & (brk < b)]

    def continuity(v: NDArray, m: NDArray, deg: int) -> NDArray[np.float64]:
        i = np.clip(np.searchsorted(v, inner), 0, v.size - 1)
        hit = v[i] == inner
        return np.where(hit, deg - m[i], np.inf).astype(np.float64)

    c = np.minimum(continuity(vf, mf, p), continuity(vg, mg, q))
    r = p + q
    mult = np.where(np.isfinite(c), np.minimum(r - np.where(np.isfinite(c), c, 0), r + 1), 0)
    return a, b, inner, mult.astype(np.int64)


def product_knots(p: int, knots_f: NDArray, q: int, knots_g: NDArray) -> NDArray[np.float64]:
    """Knot vector of the product of two clamped splines on the same domain.

    Each interior breakpoint of either factor gets multiplicity
    ``p + q - min(C_f, C_g)`` (continuities as in the module docstring); the
    ends get ``p + q + 1``.

    Parameters
    ----------
    p : int
    knots_f : ndarray
    q : int
    knots_g : ndarray

    Returns
    -------
    ndarray

    >>> product_knots(2, np.array([0, 0, 0, .5, 1, 1, 1.]), 2,
    ...               np.array([0, 0, 0, .5, 1, 1, 1.])).tolist()
    [0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0, 1.0]
    """
    a, b, inner, mult = _multiplicities(p, knots_f, q, knots_g)
    r = p + q
    return np.concatenate([np.full(r + 1, a), np.repeat(inner, mult), np.full(r + 1, b)])


def clamp(
    degree: int, knots: NDArray, h: NDArray, *, axis: int = 0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Clamped knot vector and coefficients of the same spline on its domain.

    Unclamped and periodic splines are clamped by inserting the domain ends
    ``a, b`` until they have multiplicity ``degree`` (P&T A5.1): with ``a`` at
    knot indices ``s..s+p-1`` and ``b`` at ``t..t+p-1`` the curve on ``[a, b]``
    has coefficients ``s-1 .. t-1`` and knots ``[a]*(p+1) + knots[s+p:t] + [b]*(p+1)``.

    Parameters
    ----------
    degree : int
    knots : ndarray
    h : ndarray
        Coefficients, the direction on ``axis``.
    axis : int

    Returns
    -------
    knots : ndarray, shape (n_new + degree + 1,)
    h : ndarray

    Returns
    -------
    knots : ndarray
        Clamped.
    h : ndarray
    """
    from . import insertion

    p = degree
    n = knots.size - p - 1
    a, b = float(knots[p]), float(knots[n])
    k, c = np.asarray(knots, dtype=np.float64), np.asarray(h, dtype=np.float64)
    if p == 0:
        return k, c
    for end in (a, b):
        mult = int(np.count_nonzero(k == end))
        if mult < p:
            k, c = insertion.insert_knot(p, k, c, end, p - mult, axis=axis)
    s = int(np.searchsorted(k, a, side="right")) - p
    t = int(np.searchsorted(k, b, side="left"))
    kk = np.concatenate([np.full(p + 1, a), k[s + p : t], np.full(p + 1, b)])
    cc = np.take(c, np.arange(s - 1, t), axis=axis)
    if cc.shape[axis] != kk.size - p - 1:
        raise KnotVectorError("clamp: internal size mismatch (please report)")
    return kk, cc


def _is_clamped(knots: NDArray, degree: int) -> bool:
    p = degree
    return bool(np.all(knots[: p + 1] == knots[0]) and np.all(knots[-p - 1 :] == knots[-1]))


def _bezier_blocks(deg: int, kn: NDArray, c: NDArray, inner: NDArray, axis: int) -> NDArray:
    """Bezier pieces on the breakpoints ``inner`` along ``axis`` (step 1 of Lemma 2).

    Every breakpoint is raised to multiplicity ``deg`` by one refinement (P&T A5.4);
    piece ``e`` then has the coefficients ``span_e - deg .. span_e`` where ``span_e``
    is the last index of its left breakpoint. The axis becomes two axes
    ``(n_pieces, deg + 1)``, moved to the front.
    """
    from . import insertion

    vals, mults = np.unique(kn, return_counts=True)
    i = np.clip(np.searchsorted(vals, inner), 0, max(vals.size - 1, 0))
    have = np.where(vals[i] == inner, mults[i], 0)
    add = np.repeat(inner, np.maximum(deg - have, 0))
    if add.size:
        kn, c = insertion.refine(deg, kn, c, add, axis=axis)
    n = kn.size - deg - 1
    idx = np.arange(deg, n)
    spans = idx[kn[idx] < kn[idx + 1]]
    take = spans[:, None] - deg + np.arange(deg + 1)[None, :]
    blocks = np.take(c, take, axis=axis)  # axis -> (n_pieces, deg + 1)
    return np.moveaxis(blocks, (axis, axis + 1), (0, 1))


def _bezier_products(
    fb: NDArray, gb: NDArray, degrees_f: tuple[int, ...], degrees_g: tuple[int, ...]
) -> NDArray[np.float64]:
    """Lemma 1 on every (tensor-product) Bezier piece at once.

    ``fb`` has axes ``(pieces_1, p_1 + 1, ..., pieces_d, p_d + 1, rest...)``; the
    sum of eq. 11 runs over the degrees (never over pieces or points): one
    broadcast multiply-add per pair of Bernstein indices in every direction.
    """
    import itertools

    nd = len(degrees_f)
    shape = list(np.broadcast_shapes(fb.shape[2 * nd :], gb.shape[2 * nd :]))
    out_shape = []
    for ax in range(nd):
        out_shape += [fb.shape[2 * ax], degrees_f[ax] + degrees_g[ax] + 1]
    hb = np.zeros(tuple(out_shape) + tuple(shape))
    lams = [_product_tensor(degrees_f[ax], degrees_g[ax]) for ax in range(nd)]
    ranges = [
        list(itertools.product(range(degrees_f[ax] + 1), range(degrees_g[ax] + 1)))
        for ax in range(nd)
    ]
    for combo in itertools.product(*ranges):
        coef = 1.0
        fi: list = []
        gi: list = []
        hi: list = []
        for ax, (j, i) in enumerate(combo):
            coef *= lams[ax][j, i, j + i]
            fi += [slice(None), j]
            gi += [slice(None), i]
            hi += [slice(None), j + i]
        hb[tuple(hi)] += coef * (fb[tuple(fi)] * gb[tuple(gi)])
    return hb


def _clamped_factors(
    degrees_f: tuple[int, ...],
    kf: list[NDArray[np.float64]],
    f: NDArray[np.float64],
    degrees_g: tuple[int, ...],
    kg: list[NDArray[np.float64]],
    g: NDArray[np.float64],
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Check that the factors share their domains; clamp unclamped directions (A5.1), in place
    on the knot lists. Returns the (possibly) new coefficients ``f``, ``g``."""
    for ax in range(len(degrees_f)):
        p, q = degrees_f[ax], degrees_g[ax]
        dom_f = (kf[ax][p], kf[ax][kf[ax].size - p - 1])
        dom_g = (kg[ax][q], kg[ax][kg[ax].size - q - 1])
        if dom_f != dom_g:
            raise OperationError(
                f"factors must share their domain to be multiplied (direction {ax}): "
                f"{tuple(map(float, dom_f))} != {tuple(map(float, dom_g))}"
            )
        if not _is_clamped(kf[ax], p):
            kf[ax], f = clamp(p, kf[ax], f, axis=ax)
        if not _is_clamped(kg[ax], q):
            kg[ax], g = clamp(q, kg[ax], g, axis=ax)
    return f, g


def _bezier_pieces(
    degrees: tuple[int, ...],
    knots: list[NDArray[np.float64]],
    c: NDArray[np.float64],
    inners: list[NDArray[np.float64]],
) -> NDArray[np.float64]:
    """Step 1: Bezier extraction on the union breakpoints ``inners``, direction by direction.

    Afterwards axes ``2 ax, 2 ax + 1`` are (pieces, local) of direction ``ax``.
    """
    for ax in range(len(degrees)):
        dst = (2 * ax, 2 * ax + 1)
        c = np.moveaxis(_bezier_blocks(degrees[ax], knots[ax], c, inners[ax], 2 * ax), (0, 1), dst)
    return c


def _reassemble(
    p: int,
    kf: NDArray[np.float64],
    q: int,
    kg: NDArray[np.float64],
    h: NDArray[np.float64],
    ax: int,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Step 3 in direction ``ax``: join the product's Bezier pieces (axes ``ax, ax + 1``) and
    remove knots exactly down to the product's multiplicities (Lemma 2)."""
    r = p + q
    a, b = float(kf[p]), float(kf[kf.size - p - 1])
    _, _, inner, m_target = _multiplicities(p, kf, q, kg)
    pieces = np.moveaxis(h, (ax, ax + 1), (0, 1))  # (n_pieces, r + 1, rest...)
    n_pieces = len(pieces)
    # C0 (or smoother) joins share the first coefficient of the next piece
    disc = m_target >= r + 1
    keep = np.ones((n_pieces, r + 1), dtype=bool)
    keep[1:, 0] = disc
    kh = np.concatenate(
        [np.full(r + 1, a), np.repeat(inner, np.where(disc, r + 1, r)), np.full(r + 1, b)]
    )
    sel = m_target < r
    cols = pieces.reshape((n_pieces * (r + 1),) + pieces.shape[2:])[keep.reshape(-1)]
    shape_rest = cols.shape[1:]
    kh, cols2 = remove_exact_sorted(
        r, kh, cols.reshape(cols.shape[0], -1), inner[sel], r - m_target[sel]
    )
    return kh, np.moveaxis(cols2.reshape((cols2.shape[0],) + shape_rest), 0, ax)


def multiply_tensor(
    degrees_f: tuple[int, ...],
    knots_f: tuple[NDArray, ...],
    f: NDArray,
    degrees_g: tuple[int, ...],
    knots_g: tuple[NDArray, ...],
    g: NDArray,
) -> tuple[tuple[NDArray[np.float64], ...], NDArray[np.float64]]:
    """Product of (tensor-product) splines, direction by direction (Lemma 2).

    Three steps: Bezier extraction of both factors on the union of their
    breakpoints (Piegl & Tiller A5.6), products of Bezier pieces (eq. 10-11,
    separable in each direction), and exact knot removal down to the
    product's multiplicities (A5.8).

    Parameters
    ----------
    degrees_f, degrees_g : tuple of int, length d
        Degrees per parametric direction (d = 1 curve, d = 2 surface).
    knots_f, knots_g : tuple of ndarray, length d
    f : ndarray, shape (n_1, ..., n_d, ...)
        Coefficients, parametric axes first; trailing axes (columns) broadcast
        with ``g``'s.
    g : ndarray, shape (m_1, ..., m_d, ...)

    Returns
    -------
    knots : tuple of ndarray, length d
    h : ndarray, shape (k_1, ..., k_d, ...)
    """
    nd = len(degrees_f)
    kf = [np.asarray(k, dtype=np.float64) for k in knots_f]
    kg = [np.asarray(k, dtype=np.float64) for k in knots_g]
    f, g = _clamped_factors(
        degrees_f,
        kf,
        np.asarray(f, dtype=np.float64),
        degrees_g,
        kg,
        np.asarray(g, dtype=np.float64),
    )
    inners = []
    for ax in range(nd):
        p = degrees_f[ax]
        a, b = kf[ax][p], kf[ax][kf[ax].size - p - 1]
        brk = np.union1d(kf[ax], kg[ax])
        inners.append(brk[(brk > a) & (brk < b)])
    fb = _bezier_pieces(degrees_f, kf, f, inners)
    gb = _bezier_pieces(degrees_g, kg, g, inners)
    h = _bezier_products(fb, gb, degrees_f, degrees_g)
    knots_h = []
    for ax in range(nd):
        kh, h = _reassemble(degrees_f[ax], kf[ax], degrees_g[ax], kg[ax], h, ax)
        knots_h.append(kh)
    return tuple(knots_h), h


def multiply(
    p: int,
    knots_f: NDArray,
    f: NDArray,
    q: int,
    knots_g: NDArray,
    g: NDArray,
    *,
    axis: int = 0,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Coefficients of the product spline ``f * g`` (Lemma 2, three-step algorithm).

    Parameters
    ----------
    p, q : int
        Degrees of the factors.
    knots_f : ndarray, shape (n_f + p + 1,)
    f : ndarray, shape (..., n_f, ...)
        Coefficients of ``f`` along ``axis``.
    knots_g : ndarray, shape (n_g + q + 1,)
    g : ndarray, shape (..., n_g, ...)
        Coefficients of ``g`` along ``axis``; other axes broadcast with ``f``'s.

    Returns
    -------
    knots : ndarray, shape (n_h + p + q + 1,)
        From :func:`product_knots`.
    h : ndarray, shape (..., n_h, ...)

    >>> k, h = multiply(1, np.array([0, 0, 1, 1.]), np.array([1.0, 2.0]),
    ...                 1, np.array([0, 0, 1, 1.]), np.array([3.0, 5.0]))
    >>> k.tolist(), h.tolist()
    ([0.0, 0.0, 0.0, 1.0, 1.0, 1.0], [3.0, 5.5, 10.0])
    """
    f = np.moveaxis(np.asarray(f, dtype=np.float64), axis, 0)
    g = np.moveaxis(np.asarray(g, dtype=np.float64), axis, 0)
    (kh,), h = multiply_tensor((p,), (knots_f,), f, (q,), (knots_g,), g)
    return kh, np.moveaxis(h, 0, axis)
