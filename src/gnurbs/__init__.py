"""gnurbs: exact, differentiable NURBS and GNURBS curves and surfaces.

Importing gnurbs enables JAX's 64-bit mode (see :mod:`gnurbs._config`).
"""

from __future__ import annotations

from . import _config as _config  # noqa: F401  (float64 policy, first)
from . import knots as knots
from . import basis as basis
from ._errors import (
    ControlPointError,
    DegreeError,
    GnurbsError,
    KnotVectorError,
    OperationError,
    ParameterError,
    SchemaError,
    ShapeError,
    WeightError,
)
from .curve import Curve
from .surface import Surface
from .shapes import (
    arc,
    circle,
    cylinder,
    ellipse,
    line,
    periodic_curve,
    polyline,
    revolve,
    sphere,
    torus,
)

__version__ = "0.1.0"

__all__ = [
    "Curve",
    "Surface",
    "line",
    "polyline",
    "circle",
    "arc",
    "ellipse",
    "revolve",
    "cylinder",
    "sphere",
    "torus",
    "periodic_curve",
    "knots",
    "basis",
    "GnurbsError",
    "DegreeError",
    "KnotVectorError",
    "ControlPointError",
    "WeightError",
    "ParameterError",
    "ShapeError",
    "SchemaError",
    "OperationError",
    "__version__",
]
