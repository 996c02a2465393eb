"""Global closest points on curves and surfaces (B-spline, NURBS, GNURBS).

The geometry is split into its Bezier elements (Piegl & Tiller A5.6, one
per non-empty knot span). Every element lies in the axis-aligned box of its
Cartesian Bezier control points: each coordinate of a NURBS *or GNURBS*
element is a convex combination of that coordinate of its control points
(positive weights; for a GNURBS the weights differ per coordinate, so the
convex hull fails, Taheri et al. Fig. 1, but the box holds). The search, vectorized over
the query points:

1. dense samples of every element in a k-d tree give each query its nearest
   sample, and a Newton descent from it (safeguarded: the step is clipped
   to the element's parameter box, an active set keeps a parameter on a
   bound where the gradient points outwards, and a step that does not reduce
   the distance is halved) gives an upper bound ``d1`` of the distance;
2. every element whose box is closer than ``d1`` is a candidate (the box
   bound is exact: an element outside the ball cannot hold a closer point).
   *Curves*: Bezier clipping (Sederberg & Nishita 1990,
   :mod:`gnurbs.toolkit.clipping`) of the distance derivative
   ``(C - Q) . C'`` in Bernstein form on each candidate element gives
   intervals that hold every stationary point; a Newton descent confined to
   each interval, and the two element ends, give the candidates, and the
   smallest wins: the global minimum is never missed (up to rounding).
   *Surfaces* (hull-based pruning, not clipping): each candidate is halved
   by de Casteljau (on the homogeneous control points) ``_DEPTH`` times per
   parameter (16 patches), every piece whose control-point box is farther
   than the best distance so far is dropped (the bound falls with the
   pieces' corner points, which lie on the surface), and a Newton descent
   confined to each surviving piece starts at its centre; the smallest
   result wins. A second pass halves the candidates ``_REFINE`` more times,
   pruned by the minima of the first pass (few pieces survive), and descends
   again from each survivor. Every point closer than the best distance lies
   in a surviving piece, so the global minimum is missed only if its piece of
   the second pass (1/8 of an element per direction) holds a second local
   minimum of the distance and the descent from the centre ends there.

Minima on an element edge, and on the boundary of the geometry (where the
interior has no perpendicular foot), are reached by the active set.
Inversion (:func:`invert_curve`, :func:`invert_surface`) is projection of
points known to lie on the geometry, with a check of the distance.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import ParameterError, ShapeError
from .._guards import (
    MAX_GRID_POINTS,
    MAX_ITERATIONS,
    bounded_int,
    expect_type,
    finite_scalar,
    real_array,
)
from ..algorithms import bezier
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = [
    "project_curve",
    "project_surface",
    "invert_curve",
    "invert_surface",
    "refine_curve_parameters",
    "refine_surface_parameters",
]

_CHUNK = 1 << 15
#: de Casteljau halvings of a candidate element per parameter direction (surfaces; curves clip)
_DEPTH = {1: 4, 2: 2}
#: extra halvings of the second surface pass, pruned by the first pass's minima
_REFINE = 1


def _cartesian(h: NDArray[np.float64], dim: int) -> NDArray[np.float64]:
    return h if h.shape[-1] == dim else h[..., :dim] / h[..., dim:]


def _queries(points: ArrayLike, dim: int) -> NDArray[np.float64]:
    q = real_array(points, "points", finite=False)
    if q.ndim == 1 and q.size == dim:
        q = q[None]
    if q.ndim != 2 or q.shape[1] != dim or q.shape[0] == 0:
        raise ShapeError(
            f"points must have shape (m, {dim}), m >= 1, for this geometry: got {q.shape}"
        )
    if not np.all(np.isfinite(q)):
        raise ShapeError("points must be finite (no NaN or infinity)")
    return q


@dataclass(frozen=True)
class _Elements:
    lo: NDArray[np.float64]  # (E, dim) box of each element
    hi: NDArray[np.float64]
    pbox: NDArray[np.float64]  # (E, 2 * n_params): parameter box [a0, b0(, a1, b1)]
    samples: NDArray[np.float64]  # (E, S, dim)
    params: NDArray[np.float64]  # (E, S, n_params)
    hull: NDArray[np.float64]  # (E, p + 1[, r + 1], dim + k) homogeneous Bezier control points
    dim: int
    clip: NDArray[np.float64] | None = None  # curves: (E, P + 1, dim[ + 1]) for Bezier clipping


def _box_d2(q: NDArray[np.float64], lo: NDArray[np.float64], hi: NDArray[np.float64]) -> Any:
    gap = np.maximum(np.maximum(lo - q, q - hi), 0.0)
    return np.sum(gap * gap, axis=-1)


def _left_of(b: NDArray[np.float64], end: float) -> NDArray[np.float64]:
    """Upper parameter bounds of the elements, one ulp inside where another element follows.

    The evaluator takes the span to the right at a knot, so an element's own
    (one-sided) derivatives at its right end need the parameter just below it.
    """
    return np.where(b < end, np.nextafter(b, -np.inf), b)


def _work(n_samples: Any, max_iter: Any, n_elements: int, n_par: int) -> tuple[int | None, int]:
    """``n_samples`` and ``max_iter`` checked before any allocation: the start samples of all
    elements (``n_elements * n_samples**n_par``) within ``MAX_GRID_POINTS``, ``max_iter`` within
    ``MAX_ITERATIONS`` (docs/limits.md)."""
    iters = bounded_int(
        max_iter, "max_iter", low=1, high=MAX_ITERATIONS, limit_name="MAX_ITERATIONS"
    )
    if n_samples is None:
        return None, iters
    n = bounded_int(
        n_samples, "n_samples", low=2, high=MAX_GRID_POINTS, limit_name="MAX_GRID_POINTS"
    )
    if n_elements * n**n_par > MAX_GRID_POINTS:
        raise ParameterError(
            f"n_samples={n} gives {n_elements} * {n}**{n_par} start samples, over MAX_GRID_POINTS "
            f"= {MAX_GRID_POINTS} (docs/limits.md)"
        )
    return n, iters


def _curve_elements(curve: Curve, n_samples: int) -> _Elements:
    p, dim = curve.degree, curve.dim
    segs = bezier.decompose(p, np.asarray(curve.knots), np.asarray(curve.homogeneous))
    cart = np.stack([_cartesian(h, dim) for _, h in segs])
    a = np.array([k[p] for k, _ in segs])
    b = _left_of(np.array([k[p + 1] for k, _ in segs]), curve.domain[1])
    s = np.linspace(0.0, 1.0, n_samples)
    t = a[:, None] + (b - a)[:, None] * s[None, :]
    t[:, -1] = b
    x = np.asarray(curve.evaluate(t.reshape(-1))).reshape(t.shape + (dim,))
    hull = np.stack([h for _, h in segs])
    clip = hull
    if curve.is_gnurbs:  # clipping on the exact equivalent NURBS (same breakpoints)
        nc = curve.to_nurbs()
        hn = np.asarray(nc.homogeneous)
        clip = np.stack([h for _, h in bezier.decompose(nc.degree, np.asarray(nc.knots), hn)])
    box = np.c_[a, b]
    return _Elements(cart.min(axis=1), cart.max(axis=1), box, x, t[..., None], hull, dim, clip)


def _surface_elements(surface: Surface, n_samples: int) -> _Elements:
    (p, r), (ku, kv), dim = surface.degrees, surface.knots, surface.dim
    h = np.asarray(surface.homogeneous)
    lo, hi, boxes, hulls = [], [], [], []
    for k_u, h_u in bezier.decompose(p, np.asarray(ku), h, axis=0):
        for k_v, h_uv in bezier.decompose(r, np.asarray(kv), h_u, axis=1):
            c = _cartesian(h_uv, dim).reshape(-1, dim)
            lo.append(c.min(axis=0))
            hi.append(c.max(axis=0))
            boxes.append((k_u[p], k_u[p + 1], k_v[r], k_v[r + 1]))
            hulls.append(h_uv)
    pb = np.array(boxes)
    (_, u_end), (_, v_end) = surface.domain
    pb[:, 1], pb[:, 3] = _left_of(pb[:, 1], u_end), _left_of(pb[:, 3], v_end)
    s = np.linspace(0.0, 1.0, n_samples)
    bu, bv = np.unique(pb[:, :2], axis=0), np.unique(pb[:, 2:], axis=0)
    tu = (bu[:, :1] + (bu[:, 1:] - bu[:, :1]) * s).reshape(-1)
    tv = (bv[:, :1] + (bv[:, 1:] - bv[:, :1]) * s).reshape(-1)
    g = surface.evaluate_grid(tu, tv).reshape(bu.shape[0], n_samples, bv.shape[0], n_samples, dim)
    x = np.swapaxes(g, 1, 2).reshape(-1, n_samples * n_samples, dim)
    uu, vv = np.meshgrid(s, s, indexing="ij")
    pu = pb[:, :1] + (pb[:, 1:2] - pb[:, :1]) * uu.reshape(1, -1)
    pv = pb[:, 2:3] + (pb[:, 3:4] - pb[:, 2:3]) * vv.reshape(1, -1)
    params = np.stack([pu, pv], axis=-1)
    return _Elements(np.array(lo), np.array(hi), pb, x, params, np.stack(hulls), dim)


def _curve_step(curve: Curve, q: Any, t: Any) -> tuple[Any, Any, Any]:
    """Distance squared, Newton step and point at ``t`` (Gauss-Newton where not convex)."""
    d = curve.derivatives(t, 2)
    r = d[0] - q
    g = np.sum(r * d[1], axis=1)
    gn = np.sum(d[1] * d[1], axis=1)
    h = gn + np.sum(r * d[2], axis=1)
    h = np.where(h > 0, h, gn)
    with np.errstate(divide="ignore", invalid="ignore"):
        step = np.where(h > 0, -g / h, 0.0)
    return np.sum(r * r, axis=1), step, d[0]


def _surface_step(surface: Surface, q: Any, x: Any, box: Any) -> tuple[Any, Any, Any]:
    """Distance squared, projected Newton step (active set on the box) and point at ``x``."""
    d = surface.derivatives(x[:, 0], x[:, 1], 2)
    r = d[0, 0] - q
    su, sv = d[1, 0], d[0, 1]
    gu, gv = np.sum(r * su, axis=1), np.sum(r * sv, axis=1)
    a0, b0, c0 = np.sum(su * su, 1), np.sum(su * sv, 1), np.sum(sv * sv, 1)
    a = a0 + np.sum(r * d[2, 0], 1)
    b = b0 + np.sum(r * d[1, 1], 1)
    c = c0 + np.sum(r * d[0, 2], 1)
    fix_u = ((x[:, 0] <= box[:, 0]) & (gu > 0)) | ((x[:, 0] >= box[:, 1]) & (gu < 0))
    fix_v = ((x[:, 1] <= box[:, 2]) & (gv > 0)) | ((x[:, 1] >= box[:, 3]) & (gv < 0))
    # Newton where the (reduced) Hessian is positive definite, Gauss-Newton elsewhere
    convex = (a > 0) & (a * c - b * b > 0)
    a1 = np.where(convex | (fix_v & (a > 0)), a, a0)
    c1 = np.where(convex | (fix_u & (c > 0)), c, c0)
    b1 = np.where(convex, b, b0)
    mu = 1e-14 * (a1 + c1) + 1e-300
    a1, c1 = a1 + mu, c1 + mu
    det = a1 * c1 - b1 * b1
    du = np.where(fix_v, -gu / a1, -(c1 * gu - b1 * gv) / det)
    dv = np.where(fix_u, -gv / c1, -(a1 * gv - b1 * gu) / det)
    du, dv = np.where(fix_u, 0.0, du), np.where(fix_v, 0.0, dv)
    step = np.stack([du, dv], axis=1)
    return np.sum(r * r, axis=1), np.nan_to_num(step, nan=0.0, posinf=0.0, neginf=0.0), d[0, 0]


def _descend(step_fn: Any, q: Any, x: Any, box: Any, max_iter: int) -> tuple[Any, Any, Any]:
    """Safeguarded Newton descent from ``x`` (shape (P, n)) inside ``box`` (shape (P, 2n))."""
    lo, hi = box[:, 0::2], box[:, 1::2]
    x = np.clip(np.array(x, dtype=np.float64), lo, hi)
    f, step, pt = step_fn(q, x, box)
    scale = np.ones(x.shape[0])
    act = np.arange(x.shape[0])
    tiny = 4 * np.finfo(np.float64).eps * np.maximum(np.abs(hi - lo), 1.0)
    # a refused step this small is rounding at the minimum (Newton is quadratic): stop there
    small = 1e-9 * np.max(hi - lo, axis=1)
    for _ in range(max_iter):
        trial = np.clip(x[act] + scale[act, None] * step[act], lo[act], hi[act])
        moved = np.any(np.abs(trial - x[act]) > tiny[act], axis=1) & (f[act] > 0)
        act, trial = act[moved], trial[moved]
        if act.size == 0:
            break
        f1, s1, p1 = step_fn(q[act], trial, box[act])
        ok = f1 <= f[act]
        good = act[ok]
        x[good], f[good], step[good], pt[good] = trial[ok], f1[ok], s1[ok], p1[ok]
        scale[good] = 1.0
        scale[act[~ok]] *= 0.25
        short = np.max(np.abs(trial - x[act]), axis=1) <= small[act]
        act = act[ok | ((scale[act] > 1e-6) & ~short)]
    return x, f, pt


def _best_per_query(n: int, qi: NDArray[np.int64], f: Any, x: Any, pt: Any) -> tuple[Any, Any, Any]:
    order = np.lexsort((f, qi))
    first = order[np.r_[True, qi[order][1:] != qi[order][:-1]]]
    out = np.full(n, -1, dtype=np.int64)
    out[qi[first]] = first
    return f[out], x[out], pt[out]


def _halves(c: NDArray[np.float64], axis: int) -> tuple[Any, Any]:
    """De Casteljau split of Bezier control points at the parameter midpoint along ``axis``.

    Homogeneous coefficients: valid for NURBS and GNURBS alike (every
    coordinate's numerator and denominator are polynomials of the piece).
    """
    w = np.moveaxis(c, axis, -2)
    p = w.shape[-2] - 1
    left, right = [w[..., 0, :]], [w[..., p, :]]
    for _ in range(p):  # a loop over the degree
        w = 0.5 * (w[..., :-1, :] + w[..., 1:, :])
        left.append(w[..., 0, :])
        right.append(w[..., -1, :])
    lh = np.moveaxis(np.stack(left, axis=-2), -2, axis)
    rh = np.moveaxis(np.stack(right[::-1], axis=-2), -2, axis)
    return lh, rh


def _split_pieces(hull: Any, box: Any) -> tuple[Any, Any]:
    """Every piece cut in two along each parameter: ``2**n_par`` children per piece."""
    for ax in range(box.shape[1] // 2):
        lh, rh = _halves(hull, 1 + ax)
        mid = 0.5 * (box[:, 2 * ax] + box[:, 2 * ax + 1])
        bl, br = box.copy(), box.copy()
        bl[:, 2 * ax + 1], br[:, 2 * ax] = mid, mid
        hull, box = np.concatenate([lh, rh]), np.concatenate([bl, br])
    return hull, box


def _leaves(
    el: _Elements, q: NDArray[np.float64], qi: Any, ei: Any, best: Any, depth: int
) -> tuple[Any, Any]:
    """Parameter boxes of the pieces that may hold a point closer than ``best`` (hull pruning).

    Each candidate element is cut ``depth`` times by de Casteljau; a piece is
    dropped as soon as the box of its Cartesian control points is farther from
    the query than the best distance so far (the piece lies in that box, so it
    cannot hold a closer point), and ``best`` falls with the corner control
    points of the pieces, which lie on the geometry. Returns the owners and
    parameter boxes of the surviving pieces (their union holds every closer point).
    """
    hull, box, owner = el.hull[ei], el.pbox[ei], qi
    n_par = box.shape[1] // 2
    corners = (slice(None), *([np.array([0, -1])] * n_par))
    for _ in range(depth):
        hull, box = _split_pieces(hull, box)
        owner = np.concatenate([owner] * 2**n_par)
        pts = _cartesian(hull[corners], el.dim).reshape(hull.shape[0], -1, el.dim)
        d2 = np.min(np.sum((pts - q[owner, None]) ** 2, axis=-1), axis=1)
        np.minimum.at(best, owner, d2)
        cart = _cartesian(hull, el.dim).reshape(hull.shape[0], -1, el.dim)
        keep = _box_d2(q[owner], cart.min(axis=1), cart.max(axis=1)) <= best[owner]
        hull, box, owner = hull[keep], box[keep], owner[keep]
    return owner, box


def _clipped(el: _Elements, q: NDArray[np.float64], qi: Any, ei: Any) -> tuple[Any, Any]:
    """Parameter intervals of every stationary point of the distance (Bezier clipping).

    :func:`gnurbs.toolkit.clipping.clip_roots` of the distance derivative of
    each (query, element) pair (:func:`~gnurbs.toolkit.clipping.distance_derivative`),
    mapped to the element's parameters, and both element ends (a minimum at
    a domain end or a kink is not stationary).
    """
    from .clipping import clip_roots, distance_derivative

    assert el.clip is not None
    g = distance_derivative(el.clip[ei], q[qi])
    k, local = clip_roots(g)
    a, b = el.pbox[ei[k], 0], el.pbox[ei[k], 1]
    roots = np.stack([a + local[:, 0] * (b - a), a + local[:, 1] * (b - a)], axis=1)
    ends = [np.repeat(el.pbox[ei, j : j + 1], 2, axis=1) for j in (0, 1)]
    return np.concatenate([qi[k], qi, qi]), np.concatenate([roots, *ends])


def _search(
    el: _Elements, q: NDArray[np.float64], step_fn: Any, *, max_iter: int
) -> tuple[Any, Any, Any]:
    from scipy.spatial import KDTree

    e_count, s_count, n_par = el.params.shape
    tree = KDTree(el.samples.reshape(-1, el.samples.shape[-1]))
    _, near = tree.query(q)
    e1 = near // s_count
    x1 = el.params.reshape(-1, n_par)[near]
    x1, f1, p1 = _descend(step_fn, q, x1, el.pbox[e1], max_iter)
    centers = 0.5 * (el.lo + el.hi)
    half = 0.5 * float(np.max(np.linalg.norm(el.hi - el.lo, axis=1)))
    ball = KDTree(centers).query_ball_point(q, np.sqrt(f1) * (1 + 1e-12) + half + 1e-300)
    lens = np.fromiter(map(len, ball), dtype=np.int64, count=q.shape[0])
    qi = np.repeat(np.arange(q.shape[0]), lens)
    ei = np.concatenate([np.asarray(b, dtype=np.int64) for b in ball]) if qi.size else qi
    keep = _box_d2(q[qi], el.lo[ei], el.hi[ei]) < f1[qi] * (1 - 1e-12)
    qi, ei = qi[keep], ei[keep]
    found = (np.arange(q.shape[0]), f1, x1, p1)
    # surfaces: a second, finer pass pruned by the minima of the first (_REFINE)
    for depth in (_DEPTH[n_par],) if el.clip is not None else (_DEPTH[2], _DEPTH[2] + _REFINE):
        best, _, _ = _best_per_query(q.shape[0], *found)
        qs, pb = _pieces(el, q, qi, ei, best.copy(), depth)
        start = 0.5 * (pb[:, 0::2] + pb[:, 1::2])  # Newton from each piece's centre, inside it
        x2, f2, p2 = _descend(step_fn, q[qs], start, pb, max_iter)
        found = (
            np.concatenate([found[0], qs]),
            np.concatenate([found[1], f2]),
            np.concatenate([found[2], x2]),
            np.concatenate([found[3], p2]),
        )
    return _best_per_query(q.shape[0], *found)


def _pieces(
    el: _Elements, q: NDArray[np.float64], qi: Any, ei: Any, best: Any, depth: int
) -> tuple[Any, Any]:
    """Owners and parameter boxes of the candidate pieces: clipped intervals or pruned leaves."""
    owners, boxes = [], []
    step = max(_CHUNK // (2**depth), 1)
    for lo in range(0, qi.size, step):  # chunks bound the pieces in memory
        sl = slice(lo, lo + step)
        if el.clip is not None:
            o, b = _clipped(el, q, qi[sl], ei[sl])
        else:
            o, b = _leaves(el, q, qi[sl], ei[sl], best, depth)
        owners.append(o)
        boxes.append(b)
    n_par = el.params.shape[-1]
    qs = np.concatenate(owners) if owners else np.zeros(0, dtype=np.int64)
    pb = np.concatenate(boxes) if boxes else np.zeros((0, 2 * n_par))
    return qs, pb


def project_curve(
    curve: Curve, points: ArrayLike, *, n_samples: int | None = None, max_iter: int = 40
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Closest points of a curve to many query points (global; B-spline, NURBS, GNURBS).

    Parameters
    ----------
    curve : Curve
    points : array_like, shape (m, dim)
    n_samples : int, optional
        Samples per Bezier element for the starts (default ``4 degree + 5``).
    max_iter : int
        Newton iterations per start.

    Returns
    -------
    u : ndarray, shape (m,)
        Parameter of the closest point (a domain end when that is closest).
    closest : ndarray, shape (m, dim)
    distance : ndarray, shape (m,)

    Examples
    --------
    >>> import gnurbs
    >>> c = gnurbs.circle([0, 0], 1.0)
    >>> u, x, d = project_curve(c, [[2.0, 0.0], [0.0, 0.5]])
    >>> np.round(x, 12).tolist(), np.round(d, 12).tolist()
    ([[1.0, 0.0], [0.0, 1.0]], [1.0, 0.5])
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    q = _queries(points, curve.dim)
    spans = int(np.unique(np.asarray(curve.knots)).size)
    n_samples, max_iter = _work(n_samples, max_iter, spans, 1)
    el = _curve_elements(curve, n_samples or 4 * curve.degree + 5)

    def step_fn(qq: Any, x: Any, box: Any) -> tuple[Any, Any, Any]:
        f, s, pt = _curve_step(curve, qq, x[:, 0])
        return f, s[:, None], pt

    f, x, pt = _search(el, q, step_fn, max_iter=max_iter)
    return x[:, 0], pt, np.sqrt(f)


def project_surface(
    surface: Surface, points: ArrayLike, *, n_samples: int | None = None, max_iter: int = 40
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Closest points of a surface to many query points (global; B-spline, NURBS, GNURBS).

    Parameters
    ----------
    surface : Surface
    points : array_like, shape (m, dim)
    n_samples : int, optional
        Samples per element and direction for the starts (default
        ``2 max(degrees) + 3``).
    max_iter : int

    Returns
    -------
    u, v : ndarray, shape (m,)
    closest : ndarray, shape (m, dim)
    distance : ndarray, shape (m,)
        When no interior point has a perpendicular foot, the closest point lies
        on the boundary curve or a corner (found by the active set).

    Examples
    --------
    >>> import gnurbs
    >>> s = gnurbs.sphere([0, 0, 0], 2.0)
    >>> u, v, x, d = project_surface(s, [[0.0, 0.0, 5.0], [1.0, 1.0, 1.0]])
    >>> np.round(d, 12).tolist()
    [3.0, 0.267949192431]
    """
    expect_type(surface, "surface", Surface, "a gnurbs.Surface")
    q = _queries(points, surface.dim)
    spans = int(np.prod([np.unique(np.asarray(k)).size for k in surface.knots]))
    n_samples, max_iter = _work(n_samples, max_iter, spans, 2)
    el = _surface_elements(surface, n_samples or 2 * max(surface.degrees) + 3)

    def step_fn(qq: Any, x: Any, box: Any) -> tuple[Any, Any, Any]:
        return _surface_step(surface, qq, x, box)

    f, x, pt = _search(el, q, step_fn, max_iter=max_iter)
    return x[:, 0], x[:, 1], pt, np.sqrt(f)


