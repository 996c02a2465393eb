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
(:mod:`.quasi_newton`). The model of free variables is :class:`gnurbs.energy.freedom.Freedom`,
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
from ..energy.freedom import Freedom
from .cg import conjugate_gradient
from .checks import diagnose, validate_constraints, validate_options
from .constraints import compiled_jacobian, compiled_objective, project
from .quasi_newton import Reparameterization, lbfgs
from .result import OptimizeResult, Progress, Report

__all__ = ["minimize", "OptimizeResult", "Progress", "Report", "Freedom"]

RUN_LEVEL = 2
"""XLA optimization level of every evaluation of a run (:class:`gnurbs.energy.compiled.Stage`).

A run evaluates its objective tens to thousands of times, so it uses the optimized
executables throughout (about 3x faster to run than the fast-compile level 0), from the
first evaluation to the final energy: one level for the whole run, so its result never
depends on what ran before. The two levels differ in the last bits, and a run that started
at level 0 followed another path on the bottle's knot step (`gnurbs sculpt bottle-two-step`:
curvature variation 58.5 after step 2, against 48.2 at level 2 throughout).
"""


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
        weights. End knots are never free (see :mod:`gnurbs.energy.freedom`).
    constraints : sequence of callable
        Equality constraints ``c(geometry) -> residual array``, e.g.
        :func:`gnurbs.energy.point_constraint`; imposed by an augmented
        Lagrangian (:mod:`.constraints`).
    method : {"cg", "lbfgs"}
        Tuned Polak-Ribiere conjugate gradient (the paper's) or L-BFGS on the
        reparameterization.
    cyclic : bool or tuple of bool, optional
        Closed directions whose wrapped control rows and cyclic knots stay tied
        (Xie & Qin Fig. 9, ``u_i = u_{i+n}``; see :mod:`gnurbs.energy.freedom`). ``None``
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

    Notes
    -----
    Over 80 lines only by this docstring (17 documented options): the body
    validates, then runs the named steps of ``_Run`` (``inner``,
    ``outer_loop``, ``project``, ``result``).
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
    run = _Run(
        energy,
        constraints,
        Freedom(geometry, free, cyclic=cyclic),
        weight_floor=weight_floor,
        knot_gap=knot_gap,
        penalty=penalty,
        hooks=(callback, record, monitor, stop),
    )
    x, out, n_outer = run.outer_loop(
        method, max_outer=max_outer, ctol=ctol, options=(max_iterations, gtol, ftol)
    )
    return run.result(x, out, method=method, n_outer=n_outer, ctol=ctol, t0=t0)


class _Run:
    """The state of one :func:`minimize` run, in named steps.

    The augmented Lagrangian's multipliers ``lam`` and penalty ``mu``, the
    counters and the histories live here; :meth:`outer_loop` runs the inner
    solver (:func:`~gnurbs.optimize.cg.conjugate_gradient` or
    :func:`~gnurbs.optimize.quasi_newton.lbfgs`) per outer iteration and
    :meth:`result` builds the :class:`OptimizeResult`.
    """

    def __init__(
        self,
        energy: Callable[[Any], Any],
        constraints: Sequence[Callable[[Any], Any]],
        fr: Freedom,
        *,
        weight_floor: float,
        knot_gap: float,
        penalty: float,
        hooks: tuple[Any, bool, Any, Any],
    ) -> None:
        self.energy, self.constraints, self.fr = energy, constraints, fr
        self.weight_floor, self.knot_gap, self.penalty = weight_floor, knot_gap, penalty
        self.callback, self.record, self.monitor, self.stop = hooks
        self.start = fr.geometry
        self.x0 = np.asarray(fr.pack(self.start), dtype=np.float64)
        w = self.x0[fr.block(1)]
        if np.any(w < weight_floor):
            i = int(np.flatnonzero(w < weight_floor)[0])
            raise WeightError(
                f"free weights must start at or above weight_floor={weight_floor}: got {w[i]}"
            )
        self.vg, self.res_fn = compiled_objective(energy, constraints, self.start)
        t_res = time.perf_counter()
        self.m = int(np.shape(self.res_fn(_leaf_arrays(fr, self.x0)))[0]) if constraints else 0
        self.t_res = time.perf_counter() - t_res  # the residuals' compilation, with constraints
        self.lam = np.zeros(self.m)
        self.mu = float(penalty) if self.m else 0.0
        self.iterates: list[Any] = []
        self.n_eval = self.n_it = self.n_proj = 0
        self.last: list[Any] = [self.x0, 0]  # last accepted iterate, accepted steps so far
        self.first_call: list[float] = []
        self.first_jac: list[float] = []
        self.hist_f: list[float] = []
        self.hist_g: list[float] = []
        self.viol = 0.0

    def on_step(self, xk: NDArray[np.float64], f: float, gnorm: float) -> None:
        """After every accepted step: record, callback, monitor, stop."""
        self.last[0], self.last[1] = xk, self.last[1] + 1
        if self.record or self.callback is not None or self.monitor is not None:
            g = self.fr.unpack_np(xk)
            if self.record:
                self.iterates.append(g)
            if self.callback is not None:
                self.callback(g)
            if self.monitor is not None:
                m, lam, mu = self.m, self.lam, self.mu
                c = np.asarray(self.res_fn(_leaf_arrays(self.fr, xk))) if m else np.zeros(0)
                e = f - float(lam @ c) - 0.5 * mu * float(c @ c)
                v = float(np.max(np.abs(c))) if m else 0.0
                self.monitor(Progress(g, self.last[1] + self.n_it, e, f, gnorm, v))
        if self.stop is not None and self.stop():
            raise _Stopped

    def fg(self, xk: NDArray[np.float64]) -> tuple[float, NDArray[np.float64]]:
        """Objective (energy plus the augmented Lagrangian's terms) and its gradient over ``x``."""
        if self.stop is not None and self.stop():
            raise _Stopped
        t = time.perf_counter()
        f, grads = self.vg(_leaf_arrays(self.fr, xk), self.lam, self.mu, RUN_LEVEL)
        out = float(f), self.fr.gather(grads)
        if not self.first_call:  # tracing and compilation happen here (unless cached)
            self.first_call.append(time.perf_counter() - t)
        return out

    def residual(self, xx: NDArray[np.float64]) -> NDArray[np.float64]:
        """Stacked constraint residuals at ``xx``, shape ``(m,)``."""
        return np.asarray(self.res_fn(_leaf_arrays(self.fr, xx)), dtype=np.float64)

    def project(self, xk: NDArray[np.float64], ctol: float) -> tuple[NDArray[np.float64], float]:
        """Gauss-Newton projection onto ``c(x) = 0`` (:func:`.constraints.project`)."""
        fr, m, first_jac = self.fr, self.m, self.first_jac
        jac = compiled_jacobian(self.constraints, self.start)

        def jacobian(xx: NDArray[np.float64]) -> NDArray[np.float64]:
            t = time.perf_counter()
            rows = jac(_leaf_arrays(fr, xx))
            if not first_jac:  # its tracing and compilation, as for the first fg call
                first_jac.append(time.perf_counter() - t)
            return np.stack(
                [fr.gather(tuple(None if r is None else r[i] for r in rows)) for i in range(m)]
            )

        def feasible(xx: NDArray[np.float64]) -> bool:
            w_ok = bool(np.all(xx[fr.block(1)] >= self.weight_floor))
            gaps = fr.knot_pairs(xx, knot_gap=self.knot_gap)
            return w_ok and all(bool(np.all(g >= fl * (1 - 1e-9))) for _, _, g, fl in gaps)

        x_p, v_p, n_p = project(
            xk, residual=self.residual, jacobian=jacobian, feasible=feasible, ctol=ctol
        )
        self.n_proj += n_p
        return x_p, v_p

    def inner(self, method: str, x: NDArray[np.float64], state: dict[str, Any]) -> dict[str, Any]:
        """One inner solve from ``x``; ``state`` keeps L-BFGS's reparameterization and ``z``."""
        opts = dict(zip(("max_iterations", "gtol", "ftol"), state["options"], strict=True))
        self.last[1] = 0
        try:
            if method == "cg":
                return conjugate_gradient(
                    self.fg,
                    x,
                    self.fr,
                    weight_floor=self.weight_floor,
                    knot_gap=self.knot_gap,
                    on_step=self.on_step,
                    **opts,
                )
            if state.get("rep") is None:
                state["rep"] = Reparameterization(
                    self.fr, x, weight_floor=self.weight_floor, knot_gap=self.knot_gap
                )
            out = lbfgs(self.fg, state["rep"], z0=state.get("z"), on_step=self.on_step, **opts)
            state["z"] = out["z"]
            return out
        except _Stopped:
            state["stopped"] = True
            return _stopped_out(self.last[0], self.last[1], state.get("out", {}))

    def outer_loop(
        self, method: str, *, max_outer: int, ctol: float, options: tuple[int, float, float]
    ) -> tuple[NDArray[np.float64], dict[str, Any], int]:
        """Augmented Lagrangian outer iterations (Nocedal & Wright Alg. 17.4, simplified).

        Returns the final ``x``, the last inner result and the outer count.
        """
        x, m = self.x0, self.m
        state: dict[str, Any] = {"options": options, "stopped": False, "out": {}}
        out: dict[str, Any] = {}
        n_outer, prev_viol = 0, np.inf
        for n_outer in range(1, max_outer + 1):  # noqa: B007
            out = state["out"] = self.inner(method, x, state)
            x = out["x"]
            self._accumulate(out)
            if not m or state["stopped"]:
                break
            c = self.residual(x)
            self.viol = viol = float(np.max(np.abs(c)))
            if not np.isfinite(viol):  # NaN would run every outer iteration, never converging
                out = {**out, "converged": False, "stop_reason": "non-finite constraint residual"}
                break
            if viol <= ctol:
                break
            if viol <= 1e-4:
                x_p, v_p = self.project(x, ctol)
                if v_p <= ctol:
                    x, self.viol = x_p, v_p
                    break
            self.lam = self.lam + self.mu * c
            if viol > 0.25 * prev_viol:
                self.mu = min(self.mu * 10.0, 1e8 * float(self.penalty))
            prev_viol = viol
        if m and self.viol > ctol and not state["stopped"]:
            x_p, v_p = self.project(x, ctol)
            if v_p < self.viol:
                x, self.viol = x_p, v_p
        return x, out, n_outer

    def _accumulate(self, out: dict[str, Any]) -> None:
        """Counters and histories of one inner solve (the start of later solves dropped)."""
        self.n_it += out["n_iterations"]
        self.n_eval += out["n_evaluations"]
        self.hist_f += out["energy_history"] if not self.hist_f else out["energy_history"][1:]
        g_hist = out["gradient_norm_history"]
        self.hist_g += g_hist if not self.hist_g else g_hist[1:]

    def result(
        self,
        x: NDArray[np.float64],
        out: dict[str, Any],
        *,
        method: str,
        n_outer: int,
        ctol: float,
        t0: float,
    ) -> OptimizeResult:
        """The validated geometry, the energy without penalty terms, and the report."""
        fr, m = self.fr, self.m
        result_geometry = fr.finish(x)
        e_val, _ = self.vg(_leaf_arrays(fr, x), np.zeros(m), 0.0, RUN_LEVEL)
        viol = float(np.max(np.abs(self.residual(x)))) if m else 0.0
        converged = bool(out["converged"]) and viol <= ctol
        reason = out["stop_reason"]
        if reason.startswith("non-finite"):
            converged = False
            term = diagnose(self.energy, self.constraints, fr.unpack_np(x))
            reason = f"{reason}: {term}" if term else reason
        if m and viol > ctol:
            reason = f"{reason}; constraint violation {viol:.3g} above ctol after {n_outer} outer"
        report = Report(
            method=method,
            energy_history=self.hist_f,
            gradient_norm_history=self.hist_g,
            gradient_norm=float(out["gnorm"]),
            time=time.perf_counter() - t0,
            stop_reason=reason,
            constraint_violation=viol,
            n_evaluations=self.n_eval,
            n_outer=n_outer if m else 0,
            first_evaluation_time=self.t_res + sum(self.first_call[:1] + self.first_jac[:1]),
        )
        return OptimizeResult(
            geometry=result_geometry,
            energy=float(e_val),
            converged=converged,
            n_iterations=self.n_it,
            report=report,
            iterates=self.iterates,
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
    cp, w, knots = fr.leaves(np.asarray(x, dtype=np.float64))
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
