"""splipy ``Curve`` / ``Surface``.

splipy names a basis by its *order* (``degree + 1``) and stores rational
control points homogeneously, ``[w * x, ..., w]``; surface control points
have shape ``(n_u, n_v, dim)``. A GNURBS goes out as its exact NURBS
(``to_nurbs()``). The basis of one direction is built by one function
(:func:`basis_to_splipy`). Periodic directions map to splipy's periodic
bases both ways (``BSplineBasis(..., periodic=r)``: the same knot window, the
``L`` distinct control points; gnurbs repeats the first ``r + 1``).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._errors import MissingDependencyError, OperationError
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = ["to_splipy", "from_splipy", "basis_to_splipy"]


def _splipy() -> Any:
    try:
        import splipy
    except ImportError:
        raise MissingDependencyError("splipy is not installed: pip install splipy") from None
    return splipy


def basis_to_splipy(knots: Any, degree: int, *, periodic: bool = False) -> Any:
    """``splipy.BSplineBasis(order=degree + 1, knots=knots)`` of one direction.

    ``periodic=True`` gives splipy's periodic basis with ``periodic = r``, the
    seam continuity of the canonical periodic window ``knots``
    (:func:`gnurbs.algorithms.periodic.canonical`).
    """
    from ..algorithms.periodic import knot_seam

    k = np.asarray(knots, dtype=np.float64)
    if not periodic:
        return _splipy().BSplineBasis(order=degree + 1, knots=k)
    s = knot_seam(degree, k, k.size - degree - 1)
    if s is None or s.n_wrapped != s.continuity + 1:
        raise OperationError(
            "periodic=True: knots must be a canonical periodic window (knots[i + L] = knots[i] "
            "+ period, n_ctrl = L + r + 1)"
        )
    return _splipy().BSplineBasis(order=degree + 1, knots=k, periodic=s.continuity)


def _periodic_layout(geom: Any) -> tuple[Any, list[int | None]]:
    """Canonical windows in the periodic directions, and their counts of distinct rows."""
    from ..algorithms import periodic as _periodic

    degrees = [geom.degree] if isinstance(geom, Curve) else list(geom.degrees)
    knots = [geom.knots] if isinstance(geom, Curve) else list(geom.knots)
    seams = (geom._host_seam(),) if isinstance(geom, Curve) else geom._seams()
    h = np.asarray(geom.homogeneous)
    counts: list[int | None] = []
    for ax, s in enumerate(seams):
        if s is not None:
            knots[ax], h = _periodic.canonical(degrees[ax], knots[ax], h, s, axis=ax)
        counts.append(None if s is None else s.n_period)
    d, k = geom.dim, geom.n_weight_columns
    if isinstance(geom, Curve):
        return Curve._from_homogeneous(degrees[0], knots[0], h, d, k), counts
    return Surface._from_homogeneous((degrees[0], degrees[1]), tuple(knots), h, d, k), counts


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
    geom, counts = _periodic_layout(obj.to_nurbs() if obj.is_gnurbs else obj)
    cp = np.asarray(geom.homogeneous if geom.is_rational else geom.control_points)
    cp = np.array(cp, dtype=np.float64)
    for ax, n_period in enumerate(counts):  # splipy keeps the distinct rows only
        if n_period is not None:
            cp = np.take(cp, np.arange(n_period), axis=ax)
    if isinstance(geom, Curve):
        basis = basis_to_splipy(geom.knots, geom.degree, periodic=counts[0] is not None)
        return splipy.Curve(basis, cp, geom.is_rational)
    bu = basis_to_splipy(geom.knots[0], geom.degrees[0], periodic=counts[0] is not None)
    bv = basis_to_splipy(geom.knots[1], geom.degrees[1], periodic=counts[1] is not None)
    flat = cp.transpose(1, 0, 2).reshape(-1, cp.shape[-1])  # u varies fastest
    return splipy.Surface(bu, bv, flat, geom.is_rational)


def from_splipy(geometry: Any) -> Curve | Surface:
    """A gnurbs curve or surface equal to a splipy ``Curve`` or ``Surface``.

    A periodic splipy basis (``periodic = r``) gives a periodic gnurbs direction:
    its ``L`` control points followed by the first ``r + 1`` again.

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
    h = np.array(geometry.controlpoints, dtype=np.float64)
    for ax, b in enumerate(geometry.bases):
        if b.periodic >= 0:  # wrap the distinct rows: len(knots) - order rows in gnurbs
            n_rows = len(b.knots) - int(b.order)
            h = np.take(h, np.arange(n_rows) % h.shape[ax], axis=ax)
    cp, w = (h[..., :-1] / h[..., -1:], h[..., -1]) if geometry.rational else (h, None)
    degrees = [int(b.order) - 1 for b in geometry.bases]
    knots = [np.asarray(b.knots, dtype=np.float64) for b in geometry.bases]
    if isinstance(geometry, splipy.Curve):
        return Curve(degrees[0], knots[0], cp, w)
    return Surface((degrees[0], degrees[1]), (knots[0], knots[1]), cp, w)