def refine_curve_parameters(
    curve: Curve, points: ArrayLike, u: ArrayLike, *, max_iter: int = 40
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Local projection: safeguarded Newton from the parameters ``u`` (no global search).

    The descent of :func:`project_curve` from given starts, clipped to the
    domain: the foot of the perpendicular nearest to each start (Hoschek's
    parameter correction when ``curve`` is a fit of ``points``).

    Parameters
    ----------
    curve : Curve
    points : array_like, shape (m, dim)
    u : array_like, shape (m,)

    Returns
    -------
    u : ndarray, shape (m,)
    closest : ndarray, shape (m, dim)
    distance : ndarray, shape (m,)

    >>> c = Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 0.0]])
    >>> np.round(refine_curve_parameters(c, [[0.3, 1.0]], [0.9])[0], 14).tolist()
    [0.3]
    """
    q = _queries(points, curve.dim)
    a, b = curve.domain
    x = np.asarray(u, dtype=np.float64).reshape(-1, 1)
    box = np.tile([a, b], (q.shape[0], 1))

    def step_fn(qq: Any, xx: Any, bb: Any) -> tuple[Any, Any, Any]:
        f, st, pt = _curve_step(curve, qq, xx[:, 0])
        return f, st[:, None], pt

    _, max_iter = _work(None, max_iter, 1, 1)
    x, f, pt = _descend(step_fn, q, x, box, max_iter)
    return x[:, 0], pt, np.sqrt(f)


def refine_surface_parameters(
    surface: Surface, points: ArrayLike, u: ArrayLike, v: ArrayLike, *, max_iter: int = 40
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Local projection onto a surface: safeguarded Newton from ``(u, v)`` (no global search).

    The descent of :func:`project_surface` (Newton where the Hessian of the
    squared distance is positive definite, Gauss-Newton elsewhere, steps
    shortened until the distance does not grow, an active set on the domain
    boundary) from given starts: the foot of the perpendicular nearest to each
    start (Hoschek's parameter correction when ``surface`` fits ``points``).

    Parameters
    ----------
    surface : Surface
    points : array_like, shape (m, dim)
    u, v : array_like, shape (m,)

    Returns
    -------
    u, v : ndarray, shape (m,)
    closest : ndarray, shape (m, dim)
    distance : ndarray, shape (m,)

    >>> import gnurbs
    >>> s = gnurbs.Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]),
    ...                    [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])
    >>> u, v, _, d = refine_surface_parameters(s, [[0.25, 0.5, 2.0]], [0.9], [0.1])
    >>> np.round([u[0], v[0], d[0]], 14).tolist()
    [0.25, 0.5, 2.0]
    """
    q = _queries(points, surface.dim)
    (a, b), (c, d) = surface.domain
    x = np.stack([np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64)], axis=1)
    box = np.tile([a, b, c, d], (q.shape[0], 1))

    def step_fn(qq: Any, xx: Any, bb: Any) -> tuple[Any, Any, Any]:
        return _surface_step(surface, qq, xx, bb)

    _, max_iter = _work(None, max_iter, 1, 1)
    x, f, pt = _descend(step_fn, q, x, box, max_iter)
    return x[:, 0], x[:, 1], pt, np.sqrt(f)


