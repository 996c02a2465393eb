"""splipy ``Curve`` / ``Surface``.

splipy names a basis by its *order* (``degree + 1``) and stores rational
control points homogeneously, ``[w * x, ..., w]``; surface control points
have shape ``(n_u, n_v, dim)``. A GNURBS goes out as its exact NURBS
(``to_nurbs()``). The basis of one direction is built by one function
(:func:`basis_to_splipy`), which takes ``periodic`` for later use; only
``periodic=False`` is supported.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import Curve, Surface
from .._errors import MissingDependencyError, OperationError

__all__ = ["to_splipy", "from_splipy", "basis_to_splipy"]


def _splipy() -> Any:
    try:
        import splipy
    except ImportError:
        raise MissingDependencyError("splipy is not installed: pip install splipy") from None
    return splipy


def basis_to_splipy(knots: Any, degree: int, *, periodic: bool = False) -> Any:
    """``splipy.BSplineBasis(order=degree + 1, knots=knots)`` of one direction."""
    if periodic:
        raise OperationError("periodic=True: periodic knot vectors are not supported yet")
    return _splipy().BSplineBasis(order=degree + 1, knots=np.asarray(knots, dtype=np.float64))


def to_splipy(obj: Curve | Surface) -> Any:
    """A splipy curve or surface equal to a gnurbs one.

    Examples
    --------
    >>> import gnurbs
    >>> s = to_splipy(gnurbs.circle([0, 0, 0], 2.0))
    >>> [round(float(x), 12) for x in s(0.0)], s.rational
    ([2.0, 0.0, 0.0], True)
    """
    splipy = _splipy()
    geom = obj.to_nurbs() if obj.is_gnurbs else obj
    cp = np.asarray(geom.homogeneous if geom.is_rational else geom.control_points)
    cp = np.array(cp, dtype=np.float64)
    if isinstance(geom, Curve):
        return splipy.Curve(basis_to_splipy(geom.knots, geom.degree), cp, geom.is_rational)
    bu = basis_to_splipy(geom.knots[0], geom.degrees[0])
    bv = basis_to_splipy(geom.knots[1], geom.degrees[1])
    flat = cp.transpose(1, 0, 2).reshape(-1, cp.shape[-1])  # u varies fastest
    return splipy.Surface(bu, bv, flat, geom.is_rational)


def from_splipy(geometry: Any) -> Curve | Surface:
    """A gnurbs curve or surface equal to a splipy ``Curve`` or ``Surface``.

    Periodic splipy bases are not supported (:class:`OperationError`).

    Examples
    --------
    >>> import gnurbs
    >>> c = gnurbs.circle([0, 0, 0], 2.0)
    >>> from_splipy(to_splipy(c)).weights.tolist() == c.weights.tolist()
    True
    """
    splipy = _splipy()
    if not isinstance(geometry, splipy.Curve | splipy.Surface):
        raise OperationError(
            f"geometry: expected a splipy Curve or Surface, got {type(geometry).__name__}"
        )
    for i, b in enumerate(geometry.bases):
        if b.periodic >= 0:
            raise OperationError(
                f"geometry.bases[{i}]: periodic splipy bases (periodic={b.periodic}) are not "
                "supported yet"
            )
    h = np.array(geometry.controlpoints, dtype=np.float64)
    cp, w = (h[..., :-1] / h[..., -1:], h[..., -1]) if geometry.rational else (h, None)
    degrees = [int(b.order) - 1 for b in geometry.bases]
    knots = [np.asarray(b.knots, dtype=np.float64) for b in geometry.bases]
    if isinstance(geometry, splipy.Curve):
        return Curve(degrees[0], knots[0], cp, w)
    return Surface((degrees[0], degrees[1]), (knots[0], knots[1]), cp, w)
