"""First GNURBS fit: Ma's two-step linear method for out-of-plane weights (eq. 38-49).

The height of a partially decoupled GNURBS (eq. 20) is
``z(xi) = N(xi)^T z^w / N(xi)^T w^z`` (eq. 38) with the plain B-spline basis
``N`` of the base: the base's in-plane weights play no part in the height, so
``w^z`` can change freely without moving the base curve. Multiplying out at the
samples gives the homogeneous linear system ``N z^w = Z N w^z`` (eq. 40-45):

1. eliminate ``z^w`` (normal equations eq. 46-47): ``M w^z = 0`` with ``M`` the
   Schur complement of eq. 48; ``w^z`` is the eigenvector of the smallest
   eigenvalue of ``M`` (Ma & Kruth). We compute it without forming ``M`` when
   the problem is small: ``M = B^T B`` with ``B = (I - Q Q^T) A_w`` (``Q`` an
   orthonormal basis of the ``z^w`` columns), and ``w^z`` is the last right
   singular vector of ``B``, so the condition number is not squared. Large
   (sparse) problems form ``M`` from the sparse normal equations.
2. solve eq. 43 for ``z^w`` with ``w^z`` fixed; ``z_i = z^w_i / w^z_i``.

Interpolated end (or boundary) values ``z_i = zeta_i`` are exact linear
constraints ``z^w_i = zeta_i w^z_i``: the column of ``z^w_i`` is merged into the
column of ``w^z_i``, so the system stays homogeneous and the ends are honoured
exactly by both steps.

Positivity. The smallest eigenvector is defined up to scale and sign; it is
flipped to a positive sum and scaled to mean 1. When it still has entries
``<= 0`` (mixed signs: the weights would make the denominator vanish), the
default strategy ``"qp"`` solves the bounded convex quadratic program

    min  w^T M w = |B w|^2   subject to  w_i >= min_weight,  sum_i w_i = n,

as a non-negative least-squares problem (``w = min_weight + y``, ``y >= 0``,
the equality as a heavily weighted extra row; Lawson-Hanson NNLS,
:func:`scipy.optimize.nnls`). Reasons: it minimizes the same
algebraic objective as the eigenvector (which is the unconstrained minimizer
of ``w^T M w`` on the sphere), only restricted to the positive cone, so it
returns the eigenvector itself whenever that is positive; the linear
normalization ``sum w = n`` replaces ``|w| = 1`` so that the feasible set is
convex and the QP has a unique global solution that a local solver finds;
``min_weight`` keeps the denominator of eq. 38 bounded away from 0; and the
active-set NNLS is exact and finite (a general NLP solver such as SLSQP was
tried and was slow and inaccurate on the ill-conditioned ``M`` of Table 2).
``positivity="raise"`` raises :class:`~gnurbs.WeightError` instead.

Optional polish. Ma's objective is algebraic, ``sum_s (N z^w - z_s N w)^2``,
i.e. eq. 36 weighted by the squared denominator. ``polish=True`` then
minimizes eq. 36 itself over ``z^w`` and ``w^z`` with a bounded trust-region
least-squares solver (``scipy.optimize.least_squares``, method ``"trf"``, a
Levenberg-Marquardt type method that accepts bounds) and the analytic
Jacobian; positivity by the bounds ``w^z >= min_weight`` (relative). Eq. 36 is
not convex in the weights: the polish starts from Ma's solution, from the
B-spline fit (``w^z = 1``) and from ``n_random_starts`` seeded random weight
vectors, and keeps the lowest cost.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import sparse

from .._errors import ParameterError, WeightError
from ..basis import design_matrix
from ..curve import Curve
from ..domains import lift
from .error import DEFAULT_N_GAUSS
from .linear import DENSE_LIMIT, check_samples, end_values, lstsq_fixed, make_result
from .results import SolverReport, check_positive

__all__ = ["ma_weights", "ma_solve", "rational_polish", "fit_ma"]

Positivity = Literal["qp", "raise"]


def _shape(a: Any) -> tuple[int, int]:
    """``(rows, columns)`` of a dense or sparse matrix."""
    m, n = a.shape
    return int(m), int(n)


def _split_columns(
    n_mat: sparse.csc_array,
    zbar: NDArray[np.float64],
    fixed: dict[int, float],
    sw: NDArray[np.float64],
) -> tuple[sparse.csc_array, sparse.csc_array, NDArray[np.int64]]:
    """Columns of eq. 45 with the fixed values merged: ``A_z`` (free ``z^w``) and ``A_w``."""
    n = _shape(n_mat)[1]
    idx = np.array(sorted(fixed), dtype=np.int64)
    free = np.setdiff1d(np.arange(n), idx)
    s = sparse.diags_array(sw)
    a_z = sparse.csc_array(s @ n_mat[:, free])
    shift = np.zeros(n)
    shift[idx] = [fixed[i] for i in idx]
    # column k of A_w: (zeta_k - z_s) N_k(xi_s) for fixed k, -z_s N_k(xi_s) otherwise
    a_w = sparse.csc_array(
        s @ (n_mat @ sparse.diags_array(shift) - sparse.diags_array(zbar) @ n_mat)
    )
    return a_z, a_w, free


def _schur(
    a_z: sparse.csc_array, a_w: sparse.csc_array, dense: bool
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """``(B, eigenvalues ascending, eigenvectors)`` of ``M = B^T B`` (eq. 48)."""
    if dense:
        az, aw = a_z.toarray(), a_w.toarray()
        q, _ = np.linalg.qr(az)
        b = aw - q @ (q.T @ aw)
        _, s, vt = np.linalg.svd(b, full_matrices=False)
        return b, (s**2)[::-1], vt[::-1].T
    from scipy.sparse.linalg import splu

    k = sparse.csc_array(a_z.T @ a_z)
    c = (a_z.T @ a_w).toarray()
    x = splu(k).solve(c)
    m = (a_w.T @ a_w).toarray() - c.T @ x
    m = 0.5 * (m + m.T)
    lam, vec = np.linalg.eigh(m)
    return np.sqrt(np.maximum(lam, 0.0))[:, None] * vec.T, lam, vec


def _positive_nnls(
    b: NDArray[np.float64], min_weight: float
) -> tuple[NDArray[np.float64], bool, int, str]:
    """``min |B w|^2`` s.t. ``w >= min_weight``, ``sum w = n``, by NNLS (Lawson-Hanson).

    With ``w = min_weight + y``, ``y >= 0``, the equality is appended as a row
    weighted by ``mu = 1e4 |B|_F / sqrt(n)`` (the least-squares-with-equality
    reduction of Lawson & Hanson, ch. 22); the active-set NNLS solver is exact
    and finite. The result is rescaled to ``sum w = n``.
    """
    from scipy.optimize import nnls

    n = b.shape[1]
    scale = float(np.linalg.norm(b)) or 1.0
    bs = b / scale
    mu = 1e4 / np.sqrt(n)
    a = np.vstack([bs, mu * np.ones((1, n))])
    rhs = np.concatenate([-bs @ np.full(n, min_weight), [mu * n * (1.0 - min_weight)]])
    y, _ = nnls(a, rhs, maxiter=50 * n)
    w = min_weight + y
    w *= n / w.sum()
    return w, True, 1, "bounded QP by NNLS"


def ma_weights(
    n_mat: Any,
    zbar: NDArray[np.float64],
    fixed: dict[int, float] | None = None,
    *,
    row_scale: NDArray[np.float64] | None = None,
    positivity: Positivity = "qp",
    min_weight: float = 1e-6,
    dense: bool | None = None,
) -> tuple[NDArray[np.float64], dict[str, Any]]:
    """Step 1 of Ma's method: out-of-plane weights from ``M w = 0`` (eq. 44-49).

    Parameters
    ----------
    n_mat : sparse array, shape (m, n)
        B-spline collocation matrix ``N~`` of eq. 42.
    zbar : ndarray, shape (m,)
        Sampled heights (the diagonal of ``Z`` in eq. 41).
    fixed : dict of int to float, optional
        Prescribed control values ``z_i`` (interpolated ends).
    row_scale : ndarray, shape (m,), optional
        Square roots of per-sample weights.
    positivity : {"qp", "raise"}
        Strategy when the smallest eigenvector has mixed signs (module docstring).
    min_weight : float
        Lower bound of the QP, relative to a mean weight of 1.
    dense : bool, optional
        Force the dense (SVD) or sparse (normal equations) route.

    Returns
    -------
    w : ndarray, shape (n,)
        Strictly positive, mean 1.
    info : dict
        ``eigenvalues`` (ascending, of ``M``), ``strategy`` (``"eigenvector"`` or
        ``"qp"``), ``qp_success``, ``qp_iterations``, ``message``.
    """
    n_mat = sparse.csc_array(n_mat)
    m_rows, n = _shape(n_mat)
    sw = np.ones(m_rows) if row_scale is None else np.asarray(row_scale, dtype=np.float64)
    a_z, a_w, _ = _split_columns(n_mat, np.asarray(zbar, dtype=np.float64), fixed or {}, sw)
    if dense is None:
        dense = m_rows * (_shape(a_z)[1] + n) <= DENSE_LIMIT
    b, lam, vec = _schur(a_z, a_w, bool(dense))
    v = vec[:, 0]
    v = v * (1.0 if v.sum() >= 0 else -1.0)
    info: dict[str, Any] = {"eigenvalues": lam, "strategy": "eigenvector", "message": ""}
    if np.all(v > 0):
        w = v * (n / v.sum())
        info["iterations"] = 1
        return w, info
    if positivity == "raise":
        raise WeightError(
            f"the smallest eigenvector of M has mixed signs (min {v.min():.3g}, max "
            f"{v.max():.3g}): no positive weights; use positivity='qp'"
        )
    if positivity != "qp":
        raise ParameterError(f"positivity must be 'qp' or 'raise': got {positivity!r}")
    w, ok, nit, msg = _positive_nnls(b, min_weight)
    info.update(
        strategy="qp",
        qp_success=ok,
        iterations=nit,
        message=f"smallest eigenvector had mixed signs; bounded QP: {msg}",
    )
    return w, info


def ma_solve(
    n_mat: Any,
    zbar: NDArray[np.float64],
    fixed: dict[int, float] | None = None,
    *,
    row_scale: NDArray[np.float64] | None = None,
    positivity: Positivity = "qp",
    min_weight: float = 1e-6,
) -> tuple[NDArray[np.float64], NDArray[np.float64], dict[str, Any]]:
    """Both steps of Ma's method: ``(z, w^z, info)`` (eq. 43 and 49)."""
    fixed = fixed or {}
    w, info = ma_weights(
        n_mat, zbar, fixed, row_scale=row_scale, positivity=positivity, min_weight=min_weight
    )
    n_mat = sparse.csc_array(n_mat)
    rhs = np.asarray(zbar) * (n_mat @ w)
    zw = lstsq_fixed(n_mat, rhs, {i: v * w[i] for i, v in fixed.items()}, row_scale=row_scale)
    return zw / w, w, info


