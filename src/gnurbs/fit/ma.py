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
   problems (``n_samples * n_unknowns > DENSE_LIMIT``, the switch of
   :mod:`gnurbs.fit.linear`) never form ``M``: ``M`` is the Schur complement
   of the sparse normal matrix ``G = [A_z A_w]^T [A_z A_w]``, one sparse LU
   of ``G`` gives ``M^{-1}`` as an operator, and shift-invert Lanczos
   (ARPACK) returns the smallest eigenpairs. The cost is that of a sparse
   factorization of the banded ``G`` (linear in the samples; for a surface,
   that of a 2-D grid matrix), not ``O(n^3)``. The normal equations square the
   condition number: on well-conditioned problems both routes agree to
   rounding (``~1e-12``), but when the gap ``lambda_2`` of ``M`` is near
   ``eps * |G|`` the sparse eigenvector is only accurate to
   ``eps |G| / lambda_2`` (the dense route keeps ``eps sqrt(|G| / lambda_2)``).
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
:func:`scipy.optimize.nnls`) on the dense route, and by a primal active-set
method on the sparse ``G`` (one factorization, one solve per working-set
change) on the sparse route. Reasons: it minimizes the same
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
Jacobian; positivity by the ratio bound ``min w^z / max w^z >= min_weight``
(a compact box, see :func:`rational_polish`). Eq. 36 is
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

from .._errors import OperationError, ParameterError, WeightError
from .._guards import expect_type
from ..core.basis import design_matrix
from ..core.curve import Curve
from ..domains import lift
from .error import DEFAULT_N_GAUSS
from .linear import DENSE_LIMIT, check_samples, end_values, lstsq_fixed, make_result, split_fixed
from .results import FitResult, check_positive, least_squares_report
from .sparse_lm import solve_least_squares

__all__ = ["ma_weights", "ma_solve", "ma_solve_shared", "ma_fit_solve", "rational_polish", "fit_ma"]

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
    free, shift = split_fixed(fixed, _shape(n_mat)[1])
    s = sparse.diags_array(sw)
    a_z = sparse.csc_array(s @ n_mat[:, free])
    # column k of A_w: (zeta_k - z_s) N_k(xi_s) for fixed k, -z_s N_k(xi_s) otherwise
    a_w = sparse.csc_array(
        s @ (n_mat @ sparse.diags_array(shift) - sparse.diags_array(zbar) @ n_mat)
    )
    return a_z, a_w, free


def _schur_factor(a_z: sparse.csc_array, a_w: sparse.csc_array) -> NDArray[np.float64]:
    """``B = (I - Q Q^T) A_w``, ``M = B^T B`` (eq. 48), ``Q`` an orthonormal basis of ``A_z``."""
    az, aw = a_z.toarray(), a_w.toarray()
    q, _ = np.linalg.qr(az)
    return aw - q @ (q.T @ aw)


