"""Curve evaluation and differential geometry.

Evaluation is checked against brute-force sums of recursive Cox-de Boor
functions and de Boor's algorithm (``tests/reference.py``); differential
geometry against closed forms: circles (curvature 1/r), the twisted cubic
(closed-form curvature, torsion and Frenet frame), straight lines and
parabolas (closed-form arc length).
"""

from __future__ import annotations

import numpy as np
import pytest

from gnurbs import Curve, knots
from reference import de_boor, nurbs_curve_derivatives


def random_curve(seed, *, kind, degree=None, dim=None, clamped=True):
    rng = np.random.default_rng(seed)
    p = int(rng.integers(1, 6)) if degree is None else degree
    d = int(rng.integers(1, 5)) if dim is None else dim
    n_ctrl = p + 1 + int(rng.integers(0, 5))
    n_inner = n_ctrl - p - 1
    inner = np.sort(rng.uniform(0.05, 0.95, n_inner))
    if n_inner >= 2 and p >= 2:
        inner[1] = inner[0]  # a repeated interior knot
    if clamped:
        kv = np.concatenate([[0.0] * (p + 1), inner, [1.0] * (p + 1)])
    else:
        kv = np.sort(rng.uniform(-1, 2, n_ctrl + p + 1))
    pts = rng.normal(size=(n_ctrl, d))
    w = {
        "bspline": None,
        "nurbs": rng.uniform(0.2, 5, n_ctrl),
        "gnurbs": rng.uniform(0.2, 5, (n_ctrl, d)),
    }[kind]
    return Curve(p, kv, pts, w)


def params(c, m, seed=0):
    a, b = c.domain
    rng = np.random.default_rng(seed)
    kv = np.asarray(c.knots)
    inside = np.unique(kv[(kv >= a) & (kv <= b)])
    return np.concatenate([rng.uniform(a, b, m), inside])


def tolerances(ref, net):
    """Per-order tolerance 1e-12 * max(1, |net|, |ref_k|): derivatives scale like net / h^k."""
    scale = np.maximum(np.abs(ref).reshape(ref.shape[0], -1).max(axis=1), max(1.0, net))
    return 1e-12 * scale


@pytest.mark.parametrize("kind", ["bspline", "nurbs", "gnurbs"])
@pytest.mark.parametrize("seed", range(8))
def test_derivatives_match_brute_force(kind, seed):
    c = random_curve(seed, kind=kind, clamped=seed % 3 != 0)
    u = params(c, 6, seed)
    n = min(3, c.degree + 1)
    got = c.derivatives(u, n)
    want = nurbs_curve_derivatives(c.knots, c.degree, c.control_points, c.weights, u, n)
    assert got.shape == (n + 1, u.size, c.dim)
    tol = tolerances(want, np.abs(c.control_points).max())
    for k in range(n + 1):
        np.testing.assert_allclose(got[k], want[k], rtol=0, atol=tol[k], err_msg=f"order {k}")
    np.testing.assert_allclose(c.evaluate(u), got[0], rtol=0, atol=tol[0])
    np.testing.assert_allclose(c(u), got[0], rtol=0, atol=tol[0])


@pytest.mark.parametrize("seed", range(4))
def test_bspline_matches_de_boor(seed):
    c = random_curve(seed, kind="bspline", dim=3)
    u = params(c, 10, seed)
    want = np.array([de_boor(list(c.knots), c.degree, c.control_points, float(x)) for x in u])
    np.testing.assert_allclose(c.evaluate(u), want, rtol=0, atol=1e-13 * np.abs(want).max())


@pytest.mark.parametrize("seed", range(3))
def test_nurbs_is_projection_of_homogeneous_de_boor(seed):
    c = random_curve(seed, kind="nurbs", dim=2)
    u = params(c, 10, seed)
    h = np.asarray(c.homogeneous)
    hw = np.array([de_boor(list(c.knots), c.degree, h, float(x)) for x in u])
    np.testing.assert_allclose(c.evaluate(u), hw[:, :2] / hw[:, 2:], rtol=0, atol=1e-13 * 10)


def test_gnurbs_is_one_nurbs_per_coordinate():
    c = random_curve(5, kind="gnurbs", dim=3)
    u = params(c, 9)
    got = c.derivatives(u, 2)
    for i in range(3):
        ci = Curve(c.degree, c.knots, c.control_points[:, i : i + 1], c.weights[:, i])
        np.testing.assert_allclose(got[:, :, i : i + 1], ci.derivatives(u, 2), rtol=0, atol=1e-9)


