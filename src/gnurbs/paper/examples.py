"""Built-in examples of the sculpting operations of Xie & Qin (2001, Sec. 7, Figs. 8 and 11).

One ``run_<name>(*, method="cg", max_iterations=..., callback=None)`` per
example returns a :class:`~gnurbs.sculpt.result.SculptResult`; ``callback``
goes to :func:`gnurbs.optimize.optimize` (called with the geometry after
every accepted step). :data:`EXAMPLES` maps each name to its function. The
metrics are those of the operation in :mod:`gnurbs.sculpt.operations`, plus
the keys listed in each function's docstring. Each run function is made by
:func:`gnurbs.paper.catalog.surface_example` (or
:func:`~gnurbs.paper.catalog.example`) from its body, a private function of
the options.

The surface examples also take ``geometry=`` (``gnurbs sculpt NAME --input
FILE``): the same operation on a user's 3-D surface, with its boundary
control points fixed and the point (curvature, move, normal) at the middle
of its parameter domain; the curvature-variation repeat then starts from the
same net with uniformly spread interior knots.

Geometries:

* :func:`bump_surface` -- the bicubic 3 x 3-patch surface of Fig. 8 (6 x 6
  control points, end knots of multiplicity 4, the paper's start knots of Fig.
  8g on ``[0, 3]``) with a bump in the middle;
* :func:`weighted_surface` -- a bicubic 4 x 4-patch surface (7 x 7 control
  points) with a non-uniform weight map, for Fig. 11;
* :func:`arc_samples` -- 50 samples on a 120-degree arc of a circle.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import energy as en
from .._errors import OperationError
from ..core.curve import Curve
from ..core.surface import Surface
from ..sculpt import operations as ops
from ..sculpt.result import SculptResult
from .catalog import RunOptions, example, surface_example

__all__ = [
    "EXAMPLES",
    "bump_surface",
    "weighted_surface",
    "arc_samples",
    "CIRCLE_CENTER",
    "CIRCLE_RADIUS",
    "run_curvature_point",
    "run_mean_curvature_point",
    "run_curvature_variation",
    "run_move_point",
    "run_set_normal",
    "run_set_curvature",
    "run_area",
    "run_area_preserving",
    "run_circle",
]

#: Fig. 8g: the paper's start knots (interior) of the 3 x 3-patch surface.
FIG8_KNOTS_U = (0, 0, 0, 0, 1.4356, 1.7723, 3, 3, 3, 3)
FIG8_KNOTS_V = (0, 0, 0, 0, 1.2435, 1.3637, 3, 3, 3, 3)
#: The point of Fig. 8b (near the top of the bump).
FIG8_POINT = (1.5, 1.5)
#: The point of Fig. 11 (the middle of the domain).
FIG11_POINT = (0.5, 0.5)

CIRCLE_CENTER = (0.5, -0.25)
CIRCLE_RADIUS = 2.0


def bump_surface(*, knots: tuple[Any, Any] = (FIG8_KNOTS_U, FIG8_KNOTS_V)) -> Surface:
    """Fig. 8a: bicubic, 6 x 6 control points on a 0.6-spaced grid, height 0 / 0.6 / 1.5.

    The boundary ring is flat (z = 0), the next ring at 0.6 and the middle
    2 x 2 at 1.5; the knots default to the paper's start knots (Fig. 8g).

    Parameters
    ----------
    knots : (array_like, array_like)
        Knot vectors in u and v.

    Returns
    -------
    Surface
    """
    i, j = np.meshgrid(np.arange(6), np.arange(6), indexing="ij")
    z = np.zeros((6, 6))
    z[1:5, 1:5] = 0.6
    z[2:4, 2:4] = 1.5
    cp = np.stack([0.6 * i, 0.6 * j, z], axis=-1).astype(np.float64)
    return Surface((3, 3), knots, cp)


def _fig8c_fixed() -> NDArray[np.bool_]:
    """Boundary plus the four interior control points of the row next to the top (j = 4)."""
    m = np.zeros((6, 6), dtype=bool)
    m[[0, -1], :] = True
    m[:, [0, -1]] = True
    m[1:5, 4] = True
    return m


def weighted_surface() -> Surface:
    """Fig. 11a: bicubic, 7 x 7 control points over ``[0, 3]^2``, a low dome, varying weights.

    Heights ``0.8 sin(pi x / 3) sin(pi y / 3)`` at the control points, weights
    ``1 + 0.6 cos(x) sin(y)`` (between 0.4 and 1.6), uniform clamped knots on
    ``[0, 1]``.

    Returns
    -------
    Surface
    """
    t = np.linspace(0.0, 3.0, 7)
    x, y = np.meshgrid(t, t, indexing="ij")
    z = 0.8 * np.sin(np.pi * x / 3) * np.sin(np.pi * y / 3)
    w = 1.0 + 0.6 * np.cos(x) * np.sin(y)
    k = (0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1)
    return Surface((3, 3), (k, k), np.stack([x, y, z], axis=-1), w)


def arc_samples(
    n: int = 50, *, sweep_degrees: float = 120.0
) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """``n`` samples at uniform angles on an arc of the circle ``CIRCLE_CENTER``, ``CIRCLE_RADIUS``.

    Returns ``(samples (n, 2), center, radius)``; the arc starts at angle 20 degrees.

    Parameters
    ----------
    n : int
        Number of samples.
    sweep_degrees : float
        Angle of the arc.

    Returns
    -------
    u : ndarray, shape (n,)
    points : ndarray, shape (n, 2)
    radius : float
    """
    th = np.radians(20.0 + sweep_degrees * np.arange(n) / (n - 1))
    c = np.asarray(CIRCLE_CENTER, dtype=np.float64)
    return c + CIRCLE_RADIUS * np.c_[np.cos(th), np.sin(th)], c, CIRCLE_RADIUS


# ---------------------------------------------------------------------------
# Fig. 8
# ---------------------------------------------------------------------------
def _middle(surface: Surface) -> tuple[float, float]:
    """The middle of the parameter domain (the point used for a user's surface)."""
    (u0, u1), (v0, v1) = surface.domain
    return 0.5 * (u0 + u1), 0.5 * (v0 + v1)


def _user_surface(geometry: Any) -> Surface:
    if not isinstance(geometry, Surface) or geometry.dim != 3:
        raise OperationError(
            f"geometry must be a 3-D Surface: got {type(geometry).__name__}"
            + (f" of dim {geometry.dim}" if isinstance(geometry, Surface) else "")
        )
    return geometry


def _start(
    o: RunOptions, own: Callable[[], Surface], point: tuple[float, float]
) -> tuple[Surface, tuple[float, float]]:
    """The example's ``own()`` surface and ``point``, or the user's and its domain's middle."""
    if o.geometry is None:
        return own(), point
    s = _user_surface(o.geometry)
    return s, _middle(s)


def _with(r: SculptResult, verdict: str, **extra: float) -> SculptResult:
    from dataclasses import replace

    return replace(r, verdict=verdict, metrics=r.metrics | extra)


def _point_curvature(o: RunOptions, kind: str) -> SculptResult:
    s, (u, v) = _start(o, bump_surface, FIG8_POINT)
    r = ops.minimize_point_curvature(
        s,
        u,
        v,
        kind=kind,
        knots=True,
        method=o.method,
        max_iterations=o.max_iterations,
        callback=o.callback,
        name=o.name,
    )
    m = r.metrics
    q, w = ("K", "H") if kind == "gaussian" else ("H", "K")
    verdict = (
        f"{q} at (u, v) = ({u:g}, {v:g}) went from {m[q + '_start']:.4g} to {m[q + '_result']:.3g} "
        f"(the other curvature: {w} {m[w + '_start']:.4g} -> {m[w + '_result']:.4g}); "
        "the net moved by at most "
        f"{m['max_motion']:.3g}. Driving one point's curvature to 0 has a manifold of "
        "solutions: this is the one the descent reaches, not a unique shape."
    )
    return _with(r, verdict)


run_curvature_point = surface_example(
    "curvature_point",
    lambda o: _point_curvature(o, "gaussian"),
    max_iterations=300,
    module=__name__,
    doc="""
    Fig. 8b: Gaussian curvature squared at ``FIG8_POINT`` minimized, boundary fixed, knots free.

    Metrics: see :func:`~gnurbs.sculpt.operations.minimize_point_curvature`.
    """,
)

run_mean_curvature_point = surface_example(
    "mean_curvature_point",
    lambda o: _point_curvature(o, "mean"),
    max_iterations=300,
    module=__name__,
    doc="""
    Fig. 8b with the mean curvature: ``H(FIG8_POINT)^2`` minimized, boundary fixed, knots free.

    Metrics: see :func:`~gnurbs.sculpt.operations.minimize_point_curvature`.
    """,
)


def _uniform_interior(knots: Any, degree: int) -> NDArray[np.float64]:
    """The same knot vector with its interior knots spread uniformly over the domain."""
    k = np.array(knots, dtype=np.float64)
    n = len(k) - 2 * (degree + 1)
    lo, hi = k[degree], k[len(k) - degree - 1]
    k[degree + 1 : len(k) - degree - 1] = lo + (hi - lo) * np.arange(1, n + 1) / (n + 1)
    return k


def _variation_verdict(m: dict[str, float], m2: dict[str, float], diff: float) -> str:
    e1, e2 = m["energy_result"], m2["energy_result"]
    same = abs(e1 - e2) <= 1e-3 * max(e1, e2) and diff < 1e-3
    return (
        f"curvature variation {m['energy_start']:.4g} -> {e1:.4g} from the paper's knots, "
        f"{m2['energy_start']:.4g} -> {e2:.4g} from uniform knots; the two results "
        f"differ by up to {diff:.3g} in space, so "
        + (
            "both starts reach the same minimizer. "
            if same
            else "the minimizer depends on the start (several local minima or a flat valley). "
        )
        + f"Smallest knot gap {min(m['min_knot_gap_u'], m['min_knot_gap_v']):.3g}, largest "
        f"curvature jump across a knot line {m['max_curvature_jump']:.3g}"
        + (
            ": knots stay apart, the surface stays C2 and the span-by-span energy sees all of "
            "the curvature."
            if m["max_curvature_jump"] < 1e-5
            else ": knots collided and the span-by-span energy misses the jump."
        )
    )


def _curvature_variation(o: RunOptions) -> SculptResult:
    if o.geometry is None:
        start, fixed = bump_surface(), _fig8c_fixed()
        k_uniform = (0, 0, 0, 0, 1, 2, 3, 3, 3, 3)
        uniform = bump_surface(knots=(k_uniform, k_uniform))
    else:
        start = _user_surface(o.geometry)
        fixed = ops.boundary_mask(start)
        uniform = Surface(
            start.degrees,
            (
                _uniform_interior(start.knots[0], start.degrees[0]),
                _uniform_interior(start.knots[1], start.degrees[1]),
            ),
            start.control_points,
            start.weights,
        )
    kw = {"fixed": fixed, "knots": True, "method": o.method, "max_iterations": o.max_iterations}
    r = ops.minimize_curvature_variation(start, callback=o.callback, **kw)
    r2 = ops.minimize_curvature_variation(uniform, **kw)
    (u0, u1), (v0, v1) = start.domain
    tu, tv = np.linspace(u0, u1, 41), np.linspace(v0, v1, 41)
    a = np.asarray(r.geometry.evaluate_grid(tu, tv))
    b = np.asarray(r2.geometry.evaluate_grid(tu, tv))
    diff = float(np.max(np.linalg.norm(a - b, axis=-1)))
    verdict = _variation_verdict(r.metrics, r2.metrics, diff)
    e2 = r2.metrics["energy_result"]
    return _with(r, verdict, energy_result_uniform_start=e2, shape_difference=diff)


run_curvature_variation = surface_example(
    "curvature_variation",
    _curvature_variation,
    max_iterations=300,
    module=__name__,
    doc="""
    Fig. 8c: curvature variation minimized; boundary and 4 inner points near the top fixed.

    Control points (20 of 36 fixed) and the four interior knots are free.
    The run is repeated from the same net with uniform interior knots
    ``(1, 2)`` to see whether the minimizer is unique.

    Metrics: those of
    :func:`~gnurbs.sculpt.operations.minimize_curvature_variation`, plus
    ``energy_result_uniform_start`` (the repeat's final energy) and
    ``shape_difference`` (max distance between the two results over a
    41 x 41 grid of the common domain).
    """,
)


# ---------------------------------------------------------------------------
# Fig. 11
# ---------------------------------------------------------------------------
def _fig11_target(s: Surface, point: tuple[float, float] = FIG11_POINT) -> NDArray[np.float64]:
    u, v = point
    return np.asarray(s.evaluate([u], [v]))[0] + np.array([0.3, -0.2, 0.6])


def _fig11_normal(s: Surface, point: tuple[float, float] = FIG11_POINT) -> NDArray[np.float64]:
    """The start normal at ``point`` turned by 25 degrees about the x axis."""
    u, v = point
    n = np.asarray(s.normal([u], [v]))[0]
    a = np.radians(25.0)
    rot = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])
    return rot @ n


