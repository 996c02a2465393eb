"""Recovery of a deformed torus by minimizing curvature variation (Xie & Qin 2001, Sec. 7, Fig. 9).

The paper deforms a closed bicubic surface of 6 x 6 patches with cyclic knot
vectors (``u_i = u_{i+6}``, ``v_i = v_{i+6}``) that approximates a torus,
fixes half of its control polygon and claims that minimizing the variation of
curvature (Sec. 3.3) over the other half and the knots "accurately
reconstructs" the torus. This module rebuilds the experiment and *measures*
whether that holds:

* :func:`torus_surface` is the undeformed surface: a least-squares fit of a
  periodic bicubic B-spline (6 x 6 distinct control points, 9 x 9 stored,
  uniform cyclic knots) to points of the exact torus of major radius ``R``
  and minor radius ``r``;
* :func:`torus_distance` is the closed-form distance of surface points from
  the exact torus, ``| sqrt((sqrt(x^2 + y^2) - R)^2 + z^2) - r |``, on a dense
  grid of the domain;
* :func:`deform_knots` and :func:`deform_half` deform it while keeping the
  cyclic structure (deform the distinct control points, then re-wrap; deform
  the interior knots of one period, then ``t_{i+L} = t_i + T``);
* the experiments :func:`run_torus_knots` (a), :func:`run_torus_half` (b) and
  :func:`run_torus_half_motion` (c) run :func:`gnurbs.minimize` (whose cyclic
  ties keep the wrapped control points with their originals and the knots
  cyclic) and report distances, energies and whether the minimization is well
  posed: the energy of the result is compared with the energy of the
  undeformed surface, and the optimizer is also started from the undeformed
  surface itself to see whether it stays there.

Curvature variation in the parameter measure scales like ``1 / L^2`` when a
shape is scaled by ``L`` (curvature and its parameter derivatives both scale
like ``1 / L``), so a free half of the net can lower the energy by growing
away from the fixed half; measured, (b) and (c) end away from the torus with
lower energy than the undeformed fit (run the functions and read
``verdict``).

Metrics (keys of :attr:`SculptResult.metrics`)
----------------------------------------------
``distance_max_<g>``, ``distance_rms_<g>``
    Max and RMS of :func:`torus_distance` over a 200 x 200 grid, for ``<g>`` in
    ``reference`` (the undeformed fit), ``start`` (the deformed start),
    ``result`` and ``from_reference`` (the optimizer started at the reference).
``energy_<g>``
    The minimized energy at each of those geometries (for (c) the energy with
    the least-motion term, see ``curvature_variation_<g>``).
``curvature_variation_<g>``
    Curvature variation alone (equal to ``energy_<g>`` for (a) and (b)).
``gap_result_from_reference``
    Max distance between the result and the ``from_reference`` geometry at the
    same parameters (50 x 50 grid): small when both starts reach one minimizer.
``gradient_norm_reference``
    Infinity norm of the (tuned) gradient over the free variables at the
    reference: 0 if the undeformed surface is a stationary point.
``iterations``, ``iterations_from_reference``
    Accepted optimizer steps.
``evaluations``
    Energy-and-gradient evaluations of the main run.
``time_per_iteration``
    Seconds per accepted step of the main run (the objective is compiled before it).
``knot_period_error``, ``wrap_error``
    ``max |t_{i+L} - t_i - T|`` over both directions and ``max |P_{i+L} - P_i|``
    over the wrapped rows of the result (0 when the cyclic structure holds).

Examples
--------
>>> s = torus_surface()
>>> s.n_ctrl
(9, 9)
>>> d = torus_distance(s, n=50)
>>> bool(d.max() < 1e-2)
True
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import energy as _energy
from .._errors import ParameterError
from ..core.basis import design_matrix
from ..core.knots import periodic_knots
from ..core.surface import Surface
from ..optimize import minimize
from ..sculpt.result import SculptResult, Step
from ..shapes import periodic_surface
from .catalog import Callback, RunOptions

__all__ = [
    "MAJOR_RADIUS",
    "MINOR_RADIUS",
    "torus_surface",
    "torus_distance",
    "periodic_fit_matrix",
    "cyclic_knot_vector",
    "cyclic_errors",
    "deform_knots",
    "deform_half",
    "half_fixed_mask",
    "run_torus_knots",
    "run_torus_half",
    "run_torus_half_motion",
]

MAJOR_RADIUS = 2.0
MINOR_RADIUS = 1.0
_DEGREE = 3
_PATCHES = 6
_GRID = 200
_SEED = 9
_KNOT_AMOUNT = 0.35
_POINT_AMOUNT = 0.3
_MOTION_WEIGHT = 0.1


# -- the undeformed surface -------------------------------------------------------------------
def periodic_fit_matrix(n_unique: int, degree: int, t: NDArray[np.float64]) -> NDArray[np.float64]:
    """Collocation matrix of a uniform periodic B-spline on its distinct control points.

    Parameters
    ----------
    n_unique : int
        Distinct control points ``L`` (the period has ``L`` spans on ``[0, 1]``).
    degree : int
    t : ndarray, shape (m,)
        Parameters in ``[0, 1]``.

    Returns
    -------
    ndarray, shape (m, n_unique)
        ``A[k, i]`` is the sum of the basis functions of the stored control
        points that repeat distinct point ``i`` (the last ``degree`` columns of
        the ``L + degree`` stored ones fold onto the first ``degree``).
    """
    a = design_matrix(periodic_knots(n_unique, degree), degree, t).toarray()
    out = a[:, :n_unique].copy()
    out[:, :degree] += a[:, n_unique:]
    return out


def torus_surface(
    *,
    major_radius: float = MAJOR_RADIUS,
    minor_radius: float = MINOR_RADIUS,
    n_patches: int = _PATCHES,
    n_samples: int = 120,
) -> Surface:
    """Closed bicubic B-spline with ``n_patches`` x ``n_patches`` patches fitted to a torus.

    Linear least squares of the distinct control points (uniform cyclic knots,
    :func:`gnurbs.periodic_surface`) to the torus points
    ``((R + r cos 2 pi v) cos 2 pi u, (R + r cos 2 pi v) sin 2 pi u, r sin 2 pi v)``
    at ``n_samples`` x ``n_samples`` uniform parameters of the period. ``u`` goes
    around the axis ``z``, ``v`` around the tube.

    Parameters
    ----------
    major_radius, minor_radius : float
        ``R > r > 0``.
    n_patches : int
        Patches (distinct control points) per direction, ``>= 4``.
    n_samples : int
        Samples per direction, ``>= n_patches``.

    Returns
    -------
    Surface
        Degrees ``(3, 3)``, control grid ``(n_patches + 3, n_patches + 3, 3)``,
        knots ``periodic_knots(n_patches, 3)`` in both directions.
    """
    if not 0 < minor_radius < major_radius:
        raise ParameterError(
            f"the radii must satisfy 0 < minor_radius < major_radius: got minor_radius="
            f"{minor_radius}, major_radius={major_radius}"
        )
    if n_patches < _DEGREE + 1:
        raise ParameterError(f"n_patches must be at least {_DEGREE + 1}: got {n_patches}")
    if n_samples < n_patches:
        raise ParameterError(f"n_samples must be at least n_patches={n_patches}: got {n_samples}")
    t = np.arange(n_samples) / n_samples
    a = periodic_fit_matrix(n_patches, _DEGREE, t)
    ang = 2.0 * np.pi * t
    uu, vv = np.meshgrid(ang, ang, indexing="ij")
    ring = major_radius + minor_radius * np.cos(vv)
    pts = np.stack([ring * np.cos(uu), ring * np.sin(uu), minor_radius * np.sin(vv)], axis=-1)
    ap = np.linalg.pinv(a)
    cp = np.einsum("ia,abd,jb->ijd", ap, pts, ap)
    return periodic_surface((_DEGREE, _DEGREE), cp, periodic=(True, True))


def torus_distance(
    surface: Any,
    *,
    major_radius: float = MAJOR_RADIUS,
    minor_radius: float = MINOR_RADIUS,
    n: int = _GRID,
) -> NDArray[np.float64]:
    """Closed-form distance of surface points from the exact torus (axis ``z``).

    ``| sqrt((sqrt(x^2 + y^2) - R)^2 + z^2) - r |`` at the ``n`` x ``n`` grid of
    parameters ``a + (b - a) k / n`` of each direction's domain (the seam
    counted once).

    Parameters
    ----------
    surface : Surface
    major_radius, minor_radius : float
        The exact torus.
    n : int
        Samples per direction.

    Returns
    -------
    ndarray, shape (n, n)
    """
    (a0, b0), (a1, b1) = surface.domain
    k = np.arange(n) / n
    pts = np.asarray(surface.evaluate_grid(a0 + (b0 - a0) * k, a1 + (b1 - a1) * k))
    rho = np.hypot(pts[..., 0], pts[..., 1]) - major_radius
    return np.abs(np.hypot(rho, pts[..., 2]) - minor_radius)


# -- cyclic structure ---------------------------------------------------------------------------
def cyclic_knot_vector(
    interior: Any, degree: int, *, domain: tuple[float, float] = (0.0, 1.0)
) -> NDArray[np.float64]:
    """Full cyclic knot vector from the interior knots of one period.

    With ``L = len(interior) + 1`` spans in the period ``[a, b]`` (``T = b - a``),
    ``t_p = a``, ``t_{p+1..p+L-1} = interior``, ``t_{p+L} = b`` and the rest by
    ``t_{i+L} = t_i + T``.

    Parameters
    ----------
    interior : array_like
        Interior knots of one period.
    degree : int
    domain : (float, float)

    Returns
    -------
    ndarray, shape (L + 2 degree + 1,)

    >>> cyclic_knot_vector([0.25, 0.5, 0.75], 2).tolist()
    [-0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5]
    """
    a, b = float(domain[0]), float(domain[1])
    tau = np.concatenate([[a], np.asarray(interior, dtype=np.float64), [b]])
    n_spans = tau.size - 1
    m = np.arange(-degree, n_spans + degree + 1)
    return np.asarray(tau[m % n_spans] + (m // n_spans) * (b - a), dtype=np.float64)


def cyclic_errors(surface: Any, directions: tuple[int, ...] = (0, 1)) -> tuple[float, float]:
    """``(max |t_{i+L} - t_i - T|, max |P_{i+L} - P_i|)`` over the given closed directions.

    ``L = n_ctrl - degree``; the control point term also covers the weights.

    Parameters
    ----------
    surface : Surface
    directions : tuple of int
        The periodic directions checked.

    Returns
    -------
    knot_error : float
        ``max |t_{i+L} - t_i - T|``.
    wrap_error : float
        ``max |P_{i+L} - P_i|``.
    """
    knot_err, wrap_err = 0.0, 0.0
    cp = np.asarray(surface.control_points)
    w = None if surface.weights is None else np.asarray(surface.weights)
    for d in directions:
        p = surface.degrees[d]
        k = np.asarray(surface.knots[d])
        n_unique = surface.n_ctrl[d] - p
        period = k[p + n_unique] - k[p]
        knot_err = max(knot_err, float(np.max(np.abs(k[n_unique:] - k[:-n_unique] - period))))
        for arr in (cp, w):
            if arr is None:
                continue
            head = np.take(arr, np.arange(p), axis=d)
            tail = np.take(arr, np.arange(n_unique, n_unique + p), axis=d)
            wrap_err = max(wrap_err, float(np.max(np.abs(head - tail))))
    return knot_err, wrap_err


def deform_knots(
    knots: Any, degree: int, *, amount: float = _KNOT_AMOUNT, seed: int = _SEED
) -> NDArray[np.float64]:
    """Randomly moved interior knots of one period, the rest by the cyclic relation.

    Each interior knot of the period moves by ``amount * h * U(-1, 1)`` (``h`` the
    uniform span, ``amount < 0.5`` keeps them ordered), then
    :func:`cyclic_knot_vector` restores ``t_{i+L} = t_i + T``.

    Parameters
    ----------
    knots : array_like
    degree : int
    amount : float
        Size of the random deformation.
    seed : int

    Returns
    -------
    ndarray
        The deformed knots.
    """
    if not 0 <= amount < 0.5:
        raise ParameterError(f"amount must be in [0, 0.5) to keep knots ordered: got {amount}")
    k = np.asarray(knots, dtype=np.float64)
    n_unique = k.size - 2 * degree - 1
    a, b = float(k[degree]), float(k[degree + n_unique])
    h = (b - a) / n_unique
    rng = np.random.default_rng(seed)
    interior = a + h * np.arange(1, n_unique) + amount * h * rng.uniform(-1, 1, n_unique - 1)
    return cyclic_knot_vector(interior, degree, domain=(a, b))


def half_fixed_mask(surface: Any) -> NDArray[np.bool_]:
    """Control points held fixed in Fig. 9 (b, c): the first half of the distinct ``u`` rows.

    Parameters
    ----------
    surface : Surface
        The torus.

    Returns
    -------
    ndarray of bool, shape ``surface.n_ctrl``
        True for stored rows ``i`` with ``i mod L < L // 2`` (wrapped copies included).
    """
    n_u = surface.n_ctrl[0]
    n_unique = n_u - surface.degrees[0]
    rows = (np.arange(n_u) % n_unique) < n_unique // 2
    return np.broadcast_to(rows[:, None], surface.n_ctrl).copy()


def deform_half(
    surface: Any,
    *,
    amount: float = _POINT_AMOUNT,
    knot_amount: float = _KNOT_AMOUNT,
    seed: int = _SEED,
) -> Surface:
    """Fig. 9 (b): move the distinct control points of the free half and all interior knots.

    The distinct control points not in :func:`half_fixed_mask` move by
    ``amount * r * N(0, 1)`` per coordinate and are re-wrapped; both knot
    vectors get :func:`deform_knots` (the paper's Fig. 9 (h) moves knots of
    both directions all around the period).

    Parameters
    ----------
    surface : Surface
        The torus.
    amount, knot_amount : float
        Size of the deformation of the control points and of the knots.
    seed : int

    Returns
    -------
    Surface
    """
    p, q = surface.degrees
    lu, lv = surface.n_ctrl[0] - p, surface.n_ctrl[1] - q
    cp = np.array(surface.control_points, dtype=np.float64)[:lu, :lv]
    fixed = half_fixed_mask(surface)[:lu, :lv]
    rng = np.random.default_rng(seed + 1)
    cp[~fixed] += amount * MINOR_RADIUS * rng.standard_normal((int((~fixed).sum()), 3))
    ku = deform_knots(surface.knots[0], p, amount=knot_amount, seed=seed)
    kv = deform_knots(surface.knots[1], q, amount=knot_amount, seed=seed + 2)
    return _wrapped(cp, (p, q), (ku, kv))


def _wrapped(cp: NDArray[np.float64], degrees: tuple[int, int], knots: tuple[Any, Any]) -> Surface:
    p, q = degrees
    full = np.concatenate([cp, cp[:p]], axis=0)
    full = np.concatenate([full, full[:, :q]], axis=1)
    return Surface((p, q), knots, full)


def _knots_deformed(surface: Any, *, amount: float, seed: int) -> Surface:
    p, q = surface.degrees
    ku = deform_knots(surface.knots[0], p, amount=amount, seed=seed)
    kv = deform_knots(surface.knots[1], q, amount=amount, seed=seed + 2)
    return Surface((p, q), (ku, kv), surface.control_points, surface.weights)


# -- experiments --------------------------------------------------------------------------------
@functools.lru_cache(maxsize=8)
def _motion_energy(amount: float, knot_amount: float, seed: int, weight: float) -> Any:
    # cached so that repeated runs reuse the optimizer's compiled objective (keyed by identity)
    start = deform_half(torus_surface(), amount=amount, knot_amount=knot_amount, seed=seed)
    return _energy.curvature_variation + weight * _energy.least_motion(start)


def _gap(a: Any, b: Any, n: int = 50) -> float:
    k = np.arange(n) / n
    pa, pb = (np.asarray(g.evaluate_grid(k, k)) for g in (a, b))
    return float(np.max(np.linalg.norm(pa - pb, axis=-1)))


def _stats(surface: Any) -> tuple[float, float]:
    d = torus_distance(surface)
    return float(d.max()), float(np.sqrt(np.mean(d * d)))


def _experiment(
    o: RunOptions,
    description: str,
    energy: Any,
    reference: Surface,
    start: Surface,
    free: dict[str, Any],
    fixed: NDArray[np.bool_],
) -> SculptResult:
    """Run ``o`` from ``start`` and from ``reference``; name ``o.name`` with ``-`` for ``_``."""
    cv = _energy.curvature_variation
    # the gradient at the undeformed surface (this also compiles the objective, so the
    # timings below are of iterations only)
    at_ref = minimize(energy, reference, free=free, method="cg", max_iterations=0)
    res = minimize(
        energy,
        start,
        free=free,
        method=o.method,
        max_iterations=o.max_iterations,
        callback=o.callback,
    )
    # the same run from the undeformed surface: does the optimizer stay at the torus?
    ref_run = minimize(
        energy, reference, free=free, method=o.method, max_iterations=o.max_iterations
    )
    geoms = {
        "reference": reference,
        "start": start,
        "result": res.geometry,
        "from_reference": ref_run.geometry,
    }
    metrics: dict[str, float] = {}
    for key, g in geoms.items():
        dmax, drms = _stats(g)
        metrics[f"distance_max_{key}"] = dmax
        metrics[f"distance_rms_{key}"] = drms
    for key, g in geoms.items():
        metrics[f"energy_{key}"] = float(energy(g))
        metrics[f"curvature_variation_{key}"] = float(cv(g))
    metrics["gradient_norm_reference"] = float(at_ref.report.gradient_norm)
    metrics["gap_result_from_reference"] = _gap(res.geometry, ref_run.geometry)
    metrics["iterations"] = float(res.n_iterations)
    metrics["iterations_from_reference"] = float(ref_run.n_iterations)
    metrics["evaluations"] = float(res.report.n_evaluations)
    metrics["time_per_iteration"] = res.report.time / max(res.n_iterations, 1)
    metrics["knot_period_error"], metrics["wrap_error"] = cyclic_errors(res.geometry)
    return SculptResult(
        name=o.name.replace("_", "-"),
        description=description,
        start=start,
        geometry=res.geometry,
        steps=[Step("control points and knots" if "control_points" in free else "knots", res)],
        metrics=metrics,
        verdict=_verdict(metrics),
        fixed=fixed,
        reference=reference,
    )


def _half(
    o: RunOptions, description: str, energy: Any, amount: float, knot_amount: float, seed: int
) -> SculptResult:
    """Experiments (b) and (c): :func:`deform_half`'s start, the half of :func:`half_fixed_mask`."""
    reference = torus_surface()
    start = deform_half(reference, amount=amount, knot_amount=knot_amount, seed=seed)
    fixed = half_fixed_mask(reference)
    free = {"control_points": ~fixed, "knots": True}
    return _experiment(o, description, energy, reference, start, free, fixed)


