"""Relative L2 error of a fitted height over a curved domain (Taheri et al. eq. 52).

.. math::

    e = \\frac{\\left(\\int_\\Gamma (\\hat z - z)^2 \\, d\\Gamma\\right)^{1/2}}
             {\\int_\\Gamma z \\, d\\Gamma}

``Gamma`` is the fixed domain: the base curve (all coordinates of the fitted
curve except the last, the height) with ``dGamma = |C'(xi)| dxi``, or the base
surface with ``dGamma = sqrt(det G) du dv`` (``G`` its first fundamental form).
The paper's denominator is the integral of ``z`` itself, not ``sqrt(int z^2)``;
that makes ``e`` scale like ``|Gamma|^{-1/2}`` (for the quarter circle of radius
``r``, ``e ~ r^{-1/2}``). ``denominator="root"`` gives the scale-free variant
``sqrt(int (z_hat - z)^2) / sqrt(int z^2)``.

Quadrature: Gauss-Legendre with ``n_gauss`` points (default 20) on every
non-empty knot span of the fitted object (per span in each direction for a
surface). The integrand is smooth on each span; 20 points integrate the
rational and exponential integrands of Sec. 4 to about machine precision
relative to the values reported (checked against ``scipy.integrate.quad`` in
the tests).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from .._errors import ArgumentTypeError, ParameterError, ShapeError
from .._guards import MAX_QUADRATURE_POINTS, bounded_int, expect_type, real_array
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = ["relative_l2_error", "error_pair", "span_gauss_points", "DEFAULT_N_GAUSS"]

DEFAULT_N_GAUSS = 20

Denominator = Literal["integral", "root"]


def span_gauss_points(
    knots: NDArray, degree: int, n_gauss: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Gauss-Legendre nodes and weights on every non-empty knot span.

    Parameters
    ----------
    knots : ndarray
    degree : int
    n_gauss : int
        Nodes per span.

    Returns
    -------
    t : ndarray, shape (n_spans * n_gauss,)
    w : ndarray, shape (n_spans * n_gauss,)
        Weights including the Jacobian of the map to each span.
    """
    n_gauss = bounded_int(
        n_gauss, "n_gauss", low=1, high=MAX_QUADRATURE_POINTS, limit_name="MAX_QUADRATURE_POINTS"
    )
    k = np.asarray(knots, dtype=np.float64)
    a, b = k[degree], k[k.size - degree - 1]
    brk = np.unique(k[(k >= a) & (k <= b)])
    x, wq = np.polynomial.legendre.leggauss(n_gauss)
    lo, hi = brk[:-1], brk[1:]
    half = 0.5 * (hi - lo)
    t = (0.5 * (hi + lo))[:, None] + half[:, None] * x[None, :]
    w = half[:, None] * wq[None, :]
    return t.reshape(-1), w.reshape(-1)


def _exact_values(z: Any, shape: tuple[int, ...]) -> NDArray[np.float64]:
    """``exact``'s values at the quadrature nodes: real, finite, one per node."""
    a = real_array(z, "exact(...)")
    if a.size != int(np.prod(shape)):
        raise ShapeError(
            f"exact must return one value per node: {a.size} values for {int(np.prod(shape))} nodes"
        )
    return a.reshape(shape)


def _curve_terms(
    fitted: Curve, exact: Callable[[NDArray], NDArray], n_gauss: int
) -> tuple[float, float, float]:
    t, w = span_gauss_points(np.asarray(fitted.knots), fitted.degree, n_gauss)
    d = np.asarray(fitted.derivatives(t, 1))
    speed = np.linalg.norm(d[1, :, :-1], axis=-1)
    z_hat = d[0, :, -1]
    z = _exact_values(exact(t), t.shape)
    dg = w * speed
    return float(np.sum(dg * (z_hat - z) ** 2)), float(np.sum(dg * z)), float(np.sum(dg * z * z))