def rational_polish(
    n_mat: Any,
    zbar: NDArray[np.float64],
    z0: NDArray[np.float64],
    w0: NDArray[np.float64],
    fixed: dict[int, float] | None = None,
    *,
    row_scale: NDArray[np.float64] | None = None,
    min_weight: float = 1e-6,
    max_nfev: int = 400,
    tol: float = 1e-12,
) -> tuple[NDArray[np.float64], NDArray[np.float64], Any]:
    """Minimize eq. 36 over ``z^w`` and ``w^z`` of ``z_hat = N z^w / N w^z`` (eq. 38).

    Trust-region reflective least squares (``scipy.optimize.least_squares``,
    ``method="trf"``) in the homogeneous unknowns, which keep the problem well
    scaled when a weight tends to its bound. Analytic (sparse) Jacobian:
    ``dz_hat/dz^w_i = N_i / D``, ``dz_hat/dw_i = -N_i z_hat / D`` (plus
    ``N_i zeta_i / D`` for a prescribed value ``z_i = zeta_i``, where
    ``z^w_i = zeta_i w_i``). Positivity by the bounds
    ``w_i >= min_weight * w_g``; ``w_g``, the largest start weight, is held
    fixed (the weights are defined up to a common factor).

    Returns
    -------
    z, w : ndarray, shape (n,)
        ``w`` scaled to mean 1.
    result : scipy.optimize.OptimizeResult
    """
    from scipy.optimize import least_squares

    m_rows, n = n_mat.shape
    sw = np.ones(m_rows) if row_scale is None else np.asarray(row_scale, dtype=np.float64)
    fixed = fixed or {}
    idx = np.array(sorted(fixed), dtype=np.int64)
    free = np.setdiff1d(np.arange(n), idx)
    zeta = np.zeros(n)
    zeta[idx] = [fixed[i] for i in idx]
    nf = free.size
    dense = m_rows * (nf + n) <= DENSE_LIMIT
    nm: Any = sparse.csr_array(n_mat).toarray() if dense else sparse.csr_array(n_mat)
    w_start = np.asarray(w0, dtype=np.float64)
    gauge = int(np.argmax(w_start))
    tfree = np.setdiff1d(np.arange(n), [gauge])

    def unpack(x: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        w = w_start.copy()
        w[tfree] = x[nf:]
        zw = zeta * w
        zw[free] = x[:nf]
        return zw, w

    def fun(x: NDArray[np.float64]) -> NDArray[np.float64]:
        zw, w = unpack(x)
        return sw * ((nm @ zw) / (nm @ w) - zbar)

    def jac(x: NDArray[np.float64]) -> Any:
        zw, w = unpack(x)
        den = nm @ w
        zh = (nm @ zw) / den
        if dense:
            jz = nm * (sw / den)[:, None]
            jw = jz * (zeta[None, :] - zh[:, None])
            return np.hstack([jz[:, free], jw[:, tfree]])
        jz = sparse.csr_array(sparse.diags_array(sw / den) @ nm)
        jw = jz @ sparse.diags_array(zeta) - sparse.diags_array(zh) @ jz
        return sparse.hstack([jz[:, free], sparse.csr_array(jw)[:, tfree]], format="csr")

    zs = np.asarray(z0, dtype=np.float64) * w_start
    lo_w = min_weight * w_start[gauge]
    x0 = np.concatenate([zs[free], np.maximum(w_start[tfree], lo_w)])
    lower = np.concatenate([np.full(nf, -np.inf), np.full(tfree.size, lo_w)])
    res = least_squares(
        fun,
        x0,
        jac=jac,  # pyright: ignore[reportArgumentType]
        bounds=(lower, np.inf),
        method="trf",
        x_scale="jac",
        xtol=tol,
        ftol=tol,
        gtol=tol,
        max_nfev=max_nfev,
        tr_solver="exact" if dense else "lsmr",
    )
    zw, w = unpack(res.x)
    return zw / w, w * (n / w.sum()), res


def polish_best(
    n_mat: Any,
    z: NDArray[np.float64],
    coef: NDArray[np.float64],
    w: NDArray[np.float64],
    fixed: dict[int, float],
    sw: NDArray[np.float64],
    *,
    max_nfev: int,
    min_weight: float = 1e-6,
    n_random_starts: int = 0,
    seed: int = 0,
) -> tuple[NDArray[np.float64], NDArray[np.float64], Any, str]:
    """Polish from several starts and keep the lowest cost of eq. 36.

    Starts: Ma's solution, the B-spline fit (``w^z = 1``), and
    ``n_random_starts`` weight vectors ``exp(N(0, 1))`` drawn with ``seed``
    (with the B-spline heights). Eq. 36 is not convex in the weights.
    """
    c0 = lstsq_fixed(n_mat, z, fixed, row_scale=sw)
    rng = np.random.default_rng(seed)
    starts = [("Ma", coef, w), ("B-spline (w^z = 1)", c0, np.ones_like(w))]
    starts += [
        (f"random {k}", c0, np.exp(rng.standard_normal(w.size))) for k in range(n_random_starts)
    ]
    best: Any = None
    for name, c_start, w_start in starts:
        zz, ww, res = rational_polish(
            n_mat,
            z,
            c_start,
            w_start,
            fixed,
            row_scale=sw,
            min_weight=min_weight,
            max_nfev=max_nfev,
        )
        if best is None or res.cost < best[2].cost:
            best = (zz, ww, res, name)
    return best


def fit_ma(
    base: Curve,
    u: ArrayLike,
    values: ArrayLike,
    *,
    exact: Callable[[NDArray], NDArray] | None = None,
    sample_weights: ArrayLike | None = None,
    fix_ends: bool = True,
    positivity: Positivity = "qp",
    min_weight: float = 1e-6,
    polish: bool = False,
    max_nfev: int = 400,
    n_random_starts: int = 0,
    seed: int = 0,
    n_gauss: int = DEFAULT_N_GAUSS,
) -> Any:
    """Fit a height over a fixed base curve with the 1st GNURBS (Ma's method, eq. 38-49).

    Parameters
    ----------
    base : Curve
        Fixed B-spline or NURBS base curve; its knots and degree define ``N~``.
    u, values : array_like, shape (m,)
        Samples ``xi_s`` and heights ``z_s``.
    exact : callable, optional
        Exact height ``z(xi)`` (end values, eq. 52).
    sample_weights : array_like, shape (m,), optional
    fix_ends : bool
        Interpolate the end values exactly.
    positivity : {"qp", "raise"}
        See the module docstring.
    min_weight : float
        Lower weight bound of the QP (mean weight 1).
    polish : bool
        Follow with the nonlinear minimization of eq. 36 (module docstring),
        started from Ma's solution and from the B-spline fit; the lower cost wins.
    max_nfev : int
        Function evaluations of the polish (per start).
    n_random_starts, seed : int
        Extra seeded random starts of the polish (see :func:`polish_best`).
    n_gauss : int

    Returns
    -------
    FitResult
        ``geometry`` is :func:`gnurbs.domains.lift` of the base: weights
        ``[w^xy, ..., w^z]``; the base coordinates are untouched.

    Examples
    --------
    A height of the form (38) is recovered with its weights:

    >>> from gnurbs.domains import quarter_circle
    >>> base = quarter_circle(1.0, degree=2, n_spans=2)
    >>> wz = np.array([1.0, 2.0, 0.5, 1.5])
    >>> target = lift(base, [0.0, 1.0, 3.0, 2.0], height_weights=wz)
    >>> u = np.linspace(0, 1, 30)
    >>> res = fit_ma(base, u, target.evaluate(u)[:, 2])
    >>> bool(np.allclose(res.height_weights / res.height_weights[0], wz))
    True
    """
    x, z, sw = check_samples(u, values, sample_weights, base.domain)
    n_mat = design_matrix(np.asarray(base.knots), base.degree, x)
    fixed: dict[int, float] = {}
    if fix_ends:
        z0, z1 = end_values(x, z, base.domain, exact)
        fixed = {0: z0, base.n_ctrl - 1: z1}
    coef, w, info = ma_solve(
        n_mat, z, fixed, row_scale=sw, positivity=positivity, min_weight=min_weight
    )
    check_positive(w)
    method, iters, converged, msg = "ma", int(info.get("iterations", 1)), True, info["message"]
    if info["strategy"] == "qp":
        converged = bool(info.get("qp_success", False))
    extra: dict[str, Any] = {"ma_strategy": info["strategy"], "eigenvalues": info["eigenvalues"]}
    if polish:
        coef, w, res, start = polish_best(
            n_mat,
            z,
            coef,
            w,
            fixed,
            sw,
            max_nfev=max_nfev,
            min_weight=min_weight,
            n_random_starts=n_random_starts,
            seed=seed,
        )
        check_positive(w)
        method, iters, converged = "ma+polish", int(res.nfev), bool(res.status > 0)
        msg = (msg + "; " if msg else "") + f"polish from the {start} start: {res.message}"
        extra["polish_start"] = start
    n_csr = sparse.csr_array(n_mat)
    residual = (n_csr @ (w * coef)) / (n_csr @ w) - z
    geometry = lift(base, coef, height_weights=w)
    report = SolverReport(
        method=method,
        iterations=iters,
        converged=converged,
        message=msg,
        cost=float(0.5 * np.sum((sw * residual) ** 2)),
    )
    return make_result(geometry, w, residual, z, exact, report, n_gauss, extra)
