"""Issue 13 items 6-7 at the energies' entry points: n_gauss limits, wrong kinds of geometry.

Each error is raised before anything is traced or compiled (the calls return at once).
"""

from __future__ import annotations

import jax
import pytest

import gnurbs
from gnurbs import energy
from gnurbs._guards import MAX_QUADRATURE_POINTS

CURVE = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 0.0, 0.0]])
SURFACE = gnurbs.Surface(
    (1, 1),
    ([0, 0, 1, 1], [0, 0, 1, 1]),
    [[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]],
)


@pytest.mark.parametrize(
    ("functional", "geometry", "message"),
    [
        (energy.area, CURVE, "geometry: area is a surface energy, it does not apply to a curve"),
        (energy.thin_plate_energy, CURVE, "thin_plate_energy is a surface energy"),
        (energy.curvature_energy, SURFACE, "curvature_energy is a curve energy"),
        (energy.arc_length.using(n_gauss=4), SURFACE, "arc_length is a curve energy"),
        (2.0 * energy.area + energy.arc_length, SURFACE, "arc_length is a curve energy"),
        (energy.least_motion(CURVE), SURFACE, "least_motion is a curve energy"),
        # built in the test: it evaluates the surface, and at collection that made each xdist
        # worker compile (or wait for) the evaluation kernels before any test ran
        (lambda: energy.hold_position(SURFACE, [0.5], [0.5]), CURVE, "hold_position is a surface"),
    ],
)
def test_an_energy_of_the_other_kind_names_the_argument(functional, geometry, message):
    if not isinstance(functional, energy.Functional):
        functional = functional()
    with pytest.raises(gnurbs.ParameterError, match=message):
        functional(geometry)
    with pytest.raises(gnurbs.ParameterError, match=message):
        functional.value_and_grad(geometry)
    with pytest.raises(gnurbs.ParameterError, match=message):  # traced: the same error
        jax.grad(functional)(geometry)


def test_an_energy_of_something_else_names_the_argument():
    with pytest.raises(gnurbs.ParameterError, match="geometry of area must be a gnurbs Curve"):
        energy.area("not a surface")
    # the energies that apply to both kinds still work on both (closed forms)
    assert energy.curvature_variation(CURVE) >= 0.0
    assert energy.area(SURFACE) > 1.0  # the bilinear patch is not flat: area above 1


@pytest.mark.parametrize("bad", [0, -3, MAX_QUADRATURE_POINTS + 1, 10**9, 2.5, True])
def test_n_gauss_has_the_documented_limit(bad):
    with pytest.raises(gnurbs.ParameterError, match="n_gauss"):
        energy.arc_length(CURVE, n_gauss=bad)
    with pytest.raises(gnurbs.ParameterError, match="n_gauss"):
        energy.area.using(n_gauss=bad)
    with pytest.raises(gnurbs.ParameterError, match="n_gauss"):
        energy.hold_position(CURVE, n_gauss=bad)


def test_n_gauss_at_the_limit_is_accepted():
    # straight segment of length 2: every rule integrates |c'| = 2 exactly
    line = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [2.0, 0.0]])
    assert energy.arc_length(line, n_gauss=MAX_QUADRATURE_POINTS) == pytest.approx(2.0, rel=1e-14)
    assert "MAX_QUADRATURE_POINTS" in _message(lambda: energy.arc_length(line, n_gauss=65))


def _message(fn):
    try:
        fn()
    except gnurbs.ParameterError as e:
        return str(e)
    raise AssertionError("no error")


def test_area_constraint_checks_n_gauss_and_value():
    with pytest.raises(gnurbs.ParameterError, match="n_gauss must be <= 64"):
        energy.area_constraint(1.0, n_gauss=65)
    with pytest.raises(gnurbs.ParameterError, match="value"):
        energy.area_constraint(float("nan"))
