"""Two-step rounding of a bottle's deformed bottom (Xie & Qin 2001, Sec. 7, Fig. 10).

The paper's Fig. 10 is a "coke bottle" of 10 x 13 bicubic patches, cyclic
around the axis (``u``) and clamped along the profile (``v``, end knots of
multiplicity 4), with a "fancy" bottom; only control points near the bottom
may move. It minimizes the variation of curvature in two steps, control
points first (knots fixed), then the knots, "an effective way to address the
saddle point problem due to the redundancy of NURBS DOFs". This module builds
such a bottle and runs both the two-step scheme and a one-step run (control
points and knots together) for comparison.

* :func:`bottle_surface`: the undeformed bottle, a surface of revolution whose
  circle is the least-squares periodic cubic through 10 distinct control
  points (:func:`gnurbs.paper.torus.periodic_fit_matrix`) and whose profile
  is a clamped cubic with 13 spans and control points on a coke-bottle radius
  function at the Greville abscissae;
* :func:`deform_bottom`: the fancy bottom, a five-lobed, twisted, wavy
  displacement of the control rows ``1..4`` above the bottom rim (row 0, the
  rim, is not moved);
* :func:`free_mask`: rows ``1..5`` of ``v`` free (every ``u``), the rest fixed.

Metrics (keys of :attr:`SculptResult.metrics`)
----------------------------------------------
``energy_reference``, ``energy_start``, ``energy_step1``, ``energy_result``
    Curvature variation (parameter measure) of the undeformed bottle, the
    deformed start, after step 1 (two-step only) and at the result.
``iterations_step1``, ``iterations_step2``, ``iterations``
    Accepted optimizer steps per step and in all.
``evaluations``
    Energy-and-gradient evaluations in all.
``time_per_iteration_step1``, ``time_per_iteration_step2``, ``time_per_iteration``
    Seconds per accepted step (the objective is compiled before the runs).
``out_of_round_<g>``
    ``max_v (max_u rho - min_u rho)`` with ``rho = sqrt(x^2 + y^2)`` over a
    200 x 200 grid: 0 for an exact surface of revolution, for ``<g>`` in
    ``reference``, ``start``, ``step1`` (two-step only), ``result``.
``upper_profile_change``, ``upper_profile_change_step1``
    :func:`upper_profile_change` of the result (and after step 1): how much
    the fixed upper part of the bottle changed shape.
``v_end_knot_change``, ``u_knot_change``
    ``max |change|`` of the first and last 4 ``v`` knots, and of all ``u`` knots
    (both 0: the ends are never free and the ``u`` knots are not freed).
``v_knot_change``
    ``max |change|`` of the interior ``v`` knots.
``knot_period_error``, ``wrap_error``
    Cyclic structure of ``u`` at the result (see :func:`~gnurbs.paper.torus.cyclic_errors`).

Examples
--------
>>> b = bottle_surface()
>>> b.n_ctrl, [len(k) for k in b.knots]
((13, 16), [17, 20])
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import energy as _energy
from .._errors import ParameterError
from ..core.knots import clamped_uniform
from ..core.surface import Surface
from ..optimize import minimize
from ..sculpt.result import SculptResult, Step
from ..shapes import periodic_surface
from .catalog import RunOptions, example
from .torus import cyclic_errors, periodic_fit_matrix

__all__ = [
    "HEIGHT",
    "bottle_radius",
    "bottle_surface",
    "deform_bottom",
    "free_mask",
    "out_of_round",
    "upper_profile_change",
    "run_bottle_two_step",
    "run_bottle_one_step",
]

HEIGHT = 4.0
_DEGREE = 3
_AROUND = 10
_PROFILE = 13
_FREE_ROWS = (1, 6)
_GRID = 200
_V_KNOTS = (False, True)  # free knots: interior v only (Fig. 10 (i) keeps u)


def _smoothstep(x: NDArray[np.float64]) -> NDArray[np.float64]:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def bottle_radius(s: Any) -> NDArray[np.float64]:
    """Coke-bottle radius at height fraction ``s`` in ``[0, 1]`` (body radius 1).

    A rounded heel (0.85 at the rim), a waist (0.85 at ``s = 0.4``), the
    shoulder narrowing to a neck of radius 0.35 from ``s = 0.6`` to ``0.92``.

    Parameters
    ----------
    s : array_like
        Height fractions in ``[0, 1]``.

    Returns
    -------
    ndarray
        Radii, the shape of ``s``.
    """
    s = np.asarray(s, dtype=np.float64)
    heel = 0.85 + 0.15 * _smoothstep(s / 0.1)
    waist = 1.0 - 0.15 * np.exp(-(((s - 0.4) / 0.09) ** 2))
    shoulder = 1.0 - 0.65 * _smoothstep((s - 0.6) / 0.32)
    return heel * waist * shoulder


def _circle(n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Angles and radii of the ``n`` control points of the least-squares periodic unit circle."""
    t = np.arange(8 * n) / (8 * n)
    a = periodic_fit_matrix(n, _DEGREE, t)
    c = np.linalg.lstsq(a, np.stack([np.cos(2 * np.pi * t), np.sin(2 * np.pi * t)], 1), rcond=None)
    pts = c[0]
    return np.arctan2(pts[:, 1], pts[:, 0]), np.hypot(pts[:, 0], pts[:, 1])


