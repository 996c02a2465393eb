"""Curve functionals (Xie & Qin, Sec. 3.2), exact and differentiable in all variables.

Every functional is a sum over knot spans of a quadrature of an integrand of
the derivatives at the nodes (eq. 9); the derivatives come from the per-element
rational Bezier form (:mod:`gnurbs.energy.elements`). ``measure="parameter"``
integrates in ``du`` as the paper does; ``measure="arc_length"`` integrates in
``ds = |C'| du`` and, for the functionals of a rate (``d kappa``, ``d tau``, the
derivatives of :func:`derivative_energy`), differentiates with respect to arc
length, so the value does not depend on the parameterization.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import jax
import jax.numpy as jnp

from .._errors import OperationError, ParameterError
from .._guards import MAX_DERIVATIVE_ORDER, bounded_int
from .compose import Primitive
from .elements import CurveSamples, curve_samples
from .quadrature import Rule, as_rule
from .staging import IntegralValue, integral, rule_key

__all__ = [
    "integrate_curve",
    "derivative_energy",
    "arc_length",
    "curvature_energy",
    "curve_curvature_variation",
    "arc_length_variation",
    "torsion_energy",
    "torsion_variation",
    "curvature",
    "torsion",
]

MEASURES = ("parameter", "arc_length")


def safe_sqrt(x: Any) -> jax.Array:
    """``sqrt(x)`` for ``x > 0``, else 0, with finite gradients (double ``where``).

    Parameters
    ----------
    x : array_like, any shape

    Returns
    -------
    jax.Array, shape of ``x``
    """
    pos = x > 0
    return jnp.where(pos, jnp.sqrt(jnp.where(pos, x, 1.0)), 0.0)


def safe_div(a: Any, b: Any) -> jax.Array:
    """``a / b`` where ``b != 0``, else 0, with finite gradients (double ``where``).

    Parameters
    ----------
    a, b : array_like
        Broadcastable arrays.

    Returns
    -------
    jax.Array, the broadcast shape
    """
    nz = b != 0
    return jnp.where(nz, a / jnp.where(nz, b, 1.0), 0.0)


def dot(a: Any, b: Any) -> jax.Array:
    """Dot product over the last axis.

    Parameters
    ----------
    a, b : array_like, shape (..., dim)

    Returns
    -------
    jax.Array, shape (...)
    """
    return jnp.sum(a * b, axis=-1)


def along(f: Callable[[Any], Any], ders: Any, m: int) -> jax.Array:
    """``d/du f(ders[:m])`` by the chain rule: a JVP with tangents ``ders[1 : m + 1]``.

    Parameters
    ----------
    f : callable
        A function of the derivatives ``ders[:m]``.
    ders : array_like, shape (n_derivs + 1, ..., dim)
        Derivatives ``d^k C / du^k``, ``k = 0 .. n_derivs``, ``n_derivs >= m``.
    m : int
        Number of derivative orders ``f`` reads.

    Returns
    -------
    jax.Array
        ``d f / du``, the shape of ``f``'s output.
    """
    return jax.jvp(f, (ders[:m],), (ders[1 : m + 1],))[1]


def speed(d: Any) -> jax.Array:
    """``|C'|`` from derivatives ``d`` (``d[1]`` used).

    Parameters
    ----------
    d : array_like, shape (n_derivs + 1, ..., dim)
        Derivatives, ``n_derivs >= 1``.

    Returns
    -------
    jax.Array, shape (...)
    """
    return safe_sqrt(dot(d[1], d[1]))


def curvature(d: Any) -> jax.Array:
    """Curvature from derivatives ``d[1], d[2]``: signed in 2-D, ``|C' x C''| / |C'|^3`` else.

    Parameters
    ----------
    d : array_like, shape (n_derivs + 1, ..., dim)
        Derivatives, ``n_derivs >= 2``.

    Returns
    -------
    jax.Array, shape (...)
    """
    d1, d2 = d[1], d[2]
    a = dot(d1, d1)
    if d1.shape[-1] == 2:
        return (d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]) / a**1.5
    cross2 = a * dot(d2, d2) - dot(d1, d2) ** 2
    return safe_sqrt(cross2) / a**1.5


def _curvature2(d: Any) -> Any:
    d1, d2 = d[1], d[2]
    a = dot(d1, d1)
    return jnp.maximum(a * dot(d2, d2) - dot(d1, d2) ** 2, 0.0) / a**3


def torsion(d: Any) -> jax.Array:
    """Torsion ``det(C', C'', C''') / |C' x C''|^2`` of a 3-D curve (0 where ``C' x C'' = 0``).

    Parameters
    ----------
    d : array_like, shape (n_derivs + 1, ..., 3)
        Derivatives, ``n_derivs >= 3``.

    Returns
    -------
    jax.Array, shape (...)
    """
    c = jnp.cross(d[1], d[2])
    return safe_div(dot(c, d[3]), dot(c, c))


def _check(curve: Any, measure: str) -> None:
    if measure not in MEASURES:
        raise ParameterError(f"measure must be one of {MEASURES} for a curve: got {measure!r}")


def integrate_curve(
    curve: Any,
    integrand: Callable[[CurveSamples], Any],
    *,
    n_derivs: int,
    measure: str = "parameter",
    n_gauss: int = 8,
    rule: Rule | None = None,
) -> IntegralValue:
    """``sum_e int_e integrand dmu`` over the spans of ``curve`` (Xie & Qin eq. 9).

    ``measure="arc_length"`` multiplies the integrand by ``|C'|``.

    Parameters
    ----------
    curve : Curve
        Concrete or traced.
    integrand : callable
        ``integrand(samples)`` of the :class:`~.elements.CurveSamples` at the
        nodes, values of shape ``(n_spans, n_points)``.
    n_derivs : int
        Highest derivative order the integrand reads.
    measure : {"parameter", "arc_length"}, default "parameter"
    n_gauss : int, default 8
        Gauss nodes per span when ``rule`` is None (``1 .. 64``).
    rule : Rule, optional
        Quadrature rule on each span.

    Returns
    -------
    jax.Array or placeholder
        The 0-d integral (:func:`.staging.integral`).
    """
    _check(curve, measure)
    n = max(n_derivs, 1 if measure == "arc_length" else 0)
    r = as_rule(rule, n_gauss)

    def total(s: CurveSamples) -> Any:
        f = integrand(s)
        if measure == "arc_length":
            f = f * speed(s.ders)
        return jnp.sum(s.weights * f)

    return integral(curve, ("curve", n, rule_key(r)), lambda g: curve_samples(g, r, n), total)


def _rate(curve: Any, q: Callable[[Any], Any], m: int, measure: str, n_gauss: int, rule: Any):
    """``int (dq/du)^2 du`` or ``int (dq/ds)^2 ds`` for ``q`` a function of ``ders[:m]``."""
    _check(curve, measure)
    r = as_rule(rule, n_gauss)

    def total(s: CurveSamples) -> Any:
        dq = along(q, s.ders, m)
        f = dq**2 if measure == "parameter" else safe_div(dq**2, speed(s.ders))
        return jnp.sum(s.weights * f)

    return integral(curve, ("curve", m, rule_key(r)), lambda g: curve_samples(g, r, m), total)


def _arc_derivative(d: Any, order: int) -> Any:
    """``d^order C / ds^order`` from ``d[: order + 1]`` (chain rule, repeated JVPs)."""
    if order == 0:
        return d[0]
    return along(lambda dd: _arc_derivative(dd, order - 1), d, order) / speed(d)[..., None]


def _derivative_energy(
    curve: Any,
    *,
    order: int = 2,
    measure: str = "parameter",
    n_gauss: int = 8,
    rule: Rule | None = None,
) -> Any:
    """``int |C^(order)|^2 du`` (Xie & Qin Sec. 3.2, simple quadratic forms).

    With ``measure="arc_length"``: ``int |d^order C / ds^order|^2 ds``
    (``order=2`` gives ``int kappa^2 ds``).
    """
    order = bounded_int(
        order, "order", low=0, high=MAX_DERIVATIVE_ORDER, limit_name="MAX_DERIVATIVE_ORDER"
    )
    _check(curve, measure)
    if measure == "parameter":
        return integrate_curve(
            curve,
            lambda s: dot(s.ders[order], s.ders[order]),
            n_derivs=order,
            n_gauss=n_gauss,
            rule=rule,
        )

    def f(s: CurveSamples) -> Any:
        g = _arc_derivative(s.ders, order)
        return dot(g, g)

    return integrate_curve(
        curve, f, n_derivs=max(order, 1), measure="arc_length", n_gauss=n_gauss, rule=rule
    )


def arc_length_impl(
    curve: Any, *, measure: str = "parameter", n_gauss: int = 8, rule: Rule | None = None
) -> IntegralValue:
    """Arc length ``int |C'| du`` (the same for both measures).

    Parameters
    ----------
    curve : Curve
    measure : {"parameter", "arc_length"}, default "parameter"
    n_gauss : int, default 8
        Gauss nodes per span when ``rule`` is None.
    rule : Rule, optional

    Returns
    -------
    jax.Array or placeholder
        The 0-d arc length (:func:`.staging.integral`).
    """
    _check(curve, measure)
    return integrate_curve(curve, lambda s: speed(s.ders), n_derivs=1, n_gauss=n_gauss, rule=rule)


def _curvature_energy(
    curve: Any, *, measure: str = "parameter", n_gauss: int = 8, rule: Rule | None = None
) -> Any:
    """``int kappa^2 du`` (or ``ds``); ``kappa^2 = |C' x C''|^2 / |C'|^6`` in any dimension."""
    return integrate_curve(
        curve,
        lambda s: _curvature2(s.ders),
        n_derivs=2,
        measure=measure,
        n_gauss=n_gauss,
        rule=rule,
    )


def _curvature_variation(
    curve: Any, *, measure: str = "parameter", n_gauss: int = 8, rule: Rule | None = None
) -> Any:
    """``int (d kappa / du)^2 du``, or ``int (d kappa / ds)^2 ds``; 0 for a circle."""
    return _rate(curve, curvature, 3, measure, n_gauss, rule)


def _arc_length_variation(
    curve: Any, *, measure: str = "parameter", n_gauss: int = 8, rule: Rule | None = None
) -> Any:
    """``int (d l / du)^2 du`` with ``l = |C'|`` the speed (or ``(dl/ds)^2 ds``)."""
    return _rate(curve, speed, 2, measure, n_gauss, rule)


