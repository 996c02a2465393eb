"""Fitting toolkit: from points to splines and back.

* :mod:`~gnurbs.toolkit.parameterize`: sample parameters (uniform, chord length,
  centripetal; averaged over grids) and knot vectors (averaging, eq. 9.8; the
  approximation rule, eq. 9.68; periodic variants).
* :mod:`~gnurbs.toolkit.interpolate`: global interpolation of curves (A9.1, end
  derivatives, periodic) and surfaces (A9.4).
* :mod:`~gnurbs.toolkit.approximate` and :mod:`~gnurbs.toolkit.approximate_surface`:
  least squares (fixed ends or not, per-point weights, given knots or weights)
  and fits to a tolerance with Hoschek parameter correction.
* :mod:`~gnurbs.toolkit.project`: global closest points on curves and surfaces
  (NURBS and GNURBS), vectorized over the query points; curves by the Bezier
  clipping of :mod:`~gnurbs.toolkit.clipping`.
* :mod:`~gnurbs.toolkit.derivative`: the derivative of a curve as a curve (the
  hodograph; the exact quotient rule for rational curves), surface partials.
* :mod:`~gnurbs.toolkit.arclength`: parameter at an arc length, equally spaced
  points, an arc-length-parameterized approximation.

Layer: above the core (curve, surface, algorithms) and :mod:`gnurbs.fit`, below
energies and sculpting.
"""

from __future__ import annotations

from ..core.curve import TOOLKIT_METHODS
from .approximate import (
    ApproximationResult,
    approximate,
    correct_parameters,
    fit_curve,
    least_squares_curve,
)
from .approximate_surface import approximate_surface, fit_surface, least_squares_surface
from .arclength import arc_length_parameterization, equally_spaced, parameter_at_length
from .derivative import derivative_curve, derivative_surface
from .interpolate import interpolate, interpolate_surface
from .parameterize import (
    approximation_knots,
    curve_parameters,
    grid_parameters,
    interpolation_knots,
    periodic_knots_from_breaks,
)
from .project import invert_curve, invert_surface, project_curve, project_surface

# the core's delegating methods (Curve.project, ...) find their implementations here
TOOLKIT_METHODS.update(
    {
        "Curve.project": project_curve,
        "Curve.derivative": derivative_curve,
        "Curve.parameter_at_length": parameter_at_length,
        "Surface.project": project_surface,
        "Surface.derivative": derivative_surface,
    }
)

__all__ = [
    "curve_parameters",
    "grid_parameters",
    "interpolation_knots",
    "approximation_knots",
    "periodic_knots_from_breaks",
    "interpolate",
    "interpolate_surface",
    "least_squares_curve",
    "fit_curve",
    "approximate",
    "correct_parameters",
    "ApproximationResult",
    "least_squares_surface",
    "fit_surface",
    "approximate_surface",
    "project_curve",
    "project_surface",
    "invert_curve",
    "invert_surface",
    "derivative_curve",
    "derivative_surface",
    "parameter_at_length",
    "equally_spaced",
    "arc_length_parameterization",
]
