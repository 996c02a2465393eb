"""gnurbs.interop: every direction checked against the peer library's own evaluation (1e-13).

"to" tests: a random gnurbs curve or surface goes to the peer, which evaluates it at 1,000
parameters; "from" tests: the peer builds its geometry with its own constructors (fitting,
circles, spheres, tori), gnurbs reads it and evaluates at the same parameters.
"""

from __future__ import annotations

import numpy as np
import pytest

import gnurbs
from exchange_common import (
    KINDS,
    curve_params,
    random_curve,
    random_surface,
    scale,
    surface_params,
)
from gnurbs import interop
from gnurbs._errors import OperationError

TOL = 1e-13


def close(a, b, ref):
    np.testing.assert_allclose(np.asarray(a), np.asarray(b), rtol=0, atol=TOL * scale(ref))


# --------------------------------------------------------------------------- OpenCASCADE


def occ_curve_points(h, u):
    out = []
    for x in u.tolist():
        p = h.Value(x)
        out.append([p.X(), p.Y(), p.Z()] if hasattr(p, "Z") else [p.X(), p.Y()])
    return np.array(out)


def occ_surface_points(h, u, v):
    pts = [h.Value(a, b) for a, b in zip(u.tolist(), v.tolist(), strict=True)]
    return np.array([[p.X(), p.Y(), p.Z()] for p in pts])


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("dim", [2, 3])
def test_to_occ_curve(kind, dim):
    rng = np.random.default_rng(11 + dim)
    c = random_curve(rng, kind, dim=dim)
    h = interop.to_occ(c)
    u = curve_params(c)
    close(occ_curve_points(h, u), c.evaluate(u), c.control_points)
    assert h.Degree() == (c.to_nurbs().degree if kind == "gnurbs" else c.degree)


@pytest.mark.parametrize("kind", KINDS)
def test_to_occ_surface(kind):
    s = random_surface(np.random.default_rng(5), kind)
    u, v = surface_params(s)
    close(occ_surface_points(interop.to_occ(s), u, v), s.evaluate(u, v), s.control_points)


def test_from_occ_built_by_occ():
    from OCP.GC import GC_MakeCircle
    from OCP.Geom import Geom_SphericalSurface, Geom_ToroidalSurface
    from OCP.GeomConvert import GeomConvert
    from OCP.gp import gp_Ax2, gp_Ax3, gp_Dir, gp_Pnt

    ax = gp_Ax2(gp_Pnt(1.0, -2.0, 0.5), gp_Dir(0.3, 0.4, 1.0))
    circle = GeomConvert.CurveToBSplineCurve_s(GC_MakeCircle(ax, 1.7).Value())
    c = interop.from_occ(circle)
    assert c.is_rational
    u = np.linspace(*c.domain, 1000)
    close(c.evaluate(u), occ_curve_points(circle, u), c.control_points)
    for geom in (
        Geom_SphericalSurface(gp_Ax3(ax), 1.3),
        Geom_ToroidalSurface(gp_Ax3(ax), 2.0, 0.5),
    ):
        h = GeomConvert.SurfaceToBSplineSurface_s(geom)
        s = interop.from_occ(h)
        u, v = surface_params(s)
        close(s.evaluate(u, v), occ_surface_points(h, u, v), s.control_points)


def test_from_occ_periodic_handle_is_made_non_periodic():
    from OCP.GC import GC_MakeCircle
    from OCP.GeomConvert import GeomConvert
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    circle = GC_MakeCircle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0).Value()
    h = GeomConvert.CurveToBSplineCurve_s(circle)
    h.SetPeriodic()
    assert h.IsPeriodic()
    c = interop.from_occ(h)
    u = np.linspace(*c.domain, 1000)
    close(c.evaluate(u), occ_curve_points(h, u), [2.0])
    assert h.IsPeriodic()  # the caller's handle is untouched
    assert c.is_periodic  # the non-periodic form is the periodic window itself


def test_occ_rejects_what_it_cannot_hold():
    rng = np.random.default_rng(0)
    with pytest.raises(OperationError, match="dim=4"):
        interop.to_occ(random_curve(rng, "nurbs", dim=4))
    with pytest.raises(OperationError, match="maximum B-spline degree 25"):
        interop.to_occ(random_curve(rng, "bspline", degree=26, n_ctrl=27))
    with pytest.raises(OperationError, match="not a B-spline"):
        from OCP.Geom import Geom_Plane
        from OCP.gp import gp_Pln

        interop.from_occ(Geom_Plane(gp_Pln()))


# --------------------------------------------------------------------------- SciPy


@pytest.mark.parametrize("kind", KINDS)
def test_to_scipy_curve_and_surface(kind):
    rng = np.random.default_rng(3)
    c = random_curve(rng, kind)
    s = random_surface(rng, kind)
    u = curve_params(c)
    hc = interop.to_scipy(c, homogeneous=True)(u)
    pc = hc if kind == "bspline" else hc[:, :3] / hc[:, 3:]
    close(pc, c.evaluate(u), c.control_points)
    uu, vv = surface_params(s)
    hs = interop.to_scipy(s, homogeneous=True)(np.stack([uu, vv], axis=1))
    ps = hs if kind == "bspline" else hs[:, :3] / hs[:, 3:]
    close(ps, s.evaluate(uu, vv), s.control_points)
    if kind != "bspline":
        with pytest.raises(OperationError, match="homogeneous=True"):
            interop.to_scipy(c)
    for obj in (c, s):
        back = interop.from_scipy(
            interop.to_scipy(obj, homogeneous=True), n_weight_columns=obj.n_weight_columns
        )
        np.testing.assert_array_equal(back.homogeneous, obj.homogeneous)


