"""Energy functionals, degrees of freedom and constraints (Xie & Qin 2001, Sec. 3-6).

Every functional is a differentiable (JAX) function of a curve or surface,
exact in control points, weights and knots: the integrals are sums over
knot spans of Gauss quadratures whose nodes are affine maps of the traced span
ends, evaluated on the rational Bezier form of every element
(:mod:`gnurbs.energy.elements`). The built-ins are :class:`Primitive`
functionals: call one with a geometry for its value, with keyword options
(``measure``, ``n_gauss``, ``rule``, coefficients), and combine them
linearly (``1.0 * curvature_variation + 0.1 * least_motion(c0)``).

Calling a functional uses its fixed rule (``n_gauss`` Gauss nodes per span,
or ``rule``): the same rule the optimizer differentiates, exact only for
polynomial integrands (the exact sphere's area is off by 8.5e-8 relative at
the default 6 nodes). For an accurate value use :func:`measure`: adaptive
bisection to ``rtol=1e-12`` with an error estimate, and ``converged=False``
when it stops short (``energy.measure(energy.area, surface).value``).

Examples
--------
>>> import jax, numpy as np
>>> import gnurbs
>>> from gnurbs import energy
>>> c = gnurbs.Curve(3, [0, 0, 0, 0, 0.4, 1, 1, 1, 1],
...                  [[0, 0], [1, 2], [2, -1], [3, 1], [4, 0]])
>>> f = 1.0 * energy.curvature_variation + 0.1 * energy.least_motion(c)
>>> bool(abs(f(c) - energy.curvature_variation(c)) < 1e-12)  # no motion yet
True
>>> g = jax.jit(jax.grad(f))(c)  # curve-shaped: control points, weights, knots
>>> g.knots.shape, g.control_points.shape
((9,), (5, 2))
"""

from __future__ import annotations

from typing import Any

from . import dof as dof
from . import elements as elements
from . import freedom as freedom
from . import quadrature as quadrature
from .compose import Functional, Primitive
from .curves import (
    arc_length,
    arc_length_variation,
    curvature_energy,
    curve_curvature_variation,
    derivative_energy,
    torsion_energy,
    torsion_variation,
)
from .custom import register
from .dof import (
    Constraint,
    Dof,
    Freedom,
    Reduction,
    area_constraint,
    cyclic_constraints,
    normal_constraint,
    point_constraint,
)
from .measure import Measurement, measure
from .motion import hold_curvature, hold_normal, hold_position, least_motion
from .quadrature import Rule, gauss_legendre, graded, simpson
from .surfaces import (
    area,
    area_variation,
    gaussian_curvature,
    mean_curvature,
    membrane_energy,
    principal_curvature_energy,
    surface_curvature_variation,
    thin_plate_energy,
)


def _curvature_variation(
    geometry: Any,
    *,
    measure: str = "parameter",
    n_gauss: int | None = None,
    rule: Rule | None = None,
) -> Any:
    """Variation of curvature: ``int (d kappa/du)^2 du`` (curve) or
    ``int int sum_{i,j} (d k_i / d u_j)^2 du dv`` (surface); see
    :func:`~gnurbs.energy.curves.curve_curvature_variation` and
    :func:`~gnurbs.energy.surfaces.surface_curvature_variation`.
    ``n_gauss`` defaults to 8 (curves) and 6 (surfaces, per direction).
    """
    from ..core.curve import Curve

    if isinstance(geometry, Curve):
        return curve_curvature_variation._impl(
            geometry, measure=measure, n_gauss=8 if n_gauss is None else n_gauss, rule=rule
        )
    return surface_curvature_variation._impl(
        geometry, measure=measure, n_gauss=6 if n_gauss is None else n_gauss, rule=rule
    )


curvature_variation = Primitive(_curvature_variation, name="curvature_variation")

__all__ = [
    "Functional",
    "Primitive",
    "measure",
    "Measurement",
    "register",
    "derivative_energy",
    "arc_length",
    "curvature_energy",
    "curvature_variation",
    "curve_curvature_variation",
    "surface_curvature_variation",
    "arc_length_variation",
    "torsion_energy",
    "torsion_variation",
    "membrane_energy",
    "thin_plate_energy",
    "principal_curvature_energy",
    "area",
    "area_variation",
    "gaussian_curvature",
    "mean_curvature",
    "least_motion",
    "hold_position",
    "hold_normal",
    "hold_curvature",
    "Freedom",
    "Dof",
    "Reduction",
    "cyclic_constraints",
    "Constraint",
    "point_constraint",
    "normal_constraint",
    "area_constraint",
    "Rule",
    "gauss_legendre",
    "graded",
    "simpson",
    "dof",
    "elements",
    "freedom",
    "quadrature",
]