def _move_verdict(m: dict[str, float]) -> str:
    s = (
        f"the point landed within {m['landing_error']:.2g} of the target; weights now in "
        f"[{m['weight_min']:.3g}, {m['weight_max']:.3g}]; control points moved by at most "
        f"{m['max_motion']:.3g}"
    )
    if "normal_error" in m:
        s += f"; normal within {m['normal_error']:.2g} of the target"
    if "curvature_result" in m:
        s += f"; curvature {m['curvature_result']:.6g} for target {m['curvature_target']:.6g}"
    if "area_result" in m:
        s += f"; area {m['area_start']:.6g} -> {m['area_result']:.6g}"
    return s + "."


def _move(
    o: RunOptions,
    *,
    turn_normal: bool = False,
    curvature: tuple[str, float] | None = None,
    keep_area: bool = False,
) -> SculptResult:
    """Fig. 11's move by (0.3, -0.2, 0.6); the normal turned by :func:`_fig11_normal`."""
    s, (u, v) = _start(o, weighted_surface, FIG11_POINT)
    r = ops.move_point(
        s,
        u,
        v,
        _fig11_target(s, (u, v)),
        method=o.method,
        max_iterations=o.max_iterations,
        callback=o.callback,
        name=o.name,
        normal=_fig11_normal(s, (u, v)) if turn_normal else None,
        curvature=curvature,
        keep_area=keep_area,
    )
    return _with(r, _move_verdict(r.metrics))


