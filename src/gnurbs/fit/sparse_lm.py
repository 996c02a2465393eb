"""Bounded Levenberg-Marquardt on sparse normal equations, for large height fits.

:func:`scipy.optimize.least_squares` offers, for a sparse Jacobian, only the
iterative LSMR trust-region solver. On the surface fits of
:mod:`gnurbs.fit.surfaces` (``10^5`` samples, ``2 x 1600`` unknowns) LSMR
needs thousands of products per step and the polish did not finish 30
evaluations in a minute. The Jacobian of eq. 36 has ``2 (p + 1)(q + 1)``
non-zeros per row, so ``J^T J`` has the sparsity of the normal matrix of
the linear fit and one sparse factorization per step is cheap.

Method: Levenberg-Marquardt with Marquardt's diagonal scaling
(``(J^T J + mu diag(J^T J)) p = -J^T r``), Nielsen's damping update, and box
constraints by the projected-active-set rule of bound-constrained Newton
methods (Bertsekas 1982): unknowns at a bound whose gradient points out of
the box are held, the step is computed for the others and projected onto the
box; the model reduction is evaluated for the projected step. Stops on
``ftol`` (relative cost decrease), ``xtol`` (relative step) or ``gtol``
(infinity norm of the projected gradient, relative to its start value).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy import sparse
from scipy.optimize import OptimizeResult

__all__ = ["bounded_sparse_lm", "solve_least_squares"]


def _solve_spd(a: sparse.csc_array, b: NDArray[np.float64]) -> NDArray[np.float64]:
    from scipy.sparse.linalg import splu

    lu = splu(a, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True})
    return np.asarray(lu.solve(b), dtype=np.float64)


def bounded_sparse_lm(
    fun: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    jac: Callable[[NDArray[np.float64]], Any],
    x0: NDArray[np.float64],
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
    *,
    max_nfev: int = 100,
    ftol: float = 1e-12,
    xtol: float = 1e-12,
    gtol: float = 1e-12,
) -> OptimizeResult:
    """Minimize ``0.5 |fun(x)|^2`` s.t. ``lower <= x <= upper`` with a sparse Jacobian.

    Parameters
    ----------
    fun : callable
        Residual, ``(n,) -> (m,)``.
    jac : callable
        Sparse Jacobian, ``(n,) -> (m, n)``.
    x0, lower, upper : ndarray, shape (n,)
        Start (projected onto the box) and bounds (``+-inf`` allowed).
    max_nfev : int
        Residual evaluations.
    ftol, xtol, gtol : float
        Stopping tolerances (module docstring).

    Returns
    -------
    scipy.optimize.OptimizeResult
        ``x``, ``cost``, ``fun``, ``nfev``, ``njev``, ``status`` (0: evaluation
        limit, 1: gtol, 2: ftol, 3: xtol, as in ``least_squares``),
        ``message``, ``active_mask`` (-1 at lower, +1 at upper), ``optimality``.

    Notes
    -----
    About 60 lines of code: one damped loop; the step on the unheld unknowns
    is :func:`_step`.
    """
    x = np.clip(np.asarray(x0, dtype=np.float64), lower, upper)
    r = fun(x)
    cost = 0.5 * float(r @ r)
    nfev, njev, status = 1, 0, 0
    j = sparse.csr_array(jac(x))
    njev += 1
    mu, nu = 1e-3, 2.0
    g0: float | None = None
    while True:
        g = np.asarray(j.T @ r, dtype=np.float64)
        pg = x - np.clip(x - g, lower, upper)
        opt = float(np.abs(pg).max()) if pg.size else 0.0
        g0 = opt if g0 is None else g0
        if opt <= gtol * max(g0, 1e-300):
            status = 1
            break
        if nfev >= max_nfev:
            break
        x_new, s, predicted = _step(j, g, x, lower, upper, mu)
        r_new = fun(x_new)
        nfev += 1
        cost_new = 0.5 * float(r_new @ r_new)
        rho = (cost - cost_new) / predicted if predicted > 0 else -1.0
        if rho > 1e-4 and np.all(np.isfinite(r_new)):
            small_f = cost - cost_new <= ftol * cost
            small_x = float(np.linalg.norm(s)) <= xtol * (xtol + float(np.linalg.norm(x)))
            x, r, cost = x_new, r_new, cost_new
            j = sparse.csr_array(jac(x))
            njev += 1
            mu *= max(1.0 / 3.0, 1.0 - (2.0 * rho - 1.0) ** 3)
            nu = 2.0
            if small_f or small_x:
                status = 2 if small_f else 3
                break
        else:
            mu *= nu
            nu *= 2.0
            if float(np.linalg.norm(s)) <= xtol * (xtol + float(np.linalg.norm(x))):
                status = 3
                break
    active = np.zeros(x.size, dtype=np.int64)
    active[x <= lower] = -1
    active[x >= upper] = 1
    out = {"x": x, "cost": cost, "fun": r, "nfev": nfev, "njev": njev, "status": status}
    return OptimizeResult(
        **out, success=status > 0, message=_MESSAGES[status], active_mask=active, optimality=opt
    )


_MESSAGES = {
    0: "The maximum number of function evaluations is exceeded.",
    1: "`gtol` termination condition is satisfied.",
    2: "`ftol` termination condition is satisfied.",
    3: "`xtol` termination condition is satisfied.",
}


def _step(
    j: sparse.csr_array,
    g: NDArray[np.float64],
    x: NDArray[np.float64],
    lower: NDArray[np.float64],
    upper: NDArray[np.float64],
    mu: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    """One damped step ``(J^T J + mu diag(J^T J)) p = -g`` on the unheld unknowns, projected.

    Unknowns at a bound whose gradient points out of the box are held
    (Bertsekas 1982). Returns the trial point, the projected step and the
    model's predicted cost decrease.
    """
    held = ((x <= lower) & (g > 0)) | ((x >= upper) & (g < 0))
    free = np.flatnonzero(~held)
    jtj = sparse.csc_array(j.T @ j)
    d = jtj.diagonal()
    d = np.where(d > 0, d, 1.0)
    a = sparse.csc_array(jtj[free][:, free] + sparse.diags_array(mu * d[free]))
    step = np.zeros_like(x)
    step[free] = -_solve_spd(a, g[free])
    x_new = np.clip(x + step, lower, upper)
    s = x_new - x
    js = j @ s
    return x_new, s, -(float(g @ s) + 0.5 * float(js @ js))


def solve_least_squares(
    fun: Callable[[NDArray[np.float64]], NDArray[np.float64]],
    jac: Callable[[NDArray[np.float64]], Any],
    x0: NDArray[np.float64],
    *,
    dense: bool,
    method: str,
    max_nfev: int,
    tol: float,
    bounds: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None,
) -> OptimizeResult:
    """The nonlinear least-squares solve of every height fit (Ma's polish, GR).

    Dense Jacobian: :func:`scipy.optimize.least_squares` (``"lm"``, or
    ``"trf"`` with exact trust-region steps), ``x_scale="jac"``. Sparse: for
    a sparse Jacobian ``least_squares`` offers only LSMR trust-region steps,
    far too slow at ``10^5`` samples, so :func:`bounded_sparse_lm` solves
    instead (the module docstring).

    Parameters
    ----------
    fun : callable
        Residual, ``(n,) -> (m,)``.
    jac : callable
        Jacobian, ``(n,) -> (m, n)``: dense when ``dense``, else sparse.
    x0 : ndarray, shape (n,)
    dense : bool
    method : {"lm", "trf"}
        The dense route's method (``"lm"`` takes no bounds).
    max_nfev : int
    tol : float
        ``xtol = ftol = gtol``.
    bounds : (ndarray, ndarray), optional
        ``(lower, upper)``, each shape ``(n,)``; none by default.

    Returns
    -------
    scipy.optimize.OptimizeResult
    """
    from scipy.optimize import least_squares

    tols = {"xtol": tol, "ftol": tol, "gtol": tol, "max_nfev": max_nfev}
    if not dense:
        inf = np.full(x0.size, np.inf)
        lower, upper = (-inf, inf) if bounds is None else bounds
        return bounded_sparse_lm(fun, jac, x0, lower, upper, **tols)
    opts: dict[str, Any] = {} if method == "lm" else {"tr_solver": "exact"}
    if bounds is not None:
        opts["bounds"] = bounds
    return least_squares(
        fun,
        x0,
        jac=jac,  # pyright: ignore[reportArgumentType]
        method=method,  # pyright: ignore[reportArgumentType]
        x_scale="jac",
        **tols,
        **opts,
    )
