"""Linear least squares for the height on a fixed rational basis (Taheri et al. eq. 36-37).

The base curve (or its basis) is fixed; only the control values ``z_i`` of
the height ``z_hat(xi) = sum_i R_i(xi) z_i`` are unknown, with ``R_i`` the
NURBS basis of the base (``R_i = N_i w_i / sum_j N_j w_j``). Minimizing eq. 36,
optionally with per-sample weights ``c_s``, ``0.5 sum_s c_s (z_hat(xi_s) -
z_s)^2``, is the linear problem of eq. 37. Interpolated end values (the
paper's "interpolating end control points") are hard constraints: the fixed
unknowns are eliminated and moved to the right-hand side.

Small problems are solved densely by an orthogonal factorization
(:func:`numpy.linalg.lstsq`, no squared condition number); large ones by the
sparse normal equations ``A^T C A z = A^T C b`` (banded, ``2 degree + 1``
bands for a curve) with a sparse LU (SuperLU), so the cost grows linearly
with the number of samples.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import sparse

from .._errors import OperationError, ParameterError, ShapeError
from .._guards import expect_type, real_array
from ..core.basis import design_matrix
from ..core.curve import Curve
from .error import DEFAULT_N_GAUSS, error_pair
from .results import FitResult, SolverReport, least_squares_report

__all__ = [
    "rational_design_matrix",
    "lstsq_fixed",
    "split_fixed",
    "fit_linear",
    "check_samples",
    "end_values",
    "DENSE_LIMIT",
]

Solver = Literal["auto", "dense", "sparse"]

#: ``auto`` solves densely while ``n_samples * n_unknowns`` is at most this.
DENSE_LIMIT = 2_000_000


def rational_design_matrix(base: Curve, u: ArrayLike) -> sparse.csr_array:
    """Sparse collocation matrix of the base's rational basis, ``A[s, i] = R_i(u_s)``.

    Parameters
    ----------
    base : Curve
        B-spline or NURBS (one weight per control point).
    u : array_like, shape (m,)

    Returns
    -------
    scipy.sparse.csr_array, shape (m, n_ctrl)
        ``degree + 1`` non-zeros per row, rows summing to 1.
    """
    expect_type(base, "base", Curve, "a gnurbs.Curve")
    if base.is_gnurbs:
        raise OperationError("the fixed basis must be B-spline or NURBS, not GNURBS")
    n = design_matrix(np.asarray(base.knots), base.degree, u)
    if base.weights is None:
        return sparse.csr_array(n)
    w = np.asarray(base.weights, dtype=np.float64)
    nw = sparse.csr_array(n @ sparse.diags_array(w))
    den = np.asarray(nw.sum(axis=1)).reshape(-1)
    return sparse.csr_array(sparse.diags_array(1.0 / den) @ nw)


def check_samples(
    u: ArrayLike,
    values: ArrayLike,
    sample_weights: ArrayLike | None,
    domain: tuple[float, float],
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Validate samples; return ``(u, values, sqrt(sample_weights))`` as float arrays.

    Parameters
    ----------
    u, values : array_like, shape (m,)
    sample_weights : array_like, shape (m,), optional
        Finite and non-negative.
    domain : tuple of float
        ``u`` must lie in it.

    Returns
    -------
    tuple of ndarray, shape (m,)
    """
    x = real_array(u, "u", finite=False).reshape(-1)
    z = real_array(values, "values", finite=False).reshape(-1)
    if x.shape != z.shape:
        raise ShapeError(f"u and values must have the same length: {x.size} != {z.size}")
    if x.size == 0 or not np.all(np.isfinite(x)) or not np.all(np.isfinite(z)):
        raise ParameterError("u and values must be non-empty and finite")
    a, b = domain
    if x.min() < a or x.max() > b:
        raise ParameterError(f"u must lie in the domain [{a}, {b}]: got [{x.min()}, {x.max()}]")
    if sample_weights is None:
        return x, z, np.ones_like(x)
    c = real_array(sample_weights, "sample_weights", finite=False).reshape(-1)
    if c.shape != x.shape or not np.all(np.isfinite(c)) or np.any(c < 0):
        raise ParameterError(
            f"sample_weights must be {x.size} finite non-negative numbers: got shape {c.shape}"
        )
    return x, z, np.sqrt(c)


