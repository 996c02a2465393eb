"""Closed forms: circle, sphere, bilinear patch, twisted cubic (independent values)."""

from __future__ import annotations

import numpy as np
import pytest
from energy_helpers import circle, sphere
from scipy import integrate

import gnurbs
from gnurbs import energy


@pytest.mark.parametrize("r", [0.5, 2.0])
def test_circle_arc_length_and_curvature(r):
    c = circle(r, center=(0.3, -1.0))
    assert energy.arc_length(c, n_gauss=16) == pytest.approx(2 * np.pi * r, rel=1e-13)
    # int kappa^2 ds = (1/r^2) 2 pi r
    got = energy.curvature_energy(c, measure="arc_length", n_gauss=16)
    assert got == pytest.approx(2 * np.pi / r, rel=1e-13)
    # kappa = 1/r everywhere, so int kappa^2 du over the unit domain is 1/r^2
    assert energy.curvature_energy(c, n_gauss=16) == pytest.approx(1 / r**2, rel=1e-13)
    # |c''|^2 in arc length is kappa^2: the same integral
    de = energy.derivative_energy(c, order=2, measure="arc_length", n_gauss=16)
    assert de == pytest.approx(2 * np.pi / r, rel=1e-12)
    de1 = energy.derivative_energy(c, order=1, measure="arc_length", n_gauss=16)
    assert de1 == pytest.approx(2 * np.pi * r, rel=1e-13)  # |c_s| = 1


def test_circle_curvature_variation_is_zero():
    c = circle(1.7)
    for measure in ("parameter", "arc_length"):
        assert abs(energy.curvature_variation(c, measure=measure)) < 1e-20
    # the speed of this parameterization is not constant: its variation is not 0
    assert energy.arc_length_variation(c) > 1e-2


def test_circle_3d_curvature_variation_is_zero():
    c2 = circle(1.3)
    cp = np.concatenate([np.asarray(c2.control_points), np.full((9, 1), 0.4)], axis=1)
    c = gnurbs.Curve(2, c2.knots, cp, c2.weights)
    assert abs(energy.curvature_variation(c)) < 1e-20
    assert abs(energy.torsion_energy(c)) < 1e-25  # planar


def test_sphere_area_and_curvature():
    r = 1.6
    s = sphere(r)
    assert energy.area(s, n_gauss=12) == pytest.approx(4 * np.pi * r**2, rel=1e-12)
    # k1 = k2 = 1/r: int (k1^2 + k2^2) dA = 8 pi, independent of r
    pce = energy.principal_curvature_energy(s, c1=1.0, c2=1.0, measure="area", n_gauss=12)
    assert pce == pytest.approx(8 * np.pi, rel=1e-12)
    pce2 = energy.principal_curvature_energy(s, c1=2.0, c2=0.5, measure="area", n_gauss=12)
    # k1 - k2 = 2 sqrt(H^2 - K) at an umbilic: rounding of H^2 - K ~ 1e-16 gives ~1e-8
    assert pce2 == pytest.approx(2.5 / r**2 * 4 * np.pi * r**2, rel=1e-7)
    for measure in ("parameter", "area"):
        assert abs(energy.curvature_variation(s, measure=measure, n_gauss=6)) < 1e-16
    u = np.array([0.1, 0.3, 0.77])
    v = np.array([0.05, 0.6, 0.9])
    np.testing.assert_allclose(energy.gaussian_curvature(s, u, v), 1 / r**2, rtol=1e-12)
    np.testing.assert_allclose(np.abs(energy.mean_curvature(s, u, v)), 1 / r, rtol=1e-12)


def _bilinear(p00, p10, p01, p11, a, b):
    cp = np.array([[p00, p01], [p10, p11]], dtype=float)
    return gnurbs.Surface((1, 1), ([0, 0, a, a], [0, 0, b, b]), cp)


def test_bilinear_membrane_and_thin_plate_by_hand():
    p00, p10, p01, p11 = (0, 0, 0), (2, 0, 0.5), (0, 1, 0), (2.5, 1.5, 1)
    a, b = 2.0, 3.0
    s = _bilinear(p00, p10, p01, p11, a, b)
    pa, pb = np.subtract(p10, p00), np.subtract(p11, p01)  # s_u = ((1-y) pa + y pb) / a
    qa, qb = np.subtract(p01, p00), np.subtract(p11, p10)  # s_v = ((1-x) qa + x qb) / b
    int_u = (pa @ pa + pa @ pb + pb @ pb) / 3 / a**2 * a * b
    int_v = (qa @ qa + qa @ qb + qb @ qb) / 3 / b**2 * a * b
    twist = np.add(np.subtract(p11, p10), np.subtract(p00, p01)) / (a * b)
    got = energy.membrane_energy(s, c1=0.7, c2=1.9, n_gauss=3)
    assert got == pytest.approx(0.7 * int_u + 1.9 * int_v, rel=1e-14)
    tp = energy.thin_plate_energy(s, c1=5.0, c2=0.3, c3=7.0, n_gauss=3)
    assert tp == pytest.approx(0.3 * (twist @ twist) * a * b, rel=1e-14)


