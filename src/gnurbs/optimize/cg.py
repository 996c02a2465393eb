"""Polak-Ribiere conjugate gradient with hard-constraint tuning (Xie & Qin 2001, Sec. 5.2-5.3).

The free variables ``x`` (control point coordinates, weights, knots; see
:class:`~gnurbs.energy.freedom.Freedom`) must keep two inherent hard
constraints: every weight stays at or above its floor ``epsilon`` and every knot
vector stays non-decreasing (adjacent knots keep at least a floor gap). The
paper enforces them by tuning the search direction "parallel to the wall"
instead of penalties:

* weights: a direction component that would push a weight at its floor
  further down is zeroed (the paper's loop ``IF w_i < eps AND d_i < 0 THEN
  d_i = 0``);
* knots: *collision detection* finds adjacent knots at their floor gap,
  *inverse-movement detection* keeps only the pairs that the direction would
  push into each other (``d_i > d_{i+1}``), and *averaging* gives every knot
  of such a colliding group the mean of their components (a group touching a
  fixed knot gets 0). Averaging is repeated as pool-adjacent-violators until
  no active pair closes, which is the Euclidean projection of the direction
  onto the cone of feasible directions, so a projected steepest descent
  direction stays a descent direction;
* the line step is bounded by ``min_i (t_{i+1} - t_i) / (d_i - d_{i+1})``
  over pairs with ``d_i > d_{i+1}`` (less the floor gap), and by
  ``min_i (w_i - eps) / (-d_i)`` over weights with ``d_i < 0``.

The direction update is Polak-Ribiere (paper eq. after Fig. 4) with the
non-negative safeguard ``beta = max(0, beta)`` and a restart to the tuned
steepest descent when the direction is not a descent direction. The line
minimizer brackets and zooms with safeguarded cubic interpolation on the exact
directional derivative until the strong Wolfe conditions hold (Nocedal &
Wright, Numerical Optimization, Alg. 3.5-3.6).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..core.knots import knot_gap_floor
from ..energy.freedom import Freedom

__all__ = ["tune_direction", "step_bound", "project", "conjugate_gradient", "nonfinite"]

FG = Callable[[NDArray[np.float64]], tuple[float, NDArray[np.float64]]]


def _knot_velocity(fr: Freedom, d: NDArray[np.float64], direction: int) -> NDArray[np.float64]:
    v = np.zeros(len(fr.knots0[direction]))
    v[fr.knot_index[direction]] = d[fr.block(2 + direction)]
    return v


def _isotonic_fixed(v: NDArray[np.float64], fixed: NDArray[np.bool_]) -> NDArray[np.float64]:
    """Non-decreasing least-squares fit of ``v`` with ``fixed`` entries held at 0 (PAV)."""
    blocks: list[list[float]] = []  # [sum, count, is_fixed, length]
    for val, fx in zip(v, fixed, strict=True):
        blocks.append([0.0 if fx else float(val), 1.0, bool(fx), 1])
        while len(blocks) > 1:
            left, right = blocks[-2], blocks[-1]
            ml = 0.0 if left[2] else left[0] / left[1]
            mr = 0.0 if right[2] else right[0] / right[1]
            if ml <= mr:
                break
            blocks[-2:] = [
                [left[0] + right[0], left[1] + right[1], left[2] or right[2], left[3] + right[3]]
            ]
    out = []
    for s, c, fx, n in blocks:
        out.extend([0.0 if fx else s / c] * int(n))
    return np.asarray(out)


def tune_direction(
    fr: Freedom,
    x: NDArray[np.float64],
    d: NDArray[np.float64],
    *,
    weight_floor: float,
    knot_gap: float,
    active_tol: float = 1e-12,
) -> NDArray[np.float64]:
    """Tune a direction for the hard constraints (Xie & Qin Sec. 5.3).

    Parameters
    ----------
    fr : Freedom
    x : ndarray, shape (n_free,)
        Current (feasible) free variables.
    d : ndarray, shape (n_free,)
        Direction to tune.
    weight_floor : float
        ``epsilon``: weights stay ``>= weight_floor``.
    knot_gap : float
        Floor gap between adjacent knots, relative to the domain length.
    active_tol : float
        A constraint is active when its slack is at most ``active_tol``
        (relative to the weight floor or domain length; absolute below 1).

    Returns
    -------
    ndarray, shape (n_free,)
        The tuned direction: no active weight decreases, no active knot pair closes.
    """
    d = np.array(d, dtype=np.float64)
    bw = fr.block(1)
    w = x[bw]
    dw = d[bw]
    dw[(w - weight_floor <= active_tol * max(1.0, weight_floor)) & (dw < 0)] = 0.0
    d[bw] = dw
    for direction in range(len(fr.knot_index)):
        idx = fr.knot_index[direction]
        if len(idx) == 0:
            continue
        k0 = fr.knots0[direction]
        t = k0.copy()
        t[idx] = x[fr.block(2 + direction)]
        p = fr.degrees[direction]
        length = k0[len(k0) - p - 1] - k0[p]
        floor = knot_gap_floor(k0, p, knot_gap)
        active = np.diff(t) - floor <= active_tol * max(1.0, length)
        v = _knot_velocity(fr, d, direction)
        fixed = np.ones(len(t), dtype=bool)
        fixed[idx] = False
        # collision detection: maximal chains of active pairs; tune each chain
        i = 0
        n = len(active)
        while i < n:
            if not active[i]:
                i += 1
                continue
            j = i
            while j < n and active[j]:
                j += 1
            sl = slice(i, j + 1)  # knots i..j joined by active pairs
            if np.any(v[i:j] > v[i + 1 : j + 1]):  # inverse-movement detection
                v[sl] = _isotonic_fixed(v[sl], fixed[sl])  # averaging
            i = j
        d[fr.block(2 + direction)] = v[idx]
    return d


def step_bound(
    fr: Freedom,
    x: NDArray[np.float64],
    d: NDArray[np.float64],
    *,
    weight_floor: float,
    knot_gap: float,
) -> float:
    """Largest feasible step along ``d`` (Xie & Qin Sec. 5.3).

    ``min_i (t_{i+1} - t_i - floor_i) / (d_i - d_{i+1})`` over adjacent knot
    pairs with ``d_i > d_{i+1}`` (``d = 0`` for a fixed knot) and
    ``min_i (w_i - epsilon) / (-d_i)`` over weights with ``d_i < 0``;
    ``inf`` when nothing bounds the step.

    Parameters
    ----------
    fr : Freedom
    x, d : ndarray, shape (n_free,)
        Feasible point and direction.
    weight_floor, knot_gap : float

    Returns
    -------
    float
    """
    bound = math.inf
    bw = fr.block(1)
    w, dw = x[bw], d[bw]
    neg = dw < 0
    if np.any(neg):
        bound = min(bound, float(np.min(np.maximum(w[neg] - weight_floor, 0.0) / -dw[neg])))
    for direction, (left, right, gap, floor) in enumerate(fr.knot_pairs(x, knot_gap=knot_gap)):
        del direction
        dl = np.where(left >= 0, d[np.maximum(left, 0)], 0.0)
        dr = np.where(right >= 0, d[np.maximum(right, 0)], 0.0)
        closing = dl > dr
        if np.any(closing):
            slack = np.maximum(gap[closing] - floor[closing], 0.0)
            bound = min(bound, float(np.min(slack / (dl[closing] - dr[closing]))))
    return bound


def project(
    fr: Freedom, x: NDArray[np.float64], *, weight_floor: float, knot_gap: float
) -> NDArray[np.float64]:
    """Clamp ``x`` onto the feasible set (removes rounding at the step bound).

    Parameters
    ----------
    fr : Freedom
    x : ndarray, shape (n_free,)
    weight_floor, knot_gap : float

    Returns
    -------
    ndarray, shape (n_free,)
    """
    x = np.array(x, dtype=np.float64)
    bw = fr.block(1)
    x[bw] = np.maximum(x[bw], weight_floor)
    for direction, idx in enumerate(fr.knot_index):
        if len(idx) == 0:
            continue
        k0 = fr.knots0[direction]
        floor = knot_gap_floor(k0, fr.degrees[direction], knot_gap)
        t = k0.copy()
        t[idx] = x[fr.block(2 + direction)]
        free = np.zeros(len(t), dtype=bool)
        free[idx] = True
        for i in range(len(t) - 2, -1, -1):
            if free[i]:
                t[i] = min(t[i], t[i + 1] - floor[i])
        for i in range(1, len(t)):
            if free[i]:
                t[i] = max(t[i], t[i - 1] + floor[i - 1])
        x[fr.block(2 + direction)] = t[idx]
    return x


def nonfinite(f: float, g: NDArray[np.float64]) -> str:
    """``""`` when the energy ``f`` and its gradient ``g`` are finite, else what is not.

    The optimizers stop on this reason (``converged=False``), since a NaN
    compares false with every tolerance and an infinite energy has no minimizer.

    Parameters
    ----------
    f : float
    g : ndarray, shape (n_free,)

    Returns
    -------
    str
    """
    if not math.isfinite(f):
        return f"non-finite energy ({f})"
    if g.size and not np.all(np.isfinite(g)):
        i = int(np.flatnonzero(~np.isfinite(g))[0])
        return f"non-finite gradient (entry {i} of {g.size} is {float(g[i])})"
    return ""


def _cubic_min(a: float, fa: float, da: float, b: float, fb: float, db: float) -> float:
    """Minimizer of the cubic interpolating ``f, f'`` at ``a, b`` (N&W eq. 3.59)."""
    d1 = da + db - 3.0 * (fa - fb) / (a - b)
    rad = d1 * d1 - da * db
    if rad < 0 or not math.isfinite(rad):
        return 0.5 * (a + b)
    d2 = math.copysign(math.sqrt(rad), b - a)
    den = db - da + 2.0 * d2
    if den == 0:
        return 0.5 * (a + b)
    return b - (b - a) * (db + d2 - d1) / den


