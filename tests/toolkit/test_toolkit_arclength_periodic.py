"""Arc length across the period of a periodic curve (issue 16): scipy ``quad`` as reference."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

import gnurbs
from gnurbs.toolkit import parameter_at_length


@pytest.fixture(scope="module")
def closed() -> gnurbs.Curve:
    """A closed rational cubic on a non-uniform periodic knot vector (not a circle)."""
    pts = [[2.0, 0.0], [1.0, 1.5], [-1.0, 1.0], [-2.0, -0.5], [0.0, -1.5], [1.5, -1.0]]
    return gnurbs.periodic_curve(3, pts, weights=[1.0, 2.0, 0.5, 1.0, 1.5, 0.8])


def _quad_length(c: gnurbs.Curve, a: float, b: float) -> float:
    """int_a^b |C'(t)| dt by scipy quad, one call per knot span (evaluation wraps)."""
    d0, d1 = c.domain
    period = d1 - d0
    lo, hi = min(a, b), max(a, b)
    knots = np.unique(np.asarray(c.knots))
    knots = knots[(knots >= d0) & (knots < d1)]
    k0, k1 = int(np.floor((lo - d0) / period)) - 1, int(np.ceil((hi - d0) / period)) + 1
    brk = np.concatenate([knots + k * period for k in range(k0, k1 + 1)])
    brk = np.unique(np.r_[lo, hi, brk[(brk > lo) & (brk < hi)]])

    def speed(t: float) -> float:
        return float(np.linalg.norm(c.derivatives([t], 1)[1, 0]))

    return sum(
        quad(speed, x0, x1, epsabs=0, epsrel=1e-13)[0]
        for x0, x1 in zip(brk[:-1], brk[1:], strict=True)
    )


def test_periodic_arc_length_wraps_and_counts_turns(closed: gnurbs.Curve) -> None:
    d0, d1 = closed.domain
    period = d1 - d0
    assert closed.is_periodic
    cases = [
        (d0 + 0.3 * period, d1 + 0.2 * period),  # across the seam
        (d1 + 0.7 * period, d0 - 1.6 * period),  # b < a, two turns and more, outside the domain
        (-5.25 * period, -4.9 * period),  # far outside, inside one period
        (d0 + 0.1 * period, d0 + 3.1 * period),  # three whole turns
    ]
    for a, b in cases:
        ref = _quad_length(closed, a, b)
        assert closed.arc_length(a, b) == pytest.approx(ref, rel=1e-11)
        assert closed.arc_length(b, a) == closed.arc_length(a, b)
    whole = closed.arc_length()
    assert closed.arc_length(d0 + 0.1 * period, d0 + 3.1 * period) == pytest.approx(
        3 * whole, 1e-12
    )


def test_open_curve_keeps_domain_check() -> None:
    c = gnurbs.line([0, 0], [1, 0])
    with pytest.raises(gnurbs.ParameterError, match="domain"):
        c.arc_length(0.0, 1.5)


def test_parameter_at_length_beyond_one_period(closed: gnurbs.Curve) -> None:
    d0, _ = closed.domain
    whole = closed.arc_length()
    s = np.array([-1.3, 0.4, 2.5, 7.25]) * whole
    u = parameter_at_length(closed, s)
    for si, ui in zip(s, u, strict=True):  # the signed length from d0 to u equals s
        ref = _quad_length(closed, d0, float(ui))
        assert np.sign(ui - d0) * ref == pytest.approx(si, rel=1e-10)
