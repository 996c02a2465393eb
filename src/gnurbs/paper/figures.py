"""PNG figures of a sculpting operation in the style of Xie & Qin (2001), Figs 8-11.

One figure per :class:`~gnurbs.sculpt.result.SculptResult`: the start and the
result as shaded surfaces coloured by a curvature map (Gaussian curvature) or
by the weight map (the NURBS denominator ``W(u, v)``, Fig. 11a-b), the control
net over each (points held fixed in red, free ones in blue), and the knot
vectors before and after (Figs 8g-i, 9g-i, 10g-i). Curves get the curve with
its control polygon and the same knot panel. matplotlib is imported inside the
functions (optional dependency), drawing on an Agg canvas.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._guards import atomic_write
from ..core.curve import Curve
from ..core.surface import Surface
from ..sculpt.result import SculptResult

__all__ = ["denominator", "save_result_png"]


def denominator(
    surface: Surface, u: NDArray[np.float64], v: NDArray[np.float64]
) -> NDArray[np.float64]:
    """The NURBS denominator ``W(u, v) = sum_ij N_i(u) M_j(v) w_ij`` on a grid.

    Parameters
    ----------
    surface : Surface
    u : ndarray, shape (m_u,)
    v : ndarray, shape (m_v,)

    Returns
    -------
    ndarray, shape (m_u, m_v)
        Ones for a B-spline; the mean of the weight columns for a GNURBS.
    """
    if surface.weights is None:
        return np.ones((len(u), len(v)))
    w = np.asarray(surface.weights, dtype=np.float64)
    if w.ndim == 3:
        w = w.mean(axis=-1)
    scalar = Surface(surface.degrees, surface.knots, w[..., None])
    return np.asarray(scalar.evaluate_grid(u, v))[..., 0]


def _grid(surface: Surface, m: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    (u0, u1), (v0, v1) = surface.domain
    return np.linspace(u0, u1, m), np.linspace(v0, v1, m)


def _draw_surface(
    ax: Any, surface: Surface, color: str, fixed: Any, norm: Any, cmap: Any, m: int
) -> None:
    u, v = _grid(surface, m)
    pts = np.asarray(surface.evaluate_grid(u, v))
    vals = _values(surface, color, m)
    rgba = cmap(norm(np.nan_to_num(vals)))
    x, y, z = (pts[..., i] for i in range(3))
    ax.plot_surface(
        x, y, z, facecolors=rgba, rcount=m, ccount=m, linewidth=0, antialiased=False, shade=True
    )
    cp = np.asarray(surface.control_points)
    for i in range(cp.shape[0]):
        ax.plot(*cp[i].T, color="0.35", lw=0.5)
    for j in range(cp.shape[1]):
        ax.plot(*cp[:, j].T, color="0.35", lw=0.5)
    flat = cp.reshape(-1, 3)
    mask = np.zeros(flat.shape[0], dtype=bool) if fixed is None else np.asarray(fixed).ravel()
    ax.scatter(*flat[~mask].T, color="tab:blue", s=6, depthshade=False)
    if mask.any():
        ax.scatter(*flat[mask].T, color="tab:red", s=10, depthshade=False)
    lo, hi = pts.reshape(-1, 3).min(0), pts.reshape(-1, 3).max(0)
    ax.set_box_aspect(tuple(float(s) for s in np.maximum(hi - lo, 1e-9)))
    ax.set_axis_off()


def _values(surface: Surface, color: str, m: int) -> NDArray[np.float64]:
    u, v = _grid(surface, m)
    if color == "weights":
        return np.asarray(denominator(surface, u, v), dtype=np.float64)
    uu, vv = (a.ravel() for a in np.meshgrid(u, v, indexing="ij"))
    # stay off the parameter-domain edges, where a degenerate boundary has no normal
    (u0, u1), (v0, v1) = surface.domain
    eps_u, eps_v = 1e-6 * (u1 - u0), 1e-6 * (v1 - v0)
    uu = np.clip(uu, u0 + eps_u, u1 - eps_u)
    vv = np.clip(vv, v0 + eps_v, v1 - eps_v)
    k = np.asarray(surface.gaussian_curvature(uu, vv), dtype=np.float64)
    return k.reshape(m, m)


def _norm(values: list[NDArray[np.float64]]) -> Any:
    from matplotlib.colors import Normalize, TwoSlopeNorm

    finite = np.concatenate([v[np.isfinite(v)].ravel() for v in values])
    if finite.size == 0:
        return Normalize(-1.0, 1.0)
    lo, hi = np.percentile(finite, [1.0, 99.0])
    lo, hi = float(lo), float(hi)
    if lo < 0.0 < hi:
        return TwoSlopeNorm(vcenter=0.0, vmin=lo, vmax=hi)
    if hi - lo <= 1e-12 * max(abs(hi), 1.0):
        lo, hi = lo - 0.5, hi + 0.5
    return Normalize(lo, hi)


def _curve_points(curve: Any) -> NDArray[np.float64]:
    u0, u1 = curve.domain
    return np.asarray(curve.evaluate(np.linspace(u0, u1, 400)))


def _knots_panel(ax: Any, before: Any, after: Any) -> None:
    rows = []
    for name, geom in (("before", before), ("after", after)):
        ks = [geom.knots] if isinstance(geom, Curve) else list(geom.knots)
        for d, k in enumerate(ks):
            label = f"{'uv'[d] if len(ks) > 1 else 'u'} {name}"
            rows.append((label, np.asarray(k, dtype=np.float64)))
    for y, (_label, k) in enumerate(rows[::-1]):
        ax.hlines(y, k.min(), k.max(), color="0.7", lw=0.8)
        ax.plot(k, np.full(k.shape, y), "|", color="k", ms=12, mew=1.2)
    ax.set_yticks(range(len(rows)), [r[0] for r in rows[::-1]])
    ax.set_title("knot vectors")
    ax.set_xlabel("parameter")


def save_result_png(
    result: SculptResult, path: str | os.PathLike[str], *, resolution: int = 48, dpi: int = 100
) -> Path:
    """Render ``result`` (start, result, knots) to a PNG file and return its path.

    Parameters
    ----------
    result : SculptResult
    path : path-like
    resolution : int
        Samples per parameter direction of the shaded surfaces.
    dpi : int

    Returns
    -------
    pathlib.Path
    """
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.cm import ScalarMappable
    from matplotlib.figure import Figure

    start, end = result.start, result.geometry
    fig = Figure(figsize=(13.0, 4.6), layout="constrained")
    FigureCanvasAgg(fig)
    if isinstance(end, Surface) and end.dim == 3:
        cmap = matplotlib.colormaps["coolwarm" if result.color == "curvature" else "RdYlGn_r"]
        vals = [_values(g, result.color, resolution) for g in (start, end)]
        norm = _norm(vals)
        for col, (geom, title) in enumerate(((start, "start"), (end, "result"))):
            ax = fig.add_subplot(1, 3, col + 1, projection="3d")
            _draw_surface(ax, geom, result.color, result.fixed, norm, cmap, resolution)
            ax.set_title(title)
        label = "Gaussian curvature K" if result.color == "curvature" else "denominator W(u, v)"
        fig.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=fig.axes, shrink=0.6, label=label)
    else:
        ax = fig.add_subplot(1, 3, (1, 2))
        for geom, color, name in ((start, "0.55", "start"), (end, "tab:blue", "result")):
            pts = _curve_points(geom)
            ax.plot(pts[:, 0], pts[:, 1], color=color, lw=2, label=name)
            cp = np.asarray(geom.control_points)
            ax.plot(cp[:, 0], cp[:, 1], "--o", color=color, lw=0.7, ms=3)
        if result.reference is not None:
            pts = _curve_points(result.reference)
            ax.plot(pts[:, 0], pts[:, 1], ":", color="k", lw=1, label="reference")
        ax.set_aspect("equal")
        ax.legend(loc="best")
    _knots_panel(fig.add_subplot(1, 3, 3), start, end)
    fig.suptitle(f"{result.name}: {result.description}", fontsize=9)
    return atomic_write(Path(path), lambda tmp: fig.savefig(tmp, dpi=dpi, format="png"))
