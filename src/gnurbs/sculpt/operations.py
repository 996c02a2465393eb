"""Sculpting operations of Xie & Qin (2001, Sec. 7) as functions of any curve or surface.

Each operation builds an energy, a free set and equality constraints, runs
:func:`gnurbs.optimize.optimize` and returns a
:class:`~gnurbs.sculpt.result.SculptResult` whose ``metrics`` hold the
measured quantities (each operation's docstring lists its keys):

* :func:`minimize_point_curvature` -- drive the Gaussian and/or mean curvature
  at a surface point to zero, boundary fixed, knots free (Fig. 8b);
* :func:`minimize_curvature_variation` -- minimize the variation of curvature
  with a chosen subset of control points fixed, knots free (Fig. 8c);
* :func:`move_point` -- move a point to a target with least motion of the
  control net, control points and weights free; optionally also set the
  normal and the curvature there (Fig. 11a-b), or keep the area;
* :func:`change_area` -- give the surface a new area with least motion (Fig. 11c);
* :func:`fit_samples` -- reverse engineering: fit samples of an analytic shape
  with control points, weights and knots free (Sec. 1 and 7).

Pieces the :mod:`gnurbs.energy` package does not have are written here:
:func:`curvature_constraint` (a Gaussian, mean or curve curvature value at a
parameter), :func:`point_curvature_energy`, the parameter-free misfit
:func:`sample_distance` (squared distance of each sample to its foot point on
the geometry, foot points recomputed inside the energy) and
:func:`radial_misfit`, :func:`fit_sphere` (algebraic circle / sphere fit) and
:func:`least_squares_curve` (the non-rational start).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from numpy.typing import NDArray

from .. import energy as en
from .._errors import OperationError, ParameterError, ShapeError
from .._guards import expect_type, finite_scalar, real_vector
from ..core.curve import Curve
from ..core.surface import Surface
from ..energy.staging import Term
from ..optimize import OptimizeResult, minimize
from .result import SculptResult, Step

__all__ = [
    "boundary_mask",
    "point_curvature_energy",
    "curvature_constraint",
    "sample_distance",
    "radial_misfit",
    "fit_sphere",
    "least_squares_curve",
    "net_motion",
    "curvature_jump",
    "radius_error",
    "minimize_point_curvature",
    "minimize_curvature_variation",
    "move_point",
    "change_area",
    "fit_samples",
]

_KINDS = ("gaussian", "mean", "both")


# ---------------------------------------------------------------------------
# building blocks
# ---------------------------------------------------------------------------
def boundary_mask(surface: Surface) -> NDArray[np.bool_]:
    """Control points on the border rows and columns of the net, shape ``(n_u, n_v)``.

    Parameters
    ----------
    surface : Surface

    Returns
    -------
    ndarray of bool, shape (n_u, n_v)
        True on the first and last rows and columns.
    """
    m = np.zeros(surface.n_ctrl, dtype=bool)
    m[[0, -1], :] = True
    m[:, [0, -1]] = True
    return m


def _check_kind(kind: str, allowed: tuple[str, ...]) -> None:
    if kind not in allowed:
        raise ParameterError(f"kind must be one of {allowed}: got {kind!r}")


def _hk(surface: Any, u: float, v: float) -> tuple[Any, Any]:
    uu = jnp.asarray([u], dtype=jnp.float64)
    vv = jnp.asarray([v], dtype=jnp.float64)
    return en.gaussian_curvature(surface, uu, vv)[0], en.mean_curvature(surface, uu, vv)[0]


def point_curvature_energy(u: float, v: float, *, kind: str = "gaussian") -> en.Functional:
    """``K(u, v)^2``, ``H(u, v)^2`` or their sum (Xie & Qin Fig. 8b), for a surface.

    ``K`` and ``H`` are taken about the normal ``S_u x S_v``
    (:func:`gnurbs.energy.gaussian_curvature`, :func:`~gnurbs.energy.mean_curvature`).
    Minimizing the squares drives the curvature to 0 (minimizing ``K`` itself
    has no lower bound).

    Parameters
    ----------
    u, v : float
        The surface parameter.
    kind : {"gaussian", "mean", "both"}, default "gaussian"
        ``K^2``, ``H^2`` or ``K^2 + H^2``.

    Returns
    -------
    Functional
        A scalar functional of a 3-D surface.
    """
    _check_kind(kind, _KINDS)
    at = (np.float64(u), np.float64(v))
    # structural key, (u, v) as arguments: another point reuses the compiled code (and the store)
    term = Term(
        ("point_curvature", kind, _point_curvature), _point_curvature_term(kind), at, direct=True
    )
    return en.Functional(
        lambda s: _point_curvature(s, at, kind),
        name=f"point_curvature[{kind}]",
        terms=((1.0, term),),
    )


def _point_curvature(surface: Any, at: Any, kind: str) -> Any:
    uu, vv = jnp.reshape(at[0], (1,)), jnp.reshape(at[1], (1,))
    k = en.gaussian_curvature(surface, uu, vv)[0]
    h = en.mean_curvature(surface, uu, vv)[0]
    return (0.0 if kind == "mean" else k * k) + (0.0 if kind == "gaussian" else h * h)


def _point_curvature_term(kind: str) -> Callable[[Any, Any], Any]:
    return lambda g, p: _point_curvature(g, p, kind)


def curvature_constraint(
    target: float, u: float, v: float | None = None, *, kind: str = "gaussian"
) -> en.Constraint:
    """Curvature at a parameter minus ``target``; shape ``(1,)``.

    Surfaces: ``kind="gaussian"`` (``K``) or ``"mean"`` (``H``, about
    ``S_u x S_v``) at ``(u, v)``. Curves (``v=None``): the curvature
    ``kappa(u)`` (signed in 2-D, :func:`gnurbs.energy.curves.curvature`).
    Written here because :mod:`gnurbs.energy` has point, normal and area
    constraints but none for curvature.

    Parameters
    ----------
    target : float
        The curvature value (finite).
    u : float
        Curve or surface parameter (finite).
    v : float, optional
        Second surface parameter; ``None`` for a curve.
    kind : {"gaussian", "mean"}, default "gaussian"
        Which surface curvature.

    Returns
    -------
    Constraint
        Its value has shape ``(1,)``.

    Raises
    ------
    ParameterError
        When ``target``, ``u`` or ``v`` is not a finite real number or ``kind`` unknown.
    """
    _check_kind(kind, ("gaussian", "mean"))
    value = finite_scalar(target, "target")
    u = finite_scalar(u, "u")
    v = None if v is None else finite_scalar(v, "v")

    def fn(geometry: Any) -> Any:
        if isinstance(geometry, Curve):
            from ..energy.curves import curvature

            d = geometry.derivatives(jnp.asarray([u], dtype=jnp.float64), 2)
            return curvature(d) - value
        if v is None:
            raise ParameterError("v is required for a surface curvature constraint: got None")
        k, h = _hk(geometry, u, v)
        return jnp.atleast_1d((k if kind == "gaussian" else h) - value)

    return en.Constraint(fn, name=f"curvature[{kind}]")


def _stop(geometry: Any) -> Any:
    return jax.tree_util.tree_map(jax.lax.stop_gradient, geometry)


def _curve_feet(c: Any, p: Any, n_grid: int, n_newton: int) -> Any:
    a, b = c.knots[c.degree], c.knots[c.knots.shape[0] - c.degree - 1]
    grid = a + (b - a) * jnp.linspace(0.0, 1.0, n_grid)
    d2 = jnp.sum((p[:, None, :] - c.evaluate(grid)[None]) ** 2, axis=-1)
    u0 = grid[jnp.argmin(d2, axis=1)]

    def newton(_: int, u: Any) -> Any:  # Gauss-Newton on |C(u) - p|^2, clipped to the domain
        d = c.derivatives(u, 1)
        g = jnp.sum((d[0] - p) * d[1], axis=-1)
        h = jnp.sum(d[1] * d[1], axis=-1)
        return jnp.clip(u - g / jnp.maximum(h, 1e-300), a, b)

    return jax.lax.fori_loop(0, n_newton, newton, u0)


def _surface_feet(s: Any, p: Any, n_grid: int, n_newton: int) -> tuple[Any, Any]:
    (p_u, p_v), (ku, kv) = s.degrees, s.knots
    a, b = ku[p_u], ku[ku.shape[0] - p_u - 1]
    c, d = kv[p_v], kv[kv.shape[0] - p_v - 1]
    gu = a + (b - a) * jnp.linspace(0.0, 1.0, n_grid)
    gv = c + (d - c) * jnp.linspace(0.0, 1.0, n_grid)
    uu, vv = (x.ravel() for x in jnp.meshgrid(gu, gv, indexing="ij"))
    d2 = jnp.sum((p[:, None, :] - s.evaluate(uu, vv)[None]) ** 2, axis=-1)
    i = jnp.argmin(d2, axis=1)
    u0, v0 = uu[i], vv[i]

    def newton(_: int, uv: tuple[Any, Any]) -> tuple[Any, Any]:
        u, v = uv
        dd = s.derivatives(u, v, 1)
        r, su, sv = dd[0, 0] - p, dd[1, 0], dd[0, 1]
        g1, g2 = jnp.sum(r * su, -1), jnp.sum(r * sv, -1)
        h11, h12, h22 = jnp.sum(su * su, -1), jnp.sum(su * sv, -1), jnp.sum(sv * sv, -1)
        det = jnp.maximum(h11 * h22 - h12 * h12, 1e-300)
        du = (h22 * g1 - h12 * g2) / det
        dv = (h11 * g2 - h12 * g1) / det
        return jnp.clip(u - du, a, b), jnp.clip(v - dv, c, d)

    return jax.lax.fori_loop(0, n_newton, newton, (u0, v0))


def sample_distance(samples: Any, *, n_grid: int = 200, n_newton: int = 6) -> en.Functional:
    """Parameter-free misfit ``sum_i min_u |C(u) - q_i|^2`` (surfaces: ``min_{u,v}``).

    The foot point of every sample is found inside the energy, on the current
    geometry, by the nearest of ``n_grid`` (per direction for a surface)
    parameter samples and ``n_newton`` Gauss-Newton steps clipped to the
    domain, with gradients stopped: by the envelope theorem the gradient of a
    minimum over ``u`` is the partial gradient at the minimizer, so the
    energy's gradient is exact once the foot points have converged. Its zero
    set is the geometries through every sample (for a circle sampled densely
    enough: the circle), unlike ``sum_i |C(u_i) - q_i|^2`` at fixed
    parameters, whose minimizer is the circle only if its rational
    parameterization happens to hit the ``u_i``.

    Parameters
    ----------
    samples : array_like, shape (m, dim)
    n_grid : int
        Parameter samples of the foot-point search (per direction), ``>= 2``.
    n_newton : int
        Gauss-Newton steps, ``>= 0``.

    Returns
    -------
    Functional
        A scalar functional of a curve or surface of dimension ``dim``.
    """
    q = np.asarray(samples, dtype=np.float64)
    if q.ndim != 2:
        raise ShapeError(f"samples must have shape (m, dim): got {q.shape}")
    if n_grid < 2 or n_newton < 0:
        raise ParameterError(
            f"n_grid must be >= 2 and n_newton >= 0: got n_grid={n_grid}, n_newton={n_newton}"
        )

    def fn(geometry: Any) -> Any:
        p = jnp.asarray(q)
        g0 = _stop(geometry)
        if isinstance(geometry, Curve):
            u = jax.lax.stop_gradient(_curve_feet(g0, p, n_grid, n_newton))
            pts = geometry.evaluate(u)
        else:
            u, v = _surface_feet(g0, p, n_grid, n_newton)
            pts = geometry.evaluate(jax.lax.stop_gradient(u), jax.lax.stop_gradient(v))
        return jnp.sum((pts - p) ** 2)

    return en.Functional(fn, name="sample_distance")


def radial_misfit(center: Any, radius: float, *, n: int = 100) -> en.Functional:
    """``mean (|X - c|^2 - r^2)^2`` over ``n`` (per direction) uniform parameters.

    Zero exactly when the whole geometry lies on the circle / sphere of centre
    ``c`` and radius ``r`` (known, e.g. from :func:`fit_sphere`).

    Parameters
    ----------
    center : array_like, shape (dim,)
    radius : float
    n : int, default 100
        Uniform parameters (per direction on a surface).

    Returns
    -------
    Functional
        A scalar functional of a curve or surface.
    """
    c0 = np.asarray(center, dtype=np.float64)
    r2 = float(radius) ** 2

    def fn(geometry: Any) -> Any:
        t = jnp.linspace(0.0, 1.0, n)
        if isinstance(geometry, Curve):
            (a, b) = geometry.domain
            x = geometry.evaluate(a + (b - a) * t)
        else:
            (a, b), (c, d) = geometry.domain
            uu, vv = (y.ravel() for y in jnp.meshgrid(a + (b - a) * t, c + (d - c) * t))
            x = geometry.evaluate(uu, vv)
        return jnp.mean((jnp.sum((x - c0) ** 2, axis=-1) - r2) ** 2)

    return en.Functional(fn, name="radial_misfit")


def fit_sphere(samples: Any) -> tuple[NDArray[np.float64], float]:
    """Algebraic (Kasa) circle / sphere fit: ``|x|^2 = 2 c . x + (r^2 - |c|^2)`` by least squares.

    Returns ``(center, radius)``; exact for exact samples.

    Parameters
    ----------
    samples : array_like, shape (m, dim)
        ``m > dim`` points.

    Returns
    -------
    center : ndarray, shape (dim,)
    radius : float
    """
    q = np.asarray(samples, dtype=np.float64)
    if q.ndim != 2 or q.shape[0] < q.shape[1] + 1:
        raise ShapeError(f"samples must have shape (m, dim) with m > dim: got {q.shape}")
    a = np.c_[2 * q, np.ones(len(q))]
    sol, *_ = np.linalg.lstsq(a, np.sum(q * q, axis=1), rcond=None)
    c = sol[:-1]
    return c, float(np.sqrt(sol[-1] + c @ c))


def least_squares_curve(samples: Any, *, degree: int, n_ctrl: int) -> Curve:
    """Non-rational clamped uniform B-spline fit at chord-length parameters (least squares).

    :func:`gnurbs.toolkit.least_squares_curve` with uniform knots and free ends.

    Parameters
    ----------
    samples : array_like, shape (m, dim)
    degree : int
    n_ctrl : int
        ``degree + 1 <= n_ctrl <= m``.

    Returns
    -------
    Curve
        Non-rational, ``n_ctrl`` control points.
    """
    from ..core.knots import clamped_uniform
    from ..toolkit import least_squares_curve as fit

    q = np.asarray(samples, dtype=np.float64)
    if q.ndim != 2 or n_ctrl < degree + 1 or q.shape[0] < n_ctrl:
        raise ShapeError(
            f"need samples of shape (m, dim) with m >= n_ctrl >= degree + 1: got {q.shape}, "
            f"n_ctrl={n_ctrl}, degree={degree}"
        )
    knots = clamped_uniform(n_ctrl, degree)
    return fit(q, degree, knots=knots, parameters="chord", fix_ends=False)


def net_motion(start: Any, result: Any) -> dict[str, float]:
    """``{"max_motion", "rms_motion"}``: control point displacement (max and RMS norm).

    Parameters
    ----------
    start, result : Curve or Surface
        Geometries with the same control net shape.

    Returns
    -------
    dict of str to float
    """
    d = np.asarray(result.control_points) - np.asarray(start.control_points)
    n = np.linalg.norm(d.reshape(-1, d.shape[-1]), axis=1)
    return {"max_motion": float(n.max()), "rms_motion": float(np.sqrt(np.mean(n**2)))}


def _knot_metrics(start: Any, result: Any) -> dict[str, float]:
    out: dict[str, float] = {}
    if isinstance(start, Curve):
        pairs = [("", start.degree, start.knots, result.knots)]
    else:
        pairs = [
            (n, p, k0, k1)
            for n, p, k0, k1 in zip("uv", start.degrees, start.knots, result.knots, strict=True)
        ]
    for name, p, k0, k1 in pairs:
        for i in range(p + 1, len(k0) - p - 1):
            out[f"knot_{name}{i}_start"] = float(k0[i])
            out[f"knot_{name}{i}_result"] = float(k1[i])
        gaps = np.diff(np.asarray(k1)[p : len(k1) - p])
        out[f"min_knot_gap_{name}" if name else "min_knot_gap"] = float(gaps.min())
    return out


def _weight_metrics(g: Any) -> dict[str, float]:
    if g.weights is None:
        return {"weight_min": 1.0, "weight_max": 1.0}
    w = np.asarray(g.weights)
    return {"weight_min": float(w.min()), "weight_max": float(w.max())}


def _free(
    geometry: Any, fixed: Any, *, weights: bool, knots: bool
) -> tuple[dict[str, Any], NDArray[np.bool_]]:
    grid = (geometry.n_ctrl,) if isinstance(geometry, Curve) else tuple(geometry.n_ctrl)
    fx = np.zeros(grid, dtype=bool) if fixed is None else np.asarray(fixed, dtype=bool)
    if fx.shape != grid:
        raise ShapeError(f"fixed must be a boolean mask of shape {grid}: got {fx.shape}")
    free: dict[str, Any] = {"control_points": ~fx}
    if weights:
        free["weights"] = ~fx
    if knots:
        free["knots"] = True
    return free, fx


def _optimize(
    energy: Callable[[Any], Any], start: Any, free: dict[str, Any], opts: dict[str, Any]
) -> OptimizeResult:
    return minimize(energy, start, free=free, **opts)


def _opts(
    method: str,
    max_iterations: int,
    callback: Any,
    constraints: Any = (),
    *,
    gtol: float | None = None,
    monitor: Any = None,
    stop: Any = None,
) -> dict[str, Any]:
    out: dict[str, Any] = {
        "method": method,
        "max_iterations": max_iterations,
        "callback": callback,
        "constraints": tuple(constraints),
    }
    if monitor is not None:
        out["monitor"] = monitor
    if stop is not None:
        out["stop"] = stop
    if gtol is not None:
        out["gtol"] = gtol
    return out


def _need_surface(geometry: Any, what: str) -> None:
    if not isinstance(geometry, Surface):
        raise OperationError(f"{what} needs a Surface: got {type(geometry).__name__}")


def _fair(
    surface: Surface,
    fixed: Any,
    make_energy: Callable[[], Callable[[Any], Any]],
    *,
    knots: bool,
    weights: bool,
    opts: dict[str, Any],
    metrics: Callable[[Any, dict[str, float]], dict[str, float]],
    name: str,
    doing: str,
) -> SculptResult:
    """Minimize ``make_energy()`` with the net outside ``fixed`` (default: the boundary) free.

    The shared part of :func:`minimize_point_curvature` and
    :func:`minimize_curvature_variation`. The energy is built after the free
    set is checked (the order in which bad arguments are reported).
    ``metrics(result_geometry, common)`` gives the result's metrics from the
    common ones: ``energy_start``, ``energy_result``, :func:`net_motion` and
    the knot metrics. The description says what the run did (``doing``) and
    what was free and fixed.
    """
    fixed = boundary_mask(surface) if fixed is None else fixed
    free, fx = _free(surface, fixed, weights=weights, knots=knots)
    energy = make_energy()
    res = _optimize(energy, surface, free, opts)
    g = res.geometry
    m = {"energy_start": float(energy(surface)), "energy_result": float(res.energy)}
    m |= net_motion(surface, g) | _knot_metrics(surface, g)
    free_what = "control points" + (", weights" if weights else "") + (", knots" if knots else "")
    return SculptResult(
        name=name,
        description=f"{doing}; {free_what} free, {int(fx.sum())} control points fixed",
        start=surface,
        geometry=g,
        steps=[Step(name=free_what, result=res)],
        metrics=metrics(g, m),
        fixed=fx,
    )


def _least_motion_start(
    geometry: Any,
    fixed: Any,
    *,
    weights: bool,
    knots: bool,
    stiffness: float,
    weight_stiffness: float,
) -> tuple[Any, dict[str, Any], NDArray[np.bool_], en.Functional]:
    """``(start, free, fixed mask, least motion energy)`` of a least-motion operation.

    A B-spline whose weights are freed starts as the NURBS with unit weights
    (least motion needs the start's weights).
    """
    free, fx = _free(geometry, fixed, weights=weights, knots=knots)
    start = geometry
    if weights and geometry.weights is None:
        from ..optimize.freedom import Freedom

        start = Freedom(geometry, free).geometry
    lm = en.least_motion(start, control_points=stiffness, weights=weight_stiffness, knots=0.0)
    return start, free, fx, lm


def _least_motion_result(
    name: str,
    doing: str,
    start: Any,
    res: OptimizeResult,
    fx: NDArray[np.bool_],
    *,
    weights: bool,
    metrics: dict[str, float],
    verdict: str = "",
) -> SculptResult:
    """The :class:`SculptResult` of a least-motion operation that did ``doing``.

    ``metrics`` gets the weight range and :func:`net_motion` appended.
    """
    g = res.geometry
    metrics |= _weight_metrics(g) | net_motion(start, g)
    return SculptResult(
        name=name,
        description=(
            f"{doing} with least motion; control points"
            f"{' and weights' if weights else ''} free, {int(fx.sum())} fixed"
        ),
        start=start,
        geometry=g,
        steps=[Step(name="least motion", result=res)],
        metrics=metrics,
        verdict=verdict,
        fixed=fx,
        color="weights",
    )


# ---------------------------------------------------------------------------
# operations
# ---------------------------------------------------------------------------
def minimize_point_curvature(
    surface: Surface,
    u: float,
    v: float,
    *,
    kind: str = "gaussian",
    fixed: Any = None,
    knots: bool = True,
    weights: bool = False,
    method: str = "cg",
    max_iterations: int = 200,
    callback: Callable[[Any], None] | None = None,
    name: str = "curvature_point",
) -> SculptResult:
    """Minimize the Gaussian and/or mean curvature at ``(u, v)`` (Xie & Qin Fig. 8b).

    Energy :func:`point_curvature_energy`; the control points outside
    ``fixed`` (default: the boundary, :func:`boundary_mask`) are free, with
    the interior knots (``knots``) and the weights (``weights``).

    Metrics: ``K_start``, ``K_result``, ``H_start``, ``H_result`` (at
    ``(u, v)``), ``energy_start``, ``energy_result``, ``max_motion``,
    ``rms_motion`` (:func:`net_motion`), ``knot_<u|v><i>_start`` /
    ``knot_<u|v><i>_result`` (interior knots), ``min_knot_gap_<u|v>``.

    The energy has a whole manifold of minimizers (every surface flat enough at
    one point), so the result is the one the descent path reaches first, not a
    unique shape; the metrics report how far the net moved.

    Parameters
    ----------
    surface : Surface
        A 3-D surface.
    u, v : float
        The point's parameters.
    kind : {"gaussian", "mean", "both"}, default "gaussian"
        See :func:`point_curvature_energy`.
    fixed : array_like of bool, shape (n_u, n_v), optional
        Control points held (default the boundary).
    knots, weights : bool
        Free the interior knots / the weights.
    method : {"cg", "lbfgs"}, default "cg"
        The :func:`gnurbs.optimize.minimize` method.
    max_iterations : int
        Iterations of the optimizer (``<= MAX_ITERATIONS``).
    callback : callable, optional
        Called with each iterate.
    name : str
        The result's name.

    Returns
    -------
    SculptResult
        The start, the result geometry, the optimizer's step and the metrics above.
    """
    _need_surface(surface, "minimize_point_curvature")

    def metrics(g: Any, common: dict[str, float]) -> dict[str, float]:
        k0, h0 = (float(x) for x in _hk(surface, u, v))
        k1, h1 = (float(x) for x in _hk(g, u, v))
        return {"K_start": k0, "K_result": k1, "H_start": h0, "H_result": h1} | common

    return _fair(
        surface,
        fixed,
        lambda: point_curvature_energy(u, v, kind=kind),
        knots=knots,
        weights=weights,
        opts=_opts(method, max_iterations, callback, gtol=1e-14),
        metrics=metrics,
        name=name,
        doing=f"minimize {kind} curvature squared at (u, v) = ({u:g}, {v:g})",
    )


def minimize_curvature_variation(
    surface: Surface,
    *,
    fixed: Any = None,
    knots: bool = True,
    weights: bool = False,
    measure: str = "parameter",
    n_gauss: int = 6,
    method: str = "cg",
    max_iterations: int = 200,
    callback: Callable[[Any], None] | None = None,
    name: str = "curvature_variation",
) -> SculptResult:
    """Minimize the variation of curvature with ``fixed`` control points held (Fig. 8c).

    Energy ``gnurbs.energy.curvature_variation`` (``measure``, ``n_gauss``);
    free: the control points outside ``fixed`` (default the boundary), the
    interior knots (``knots``) and the weights (``weights``).

    Metrics: ``energy_start``, ``energy_result``, ``max_motion``,
    ``rms_motion``, the interior knots ``knot_<u|v><i>_start`` /
    ``knot_<u|v><i>_result``, ``min_knot_gap_<u|v>`` and
    ``max_curvature_jump`` (largest jump of ``K`` or ``H`` across an interior
    knot line of the result, by one-sided evaluation at ``knot -/+ 1e-9``):
    the energy is a sum of span integrals, so it does not see such jumps,
    which appear when knots collide and the continuity drops below C2.

    Parameters
    ----------
    surface : Surface
    fixed : array_like of bool, shape (n_u, n_v), optional
        Control points held (default the boundary).
    knots, weights : bool
        Free the interior knots / the weights.
    measure : {"parameter", "area"}, default "parameter"
    n_gauss : int, default 6
        Gauss nodes per span and direction.
    method : {"cg", "lbfgs"}, default "cg"
        The :func:`gnurbs.optimize.minimize` method.
    max_iterations : int
        Iterations of the optimizer (``<= MAX_ITERATIONS``).
    callback : callable, optional
        Called with each iterate.
    name : str
        The result's name.

    Returns
    -------
    SculptResult
        The start, the result geometry, the optimizer's step and the metrics above.
    """
    _need_surface(surface, "minimize_curvature_variation")
    return _fair(
        surface,
        fixed,
        lambda: en.curvature_variation.using(measure=measure, n_gauss=n_gauss),
        knots=knots,
        weights=weights,
        opts=_opts(method, max_iterations, callback),
        metrics=lambda g, common: common | {"max_curvature_jump": curvature_jump(g)},
        name=name,
        doing=f"minimize curvature variation ({measure} measure)",
    )


def curvature_jump(surface: Surface, *, n: int = 21, eps: float = 1e-9) -> float:
    """Largest jump of ``K`` or ``H`` across the interior knot lines (``n`` points per line).

    Parameters
    ----------
    surface : Surface
        A 3-D surface.
    n : int, default 21
        Points per knot line.
    eps : float, default 1e-9
        One-sided offset from the knot.

    Returns
    -------
    float
        0 for a surface without interior knots.
    """
    best = 0.0
    (a, b), (c, d) = surface.domain
    for axis, (p, k) in enumerate(zip(surface.degrees, surface.knots, strict=True)):
        interior = np.unique(np.asarray(k)[p + 1 : len(k) - p - 1])
        other = np.linspace(c, d, n) if axis == 0 else np.linspace(a, b, n)
        for t in interior:
            side = [np.full(n, t - eps), np.full(n, t + eps)]
            vals = []
            for s in side:
                uu, vv = (s, other) if axis == 0 else (other, s)
                vals.append(
                    np.c_[surface.gaussian_curvature(uu, vv), surface.mean_curvature(uu, vv)]
                )
            best = max(best, float(np.max(np.abs(vals[1] - vals[0]))))
    return best


def move_point(
    geometry: Any,
    u: float,
    v: float | None,
    target: Any,
    *,
    normal: Any = None,
    curvature: tuple[str, float] | None = None,
    keep_area: bool = False,
    fixed: Any = None,
    weights: bool = True,
    knots: bool = False,
    stiffness: float = 1.0,
    weight_stiffness: float = 1.0,
    method: str = "cg",
    max_iterations: int = 500,
    callback: Callable[[Any], None] | None = None,
    monitor: Callable[[Any], None] | None = None,
    stop: Callable[[], bool] | None = None,
    name: str = "move_point",
) -> SculptResult:
    """Move the point at ``u`` (curve) or ``(u, v)`` (surface) to ``target`` with least motion.

    Xie & Qin Fig. 11a-b: minimize :func:`gnurbs.energy.least_motion`
    (``stiffness`` on control points, ``weight_stiffness`` on weights) subject
    to :func:`gnurbs.energy.point_constraint`; optionally also
    :func:`gnurbs.energy.normal_constraint` (``normal``, surfaces),
    :func:`curvature_constraint` (``curvature=("gaussian" | "mean", value)``)
    and an area constraint at the start's area (``keep_area``, Fig. 11c's
    area-preserving change). Control points outside ``fixed`` (default none)
    and, with ``weights``, their weights are free. ``monitor`` and ``stop`` go
    to :func:`gnurbs.optimize.optimize` (per-step progress, cancellation;
    :mod:`gnurbs.sculpt.live` uses them).

    Metrics: ``landing_error`` (max norm of ``S(u, v) - target`` by host
    evaluation), ``normal_error`` / ``curvature_result`` (when set),
    ``area_start`` / ``area_result`` (with ``keep_area``),
    ``constraint_violation``, ``weight_min``, ``weight_max``, ``max_motion``,
    ``rms_motion``.

    Parameters
    ----------
    geometry : Curve or Surface
    u : float
    v : float or None
        ``None`` for a curve; required for a surface.
    target : array_like, shape (dim,)
        Where the point goes (finite).
    normal : array_like, shape (3,), optional
        The normal to set at the point (surfaces).
    curvature : (str, float), optional
        ``("gaussian" | "mean", value)`` to set at the point.
    keep_area : bool, default False
        Hold the start's area (arc length of a curve).
    fixed : array_like of bool, optional
        Control points held, shape ``(n_ctrl,)`` or ``(n_u, n_v)`` (default none).
    weights, knots : bool
        Free the weights / the interior knots.
    stiffness, weight_stiffness : float
        Least-motion stiffness of control points and weights.
    method : {"cg", "lbfgs"}, default "cg"
        The :func:`gnurbs.optimize.minimize` method.
    max_iterations : int
        Iterations of the optimizer (``<= MAX_ITERATIONS``).
    callback : callable, optional
        Called with each iterate.
    monitor : callable, optional
        Per-step progress (:func:`gnurbs.optimize.minimize`).
    stop : callable, optional
        Returns True to cancel.
    name : str
        The result's name.

    Returns
    -------
    SculptResult
        The start, the result geometry, the optimizer's step and the metrics above.

    Raises
    ------
    ArgumentTypeError
        When ``geometry`` is not a Curve or Surface.
    ShapeError
        When ``target`` does not have shape ``(dim,)``.
    """
    expect_type(geometry, "geometry", Curve | Surface, "a gnurbs.Curve or gnurbs.Surface")
    is_curve = isinstance(geometry, Curve)
    if not is_curve and v is None:
        raise ParameterError("v is required for a surface: got None")
    tgt = real_vector(target, "target", geometry.dim)
    start, free, fx, lm = _least_motion_start(
        geometry,
        fixed,
        weights=weights,
        knots=knots,
        stiffness=stiffness,
        weight_stiffness=weight_stiffness,
    )
    cons, area0 = _move_constraints(start, u, v, tgt, normal, curvature, keep_area)
    opts = _opts(method, max_iterations, callback, cons, monitor=monitor, stop=stop)
    res = _optimize(lm, start, free, opts)
    g = res.geometry
    m = _move_metrics(
        g, u, None if is_curve else v, tgt, normal=normal, curvature=curvature, area0=area0
    )
    m["constraint_violation"] = res.report.constraint_violation
    what = ["point"] + (["normal"] if normal is not None else [])
    what += [f"{curvature[0]} curvature"] if curvature is not None else []
    what += ["area"] if keep_area else []
    doing = f"set {', '.join(what)} at {(u,) if is_curve else (u, v)}"
    return _least_motion_result(name, doing, start, res, fx, weights=weights, metrics=m)


def _move_constraints(
    start: Any,
    u: float,
    v: float | None,
    tgt: Any,
    normal: Any,
    curvature: tuple[str, float] | None,
    keep_area: bool,
) -> tuple[list[Any], float | None]:
    """:func:`move_point`'s constraints and the start's area (``None`` unless ``keep_area``)."""
    cons: list[Any] = [en.point_constraint(tgt, u, v)]
    if normal is not None:
        _need_surface(start, "a normal constraint")
        assert v is not None
        cons.append(en.normal_constraint(normal, u, v))
    if curvature is not None:
        cons.append(curvature_constraint(curvature[1], u, v, kind=curvature[0]))
    area0 = None
    if keep_area:
        area0 = float(en.area_constraint(0.0, n_gauss=10)(start)[0])
        cons.append(en.area_constraint(area0, n_gauss=10))
    return cons, area0


def _move_metrics(
    g: Any,
    u: float,
    v: float | None,
    tgt: Any,
    *,
    normal: Any,
    curvature: tuple[str, float] | None,
    area0: float | None,
) -> dict[str, float]:
    """:func:`move_point`'s landing, normal, curvature and area metrics (host evaluation)."""
    pt = g.evaluate([u]) if v is None else g.evaluate([u], [v])
    m = {"landing_error": float(np.max(np.abs(np.asarray(pt)[0] - tgt)))}
    if normal is not None:
        nt = np.asarray(normal, dtype=np.float64)
        nn = np.asarray(g.normal([u], [v]))[0]
        m["normal_error"] = float(np.max(np.abs(nn - nt / np.linalg.norm(nt))))
    if curvature is not None:
        assert v is not None
        k1, h1 = (float(x) for x in _hk(g, u, v))
        m["curvature_result"] = k1 if curvature[0] == "gaussian" else h1
        m["curvature_target"] = float(curvature[1])
    if area0 is not None:
        m["area_start"] = area0
        m["area_result"] = float(en.area_constraint(0.0, n_gauss=10)(g)[0])
    return m


