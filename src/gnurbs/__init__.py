"""gnurbs: exact, differentiable NURBS and GNURBS curves and surfaces.

Importing gnurbs enables JAX's 64-bit mode (see :mod:`gnurbs._config`): every
result is float64, traced or not.

The public API: :class:`Curve` and :class:`Surface` (B-spline, NURBS or
GNURBS by the shape of ``weights``), the exact constructors of
:mod:`gnurbs.shapes` and :mod:`gnurbs.domains`, :func:`multiply` (products of
B-spline functions), and the subpackages :mod:`gnurbs.knots`,
:mod:`gnurbs.basis`, :mod:`gnurbs.properties`, :mod:`gnurbs.io`,
:mod:`gnurbs.energy` and :mod:`gnurbs.fit` (imported on first use).
"""

from __future__ import annotations

from . import _config as _config  # noqa: F401  (float64 policy, first)
from . import basis as basis
from . import knots as knots
from . import optimize as optimize  # the module (calling it is deprecated)
from . import properties as properties
from . import toolkit as toolkit
from ._config import PrecisionError
from ._errors import (
    ArgumentTypeError,
    ControlPointError,
    DegreeError,
    FormatError,
    GnurbsError,
    KnotVectorError,
    MissingDependencyError,
    OperationError,
    ParameterError,
    SchemaError,
    ShapeError,
    WeightError,
)
from ._version import __version__ as __version__  # noqa: E402
from .core.curve import Curve
from .core.surface import Surface
from .domains import lift, lift_surface, quarter_circle
from .operations import multiply
from .optimize import minimize
from .periodic import make_periodic
from .shapes import (
    arc,
    circle,
    cylinder,
    ellipse,
    line,
    periodic_curve,
    periodic_surface,
    polyline,
    revolve,
    sphere,
    torus,
)
from .toolkit import approximate, approximate_surface, interpolate, interpolate_surface

__all__ = [
    "Curve",
    "Surface",
    "multiply",
    "minimize",
    "interpolate",
    "interpolate_surface",
    "approximate",
    "approximate_surface",
    "toolkit",
    "optimize",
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
    "periodic_surface",
    "make_periodic",
    "quarter_circle",
    "lift",
    "lift_surface",
    "knots",
    "basis",
    "properties",
    "GnurbsError",
    "DegreeError",
    "KnotVectorError",
    "ControlPointError",
    "WeightError",
    "ParameterError",
    "ShapeError",
    "SchemaError",
    "OperationError",
    "PrecisionError",
    "FormatError",
    "MissingDependencyError",
    "ArgumentTypeError",
    "__version__",
]


def __getattr__(name: str):
    """Lazy subpackages ``gnurbs.io``, ``gnurbs.interop``, ``gnurbs.energy`` and ``gnurbs.fit``."""
    import importlib

    if name in ("io", "interop", "energy", "fit"):
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'gnurbs' has no attribute {name!r}")
