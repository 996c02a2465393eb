"""Fig. 10 bottle (gnurbs.paper.bottle): structure, deformation and the two-step optimization.

Independent checks: the undeformed bottle is a surface of revolution, so its
height is constant around every ``v`` (partition of unity in ``u``) and its
radius at every ``(u, v)`` differs from the radius of the profile curve by the
circle fit's error only (the profile evaluated here with the naive Cox-de Boor
basis of tests/reference.py); knot vectors, multiplicities, wrapped columns and
fixed control points are compared directly on the arrays, bit for bit where
nothing may change. The two examples run as ``gnurbs sculpt`` runs them (cg,
200 steps per step / 400 in one step) and assert the measured findings: the
energy falls by more than 20x, below the undeformed bottle's, and the
out-of-roundness of the deformed bottom (recomputed with the naive basis)
falls by more than 10x in two steps, 5x in one.
"""

from __future__ import annotations

import numpy as np
import pytest
from sculpt_helpers import example

from gnurbs import energy
from gnurbs.paper import bottle
from reference import basis_matrix


def test_bottle_structure_and_revolution():
    b = bottle.bottle_surface()
    assert b.n_ctrl == (13, 16) and b.degrees == (3, 3)
    ku, kv = (np.asarray(k) for k in b.knots)
    assert np.allclose(np.diff(ku), 0.1, atol=1e-15)  # cyclic uniform, 10 spans
    assert np.all(kv[:4] == 0.0) and np.all(kv[-4:] == 1.0)
    assert np.allclose(np.diff(kv[3:-3]), 1 / 13, atol=1e-15)  # 13 profile spans
    cp = np.asarray(b.control_points)
    assert np.array_equal(cp[10:], cp[:3])
    u = np.arange(40) / 40
    v = np.linspace(0, 1, 41)
    pts = np.asarray(b.evaluate_grid(u, v))
    assert np.max(np.ptp(pts[..., 2], axis=0)) < 1e-12
    # profile (rho_j, z_j) of the distinct control rows, naive basis in v
    rho_j = np.hypot(cp[0, :, 0], cp[0, :, 1])
    scale = rho_j / bottle.bottle_radius((cp[0, :, 2]) / bottle.HEIGHT)
    assert np.ptp(scale) < 1e-12  # every row scaled by the same circle-fit radius
    bv = basis_matrix(list(kv), 3, list(v))
    rho_profile = bv @ (rho_j / scale[0])
    rho = np.hypot(pts[..., 0], pts[..., 1])
    assert np.max(np.abs(rho / rho_profile[None, :] - 1.0)) < 5e-3


def test_deformation_moves_only_bottom_rows():
    b = bottle.bottle_surface()
    d = bottle.deform_bottom(b)
    a, c = np.asarray(d.control_points), np.asarray(b.control_points)
    assert np.array_equal(a[:, 0], c[:, 0])
    assert np.array_equal(a[:, 5:], c[:, 5:])
    assert np.min(np.linalg.norm(a[:, 1:5] - c[:, 1:5], axis=-1)) > 0
    assert np.array_equal(a[10:], a[:3])
    assert d.knots[0] is b.knots[0] or np.array_equal(d.knots[0], b.knots[0])
    assert bottle.out_of_round(d) > 100 * bottle.out_of_round(b)
    m = bottle.free_mask(b)
    assert m.shape == (13, 16) and m[:, 1:6].all() and m.sum() == 13 * 5


def _naive_out_of_round(g, n=40):
    """``max_v (max_u rho - min_u rho)`` on an n x (n + 1) grid, naive Cox-de Boor basis."""
    assert g.weights is None
    ku, kv = (list(np.asarray(k)) for k in g.knots)
    bu = basis_matrix(ku, 3, list(np.arange(n) / n))
    bv = basis_matrix(kv, 3, list(np.linspace(0, 1, n + 1)))
    pts = np.einsum("ia,abd,jb->ijd", bu, np.asarray(g.control_points), bv)
    rho = np.hypot(pts[..., 0], pts[..., 1])
    return float(np.max(np.ptp(rho, axis=0)))


def _assert_knots_kept(start, g):
    ku0, kv0 = (np.asarray(k) for k in start.knots)
    ku, kv = (np.asarray(k) for k in g.knots)
    assert np.array_equal(ku, ku0)  # u knots are never freed
    assert np.array_equal(kv[:4], kv0[:4]) and np.array_equal(kv[-4:], kv0[-4:])
    assert np.all(np.diff(kv[3:-3]) > 0)  # interior knots simple, ends of multiplicity 4