def _verdict(m: dict[str, float]) -> str:
    e_ref, e_res = m["energy_reference"], m["energy_result"]
    d_ref, d_res = m["distance_max_reference"], m["distance_max_result"]
    recovered = d_res <= 2.0 * d_ref
    same = m["gap_result_from_reference"] < 1e-3
    out = [
        f"Max distance from the torus {m['distance_max_start']:.3g} (start) -> {d_res:.3g} "
        f"(result), undeformed fit {d_ref:.3g}; energy {m['energy_start']:.6g} -> {e_res:.6g}, "
        f"undeformed {e_ref:.6g}."
    ]
    if recovered:
        out.append("The result is close to the torus (within twice the fit's distance).")
    else:
        out.append(
            f"The result is far from the torus ({d_res / d_ref:.3g} times the fit's distance)."
        )
    if e_res < e_ref:
        out.append(
            "Its energy is lower than the undeformed surface's, so the undeformed surface is not "
            "the minimizer"
            + (
                f" (it is not even stationary: |grad| {m['gradient_norm_reference']:.3g})."
                if m["gradient_norm_reference"] > 1e-6
                else "."
            )
        )
    if same:
        out.append(
            "Started at the undeformed surface the optimizer reaches the same geometry "
            f"(max gap {m['gap_result_from_reference']:.2g})."
        )
    else:
        out.append(
            "Started at the undeformed surface it ends elsewhere (max distance from the torus "
            f"{m['distance_max_from_reference']:.3g}, energy {m['energy_from_reference']:.6g}, "
            f"max gap to the result {m['gap_result_from_reference']:.3g})."
        )
    if recovered:
        out.append(
            "Recovery holds to the fit's accuracy"
            + (", though the minimizer is not the undeformed surface." if e_res < e_ref else ".")
        )
    elif e_res < e_ref:
        out.append(
            "Not well posed for recovery: the minimizer lies away from the torus with lower "
            "energy, so minimizing curvature variation does not recover the torus"
            + (
                "; both starts reach the same minimizer."
                if same
                else "; the two starts end at different geometries."
            )
        )
    else:
        out.append(
            "Not recovered: the optimizer stopped away from the torus with energy above the "
            "undeformed surface's (another local minimum, or not converged)."
        )
    return " ".join(out)


