"""Least-squares approximation of point grids by surfaces (Piegl & Tiller A9.7 scheme).

The tensor-product least-squares problem on a grid separates: fitting every
column of the grid along ``u`` (one curve least squares per column, the
same matrix), then every row of the intermediate net along ``v``. Without
fixed ends this is the exact minimizer of ``sum_kl |S(u_k, v_l) - Q_kl|^2``
(``P = N_u^+ Q N_v^+T``); with fixed ends the boundary rows and columns
interpolate the grid's corners and boundary least squares, as in the NURBS
Book's A9.7.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import DegreeError, ParameterError, ShapeError
from .._guards import finite_scalar, int_pair, real_array
from ..core.basis import design_matrix
from ..core.knots import validate_knots
from ..core.surface import Surface
from .approximate import (
    KINDS,
    ApproximationResult,
    Kind,
    check_one_of,
    least_squares_rows,
    rounds_checked,
)
from .parameterize import (
    approximation_knots,
    grid_parameters,
    interpolation_knots,
    resolve_parameters,
)

__all__ = ["least_squares_surface", "fit_surface", "approximate_surface"]


def _grid(points: ArrayLike) -> NDArray[np.float64]:
    q = real_array(points, "points", finite=False)
    if q.ndim != 3 or q.shape[0] < 2 or q.shape[1] < 2:
        raise ShapeError(f"points must have shape (n_u, n_v, dim), n_u, n_v >= 2: got {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ShapeError("points must be finite (no NaN or infinity)")
    return q


def _degrees(degrees: Any, q: NDArray[np.float64]) -> tuple[int, int]:
    p, r = int_pair(degrees, "degrees", error=DegreeError)
    for name, d, m in (("degrees[0]", p, q.shape[0]), ("degrees[1]", r, q.shape[1])):
        if d > m - 1:
            raise DegreeError(f"{name} must be at most the grid size - 1 = {m - 1}: got {d}")
    return p, r


def _params(q: NDArray[np.float64], parameters: Any) -> tuple[Any, Any]:
    if isinstance(parameters, str):
        return grid_parameters(q, parameters)  # type: ignore[arg-type]
    return resolve_parameters(q[:, 0], parameters[0]), resolve_parameters(q[0], parameters[1])


def _solve(
    q: NDArray[np.float64],
    degs: tuple[int, int],
    tu: NDArray[np.float64],
    tv: NDArray[np.float64],
    knots: tuple[NDArray[np.float64], NDArray[np.float64]],
    fix_ends: bool,
) -> Surface:
    (p, r), (ku, kv) = degs, knots
    n_u, n_v, dim = q.shape
    mid = _curve_rows(ku, p, tu, q.reshape(n_u, -1), fix_ends)
    nu = mid.shape[0]
    rows = np.swapaxes(mid.reshape(nu, n_v, dim), 0, 1).reshape(n_v, -1)
    net = _curve_rows(kv, r, tv, rows, fix_ends)
    return Surface((p, r), (ku, kv), np.swapaxes(net.reshape(-1, nu, dim), 0, 1))


def _curve_rows(
    knots: NDArray[np.float64], p: int, t: NDArray[np.float64], q: NDArray[np.float64], fe: bool
) -> NDArray[np.float64]:
    """Curve least squares of all columns of ``q`` at once (banded normal equations).

    :func:`gnurbs.toolkit.kernels.banded_least_squares`, one assembly for every
    column; the column-by-column :func:`least_squares_rows` where the banded
    matrix is singular (a span without parameters).
    """
    from .kernels import banded_least_squares

    cp = banded_least_squares(knots, p, t, q, fix_ends=fe)
    if cp is None:
        return least_squares_rows(design_matrix(knots, p, t), q, fix_ends=fe, row_scale=None)
    return cp


def least_squares_surface(
    points: ArrayLike,
    degrees: tuple[int, int] = (3, 3),
    *,
    n_ctrl: tuple[int, int] | None = None,
    knots: tuple[ArrayLike, ArrayLike] | None = None,
    parameters: Any = "chord",
    fix_ends: bool = True,
    kind: Kind = "bspline",
) -> Surface:
    """Least-squares surface over a point grid with given knots or control-net size.

    Parameters
    ----------
    points : array_like, shape (n_u, n_v, dim)
    degrees : (int, int)
    n_ctrl : (int, int), optional
        Control-net size; knots by eq. 9.68 in each direction.
    knots : (array_like, array_like), optional
        Clamped knot vectors (instead of ``n_ctrl``).
    parameters : {"chord", "centripetal", "uniform"} or (array_like, array_like)
        Averaged grid parameters (A9.3) or the values ``(u, v)``.
    fix_ends : bool
        Boundary control rows and columns from least squares of the boundary
        (corners interpolated), as A9.7.
    kind : {"bspline", "nurbs", "gnurbs"}
        ``"nurbs"`` / ``"gnurbs"``: the weights are fitted too, by Ma & Kruth's
        linear method (one weight per control point / per control point and
        coordinate) at the grid parameters; the four corners are interpolated
        with ``fix_ends``.

    Returns
    -------
    Surface

    Examples
    --------
    >>> u, v = np.linspace(0, 1, 12), np.linspace(0, 1, 9)
    >>> g = np.stack(np.meshgrid(u, v, indexing="ij"), axis=-1)
    >>> g = np.concatenate([g, (g[..., :1] * g[..., 1:]) ** 2], axis=-1)  # degree (2, 2)
    >>> s = least_squares_surface(g, (2, 2), n_ctrl=(3, 3), parameters=(u, v))
    >>> bool(np.allclose(s.evaluate_grid(u, v), g, atol=1e-12))
    True
    """
    q = _grid(points)
    degs = _degrees(degrees, q)
    tu, tv = _params(q, parameters)
    if (n_ctrl is None) == (knots is None):
        raise ParameterError("least_squares_surface needs exactly one of n_ctrl and knots")
    if knots is None:
        counts = int_pair(n_ctrl, "n_ctrl")
        kk = tuple(
            approximation_knots(t, d, n) for t, d, n in zip((tu, tv), degs, counts, strict=True)
        )
    else:
        kk = tuple(validate_knots(k, d) for k, d in zip(knots, degs, strict=True))
    _check_kind(kind)
    s = _solve(q, degs, tu, tv, (kk[0], kk[1]), fix_ends)
    if kind == "bspline":
        return s
    uu, vv = np.meshgrid(tu, tv, indexing="ij")
    return _rational(q, s, uu, vv, fix_ends, kind)


def _check_kind(kind: Any) -> None:
    if kind not in KINDS:
        raise ParameterError(f"kind must be 'bspline', 'nurbs' or 'gnurbs': got {kind!r}")


def _rows_error(
    q: NDArray[np.float64], t: NDArray[np.float64], p: int, n: int, fix_ends: bool
) -> float:
    """Largest point residual of the curve least squares of every grid column along axis 0."""
    m, r, dim = q.shape
    knots = approximation_knots(t, p, n)
    cp = _curve_rows(knots, p, t, q.reshape(m, -1), fix_ends)
    a = design_matrix(knots, p, t)
    return float(np.linalg.norm((a @ cp - q.reshape(m, -1)).reshape(m, r, dim), axis=-1).max())


def _smallest_count(
    q: NDArray[np.float64], t: NDArray[np.float64], p: int, tol: float, fix_ends: bool
) -> int:
    """Fewest control points along axis 0 with every column within ``tol`` (grow, bisect)."""
    m = q.shape[0]
    n, bad = p + 1, p
    while n < m:
        err = _rows_error(q, t, p, n, fix_ends)
        if err <= tol:
            break
        bad = n
        n = min(max(n + 1, int(np.ceil(1.1 * n * (err / tol) ** (1.0 / (p + 1))))), m)
    good = n
    while good - bad > 1:
        mid = (good + bad) // 2
        if _rows_error(q, t, p, mid, fix_ends) <= tol:
            good = mid
        else:
            bad = mid
    return good


def _scattered(
    q: NDArray[np.float64],
    base: Surface,
    uu: NDArray[np.float64],
    vv: NDArray[np.float64],
    fix_ends: bool,
) -> Surface:
    """Least squares at per-point parameters (no tensor structure left): one sparse solve.

    The collocation matrix ``N_i(u_kl) N_j(v_kl)`` is
    :func:`gnurbs.fit.surface_design_matrix` of the trial's knots; the sparse
    normal equations (the elimination of :func:`gnurbs.fit.lstsq_fixed`) are
    factored once (SuperLU) for all coordinates; with ``fix_ends`` the four
    corner control points interpolate the grid's corners.
    """
    from scipy.sparse.linalg import splu

    from ..fit import surface_design_matrix

    n_u, n_v = base.n_ctrl
    a = surface_design_matrix(base, uu.reshape(-1), vv.reshape(-1), rational=False).tocsc()
    flat = q.reshape(-1, q.shape[-1])
    idx = np.array([0, n_v - 1, (n_u - 1) * n_v, n_u * n_v - 1]) if fix_ends else np.zeros(0, int)
    net = np.zeros((n_u * n_v, q.shape[-1]))
    net[idx] = q[[0, 0, -1, -1], [0, -1, 0, -1]][: idx.size]
    free = np.setdiff1d(np.arange(n_u * n_v), idx)
    af = a[:, free]
    # one sparse factorization of the normal matrix for every coordinate (same free set)
    lu = splu((af.T @ af).tocsc())
    net[free] = lu.solve(np.asarray(af.T @ (flat - a @ net)))
    return Surface(base.degrees, base.knots, net.reshape(n_u, n_v, -1))


def _rational(
    q: NDArray[np.float64],
    base: Surface,
    uu: NDArray[np.float64],
    vv: NDArray[np.float64],
    fix_ends: bool,
    kind: str,
) -> Surface:
    """NURBS or GNURBS least squares at per-point parameters by Ma & Kruth's linear method.

    The collocation matrix ``N_i(u_kl) N_j(v_kl)`` of the trial's knots
    (:func:`gnurbs.fit.surface_design_matrix`, plain products) in
    :func:`gnurbs.fit.ma.ma_solve_shared` (``kind="nurbs"``: one weight per
    control point, the coordinates' homogeneous systems combined) or in
    :func:`gnurbs.fit.ma_solve` per coordinate (``kind="gnurbs"``: one weight
    grid per coordinate), the code of the height fits of
    :func:`gnurbs.fit.fit_surface_ma`; with ``fix_ends`` the four corner
    control points interpolate the grid's corners.
    """
    from ..fit import ma_solve, ma_solve_shared, surface_design_matrix

    n_u, n_v = base.n_ctrl
    a = surface_design_matrix(base, uu.reshape(-1), vv.reshape(-1), rational=False)
    flat = q.reshape(-1, q.shape[-1])
    corners = {0: q[0, 0], n_v - 1: q[0, -1], (n_u - 1) * n_v: q[-1, 0], n_u * n_v - 1: q[-1, -1]}
    dim = q.shape[-1]
    fixed = [{i: float(c[j]) for i, c in corners.items()} if fix_ends else {} for j in range(dim)]
    if kind == "nurbs":
        net, w, _ = ma_solve_shared(a, flat, fixed)
        return Surface(base.degrees, base.knots, net.reshape(n_u, n_v, dim), w.reshape(n_u, n_v))
    net, wg = np.empty((n_u * n_v, dim)), np.empty((n_u * n_v, dim))
    for j in range(dim):  # coordinates, each with its own weights
        net[:, j], wg[:, j], _ = ma_solve(a, flat[:, j], fixed[j] or None)
    shape = (n_u, n_v, dim)
    return Surface(base.degrees, base.knots, net.reshape(shape), wg.reshape(shape))


def _refit(q: NDArray[np.float64], s: Surface, uu: Any, vv: Any, fe: bool, kind: str) -> Surface:
    """The trial's solve at per-point parameters: B-spline (sparse) or rational (Ma)."""
    if kind == "bspline":
        return _scattered(q, s, uu, vv, fe)
    return _rational(q, s, uu, vv, fe, kind)


def _corrected_trial(
    q: NDArray[np.float64], s: Surface, tu: Any, tv: Any, ctx: dict[str, Any]
) -> tuple[Surface, tuple[Any, Any], float]:
    """Feet of the perpendiculars on ``s`` and refits at them (Hoschek), as for curves.

    Stops at the tolerance, when a round lowers the largest distance by less
    than 1 %, or at once beyond ``HOPELESS`` times the tolerance; the error is
    every grid point's distance at its foot on the returned surface.
    """
    from .approximate import HOPELESS
    from .project import refine_surface_parameters

    flat = q.reshape(-1, q.shape[-1])
    uu, vv = np.meshgrid(tu, tv, indexing="ij")

    def feet(surf: Surface, uu: Any, vv: Any) -> tuple[Any, Any, float]:
        u1, v1, _, d = refine_surface_parameters(surf, flat, uu.reshape(-1), vv.reshape(-1))
        return u1.reshape(q.shape[:2]), v1.reshape(q.shape[:2]), float(d.max())

    corrections, tol, fe, kind = ctx["corrections"], ctx["tol"], ctx["fix_ends"], ctx["kind"]
    uu, vv, err = feet(s, uu, vv)
    for _ in range(corrections):
        if err <= tol or err > HOPELESS * tol:
            break
        s2 = _refit(q, s, uu, vv, fe, kind)
        u2, v2, e2 = feet(s2, uu, vv)
        if e2 >= err:
            break
        improved = e2 < 0.99 * err
        s, uu, vv, err = s2, u2, v2, e2
        if not improved:
            break
    return s, (uu, vv), err


def _surface_trial(
    q: NDArray[np.float64], n: list[int], ctx: dict[str, Any]
) -> tuple[Surface, Any, float]:
    """Fit with ``n`` control points per direction: separable solve, then corrections."""
    tu, tv, degs, fe = ctx["tu"], ctx["tv"], ctx["degrees"], ctx["fix_ends"]
    knots = tuple(
        approximation_knots(t, d, k) if k < t.size else interpolation_knots(t, d)
        for t, d, k in zip((tu, tv), degs, n, strict=True)
    )
    s = _solve(q, degs, tu, tv, (knots[0], knots[1]), fe)
    if ctx["kind"] != "bspline":
        uu, vv = np.meshgrid(tu, tv, indexing="ij")
        s = _rational(q, s, uu, vv, fe, ctx["kind"])
    if not ctx["corrections"]:
        return s, (tu, tv), float(np.linalg.norm(s.evaluate_grid(tu, tv) - q, axis=-1).max())
    return _corrected_trial(q, s, tu, tv, ctx)


def _shrink(
    q: NDArray[np.float64], n: list[int], best: tuple[Surface, Any, float], ctx: dict[str, Any]
) -> tuple[list[int], tuple[Surface, Any, float]]:
    """Fewest per direction that still meet the tolerance, then rows traded between directions."""
    degs, tol, sizes = ctx["degrees"], ctx["tol"], (ctx["tu"].size, ctx["tv"].size)
    for axis in (0, 1):
        while n[axis] > degs[axis] + 1:
            cand = [n[0] - (axis == 0), n[1] - (axis == 1)]
            trial = _surface_trial(q, cand, ctx)
            if trial[2] > tol:
                break
            n, best = cand, trial
    for du in (1, -1):  # a control row of one direction for the other's, while the product falls
        while (n[0] + du) * (n[1] - du) < n[0] * n[1]:
            cand = [n[0] + du, n[1] - du]
            if min(cand[0] - degs[0], cand[1] - degs[1]) < 1 or cand[0] > sizes[0]:
                break
            if cand[1] > sizes[1]:
                break
            trial = _surface_trial(q, cand, ctx)
            if trial[2] > tol:
                break
            n, best = cand, trial
    return n, best


def fit_surface(
    points: ArrayLike,
    degrees: tuple[int, int] = (3, 3),
    *,
    tolerance: float,
    parameters: Any = "chord",
    fix_ends: bool = True,
    correction_iterations: int = 3,
    max_rounds: int = 64,
    kind: Kind = "bspline",
) -> ApproximationResult:
    """Least-squares surface within ``tolerance`` of every grid point (P&T A9.7 with Hoschek).

    Each direction first gets the fewest control points (knots by eq. 9.68;
    growth then bisection) with which its curve fits of the grid stay within
    half the tolerance; while the surface misses the tolerance, the direction
    with the larger one-directional error gets one more; last, each direction
    loses control points, and rows are traded between the directions, while
    the surface stays within the tolerance. A trial is the separable tensor
    fit at the grid parameters, then up to ``correction_iterations`` rounds of
    parameter correction (Hoschek 1988: every grid point's ``(u, v)`` moved to
    the foot of its perpendicular, :func:`gnurbs.toolkit.project.refine_surface_parameters`)
    and refit at those (now scattered) parameters.

    Parameters
    ----------
    points : array_like, shape (n_u, n_v, dim)
    degrees : (int, int)
    tolerance : float
    parameters : {"chord", "centripetal", "uniform"} or (array_like, array_like)
    fix_ends : bool
        Boundary rows by A9.7 in the separable fit; the corners interpolated.
    correction_iterations : int
        0: none; the error is then the residual at the grid parameters.
    max_rounds : int
        Growth steps after the first estimate before giving up.
    kind : {"bspline", "nurbs", "gnurbs"}
        Rational trials fit the weights too, by Ma & Kruth's linear method on
        the tensor collocation matrix: one weight per control point
        (``"nurbs"``, :func:`gnurbs.fit.ma.ma_solve_shared`) or one weight grid
        per coordinate (``"gnurbs"``, :func:`gnurbs.fit.ma_solve`), at the grid
        parameters and at every correction. The B-spline fit is found first;
        each direction's count is then bisected below it while a rational fit
        meets the tolerance (the B-spline fit with unit weights when none does).

    Returns
    -------
    ApproximationResult
        ``max_error``: the largest distance of a grid point from the surface
        (at its foot). ``parameters``: ``(u, v)``, the feet, each of shape
        ``(n_u, n_v)`` (the grid vectors ``(n_u,)``, ``(n_v,)`` without correction).

    Examples
    --------
    >>> u, v = np.linspace(0, 1, 30), np.linspace(0, 1, 20)
    >>> g = np.stack(np.meshgrid(u, v, indexing="ij"), axis=-1)
    >>> g = np.concatenate([g, np.sin(3 * g[..., :1]) * np.cos(2 * g[..., 1:])], axis=-1)
    >>> res = fit_surface(g, (3, 3), tolerance=1e-3)
    >>> res.max_error <= 1e-3, res.parameters[0].shape
    (True, (30, 20))
    """
    q = _grid(points)
    degs = _degrees(degrees, q)
    tolerance = finite_scalar(tolerance, "tolerance", low=0.0, low_open=True)
    correction_iterations, max_rounds = rounds_checked(correction_iterations, max_rounds)
    tu, tv = _params(q, parameters)
    tol = float(tolerance)
    _check_kind(kind)
    ctx = {"tu": tu, "tv": tv, "degrees": degs, "fix_ends": fix_ends, "tol": tol}
    ctx |= {"corrections": int(correction_iterations), "kind": "bspline"}
    plain = _bspline_fit(q, ctx, max_rounds)
    if kind == "bspline":
        return plain
    return _rational_fit(q, _as_kind(plain, kind), {**ctx, "kind": kind})


def _as_kind(res: ApproximationResult, kind: str) -> ApproximationResult:
    """A B-spline fit as the rational kind: unit weights (the same surface)."""
    s = res.geometry
    shape = s.n_ctrl if kind == "nurbs" else (*s.n_ctrl, s.dim)
    g = Surface(s.degrees, s.knots, s.control_points, np.ones(shape))
    return ApproximationResult(g, res.parameters, res.max_error, res.iterations)


def _rational_fit(
    q: NDArray[np.float64], start: ApproximationResult, ctx: dict[str, Any]
) -> ApproximationResult:
    """Fewer control rows than the B-spline fit ``start`` with a rational kind, while tol holds.

    Each direction in turn is bisected between its degree + 1 and the count
    of the best passing fit (the error is taken to fall with the count);
    every trial fits the weights (Ma & Kruth) at the grid parameters and at
    each Hoschek correction. ``start`` (unit weights) when no trial passes.
    """
    best = (start.geometry, start.parameters, start.max_error)
    n, rounds = list(start.geometry.n_ctrl), start.iterations
    for axis in (0, 1):
        bad, good = ctx["degrees"][axis], n[axis]
        while good - bad > 1:
            mid = (good + bad) // 2
            cand = [mid, n[1]] if axis == 0 else [n[0], mid]
            rounds += 1
            trial = _surface_trial(q, cand, ctx)
            if trial[2] <= ctx["tol"]:
                good, best = mid, trial
            else:
                bad = mid
        n[axis] = good
    return ApproximationResult(best[0], best[1], best[2], rounds)


def _bspline_fit(
    q: NDArray[np.float64], ctx: dict[str, Any], max_rounds: int
) -> ApproximationResult:
    """The B-spline search of :func:`fit_surface`: per-direction estimates, growth, shrinking."""
    tu, tv, degs, tol, fix_ends = ctx["tu"], ctx["tv"], ctx["degrees"], ctx["tol"], ctx["fix_ends"]
    qv = np.swapaxes(q, 0, 1)
    n = [_smallest_count(q, tu, degs[0], tol / 2, fix_ends), 0]
    n[1] = _smallest_count(qv, tv, degs[1], tol / 2, fix_ends)
    for rounds in range(1, max_rounds + 1):
        trial = _surface_trial(q, n, ctx)
        if trial[2] <= tol:
            n, (s, par, err) = _shrink(q, n, trial, ctx)
            return ApproximationResult(s, par, err, rounds)
        e = [
            _rows_error(q, tu, degs[0], n[0], fix_ends) if n[0] < tu.size else -1.0,
            _rows_error(qv, tv, degs[1], n[1], fix_ends) if n[1] < tv.size else -1.0,
        ]
        axis = int(np.argmax(e))
        if e[axis] < 0:
            break
        n[axis] += 1
    raise ParameterError(f"tolerance {tol} not reached in max_rounds = {max_rounds} rounds")


def approximate_surface(
    points: ArrayLike,
    degrees: tuple[int, int] = (3, 3),
    *,
    n_ctrl: tuple[int, int] | None = None,
    tolerance: float | None = None,
    parameters: Any = "chord",
    fix_ends: bool = True,
    kind: Kind = "bspline",
) -> Surface:
    """Least-squares surface over a grid: a control-net size or a tolerance (exactly one).

    Parameters
    ----------
    points : array_like, shape (n_u, n_v, dim)
    degrees : (int, int)
    n_ctrl : (int, int), optional
        :func:`least_squares_surface` with knots by eq. 9.68.
    tolerance : float, optional
        :func:`fit_surface`.
    parameters : {"chord", "centripetal", "uniform"} or (array_like, array_like)
    fix_ends : bool
    kind : {"bspline", "nurbs", "gnurbs"}
        A B-spline, or a rational surface with fitted weights (as :func:`fit_surface`).

    Returns
    -------
    Surface

    Examples
    --------
    >>> g = np.stack(np.meshgrid(np.linspace(0, 1, 6), np.linspace(0, 2, 5), indexing="ij"), -1)
    >>> approximate_surface(g, (1, 1), n_ctrl=(2, 2)).n_ctrl
    (2, 2)
    """
    check_one_of("approximate_surface", n_ctrl, tolerance)
    if tolerance is not None:
        return fit_surface(
            points,
            degrees,
            tolerance=tolerance,
            parameters=parameters,
            fix_ends=fix_ends,
            kind=kind,
        ).geometry
    return least_squares_surface(
        points, degrees, n_ctrl=n_ctrl, parameters=parameters, fix_ends=fix_ends, kind=kind
    )