run_move_point = surface_example(
    "move_point",
    _move,
    max_iterations=500,
    module=__name__,
    doc="""
    Fig. 11a-b: middle point moved by (0.3, -0.2, 0.6); least motion, points and weights free.

    Metrics: see :func:`~gnurbs.sculpt.operations.move_point`.
    """,
)

run_set_normal = surface_example(
    "set_normal",
    lambda o: _move(o, turn_normal=True),
    max_iterations=500,
    module=__name__,
    doc="""
    Fig. 11: as :func:`run_move_point`, and the normal there turned by 25 degrees.

    Metrics: see :func:`~gnurbs.sculpt.operations.move_point`.
    """,
)

run_set_curvature = surface_example(
    "set_curvature",
    lambda o: _move(o, turn_normal=True, curvature=("mean", -1.0)),
    max_iterations=500,
    module=__name__,
    doc="""
    Fig. 11: as :func:`run_set_normal`, and the mean curvature there set to -1.

    Metrics: see :func:`~gnurbs.sculpt.operations.move_point`.
    """,
)


def _area(o: RunOptions) -> SculptResult:
    s = weighted_surface() if o.geometry is None else _user_surface(o.geometry)
    a0 = float(en.area(s, n_gauss=10))
    r = ops.change_area(
        s, 1.1 * a0, method=o.method, max_iterations=o.max_iterations, callback=o.callback
    )
    m = r.metrics
    verdict = (
        f"area {m['area_start']:.6g} -> {m['area_result']:.10g} for target "
        f"{m['area_target']:.10g} (violation {m['constraint_violation']:.2g}); control points "
        f"moved by at most {m['max_motion']:.3g}, weights in [{m['weight_min']:.3g}, "
        f"{m['weight_max']:.3g}]."
    )
    return _with(r, verdict)


