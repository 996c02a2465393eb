"""Sculpting operations (Xie & Qin 2001, Sec. 7): independent checks of what each one sets.

Independent references: the brute-force rational evaluation of
tests/reference.py (naive Cox-de Boor and the quotient rule) for landed points,
curvatures (``K = (LN - M^2) / (EG - F^2)`` assembled here in NumPy), the
circle's radius (exact centre and radius, not the code's algebraic fit) and
the area (composite 16-point Gauss-Legendre in NumPy, finer than the
constraint's 10 points); finite differences of ``evaluate`` for the normal;
closed forms for the curvature constraint (torus, circle) and the sample
distance (a straight segment).

Well-posedness: a point's curvature driven to 0 and a least-motion move are
checked by what they set (the value at the point, the landing, the normal,
the area), which holds at every minimizer; the curvature-variation run has
many minimizers (see the verdict of ``run_curvature_variation``), so only the
invariants, the fixed control points and the energy decrease are asserted.
"""

from __future__ import annotations

import numpy as np
import pytest
from sculpt_helpers import check_invariants as _check_invariants
from sculpt_helpers import fd_normal as _fd_normal
from sculpt_helpers import ref_area as _ref_area
from sculpt_helpers import ref_curvatures as _ref_curvatures
from sculpt_helpers import ref_ders as _ref_ders

import gnurbs
from gnurbs.sculpt import operations as ops
from reference import nurbs_curve_derivatives

METHODS = ["cg", "lbfgs"]


def _surface() -> gnurbs.Surface:
    """A bicubic x biquadratic 5 x 4 NURBS patch with a bump and a varying weight map."""
    i, j = np.meshgrid(np.arange(5.0), np.arange(4.0), indexing="ij")
    cp = np.stack([i, j, 0.8 * np.sin(0.9 * i) * np.sin(1.1 * j + 0.3)], axis=-1)
    w = 1.0 + 0.3 * np.cos(i + 2 * j)
    return gnurbs.Surface((3, 2), ([0, 0, 0, 0, 0.4, 1, 1, 1, 1], [0, 0, 0, 0.6, 1, 1, 1]), cp, w)


U0, V0 = 0.45, 0.55


# ---------------------------------------------------------------------------
# move a point (Fig. 11a-b), its normal, its curvature
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("method", METHODS)
def test_point_lands_within_1e_9_with_invariants(method):
    s = _surface()
    target = _ref_ders(s, U0, V0, 0)[0, 0] + np.array([0.2, -0.1, 0.4])
    seen = []
    r = ops.move_point(
        s, U0, V0, target, method=method, callback=lambda g: seen.append(_check_invariants(g))
    )
    g = r.geometry
    assert seen and _check_invariants(g)
    assert np.max(np.abs(_ref_ders(g, U0, V0, 0)[0, 0] - target)) <= 1e-9
    assert r.metrics["landing_error"] <= 1e-9
    assert not np.allclose(np.asarray(g.weights), np.asarray(s.weights))  # weights did move
    for k0, k1 in zip(s.knots, g.knots, strict=True):
        assert np.array_equal(k0, k1)


@pytest.mark.parametrize("method", METHODS)
def test_normal_set(method):
    i, j = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    cp = np.stack([i, j, 0.5 * np.sin(i + 0.5 * j)], axis=-1)
    k = [0, 0, 0, 0.5, 1, 1, 1]
    s = gnurbs.Surface((2, 2), (k, k), cp, 1.0 + 0.2 * np.cos(i * j))
    target = _ref_ders(s, U0, V0, 0)[0, 0] + np.array([0.0, 0.1, 0.2])
    n0 = _fd_normal(s, U0, V0)
    tilt = n0 + np.array([0.3, 0.0, 0.0]) - (n0 @ [0.3, 0, 0]) * n0  # ~17 degrees off
    tilt /= np.linalg.norm(tilt)
    r = ops.move_point(s, U0, V0, target, normal=tilt, curvature=("mean", -0.5), method=method)
    g = r.geometry
    _check_invariants(g)
    assert np.max(np.abs(_ref_ders(g, U0, V0, 0)[0, 0] - target)) <= 1e-9
    # central differences of evaluate: O(h^2) = 1e-10 truncation, 1e-11 rounding
    assert np.max(np.abs(_fd_normal(g, U0, V0) - tilt)) < 1e-8
    # the mean curvature there, from the naive reference derivatives
    assert abs(_ref_curvatures(g, U0, V0)[1] - (-0.5)) <= 1e-9