def test_scalar_parameter_and_high_derivatives():
    c = random_curve(1, kind="nurbs", degree=2, dim=2)
    d = c.derivatives(0.3, 5)
    assert d.shape == (6, 2)
    np.testing.assert_allclose(d, c.derivatives(np.array([0.3]), 5)[:, 0], rtol=1e-15)
    # a B-spline's derivatives above the degree vanish
    b = random_curve(1, kind="bspline", degree=2, dim=2)
    assert np.all(b.derivatives(np.array([0.1, 0.6]), 4)[3:] == 0.0)


def test_right_end_of_domain_with_repeated_knot():
    # unclamped, domain [2, 3], knots[3] == knots[4] == 3: the end point is the
    # limit from the left, which is control point 2 (N_{2,2}(3) = 1 by hand).
    kv = [0, 1, 2, 3, 3, 4, 5]
    pts = np.array([[0.0, 1.0], [2.0, 3.0], [5.0, -1.0], [7.0, 4.0]])
    c = Curve(2, kv, pts)
    np.testing.assert_allclose(c.evaluate([3.0])[0], pts[2], rtol=0, atol=1e-15)
    want = nurbs_curve_derivatives(kv, 2, pts, None, [3.0], 2)
    np.testing.assert_allclose(c.derivatives([3.0], 2), want, rtol=0, atol=1e-13)


def test_properties_and_immutability():
    c = random_curve(2, kind="gnurbs", degree=3, dim=2)
    assert c.is_rational and c.is_gnurbs and c.n_weight_columns == 2
    n = random_curve(2, kind="nurbs", degree=3, dim=2)
    assert n.is_rational and not n.is_gnurbs and n.n_weight_columns == 1
    b = random_curve(2, kind="bspline", degree=3, dim=2)
    assert not b.is_rational and b.n_weight_columns == 0
    assert b.homogeneous is b.control_points or np.array_equal(b.homogeneous, b.control_points)
    h = np.asarray(n.homogeneous)
    np.testing.assert_allclose(h[:, :2], n.control_points * n.weights[:, None], rtol=0, atol=0)
    with pytest.raises(AttributeError):
        c.degree = 4  # type: ignore[misc]
    with pytest.raises(ValueError):
        c.control_points[0, 0] = 1.0
    assert "GNURBS" in repr(c) and "NURBS" in repr(n) and "B-spline" in repr(b)


# ---------------------------------------------------------------------------
# differential geometry (closed forms)
# ---------------------------------------------------------------------------
def quarter_circle(r, center=(0.0, 0.0)):
    cx, cy = center
    pts = [[cx + r, cy], [cx + r, cy + r], [cx, cy + r]]
    return Curve(2, [0, 0, 0, 1, 1, 1], pts, [1, 2**-0.5, 1])


@pytest.mark.parametrize("r", [0.5, 1.0, 3.0])
def test_circle_curvature_2d(r):
    c = quarter_circle(r, (1.0, -2.0))
    u = np.linspace(0, 1, 9)
    np.testing.assert_allclose(
        np.linalg.norm(c.evaluate(u) - [1.0, -2.0], axis=1), r, rtol=1e-14, atol=0
    )
    np.testing.assert_allclose(c.curvature(u), 1 / r, rtol=1e-13)
    # normal points to the centre
    n = c.normal(u)
    want = ([1.0, -2.0] - c.evaluate(u)) / r
    np.testing.assert_allclose(n, want, rtol=0, atol=1e-13)
    np.testing.assert_allclose(c.arc_length(), np.pi * r / 2, rtol=1e-12)


def test_circle_curvature_3d_tilted_plane():
    r = 2.0
    c2 = quarter_circle(r)
    # an orthonormal frame (e1, e2) of a tilted plane with normal e1 x e2
    e1 = np.array([1.0, 2.0, 2.0]) / 3.0
    e2 = np.array([2.0, -2.0, 1.0]) / 3.0
    pts = np.asarray(c2.control_points) @ np.stack([e1, e2]) + [0.5, 0.0, -1.0]
    c = Curve(2, c2.knots, pts, c2.weights)
    u = np.linspace(0, 1, 7)
    np.testing.assert_allclose(c.curvature(u), 1 / r, rtol=1e-13)
    np.testing.assert_allclose(c.torsion(u), 0.0, atol=1e-12)
    np.testing.assert_allclose(c.binormal(u), np.tile(np.cross(e1, e2), (7, 1)), atol=1e-13)


