"""Derivatives of curves and surfaces as curves and surfaces (exact).

* B-spline: the hodograph (Piegl & Tiller eq. 3.8-3.10, A3.3): degree
  ``p - 1``, knots without their first and last entry, control points
  ``Q_i = p (P_{i+1} - P_i) / (u_{i+p+1} - u_{i+1})``; for surfaces along one
  direction (eq. 3.17).
* NURBS and GNURBS: the quotient rule ``(A / w)' = (A' w - A w') / w^2`` for every
  coordinate's numerator ``A = w P`` and weight ``w`` (one weight column for a
  NURBS, one per coordinate for a GNURBS), with the products computed exactly by
  :func:`gnurbs.multiply` (Taheri et al. Lemma 1-2): the derivative is the
  NURBS (or GNURBS) of degree ``2p`` with weights ``w^2``, on a common knot vector.
"""

from __future__ import annotations

from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from .._errors import ParameterError
from .._guards import MAX_RESULT_DEGREE, expect_type
from ..core.curve import Curve
from ..core.surface import Surface
from ..operations import multiply

__all__ = ["derivative_curve", "derivative_surface", "hodograph"]


def hodograph(
    degree: int, knots: NDArray[np.float64], coefs: NDArray[np.float64], *, axis: int = 0
) -> tuple[int, NDArray[np.float64], NDArray[np.float64]]:
    """Coefficients of the derivative of a spline along ``axis`` (Piegl & Tiller eq. 3.8).

    Parameters
    ----------
    degree : int
    knots : ndarray, shape (n + degree + 1,)
    coefs : ndarray, shape (..., n, ...)
        ``n`` coefficients along ``axis``.

    Returns
    -------
    degree : int
        ``max(degree - 1, 0)``.
    knots : ndarray, shape (n + degree - 1,)
        (unchanged for degree 0, whose derivative is zero).
    coefs : ndarray, shape (..., n - 1, ...)

    >>> k = np.array([0.0, 0, 0, 1, 1, 1])
    >>> hodograph(2, k, np.array([[0.0], [1.0], [3.0]]))[2].ravel().tolist()
    [2.0, 4.0]
    """
    p = int(degree)
    c = np.moveaxis(np.asarray(coefs, dtype=np.float64), axis, 0)
    if p == 0:
        return 0, np.asarray(knots), np.moveaxis(np.zeros_like(c), 0, axis)
    k = np.asarray(knots, dtype=np.float64)
    n = c.shape[0]
    den = k[p + 1 : p + n] - k[1:n]
    with np.errstate(divide="ignore", invalid="ignore"):
        factor = np.where(den > 0, p / den, 0.0)
    d = (c[1:] - c[:-1]) * factor.reshape((-1,) + (1,) * (c.ndim - 1))
    keep = den > 0  # a zero-length support: that basis function and one copy of its knot go
    k1 = k[1:-1]
    k1 = np.delete(k1, np.flatnonzero(~keep))
    return p - 1, k1, np.moveaxis(d[keep], 0, axis)


def _union(knot_vectors: list[NDArray[np.float64]]) -> NDArray[np.float64]:
    vals = np.unique(np.concatenate(knot_vectors))
    mult = np.max([[np.count_nonzero(kv == x) for x in vals] for kv in knot_vectors], axis=0)
    return np.repeat(vals, mult)


def _missing(knots: NDArray[np.float64], target: NDArray[np.float64]) -> NDArray[np.float64]:
    vals, counts = np.unique(target, return_counts=True)
    have = np.array([np.count_nonzero(knots == x) for x in vals])
    return np.repeat(vals, np.maximum(counts - have, 0))


