"""STEP and IGES through OpenCASCADE, checked by OpenCASCADE itself.

gnurbs -> file -> STEPControl_Reader / IGESControl_Reader: OpenCASCADE's own evaluation at 1,000
parameters against gnurbs' (1e-12; measured: bit-exact poles, weights and knots). OpenCASCADE
-> file -> gnurbs: a lofted surface, a filleted box, a revolved profile and a sphere built by
OpenCASCADE's modelling algorithms; B-spline faces compared at the same parameters, analytic
faces (plane, cylinder, sphere, torus, revolution) by the distance of 1,000 gnurbs points to
OpenCASCADE's surface and by equal areas.
"""

from __future__ import annotations

import numpy as np
import pytest

import gnurbs
from exchange_common import KINDS, curve_params, random_curve, random_surface, scale, surface_params
from gnurbs import io as gio
from gnurbs.interop import to_occ

OCP = pytest.importorskip("OCP")

TOL = 1e-12


def occ_read(path):
    """(faces, free edges) of a file read by OpenCASCADE alone."""
    from OCP.IFSelect import IFSelect_ReturnStatus
    from OCP.IGESControl import IGESControl_Reader
    from OCP.Interface import Interface_Static
    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    # OpenCASCADE splits C0 IGES B-splines at their C0 knots unless told not to.
    reader = STEPControl_Reader() if str(path).endswith(".step") else IGESControl_Reader()
    Interface_Static.SetIVal_s("read.iges.bspline.continuity", 0)
    assert reader.ReadFile(str(path)) == IFSelect_ReturnStatus.IFSelect_RetDone
    reader.TransferRoots()
    faces, edges = [], []
    for i in range(1, reader.NbShapes() + 1):
        shape = reader.Shape(i)
        ex = TopExp_Explorer(shape, TopAbs_FACE)
        while ex.More():
            faces.append(TopoDS.Face(ex.Current()))
            ex.Next()
        ex = TopExp_Explorer(shape, TopAbs_EDGE, TopAbs_FACE)
        while ex.More():
            edges.append(TopoDS.Edge(ex.Current()))
            ex.Next()
    return faces, edges


def face_surface(face):
    from OCP.BRep import BRep_Tool

    return BRep_Tool.Surface_s(face)


def edge_curve(edge):
    from OCP.BRep import BRep_Tool

    return BRep_Tool.Curve_s(edge, 0.0, 0.0)


def values(h, *params):
    pts = [h.Value(*p) for p in zip(*(q.tolist() for q in params), strict=True)]
    return np.array([[p.X(), p.Y(), p.Z()] for p in pts])


def padded(c):
    cp = np.asarray(c.evaluate(curve_params(c)))
    return np.concatenate([cp, np.zeros((cp.shape[0], 3 - cp.shape[1]))], axis=1)


@pytest.mark.parametrize("ext", ["step", "igs"])
def test_written_by_gnurbs_read_by_opencascade(tmp_path, ext):
    rng = np.random.default_rng(21)
    curves = [random_curve(rng, k) for k in KINDS] + [random_curve(rng, "nurbs", dim=2)]
    surfaces = [random_surface(rng, k) for k in KINDS]
    path = gio.save(curves + surfaces, tmp_path / f"parts.{ext}")
    faces, edges = occ_read(path)
    assert (len(faces), len(edges)) == (len(surfaces), len(curves))
    for c, e in zip(curves, edges, strict=True):
        h = edge_curve(e)
        n = c.to_nurbs()
        assert h.Degree() == n.degree and h.NbPoles() == n.n_ctrl
        poles = np.array([[(p := h.Pole(i)).X(), p.Y(), p.Z()] for i in range(1, h.NbPoles() + 1)])
        assert np.array_equal(poles[:, : c.dim], np.asarray(n.control_points))  # bit-exact
        np.testing.assert_allclose(
            values(h, curve_params(c)), padded(c), rtol=0, atol=TOL * scale(c.control_points)
        )
    for s, f in zip(surfaces, faces, strict=True):
        h = face_surface(f)
        n = s.to_nurbs()
        assert (h.UDegree(), h.VDegree()) == n.degrees
        if n.is_rational:
            w = np.array(
                [[h.Weight(i + 1, j + 1) for j in range(n.n_ctrl[1])] for i in range(n.n_ctrl[0])]
            )
            assert np.array_equal(w, np.asarray(n.weights))
        u, v = surface_params(s)
        np.testing.assert_allclose(
            values(h, u, v), s.evaluate(u, v), rtol=0, atol=TOL * scale(s.control_points)
        )


