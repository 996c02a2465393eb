"""Scale-aware derivatives: exact power-of-two rescaling, then a gnurbs error (never inf/NaN).

The policy of issue 13 for derivatives of valid geometry (``docs/limits.md``):

1. A derivative is first computed as is. Only when a value is not finite the
   computation is repeated on an exactly rescaled problem:

   * the homogeneous coefficients ``[w P, w]`` are multiplied by powers of two:
     per weight column with its coordinates (a rational geometry is unchanged
     by a common factor of a coordinate and its weights), then the coordinates
     (the geometry and its derivatives scale with them);
   * each knot vector and its parameters are multiplied by a power of two that
     brings the largest knot near 1 (``d^k C / du^k`` then scales by
     ``2^(e k)``), unless that would make a knot or a knot gap subnormal.

   Powers of two are exact in float64 (no subnormals), so the rescaled result
   equals the direct one wherever both are finite; the rescaling only removes
   intermediate overflow (huge weights, huge coordinates over near-duplicate
   knots whose derivative still exists in float64).
2. If a value is still not finite, the derivative itself lies outside the
   float64 range (``|d| > 1.8e308``, or terms of that size cancel):
   :class:`~gnurbs.OperationError` names the order and the parameter.

:func:`normalized_derivatives` always rescales and returns the derivatives
with respect to the rescaled parameters of the rescaled geometry. Curvature,
torsion and the normal do not depend on the parameterization (and scale simply
with the coordinates), so they are computed from these without overflow or
underflow of ``C'`` and ``C''`` themselves. :func:`unit` normalizes vectors
without squaring them.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..._errors import OperationError

__all__ = [
    "finite_or_rescaled",
    "normalized_derivatives",
    "unit",
    "unscale",
]

_TINY = float(np.finfo(np.float64).tiny)

Compute = Callable[[Sequence[Any], Any, Sequence[Any]], Any]
"""``compute(knots, h, params)``: derivatives from one knot vector and one parameter array
per direction and the homogeneous coefficients ``h`` (orders on the first axes)."""


def _exponent(a: Any) -> int:
    """``e`` with ``max |a| * 2**-e`` in ``[0.5, 1)`` (0 for an empty or zero array)."""
    top = float(np.max(np.abs(a))) if np.size(a) else 0.0
    return int(np.frexp(top)[1]) if 0.0 < top < np.inf else 0


def _scaled_coefficients(h: Any, dim: int, n_weight_columns: int) -> tuple[Any, int]:
    """``h`` of the geometry times ``2**-e_h``, by exact powers of two, and ``e_h``.

    Rational: each weight column and its coordinates first share a power of two
    that brings the largest weight near 1 (the geometry is unchanged), then all
    coordinate columns share one that brings the largest near 1 (the geometry
    scales by ``2**-e_h``). A B-spline's coefficients are its coordinates.
    """
    h = np.array(h, dtype=np.float64)
    if n_weight_columns == 0:
        e = _exponent(h)
        return np.ldexp(h, -e), e
    groups = [list(range(dim + 1))] if n_weight_columns == 1 else [[j, dim + j] for j in range(dim)]
    for cols in groups:  # a coordinate (all, for a NURBS) and its own weight column
        h[..., cols] = np.ldexp(h[..., cols], -_exponent(h[..., cols[-1]]))
    e = _exponent(h[..., :dim])
    h[..., :dim] = np.ldexp(h[..., :dim], -e)
    return h, e


def _knot_exponent(knots: Any) -> int:
    """Power of two bringing the largest knot near 1, 0 if a knot or gap would turn subnormal."""
    k = np.asarray(knots, dtype=np.float64)
    e = _exponent(k[[0, -1]])
    gaps = np.diff(k)
    small = np.concatenate([np.abs(k[k != 0]), gaps[gaps > 0]])
    if e > 0 and small.size and np.ldexp(float(small.min()), -e) < _TINY:
        return 0
    return e


def _rescaled(
    compute: Compute,
    knots: Sequence[Any],
    params: Sequence[Any],
    h: Any,
    dim: int,
    n_weight_columns: int,
) -> tuple[Any, list[int], int]:
    hs, e_h = _scaled_coefficients(h, dim, n_weight_columns)
    e_k = [_knot_exponent(k) for k in knots]
    ks = [np.ldexp(np.asarray(k, dtype=np.float64), -e) for k, e in zip(knots, e_k, strict=True)]
    xs = [np.ldexp(np.asarray(x, dtype=np.float64), -e) for x, e in zip(params, e_k, strict=True)]
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):  # NumPy fallback
        out = compute(ks, hs, xs)
    return out, e_k, e_h


def finite_or_rescaled(
    compute: Compute,
    knots: Sequence[Any],
    params: Sequence[Any],
    h: Any,
    dim: int,
    n_weight_columns: int,
    *,
    grid: bool = False,
) -> NDArray[np.float64]:
    """``compute(knots, h, params)`` if finite, else the exactly rescaled computation.

    An error if that overflows too.

    Parameters
    ----------
    compute : callable
        ``compute(knots, h, params)``: the derivatives, shape
        ``(n + 1, [n + 1,] ..., dim)`` (orders on the first ``len(knots)`` axes).
    knots, params : sequences of ndarray
        One knot vector and one parameter array per parametric direction.
    h : ndarray, shape (..., dim + n_weight_columns)
    dim, n_weight_columns : int
    grid : bool
        Surface parameters form a grid ``u x v`` (else they are paired).

    Returns
    -------
    ndarray
        The shape of ``compute``'s result, every value finite.

    Raises
    ------
    OperationError
        A derivative outside the float64 range (order and parameters named).
    """
    out = compute(knots, h, params)
    if np.isfinite(out).all():
        return out
    d, e_k, e_h = _rescaled(compute, knots, params, h, dim, n_weight_columns)
    orders = np.indices(d.shape[: len(knots)])
    expo = np.asarray(e_h - sum(e * o for e, o in zip(e_k, orders, strict=True)))
    with np.errstate(over="ignore"):
        res = np.ldexp(d, np.reshape(expo, expo.shape + (1,) * (d.ndim - expo.ndim)))
    bad = ~np.isfinite(res)
    if bad.any():
        _raise_overflow(np.argwhere(bad)[0], params, len(knots), grid=grid)
    return res


def _raise_overflow(index: Any, params: Sequence[Any], n_dirs: int, *, grid: bool) -> None:
    order = [int(i) for i in index[:n_dirs]]
    rest = [int(i) for i in index[n_dirs:]]
    names = "uv"[:n_dirs]
    flat = [np.reshape(np.asarray(x, dtype=np.float64), -1) for x in params]
    if n_dirs == 1 or not grid:
        shape = np.shape(params[0])
        i = int(np.ravel_multi_index(rest[: len(shape)], shape)) if shape else 0
        at = [float(x[i]) for x in flat]
    else:
        at = [float(flat[0][rest[0]]), float(flat[1][rest[1]])]
    what = " ".join(f"d{n}^{o}" for n, o in zip(names, order, strict=True) if o)
    where = ", ".join(f"{n}={a}" for n, a in zip(names, at, strict=True))
    raise OperationError(
        f"the derivative d^{sum(order)}/{what or 'd' + names[0] + '^0'} at {where} is outside "
        "the float64 range "
        "(|value| > 1.8e308, or terms that large cancel), even with the coefficients and knots "
        "rescaled by powers of two: ask for a lower order there, or scale the geometry down"
    )


def normalized_derivatives(
    compute: Compute,
    knots: Sequence[Any],
    params: Sequence[Any],
    h: Any,
    dim: int,
    n_weight_columns: int,
) -> tuple[Any, int]:
    """Derivatives ``D`` of the rescaled geometry in the rescaled parameters, and ``e_h``.

    The geometry is ``2**e_h`` times the rescaled one, so a curvature is
    ``kappa(D) * 2**-e_h``, a Gaussian curvature ``K(D) * 2**(-2 e_h)``
    (curvatures do not depend on the parameterization).
    Parameters are paired (a curve, or a surface at ``(u[i], v[i])``).

    Parameters
    ----------
    compute : callable
        ``compute(knots, h, params)`` evaluates the derivatives.
    knots : sequence of ndarray
    params : sequence of ndarray
    h : ndarray
    dim, n_weight_columns : int

    Returns
    -------
    ders : ndarray
    e_h : int

    Raises
    ------
    OperationError
        If ``D`` is not finite (the derivatives do not exist in float64).
    """
    d, _, e_h = _rescaled(compute, knots, params, h, dim, n_weight_columns)
    bad = ~np.isfinite(d)
    if bad.any():
        _raise_overflow(np.argwhere(bad)[0], params, len(knots), grid=False)
    return d, e_h


def unit(v: Any, xp: Any) -> tuple[Any, Any]:
    """Unit vectors along the last axis and their norms, without squaring large values.

    Parameters
    ----------
    v : array, shape (..., dim)
    xp : module
        ``numpy`` or ``jax.numpy``.

    Returns
    -------
    (array, shape (..., dim), array, shape (...,))
        ``v / |v|`` and ``|v|`` (NaN direction where ``v`` is zero).

    Examples
    --------
    >>> u, n = unit(np.array([[3 * 2.0**700, 4 * 2.0**700]]), np)   # squares would overflow
    >>> u.tolist(), bool(n[0] == 5 * 2.0**700)
    ([[0.6, 0.8]], True)
    """
    top = xp.max(xp.abs(v), axis=-1, keepdims=True)
    w = v / xp.where(top > 0, top, 1.0)
    n = xp.sqrt(xp.sum(w * w, axis=-1, keepdims=True))
    u = xp.where(top > 0, w / xp.where(n > 0, n, 1.0), xp.nan)
    return u, (n * top)[..., 0]


def unscale(value: Any, exponent: int, what: str) -> NDArray[np.float64]:
    """``value * 2**exponent`` on the host; :class:`~gnurbs.OperationError` if it overflows.

    ``what`` names the quantity in the message (e.g. ``"Gaussian curvature"``);
    ``value`` may hold infinities from an overflow of its own computation (the
    callers compute it with float64 overflow ignored). An underflow gives 0 (or
    a subnormal), the correctly rounded value.

    Parameters
    ----------
    value : ndarray
    exponent : int
    what : str
        The quantity, for the message.

    Returns
    -------
    ndarray

    Examples
    --------
    >>> unscale(np.array([0.75]), 3, "curvature").tolist()
    [6.0]
    """
    with np.errstate(over="ignore"):
        out = np.ldexp(value, exponent) if exponent else np.asarray(value)
    bad = ~np.isfinite(out)
    if bad.any():
        raise OperationError(
            f"the {what} is outside the float64 range (|value| > 1.8e308) at point "
            f"{int(np.flatnonzero(np.reshape(bad, -1))[0])}: scale the geometry up"
        )
    return out
