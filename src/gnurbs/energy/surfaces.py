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

import jax.numpy as jnp
import numpy as np

from .._errors import OperationError, ParameterError
from .._validation import is_traced
from .compose import Primitive
from .curves import dot, safe_div, safe_sqrt
from .elements import SurfaceSamples, surface_samples
from .quadrature import Rule, as_rule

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


def fundamental_forms(d: Any) -> tuple[Any, Any, Any, Any, Any, Any]:
    """``(E, F, G, L, M, N)`` from partial derivatives ``d[a, b]`` (``a + b <= 2``).

    ``L, M, N`` are taken with respect to the unit normal ``S_u x S_v / |S_u x S_v|``.
    """
    su, sv = d[1, 0], d[0, 1]
    e, f, g = dot(su, su), dot(su, sv), dot(sv, sv)
    n = jnp.cross(su, sv)
    nn = safe_sqrt(dot(n, n))[..., None]
    n = safe_div(n, nn)
    return e, f, g, dot(d[2, 0], n), dot(d[1, 1], n), dot(d[0, 2], n)


def _jac(d: Any) -> Any:
    su, sv = d[1, 0], d[0, 1]
    return dot(su, su) * dot(sv, sv) - dot(su, sv) ** 2


def _h(d: Any) -> Any:
    e, f, g, ll, mm, nn = fundamental_forms(d)
    return (e * nn - 2 * f * mm + g * ll) / (2 * (e * g - f * f))


def _k(d: Any) -> Any:
    e, f, g, ll, mm, nn = fundamental_forms(d)
    return (ll * nn - mm * mm) / (e * g - f * f)


def _du(f: Callable[[Any], Any], d: Any, m: int) -> Any:
    import jax

    return jax.jvp(f, (d[:m, :m],), (d[1 : m + 1, :m],))[1]


def _dv(f: Callable[[Any], Any], d: Any, m: int) -> Any:
    import jax

    return jax.jvp(f, (d[:m, :m],), (d[:m, 1 : m + 1],))[1]


def _grad2(d: Any, fu: Any, fv: Any, measure: str) -> Any:
    """``f_u^2 + f_v^2`` (parameter) or the surface gradient norm ``|grad f|^2`` (area)."""
    if measure == "parameter":
        return fu**2 + fv**2
    su, sv = d[1, 0], d[0, 1]
    e, f, g = dot(su, su), dot(su, sv), dot(sv, sv)
    return (g * fu**2 - 2 * f * fu * fv + e * fv**2) / (e * g - f * f)


def integrate_surface(
    surface: Any,
    integrand: Callable[[SurfaceSamples], Any],
    *,
    n_derivs: int,
    measure: str = "parameter",
    n_gauss: int = 6,
    rule: Rule | None = None,
) -> Any:
    """``sum_patches int int integrand dmu`` (Xie & Qin eq. 9); ``"area"`` multiplies by ``dA``."""
    _check(measure)
    n = max(n_derivs, 1 if measure == "area" else 0)
    r = as_rule(rule, n_gauss)
    s = surface_samples(surface, r, r, n)
    f = integrand(s)
    if measure == "area":
        f = f * safe_sqrt(_jac(s.ders))
    return jnp.sum(s.weights * f)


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

    def f(s: SurfaceSamples) -> Any:
        d = s.ders
        return c1 * dot(d[1, 0], d[1, 0]) + c2 * dot(d[0, 1], d[0, 1])

    return integrate_surface(surface, f, n_derivs=1, measure=measure, n_gauss=n_gauss, rule=rule)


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

    def f(s: SurfaceSamples) -> Any:
        d = s.ders
        return c1 * dot(d[2, 0], d[2, 0]) + c2 * dot(d[1, 1], d[1, 1]) + c3 * dot(d[0, 2], d[0, 2])

    return integrate_surface(surface, f, n_derivs=2, measure=measure, n_gauss=n_gauss, rule=rule)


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

    def f(s: SurfaceSamples) -> Any:
        h, k = _h(s.ders), _k(s.ders)
        total = 4 * h * h - 2 * k
        diff = 4 * h * safe_sqrt(h * h - k)
        return 0.5 * (c1 + c2) * total + 0.5 * (c1 - c2) * diff

    return integrate_surface(surface, f, n_derivs=2, measure=measure, n_gauss=n_gauss, rule=rule)