def test_curvature_constraint_closed_forms():
    torus = gnurbs.torus([0, 0, 0], 2.0, 0.5)
    # outer / inner equator: K = 1 / (r (R + r)) = 0.8, -1 / (r (R - r)) = -4/3
    c = ops.curvature_constraint(0.8, 0.0, 0.0, kind="gaussian")
    assert abs(float(c(torus)[0])) < 1e-12
    c = ops.curvature_constraint(-4.0 / 3.0, 0.5, 0.0, kind="gaussian")
    assert abs(float(c(torus)[0])) < 1e-12
    circle = gnurbs.circle([0, 0], 3.0)
    c = ops.curvature_constraint(1 / 3, 0.3)
    assert abs(float(c(circle)[0])) < 1e-12
    with pytest.raises(gnurbs.ParameterError):
        ops.curvature_constraint(1.0, 0.1, 0.1, kind="principal")


# ---------------------------------------------------------------------------
# area (Fig. 11c)
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("method", METHODS)
def test_area_reaches_target(method):
    s = _surface()
    a0 = _ref_area(s)
    # the constraint's quadrature (10 points per span) agrees with the reference first
    assert abs(float(gnurbs.energy.area(s, n_gauss=10)) - a0) < 1e-10 * a0
    # raise the area: with the boundary fixed it cannot drop below the minimal surface's
    r = ops.change_area(s, 1.05 * a0, method=method)
    g = r.geometry
    _check_invariants(g)
    assert abs(_ref_area(g) - 1.05 * a0) < 1e-9 * a0
    fixed = ops.boundary_mask(s)
    assert np.array_equal(np.asarray(g.control_points)[fixed], np.asarray(s.control_points)[fixed])


# ---------------------------------------------------------------------------
# point curvature (Fig. 8b)
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("method", METHODS)
def test_gaussian_curvature_at_point_driven_to_zero(method):
    i, j = np.meshgrid(np.arange(5.0), np.arange(5.0), indexing="ij")
    cp = np.stack([i, j, np.where((i % 4) * (j % 4) > 0, 1.0, 0.0)], axis=-1)
    k = [0, 0, 0, 0, 0.45, 1, 1, 1, 1]
    s = gnurbs.Surface((3, 3), (k, k), cp)
    k0, _ = _ref_curvatures(s, 0.5, 0.5)
    assert k0 > 0.01  # an elliptic point on the bump
    r = ops.minimize_point_curvature(s, 0.5, 0.5, method=method, max_iterations=200)
    g = r.geometry
    _check_invariants(g)
    k1, _ = _ref_curvatures(g, 0.5, 0.5)
    assert abs(k1) < 1e-6 * k0
    assert abs(r.metrics["K_result"] - k1) < 1e-10
    fixed = ops.boundary_mask(s)
    assert np.array_equal(np.asarray(g.control_points)[fixed], cp[fixed])
    assert np.array_equal(np.asarray(g.knots[0])[[0, 3, 5, 8]], [0, 0, 1, 1])


# ---------------------------------------------------------------------------
# curvature variation (Fig. 8c): many minimizers, so invariants only
# ---------------------------------------------------------------------------
def test_curvature_variation_decreases_with_invariants():
    i, j = np.meshgrid(np.arange(5.0), np.arange(5.0), indexing="ij")
    cp = np.stack([i, j, np.where((i % 4) * (j % 4) > 0, 1.0, 0.0)], axis=-1)
    cp[2, 2, 2] = 1.8
    k = [0, 0, 0, 0, 0.45, 1, 1, 1, 1]
    s = gnurbs.Surface((3, 3), (k, k), cp)
    fixed = ops.boundary_mask(s)
    fixed[2, 3] = True
    seen = []
    r = ops.minimize_curvature_variation(
        s, fixed=fixed, max_iterations=15, callback=lambda g: seen.append(_check_invariants(g))
    )
    g = r.geometry
    assert seen
    assert r.metrics["energy_result"] < r.metrics["energy_start"]
    assert np.array_equal(np.asarray(g.control_points)[fixed], cp[fixed])
    assert r.metrics["min_knot_gap_u"] > 0


