"""Exact primitives: lines, polylines, circles, arcs, ellipses, surfaces of revolution.

Every constructor returns an exact B-spline or NURBS representation (no
approximation): circles and arcs are piecewise rational quadratic Bezier arcs
(Piegl & Tiller, "The NURBS Book", 2nd ed., Sec. 7.5, A7.1 MakeNurbsCircle),
ellipses are their affine images, and revolved surfaces are the tensor product
of a profile with a circular arc (Sec. 8.5, A8.1 MakeRevolvedSurf), from which
cylinders, spheres and tori follow.

Conventions
-----------
* Curves are parameterized on ``[0, 1]`` (polylines, lines, circles, arcs,
  ellipses, periodic curves).
* Angles are measured in radians from ``x_axis`` towards ``y_axis =
  normal x x_axis`` (counterclockwise seen from the tip of ``normal``); a
  negative sweep runs clockwise.
* Surfaces of revolution: ``u`` runs along the profile (its own knots and
  domain), ``v`` along the angle, on ``[0, 1]``. The closed primitives
  (:func:`cylinder`, :func:`sphere`, :func:`torus`) are oriented so that
  :meth:`Surface.normal` ``= S_u x S_v / |S_u x S_v|`` points outward; with
  the sign convention of :meth:`Surface.mean_curvature` a sphere then has
  ``H = -1 / radius``.
* Errors: bad scalars or direction vectors raise :class:`ParameterError`,
  malformed point arrays that become control points raise
  :class:`ControlPointError`, wrong lengths raise :class:`ShapeError`; each
  message names the argument.

The constructors run on the host (NumPy) and are not traced by JAX; the
returned curves and surfaces are differentiable pytrees as usual.
"""

from __future__ import annotations

import math
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._errors import (
    ArgumentTypeError,
    ControlPointError,
    OperationError,
    ParameterError,
    ShapeError,
)
from ._guards import MAX_GRID_POINTS
from .core.curve import Curve
from .core.knots import chord_length_parameters, uniform_parameters
from .core.surface import Surface
from .core.validation import as_control_points
from .periodic import periodic_curve, periodic_surface

__all__ = [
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
]

_TWO_PI = 2.0 * math.pi
_EPS = float(np.finfo(np.float64).eps)
# A sweep may exceed 2 pi by this much (rounding of ``end - start``).
_SWEEP_SLACK = 64 * _EPS * _TWO_PI


# -- argument checks ---------------------------------------------------------------------------
def _scalar(value: Any, name: str) -> float:
    """A finite real scalar, or :class:`ParameterError` naming ``name``."""
    if isinstance(value, bool):
        raise ParameterError(f"{name} must be a real number: got {value!r}")
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a real number: got {value!r}") from None
    if not math.isfinite(x):
        raise ParameterError(f"{name} must be finite: {name}={x}")
    return x


def _positive(value: Any, name: str) -> float:
    x = _scalar(value, name)
    if not x > 0:
        raise ParameterError(f"{name} must be positive: {name}={x} <= 0")
    return x


def _vector(
    value: Any,
    name: str,
    *,
    sizes: tuple[int, ...] | None,
    error: type[Exception] = ParameterError,
) -> NDArray[np.float64]:
    """A finite 1-D float64 vector whose length is one of ``sizes`` (any when ``None``)."""
    try:
        a = np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise error(f"{name} must be an array of real numbers: {exc}") from None
    if a.ndim != 1 or a.size == 0 or (sizes is not None and a.size not in sizes):
        want = "at least 1" if sizes is None else " or ".join(str(s) for s in sizes)
        raise ShapeError(f"{name} must be a vector of length {want}: got shape {a.shape}")
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        i = int(bad[0])
        raise error(f"{name} must be finite: {name}[{i}]={a[i]}")
    return a