def run_torus_knots(
    *,
    method: str = "cg",
    max_iterations: int = 200,
    callback: Callback = None,
    amount: float = _KNOT_AMOUNT,
    seed: int = _SEED,
) -> SculptResult:
    """Fig. 9 experiment (a): deform only the knots, minimize curvature variation over the knots.

    The control points stay those of :func:`torus_surface`; the interior
    knots of one period in both directions are deformed by
    :func:`deform_knots` and are the only free variables (kept cyclic by the
    optimizer's ties). Metrics: see the module docstring.

    Parameters
    ----------
    method, max_iterations, callback
        As in every ``gnurbs sculpt`` example
        (:func:`gnurbs.paper.bottle.run_bottle_two_step`).
    amount : float
        Size of the random knot deformation.
    seed : int
        Seed of the deformation.

    Returns
    -------
    SculptResult
        The steps, the final geometry, the metrics and the verdict.
    """
    reference = torus_surface()
    return _experiment(
        RunOptions("torus_knots", method, max_iterations, callback),
        "curvature variation over the cyclic knots only (control points of the torus fit fixed)",
        _energy.curvature_variation,
        reference,
        _knots_deformed(reference, amount=amount, seed=seed),
        {"knots": True},
        np.ones(reference.n_ctrl, dtype=bool),
    )


