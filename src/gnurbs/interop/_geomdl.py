"""geomdl (NURBS-Python) ``BSpline`` / ``NURBS`` curves and surfaces.

geomdl stores the same flat knot vectors and, for NURBS, weighted control
points ``[w * x, w * y, ..., w]`` (``ctrlptsw``); surface control points are
flat with ``v`` varying fastest. A GNURBS goes out as its exact NURBS
(``to_nurbs()``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._errors import MissingDependencyError, OperationError
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = ["to_geomdl", "from_geomdl"]


def _geomdl() -> tuple[Any, Any]:
    try:
        from geomdl import NURBS, BSpline
    except ImportError:
        raise MissingDependencyError("geomdl is not installed: pip install geomdl") from None
    return BSpline, NURBS


def to_geomdl(obj: Curve | Surface) -> Any:
    """A geomdl curve or surface equal to a gnurbs one.

    Parameters
    ----------
    obj : Curve or Surface
        B-spline: ``geomdl.BSpline.Curve`` / ``Surface``; NURBS (and GNURBS,
        through its exact NURBS): ``geomdl.NURBS.Curve`` / ``Surface``.

    Examples
    --------
    >>> import gnurbs
    >>> g = to_geomdl(gnurbs.circle([0, 0, 0], 2.0))
    >>> [round(x, 12) for x in g.evaluate_single(0.0)]
    [2.0, 0.0, 0.0]
    """
    bspline, nurbs = _geomdl()
    geom = obj.to_nurbs() if obj.is_gnurbs else obj
    cp = np.asarray(geom.control_points, dtype=np.float64)
    if geom.is_rational:
        w = np.asarray(geom.weights, dtype=np.float64)[..., None]
        cp = np.concatenate([cp * w, w], axis=-1)
    mod = nurbs if geom.is_rational else bspline
    if isinstance(geom, Curve):
        g = mod.Curve(normalize_kv=False)
        g.degree = geom.degree
        g.set_ctrlpts(cp.tolist())
        g.knotvector = np.asarray(geom.knots).tolist()
        return g
    g = mod.Surface(normalize_kv=False)
    g.degree_u, g.degree_v = geom.degrees
    nu, nv = geom.n_ctrl
    g.set_ctrlpts(cp.reshape(nu * nv, -1).tolist(), nu, nv)
    g.knotvector_u = np.asarray(geom.knots[0]).tolist()
    g.knotvector_v = np.asarray(geom.knots[1]).tolist()
    return g


def from_geomdl(geometry: Any) -> Curve | Surface:
    """A gnurbs curve or surface equal to a geomdl ``BSpline``/``NURBS`` curve or surface.

    Examples
    --------
    >>> import gnurbs
    >>> c = gnurbs.circle([0, 0, 0], 2.0)
    >>> from_geomdl(to_geomdl(c)).weights.tolist() == c.weights.tolist()
    True
    """
    bspline, nurbs = _geomdl()
    rational = isinstance(geometry, nurbs.Curve | nurbs.Surface)
    if isinstance(geometry, bspline.Curve | nurbs.Curve):
        h = np.asarray(geometry.ctrlptsw if rational else geometry.ctrlpts, dtype=np.float64)
        cp, w = _split(h, rational)
        return Curve(int(geometry.degree), np.asarray(geometry.knotvector), cp, w)
    if isinstance(geometry, bspline.Surface | nurbs.Surface):
        nu, nv = int(geometry.ctrlpts_size_u), int(geometry.ctrlpts_size_v)
        h = np.asarray(geometry.ctrlptsw if rational else geometry.ctrlpts, dtype=np.float64)
        cp, w = _split(h.reshape(nu, nv, -1), rational)
        knots = (np.asarray(geometry.knotvector_u), np.asarray(geometry.knotvector_v))
        return Surface((int(geometry.degree_u), int(geometry.degree_v)), knots, cp, w)
    raise OperationError(
        f"geometry: expected a geomdl BSpline/NURBS Curve or Surface, got {type(geometry).__name__}"
    )


def _split(h: Any, rational: bool) -> tuple[Any, Any]:
    if not rational:
        return h, None
    w = h[..., -1]
    return h[..., :-1] / w[..., None], w
