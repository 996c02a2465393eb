"""2nd GNURBS over surfaces: tensor-product generalized order elevation and its fit.

A base (in-plane) surface of degrees ``(p, q)`` with weights ``w^xy_ij`` is
elevated by ``(q_u, q_v)`` with a positive, possibly non-separable multiplier

    f(u, v) = sum_kl B_{k,q_u}(u) B_{l,q_v}(v) w^z_kl                (eq. 28, tensor form)

Numerator and denominator of the rational surface are multiplied by ``f``
(every homogeneous column ``[w x, w y, w]`` times ``f``, Lemma 2 applied
direction by direction by :func:`gnurbs.algorithms.product.multiply_tensor`),
so the surface and its parameterization do not move, while the new weights

    W_IJ = sum_kl Lambda_{IJ,kl} w^z_kl                                  (eq. 31)

are linear in ``w^z``. For Bezier factors ``Lambda`` is the tensor product of
the curve operators of eq. 50:
``Lambda_{IJ,kl} = lam^u_{I,k} lam^v_{J,l} w^xy_{I-k,J-l}``. The height is a
further coordinate on the new isoparametric basis
``R^_IJ = N_I N_J W_IJ / sum N N W`` (eq. 33-34), so the fitted object is a
classic NURBS surface.

The unknowns ``{Z_IJ, w^z_kl}`` minimize eq. 36 by nonlinear least squares
with the analytic Jacobian (eq. 50 in tensor form)

    dz/dZ_IJ = R^_IJ,
    dz/dw^z_kl = sum_IJ N_I N_J (Z_IJ - z_hat) / D * Lambda_{IJ,kl},

``D = sum N N W``. Positivity: ``w^z = exp(theta)``; ``w^z`` is defined up to a
common factor, so one ``theta`` (the middle coefficient) is held at 0.
Everything mirrors :func:`gnurbs.fit.fit_gr` for curves.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import OperationError, ParameterError, ShapeError, WeightError
from .._guards import expect_type
from ..algorithms.product import multiply_tensor
from ..core.surface import Surface
from .error import DEFAULT_N_GAUSS
from .grbezier import Initial
from .grsolve import GRSolution, solve_gr, start_heights
from .linear import make_result
from .results import FitResult, check_positive
from .surfaces import prepare_samples, surface_design_matrix

__all__ = ["elevate_surface_with_multiplier", "surface_elevation_operator", "fit_gr_surface"]


def _check_surface_multiplier(surface: Surface, multiplier: Any) -> NDArray[np.float64]:
    """Validate a tensor-product multiplier; return its coefficients, shape (n_fu, n_fv)."""
    if not isinstance(surface, Surface):
        raise OperationError(f"surface must be a gnurbs.Surface: got {type(surface).__name__}")
    if not isinstance(multiplier, Surface):
        raise OperationError(
            f"multiplier must be a gnurbs.Surface: got {type(multiplier).__name__}"
        )
    if multiplier.dim != 1 or multiplier.is_rational:
        raise OperationError(
            "multiplier must be a scalar non-rational surface (dim 1, weights None): got "
            f"dim={multiplier.dim}, rational={multiplier.is_rational}"
        )
    if multiplier.domain != surface.domain:
        raise OperationError(
            f"multiplier must live on the surface's domain {surface.domain}: "
            f"got {multiplier.domain}"
        )
    coefs = np.asarray(multiplier.control_points, dtype=np.float64)[..., 0]
    if not np.all(coefs > 0):
        idx = tuple(int(i) for i in np.argwhere(~(coefs > 0))[0])
        raise WeightError(
            f"multiplier coefficients (w^z) must be positive: "
            f"multiplier.control_points[{idx}]={coefs[idx]}"
        )
    return coefs


def elevate_surface_with_multiplier(surface: Surface, multiplier: Surface) -> Surface:
    """Generalized order elevation of a surface by a tensor-product multiplier ``f(u, v)``.

    Every homogeneous coefficient column (``w x``, ``w y``, ..., ``w``) is
    multiplied by ``f`` (Taheri et al. eq. 28-32 in tensor form; exact product
    by Lemma 2, :func:`gnurbs.algorithms.product.multiply_tensor`). The geometry
    and parameterization are unchanged; with ``f = 1`` this is classic degree
    elevation, with ``f = g(u) h(v)`` it is
    ``surface.elevate_degree(multiplier_u=g, multiplier_v=h)``.

    Parameters
    ----------
    surface : Surface
        B-spline, NURBS or GNURBS surface of degrees ``(p, q)``; a B-spline comes
        back as a NURBS (its weights become the values of ``f``).
    multiplier : Surface
        Scalar (``dim == 1``) non-rational surface of degrees ``(q_u, q_v)`` on the
        same domain with positive coefficients ``w^z``, control grid
        ``(n_fu, n_fv, 1)``; it need not be separable.

    Returns
    -------
    Surface
        Degrees ``(p + q_u, q + q_v)``, knots of the product (Lemma 2), the same
        number of weight columns (at least one).

    Examples
    --------
    >>> from gnurbs import Surface
    >>> base = Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]),
    ...                [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])
    >>> f = Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[1.0], [2.0]], [[3.0], [1.0]]])
    >>> s = elevate_surface_with_multiplier(base, f)
    >>> s.degrees, s.n_ctrl
    ((2, 2), (3, 3))
    >>> bool(np.allclose(s.evaluate([0.3], [0.6]), base.evaluate([0.3], [0.6])))
    True
    """
    expect_type(multiplier, "multiplier", Surface, "a gnurbs.Surface")
    expect_type(surface, "surface", Surface, "a gnurbs.Surface")
    coefs = _check_surface_multiplier(surface, multiplier)
    h = np.asarray(surface.homogeneous, dtype=np.float64)
    k = surface.n_weight_columns
    if k == 0:
        h = np.concatenate([h, np.ones(h.shape[:-1] + (1,))], axis=-1)
        k = 1
    (p, q), (qu, qv) = surface.degrees, multiplier.degrees
    knots, h2 = multiply_tensor(
        (p, q),
        tuple(np.asarray(kk) for kk in surface.knots),
        h,
        (qu, qv),
        tuple(np.asarray(kk) for kk in multiplier.knots),
        coefs[..., None],
    )
    return Surface._from_homogeneous((p + qu, q + qv), knots, h2, surface.dim, k)


def _multiplier_knots(
    base: Surface, q: tuple[int, int], multiplier_knots: tuple[ArrayLike, ArrayLike] | None
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    if (
        not isinstance(q, tuple | list)
        or len(q) != 2
        or any(isinstance(t, bool) or not isinstance(t, int | np.integer) or t < 0 for t in q)
    ):
        raise ParameterError(f"q must be a pair of non-negative integers (q_u, q_v): got {q!r}")
    if multiplier_knots is None:
        (a0, a1), (b0, b1) = base.domain
        return (
            np.concatenate([np.full(q[0] + 1, a0), np.full(q[0] + 1, a1)]),
            np.concatenate([np.full(q[1] + 1, b0), np.full(q[1] + 1, b1)]),
        )
    if not isinstance(multiplier_knots, tuple | list) or len(multiplier_knots) != 2:
        raise ShapeError(
            f"multiplier_knots must be a pair (U_f, V_f) of knot vectors: got {multiplier_knots!r}"
        )
    ku = np.asarray(multiplier_knots[0], dtype=np.float64)
    kv = np.asarray(multiplier_knots[1], dtype=np.float64)
    return ku, kv


def surface_elevation_operator(
    base: Surface,
    q: tuple[int, int],
    *,
    multiplier_knots: tuple[ArrayLike, ArrayLike] | None = None,
) -> tuple[
    tuple[int, int],
    tuple[NDArray[np.float64], NDArray[np.float64]],
    NDArray[np.float64],
    tuple[NDArray[np.float64], NDArray[np.float64]],
]:
    """The linear map ``w^z -> W`` of tensor-product generalized order elevation (eq. 31).

    One exact product (Lemma 2) of the base weights with every unit multiplier
    at once: column ``k * n_fv + l`` of ``lam`` holds the weights of the base
    elevated by ``f = B_k(u) B_l(v)``.

    Parameters
    ----------
    base : Surface
        B-spline or NURBS of degrees ``(p, q)``.
    q : tuple of int
        Multiplier degrees ``(q_u, q_v)``.
    multiplier_knots : tuple of array_like, optional
        Knots ``(U_f, V_f)`` of ``f``; default one Bezier piece on the domain.

    Returns
    -------
    degrees : tuple of int
        ``(p + q_u, q + q_v)``.
    knots : tuple of ndarray
        Knots of the elevated basis.
    lam : ndarray, shape (n_U * n_V, n_fu * n_fv)
        ``W.reshape(-1) = lam @ w^z.reshape(-1)`` (row-major grids).
    multiplier_knots : tuple of ndarray
    """
    expect_type(base, "base", Surface, "a gnurbs.Surface")
    if base.is_gnurbs:
        raise OperationError("the base surface must be B-spline or NURBS, not GNURBS")
    fk = _multiplier_knots(base, q, multiplier_knots)
    n_fu, n_fv = fk[0].size - q[0] - 1, fk[1].size - q[1] - 1
    if n_fu < 1 or n_fv < 1:
        raise ParameterError(f"multiplier_knots too short for degrees {tuple(q)}")
    wxy = np.ones(base.n_ctrl) if base.weights is None else np.asarray(base.weights)
    unit = np.eye(n_fu * n_fv).reshape(n_fu, n_fv, n_fu * n_fv)
    knots, lam = multiply_tensor(
        base.degrees,
        tuple(np.asarray(kk) for kk in base.knots),
        wxy[..., None],
        (int(q[0]), int(q[1])),
        fk,
        unit,
    )
    degrees = (base.degrees[0] + int(q[0]), base.degrees[1] + int(q[1]))
    return degrees, (knots[0], knots[1]), lam.reshape(-1, n_fu * n_fv), fk


def fit_gr_surface(
    base: Surface,
    u: ArrayLike,
    v: ArrayLike,
    values: ArrayLike,
    *,
    q: tuple[int, int],
    multiplier_knots: tuple[ArrayLike, ArrayLike] | None = None,
    exact: Callable[[NDArray, NDArray], NDArray] | None = None,
    sample_weights: ArrayLike | None = None,
    fixed: dict[tuple[int, int], float] | None = None,
    fix_corners: bool = False,
    initial: Initial = "paper",
    max_nfev: int = 2000,
    tol: float = 1e-15,
    n_gauss: int = DEFAULT_N_GAUSS,
) -> FitResult:
    """Fit a height over a fixed surface with the 2nd (isoparametric) GNURBS.

    Tensor-product GR-Bezier / GR-NURBS: the base is elevated by ``q`` with an
    unknown positive multiplier ``f(u, v)`` (not restricted to separable), the
    heights ``Z`` live on the elevated isoparametric basis, and ``{Z, w^z}`` are
    found by :func:`scipy.optimize.least_squares` with the analytic Jacobian
    (module docstring), beyond :data:`~gnurbs.fit.linear.DENSE_LIMIT` by
    :func:`gnurbs.fit.sparse_lm.bounded_sparse_lm` (Levenberg-Marquardt on the
    sparse normal equations). Options mirror :func:`gnurbs.fit.fit_gr` and
    :func:`gnurbs.fit.fit_surface_linear`.

    Parameters
    ----------
    base : Surface
        Fixed B-spline/NURBS base surface of degrees ``(p, q)``.
    u, v, values : array_like, shape (m,)
        Paired samples and heights.
    q : tuple of int
        Multiplier degrees ``(q_u, q_v)``; the fit has degrees
        ``(p + q_u, q + q_v)`` and ``(q_u + 1)(q_v + 1)`` multiplier coefficients
        for the default Bezier multiplier.
    multiplier_knots : tuple of array_like, optional
        Knots ``(U_f, V_f)`` of ``f`` (default: one Bezier piece each way).
    exact : callable, optional
        ``z(u, v)``: corner values and eq. 52 over area.
    sample_weights : array_like, shape (m,), optional
    fixed : dict of (int, int) to float, optional
        Prescribed control heights on the *elevated* ``n_U x n_V`` grid.
    fix_corners : bool
        Interpolate the four corner values (the corner control heights of a
        clamped surface are its corner heights, whatever the weights).
    initial : {"paper", "linear"}
        Eq. 51 (``Z = 0`` except fixed values, ``w^z = 1``), or the linear fit on
        the classically elevated basis (``w^z = 1``), which makes the result no
        worse than that fit.
    max_nfev : int
        Most residual evaluations of the solver.
    tol : float
        ``xtol = ftol = gtol`` of :func:`scipy.optimize.least_squares`.
    n_gauss : int
        Gauss points per direction and span of the error integral (eq. 52).

    Returns
    -------
    FitResult
        Solved by :func:`gnurbs.fit.grsolve.solve_gr`, the driver shared with
        :func:`gnurbs.fit.fit_gr`.
        ``geometry``: the base elevated with the optimal multiplier
        (:func:`elevate_surface_with_multiplier`; in-plane control points
        rearranged, the same in-plane surface and parameterization) with the
        heights as last coordinate; a NURBS with positive weights.
        ``height_weights``: ``w^z``, shape ``(n_fu, n_fv)``, mean 1.
        ``extra["lambda"]``: the operator of :func:`surface_elevation_operator`.

    Notes
    -----
    Over 80 lines only by this docstring (13 documented options); the solve is
    :func:`gnurbs.fit.grsolve.solve_gr`.

    Examples
    --------
    With ``q = (0, 0)`` it is the linear fit on the base's basis:

    >>> from gnurbs import Surface
    >>> from gnurbs.fit import fit_surface_linear
    >>> base = Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]),
    ...                [[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])
    >>> uu, vv = np.meshgrid(np.linspace(0, 1, 6), np.linspace(0, 1, 6))
    >>> uu, vv = uu.ravel(), vv.ravel()
    >>> a = fit_gr_surface(base, uu, vv, np.exp(uu * vv), q=(0, 0))
    >>> b = fit_surface_linear(base, uu, vv, np.exp(uu * vv))
    >>> bool(np.allclose(a.surface.control_points, b.surface.control_points, atol=1e-10))
    True
    """
    expect_type(base, "base", Surface, "a gnurbs.Surface")
    if base.is_gnurbs:
        raise OperationError("the base surface must be B-spline or NURBS, not GNURBS")
    degrees, kh, lam, fk = surface_elevation_operator(base, q, multiplier_knots=multiplier_knots)
    n_f = lam.shape[1]
    grid = (kh[0].size - degrees[0] - 1, kh[1].size - degrees[1] - 1)
    # the classically elevated basis (w^z = 1): its grid carries the constraints
    w1 = (lam @ np.ones(n_f)).reshape(grid)
    template = Surface._make(degrees, kh, np.zeros(grid + (1,)), w1)
    x, y, z, sw, flat = prepare_samples(
        template, u, v, values, sample_weights, exact, fixed, fix_corners
    )
    nb = surface_design_matrix(template, x, y, rational=False)
    z_start = start_heights(
        lam.shape[0],
        z,
        sw,
        flat,
        initial=initial,
        linear_basis=lambda: surface_design_matrix(template, x, y, rational=True),
    )
    sol = solve_gr(nb, lam, z, sw, z_start, flat, max_nfev=max_nfev, tol=tol, sparse_operator=True)
    geometry = _elevated_with_heights(base, q, fk, sol, grid)
    f = sol.multiplier.reshape(fk[0].size - q[0] - 1, fk[1].size - q[1] - 1)
    return make_result(geometry, f, sol.residual, z, exact, sol.report, n_gauss, {"lambda": lam})


def _elevated_with_heights(
    base: Surface,
    q: tuple[int, int],
    fk: tuple[NDArray[np.float64], NDArray[np.float64]],
    sol: GRSolution,
    grid: tuple[int, int],
) -> Surface:
    """The base elevated with the optimal multiplier, the heights as last coordinate."""
    n_fu, n_fv = fk[0].size - q[0] - 1, fk[1].size - q[1] - 1
    mult = Surface((int(q[0]), int(q[1])), fk, sol.multiplier.reshape(n_fu, n_fv, 1))
    elevated = elevate_surface_with_multiplier(base, mult)
    if elevated.n_ctrl != grid:  # the product knots are those of the operator
        raise OperationError(f"internal: elevated grid {elevated.n_ctrl} != {grid}")
    check_positive(np.asarray(elevated.weights), name="elevated weights (W)")
    zz = sol.heights.reshape(grid)[..., None]
    cp = np.concatenate([np.asarray(elevated.control_points), zz], -1)
    return Surface(elevated.degrees, elevated.knots, cp, elevated.weights)
