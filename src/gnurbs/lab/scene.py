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

import functools
import math
from typing import Any

import numpy as np

from ..core.basis import design_matrix
from ..core.curve import Curve
from ..core.knots import unique_knots
from ..core.surface import Surface
from ..properties import span_bounding_boxes, weight_support
from .protocol import ProtocolError

__all__ = [
    "scene",
    "curve_scene",
    "surface_scene",
    "parse_view",
    "pick",
    "curvature_variation_density",
    "COLOURS",
    "N_SAMPLES",
    "N_BASIS",
]

N_SAMPLES = 256
N_BASIS = 128
N_GRID = 41
COLOURS = ("gaussian", "mean", "cv", "weight", "weight_x", "weight_y", "weight_z")


def parse_view(view: Any) -> dict[str, Any]:
    """Display options of a scene request: ``deboor`` (a parameter or null), ``samples``,
    ``colour`` (one of :data:`COLOURS`: what colours a surface).

    Parameters
    ----------
    view : dict
        The request's ``view`` object (a decoded JSON object); each option may be missing.

    Returns
    -------
    dict of str to object
        All three options: ``deboor`` (float or None, default None), ``samples`` (int,
        default :data:`N_SAMPLES`), ``colour`` (str, default ``"gaussian"``).

    Raises
    ------
    gnurbs.lab.protocol.ProtocolError
        When ``view`` is not a dict, has another key, ``colour`` is not in
        :data:`COLOURS`, ``deboor`` is not a finite number or null, or ``samples`` is not an
        integer in ``[16, 4000]``.
    """
    if not isinstance(view, dict):
        raise ProtocolError(f"view must be a JSON object: got {view!r:.60}")
    unknown = sorted(set(view) - {"deboor", "samples", "colour"})
    if unknown:
        raise ProtocolError(f"unknown view option(s) {unknown}: expected deboor, samples, colour")
    colour = view.get("colour", "gaussian")
    if colour not in COLOURS:
        raise ProtocolError(f"view.colour must be one of {list(COLOURS)}: got {colour!r:.60}")
    t = view.get("deboor")
    if t is not None and (
        not isinstance(t, int | float) or isinstance(t, bool) or not math.isfinite(t)
    ):
        raise ProtocolError(f"view.deboor must be a finite number or null: got {t!r:.60}")
    n = view.get("samples", N_SAMPLES)
    if not isinstance(n, int) or isinstance(n, bool) or not 16 <= n <= 4000:
        raise ProtocolError(f"view.samples must be an integer in [16, 4000]: got {n!r:.60}")
    return {"deboor": None if t is None else float(t), "samples": n, "colour": colour}


def _list(a: Any, arrays: bool = False) -> Any:
    """Nested lists of floats (``arrays``: the float64 array, which orjson writes the same)."""
    if a is None:
        return None
    a = np.asarray(a, dtype=np.float64)
    return a if arrays else a.tolist()


def _draw(a: Any, arrays: bool = False) -> Any:
    """Arrays only drawn (samples, basis, comb): 7 decimals keep the JSON small and fast."""
    a = np.round(np.nan_to_num(np.asarray(a, dtype=np.float64)), 7)
    return a if arrays else a.tolist()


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
    """The scene of a curve (see the module docstring); ``view`` from :func:`parse_view`.

    Parameters
    ----------
    c : gnurbs.Curve
        A 2-D or 3-D curve.
    view : dict, optional
        Display options, checked by :func:`parse_view` (default: none given).

    Returns
    -------
    dict of str to object
        JSON-able: ``type`` (``"curve"``), ``kind``, ``degree``, ``knots``,
        ``control_points``, ``weights``, ``dim``, ``n_ctrl``, ``domain``; ``u`` (the
        ``view["samples"]`` uniform parameters) with ``points`` (the curve there),
        ``comb`` (curvature vectors) and ``hodograph`` (``C'``); ``hull`` and ``bbox`` of
        the control polygon; ``equivalent`` (the same fields of :meth:`Curve.to_nurbs`);
        ``joints``, ``basis`` (:data:`N_BASIS` parameters and the rational basis of every
        weight column), ``support``, ``span_boxes``, ``blossoms``, ``deboor`` (None
        without ``view["deboor"]`` or outside the domain) and ``seam`` (None unless
        periodic).
    """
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


