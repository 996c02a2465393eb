"""Geometric properties of GNURBS that users can check (Taheri et al. Sec. 2.1).

* Axis-aligned bounding box (property 3): every knot span of a GNURBS lies in
  the axis-aligned box of its ``p + 1`` control points (each coordinate is a
  classic NURBS, eq. 8-9, and so obeys the convex hull property on its own),
  while the strong convex hull property of NURBS may fail (Fig. 1).
* Local modification (property 4): changing ``w_i^d`` changes only coordinate
  ``d``, only on ``[knots[i], knots[i + p + 1])``, and at fixed parameter the
  point moves along axis ``d``.
* NURBS inclusion (property 6): equal weight columns give a classic NURBS.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._errors import ParameterError
from ._guards import bounded_int, expect_type, finite_scalar, real_array
from .core.basis import check_parameters
from .core.curve import Curve

__all__ = [
    "span_bounding_boxes",
    "in_bounding_boxes",
    "in_convex_hull",
    "weight_support",
    "is_nurbs_inclusion",
    "as_nurbs",
]


def span_bounding_boxes(curve: Curve) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Axis-aligned box of the control points of every non-empty knot span.

    Parameters
    ----------
    curve : Curve

    Returns
    -------
    spans : ndarray, shape (n_spans, 2)
        Parameter interval ``[knots[i], knots[i + 1]]`` of each non-empty span.
    boxes : ndarray, shape (n_spans, 2, dim)
        ``boxes[s, 0]`` the minimum and ``boxes[s, 1]`` the maximum corner of
        the control points ``P[i - p .. i]`` of span ``s``.

    >>> c = Curve(1, [0, 0, 0.5, 1, 1], [[0, 0], [1, 2], [3, 1]])
    >>> span_bounding_boxes(c)[1].tolist()
    [[[0.0, 0.0], [1.0, 2.0]], [[1.0, 1.0], [3.0, 2.0]]]
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    p = curve.degree
    k = np.asarray(curve.knots)
    cp = np.asarray(curve.control_points)
    idx = np.arange(p, curve.n_ctrl)
    idx = idx[k[idx] < k[idx + 1]]
    spans = np.stack([k[idx], k[idx + 1]], axis=1)
    win = np.stack([cp[i - p : i + 1] for i in idx])
    boxes = np.stack([win.min(axis=1), win.max(axis=1)], axis=1)
    return spans, boxes


def _points_and_spans(
    curve: Curve, uu: NDArray, atol: float
) -> tuple[float, Any, Any, NDArray[np.float64]]:
    """``atol`` checked (finite, ``>= 0``), the points ``C(uu)``, their spans and control points."""
    from .core.knots import find_span

    atol = finite_scalar(atol, "atol", low=0.0)
    x = curve.evaluate(uu)
    span = find_span(np.asarray(curve.knots), curve.degree, uu)
    return atol, x, span, np.asarray(curve.control_points)


def in_bounding_boxes(curve: Curve, u: NDArray, *, atol: float = 1e-12) -> NDArray[np.bool_]:
    """Whether ``C(u)`` lies in the bounding box of its span's control points.

    Parameters
    ----------
    curve : Curve
    u : ndarray, shape (m,)
        Parameters in the domain.
    atol : float
        Slack of the box test.

    Returns
    -------
    ndarray of bool, shape (m,)
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    uu = check_parameters(real_array(u, "u", ndim=1), curve.domain)
    atol, x, span, cp = _points_and_spans(curve, uu, atol)
    p = curve.degree
    win = np.stack([cp[span - p + j] for j in range(p + 1)], axis=1)
    lo, hi = win.min(axis=1), win.max(axis=1)
    scale = max(1.0, float(np.abs(cp).max()))
    return np.all((x >= lo - atol * scale) & (x <= hi + atol * scale), axis=1)


def in_convex_hull(curve: Curve, u: NDArray, *, atol: float = 1e-9) -> NDArray[np.bool_]:
    """Whether ``C(u)`` is a convex combination of its span's ``p + 1`` control points.

    Decided by a linear-programming feasibility problem (scipy ``linprog``) per
    point; a NURBS always passes, a GNURBS may not (Fig. 1b).

    Parameters
    ----------
    curve : Curve
    u : ndarray, shape (m,)
        Parameters in the domain.
    atol : float
        Feasibility slack.

    Returns
    -------
    ndarray of bool, shape (m,)
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    from scipy.optimize import linprog

    uu = check_parameters(np.atleast_1d(real_array(u, "u", ndim=(0, 1))), curve.domain)
    atol, x, span, cp = _points_and_spans(curve, uu, atol)
    p = curve.degree
    out = np.empty(uu.size, dtype=bool)
    for j in range(uu.size):  # one LP per query point (a check, not a kernel)
        pts = cp[span[j] - p : span[j] + 1]
        a_eq = np.vstack([pts.T, np.ones(p + 1)])
        b_eq = np.append(x[j], 1.0)
        res = linprog(
            np.zeros(p + 1),
            A_eq=a_eq,
            b_eq=b_eq,
            bounds=[(0, None)] * (p + 1),
            method="highs",
            options={"primal_feasibility_tolerance": atol},
        )
        out[j] = res.status == 0
    return out


def weight_support(curve: Curve, index: int) -> tuple[float, float]:
    """Parameter interval ``[knots[i], knots[i + p + 1]]`` affected by control point ``i``.

    Parameters
    ----------
    curve : Curve
    index : int
        Control point index ``i``.

    Returns
    -------
    tuple of float
        ``(knots[i], knots[i + p + 1])``.

    >>> weight_support(Curve(2, [0, 0, 0, .5, 1, 1, 1], [[0.], [1], [2], [3]]), 1)
    (0.0, 1.0)
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    index = bounded_int(index, "index")
    if not 0 <= index < curve.n_ctrl:
        raise ParameterError(f"index must be in [0, {curve.n_ctrl}): got {index}")
    k = np.asarray(curve.knots)
    return float(k[index]), float(k[index + curve.degree + 1])


def is_nurbs_inclusion(curve: Curve) -> bool:
    """True when every weight column is equal, so the GNURBS is a classic NURBS (property 6).

    Parameters
    ----------
    curve : Curve

    Returns
    -------
    bool
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    if not curve.is_gnurbs:
        return True
    w = np.asarray(curve.weights)
    return bool(np.all(w == w[:, :1]))


def as_nurbs(curve: Curve) -> Curve:
    """The same curve with one weight per control point when the columns are equal.

    Raises :class:`~gnurbs.OperationError` when the weights are truly decoupled
    (use :meth:`Curve.to_nurbs`, which raises the degree, instead).

    Parameters
    ----------
    curve : Curve

    Returns
    -------
    Curve
        A NURBS (or the curve itself when it has no per-coordinate weights).
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    from ._errors import OperationError

    if not curve.is_gnurbs:
        return curve
    if not is_nurbs_inclusion(curve):
        raise OperationError(
            "as_nurbs needs equal weight columns; this GNURBS is decoupled: use to_nurbs()"
        )
    return Curve(curve.degree, curve.knots, curve.control_points, np.asarray(curve.weights)[:, 0])