def _twisted_cubic(scale=1.0):
    """c(t) = (t, t^2, t^3) on [0, 1] as a cubic Bezier (exact power-to-Bernstein)."""
    cp = np.array([[0, 0, 0], [1 / 3, 0, 0], [2 / 3, 1 / 3, 0], [1, 1, 1]]) * scale
    return gnurbs.Curve(3, [0, 0, 0, 0, 1, 1, 1, 1], cp)


def test_twisted_cubic_torsion():
    c = _twisted_cubic()

    def tau(t):  # det(c', c'', c''') / |c' x c''|^2 = 12 / (36 t^4 + 36 t^2 + 4)
        return 3.0 / (9 * t**4 + 9 * t**2 + 1)

    def speed(t):
        return np.sqrt(1 + 4 * t**2 + 9 * t**4)

    def dtau(t):
        return -3.0 * (36 * t**3 + 18 * t) / (9 * t**4 + 9 * t**2 + 1) ** 2

    quad = lambda f: integrate.quad(f, 0, 1, epsabs=1e-14, epsrel=1e-13)[0]  # noqa: E731
    assert energy.torsion_energy(c, n_gauss=30) == pytest.approx(
        quad(lambda t: tau(t) ** 2), rel=1e-11
    )
    got = energy.torsion_energy(c, measure="arc_length", n_gauss=30)
    assert got == pytest.approx(quad(lambda t: tau(t) ** 2 * speed(t)), rel=1e-11)
    got = energy.torsion_variation(c, n_gauss=30)
    assert got == pytest.approx(quad(lambda t: dtau(t) ** 2), rel=1e-11)
    got = energy.torsion_variation(c, measure="arc_length", n_gauss=30)
    assert got == pytest.approx(quad(lambda t: dtau(t) ** 2 / speed(t)), rel=1e-11)


def test_helix_torsion_against_finite_differences_of_points():
    """A cubic spline through helix points; torsion integral vs torsion from point differences."""
    from scipy.interpolate import make_interp_spline

    t = np.linspace(0, 2 * np.pi, 25)
    pts = np.stack([np.cos(t), np.sin(t), 0.3 * t], 1)
    sp = make_interp_spline(t / t[-1], pts, k=3)
    c = gnurbs.Curve(3, sp.t, sp.c)
    # independent: torsion from central differences of points of the scipy spline
    x = (np.arange(7) * 3 + 1.5) / 24  # midway between the knots i / 24
    h = 1e-3
    d = [sp(x + j * h) for j in (-2, -1, 0, 1, 2)]
    d1 = (d[3] - d[1]) / (2 * h)
    d2 = (d[3] - 2 * d[2] + d[1]) / h**2
    d3 = (d[4] - 2 * d[3] + 2 * d[1] - d[0]) / (2 * h**3)
    cr = np.cross(d1, d2)
    tau_fd = np.einsum("ij,ij->i", cr, d3) / np.einsum("ij,ij->i", cr, cr)
    from gnurbs.energy.curves import torsion

    tau = np.asarray(torsion(c.derivatives(x, 3)))
    np.testing.assert_allclose(tau, tau_fd, rtol=1e-4)
    # and the helix value 0.3 / (1 + 0.09) approximately
    np.testing.assert_allclose(tau, 0.3 / 1.09, rtol=2e-2)


def test_derivative_energy_against_scipy():
    from scipy.interpolate import BSpline

    rng = np.random.default_rng(3)
    knots = [0, 0, 0, 0, 0.3, 0.5, 1, 1, 1, 1]
    cp = rng.normal(size=(6, 2))
    c = gnurbs.Curve(3, knots, cp)
    sp = BSpline(np.array(knots, float), cp, 3)
    for order in range(4):
        dsp = sp.derivative(order) if order else sp
        ref = sum(
            integrate.quad(lambda t, dsp=dsp: float(np.sum(dsp(t) ** 2)), a, b, epsabs=1e-14)[0]
            for a, b in [(0, 0.3), (0.3, 0.5), (0.5, 1)]
        )
        assert energy.derivative_energy(c, order=order, n_gauss=4) == pytest.approx(ref, rel=1e-12)
    assert energy.derivative_energy(c, order=5) == 0.0