@pytest.mark.parametrize("ext", ["step", "igs"])
def test_gnurbs_is_written_as_its_exact_nurbs_and_says_so(tmp_path, ext):
    s = random_surface(np.random.default_rng(3), "gnurbs", degrees=(2, 1))
    path = gio.save(s, tmp_path / f"g.{ext}")
    text = path.read_text(encoding="latin-1")
    assert "exact NURBS equivalent of a GNURBS" in text
    result = gio.read(path)
    (back,) = result.items
    assert "exact NURBS equivalent of a GNURBS" in result.notes[0]
    n = s.to_nurbs()
    assert back.degrees == n.degrees == (3 * 2, 3 * 1) and not back.is_gnurbs  # k = 3 columns
    u, v = surface_params(s)
    np.testing.assert_allclose(back.evaluate(u, v), s.evaluate(u, v), rtol=0, atol=1e-13 * 3)


# --------------------------------------------------------------------------- built by OpenCASCADE


def occ_models():
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeWire
    from OCP.BRepFilletAPI import BRepFilletAPI_MakeFillet
    from OCP.BRepOffsetAPI import BRepOffsetAPI_ThruSections
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeRevol, BRepPrimAPI_MakeSphere
    from OCP.GC import GC_MakeArcOfCircle, GC_MakeCircle, GC_MakeSegment
    from OCP.gp import gp_Ax1, gp_Ax2, gp_Dir, gp_Pnt
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    loft = BRepOffsetAPI_ThruSections(False, False)  # a smooth B-spline skin through 3 circles
    for z, r in [(0.0, 1.0), (1.0, 1.6), (2.5, 0.8)]:
        circle = GC_MakeCircle(gp_Ax2(gp_Pnt(0, 0, z), gp_Dir(0, 0, 1)), r).Value()
        loft.AddWire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(circle).Edge()).Wire())
    loft.Build()
    box = BRepPrimAPI_MakeBox(2.0, 1.5, 1.0).Shape()
    fillet = BRepFilletAPI_MakeFillet(box)
    ex = TopExp_Explorer(box, TopAbs_EDGE)
    while ex.More():
        fillet.Add(0.2, TopoDS.Edge(ex.Current()))
        ex.Next()
    arc = GC_MakeArcOfCircle(gp_Pnt(1, 0, 0), gp_Pnt(1.5, 0, 0.5), gp_Pnt(1, 0, 1)).Value()
    seg = GC_MakeSegment(gp_Pnt(1, 0, 1), gp_Pnt(0.5, 0, 1.5)).Value()
    wire = BRepBuilderAPI_MakeWire(
        BRepBuilderAPI_MakeEdge(arc).Edge(), BRepBuilderAPI_MakeEdge(seg).Edge()
    ).Wire()
    revol = BRepPrimAPI_MakeRevol(wire, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1))).Shape()
    sphere = BRepPrimAPI_MakeSphere(gp_Pnt(0.5, -1.0, 2.0), 1.25).Shape()
    return {"loft": loft.Shape(), "fillet": fillet.Shape(), "revol": revol, "sphere": sphere}


def occ_write(shape, path):
    from OCP.IGESControl import IGESControl_Writer
    from OCP.STEPControl import STEPControl_AsIs, STEPControl_Writer

    if path.suffix == ".step":
        w = STEPControl_Writer()
        w.Transfer(shape, STEPControl_AsIs)
        w.Write(str(path))
    else:
        w = IGESControl_Writer("MM", 1)
        w.AddShape(shape)
        w.ComputeModel()
        w.Write(str(path))
    return path