def line_minimize(
    phi: Callable[[float], tuple[float, float, Any]],
    f0: float,
    d0: float,
    s0: float,
    s_max: float,
    *,
    c1: float = 1e-4,
    c2: float = 0.1,
    max_evals: int = 30,
) -> tuple[float, float, Any, int]:
    """Strong Wolfe line minimization of ``phi`` on ``[0, s_max]`` (N&W Alg. 3.5-3.6).

    ``phi(s) -> (value, derivative, payload)``; ``d0 < 0``. Sufficient decrease
    is relaxed by ``1e-12 |f0|`` so rounding near a minimum does not stall it
    (Hager & Zhang's approximate Wolfe test). Returns ``(s, f, payload,
    n_evals)``; ``s = 0`` when no decrease was found.

    Parameters
    ----------
    phi : callable
        ``phi(s) -> (value, derivative, payload)``.
    f0, d0 : float
        ``phi(0)`` and its derivative (negative).
    s0, s_max : float
        First trial step and the largest feasible one.
    c1, c2 : float
        Wolfe constants.
    max_evals : int

    Returns
    -------
    s : float
        The step (0 when no decrease was found).
    f : float
        ``phi(s)``'s value.
    payload : object
        ``phi(s)``'s payload.
    n_evals : int

    Notes
    -----
    About 65 lines of code: the bracketing and zoom phases of one strong
    Wolfe search, kept together so the bracket invariants read in one place.
    """
    slack = 1e-12 * abs(f0)
    best = (0.0, f0, None)
    n = 0

    def ok(s: float, f: float) -> bool:
        return f <= f0 + c1 * s * d0 + slack

    a, fa, da = 0.0, f0, d0
    b = min(s0, s_max)
    bracket = False
    fb = db = math.nan
    while n < max_evals:
        fb, db, pay = phi(b)
        n += 1
        if math.isfinite(fb) and fb < best[1]:
            best = (b, fb, pay)
        if not math.isfinite(fb) or not ok(b, fb) or (n > 1 and fb >= fa):
            bracket = True
            break
        if abs(db) <= -c2 * d0:
            return b, fb, pay, n
        if db >= 0:
            bracket = True
            break
        if b >= s_max:
            return b, fb, pay, n
        a, fa, da = b, fb, db
        b = min(4.0 * b, s_max)
    if not bracket:
        return best[0], best[1], best[2], n
    lo, flo, dlo = a, fa, da
    hi, fhi, dhi = b, fb, db
    while n < max_evals:
        if math.isfinite(fhi) and math.isfinite(dhi):
            t = _cubic_min(lo, flo, dlo, hi, fhi, dhi)
        else:
            t = 0.5 * (lo + hi)
        lo_, hi_ = min(lo, hi), max(lo, hi)
        margin = 0.1 * (hi_ - lo_)
        if not (lo_ + margin <= t <= hi_ - margin):
            t = 0.5 * (lo + hi)
        ft, dt, pay = phi(t)
        n += 1
        if math.isfinite(ft) and ft < best[1]:
            best = (t, ft, pay)
        if not math.isfinite(ft) or not ok(t, ft) or ft >= flo:
            hi, fhi, dhi = t, ft, dt
        else:
            if abs(dt) <= -c2 * d0:
                return t, ft, pay, n
            if dt * (hi - lo) >= 0:
                hi, fhi, dhi = lo, flo, dlo
            lo, flo, dlo = t, ft, dt
        if abs(hi - lo) <= 1e-16 * max(1.0, abs(lo)):
            break
    return best[0], best[1], best[2], n


