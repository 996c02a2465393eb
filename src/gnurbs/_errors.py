"""Specific exceptions of gnurbs.

Every public boundary validates its input and raises one of these
:class:`ValueError` subclasses, with a message that names the argument, the
bad value and the rule it breaks.
"""

from __future__ import annotations

__all__ = [
    "GnurbsError",
    "DegreeError",
    "KnotVectorError",
    "ControlPointError",
    "WeightError",
    "ParameterError",
    "ShapeError",
    "SchemaError",
    "OperationError",
    "FormatError",
    "MissingDependencyError",
    "ArgumentTypeError",
]


class GnurbsError(ValueError):
    """Base class of all gnurbs input errors (a :class:`ValueError`)."""


class DegreeError(GnurbsError):
    """A degree is negative, not an integer, or too large for the data."""


class KnotVectorError(GnurbsError):
    """A knot vector is malformed: decreasing, wrong length, excess multiplicity..."""


class ControlPointError(GnurbsError):
    """Control points are malformed: wrong rank, NaN or infinite entries..."""


class WeightError(GnurbsError):
    """Weights are malformed: non-positive, NaN, or of the wrong shape."""


class ParameterError(GnurbsError):
    """A parameter is outside the domain, NaN, or otherwise invalid."""


class ShapeError(GnurbsError):
    """Array shapes do not agree with each other."""


class SchemaError(GnurbsError):
    """A serialized file does not follow the gnurbs schema."""


class OperationError(GnurbsError):
    """An operation cannot be applied to this geometry (e.g. an affine map on a GNURBS)."""


class FormatError(GnurbsError):
    """A file cannot be read or written in its format.

    Raised for an unknown file extension, a file the format's library cannot
    parse (truncated, malformed, 0 bytes), and an entity gnurbs cannot
    represent in (or read from) that format; the message names the file, the
    entity and the rule.
    """


class MissingDependencyError(GnurbsError, ImportError):
    """An optional dependency is not installed; the message says what to install.

    Both a :class:`GnurbsError` (a ``ValueError``) and an :class:`ImportError`.
    """


class ArgumentTypeError(GnurbsError, TypeError):
    """An argument is not of the kind the function takes (``None`` or a string for a curve...).

    Both a :class:`GnurbsError` (a ``ValueError``) and a :class:`TypeError`,
    so ``except TypeError`` written against earlier versions still catches it.
    The message names the argument, what it got and what it takes.
    """
