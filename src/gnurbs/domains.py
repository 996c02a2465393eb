"""Curved domains of Taheri et al. Sec. 4 and GNURBS built over them.

* :func:`quarter_circle`: the exact quadratic rational quarter circle of eq. 35,
  raised to any degree and split into uniform knot spans; both operations are
  exact and keep the parameterization (degree elevation and knot insertion do
  not move any point ``C(xi)``).
* :func:`lift`: a 3-D GNURBS with a height coordinate over a planar NURBS
  (partial decoupling, eq. 20-21, Fig. 5): the in-plane coordinates keep the
  base weights ``w^xy``, the height gets its own weights ``w^z``.
* :func:`lift_surface`: the same over a planar (or any) NURBS surface.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ._errors import DegreeError, OperationError, ShapeError, WeightError
from ._guards import (
    MAX_GRID_POINTS,
    MAX_RESULT_DEGREE,
    bounded_int,
    expect_type,
    finite_scalar,
    real_array,
)
from .core.curve import Curve
from .core.surface import Surface

__all__ = ["quarter_circle", "lift", "lift_surface"]


def quarter_circle(radius: float = 1.0, *, degree: int = 2, n_spans: int = 1) -> Curve:
    """The exact quarter circle of eq. 35 as a NURBS of any degree and span count.

    The quadratic rational Bezier arc from ``(r, 0)`` to ``(0, r)`` with
    control points ``(r, 0), (r, r), (0, r)`` and weights ``(1, sqrt(2)/2, 1)``
    on ``[0, 1]``, elevated to ``degree`` (P&T A5.9) and refined with the
    uniform interior knots ``i / n_spans`` (A5.4). Every point keeps its
    parameter: ``C(xi)`` is the same for all degrees and span counts. The
    angle of ``C(xi)`` is *not* ``pi xi / 2``: no rational parameterization of
    the circle is uniform in angle; :func:`numpy.arctan2` of the points gives it.

    Parameters
    ----------
    radius : float
        ``r > 0``.
    degree : int
        ``>= 2``.
    n_spans : int
        Number of uniform knot spans, ``>= 1``.

    Returns
    -------
    Curve
        2-D NURBS with ``degree + n_spans`` control points.

    >>> c = quarter_circle(2.0, degree=4, n_spans=3)
    >>> c.degree, c.n_ctrl
    (4, 7)
    >>> bool(np.allclose(np.linalg.norm(c.evaluate(np.linspace(0, 1, 9)), axis=1), 2.0))
    True
    """
    r = finite_scalar(radius, "radius", low=0.0, low_open=True)
    if (
        isinstance(degree, bool)
        or not isinstance(degree, int)
        or not 2 <= degree <= MAX_RESULT_DEGREE
    ):
        raise DegreeError(f"degree must be an integer >= 2 for the exact arc: got {degree!r}")
    n_spans = bounded_int(
        n_spans, "n_spans", low=1, high=MAX_GRID_POINTS, limit_name="MAX_GRID_POINTS"
    )
    c = Curve(
        2,
        [0, 0, 0, 1, 1, 1],
        [[r, 0.0], [r, r], [0.0, r]],
        [1.0, math.sqrt(0.5), 1.0],
    )
    if degree > 2:
        c = c.elevate_degree(degree - 2)
    if n_spans > 1:
        c = c.refine(np.arange(1, n_spans) / n_spans)
    return c


def lift(base: Curve, heights: ArrayLike, *, height_weights: ArrayLike | None = None) -> Curve:
    """A GNURBS with a height coordinate over a NURBS base curve (eq. 20-21, Fig. 5).

    Parameters
    ----------
    base : Curve
        B-spline or NURBS base curve, ``n_ctrl`` control points in ``dim`` coordinates.
    heights : array_like, shape (n_ctrl,)
        Height ``z_i`` of every control point.
    height_weights : array_like, shape (n_ctrl,), optional
        Out-of-plane weights ``w^z_i > 0`` (default all ones).

    Returns
    -------
    Curve
        ``dim + 1`` coordinates; weights of shape ``(n_ctrl, dim + 1)`` with the
        base weights in the first ``dim`` columns and ``w^z`` in the last.
    """
    expect_type(base, "base", Curve, "a gnurbs.Curve")
    if base.is_gnurbs:
        raise OperationError("lift needs a B-spline or NURBS base curve, not a GNURBS")
    n = base.n_ctrl
    z = real_array(heights, "heights")
    if z.shape != (n,):
        raise ShapeError(f"heights must have shape ({n},): got {z.shape}")
    wz = np.ones(n) if height_weights is None else real_array(height_weights, "height_weights")
    if wz.shape != (n,):
        raise ShapeError(f"height_weights must have shape ({n},): got {wz.shape}")
    if not np.all(wz > 0):
        i = int(np.flatnonzero(~(wz > 0))[0])
        raise WeightError(f"height_weights must be positive: height_weights[{i}]={wz[i]}")
    wb = np.ones(n) if base.weights is None else np.asarray(base.weights)
    cp = np.concatenate([np.asarray(base.control_points), z[:, None]], axis=1)
    w = np.concatenate([np.repeat(wb[:, None], base.dim, axis=1), wz[:, None]], axis=1)
    return Curve(base.degree, base.knots, cp, w)


def lift_surface(
    base: Surface, heights: ArrayLike, *, height_weights: ArrayLike | None = None
) -> Surface:
    """A GNURBS surface with a height over a NURBS base surface (tensor-product eq. 20).

    Parameters
    ----------
    base : Surface
        B-spline or NURBS base surface, control grid ``(n_u, n_v)``.
    heights : array_like, shape (n_u, n_v)
    height_weights : array_like, shape (n_u, n_v), optional

    Returns
    -------
    Surface
        The lifted surface (one more coordinate).
    """
    expect_type(base, "base", Surface, "a gnurbs.Surface")
    if base.is_gnurbs:
        raise OperationError("lift_surface needs a B-spline or NURBS base surface, not a GNURBS")
    grid = base.n_ctrl
    z = real_array(heights, "heights")
    if z.shape != grid:
        raise ShapeError(f"heights must have shape {grid}: got {z.shape}")
    wz = np.ones(grid) if height_weights is None else real_array(height_weights, "height_weights")
    if wz.shape != grid:
        raise ShapeError(f"height_weights must have shape {grid}: got {wz.shape}")
    if not np.all(wz > 0):
        raise WeightError("height_weights must be positive")
    wb = np.ones(grid) if base.weights is None else np.asarray(base.weights)
    cp = np.concatenate([np.asarray(base.control_points), z[..., None]], axis=-1)
    w = np.concatenate([np.repeat(wb[..., None], base.dim, axis=-1), wz[..., None]], axis=-1)
    return Surface(base.degrees, base.knots, cp, w)
