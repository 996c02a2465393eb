"""Least motion of the control variables (Xie & Qin, Sec. 3.4).

The discrete form (eq. 3) ``sum_i sigma_i (p_i - p_i^0)^2`` ties every chosen
degree of freedom to its initial value by a spring of stiffness ``sigma_i``.
The continuous forms hold the position, the normal or the curvature of the
geometry at chosen parameters (or integrated over the whole domain) to the
values of a reference geometry.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from .._errors import OperationError, ParameterError
from .._guards import expect_type
from .compose import Functional
from .curves import curvature, dot, safe_div, safe_sqrt
from .elements import curve_samples, surface_samples
from .quadrature import Rule, as_rule
from .staging import Term
from .surfaces import fundamental_forms, gaussian_curvature_of, mean_curvature_of  # noqa: F401

__all__ = ["least_motion", "hold_position", "hold_normal", "hold_curvature"]


def _is_curve(geometry: Any) -> bool:
    from ..core.curve import Curve

    return isinstance(geometry, Curve)


def _check_reference(reference: Any) -> None:
    """``reference`` is a concrete Curve or Surface (:class:`~gnurbs.ArgumentTypeError`)."""
    from ..core.curve import Curve
    from ..core.surface import Surface

    expect_type(reference, "reference", Curve | Surface, "a gnurbs.Curve or gnurbs.Surface")


def least_motion(
    reference: Any,
    *,
    control_points: Any = 1.0,
    weights: Any = 1.0,
    knots: Any = 1.0,
    dof: Any = None,
) -> Functional:
    """Discrete least motion ``sum_i sigma_i (p_i - p_i^0)^2`` (Xie & Qin eq. 3).

    Parameters
    ----------
    reference : Curve or Surface
        The initial geometry ``p^0``.
    control_points, weights, knots : float or array_like
        Stiffness ``sigma``, broadcast against the corresponding leaf (control
        points of shape ``(n_ctrl, dim)`` accept a per-point ``(n_ctrl, 1)``;
        for a surface ``knots`` may be a pair for ``(U, V)``).
    dof : Freedom, optional
        Only the entries that this :class:`~gnurbs.energy.freedom.Freedom`
        moves (free ones and their tied copies) count.

    Returns
    -------
    Functional

    >>> import gnurbs
    >>> c = gnurbs.Curve(1, [0, 0, 1, 1], [[0, 0], [1, 0]])
    >>> moved = gnurbs.Curve(1, [0, 0, 1, 1], [[0, 0], [1, 2]])
    >>> least_motion(c, knots=0.0)(moved)
    4.0
    """
    _check_reference(reference)
    ref_cp = np.asarray(reference.control_points, dtype=np.float64)
    ref_w = None if reference.weights is None else np.asarray(reference.weights, dtype=np.float64)
    ref_k = [np.asarray(k, dtype=np.float64) for k in _knot_list(reference)]
    s_cp = np.broadcast_to(np.asarray(control_points, dtype=np.float64), ref_cp.shape)
    s_w = (
        None
        if ref_w is None
        else np.broadcast_to(np.asarray(weights, dtype=np.float64), ref_w.shape)
    )
    kk = knots if isinstance(knots, tuple | list) and len(ref_k) == 2 else [knots] * len(ref_k)
    s_k = [
        np.broadcast_to(np.asarray(s, dtype=np.float64), r.shape)
        for s, r in zip(kk, ref_k, strict=True)
    ]
    if dof is not None:
        m_cp, m_w, m_k = dof.masks()
        s_cp = s_cp * m_cp
        s_w = None if s_w is None else s_w * m_w
        s_k = [s * m for s, m in zip(s_k, m_k, strict=True)]

    params = (
        (s_cp, ref_cp),
        None if s_w is None or ref_w is None else (s_w, ref_w),
        tuple(zip(s_k, ref_k, strict=True)),
    )
    key = ("least_motion", params[1] is not None, len(ref_k))
    term = Term(key, _motion, params, direct=True)
    return Functional(
        lambda g: _motion(g, params),
        name="least_motion",
        terms=((1.0, term),),
        requires=_like(reference, "least_motion"),
    )


def _like(reference: Any, name: str) -> tuple[tuple[str, str], ...]:
    """The functional applies to geometry of the reference's kind (checked on every call)."""
    return (("curve" if _is_curve(reference) else "surface", name),)