def _schur_dense(
    blocks: list[NDArray[np.float64]],
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """``(B, eigenvalues ascending, eigenvectors)`` of ``M = sum_j B_j^T B_j``, by one SVD.

    One block ``B_j`` per fitted column (one for a GNURBS coordinate, all
    coordinates for shared weights): stacked, ``M = B^T B``.
    """
    b = blocks[0] if len(blocks) == 1 else np.vstack(blocks)
    _, s, vt = np.linalg.svd(b, full_matrices=False)
    return b, (s**2)[::-1], vt[::-1].T


def _bordered_blocks(
    n_mat: sparse.csc_array,
    zbar: NDArray[np.float64],
    fixed: dict[int, float],
    sw: NDArray[np.float64],
) -> tuple[sparse.csr_array, sparse.csr_array, sparse.csr_array]:
    """Blocks ``K``, ``C``, ``H`` of :func:`_bordered` for one fitted column."""
    free, shift = split_fixed(fixed, _shape(n_mat)[1])
    nc = sparse.csr_array(n_mat)
    nt = sparse.csr_array(nc.T)
    d0 = sw**2
    p0, p1, p2 = (
        sparse.csr_array(nt @ (sparse.diags_array(d) @ nc)) for d in (d0, d0 * zbar, d0 * zbar**2)
    )
    ds = sparse.diags_array(shift)
    k = sparse.csr_array(p0[free][:, free])
    c = sparse.csr_array(sparse.csr_array(p0 @ ds - p1)[free])
    h = sparse.csr_array(ds @ p0 @ ds - ds @ p1 - p1 @ ds + p2)
    return k, c, h


def _bordered(
    n_mat: sparse.csc_array,
    columns: list[tuple[NDArray[np.float64], dict[int, float]]],
    sw: NDArray[np.float64],
) -> tuple[sparse.csc_array, int]:
    """Sparse normal matrix ``G = [A_z A_w]^T [A_z A_w]`` (eq. 46-47) and ``n_free``.

    Assembled from three products with the pattern of ``N^T N``
    (``P_k = N^T diag(s^2 z^k) N``): ``K = P_0[f, f]``,
    ``C = (P_0 D - P_1)[f, :]``, ``H = D P_0 D - D P_1 - P_1 D + P_2`` with
    ``D = diag(zeta)`` the prescribed values (zero where free) and ``f`` the
    free indices, so ``A_z``, ``A_w`` are never built. Several columns sharing
    the weights (``columns``: ``(zbar_j, fixed_j)``) give the block matrix
    ``[[K_1, 0, C_1], [0, K_2, C_2], [C_1^T, C_2^T, H_1 + H_2]]``: the ``z^w_j``
    of each column, then the common ``w``.
    """
    parts = [_bordered_blocks(n_mat, z, f, sw) for z, f in columns]
    d = len(parts)
    rows: list[list[Any]] = []
    for j, (k, c, _) in enumerate(parts):
        rows.append([k if i == j else None for i in range(d)] + [c])
    h = parts[0][2]
    for part in parts[1:]:
        h = h + part[2]
    rows.append([part[1].T for part in parts] + [h])
    nf = sum(_shape(part[0])[0] for part in parts)
    return sparse.csc_array(sparse.block_array(rows)), int(nf)


def _factor(g: sparse.csc_array) -> Any:
    """Sparse LU of the (symmetric positive definite) normal matrix, Cholesky-like.

    SuperLU with the symmetric minimum-degree ordering of ``G`` and no pivoting
    (``diag_pivot_thresh=0``, symmetric mode): stable for a positive definite
    matrix, and partial pivoting would destroy the fill-reducing ordering (on
    the ``40 x 40`` surface of the benchmark: 6.1e6 instead of 7.4e5 non-zeros).
    """
    from scipy.sparse.linalg import splu

    try:
        return splu(
            g,
            permc_spec="MMD_AT_PLUS_A",
            diag_pivot_thresh=0.0,
            options={"SymmetricMode": True},
        )
    except RuntimeError as exc:  # "Factor is exactly singular"
        raise OperationError(
            f"the samples do not determine the {_shape(g)[0]} unknowns of Ma's method "
            f"(normal matrix singular: {exc}); add samples in every knot span"
        ) from exc


def _schur_sparse(
    g: sparse.csc_array, nf: int, k: int = 2
) -> tuple[NDArray[np.float64], NDArray[np.float64], str]:
    """The ``k`` smallest eigenpairs of ``M`` (eq. 48) without forming ``M``.

    ``M = H - C^T K^{-1} C`` is the Schur complement of the ``K`` block of the
    sparse normal matrix ``G = [[K, C], [C^T, H]]`` (``K = A_z^T A_z``,
    ``C = A_z^T A_w``, ``H = A_w^T A_w``), so ``(M + delta I)^{-1} y`` is the
    ``w`` block of the solution of ``(G + diag(0, delta I)) x = [0; y]``: one
    sparse LU factorization (SuperLU) of ``G`` shifted by ``delta > 0`` gives
    the shift-invert operator of ARPACK's Lanczos method
    (:func:`scipy.sparse.linalg.eigsh`, ``sigma = -delta``). The shift keeps the
    bordered matrix nonsingular when ``M`` is (a height of the form (38) makes
    ``M w = 0``); it does not change the eigenvectors. ``delta = 1e-14 max
    diag(H)`` is small so that eigenvalues of ``M`` near rounding do not
    cluster in the shift-inverted spectrum (``1e-12`` took 13 000 Lanczos
    steps on a 320-weight curve). The start vector is ``ones``
    (deterministic).

    Returns
    -------
    lam : ndarray, shape (k,)
        Smallest eigenvalues of ``M``, ascending (``k`` clipped to ``n - 1``).
    vec : ndarray, shape (n, k)
    message : str
    """
    from scipy.sparse.linalg import LinearOperator, eigsh

    n = _shape(g)[0] - nf
    h_diag = g.diagonal()[nf:]
    delta = 1e-14 * float(h_diag.max() if h_diag.size else 1.0) or 1e-300
    shift = np.concatenate([np.zeros(nf), np.full(n, delta)])
    lu = _factor(sparse.csc_array(g + sparse.diags_array(shift)))

    def opinv(y: NDArray[np.float64]) -> NDArray[np.float64]:
        rhs = np.concatenate([np.zeros(nf), np.asarray(y, dtype=np.float64).reshape(-1)])
        return lu.solve(rhs)[nf:]

    op = LinearOperator((n, n), matvec=opinv, dtype=np.float64)  # pyright: ignore[reportCallIssue]
    k = max(1, min(k, n - 1))
    lam, vec = eigsh(op, k=k, sigma=-delta, which="LM", OPinv=op, v0=np.ones(n), tol=0)
    order = np.argsort(lam)
    msg = f"sparse shift-invert Lanczos on the Schur complement ({n} weights, nnz(LU) "
    msg += f"{lu.L.nnz + lu.U.nnz})"
    return np.asarray(lam)[order], np.asarray(vec)[:, order], msg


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


def _positive_sparse(
    g: sparse.csc_array, nf: int, min_weight: float
) -> tuple[NDArray[np.float64], bool, int, str]:
    """The bounded QP of :func:`_positive_nnls` by a primal active-set method on sparse ``G``.

    ``min_w w^T M w = min_{t, w} x^T G x`` with ``x = (t, w)`` and ``G`` the
    sparse normal matrix of :func:`_bordered` (``M`` is its Schur complement),
    so the QP is ``min x^T G x`` s.t. ``w_i >= min_weight``, ``sum w = n``.
    Primal active-set method (Nocedal & Wright, Algorithm 16.3): every
    equality-constrained subproblem ``min y^T G y`` s.t. ``E^T y = r`` (the sum
    row and the working bounds) is solved as ``y = G^{-1} E (E^T G^{-1} E)^{-1} r``
    with one sparse LU of ``G`` (SuperLU) and one cached solve per constraint,
    so the cost is one factorization plus one solve per working-set change.
    Exact and finite like the NNLS of the dense route, but on the normal
    equations (condition number squared). ``G`` is factored with the shift
    ``diag(0, delta I)`` of :func:`_schur_sparse` (``M + delta I`` for ``M``):
    near-exact data make ``M``, hence ``G``, singular.
    """
    n = _shape(g)[0] - nf
    h_diag = g.diagonal()[nf:]
    delta = 1e-14 * float(h_diag.max() if h_diag.size else 1.0) or 1e-300
    lu = _factor(sparse.csc_array(g + sparse.diags_array(np.r_[np.zeros(nf), np.full(n, delta)])))
    cache: dict[int, NDArray[np.float64]] = {}

    def column(j: int) -> NDArray[np.float64]:  # G^{-1} e_j; j = -1: the sum row
        if j not in cache:
            e = np.zeros(nf + n)
            e[nf:] = 1.0 if j < 0 else 0.0
            if j >= 0:
                e[nf + j] = 1.0
            cache[j] = lu.solve(e)
        return cache[j]

    def subproblem(work: list[int]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        cons = [-1, *work]
        zmat = np.column_stack([column(j) for j in cons])
        et_z = np.vstack([zmat[nf:].sum(axis=0), zmat[nf + np.asarray(work, dtype=np.int64)]])
        r = np.concatenate([[float(n)], np.full(len(work), min_weight)])
        mult = np.asarray(np.linalg.solve(0.5 * (et_z + et_z.T), r), dtype=np.float64)
        return np.asarray(zmat @ mult, dtype=np.float64), mult[1:]

    x = np.concatenate([np.zeros(nf), np.ones(n)])
    work: list[int] = []
    nit, ok = 0, False
    for nit in range(1, 4 * n + 10):  # noqa: B007 (the count is returned)
        y, nu = subproblem(work)
        p = y[nf:] - x[nf:]
        inactive = np.setdiff1d(np.arange(n), work)
        blocking = inactive[p[inactive] < 0]
        ratio = (x[nf + blocking] - min_weight) / -p[blocking]
        if blocking.size and ratio.min() < 1.0:
            k = int(np.argmin(ratio))
            x = x + max(float(ratio[k]), 0.0) * (y - x)
            x[nf + blocking[k]] = min_weight
            work.append(int(blocking[k]))
            continue
        x = y
        if not work or nu.min() >= -1e-12 * max(float(np.abs(nu).max()), 1e-300):
            ok = True
            break
        work.pop(int(np.argmin(nu)))
    w = np.maximum(x[nf:], min_weight)
    w *= n / w.sum()
    return (
        w,
        ok,
        nit,
        f"bounded QP by a sparse active-set method ({len(work)} weights at the bound)",
    )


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
        Force the dense (QR + SVD) or sparse (normal equations, shift-invert
        Lanczos, no ``M`` formed) route; default dense while
        ``n_samples * n_unknowns <= DENSE_LIMIT`` (module docstring).

    Returns
    -------
    w : ndarray, shape (n,)
        Strictly positive, mean 1.
    info : dict
        ``eigenvalues`` (ascending, of ``M``: all on the dense route, the two
        smallest on the sparse route), ``route``, ``strategy``
        (``"eigenvector"`` or ``"qp"``), ``qp_success``, ``iterations`` (1, or the
        QP's working-set steps), ``message``.
    """
    n_mat = sparse.csc_array(n_mat)
    zbar = np.asarray(zbar, dtype=np.float64)
    return _weights(n_mat, [(zbar, fixed or {})], row_scale, positivity, min_weight, dense)


def _weights(
    n_mat: sparse.csc_array,
    columns: list[tuple[NDArray[np.float64], dict[int, float]]],
    row_scale: NDArray[np.float64] | None,
    positivity: Positivity,
    min_weight: float,
    dense: bool | None,
) -> tuple[NDArray[np.float64], dict[str, Any]]:
    """:func:`ma_weights` for one or several columns sharing the weights."""
    m_rows, n = _shape(n_mat)
    sw = np.ones(m_rows) if row_scale is None else np.asarray(row_scale, dtype=np.float64)
    if dense is None:
        unknowns = n + sum(n - len(f) for _, f in columns)
        dense = n < 3 or m_rows * len(columns) * unknowns <= DENSE_LIMIT
    lam, vec, route, bounded_qp = _eigen(n_mat, columns, sw, dense=dense)
    v = vec[:, 0]
    v = v * (1.0 if v.sum() >= 0 else -1.0)
    info: dict[str, Any] = {
        "eigenvalues": lam,
        "strategy": "eigenvector",
        "message": "",
        "route": route,
    }
    if np.all(v > 0):
        w = v * (n / v.sum())
        info["iterations"] = 1
        return w, info
    w_null = _positive_null_vector(lam, vec, min_weight)
    if w_null is not None:
        info.update(strategy="null space", iterations=1)
        info["message"] = "smallest eigenvector had mixed signs; a positive null vector of M"
        return w_null, info
    if positivity == "raise":
        raise WeightError(
            f"the smallest eigenvector of M has mixed signs (min {v.min():.3g}, max "
            f"{v.max():.3g}): no positive weights; use positivity='qp'"
        )
    if positivity != "qp":
        raise ParameterError(f"positivity must be 'qp' or 'raise': got {positivity!r}")
    w, ok, nit, msg = bounded_qp(min_weight)
    info.update(
        strategy="qp",
        qp_success=ok,
        iterations=nit,
        message=f"smallest eigenvector had mixed signs; bounded QP: {msg}",
    )
    return w, info


#: eigenvalues of ``M`` within this fraction of the largest count as its null space
NULL_SPACE = 1e-20


def _positive_null_vector(
    lam: NDArray[np.float64], vec: NDArray[np.float64], min_weight: float
) -> NDArray[np.float64] | None:
    """The most positive weights in a multiple null space of ``M``, or None.

    Exactly representable data can make ``M`` singular with a null space of
    dimension ``k > 1`` (a tensor-product GNURBS coordinate that depends on
    one parameter only: any ``a_i b_j`` with the right ``b`` is exact), and the
    eigensolver returns an arbitrary, possibly mixed-sign, basis of it. When
    the eigenvalues ``lam_1..lam_k`` are below ``NULL_SPACE * lam_max``, the
    linear program ``max s`` s.t. ``V c >= s``, ``sum V c = n`` (HiGHS, over
    the ``k`` coefficients ``c``) gives the null vector whose smallest weight
    is largest; it is returned when that weight is at least ``min_weight``
    (mean 1). One eigenvalue, or all eigenvalues known only in part (the
    sparse route), give None (the bounded QP follows).
    """
    from scipy.optimize import linprog

    n = vec.shape[0]
    if lam.size < n or lam.size < 2:
        return None
    k = int(np.sum(lam <= lam[0] + NULL_SPACE * max(float(lam[-1]), 0.0)))
    if k < 2:
        return None
    v = vec[:, :k]
    cost = np.r_[np.zeros(k), -1.0]
    a_ub = np.c_[-v, np.ones(n)]
    a_eq = np.r_[v.sum(axis=0), 0.0][None, :]
    bounds = [(None, None)] * k + [(None, 1.0)]
    res = linprog(cost, A_ub=a_ub, b_ub=np.zeros(n), A_eq=a_eq, b_eq=[float(n)], bounds=bounds)
    if res.status != 0:
        return None
    w = v @ res.x[:k]
    if not np.all(w >= min_weight):
        return None
    return np.asarray(w * (n / w.sum()), dtype=np.float64)


def _eigen(
    n_mat: sparse.csc_array,
    columns: list[tuple[NDArray[np.float64], dict[int, float]]],
    sw: NDArray[np.float64],
    *,
    dense: bool,
) -> tuple[NDArray[np.float64], NDArray[np.float64], str, Callable[[float], Any]]:
    """Eigenvalues and eigenvectors of ``M`` (eq. 46-48), the route, and its bounded QP.

    ``columns``: ``(zbar_j, fixed_j)`` of every column that shares the weights
    (``M = sum_j M_j``). The QP (``min_weight -> (w, ok, n_iterations,
    message)``) is the fallback when the smallest eigenvector has mixed signs:
    NNLS on the dense Schur factor, or the sparse active-set method on the
    bordered system.
    """
    if dense:
        blocks = [_schur_factor(*_split_columns(n_mat, z, f, sw)[:2]) for z, f in columns]
        b, lam, vec = _schur_dense(blocks)
        return lam, vec, "dense QR + SVD", lambda mw: _positive_nnls(b, mw)
    g, nf = _bordered(n_mat, columns, sw)
    lam, vec, route = _schur_sparse(g, nf)
    return lam, vec, route, lambda mw: _positive_sparse(g, nf, mw)


def ma_solve(
    n_mat: Any,
    zbar: NDArray[np.float64],
    fixed: dict[int, float] | None = None,
    *,
    row_scale: NDArray[np.float64] | None = None,
    positivity: Positivity = "qp",
    min_weight: float = 1e-6,
) -> tuple[NDArray[np.float64], NDArray[np.float64], dict[str, Any]]:
    """Both steps of Ma's method: ``(z, w^z, info)`` (eq. 43 and 49).

    Parameters
    ----------
    n_mat : sparse array, shape (m, n)
        B-spline collocation matrix ``N~`` of eq. 42.
    zbar : ndarray, shape (m,)
        Sampled heights.
    fixed : dict of int to float, optional
        Prescribed control heights.
    row_scale : ndarray, shape (m,), optional
        Square roots of per-sample weights.
    positivity : {"qp", "raise"}
    min_weight : float
        See :func:`ma_weights`.

    Returns
    -------
    z : ndarray, shape (n,)
        Control heights.
    w : ndarray, shape (n,)
        Out-of-plane weights ``w^z``, positive, mean 1.
    info : dict
        As :func:`ma_weights`.
    """
    fixed = fixed or {}
    w, info = ma_weights(
        n_mat, zbar, fixed, row_scale=row_scale, positivity=positivity, min_weight=min_weight
    )
    n_mat = sparse.csc_array(n_mat)
    rhs = np.asarray(zbar) * (n_mat @ w)
    zw = lstsq_fixed(n_mat, rhs, {i: v * w[i] for i, v in fixed.items()}, row_scale=row_scale)
    return zw / w, w, info


def ma_solve_shared(
    n_mat: Any,
    values: ArrayLike,
    fixed: list[dict[int, float]] | None = None,
    *,
    row_scale: NDArray[np.float64] | None = None,
    positivity: Positivity = "qp",
    min_weight: float = 1e-6,
    dense: bool | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64], dict[str, Any]]:
    """Ma & Kruth's linear rational fit with one weight vector for all coordinates (NURBS).

    A classic NURBS ``C(t) = N(t) (w P) / N(t) w`` shares its weights between
    the coordinates, so the homogeneous systems ``N (w P_j) = Q_j N w`` of the
    coordinates (eq. 40-45, one per column of ``values``) have one ``w``:
    eliminating every column's ``z^w_j = w P_j`` leaves ``M w = 0`` with
    ``M = sum_j M_j`` the sum of the columns' Schur complements (eq. 48), whose
    smallest eigenvector (positive, or the bounded QP) is ``w`` (Ma & Kruth
    1995, Sec. 3: the combined homogeneous least-squares system). Step 2 is
    the linear least squares of every coordinate on the rational basis of
    ``w`` (:func:`gnurbs.fit.lstsq_fixed` on ``R = N diag(w) / N w``), i.e. the
    true residual ``|C(t_s) - Q_s|`` for the weights found, not the algebraic
    one. The same code as :func:`ma_solve` (one column) on the stacked
    blocks (dense: one SVD of ``[B_1; ...; B_d]``; sparse: the bordered normal
    matrix with one ``z^w`` block per column).

    Parameters
    ----------
    n_mat : sparse array, shape (m, n)
        B-spline collocation matrix.
    values : array_like, shape (m, d)
        Samples, one column per coordinate.
    fixed : list of d dicts of int to float, optional
        Prescribed control values of each coordinate (interpolated ends).
    row_scale : ndarray, shape (m,), optional
        Square roots of per-sample weights.
    positivity : {"qp", "raise"}
    min_weight : float
    dense : bool, optional
        As :func:`ma_weights`.

    Returns
    -------
    p : ndarray, shape (n, d)
        Control points.
    w : ndarray, shape (n,)
        Weights, positive, mean 1.
    info : dict
        As :func:`ma_weights`.

    Examples
    --------
    A quarter circle (weights ``1, 1/sqrt(2), 1``) from its samples:

    >>> from gnurbs.domains import quarter_circle
    >>> c = quarter_circle(1.0, degree=2)
    >>> t = np.linspace(0, 1, 20)
    >>> a = design_matrix(np.asarray(c.knots), 2, t)
    >>> p, w, _ = ma_solve_shared(a, c.evaluate(t))
    >>> np.round(w / w[0], 12).tolist()
    [1.0, 0.707106781187, 1.0]
    """
    n_mat = sparse.csc_array(n_mat)
    q = np.asarray(values, dtype=np.float64)
    if q.ndim != 2 or q.shape[0] != _shape(n_mat)[0]:
        raise ParameterError(f"values must have shape ({_shape(n_mat)[0]}, d): got {q.shape}")
    fx = fixed or [{} for _ in range(q.shape[1])]
    if len(fx) != q.shape[1]:
        raise ParameterError(f"fixed must hold one dict per column ({q.shape[1]}): got {len(fx)}")
    columns = [(q[:, j], fx[j]) for j in range(q.shape[1])]
    w, info = _weights(n_mat, columns, row_scale, positivity, min_weight, dense)
    nw = sparse.csr_array(n_mat @ sparse.diags_array(w))
    r = sparse.csr_array(sparse.diags_array(1.0 / (n_mat @ w)) @ nw)
    p = np.column_stack(
        [lstsq_fixed(r, q[:, j], fx[j], row_scale=row_scale) for j in range(q.shape[1])]
    )
    return p, w, info


def ma_fit_solve(
    n_mat: Any,
    zbar: NDArray[np.float64],
    fixed: dict[int, float],
    *,
    row_scale: NDArray[np.float64],
    positivity: Positivity,
    min_weight: float,
) -> tuple[NDArray[np.float64], NDArray[np.float64], dict[str, Any], int, bool]:
    """:func:`ma_solve` as a fit calls it: the weights checked positive, the solver's record read.

    Parameters
    ----------
    n_mat : sparse array, shape (m, n)
    zbar : ndarray, shape (m,)
    fixed : dict of int to float
    row_scale : ndarray, shape (m,)
    positivity : {"qp", "raise"}
    min_weight : float

    Returns
    -------
    z, w : ndarray, shape (n,)
    info : dict
        As :func:`ma_solve`'s.
    n_iterations : int
    converged : bool
        The QP's success for the ``"qp"`` strategy, else True.

    Raises
    ------
    WeightError
        When a weight is not finite and positive (:func:`check_positive`).
    """
    coef, w, info = ma_solve(
        n_mat, zbar, fixed, row_scale=row_scale, positivity=positivity, min_weight=min_weight
    )
    check_positive(w)
    converged = bool(info.get("qp_success", False)) if info["strategy"] == "qp" else True
    return coef, w, info, int(info.get("iterations", 1)), converged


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
    ``method="trf"``, ``x_scale="jac"``) in the homogeneous unknowns, which keep
    the problem well scaled when a weight tends to its bound. Analytic (sparse)
    Jacobian: ``dz_hat/dz^w_i = N_i / D``, ``dz_hat/dw_i = -N_i z_hat / D`` (plus
    ``N_i zeta_i / D`` for a prescribed value ``z_i = zeta_i``, where
    ``z^w_i = zeta_i w_i``).

    Positivity and compactness. The weights are defined up to a common factor.
    The start is scaled to ``max w = 1`` and every weight is boxed in
    ``[min_weight, 1]``: modulo the common factor this is exactly the ratio
    bound ``min w / max w >= min_weight``, and the feasible set is compact, so
    the minimum is attained. (Holding one weight fixed and bounding the others
    below only is not enough: when eq. 36 is smallest in the limit of a
    vanishing weight ratio, as for the rapidly varying height of Table 2 at
    ``alpha = 400``, the free weights then grow without bound along a flat
    valley and the solver stops at its evaluation limit.) The common factor
    is a null direction of the Jacobian; the trust-region step is
    regularized, so it does not drift along it.

    Solvers: beyond :data:`~gnurbs.fit.linear.DENSE_LIMIT` (samples x unknowns)
    the trust-region solver of ``least_squares`` has only LSMR for a sparse
    Jacobian, far too slow here; the sparse route uses
    :func:`gnurbs.fit.sparse_lm.bounded_sparse_lm` (Levenberg-Marquardt on the
    sparse normal equations, same bounds and tolerances).

    Parameters
    ----------
    n_mat : sparse array, shape (m, n)
    zbar : ndarray, shape (m,)
        Sampled heights.
    z0, w0 : ndarray, shape (n,)
        Start heights and weights.
    fixed : dict of int to float, optional
    row_scale : ndarray, shape (m,), optional
    min_weight : float
        Ratio bound ``min w / max w``.
    max_nfev : int
    tol : float
        ``xtol = ftol = gtol``.

    Returns
    -------
    z, w : ndarray, shape (n,)
        ``w`` scaled to mean 1.
    result : scipy.optimize.OptimizeResult
        ``active_mask`` marks the weights at the ratio bound.

    Notes
    -----
    About 50 lines of code (the rest explains the bounds); the residual and
    Jacobian are :func:`_polish_problem`.
    """
    m_rows, n = n_mat.shape
    sw = np.ones(m_rows) if row_scale is None else np.asarray(row_scale, dtype=np.float64)
    free, zeta = split_fixed(fixed or {}, n)
    nf = free.size
    dense = m_rows * (nf + n) <= DENSE_LIMIT
    nm: Any = sparse.csr_array(n_mat).toarray() if dense else sparse.csr_array(n_mat)
    w_start = np.asarray(w0, dtype=np.float64)
    w_start = np.clip(w_start / w_start.max(), min_weight, 1.0)
    fun, jac, unpack = _polish_problem(nm, zbar, zeta, free, sw, dense=dense)
    zs = np.asarray(z0, dtype=np.float64) * w_start
    x0 = np.concatenate([zs[free], w_start])
    lower = np.concatenate([np.full(nf, -np.inf), np.full(n, min_weight)])
    upper = np.concatenate([np.full(nf, np.inf), np.ones(n)])
    res = solve_least_squares(
        fun, jac, x0, dense=dense, method="trf", max_nfev=max_nfev, tol=tol, bounds=(lower, upper)
    )
    zw, w = unpack(res.x)
    return zw / w, w * (n / w.sum()), res


def _polish_problem(
    nm: Any,
    zbar: NDArray[np.float64],
    zeta: NDArray[np.float64],
    free: NDArray[np.int64],
    sw: NDArray[np.float64],
    *,
    dense: bool,
) -> tuple[Callable[..., Any], Callable[..., Any], Callable[..., Any]]:
    """Residual, analytic Jacobian and unpacking of :func:`rational_polish`'s unknowns.

    Unknowns ``x = [z^w_free, w]``; a prescribed height ``zeta_i`` gives
    ``z^w_i = zeta_i w_i``.
    """
    nf = free.size

    def unpack(x: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        w = x[nf:]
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
            return np.hstack([jz[:, free], jw])
        jz = sparse.csr_array(sparse.diags_array(sw / den) @ nm)
        jw = jz @ sparse.diags_array(zeta) - sparse.diags_array(zh) @ jz
        return sparse.hstack([jz[:, free], jw], format="csr")

    return fun, jac, unpack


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

    Parameters
    ----------
    n_mat : sparse array, shape (m, n)
    z : ndarray, shape (m,)
        Sampled heights.
    coef, w : ndarray, shape (n,)
        Ma's control heights and weights.
    fixed : dict of int to float
    sw : ndarray, shape (m,)
        Square roots of per-sample weights.
    max_nfev : int
        Evaluations per start.
    min_weight : float
    n_random_starts, seed : int

    Returns
    -------
    tuple
        ``(z, w, result, start name)`` of the lowest cost (:func:`rational_polish`).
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
) -> FitResult:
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

    Notes
    -----
    Over 80 lines only by this docstring (13 documented options): the steps
    are :func:`ma_solve` and :func:`polish_best`.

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
    expect_type(base, "base", Curve, "a gnurbs.Curve")
    x, z, sw = check_samples(u, values, sample_weights, base.domain)
    n_mat = design_matrix(np.asarray(base.knots), base.degree, x)
    ends = (0, int(base.n_ctrl) - 1)
    fixed = dict(zip(ends, end_values(x, z, base.domain, exact), strict=True)) if fix_ends else {}
    coef, w, info, iters, converged = ma_fit_solve(
        n_mat, z, fixed, row_scale=sw, positivity=positivity, min_weight=min_weight
    )
    method, msg = "ma", info["message"]
    extra: dict[str, Any] = {
        "ma_strategy": info["strategy"],
        "eigenvalues": info["eigenvalues"],
        "route": info["route"],
    }
    if polish:
        opts = {"max_nfev": max_nfev, "min_weight": min_weight}
        opts |= {"n_random_starts": n_random_starts, "seed": seed}
        coef, w, res, start = polish_best(n_mat, z, coef, w, fixed, sw, **opts)
        check_positive(w)
        method, iters, converged = "ma+polish", int(res.nfev), bool(res.status > 0)
        msg = (msg + "; " if msg else "") + f"polish from the {start} start: {res.message}"
        extra["polish_start"] = start
    n_csr = sparse.csr_array(n_mat)
    residual = (n_csr @ (w * coef)) / (n_csr @ w) - z
    geometry = lift(base, coef, height_weights=w)
    report = least_squares_report(method, iters, converged, msg, residual, sw)
    return make_result(geometry, w, residual, z, exact, report, n_gauss, extra)
