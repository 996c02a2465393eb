"""Fig. 9 torus (gnurbs.sculpt.torus): fit, distance, cyclic deformations and the three experiments.

Independent checks: the closed-form torus distance is 0 on the exact rational
torus of gnurbs.shapes.torus (Piegl & Tiller A8.1) and agrees with points of
the fit evaluated by the naive Cox-de Boor basis of tests/reference.py from a
least-squares fit solved here by NumPy; the cyclic relation and the wrapped
rows are checked directly on the knot and control arrays; fixed control
points are compared bit for bit; a central difference of the energy shows
that the undeformed fit is not a stationary point. The paper's claim of an
accurate recovery is *not* asserted: measured, the minimizer of (b) and (c)
lies far from the torus with a lower energy (see the module docstring and the
report).
"""

from __future__ import annotations

import numpy as np
import pytest

import gnurbs
from gnurbs import energy
from gnurbs.sculpt import torus
from reference import basis_matrix

R, r = torus.MAJOR_RADIUS, torus.MINOR_RADIUS
ITERATIONS = 6


def _naive_distance(cp, knots, t):
    """Closed-form torus distance of a periodic bicubic's points, naive basis."""
    bu = basis_matrix(list(knots[0]), 3, list(t))
    bv = basis_matrix(list(knots[1]), 3, list(t))
    pts = np.einsum("ia,abd,jb->ijd", bu, cp, bv)
    rho = np.hypot(pts[..., 0], pts[..., 1]) - R
    return np.abs(np.hypot(rho, pts[..., 2]) - r)


def test_distance_is_zero_on_exact_torus():
    exact = gnurbs.torus([0.0, 0.0, 0.0], R, r)
    d = torus.torus_distance(exact, n=60)
    assert d.max() < 1e-13


def test_fit_distance_matches_naive_least_squares():
    s = torus.torus_surface()
    assert s.n_ctrl == (9, 9) and s.degrees == (3, 3) and s.weights is None
    # least squares solved here: folded naive basis, torus samples, lstsq per direction
    t = np.arange(120) / 120
    k = gnurbs.knots.periodic_knots(6, 3)
    b = basis_matrix(list(k), 3, list(t))
    a = b[:, :6].copy()
    a[:, :3] += b[:, 6:]
    uu, vv = np.meshgrid(2 * np.pi * t, 2 * np.pi * t, indexing="ij")
    ring = R + r * np.cos(vv)
    pts = np.stack([ring * np.cos(uu), ring * np.sin(uu), r * np.sin(vv)], -1)
    # separable least squares: along u for every (v sample, coordinate), then along v
    y = np.linalg.lstsq(a, pts.reshape(120, 360), rcond=None)[0].reshape(6, 120, 3)
    cp = np.linalg.lstsq(a, y.transpose(1, 0, 2).reshape(120, 18), rcond=None)[0]
    cp = cp.reshape(6, 6, 3).transpose(1, 0, 2)
    full = np.concatenate([cp, cp[:3]], 0)
    full = np.concatenate([full, full[:, :3]], 1)
    assert np.max(np.abs(full - np.asarray(s.control_points))) < 1e-12
    g = np.arange(50) / 50
    naive = _naive_distance(full, (k, k), g)
    assert np.max(np.abs(torus.torus_distance(s, n=50) - naive)) < 1e-12
    # a good approximation (well under 1 % of the tube radius), but not exact
    assert 1e-4 * r < naive.max() < 1e-2 * r


def test_cyclic_knot_vector_and_deformations():
    assert np.allclose(
        torus.cyclic_knot_vector(np.arange(1, 6) / 6, 3),
        gnurbs.knots.periodic_knots(6, 3),
        atol=1e-15,
    )
    s = torus.torus_surface()
    for d in (0, 1):
        k = torus.deform_knots(s.knots[d], 3, seed=d)
        assert np.all(np.diff(k) > 0)
        assert np.allclose(k[6:] - k[:-6], 1.0, atol=1e-14, rtol=0)
        assert (k[3], k[9]) == (0.0, 1.0)
    moved = torus.deform_half(s)
    fixed = torus.half_fixed_mask(s)
    assert fixed.sum() == 6 * 9  # rows 0, 1, 2 and their copies 6, 7, 8
    a, b = np.asarray(moved.control_points), np.asarray(s.control_points)
    assert np.array_equal(a[fixed], b[fixed])
    assert np.min(np.abs(a[~fixed] - b[~fixed])) > 0
    _assert_cyclic(moved)