def test_from_scipy_built_by_scipy():
    from scipy.interpolate import NdBSpline, make_interp_spline

    rng = np.random.default_rng(8)
    x = np.sort(rng.uniform(0, 4, 12))
    spl = make_interp_spline(x, rng.normal(size=(12, 3)), k=3)
    c = interop.from_scipy(spl)
    u = np.linspace(x[0], x[-1], 1000)
    close(c.evaluate(u), spl(u), spl.c)
    t = (np.r_[0, 0, 0, 0.4, 1, 1, 1], np.r_[0, 0, 0.3, 0.7, 1, 1])
    nd = NdBSpline(t, rng.normal(size=(4, 4, 3)), (2, 1))
    s = interop.from_scipy(nd)
    uu, vv = surface_params(s)
    close(s.evaluate(uu, vv), nd(np.stack([uu, vv], axis=1)), nd.c)


# --------------------------------------------------------------------------- geomdl


@pytest.mark.parametrize("kind", KINDS)
def test_to_geomdl(kind):
    rng = np.random.default_rng(4)
    c, s = random_curve(rng, kind), random_surface(rng, kind)
    u = curve_params(c)
    close(interop.to_geomdl(c).evaluate_list(u.tolist()), c.evaluate(u), c.control_points)
    uu, vv = surface_params(s, 300)
    g = interop.to_geomdl(s)
    close(g.evaluate_list(np.stack([uu, vv], 1).tolist()), s.evaluate(uu, vv), s.control_points)


def test_from_geomdl_built_by_geomdl():
    from geomdl import NURBS, fitting

    rng = np.random.default_rng(9)
    g = fitting.interpolate_curve(rng.normal(size=(9, 3)).tolist(), 3)
    c = interop.from_geomdl(g)
    u = np.linspace(0, 1, 1000)
    close(c.evaluate(u), g.evaluate_list(u.tolist()), c.control_points)
    rational = NURBS.Curve()  # geomdl's own Cartesian-points-plus-weights setters
    rational.degree = 2
    rational.ctrlpts = rng.normal(size=(6, 3)).tolist()
    rational.weights = rng.uniform(0.5, 2.0, 6).tolist()
    rational.knotvector = [0, 0, 0, 0.2, 0.5, 0.6, 1, 1, 1]
    c = interop.from_geomdl(rational)
    assert c.is_rational
    close(c.evaluate(u), rational.evaluate_list(u.tolist()), c.control_points)
    grid = [[i, j, float(np.sin(i + 2 * j))] for i in range(5) for j in range(4)]
    gs = fitting.interpolate_surface(grid, 5, 4, 3, 2)
    s = interop.from_geomdl(gs)
    uu, vv = surface_params(s, 300)
    close(s.evaluate(uu, vv), gs.evaluate_list(np.stack([uu, vv], 1).tolist()), s.control_points)


# --------------------------------------------------------------------------- splipy


@pytest.mark.parametrize("kind", KINDS)
def test_to_splipy(kind):
    rng = np.random.default_rng(6)
    c, s = random_curve(rng, kind), random_surface(rng, kind)
    u = curve_params(c)
    close(interop.to_splipy(c)(u), c.evaluate(u), c.control_points)
    uu, vv = surface_params(s)
    sp = interop.to_splipy(s)
    pts = np.array([sp(a, b) for a, b in zip(uu[:200], vv[:200], strict=True)]).reshape(-1, 3)
    close(pts, s.evaluate(uu[:200], vv[:200]), s.control_points)


def test_from_splipy_built_by_splipy():
    import splipy.curve_factory as cf
    import splipy.surface_factory as sf

    rng = np.random.default_rng(10)
    u = np.linspace(0, 1, 1000)
    # splipy's circle and torus are periodic: splitting at one knot opens them (splipy's own
    # exact operation); the cubic interpolant is open already.
    for sp in (cf.circle(r=2.0).split(0.0), cf.cubic_curve(rng.normal(size=(7, 3)))):
        c = interop.from_splipy(sp)
        a, b = c.domain
        close(c.evaluate(a + (b - a) * u), sp(a + (b - a) * u), c.control_points)
    torus = sf.torus(minor_r=0.5, major_r=2.0).split(0.0, direction=0).split(0.0, direction=1)
    s = interop.from_splipy(torus)
    uu, vv = surface_params(s, 200)
    pts = np.array([torus(a, b) for a, b in zip(uu, vv, strict=True)]).reshape(-1, 3)
    close(s.evaluate(uu, vv), pts, [2.5])
    circle = interop.from_splipy(cf.circle(r=2.0))  # a periodic basis: a periodic curve
    assert circle.is_periodic and circle.seam_continuity == 0
    t = np.linspace(-7, 13, 101)
    close(circle.evaluate(t), cf.circle(r=2.0)(t), [2.0])


def test_gnurbs_goes_out_as_its_exact_nurbs():
    c = random_curve(np.random.default_rng(2), "gnurbs")
    n = c.to_nurbs()
    for to, frm in [
        (interop.to_geomdl, interop.from_geomdl),
        (interop.to_splipy, interop.from_splipy),
        (interop.to_occ, interop.from_occ),
    ]:
        back = frm(to(c))
        assert back.degree == n.degree and not back.is_gnurbs
        u = curve_params(c)
        close(back.evaluate(u), c.evaluate(u), c.control_points)
    assert gnurbs.Curve is type(c)
