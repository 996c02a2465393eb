"""3dm through rhino3dm (OpenNURBS), checked by rhino3dm's own evaluation.

gnurbs -> .3dm -> rhino3dm ``File3dm.Read`` and ``PointAt`` at 1,000 parameters (1e-12); rhino3dm
builds a sphere, a revolved profile, a box, a ruled (lofted) surface and a trimmed plane, writes
them, gnurbs reads them; compared with rhino3dm's evaluation of the objects it built.
"""

from __future__ import annotations

import numpy as np
import pytest

from exchange_common import KINDS, curve_params, random_curve, random_surface, scale, surface_params
from gnurbs import FormatError
from gnurbs import io as gio

r3 = pytest.importorskip("rhino3dm")

TOL = 1e-12


def rhino_points(geom, *params):
    pts = [geom.PointAt(*p) for p in zip(*(q.tolist() for q in params), strict=True)]
    return np.array([[p.X, p.Y, p.Z] for p in pts])


def test_written_by_gnurbs_read_by_rhino3dm(tmp_path):
    rng = np.random.default_rng(31)
    curves = [random_curve(rng, k) for k in KINDS]
    surfaces = [random_surface(rng, k) for k in KINDS]
    path = gio.save(curves + surfaces, tmp_path / "parts.3dm")
    model = r3.File3dm.Read(str(path))
    assert len(model.Objects) == 6
    for obj, c in zip(list(model.Objects)[:3], curves, strict=True):
        g = obj.Geometry
        assert isinstance(g, r3.NurbsCurve) and g.Degree == c.to_nurbs().degree
        u = curve_params(c)
        got = rhino_points(g, u)
        np.testing.assert_allclose(got, c.evaluate(u), rtol=0, atol=TOL * scale(c.control_points))
    for obj, s in zip(list(model.Objects)[3:], surfaces, strict=True):
        g = obj.Geometry
        assert isinstance(g, r3.NurbsSurface)
        u, v = surface_params(s)
        got = rhino_points(g, u, v)
        np.testing.assert_allclose(
            got, s.evaluate(u, v), rtol=0, atol=TOL * scale(s.control_points)
        )
    note = list(model.Objects)[2].Attributes.GetUserString("gnurbs")
    assert "exact NURBS equivalent of a GNURBS" in note


def test_gnurbs_round_trip_reads_back_the_exact_nurbs(tmp_path):
    c = random_curve(np.random.default_rng(2), "gnurbs", dim=2)
    result = gio.read(gio.save(c, tmp_path / "c.3dm"))
    (back,) = result.items
    n = c.to_nurbs()
    assert back.dim == 2 and back.degree == n.degree and "GNURBS" in result.notes[0]
    np.testing.assert_array_equal(back.weights, n.weights)
    np.testing.assert_array_equal(back.knots, n.knots)
    # OpenNURBS stores w * P: P comes back to rounding (measured: <= 1 ulp)
    np.testing.assert_allclose(back.control_points, n.control_points, rtol=3e-16, atol=0)
    u = curve_params(c)
    np.testing.assert_allclose(back.evaluate(u), c.evaluate(u), rtol=0, atol=1e-13 * 3)


def rhino_models():
    sphere = r3.Sphere(r3.Point3d(0.5, -1.0, 2.0), 1.25)
    profile = r3.NurbsCurve.Create(
        False, 2, [r3.Point3d(1, 0, 0), r3.Point3d(1.8, 0, 0.5), r3.Point3d(1, 0, 1.2)]
    )
    axis = r3.Line(r3.Point3d(0, 0, 0), r3.Point3d(0, 0, 1))
    revolved = r3.RevSurface.Create(profile, axis, 0.0, 2 * np.pi)
    a = r3.NurbsCurve.Create(False, 3, [r3.Point3d(x, 0, np.sin(x)) for x in range(5)])
    b = r3.NurbsCurve.Create(False, 2, [r3.Point3d(x, 2, np.cos(x)) for x in range(4)])
    ruled = r3.NurbsSurface.CreateRuledSurface(a, b)
    box = r3.Brep.CreateFromBox(r3.Box(r3.BoundingBox(r3.Point3d(0, 0, 0), r3.Point3d(2, 1.5, 1))))
    return {"sphere": sphere, "revolved": revolved, "ruled": ruled, "box": box}


