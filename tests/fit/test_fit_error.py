"""Eq. 52 against closed forms and scipy.integrate.quad."""

from __future__ import annotations

import math

import numpy as np
import pytest
from fit_helpers import arc_angle, arc_speed, quad_error

from gnurbs import Curve, Surface
from gnurbs.domains import quarter_circle
from gnurbs.fit import error_pair, relative_l2_error
from gnurbs.fit.error import span_gauss_points


@pytest.mark.parametrize("radius", [1.0, 2.5])
def test_constant_fit_of_the_angle_closed_form(radius: float) -> None:
    # z_hat = c, z = phi (polar angle); dGamma = r dphi, so both integrals are in closed form
    c = 0.3
    base = quarter_circle(radius, degree=3, n_spans=2)
    fitted = base.add_coordinate(np.full(base.n_ctrl, c))
    a = math.pi / 2
    num = radius * ((a - c) ** 3 + c**3) / 3.0
    den = radius * a**2 / 2
    den2 = radius * a**3 / 3
    e, e_root = error_pair(fitted, arc_angle)
    assert e == pytest.approx(math.sqrt(num) / den, rel=1e-13)
    assert e_root == pytest.approx(math.sqrt(num / den2), rel=1e-13)
    assert relative_l2_error(fitted, arc_angle, denominator="root") == e_root


def test_against_quad_for_a_rational_height() -> None:
    base = quarter_circle(1.0, degree=2, n_spans=3)
    zc = np.array([0.1, 0.7, 0.4, 1.3, 1.6])
    fitted = base.add_coordinate(zc)

    def zhat(t: float) -> float:
        return float(fitted.evaluate(np.array([t]))[0, 2])

    def z(t: float) -> float:
        return math.exp(t) * math.sin(3 * t) + 1.0

    e, e_root = error_pair(fitted, lambda t: np.exp(t) * np.sin(3 * t) + 1.0)
    qe, qr = quad_error(zhat, z, arc_speed, points=[1 / 3, 2 / 3])
    assert e == pytest.approx(qe, rel=1e-6)  # quad's finite-difference speed limits this
    assert e_root == pytest.approx(qr, rel=1e-6)


def test_surface_area_closed_form() -> None:
    # planar square [0, 2] x [0, 3] (bilinear), z_hat = 1, z = x + y: closed-form integrals
    base = Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[0, 0], [0, 3]], [[2, 0], [2, 3]]])
    cp = np.concatenate([np.asarray(base.control_points), np.ones((2, 2, 1))], axis=-1)
    fitted = Surface(base.degrees, base.knots, cp)

    def exact(u, v):
        return 2 * u + 3 * v

    # int over the rectangle of (1 - x - y)^2 and of (x + y), x in [0,2], y in [0,3]
    from scipy import integrate

    num = integrate.dblquad(lambda y, x: (1 - x - y) ** 2, 0, 2, 0, 3)[0]
    den = 2 * 3 * (1 + 1.5)
    assert relative_l2_error(fitted, exact) == pytest.approx(math.sqrt(num) / den, rel=1e-12)


def test_gauss_points_cover_every_span() -> None:
    t, w = span_gauss_points(np.array([0, 0, 0, 0.25, 1, 1, 1.0]), 2, 5)
    assert t.size == 10 and w.sum() == pytest.approx(1.0, abs=1e-15)
    assert np.sum(w * t**9) == pytest.approx(0.1, rel=1e-13)  # exact to degree 9 per span


def test_doc_example_segment() -> None:
    c = Curve(1, [0, 0, 1, 1], [[0.0, 1.5], [1.0, 1.5]])
    assert relative_l2_error(c, lambda t: np.ones_like(t)) == pytest.approx(0.5, rel=1e-14)