def _assert_cyclic(g):
    cp = np.asarray(g.control_points)
    assert np.array_equal(cp[6:], cp[:3])
    assert np.array_equal(cp[:, 6:], cp[:, :3])
    for k in g.knots:
        k = np.asarray(k)
        assert np.all(np.diff(k) > 0)
        assert np.allclose(k[6:] - k[:-6], k[9] - k[3], atol=1e-13, rtol=0)
        assert (k[3], k[9]) == (0.0, 1.0)


@pytest.fixture(scope="module")
def runs():
    return {
        "knots": torus.run_torus_knots(max_iterations=ITERATIONS),
        "half": torus.run_torus_half(max_iterations=ITERATIONS),
        "half-lbfgs": torus.run_torus_half(method="lbfgs", max_iterations=ITERATIONS),
    }


@pytest.mark.parametrize("name", ["knots", "half", "half-lbfgs"])
def test_experiment_invariants(runs, name):
    res = runs[name]
    _assert_cyclic(res.geometry)
    _assert_cyclic(res.start)
    start, out = np.asarray(res.start.control_points), np.asarray(res.geometry.control_points)
    assert np.array_equal(out[res.fixed], start[res.fixed])
    if name == "knots":
        assert res.fixed.all()
    else:
        assert not np.array_equal(out[~res.fixed], start[~res.fixed])
    hist = res.steps[0].result.report.energy_history
    assert np.all(np.diff(hist) <= 1e-12 * abs(hist[0]))
    e_start = float(energy.curvature_variation(res.start))
    e_out = float(energy.curvature_variation(res.geometry))
    assert e_out < e_start
    assert res.metrics["energy_result"] == pytest.approx(e_out, rel=1e-12)
    assert res.metrics["knot_period_error"] < 1e-13 and res.metrics["wrap_error"] == 0.0
    assert res.metrics["distance_max_reference"] == pytest.approx(
        float(torus.torus_distance(res.reference).max()), rel=1e-12
    )
    assert res.verdict


def test_undeformed_fit_is_not_stationary():
    # central difference in one cyclic v knot (t_5 and its copies t_11 = t_5 + 1), control
    # points fixed: a nonzero slope means the uniform-knot torus fit is not a minimizer of
    # curvature variation even over the knots alone (experiment (a)'s free set)
    s = torus.torus_surface()
    kv = np.asarray(s.knots[1])
    h = 1e-5

    def e(delta):
        inner = kv[4:9].copy()
        inner[1] += delta
        k = torus.cyclic_knot_vector(inner, 3)
        return float(
            energy.curvature_variation(gnurbs.Surface((3, 3), (s.knots[0], k), s.control_points))
        )

    slope = (e(h) - e(-h)) / (2 * h)
    assert abs(slope) > 1.0


def test_motion_experiment_runs():
    res = torus.run_torus_half_motion(max_iterations=3)
    _assert_cyclic(res.geometry)
    start, out = np.asarray(res.start.control_points), np.asarray(res.geometry.control_points)
    assert np.array_equal(out[res.fixed], start[res.fixed])
    hist = res.steps[0].result.report.energy_history
    assert hist[-1] < hist[0]
    # the least-motion term is zero at the start (its own reference)
    assert res.metrics["energy_start"] == pytest.approx(res.metrics["curvature_variation_start"])


def test_energy_favours_inflation():
    # why (b) and (c) are not well posed: curvature ~ 1 / size and d/du ~ 1 / size, so the
    # parameter-measure curvature variation of a shape scaled by 2 is exactly a quarter;
    # a free half lowers the energy by growing (measured: the free half of (b) balloons)
    s = torus.torus_surface()
    big = gnurbs.Surface((3, 3), s.knots, 2.0 * np.asarray(s.control_points))
    e, e_big = (float(energy.curvature_variation(g)) for g in (s, big))
    assert e_big == pytest.approx(e / 4, rel=1e-10)
