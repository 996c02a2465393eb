"""Every ``gnurbs sculpt`` example of Figs 8 and 11 and the circle, at its own iteration count.

Each test runs the example exactly as ``gnurbs sculpt NAME`` does (method cg,
the default ``max_iterations``) and asserts what the project notes report
for it, with the numbers measured, checked by independent means
(sculpt_helpers): points and curvatures by the naive Cox-de Boor evaluation,
normals by central differences of ``evaluate``, areas by a 16-point NumPy
quadrature, the circle's radius against the exact centre and radius. The
torus (Fig. 9) and bottle (Fig. 10) examples run in test_torus.py and
test_bottle.py. Slow (seconds to a minute each, mostly compilation of the
energies): marked ``slow``, run in CI.
"""

from __future__ import annotations

import numpy as np
import pytest
from sculpt_helpers import (
    check_invariants,
    example,
    fd_normal,
    ref_area,
    ref_curvatures,
    ref_point,
)

from gnurbs.paper import catalog, examples
from gnurbs.sculpt import operations
from reference import nurbs_curve_derivatives

pytestmark = pytest.mark.slow

FIG8 = examples.FIG8_POINT
FIG11 = examples.FIG11_POINT
MOVE = np.array([0.3, -0.2, 0.6])


def _boundary_kept(res):
    fixed = operations.boundary_mask(res.start)
    a, b = np.asarray(res.geometry.control_points), np.asarray(res.start.control_points)
    assert np.array_equal(a[fixed], b[fixed])


def test_every_example_is_tested():
    # the examples of examples.py are tested here, the others in test_torus and test_bottle
    here = {
        "curvature-point",
        "mean-curvature-point",
        "curvature-variation",
        "move-point",
        "set-normal",
        "set-curvature",
        "area",
        "area-preserving",
        "circle",
    }
    torus = {"torus-knots", "torus-half", "torus-half-motion"}
    bottle = {"bottle-two-step", "bottle-one-step"}
    assert set(catalog.examples()) == here | torus | bottle


# ---------------------------------------------------------------------------
# Fig. 8b: one point's curvature driven to 0 (boundary fixed, knots free)
# ---------------------------------------------------------------------------
def test_curvature_point():
    res = example("curvature-point")
    k0, _ = ref_curvatures(res.start, *FIG8)
    k1, _ = ref_curvatures(res.geometry, *FIG8)
    assert k0 == pytest.approx(6.49, abs=0.01)  # measured 6.49 on the bump of Fig. 8a
    assert res.metrics["K_start"] == pytest.approx(k0, rel=1e-9)
    assert abs(k1) < 1e-10  # measured 3e-17
    check_invariants(res.geometry)
    _boundary_kept(res)
    assert 0.1 < res.metrics["max_motion"] < 1.0  # measured 0.57


def test_mean_curvature_point():
    res = example("mean-curvature-point")
    _, h0 = ref_curvatures(res.start, *FIG8)
    _, h1 = ref_curvatures(res.geometry, *FIG8)
    assert h0 == pytest.approx(-2.65, abs=0.01)  # measured -2.65
    assert abs(h1) < 1e-10  # measured 3e-13
    check_invariants(res.geometry)
    _boundary_kept(res)


# ---------------------------------------------------------------------------
# Fig. 8c: curvature variation, knots free, from the paper's and from uniform knots
# ---------------------------------------------------------------------------
def test_curvature_variation():
    res = example("curvature-variation")
    m = res.metrics
    # measured (cg, 300 steps): 209.8 -> 15.6 from the paper's knots (lbfgs reaches 6.9)
    assert m["energy_start"] == pytest.approx(209.8, rel=1e-3)
    assert m["energy_result"] < m["energy_start"] / 10
    assert m["energy_result_uniform_start"] < m["energy_start"] / 5, m
    # knots approach each other but stay apart: the surface stays C2 across knot lines
    assert min(m["min_knot_gap_u"], m["min_knot_gap_v"]) > 0
    assert m["max_curvature_jump"] < 1e-5
    fixed = res.fixed
    a, b = np.asarray(res.geometry.control_points), np.asarray(res.start.control_points)
    assert fixed.sum() == 24 and np.array_equal(a[fixed], b[fixed])
    check_invariants(res.geometry)


# ---------------------------------------------------------------------------
# Fig. 11: move a point, set its normal and curvature, change or keep the area
# ---------------------------------------------------------------------------
def _landed(res):
    target = ref_point(res.start, *FIG11) + MOVE
    assert np.max(np.abs(ref_point(res.geometry, *FIG11) - target)) <= 1e-9  # measured ~1e-12
    w = np.asarray(res.geometry.weights)
    assert 0.3 < w.min() and w.max() < 1.8  # measured [0.41, 1.6]
    check_invariants(res.geometry)
    for k0, k1 in zip(res.start.knots, res.geometry.knots, strict=True):
        assert np.array_equal(k0, k1)


def _turned_normal(s):
    n = fd_normal(s, *FIG11)
    a = np.radians(25.0)
    return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]]) @ n


def test_move_point():
    _landed(example("move-point"))


def test_set_normal():
    res = example("set-normal")
    _landed(res)
    assert np.max(np.abs(fd_normal(res.geometry, *FIG11) - _turned_normal(res.start))) < 1e-8


def test_set_curvature():
    res = example("set-curvature")
    _landed(res)
    assert np.max(np.abs(fd_normal(res.geometry, *FIG11) - _turned_normal(res.start))) < 1e-8
    assert abs(ref_curvatures(res.geometry, *FIG11)[1] - (-1.0)) <= 1e-9


def test_area():
    res = example("area")
    a0, a1 = ref_area(res.start), ref_area(res.geometry)
    assert a1 == pytest.approx(1.1 * a0, rel=1e-9)  # measured violation 9e-15
    _boundary_kept(res)
    check_invariants(res.geometry)


def test_area_preserving():
    res = example("area-preserving")
    _landed(res)
    assert ref_area(res.geometry) == pytest.approx(ref_area(res.start), rel=1e-9)


# ---------------------------------------------------------------------------
# reverse engineering: a circle from 50 samples of a 120-degree arc
# ---------------------------------------------------------------------------
def test_circle():
    res = example("circle")
    q, c, r = examples.arc_samples()
    g = res.geometry
    u = np.linspace(0, 1, 1001)

    def radius_error(curve):
        w = None if curve.weights is None else np.asarray(curve.weights)
        p = nurbs_curve_derivatives(
            curve.knots, curve.degree, np.asarray(curve.control_points), w, u, 0
        )[0]
        return np.max(np.abs(np.linalg.norm(p - c, axis=1) - r))

    assert radius_error(res.start) > 1e-3  # the non-rational start: measured 8.9e-3
    assert radius_error(g) < 1e-9  # exact to rounding: measured 1.9e-14
    # the misfit at fixed chord-length parameters cannot reach the circle: measured 1.1e-2
    assert res.metrics["radius_error_fixed_parameters"] > 1e-3
    check_invariants(g)
