"""Energy-based optimization of curves and surfaces (Xie & Qin 2001, Sec. 3.4, 5.2-5.3, 6).

A module, as :mod:`scipy.optimize` is: :func:`minimize` (re-exported as
:func:`gnurbs.minimize`) minimizes any scalar JAX-traceable
``energy(geometry)`` over the free control points, weights and knots of a
:class:`~gnurbs.Curve` or :class:`~gnurbs.Surface`, keeping the hard
constraints (weights above a floor, knots non-decreasing with the end knots
fixed) after every accepted step, and optionally equality constraints
``c(geometry) = 0`` by an augmented Lagrangian. Methods: ``"cg"``, the paper's
tuned Polak-Ribiere conjugate gradient (:mod:`.cg`), and ``"lbfgs"``, L-BFGS
on a reparameterization that makes the hard constraints automatic
(:mod:`.quasi_newton`). The model of free variables is in :mod:`.freedom`,
the result type in :mod:`.result`.

Deprecated: calling the module, ``gnurbs.optimize(energy, geometry, ...)``,
and the name ``gnurbs.optimize.optimize`` still work for one release with a
:class:`DeprecationWarning`; use :func:`minimize`.

Examples
--------
>>> import jax.numpy as jnp, numpy as np
>>> import gnurbs
>>> c = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]])
>>> energy = lambda g: jnp.sum(g.evaluate(jnp.linspace(0, 1, 9))[:, 1] ** 2)
>>> r = gnurbs.optimize.minimize(energy, c, free={"control_points": np.array([False, True, False])})
>>> bool(r.converged and abs(r.geometry.control_points[1, 1]) < 1e-8)
True
"""

from __future__ import annotations

import sys
import time
import types
import warnings
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._config import require_x64
from .._errors import WeightError
from .cg import conjugate_gradient
from .checks import diagnose, validate_constraints, validate_options
from .constraints import compiled_jacobian, compiled_objective, project
from .freedom import Freedom
from .quasi_newton import Reparameterization, lbfgs
from .result import OptimizeResult, Progress, Report

__all__ = ["minimize", "OptimizeResult", "Progress", "Report", "Freedom"]


