"""The value every fit returns: :class:`FitResult` with a :class:`SolverReport`.

Result naming is shared with :class:`gnurbs.optimize.OptimizeResult`:
``n_iterations``, ``converged``, ``stop_reason``. The old names
``SolverReport.iterations`` and ``SolverReport.message`` are deprecated aliases
for one release.

A fit never hands back non-positive weights silently: :func:`check_positive`
raises :class:`~gnurbs.WeightError` before a result is built.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from .._errors import WeightError
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = ["SolverReport", "FitResult", "check_positive", "least_squares_report"]


@dataclass(frozen=True)
class SolverReport:
    """What the solver did.

    Attributes
    ----------
    method : str
        ``"linear"``, ``"ma"``, ``"ma+polish"``, ``"gr"`` (with the solver name).
    n_iterations : int
        Iterations (function evaluations of the nonlinear solver; 1 for a linear solve).
    converged : bool
        True when the solver met its tolerance (always True for a linear solve).
    stop_reason : str
        Solver message, plus notes such as the positivity strategy that was used.
    cost : float
        Final ``0.5 * sum(sample_weight * residual**2)`` (eq. 36).

    Examples
    --------
    >>> r = SolverReport("linear", 1, True, "solve", 0.0)
    >>> r.n_iterations, r.stop_reason
    (1, 'solve')
    """

    method: str
    n_iterations: int
    converged: bool
    stop_reason: str = ""
    cost: float = float("nan")

    @property
    def iterations(self) -> int:
        """Deprecated alias of :attr:`n_iterations` (removed in the next release)."""
        warnings.warn(_ALIAS.format("iterations", "n_iterations"), DeprecationWarning, 2)
        return self.n_iterations

    @property
    def message(self) -> str:
        """Deprecated alias of :attr:`stop_reason` (removed in the next release)."""
        warnings.warn(_ALIAS.format("message", "stop_reason"), DeprecationWarning, 2)
        return self.stop_reason


_ALIAS = "SolverReport.{} is deprecated and will be removed in the next release; use .{}"


@dataclass(frozen=True)
class FitResult:
    """Result of a height fit over a fixed curve or surface.

    Attributes
    ----------
    geometry : Curve or Surface
        The fitted object: the base coordinates (unchanged geometry and
        parameterization) plus the height as last coordinate. A NURBS for the
        linear fit and for GR-Bezier (isoparametric), a GNURBS for Ma's method.
    height_weights : ndarray, shape (n_ctrl,) or (n_u, n_v)
        Out-of-plane weights ``w^z`` (Ma), the multiplier coefficients ``w^z`` of
        eq. 28 (GR-Bezier) or ones (linear fit). Always strictly positive.
    residual : ndarray, shape (m,)
        ``z_hat(xi_s) - z_s`` at the samples.
    error : float
        Relative L2 error of eq. 52 when the exact height was given, else the
        discrete analogue over the samples (see ``error_kind``).
    error_root : float
        The variant with ``sqrt(int z^2 dGamma)`` as denominator.
    error_kind : str
        ``"eq52"`` (quadrature against the exact function) or ``"samples"``.
    report : SolverReport
    """

    geometry: Curve | Surface
    height_weights: NDArray[np.float64]
    residual: NDArray[np.float64]
    error: float
    error_root: float
    error_kind: str
    report: SolverReport
    extra: dict = field(default_factory=dict)

    @property
    def curve(self) -> Curve:
        """The fitted curve (raises ``TypeError`` for a surface fit)."""
        if not isinstance(self.geometry, Curve):
            raise TypeError("this is a surface fit: use .geometry or .surface")
        return self.geometry

    @property
    def surface(self) -> Surface:
        """The fitted surface (raises ``TypeError`` for a curve fit)."""
        if not isinstance(self.geometry, Surface):
            raise TypeError("this is a curve fit: use .geometry or .curve")
        return self.geometry

    @property
    def rms(self) -> float:
        """Root mean square of the residual."""
        return float(np.sqrt(np.mean(self.residual**2)))


def check_positive(weights: NDArray[np.float64], *, name: str = "height_weights") -> None:
    """Raise :class:`~gnurbs.WeightError` unless every weight is finite and positive.

    Parameters
    ----------
    weights : ndarray
    name : str
        How the message names the array.
    """
    w = np.asarray(weights, dtype=np.float64)
    bad = ~(np.isfinite(w) & (w > 0))
    if np.any(bad):
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        raise WeightError(
            f"fit produced a non-positive or non-finite weight: {name}[{idx}]={w[idx]!r}; "
            "weights must be positive"
        )


def least_squares_report(
    method: str,
    n_iterations: int,
    converged: bool,
    stop_reason: str,
    residual: NDArray[np.float64],
    row_scale: NDArray[np.float64],
) -> SolverReport:
    """The :class:`SolverReport` of a least-squares fit, its cost that of eq. 36.

    Parameters
    ----------
    method : str
    n_iterations : int
    converged : bool
    stop_reason : str
    residual : ndarray, shape (m,)
        ``z_hat - z`` at the samples.
    row_scale : ndarray, shape (m,)
        Square roots of the sample weights.

    Returns
    -------
    SolverReport
        ``cost = 0.5 * sum((row_scale * residual)**2)``.

    Examples
    --------
    >>> least_squares_report("linear", 1, True, "solve", np.array([3.0, 4.0]), np.ones(2)).cost
    12.5
    """
    cost = float(0.5 * np.sum((row_scale * residual) ** 2))
    return SolverReport(method, n_iterations, converged, stop_reason, cost)