def _line_function(
    fg: FG,
    fr: Freedom,
    x: NDArray[np.float64],
    d: NDArray[np.float64],
    s_max: float,
    opts: dict[str, float],
) -> Callable[[float], tuple[float, float, Any]]:
    """``phi(t) = (f(x + t d), f'(x + t d) . d, (x + t d, grad))``, projected at ``s_max``."""

    def phi(t: float) -> tuple[float, float, Any]:
        xt = x + t * d if t < s_max else project(fr, x + t * d, **opts)
        ft, gt = fg(xt)
        return float(ft), float(gt @ d), (xt, gt)

    return phi


def conjugate_gradient(
    fg: FG,
    x0: NDArray[np.float64],
    fr: Freedom,
    *,
    max_iterations: int,
    gtol: float,
    ftol: float,
    weight_floor: float,
    knot_gap: float,
    on_step: Callable[[NDArray[np.float64], float, float], None] | None = None,
) -> dict[str, Any]:
    """Minimize ``fg`` (value and gradient) from ``x0`` by tuned Polak-Ribiere CG.

    Parameters
    ----------
    fg : callable
        ``fg(x) -> (f, grad)`` with ``x, grad`` of shape ``(n_free,)``.
    x0 : ndarray, shape (n_free,)
        Feasible start.
    fr : Freedom
    max_iterations : int
    gtol : float
        Stop when the infinity norm of the tuned steepest descent direction is ``<= gtol``.
    ftol : float
        Stop when an accepted step lowers ``f`` by at most ``ftol * max(1, |f|)``.
    weight_floor, knot_gap : float
        See :func:`tune_direction`.
    on_step : callable, optional
        ``on_step(x, f, gnorm)`` after every accepted step.

    Returns
    -------
    dict
        ``x, f, gnorm, n_iterations, n_evaluations, stop_reason, converged,
        energy_history, gradient_norm_history``.

    Notes
    -----
    About 70 lines of code: one loop whose stop rules read in order; the
    direction (:func:`_direction`), first trial step, line search and
    Polak-Ribiere update are named steps.
    """
    opts = {"weight_floor": weight_floor, "knot_gap": knot_gap}
    x = project(fr, x0, **opts)
    f, g = fg(x)
    n_eval = 1
    s = tune_direction(fr, x, -g, **opts)
    gnorm = float(np.max(np.abs(s))) if s.size else 0.0
    hist_f, hist_g = [float(f)], [gnorm]
    d = s.copy()
    prev_step, prev_slope = 0.0, 0.0
    reason, converged, k = "maximum iterations reached", False, 0
    since_restart = 0
    while True:
        bad = nonfinite(float(f), g)
        if bad:  # never "converged": NaN compares false with every tolerance
            reason, converged = f"{bad} after {k} steps", False
            break
        if gnorm <= gtol:
            reason, converged = "gradient norm below gtol", True
            break
        if k >= max_iterations:
            break
        d, slope, s_max, since_restart = _direction(fr, x, g, d, s, since_restart, opts)
        if s_max <= 0:
            reason, converged = "no feasible descent direction", True
            break
        s0 = _first_step(prev_step, prev_slope, slope, d, s_max)
        phi = _line_function(fg, fr, x, d, s_max, opts)
        step, f_new, pay, n_ls = line_minimize(phi, float(f), slope, s0, s_max)
        n_eval += n_ls
        if step <= 0 or pay is None:
            if since_restart > 0:  # restart on steepest descent before giving up
                d, since_restart, prev_step = s.copy(), 0, 0.0
                continue
            reason, converged = "line search made no progress", gnorm <= math.sqrt(gtol)
            break
        x_new, g_new = pay
        x_new = project(fr, x_new, **opts)
        f_old = float(f)
        decrease = f_old - f_new
        x, f, g = x_new, f_new, g_new
        k += 1
        since_restart += 1
        if nonfinite(float(f), g):
            hist_f.append(float(f))
            hist_g.append(math.nan)
            gnorm = math.nan
            continue  # the check at the loop's top stops the run with the reason
        d, s, gnorm = _polak_ribiere(fr, x, g, d, s, opts)
        prev_step, prev_slope = step, slope
        hist_f.append(float(f))
        hist_g.append(gnorm)
        if on_step is not None:
            on_step(x, float(f), gnorm)
        if decrease <= ftol * abs(f_old) and gnorm > gtol:
            reason, converged = "energy change below ftol", True
            break
    return solver_result(x, float(f), gnorm, k, n_eval, reason, converged, hist_f, hist_g)


