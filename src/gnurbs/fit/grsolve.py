"""The one least-squares driver of the 2nd GNURBS fits (GR-Bezier / GR-NURBS, eq. 36, 50-51).

:func:`gnurbs.fit.fit_gr` (curves) and :func:`gnurbs.fit.fit_gr_surface`
(surfaces) differ only in their bases; both hand this module the same
problem on the flattened elevated basis:

- ``nb``: the non-rational elevated basis at the samples, shape ``(m, n_new)``
  (``N_i`` or ``N_I N_J``);
- ``lam``: the elevation operator ``W = lam @ w^z`` (eq. 31), shape ``(n_new, n_f)``;
- the samples ``z``, their weights ``sw`` and the start heights with the fixed ones.

The unknowns ``p = [Z_free, theta_free]`` with ``w^z = exp(theta)`` (positive)
and the middle ``theta`` held at 0 (``w^z`` is defined up to a common factor)
minimize ``sum (sw (z_hat - z))^2`` with ``z_hat = sum N W Z / sum N W``
(eq. 33-36) and the analytic Jacobian

    dz/dZ_i = R^_i = N_i W_i / D,   dz/dw^z_k = sum_i N_i (Z_i - z_hat) / D * Lambda_ik  (eq. 50)

by :func:`scipy.optimize.least_squares` (dense Jacobian: Levenberg-Marquardt,
or a trust region with exact steps when there are fewer samples than unknowns),
and beyond :data:`~gnurbs.fit.linear.DENSE_LIMIT` by
:func:`gnurbs.fit.sparse_lm.bounded_sparse_lm` (Levenberg-Marquardt on the sparse
normal equations).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy import sparse

from .._errors import ParameterError
from .linear import DENSE_LIMIT, lstsq_fixed, split_fixed
from .results import SolverReport, check_positive, least_squares_report
from .sparse_lm import solve_least_squares

__all__ = ["GRSolution", "start_heights", "solve_gr", "gr_problem"]


@dataclass(frozen=True)
class GRSolution:
    """What :func:`solve_gr` found.

    Attributes
    ----------
    heights : ndarray, shape (n_new,)
        Control heights ``Z`` on the elevated basis (flattened).
    multiplier : ndarray, shape (n_f,)
        ``w^z``, positive, scaled to mean 1.
    weights : ndarray, shape (n_new,)
        ``W = lam @ w^z``.
    residual : ndarray, shape (m,)
        ``z_hat - z`` at the samples.
    report : SolverReport
    """

    heights: NDArray[np.float64]
    multiplier: NDArray[np.float64]
    weights: NDArray[np.float64]
    residual: NDArray[np.float64]
    report: SolverReport


def start_heights(
    n_new: int,
    z: NDArray[np.float64],
    sw: NDArray[np.float64],
    fixed: dict[int, float],
    *,
    initial: str,
    linear_basis: Callable[[], Any],
) -> NDArray[np.float64]:
    """The start heights: eq. 51 (``Z = 0`` but the fixed ones) or the linear fit.

    Parameters
    ----------
    n_new : int
        Size of the elevated basis.
    z, sw : ndarray, shape (m,)
        Sample heights and weights.
    fixed : dict of int to float
        Prescribed heights by flat index.
    initial : {"paper", "linear"}
    linear_basis : callable
        ``linear_basis() -> R`` of shape ``(m, n_new)``, the rational basis of
        the classically elevated geometry (``w^z = 1``), for ``"linear"``.

    Returns
    -------
    ndarray, shape (n_new,)
    """
    if initial == "linear":
        return lstsq_fixed(linear_basis(), z, fixed, row_scale=sw)
    if initial != "paper":
        raise ParameterError(f"initial must be 'paper' or 'linear': got {initial!r}")
    return split_fixed(fixed, n_new)[1]


def solve_gr(
    nb: Any,
    lam: Any,
    z: NDArray[np.float64],
    sw: NDArray[np.float64],
    z_start: NDArray[np.float64],
    fixed: dict[int, float],
    *,
    max_nfev: int,
    tol: float,
    sparse_operator: bool = False,
) -> GRSolution:
    """Solve the GR least-squares problem (module docstring) from ``z_start``.

    Parameters
    ----------
    nb : sparse array, shape (m, n_new)
        Non-rational elevated basis at the samples.
    lam : ndarray, shape (n_new, n_f)
        Elevation operator (eq. 31).
    z, sw : ndarray, shape (m,)
        Sample heights and weights.
    z_start : ndarray, shape (n_new,)
        Start heights, the fixed ones included.
    fixed : dict of int to float
        Indices of the fixed heights (their values are in ``z_start``).
    max_nfev : int
    tol : float
        ``xtol = ftol = gtol``.
    sparse_operator : bool
        Use ``lam`` as a sparse matrix inside the solver (a tensor-product
        operator is mostly zeros); the final residual uses it dense.

    Returns
    -------
    GRSolution
    """
    n_new, n_f = lam.shape
    free, _ = split_fixed(fixed, n_new)
    dense = z.size * (free.size + n_f - 1) <= DENSE_LIMIT
    lam_solver = sparse.csr_array(lam) if sparse_operator else lam
    fun, jac, unpack, p0 = gr_problem(nb, lam_solver, z, sw, z_start, free, dense=dense)
    method = "lm" if dense and z.size >= p0.size else "trf"
    if p0.size == 0:
        zz, f = z_start, np.ones(n_f)
        nfev, converged, message = 0, True, "no free unknowns"
    else:
        res = solve_least_squares(
            fun, jac, p0, dense=dense, method=method, max_nfev=max_nfev, tol=tol
        )
        zz, f = unpack(res.x)
        nfev, converged, message = int(res.nfev), bool(res.status > 0), str(res.message)
        method = method if dense else "sparse lm"
    f = f * (n_f / f.sum())
    check_positive(f, name="height_weights (w^z)")
    w = lam @ f
    residual = (nb @ (w * zz)) / (nb @ w) - z
    report = least_squares_report(f"gr ({method})", nfev, converged, message, residual, sw)
    return GRSolution(zz, f, np.asarray(w), residual, report)


def gr_problem(
    nb: Any,
    lam: Any,
    z: NDArray[np.float64],
    sw: NDArray[np.float64],
    z_start: NDArray[np.float64],
    free: NDArray[np.int64],
    *,
    dense: bool,
) -> tuple[Callable[..., Any], Callable[..., Any], Callable[..., Any], NDArray[np.float64]]:
    """Residual, analytic Jacobian, unpacking and start vector ``p0`` of the GR problem.

    Parameters
    ----------
    nb : sparse array, shape (m, n_new)
    lam : ndarray or sparse array, shape (n_new, n_f)
    z, sw : ndarray, shape (m,)
    z_start : ndarray, shape (n_new,)
    free : ndarray of int
        Flat indices of the free heights.
    dense : bool
        The Jacobian as a dense array (else sparse CSR).

    Returns
    -------
    tuple
        ``(fun, jac, unpack, p0)``: ``fun(p)`` residuals ``(m,)``, ``jac(p)``
        ``(m, p.size)``, ``unpack(p) -> (Z, w^z)``, the start ``p0``.
    """
    n_f = lam.shape[1]
    nfree = free.size
    tfree = np.setdiff1d(np.arange(n_f), [n_f // 2])  # the middle theta is the gauge

    def lam_times(f: NDArray[np.float64]) -> Any:  # Lambda diag(f)
        return lam * f[None, :] if isinstance(lam, np.ndarray) else lam @ sparse.diags_array(f)

    def unpack(p: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        zz = z_start.copy()
        zz[free] = p[:nfree]
        theta = np.zeros(n_f)
        theta[tfree] = p[nfree:]
        return zz, np.exp(theta)

    def model(p: NDArray[np.float64]) -> tuple[Any, ...]:
        zz, f = unpack(p)
        w = lam @ f
        den = nb @ w
        return zz, f, w, den, (nb @ (w * zz)) / den

    def fun(p: NDArray[np.float64]) -> NDArray[np.float64]:
        return sw * (model(p)[4] - z)

    def jac(p: NDArray[np.float64]) -> Any:
        zz, f, w, den, zh = model(p)
        rs = sparse.diags_array(sw / den)
        jz = sparse.csr_array(rs @ nb @ sparse.diags_array(w))  # R^_i, scaled
        jw = sparse.csr_array(
            rs @ nb @ sparse.diags_array(zz) - sparse.diags_array(sw * zh / den) @ nb
        )
        jf = sparse.csr_array(jw @ lam_times(f))[:, tfree]  # eq. 50 times dw/dtheta
        j = sparse.hstack([jz[:, free], jf], format="csr")
        return j.toarray() if dense else j

    p0 = np.concatenate([z_start[free], np.zeros(tfree.size)])
    return fun, jac, unpack, p0
