"""Least-squares approximation of points, and approximation to a tolerance (Piegl & Tiller 9.4).

* :func:`least_squares_curve`: the curve with given knots (or ``n_ctrl`` and
  the knots of eq. 9.68) minimizing ``sum_k c_k |C(t_k) - Q_k|^2`` (A9.6 without
  derivative constraints), end points interpolated or not, and with given
  weights for a NURBS or GNURBS (fixed rational basis: the linear problem of
  :func:`gnurbs.fit.fit_linear`, solved by the same :func:`gnurbs.fit.lstsq_fixed`).
* :func:`fit_curve`: to a tolerance. Start from one Bezier span, then repeat:
  least squares, parameter correction (Hoschek 1988: every sample's parameter
  moved to the foot of its perpendicular on the current curve, so residuals
  become point-to-curve distances), and a knot inserted in every span that
  holds a sample farther than the tolerance (at the median parameter of its
  samples), until the largest distance is below the tolerance.
* :func:`approximate`: the contract entry point, either form.

Surfaces (:func:`least_squares_surface`, :func:`approximate_surface`) are in
:mod:`gnurbs.toolkit.approximate_surface`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import DegreeError, KnotVectorError, ParameterError, ShapeError, WeightError
from .._guards import MAX_ITERATIONS, bounded_int, expect_type, finite_scalar, real_array
from ..core.basis import design_matrix
from ..core.curve import Curve
from ..core.knots import validate_degree, validate_knots
from .interpolate import interpolate, periodic_design_matrix
from .parameterize import approximation_knots, as_points, resolve_parameters

__all__ = [
    "ApproximationResult",
    "approximate",
    "fit_curve",
    "least_squares_curve",
    "correct_parameters",
    "least_squares_rows",
    "split_spans",
]


#: rows from which :func:`least_squares_rows` solves the sparse normal equations
SPARSE_FROM = 2000

#: the fit kinds whose weights are fitted (Ma & Kruth's linear method)
RATIONAL = ("nurbs", "gnurbs")
KINDS = ("bspline", *RATIONAL)

Kind = Literal["bspline", "nurbs", "gnurbs"]


@dataclass(frozen=True)
class ApproximationResult:
    """A fit to a tolerance and how it was reached.

    Attributes
    ----------
    geometry : Curve or Surface
    parameters : ndarray or (ndarray, ndarray)
        The final (corrected) sample parameters.
    max_error : float
        Largest sample residual ``|Q_k - C(t_k)|`` at the corrected parameters,
        an upper bound of the true point-to-geometry distance.
    iterations : int
        Knot-insertion rounds.
    """

    geometry: Any
    parameters: Any
    max_error: float
    iterations: int


def least_squares_rows(
    a: Any,
    q: NDArray[np.float64],
    *,
    fix_ends: bool,
    row_scale: NDArray[np.float64] | None,
) -> NDArray[np.float64]:
    """``min |S (A P - Q)|`` column by column with :func:`gnurbs.fit.lstsq_fixed`.

    Parameters
    ----------
    a : sparse array, shape (m, n)
    q : ndarray, shape (m, r)
    fix_ends : bool
        ``P[0] = Q[0]`` and ``P[-1] = Q[-1]`` (clamped ends interpolate).
    row_scale : ndarray, shape (m,), optional
        Square roots of the per-point weights.

    From ``SPARSE_FROM`` rows on, the banded normal equations are solved by a
    sparse LU (B-spline collocation matrices are well conditioned); below, a
    dense orthogonal factorization.

    Returns
    -------
    ndarray, shape (n, r)
    """
    from ..fit import lstsq_fixed  # gnurbs.fit is imported on first use

    n = a.shape[1]
    out = np.empty((n, q.shape[1]))
    # many samples: the banded normal equations (sparse LU); else an orthogonal factorization
    solver = "sparse" if a.shape[0] >= SPARSE_FROM else "dense"
    for j in range(q.shape[1]):  # coordinates
        fixed = {0: float(q[0, j]), n - 1: float(q[-1, j])} if fix_ends else None
        out[:, j] = lstsq_fixed(a, q[:, j], fixed, row_scale=row_scale, solver=solver)
    return out


def _row_scale(point_weights: ArrayLike | None, m: int) -> NDArray[np.float64] | None:
    if point_weights is None:
        return None
    c = np.asarray(point_weights, dtype=np.float64).reshape(-1)
    if c.size != m or not np.all(np.isfinite(c)) or np.any(c < 0):
        raise WeightError(
            f"point_weights must be {m} finite non-negative values: got shape {np.shape(c)}"
        )
    return np.sqrt(c)


def _fit_fixed(
    q: NDArray[np.float64],
    t: NDArray[np.float64],
    p: int,
    knots: NDArray[np.float64],
    *,
    fix_ends: bool,
    sw: NDArray[np.float64] | None,
    weights: NDArray[np.float64] | None,
    periodic: bool = False,
) -> Curve:
    n = knots.size - p - 1
    if periodic:  # distinct control points only; the first ``p`` are wrapped
        a = periodic_design_matrix(knots, p, t)
        cp = least_squares_rows(a, q, fix_ends=False, row_scale=sw)
        return Curve(p, knots, np.concatenate([cp, cp[:p]]))
    if weights is None:
        cp = least_squares_rows(design_matrix(knots, p, t), q, fix_ends=fix_ends, row_scale=sw)
        return Curve(p, knots, cp)
    from ..fit import rational_design_matrix

    cols = [weights] if weights.ndim == 1 else [weights[:, j] for j in range(q.shape[1])]
    cp = np.empty((n, q.shape[1]))
    for j in range(q.shape[1]):  # coordinates (one rational basis each for a GNURBS)
        base = Curve(p, knots, np.zeros((n, 1)), cols[min(j, len(cols) - 1)])
        a = rational_design_matrix(base, t)
        cp[:, j] = least_squares_rows(a, q[:, j : j + 1], fix_ends=fix_ends, row_scale=sw)[:, 0]
    return Curve(p, knots, cp, weights)


def least_squares_curve(
    points: ArrayLike,
    degree: int = 3,
    *,
    n_ctrl: int | None = None,
    knots: ArrayLike | None = None,
    parameters: Any = "chord",
    fix_ends: bool = True,
    point_weights: ArrayLike | None = None,
    weights: ArrayLike | None = None,
    periodic: bool = False,
    kind: Kind = "bspline",
) -> Curve:
    """Least-squares curve with given knots or ``n_ctrl`` (Piegl & Tiller A9.6, eq. 9.63-9.67).

    Parameters
    ----------
    points : array_like, shape (m, dim)
    degree : int
    n_ctrl : int, optional
        Knots by eq. 9.68 (:func:`~gnurbs.toolkit.approximation_knots`);
        ``degree + 1 <= n_ctrl <= m``.
    knots : array_like, shape (n_ctrl + degree + 1,), optional
        Clamped knot vector (instead of ``n_ctrl``).
    parameters : {"chord", "centripetal", "uniform"} or array_like, shape (m,)
    fix_ends : bool
        Interpolate the first and last point (the NURBS Book's setting).
    point_weights : array_like, shape (m,), optional
        Non-negative weight ``c_k`` of each point in the sum of squares.
    weights : array_like, shape (n_ctrl,) or (n_ctrl, dim), optional
        Fixed weights: the NURBS (or GNURBS, one rational basis per coordinate)
        whose control points minimize the sum; a linear problem.
    periodic : bool
        A closed ``C^(degree-1)`` curve (no ends): ``n_ctrl`` counts the distinct
        control points (the first ``degree`` are repeated at the end), knots by
        the periodic eq. 9.68 over the closed parameters (``m + 1`` values when
        given); a last point equal to the first is dropped.
    kind : {"bspline", "nurbs", "gnurbs"}
        ``"nurbs"`` / ``"gnurbs"``: the weights are fitted too (one vector, or
        one per coordinate), by Ma & Kruth's linear method
        (:func:`gnurbs.fit.ma.ma_solve_shared`, :func:`gnurbs.fit.ma_solve`)
        at the given parameters; not with ``weights`` or ``periodic``.

    Returns
    -------
    Curve

    Examples
    --------
    A cubic reproduced from samples of itself:

    >>> c = Curve(3, [0, 0, 0, 0, .5, 1, 1, 1, 1], [[0, 0], [1, 2], [2, -1], [3, 1], [4, 0]])
    >>> t = np.linspace(0, 1, 30)
    >>> fit = least_squares_curve(c.evaluate(t), 3, knots=c.knots, parameters=t)
    >>> bool(np.allclose(fit.control_points, c.control_points, atol=1e-12))
    True
    """
    q = as_points(points)
    p = validate_degree(degree)
    if (n_ctrl is None) == (knots is None):
        raise ParameterError("least_squares_curve needs exactly one of n_ctrl and knots")
    if kind not in KINDS:
        raise ParameterError(f"kind must be 'bspline', 'nurbs' or 'gnurbs': got {kind!r}")
    if kind in RATIONAL and (periodic or weights is not None):
        raise ParameterError(f"kind={kind!r} fits the weights: not with periodic or weights")
    if periodic:
        if weights is not None:
            raise ParameterError("weights cannot be combined with periodic=True")
        return _periodic_least_squares(q, p, n_ctrl, knots, parameters, point_weights)
    m = q.shape[0]
    t = resolve_parameters(q, parameters)
    k = approximation_knots(t, p, n_ctrl) if knots is None else validate_knots(knots, p)  # type: ignore[arg-type]
    if k.size - p - 1 > m:
        raise KnotVectorError(f"at most m = {m} control points for m points: got {k.size - p - 1}")
    w = None
    if weights is not None:
        w = np.asarray(weights, dtype=np.float64)
        n = k.size - p - 1
        if w.shape not in ((n,), (n, q.shape[1])) or not np.all(w > 0):
            raise WeightError(
                f"weights must be positive, shape ({n},) or ({n}, {q.shape[1]}): got {w.shape}"
            )
    sw = _row_scale(point_weights, m)
    if kind in RATIONAL:
        return _rational_solver({"fix_ends": fix_ends, "sw": sw, "kind": kind})(q, t, p, k)
    return _fit_fixed(q, t, p, k, fix_ends=fix_ends, sw=sw, weights=w)


def _periodic_least_squares(
    q: NDArray[np.float64],
    p: int,
    n_ctrl: int | None,
    knots: ArrayLike | None,
    parameters: Any,
    point_weights: ArrayLike | None,
) -> Curve:
    """The ``periodic=True`` branch of :func:`least_squares_curve`."""
    q = q[:-1] if np.array_equal(q[0], q[-1]) else q
    tc = resolve_parameters(q, parameters, closed=True)
    k = (
        approximation_knots(tc, p, n_ctrl, periodic=True)  # type: ignore[arg-type]
        if knots is None
        else validate_knots(knots, p)
    )
    sw = _row_scale(point_weights, q.shape[0])
    return _fit_fixed(q, tc[:-1], p, k, fix_ends=False, sw=sw, weights=None, periodic=True)


def correct_parameters(
    curve: Curve,
    points: ArrayLike,
    parameters: ArrayLike,
    *,
    iterations: int = 4,
    keep_ends: bool = True,
) -> NDArray[np.float64]:
    """Hoschek's parameter correction: each parameter moved to the foot of its perpendicular.

    Safeguarded Newton steps ``-(C - Q) . C' / (C' . C' + (C - Q) . C'')``
    (Gauss-Newton where that is not positive; a step that does not reduce
    ``|C(t) - Q|`` is shortened) from the given parameters, clipped to the
    domain (:func:`gnurbs.toolkit.project.refine_curve_parameters`).

    Parameters
    ----------
    curve : Curve
    points : array_like, shape (m, dim)
    parameters : array_like, shape (m,)
    iterations : int
        Newton iterations at most.
    keep_ends : bool
        Leave the first and last parameter where they are.

    Returns
    -------
    ndarray, shape (m,)

    >>> c = Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 0.0]])
    >>> correct_parameters(c, [[0.0, 0.0], [0.3, 1.0], [1.0, 0.0]], [0.0, 0.5, 1.0]).tolist()
    [0.0, 0.3, 1.0]
    """
    from .project import refine_curve_parameters

    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    q = as_points(points)
    t = real_array(parameters, "parameters", ndim=1).copy()
    if t.shape != (q.shape[0],):
        raise ShapeError(
            f"parameters must have shape ({q.shape[0]},), one per point: got shape {t.shape}"
        )
    iterations = bounded_int(
        iterations, "iterations", high=MAX_ITERATIONS, limit_name="MAX_ITERATIONS"
    )
    sl = slice(1, t.size - 1) if keep_ends else slice(None)
    if q[sl].shape[0]:
        t[sl] = refine_curve_parameters(curve, q[sl], t[sl], max_iter=iterations)[0]
    return t


def split_spans(
    knots: NDArray[np.float64], p: int, t: NDArray[np.float64], bad: NDArray[np.bool_]
) -> NDArray[np.float64]:
    """New knots: one per span with a bad sample, at the median parameter of the span's samples.

    Parameters
    ----------
    knots : ndarray
    p : int
        Degree.
    t : ndarray, shape (m,)
        Parameters of the samples.
    bad : ndarray of bool, shape (m,)
        Samples past the tolerance.

    Returns
    -------
    ndarray
        The new interior knots, sorted.
    """
    brk = np.unique(knots)
    span = np.clip(np.searchsorted(brk, t, side="right") - 1, 0, brk.size - 2)
    new = []
    for s in np.unique(span[bad]):  # bad spans (a loop over spans, not points)
        ts = t[span == s]
        x = float(np.median(ts))
        lo, hi = brk[s], brk[s + 1]
        if not lo + 1e-9 * (hi - lo) < x < hi - 1e-9 * (hi - lo):
            x = 0.5 * (lo + hi)
        new.append(x)
    return np.sort(np.concatenate([knots, new]))


#: a trial whose first distance exceeds this multiple of the tolerance is not corrected
HOPELESS = 4.0


def _fit_corrected(
    q: NDArray[np.float64],
    t0: NDArray[np.float64],
    p: int,
    knots: NDArray[np.float64],
    opts: dict[str, Any],
) -> tuple[Curve, NDArray[np.float64], float]:
    """Least squares, feet of the perpendiculars, refits (Hoschek); the largest distance.

    Each round fits the control points at the current parameters and moves
    every parameter to the foot of its perpendicular on that fit (a local
    safeguarded Newton descent), so the error of a round is the distance of
    each sample from the curve returned. Rounds stop at the tolerance, when a
    round does not lower the error by 1 %, after ``corrections`` refits, or at
    once when the first error is beyond ``HOPELESS`` times the tolerance.
    """
    solve, feet = _round_functions(q, p, knots, opts)
    curve = solve(t0)
    if not opts["corrections"]:  # parameter-space residuals at the given parameters
        return curve, t0, _largest(np.linalg.norm(curve.evaluate(t0) - q, axis=1), opts)
    t, err = feet(curve, t0)
    for k in range(opts["corrections"]):
        if err <= opts["tol"] or err > HOPELESS * opts["tol"]:
            break
        c2 = solve(t)
        t2, e2 = feet(c2, t)
        if e2 >= err:
            break
        left = opts["corrections"] - k - 1  # refits still allowed
        # the rounds shrink the error about geometrically: stop when the rest cannot reach tol
        hopeless = e2 * (e2 / err) ** left > opts["tol"] or e2 > 0.99 * err
        curve, t, err = c2, t2, e2
        if hopeless:
            break
    return curve, t, err


def _rational_solver(opts: dict[str, Any]) -> Any:
    """``solve(q, t, p, knots) -> Curve``: a NURBS or GNURBS by Ma & Kruth's linear method.

    ``kind="gnurbs"``: each coordinate of a GNURBS is its own rational function
    ``x_j(t) = N(t) . (w_j P_j) / N(t) . w_j`` (decoupled weights), so every
    coordinate is fitted by the two-step method of :func:`gnurbs.fit.ma_solve`
    (Ma & Kruth; Taheri et al. eq. 38-49). ``kind="nurbs"``: one weight
    vector for all coordinates, from the combined homogeneous system of
    :func:`gnurbs.fit.ma.ma_solve_shared`. Both on the B-spline collocation
    matrix at the current parameters, end points interpolated as fixed values.
    """
    from ..fit import ma_solve, ma_solve_shared

    fe, sw, shared = bool(opts["fix_ends"]), opts["sw"], opts.get("kind") == "nurbs"

    def solve(q: Any, t: Any, p: int, knots: Any) -> Curve:
        a = design_matrix(knots, p, t)
        n = knots.size - p - 1
        fixed = [
            {0: float(q[0, j]), n - 1: float(q[-1, j])} if fe else {} for j in range(q.shape[1])
        ]
        if shared:
            cp, ws, _ = ma_solve_shared(a, q, fixed, row_scale=sw)
            return Curve(p, knots, cp, ws)
        cp, w = np.empty((n, q.shape[1])), np.empty((n, q.shape[1]))
        for j in range(q.shape[1]):  # coordinates, each with its own weights
            cp[:, j], w[:, j], _ = ma_solve(a, q[:, j], fixed[j] or None, row_scale=sw)
        return Curve(p, knots, cp, w)

    return solve


def _largest(d: NDArray[np.float64], opts: dict[str, Any]) -> float:
    sw = opts["sw"]
    return float((d if sw is None else np.where(sw > 0, d, 0.0)).max())


def _round_functions(
    q: NDArray[np.float64], p: int, knots: NDArray[np.float64], opts: dict[str, Any]
) -> tuple[Any, Any]:
    """``solve(t) -> Curve`` and ``feet(curve, t) -> (t, largest distance)`` of one fit."""
    from .kernels import banded_least_squares, curve_feet

    per, fe, sw = bool(opts["periodic"]), bool(opts["fix_ends"]), opts["sw"]
    rational = _rational_solver(opts) if opts.get("kind") in RATIONAL else None

    def general(t: NDArray[np.float64]) -> Curve:
        if rational is not None:
            return rational(q, t, p, knots)
        return _fit_fixed(q, t, p, knots, fix_ends=fe, sw=sw, weights=None, periodic=per)

    if not opts["fast"] or rational is not None:

        def feet(curve: Curve, t: NDArray[np.float64]) -> tuple[Any, float]:
            t = correct_parameters(curve, q, t, keep_ends=not per, iterations=16)
            return t, _largest(np.linalg.norm(curve.evaluate(t) - q, axis=1), opts)

        return general, feet

    w = None if sw is None else sw * sw

    def solve(t: NDArray[np.float64]) -> Curve:
        cp = banded_least_squares(knots, p, t, q, fix_ends=fe, w=w)
        return general(t) if cp is None else Curve(p, knots, cp)

    def fast_feet(curve: Curve, t: NDArray[np.float64]) -> tuple[Any, float]:
        t, d = curve_feet(knots, p, np.asarray(curve.control_points), q, t, iterations=16)
        return t, _largest(d, opts)

    return solve, fast_feet


def _knots_for(
    t0: NDArray[np.float64], p: int, n: int, opts: dict[str, Any]
) -> NDArray[np.float64]:
    if opts["periodic"]:
        return approximation_knots(np.r_[t0, opts["period_end"]], p, n, periodic=True)
    return approximation_knots(t0, p, n)


def _interpolant(
    q: NDArray[np.float64], p: int, t0: NDArray[np.float64], opts: dict[str, Any]
) -> Curve:
    if opts["periodic"]:
        return interpolate(q, p, parameters=np.r_[t0, opts["period_end"]], periodic=True)
    return interpolate(q, p, parameters=t0)


def _by_count(
    q: NDArray[np.float64],
    t0: NDArray[np.float64],
    p: int,
    tol: float,
    opts: dict[str, Any],
    upper: ApproximationResult | None = None,
) -> ApproximationResult:
    """Fewest control points (knots by eq. 9.68) that meet ``tol``: growth, then a search.

    The search between the largest failing and the smallest passing count
    tries the count where the log-log line through their errors reaches the
    tolerance (the error falls like a power of ``n_ctrl``; at least the count
    of the asymptotic rate ``n^-(p+1)`` from the passing end), and bisects
    after two tries that did not halve the interval. ``upper``: a fit known
    to pass; no trial uses its count or more.
    """
    m = q.shape[0]
    n, bad, e_bad, best, rounds = p + 1, p, np.inf, None, 0
    while best is None:
        rounds += 1
        if upper is not None and n >= upper.geometry.n_ctrl:
            n = upper.geometry.n_ctrl
            best = (upper.geometry, upper.parameters, upper.max_error)
            break
        if n >= m:
            best = (_interpolant(q, p, t0, opts), t0, 0.0)
            n = m
            break
        curve, t, err = _fit_corrected(q, t0, p, _knots_for(t0, p, n, opts), opts)
        if err <= tol:
            best = (curve, t, err)
            break
        bad, e_bad = n, err
        grow = min((err / tol) ** (1.0 / (p + 1)), float(m))  # a tiny tol: err / tol -> inf
        n = min(max(n + 1, int(np.ceil(1.1 * n * grow))), m)
    good, e_good, stalls = n, best[2], 0
    while good - bad > 1:
        rounds += 1
        mid = (good + bad) // 2
        if stalls < 2 and np.isfinite(e_bad) and e_good > 0:
            slope = np.log(e_bad / e_good) / np.log(good / bad)
            guess = bad * (e_bad / tol) ** (1.0 / slope) if slope > 0 else mid
            guess = max(guess, good * (e_good / tol) ** (1.0 / (p + 1)))  # the asymptotic rate
            mid = int(min(max(np.ceil(guess), bad + 1), good - 1))
        width = good - bad
        curve, t, err = _fit_corrected(q, t0, p, _knots_for(t0, p, mid, opts), opts)
        if err <= tol:
            good, e_good, best = mid, err, (curve, t, err)
        else:
            bad, e_bad = mid, err
        stalls = stalls + 1 if 2 * (good - bad) > width else 0
    return ApproximationResult(best[0], best[1], best[2], rounds)


def _by_insertion(
    q: NDArray[np.float64],
    t0: NDArray[np.float64],
    p: int,
    tol: float,
    opts: dict[str, Any],
    max_rounds: int,
) -> ApproximationResult:
    """One knot per span holding a point beyond ``tol``, until none is left."""
    m = q.shape[0]
    knots = approximation_knots(t0, p, p + 1)
    err, rounds = np.inf, 0
    for rounds in range(1, max_rounds + 1):
        curve, t, err = _fit_corrected(q, t0, p, knots, opts)
        if err <= tol:
            return ApproximationResult(curve, t, err, rounds)
        r = np.linalg.norm(curve.evaluate(t) - q, axis=1)
        knots = split_spans(knots, p, t, r > tol)
        if knots.size - p - 1 >= m:
            return ApproximationResult(interpolate(q, p, parameters=t0), t0, 0.0, rounds)
    raise ParameterError(
        f"tolerance {tol} not reached in max_rounds = {max_rounds} rounds (largest residual {err})"
    )


def fit_curve(
    points: ArrayLike,
    degree: int = 3,
    *,
    tolerance: float,
    parameters: Any = "chord",
    fix_ends: bool = True,
    point_weights: ArrayLike | None = None,
    correction_iterations: int = 3,
    knot_placement: Literal["count", "insert"] = "count",
    max_rounds: int = 64,
    periodic: bool = False,
    kind: Kind = "bspline",
) -> ApproximationResult:
    """Least-squares curve within ``tolerance`` of every point (Piegl & Tiller Sec. 9.4.1, A9.7).

    Every trial (a knot vector) fits the points, moves each parameter to the
    foot of its perpendicular on the fit and refits, up to
    ``correction_iterations`` times (Hoschek 1988, parameter correction); it
    is accepted when every point's distance from the curve is within
    ``tolerance``. B-spline trials solve banded normal equations
    (:func:`gnurbs.toolkit.kernels.banded_least_squares`); GNURBS trials fit
    every coordinate by Ma's method (:func:`gnurbs.fit.ma_solve`).

    Parameters
    ----------
    points : array_like, shape (m, dim)
    degree : int
    tolerance : float
        Required bound on the distance of every point from the curve (> 0).
    parameters : {"chord", "centripetal", "uniform"} or array_like, shape (m,)
        Starting parameters of every trial.
    fix_ends : bool
    point_weights : array_like, shape (m,), optional
        Points of weight 0 are ignored by the fit and the tolerance.
    correction_iterations : int
        Refits after a correction; 0: none (the error is then the residual at
        the given parameters).
    knot_placement : {"count", "insert"}
        ``"count"``: the fewest control points with knots by eq. 9.68 (grown
        by the error's ``1 / (degree + 1)`` power law, then bisected);
        ``"insert"``: from one Bezier span, a knot added in every span with a
        point beyond the tolerance, at its median parameter (local features).
        Past ``m`` control points, the points are interpolated (error 0).
    max_rounds : int
        Insertion rounds before giving up (``"insert"``).
    periodic : bool
        A closed ``C^(degree-1)`` curve (``"count"``, periodic eq. 9.68 knots,
        ``m + 1`` closed parameters when given).
    kind : {"bspline", "nurbs", "gnurbs"}
        ``"nurbs"``: rational with one weight per control point (shape
        ``(n_ctrl,)``, :func:`gnurbs.fit.ma.ma_solve_shared`); ``"gnurbs"``:
        one weight vector per coordinate (shape ``(n_ctrl, dim)``,
        :func:`gnurbs.fit.ma_solve`). Weights are fitted with the control
        points (positive); both represent conics exactly, so arcs can need
        far fewer control points. With ``"count"``, the B-spline fit is found
        first and rational trials use fewer control points only: where none
        meets the tolerance, the result is the B-spline fit with unit weights.

    Returns
    -------
    ApproximationResult
        ``max_error <= tolerance``: the largest distance of a point from the
        curve, at the foot of its perpendicular (local Newton descent).

    Examples
    --------
    >>> t = np.linspace(0, np.pi / 2, 200)
    >>> arc = np.c_[np.cos(t), np.sin(t)]
    >>> res = fit_curve(arc, 3, tolerance=1e-5)
    >>> res.max_error <= 1e-5, res.geometry.n_ctrl
    (True, 9)
    >>> fit_curve(arc, 3, tolerance=1e-5, kind="gnurbs").geometry.n_ctrl
    4
    >>> fit_curve(arc, 3, tolerance=1e-5, kind="nurbs").geometry.kind
    'NURBS'
    """
    if periodic and knot_placement != "count":
        raise ParameterError("periodic fits use knot_placement='count'")
    correction_iterations, max_rounds = rounds_checked(correction_iterations, max_rounds)
    q, p, t0, opts = _tolerance_options(
        points, degree, tolerance, parameters, fix_ends, point_weights, correction_iterations,
        periodic, kind,
    )  # fmt: skip
    if knot_placement == "count":
        if kind not in RATIONAL:
            return _by_count(q, t0, p, float(tolerance), opts)
        plain = _by_count(q, t0, p, float(tolerance), {**opts, "kind": "bspline", "fast": True})
        return _by_count(q, t0, p, float(tolerance), opts, _as_kind(plain, kind))
    if knot_placement == "insert":
        return _by_insertion(q, t0, p, float(tolerance), opts, max_rounds)
    raise ParameterError(f"knot_placement must be 'count' or 'insert': got {knot_placement!r}")


def _as_kind(res: ApproximationResult, kind: str) -> ApproximationResult:
    """A B-spline fit as the rational kind: unit weights (the same curve)."""
    c = res.geometry
    shape = (c.n_ctrl,) if kind == "nurbs" else (c.n_ctrl, c.dim)
    g = Curve(c.degree, c.knots, c.control_points, np.ones(shape))
    return ApproximationResult(g, res.parameters, res.max_error, res.iterations)


def _tolerance_options(
    points: ArrayLike,
    degree: int,
    tolerance: Any,
    parameters: Any,
    fix_ends: bool,
    point_weights: ArrayLike | None,
    corrections: int,
    periodic: bool,
    kind: str,
) -> tuple[NDArray[np.float64], int, NDArray[np.float64], dict[str, Any]]:
    """Checked points (a periodic fit's closing duplicate dropped), degree, parameters, options."""
    q = as_points(points)
    m = q.shape[0]
    p = validate_degree(degree)
    if p > m - 1:
        raise DegreeError(f"degree must be at most the number of points - 1 = {m - 1}: got {p}")
    tolerance = finite_scalar(tolerance, "tolerance", low=0.0, low_open=True)
    if kind not in KINDS:
        raise ParameterError(f"kind must be 'bspline', 'nurbs' or 'gnurbs': got {kind!r}")
    if kind in RATIONAL and periodic:
        raise ParameterError(f"kind={kind!r} cannot be combined with periodic=True")
    if periodic and np.array_equal(q[0], q[-1]):
        q = q[:-1]
        m -= 1
    opts = {
        "fix_ends": fix_ends and not periodic,
        "sw": _row_scale(point_weights, m),
        "corrections": int(corrections),
        "periodic": bool(periodic),
        "fast": not periodic and kind == "bspline",
        "tol": float(tolerance),
        "kind": kind,
    }
    if not periodic:
        return q, p, resolve_parameters(q, parameters), opts
    tc = resolve_parameters(q, parameters, closed=True)
    opts["period_end"] = float(tc[-1])
    return q, p, tc[:-1], opts


def approximate(
    points: ArrayLike,
    degree: int = 3,
    *,
    n_ctrl: int | None = None,
    tolerance: float | None = None,
    parameters: Any = "chord",
    fix_ends: bool = True,
    point_weights: ArrayLike | None = None,
    periodic: bool = False,
    kind: Kind = "bspline",
) -> Curve:
    """Least-squares curve through ``points``: ``n_ctrl`` control points or a tolerance.

    Exactly one of ``n_ctrl`` (:func:`least_squares_curve`, knots by eq. 9.68)
    and ``tolerance`` (:func:`fit_curve`: knots added and parameters corrected
    until every point is within ``tolerance`` of the curve).

    Parameters
    ----------
    points : array_like, shape (m, dim)
    degree : int
    n_ctrl : int, optional
    tolerance : float, optional
    parameters : {"chord", "centripetal", "uniform"} or array_like, shape (m,)
    fix_ends : bool
    point_weights : array_like, shape (m,), optional
    periodic : bool
        A closed ``C^(degree-1)`` curve; ``n_ctrl`` then counts distinct control points.
    kind : {"bspline", "nurbs", "gnurbs"}
        A B-spline, or a rational curve whose weights are fitted too: one
        weight per control point (``"nurbs"``) or one per control point and
        coordinate (``"gnurbs"``), as :func:`fit_curve`.

    Returns
    -------
    Curve

    Examples
    --------
    >>> t = np.linspace(0, 1, 50)
    >>> q = np.c_[t, t ** 2]
    >>> c = approximate(q, 2, n_ctrl=3, parameters=t)
    >>> bool(np.allclose(c.evaluate(t), q, atol=1e-12))
    True
    """
    check_one_of("approximate", n_ctrl, tolerance)
    if tolerance is not None:
        return fit_curve(
            points,
            degree,
            tolerance=tolerance,
            parameters=parameters,
            fix_ends=fix_ends,
            point_weights=point_weights,
            periodic=periodic,
            kind=kind,
        ).geometry
    q = as_points(points)
    if not isinstance(n_ctrl, int | np.integer):
        raise ShapeError(f"n_ctrl must be an integer: got {n_ctrl!r}")
    return least_squares_curve(
        q,
        degree,
        n_ctrl=int(n_ctrl),
        parameters=parameters,
        fix_ends=fix_ends,
        point_weights=point_weights,
        periodic=periodic,
        kind=kind,
    )


def check_one_of(function: str, n_ctrl: Any, tolerance: Any) -> None:
    """Raise unless exactly one of ``n_ctrl`` and ``tolerance`` is given.

    Parameters
    ----------
    function : str
        The public function's name, for the message.
    n_ctrl, tolerance : object or None

    Raises
    ------
    ParameterError
        When both or neither are None.
    """
    if (n_ctrl is None) == (tolerance is None):
        raise ParameterError(
            f"{function} needs exactly one of n_ctrl and tolerance: got n_ctrl={n_ctrl!r}, "
            f"tolerance={tolerance!r}"
        )


def rounds_checked(correction_iterations: Any, max_rounds: Any) -> tuple[int, int]:
    """The tolerance fits' iteration counts, checked before any work.

    Parameters
    ----------
    correction_iterations : int
        Parameter-correction rounds per fit, ``0 <= correction_iterations <= MAX_ITERATIONS``.
    max_rounds : int
        Knot-insertion rounds, ``1 <= max_rounds <= MAX_ITERATIONS`` (docs/limits.md).

    Returns
    -------
    tuple of int
        ``(correction_iterations, max_rounds)`` as Python ints.
    """
    from .._guards import MAX_ITERATIONS, bounded_int

    c = bounded_int(
        correction_iterations, "correction_iterations", high=MAX_ITERATIONS,
        limit_name="MAX_ITERATIONS",
    )  # fmt: skip
    r = bounded_int(
        max_rounds, "max_rounds", low=1, high=MAX_ITERATIONS, limit_name="MAX_ITERATIONS"
    )
    return c, r
