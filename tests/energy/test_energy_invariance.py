"""Invariances: knot insertion, degree elevation, reparameterization; knot-gradient consistency."""

from __future__ import annotations

import jax
import numpy as np
import pytest
from energy_helpers import elevate_bezier, insert_knot, smooth_curve

import gnurbs
from compile_options import quick_jit
from gnurbs import energy

GEOMETRIC = {
    "arc_length": energy.arc_length.using(n_gauss=48),
    "curvature_energy_ds": energy.curvature_energy.using(measure="arc_length", n_gauss=48),
    "curvature_variation_ds": energy.curvature_variation.using(measure="arc_length", n_gauss=48),
    "torsion_energy_ds": energy.torsion_energy.using(measure="arc_length", n_gauss=48),
    "derivative_energy3_ds": energy.derivative_energy.using(
        order=3, measure="arc_length", n_gauss=48
    ),
}


@pytest.fixture(scope="module")
def curve():
    return smooth_curve(21)


@pytest.mark.parametrize("name", sorted(GEOMETRIC))
def test_invariant_under_insertion_and_reparameterization(name, curve):
    f = GEOMETRIC[name]
    ref = f(curve)
    c2 = insert_knot(insert_knot(curve, 0.123), 0.9)
    assert f(c2) == pytest.approx(ref, rel=1e-9)
    # affine reparameterization to [2, 5]
    k = 2.0 + 3.0 * np.asarray(curve.knots)
    c3 = gnurbs.Curve(3, k, curve.control_points, curve.weights)
    assert f(c3) == pytest.approx(ref, rel=1e-11)
    # knot-gradient consistency: the value is invariant under t -> a + b t, so the
    # knot gradient is orthogonal to (1, ..., 1) and to the knots themselves
    g = quick_jit(jax.grad(f._fn))(curve).knots
    scale = np.abs(g).max() * np.abs(curve.knots).max() * len(g)
    assert abs(float(np.sum(g))) <= 1e-10 * scale
    assert abs(float(np.dot(g, curve.knots))) <= 1e-10 * scale


def test_invariant_under_rational_reparameterization_and_elevation():
    """A rational Bezier with weights w_i lambda^i is the same curve, re-parameterized."""
    rng = np.random.default_rng(0)
    cp = np.array([[0, 0, 0], [1, 0.5, 0.2], [2, 0.4, 0.6], [3, -0.2, 0.9]]) + 0.05 * rng.normal(
        size=(4, 3)
    )
    w = rng.uniform(0.8, 1.25, 4)
    knots = [0, 0, 0, 0, 1, 1, 1, 1]
    c = gnurbs.Curve(3, knots, cp, w)
    c2 = gnurbs.Curve(3, knots, cp, w * 1.3 ** np.arange(4))
    x = np.linspace(0.05, 0.95, 5)
    assert not np.allclose(c.evaluate(x), c2.evaluate(x))  # different parameterization
    c3 = elevate_bezier(c)
    np.testing.assert_allclose(c3.evaluate(x), c.evaluate(x), atol=1e-13)
    for name, f in GEOMETRIC.items():
        ref = f(c)
        # Gauss on a rational reparameterization is not exact: 48 nodes give ~1e-10
        assert f(c2) == pytest.approx(ref, rel=1e-8), name
        assert f(c3) == pytest.approx(ref, rel=1e-10), name
    # parameter-measure energies do depend on the parameterization
    assert energy.curvature_energy(c2) != pytest.approx(energy.curvature_energy(c), rel=1e-3)


def test_polyline_arc_length_ignores_interior_knots():
    """A degree-1 curve is its control polygon for any knots: d(length)/d(knot) = 0."""
    cp = np.array([[0, 0, 0], [1, 0, 0], [1, 2, 0], [3, 2, 1]], dtype=float)
    c = gnurbs.Curve(1, [0, 0, 0.2, 0.7, 1, 1], cp)
    exact = 1 + 2 + np.sqrt(5)
    assert energy.arc_length(c) == pytest.approx(exact, rel=1e-14)
    g = quick_jit(jax.grad(energy.arc_length._fn))(c)
    np.testing.assert_allclose(np.asarray(g.knots), 0.0, atol=1e-13)
    # while the parameter-measure energy |c'|^2 depends on them
    g2 = quick_jit(jax.grad(energy.derivative_energy.using(order=1)._fn))(c)
    assert np.abs(np.asarray(g2.knots)[2:4]).max() > 1e-3


def test_surface_area_invariant_under_knot_insertion():
    from energy_helpers import sphere

    s = sphere(1.0)
    # insert v = 0.1 in the u (profile) direction by hand, on every column (A5.3 row by row)
    cols = []
    for j in range(s.n_ctrl[1]):
        col = gnurbs.Curve(2, s.knots[0], s.control_points[:, j], s.weights[:, j])
        cols.append(insert_knot(col, 0.1))
    cp = np.stack([c.control_points for c in cols], axis=1)
    w = np.stack([c.weights for c in cols], axis=1)
    s2 = gnurbs.Surface((2, 2), (cols[0].knots, s.knots[1]), cp, w)
    a1 = energy.area(s, n_gauss=10)
    assert energy.area(s2, n_gauss=10) == pytest.approx(a1, rel=1e-11)
    assert a1 == pytest.approx(4 * np.pi, rel=1e-11)
