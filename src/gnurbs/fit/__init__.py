"""Fitting a height (or scalar field) over a fixed curve or surface (Taheri et al. Sec. 4).

* :func:`fit_linear` / :func:`fit_surface_linear`: NURBS, linear least squares on
  the fixed rational basis (eq. 36-37).
* :func:`fit_ma` / :func:`fit_surface_ma`: 1st GNURBS, decoupled out-of-plane
  weights by Ma's two-step linear method (eq. 38-49), optional nonlinear polish.
* :func:`fit_gr`: 2nd GNURBS (GR-Bezier, GR-NURBS), generalized order elevation
  and nonlinear least squares (eq. 27-34, 50-51).
* :func:`fit_gr_surface`: 2nd GNURBS over surfaces, a tensor-product (non-separable) multiplier
  by :func:`elevate_surface_with_multiplier`, nonlinear least squares with the analytic Jacobian.
* :func:`relative_l2_error`: eq. 52 by per-span Gauss-Legendre quadrature.

Every fit returns a :class:`FitResult` and never returns non-positive weights.
"""

from __future__ import annotations

from .error import error_pair, relative_l2_error
from .grbezier import elevation_operator, fit_gr
from .grsurface import elevate_surface_with_multiplier, fit_gr_surface, surface_elevation_operator
from .linear import fit_linear, lstsq_fixed, rational_design_matrix
from .ma import fit_ma, ma_solve, ma_solve_shared, ma_weights
from .results import FitResult, SolverReport
from .surfaces import fit_surface_linear, fit_surface_ma, surface_design_matrix

__all__ = [
    "FitResult",
    "SolverReport",
    "fit_linear",
    "fit_ma",
    "fit_gr",
    "fit_surface_linear",
    "fit_surface_ma",
    "fit_gr_surface",
    "elevate_surface_with_multiplier",
    "surface_elevation_operator",
    "relative_l2_error",
    "error_pair",
    "elevation_operator",
    "lstsq_fixed",
    "rational_design_matrix",
    "surface_design_matrix",
    "ma_solve",
    "ma_solve_shared",
    "ma_weights",
]