def change_area(
    geometry: Any,
    value: float,
    *,
    fixed: Any = None,
    weights: bool = True,
    n_gauss: int = 10,
    stiffness: float = 1.0,
    weight_stiffness: float = 1.0,
    method: str = "cg",
    max_iterations: int = 500,
    callback: Callable[[Any], None] | None = None,
    name: str = "area",
) -> SculptResult:
    """Give a surface the area ``value`` (a curve: the arc length) with least motion (Fig. 11c).

    Minimize :func:`gnurbs.energy.least_motion` subject to
    :func:`gnurbs.energy.area_constraint` (``n_gauss`` Gauss points per span
    and direction); control points outside ``fixed`` (default: the boundary
    for a surface, the end points for a curve) and, with ``weights``, their
    weights are free.

    Metrics: ``area_start``, ``area_target``, ``area_result`` (by the
    constraint's quadrature), ``constraint_violation``, ``weight_min``,
    ``weight_max``, ``max_motion``, ``rms_motion``.

    Parameters
    ----------
    geometry : Curve or Surface
    value : float
        The target area (arc length), ``> 0``.
    fixed : array_like of bool, optional
        Control points held (default: boundary / end points).
    weights : bool, default True
        Free the weights.
    n_gauss : int, default 10
        Gauss nodes of the area constraint.
    stiffness, weight_stiffness : float
        Least-motion stiffness of control points and weights.
    method : {"cg", "lbfgs"}, default "cg"
        The :func:`gnurbs.optimize.minimize` method.
    max_iterations : int
        Iterations of the optimizer (``<= MAX_ITERATIONS``).
    callback : callable, optional
        Called with each iterate.
    name : str
        The result's name.

    Returns
    -------
    SculptResult
        The start, the result geometry, the optimizer's step and the metrics above.
    """
    if not value > 0:
        raise ParameterError(f"value must be a positive area: got {value!r}")
    if fixed is None:
        if isinstance(geometry, Curve):
            fixed = np.zeros(geometry.n_ctrl, dtype=bool)
            fixed[[0, -1]] = True
        else:
            fixed = boundary_mask(geometry)
    start, free, fx, lm = _least_motion_start(
        geometry,
        fixed,
        weights=weights,
        knots=False,
        stiffness=stiffness,
        weight_stiffness=weight_stiffness,
    )
    area = en.area_constraint(0.0, n_gauss=n_gauss)
    cons = [en.area_constraint(float(value), n_gauss=n_gauss)]
    res = _optimize(lm, start, free, _opts(method, max_iterations, callback, cons))
    m = {
        "area_start": float(area(start)[0]),
        "area_target": float(value),
        "area_result": float(area(res.geometry)[0]),
        "constraint_violation": res.report.constraint_violation,
    }
    doing = f"change the area to {value:g}"
    verdict = _area_verdict(m)
    return _least_motion_result(
        name, doing, start, res, fx, weights=weights, metrics=m, verdict=verdict
    )