def minimize(
    energy: Callable[[Any], Any],
    geometry: Any,
    *,
    free: dict[str, Any] | None = None,
    constraints: Sequence[Callable[[Any], Any]] = (),
    method: str = "cg",
    cyclic: bool | tuple[bool, ...] | None = None,
    max_iterations: int = 500,
    gtol: float = 1e-10,
    ftol: float = 1e-15,
    weight_floor: float = 1e-4,
    knot_gap: float = 1e-6,
    ctol: float = 1e-10,
    max_outer: int = 30,
    penalty: float = 10.0,
    callback: Callable[[Any], None] | None = None,
    record: bool = False,
    monitor: Callable[[Progress], None] | None = None,
    stop: Callable[[], bool] | None = None,
) -> OptimizeResult:
    """Minimize ``energy`` over the free variables of ``geometry``.

    Parameters
    ----------
    energy : callable
        ``energy(geometry) -> scalar``, traceable by JAX (it may call
        ``evaluate``, ``derivatives``, any :mod:`gnurbs.energy` functional).
    geometry : Curve or Surface
        The start.
    free : dict, optional
        ``{"control_points": True | mask, "weights": True | mask, "knots": True |
        mask}``; a missing key means fixed; ``None`` frees control points and
        weights. End knots are never free (see :mod:`.freedom`).
    constraints : sequence of callable
        Equality constraints ``c(geometry) -> residual array``, e.g.
        :func:`gnurbs.energy.point_constraint`; imposed by an augmented
        Lagrangian (:mod:`.constraints`).
    method : {"cg", "lbfgs"}
        Tuned Polak-Ribiere conjugate gradient (the paper's) or L-BFGS on the
        reparameterization.
    cyclic : bool or tuple of bool, optional
        Closed directions whose wrapped control rows and cyclic knots stay tied
        (Xie & Qin Fig. 9, ``u_i = u_{i+n}``; see :mod:`.freedom`). ``None``
        detects them (knots cyclic and the last ``degree`` rows repeating the
        first), ``False`` unties everything.
    max_iterations : int
        Accepted steps per inner solve.
    gtol : float
        Gradient (infinity norm) tolerance of the inner solves.
    ftol : float
        Relative energy change tolerance.
    weight_floor : float
        ``epsilon``: every free weight stays ``>= weight_floor`` (strictly
        above for ``"lbfgs"``).
    knot_gap : float
        Adjacent knots that involve a free knot keep a gap of at least
        ``knot_gap`` times the domain length (or their initial gap if smaller),
        so they never cross and no multiplicity grows (a knot vector stays
        valid: no multiplicity above ``degree + 1``). Must be positive.
    ctol : float
        Constraint violation (infinity norm) tolerance.
    max_outer : int
        Augmented Lagrangian outer iterations.
    penalty : float
        Initial penalty ``mu``.
    callback : callable, optional
        ``callback(geometry)`` after every accepted step (NumPy geometry).
    record : bool
        Keep every accepted iterate in ``result.iterates``.
    monitor : callable, optional
        ``monitor(progress)`` after every accepted step with a
        :class:`~gnurbs.optimize.result.Progress` (geometry, energy without the
        penalty terms, gradient norm, constraint violation).
    stop : callable, optional
        ``stop() -> bool``, asked before every evaluation and after every
        accepted step; ``True`` ends the run at the last accepted iterate
        (``stop_reason`` ``"stopped"``; no final projection).

    Returns
    -------
    OptimizeResult
    """
    require_x64()
    validate_options(
        energy=energy,
        method=method,
        max_iterations=max_iterations,
        gtol=gtol,
        ftol=ftol,
        weight_floor=weight_floor,
        knot_gap=knot_gap,
        ctol=ctol,
        max_outer=max_outer,
        penalty=penalty,
        callback=callback,
    )
    t0 = time.perf_counter()
    constraints = validate_constraints(constraints, geometry)
    fr = Freedom(geometry, free, cyclic=cyclic)
    start = fr.geometry
    x = fr.pack(start)
    w = x[fr.block(1)]
    if np.any(w < weight_floor):
        i = int(np.flatnonzero(w < weight_floor)[0])
        raise WeightError(
            f"free weights must start at or above weight_floor={weight_floor}: got {w[i]}"
        )
    vg, res_fn = compiled_objective(energy, constraints, start)
    t_res = time.perf_counter()
    m = int(np.shape(res_fn(_leaf_arrays(fr, x)))[0]) if constraints else 0
    t_res = time.perf_counter() - t_res  # the residuals' compilation, with constraints
    lam = np.zeros(m)
    mu = float(penalty) if m else 0.0
    iterates: list[Any] = []
    n_eval = 0

    last = [x, 0]  # last accepted iterate, accepted steps so far

    def on_step(xk: NDArray[np.float64], f: float, gnorm: float) -> None:
        last[0], last[1] = xk, last[1] + 1
        if record or callback is not None or monitor is not None:
            g = fr.unpack_np(xk)
            if record:
                iterates.append(g)
            if callback is not None:
                callback(g)
            if monitor is not None:
                c = np.asarray(res_fn(_leaf_arrays(fr, xk))) if m else np.zeros(0)
                e = f - float(lam @ c) - 0.5 * mu * float(c @ c)
                v = float(np.max(np.abs(c))) if m else 0.0
                monitor(Progress(g, last[1] + n_it, e, f, gnorm, v))
        if stop is not None and stop():
            raise _Stopped

    first_call: list[float] = []

    def fg(xk: NDArray[np.float64]) -> tuple[float, NDArray[np.float64]]:
        if stop is not None and stop():
            raise _Stopped
        t = time.perf_counter()
        f, grads = vg(_leaf_arrays(fr, xk), lam, mu)
        out = float(f), fr.gather(grads)
        if not first_call:  # tracing and compilation happen here (unless cached)
            first_call.append(time.perf_counter() - t)
        return out

    n_proj = 0
    first_jac: list[float] = []

    def projector(xk: NDArray[np.float64]) -> tuple[NDArray[np.float64], float, int]:
        jac = compiled_jacobian(constraints, start)

        def residual(xx: NDArray[np.float64]) -> NDArray[np.float64]:
            return np.asarray(res_fn(_leaf_arrays(fr, xx)), dtype=np.float64)

        def jacobian(xx: NDArray[np.float64]) -> NDArray[np.float64]:
            t = time.perf_counter()
            rows = jac(_leaf_arrays(fr, xx))
            if not first_jac:  # its tracing and compilation, as for the first fg call
                first_jac.append(time.perf_counter() - t)
            return np.stack(
                [fr.gather(tuple(None if r is None else r[i] for r in rows)) for i in range(m)]
            )

        def feasible(xx: NDArray[np.float64]) -> bool:
            w_ok = bool(np.all(xx[fr.block(1)] >= weight_floor))
            gaps = fr.knot_pairs(xx, knot_gap=knot_gap)
            return w_ok and all(bool(np.all(g >= fl * (1 - 1e-9))) for _, _, g, fl in gaps)

        return project(xk, residual=residual, jacobian=jacobian, feasible=feasible, ctol=ctol)

    rep = None
    z = None
    opts = {"max_iterations": max_iterations, "gtol": gtol, "ftol": ftol}
    hist_f: list[float] = []
    hist_g: list[float] = []
    n_it, n_outer, viol, prev_viol = 0, 0, 0.0, np.inf
    out: dict[str, Any] = {}
    stopped = False
    for n_outer in range(1, max_outer + 1):  # noqa: B007
        last[1] = 0
        try:
            if method == "cg":
                out = conjugate_gradient(
                    fg, x, fr, weight_floor=weight_floor, knot_gap=knot_gap, on_step=on_step, **opts
                )
            else:
                if rep is None:
                    rep = Reparameterization(fr, x, weight_floor=weight_floor, knot_gap=knot_gap)
                out = lbfgs(fg, rep, z0=z, on_step=on_step, **opts)
                z = out["z"]
        except _Stopped:
            stopped = True
            out = _stopped_out(last[0], last[1], out)
        x = out["x"]
        n_it += out["n_iterations"]
        n_eval += out["n_evaluations"]
        hist_f += out["energy_history"] if not hist_f else out["energy_history"][1:]
        hist_g += out["gradient_norm_history"] if not hist_g else out["gradient_norm_history"][1:]
        if not m or stopped:
            break
        c = np.asarray(res_fn(_leaf_arrays(fr, x)))
        viol = float(np.max(np.abs(c)))
        if not np.isfinite(viol):  # NaN would run every outer iteration, never converging
            out = {**out, "converged": False, "stop_reason": "non-finite constraint residual"}
            break
        if viol <= ctol:
            break
        if viol <= 1e-4:
            x_p, v_p, n_p = projector(x)
            n_proj += n_p
            if v_p <= ctol:
                x, viol = x_p, v_p
                break
        lam = lam + mu * c
        if viol > 0.25 * prev_viol:
            mu = min(mu * 10.0, 1e8 * float(penalty))
        prev_viol = viol
    if m and viol > ctol and not stopped:
        x_p, v_p, n_p = projector(x)
        n_proj += n_p
        if v_p < viol:
            x, viol = x_p, v_p
    result_geometry = fr.finish(x)
    e_val, _ = vg(_leaf_arrays(fr, x), np.zeros(m), 0.0)
    viol = float(np.max(np.abs(np.asarray(res_fn(_leaf_arrays(fr, x)))))) if m else 0.0
    converged = bool(out["converged"]) and viol <= ctol
    reason = out["stop_reason"]
    if reason.startswith("non-finite"):
        converged = False
        term = diagnose(energy, constraints, fr.unpack_np(x))
        reason = f"{reason}: {term}" if term else reason
    if m and viol > ctol:
        reason = f"{reason}; constraint violation {viol:.3g} above ctol after {n_outer} outer"
    report = Report(
        method=method,
        energy_history=hist_f,
        gradient_norm_history=hist_g,
        gradient_norm=float(out["gnorm"]),
        time=time.perf_counter() - t0,
        stop_reason=reason,
        constraint_violation=viol,
        n_evaluations=n_eval,
        n_outer=n_outer if m else 0,
        first_evaluation_time=t_res + sum(first_call[:1] + first_jac[:1]),
    )
    return OptimizeResult(
        geometry=result_geometry,
        energy=float(e_val),
        converged=converged,
        n_iterations=n_it,
        report=report,
        iterates=iterates,
    )


