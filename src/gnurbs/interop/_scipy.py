"""``scipy.interpolate.BSpline`` (curves) and ``NdBSpline`` (surfaces).

SciPy's splines are non-rational: ``BSpline(t, c, k)`` is Piegl & Tiller eq.
3.1 with the same flat knot vector ``t`` and coefficients ``c`` as a gnurbs
B-spline. A rational curve or surface goes through its homogeneous
coordinates ``H = [W * P, W]`` (Piegl & Tiller eq. 4.4): the spline of ``H``
is non-rational, and the point is ``H[:dim] / H[dim:]`` (one weight column for
a NURBS, ``dim`` columns for a GNURBS). :func:`to_scipy` returns that spline
only when asked (``homogeneous=True``); :func:`from_scipy` reads it back with
``n_weight_columns``.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .._errors import MissingDependencyError, OperationError, ShapeError
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = ["to_scipy", "from_scipy"]


def _interpolate() -> Any:
    try:
        import scipy.interpolate as si
    except ImportError:  # pragma: no cover - scipy is a gnurbs dependency
        raise MissingDependencyError("scipy is not installed: pip install scipy") from None
    return si


def to_scipy(obj: Curve | Surface, *, homogeneous: bool = False) -> Any:
    """A SciPy spline equal to a gnurbs curve or surface.

    Parameters
    ----------
    obj : Curve or Surface
    homogeneous : bool, keyword-only
        Required for a rational ``obj``: the returned spline then evaluates to
        the homogeneous coordinates ``[W * P, W]``, shape ``(..., dim + k)``
        with ``k`` weight columns; divide the first ``dim`` columns by the
        weights (``[..., dim:]``, broadcast) to get points.

    Returns
    -------
    scipy.interpolate.BSpline or scipy.interpolate.NdBSpline
        ``BSpline(t, c, k)`` with ``c`` of shape ``(n_ctrl, dim)`` for a curve;
        ``NdBSpline((t_u, t_v), c, (p, q))`` with ``c`` of shape
        ``(n_u, n_v, dim)`` for a surface (evaluate at ``xi`` of shape ``(n, 2)``).

    Raises
    ------
    OperationError
        For a rational ``obj`` without ``homogeneous=True``.

    Examples
    --------
    >>> import gnurbs
    >>> c = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
    >>> to_scipy(c)(0.5).tolist()
    [1.0, 1.0]
    """
    si = _interpolate()
    if obj.is_rational and not homogeneous:
        raise OperationError(
            f"obj: a rational {type(obj).__name__.lower()} is not a SciPy spline: pass "
            "homogeneous=True to get the spline of its homogeneous coordinates [W*P, W]"
        )
    coef = np.asarray(obj.homogeneous if obj.is_rational else obj.control_points)
    if isinstance(obj, Curve):
        return si.BSpline(np.asarray(obj.knots), coef, obj.degree, extrapolate=False)
    knots = (np.asarray(obj.knots[0]), np.asarray(obj.knots[1]))
    return si.NdBSpline(knots, coef, obj.degrees, extrapolate=False)


def from_scipy(spline: Any, *, n_weight_columns: int = 0) -> Curve | Surface:
    """A gnurbs curve or surface from a SciPy ``BSpline`` or 2-D ``NdBSpline``.

    Parameters
    ----------
    spline : scipy.interpolate.BSpline or scipy.interpolate.NdBSpline
        Coefficients of shape ``(n_ctrl, m)`` (curve) or ``(n_u, n_v, m)``
        (surface); a 1-D ``c`` is a curve in one dimension.
    n_weight_columns : int, keyword-only
        0 (default): the coefficients are the control points. 1 (NURBS) or
        ``m // 2`` (GNURBS): they are homogeneous coordinates ``[W * P, W]``
        as written by ``to_scipy(..., homogeneous=True)``.

    Returns
    -------
    Curve or Surface

    Examples
    --------
    >>> import gnurbs
    >>> c = gnurbs.circle([0, 0], 1.0)
    >>> back = from_scipy(to_scipy(c, homogeneous=True), n_weight_columns=1)
    >>> back.weights.tolist() == c.weights.tolist()
    True
    """
    si = _interpolate()
    if isinstance(spline, si.BSpline):
        coef = np.asarray(spline.c, dtype=np.float64)
        coef = coef[:, None] if coef.ndim == 1 else coef
        return _build(Curve, int(spline.k), np.asarray(spline.t), coef, n_weight_columns)
    if isinstance(spline, si.NdBSpline) and len(spline.t) == 2:
        coef = np.asarray(spline.c, dtype=np.float64)
        coef = coef[..., None] if coef.ndim == 2 else coef
        degrees = (int(spline.k[0]), int(spline.k[1]))
        knots = (np.asarray(spline.t[0]), np.asarray(spline.t[1]))
        return _build(Surface, degrees, knots, coef, n_weight_columns)
    raise OperationError(
        f"spline: expected a scipy BSpline or a 2-D NdBSpline, got {type(spline).__name__}"
    )


def _build(cls: Any, degree: Any, knots: Any, coef: Any, k: int) -> Any:
    if k == 0:
        return cls(degree, knots, coef)
    m = coef.shape[-1]
    if not (k == 1 or 2 * k == m) or m <= k:
        raise ShapeError(
            f"n_weight_columns={k}: must be 0, 1 or half of the {m} coefficient columns"
        )
    dim = m - k
    w = coef[..., dim:]
    cp = coef[..., :dim] / w
    return cls(degree, knots, cp, w[..., 0] if k == 1 else w)