def _area(
    surface: Any, *, measure: str = "parameter", n_gauss: int = 6, rule: Rule | None = None
) -> Any:
    """Area ``int int |S_u x S_v| du dv`` (the same for both measures; any dimension)."""
    _check(measure)
    return integrate_surface(
        surface, lambda s: safe_sqrt(_jac(s.ders)), n_derivs=1, n_gauss=n_gauss, rule=rule
    )


def _hk(d: Any) -> tuple[Any, Any]:
    e, f, g, ll, mm, nn = fundamental_forms(d)
    den = e * g - f * f
    return (e * nn - 2 * f * mm + g * ll) / (2 * den), (ll * nn - mm * mm) / den


def _hk_both(d: Any) -> tuple[Any, Any, Any]:
    """``(H, K)`` and their ``u`` and ``v`` derivatives: one linearization, two tangents."""
    import jax

    primal, lin = jax.linearize(_hk, d[:3, :3])
    return primal, lin(d[1:4, :3]), lin(d[:3, 1:4])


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

    def f(s: SurfaceSamples) -> Any:
        d = s.ders
        (h, k), (hu, ku), (hv, kv) = _hk_both(d)
        disc = h * h - k
        du_, dv_ = 2 * h * hu - ku, 2 * h * hv - kv
        scale = h * h + jnp.abs(k)
        umbilic = disc <= umbilic_tol * scale
        return 2 * _grad2(d, hu, hv, measure) + 0.5 * jnp.where(
            umbilic, 0.0, safe_div(_grad2(d, du_, dv_, measure), jnp.where(umbilic, 1.0, disc))
        )

    return integrate_surface(surface, f, n_derivs=3, measure=measure, n_gauss=n_gauss, rule=rule)


def _area_variation(
    surface: Any, *, measure: str = "parameter", n_gauss: int = 6, rule: Rule | None = None
) -> Any:
    """``int int sum_i (d A / d u_i)^2`` with ``A = |S_u x S_v|`` the area density."""
    _check(measure)

    def f(s: SurfaceSamples) -> Any:
        d = s.ders
        dens = lambda dd: safe_sqrt(_jac(dd))  # noqa: E731
        return _grad2(d, _du(dens, d, 2), _dv(dens, d, 2), measure)

    return integrate_surface(surface, f, n_derivs=2, measure=measure, n_gauss=n_gauss, rule=rule)


def _pointwise(surface: Any, u: Any, v: Any, fn: Callable[[Any], Any]) -> Any:
    _need_3d(surface)
    d = surface.derivatives(u, v, 2)
    out = fn(jnp.asarray(d))
    return out if is_traced(out) else np.asarray(out)


def gaussian_curvature(surface: Any, u: Any, v: Any) -> Any:
    """Gaussian curvature ``K = (LN - M^2) / (EG - F^2)`` at paired ``(u, v)``; shape ``(m,)``.

    Differentiable in the surface's variables (and in ``u``, ``v``).
    """
    return _pointwise(surface, u, v, _k)


def mean_curvature(surface: Any, u: Any, v: Any) -> Any:
    """Mean curvature ``H = (EN - 2FM + GL) / (2 (EG - F^2))`` (normal ``S_u x S_v``)."""
    return _pointwise(surface, u, v, _h)


membrane_energy = Primitive(_membrane_energy, name="membrane_energy")
thin_plate_energy = Primitive(_thin_plate_energy, name="thin_plate_energy")
principal_curvature_energy = Primitive(
    _principal_curvature_energy, name="principal_curvature_energy"
)
area = Primitive(_area, name="area")
surface_curvature_variation = Primitive(_curvature_variation, name="surface_curvature_variation")
area_variation = Primitive(_area_variation, name="area_variation")
