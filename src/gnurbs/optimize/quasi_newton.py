"""L-BFGS on a reparameterization that keeps knots ordered and weights above their floor.

The optimizer works on unconstrained variables ``z`` mapped to the free
variables ``x`` of :class:`~gnurbs.energy.freedom.Freedom`:

* control point coordinates: ``x = z``;
* weights: ``w = epsilon + exp(z)`` (always above the floor);
* knots: each maximal run of ``k`` free knots between two fixed knots ``a <
  ... < b`` is given by its ``k + 1`` gaps ``g_m = floor_m + (b - a - sum
  floor) * softmax(z_1, ..., z_k, 0)_m``, and ``t_i = a + g_0 + ... +
  g_{i-1}``, so order and the floor gap hold for every ``z``.

A start gap at its floor (a repeated free knot) is opened by ``1e-9`` of the
run's slack so that its logarithm is finite. The gradient is JAX's exact
gradient with respect to ``x``, pulled back through the map in closed form;
``scipy.optimize.minimize(method="L-BFGS-B")`` (Byrd, Lu, Nocedal & Zhu
1995) runs without bounds on ``z``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._errors import WeightError
from ..core.knots import knot_gap_floor
from ..energy.freedom import Freedom
from .cg import nonfinite, solver_result

__all__ = ["Reparameterization", "lbfgs"]


class Reparameterization:
    """The map ``z -> x`` described in the module docstring.

    Parameters
    ----------
    fr : Freedom
    x0 : ndarray, shape (n_free,)
    weight_floor : float
    knot_gap : float
        Floor gap relative to the domain length.
    """

    def __init__(
        self, fr: Freedom, x0: NDArray[np.float64], *, weight_floor: float, knot_gap: float
    ) -> None:
        self.fr = fr
        self.weight_floor = weight_floor
        w = x0[fr.block(1)]
        if np.any(w <= weight_floor):
            i = int(np.flatnonzero(w <= weight_floor)[0])
            raise WeightError(
                f"free weights must start above weight_floor={weight_floor}: got {w[i]}"
            )
        self.runs: list[list[tuple[float, float, NDArray[np.float64], int]]] = []
        z_knots = []
        for direction, idx in enumerate(fr.knot_index):
            k0 = fr.knots0[direction]
            floor_all = knot_gap_floor(k0, fr.degrees[direction], knot_gap)
            t = k0.copy()
            t[idx] = x0[fr.block(2 + direction)]
            runs = []
            free = np.zeros(len(k0), dtype=bool)
            free[idx] = True
            i = 0
            while i < len(k0):
                if not free[i]:
                    i += 1
                    continue
                j = i
                while j < len(k0) and free[j]:
                    j += 1
                a, b = float(k0[i - 1]), float(k0[j])  # fixed neighbours
                floor = floor_all[i - 1 : j]
                span = b - a - float(np.sum(floor))
                gaps = np.diff(np.concatenate([[a], t[i:j], [b]])) - floor
                gaps = np.maximum(gaps, 1e-9 * max(span, 1e-300))
                logits = np.log(gaps[:-1]) - np.log(gaps[-1])
                runs.append((a, max(span, 0.0), floor, j - i))
                z_knots.append(logits)
                i = j
            self.runs.append(runs)
        self.z0 = np.concatenate([x0[fr.block(0)], np.log(w - weight_floor), *z_knots, np.zeros(0)])

    def x_of_z(self, z: NDArray[np.float64]) -> NDArray[np.float64]:
        """Free variables ``x`` from ``z``, shape ``(n_free,)``.

        Parameters
        ----------
        z : ndarray, shape (n_free,)

        Returns
        -------
        ndarray, shape (n_free,)
        """
        return self._forward(z)[0]

    def _forward(self, z: NDArray[np.float64]) -> tuple[NDArray[np.float64], list[Any]]:
        fr = self.fr
        z = np.asarray(z, dtype=np.float64)
        x = z.copy()
        x[fr.block(1)] = self.weight_floor + np.exp(z[fr.block(1)])
        pos = int(fr.offsets[2])
        sig = []
        for runs in self.runs:
            for a, span, floor, k in runs:
                logits = np.concatenate([z[pos : pos + k], [0.0]])
                e = np.exp(logits - np.max(logits))
                sigma = e / np.sum(e)
                x[pos : pos + k] = a + np.cumsum(floor + span * sigma)[:k]
                sig.append((pos, k, span, sigma))
                pos += k
        return x, sig

    def pullback(self, z: NDArray[np.float64], g_x: NDArray[np.float64]) -> NDArray[np.float64]:
        """Gradient with respect to ``z`` from the gradient ``g_x`` with respect to ``x``.

        For a run, ``t_i = a + sum_{m < i} (floor_m + S sigma_m)`` (``i = 1..k``) and
        ``d t_i / d l_j = S sigma_j ([j < i] - sum_{m < i} sigma_m)``.

        Parameters
        ----------
        z : ndarray, shape (n_free,)
        g_x : ndarray, shape (n_free,)

        Returns
        -------
        ndarray, shape (n_free,)
        """
        fr = self.fr
        _, sig = self._forward(z)
        g = np.array(g_x, dtype=np.float64)
        bw = fr.block(1)
        g[bw] = g_x[bw] * np.exp(np.asarray(z)[bw])
        for pos, k, span, sigma in sig:
            gt = g_x[pos : pos + k]  # dE/dt_i, i = 1..k
            c = np.cumsum(sigma)[:k]  # C_i = sum_{m < i} sigma_m
            tail = np.cumsum(gt[::-1])[::-1]  # sum_{i > j} G_i for j = 0..k-1 (t_i, i >= j+1)
            g[pos : pos + k] = span * sigma[:k] * (tail - float(gt @ c))
        return g


class _NonFinite(Exception):
    """Raised inside the L-BFGS-B callbacks on a non-finite energy or gradient."""

    def __init__(self, reason: str, step: int) -> None:
        super().__init__(reason)
        self.reason, self.step = reason, step


def _stopped(
    rep: Reparameterization, z: NDArray[np.float64], exc: _NonFinite, n_eval: int
) -> dict[str, Any]:
    """The result of a run stopped by a non-finite value at ``z`` (the last finite point)."""
    return {
        "x": rep.x_of_z(z),
        "z": np.asarray(z),
        "f": math.nan,
        "gnorm": math.nan,
        "n_iterations": exc.step,
        "n_evaluations": n_eval,
        "stop_reason": f"{exc.reason} after {exc.step} steps",
        "converged": False,
        "energy_history": [],
        "gradient_norm_history": [],
    }


def lbfgs(
    fg: Callable[[NDArray[np.float64]], tuple[float, NDArray[np.float64]]],
    rep: Reparameterization,
    *,
    max_iterations: int,
    gtol: float,
    ftol: float,
    z0: NDArray[np.float64] | None = None,
    on_step: Callable[[NDArray[np.float64], float, float], None] | None = None,
) -> dict[str, Any]:
    """Minimize ``fg`` over ``z`` by L-BFGS-B (no bounds: the map keeps feasibility).

    Parameters
    ----------
    fg : callable
        ``fg(x) -> (f, grad_x)`` over the free variables ``x``.
    rep : Reparameterization
    max_iterations : int
    gtol : float
        scipy's ``gtol`` on the projected gradient with respect to ``z``.
    ftol : float
        scipy's relative energy change ``ftol``.
    z0 : ndarray, optional
        Start (default ``rep.z0``).
    on_step : callable, optional
        ``on_step(x, f, gnorm)`` after every accepted step.

    Returns
    -------
    dict
        As :func:`~gnurbs.optimize.cg.conjugate_gradient`, plus ``z``.

    Notes
    -----
    About 70 lines of code: scipy's driver with the non-finite guard and the
    history callback as closures over one run's counters.
    """
    from scipy.optimize import minimize

    n_eval = [0]
    last: dict[str, Any] = {}

    def fun(z: NDArray[np.float64]) -> tuple[float, NDArray[np.float64]]:
        f, gx = fg(rep.x_of_z(z))
        n_eval[0] += 1
        g = rep.pullback(z, gx)
        bad = nonfinite(float(f), g)
        if bad:  # L-BFGS-B reports NaN (or inf) as convergence: stop here instead
            where = " at a trial point (L-BFGS-B cannot step back from it)" if hist_f else ""
            raise _NonFinite(bad + where, max(len(hist_f) - 1, 0))
        last["z"], last["g"] = np.array(z), g
        return float(f), g

    start = rep.z0 if z0 is None else z0
    hist_f: list[float] = []
    try:
        f0, g0 = fun(start)
    except _NonFinite as exc:
        return _stopped(rep, start, exc, n_eval[0])
    hist_f.append(f0)
    hist_g = [float(np.max(np.abs(g0))) if g0.size else 0.0]

    def callback(intermediate_result: Any) -> None:
        z = np.asarray(intermediate_result.x)
        f = float(intermediate_result.fun)
        g = last["g"] if np.array_equal(z, last["z"]) else fun(z)[1]
        gn = float(np.max(np.abs(g))) if z.size else 0.0
        hist_f.append(f)
        hist_g.append(gn)
        if on_step is not None:
            on_step(rep.x_of_z(z), f, gn)

    if start.size == 0:
        res_x, msg, ok, nit = start, "no free variables", True, 0
    else:
        try:
            res = minimize(
                fun,
                start,
                jac=True,
                method="L-BFGS-B",
                callback=callback,
                options={"maxiter": max_iterations, "gtol": gtol, "ftol": ftol, "maxcor": 20},
            )
        except _NonFinite as exc:
            out = _stopped(rep, last["z"], exc, n_eval[0])
            out["energy_history"], out["gradient_norm_history"] = hist_f, hist_g
            return out
        res_x, msg, ok, nit = res.x, str(res.message), bool(res.success), int(res.nit)
    f, g = fun(res_x)
    gnorm = float(np.max(np.abs(g))) if g.size else 0.0
    if not ok and "ABNORMAL" in msg and gnorm <= math.sqrt(gtol):
        # the line search ran out of representable progress at a point whose gradient is
        # already small: the same rule as the conjugate gradient's line-search stop
        ok, msg = True, f"{msg} (line search at rounding level, |grad| {gnorm:.3g})"
    out = solver_result(rep.x_of_z(res_x), f, gnorm, nit, n_eval[0], msg, ok, hist_f, hist_g)
    return {**out, "z": np.asarray(res_x)}
