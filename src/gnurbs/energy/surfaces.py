"""Surface functionals (Xie & Qin, Sec. 3.3), exact and differentiable in all variables.

Integrals run over the patches of the surface (eq. 9-10) with a tensor
Gauss rule per patch. ``measure="parameter"`` integrates in ``du dv`` as the
paper does; ``measure="area"`` integrates in ``dA = |S_u x S_v| du dv`` and,
for the curvature variation, uses the surface gradient
``|grad f|^2 = (G f_u^2 - 2 F f_u f_v + E f_v^2) / (E G - F^2)``, so the value
does not depend on the parameterization.

Principal curvatures are not smooth at umbilics (the sphere is all umbilics),
so the functionals use the smooth symmetric forms
``k1^2 + k2^2 = 4 H^2 - 2 K`` and
``|grad k1|^2 + |grad k2|^2 = 2 |grad H|^2 + |grad D|^2 / (2 D)`` with
``D = H^2 - K`` (the last term is 0 where ``D = 0``).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from .._errors import OperationError, ParameterError
from .._guards import expect_type
from ..core.knots import Array
from ..core.surface import Surface
from ..core.validation import is_traced
from .compose import Primitive
from .curves import safe_div, safe_sqrt
from .elements import SurfaceSamples, surface_data, surface_samples
from .quadrature import Rule, as_rule
from .staging import IntegralValue, integral, rule_key

__all__ = [
    "integrate_surface",
    "membrane_energy",
    "thin_plate_energy",
    "principal_curvature_energy",
    "area",
    "surface_curvature_variation",
    "area_variation",
    "gaussian_curvature",
    "mean_curvature",
    "fundamental_forms",
]

MEASURES = ("parameter", "area")


def _check(measure: str) -> None:
    if measure not in MEASURES:
        raise ParameterError(f"measure must be one of {MEASURES} for a surface: got {measure!r}")


def _need_3d(surface: Any) -> None:
    if surface.dim != 3:
        raise OperationError(f"surface curvature needs dim == 3: dim={surface.dim}")


def _dot(a: Any, b: Any) -> Any:
    """Dot product of vectors given as tuples of coordinate arrays."""
    out = a[0] * b[0]
    for c in range(1, len(a)):
        out = out + a[c] * b[c]
    return out


def _cross(a: Any, b: Any) -> tuple[Any, Any, Any]:
    """Cross product of 3-vectors given as tuples of coordinate arrays."""
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _split(d: Any) -> list[list[Any]]:
    """Component-last partials ``d[a, b, ..., dim]`` as nested lists of coordinate tuples."""
    d = jnp.asarray(d)
    return [
        [tuple(d[a, b, ..., c] for c in range(d.shape[-1])) for b in range(d.shape[1])]
        for a in range(d.shape[0])
    ]


def _forms(su: Any, sv: Any, suu: Any, suv: Any, svv: Any) -> tuple[Any, ...]:
    """``(E, F, G, L', M', N', W^2)`` with the unnormalized normal ``S_u x S_v``.

    ``L = L' / W`` etc. with ``W = |S_u x S_v|`` and ``W^2 = E G - F^2``.
    """
    e, f, g = _dot(su, su), _dot(su, sv), _dot(sv, sv)
    n = _cross(su, sv)
    return e, f, g, _dot(suu, n), _dot(suv, n), _dot(svv, n), e * g - f * f


def fundamental_forms(
    d: Any,
) -> tuple[jax.Array, jax.Array, jax.Array, jax.Array, jax.Array, jax.Array]:
    """``(E, F, G, L, M, N)`` from partial derivatives ``d[a, b]`` (``a + b <= 2``).

    ``d`` has shape ``(>= 3, >= 3, ..., 3)`` (component axis last). ``L, M, N``
    are taken with respect to the unit normal ``S_u x S_v / |S_u x S_v|``
    (0 where ``S_u x S_v = 0``).

    Parameters
    ----------
    d : array_like, shape (>= 3, >= 3, ..., 3)
        Partial derivatives ``d[a, b] = d^(a+b) S / du^a dv^b``, component axis last.

    Returns
    -------
    E, F, G, L, M, N : jax.Array, shape (...)
        The first and second fundamental form coefficients.
    """
    t = _split(d)
    e, f, g, ll, mm, nn, w2 = _forms(t[1][0], t[0][1], t[2][0], t[1][1], t[0][2])
    w = safe_sqrt(w2)
    return e, f, g, safe_div(ll, w), safe_div(mm, w), safe_div(nn, w)


def _hk_parts(su: Any, sv: Any, suu: Any, suv: Any, svv: Any) -> tuple[Any, Any]:
    """``(H, K)``: ``H = (E N' - 2 F M' + G L') / (2 W^3)``, ``K = (L' N' - M'^2) / W^4``.

    ``L', M', N'`` are taken about the unnormalized normal (:func:`_forms`).
    """
    e, f, g, ll, mm, nn, w2 = _forms(su, sv, suu, suv, svv)
    return (e * nn - 2 * f * mm + g * ll) / (2 * w2 * jnp.sqrt(w2)), (ll * nn - mm * mm) / (w2 * w2)


def _second(t: Any) -> tuple[Any, Any, Any, Any, Any]:
    return t[1][0], t[0][1], t[2][0], t[1][1], t[0][2]


def mean_curvature_of(d: Any) -> jax.Array:
    """Mean curvature from component-last partials ``d[a, b]`` (``a + b <= 2``).

    Parameters
    ----------
    d : array_like, shape (>= 3, >= 3, ..., 3)
        Partial derivatives ``d[a, b]``, component axis last.

    Returns
    -------
    jax.Array, shape (...)
        ``H`` at each point.
    """
    return _hk_parts(*_second(_split(d)))[0]


def gaussian_curvature_of(d: Any) -> jax.Array:
    """Gaussian curvature from component-last partials ``d[a, b]`` (``a + b <= 2``).

    Parameters
    ----------
    d : array_like, shape (>= 3, >= 3, ..., 3)
        Partial derivatives ``d[a, b]``, component axis last.

    Returns
    -------
    jax.Array, shape (...)
        ``K`` at each point.
    """
    return _hk_parts(*_second(_split(d)))[1]


def _jac_c(t: Any) -> Any:
    su, sv = t[1][0], t[0][1]
    return _dot(su, su) * _dot(sv, sv) - _dot(su, sv) ** 2


def _grad2(t: Any, fu: Any, fv: Any, measure: str) -> Any:
    """``f_u^2 + f_v^2`` (parameter) or the surface gradient norm ``|grad f|^2`` (area)."""
    if measure == "parameter":
        return fu**2 + fv**2
    su, sv = t[1][0], t[0][1]
    e, f, g = _dot(su, su), _dot(su, sv), _dot(sv, sv)
    return (g * fu**2 - 2 * f * fu * fv + e * fv**2) / (e * g - f * f)


def _integrate(
    surface: Any,
    integrand: Callable[[Any], Any],
    n_derivs: int,
    measure: str,
    n_gauss: int,
    rule: Rule | None,
) -> Any:
    """``sum w f(d)``, ``d[a][b]`` the per-coordinate partials (:func:`surface_data`)."""
    _check(measure)
    n = max(n_derivs, 1 if measure == "area" else 0)
    r = as_rule(rule, n_gauss)
    rk = rule_key(r)

    def sampling(m: int) -> tuple[Any, Callable[[Any], Any]]:
        def sample(g: Any) -> Any:
            s = surface_data(g, r, r, m)
            return s.ders, s.weights

        return ("surface", m, rk), sample

    def total(data: Any) -> Any:
        d, w = data
        f = integrand(d)
        if measure == "area":
            f = f * safe_sqrt(_jac_c(d))
        return jnp.sum(w * f)

    key, sample = sampling(n)
    # a sum of energies on one rule samples once, at the highest order (integrands read d[a][b])
    return integral(surface, key, sample, total, order=n, family=("surface", rk), widen=sampling)


def integrate_surface(
    surface: Any,
    integrand: Callable[[SurfaceSamples], Any],
    *,
    n_derivs: int,
    measure: str = "parameter",
    n_gauss: int = 6,
    rule: Rule | None = None,
) -> IntegralValue:
    """``sum_patches int int integrand dmu`` (Xie & Qin eq. 9); ``"area"`` multiplies by ``dA``.

    ``integrand`` receives a :class:`~gnurbs.energy.elements.SurfaceSamples`
    (component axis last).

    Parameters
    ----------
    surface : Surface
        Concrete or traced.
    integrand : callable
        ``integrand(samples)``: values at the nodes, shape of ``samples.weights``.
    n_derivs : int
        Highest total derivative order the integrand reads.
    measure : {"parameter", "area"}, default "parameter"
    n_gauss : int, default 6
        Gauss nodes per span and direction when ``rule`` is None (``1 .. 64``).
    rule : Rule, optional
        Quadrature rule in each direction.

    Returns
    -------
    jax.Array or placeholder
        The 0-d integral (:func:`.staging.integral`).
    """
    _check(measure)
    n = max(n_derivs, 1 if measure == "area" else 0)
    r = as_rule(rule, n_gauss)

    def total(s: SurfaceSamples) -> Any:
        f = integrand(s)
        if measure == "area":
            f = f * safe_sqrt(_jac_c(_split(s.ders)))
        return jnp.sum(s.weights * f)

    return integral(
        surface, ("surface_samples", n, rule_key(r)), lambda g: surface_samples(g, r, r, n), total
    )


def _membrane_energy(
    surface: Any,
    *,
    c1: float = 1.0,
    c2: float = 1.0,
    measure: str = "parameter",
    n_gauss: int = 6,
    rule: Rule | None = None,
) -> Any:
    """``int int c1 |S_u|^2 + c2 |S_v|^2 du dv`` (Xie & Qin Sec. 3.3)."""

    def f(d: Any) -> Any:
        return c1 * _dot(d[1][0], d[1][0]) + c2 * _dot(d[0][1], d[0][1])

    return _integrate(surface, f, 1, measure, n_gauss, rule)


def _thin_plate_energy(
    surface: Any,
    *,
    c1: float = 1.0,
    c2: float = 2.0,
    c3: float = 1.0,
    measure: str = "parameter",
    n_gauss: int = 6,
    rule: Rule | None = None,
) -> Any:
    """``int int c1 |S_uu|^2 + c2 |S_uv|^2 + c3 |S_vv|^2 du dv`` (Xie & Qin Sec. 3.3).

    The default ``c2 = 2`` gives the usual thin-plate energy.
    """

    def f(d: Any) -> Any:
        return (
            c1 * _dot(d[2][0], d[2][0]) + c2 * _dot(d[1][1], d[1][1]) + c3 * _dot(d[0][2], d[0][2])
        )

    return _integrate(surface, f, 2, measure, n_gauss, rule)


def _principal_curvature_energy(
    surface: Any,
    *,
    c1: float = 1.0,
    c2: float = 1.0,
    measure: str = "parameter",
    n_gauss: int = 6,
    rule: Rule | None = None,
) -> Any:
    """``int int c1 k1^2 + c2 k2^2`` with ``k1 >= k2`` (about the normal ``S_u x S_v``).

    Uses ``k1^2 + k2^2 = 4 H^2 - 2 K`` and ``k1^2 - k2^2 = 4 H sqrt(H^2 - K)``.
    """
    _need_3d(surface)

    def f(d: Any) -> Any:
        h, k = _hk_parts(*_second(d))
        total = 4 * h * h - 2 * k
        diff = 4 * h * safe_sqrt(h * h - k)
        return 0.5 * (c1 + c2) * total + 0.5 * (c1 - c2) * diff

    return _integrate(surface, f, 2, measure, n_gauss, rule)


def area_impl(
    surface: Any, *, measure: str = "parameter", n_gauss: int = 6, rule: Rule | None = None
) -> IntegralValue:
    """Area ``int int |S_u x S_v| du dv`` (the same for both measures; any dimension).

    Parameters
    ----------
    surface : Surface
    measure : {"parameter", "area"}, default "parameter"
    n_gauss : int, default 6
        Gauss nodes per span and direction when ``rule`` is None.
    rule : Rule, optional

    Returns
    -------
    jax.Array or placeholder
        The 0-d area (:func:`.staging.integral`).
    """
    _check(measure)
    return _integrate(surface, lambda d: safe_sqrt(_jac_c(d)), 1, "parameter", n_gauss, rule)


def _hk_both(d: Any) -> tuple[Any, Any, Any]:
    """``(H, K)`` and their ``u`` and ``v`` derivatives: one linearization, two tangents."""
    import jax

    primal, lin = jax.linearize(_hk_parts, *_second(d))
    tu = (d[2][0], d[1][1], d[3][0], d[2][1], d[1][2])
    tv = (d[1][1], d[0][2], d[2][1], d[1][2], d[0][3])
    return primal, lin(*tu), lin(*tv)


def _curvature_variation(
    surface: Any,
    *,
    measure: str = "parameter",
    n_gauss: int = 6,
    rule: Rule | None = None,
    umbilic_tol: float = 1e-8,
) -> Any:
    """``int int sum_{i,j} (d k_i / d u_j)^2`` (Xie & Qin Sec. 3.3); 0 for a sphere.

    With ``measure="area"``: ``int |grad k1|^2 + |grad k2|^2 dA``. Where
    ``H^2 - K <= umbilic_tol (H^2 + |K|)`` the point is taken as umbilic and the
    term ``|grad (H^2 - K)|^2 / (2 (H^2 - K))`` (singular there) is dropped.
    """
    _need_3d(surface)
    _check(measure)

    def f(d: Any) -> Any:
        (h, k), (hu, ku), (hv, kv) = _hk_both(d)
        disc = h * h - k
        du_, dv_ = 2 * h * hu - ku, 2 * h * hv - kv
        scale = h * h + jnp.abs(k)
        umbilic = disc <= umbilic_tol * scale
        return 2 * _grad2(d, hu, hv, measure) + 0.5 * jnp.where(
            umbilic, 0.0, safe_div(_grad2(d, du_, dv_, measure), jnp.where(umbilic, 1.0, disc))
        )

    return _integrate(surface, f, 3, measure, n_gauss, rule)


def _area_variation(
    surface: Any, *, measure: str = "parameter", n_gauss: int = 6, rule: Rule | None = None
) -> Any:
    """``int int sum_i (d A / d u_i)^2`` with ``A = |S_u x S_v|`` the area density."""
    _check(measure)

    def f(d: Any) -> Any:
        import jax

        def dens(su: Any, sv: Any) -> Any:
            return safe_sqrt(_dot(su, su) * _dot(sv, sv) - _dot(su, sv) ** 2)

        fu = jax.jvp(dens, (d[1][0], d[0][1]), (d[2][0], d[1][1]))[1]
        fv = jax.jvp(dens, (d[1][0], d[0][1]), (d[1][1], d[0][2]))[1]
        return _grad2(d, fu, fv, measure)

    return _integrate(surface, f, 2, measure, n_gauss, rule)


def _pointwise(surface: Any, u: Any, v: Any, fn: Callable[[Any], Any]) -> Any:
    expect_type(surface, "surface", Surface, "a gnurbs.Surface")
    _need_3d(surface)
    if 0 in (np.size(u), np.size(v)) and 0 in (np.ndim(u), np.ndim(v)):
        return np.zeros(0)  # no point and a scalar (broadcast): the empty answer, shape (0,)
    d = surface.derivatives(u, v, 2)
    out = fn(jnp.asarray(d))
    return out if is_traced(out) else np.asarray(out)


def gaussian_curvature(surface: Surface, u: Any, v: Any) -> Array:
    """Gaussian curvature ``K = (LN - M^2) / (EG - F^2)`` at paired ``(u, v)``; shape ``(m,)``.

    Differentiable in the surface's variables (and in ``u``, ``v``).

    Parameters
    ----------
    surface : Surface
        A 3-D surface (concrete or traced).
    u, v : float or array_like, shape (m,)
        Paired parameters (equal lengths, or one a scalar).

    Returns
    -------
    ndarray or jax.Array, shape (m,)
        ``K`` at each ``(u[i], v[i])``; a JAX array when traced.

    Raises
    ------
    ArgumentTypeError
        When ``surface`` is not a :class:`~gnurbs.Surface`.
    OperationError
        When ``surface.dim != 3``.
    """
    return _pointwise(surface, u, v, gaussian_curvature_of)


def mean_curvature(surface: Surface, u: Any, v: Any) -> Array:
    """Mean curvature ``H = (EN - 2FM + GL) / (2 (EG - F^2))`` (normal ``S_u x S_v``).

    Parameters
    ----------
    surface : Surface
        A 3-D surface (concrete or traced).
    u, v : float or array_like, shape (m,)
        Paired parameters (equal lengths, or one a scalar).

    Returns
    -------
    ndarray or jax.Array, shape (m,)
        ``H`` at each ``(u[i], v[i])``; a JAX array when traced.

    Raises
    ------
    ArgumentTypeError
        When ``surface`` is not a :class:`~gnurbs.Surface`.
    OperationError
        When ``surface.dim != 3``.
    """
    return _pointwise(surface, u, v, mean_curvature_of)


membrane_energy = Primitive(_membrane_energy, name="membrane_energy", kind="surface")
thin_plate_energy = Primitive(_thin_plate_energy, name="thin_plate_energy", kind="surface")
principal_curvature_energy = Primitive(
    _principal_curvature_energy, name="principal_curvature_energy", kind="surface"
)
area = Primitive(area_impl, name="area", kind="surface")
surface_curvature_variation = Primitive(
    _curvature_variation, name="surface_curvature_variation", kind="surface"
)
area_variation = Primitive(_area_variation, name="area_variation", kind="surface")