def _surface_terms(
    fitted: Surface, exact: Callable[[NDArray, NDArray], NDArray], n_gauss: int
) -> tuple[float, float, float]:
    (p, q), (ku, kv) = fitted.degrees, fitted.knots
    tu, wu = span_gauss_points(np.asarray(ku), p, n_gauss)
    tv, wv = span_gauss_points(np.asarray(kv), q, n_gauss)
    d = np.asarray(fitted.derivatives_grid(tu, tv, 1))  # (2, 2, m_u, m_v, dim)
    su, sv = d[1, 0, ..., :-1], d[0, 1, ..., :-1]
    e = np.sum(su * su, axis=-1)
    f = np.sum(su * sv, axis=-1)
    g = np.sum(sv * sv, axis=-1)
    area = np.sqrt(np.maximum(e * g - f * f, 0.0))
    z_hat = d[0, 0, ..., -1]
    uu, vv = np.meshgrid(tu, tv, indexing="ij")
    z = _exact_values(exact(uu, vv), uu.shape)
    dg = wu[:, None] * wv[None, :] * area
    return float(np.sum(dg * (z_hat - z) ** 2)), float(np.sum(dg * z)), float(np.sum(dg * z * z))


def error_pair(
    fitted: Curve | Surface,
    exact: Callable[..., NDArray],
    *,
    n_gauss: int = DEFAULT_N_GAUSS,
) -> tuple[float, float]:
    """Both error measures: ``(eq. 52, root variant)``.

    Parameters
    ----------
    fitted : Curve or Surface
        Base coordinates first, the fitted height last.
    exact : callable
        ``z(xi)`` for a curve, ``z(u, v)`` for a surface (vectorized).
    n_gauss : int
        Gauss-Legendre points per knot span (per direction).

    Returns
    -------
    tuple of float
        The relative L2 error of eq. 52 and the variant with
        ``sqrt(int z^2 dGamma)`` as denominator.
    """
    expect_type(fitted, "fitted", Curve | Surface, "a gnurbs.Curve or gnurbs.Surface")
    if fitted.dim < 2:
        raise ShapeError(
            f"fitted must have base coordinates and a height (dim >= 2): got dim {fitted.dim}"
        )
    if not callable(exact):
        raise ArgumentTypeError(f"exact must be callable: got {type(exact).__name__} {exact!r:.60}")
    n_gauss = bounded_int(
        n_gauss, "n_gauss", low=1, high=MAX_QUADRATURE_POINTS, limit_name="MAX_QUADRATURE_POINTS"
    )
    if isinstance(fitted, Surface):
        num, den, den2 = _surface_terms(fitted, exact, n_gauss)
    else:
        num, den, den2 = _curve_terms(fitted, exact, n_gauss)
    if den == 0 or den2 == 0:
        raise ParameterError(
            f"the relative error is undefined: int z dGamma = {den}, int z^2 dGamma = {den2}"
        )
    return float(np.sqrt(num) / den), float(np.sqrt(num / den2))


def relative_l2_error(
    fitted: Curve | Surface,
    exact: Callable[..., NDArray],
    *,
    n_gauss: int = DEFAULT_N_GAUSS,
    denominator: Denominator = "integral",
) -> float:
    """Relative L2 error of eq. 52 over arc length (area for surfaces).

    Parameters
    ----------
    fitted : Curve or Surface
        The fitted object: base coordinates first (they define ``dGamma``), the
        height as last coordinate.
    exact : callable
        The exact height ``z(xi)`` (curve) or ``z(u, v)`` (surface), vectorized.
    n_gauss : int
        Gauss-Legendre points per non-empty knot span (per direction), default 20.
    denominator : {"integral", "root"}
        ``"integral"``: ``int z dGamma`` as printed in eq. 52; ``"root"``:
        ``sqrt(int z^2 dGamma)``.

    Returns
    -------
    float

    Examples
    --------
    A height ``z = 1`` fitted by ``z_hat = 1.5`` on a unit segment: ``0.5 / 1``.

    >>> c = Curve(1, [0, 0, 1, 1], [[0.0, 1.5], [1.0, 1.5]])
    >>> relative_l2_error(c, lambda t: np.ones_like(t))
    0.5
    """
    expect_type(fitted, "fitted", Curve | Surface, "a gnurbs.Curve or gnurbs.Surface")
    if denominator not in ("integral", "root"):
        raise ParameterError(f"denominator must be 'integral' or 'root': got {denominator!r}")
    e, e_root = error_pair(fitted, exact, n_gauss=n_gauss)
    return e if denominator == "integral" else e_root
