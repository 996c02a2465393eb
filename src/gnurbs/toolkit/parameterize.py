"""Parameters of samples and knot vectors for fitting (Piegl & Tiller Sec. 9.2, 9.4).

* :func:`curve_parameters`: uniform, chord length (eq. 9.4-9.5) or centripetal
  (eq. 9.6) parameters of an ordered point sequence, open or closed.
* :func:`grid_parameters`: the averaged parameters of a grid (Piegl & Tiller
  A9.3: one parameter sequence per row, averaged over the rows).
* :func:`interpolation_knots`: knot vectors by averaging (eq. 9.8), with the
  end-derivative variant (eq. 9.22) and a periodic variant.
* :func:`approximation_knots`: the NURBS Book's least-squares rule (eq. 9.68-9.69),
  and its periodic variant.

Parameters live in ``[0, 1]``; a closed sequence of ``n`` distinct points has
``n + 1`` parameters, the last (``1``) belonging to the repeated first point.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import KnotVectorError, ParameterError, ShapeError
from .._guards import real_array
from ..core.knots import averaging_knots, clamped, validate_degree

__all__ = [
    "Method",
    "curve_parameters",
    "grid_parameters",
    "interpolation_knots",
    "approximation_knots",
    "periodic_knots_from_breaks",
    "as_points",
]

Method = Literal["uniform", "chord", "centripetal"]
_EXPONENT = {"uniform": 0.0, "chord": 1.0, "centripetal": 0.5}


def as_points(points: ArrayLike, *, name: str = "points", min_rows: int = 2) -> NDArray[np.float64]:
    """Points as a finite float array of shape ``(m, dim)`` (1-D input is ``(m, 1)``).

    Parameters
    ----------
    points : array_like, shape (m, dim) or (m,)
    name : str
        Argument name used in messages.
    min_rows : int
        Fewest points accepted.

    Returns
    -------
    ndarray, shape (m, dim)
    """
    q = real_array(points, "points", finite=False)
    if q.ndim == 1:
        q = q[:, None]
    if q.ndim != 2 or q.shape[0] < min_rows:
        raise ShapeError(f"{name} must have shape (m, dim) with m >= {min_rows}: got {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ShapeError(f"{name} must be finite (no NaN or infinity)")
    return q


def _from_steps(d: NDArray[np.float64], method: str) -> NDArray[np.float64]:
    """Cumulative normalized steps along the last axis; rows of zero length are NaN."""
    total = d.sum(axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.cumsum(d, axis=-1) / total
    t = np.concatenate([np.zeros(d.shape[:-1] + (1,)), t], axis=-1)
    t[..., -1] = 1.0
    t[np.broadcast_to(total, t.shape) <= 0] = np.nan
    return t


def _steps(q: NDArray[np.float64], method: str) -> NDArray[np.float64]:
    if not isinstance(method, str) or method not in _EXPONENT:
        raise ParameterError(
            f"parameters must be 'uniform', 'chord', 'centripetal' or an array: got "
            f"{type(method).__name__} {method!r:.60}"
        )
    chord = np.linalg.norm(np.diff(q, axis=-2), axis=-1)
    if method == "uniform":
        return np.ones_like(chord)
    return chord ** _EXPONENT[method]


def curve_parameters(
    points: ArrayLike, method: Method = "chord", *, closed: bool = False
) -> NDArray[np.float64]:
    """Parameters in ``[0, 1]`` of an ordered point sequence (Piegl & Tiller eq. 9.3-9.6).

    Parameters
    ----------
    points : array_like, shape (m, dim)
    method : {"uniform", "chord", "centripetal"}
        Equal steps, steps proportional to the chord lengths ``|Q_k - Q_{k-1}|``
        (eq. 9.4-9.5), or to their square roots (centripetal, eq. 9.6).
    closed : bool
        The sequence is closed: the chord from the last point back to the first
        is one more step, and the result has ``m + 1`` entries.

    Returns
    -------
    ndarray, shape (m,) or (m + 1,) when ``closed``
        Non-decreasing, ``0`` first and ``1`` last.

    Examples
    --------
    >>> curve_parameters([[0, 0], [1, 0], [3, 0]]).tolist()
    [0.0, 0.3333333333333333, 1.0]
    >>> curve_parameters([[0, 0], [1, 0], [1, 1], [0, 1]], "chord", closed=True).tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    """
    q = as_points(points)
    if closed:
        q = np.concatenate([q, q[:1]])
    t = _from_steps(_steps(q, method), method)
    if np.isnan(t[0]):
        raise ParameterError("points: all points coincide, so parameters are undefined")
    if method != "uniform" and np.any(np.diff(t) <= 0):
        raise ParameterError(
            "points: consecutive points coincide (a zero chord), so the parameters repeat; "
            "remove the duplicates or use parameters='uniform'"
        )
    return t


def grid_parameters(
    points: ArrayLike, method: Method = "chord"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Averaged parameters ``(u, v)`` of a point grid (Piegl & Tiller A9.3, eq. 9.4 per row).

    ``u[k]`` is the mean over the columns ``l`` of the parameters of the point
    sequence ``points[:, l]`` (columns of zero length, a degenerate edge, are
    skipped), and likewise for ``v``.

    Parameters
    ----------
    points : array_like, shape (n_u, n_v, dim)
    method : {"uniform", "chord", "centripetal"}

    Returns
    -------
    u : ndarray, shape (n_u,)
    v : ndarray, shape (n_v,)

    Examples
    --------
    >>> g = np.stack(np.meshgrid([0.0, 1.0, 3.0], [0.0, 2.0], indexing="ij"), axis=-1)
    >>> [t.tolist() for t in grid_parameters(g)]
    [[0.0, 0.3333333333333333, 1.0], [0.0, 1.0]]
    """
    q = real_array(points, "points", finite=False)
    if q.ndim != 3 or q.shape[0] < 2 or q.shape[1] < 2:
        raise ShapeError(f"points must have shape (n_u, n_v, dim), n_u, n_v >= 2: got {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ShapeError("points must be finite (no NaN or infinity)")
    out = []
    for name, rows in (("u", np.swapaxes(q, 0, 1)), ("v", q)):
        t = _from_steps(_steps(rows, method), method)
        good = ~np.isnan(t[:, 0])
        if not np.any(good):
            raise ParameterError(f"points: every {name} row is a single point; no parameters")
        mean = t[good].mean(axis=0)
        if np.any(np.diff(mean) <= 0):
            raise ParameterError(f"points: repeated {name} parameters (coincident grid rows)")
        out.append(mean)
    return out[0], out[1]


def periodic_knots_from_breaks(breaks: ArrayLike, degree: int) -> NDArray[np.float64]:
    """Periodic (unclamped) knot vector from the breakpoints of one period.

    Parameters
    ----------
    breaks : array_like, shape (n_unique + 1,)
        Increasing, ``breaks[0] = a`` and ``breaks[-1] = b``; the period is ``b - a``.
    degree : int

    Returns
    -------
    knots : ndarray, shape (n_unique + 2 degree + 1,)
        ``knots[degree + i] = breaks[i]``, extended by the cyclic relation
        ``knots[i + n_unique] = knots[i] + (b - a)``; domain ``[a, b]``.

    >>> periodic_knots_from_breaks([0, .5, 1], 1).tolist()
    [-0.5, 0.0, 0.5, 1.0, 1.5]
    """
    p = validate_degree(degree)
    b = real_array(breaks, "breaks", error=KnotVectorError, ndim=1)
    if np.any(np.diff(b) <= 0):
        i = int(np.flatnonzero(np.diff(b) <= 0)[0])
        raise KnotVectorError(
            f"breaks must be increasing: breaks[{i}]={float(b[i])} >= "
            f"breaks[{i + 1}]={float(b[i + 1])}"
        )
    n = b.size - 1
    if n < max(p, 1):
        raise KnotVectorError(f"breaks must have at least degree + 2 = {p + 2} entries: {b.size}")
    period = b[-1] - b[0]
    idx = np.arange(-p, n + p + 1)
    return b[idx % n] + period * (idx // n)


def _increasing(params: ArrayLike, name: str) -> NDArray[np.float64]:
    """``params`` as a finite, non-decreasing 1-D float64 array, else :class:`ParameterError`."""
    t = real_array(params, name, ndim=(0, 1)).reshape(-1)
    if t.size > 1 and np.any(np.diff(t) < 0):
        i = int(np.flatnonzero(np.diff(t) < 0)[0])
        raise ParameterError(
            f"{name} must be non-decreasing: {name}[{i}]={float(t[i])} > "
            f"{name}[{i + 1}]={float(t[i + 1])}"
        )
    return t


def interpolation_knots(
    params: ArrayLike, degree: int, *, end_derivatives: bool = False, periodic: bool = False
) -> NDArray[np.float64]:
    """Knot vector for interpolation at ``params`` (Piegl & Tiller eq. 9.8, 9.22).

    Parameters
    ----------
    params : array_like, shape (m,)
        Increasing parameters; for ``periodic`` the ``n + 1`` parameters of a
        closed sequence of ``n`` distinct points (the last closes the loop).
    degree : int
    end_derivatives : bool
        Two more control points for a first derivative at each end: the
        averages run over the parameter list with both ends doubled (eq. 9.22).
    periodic : bool
        Periodic variant: the breakpoints of one period are the parameters
        (odd degree) or the midpoints between consecutive parameters (even
        degree, where knots at the data would make the uniform system
        singular), except at the seam, which stays a knot at ``params[0]``:
        de Boor's rule, the one of :func:`scipy.interpolate.make_interp_spline`.

    Returns
    -------
    knots : ndarray
        Clamped, shape ``(m + degree + 1,)`` (``m + degree + 3`` with end
        derivatives); periodic: shape ``(m + 2 degree,)``.

    Examples
    --------
    >>> interpolation_knots([0, .25, .5, 1], 2).tolist()
    [0.0, 0.0, 0.0, 0.375, 1.0, 1.0, 1.0]
    >>> interpolation_knots([0, .25, .5, .75, 1], 3, periodic=True).tolist()
    [-0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75]
    """
    p = validate_degree(degree)
    t = _increasing(params, "params")
    if periodic:
        breaks = t.copy()
        if p % 2 == 0:
            breaks[1:-1] -= 0.5 * np.diff(t)[:-1]
        return periodic_knots_from_breaks(breaks, p)
    if end_derivatives:
        t = np.concatenate([t[:1], t, t[-1:]])
    return averaging_knots(t, p)


def approximation_knots(
    params: ArrayLike, degree: int, n_ctrl: int, *, periodic: bool = False
) -> NDArray[np.float64]:
    """Knot vector for least squares with ``n_ctrl`` control points (Piegl & Tiller eq. 9.68-9.69).

    With ``m`` parameters and ``d = m / (n_ctrl - degree)``, interior knot ``j``
    is ``(1 - alpha) t[i - 1] + alpha t[i]`` with ``i = int(j d)``,
    ``alpha = j d - i``: every knot span holds about ``d`` parameters, which
    keeps the normal equations regular (Schoenberg-Whitney).

    Parameters
    ----------
    params : array_like, shape (m,)
    degree : int
    n_ctrl : int
        Clamped: ``degree + 1 <= n_ctrl <= m``. Periodic: the number of distinct
        control points ``n_unique``, ``degree + 1 <= n_unique <= m - 1``.
    periodic : bool
        ``params`` of a closed sequence (last = first + period); the result is
        periodic with ``n_ctrl`` spans of about equally many parameters.

    Returns
    -------
    knots : ndarray, shape (n_ctrl + degree + 1,) or (n_ctrl + 2 degree + 1,) periodic

    >>> approximation_knots(np.linspace(0, 1, 9), 2, 4).tolist()
    [0.0, 0.0, 0.0, 0.4375, 1.0, 1.0, 1.0]
    """
    p = validate_degree(degree)
    t = _increasing(params, "params")
    m = t.size
    hi = m - 1 if periodic else m
    if not isinstance(n_ctrl, int | np.integer) or not p + 1 <= n_ctrl <= hi:
        raise ParameterError(
            f"n_ctrl must be an integer in [degree + 1, {hi}] = [{p + 1}, {hi}]: got {n_ctrl!r}"
        )
    if periodic:
        pos = np.linspace(0.0, m - 1, int(n_ctrl) + 1)
        return periodic_knots_from_breaks(np.interp(pos, np.arange(m), t), p)
    d = m / (n_ctrl - p)
    jd = np.arange(1, n_ctrl - p) * d
    i = jd.astype(np.int64)
    alpha = jd - i
    inner = (1.0 - alpha) * t[i - 1] + alpha * t[np.minimum(i, m - 1)]
    return clamped(inner, p, (float(t[0]), float(t[-1])))


def resolve_parameters(
    points: NDArray[np.float64], parameters: Any, *, closed: bool = False
) -> NDArray[np.float64]:
    """``parameters`` as given (an array) or computed by :func:`curve_parameters`.

    Parameters
    ----------
    points : ndarray, shape (m, dim)
    parameters : {"uniform", "chord", "centripetal"} or array_like
    closed : bool
        A closed sequence (``m + 1`` parameters).

    Returns
    -------
    ndarray
        The parameters, non-decreasing.
    """
    if isinstance(parameters, str):
        return curve_parameters(points, parameters, closed=closed)  # type: ignore[arg-type]
    t = real_array(parameters, "parameters", finite=False).reshape(-1)
    m = points.shape[0] + (1 if closed else 0)
    if t.size != m or not np.all(np.isfinite(t)) or np.any(np.diff(t) < 0):
        raise ParameterError(
            f"parameters must be 'uniform', 'chord', 'centripetal' or {m} finite non-decreasing "
            f"values: got an array of shape {np.shape(parameters)}"
        )
    return t
