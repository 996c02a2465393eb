"""Static pictures of curves and surfaces with matplotlib (optional dependency).

matplotlib is imported inside the functions, never at module import, and the
figures are drawn on an Agg canvas directly (no ``pyplot``, no global backend
switch), so these functions work headless and leave the caller's matplotlib
state alone. Install it with ``pip install 'gnurbs[plot]'``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np
from numpy.typing import NDArray

from ._errors import OperationError, ParameterError
from ._guards import atomic_write
from .core.curve import Curve
from .core.surface import Surface

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["surface_grid", "plot_surface", "plot_curve", "save_surface_png", "save_curve_png"]

ColorBy = Literal["gaussian", "mean", "none"]


def _resolution(resolution: int | tuple[int, int]) -> tuple[int, int]:
    r = (resolution, resolution) if isinstance(resolution, int) else tuple(resolution)
    if len(r) != 2 or any(isinstance(x, bool) or not isinstance(x, int) or x < 2 for x in r):
        raise ParameterError(
            f"resolution must be an integer >= 2 or a pair of them: got {resolution!r}"
        )
    return int(r[0]), int(r[1])


def surface_grid(
    surface: Surface, *, resolution: int | tuple[int, int] = 64, color_by: ColorBy = "gaussian"
) -> tuple[NDArray[np.float64], NDArray[np.float64] | None]:
    """Points and a curvature field on a uniform parameter grid.

    Parameters
    ----------
    surface : Surface
        A surface in 3-D.
    resolution : int or (int, int)
        Number of samples ``(m_u, m_v)`` across each parameter domain, ends included.
    color_by : {"gaussian", "mean", "none"}
        Which curvature to sample: Gaussian ``K``, mean ``H``, or none.

    Returns
    -------
    points : ndarray, shape (m_u, m_v, 3)
    values : ndarray, shape (m_u, m_v), or None
        The curvature at the same parameters (``None`` for ``"none"``).
    """
    if surface.dim != 3:
        raise OperationError(f"plotting a surface needs dim == 3: dim={surface.dim}")
    m_u, m_v = _resolution(resolution)
    (u0, u1), (v0, v1) = surface.domain
    u = np.linspace(u0, u1, m_u)
    v = np.linspace(v0, v1, m_v)
    points = np.asarray(surface.evaluate_grid(u, v))
    if color_by == "none":
        return points, None
    uu, vv = (a.reshape(-1) for a in np.meshgrid(u, v, indexing="ij"))
    if color_by == "gaussian":
        values = surface.gaussian_curvature(uu, vv)
    elif color_by == "mean":
        values = surface.mean_curvature(uu, vv)
    else:
        raise ParameterError(f'color_by must be "gaussian", "mean" or "none": got {color_by!r}')
    return points, np.asarray(values).reshape(m_u, m_v)


def _norm(values: NDArray[np.float64]) -> Any:
    from matplotlib.colors import Normalize, TwoSlopeNorm

    finite = values[np.isfinite(values)]
    lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (-1.0, 1.0)
    if lo < 0.0 < hi:  # diverging: white at zero, so the sign of K reads at a glance
        return TwoSlopeNorm(vcenter=0.0, vmin=lo, vmax=hi)
    if lo == hi:
        lo, hi = lo - 1.0, hi + 1.0
    return Normalize(vmin=lo, vmax=hi)


def _equal_aspect(ax: Any, points: NDArray[np.float64]) -> None:
    flat = points.reshape(-1, points.shape[-1])
    lo, hi = flat.min(axis=0), flat.max(axis=0)
    span = np.maximum(hi - lo, 1e-12 * max(float(np.abs(flat).max()), 1.0))
    ax.set_box_aspect(tuple(float(s) for s in span))


def plot_surface(
    surface: Surface,
    *,
    ax: Any = None,
    resolution: int | tuple[int, int] = 64,
    color_by: ColorBy = "gaussian",
    cmap: str = "coolwarm",
    colorbar: bool = True,
) -> Axes:
    """Draw a shaded surface coloured by its curvature.

    Parameters
    ----------
    surface : Surface
        A 3-D surface.
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D, optional
        Axes to draw on; a new figure on an Agg canvas when omitted.
    resolution : int or (int, int)
        Samples per parameter direction.
    color_by : {"gaussian", "mean", "none"}
        Colour map quantity (see :func:`surface_grid`); ``"none"`` draws a
        uniformly coloured, shaded surface.
    cmap : str
        A matplotlib colour map name.
    colorbar : bool
        Add a colour bar labelled with the quantity.

    Returns
    -------
    Axes3D
        The axes drawn on (``ax.figure`` is the figure).
    """
    import matplotlib

    points, values = surface_grid(surface, resolution=resolution, color_by=color_by)
    if ax is None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        fig = Figure(figsize=(6.4, 5.0), layout="constrained")
        FigureCanvasAgg(fig)
        ax = fig.add_subplot(projection="3d")
    x, y, z = (points[..., i] for i in range(3))
    m_u, m_v = points.shape[:2]
    opts: dict[str, Any] = {"rcount": m_u, "ccount": m_v, "linewidth": 0, "antialiased": False}
    if values is None:
        ax.plot_surface(x, y, z, color="tab:blue", shade=True, **opts)
    else:
        from matplotlib.cm import ScalarMappable

        colormap = matplotlib.colormaps[cmap]
        norm = _norm(values)
        rgba = colormap(norm(np.nan_to_num(values)))
        ax.plot_surface(x, y, z, facecolors=rgba, shade=True, **opts)
        if colorbar:
            label = "Gaussian curvature K" if color_by == "gaussian" else "mean curvature H"
            mappable = ScalarMappable(norm=norm, cmap=colormap)
            ax.figure.colorbar(mappable, ax=ax, shrink=0.6, label=label)
    _equal_aspect(ax, points)
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    return ax


def save_surface_png(
    surface: Surface,
    path: str | os.PathLike[str],
    *,
    resolution: int | tuple[int, int] = 64,
    color_by: ColorBy = "gaussian",
    title: str | None = None,
    dpi: int = 110,
) -> Path:
    """Render :func:`plot_surface` to a PNG file and return its path.

    Parameters
    ----------
    surface : Surface
    path : str or os.PathLike
    resolution : int or (int, int)
        Samples per direction.
    color_by : {"gaussian", "mean"}
        Curvature shown.
    title : str, optional
    dpi : int

    Returns
    -------
    pathlib.Path
    """
    ax: Any = plot_surface(surface, resolution=resolution, color_by=color_by)  # its own figure
    if title:
        ax.set_title(title)
    p = Path(path)
    return atomic_write(p, lambda tmp: ax.figure.savefig(tmp, dpi=dpi, format="png"))


def plot_curve(
    curve: Curve, *, ax: Any = None, resolution: int = 200, control_polygon: bool = True
) -> Axes:
    """Draw a 2-D or 3-D curve, with its control polygon.

    Parameters
    ----------
    curve : Curve
        A curve with ``dim`` 2 or 3.
    ax : matplotlib Axes, optional
        A new figure on an Agg canvas when omitted (3-D axes for ``dim == 3``).
    resolution : int
        Number of samples across the domain.
    control_polygon : bool
        Also draw the control points and polygon.

    Returns
    -------
    Axes
    """
    if curve.dim not in (2, 3):
        raise OperationError(f"plotting a curve needs dim 2 or 3: dim={curve.dim}")
    m = _resolution(resolution)[0]
    if ax is None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        fig = Figure(figsize=(6.0, 5.0), layout="constrained")
        FigureCanvasAgg(fig)
        ax = fig.add_subplot(projection="3d" if curve.dim == 3 else None)
    u0, u1 = curve.domain
    pts = np.asarray(curve.evaluate(np.linspace(u0, u1, m)))
    ax.plot(*pts.T, color="tab:blue", lw=2)
    if control_polygon:
        cp = np.asarray(curve.control_points)
        ax.plot(*cp.T, color="0.5", lw=0.8, ls="--", marker="o", ms=3)
    if curve.dim == 2:
        ax.set_aspect("equal")
    else:
        _equal_aspect(ax, pts)
    return ax


def save_curve_png(
    curve: Curve, path: str | os.PathLike[str], *, resolution: int = 200, dpi: int = 110
) -> Path:
    """Render :func:`plot_curve` to a PNG file and return its path.

    Parameters
    ----------
    curve : Curve
    path : str or os.PathLike
    resolution : int
        Samples along the curve.
    dpi : int

    Returns
    -------
    pathlib.Path
    """
    ax: Any = plot_curve(curve, resolution=resolution)  # its own figure
    p = Path(path)
    return atomic_write(p, lambda tmp: ax.figure.savefig(tmp, dpi=dpi, format="png"))