run_area = surface_example(
    "area",
    _area,
    max_iterations=500,
    module=__name__,
    doc="""
    Fig. 11c: the area of :func:`weighted_surface` raised by 10 %, boundary fixed, least motion.

    Metrics: see :func:`~gnurbs.sculpt.operations.change_area`.
    """,
)

run_area_preserving = surface_example(
    "area_preserving",
    lambda o: _move(o, keep_area=True),
    max_iterations=500,
    module=__name__,
    doc="""
    Fig. 11c's area-preserving change: the move of :func:`run_move_point` at constant area.

    Metrics: see :func:`~gnurbs.sculpt.operations.move_point`.
    """,
)


# ---------------------------------------------------------------------------
# reverse engineering
# ---------------------------------------------------------------------------
def circle_start(samples: NDArray[np.float64]) -> Curve:
    """The non-rational start: a uniform quadratic with 4 control points (least squares).

    Parameters
    ----------
    samples : ndarray, shape (m, 2)

    Returns
    -------
    Curve
    """
    return ops.least_squares_curve(samples, degree=2, n_ctrl=4)


def _circle(o: RunOptions) -> SculptResult:
    q, _, _ = arc_samples()
    c, rad = ops.fit_sphere(q)
    start = circle_start(q)
    r = ops.fit_samples(
        start,
        q,
        method=o.method,
        max_iterations=o.max_iterations,
        callback=o.callback,
        sphere=(c, rad),
        name=o.name,
    )
    chord = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))]
    u = chord / chord[-1]

    def fixed_misfit(curve: Any) -> Any:
        import jax.numpy as jnp

        return jnp.sum((curve.evaluate(jnp.asarray(u)) - jnp.asarray(q)) ** 2)

    r2 = ops.fit_samples(
        start,
        q,
        misfit=fixed_misfit,
        method=o.method,
        max_iterations=o.max_iterations,
        sphere=(c, rad),
    )
    m = r.metrics
    e_fixed = r2.metrics["radius_error_result"]
    verdict = (
        f"radius error {m['radius_error_start']:.3g} (non-rational start) -> "
        f"{m['radius_error_result']:.3g} with the parameter-free misfit"
        + (" (exact to rounding)" if m["radius_error_result"] < 1e-9 else "")
        + f"; the misfit at fixed chord-length parameters stops at {e_fixed:.3g}, since no "
        "rational parameterization of the circle hits those parameters. Weights in "
        f"[{m['weight_min']:.4g}, {m['weight_max']:.4g}]."
    )
    return _with(r, verdict, radius_error_fixed_parameters=e_fixed)