def face_area(face):
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    props = GProp_GProps()
    BRepGProp.SurfaceProperties_s(face, props, 1e-10)
    return props.Mass()


def gnurbs_area(s):
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace

    return face_area(BRepBuilderAPI_MakeFace(to_occ(s), 1e-7).Face())


def distance_to(h, points):
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Pnt

    out = []
    for p in points.tolist():
        proj = GeomAPI_ProjectPointOnSurf(gp_Pnt(*p), h)
        out.append(proj.LowerDistance())
    return np.array(out)


@pytest.fixture(scope="module")
def models():
    return occ_models()


@pytest.mark.parametrize("ext", ["step", "igs"])
@pytest.mark.parametrize("name", ["loft", "fillet", "revol", "sphere"])
def test_written_by_opencascade_read_by_gnurbs(tmp_path, models, name, ext):
    from OCP.Geom import Geom_BSplineSurface

    path = occ_write(models[name], tmp_path / f"{name}.{ext}")
    faces, _ = occ_read(path)
    result = gio.read(path)
    assert len(result.items) == len(faces) > 0
    assert not any(result.trimmed)  # these faces are bounded by their parameter rectangles
    n_points = 1000 if name != "fillet" else 100  # 26 faces
    for s, f in zip(result.items, faces, strict=True):
        h = face_surface(f)
        u, v = surface_params(s, n_points)
        pts = np.asarray(s.evaluate(u, v))
        if isinstance(h, Geom_BSplineSurface):
            assert s.domain == (h.Bounds()[:2], h.Bounds()[2:])
            np.testing.assert_allclose(pts, values(h, u, v), rtol=0, atol=TOL * scale(pts))
        else:  # analytic: same surface patch (every point on it, same area)
            assert distance_to(h, pts).max() <= TOL * scale(pts)
            np.testing.assert_allclose(gnurbs_area(s), face_area(f), rtol=1e-7)  # quadrature


@pytest.mark.parametrize("ext", ["step", "igs"])
def test_trimmed_face_loads_its_underlying_surface_with_a_warning(tmp_path, ext):
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    box = BRepPrimAPI_MakeBox(2.0, 2.0, 1.0).Shape()
    hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(1, 1, -1), gp_Dir(0, 0, 1)), 0.5, 3.0).Shape()
    path = occ_write(BRepAlgoAPI_Cut(box, hole).Shape(), tmp_path / f"holed.{ext}")
    with pytest.warns(gio.TrimmedFaceWarning, match="trimming curves dropped"):
        result = gio.read(path)
    # top and bottom faces have the hole: 2 trimmed planes; the 4 sides and the hole's wall not
    assert sum(result.trimmed) == 2
    for s, cut in zip(result.items, result.trimmed, strict=True):
        if cut:  # the underlying plane over the face's 2 x 2 parameter rectangle
            np.testing.assert_allclose(gnurbs_area(s), 4.0, rtol=1e-12)
    with pytest.warns(gio.TrimmedFaceWarning):
        assert len(gio.load(path)) == 7


def test_step_iges_round_trip_precision(tmp_path):
    """Measured: knots, weights and control points come back bit for bit (relative error 0)."""
    rng = np.random.default_rng(0)
    worst = 0.0
    for i in range(20):
        s = random_surface(rng, "nurbs")
        s = gnurbs.Surface(
            s.degrees, s.knots, s.control_points * 10.0 ** rng.uniform(-8, 8), s.weights
        )
        for ext in ("step", "igs"):
            (back,) = gio.read(gio.save(s, tmp_path / f"s{i}.{ext}")).items
            for a, b in [
                (back.control_points, s.control_points),
                (back.weights, s.weights),
                *zip(back.knots, s.knots, strict=True),
            ]:
                a, b = np.asarray(a), np.asarray(b)
                worst = max(worst, float(np.max(np.abs(a - b) / np.maximum(np.abs(b), 1e-300))))
    assert worst <= 1e-15
    assert worst == 0.0  # repr digits: exact