def _check_on(distance: NDArray[np.float64], tolerance: float, scale: float) -> None:
    bad = np.flatnonzero(distance > tolerance * max(scale, 1.0))
    if bad.size:
        raise ParameterError(
            f"points[{int(bad[0])}] is {float(distance[bad[0]])} away from the geometry; "
            f"inversion needs points on it (tolerance {tolerance} x size)"
        )


def invert_curve(
    curve: Curve, points: ArrayLike, *, tolerance: float = 1e-9
) -> NDArray[np.float64]:
    """Parameters of points that lie on the curve (point inversion, Piegl & Tiller Sec. 6.1).

    Raises :class:`gnurbs.ParameterError` for a point farther than
    ``tolerance`` times the control net's size from the curve.

    Parameters
    ----------
    curve : Curve
    points : array_like, shape (m, dim)
    tolerance : float
        Largest accepted distance, relative to the control net's size.

    Returns
    -------
    ndarray, shape (m,)

    >>> import gnurbs
    >>> c = gnurbs.line([0, 0], [2, 0])
    >>> invert_curve(c, [[0.5, 0.0]]).tolist()
    [0.25]
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    tolerance = finite_scalar(tolerance, "tolerance", low=0.0)
    u, _, d = project_curve(curve, points)
    _check_on(d, tolerance, float(np.abs(np.asarray(curve.control_points)).max()))
    return u


def invert_surface(
    surface: Surface, points: ArrayLike, *, tolerance: float = 1e-9
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Parameters ``(u, v)`` of points that lie on the surface (point inversion).

    Parameters
    ----------
    surface : Surface
    points : array_like, shape (m, dim)
    tolerance : float
        Largest accepted distance, relative to the control net's size.

    Returns
    -------
    u, v : ndarray, shape (m,)

    >>> import gnurbs
    >>> s = gnurbs.Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]),
    ...                    [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])
    >>> [t.tolist() for t in invert_surface(s, [[0.25, 0.75, 0.0]])]
    [[0.25], [0.75]]
    """
    expect_type(surface, "surface", Surface, "a gnurbs.Surface")
    tolerance = finite_scalar(tolerance, "tolerance", low=0.0)
    u, v, _, d = project_surface(surface, points)
    _check_on(d, tolerance, float(np.abs(np.asarray(surface.control_points)).max()))
    return u, v