def _direction(value: Any, name: str, *, size: int) -> NDArray[np.float64]:
    """A unit vector along ``value``; zero vectors raise :class:`ParameterError`."""
    a = _vector(value, name, sizes=(size,))
    n = float(np.linalg.norm(a))
    if not n > 0:
        raise ParameterError(f"{name} must be a non-zero vector: got {a.tolist()}")
    return a / n


def _frame(
    dim: int, normal: Any, x_axis: Any, *, x_name: str = "x_axis"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Orthonormal in-plane axes ``(X, Y)`` with ``Y = normal x X`` (``Y = rot90(X)`` in 2-D).

    ``x_axis`` is projected onto the plane orthogonal to ``normal``; by default
    it is the coordinate axis least aligned with ``normal`` (``(1, 0, 0)`` for
    the default normal ``(0, 0, 1)``).
    """
    if dim == 2:
        if normal is not None:
            raise ShapeError(
                "normal is only accepted for a 3-D center: a 2-D shape lies in its plane "
                f"(got normal={normal!r})"
            )
        x = np.array([1.0, 0.0]) if x_axis is None else _direction(x_axis, x_name, size=2)
        return x, np.array([-x[1], x[0]])
    n = np.array([0.0, 0.0, 1.0]) if normal is None else _direction(normal, "normal", size=3)
    if x_axis is None:
        e = np.zeros(3)
        e[int(np.argmin(np.abs(n)))] = 1.0
        x = e - (e @ n) * n
    else:
        raw = _direction(x_axis, x_name, size=3)
        x = raw - (raw @ n) * n
        if not np.linalg.norm(x) > 1e-8:
            raise ParameterError(
                f"{x_name} must not be parallel to normal: {x_name}={raw.tolist()}, "
                f"normal={n.tolist()}"
            )
    x = x / np.linalg.norm(x)
    return x, np.cross(n, x)


def _center(center: Any) -> NDArray[np.float64]:
    return _vector(center, "center", sizes=(2, 3))


def _sweep(value: Any, name: str) -> float:
    """A sweep angle with ``0 < |sweep| <= 2 pi``."""
    s = _scalar(value, name)
    if s == 0 or abs(s) > _TWO_PI + _SWEEP_SLACK:
        raise ParameterError(f"{name} must satisfy 0 < |{name}| <= 2 pi: {name}={s}")
    return s


# -- the unit arc (A7.1) -----------------------------------------------------------------------
def _cos_sin(theta: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``cos`` and ``sin``, exact (0, +-1) at multiples of pi / 2 up to a few ulps."""
    q = theta / (0.5 * math.pi)
    k = np.rint(q)
    snap = np.abs(q - k) <= 4 * _EPS * np.maximum(1.0, np.abs(q))
    quarter = k.astype(np.int64) % 4
    c = np.where(snap, np.array([1.0, 0.0, -1.0, 0.0])[quarter], np.cos(theta))
    s = np.where(snap, np.array([0.0, 1.0, 0.0, -1.0])[quarter], np.sin(theta))
    return c, s


def _n_arcs(sweep: float) -> int:
    """Number of Bezier arcs for a sweep: one per started quarter turn (A7.1)."""
    return max(1, math.ceil(abs(sweep) / (0.5 * math.pi) - 1e-12))


def _unit_arc(
    start: float, sweep: float, n_arcs: int
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Rational quadratic unit arc in the plane (Piegl & Tiller A7.1).

    Returns
    -------
    points : ndarray, shape (2 * n_arcs + 1, 2)
        Control points of the arc of the unit circle from ``start`` to
        ``start + sweep``.
    weights : ndarray, shape (2 * n_arcs + 1,)
        1 at the arc end points, ``cos(sweep / (2 n_arcs))`` at the middles.
    knots : ndarray, shape (2 * n_arcs + 4,)
        ``[0, 0, 0, 1/n, 1/n, ..., 1, 1, 1]``.
    """
    d_theta = sweep / n_arcs
    theta = start + d_theta * np.arange(n_arcs + 1, dtype=np.float64)
    theta[-1] = start + sweep
    c, s = _cos_sin(theta)
    ends = np.stack([c, s], axis=-1)
    if abs(abs(sweep) - _TWO_PI) <= _SWEEP_SLACK:
        ends[-1] = ends[0]  # a full turn closes exactly
    cd = float(_cos_sin(np.array([d_theta]))[0][0])
    # The middle control point is the intersection of the end tangents:
    # (E_i + E_{i+1}) / (2 cos^2(d_theta / 2)) = (E_i + E_{i+1}) / (1 + cos d_theta).
    mids = (ends[:-1] + ends[1:]) / (1.0 + cd)
    points = np.empty((2 * n_arcs + 1, 2))
    points[0::2] = ends
    points[1::2] = mids
    weights = np.ones(2 * n_arcs + 1)
    weights[1::2] = math.sqrt(0.5 * (1.0 + cd))
    inner = np.repeat(np.arange(1, n_arcs, dtype=np.float64) / n_arcs, 2)
    knots = np.concatenate([[0.0, 0.0, 0.0], inner, [1.0, 1.0, 1.0]])
    return points, weights, knots


def _planar_conic(
    center: NDArray[np.float64],
    axes: tuple[NDArray[np.float64], NDArray[np.float64]],
    unit: tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]],
) -> Curve:
    """Map a unit arc by ``(a, b) -> center + a * axes[0] + b * axes[1]`` (affine invariance)."""
    pts, w, knots = unit
    cp = center + pts[:, 0, None] * axes[0] + pts[:, 1, None] * axes[1]
    return Curve(2, knots, cp, w)


# -- curves ------------------------------------------------------------------------------------
def line(start: ArrayLike, end: ArrayLike) -> Curve:
    """The straight segment from ``start`` to ``end`` as a degree-1 B-spline on ``[0, 1]``.

    Parameters
    ----------
    start, end : array_like, shape (dim,)
        Distinct end points.

    Returns
    -------
    Curve
        Degree 1, knots ``[0, 0, 1, 1]``, control points ``[start, end]``.

    Examples
    --------
    >>> line([0, 0], [2, 4]).evaluate([0.5]).tolist()
    [[1.0, 2.0]]
    """
    a = _vector(start, "start", sizes=None, error=ControlPointError)
    b = _vector(end, "end", sizes=None, error=ControlPointError)
    if a.shape != b.shape:
        raise ShapeError(f"start and end must have the same length: got {a.size} and {b.size}")
    if np.array_equal(a, b):
        raise ControlPointError(f"start and end must differ: both are {a.tolist()}")
    return Curve(1, [0.0, 0.0, 1.0, 1.0], np.stack([a, b]))


def polyline(
    points: ArrayLike, *, parameterization: Literal["uniform", "chord_length"] = "uniform"
) -> Curve:
    """The polygon through ``points`` as a degree-1 B-spline on ``[0, 1]``.

    Parameters
    ----------
    points : array_like, shape (m, dim)
        Vertices, ``m >= 2``; they are the control points.
    parameterization : {"uniform", "chord_length"}
        Parameter of vertex ``i``: ``i / (m - 1)`` (uniform), or the cumulative
        chord length divided by the total length (chord_length, Piegl & Tiller
        eq. 9.5), which makes the speed constant. Chord length needs
        consecutive vertices to be distinct.

    Returns
    -------
    Curve
        Degree 1 with knots ``[t_0, t_0, t_1, ..., t_{m-1}, t_{m-1}]``, so
        ``C(t_i) = points[i]``.

    Examples
    --------
    >>> c = polyline([[0, 0], [1, 0], [1, 3]], parameterization="chord_length")
    >>> c.knots.tolist()
    [0.0, 0.0, 0.25, 1.0, 1.0]
    """
    q = as_control_points(points, grid_ndim=1, name="points")
    if q.shape[0] < 2:
        raise ControlPointError(f"points must have at least 2 rows: got shape {q.shape}")
    if parameterization == "uniform":
        t = uniform_parameters(q.shape[0])
    elif parameterization == "chord_length":
        seg = np.linalg.norm(np.diff(q, axis=0), axis=1)
        zero = np.flatnonzero(seg == 0)
        if zero.size:
            i = int(zero[0])
            raise ControlPointError(
                f"chord_length parameterization needs distinct consecutive points: "
                f"points[{i}] == points[{i + 1}] = {q[i].tolist()}"
            )
        t = chord_length_parameters(q)
    else:
        raise ParameterError(
            f"parameterization must be 'uniform' or 'chord_length': got {parameterization!r}"
        )
    knots = np.concatenate([t[:1], t, t[-1:]])
    return Curve(1, knots, q)


def circle(
    center: ArrayLike,
    radius: float,
    normal: ArrayLike | None = None,
    *,
    x_axis: ArrayLike | None = None,
    n_arcs: int = 4,
) -> Curve:
    """A full circle as a closed quadratic NURBS on ``[0, 1]`` (Piegl & Tiller A7.1).

    Parameters
    ----------
    center : array_like, shape (2,) or (3,)
        A 2-D center gives a planar 2-D curve, a 3-D center a space circle.
    radius : float
        Positive.
    normal : array_like, shape (3,), optional
        Normal of the circle's plane, 3-D only; default ``(0, 0, 1)``. The
        circle runs counterclockwise seen from its tip.
    x_axis : array_like, shape (2,) or (3,), optional
        Direction of the start point ``C(0) = center + radius * x_axis`` (after
        projection onto the plane). Default ``(1, 0)`` in 2-D; in 3-D the
        coordinate axis least aligned with ``normal``.
    n_arcs : int
        Number of equal rational Bezier arcs, ``>= 3``: 4 (default) gives the
        9-point circle with weights ``1, sqrt(2)/2, ...``; 3 gives the 7-point
        circle with middle weights ``1/2``.

    Returns
    -------
    Curve
        Degree 2, ``2 * n_arcs + 1`` control points (the last repeats the
        first), knots ``[0, 0, 0, 1/n, 1/n, ..., 1, 1, 1]``. ``C(i / n_arcs)``
        is at angle ``2 pi i / n_arcs``; in between the parameterization is
        rational, not proportional to the angle.

    Examples
    --------
    >>> c = circle([0, 0], 2)
    >>> c.control_points[:3].tolist(), c.weights[:3].round(6).tolist()
    ([[2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], [1.0, 0.707107, 1.0])
    """
    c = _center(center)
    r = _positive(radius, "radius")
    if isinstance(n_arcs, bool) or not isinstance(n_arcs, int | np.integer) or n_arcs < 3:
        raise ParameterError(f"n_arcs must be an integer >= 3: got {n_arcs!r}")
    if n_arcs > MAX_GRID_POINTS:
        raise ParameterError(
            f"n_arcs must be <= {MAX_GRID_POINTS} (MAX_GRID_POINTS, docs/limits.md): got {n_arcs}"
        )
    x, y = _frame(c.size, normal, x_axis)
    return _planar_conic(c, (r * x, r * y), _unit_arc(0.0, _TWO_PI, int(n_arcs)))


def arc(
    center: ArrayLike,
    radius: float,
    start_angle: float,
    end_angle: float,
    *,
    normal: ArrayLike | None = None,
    x_axis: ArrayLike | None = None,
) -> Curve:
    """A circular arc as a quadratic NURBS on ``[0, 1]`` (Piegl & Tiller A7.1).

    Parameters
    ----------
    center : array_like, shape (2,) or (3,)
    radius : float
        Positive.
    start_angle, end_angle : float
        Angles in radians from ``x_axis`` towards ``normal x x_axis``; the
        sweep ``end_angle - start_angle`` satisfies ``0 < |sweep| <= 2 pi``
        (negative: clockwise).
    normal, x_axis : array_like, optional
        The plane and the zero angle, as in :func:`circle`.

    Returns
    -------
    Curve
        Degree 2 with one rational Bezier arc per started quarter turn
        (``n_arcs = ceil(|sweep| / (pi / 2))``), ``2 * n_arcs + 1`` control
        points; ``C(0)`` is at ``start_angle`` and ``C(1)`` at ``end_angle``.

    Examples
    --------
    >>> a = arc([0, 0], 1, 0, np.pi / 2)
    >>> a.control_points.tolist(), a.weights.round(6).tolist()
    ([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], [1.0, 0.707107, 1.0])
    """
    c = _center(center)
    r = _positive(radius, "radius")
    a0 = _scalar(start_angle, "start_angle")
    a1 = _scalar(end_angle, "end_angle")
    sweep = _sweep(a1 - a0, "end_angle - start_angle")
    x, y = _frame(c.size, normal, x_axis)
    return _planar_conic(c, (r * x, r * y), _unit_arc(a0, sweep, _n_arcs(sweep)))


def ellipse(
    center: ArrayLike,
    major_radius: float,
    minor_radius: float,
    *,
    normal: ArrayLike | None = None,
    major_axis: ArrayLike | None = None,
) -> Curve:
    """A full ellipse as a closed quadratic NURBS on ``[0, 1]``.

    The affine image of the 9-point unit circle (Piegl & Tiller A7.1; NURBS
    are affinely invariant, Sec. 4.4, so the image is exact):
    ``(a, b) -> center + major_radius * a * X + minor_radius * b * Y``.

    Parameters
    ----------
    center : array_like, shape (2,) or (3,)
    major_radius, minor_radius : float
        Semi-axes, ``major_radius >= minor_radius > 0``.
    normal : array_like, shape (3,), optional
        Normal of the plane (3-D only), default ``(0, 0, 1)``.
    major_axis : array_like, shape (2,) or (3,), optional
        Direction ``X`` of the major axis, projected onto the plane; defaults
        as ``x_axis`` in :func:`circle`. ``Y = normal x X``.

    Returns
    -------
    Curve
        Degree 2, 9 control points; ``C(0) = center + major_radius * X``.

    Examples
    --------
    >>> e = ellipse([0, 0], 3, 1)
    >>> e.evaluate([0, 0.25]).tolist()
    [[3.0, 0.0], [0.0, 1.0]]
    """
    c = _center(center)
    a = _positive(major_radius, "major_radius")
    b = _positive(minor_radius, "minor_radius")
    if b > a:
        raise ParameterError(
            f"minor_radius must not exceed major_radius: minor_radius={b} > major_radius={a}"
        )
    x, y = _frame(c.size, normal, major_axis, x_name="major_axis")
    return _planar_conic(c, (a * x, b * y), _unit_arc(0.0, _TWO_PI, 4))


# -- surfaces ----------------------------------------------------------------------------------
def revolve(
    profile: Curve,
    *,
    axis_point: ArrayLike = (0.0, 0.0, 0.0),
    axis_direction: ArrayLike = (0.0, 0.0, 1.0),
    angle: float = _TWO_PI,
) -> Surface:
    """The surface swept by rotating ``profile`` about an axis (Piegl & Tiller A8.1).

    Each profile control point ``P_j`` sweeps a circular arc about the axis,
    drawn with the control points and weights of the unit arc of A7.1; the
    surface weights are ``w_j * w_arc_k``, so the result is exact.

    Parameters
    ----------
    profile : Curve
        A 3-D B-spline or NURBS curve. GNURBS are rejected: a rotation is not
        axis-aligned, so it cannot act on per-coordinate weights.
    axis_point : array_like, shape (3,)
        A point on the axis.
    axis_direction : array_like, shape (3,)
        Direction of the axis (normalized here); the rotation is
        counterclockwise seen from its tip.
    angle : float
        Sweep in radians, ``0 < |angle| <= 2 pi`` (negative: clockwise).

    Returns
    -------
    Surface
        Degrees ``(profile.degree, 2)``; ``u`` along the profile (its knots and
        domain), ``v`` along the angle on ``[0, 1]`` with ``n_arcs =
        ceil(|angle| / (pi / 2))`` arcs; control grid shape
        ``(profile.n_ctrl, 2 * n_arcs + 1, 3)``. ``S(u, 0) = profile(u)``.

    Raises
    ------
    OperationError
        If ``profile`` is a GNURBS.

    Examples
    --------
    A cylinder of radius 1 and height 2 from a vertical segment:

    >>> s = revolve(line([1, 0, 0], [1, 0, 2]))
    >>> s.degrees, s.n_ctrl
    ((1, 2), (2, 9))
    >>> s.evaluate([0.5], [0.25]).round(12).tolist()
    [[0.0, 1.0, 1.0]]
    """
    if not isinstance(profile, Curve):
        raise ArgumentTypeError(f"profile must be a gnurbs.Curve: got {type(profile).__name__}")
    if profile.dim != 3:
        raise ShapeError(f"profile must be a 3-D curve: profile.dim={profile.dim}")
    if profile.is_gnurbs:
        raise OperationError(
            "revolve cannot rotate a GNURBS profile: per-coordinate weights are not invariant "
            "under rotations (not axis-aligned); convert the profile to a NURBS first"
        )
    a = _vector(axis_point, "axis_point", sizes=(3,))
    d = _direction(axis_direction, "axis_direction", size=3)
    sweep = _sweep(angle, "angle")
    unit, w_arc, knots_v = _unit_arc(0.0, sweep, _n_arcs(sweep))
    p = np.asarray(profile.control_points, dtype=np.float64)
    rel = p - a
    x = rel - (rel @ d)[:, None] * d  # radial vector of each control point, length r_j
    y = np.cross(d, x)  # x rotated by +90 degrees about the axis
    # P_jk = O_j + a_k x_j + b_k y_j, written as P_j + (a_k - 1) x_j + b_k y_j so S(u, 0) = C(u)
    with np.errstate(over="ignore", invalid="ignore"):
        cp = (
            p[:, None, :]
            + (unit[None, :, 0, None] - 1.0) * x[:, None, :]
            + unit[None, :, 1, None] * y[:, None, :]
        )
    if not np.isfinite(cp).all():
        raise ControlPointError(
            "revolve: the revolved control points overflow float64 (the profile is too far from "
            f"the axis: largest distance {float(np.abs(x).max())}); scale the profile down"
        )
    w_prof = np.ones(profile.n_ctrl) if profile.weights is None else np.asarray(profile.weights)
    weights = w_prof[:, None] * w_arc[None, :]
    return Surface((profile.degree, 2), (profile.knots, knots_v), cp, weights)


def _axis_frame(axis: Any) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Unit axis ``d`` and a unit radial direction ``X`` orthogonal to it."""
    d = _direction(axis, "axis", size=3)
    x, _ = _frame(3, d, None)
    return d, x


def cylinder(
    center: ArrayLike, radius: float, height: float, *, axis: ArrayLike = (0.0, 0.0, 1.0)
) -> Surface:
    """The lateral surface of a circular cylinder (A8.1 applied to a segment).

    Parameters
    ----------
    center : array_like, shape (3,)
        Center of the bottom circle; the top circle is at ``center + height * axis``.
    radius, height : float
        Positive.
    axis : array_like, shape (3,)
        Axis direction (normalized here).

    Returns
    -------
    Surface
        Degrees ``(1, 2)``, control grid ``(2, 9, 3)``. ``u`` runs from the
        top (``u = 0``) to the bottom circle, ``v`` counterclockwise about
        ``axis``, so the normal points outward.

    Examples
    --------
    >>> s = cylinder([0, 0, 0], 1, 3)
    >>> s.evaluate([0, 1], [0, 0]).tolist()
    [[1.0, 0.0, 3.0], [1.0, 0.0, 0.0]]
    """
    c = _vector(center, "center", sizes=(3,))
    r = _positive(radius, "radius")
    h = _positive(height, "height")
    d, x = _axis_frame(axis)
    base = c + r * x
    return revolve(line(base + h * d, base), axis_point=c, axis_direction=d)


def sphere(center: ArrayLike, radius: float, *, axis: ArrayLike = (0.0, 0.0, 1.0)) -> Surface:
    """A sphere: a half circle revolved about its diameter (A7.1 + A8.1).

    Parameters
    ----------
    center : array_like, shape (3,)
    radius : float
        Positive.
    axis : array_like, shape (3,)
        Polar axis (normalized here).

    Returns
    -------
    Surface
        Degrees ``(2, 2)``, control grid ``(5, 9, 3)``. ``u`` is the polar
        direction from the north pole ``center + radius * axis`` (``u = 0``) to
        the south pole (``u = 1``), ``v`` the azimuth counterclockwise about
        ``axis``: ``S_u x S_v`` points outward. The poles are degenerate edges
        (``S_v = 0`` at ``u = 0`` and ``u = 1``), where the normal and the
        curvatures of :class:`Surface` are undefined (NaN).

    Examples
    --------
    >>> s = sphere([0, 0, 0], 2)
    >>> s.evaluate([0, 0.5, 1], [0.3, 0, 0.7]).tolist()
    [[0.0, 0.0, 2.0], [2.0, 0.0, 0.0], [0.0, 0.0, -2.0]]
    """
    c = _vector(center, "center", sizes=(3,))
    r = _positive(radius, "radius")
    d, x = _axis_frame(axis)
    # half circle in the (x, d) plane, from +d (angle pi/2) clockwise through +x to -d
    half = arc(c, r, 0.5 * math.pi, -0.5 * math.pi, normal=np.cross(x, d), x_axis=x)
    return revolve(half, axis_point=c, axis_direction=d)


def torus(
    center: ArrayLike,
    major_radius: float,
    minor_radius: float,
    *,
    axis: ArrayLike = (0.0, 0.0, 1.0),
) -> Surface:
    """A ring torus: a circle revolved about an axis in its plane (A7.1 + A8.1).

    Parameters
    ----------
    center : array_like, shape (3,)
    major_radius : float
        Distance ``R`` from the axis to the center of the tube.
    minor_radius : float
        Tube radius ``r``, ``0 < r < R``.
    axis : array_like, shape (3,)
        Axis of revolution (normalized here).

    Returns
    -------
    Surface
        Degrees ``(2, 2)``, control grid ``(9, 9, 3)``; implicit equation
        ``(rho - R)^2 + z^2 = r^2`` with ``rho`` the distance to the axis and
        ``z`` the axial coordinate from ``center``. ``u`` is
        the tube angle starting on the outer equator and heading first
        against ``axis``; ``v`` the angle about ``axis``; the normal points
        outward.

    Examples
    --------
    >>> s = torus([0, 0, 0], 3, 1)
    >>> s.evaluate([0, 0.5], [0, 0]).tolist()
    [[4.0, 0.0, 0.0], [2.0, 0.0, 0.0]]
    """
    c = _vector(center, "center", sizes=(3,))
    big = _positive(major_radius, "major_radius")
    small = _positive(minor_radius, "minor_radius")
    if not small < big:
        raise ParameterError(
            f"minor_radius must be smaller than major_radius for a ring torus: "
            f"minor_radius={small} >= major_radius={big}"
        )
    d, x = _axis_frame(axis)
    # tube circle in the (x, d) plane; normal (d x x) makes its second axis -d
    tube = circle(c + big * x, small, np.cross(d, x), x_axis=x)
    return revolve(tube, axis_point=c, axis_direction=d)
