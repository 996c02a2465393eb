"""User-registered functionals: ``int integrand`` over a curve or a surface (Xie & Qin, Sec. 3.4).

Above :mod:`.curves` and :mod:`.surfaces` (whose integrators it calls) and
:mod:`.compose` (whose :class:`~gnurbs.energy.compose.Primitive` it returns).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from .._errors import ParameterError
from ..core.curve import Curve
from .compose import Primitive
from .curves import integrate_curve
from .surfaces import integrate_surface

__all__ = ["register"]


def register(
    integrand: Callable[[Any], Any],
    *,
    n_derivs: int,
    name: str = "user",
) -> Primitive:
    """A functional ``int integrand`` from a user's integrand (Xie & Qin, Sec. 3.4).

    Parameters
    ----------
    integrand : callable
        ``integrand(samples) -> array`` of the shape of ``samples.weights``.
        ``samples`` is a :class:`~gnurbs.energy.elements.CurveSamples` (fields
        ``ders`` of shape ``(n_derivs + 1, n_el, n_pts, dim)``, ``u``,
        ``weights``) for a curve or a
        :class:`~gnurbs.energy.elements.SurfaceSamples` (``ders`` of shape
        ``(n_derivs + 1, n_derivs + 1, n_el_u, n_el_v, n_pts_u, n_pts_v, dim)``,
        ``u``, ``v``, ``weights``) for a surface. Written with ``jax.numpy``.
    n_derivs : int
        Highest derivative order the integrand reads.
    name : str

    Returns
    -------
    Primitive
        Options ``measure`` (``"parameter"``, ``"arc_length"`` for curves,
        ``"area"`` for surfaces: the integrand is multiplied by ``|C'|`` or by
        ``|S_u x S_v|``), ``n_gauss`` and ``rule``.
    """
    if isinstance(n_derivs, bool) or not isinstance(n_derivs, int) or n_derivs < 0:
        raise ParameterError(f"n_derivs must be a non-negative integer: got {n_derivs!r}")

    def impl(
        geometry: Any, *, measure: str = "parameter", n_gauss: int = 8, rule: Any = None
    ) -> Any:
        if isinstance(geometry, Curve):
            return integrate_curve(
                geometry, integrand, n_derivs=n_derivs, measure=measure, n_gauss=n_gauss, rule=rule
            )
        return integrate_surface(
            geometry, integrand, n_derivs=n_derivs, measure=measure, n_gauss=n_gauss, rule=rule
        )

    impl.__name__ = name
    impl.__doc__ = f"User-registered functional {name!r} (see gnurbs.energy.register)."
    return Primitive(impl, name=name)