def _motion(geometry: Any, params: Any) -> Any:
    """``sum sigma (p - p0)^2`` over control points, weights and knots (``params``)."""
    (s_cp, ref_cp), wts, knots = params
    total = jnp.sum(s_cp * (jnp.asarray(geometry.control_points) - ref_cp) ** 2)
    if wts is not None:
        total = total + jnp.sum(wts[0] * (jnp.asarray(geometry.weights) - wts[1]) ** 2)
    for (s, r), k in zip(knots, _knot_list(geometry), strict=True):
        total = total + jnp.sum(s * (jnp.asarray(k) - r) ** 2)
    return total


def _knot_list(geometry: Any) -> list[Any]:
    return [geometry.knots] if _is_curve(geometry) else list(geometry.knots)


def unit_normal(geometry: Any, d: Any) -> jax.Array:
    """Unit normal from derivatives: surface ``S_u x S_v``; 2-D curve rotated tangent;
    other curves the Frenet principal normal.

    Parameters
    ----------
    geometry : Curve or Surface
        Tells the kind and the dimension.
    d : array_like
        Derivatives: a curve's ``(n_derivs + 1, ..., dim)`` (``n_derivs >= 2``), a
        surface's partials ``(>= 2, >= 2, ..., 3)``.

    Returns
    -------
    jax.Array, shape (..., dim)
        Unit normals (0 where undefined).
    """
    if not _is_curve(geometry):
        n = jnp.cross(d[1, 0], d[0, 1])
        return safe_div(n, safe_sqrt(dot(n, n))[..., None])
    d1, d2 = d[1], d[2]
    if geometry.dim == 2:
        t = jnp.stack([-d1[..., 1], d1[..., 0]], axis=-1)
        return safe_div(t, safe_sqrt(dot(t, t))[..., None])
    t = safe_div(d1, safe_sqrt(dot(d1, d1))[..., None])
    n = d2 - dot(d2, t)[..., None] * t
    return safe_div(n, safe_sqrt(dot(n, n))[..., None])


def _quantity(kind: str, geometry: Any, d: Any) -> Any:
    """Held quantity at samples: shape ``(..., k)``."""
    if kind == "position":
        return d[0] if _is_curve(geometry) else d[0, 0]
    if kind == "normal":
        return unit_normal(geometry, d)
    if _is_curve(geometry):
        return curvature(d)[..., None]
    if geometry.dim != 3:
        raise OperationError(f"surface curvature needs dim == 3: dim={geometry.dim}")
    dd = d[:3, :3]
    return jnp.stack([mean_curvature_of(dd), gaussian_curvature_of(dd)], axis=-1)


def _hold(
    kind: str,
    reference: Any,
    u: Any,
    v: Any,
    stiffness: Any,
    n_gauss: int,
    rule: Rule | None,
) -> Functional:
    _check_reference(reference)
    n = 0 if kind == "position" else 2
    if kind == "normal" and not _is_curve(reference) and reference.dim != 3:
        raise OperationError(f"surface normals need dim == 3: dim={reference.dim}")
    sigma = np.asarray(stiffness, dtype=np.float64)
    if u is not None:
        uu = np.atleast_1d(np.asarray(u, dtype=np.float64))
        if _is_curve(reference):
            target = np.asarray(
                _quantity(kind, reference, jnp.asarray(reference.derivatives(uu, n)))
            )

            def fn(geometry: Any) -> Any:
                q = _quantity(kind, geometry, geometry.derivatives(jnp.asarray(uu), n))
                return jnp.sum(sigma * jnp.sum((q - target) ** 2, axis=-1))

        else:
            if v is None:
                raise ParameterError("v is required with u for a surface")
            vv = np.atleast_1d(np.asarray(v, dtype=np.float64))
            d0 = jnp.asarray(reference.derivatives(uu, vv, n))
            target = np.asarray(_quantity(kind, reference, d0))

            def fn(geometry: Any) -> Any:
                d = geometry.derivatives(jnp.asarray(uu), jnp.asarray(vv), n)
                q = _quantity(kind, geometry, d)
                return jnp.sum(sigma * jnp.sum((q - target) ** 2, axis=-1))

        return Functional(fn, name=f"hold_{kind}", requires=_like(reference, f"hold_{kind}"))
    r = as_rule(rule, n_gauss)

    def fn_int(geometry: Any) -> Any:
        if _is_curve(geometry):
            s = curve_samples(geometry, r, n)
            d0 = reference.derivatives(s.u.reshape(-1), n).reshape(s.ders.shape)
        else:
            s = surface_samples(geometry, r, r, n)
            uu, vv = jnp.broadcast_arrays(s.u, s.v, s.weights)[:2]
            d0 = reference.derivatives(uu.reshape(-1), vv.reshape(-1), n).reshape(s.ders.shape)
        q = _quantity(kind, geometry, s.ders)
        q0 = _quantity(kind, reference, d0)
        return jnp.sum(s.weights * sigma * jnp.sum((q - q0) ** 2, axis=-1))

    name = f"hold_{kind}(integral)"
    return Functional(fn_int, name=name, requires=_like(reference, name))


