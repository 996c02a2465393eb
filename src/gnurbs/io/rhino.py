"""Rhino ``.3dm`` curves, surfaces and Brep faces through ``rhino3dm`` (OpenNURBS).

OpenNURBS stores ``n_ctrl + degree - 1`` knots (the two outermost knots of the
classic vector are dropped: no basis function over the domain depends on
them) and rational control points homogeneously, ``(w x, w y, w z, w)``; both
are float64, so a round trip is exact. Writing adds each object with the user
text ``gnurbs = "gnurbs item i: ..."`` (what it is: a GNURBS is written as its
exact NURBS equivalent, and 1-D or 2-D curves get zero coordinates up to 3).

Reading: ``NurbsCurve`` / ``NurbsSurface`` as they are, other curves and
surfaces through their exact ``ToNurbsCurve`` / ``ToNurbsSurface``
(OpenNURBS), Breps and extrusions face by face: a face with non-trivial
trimming loads its underlying surface and is flagged as trimmed.
"""

from __future__ import annotations

import os
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from .._errors import FormatError, GnurbsError, MissingDependencyError
from .._guards import atomic_write
from ..core.curve import Curve
from ..core.surface import Surface
from ._formats import ReadResult, checked_file, prepare_for_cad, restore_dim

__all__ = ["write", "read", "rhino_module"]

_KEY = "gnurbs"


def rhino_module() -> ModuleType:
    """The ``rhino3dm`` module, or :class:`MissingDependencyError` saying what to install.

    Returns
    -------
    module
        ``rhino3dm``.
    """
    import importlib

    try:
        return importlib.import_module("rhino3dm")
    except ImportError:
        raise MissingDependencyError(
            "rhino3dm is not installed: pip install 'gnurbs[cad]' (or: pip install rhino3dm)"
        ) from None


def _to_rhino_curve(r: Any, c: Curve) -> Any:
    n, p = c.n_ctrl, c.degree
    out = r.NurbsCurve(3, c.is_rational, p + 1, n)
    for i, x in enumerate(np.asarray(c.knots)[1:-1].tolist()):
        out.Knots[i] = x
    h = _homogeneous4(c)
    for i, row in enumerate(h.tolist()):
        out.Points[i] = r.Point4d(*row)
    return out


def _to_rhino_surface(r: Any, s: Surface) -> Any:
    (nu, nv), (p, q) = s.n_ctrl, s.degrees
    out = r.NurbsSurface.Create(3, s.is_rational, p + 1, q + 1, nu, nv)
    for knots, target in ((s.knots[0], out.KnotsU), (s.knots[1], out.KnotsV)):
        for i, x in enumerate(np.asarray(knots)[1:-1].tolist()):
            target[i] = x
    h = _homogeneous4(s)
    for i in range(nu):
        for j in range(nv):
            out.Points[i, j] = r.Point4d(*h[i, j].tolist())
    return out


def _homogeneous4(g: Curve | Surface) -> Any:
    cp = np.asarray(g.control_points, dtype=np.float64)
    w = np.ones(cp.shape[:-1]) if g.weights is None else np.asarray(g.weights, dtype=np.float64)
    return np.concatenate([cp * w[..., None], w[..., None]], axis=-1)


def write(items: list[Any], path: str | os.PathLike[str]) -> None:
    """Write curves and surfaces to a ``.3dm`` file (see the module docstring).

    Parameters
    ----------
    items : list of Curve and Surface
    path : str or os.PathLike
        Written atomically.
    """
    r = rhino_module()
    model = r.File3dm()
    for i, obj in enumerate(items):
        geom, text = prepare_for_cad(obj, path, i)
        rg = _to_rhino_curve(r, geom) if isinstance(geom, Curve) else _to_rhino_surface(r, geom)
        if not rg.IsValid:
            raise FormatError(f"{path}: item {i}: OpenNURBS rejects it as invalid geometry")
        attributes = r.ObjectAttributes()
        attributes.SetUserString(_KEY, text)
        rg.SetUserString(_KEY, text)
        if isinstance(geom, Curve):
            model.Objects.AddCurve(rg, attributes)
        else:
            model.Objects.AddSurface(rg, attributes)

    def write_tmp(tmp: Path) -> None:
        if not model.Write(str(tmp), 0):
            raise FormatError(f"{path}: rhino3dm could not write the file")

    atomic_write(path, write_tmp)


def _knots(rk: Any) -> Any:
    k = np.array([rk[i] for i in range(len(rk))], dtype=np.float64)
    return np.concatenate([k[:1], k, k[-1:]])


def _cyclic_ends(knots: Any, degree: int) -> Any:
    """OpenNURBS drops the two outer knots; for a periodic curve they follow the period.

    ``knots[0] = knots[L] - T`` and ``knots[-1] = knots[-1 - L] + T`` (they do not
    change the geometry on the domain); the result is only used when the data
    are then periodic (:attr:`gnurbs.Curve.is_periodic`).
    """
    k = np.array(knots, dtype=np.float64)
    n = k.size - degree - 1
    a, b = k[degree], k[n]
    n_period = int(np.count_nonzero((k >= a) & (k < b)))
    if degree < 1 or not degree + 1 <= n_period < n:
        return k
    k[0] = min(k[n_period] - (b - a), k[1])
    k[-1] = max(k[-1 - n_period] + (b - a), k[-2])
    return k


