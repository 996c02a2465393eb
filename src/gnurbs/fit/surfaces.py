"""Height fits over a fixed tensor-product surface (Sec. 4 extended to surfaces).

The base surface ``S(u, v)`` (B-spline or NURBS, weights ``w^xy_ij``) is fixed;
the height is either on its rational basis (NURBS, linear least squares,
eq. 36-37 with ``R_ij = N_i N_j w_ij / sum N N w``) or a decoupled rational
function with its own out-of-plane weights (1st GNURBS, tensor-product eq. 38:
``z = sum N_i(u) N_j(v) z_ij w^z_ij / sum N_i N_j w^z_ij``) found by Ma's
method (:mod:`gnurbs.fit.ma`, the same code on the row-wise Kronecker
collocation matrix) and optionally polished.

The collocation matrix has ``(p + 1)(q + 1)`` non-zeros per row; the linear
fit and step 2 of Ma's method use sparse normal equations beyond
:data:`~gnurbs.fit.linear.DENSE_LIMIT`, so ``10^5`` samples on a ``40 x 40``
grid cost a sparse factorization of a ``1600 x 1600`` banded matrix. Step 1 of
Ma's method needs the smallest eigenvector of the Schur complement ``M``
(``n_u n_v`` square); beyond the same size switch it is never formed: one
sparse LU of the bordered normal matrix and shift-invert Lanczos
(:func:`gnurbs.fit.ma.ma_weights`), so the cost grows like the sparse
factorization, not like ``(n_u n_v)^3``.

Hard constraints: ``fixed={(i, j): z_ij}`` prescribes control values;
``fix_corners=True`` interpolates the four corner values (the corner control
values of a clamped surface are the surface's corner heights).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import sparse

from .._errors import OperationError, ParameterError, ShapeError
from .._guards import expect_type, real_array
from ..core.basis import basis_functions
from ..core.surface import Surface
from ..domains import lift_surface
from .error import DEFAULT_N_GAUSS
from .linear import DENSE_LIMIT, lstsq_fixed, make_result
from .ma import Positivity, ma_fit_solve, rational_polish
from .results import FitResult, check_positive, least_squares_report

__all__ = ["surface_design_matrix", "fit_surface_linear", "fit_surface_ma"]


def surface_design_matrix(
    base: Surface, u: ArrayLike, v: ArrayLike, *, rational: bool = True
) -> sparse.csr_array:
    """Collocation matrix at paired samples ``(u_s, v_s)``, columns ``i * n_v + j``.

    Parameters
    ----------
    base : Surface
    u, v : array_like, shape (m,)
    rational : bool
        ``R_ij`` of the base's weights (True) or the plain products ``N_i N_j``.

    Returns
    -------
    scipy.sparse.csr_array, shape (m, n_u * n_v)
    """
    expect_type(base, "base", Surface, "a gnurbs.Surface")
    (p, q), (ku, kv) = base.degrees, base.knots
    n_u, n_v = base.n_ctrl
    x = real_array(u, "u").reshape(-1)
    y = real_array(v, "v").reshape(-1)
    if x.shape != y.shape:
        raise ShapeError(f"u and v must have one equal length: {x.size} != {y.size}")
    nu, su = basis_functions(np.asarray(ku), p, x)
    nv, sv = basis_functions(np.asarray(kv), q, y)
    vals = nu[:, :, None] * nv[:, None, :]  # loops over the degrees only
    iu = su[:, None] - p + np.arange(p + 1)
    iv = sv[:, None] - q + np.arange(q + 1)
    cols = iu[:, :, None] * n_v + iv[:, None, :]
    if rational and base.weights is not None:
        if base.is_gnurbs:
            raise OperationError("the base surface must be B-spline or NURBS, not GNURBS")
        w = np.asarray(base.weights, dtype=np.float64).reshape(-1)
        vals = vals * w[cols]
        vals = vals / vals.sum(axis=(1, 2), keepdims=True)
    m = x.size
    rows = np.repeat(np.arange(m), (p + 1) * (q + 1))
    return sparse.csr_array((vals.reshape(-1), (rows, cols.reshape(-1))), shape=(m, n_u * n_v))


def prepare_samples(
    base: Surface,
    u: ArrayLike,
    v: ArrayLike,
    values: ArrayLike,
    sample_weights: ArrayLike | None,
    exact: Callable[..., Any] | None,
    fixed: dict[tuple[int, int], float] | None,
    fix_corners: bool,
) -> tuple[NDArray, NDArray, NDArray, NDArray, dict[int, float]]:
    """Checked samples of a surface fit and its prescribed control heights.

    Parameters
    ----------
    base : Surface
        The basis whose ``n_u x n_v`` grid the fixed indices address.
    u, v, values : array_like, shape (m,)
        Paired samples in the domain and their heights.
    sample_weights : array_like, shape (m,), optional
        Finite and non-negative.
    exact : callable, optional
        ``z(u, v)``, for the corner values.
    fixed : dict of (int, int) to float, optional
        Prescribed control heights.
    fix_corners : bool
        Also prescribe the four corner heights.

    Returns
    -------
    tuple
        ``(u, v, values, sqrt(sample_weights), fixed by flat index)``.
    """
    x = real_array(u, "u").reshape(-1)
    y = real_array(v, "v").reshape(-1)
    z = real_array(values, "values").reshape(-1)
    if not (x.shape == y.shape == z.shape) or x.size == 0:
        raise ShapeError(f"u, v, values must have one equal length: {x.size}, {y.size}, {z.size}")
    (a0, a1), (b0, b1) = base.domain
    if x.min() < a0 or x.max() > a1 or y.min() < b0 or y.max() > b1:
        raise ParameterError("samples (u, v) must lie in the surface's domain")
    if sample_weights is None:
        sw = np.ones_like(x)
    else:
        c = real_array(sample_weights, "sample_weights", finite=False).reshape(-1)
        if c.shape != x.shape or np.any(~np.isfinite(c)) or np.any(c < 0):
            raise ParameterError("sample_weights must be finite, non-negative, one per sample")
        sw = np.sqrt(c)
    n_u, n_v = base.n_ctrl
    flat: dict[int, float] = {}
    for (i, j), val in (fixed or {}).items():
        if not (0 <= i < n_u and 0 <= j < n_v):
            raise ParameterError(f"fixed index {(i, j)} outside the {n_u} x {n_v} grid")
        flat[i * n_v + j] = float(val)
    if fix_corners:
        for (i, j), (s, t) in {
            (0, 0): (a0, b0),
            (0, n_v - 1): (a0, b1),
            (n_u - 1, 0): (a1, b0),
            (n_u - 1, n_v - 1): (a1, b1),
        }.items():
            if exact is not None:
                val = float(np.asarray(exact(np.array([s]), np.array([t]))).reshape(-1)[0])
            else:
                hit = np.flatnonzero((x == s) & (y == t))
                if hit.size == 0:
                    raise ParameterError(f"fix_corners needs a sample at the corner {(s, t)}")
                val = float(z[hit[0]])
            flat[i * n_v + j] = val
    return x, y, z, sw, flat


def fit_surface_linear(
    base: Surface,
    u: ArrayLike,
    v: ArrayLike,
    values: ArrayLike,
    *,
    exact: Callable[[NDArray, NDArray], NDArray] | None = None,
    sample_weights: ArrayLike | None = None,
    fixed: dict[tuple[int, int], float] | None = None,
    fix_corners: bool = False,
    n_gauss: int = DEFAULT_N_GAUSS,
) -> FitResult:
    """Height on the base surface's rational basis by linear least squares.

    Parameters
    ----------
    base : Surface
        Fixed B-spline/NURBS surface, ``n_u x n_v`` control points.
    u, v, values : array_like, shape (m,)
        Paired samples and heights.
    exact : callable, optional
        ``z(u, v)`` for eq. 52 over area (and corner values).
    sample_weights : array_like, shape (m,), optional
    fixed : dict of (int, int) to float, optional
        Prescribed control values.
    fix_corners : bool
    n_gauss : int

    Returns
    -------
    FitResult
        ``geometry`` is the base with the height as an extra coordinate (NURBS).
    """
    expect_type(base, "base", Surface, "a gnurbs.Surface")
    x, y, z, sw, flat = prepare_samples(
        base, u, v, values, sample_weights, exact, fixed, fix_corners
    )
    a = surface_design_matrix(base, x, y)
    coef = lstsq_fixed(a, z, flat, row_scale=sw)
    grid = base.n_ctrl
    cp = np.concatenate([np.asarray(base.control_points), coef.reshape(grid)[..., None]], axis=-1)
    geometry = Surface(base.degrees, base.knots, cp, base.weights)
    residual = a @ coef - z
    solve = (
        "dense"
        if x.size * base.n_ctrl[0] * base.n_ctrl[1] <= DENSE_LIMIT
        else "sparse normal equations"
    )
    report = least_squares_report("linear", 1, True, solve, residual, sw)
    return make_result(geometry, np.ones(grid), residual, z, exact, report, n_gauss)


def fit_surface_ma(
    base: Surface,
    u: ArrayLike,
    v: ArrayLike,
    values: ArrayLike,
    *,
    exact: Callable[[NDArray, NDArray], NDArray] | None = None,
    sample_weights: ArrayLike | None = None,
    fixed: dict[tuple[int, int], float] | None = None,
    fix_corners: bool = False,
    positivity: Positivity = "qp",
    min_weight: float = 1e-6,
    polish: bool = False,
    max_nfev: int = 100,
    n_gauss: int = DEFAULT_N_GAUSS,
) -> FitResult:
    """Height as a 1st GNURBS over a fixed surface: Ma's method (eq. 38-49) per control value.

    Parameters
    ----------
    base : Surface
        The fixed base surface.
    u, v : array_like, shape (m,)
        Sample parameters.
    values : array_like, shape (m,)
        Sampled heights.
    exact, sample_weights, fixed, fix_corners, n_gauss
        As in :func:`fit_surface_linear`.
    positivity, min_weight, polish, max_nfev
        As in :func:`gnurbs.fit.fit_ma`.

    Returns
    -------
    FitResult
        ``geometry`` is :func:`gnurbs.domains.lift_surface` of the base with the
        fitted heights and out-of-plane weights ``w^z`` (shape ``(n_u, n_v)``).
    """
    expect_type(base, "base", Surface, "a gnurbs.Surface")
    x, y, z, sw, flat = prepare_samples(
        base, u, v, values, sample_weights, exact, fixed, fix_corners
    )
    n_mat = surface_design_matrix(base, x, y, rational=False)
    coef, w, info, iters, converged = ma_fit_solve(
        n_mat, z, flat, row_scale=sw, positivity=positivity, min_weight=min_weight
    )
    method, msg = "ma", info["message"]
    if polish:
        coef, w, res = rational_polish(
            n_mat, z, coef, w, flat, row_scale=sw, min_weight=min_weight, max_nfev=max_nfev
        )
        check_positive(w)
        method, iters, converged = "ma+polish", int(res.nfev), bool(res.status > 0)
        msg = (msg + "; " if msg else "") + f"polish: {res.message}"
    grid = base.n_ctrl
    geometry = lift_surface(base, coef.reshape(grid), height_weights=w.reshape(grid))
    residual = (n_mat @ (w * coef)) / (n_mat @ w) - z
    report = least_squares_report(method, iters, converged, msg, residual, sw)
    return make_result(
        geometry,
        w.reshape(grid),
        residual,
        z,
        exact,
        report,
        n_gauss,
        {"ma_strategy": info["strategy"], "route": info["route"]},
    )
