"""OpenCASCADE shapes to and from gnurbs geometry (shared by STEP and IGES).

Reading a shape: every face gives the NURBS of its surface over the face's
parameter rectangle (``GeomConvert.SurfaceToBSplineSurface`` on a
``Geom_RectangularTrimmedSurface``: exact for B-spline, Bezier, plane,
cylinder, cone, sphere, torus, revolution and extrusion surfaces, Piegl &
Tiller Ch. 7-8); a face whose area is less than that rectangle's (holes,
non-rectangular boundaries) is *trimmed*: its underlying surface is kept and
the trimming curves are dropped (flagged and warned by the caller). Edges that
belong to no face give their curve over the edge's range.
"""

from __future__ import annotations

from typing import Any

from .._errors import FormatError
from ..core.curve import Curve
from ..core.surface import Surface
from ..interop._occ import from_occ, occ_module, to_occ

__all__ = ["shape_of", "read_shape", "read_with"]

_EDGE_TOLERANCE = 1e-7


def shape_of(geom: Curve | Surface) -> Any:
    """A TopoDS edge (curve) or face (surface) on the exact OpenCASCADE B-spline of ``geom``."""
    mk = occ_module("BRepBuilderAPI")
    h = to_occ(geom)
    if isinstance(geom, Curve):
        return mk.BRepBuilderAPI_MakeEdge(h).Edge()
    return mk.BRepBuilderAPI_MakeFace(h, _EDGE_TOLERANCE).Face()


def _is_trimmed(face: Any, bounds: tuple[float, ...]) -> bool:
    """Whether a face is less than its parameter rectangle.

    Untrimmed: one wire, and every edge of it runs along a side of the
    rectangle (its parameter-space curve keeps ``u`` or ``v`` at a bound), as
    the boundary, seam and collapsed pole edges of a full patch do.
    """
    topexp, topabs, topods = occ_module("TopExp"), occ_module("TopAbs"), occ_module("TopoDS")
    brep = occ_module("BRep").BRep_Tool
    wires = topexp.TopExp_Explorer(face, topabs.TopAbs_WIRE)
    n_wires = 0
    while wires.More():
        n_wires += 1
        wires.Next()
    if n_wires != 1:
        return True
    u0, u1, v0, v1 = bounds
    tol_u, tol_v = 1e-9 * max(u1 - u0, 1e-300), 1e-9 * max(v1 - v0, 1e-300)
    edges = topexp.TopExp_Explorer(face, topabs.TopAbs_EDGE)
    while edges.More():
        edge = topods.TopoDS.Edge(edges.Current())
        pc = brep.CurveOnSurface_s(edge, face, 0.0, 0.0)
        if pc is None:
            return True
        a, b = brep.Range_s(edge, face)
        pts = [pc.Value(a + (b - a) * t) for t in (0.0, 0.25, 0.5, 0.75, 1.0)]
        us, vs = [p.X() for p in pts], [p.Y() for p in pts]
        on_u = any(all(abs(x - side) <= tol_u for x in us) for side in (u0, u1))
        on_v = any(all(abs(y - side) <= tol_v for y in vs) for side in (v0, v1))
        if not (on_u or on_v):
            return True
        edges.Next()
    return False


def _clip(surf: Any, u0: float, u1: float, v0: float, v1: float) -> tuple[float, ...]:
    """Face bounds inside the surface's own bounds (they may overshoot by rounding)."""
    su0, su1, sv0, sv1 = surf.Bounds()
    if surf.IsUPeriodic():
        u1 = min(u1, u0 + surf.UPeriod())
    else:
        u0, u1 = max(u0, su0), min(u1, su1)
    if surf.IsVPeriodic():
        v1 = min(v1, v0 + surf.VPeriod())
    else:
        v0, v1 = max(v0, sv0), min(v1, sv1)
    return u0, u1, v0, v1