def end_values(
    u: NDArray[np.float64],
    values: NDArray[np.float64],
    domain: tuple[float, float],
    exact: Callable[..., Any] | None,
) -> tuple[float, float]:
    """Heights at both ends: from ``exact`` when given, else from samples at the ends.

    Parameters
    ----------
    u, values : ndarray, shape (m,)
    domain : tuple of float
    exact : callable, optional

    Returns
    -------
    tuple of float
    """
    a, b = domain
    if exact is not None:
        zz = np.asarray(exact(np.array([a, b])), dtype=np.float64).reshape(-1)
        return float(zz[0]), float(zz[1])
    out = []
    for t in (a, b):
        hit = np.flatnonzero(u == t)
        if hit.size == 0:
            raise ParameterError(
                f"fix_ends needs a sample at the domain end {t} (or the exact height): none in u"
            )
        out.append(float(values[hit[0]]))
    return out[0], out[1]


def split_fixed(fixed: dict[int, float], n: int) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """The free unknowns of ``n`` and the vector of the prescribed values.

    Parameters
    ----------
    fixed : dict of int to float
        ``{index: value}``.
    n : int
        Number of unknowns.

    Returns
    -------
    free : ndarray of int, shape (n - len(fixed),)
        The other indices, ascending.
    values : ndarray, shape (n,)
        ``fixed[i]`` at a fixed index ``i``, 0 elsewhere.

    Examples
    --------
    >>> free, values = split_fixed({3: 2.5, 0: 1.0}, 5)
    >>> free.tolist(), values.tolist()
    ([1, 2, 4], [1.0, 0.0, 0.0, 2.5, 0.0])
    """
    idx = np.array(sorted(fixed), dtype=np.int64)
    values = np.zeros(n)
    values[idx] = [fixed[i] for i in idx]
    return np.setdiff1d(np.arange(n), idx), values


def lstsq_fixed(
    a: Any,
    b: NDArray[np.float64],
    fixed: dict[int, float] | None = None,
    *,
    row_scale: NDArray[np.float64] | None = None,
    solver: Solver = "auto",
) -> NDArray[np.float64]:
    """Least squares ``min |S (A x - b)|`` with some entries of ``x`` fixed.

    Parameters
    ----------
    a : ndarray or sparse array, shape (m, n)
    b : ndarray, shape (m,)
    fixed : dict of int to float, optional
        ``{index: value}`` hard constraints, eliminated before the solve.
    row_scale : ndarray, shape (m,), optional
        ``S = diag(row_scale)`` (square roots of per-sample weights).
    solver : {"auto", "dense", "sparse"}
        Dense orthogonal factorization or sparse normal equations.

    Returns
    -------
    ndarray, shape (n,)
    """
    a = sparse.csc_array(a)
    m, n = a.shape
    free, x = split_fixed(fixed or {}, n)
    rhs = b - a @ x
    af = a[:, free]
    if row_scale is not None:
        s = sparse.diags_array(row_scale)
        af = sparse.csc_array(s @ af)
        rhs = row_scale * rhs
    if free.size == 0:
        return x
    if solver == "dense" or (solver == "auto" and m * free.size <= DENSE_LIMIT):
        sol, *_ = np.linalg.lstsq(af.toarray(), rhs, rcond=None)
    elif solver in ("sparse", "auto"):
        from scipy.sparse.linalg import splu

        normal = sparse.csc_array(af.T @ af)
        sol = splu(normal).solve(af.T @ rhs)
    else:
        raise ParameterError(f"solver must be 'auto', 'dense' or 'sparse': got {solver!r}")
    x[free] = sol
    return x


