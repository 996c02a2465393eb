"""Tests of gnurbs.shapes against closed forms.

Every asserted number comes from the geometry itself (implicit equations,
curvatures of circles, spheres, cylinders and tori, arc lengths ``r * sweep``,
rotation formulas), never from the code's own output.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from gnurbs import Curve
from gnurbs._errors import (
    ControlPointError,
    DegreeError,
    OperationError,
    ParameterError,
    ShapeError,
)
from gnurbs.shapes import (
    arc,
    circle,
    cylinder,
    ellipse,
    line,
    periodic_curve,
    polyline,
    revolve,
    sphere,
    torus,
)

SETTINGS = settings(derandomize=True, deadline=None, max_examples=25)

coord = st.floats(-2.0, 2.0, allow_nan=False)
radius_st = st.floats(0.25, 4.0, allow_nan=False)
vec3 = st.tuples(coord, coord, coord)
vec2 = st.tuples(coord, coord)


def _unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


def _frame(normal, x_axis):
    """Reference frame: x_axis projected orthogonal to normal, y = n x x."""
    n = _unit(normal)
    x = np.asarray(x_axis, dtype=np.float64)
    x = _unit(x - (x @ n) * n)
    return n, x, np.cross(n, x)


def _rotate(points, axis_point, axis_direction, angle):
    """Rodrigues rotation of points about an axis (independent reference)."""
    k = _unit(axis_direction)
    p = np.asarray(points, dtype=np.float64) - axis_point
    c, s = math.cos(angle), math.sin(angle)
    return axis_point + p * c + np.cross(k, p) * s + np.outer(p @ k, k) * (1 - c)


def _axial(points, axis_point, axis_direction):
    """(axial coordinate, distance to the axis) of points."""
    d = _unit(axis_direction)
    rel = np.asarray(points) - axis_point
    s = rel @ d
    rho = np.linalg.norm(rel - s[..., None] * d, axis=-1)
    return s, rho


# Parameters that include the ends, the knots of 3- and 4-arc circles and random values.
_RNG = np.random.default_rng(20261213)
U_RANDOM = np.concatenate([[0.0, 0.25, 0.5, 0.75, 1.0, 1 / 3, 2 / 3], _RNG.uniform(0, 1, 3000)])
GRID = np.unique(np.concatenate([np.linspace(0, 1, 33), [1 / 3, 2 / 3, 1e-9, 1 - 1e-9]]))


# -- line, polyline ----------------------------------------------------------------------------
def test_line_is_the_affine_segment() -> None:
    a, b = np.array([1.0, -2.0, 0.5]), np.array([-3.0, 4.0, 2.0])
    c = line(a, b)
    assert c.degree == 1 and c.domain == (0.0, 1.0) and not c.is_rational
    t = np.linspace(0, 1, 11)
    np.testing.assert_allclose(c.evaluate(t), (1 - t)[:, None] * a + t[:, None] * b, atol=1e-15)
    assert c.arc_length() == pytest.approx(float(np.linalg.norm(b - a)), rel=1e-14)


def test_line_validation() -> None:
    with pytest.raises(ControlPointError, match="start"):
        line([np.nan, 0], [1, 1])
    with pytest.raises(ShapeError, match="same length"):
        line([0, 0], [1, 1, 1])
    with pytest.raises(ControlPointError, match="differ"):
        line([1, 2], [1, 2])


def test_polyline_uniform_interpolates_vertices() -> None:
    pts = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 3.0], [-1.0, 3.0], [-1.0, 3.0]])
    c = polyline(pts)
    t = np.arange(len(pts)) / (len(pts) - 1)
    np.testing.assert_allclose(c.evaluate(t), pts, atol=1e-15)
    # halfway between vertices: the midpoint
    np.testing.assert_allclose(
        c.evaluate((t[:-1] + t[1:]) / 2), (pts[:-1] + pts[1:]) / 2, atol=1e-15
    )


def test_polyline_chord_length_has_constant_speed() -> None:
    pts = np.array([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0], [3.0, 4.0, 12.0], [0.0, 0.0, 12.0]])
    c = polyline(pts, parameterization="chord_length")
    seg = np.array([5.0, 12.0, 5.0])
    total = 22.0
    t = np.concatenate([[0.0], np.cumsum(seg) / total])
    np.testing.assert_allclose(c.evaluate(t), pts, atol=1e-14)
    u = np.linspace(0, 1, 101)
    speed = np.linalg.norm(c.derivatives(u, 1)[1], axis=1)
    np.testing.assert_allclose(speed, total, rtol=1e-14)
    assert c.arc_length() == pytest.approx(total, rel=1e-14)


def test_polyline_validation() -> None:
    with pytest.raises(ParameterError, match="parameterization"):
        polyline([[0, 0], [1, 1]], parameterization="centripetal")  # type: ignore[arg-type]
    with pytest.raises(ControlPointError, match="distinct consecutive"):
        polyline([[0, 0], [1, 1], [1, 1]], parameterization="chord_length")
    with pytest.raises(ControlPointError, match="points"):
        polyline([[0, 0]])
    with pytest.raises(ControlPointError, match="points"):
        polyline([[0, 0], [np.inf, 1]])


# -- circles and arcs --------------------------------------------------------------------------
@SETTINGS
@given(center=vec3, radius=radius_st, normal=vec3, x_axis=vec3, n_arcs=st.sampled_from([3, 4, 5]))
def test_circle_3d_radius_plane_and_start(center, radius, normal, x_axis, n_arcs) -> None:
    assume(np.linalg.norm(normal) > 0.1)
    nn = _unit(normal)
    assume(np.linalg.norm(np.asarray(x_axis) - (np.asarray(x_axis) @ nn) * nn) > 0.1)
    n, x, y = _frame(normal, x_axis)
    c = np.asarray(center)
    cv = circle(c, radius, normal, x_axis=x_axis, n_arcs=n_arcs)
    assert cv.degree == 2 and cv.n_ctrl == 2 * n_arcs + 1 and cv.is_closed
    p = cv.evaluate(U_RANDOM)
    scale = radius + np.linalg.norm(c)
    err = np.abs(np.linalg.norm(p - c, axis=1) - radius)
    assert err.max() <= 1e-14 * radius  # relative to the radius, centers up to 3.5 r away
    assert np.abs((p - c) @ n).max() <= 1e-14 * scale
    # the knots i / n_arcs sit at the angles 2 pi i / n_arcs from x_axis
    ang = 2 * np.pi * np.arange(n_arcs + 1) / n_arcs
    ref = c + radius * (np.cos(ang)[:, None] * x + np.sin(ang)[:, None] * y)
    np.testing.assert_allclose(cv.evaluate(np.arange(n_arcs + 1) / n_arcs), ref, atol=4e-15 * scale)


@SETTINGS
@given(center=vec2, radius=radius_st)
def test_circle_2d_radius_and_curvature(center, radius) -> None:
    c = np.asarray(center)
    cv = circle(c, radius)
    assert cv.dim == 2 and cv.n_ctrl == 9
    p = cv.evaluate(U_RANDOM)
    err = np.abs(np.linalg.norm(p - c, axis=1) - radius) / radius
    assert err.max() <= 1e-14
    k = cv.curvature(U_RANDOM[:500])
    np.testing.assert_allclose(k * radius, 1.0, rtol=0, atol=1e-12)
    # counterclockwise: (P - c) x C' > 0
    d = cv.derivatives(U_RANDOM[:500], 1)
    rel = d[0] - c
    assert np.all(rel[:, 0] * d[1][:, 1] - rel[:, 1] * d[1][:, 0] > 0)


def test_circle_is_exact_in_radius_with_unit_data() -> None:
    """The unit circle at the origin: relative radius error within 1e-14 at 3000 parameters."""
    for n_arcs in (3, 4, 7):
        p = circle([0.0, 0.0, 0.0], 1.0, n_arcs=n_arcs).evaluate(U_RANDOM)
        assert np.abs(np.linalg.norm(p, axis=1) - 1).max() <= 1e-14


def test_circle_forms_and_curvature_3d() -> None:
    cv = circle([1.0, -1.0, 2.0], 0.75, [1.0, 2.0, 2.0])
    k = cv.curvature(U_RANDOM[:1000])
    np.testing.assert_allclose(k, 1 / 0.75, rtol=1e-12)
    assert cv.arc_length() == pytest.approx(2 * np.pi * 0.75, rel=1e-12)
    # the 9-point circle: weights 1, sqrt(2)/2 alternately; the 7-point circle: 1, 1/2
    w9 = np.asarray(circle([0, 0], 1).weights)
    np.testing.assert_allclose(w9[1::2], math.sqrt(0.5), rtol=1e-15)
    w7 = np.asarray(circle([0, 0], 1, n_arcs=3).weights)
    np.testing.assert_allclose(w7[1::2], 0.5, rtol=1e-15)
    np.testing.assert_allclose(w7[0::2], 1.0, rtol=0)
    # the default frame of the default normal is the xy plane starting at +x
    np.testing.assert_allclose(circle([0, 0, 0], 2).evaluate([0.0, 0.25]), [[2, 0, 0], [0, 2, 0]])


@SETTINGS
@given(
    center=vec2,
    radius=radius_st,
    start=st.floats(-7.0, 7.0, allow_nan=False),
    sweep=st.floats(-2 * np.pi, 2 * np.pi, allow_nan=False).filter(lambda s: abs(s) > 1e-3),
)
def test_arc_end_points_length_and_radius(center, radius, start, sweep) -> None:
    c = np.asarray(center)
    end = start + sweep
    a = arc(c, radius, start, end)
    scale = radius + np.linalg.norm(c)
    ref = c + radius * np.array([[np.cos(start), np.sin(start)], [np.cos(end), np.sin(end)]])
    np.testing.assert_allclose(a.evaluate([0.0, 1.0]), ref, rtol=0, atol=4e-15 * scale)
    # A7.1: one Bezier arc per started quarter turn
    n_arcs = max(1, math.ceil(abs(end - start) / (np.pi / 2) - 1e-12))
    assert a.n_ctrl == 2 * n_arcs + 1
    assert a.arc_length() == pytest.approx(radius * abs(end - start), rel=1e-12)
    p = a.evaluate(U_RANDOM[:1000])
    err = np.abs(np.linalg.norm(p - c, axis=1) - radius)
    assert err.max() <= 1e-14 * radius
    # orientation: counterclockwise for a positive sweep, clockwise for a negative one
    d = a.derivatives(U_RANDOM[:200], 1)
    rel = d[0] - c
    cross = rel[:, 0] * d[1][:, 1] - rel[:, 1] * d[1][:, 0]
    assert np.all(np.sign(cross) == np.sign(sweep))


@pytest.mark.parametrize("sweep", [0.3, np.pi / 2, -1.2])
def test_single_segment_arc_midpoint_on_bisector(sweep) -> None:
    """A symmetric rational quadratic Bezier arc passes the bisector at t = 1/2."""
    a = arc([0.0, 0.0, 0.0], 2.0, 0.4, 0.4 + sweep, normal=[0, 0, 1])
    assert a.n_ctrl == 3
    mid = 0.4 + sweep / 2
    np.testing.assert_allclose(
        a.evaluate([0.5])[0], [2 * np.cos(mid), 2 * np.sin(mid), 0], atol=1e-15
    )


def test_arc_3d_in_frame() -> None:
    n, x, y = _frame([0.0, 1.0, 1.0], [1.0, 0.0, 0.0])
    c = np.array([0.5, 0.25, -1.0])
    a = arc(c, 1.5, -0.5, 2.5, normal=[0, 1, 1], x_axis=[1, 0, 0])
    ang = np.array([-0.5, 2.5])
    ref = c + 1.5 * (np.cos(ang)[:, None] * x + np.sin(ang)[:, None] * y)
    np.testing.assert_allclose(a.evaluate([0.0, 1.0]), ref, atol=1e-15)
    np.testing.assert_allclose(a.curvature(U_RANDOM[:300]), 1 / 1.5, rtol=1e-12)
    assert a.arc_length() == pytest.approx(1.5 * 3.0, rel=1e-12)


def test_full_sweep_arc_is_closed() -> None:
    a = arc([0.0, 0.0], 1.0, 1.0, 1.0 + 2 * np.pi)
    assert a.n_ctrl == 9 and a.is_closed


def test_circle_and_arc_validation() -> None:
    with pytest.raises(ParameterError, match="radius"):
        circle([0, 0], 0.0)
    with pytest.raises(ParameterError, match="radius"):
        circle([0, 0], -1.0)
    with pytest.raises(ParameterError, match="radius"):
        circle([0, 0], np.nan)
    with pytest.raises(ParameterError, match="center"):
        circle([np.nan, 0, 0], 1.0)
    with pytest.raises(ShapeError, match="center"):
        circle([0, 0, 0, 0], 1.0)
    with pytest.raises(ParameterError, match="normal"):
        circle([0, 0, 0], 1.0, [0, 0, 0])
    with pytest.raises(ParameterError, match="normal"):
        circle([0, 0, 0], 1.0, [0, np.nan, 1])
    with pytest.raises(ShapeError, match="normal"):
        circle([0, 0], 1.0, [0, 0, 1])
    with pytest.raises(ParameterError, match="parallel"):
        circle([0, 0, 0], 1.0, [0, 0, 1], x_axis=[0, 0, 2])
    with pytest.raises(ParameterError, match="n_arcs"):
        circle([0, 0], 1.0, n_arcs=2)
    with pytest.raises(ParameterError, match="end_angle - start_angle"):
        arc([0, 0], 1.0, 1.0, 1.0)
    with pytest.raises(ParameterError, match="end_angle - start_angle"):
        arc([0, 0], 1.0, 0.0, 7.0)
    with pytest.raises(ParameterError, match="start_angle"):
        arc([0, 0], 1.0, np.nan, 1.0)
    with pytest.raises(ParameterError, match="radius"):
        arc([0, 0], 0.0, 0.0, 1.0)


# -- ellipse -----------------------------------------------------------------------------------
@SETTINGS
@given(
    center=vec3,
    axes=st.tuples(radius_st, radius_st),
    normal=vec3,
    major_axis=vec3,
)
def test_ellipse_implicit_equation(center, axes, normal, major_axis) -> None:
    assume(np.linalg.norm(normal) > 0.1)
    nn = _unit(normal)
    assume(np.linalg.norm(np.asarray(major_axis) - (np.asarray(major_axis) @ nn) * nn) > 0.1)
    n, x, y = _frame(normal, major_axis)
    a, b = max(axes), min(axes)
    c = np.asarray(center)
    e = ellipse(c, a, b, normal=normal, major_axis=major_axis)
    p = e.evaluate(U_RANDOM) - c
    xs, ys = p @ x / a, p @ y / b
    scale = 1 + np.linalg.norm(c) / b
    assert np.abs(xs**2 + ys**2 - 1).max() <= 1e-14 * scale
    assert np.abs(p @ n).max() <= 1e-14 * (a + np.linalg.norm(c))
    ref = c + np.array([a * x, b * y, -a * x, -b * y])
    np.testing.assert_allclose(
        e.evaluate([0, 0.25, 0.5, 0.75]), ref, atol=4e-15 * (a + np.linalg.norm(c))
    )


def test_ellipse_2d_and_validation() -> None:
    e = ellipse([1.0, 2.0], 3.0, 0.5, major_axis=[1.0, 1.0])
    x = _unit([1.0, 1.0])
    y = np.array([-x[1], x[0]])
    p = e.evaluate(U_RANDOM) - [1.0, 2.0]
    assert np.abs((p @ x / 3.0) ** 2 + (p @ y / 0.5) ** 2 - 1).max() <= 1e-14 * 10
    with pytest.raises(ParameterError, match="minor_radius"):
        ellipse([0, 0], 1.0, 2.0)
    with pytest.raises(ParameterError, match="minor_radius"):
        ellipse([0, 0], 1.0, 0.0)
    with pytest.raises(ParameterError, match="major_axis"):
        ellipse([0, 0], 1.0, 0.5, major_axis=[0, 0])


# -- periodic curves ---------------------------------------------------------------------------
@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
def test_periodic_curve_is_closed_and_smooth(degree, kind) -> None:
    rng = np.random.default_rng(degree)
    n = degree + 4
    cp = rng.normal(size=(n, 3))
    w = {"bspline": None, "nurbs": rng.uniform(0.5, 2, n), "gnurbs": rng.uniform(0.5, 2, (n, 3))}
    c = periodic_curve(degree, cp, w[kind])
    assert c.n_ctrl == n + degree and c.domain == (0.0, 1.0) and c.is_closed
    d = c.derivatives([0.0, 1.0], degree - 1)  # (degree, 2, 3)
    for k in range(degree):
        scale = max(1.0, float(np.abs(d[k]).max()))
        np.testing.assert_allclose(d[k, 0], d[k, 1], rtol=0, atol=1e-12 * scale)


def test_periodic_curve_matches_naive_cyclic_bspline() -> None:
    """Uniform cubic periodic B-spline: C(j / n) = (P_{j} + 4 P_{j+1} + P_{j+2}) / 6 cyclically."""
    rng = np.random.default_rng(7)
    n = 6
    cp = rng.normal(size=(n, 2))
    c = periodic_curve(3, cp)
    j = np.arange(n + 1)
    ref = (cp[j % n] + 4 * cp[(j + 1) % n] + cp[(j + 2) % n]) / 6
    np.testing.assert_allclose(c.evaluate(j / n), ref, atol=1e-14)


def test_periodic_curve_validation() -> None:
    with pytest.raises(DegreeError, match="degree"):
        periodic_curve(0, [[0, 0], [1, 0]])
    with pytest.raises(ControlPointError, match="degree \\+ 1"):
        periodic_curve(3, [[0, 0], [1, 0], [1, 1]])
    with pytest.raises(ShapeError, match="weights"):
        periodic_curve(2, [[0, 0], [1, 0], [1, 1]], [1.0, 1.0])
    with pytest.raises(ControlPointError, match="control_points"):
        periodic_curve(2, [[0, 0], [1, np.nan], [1, 1]])


# -- revolve -----------------------------------------------------------------------------------
def _line_rho2(s, a_rel, direction, d):
    """Squared distance to the axis of the revolved line, as a function of the axial coordinate."""
    t = (s - a_rel @ d) / (direction @ d)
    q = a_rel[None, :] + t[:, None] * direction[None, :]
    return np.sum(q * q, axis=1) - s**2


@pytest.mark.parametrize(
    "start,end",
    [
        ([1.0, 0.0, 0.0], [1.0, 0.0, 2.0]),  # cylinder
        ([0.0, 0.0, 0.0], [1.0, 0.0, 2.0]),  # cone through the apex
        ([0.5, 0.0, -1.0], [2.0, 0.0, 1.0]),  # truncated cone
        ([1.0, -1.0, 0.0], [1.0, 1.0, 1.0]),  # skew line: hyperboloid of one sheet
    ],
)
def test_revolve_line_implicit_surface(start, end) -> None:
    axis_point = np.array([0.2, -0.1, 0.3])
    axis_direction = np.array([0.1, 0.2, 1.0])
    a, b = np.asarray(start) + axis_point, np.asarray(end) + axis_point
    s = revolve(line(a, b), axis_point=axis_point, axis_direction=axis_direction)
    assert s.degrees == (1, 2) and s.n_ctrl == (2, 9)
    p = s.evaluate_grid(GRID, GRID).reshape(-1, 3)
    d = _unit(axis_direction)
    ax, rho = _axial(p, axis_point, axis_direction)
    ref = _line_rho2(ax, a - axis_point, b - a, d)
    np.testing.assert_allclose(rho**2, ref, rtol=0, atol=1e-13 * max(1.0, float(ref.max())))


@pytest.mark.parametrize("angle", [2 * np.pi, np.pi / 3, -2.0, 4.0])
def test_revolve_bspline_profile_keeps_axial_coordinates(angle) -> None:
    """Every point S(u, v) has the axial coordinate and axis distance of C(u); S(u, 1) = R C(u)."""
    rng = np.random.default_rng(3)
    prof = Curve(
        3, [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1], rng.normal(size=(6, 3)), rng.uniform(0.5, 2, 6)
    )
    axis_point = np.array([0.3, 0.1, -0.2])
    axis_direction = np.array([1.0, -0.5, 0.25])
    s = revolve(prof, axis_point=axis_point, axis_direction=axis_direction, angle=angle)
    n_arcs = math.ceil(abs(angle) / (np.pi / 2) - 1e-12)
    assert s.degrees == (3, 2) and s.n_ctrl == (6, 2 * n_arcs + 1)
    c = prof.evaluate(GRID)
    s0, rho0 = _axial(c, axis_point, axis_direction)
    grid = s.evaluate_grid(GRID, GRID)  # (m_u, m_v, 3)
    s1, rho1 = _axial(grid, axis_point, axis_direction)
    np.testing.assert_allclose(s1, np.broadcast_to(s0[:, None], s1.shape), atol=1e-13)
    np.testing.assert_allclose(rho1, np.broadcast_to(rho0[:, None], rho1.shape), atol=1e-13)
    np.testing.assert_allclose(grid[:, 0], c, atol=1e-14)
    np.testing.assert_allclose(
        grid[:, -1], _rotate(c, axis_point, axis_direction, angle), atol=1e-13
    )


def test_revolve_validation() -> None:
    prof = line([1, 0, 0], [1, 0, 1])
    gn = Curve(1, [0, 0, 1, 1], [[1, 0, 0], [1, 0, 1]], [[1, 2, 1], [1, 1, 1]])
    with pytest.raises(OperationError, match="GNURBS"):
        revolve(gn)
    with pytest.raises(ShapeError, match="3-D"):
        revolve(line([1, 0], [1, 1]))
    with pytest.raises(ParameterError, match="axis_direction"):
        revolve(prof, axis_direction=[0, 0, 0])
    with pytest.raises(ParameterError, match="axis_point"):
        revolve(prof, axis_point=[0, np.nan, 0])
    with pytest.raises(ParameterError, match="angle"):
        revolve(prof, angle=0.0)
    with pytest.raises(ParameterError, match="angle"):
        revolve(prof, angle=7.0)
    with pytest.raises(TypeError, match="profile"):
        revolve([[1, 0, 0], [1, 0, 1]])  # type: ignore[arg-type]


# -- cylinder, sphere, torus -------------------------------------------------------------------
def _interior_params(n=15):
    """Paired parameters away from the poles (u) and covering the seam and knots in v."""
    u = np.linspace(0.02, 0.98, n)
    v = np.concatenate([np.linspace(0, 1, n - 2), [0.25, 0.5]])
    uu, vv = np.meshgrid(u, v, indexing="ij")
    return uu.ravel(), vv.ravel()


@pytest.mark.parametrize(
    "center,radius,height,axis",
    [([0.0, 0.0, 0.0], 1.0, 2.0, (0.0, 0.0, 1.0)), ([1.0, -2.0, 0.5], 0.3, 5.0, (1.0, 1.0, -1.0))],
)
def test_cylinder(center, radius, height, axis) -> None:
    c = np.asarray(center)
    s = cylinder(c, radius, height, axis=axis)
    p = s.evaluate_grid(GRID, GRID).reshape(-1, 3)
    ax, rho = _axial(p, c, axis)
    np.testing.assert_allclose(rho, radius, rtol=0, atol=1e-14 * (1 + float(np.linalg.norm(c))))
    assert ax.min() >= -1e-14 and ax.max() <= height * (1 + 1e-14)
    uu, vv = _interior_params()
    np.testing.assert_allclose(s.gaussian_curvature(uu, vv), 0.0, atol=1e-12 / radius**2)
    np.testing.assert_allclose(s.mean_curvature(uu, vv), -1 / (2 * radius), rtol=1e-12)
    # outward normal
    q = s.evaluate(uu, vv)
    d = _unit(axis)
    radial = (q - c) - ((q - c) @ d)[:, None] * d
    np.testing.assert_allclose(np.sum(s.normal(uu, vv) * radial, axis=1), radius, rtol=1e-12)


@pytest.mark.parametrize(
    "center,radius,axis",
    [([0.0, 0.0, 0.0], 1.0, (0.0, 0.0, 1.0)), ([0.3, -1.2, 2.0], 2.5, (0.0, 1.0, 1.0))],
)
def test_sphere(center, radius, axis) -> None:
    c = np.asarray(center)
    s = sphere(c, radius, axis=axis)
    assert s.degrees == (2, 2) and s.n_ctrl == (5, 9)
    p = s.evaluate_grid(GRID, GRID)  # includes both poles (u = 0, 1) and the seam (v = 0, 1)
    err = np.abs(np.linalg.norm(p - c, axis=-1) - radius)
    assert err.max() <= 1e-13 * radius
    d = _unit(axis)
    np.testing.assert_allclose(p[0], np.broadcast_to(c + radius * d, p[0].shape), atol=1e-14 * 4)
    np.testing.assert_allclose(p[-1], np.broadcast_to(c - radius * d, p[-1].shape), atol=1e-14 * 4)
    np.testing.assert_allclose(p[:, 0], p[:, -1], atol=1e-14 * 4)  # the seam closes
    uu, vv = _interior_params()
    np.testing.assert_allclose(s.gaussian_curvature(uu, vv), 1 / radius**2, rtol=1e-12)
    np.testing.assert_allclose(s.mean_curvature(uu, vv), -1 / radius, rtol=1e-12)
    q = s.evaluate(uu, vv)
    np.testing.assert_allclose(s.normal(uu, vv), (q - c) / radius, atol=1e-12)


@pytest.mark.parametrize(
    "center,big,small,axis",
    [([0.0, 0.0, 0.0], 3.0, 1.0, (0.0, 0.0, 1.0)), ([1.0, 0.5, -0.5], 2.0, 1.5, (1.0, -2.0, 0.5))],
)
def test_torus(center, big, small, axis) -> None:
    c = np.asarray(center)
    s = torus(c, big, small, axis=axis)
    assert s.degrees == (2, 2) and s.n_ctrl == (9, 9)
    p = s.evaluate_grid(GRID, GRID)
    z, rho = _axial(p, c, axis)
    implicit = (rho - big) ** 2 + z**2 - small**2
    assert np.abs(implicit).max() <= 1e-13 * (big + small) ** 2
    uu, vv = _interior_params()
    q = s.evaluate(uu, vv)
    z, rho = _axial(q, c, axis)
    cos_phi = (rho - big) / small  # tube angle from the evaluated point
    k_ref = cos_phi / (small * (big + small * cos_phi))
    h_ref = -(big + 2 * small * cos_phi) / (2 * small * (big + small * cos_phi))  # outward normal
    np.testing.assert_allclose(s.gaussian_curvature(uu, vv), k_ref, rtol=0, atol=1e-12 / small**2)
    np.testing.assert_allclose(s.mean_curvature(uu, vv), h_ref, rtol=1e-12)
    # outward: the normal is the unit vector from the tube's core circle to the point
    d = _unit(axis)
    radial = (q - c) - ((q - c) @ d)[:, None] * d
    core = c + big * radial / np.linalg.norm(radial, axis=1, keepdims=True)
    np.testing.assert_allclose(s.normal(uu, vv), (q - core) / small, atol=1e-12)


def test_surface_validation() -> None:
    with pytest.raises(ParameterError, match="height"):
        cylinder([0, 0, 0], 1.0, 0.0)
    with pytest.raises(ParameterError, match="radius"):
        cylinder([0, 0, 0], -1.0, 1.0)
    with pytest.raises(ParameterError, match="axis"):
        cylinder([0, 0, 0], 1.0, 1.0, axis=(0, 0, 0))
    with pytest.raises(ShapeError, match="center"):
        sphere([0, 0], 1.0)
    with pytest.raises(ParameterError, match="radius"):
        sphere([0, 0, 0], np.inf)
    with pytest.raises(ParameterError, match="center"):
        sphere([0, np.nan, 0], 1.0)
    with pytest.raises(ParameterError, match="minor_radius"):
        torus([0, 0, 0], 1.0, 1.0)
    with pytest.raises(ParameterError, match="major_radius"):
        torus([0, 0, 0], 0.0, 1.0)


def test_periodic_surface_is_closed_and_smooth_across_both_seams():
    from gnurbs.shapes import periodic_surface

    rng = np.random.default_rng(12)
    cp = rng.normal(size=(6, 5, 3))
    w = rng.uniform(0.5, 2.0, (6, 5))
    s = periodic_surface((3, 2), cp, w, periodic=(True, True))
    (a, b), (c, d) = s.domain
    t = np.linspace(c, d, 17)
    for k in range(3):  # C^(p-1) = C^2 across the u seam
        left = s.derivatives(np.full(t.size, a), t, 2)[k, 0]
        right = s.derivatives(np.full(t.size, b), t, 2)[k, 0]
        np.testing.assert_allclose(left, right, rtol=0, atol=1e-11 * max(1, np.abs(left).max()))
    t = np.linspace(a, b, 17)
    for k in range(2):  # C^(q-1) = C^1 across the v seam
        lo = s.derivatives(t, np.full(t.size, c), 1)[0, k]
        hi = s.derivatives(t, np.full(t.size, d), 1)[0, k]
        np.testing.assert_allclose(lo, hi, rtol=0, atol=1e-11 * max(1, np.abs(lo).max()))
    open_v = periodic_surface((3, 2), cp, periodic=(True, False))
    assert open_v.n_ctrl == (9, 5)