def _grid_points(theta: Any, rho: Any, z: Any) -> NDArray[np.float64]:
    return np.stack([rho * np.cos(theta), rho * np.sin(theta), z], axis=-1)


def bottle_surface(*, n_around: int = _AROUND, n_profile: int = _PROFILE) -> Surface:
    """The undeformed bottle: cyclic bicubic ``u`` (around), clamped bicubic ``v`` (up).

    Parameters
    ----------
    n_around : int
        Patches around the axis (distinct control points in ``u``), ``>= 4``.
    n_profile : int
        Patches along the profile, ``>= 7``.

    Returns
    -------
    Surface
        Control grid ``(n_around + 3, n_profile + 3, 3)``; ``u`` knots
        :func:`gnurbs.knots.periodic_knots`, ``v`` knots clamped uniform.
    """
    if n_around < _DEGREE + 1:
        raise ParameterError(f"n_around must be at least {_DEGREE + 1}: got {n_around}")
    if n_profile < _FREE_ROWS[1] + 1:
        raise ParameterError(f"n_profile must be at least {_FREE_ROWS[1] + 1}: got {n_profile}")
    theta, scale = _circle(n_around)
    kv = clamped_uniform(n_profile + _DEGREE, _DEGREE)
    greville = np.convolve(kv[1:-1], np.ones(_DEGREE) / _DEGREE, mode="valid")
    rho = scale[:, None] * bottle_radius(greville)[None, :]
    z = np.broadcast_to(HEIGHT * greville, rho.shape)
    cp = _grid_points(np.broadcast_to(theta[:, None], rho.shape), rho, z)
    return periodic_surface((_DEGREE, _DEGREE), cp, periodic=(True, False))


def free_mask(surface: Any) -> NDArray[np.bool_]:
    """Control points free in Fig. 10: ``v`` rows 1..5 above the rim, all around.

    Parameters
    ----------
    surface : Surface
        The bottle.

    Returns
    -------
    ndarray of bool, shape ``surface.n_ctrl``
    """
    m = np.zeros(surface.n_ctrl, dtype=bool)
    m[:, _FREE_ROWS[0] : _FREE_ROWS[1]] = True
    return m


def deform_bottom(surface: Any, *, amount: float = 1.0) -> Surface:
    """The fancy bottom: lobes, twist and waves on the control rows ``v = 1..4``.

    Each distinct control point ``(rho, theta, z)`` of those rows becomes
    ``(rho (1 + 0.3 a_j cos 5 theta'), theta' = theta + 0.25 a_j, z + 0.15 a_j sin 5 theta')``
    with ``a_j = amount * (0.6, 1.0, 0.8, 0.4)``: five lobes, twisted and waved
    like a petaloid bottle base. The rim (row 0) and the rows above are not
    moved; the wrapped ``u`` columns are re-wrapped.

    Parameters
    ----------
    surface : Surface
        The bottle.
    amount : float
        Size of the deformation.

    Returns
    -------
    Surface
    """
    p = surface.degrees[0]
    n_unique = surface.n_ctrl[0] - p
    cp = np.array(surface.control_points, dtype=np.float64)[:n_unique]
    for j, a in zip(range(1, 5), amount * np.array([0.6, 1.0, 0.8, 0.4]), strict=True):
        rho = np.hypot(cp[:, j, 0], cp[:, j, 1])
        th = np.arctan2(cp[:, j, 1], cp[:, j, 0]) + 0.25 * a
        z = cp[:, j, 2] + 0.15 * a * np.sin(5 * th)
        cp[:, j] = _grid_points(th, rho * (1.0 + 0.3 * a * np.cos(5 * th)), z)
    full = np.concatenate([cp, cp[:p]], axis=0)
    return Surface(surface.degrees, surface.knots, full, surface.weights)