def twisted_cubic():
    # (t, t^2, t^3) on [0, 1] in the Bernstein basis: power-to-Bezier by hand
    pts = [[0, 0, 0], [1 / 3, 0, 0], [2 / 3, 1 / 3, 0], [1, 1, 1]]
    return Curve(3, [0, 0, 0, 0, 1, 1, 1, 1], pts)


def test_twisted_cubic_curvature_torsion_and_frame():
    c = twisted_cubic()
    t = np.linspace(0, 1, 11)
    np.testing.assert_allclose(c.evaluate(t), np.stack([t, t**2, t**3], 1), atol=1e-15)
    d1 = np.stack([np.ones_like(t), 2 * t, 3 * t**2], 1)
    cross = np.stack([6 * t**2, -6 * t, 2 * np.ones_like(t)], 1)  # r' x r''
    kappa = np.sqrt(36 * t**4 + 36 * t**2 + 4) / (1 + 4 * t**2 + 9 * t**4) ** 1.5
    tau = 3 / (9 * t**4 + 9 * t**2 + 1)
    np.testing.assert_allclose(c.curvature(t), kappa, rtol=1e-13)
    np.testing.assert_allclose(c.torsion(t), tau, rtol=1e-13)
    tt = d1 / np.linalg.norm(d1, axis=1, keepdims=True)
    bb = cross / np.linalg.norm(cross, axis=1, keepdims=True)
    nn = np.cross(bb, tt)
    T, N, B = c.tangent(t), c.normal(t), c.binormal(t)
    np.testing.assert_allclose(T, tt, atol=1e-14)
    np.testing.assert_allclose(N, nn, atol=1e-14)
    np.testing.assert_allclose(B, bb, atol=1e-14)
    frame = np.stack([T, N, B], axis=1)  # (m, 3, 3), orthonormal rows
    np.testing.assert_allclose(
        frame @ frame.transpose(0, 2, 1), np.tile(np.eye(3), (11, 1, 1)), atol=1e-14
    )


def test_curvature_in_higher_dimension_equals_embedded_3d():
    # the twisted cubic embedded in R^4 (zero 4th coordinate) has the same curvature
    c3 = twisted_cubic()
    pts4 = np.concatenate([np.asarray(c3.control_points), np.zeros((4, 1))], 1)
    c4 = Curve(3, c3.knots, pts4)
    t = np.linspace(0, 1, 5)
    np.testing.assert_allclose(c4.curvature(t), c3.curvature(t), rtol=1e-14)


def test_arc_length_straight_line_with_uneven_speed():
    direction = np.array([1.0, -2.0, 2.0])  # length 3
    s = np.array([0.0, 0.1, 0.5, 2.0, 3.0])  # increasing: monotone, non-uniform speed
    c = Curve(3, [0, 0, 0, 0, 0.4, 1, 1, 1, 1], s[:, None] * direction + [1.0, 1.0, 1.0])
    assert c.arc_length() == pytest.approx(9.0, rel=1e-14)
    # partial length equals the distance between the end points (monotone line)
    a, b = 0.2, 0.7
    pa, pb = c.evaluate([a, b])
    assert c.arc_length(a, b) == pytest.approx(np.linalg.norm(pb - pa), rel=1e-13)


def test_arc_length_parabola_closed_form():
    # (t, t^2) on [0, 1] as a two-span quadratic B-spline (control points by blossoming)
    c = Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [0.25, 0], [0.75, 0.5], [1, 1]])
    t = np.linspace(0, 1, 9)
    np.testing.assert_allclose(c.evaluate(t), np.stack([t, t**2], 1), atol=1e-15)

    def length(x):  # integral of sqrt(1 + 4 t^2) from 0 to x
        return x / 2 * np.sqrt(1 + 4 * x**2) + np.arcsinh(2 * x) / 4

    assert c.arc_length() == pytest.approx(length(1.0), rel=1e-13)
    assert c.arc_length(0.1, 0.8) == pytest.approx(length(0.8) - length(0.1), rel=1e-13)
    # parabola y = x^2: curvature 2 / (1 + 4x^2)^(3/2)
    np.testing.assert_allclose(c.curvature(t), 2 / (1 + 4 * t**2) ** 1.5, rtol=1e-13)


def test_is_closed():
    kv = knots.periodic_knots(4, 2)
    base = np.array([[1.0, 0], [0, 1], [-1, 0], [0, -1]])
    c = Curve(2, kv, np.concatenate([base, base[:2]]))
    assert c.is_closed
    assert not quarter_circle(1.0).is_closed
