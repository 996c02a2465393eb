"""Second GNURBS fit: GR-Bezier / GR-NURBS via generalized order elevation (eq. 27-34, 50-51).

The base (in-plane) curve of degree ``p`` with weights ``w^xy`` is elevated
by ``q`` with a positive multiplier ``f = sum_k B_{k,q} w^z_k`` (eq. 28):
numerator and denominator are multiplied by ``f``, so the curve and its
parameterization do not move, while the new weights

    W_i = sum_k Lambda_ik w^z_k                                    (eq. 31)

depend linearly on the free ``w^z``. The height is a further coordinate on
the new isoparametric basis ``R^_i = N_{i,p+q} W_i / sum_j N_{j,p+q} W_j``
(eq. 33-34), so the result is a classic NURBS (all NURBS properties hold).
The unknowns ``{Z_0..Z_n, w^z_0..w^z_q}`` are found by nonlinear least squares
(eq. 36) with the analytic Jacobian

    dz/dZ_i = R^_i,   dz/dw^z_k = sum_i (N_i (Z_i - z_hat) / D) dW_i/dw^z_k,

``dW_i / dw^z_k = Lambda_ik`` (eq. 50 for Bezier: ``binom(p, i-k) binom(q, k) /
binom(p+q, i) w^xy_{i-k}``). ``Lambda`` is computed by the exact spline product
(Lemma 1 for Bezier, Lemma 2 with internal knots), so the same code serves
R-Bezier (the paper) and NURBS bases. Positivity of ``w^z`` is kept by
``w^z = exp(theta)``. The initial guess is eq. 51 (``Z = 0``, ``w^z = 1``; with
interpolated ends ``Z_0``, ``Z_n`` start at the end values) or, with
``initial="linear"``, the linear fit on the classically elevated basis.

The in-plane control points are updated only at the end
(:meth:`gnurbs.Curve.elevate_degree` with the optimal multiplier): the in-plane
curve and its parameterization are those of the base throughout.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import sparse

from .._errors import OperationError
from .._guards import MAX_ELEVATION, bounded_int, expect_type
from ..algorithms.product import multiply
from ..core.basis import design_matrix
from ..core.curve import Curve
from .error import DEFAULT_N_GAUSS
from .grsolve import solve_gr, start_heights
from .linear import check_samples, end_values, make_result
from .results import FitResult

__all__ = ["elevation_operator", "fit_gr"]

Initial = Literal["paper", "linear"]


def elevation_operator(
    base: Curve, q: int, *, multiplier_knots: ArrayLike | None = None
) -> tuple[int, NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """The linear map ``w^z -> W`` of generalized order elevation (eq. 31, Lemma 2).

    Parameters
    ----------
    base : Curve
        B-spline or NURBS of degree ``p``.
    q : int
        Degree of the multiplier ``f``.
    multiplier_knots : array_like, optional
        Knots of ``f``; default a single Bezier piece on the domain (``f`` a
        polynomial, so the elevated knot vector is that of classic elevation).

    Returns
    -------
    degree : int
        ``p + q``.
    knots : ndarray
        Knots of the elevated basis.
    lam : ndarray, shape (n_new, n_f)
        ``W = lam @ w^z``.
    multiplier_knots : ndarray, shape (n_f + q + 1,)
    """
    expect_type(base, "base", Curve, "a gnurbs.Curve")
    if base.is_gnurbs:
        raise OperationError("the base must be B-spline or NURBS, not GNURBS")
    q = bounded_int(q, "q", high=MAX_ELEVATION, limit_name="MAX_ELEVATION")
    a, b = base.domain
    if multiplier_knots is None:
        fk = np.concatenate([np.full(q + 1, a), np.full(q + 1, b)])
    else:
        fk = np.asarray(multiplier_knots, dtype=np.float64)
    n_f = fk.size - q - 1
    wxy = np.ones(base.n_ctrl) if base.weights is None else np.asarray(base.weights)
    cols = []
    kh = fk
    for k in range(n_f):  # one product per multiplier coefficient (q + 1 for Bezier)
        e = np.zeros(n_f)
        e[k] = 1.0
        kh, wk = multiply(base.degree, np.asarray(base.knots), wxy, q, fk, e)
        cols.append(wk)
    return base.degree + q, kh, np.stack(cols, axis=1), fk


def fit_gr(
    base: Curve,
    u: ArrayLike,
    values: ArrayLike,
    *,
    q: int,
    multiplier_knots: ArrayLike | None = None,
    exact: Callable[[NDArray], NDArray] | None = None,
    sample_weights: ArrayLike | None = None,
    fix_ends: bool = True,
    initial: Initial = "paper",
    max_nfev: int = 2000,
    tol: float = 1e-15,
    n_gauss: int = DEFAULT_N_GAUSS,
) -> FitResult:
    """Fit a height with the 2nd (isoparametric) GNURBS: GR-Bezier, or GR-NURBS.

    Parameters
    ----------
    base : Curve
        Fixed B-spline/NURBS base curve of degree ``p`` (a rational Bezier arc in
        the paper).
    u, values : array_like, shape (m,)
    q : int
        Degree of generalized order elevation; the fit has degree ``p + q`` and
        ``q + 1`` control weights (Bezier multiplier).
    multiplier_knots : array_like, optional
        Knots of the multiplier ``f`` (default: one Bezier piece).
    exact : callable, optional
        Exact height ``z(xi)`` (end values, eq. 52).
    sample_weights : array_like, shape (m,), optional
    fix_ends : bool
        Interpolate the end values.
    initial : {"paper", "linear"}
        Eq. 51, or the linear fit on the classically elevated basis.
    max_nfev : int
        Most residual evaluations of the solver.
    tol : float
        ``xtol = ftol = gtol`` of :func:`scipy.optimize.least_squares`.
    n_gauss : int
        Gauss points per span of the error integral (eq. 52).

    Returns
    -------
    FitResult
        Solved by :func:`gnurbs.fit.grsolve.solve_gr`, the driver shared with
        :func:`gnurbs.fit.fit_gr_surface`.
        ``geometry``: the elevated base (in-plane control points rearranged,
        same in-plane curve) with the heights ``Z`` as third coordinate; a NURBS.
        ``height_weights`` are the multiplier coefficients ``w^z`` (mean 1).

    Notes
    -----
    Over 80 lines only by this docstring (12 documented options); the solve is
    :func:`gnurbs.fit.grsolve.solve_gr`.

    Examples
    --------
    With ``q = 0`` the fit is the R-Bezier (linear) fit:

    >>> from gnurbs.domains import quarter_circle
    >>> from gnurbs.fit.linear import fit_linear
    >>> base = quarter_circle(1.0, degree=2)
    >>> u = np.linspace(0, 1, 50)
    >>> z = np.exp(u)
    >>> a = fit_gr(base, u, z, q=0).geometry.control_points[:, 2]
    >>> b = fit_linear(base, u, z).geometry.control_points[:, 2]
    >>> bool(np.allclose(a, b, atol=1e-10))
    True
    """
    expect_type(base, "base", Curve, "a gnurbs.Curve")
    x, z, sw = check_samples(u, values, sample_weights, base.domain)
    deg, kh, lam, fk = elevation_operator(base, q, multiplier_knots=multiplier_knots)
    n_new, n_f = lam.shape
    nb = sparse.csr_array(design_matrix(kh, deg, x))
    ends = (0, int(n_new) - 1)
    fixed = dict(zip(ends, end_values(x, z, base.domain, exact), strict=True)) if fix_ends else {}

    def linear_basis() -> Any:  # the classically elevated basis (w^z = 1)
        w_lin = lam @ np.ones(n_f)
        return sparse.diags_array(1.0 / (nb @ w_lin)) @ nb @ sparse.diags_array(w_lin)

    z_start = start_heights(n_new, z, sw, fixed, initial=initial, linear_basis=linear_basis)
    sol = solve_gr(nb, lam, z, sw, z_start, fixed, max_nfev=max_nfev, tol=tol)
    mult = Curve(q, fk, sol.multiplier[:, None])
    geometry = base.elevate_degree(q, multiplier=mult).add_coordinate(sol.heights)
    return make_result(
        geometry, sol.multiplier, sol.residual, z, exact, sol.report, n_gauss, {"lambda": lam}
    )