def _assert_fixed_and_wrapped(res, g):
    a, c = np.asarray(g.control_points), np.asarray(res.start.control_points)
    assert np.array_equal(a[res.fixed], c[res.fixed])
    assert np.array_equal(a[10:], a[:3])


@pytest.mark.slow
def test_two_step():
    # the example as `gnurbs sculpt bottle-two-step` runs it: cg, 200 steps per step
    res = example("bottle-two-step")
    s1, s2 = (s.result for s in res.steps)
    assert [s.name for s in res.steps] == ["control points", "knots"]
    # step 1: knots untouched bit for bit; step 2: control points untouched bit for bit
    for k0, k1 in zip(res.start.knots, s1.geometry.knots, strict=True):
        assert np.array_equal(k0, k1)
    assert np.array_equal(s2.geometry.control_points, s1.geometry.control_points)
    assert not np.array_equal(s2.geometry.knots[1], s1.geometry.knots[1])
    for g in (s1.geometry, s2.geometry):
        _assert_knots_kept(res.start, g)
        _assert_fixed_and_wrapped(res, g)
    e0 = float(energy.curvature_variation(res.start))
    e1 = float(energy.curvature_variation(s1.geometry))
    e2 = float(energy.curvature_variation(s2.geometry))
    assert e1 < e0 and e2 < e1
    for s in (s1, s2):
        h = s.report.energy_history
        assert np.all(np.diff(h) <= 1e-12 * abs(h[0]))
    assert res.metrics["v_end_knot_change"] == 0.0 and res.metrics["u_knot_change"] == 0.0
    assert res.metrics["upper_profile_change_step1"] < 1e-9  # fixed rows, fixed knots
    # measured: curvature variation 2215 -> 72.1 (control points) -> 47.3 (v knots), far below
    # the undeformed bottle's 269.6: its original bottom is not what the energy wants
    assert e0 == pytest.approx(2215, rel=1e-3)
    assert e1 < e0 / 20 and e1 < res.metrics["energy_reference"] / 3
    assert e2 < 0.8 * e1
    # the out-of-roundness of the deformed bottom falls (measured 0.101 -> 0.004 in step 1)
    r0, r1, r2 = (_naive_out_of_round(g) for g in (res.start, s1.geometry, s2.geometry))
    assert r0 == pytest.approx(res.metrics["out_of_round_start"], rel=0.15)  # coarser grid
    assert r0 > 0.05 and r1 < r0 / 10 and r2 < r0 / 10
    # step 2's v knots are global: they also reshape the fixed upper part (measured 0.0026)
    assert 1e-4 < res.metrics["upper_profile_change"] < 1e-2


@pytest.mark.slow
def test_one_step():
    # `gnurbs sculpt bottle-one-step`: cg, 400 steps, control points and v knots together
    res = example("bottle-one-step")
    g = res.geometry
    _assert_knots_kept(res.start, g)
    _assert_fixed_and_wrapped(res, g)
    assert float(energy.curvature_variation(g)) < float(energy.curvature_variation(res.start))
    assert res.metrics["iterations"] == res.steps[0].result.n_iterations
    e0, e1 = res.metrics["energy_start"], res.metrics["energy_result"]
    assert e1 < e0 / 20  # measured 2215 -> 71.6 (the cg line search stalls)
    r0, r1 = _naive_out_of_round(res.start), _naive_out_of_round(g)
    assert r1 < r0 / 5  # measured 0.101 -> 0.0117 (two steps: 0.004 after the first)


@pytest.mark.slow
@pytest.mark.xfail(
    strict=True,
    reason="found at the example's 200 steps (knot step: 65 steps, line search made no progress): "
    "the reported energy 48.1231 (the run's level-2 executables) is not the 48.1603 that "
    "energy.curvature_variation (level-0 value program) gives for the returned geometry. Cause, "
    "measured: the run drives quadrature nodes onto the umbilic cut-off of the curvature "
    "variation (min (H^2 - K) / (H^2 + |K|) = 9.99999962e-09 against umbilic_tol = 1e-8, with "
    "H^2 / (H^2 - K) = 5e7 cancellation), where the singular term, 0.01238 per node, is dropped "
    "or kept by the last bits: level-0 value_and_grad gives 48.1355 (1 node more), the value "
    "program 48.1603 (3 more). A discontinuity of the energy, not of the optimizer; it also makes "
    "the knot step's path rounding-sensitive (58.5 when the run began at the fast level)",
)
def test_two_step_reports_the_energy_of_its_result():
    res = example("bottle-two-step")
    e2 = float(energy.curvature_variation(res.geometry))
    assert res.metrics["energy_result"] == pytest.approx(e2, rel=1e-12)