def solver_result(
    x: NDArray[np.float64],
    f: float,
    gnorm: float,
    n_iterations: int,
    n_evaluations: int,
    stop_reason: str,
    converged: bool,
    energy_history: list[float],
    gradient_norm_history: list[float],
) -> dict[str, Any]:
    """The inner solvers' result dictionary (see :func:`conjugate_gradient`).

    Parameters
    ----------
    x : ndarray, shape (n_free,)
    f, gnorm : float
    n_iterations, n_evaluations : int
    stop_reason : str
    converged : bool
    energy_history, gradient_norm_history : list of float

    Returns
    -------
    dict
    """
    return {
        "x": x,
        "f": f,
        "gnorm": gnorm,
        "n_iterations": n_iterations,
        "n_evaluations": n_evaluations,
        "stop_reason": stop_reason,
        "converged": converged,
        "energy_history": energy_history,
        "gradient_norm_history": gradient_norm_history,
    }


def _direction(
    fr: Freedom,
    x: NDArray[np.float64],
    g: NDArray[np.float64],
    d: NDArray[np.float64],
    s: NDArray[np.float64],
    since_restart: int,
    opts: dict[str, float],
) -> tuple[NDArray[np.float64], float, float, int]:
    """The tuned search direction, its slope ``g . d``, its step bound and the restart count.

    Restarts on the tuned steepest descent ``s`` when ``d`` is not a descent
    direction, after ``n_free`` steps, or when ``d`` allows no feasible step. A
    step bound ``<= 0`` even along ``s`` means no feasible descent direction.
    """
    d = tune_direction(fr, x, d, **opts)
    slope = float(g @ d)
    if slope >= 0 or since_restart >= max(fr.n_free, 1):
        d, slope, since_restart = s.copy(), float(g @ s), 0
    s_max = step_bound(fr, x, d, **opts)
    if s_max <= 0:
        d = s.copy()
        slope = float(g @ d)
        s_max = step_bound(fr, x, d, **opts)
    return d, slope, s_max, since_restart


def _first_step(
    prev_step: float, prev_slope: float, slope: float, d: NDArray[np.float64], s_max: float
) -> float:
    """The line search's first trial: the previous step scaled by the slopes (Nocedal &
    Wright eq. 3.60), else a unit move of the largest component; at most ``s_max``."""
    if prev_step > 0 and prev_slope < 0:
        s0 = prev_step * prev_slope / slope
    else:
        s0 = 1.0 / max(float(np.max(np.abs(d))), 1e-300)
    return min(s0, s_max)


def _polak_ribiere(
    fr: Freedom,
    x: NDArray[np.float64],
    g: NDArray[np.float64],
    d: NDArray[np.float64],
    s: NDArray[np.float64],
    opts: dict[str, float],
) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """``(d_new, s_new, gnorm)``: PR+ update ``d = s_new + max(0, beta) d`` on tuned directions."""
    s_new = tune_direction(fr, x, -g, **opts)
    beta = max(0.0, float(s_new @ (s_new - s)) / max(float(s @ s), 1e-300))
    d = s_new + beta * d
    gnorm = float(np.max(np.abs(s_new))) if s_new.size else 0.0
    return d, s_new, gnorm