def _area_verdict(m: dict[str, float]) -> str:
    """Say when the target area was not reached (e.g. below the fixed boundary's minimal area)."""
    if m["constraint_violation"] <= 1e-8 * max(1.0, m["area_target"]):
        return ""
    return (
        f"the target area {m['area_target']:.6g} was NOT reached: the result has "
        f"{m['area_result']:.6g} (violation {m['constraint_violation']:.3g}); with the fixed "
        "control points held, areas below the minimal surface they span (or beyond what the "
        "free ones can reach) are infeasible"
    )


def fit_samples(
    start: Any,
    samples: Any,
    *,
    misfit: Callable[[Any], Any] | None = None,
    knots: bool = True,
    weights: bool = True,
    method: str = "cg",
    max_iterations: int = 1000,
    gtol: float = 1e-14,
    callback: Callable[[Any], None] | None = None,
    sphere: tuple[Any, float] | None = None,
    name: str = "fit_samples",
) -> SculptResult:
    """Reverse engineering: fit ``samples`` with control points, weights and knots free.

    The energy is ``misfit`` (default :func:`sample_distance` of the
    samples, parameter free). All control points are free, the weights with
    ``weights`` (a B-spline start becomes a NURBS with unit weights) and the
    interior knots with ``knots``. ``ftol`` is 0 so the run stops on the
    gradient (``gtol``), a stalled line search or ``max_iterations``; the
    energy of an exact fit goes to 0, below any relative tolerance.

    Metrics: ``misfit_start``, ``misfit_result``, ``weight_min``,
    ``weight_max``, ``min_knot_gap``(``_u``/``_v``), and with
    ``sphere=(center, radius)`` (the analytic shape):
    ``radius_error_start`` / ``radius_error_result``, the max of
    ``| |X - c| - r |`` over 2001 (curve) or 101 x 101 (surface) uniform
    parameters.

    Parameters
    ----------
    start : Curve or Surface
        The starting geometry.
    samples : array_like, shape (m, dim)
    misfit : Functional, optional
        The energy (default :func:`sample_distance` of ``samples``).
    knots, weights : bool
        Free the interior knots / the weights.
    method : {"cg", "lbfgs"}, default "cg"
        The :func:`gnurbs.optimize.minimize` method.
    max_iterations : int
        Iterations of the optimizer (``<= MAX_ITERATIONS``).
    callback : callable, optional
        Called with each iterate.
    gtol : float, default 1e-14
        Gradient tolerance.
    sphere : (array_like, float), optional
        ``(center, radius)`` of the analytic shape, for the radius metrics.
    name : str
        The result's name.

    Returns
    -------
    SculptResult
        The start, the result geometry, the optimizer's step and the metrics above.
    """
    e = sample_distance(samples) if misfit is None else misfit
    free: dict[str, Any] = {"control_points": True}
    if weights:
        free["weights"] = True
    if knots:
        free["knots"] = True
    res = minimize(
        e,
        start,
        free=free,
        method=method,
        max_iterations=max_iterations,
        gtol=gtol,
        ftol=0.0,
        callback=callback,
    )
    g = res.geometry
    m = {"misfit_start": float(e(start)), "misfit_result": float(res.energy)}
    m |= _weight_metrics(g)
    m |= {k: x for k, x in _knot_metrics(start, g).items() if k.startswith("min_knot_gap")}
    if sphere is not None:
        m["radius_error_start"] = radius_error(start, *sphere)
        m["radius_error_result"] = radius_error(g, *sphere)
    free_what = ", ".join(k.replace("_", " ") for k in free)
    return SculptResult(
        name=name,
        description=f"fit {len(np.asarray(samples))} samples; {free_what} free",
        start=start,
        geometry=g,
        steps=[Step(name=free_what, result=res)],
        metrics=m,
        color="weights",
    )


def radius_error(geometry: Any, center: Any, radius: float) -> float:
    """``max | |X(t) - c| - r |`` over 2001 (curve) or 101 x 101 (surface) uniform parameters.

    Parameters
    ----------
    geometry : Curve or Surface
    center : array_like, shape (dim,)
    radius : float

    Returns
    -------
    float
    """
    c0 = np.asarray(center, dtype=np.float64)
    if isinstance(geometry, Curve):
        a, b = geometry.domain
        x = np.asarray(geometry.evaluate(np.linspace(a, b, 2001)))
    else:
        (a, b), (c, d) = geometry.domain
        x = np.asarray(geometry.evaluate_grid(np.linspace(a, b, 101), np.linspace(c, d, 101)))
    return float(np.max(np.abs(np.linalg.norm(x - c0, axis=-1) - radius)))