class _Stopped(Exception):
    """Raised inside a run when ``stop()`` returns True."""


def _stopped_out(x: NDArray[np.float64], n: int, prev: dict[str, Any]) -> dict[str, Any]:
    """The inner solver's result dictionary for a run stopped at ``x`` after ``n`` steps."""
    return {
        "x": x,
        "n_iterations": n,
        "n_evaluations": 0,
        "energy_history": [],
        "gradient_norm_history": [],
        "gnorm": prev.get("gnorm", float("nan")),
        "converged": False,
        "stop_reason": "stopped",
    }


def _leaf_arrays(fr: Freedom, x: NDArray[np.float64]) -> tuple[Any, ...]:
    cp, w, knots = fr._arrays(x, np)
    return (cp, w, *knots)


_DEPRECATION = (
    "calling gnurbs.optimize(...) (or gnurbs.optimize.optimize) is deprecated and will be "
    "removed in the next release; use gnurbs.minimize(...) (gnurbs.optimize.minimize)"
)


class _CallableModule(types.ModuleType):
    """This module's class: calling it (the old function) forwards to :func:`minimize`."""

    def __call__(self, *args: Any, **kwargs: Any) -> OptimizeResult:
        warnings.warn(_DEPRECATION, DeprecationWarning, stacklevel=2)
        return minimize(*args, **kwargs)


def __getattr__(name: str) -> Any:
    """The deprecated name ``optimize`` (the old function), resolved lazily."""
    if name == "optimize":
        return _deprecated_optimize_entry
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _deprecated_optimize_entry(*args: Any, **kwargs: Any) -> OptimizeResult:
    """Deprecated: ``gnurbs.optimize.optimize`` is :func:`minimize`."""
    warnings.warn(_DEPRECATION, DeprecationWarning, stacklevel=2)
    return minimize(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