def _duplicate(
    degree: int, knots: NDArray[np.float64], coefs: NDArray[np.float64], value: float, axis: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Raise a knot of multiplicity ``degree`` to ``degree + 1`` (A5.1: a copied coefficient)."""
    r = int(np.searchsorted(knots, value, side="left"))
    c = np.moveaxis(coefs, axis, 0)
    c = np.concatenate([c[:r], c[r - 1 : r], c[r:]])
    return np.insert(knots, r, value), np.moveaxis(c, 0, axis)


def _match_knots(
    degree: int, knots: NDArray[np.float64], h: NDArray[np.float64], target: Any, axis: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Refine ``(knots, h)`` along ``axis`` to the knot vector ``target`` (a superset)."""
    from ..algorithms import insertion

    extra = _missing(knots, target)
    vals, counts = np.unique(extra, return_counts=True)
    full = []
    for x, n in zip(vals.tolist(), counts.tolist(), strict=True):  # distinct knots
        have = int(np.count_nonzero(knots == x))
        if have + n > degree:
            full.append(x)
    ins = np.concatenate(
        [np.repeat(vals, counts)[~np.isin(np.repeat(vals, counts), full)]]
        + [np.full(max(degree - int(np.count_nonzero(knots == x)), 0), x) for x in full]
    )
    if ins.size:
        knots, h = insertion.refine(degree, knots, h, np.sort(ins), axis=axis)
    for x in full:  # multiplicity degree + 1: a discontinuity of the derivative
        knots, h = _duplicate(degree, knots, h, x, axis)
    return knots, h


def _refine_curve(c: Curve, target: NDArray[np.float64]) -> Curve:
    k, h = _match_knots(c.degree, np.asarray(c.knots), np.asarray(c.homogeneous), target, 0)
    return Curve._from_homogeneous(c.degree, k, h, c.dim, c.n_weight_columns)


def _quotient_curve(c: Curve) -> Curve:
    p, dim, kw = c.degree, c.dim, c.n_weight_columns
    h, knots = np.asarray(c.homogeneous), np.asarray(c.knots)
    nums, dens = [], []
    for d in range(dim):  # coordinates
        a = Curve(p, knots, h[:, d : d + 1])
        w = Curve(p, knots, h[:, dim + (d if kw > 1 else 0)][:, None])
        da = Curve(*hodograph(p, knots, h[:, d : d + 1]))
        dw = Curve(*hodograph(p, knots, w.control_points))
        t1, t2 = cast(Curve, multiply(da, w)), cast(Curve, multiply(a, dw))
        target = _union([np.asarray(t1.knots), np.asarray(t2.knots)])
        t1, t2 = _refine_curve(t1, target), _refine_curve(t2, target)
        nums.append(Curve(t1.degree, target, t1.control_points - t2.control_points))
        dens.append(cast(Curve, multiply(w, w)) if d == 0 or kw > 1 else dens[0])
    nums = [n.elevate_degree(1) for n in nums]
    target = _union([np.asarray(x.knots) for x in nums + dens])
    nums = [_refine_curve(x, target) for x in nums]
    dens = [_refine_curve(x, target) for x in dens]
    wts = np.stack([np.asarray(x.control_points)[:, 0] for x in dens], axis=1)
    num = np.stack([np.asarray(x.control_points)[:, 0] for x in nums], axis=1)
    cp = num / wts
    return Curve(2 * p, target, cp, wts[:, 0] if kw == 1 else wts)


def _check_order(order: Any, name: str = "order", *, degree: int, rational: bool) -> int:
    """Differentiation steps: ``order``, at most ``degree + 1`` for a B-spline (the zero
    curve after that); a rational step doubles the degree (``MAX_RESULT_DEGREE``)."""
    if isinstance(order, bool) or not isinstance(order, int | np.integer) or order < 0:
        raise ParameterError(f"{name} must be a non-negative integer: got {order!r}")
    if not rational:
        return min(int(order), degree + 1)
    if order > 0 and degree * 2 ** min(int(order), 64) > MAX_RESULT_DEGREE:
        raise ParameterError(
            f"{name} must keep the exact derivative's degree (here {degree} * 2**{name}) "
            f"<= {MAX_RESULT_DEGREE} (MAX_RESULT_DEGREE, docs/limits.md): got {int(order)}"
        )
    return int(order)


def derivative_curve(curve: Curve, order: int = 1) -> Curve:
    """The ``order``-th derivative ``C^(order)(u)`` as a curve, exactly.

    Parameters
    ----------
    curve : Curve
        B-spline (the hodograph, degree ``p - 1``), NURBS or GNURBS (the quotient
        rule with exact products: degree ``2p`` per differentiation, weights ``w^2``).
    order : int

    Returns
    -------
    Curve
        On the same domain; ``derivative_curve(c).evaluate(u) == c.derivatives(u, 1)[1]``.

    Examples
    --------
    >>> import gnurbs
    >>> d = derivative_curve(gnurbs.circle([0, 0], 1.0))
    >>> u = np.linspace(0, 1, 7)
    >>> bool(np.allclose(d.evaluate(u), gnurbs.circle([0, 0], 1.0).derivatives(u, 1)[1]))
    True
    """
    c = expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    for _ in range(_check_order(order, degree=curve.degree, rational=curve.weights is not None)):
        if c.weights is None:
            c = Curve(*hodograph(c.degree, np.asarray(c.knots), np.asarray(c.control_points)))
        else:
            c = _quotient_curve(c)
    return c


def _refine_to(s: Surface, target: tuple[NDArray[np.float64], NDArray[np.float64]]) -> Surface:
    knots, h = list(s.knots), np.asarray(s.homogeneous)
    for axis in (0, 1):
        knots[axis], h = _match_knots(
            s.degrees[axis], np.asarray(knots[axis]), h, target[axis], axis
        )
    return Surface._from_homogeneous(s.degrees, (knots[0], knots[1]), h, s.dim, s.n_weight_columns)


def _unify(surfaces: list[Surface]) -> tuple[list[Surface], Any]:
    target = (
        _union([np.asarray(s.knots[0]) for s in surfaces]),
        _union([np.asarray(s.knots[1]) for s in surfaces]),
    )
    return [_refine_to(s, target) for s in surfaces], target


def _partial_bspline(s: Surface, axis: int) -> Surface:
    degs, knots = list(s.degrees), list(s.knots)
    degs[axis], knots[axis], cp = hodograph(
        degs[axis], np.asarray(knots[axis]), np.asarray(s.control_points), axis=axis
    )
    return Surface((degs[0], degs[1]), (knots[0], knots[1]), cp)


def _quotient_surface(s: Surface, axis: int) -> Surface:
    dim, kw = s.dim, s.n_weight_columns
    h = np.asarray(s.homogeneous)

    def scalar(col: NDArray[np.float64]) -> Surface:
        return Surface(s.degrees, s.knots, col[..., None])

    nums, dens = [], []
    for d in range(dim):  # coordinates
        a, w = scalar(h[..., d]), scalar(h[..., dim + (d if kw > 1 else 0)])
        f1 = cast(Surface, multiply(_partial_bspline(a, axis), w))
        (t1, t2), _ = _unify([f1, cast(Surface, multiply(a, _partial_bspline(w, axis)))])
        num = Surface(t1.degrees, t1.knots, t1.control_points - t2.control_points)
        nums.append(num.elevate_degree(*((1, 0) if axis == 0 else (0, 1))))
        dens.append(cast(Surface, multiply(w, w)) if d == 0 or kw > 1 else dens[0])
    allv, target = _unify(nums + dens)
    nums, dens = allv[:dim], allv[dim:]
    wts = np.stack([np.asarray(x.control_points)[..., 0] for x in dens], axis=-1)
    num = np.stack([np.asarray(x.control_points)[..., 0] for x in nums], axis=-1)
    return Surface(nums[0].degrees, target, num / wts, wts[..., 0] if kw == 1 else wts)


def derivative_surface(surface: Surface, u: int = 1, v: int = 0) -> Surface:
    """The partial derivative ``d^(u+v) S / du^u dv^v`` as a surface, exactly.

    B-spline: the hodograph along each direction (eq. 3.17); NURBS and GNURBS:
    the quotient rule with exact tensor-product products (:func:`gnurbs.multiply`).

    Parameters
    ----------
    surface : Surface
    u, v : int
        Orders of differentiation in each direction.

    Returns
    -------
    Surface

    Examples
    --------
    >>> import gnurbs
    >>> s = gnurbs.sphere([0, 0, 0], 1.0)
    >>> su = derivative_surface(s, 1, 0)
    >>> x, y = np.array([0.1, 0.4]), np.array([0.3, 0.8])
    >>> bool(np.allclose(su.evaluate(x, y), s.derivatives(x, y, 1)[1, 0]))
    True
    """
    s = expect_type(surface, "surface", Surface, "a gnurbs.Surface")
    (p, q), rational = surface.degrees, surface.weights is not None
    orders = [_check_order(u, "u", degree=p, rational=False)]
    orders.append(_check_order(v, "v", degree=q, rational=False))
    if rational:  # each step doubles both degrees
        orders = [int(u), int(v)]
        if sum(orders) and p * q * 4 ** min(sum(orders), 64) > MAX_RESULT_DEGREE:
            raise ParameterError(
                f"u + v must keep the exact derivative's degrees ({p} and {q} times 2**(u + v)) "
                f"at a product <= {MAX_RESULT_DEGREE} (MAX_RESULT_DEGREE, docs/limits.md): "
                f"got u={orders[0]}, v={orders[1]}"
            )
    for axis, n in ((0, orders[0]), (1, orders[1])):
        for _ in range(n):
            s = _partial_bspline(s, axis) if s.weights is None else _quotient_surface(s, axis)
    return s