def _finite(a: np.ndarray, arrays: bool = False) -> Any:
    """Rows of floats with ``None`` where the value is not finite (a degenerate normal);
    ``arrays``: the float64 array, whose non-finite values orjson writes as ``null``."""
    a = np.asarray(a, dtype=np.float64)
    if arrays:
        return a
    out = a.astype(object)  # Python floats, as float(x) gives them
    out[~np.isfinite(a)] = None
    return out.tolist()


def _rng(x: np.ndarray) -> list[float]:
    """2nd-98th percentiles of the finite values (a sphere's poles give huge curvatures)."""
    f = x[np.isfinite(x)]
    return [float(t) for t in np.percentile(f, [2, 98])] if f.size else [0.0, 0.0]


def _inside(s: Surface, uu: np.ndarray, vv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The parameters moved 1e-6 of the domain inside its open edges (a degenerate edge, the
    sphere's poles, has no normal on it); periodic directions are left as they are."""
    (a, b), (c, d) = s.domain
    pu, pv = s.is_periodic
    if not pu:
        uu = np.clip(uu, a + 1e-6 * (b - a), b - 1e-6 * (b - a))
    if not pv:
        vv = np.clip(vv, c + 1e-6 * (d - c), d - 1e-6 * (d - c))
    return uu, vv


def _differential(
    s: Surface, uu: np.ndarray, vv: np.ndarray, d: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Points, unit normals (0 where degenerate), ``K`` and ``H`` (nan where degenerate) at
    paired parameters, from one evaluation of the partials up to order 2 (host kernels):
    ``K = (L'N' - M'^2) / W^4``, ``H = (E N' - 2 F M' + G L') / (2 W^3)`` with ``L', M', N'``
    about the unnormalized normal ``n = S_u x S_v``, ``W = |n|`` (do Carmo 3.3). Where the
    normal is degenerate (a sphere's poles) it is taken 1e-6 inside the open edge
    (:func:`_inside`). Shapes ``(m, 3)``, ``(m, 3)``, ``(m, 1)``, ``(m, 1)``. ``d``: the
    partials up to order 2 at those parameters, shape ``(3, 3, m, 3)``, when already known
    (from a grid evaluation)."""
    if d is None:
        d = np.asarray(s.derivatives(uu, vv, 2), dtype=np.float64)
    points = d[0, 0]
    su, sv = d[1, 0], d[0, 1]
    n = np.cross(su, sv)
    scale = np.sum(su * su, axis=-1) + np.sum(sv * sv, axis=-1)
    bad = np.sum(n * n, axis=-1) <= 1e-24 * scale * scale
    if bad.any():
        iu, iv = _inside(s, uu[bad], vv[bad])
        e = np.asarray(s.derivatives(iu, iv, 1), dtype=np.float64)
        nb = np.cross(e[1, 0], e[0, 1])
        with np.errstate(all="ignore"):
            nb = nb / np.linalg.norm(nb, axis=-1, keepdims=True)
    else:
        nb = None

    def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return np.sum(a * b, axis=-1)

    e, f, g = dot(su, su), dot(su, sv), dot(sv, sv)
    ll, mm, nn, w2 = dot(d[2, 0], n), dot(d[1, 1], n), dot(d[0, 2], n), dot(n, n)
    with np.errstate(all="ignore"):
        k = (ll * nn - mm * mm) / (w2 * w2)
        h = (e * nn - 2 * f * mm + g * ll) / (2 * w2 * np.sqrt(w2))
        unit = np.nan_to_num(n / np.sqrt(w2)[:, None])
    if nb is not None:
        unit[bad] = np.nan_to_num(nb)
    return points, unit, k[:, None], h[:, None]


def curvature_variation_density(s: Surface, uu: np.ndarray, vv: np.ndarray) -> np.ndarray:
    """The curvature-variation density ``sum_ij (d k_i / d u_j)^2`` at paired parameters
    (Xie & Qin Sec. 3.3, the integrand of :data:`gnurbs.energy.curvature_variation`, parameter
    measure): ``2 |grad H|^2 + |grad (H^2 - K)|^2 / (2 (H^2 - K))``, the second term dropped
    at umbilics (``H^2 - K <= 1e-8 (H^2 + |K|)``).

    Parameters
    ----------
    s : gnurbs.Surface
    uu, vv : ndarray, shape (m,)
        Paired parameters: the density is taken at ``(uu[i], vv[i])``.

    Returns
    -------
    ndarray, shape (m,)
        The density, by a JAX-compiled kernel from the partial derivatives up to order 3
        (:meth:`gnurbs.Surface.derivatives`).
    """
    d = np.asarray(s.derivatives(uu, vv, 3))
    return np.asarray(_cv_kernel()(d))


@functools.cache
def _cv_kernel() -> Any:
    import jax

    from ..energy.surfaces import gaussian_curvature_of, mean_curvature_of

    def hk(x: Any) -> Any:
        return mean_curvature_of(x), gaussian_curvature_of(x)

    @jax.jit
    def density(d: Any) -> Any:
        base = d[:3, :3]
        (h, k), (hu, ku) = jax.jvp(hk, (base,), (d[1:4, :3],))
        _, (hv, kv) = jax.jvp(hk, (base,), (d[:3, 1:4],))
        disc = h * h - k
        umbilic = disc <= 1e-8 * (h * h + abs(k))
        du, dv = 2 * h * hu - ku, 2 * h * hv - kv
        safe = jax.numpy.where(umbilic, 1.0, disc)
        return 2 * (hu**2 + hv**2) + 0.5 * jax.numpy.where(umbilic, 0.0, (du**2 + dv**2) / safe)

    return density


def _weight_grid(s: Surface, uu: np.ndarray, vv: np.ndarray, column: int | None) -> np.ndarray:
    """The denominator ``W(u, v) = sum N_i M_j w_ij`` (of weight column ``column`` for a
    GNURBS; their mean when None) on the grid ``uu x vv``; ones for a B-spline."""
    if s.weights is None:
        return np.ones((len(uu), len(vv)))
    w = np.asarray(s.weights, dtype=np.float64)
    if w.ndim == 3:
        w = w.mean(axis=-1) if column is None else w[..., column]
    return np.asarray(Surface(s.degrees, s.knots, w[..., None]).evaluate_grid(uu, vv))[..., 0]


def _colour(
    s: Surface, name: str, uu: np.ndarray, vv: np.ndarray, k: np.ndarray, h: np.ndarray
) -> dict[str, Any]:
    gnurbs = s.n_weight_columns > 1
    if name == "gaussian":
        values, label = k, "K"
    elif name == "mean":
        values, label = h, "H"
    elif name == "cv":
        gu, gv = (x.ravel() for x in np.meshgrid(uu, vv, indexing="ij"))
        with np.errstate(all="ignore"):
            values = curvature_variation_density(s, *_inside(s, gu, gv)).reshape(len(uu), len(vv))
        label = "CV density"
    else:
        column = None if name == "weight" else "xyz".index(name[-1])
        if column is not None and not gnurbs:
            column = None
        values = _weight_grid(s, uu, vv, column)
        label = "W" if column is None else f"W^{'xyz'[column]}"
        if gnurbs and column is None:
            label = "mean W^c"
    values = np.array(values, dtype=np.float64).reshape(len(uu), len(vv))
    return {"name": name, "label": label, "values": values, "range": _rng(values)}


def _knot_lines(s: Surface, uu: np.ndarray, vv: np.ndarray, arrays: bool) -> list[Any]:
    """The images of the distinct interior knots: curves ``S(u_k, v)`` and ``S(u, v_k)``
    (the lines of each direction from one grid evaluation; ``arrays``: each an array)."""
    lines = []
    for axis, knots in enumerate(s.knots):
        breaks, _ = unique_knots(knots)
        lo, hi = s.domain[axis]
        inner = breaks[(breaks > lo) & (breaks < hi)]
        if not inner.size:
            continue
        grid = np.asarray(s.evaluate_grid(inner, vv) if axis == 0 else s.evaluate_grid(uu, inner))
        per_line = grid if axis == 0 else np.swapaxes(grid, 0, 1)  # (line, point, 3)
        lines.extend(_draw(per_line, arrays))
    return lines


def surface_scene(
    s: Surface,
    *,
    view: dict[str, Any] | None = None,
    arrays: bool = False,
    curvatures: bool = True,
) -> dict[str, Any]:
    """The scene of a surface: a 41 x 41 grid of points at the parameters ``u`` x ``v``
    (uniform over the domain) with unit normals, its Gaussian and mean curvature (``None``
    where not finite), their ranges for the colour legend (2nd to 98th percentile: a
    degenerate normal, at a sphere's poles, gives huge values there), the values of the
    view's ``colour`` (curvature, curvature-variation density, denominator weight, per
    coordinate for a GNURBS) with their range, the knot lines and the net.

    On a periodic direction the last row of the grid *is* the first (points, normals and
    values copied), so the drawn mesh closes without a gap or a shading seam.

    Parameters
    ----------
    s : gnurbs.Surface
    view : dict, optional
        Display options, checked by :func:`parse_view`; a surface uses ``colour``.
    arrays : bool, default False
        Give the numeric fields as float64 arrays (non-finite values where the lists have
        ``None``), for orjson with ``OPT_SERIALIZE_NUMPY``, which writes the same JSON text
        in a fraction of the time :meth:`numpy.ndarray.tolist` takes (the lab's streamed
        frames); else nested lists.
    curvatures : bool, default True
        Include the ``gaussian`` and ``mean`` grids; False leaves them out (their ranges
        stay, and ``colour`` holds the values drawn): a streamed frame is 28% smaller.

    Returns
    -------
    dict of str to object
        JSON-able (``arrays``: by orjson): ``type`` (``"surface"``), ``kind``, ``dim``
        (3), ``degrees``, ``knots``, ``control_points``, ``weights``, ``periodic``; ``u``
        and ``v`` (41 parameters each); ``grid`` and ``normals`` (41 x 41 x 3), ``gaussian`` and
        ``mean`` (41 x 41, None where not finite) with ``gaussian_range`` and
        ``mean_range``; ``colour`` (``name``, ``label``, 41 x 41 ``values``, ``range``);
        ``knot_lines`` (a list of polylines).

    Examples
    --------
    >>> from .examples import example
    >>> sc = surface_scene(example("sphere"))
    >>> round(sc["gaussian_range"][0], 9), round(sc["gaussian_range"][1], 9)
    (1.0, 1.0)
    """
    view = parse_view(view or {})
    (a, b), (c, d) = s.domain
    uu, vv = np.linspace(a, b, N_GRID), np.linspace(c, d, N_GRID)
    gu, gv = (x.ravel() for x in np.meshgrid(uu, vv, indexing="ij"))
    partials = np.asarray(s.derivatives_grid(uu, vv, 2), dtype=np.float64)  # one grid pass
    grid, normals, k, h = (
        x.reshape(N_GRID, N_GRID, -1).squeeze(-1)
        if x.shape[-1] == 1
        else x.reshape(N_GRID, N_GRID, 3)
        for x in _differential(s, gu, gv, partials.reshape(3, 3, -1, partials.shape[-1]))
    )
    colour = _colour(s, view["colour"], uu, vv, k, h)
    values = colour["values"]
    for axis, periodic in enumerate(s.is_periodic):
        if periodic:  # one seam: the closing row is the opening row, bit for bit
            for arr in (grid, normals, k, h, values):
                if axis == 0:
                    arr[-1] = arr[0]
                else:
                    arr[:, -1] = arr[:, 0]
    colour["values"] = _finite(values, arrays)
    grids = {"gaussian": _finite(k, arrays), "mean": _finite(h, arrays)} if curvatures else {}
    return {
        "type": "surface",
        "kind": _kind(s),
        "dim": 3,
        "degrees": list(s.degrees),
        "knots": [_list(k) for k in s.knots],
        "control_points": _list(s.control_points, arrays),
        "weights": _list(s.weights, arrays),
        "periodic": list(s.is_periodic),
        "u": _draw(uu),
        "v": _draw(vv),
        "grid": _draw(grid, arrays),
        "normals": _draw(normals, arrays),
        **grids,
        "gaussian_range": _rng(k),
        "mean_range": _rng(h),
        "colour": colour,
        "knot_lines": _knot_lines(s, uu, vv, arrays),
    }


def pick(geometry: Curve | Surface, u: float, v: float | None) -> dict[str, Any]:
    """What the page shows for a picked point: ``(u, v)``, the point, and for a surface the
    unit normal, ``K`` and ``H``; for a curve the unit tangent and the curvature.

    Parameters
    ----------
    geometry : gnurbs.Curve or gnurbs.Surface
    u : float
        The parameter (in the domain: the server checks it).
    v : float or None
        The second parameter of a surface; ignored for a curve (must not be None for a
        surface).

    Returns
    -------
    dict of str to object
        A surface: ``u``, ``v``, ``point`` (3 floats), ``normal`` (3 floats, None where
        degenerate), ``gaussian`` and ``mean`` (floats, None where not finite). A curve:
        ``u``, ``point`` (``dim`` floats), ``tangent`` (None where ``C'(u) = 0``),
        ``curvature`` (``|C' x C''| / |C'|^3``, None where not finite).

    Examples
    --------
    >>> from .examples import example
    >>> p = pick(example("sphere"), 0.5, 0.5)
    >>> round(p["gaussian"], 9), round(abs(p["mean"]), 9)
    (1.0, 1.0)
    """
    if isinstance(geometry, Curve):
        d = np.asarray(geometry.derivatives(np.array([u]), 2))[:, 0]
        speed = float(np.linalg.norm(d[1]))
        cross = np.cross(d[1], d[2]) if geometry.dim == 3 else d[1][0] * d[2][1] - d[1][1] * d[2][0]
        kappa = float(np.linalg.norm(cross)) / speed**3 if speed > 0 else float("nan")
        return {
            "u": u,
            "point": _list(d[0]),
            "tangent": _list(d[1] / speed) if speed > 0 else None,
            "curvature": kappa if math.isfinite(kappa) else None,
        }
    assert v is not None
    uu, vv = np.array([u]), np.array([v])
    points, normals, kk, hh = _differential(geometry, uu, vv)  # nan where S_u x S_v = 0
    k, h = float(kk[0, 0]), float(hh[0, 0])
    n = normals[0]
    return {
        "u": u,
        "v": v,
        "point": _list(points[0]),
        "normal": [float(x) for x in n] if np.any(n != 0) else None,
        "gaussian": k if math.isfinite(k) else None,
        "mean": h if math.isfinite(h) else None,
    }


def scene(
    geometry: Curve | Surface,
    *,
    view: dict[str, Any] | None = None,
    arrays: bool = False,
    curvatures: bool = True,
) -> dict[str, Any]:
    """The scene of a curve or surface.

    Parameters
    ----------
    geometry : gnurbs.Curve or gnurbs.Surface
    view : dict, optional
        Display options (:func:`parse_view`).
    arrays, curvatures : bool
        A surface's numeric fields as arrays, for orjson, and whether its curvature grids
        are included (:func:`surface_scene`); a curve's scene is the same either way.

    Returns
    -------
    dict of str to object
        :func:`curve_scene` of a curve, :func:`surface_scene` of a surface.
    """
    if isinstance(geometry, Curve):
        return curve_scene(geometry, view=view)
    return surface_scene(geometry, view=view, arrays=arrays, curvatures=curvatures)
