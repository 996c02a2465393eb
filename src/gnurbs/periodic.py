"""Constructors of periodic (closed) curves and surfaces.

A periodic direction is stored as a window of an infinite periodic spline
(:mod:`gnurbs.algorithms.periodic`): the ``L`` distinct control rows, then the
first ``r + 1`` repeated, on a knot vector with ``knots[i + L] - knots[i] = T``
whose seam has multiplicity ``p - r``; the geometry is ``C^r`` across it, and
:attr:`gnurbs.Curve.is_periodic` detects it. The constructors here build that
layout from the *unwrapped* control polygon (or net), or close a clamped
closed geometry.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._errors import ControlPointError, DegreeError, KnotVectorError, ShapeError, WeightError
from ._guards import bounded_int, expect_type, finite_scalar, real_array
from .core.curve import Curve
from .core.knots import clamped_uniform, periodic_knots, periodic_window, validate_degree
from .core.surface import Surface
from .core.validation import as_control_points

__all__ = ["periodic_curve", "periodic_surface", "make_periodic"]


def _window(
    n: int, p: int, knots: ArrayLike | None, continuity: int | None, name: str
) -> NDArray[np.float64]:
    """The stored knots of a periodic direction with ``n`` distinct rows."""
    if p < 1:
        raise DegreeError(f"degree must be at least 1 for a periodic direction: got {p}")
    if n < p + 1:
        raise ControlPointError(
            f"control_points must have at least degree + 1 = {p + 1} distinct rows in a periodic "
            f"direction: got {n}"
        )
    if knots is None:
        return periodic_knots(n, p, continuity=continuity)
    t = np.asarray(knots, dtype=np.float64)
    if t.shape != (n + 1,):
        raise KnotVectorError(
            f"{name} must hold the {n} knots of one period and its end: shape ({n + 1},), "
            f"got {t.shape}"
        )
    window = periodic_window(t, p)
    m = int(np.count_nonzero(t == t[0]))
    if continuity is not None and continuity != p - m:
        raise KnotVectorError(
            f"continuity={continuity} disagrees with {name}: the seam {float(t[0])!r} has "
            f"multiplicity {m}, which gives C^{p - m}"
        )
    return window


def _wrap(a: NDArray[np.float64], n_rows: int, axis: int) -> NDArray[np.float64]:
    return np.take(a, np.arange(n_rows) % a.shape[axis], axis=axis)


def periodic_curve(
    degree: int,
    control_points: ArrayLike,
    weights: ArrayLike | None = None,
    *,
    knots: ArrayLike | None = None,
    continuity: int | None = None,
) -> Curve:
    """A closed curve from ``L`` distinct control points, ``C^r`` across the seam.

    The first ``r + 1`` control points (and weights) are repeated at the end.
    Without ``knots`` the knot vector is the uniform
    :func:`gnurbs.knots.periodic_knots` on ``[0, 1]`` with seam continuity
    ``continuity`` (default ``degree - 1``, Piegl & Tiller Sec. 12.4); with
    ``knots`` = the knots of one period (:func:`gnurbs.knots.periodic_window`),
    the seam multiplicity ``m`` there sets ``r = degree - m``.

    Parameters
    ----------
    degree : int
        ``>= 1``.
    control_points : array_like, shape (L, dim)
        ``L >= degree + 1`` distinct (not repeated) control points.
    weights : array_like, shape (L,) or (L, dim), optional
        ``None`` (B-spline), NURBS or GNURBS weights, wrapped like the points.
    knots : array_like, shape (L + 1,), optional
        The knots of one period ``[a, a + T)`` with multiplicity, then ``a + T``.
    continuity : int, optional
        Seam continuity ``0 <= r <= degree - 1``.

    Returns
    -------
    Curve
        ``L + r + 1`` control points; ``is_periodic`` is True.

    Examples
    --------
    >>> c = periodic_curve(2, [[1, 0], [0, 1], [-1, 0], [0, -1]])
    >>> c.n_ctrl, c.is_closed
    (6, True)

    The rational cubic of splipy's periodic tests, on the knots of one period:

    >>> cp = [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -.5], [1, -.5]]
    >>> c = periodic_curve(3, cp, [1, .7, .89, .5, 1, 1, 1], knots=[0, 1, 2, 2.5, 4, 5, 6, 7])
    >>> c.knots.tolist()
    [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 2.5, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 9.5]
    """
    p = validate_degree(degree)
    cp = as_control_points(control_points, grid_ndim=1)
    n = cp.shape[0]
    window = _window(n, p, knots, continuity, "knots")
    n_ctrl = window.size - p - 1
    w = None
    if weights is not None:
        w = np.asarray(weights, dtype=np.float64)
        if w.ndim < 1 or w.shape[0] != n:
            raise ShapeError(
                f"weights must have shape ({n},) or ({n}, {cp.shape[1]}) to match "
                f"control_points: got shape {w.shape}"
            )
        w = _wrap(w, n_ctrl, 0)
    return Curve(p, window, _wrap(cp, n_ctrl, 0), w)


def periodic_surface(
    degrees: tuple[int, int],
    control_points: ArrayLike,
    weights: ArrayLike | None = None,
    *,
    periodic: tuple[bool, bool] = (True, False),
    knots: tuple[ArrayLike | None, ArrayLike | None] = (None, None),
    continuity: tuple[int | None, int | None] = (None, None),
) -> Surface:
    """A surface closed ``C^r`` in the directions marked ``periodic``.

    In a periodic direction the first ``r + 1`` rows (columns) of the control
    grid and weights are repeated at the end and the knots are built as in
    :func:`periodic_curve` (uniform on ``[0, 1]``, or one period given); an
    open direction takes its full knot vector from ``knots`` or, by default,
    the clamped uniform one. The uniform default satisfies the cyclic relation
    ``u_i = u_{i+n} - 1`` that the Xie-Qin torus needs.

    Parameters
    ----------
    degrees : (int, int)
    control_points : array_like, shape (n_u, n_v, dim)
        Distinct rows/columns (not repeated) in the periodic directions.
    weights : array_like, shape (n_u, n_v) or (n_u, n_v, dim), optional
    periodic : (bool, bool)
    knots : (array_like or None, array_like or None)
        Per direction: the knots of one period (periodic) or the full knot
        vector (open); None for the uniform defaults.
    continuity : (int or None, int or None)
        Seam continuity of the periodic directions (default ``degree - 1``).

    Returns
    -------
    Surface
        Periodic in the directions asked for (``is_periodic``).

    >>> import numpy as np
    >>> s = periodic_surface((3, 3), np.random.default_rng(0).normal(size=(6, 6, 3)),
    ...                      periodic=(True, True))
    >>> s.n_ctrl, s.is_periodic
    ((9, 9), (True, True))
    """
    if not isinstance(degrees, tuple | list) or len(degrees) != 2:
        raise ShapeError(f"degrees must be a pair (p, q): got {degrees!r:.60}")
    for name, flags in (("periodic", periodic), ("knots", knots), ("continuity", continuity)):
        if not isinstance(flags, tuple | list) or len(flags) != 2:
            raise ShapeError(f"{name} must be a pair (one entry per direction): got {flags!r:.60}")
    cp = as_control_points(control_points, grid_ndim=2)
    w = None if weights is None else real_array(weights, "weights", error=WeightError)
    if w is not None and w.shape[:2] != cp.shape[:2]:
        raise ShapeError(
            f"weights must have shape {cp.shape[:2]} or {cp.shape} to match control_points: "
            f"got shape {w.shape}"
        )
    out: list[Any] = []
    for axis in (0, 1):
        p = validate_degree(degrees[axis], name=f"degrees[{axis}]")
        n = cp.shape[axis]
        if periodic[axis]:
            window = _window(n, p, knots[axis], continuity[axis], f"knots[{axis}]")
            n_rows = window.size - p - 1
            cp = _wrap(cp, n_rows, axis)
            w = None if w is None else _wrap(w, n_rows, axis)
            out.append(window)
        else:
            out.append(clamped_uniform(n, p) if knots[axis] is None else knots[axis])
    return Surface((int(degrees[0]), int(degrees[1])), (out[0], out[1]), cp, w)


def make_periodic(
    geometry: Curve | Surface,
    *,
    direction: int = 0,
    continuity: int = 0,
    tol: float = 1e-9,
) -> Curve | Surface:
    """The periodic form of a closed geometry with clamped ends (a full circle, a revolve).

    The clamped ends become the seam, ``C^0`` and exact (only the two outer
    knots change, the first control row is wrapped); ``continuity > 0`` then
    removes the seam knot by Piegl & Tiller A5.8 within ``tol``, as splipy's
    ``make_periodic`` does.

    Parameters
    ----------
    geometry : Curve or Surface
        Clamped in ``direction``, first and last control rows equal within ``tol``.
    direction : int
        0 (u) or 1 (v) for surfaces; 0 for curves.
    continuity : int
        Seam continuity wanted, ``0 <= continuity <= degree - 1``.
    tol : float
        Bound on the geometric change of the seam removals and on the gap
        between the end rows.

    Returns
    -------
    Curve or Surface
        Equal to ``geometry`` on its domain, periodic in ``direction``.

    Raises
    ------
    OperationError
        If the geometry is not clamped and closed there, or not ``C^continuity``
        at the seam within ``tol``.

    Examples
    --------
    >>> import gnurbs
    >>> c = make_periodic(gnurbs.circle([0, 0], 1.0))
    >>> c.is_periodic, c.knots.tolist()[:3]
    (True, [-0.25, 0.0, 0.0])
    """
    from .algorithms import periodic as _periodic

    expect_type(geometry, "geometry", Curve | Surface, "a gnurbs.Curve or gnurbs.Surface")
    is_curve = isinstance(geometry, Curve)
    tol = finite_scalar(tol, "tol", low=0.0)
    continuity = bounded_int(continuity, "continuity")
    if direction not in ((0,) if is_curve else (0, 1)):
        raise ShapeError(f"direction must be 0{'' if is_curve else ' or 1'}: got {direction!r}")
    p = geometry.degree if isinstance(geometry, Curve) else geometry.degrees[direction]
    if not 0 <= continuity <= p - 1:
        raise KnotVectorError(
            f"continuity must satisfy 0 <= continuity <= degree - 1 = {p - 1}: got {continuity}"
        )
    k = geometry.knots if isinstance(geometry, Curve) else geometry.knots[direction]
    kw, hw = _periodic.close(
        p,
        np.asarray(k),
        np.asarray(geometry.homogeneous),
        continuity=int(continuity),
        tol=float(tol),
        dim=geometry.dim,
        n_weight_columns=geometry.n_weight_columns,
        axis=direction,
    )
    if isinstance(geometry, Curve):
        return Curve._from_homogeneous(p, kw, hw, geometry.dim, geometry.n_weight_columns)
    kn = list(geometry.knots)
    kn[direction] = kw
    return Surface._from_homogeneous(
        geometry.degrees, tuple(kn), hw, geometry.dim, geometry.n_weight_columns
    )