# ---------------------------------------------------------------------------
# reverse engineering: a circle from 50 samples
# ---------------------------------------------------------------------------
_C, _R = np.array([0.5, -0.25]), 2.0
_TH = np.radians(20 + 120 * np.arange(50) / 49)
_Q = _C + _R * np.c_[np.cos(_TH), np.sin(_TH)]
_MISFIT = ops.sample_distance(_Q)  # shared: both methods reuse one compiled energy


@pytest.mark.parametrize("method", METHODS)
def test_circle_recovered_from_50_samples(method):
    assert np.max(np.abs(np.linalg.norm(_Q - _C, axis=1) - _R)) < 1e-14
    start = ops.least_squares_curve(_Q, degree=2, n_ctrl=4)
    assert start.weights is None  # non-rational start
    r = ops.fit_samples(start, _Q, misfit=_MISFIT, method=method, max_iterations=1500)
    g = r.geometry
    _check_invariants(g)
    assert g.is_rational
    u = np.linspace(0, 1, 1001)

    def err(c):
        w = None if c.weights is None else np.asarray(c.weights)
        p = nurbs_curve_derivatives(c.knots, c.degree, np.asarray(c.control_points), w, u, 0)[0]
        return np.max(np.abs(np.linalg.norm(p - _C, axis=1) - _R))

    assert err(start) > 1e-3
    assert err(g) < 1e-6
    # the curve passes through every sample: distance to the dense polyline of the result
    p = np.asarray(g.evaluate(np.linspace(0, 1, 20001)))
    dist = np.min(np.linalg.norm(_Q[:, None] - p[None], axis=-1), axis=1)
    assert np.max(dist) < (2 * np.pi / 3) * _R / 20000  # at most one polyline step


def test_sample_distance_and_sphere_fit_closed_forms():
    line = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [2.0, 0.0]])
    q = np.array([[0.5, 0.3], [1.5, -0.4], [3.0, 1.0]])  # last: beyond the end point
    expected = 0.3**2 + 0.4**2 + (1.0**2 + 1.0**2)
    assert abs(ops.sample_distance(q)(line) - expected) < 1e-12
    c, r = ops.fit_sphere(_Q)
    assert np.max(np.abs(c - _C)) < 1e-12 and abs(r - _R) < 1e-12
    with pytest.raises(gnurbs.ShapeError):
        ops.sample_distance(np.zeros(3))


def test_change_area_says_when_the_target_is_infeasible():
    # a flat square with its boundary fixed already has the least area that boundary allows
    # (the plane is the minimal surface): 90 % of it cannot be reached
    g = np.linspace(0.0, 1.0, 4)
    x, y = np.meshgrid(g, g, indexing="ij")
    k = [0, 0, 0, 0, 1, 1, 1, 1]
    flat = gnurbs.Surface((3, 3), (k, k), np.stack([x, y, np.zeros_like(x)], -1))
    r = ops.change_area(flat, 0.9, method="lbfgs", max_iterations=20, weights=False)
    assert r.metrics["constraint_violation"] > 1e-3
    assert r.metrics["area_result"] >= 1.0 - 1e-9  # never below the plane's area, 1
    assert "NOT reached" in r.verdict


def test_move_point_and_curvature_constraint_check_their_arguments():
    """Issue 13 item 7: gnurbs errors naming the argument, before any optimization."""
    from gnurbs import ArgumentTypeError, ParameterError, ShapeError

    c = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 0.0]])
    with pytest.raises(ArgumentTypeError, match="geometry must be a gnurbs.Curve or"):
        ops.move_point(None, 0.5, None, [0.0, 1.0])
    with pytest.raises(ParameterError, match="target must be an array of real numbers"):
        ops.move_point(c, 0.5, None, [[0.5], "x"])
    with pytest.raises(ShapeError, match=r"target must have shape \(2,\): got shape \(3,\)"):
        ops.move_point(c, 0.5, None, [0.0, 1.0, 2.0])
    with pytest.raises(ParameterError, match="target must be a real number: got str 'x'"):
        ops.curvature_constraint("x", 0.3, 0.4)  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="v must be a finite real number: got nan"):
        ops.curvature_constraint(0.5, 0.3, float("nan"))
