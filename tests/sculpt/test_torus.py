"""Fig. 9 torus (gnurbs.paper.torus): fit, distance, cyclic deformations and the three experiments.

Independent checks: the closed-form torus distance is 0 on the exact rational
torus of gnurbs.shapes.torus (Piegl & Tiller A8.1) and agrees with points of
the fit evaluated by the naive Cox-de Boor basis of tests/reference.py from a
least-squares fit solved here by NumPy; the cyclic relation and the wrapped
rows are checked directly on the knot and control arrays; fixed control
points are compared bit for bit; a central difference of the energy shows
that the undeformed fit is not a stationary point.

The experiments run at their own iteration counts (``gnurbs sculpt``'s) and
assert what the README and the project note report, with the numbers measured
and the distances recomputed by the naive evaluation: (a) knots-only recovery
returns to within the fit's accuracy; (b), the paper's setting, does not
recover the torus (the free half inflates to a lower energy); (c) a
least-motion term keeps it bounded but farther from the torus than the start.
"""

from __future__ import annotations

import numpy as np
import pytest
from sculpt_helpers import example

import gnurbs
from gnurbs import energy
from gnurbs.paper import torus
from reference import basis_matrix

R, r = torus.MAJOR_RADIUS, torus.MINOR_RADIUS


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


# name: (example, method); each runs once, at the example's own 200 iterations (the counts that
# give the numbers in the project note and the README)
EXPERIMENTS = {
    "knots": ("torus-knots", "cg"),
    "half": ("torus-half", "cg"),
    "half-lbfgs": ("torus-half", "lbfgs"),
    "motion": ("torus-half-motion", "cg"),
}


def _assert_invariants(res, name):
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
    assert res.metrics["curvature_variation_result"] == pytest.approx(e_out, rel=1e-12)
    assert res.metrics["knot_period_error"] < 1e-13 and res.metrics["wrap_error"] == 0.0
    assert res.metrics["distance_max_reference"] == pytest.approx(
        float(torus.torus_distance(res.reference).max()), rel=1e-12
    )


def _naive_max_distance(g, n=40):
    """Max closed-form torus distance on an n x n grid (a subset of the metrics' 200 x 200)."""
    knots = tuple(np.asarray(k) for k in g.knots)
    return float(_naive_distance(np.asarray(g.control_points), knots, np.arange(n) / n).max())


@pytest.mark.slow
@pytest.mark.parametrize("name", list(EXPERIMENTS))
def test_experiment(name):
    res = example(*EXPERIMENTS[name])
    _assert_invariants(res, name)
    m = res.metrics
    d = {key: _naive_max_distance(g) for key, g in (("start", res.start), ("result", res.geometry))}
    for key in d:  # the grid is a subset of the metrics' grid, and (much) denser than a patch
        assert 0.9 * m[f"distance_max_{key}"] <= d[key] <= m[f"distance_max_{key}"] + 1e-12
    d_ref = m["distance_max_reference"]  # the least-squares fit's own distance: 0.0086
    cp = np.asarray(res.geometry.control_points)
    size = np.linalg.norm(cp, axis=-1)
    size_ref = float(np.linalg.norm(np.asarray(res.reference.control_points), axis=-1).max())
    if name == "knots":
        # (a) knots only: comes back to within the fit's accuracy (measured 0.092 -> 0.0117,
        # fit 0.0086), to lower energy than the undeformed knots (not a stationary point there);
        # started at the undeformed surface it reaches the same knots
        assert d["start"] > 5 * d["result"]
        assert d["result"] <= 1.5 * d_ref
        assert m["energy_result"] < m["energy_reference"]
        assert m["gradient_norm_reference"] > 1.0
        assert m["gap_result_from_reference"] < 1e-5
    elif name in ("half", "half-lbfgs"):
        # (b) the paper's setting does not recover the torus: the free half inflates (curvature
        # variation scales as 1 / L^2) to an energy below the torus fit's. Measured: distance
        # 0.258 -> 2.1 (cg) / 5.0 (lbfgs), energy 41.3 -> 9.4 / 8.4 against 16.5
        assert d["result"] > 4 * d["start"] and d["result"] > 100 * d_ref
        assert m["energy_result"] < m["energy_reference"]
        assert size[~res.fixed].max() > 1.5 * size[res.fixed].max()  # measured 6.9 against 3.85
    else:
        # (c) a least-motion term keeps the free half bounded, but the result ends farther from
        # the torus than the start, at an energy below the torus fit's (measured 0.258 -> 0.567,
        # 13.9 against 16.9)
        assert d["start"] < d["result"] < 1.0
        assert size.max() < 1.5 * size_ref
        assert m["energy_result"] < m["energy_reference"]
        # the least-motion term is zero at the start (its own reference)
        assert m["energy_start"] == pytest.approx(m["curvature_variation_start"])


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


def test_energy_favours_inflation():
    # why (b) and (c) are not well posed: curvature ~ 1 / size and d/du ~ 1 / size, so the
    # parameter-measure curvature variation of a shape scaled by 2 is exactly a quarter;
    # a free half lowers the energy by growing (measured: the free half of (b) balloons)
    s = torus.torus_surface()
    big = gnurbs.Surface((3, 3), s.knots, 2.0 * np.asarray(s.control_points))
    e, e_big = (float(energy.curvature_variation(g)) for g in (s, big))
    assert e_big == pytest.approx(e / 4, rel=1e-10)