run_circle = example(
    "circle",
    _circle,
    max_iterations=2000,
    module=__name__,
    doc="""
    Reverse engineering: a circle (120-degree arc) from 50 samples, all DOF free.

    Start: :func:`circle_start` (non-rational uniform quadratic, least
    squares at chord-length parameters). Energy: the parameter-free
    :func:`~gnurbs.sculpt.operations.sample_distance`; control points, weights
    and knots free. The circle for the radius error is the algebraic fit of
    the samples (:func:`~gnurbs.sculpt.operations.fit_sphere`).

    Metrics: those of :func:`~gnurbs.sculpt.operations.fit_samples`, plus
    ``radius_error_fixed_parameters``: the radius error reached by the same
    run with the misfit ``sum_i |C(u_i) - q_i|^2`` at the fixed chord-length
    parameters, whose minimizer is not the circle.
    """,
)


EXAMPLES: dict[str, Callable[..., SculptResult]] = {
    "curvature_point": run_curvature_point,
    "mean_curvature_point": run_mean_curvature_point,
    "curvature_variation": run_curvature_variation,
    "move_point": run_move_point,
    "set_normal": run_set_normal,
    "set_curvature": run_set_curvature,
    "area": run_area,
    "area_preserving": run_area_preserving,
    "circle": run_circle,
}