def fit_linear(
    base: Curve,
    u: ArrayLike,
    values: ArrayLike,
    *,
    exact: Callable[[NDArray], NDArray] | None = None,
    sample_weights: ArrayLike | None = None,
    fix_ends: bool = True,
    solver: Solver = "auto",
    n_gauss: int = DEFAULT_N_GAUSS,
) -> FitResult:
    """Fit a height over a fixed B-spline/NURBS base curve on its own basis (eq. 36-37).

    Parameters
    ----------
    base : Curve
        The fixed domain curve (e.g. :func:`gnurbs.domains.quarter_circle`).
    u : array_like, shape (m,)
        Sample parameters ``xi_s``.
    values : array_like, shape (m,)
        Heights ``z_s`` at the samples.
    exact : callable, optional
        The exact height ``z(xi)``; used for the end values and for eq. 52.
    sample_weights : array_like, shape (m,), optional
        Non-negative per-sample weights ``c_s`` of the least-squares sum.
    fix_ends : bool
        Interpolate the end values (clamped knots: ``z_0 = z(a)``, ``z_n = z(b)``).
    solver : {"auto", "dense", "sparse"}
    n_gauss : int
        Gauss points per span for the error of eq. 52.

    Returns
    -------
    FitResult
        ``geometry`` is the base with the height appended as a coordinate
        carried by the same weights (a NURBS, isoparametric).

    Examples
    --------
    A height that lies in the spline space is reproduced exactly:

    >>> from gnurbs.domains import quarter_circle
    >>> base = quarter_circle(1.0, degree=2)
    >>> u = np.linspace(0, 1, 20)
    >>> zi = np.array([1.0, 3.0, 2.0])
    >>> vals = base.add_coordinate(zi).evaluate(u)[:, 2]
    >>> res = fit_linear(base, u, vals)
    >>> bool(np.allclose(res.geometry.control_points[:, 2], zi))
    True
    """
    expect_type(base, "base", Curve, "a gnurbs.Curve")
    x, z, sw = check_samples(u, values, sample_weights, base.domain)
    a = rational_design_matrix(base, x)
    ends = (0, int(base.n_ctrl) - 1)
    fixed = dict(zip(ends, end_values(x, z, base.domain, exact), strict=True)) if fix_ends else {}
    coef = lstsq_fixed(a, z, fixed, row_scale=sw, solver=solver)
    geometry = base.add_coordinate(coef)
    residual = a @ coef - z
    solve = f"{'dense' if x.size * base.n_ctrl <= DENSE_LIMIT else 'sparse'} solve"
    report = least_squares_report("linear", 1, True, solve, residual, sw)
    return make_result(geometry, np.ones(base.n_ctrl), residual, z, exact, report, n_gauss)


def make_result(
    geometry: Any,
    height_weights: NDArray[np.float64],
    residual: NDArray[np.float64],
    values: NDArray[np.float64],
    exact: Callable[..., Any] | None,
    report: SolverReport,
    n_gauss: int,
    extra: dict | None = None,
) -> FitResult:
    """Assemble a :class:`FitResult`, computing eq. 52 (or its sample analogue).

    Parameters
    ----------
    geometry : Curve or Surface
    height_weights : ndarray
    residual, values : ndarray, shape (m,)
    exact : callable, optional
    report : SolverReport
    n_gauss : int
        Gauss points of eq. 52.
    extra : dict, optional

    Returns
    -------
    FitResult
    """
    if exact is not None:
        e, e_root = error_pair(geometry, exact, n_gauss=n_gauss)
        kind = "eq52"
    else:
        e = float(np.sqrt(np.sum(residual**2)) / abs(np.sum(values)))
        e_root = float(np.sqrt(np.sum(residual**2) / np.sum(values**2)))
        kind = "samples"
    return FitResult(
        geometry=geometry,
        height_weights=np.asarray(height_weights, dtype=np.float64),
        residual=np.asarray(residual, dtype=np.float64),
        error=e,
        error_root=e_root,
        error_kind=kind,
        report=report,
        extra=extra or {},
    )