def test_written_by_rhino3dm_read_by_gnurbs(tmp_path):
    models = rhino_models()
    f = r3.File3dm()
    f.Objects.AddSphere(models["sphere"])
    f.Objects.AddSurface(models["revolved"])
    f.Objects.AddSurface(models["ruled"])
    f.Objects.AddBrep(models["box"])
    path = tmp_path / "rhino.3dm"
    assert f.Write(str(path), 0)
    result = gio.read(path)
    assert len(result.items) == 1 + 1 + 1 + 6 and not any(result.trimmed)
    sphere, revolved, ruled, *box = result.items
    # sphere: every point at distance R from the centre, and rhino3dm's own NURBS form
    u, v = surface_params(sphere)
    p = np.asarray(sphere.evaluate(u, v))
    np.testing.assert_allclose(np.linalg.norm(p - [0.5, -1.0, 2.0], axis=1), 1.25, atol=TOL * 3)
    ref = models["sphere"].ToNurbsSurface()
    np.testing.assert_allclose(p, rhino_points(ref, u, v), rtol=0, atol=TOL * 3)
    # revolved: against the RevSurface itself, through rhino3dm's parameter map to its NURBS form
    rev = models["revolved"]
    (a0, a1), (b0, b1) = (rev.Domain(0).T0, rev.Domain(0).T1), (rev.Domain(1).T0, rev.Domain(1).T1)
    rng = np.random.default_rng(1)
    s, t = rng.uniform(a0, a1, 1000), rng.uniform(b0, b1, 1000)
    mapped = [
        rev.GetNurbsFormParameterFromSurfaceParameter(x, y) for x, y in zip(s, t, strict=True)
    ]
    nu = np.array([m[1] for m in mapped])
    nv = np.array([m[2] for m in mapped])
    np.testing.assert_allclose(revolved.evaluate(nu, nv), rhino_points(rev, s, t), atol=TOL * 3)
    u, v = surface_params(ruled)
    np.testing.assert_allclose(
        ruled.evaluate(u, v), rhino_points(models["ruled"], u, v), rtol=0, atol=TOL * 5
    )
    corners = np.unique(
        np.concatenate([np.asarray(b.control_points).reshape(-1, 3) for b in box]), axis=0
    )
    assert {tuple(x) for x in corners} == {
        (x, y, z) for x in (0, 2) for y in (0, 1.5) for z in (0, 1)
    }


def test_trimmed_brep_face_loads_its_underlying_surface(tmp_path):
    circle = r3.Circle(r3.Point3d(0, 0, 0), 1.0).ToNurbsCurve()
    brep = r3.Brep.CreateTrimmedPlane(r3.Plane.WorldXY(), circle)
    f = r3.File3dm()
    f.Objects.AddBrep(brep)
    path = tmp_path / "disk.3dm"
    f.Write(str(path), 0)
    with pytest.warns(gio.TrimmedFaceWarning, match="trimming curves dropped"):
        result = gio.read(path)
    assert result.trimmed == (True,)
    (plane,) = result.items
    np.testing.assert_allclose(np.asarray(plane.control_points)[..., 2], 0.0, atol=0)


def test_an_object_gnurbs_cannot_represent(tmp_path):
    f = r3.File3dm()
    f.Objects.AddPoint(r3.Point3d(1, 2, 3))
    path = tmp_path / "point.3dm"
    f.Write(str(path), 0)
    with pytest.raises(FormatError) as info:
        gio.load(path)
    assert "object 0: a Point is not a curve or a surface" in str(info.value)