def _around(surface: Any, n: int) -> NDArray[np.float64]:
    """``n`` uniform values of ``u`` over the cyclic domain, its seam once (the end left out)."""
    a, b = surface.domain[0]
    return a + (b - a) * np.arange(n) / n


def _up(surface: Any, n: int) -> NDArray[np.float64]:
    """``n`` uniform values of ``v`` over the clamped domain, both ends included."""
    a, b = surface.domain[1]
    return np.linspace(a, b, n)


def out_of_round(surface: Any, *, n: int = _GRID) -> float:
    """``max_v (max_u rho - min_u rho)``, ``rho = sqrt(x^2 + y^2)``, on an ``n`` x ``n`` grid.

    0 for an exact surface of revolution about ``z``.

    Parameters
    ----------
    surface : Surface
        The bottle.
    n : int
        Samples per direction.

    Returns
    -------
    float
    """
    pts = np.asarray(surface.evaluate_grid(_around(surface, n), _up(surface, n)))
    rho = np.hypot(pts[..., 0], pts[..., 1])
    return float(np.max(rho.max(axis=0) - rho.min(axis=0)))


def upper_profile_change(surface: Any, reference: Any, *, n: int = _GRID) -> float:
    """Max radial change above the free rows' reach, at equal height and angle.

    Points of ``surface`` with ``z`` at or above the reference's height at
    ``v = t_{p + 6}`` (above it the undeformed bottle depends only on the fixed
    rows ``6..``) are compared with the ``reference`` radius at the same ``u``
    column and height (``z`` is increasing in ``v`` along a column, so the
    reference radius is interpolated in ``z``). 0 when the fixed part of the
    bottle keeps its shape; step 2 (knots) moves it.

    Parameters
    ----------
    surface, reference : Surface
        The result and the starting bottle.
    n : int
        Samples per direction.

    Returns
    -------
    float
    """
    u, v = _around(surface, n), _up(surface, 4 * n)
    z_cut = float(
        np.min(np.asarray(reference.evaluate_grid(u, [reference.knots[1][_DEGREE + 6]]))[..., 2])
    )
    ref = np.asarray(reference.evaluate_grid(u, v))
    out = np.asarray(surface.evaluate_grid(u, v))
    worst = 0.0
    for i in range(n):
        above = out[i, :, 2] >= z_cut
        if not np.any(above):
            continue
        rho_ref = np.interp(out[i, above, 2], ref[i, :, 2], np.hypot(ref[i, :, 0], ref[i, :, 1]))
        rho = np.hypot(out[i, above, 0], out[i, above, 1])
        worst = max(worst, float(np.max(np.abs(rho - rho_ref))))
    return worst


def _knot_metrics(start: Any, result: Any) -> dict[str, float]:
    p = result.degrees[1]
    kv0, kv1 = np.asarray(start.knots[1]), np.asarray(result.knots[1])
    ends = np.r_[0 : p + 1, len(kv0) - p - 1 : len(kv0)]
    interior = np.arange(p + 1, len(kv0) - p - 1)
    knot_err, wrap_err = cyclic_errors(result, (0,))
    return {
        "v_end_knot_change": float(np.max(np.abs(kv1[ends] - kv0[ends]))),
        "v_knot_change": float(np.max(np.abs(kv1[interior] - kv0[interior]))),
        "u_knot_change": float(np.max(np.abs(np.asarray(result.knots[0]) - start.knots[0]))),
        "knot_period_error": knot_err,
        "wrap_error": wrap_err,
    }


def _setup() -> tuple[Surface, Surface, NDArray[np.bool_]]:
    reference = bottle_surface()
    return reference, deform_bottom(reference), free_mask(reference)