def run_torus_half(
    *,
    method: str = "cg",
    max_iterations: int = 200,
    callback: Callback = None,
    amount: float = _POINT_AMOUNT,
    knot_amount: float = _KNOT_AMOUNT,
    seed: int = _SEED,
) -> SculptResult:
    """Fig. 9 experiment (b), the paper's setting: half the net fixed, the rest and the knots free.

    Start: :func:`deform_half` (the free half's control points and all
    interior knots moved). Minimizes curvature variation over the free half's
    control points (wrapped copies tied) and the cyclic knots.

    Parameters
    ----------
    method, max_iterations, callback
        As in every ``gnurbs sculpt`` example
        (:func:`gnurbs.paper.bottle.run_bottle_two_step`).
    amount, knot_amount : float
        Size of the random deformation of the control points and of the knots.
    seed : int
        Seed of the deformation.

    Returns
    -------
    SculptResult
        The steps, the final geometry, the metrics and the verdict.
    """
    return _half(
        RunOptions("torus_half", method, max_iterations, callback),
        "curvature variation over half the control points and the cyclic knots, other half fixed",
        _energy.curvature_variation,
        amount,
        knot_amount,
        seed,
    )


def run_torus_half_motion(
    *,
    method: str = "cg",
    max_iterations: int = 200,
    callback: Callback = None,
    amount: float = _POINT_AMOUNT,
    knot_amount: float = _KNOT_AMOUNT,
    seed: int = _SEED,
    motion_weight: float = _MOTION_WEIGHT,
) -> SculptResult:
    """Fig. 9 experiment (c): (b) with a least-motion term.

    Energy ``curvature_variation + motion_weight * least_motion(start)``
    (Xie & Qin eq. 3, unit stiffness on control points and knots): the motion
    is measured from the deformed start, the only shape the user has; the
    undeformed torus is not used by the energy.

    Parameters
    ----------
    method, max_iterations, callback, amount, knot_amount, seed
        As in :func:`run_torus_half`.
    motion_weight : float
        Weight of the least-motion term.

    Returns
    -------
    SculptResult
        The steps, the final geometry, the metrics and the verdict.
    """
    return _half(
        RunOptions("torus_half_motion", method, max_iterations, callback),
        f"curvature variation + {motion_weight:g} least motion (from the deformed start) over "
        "half the control points and the cyclic knots, other half fixed",
        _motion_energy(float(amount), float(knot_amount), int(seed), float(motion_weight)),
        amount,
        knot_amount,
        seed,
    )