def _face(face: Any) -> tuple[Surface, bool, str]:
    geom, brep, tools = occ_module("Geom"), occ_module("BRep"), occ_module("BRepTools")
    conv = occ_module("GeomConvert")
    surf = brep.BRep_Tool.Surface_s(face)
    kind = type(surf).__name__
    raw = tools.BRepTools.UVBounds_s(face)
    u0, u1, v0, v1 = _clip(surf, *raw)
    if isinstance(surf, geom.Geom_BSplineSurface):
        h = surf.Copy()
        fu0, fu1, fv0, fv1 = h.Bounds()
        if (u0, u1, v0, v1) != (fu0, fu1, fv0, fv1):
            h.Segment(u0, u1, v0, v1)
    else:
        rect = geom.Geom_RectangularTrimmedSurface(surf, u0, u1, v0, v1)
        h = conv.GeomConvert.SurfaceToBSplineSurface_s(rect)
    trimmed = _is_trimmed(face, raw)
    out = from_occ(h)
    assert isinstance(out, Surface)
    return out, trimmed, kind


def _edge(edge: Any) -> Curve:
    geom, brep, conv = occ_module("Geom"), occ_module("BRep"), occ_module("GeomConvert")
    curve = brep.BRep_Tool.Curve_s(edge, 0.0, 0.0)
    a, b = brep.BRep_Tool.Range_s(edge)
    trimmed = geom.Geom_TrimmedCurve(curve, a, b)
    h = conv.GeomConvert.CurveToBSplineCurve_s(trimmed)
    out = from_occ(h)
    assert isinstance(out, Curve)
    return out


def read_shape(shape: Any, path: Any) -> list[tuple[Curve | Surface, bool, str]]:
    """``(geometry, trimmed, entity)`` for every face, then every free edge, of ``shape``."""
    topexp, topabs = occ_module("TopExp"), occ_module("TopAbs")
    topods = occ_module("TopoDS")
    out: list[tuple[Curve | Surface, bool, str]] = []
    explorer = topexp.TopExp_Explorer(shape, topabs.TopAbs_FACE)
    index = 0
    while explorer.More():
        face = topods.TopoDS.Face(explorer.Current())
        try:
            out.append(_face(face))
        except Exception as exc:  # OpenCASCADE's exceptions share no usable base class
            raise FormatError(
                f"{path}: face {index}: its surface cannot be represented as a NURBS: {exc}"
            ) from None
        index += 1
        explorer.Next()
    explorer = topexp.TopExp_Explorer(shape, topabs.TopAbs_EDGE, topabs.TopAbs_FACE)
    index = 0
    while explorer.More():
        edge = topods.TopoDS.Edge(explorer.Current())
        try:
            out.append((_edge(edge), False, "edge"))
        except Exception as exc:
            raise FormatError(
                f"{path}: edge {index}: its curve cannot be represented as a NURBS: {exc}"
            ) from None
        index += 1
        explorer.Next()
    return out


def read_with(reader: Any, path: Any, kind: str) -> list[tuple[Curve | Surface, bool, str]]:
    """Read a file with an OpenCASCADE reader: ``read_shape`` of every root it transfers.

    Parameters
    ----------
    reader : STEPControl_Reader or IGESControl_Reader
        A reader with its options already set.
    path : pathlib.Path
        The file (named in the messages).
    kind : str
        The format's name in the messages (``"STEP"``, ``"IGES"``).

    Returns
    -------
    list of (Curve or Surface, bool, str)
        ``(geometry, trimmed, entity)`` for every face and free edge, at least one.

    Raises
    ------
    FormatError
        When OpenCASCADE cannot parse the file, reports failed entities, or the
        file holds no curve or surface.
    """
    done = occ_module("IFSelect").IFSelect_ReturnStatus.IFSelect_RetDone
    if reader.ReadFile(str(path)) != done:
        raise FormatError(f"{path}: OpenCASCADE cannot parse this {kind} file")
    if not reader.WS().ModelCheckList(False).IsEmpty(True):
        raise FormatError(f"{path}: malformed {kind} data (OpenCASCADE reports failed entities)")
    reader.TransferRoots()
    found: list[tuple[Curve | Surface, bool, str]] = []
    for i in range(1, reader.NbShapes() + 1):
        found.extend(read_shape(reader.Shape(i), path))
    if not found:
        raise FormatError(f"{path}: the {kind} file holds no curve or surface gnurbs can read")
    return found
