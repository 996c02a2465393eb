"""What the page draws, computed by gnurbs: the *scene* of a document.

For a curve (any kind, 2-D or 3-D) the scene holds the definition (degree,
knots, control points, weights), samples of the curve and of its exact
equivalent NURBS (:meth:`Curve.to_nurbs`, Taheri et al. Theorem of Sec. 2.1) at
the same parameters, the joints (images of the distinct knots), the rational
basis functions of every coordinate (eq. 5-6: ``R^c_i = N_i w^c_i / sum_j N_j
w^c_j``, from :func:`gnurbs.basis.design_matrix`), the curvature vectors of the
comb, the hodograph ``C'(u)``, the bounding box and the convex hulls of both
control polygons (:mod:`gnurbs.properties`, Fig. 1), the local support of every
control point, the blossom labels, the seam of a periodic curve (its point at
the start of the period and its continuity ``C^r``), and, at a chosen parameter, the de Boor
scaffolding: the control polygons of repeated insertion of that parameter
(Piegl & Tiller A5.1 repeated up to multiplicity ``p``, which *is* de Boor's
triangle). The page computes none of it.

>>> from .examples import example
>>> s = curve_scene(example("fig4_gnurbs"), view={"deboor": 0.3})
>>> s["equivalent"]["degree"], len(s["deboor"]["levels"])
(4, 2)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..core.basis import design_matrix
from ..core.curve import Curve
from ..core.knots import unique_knots
from ..core.surface import Surface
from ..properties import span_bounding_boxes, weight_support
from .protocol import ProtocolError

__all__ = ["scene", "curve_scene", "surface_scene", "parse_view", "N_SAMPLES", "N_BASIS"]

N_SAMPLES = 256
N_BASIS = 128


def parse_view(view: Any) -> dict[str, Any]:
    """Display options of a scene request: ``deboor`` (a parameter or null), ``samples``."""
    if not isinstance(view, dict):
        raise ProtocolError(f"view must be a JSON object: got {view!r:.60}")
    unknown = sorted(set(view) - {"deboor", "samples"})
    if unknown:
        raise ProtocolError(f"unknown view option(s) {unknown}: expected deboor, samples")
    t = view.get("deboor")
    if t is not None and (
        not isinstance(t, int | float) or isinstance(t, bool) or not math.isfinite(t)
    ):
        raise ProtocolError(f"view.deboor must be a finite number or null: got {t!r:.60}")
    n = view.get("samples", N_SAMPLES)
    if not isinstance(n, int) or isinstance(n, bool) or not 16 <= n <= 4000:
        raise ProtocolError(f"view.samples must be an integer in [16, 4000]: got {n!r:.60}")
    return {"deboor": None if t is None else float(t), "samples": n}


def _list(a: Any) -> Any:
    return None if a is None else np.asarray(a, dtype=np.float64).tolist()


def _draw(a: Any) -> Any:
    """Arrays only drawn (samples, basis, comb): 7 decimals keep the JSON small and fast."""
    return np.round(np.nan_to_num(np.asarray(a, dtype=np.float64)), 7).tolist()


def _kind(c: Curve | Surface) -> str:
    return {0: "B-spline", 1: "NURBS"}.get(c.n_weight_columns, "GNURBS")


def _hull(points: np.ndarray) -> list[int] | None:
    """Indices of the convex hull (2-D, counter-clockwise); None when degenerate or 3-D."""
    if points.shape[1] != 2 or len(points) < 3:
        return None
    from scipy.spatial import ConvexHull, QhullError

    try:
        return [int(i) for i in ConvexHull(points).vertices]
    except QhullError:
        return None


def _params(c: Curve, n: int) -> np.ndarray:
    a, b = c.domain
    return np.linspace(a, b, n)


def _rational_basis(c: Curve, u: np.ndarray) -> list[list[list[float]]]:
    """Per weight column (1 for B-spline/NURBS, dim for GNURBS): R[i][j] at u[j]."""
    n = design_matrix(c.knots, c.degree, u).toarray()  # (m, n_ctrl)
    if c.weights is None:
        return [_draw(n.T)]
    w = np.asarray(c.weights, dtype=np.float64)
    w = w[:, None] if w.ndim == 1 else w
    out = []
    for col in range(w.shape[1]):
        nw = n * w[:, col]
        out.append(_draw((nw / nw.sum(axis=1, keepdims=True)).T))
    return out


def _deboor(c: Curve, t: float) -> dict[str, Any] | None:
    a, b = c.domain
    if not a <= t <= b:
        return None
    p = c.degree
    k = np.asarray(c.knots)
    s = int(np.sum(k == t))
    span = int(np.searchsorted(k, t, side="right")) - 1
    span = min(span, len(k) - p - 2)
    levels = []
    for r in range(1, p - s + 1):
        cp = np.asarray(c.insert_knot(t, r).control_points)
        levels.append(cp[span - p + r : span - s + 1].tolist())
    return {"t": t, "levels": levels, "point": _list(c.evaluate([t])[0])}


def _seam(c: Curve) -> dict[str, Any] | None:
    """Where a periodic curve closes: ``u = domain[0]``, the point, ``C^r`` across it."""
    if not c.is_periodic:
        return None
    a = c.domain[0]
    return {"u": a, "point": _list(c.evaluate([a])[0]), "continuity": c.seam_continuity}


def _curve_part(c: Curve, u: np.ndarray) -> dict[str, Any]:
    cp = np.asarray(c.control_points, dtype=np.float64)
    return {
        "kind": _kind(c),
        "degree": c.degree,
        "knots": _list(c.knots),
        "control_points": cp.tolist(),
        "weights": _list(c.weights),
        "points": _draw(c.evaluate(u)),
        "hull": _hull(cp),
        "bbox": [cp.min(axis=0).tolist(), cp.max(axis=0).tolist()],
    }


def curve_scene(c: Curve, *, view: dict[str, Any] | None = None) -> dict[str, Any]:
    """The scene of a curve (see the module docstring); ``view`` from :func:`parse_view`."""
    view = parse_view(view or {})
    u = _params(c, view["samples"])
    eq = c.to_nurbs()
    d = c.derivatives(u, 2)
    d1, d2 = np.asarray(d[1]), np.asarray(d[2])
    speed2 = np.sum(d1 * d1, axis=1, keepdims=True)
    # curvature vector (C'' - (C''.T) T) / |C'|^2: kappa N, zero on straight pieces
    kvec = (d2 - np.sum(d2 * d1, axis=1, keepdims=True) / speed2 * d1) / speed2
    breaks, _ = unique_knots(c.knots)
    a, b = c.domain
    breaks = breaks[(breaks >= a) & (breaks <= b)]
    ub = _params(c, N_BASIS)
    k = np.asarray(c.knots)
    p = c.degree
    out = _curve_part(c, u)
    out.update(
        type="curve",
        dim=c.dim,
        n_ctrl=c.n_ctrl,
        domain=[float(a), float(b)],
        u=_draw(u),
        equivalent=_curve_part(eq, u),
        joints={"u": breaks.tolist(), "points": _list(c.evaluate(breaks))},
        comb=_draw(kvec),
        hodograph=_draw(d1),
        basis={"u": _draw(ub), "columns": _rational_basis(c, ub)},
        support=[list(weight_support(c, i)) for i in range(c.n_ctrl)],
        span_boxes=_list(span_bounding_boxes(c)[1]),
        blossoms=[k[i + 1 : i + p + 1].tolist() for i in range(c.n_ctrl)],
        deboor=None if view["deboor"] is None else _deboor(c, view["deboor"]),
        seam=_seam(c),
    )
    return out


def _finite(a: np.ndarray) -> list[Any]:
    """Rows of floats with ``None`` where the value is not finite (a degenerate normal)."""
    return [[float(x) if math.isfinite(x) else None for x in row] for row in a]


def surface_scene(s: Surface, *, view: dict[str, Any] | None = None) -> dict[str, Any]:
    """The scene of a surface: a 41 x 41 grid of points at the parameters ``u`` x ``v``
    (uniform over the domain), its Gaussian and mean curvature (``None`` where not finite),
    their ranges for the colour legend (2nd to 98th percentile: a degenerate normal, at a
    sphere's poles, gives huge values there), and the net.

    >>> from .examples import example
    >>> sc = surface_scene(example("sphere"))
    >>> round(sc["gaussian_range"][0], 9), round(sc["gaussian_range"][1], 9)
    (1.0, 1.0)
    """
    parse_view(view or {})
    (a, b), (c, d) = s.domain
    uu, vv = np.linspace(a, b, 41), np.linspace(c, d, 41)
    grid = np.asarray(s.evaluate_grid(uu, vv))
    gu, gv = (x.ravel() for x in np.meshgrid(uu, vv, indexing="ij"))
    with np.errstate(all="ignore"):
        k = np.asarray(s.gaussian_curvature(gu, gv), dtype=np.float64).reshape(41, 41)
        h = np.asarray(s.mean_curvature(gu, gv), dtype=np.float64).reshape(41, 41)

    def rng(x: np.ndarray) -> list[float]:  # 2nd-98th percentiles: poles give huge values
        f = x[np.isfinite(x)]
        return [float(t) for t in np.percentile(f, [2, 98])] if f.size else [0.0, 0.0]

    return {
        "type": "surface",
        "kind": _kind(s),
        "dim": 3,
        "degrees": list(s.degrees),
        "knots": [_list(k) for k in s.knots],
        "control_points": _list(s.control_points),
        "weights": _list(s.weights),
        "periodic": list(s.is_periodic),
        "u": _draw(uu),
        "v": _draw(vv),
        "grid": _draw(grid),
        "gaussian": _finite(k),
        "mean": _finite(h),
        "gaussian_range": rng(k),
        "mean_range": rng(h),
    }


def scene(geometry: Curve | Surface, *, view: dict[str, Any] | None = None) -> dict[str, Any]:
    """The scene of a curve or surface."""
    if isinstance(geometry, Curve):
        return curve_scene(geometry, view=view)
    return surface_scene(geometry, view=view)
