"""energy.measure: value queries to 1e-12 relative with an error estimate (issue 13, item 8).

References are independent: closed forms (sphere and circle) and
``scipy.integrate.quad`` on the host derivative (GNURBS arc length).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import integrate

import gnurbs
from gnurbs import ParameterError
from gnurbs import energy as E


def test_sphere_area_to_1e_12_where_the_fixed_rule_is_off_by_8e_8():
    s = gnurbs.sphere([0, 0, 0], 1.5)
    exact = 4 * math.pi * 1.5**2
    fixed = float(E.area(s))
    assert abs(fixed / exact - 1) > 1e-8  # the optimizer's fixed rule, stated
    m = E.measure(E.area, s)
    assert m.converged
    assert abs(m.value / exact - 1) < 1e-12
    assert m.error <= 1e-12 * m.value


def test_gnurbs_arc_length_against_scipy_quad():
    rng = np.random.default_rng(1)
    c = gnurbs.Curve(
        3,
        [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1],
        rng.standard_normal((6, 3)),
        rng.uniform(0.2, 3, (6, 3)),
    )

    def speed(u: float) -> float:
        return float(np.linalg.norm(c.derivatives(np.array([u]), 1)[1, 0]))

    pieces = [(0.0, 0.3), (0.3, 0.6), (0.6, 1.0)]
    ref = sum(integrate.quad(speed, a, b, epsabs=0, epsrel=2e-14, limit=200)[0] for a, b in pieces)
    assert abs(float(E.arc_length(c)) / ref - 1) > 1e-5  # fixed rule
    m = E.measure(E.arc_length, c)
    assert m.converged and abs(m.value / ref - 1) < 1e-12
    assert abs(c.arc_length() / ref - 1) < 1e-12  # Curve.arc_length is a value query too


def test_circle_length_and_options():
    m = E.measure(E.arc_length, gnurbs.circle([0, 0], 2.0), rtol=1e-13)
    assert m.converged and abs(m.value - 4 * math.pi) < 1e-12 * 4 * math.pi
    assert float(m) == m.value


def test_measure_says_when_it_did_not_converge():
    m = E.measure(E.arc_length, gnurbs.circle([0, 0], 2.0), rtol=0.0, max_levels=1)
    assert not m.converged
    assert m.n_levels == 2 and m.error > 0


@pytest.mark.parametrize(
    ("kwargs", "pattern"),
    [
        ({"rtol": float("nan")}, "^rtol must be a finite real number"),
        ({"max_levels": 10**6}, r"^max_levels must be <= 12 \(MAX_LEVELS"),
        ({"n_gauss": 0}, "^n_gauss must be >= 1"),
        ({"options": {"rule": None}}, "^options must not hold rule"),
    ],
)
def test_measure_validates_its_options(kwargs, pattern):
    with pytest.raises(ParameterError, match=pattern):
        E.measure(E.arc_length, gnurbs.circle([0, 0], 1.0), **kwargs)


def test_measure_refuses_a_functional_without_a_rule():
    with pytest.raises(ParameterError, match="^functional must be a built-in"):
        E.measure(1.0 * E.arc_length, gnurbs.circle([0, 0], 1.0))