def hold_position(
    reference: Any,
    u: Any = None,
    v: Any = None,
    *,
    stiffness: Any = 1.0,
    n_gauss: int = 6,
    rule: Rule | None = None,
) -> Functional:
    """``sum_k sigma_k |C(u_k) - C^0(u_k)|^2`` (surfaces: at paired ``(u_k, v_k)``).

    With ``u=None``: the continuous form ``int sigma |C(u) - C^0(u)|^2 du`` over
    the domain (Xie & Qin Sec. 3.4), by quadrature on the spans of the
    geometry being evaluated.

    Parameters
    ----------
    reference : Curve or Surface
        The geometry whose position is held.
    u, v : array_like, shape (m,), optional
        Paired parameters (``v`` for surfaces); ``u=None`` integrates over the domain.
    stiffness : float or array_like, shape (m,)
        ``sigma``, broadcast against the points.
    n_gauss : int, default 6
        Gauss nodes per span (and direction) of the continuous form, ``1 .. 64``.
    rule : Rule, optional
        Quadrature rule of the continuous form.

    Returns
    -------
    Functional
        A scalar functional of geometry of the reference's kind.
    """
    return _hold("position", reference, u, v, stiffness, n_gauss, rule)


def hold_normal(
    reference: Any,
    u: Any = None,
    v: Any = None,
    *,
    stiffness: Any = 1.0,
    n_gauss: int = 6,
    rule: Rule | None = None,
) -> Functional:
    """``sum_k sigma_k |N(u_k) - N^0(u_k)|^2`` for unit normals (or integrated over the domain).

    Surfaces: ``S_u x S_v / |S_u x S_v|``; planar curves: the tangent turned
    by +90 degrees; other curves: the Frenet principal normal.

    Parameters
    ----------
    reference : Curve or Surface
        The geometry whose unit normal is held.
    u, v : array_like, shape (m,), optional
        Paired parameters (``v`` for surfaces); ``u=None`` integrates over the domain.
    stiffness : float or array_like, shape (m,)
        ``sigma``, broadcast against the points.
    n_gauss : int, default 6
        Gauss nodes per span (and direction) of the continuous form, ``1 .. 64``.
    rule : Rule, optional
        Quadrature rule of the continuous form.

    Returns
    -------
    Functional
        A scalar functional of geometry of the reference's kind.
    """
    return _hold("normal", reference, u, v, stiffness, n_gauss, rule)


def hold_curvature(
    reference: Any,
    u: Any = None,
    v: Any = None,
    *,
    stiffness: Any = 1.0,
    n_gauss: int = 6,
    rule: Rule | None = None,
) -> Functional:
    """``sum_k sigma_k (kappa(u_k) - kappa^0(u_k))^2`` (or integrated over the domain).

    Surfaces hold the mean and Gaussian curvatures:
    ``(H - H^0)^2 + (K - K^0)^2``.

    Parameters
    ----------
    reference : Curve or Surface
        The geometry whose curvature is held.
    u, v : array_like, shape (m,), optional
        Paired parameters (``v`` for surfaces); ``u=None`` integrates over the domain.
    stiffness : float or array_like, shape (m,)
        ``sigma``, broadcast against the points.
    n_gauss : int, default 6
        Gauss nodes per span (and direction) of the continuous form, ``1 .. 64``.
    rule : Rule, optional
        Quadrature rule of the continuous form.

    Returns
    -------
    Functional
        A scalar functional of geometry of the reference's kind.
    """
    return _hold("curvature", reference, u, v, stiffness, n_gauss, rule)