def _two_step(o: RunOptions) -> SculptResult:
    cv = _energy.curvature_variation
    reference, start, free = _setup()
    minimize(cv, start, free={"control_points": free}, max_iterations=0)  # compile once
    s1 = minimize(
        cv,
        start,
        free={"control_points": free},
        method=o.method,
        max_iterations=o.max_iterations,
        callback=o.callback,
    )
    s2 = minimize(
        cv,
        s1.geometry,
        free={"knots": _V_KNOTS},
        method=o.method,
        max_iterations=o.max_iterations,
        callback=o.callback,
    )
    m = {
        "energy_reference": float(cv(reference)),
        "energy_start": float(cv(start)),
        "energy_step1": s1.energy,
        "energy_result": s2.energy,
        "iterations_step1": float(s1.n_iterations),
        "iterations_step2": float(s2.n_iterations),
        "iterations": float(s1.n_iterations + s2.n_iterations),
        "evaluations": float(s1.report.n_evaluations + s2.report.n_evaluations),
        "time_per_iteration_step1": s1.report.time / max(s1.n_iterations, 1),
        "time_per_iteration_step2": s2.report.time / max(s2.n_iterations, 1),
        "time_per_iteration": (s1.report.time + s2.report.time)
        / max(s1.n_iterations + s2.n_iterations, 1),
        "out_of_round_reference": out_of_round(reference),
        "out_of_round_start": out_of_round(start),
        "out_of_round_step1": out_of_round(s1.geometry),
        "out_of_round_result": out_of_round(s2.geometry),
        "upper_profile_change_step1": upper_profile_change(s1.geometry, reference),
        "upper_profile_change": upper_profile_change(s2.geometry, reference),
        **_knot_metrics(start, s2.geometry),
    }
    verdict = (
        f"curvature variation {m['energy_start']:.6g} -> {m['energy_step1']:.6g} (control points, "
        f"{s1.n_iterations} steps) -> {m['energy_result']:.6g} (v knots, {s2.n_iterations} "
        f"steps); undeformed bottle {m['energy_reference']:.6g}; out of round "
        f"{m['out_of_round_start']:.3g} -> {m['out_of_round_result']:.3g} "
        f"(undeformed {m['out_of_round_reference']:.3g}); the fixed upper part moved by "
        f"{m['upper_profile_change_step1']:.3g} in step 1 and {m['upper_profile_change']:.3g} "
        "after step 2 (knots are global in v, so step 2 reshapes the fixed part too)."
    )
    return SculptResult(
        name="bottle-two-step",
        description="curvature variation: step 1 over the control points near the bottom, "
        "step 2 over the interior v knots",
        start=start,
        geometry=s2.geometry,
        steps=[Step("control points", s1), Step("knots", s2)],
        metrics=m,
        verdict=verdict,
        fixed=~free,
        reference=reference,
    )


run_bottle_two_step = example(
    "bottle_two_step",
    _two_step,
    max_iterations=200,
    module=__name__,
    doc="""
    Fig. 10: step 1 control points near the bottom (knots fixed), step 2 the ``v`` knots.

    Energy: :data:`gnurbs.energy.curvature_variation`. Step 1 frees the
    control points of :func:`free_mask` (wrapped copies tied by the
    optimizer); step 2 starts from step 1's result and frees the interior
    ``v`` knots only (the paper's Fig. 10 (i) keeps ``u``; the end knots of
    multiplicity 4 are never free). ``max_iterations`` applies to each step.
    """,
)


def _one_step(o: RunOptions) -> SculptResult:
    cv = _energy.curvature_variation
    reference, start, free = _setup()
    spec = {"control_points": free, "knots": _V_KNOTS}
    minimize(cv, start, free=spec, max_iterations=0)  # compile once
    r = minimize(
        cv, start, free=spec, method=o.method, max_iterations=o.max_iterations, callback=o.callback
    )
    m = {
        "energy_reference": float(cv(reference)),
        "energy_start": float(cv(start)),
        "energy_result": r.energy,
        "iterations": float(r.n_iterations),
        "evaluations": float(r.report.n_evaluations),
        "time_per_iteration": r.report.time / max(r.n_iterations, 1),
        "out_of_round_reference": out_of_round(reference),
        "out_of_round_start": out_of_round(start),
        "out_of_round_result": out_of_round(r.geometry),
        "upper_profile_change": upper_profile_change(r.geometry, reference),
        **_knot_metrics(start, r.geometry),
    }
    verdict = (
        f"curvature variation {m['energy_start']:.6g} -> {m['energy_result']:.6g} in "
        f"{r.n_iterations} steps (control points and v knots together); undeformed bottle "
        f"{m['energy_reference']:.6g}; out of round {m['out_of_round_start']:.3g} -> "
        f"{m['out_of_round_result']:.3g}; the fixed upper part moved by "
        f"{m['upper_profile_change']:.3g}."
    )
    return SculptResult(
        name="bottle-one-step",
        description="curvature variation over the control points near the bottom and the "
        "interior v knots together",
        start=start,
        geometry=r.geometry,
        steps=[Step("control points and knots", r)],
        metrics=m,
        verdict=verdict,
        fixed=~free,
        reference=reference,
    )


run_bottle_one_step = example(
    "bottle_one_step",
    _one_step,
    max_iterations=400,
    module=__name__,
    doc="""
    Fig. 10 in one step: the control points near the bottom and the ``v`` knots together.

    For comparison with :func:`run_bottle_two_step` (same energy, start and
    free set; ``max_iterations`` defaults to the two-step total).
    """,
)
