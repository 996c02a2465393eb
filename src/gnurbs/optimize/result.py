"""Result and report of an optimization run (Xie & Qin 2001, Sec. 6.2 "error controller").

One naming scheme for every result type of gnurbs (:class:`OptimizeResult`,
:class:`gnurbs.fit.SolverReport`, :class:`gnurbs.sculpt.SculptResult`):
``geometry``, ``n_iterations``, ``converged``, ``stop_reason``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Generic, NamedTuple, TypeVar

if TYPE_CHECKING:
    from ..core.curve import Curve
    from ..core.surface import Surface

G = TypeVar("G", bound="Curve | Surface")

__all__ = ["OptimizeResult", "Progress", "Report"]


@dataclass(frozen=True)
class Report:
    """What happened during a run.

    Attributes
    ----------
    method : str
        ``"cg"`` or ``"lbfgs"``.
    energy_history : list of float
        Energy at the start and after every accepted step (the objective of the
        last inner solve when constraints are present).
    gradient_norm_history : list of float
        Infinity norm of the (tuned) gradient over the free variables, same length.
    gradient_norm : float
        Its final value.
    time : float
        Wall-clock seconds, compilation included.
    stop_reason : str
        Why the run stopped.
    constraint_violation : float
        Infinity norm of the constraint residuals at the result (0 without constraints).
    n_evaluations : int
        Number of value-and-gradient evaluations.
    n_outer : int
        Augmented Lagrangian outer iterations (0 without constraints).
    first_evaluation_time : float
        Seconds of the first value-and-gradient evaluation (and, with
        constraints, of the first residual and constraint-Jacobian evaluations), which include
        JAX tracing and compilation unless the compiled functions were cached;
        ``(time - first_evaluation_time) / n_iterations`` is the time per
        iteration of the compiled run.
    """

    method: str
    energy_history: list[float]
    gradient_norm_history: list[float]
    gradient_norm: float
    time: float
    stop_reason: str
    constraint_violation: float = 0.0
    n_evaluations: int = 0
    n_outer: int = 0
    first_evaluation_time: float = 0.0

    @property
    def time_per_iteration(self) -> float:
        """Seconds per accepted step, the first (compiling) evaluation excluded."""
        n = max(len(self.energy_history) - 1, 1)
        return (self.time - self.first_evaluation_time) / n

    def __str__(self) -> str:
        e0 = self.energy_history[0] if self.energy_history else float("nan")
        e1 = self.energy_history[-1] if self.energy_history else float("nan")
        return (
            f"{self.method}: {len(self.energy_history) - 1} steps, energy {e0:.6g} -> {e1:.6g}, "
            f"|grad| {self.gradient_norm:.3g}, constraint violation "
            f"{self.constraint_violation:.3g}, {self.time:.3f} s, {self.n_evaluations} "
            f"evaluations; stopped: {self.stop_reason}"
        )


@dataclass(frozen=True)
class OptimizeResult(Generic[G]):
    """Result of :func:`gnurbs.optimize.minimize`.

    Attributes
    ----------
    geometry : Curve or Surface
        The optimized geometry (NumPy arrays, validated).
    energy : float
        ``energy(geometry)`` (the user's energy, without constraint terms).
    converged : bool
        True when a convergence test stopped the run (and, with constraints,
        the violation is below the tolerance).
    n_iterations : int
        Accepted steps, summed over outer iterations.
    report : Report
    iterates : list
        Every accepted iterate as a geometry, when ``record=True`` (else empty).
    stop_reason : str
        Why the run stopped (``report.stop_reason``).
    """

    geometry: G  # the kind of geometry the run started from
    energy: float
    converged: bool
    n_iterations: int
    report: Report
    iterates: list[G] = field(default_factory=list)

    @property
    def stop_reason(self) -> str:
        """Why the run stopped (the same as ``report.stop_reason``)."""
        return self.report.stop_reason


class Progress(NamedTuple):
    """One accepted step of a run, passed to ``minimize(..., monitor=...)``.

    Attributes
    ----------
    geometry : Curve or Surface
        The iterate (NumPy arrays).
    iteration : int
        Accepted steps so far (over all outer iterations).
    energy : float
        The energy, without the augmented Lagrangian's terms.
    objective : float
        The minimized objective (energy plus ``lam . c + mu / 2 |c|^2``).
    gradient_norm : float
        Infinity norm of the tuned gradient.
    violation : float
        ``|c|_inf`` (0 without constraints).
    """

    geometry: Any  # Curve or Surface
    iteration: int
    energy: float
    objective: float
    gradient_norm: float
    violation: float