def _need_3d(curve: Any) -> None:
    if curve.dim != 3:
        raise OperationError(f"torsion needs a 3-D curve: dim={curve.dim}")


def _torsion_energy(
    curve: Any, *, measure: str = "parameter", n_gauss: int = 8, rule: Rule | None = None
) -> Any:
    """``int tau^2 du`` (or ``ds``) of a 3-D curve."""
    _need_3d(curve)
    return integrate_curve(
        curve,
        lambda s: torsion(s.ders) ** 2,
        n_derivs=3,
        measure=measure,
        n_gauss=n_gauss,
        rule=rule,
    )


def _torsion_variation(
    curve: Any, *, measure: str = "parameter", n_gauss: int = 8, rule: Rule | None = None
) -> Any:
    """``int (d tau / du)^2 du`` (or ``(d tau / ds)^2 ds``) of a 3-D curve."""
    _need_3d(curve)
    return _rate(curve, torsion, 4, measure, n_gauss, rule)


derivative_energy = Primitive(_derivative_energy, name="derivative_energy", kind="curve")
arc_length = Primitive(arc_length_impl, name="arc_length", kind="curve")
curvature_energy = Primitive(_curvature_energy, name="curvature_energy", kind="curve")
curve_curvature_variation = Primitive(
    _curvature_variation, name="curve_curvature_variation", kind="curve"
)
arc_length_variation = Primitive(_arc_length_variation, name="arc_length_variation", kind="curve")
torsion_energy = Primitive(_torsion_energy, name="torsion_energy", kind="curve")
torsion_variation = Primitive(_torsion_variation, name="torsion_variation", kind="curve")
