"""Result of a sculpting operation: start, result, optimizer steps and measurements."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Generic, TypeVar

from ..optimize.result import OptimizeResult

if TYPE_CHECKING:
    from ..core.curve import Curve
    from ..core.surface import Surface

G = TypeVar("G", bound="Curve | Surface")

__all__ = ["SculptResult", "Step"]


@dataclass(frozen=True)
class Step:
    """One optimizer run of an operation (an operation may chain several, e.g. Fig. 10).

    Attributes
    ----------
    name : str
        What the step does (``"control points"``, ``"knots"``...).
    result : OptimizeResult
    """

    name: str
    result: OptimizeResult


@dataclass(frozen=True)
class SculptResult(Generic[G]):
    """What a sculpting operation did.

    Attributes
    ----------
    name : str
        Operation name (the ``gnurbs sculpt`` subcommand's example name).
    description : str
        One line: what was minimized, what was free, what was fixed.
    start : Curve or Surface
        The geometry the optimizer started from.
    geometry : Curve or Surface
        The result.
    steps : list of Step
        The optimizer runs, in order.
    metrics : dict of str to float
        Measured quantities (energies before/after, distances, errors,
        constraint residuals), each key documented by the operation.
    verdict : str
        A plain sentence on what the numbers mean (empty when there is nothing to judge).
    fixed : ndarray of bool, shape (n_ctrl,) or (n_u, n_v), optional
        Control points the operation held fixed (for figures).
    reference : Curve or Surface, optional
        A reference geometry (the undeformed or exact shape) when there is one.
    color : str
        What figures colour the surface by: ``"curvature"`` or ``"weights"``.
    """

    name: str
    description: str
    start: G
    geometry: G  # the kind of geometry the operation started from
    steps: list[Step]
    metrics: dict[str, float] = field(default_factory=dict)
    verdict: str = ""
    fixed: Any = None
    reference: Curve | Surface | None = None
    color: str = "curvature"

    @property
    def n_iterations(self) -> int:
        """Accepted optimizer steps over all steps."""
        return sum(s.result.n_iterations for s in self.steps)

    @property
    def time(self) -> float:
        """Wall-clock seconds over all steps (compilation included)."""
        return sum(s.result.report.time for s in self.steps)

    @property
    def converged(self) -> bool:
        """Whether every step converged."""
        return all(s.result.converged for s in self.steps)

    @property
    def stop_reason(self) -> str:
        """Why the last optimizer step stopped (empty without steps)."""
        return self.steps[-1].result.stop_reason if self.steps else ""

    def summary(self) -> str:
        """A few lines for the terminal: description, steps, metrics, verdict.

        Returns
        -------
        str
            Newline-separated lines, no trailing newline.
        """
        lines = [f"{self.name}: {self.description}"]
        for s in self.steps:
            lines.append(f"  step {s.name}: {s.result.report}")
        for k, v in self.metrics.items():
            lines.append(f"  {k} = {v:.6g}")
        if self.verdict:
            lines.append(f"  verdict: {self.verdict}")
        return "\n".join(lines)