def curve_from_rhino(nc: Any) -> Curve:
    """The exact gnurbs curve of a rhino3dm ``NurbsCurve``.

    Parameters
    ----------
    nc : rhino3dm.NurbsCurve

    Returns
    -------
    Curve
    """
    pts = [nc.Points[i] for i in range(len(nc.Points))]
    h = np.array([[p.X, p.Y, p.Z, p.W] for p in pts], dtype=np.float64)
    w = h[:, 3] if nc.IsRational else None
    cp = h[:, :3] / h[:, 3:] if nc.IsRational else h[:, :3]
    p, knots = int(nc.Order) - 1, _knots(nc.Knots)
    closed = Curve(p, _cyclic_ends(knots, p), cp, w)
    return closed if closed.is_periodic else Curve(p, knots, cp, w)


def surface_from_rhino(ns: Any) -> Surface:
    """The exact gnurbs surface of a rhino3dm ``NurbsSurface``.

    Parameters
    ----------
    ns : rhino3dm.NurbsSurface

    Returns
    -------
    Surface
    """
    nu, nv = int(ns.Points.CountU), int(ns.Points.CountV)
    h = np.empty((nu, nv, 4))
    for i in range(nu):
        for j in range(nv):
            p = ns.Points.GetControlPoint(i, j)
            h[i, j] = (p.X, p.Y, p.Z, p.W)
    rational = bool(ns.IsRational)
    cp = h[..., :3] / h[..., 3:] if rational else h[..., :3]
    knots = (_knots(ns.KnotsU), _knots(ns.KnotsV))
    degrees = (int(ns.OrderU) - 1, int(ns.OrderV) - 1)
    w = h[..., 3] if rational else None
    cyclic = tuple(_cyclic_ends(k, d) for k, d in zip(knots, degrees, strict=True))
    closed = Surface(degrees, (cyclic[0], cyclic[1]), cp, w).is_periodic
    out = tuple(c if f else k for k, c, f in zip(knots, cyclic, closed, strict=True))
    return Surface(degrees, (out[0], out[1]), cp, w)


def _brep_faces(brep: Any) -> list[tuple[Any, bool]]:
    out = []
    for i in range(len(brep.Faces)):
        face = brep.Faces[i]
        single = face.DuplicateFace(False)
        trimmed = not bool(single.IsSurface) if single is not None else True
        out.append((face.UnderlyingSurface().ToNurbsSurface(), trimmed))
    return out


def _geometries(r: Any, geometry: Any, where: str) -> list[tuple[Any, bool]]:
    """``(NurbsCurve or NurbsSurface, trimmed)`` of one 3dm object's geometry."""
    if isinstance(geometry, r.NurbsCurve | r.NurbsSurface):
        return [(geometry, False)]
    if isinstance(geometry, r.Brep):
        return _brep_faces(geometry)
    if isinstance(geometry, r.Extrusion):
        return _brep_faces(geometry.ToBrep(False))
    if isinstance(geometry, r.Curve):
        return [(geometry.ToNurbsCurve(), False)]
    if isinstance(geometry, r.Surface):
        return [(geometry.ToNurbsSurface(), False)]
    raise FormatError(
        f"{where}: a {type(geometry).__name__} is not a curve or a surface gnurbs can represent"
    )


def read(path: str | os.PathLike[str]) -> ReadResult:
    """Every curve, surface and Brep face of a ``.3dm`` file, as a :class:`ReadResult`.

    Parameters
    ----------
    path : str or os.PathLike
        A Rhino file (``.3dm``).

    Returns
    -------
    ReadResult
    """
    r = rhino_module()
    p, _ = checked_file(path, "3dm", read=False)
    model = r.File3dm.Read(str(p))
    if model is None:
        raise FormatError(f"{p}: rhino3dm cannot parse this 3dm file (truncated or another format)")
    items, trimmed, notes = [], [], []
    for k in range(len(model.Objects)):
        obj = model.Objects[k]
        where = f"{p}: object {k}"
        note = obj.Attributes.GetUserString(_KEY) or obj.Geometry.GetUserString(_KEY) or ""
        note = note.split(": ", 1)[1] if note.startswith("gnurbs item ") else note
        for geom, cut in _geometries(r, obj.Geometry, where):
            if geom is None:
                raise FormatError(f"{where}: OpenNURBS gives no NURBS form of it")
            try:
                g = (
                    curve_from_rhino(geom)
                    if isinstance(geom, r.NurbsCurve)
                    else surface_from_rhino(geom)
                )
            except GnurbsError as exc:
                raise FormatError(f"{where}: {exc}") from None
            items.append(restore_dim(g, note))
            trimmed.append(cut)
            notes.append(note or type(obj.Geometry).__name__)
    if not items:
        raise FormatError(f"{p}: the 3dm file holds no curve or surface")
    return ReadResult(tuple(items), tuple(trimmed), tuple(notes), "3dm")
