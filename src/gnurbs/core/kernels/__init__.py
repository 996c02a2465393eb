"""Host evaluation kernels behind ``Curve`` and ``Surface`` (numba, NumPy fallback).

These are the fast paths for concrete float64 inputs. The reference
implementation is the array-namespace-generic code in :mod:`gnurbs.core.evaluation`
(also used, with ``jax.numpy``, for differentiable
evaluation); the tests check that both agree to rounding.

Each kernel loops over the parameters in compiled code. Per call it builds
small tables from the knot vector: a bucket table of the domain, so that the
knot span of a parameter (Piegl & Tiller A2.1) costs one look-up and, when a
bucket holds a knot, a short branch-free binary search; and the reciprocal
knot differences of A2.2, so that the basis recurrence multiplies instead of
dividing. Per parameter, the non-zero basis functions (A2.2, A2.3) multiply
the homogeneous coefficients (A3.1/A3.2 for curves, A3.5/A3.6 for surfaces;
curve derivatives through the derivative control points, A3.3/A3.4). Point
kernels keep the four homogeneous coordinates of a point in registers
(``c <= 4`` columns, zero-padded). For curves of degree <= 3 evaluated at
many points, each span is converted once to its Taylor form about the span
midpoint and a point costs one Horner evaluation (A1.1), value and two
derivatives included. The kernels apply the rational quotient rule per point
(A4.2 for curves, A4.4 for surfaces), coordinate by coordinate so that it
also holds for GNURBS (one weight column per coordinate), which saves the
memory passes of a separate NumPy division:

* :func:`curve_hders`, :func:`surface_hders`, :func:`grid_hders` return
  homogeneous derivatives (the contract used by ``curve.py``/``surface.py``);
* :func:`curve_derivatives`, :func:`surface_derivatives`,
  :func:`grid_derivatives` return Cartesian derivatives directly.

numba is a required dependency: the generic NumPy code of
:mod:`gnurbs.core.evaluation` is the reference the kernels are tested against
(and serves non-1-D grid parameters), not a fallback. The numba kernels compile once
per process (``cache=True`` keeps the machine code in ``__pycache__``); the
wrappers pass one array type only (C-contiguous, writable float64; int
scalars), so each kernel has a single signature.

This module holds the entry points; the compiled loops live in
:mod:`gnurbs.core.kernels.curve` and :mod:`gnurbs.core.kernels.surface`, the shared
tables, basis functions and lane helpers in :mod:`gnurbs.core.kernels.common`.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .common import HAVE_NUMBA, as_f64, as_lanes, binomial_table
from .common import find_in_table as find_in_table  # re-exported for the tests
from .common import span_table as span_table
from .curve import curve_ders_taylor, curve_general, curve_points
from .scaled import Compute, finite_or_rescaled, normalized_derivatives
from .surface import grid_general, grid_points, surface_general, surface_points

__all__ = [
    "HAVE_NUMBA",
    "curve_hders",
    "surface_hders",
    "grid_hders",
    "curve_derivatives",
    "surface_derivatives",
    "grid_derivatives",
    "curve_derivatives_normalized",
    "surface_derivatives_normalized",
]


def curve_derivatives(
    knots: Any, degree: int, h: Any, u: Any, n_derivs: int, dim: int, n_weight_columns: int
) -> NDArray[np.float64]:
    """Cartesian curve derivatives (P&T A3.2/A3.4 and A4.2 fused).

    Parameters
    ----------
    knots : ndarray, shape (n_ctrl + degree + 1,)
    degree : int
    h : ndarray, shape (n_ctrl, dim + n_weight_columns)
        Homogeneous coefficients ``[w * P, w]``.
    u : ndarray, shape (m,)
        Parameters inside the domain (not checked).
    n_derivs : int
    dim : int
    n_weight_columns : int
        0 (B-spline), 1 (NURBS) or ``dim`` (GNURBS).

    Returns
    -------
    ndarray, shape (n_derivs + 1, m, dim)
        ``[k, i]`` is the ``k``-th derivative at ``u[i]``.

    Examples
    --------
    The quarter circle of :class:`gnurbs.Curve` at ``u = 1/2``:

    >>> h = np.array([[1, 0, 1], [2 ** -0.5, 2 ** -0.5, 2 ** -0.5], [0, 1, 1]])
    >>> knots = np.array([0, 0, 0, 1, 1, 1.0])
    >>> d = curve_derivatives(knots, 2, h, np.array([0.5]), 1, 2, 1)
    >>> bool(np.isclose(np.hypot(*d[0, 0]), 1.0)), bool(np.isclose(d[0, 0] @ d[1, 0], 0.0))
    (True, True)
    """
    compute = _curve_compute(degree, n_derivs, dim, n_weight_columns)
    # exact power-of-two rescaling where a value is not finite, else OperationError (scaled.py)
    return finite_or_rescaled(compute, [knots], [u], h, dim, n_weight_columns)


def _curve_compute(degree: int, n_derivs: int, dim: int, nwc: int) -> Compute:
    """:func:`_curve_derivatives` as ``compute(knots, h, params)`` of :mod:`.scaled`."""
    return lambda k, hh, x: _curve_derivatives(k[0], degree, hh, x[0], n_derivs, dim, nwc)


def _curve_derivatives(
    knots: Any, degree: int, h: Any, u: Any, n_derivs: int, dim: int, n_weight_columns: int
) -> Any:
    x = as_f64(u)
    shape = x.shape
    x = x.reshape(-1)
    m = x.shape[0]
    n = int(n_derivs)
    p = int(degree)
    k = as_f64(knots)
    h4 = as_lanes(h) if n <= 2 else None
    if h4 is not None and n == 0:
        out = np.empty((m, 1, dim))
        curve_points(k, p, h4, x, dim, n_weight_columns, out)
        return out.reshape((1, *shape, dim))
    if h4 is not None and p <= 3 and m > 4 * h4.shape[0]:
        out = np.empty((n + 1, m, dim))
        curve_ders_taylor(k, p, h4, x, n, dim, n_weight_columns, binomial_table(n), out)
    else:
        out = np.empty((n + 1, m, dim))
        curve_general(k, p, as_f64(h), x, n, dim, n_weight_columns, binomial_table(n), out)
    return out.reshape((n + 1, *shape, dim))


def curve_hders(knots: Any, degree: int, h: Any, u: Any, n_derivs: int) -> NDArray[np.float64]:
    """Homogeneous curve derivatives (P&T A3.2), shape ``(n_derivs + 1, m, c)``.

    Same contract as :func:`gnurbs.core.evaluation.curve_hders` with ``xp=numpy``.

    Parameters
    ----------
    knots : ndarray
    degree : int
    h : ndarray, shape (n_ctrl, c)
    u : ndarray, shape (m,)
    n_derivs : int

    Returns
    -------
    ndarray, shape (n_derivs + 1, m, c)
    """
    return curve_derivatives(knots, degree, h, u, n_derivs, int(np.shape(h)[-1]), 0)


def surface_derivatives(
    ku: Any,
    kv: Any,
    p: int,
    q: int,
    h: Any,
    u: Any,
    v: Any,
    n: int,
    dim: int,
    n_weight_columns: int,
) -> NDArray[np.float64]:
    """Cartesian surface derivatives at paired ``(u[i], v[i])`` (P&T A3.6 and A4.4 fused).

    Parameters
    ----------
    ku, kv : ndarray, shapes (n_u + p + 1,), (n_v + q + 1,)
    p, q : int
    h : ndarray, shape (n_u, n_v, dim + n_weight_columns)
    u, v : ndarray, shape (m,)
        Parameters inside the domain (not checked).
    n : int
        Highest derivative order in each direction.
    dim, n_weight_columns : int

    Returns
    -------
    ndarray, shape (n + 1, n + 1, m, dim)
        ``[a, b, i]`` is ``d^(a+b) S / du^a dv^b`` at ``(u[i], v[i])``.
    """
    compute = _surface_compute(_surface_derivatives, p, q, n, dim, n_weight_columns)
    return finite_or_rescaled(compute, [ku, kv], [u, v], h, dim, n_weight_columns)


def _surface_compute(impl: Any, p: int, q: int, n: int, dim: int, nwc: int) -> Compute:
    """``impl(ku, kv, p, q, h, u, v, n, dim, nwc)`` as ``compute(knots, h, params)``."""
    return lambda k, hh, x: impl(k[0], k[1], p, q, hh, x[0], x[1], n, dim, nwc)


def _surface_loops(
    kernels: Any, tables: Any, h: Any, x: Any, y: Any, n: int, dim: int, nwc: int, m_v: int
) -> Any:
    """The point kernel (``n = 0``, ``c <= 4``) or the general one of a surface entry.

    ``kernels`` is ``(points, general)`` of :mod:`.surface`, ``tables`` is
    ``(ku, kv, p, q)``; parameters paired (``m_v = 1``: ``out`` has one
    column) or on a grid (``m_v = len(y)``). Returns shape
    ``(n + 1, n + 1, m_u, m_v, dim)``.
    """
    n = int(n)
    ku, kv, p, q = tables
    tables = (as_f64(ku), as_f64(kv), int(p), int(q))
    h4 = as_lanes(h) if n == 0 else None
    if h4 is not None:
        out = np.empty((x.shape[0], m_v, dim))
        kernels[0](*tables, h4, x, y, dim, nwc, out)
        return out[None, None]
    out = np.empty((n + 1, n + 1, x.shape[0], m_v, dim))
    kernels[1](*tables, as_f64(h), x, y, n, dim, nwc, binomial_table(n), out)
    return out


def _surface_derivatives(
    ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int, dim: int, nwc: int
) -> Any:
    x = as_f64(u).reshape(-1)
    y = as_f64(v).reshape(-1)
    paired = (surface_points, surface_general)
    return _surface_loops(paired, (ku, kv, p, q), h, x, y, n, dim, nwc, 1)[:, :, :, 0]


def surface_hders(
    ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int
) -> NDArray[np.float64]:
    """Homogeneous surface derivatives at paired parameters, ``(n+1, n+1, m, c)`` (P&T A3.6).

    Parameters
    ----------
    ku, kv : ndarray
    p, q : int
    h : ndarray, shape (n_u, n_v, c)
    u, v : ndarray, shape (m,)
    n : int

    Returns
    -------
    ndarray, shape (n + 1, n + 1, m, c)
    """
    return surface_derivatives(ku, kv, p, q, h, u, v, n, int(np.shape(h)[-1]), 0)


def grid_derivatives(
    ku: Any,
    kv: Any,
    p: int,
    q: int,
    h: Any,
    u: Any,
    v: Any,
    n: int,
    dim: int,
    n_weight_columns: int,
) -> NDArray[np.float64]:
    """Cartesian surface derivatives on the grid ``u x v`` (P&T A3.6 and A4.4 fused).

    Parameters are those of :func:`surface_derivatives`, with ``u`` of shape
    (m_u,) and ``v`` of shape (m_v,).

    Parameters
    ----------
    ku, kv : ndarray
    p, q : int
    h : ndarray, shape (n_u, n_v, c)
    u : ndarray, shape (m_u,)
    v : ndarray, shape (m_v,)
    n : int
    dim, n_weight_columns : int

    Returns
    -------
    ndarray, shape (n + 1, n + 1, m_u, m_v, dim)
    """
    compute = _surface_compute(_grid_derivatives, p, q, n, dim, n_weight_columns)
    return finite_or_rescaled(compute, [ku, kv], [u, v], h, dim, n_weight_columns, grid=True)


def _grid_derivatives(
    ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int, dim: int, nwc: int
) -> Any:
    if np.ndim(u) != 1 or np.ndim(v) != 1:
        from ..evaluation import grid_hders as _grid_hders
        from ..homogeneous import rational_surface_derivatives

        hd = _grid_hders(ku, kv, p, q, h, u, v, n, np)
        return rational_surface_derivatives(hd, dim, nwc, np)
    x = as_f64(u)
    y = as_f64(v)
    grid = (grid_points, grid_general)
    return _surface_loops(grid, (ku, kv, p, q), h, x, y, n, dim, nwc, y.shape[0])


def grid_hders(
    ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int
) -> NDArray[np.float64]:
    """Homogeneous surface derivatives on a grid, ``(n+1, n+1, m_u, m_v, c)`` (P&T A3.6).

    Parameters
    ----------
    ku, kv : ndarray
    p, q : int
    h : ndarray, shape (n_u, n_v, c)
    u : ndarray, shape (m_u,)
    v : ndarray, shape (m_v,)
    n : int

    Returns
    -------
    ndarray, shape (n + 1, n + 1, m_u, m_v, c)
    """
    return grid_derivatives(ku, kv, p, q, h, u, v, n, int(np.shape(h)[-1]), 0)


def curve_derivatives_normalized(
    knots: Any, degree: int, h: Any, u: Any, n_derivs: int, dim: int, n_weight_columns: int
) -> tuple[Any, int]:
    """Curve derivatives of the exactly rescaled curve in its rescaled parameter, and ``e_h``.

    For differential geometry without overflow or underflow of ``C'``, ``C''``
    (:func:`gnurbs.core.kernels.scaled.normalized_derivatives`): the curve is
    ``2**e_h`` times the rescaled one, whose derivatives are returned, shape
    ``(n_derivs + 1, m, dim)``.

    Parameters
    ----------
    knots : ndarray
    degree : int
    h : ndarray, shape (n_ctrl, c)
    u : ndarray, shape (m,)
    n_derivs : int
    dim, n_weight_columns : int

    Returns
    -------
    ders : ndarray, shape (n_derivs + 1, m, dim)
    e_h : int
    """
    compute = _curve_compute(degree, n_derivs, dim, n_weight_columns)
    return normalized_derivatives(compute, [knots], [u], h, dim, n_weight_columns)


def surface_derivatives_normalized(
    ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int, dim: int, nwc: int
) -> tuple[Any, int]:
    """Surface counterpart of :func:`curve_derivatives_normalized` at paired ``(u[i], v[i])``.

    Parameters
    ----------
    ku, kv : ndarray
    p, q : int
    h : ndarray, shape (n_u, n_v, c)
    u, v : ndarray, shape (m,)
    n : int
    dim, nwc : int
        Dimension and number of weight columns.

    Returns
    -------
    ders : ndarray, shape (n + 1, n + 1, m, dim)
    e_h : int
    """
    compute = _surface_compute(_surface_derivatives, p, q, n, dim, nwc)
    return normalized_derivatives(compute, [ku, kv], [u, v], h, dim, nwc)
