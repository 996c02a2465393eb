"""Differential geometry of curves and surfaces: frames, curvatures, fundamental forms.

The bases :class:`CurveDifferential` and :class:`SurfaceDifferential` of
:class:`~gnurbs.Curve` and :class:`~gnurbs.Surface` (a module per concept:
evaluation and the exact algorithms stay with the classes). On the host the
quantities come from exactly rescaled derivatives (:mod:`gnurbs.core.kernels.scaled`),
so huge or tiny coordinates and parameters neither overflow nor underflow;
where a quantity is undefined (zero speed, zero curvature, a degenerate
surface point) the host path raises :class:`~gnurbs.ParameterError`.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np
from numpy.typing import ArrayLike

from .._errors import ParameterError
from . import kernels as _kernels
from .geometry import Array, Geometry
from .kernels.scaled import unit, unscale
from .validation import is_traced

__all__ = ["CurveDifferential", "SurfaceDifferential"]


class CurveDifferential(Geometry):
    """Frenet frame, curvature and torsion of a curve (a base of :class:`~gnurbs.Curve`).

    Examples
    --------
    >>> import gnurbs
    >>> isinstance(gnurbs.circle([0, 0], 1.0), CurveDifferential)
    True
    """

    __slots__ = ()

    degree: int

    def derivatives(self, u: ArrayLike, n_derivs: int) -> Array:
        """Implemented by :meth:`gnurbs.Curve.derivatives`.

        Parameters
        ----------
        u : float or array_like, shape (m,)
        n_derivs : int

        Returns
        -------
        ndarray, shape (n_derivs + 1, m, dim)
        """
        raise NotImplementedError

    # -- differential geometry --
    def tangent(self, u: ArrayLike) -> Array:
        """Unit tangent ``C' / |C'|``.

        Parameters
        ----------
        u : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (m, dim), or (dim,) for a scalar ``u``

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [0, 3]).tangent(0.5).tolist()
        [0.0, 1.0]
        """
        return self._unit_tangent(u, 1, "the tangent")[3]

    def _unit_tangent(self, u: ArrayLike, n: int, what: str) -> tuple[Any, Any, int, Any, Any]:
        """``(d, xp, e_h, T, |C'|)`` from :meth:`_geometry_derivatives` (``n`` orders).

        Host: ``ParameterError`` naming ``what`` where the speed vanishes.
        """
        d, xp, e_h = self._geometry_derivatives(u, n)
        t, speed = unit(d[1], xp)
        self._defined(u, speed == 0, xp, what, "speed")
        return d, xp, e_h, t, speed

    def _geometry_derivatives(self, u: ArrayLike, n: int) -> tuple[Any, Any, int]:
        """Derivatives for curvature and frames: host exactly rescaled (kernels.scaled), ``e_h``.

        On the host the curve is ``2**e_h`` times the rescaled curve whose
        derivatives (in a rescaled parameter) are returned; curvatures are
        ``kappa(d) * 2**-e_h``, directions are those of ``d``. Traced: the
        plain derivatives and ``e_h = 0``.
        """
        if is_traced(u, self.knots, self.control_points, self.weights):
            return self.derivatives(u, n), jnp, 0
        (x,), _ = self._parameters((u,), ("u",))
        scalar = x.ndim == 0
        d, e_h = _kernels.curve_derivatives_normalized(
            self.knots,
            self.degree,
            self.homogeneous,
            np.atleast_1d(x),
            n,
            self.dim,
            self.n_weight_columns,
        )
        return (d[:, 0] if scalar else d), np, e_h

    def _defined(self, u: ArrayLike, zero: Any, xp: Any, what: str, why: str) -> None:
        """Host: ``ParameterError`` where ``zero`` (e.g. the speed) leaves ``what`` undefined."""
        if xp is np and np.any(zero):
            i = int(np.flatnonzero(np.reshape(zero, -1))[0])
            raise ParameterError(
                f"{what} is undefined where the curve's {why} vanishes: at u[{i}]="
                f"{float(np.reshape(np.asarray(u, dtype=np.float64), -1)[i])}"
            )

    def curvature(self, u: ArrayLike) -> Array:
        """Curvature ``|C' x C''| / |C'|^3`` in any dimension.

        Computed as ``|C''_perp| / |C'|^2`` with ``C''_perp`` the part of ``C''``
        normal to ``C'``, from exactly rescaled derivatives on the host (huge or
        tiny coordinates and parameters neither overflow nor underflow).

        Parameters
        ----------
        u : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (m,), or () for a scalar ``u``

        Raises
        ------
        ParameterError
            Where the speed ``|C'|`` vanishes (host).
        OperationError
            Where ``C''`` is outside the float64 range even rescaled (host).

        Examples
        --------
        >>> import gnurbs
        >>> round(float(gnurbs.circle([0, 0], 2.0).curvature(0.3)), 12)
        0.5
        """
        d, xp, e_h, t, speed = self._unit_tangent(u, 2, "curvature")
        s = xp.where(speed > 0, speed, 1.0)[..., None]
        with np.errstate(over="ignore", invalid="ignore"):  # unscale() reports an overflow
            a2 = d[2] / s
            perp = unit(a2 - xp.sum(a2 * t, axis=-1, keepdims=True) * t, xp)[1]
            kappa = perp / s[..., 0]
        return unscale(kappa, -e_h, "curvature") if xp is np else kappa

    def normal(self, u: ArrayLike) -> Array:
        """Unit principal normal of the Frenet frame (``dim >= 2``).

        Parameters
        ----------
        u : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (m, dim), or (dim,) for a scalar ``u``

        Examples
        --------
        >>> import gnurbs
        >>> import numpy as np
        >>> np.round(gnurbs.circle([0, 0], 1.0).normal(0.0), 12).tolist()
        [-1.0, 0.0]
        """
        return self._frame(u)[1]

    def _frame(self, u: ArrayLike) -> tuple[Any, Any, Any]:
        """Host-checked ``(T, N, xp)``: errors where the speed or the curvature vanishes."""
        d, xp, _, t, speed = self._unit_tangent(u, 2, "the Frenet frame")
        a2 = xp.where(speed[..., None] > 0, d[2], 0.0)
        n, bend = unit(a2 - xp.sum(a2 * t, axis=-1, keepdims=True) * t, xp)
        self._defined(u, bend == 0, xp, "the principal normal", "curvature")
        return t, n, xp

    def binormal(self, u: ArrayLike) -> Array:
        """Unit binormal ``T x N`` of a 3-D curve.

        Parameters
        ----------
        u : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (m, 3), or (3,) for a scalar ``u``

        Examples
        --------
        >>> import gnurbs
        >>> import numpy as np
        >>> np.round(gnurbs.circle([0, 0, 0], 1.0).binormal(0.2), 12).tolist()
        [0.0, 0.0, 1.0]
        """
        from .._errors import OperationError

        if self.dim != 3:
            raise OperationError(f"binormal needs a 3-D curve: dim={self.dim}")
        t, n, xp = self._frame(u)
        return xp.cross(t, n)

    def torsion(self, u: ArrayLike) -> Array:
        """Torsion ``(C' x C'') . C''' / |C' x C''|^2`` of a 3-D curve.

        From exactly rescaled derivatives on the host, as :meth:`curvature`:
        with ``t = C'/|C'|``, ``b = C''/|C'|``, ``c = C'''/|C'|`` it is
        ``(t x b) . c / |t x b|^2 / |C'|`` (no product of large values).

        Parameters
        ----------
        u : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (m,), or () for a scalar ``u``

        Examples
        --------
        >>> import gnurbs
        >>> round(float(gnurbs.circle([0, 0, 0], 1.0).torsion(0.2)), 12)
        0.0
        """
        from .._errors import OperationError

        if self.dim != 3:
            raise OperationError(f"torsion needs a 3-D curve: dim={self.dim}")
        d, xp, e_h, t, speed = self._unit_tangent(u, 3, "torsion")
        s = xp.where(speed > 0, speed, 1.0)[..., None]
        with np.errstate(over="ignore", invalid="ignore"):  # unscale() reports an overflow
            cr = xp.cross(t, d[2] / s)
            cr2 = xp.sum(cr * cr, axis=-1)
            # |t x b|^2 == 0 also where t x b is tiny but not zero (its square underflows)
            zero = np.asarray(cr2 == 0) if xp is np else False
            self._defined(u, zero, xp, "torsion", "curvature")
            tau = xp.sum(cr * (d[3] / s), axis=-1) / cr2 / s[..., 0]
        return unscale(tau, -e_h, "torsion") if xp is np else tau


class SurfaceDifferential(Geometry):
    """Normal, fundamental forms and curvatures of a 3-D surface (a base of ``Surface``).

    Examples
    --------
    >>> import gnurbs
    >>> isinstance(gnurbs.sphere([0, 0, 0], 1.0), SurfaceDifferential)
    True
    """

    __slots__ = ()

    degrees: tuple[int, int]

    def derivatives(self, u: ArrayLike, v: ArrayLike, n_derivs: int) -> Array:
        """Implemented by :meth:`gnurbs.Surface.derivatives`.

        Parameters
        ----------
        u, v : float or array_like, shape (m,)
        n_derivs : int

        Returns
        -------
        ndarray, shape (n_derivs + 1, n_derivs + 1, m, dim)
        """
        raise NotImplementedError

    def _paired(self, u: ArrayLike, v: ArrayLike) -> tuple[Any, Any, bool, Any]:
        raise NotImplementedError

    # -- differential geometry --
    def _fundamental(
        self, u: ArrayLike, v: ArrayLike, *, invariant: bool, normal: bool = True
    ) -> tuple[Any, ...]:
        """Normal, ``E, F, G, L, M, N`` and ``e_h``.

        ``invariant=True``: the forms after a reparameterization at each point
        that makes ``|S_u| = |S_v| = 1`` (curvatures and the normal do not
        change), on the host from exactly rescaled derivatives of the surface
        divided by ``2**e_h`` (kernels.scaled): Gaussian curvature is then
        ``K * 2**(-2 e_h)``, mean curvature ``H * 2**-e_h``. Huge or tiny
        coordinates and parameters neither overflow nor underflow.
        """
        if self.dim != 3:
            from .._errors import OperationError

            raise OperationError(f"surface differential geometry needs dim == 3: dim={self.dim}")
        e_h = 0
        if invariant and not is_traced(u, v, *self.knots, self.control_points, self.weights):
            x, y, scalar, _ = self._paired(u, v)
            (p, q), (ku, kv), dim, nwc = self.degrees, self.knots, self.dim, self.n_weight_columns
            d, e_h = _kernels.surface_derivatives_normalized(
                ku, kv, p, q, self.homogeneous, x, y, 2, dim, nwc
            )
            d = d[:, :, 0] if scalar else d
        else:
            d = self.derivatives(u, v, 2)
        xp = jnp if is_traced(d) else np
        su, sv = d[1, 0], d[0, 1]
        suu, suv, svv = d[2, 0], d[1, 1], d[0, 2]
        with np.errstate(over="ignore", invalid="ignore"):  # overflows: unscale() reports them
            if invariant:
                su, a = unit(su, xp)
                sv, b = unit(sv, xp)
                a = xp.where(a > 0, a, 1.0)[..., None]
                b = xp.where(b > 0, b, 1.0)[..., None]
                suu, suv, svv = suu / a / a, suv / a / b, svv / b / b
            nrm, area = unit(xp.cross(su, sv), xp)
            if normal and xp is np and not np.all(area > 0):  # zero, or NaN from S_u = 0
                i = int(np.flatnonzero(~(area > 0))[0])
                ui, vi = np.broadcast_arrays(np.atleast_1d(u), np.atleast_1d(v))
                raise ParameterError(
                    f"the normal is undefined where S_u x S_v vanishes (a degenerate point, e.g. a "
                    f"pole): at u[{i}]={float(ui[i])}, v[{i}]={float(vi[i])}"
                )
            e = xp.sum(su * su, -1)
            f = xp.sum(su * sv, -1)
            g = xp.sum(sv * sv, -1)
            ll = xp.sum(suu * nrm, -1)
            mm = xp.sum(suv * nrm, -1)
            nn = xp.sum(svv * nrm, -1)
        return xp, nrm, e, f, g, ll, mm, nn, e_h

    def _forms(self, u: ArrayLike, v: ArrayLike, which: slice) -> Any:
        first = which.start == 1
        xp, *rest, _ = self._fundamental(u, v, invariant=False, normal=not first)
        out = xp.stack(rest[which])
        if xp is np and not np.isfinite(out).all():
            from .._errors import OperationError

            raise OperationError(
                "the fundamental form is outside the float64 range (|S_u|^2 or |S_v|^2 above "
                "1.8e308): scale the geometry or the parameters; the curvatures stay available"
            )
        return out

    def normal(self, u: ArrayLike, v: ArrayLike) -> Array:
        """Unit normal ``S_u x S_v / |S_u x S_v|`` of a 3-D surface.

        Parameters
        ----------
        u, v : float or array_like, shape (m,)
            Paired parameters, as in :meth:`evaluate`.

        Returns
        -------
        ndarray, shape (m, 3), or (3,) when both are scalars

        Examples
        --------
        >>> import gnurbs
        >>> s = gnurbs.Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]),
        ...                    [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])
        >>> s.normal(0.5, 0.5).tolist()
        [0.0, 0.0, 1.0]
        """
        return self._fundamental(u, v, invariant=True)[1]

    def first_fundamental_form(self, u: ArrayLike, v: ArrayLike) -> Array:
        """The coefficients ``(E, F, G)`` of the first fundamental form.

        Parameters
        ----------
        u, v : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (3, m), or (3,) when both are scalars

        Examples
        --------
        >>> import gnurbs
        >>> s = gnurbs.Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]),
        ...                    [[[0, 0, 0], [0, 2, 0]], [[1, 0, 0], [1, 2, 0]]])
        >>> s.first_fundamental_form(0.5, 0.5).tolist()
        [1.0, 0.0, 4.0]
        """
        return self._forms(u, v, slice(1, 4))

    def second_fundamental_form(self, u: ArrayLike, v: ArrayLike) -> Array:
        """The coefficients ``(L, M, N)`` with respect to the unit normal.

        Parameters
        ----------
        u, v : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (3, m), or (3,) when both are scalars

        Examples
        --------
        >>> import gnurbs
        >>> s = gnurbs.Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]),
        ...                    [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])
        >>> s.second_fundamental_form(0.5, 0.5).tolist()
        [0.0, 0.0, 0.0]
        """
        return self._forms(u, v, slice(4, 7))

    def gaussian_curvature(self, u: ArrayLike, v: ArrayLike) -> Array:
        """Gaussian curvature ``K = (LN - M^2) / (EG - F^2)``.

        Parameters
        ----------
        u, v : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (m,), or () when both are scalars

        Examples
        --------
        >>> import gnurbs
        >>> round(float(gnurbs.sphere([0, 0, 0], 2.0).gaussian_curvature(0.3, 0.2)), 12)
        0.25
        """
        xp, k, _, e_h = self._gauss_mean(u, v)
        return unscale(k, -2 * e_h, "Gaussian curvature") if xp is np else k

    def _gauss_mean(self, u: ArrayLike, v: ArrayLike) -> tuple[Any, Any, Any, int]:
        """``(xp, K, H, e_h)`` from the invariant forms of :meth:`_fundamental` (not unscaled)."""
        xp, _, e, f, g, ll, mm, nn, e_h = self._fundamental(u, v, invariant=True)
        with np.errstate(over="ignore", invalid="ignore"):  # unscale() reports an overflow
            den = e * g - f * f
            k = (ll * nn - mm * mm) / den
            hm = (e * nn - 2 * f * mm + g * ll) / (2 * den)
        return xp, k, hm, e_h

    def mean_curvature(self, u: ArrayLike, v: ArrayLike) -> Array:
        """Mean curvature ``H = (EN - 2FM + GL) / (2 (EG - F^2))`` (sign follows the normal).

        Parameters
        ----------
        u, v : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (m,), or () when both are scalars

        Examples
        --------
        >>> import gnurbs
        >>> round(abs(float(gnurbs.sphere([0, 0, 0], 2.0).mean_curvature(0.3, 0.2))), 12)
        0.5
        """
        xp, _, hm, e_h = self._gauss_mean(u, v)
        return unscale(hm, -e_h, "mean curvature") if xp is np else hm

    def principal_curvatures(self, u: ArrayLike, v: ArrayLike) -> Array:
        """Principal curvatures ``(k1, k2)`` with ``k1 >= k2``.

        Parameters
        ----------
        u, v : float or array_like, shape (m,)

        Returns
        -------
        ndarray, shape (2, m), or (2,) when both are scalars

        Examples
        --------
        >>> import gnurbs
        >>> import numpy as np
        >>> k = gnurbs.sphere([0, 0, 0], 2.0).principal_curvatures(0.3, 0.2)
        >>> np.round(np.abs(k), 12).tolist()
        [0.5, 0.5]
        """
        xp, k, hm, e_h = self._gauss_mean(u, v)
        with np.errstate(over="ignore", invalid="ignore"):
            disc = xp.sqrt(xp.maximum(hm * hm - k, 0.0))
            out = xp.stack([hm + disc, hm - disc])
        return unscale(out, -e_h, "principal curvature") if xp is np else out
