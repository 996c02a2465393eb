"""``Surface``: tensor-product B-spline, NURBS and GNURBS surfaces.

``weights`` is ``None``, of shape ``(n_u, n_v)`` (NURBS) or ``(n_u, n_v, dim)``
(GNURBS). Evaluation runs through homogeneous coordinates; every exact
algorithm is the curve algorithm applied along axis 0 (u) or 1 (v) of the
homogeneous control grid. A ``Surface`` is a JAX pytree like ``Curve``.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from numpy.typing import ArrayLike

from .. import _config
from .._errors import ControlPointError, ParameterError, ShapeError
from .._guards import MAX_DERIVATIVE_ORDER, bounded_int, real_array
from .._guards import finite_points as _moved
from .._guards import real_vector as _vector
from ..algorithms import periodic as _periodic
from . import kernels as _kernels
from .basis import check_parameters
from .curve import Curve, check_multiplier, toolkit_method
from .evaluation import grid_hders as _grid_hders
from .evaluation import surface_hders as _surface_hders
from .geometry import aux_seams as _aux_seams
from .geometry import homogeneous_of as _homogeneous_of
from .geometry import keep_seams as _keep_seams
from .geometry import owned as _owned
from .geometry import seams_of as _seams_of
from .homogeneous import from_homogeneous, rational_surface_derivatives, to_homogeneous
from .kernels.scaled import unit, unscale
from .knots import validate_degree, validate_knots, wrap_parameters
from .validation import as_control_points, as_weights, frozen, is_traced

__all__ = ["Surface"]


class Surface:
    """A tensor-product B-spline, NURBS or GNURBS surface.

    Parameters
    ----------
    degrees : (int, int)
        Degrees ``(p, q)`` in u and v.
    knots : (array_like, array_like)
        Knot vectors ``(U, V)`` of lengths ``n_u + p + 1`` and ``n_v + q + 1``.
    control_points : array_like, shape (n_u, n_v, dim)
    weights : array_like, shape (n_u, n_v) or (n_u, n_v, dim), optional

    Examples
    --------
    >>> import numpy as np
    >>> s = Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]),
    ...             [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])
    >>> s.evaluate([0.5], [0.5]).tolist()
    [[0.5, 0.5, 0.25]]
    """

    __slots__ = ("degrees", "knots", "control_points", "weights", "_h", "_seam")

    degrees: tuple[int, int]
    knots: tuple[Any, Any]
    control_points: Any
    weights: Any

    def __init__(
        self,
        degrees: tuple[int, int],
        knots: tuple[ArrayLike, ArrayLike],
        control_points: ArrayLike,
        weights: ArrayLike | None = None,
    ) -> None:
        if not isinstance(degrees, tuple | list) or len(degrees) != 2:
            raise ShapeError(f"degrees must be a pair (p, q): got {degrees!r}")
        p = validate_degree(degrees[0], name="degrees[0]")
        q = validate_degree(degrees[1], name="degrees[1]")
        if not isinstance(knots, tuple | list) or len(knots) != 2:
            raise ShapeError(f"knots must be a pair (U, V) of knot vectors: got {knots!r}")
        cp = as_control_points(control_points, grid_ndim=2)
        n_u, n_v = cp.shape[:2]
        if n_u < p + 1 or n_v < q + 1:
            raise ControlPointError(
                f"control_points must have at least (p + 1, q + 1) = ({p + 1}, {q + 1}) rows and "
                f"columns: got shape {cp.shape}"
            )
        ku = validate_knots(knots[0], p, n_u, name="knots[0]")
        kv = validate_knots(knots[1], q, n_v, name="knots[1]")
        w = as_weights(weights, cp)
        _set(self, (p, q), (ku, kv), cp, w)

    @classmethod
    def _make(
        cls, degrees: tuple[int, int], knots: Any, cp: Any, w: Any, *, seams: Any = None
    ) -> Surface:
        obj = object.__new__(cls)
        _set(obj, degrees, tuple(knots), cp, w)
        if seams is not None:  # known periodicity (e.g. tied variables of traced geometry)
            object.__setattr__(obj, "_seam", tuple(seams))
        return obj

    @classmethod
    def _from_homogeneous(
        cls, degrees: tuple[int, int], knots: Any, h: Any, dim: int, k: int
    ) -> Surface:
        xp = jnp if is_traced(h, *knots) else np
        cp, w = from_homogeneous(h, dim, k, xp)
        if xp is np:
            knots = tuple(_owned(kk) for kk in knots)
            cp = _owned(cp) if k else frozen(np.array(cp, dtype=np.float64))
            w = None if w is None else _owned(w)
        return cls._make(degrees, knots, cp, w)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(
            f"Surface is immutable: cannot set {name!r}; operations return new surfaces"
        )

    def __repr__(self) -> str:
        kind = {0: "B-spline", 1: "NURBS"}.get(self.n_weight_columns, "GNURBS")
        return (
            f"Surface({kind}, degrees={self.degrees}, n_ctrl={self.n_ctrl}, dim={self.dim}, "
            f"domain={self.domain})"
        )

    # -- properties --
    @property
    def n_ctrl(self) -> tuple[int, int]:
        """Control grid size ``(n_u, n_v)``."""
        return int(self.control_points.shape[0]), int(self.control_points.shape[1])

    @property
    def dim(self) -> int:
        """Dimension of the space the surface lives in."""
        return int(self.control_points.shape[-1])

    @property
    def n_weight_columns(self) -> int:
        """0 (B-spline), 1 (NURBS) or ``dim`` (GNURBS)."""
        if self.weights is None:
            return 0
        return 1 if self.weights.ndim == 2 else self.dim

    @property
    def is_rational(self) -> bool:
        """True for NURBS and GNURBS surfaces."""
        return self.weights is not None

    @property
    def is_gnurbs(self) -> bool:
        """True when the weights carry one column per coordinate."""
        return self.weights is not None and self.weights.ndim == 3

    @property
    def domain(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """``((u0, u1), (v0, v1))``."""
        (p, q), (ku, kv) = self.degrees, self.knots
        n_u, n_v = self.n_ctrl
        return (float(ku[p]), float(ku[n_u])), (float(kv[q]), float(kv[n_v]))

    @property
    def is_periodic(self) -> tuple[bool, bool]:
        """Per direction ``(u, v)``: periodic (cyclic knots, last rows repeating the first).

        As :attr:`gnurbs.Curve.is_periodic`, for the rows (u) or columns (v) of
        the control grid; computed once.
        """
        su, sv = self._seams()
        return su is not None, sv is not None

    @property
    def seam_continuity(self) -> tuple[int | None, int | None]:
        """Per direction ``r`` of a periodic direction (``C^r`` across its seam), else None."""
        su, sv = self._seams()
        return (None if su is None else su.continuity, None if sv is None else sv.continuity)

    def _seams(self) -> tuple[Any, Any]:
        su, sv = _seams_of(self, self.degrees, self.knots)
        return su, sv

    @property
    def homogeneous(self) -> Any:
        """Homogeneous control grid ``[w * P, w]``, shape ``(n_u, n_v, dim + k)`` (read-only)."""
        return _homogeneous_of(self)

    # -- evaluation --
    def _setup(self, u: Any, v: Any) -> tuple[Any, Any, Any, Any, Any]:
        if is_traced(u, v, *self.knots, self.control_points, self.weights):
            _config.require_x64()
            w = None if self.weights is None else jnp.asarray(self.weights)
            h = to_homogeneous(jnp.asarray(self.control_points), w, jnp)
            ku, kv = (jnp.asarray(k) for k in self.knots)
            x, y = jnp.asarray(u, jnp.float64), jnp.asarray(v, jnp.float64)
            (p, q), (n_u, n_v), (su, sv) = self.degrees, self.n_ctrl, self._seams()
            if su is not None:
                x = wrap_parameters(x, (ku[p], ku[n_u]), xp=jnp)
            if sv is not None:
                y = wrap_parameters(y, (kv[q], kv[n_v]), xp=jnp)
            return x, y, ku, kv, (h, jnp)
        du, dv = self.domain
        su, sv = self._seams()
        x = check_parameters(u if su is None else wrap_parameters(u, du, name="u"), du, name="u")
        y = check_parameters(v if sv is None else wrap_parameters(v, dv, name="v"), dv, name="v")
        return x, y, self.knots[0], self.knots[1], (self.homogeneous, np)

    def derivatives(self, u: ArrayLike, v: ArrayLike, n_derivs: int) -> Any:
        """Partial derivatives at paired parameters (Piegl & Tiller A3.6, A4.4).

        Returns
        -------
        ndarray, shape (n_derivs + 1, n_derivs + 1, m, dim)
            ``[a, b]`` is ``d^(a+b) S / du^a dv^b`` at ``(u[i], v[i])``.
        """
        n = _check_n(n_derivs)
        x, y, ku, kv, (h, xp) = self._setup(u, v)
        x, y = xp.broadcast_arrays(xp.atleast_1d(x), xp.atleast_1d(y))
        if x.ndim != 1:
            raise ShapeError(f"u and v must be 1-D: got shape {x.shape}")
        p, q = self.degrees
        if xp is np:
            return _kernels.surface_derivatives(
                ku, kv, p, q, h, x, y, n, self.dim, self.n_weight_columns
            )
        hd = _surface_hders(ku, kv, p, q, h, x, y, n, xp)
        out = rational_surface_derivatives(hd, self.dim, self.n_weight_columns, xp)
        # traced outside the domain: NaN (the host path raises), see Curve.evaluate
        nu, nv = self.n_ctrl
        outside = (x < ku[p]) | (x > ku[nu]) | (y < kv[q]) | (y > kv[nv])
        outside = outside | ~jnp.isfinite(x) | ~jnp.isfinite(y)
        return jnp.where(outside[None, None, :, None], jnp.nan, out)

    def evaluate(self, u: ArrayLike, v: ArrayLike) -> Any:
        """Points at paired parameters ``(u[i], v[i])``; shape ``(m, dim)``."""
        return self.derivatives(u, v, 0)[0, 0]

    def derivatives_grid(self, u: ArrayLike, v: ArrayLike, n_derivs: int) -> Any:
        """Partial derivatives on the grid ``u x v``: shape ``(n+1, n+1, m_u, m_v, dim)``."""
        n = _check_n(n_derivs)
        x, y, ku, kv, (h, xp) = self._setup(u, v)
        x, y = xp.atleast_1d(x), xp.atleast_1d(y)
        p, q = self.degrees
        if xp is np:
            return _kernels.grid_derivatives(
                ku, kv, p, q, h, x, y, n, self.dim, self.n_weight_columns
            )
        hd = _grid_hders(ku, kv, p, q, h, x, y, n, xp)
        return rational_surface_derivatives(hd, self.dim, self.n_weight_columns, xp)

    def evaluate_grid(self, u: ArrayLike, v: ArrayLike) -> Any:
        """Points on the grid ``u x v``; shape ``(m_u, m_v, dim)``."""
        return self.derivatives_grid(u, v, 0)[0, 0]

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
            x, y, ku, kv, (h, _) = self._setup(u, v)
            x, y = np.atleast_1d(x), np.atleast_1d(y)
            if x.ndim != 1 or y.ndim != 1 or (x.size != y.size and 1 not in (x.size, y.size)):
                raise ShapeError(
                    f"u and v must be 1-D of one length: got shapes {x.shape} and {y.shape}"
                )
            x, y = np.broadcast_arrays(x, y)
            (p, q), dim, nwc = self.degrees, self.dim, self.n_weight_columns
            d, e_h = _kernels.surface_derivatives_normalized(ku, kv, p, q, h, x, y, 2, dim, nwc)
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

    def normal(self, u: ArrayLike, v: ArrayLike) -> Any:
        """Unit normal ``S_u x S_v / |S_u x S_v|``; shape ``(m, 3)``."""
        return self._fundamental(u, v, invariant=True)[1]

    def first_fundamental_form(self, u: ArrayLike, v: ArrayLike) -> Any:
        """``(E, F, G)``, each of shape ``(m,)``: stacked as ``(3, m)``."""
        return self._forms(u, v, slice(1, 4))

    def second_fundamental_form(self, u: ArrayLike, v: ArrayLike) -> Any:
        """``(L, M, N)`` with respect to the unit normal: stacked as ``(3, m)``."""
        return self._forms(u, v, slice(4, 7))

    def gaussian_curvature(self, u: ArrayLike, v: ArrayLike) -> Any:
        """``K = (LN - M^2) / (EG - F^2)``; shape ``(m,)``."""
        xp, _, e, f, g, ll, mm, nn, e_h = self._fundamental(u, v, invariant=True)
        with np.errstate(over="ignore", invalid="ignore"):  # unscale() reports an overflow
            k = (ll * nn - mm * mm) / (e * g - f * f)
        return unscale(k, -2 * e_h, "Gaussian curvature") if xp is np else k

    def mean_curvature(self, u: ArrayLike, v: ArrayLike) -> Any:
        """``H = (EN - 2FM + GL) / (2 (EG - F^2))`` (sign follows the normal); shape ``(m,)``."""
        xp, _, e, f, g, ll, mm, nn, e_h = self._fundamental(u, v, invariant=True)
        with np.errstate(over="ignore", invalid="ignore"):
            hm = (e * nn - 2 * f * mm + g * ll) / (2 * (e * g - f * f))
        return unscale(hm, -e_h, "mean curvature") if xp is np else hm

    def principal_curvatures(self, u: ArrayLike, v: ArrayLike) -> Any:
        """``(k1, k2)`` with ``k1 >= k2``, stacked as ``(2, m)``."""
        xp, _, e, f, g, ll, mm, nn, e_h = self._fundamental(u, v, invariant=True)
        with np.errstate(over="ignore", invalid="ignore"):
            den = e * g - f * f
            k = (ll * nn - mm * mm) / den
            hm = (e * nn - 2 * f * mm + g * ll) / (2 * den)
            disc = xp.sqrt(xp.maximum(hm * hm - k, 0.0))
            out = xp.stack([hm + disc, hm - disc])
        return unscale(out, -e_h, "principal curvature") if xp is np else out

    # -- iso-parametric curves --

    # -- toolkit methods (implemented in gnurbs.toolkit, see TOOLKIT_METHODS) --
    def project(self, points: ArrayLike) -> tuple[Any, Any, Any, Any]:
        """Closest points on the surface (global; :func:`gnurbs.toolkit.project_surface`).

        Returns ``(u, v, closest, distance)`` of shapes ``(m,)``, ``(m,)``,
        ``(m, dim)``, ``(m,)``.

        >>> import gnurbs
        >>> s = gnurbs.sphere([0, 0, 0], 1.0)
        >>> round(float(s.project([[0.0, 0.0, 3.0]])[3][0]), 12)
        2.0
        """
        return toolkit_method("Surface.project")(self, points)

    def derivative(self, u: int = 1, v: int = 0) -> Surface:
        """The partial ``d^(u+v) S / du^u dv^v`` as an exact surface.

        :func:`gnurbs.toolkit.derivative_surface`.

        >>> import gnurbs
        >>> s = gnurbs.sphere([0, 0, 0], 1.0)
        >>> d = s.derivative(0, 1).evaluate([0.3], [0.6]) - s.derivatives([0.3], [0.6], 1)[0, 1]
        >>> bool(abs(d).max() < 1e-12)
        True
        """
        return toolkit_method("Surface.derivative")(self, u, v)

    def isocurve(self, *, u: float | None = None, v: float | None = None) -> Curve:
        """The exact curve ``S(u, .)`` (pass ``u``) or ``S(., v)`` (pass ``v``)."""
        if (u is None) == (v is None):
            raise ParameterError("isocurve needs exactly one of u= or v=")
        from .basis import basis_functions

        (p, q), (ku, kv) = self.degrees, self.knots
        h = np.asarray(self.homogeneous)
        su, sv = self._seams()
        if u is not None:
            if su is not None:
                u = float(wrap_parameters([u], self.domain[0], name="u")[0])
            vals, span = basis_functions(ku, p, [u])
            hh = np.tensordot(vals[0], h[span[0] - p : span[0] + 1], axes=(0, 0))
            return Curve._from_homogeneous(q, kv, hh, self.dim, self.n_weight_columns)
        assert v is not None
        if sv is not None:
            v = float(wrap_parameters([v], self.domain[1], name="v")[0])
        vals, span = basis_functions(kv, q, [float(v)])
        hh = np.tensordot(vals[0], h[:, span[0] - q : span[0] + 1], axes=(0, 1))
        return Curve._from_homogeneous(p, ku, hh, self.dim, self.n_weight_columns)

    # -- exact algorithms along an axis --
    def _along(self, axis: int, fn: Any) -> Surface:
        """Apply ``fn(degree, knots, h, axis) -> (degree, knots, h)`` in direction ``axis``."""
        degs, kn = list(self.degrees), list(self.knots)
        d, kn[axis], h = fn(degs[axis], np.asarray(kn[axis]), np.asarray(self.homogeneous), axis)
        degs[axis] = d
        return Surface._from_homogeneous(
            (degs[0], degs[1]), tuple(kn), h, self.dim, self.n_weight_columns
        )

    def insert_knot(
        self, u: float | None = None, v: float | None = None, times: int = 1
    ) -> Surface:
        """Insert the knot ``u`` and/or ``v`` ``times`` times (A5.3); geometry unchanged."""
        from ..algorithms import insertion

        s = self
        for axis, t in ((0, u), (1, v)):
            if t is not None:
                seam = s._seams()[axis]
                if seam is not None:  # the cyclic copies too
                    s = s._along(
                        axis,
                        lambda p, k, h, ax, t=t, sm=seam: (
                            p,
                            *_periodic.insert_knot(p, k, h, t, times, sm, axis=ax),
                        ),
                    )
                    continue
                s = s._along(
                    axis,
                    lambda p, k, h, ax, t=t: (
                        p,
                        *insertion.insert_knot(p, k, h, t, times, axis=ax),
                    ),
                )
        return s

    def refine(self, u: ArrayLike | None = None, v: ArrayLike | None = None) -> Surface:
        """Insert many knots in u and/or v (Piegl & Tiller A5.5)."""
        from ..algorithms import insertion

        s = self
        for axis, t in ((0, u), (1, v)):
            if t is not None and np.size(t):
                seam = s._seams()[axis]
                if seam is not None:
                    s = s._along(
                        axis,
                        lambda p, k, h, ax, t=t, sm=seam: (
                            p,
                            *_periodic.refine(p, k, h, t, sm, axis=ax),
                        ),
                    )
                    continue
                s = s._along(
                    axis, lambda p, k, h, ax, t=t: (p, *insertion.refine(p, k, h, t, axis=ax))
                )
        return s

    def remove_knot(
        self, u: float | None = None, v: float | None = None, times: int = 1, tol: float = 1e-9
    ) -> tuple[Surface, int]:
        """Remove a u or v knot up to ``times`` times within ``tol`` (A5.8 along rows).

        Returns the surface and how many times the knot was removed.
        """
        from ..algorithms import removal

        if (u is None) == (v is None):
            raise ParameterError("remove_knot needs exactly one of u= or v=")
        if u is not None:
            axis, t = 0, float(u)
        else:
            assert v is not None
            axis, t = 1, float(v)
        got: list[int] = []
        seam = self._seams()[axis]

        def fn(p: int, k: Any, h: Any, ax: int) -> Any:
            opts = {"tol": tol, "dim": self.dim, "n_weight_columns": self.n_weight_columns}
            if seam is not None:  # the copies too; the seam keeps one copy
                k2, h2, n = _periodic.remove_knot(p, k, h, t, times, seam, axis=ax, **opts)
            else:
                k2, h2, n = removal.remove_knot(p, k, h, t, times, axis=ax, **opts)
            got.append(n)
            return p, k2, h2

        s = self._along(axis, fn)
        return s, got[0]

    def elevate_degree(
        self,
        u: int = 0,
        v: int = 0,
        *,
        multiplier_u: Curve | None = None,
        multiplier_v: Curve | None = None,
    ) -> Surface:
        """Raise the degrees by ``u`` and ``v`` without changing the geometry.

        ``multiplier_u`` / ``multiplier_v`` (scalar curves of degree ``u`` / ``v``
        on that direction's domain) select the generalized order elevation of
        Taheri et al. Sec. 3 in that direction, as in :meth:`Curve.elevate_degree`:
        every homogeneous coefficient is multiplied by ``f(u)`` (or ``f(v)``). A
        periodic direction stays periodic with a periodic multiplier.
        """
        from ..algorithms import degree as _degree
        from ..algorithms.generalized import elevate_with_multiplier

        s = self
        for axis, t, mult in ((0, u, multiplier_u), (1, v, multiplier_v)):
            if mult is not None:
                fk, fc = check_multiplier(mult, t, s.domain[axis])
                h = np.asarray(s.homogeneous)
                k = s.n_weight_columns
                if k == 0:
                    h = np.concatenate([h, np.ones(h.shape[:-1] + (1,))], axis=-1)
                    k = 1
                seam, seam_f = s._seams()[axis], mult._host_seam()
                if seam is not None and seam_f is not None:  # periodic times periodic
                    d, kn, h2 = _periodic.elevate_with_multiplier(
                        s.degrees[axis],
                        np.asarray(s.knots[axis]),
                        h,
                        int(t),
                        fk,
                        fc,
                        seam,
                        seam_f,
                        axis=axis,
                    )
                else:
                    d, kn, h2 = elevate_with_multiplier(
                        s.degrees[axis], np.asarray(s.knots[axis]), h, int(t), fk, fc, axis=axis
                    )
                degs, kns = list(s.degrees), list(s.knots)
                degs[axis], kns[axis] = d, kn
                s = Surface._from_homogeneous((degs[0], degs[1]), tuple(kns), h2, s.dim, k)
            elif t and s._seams()[axis] is not None:
                seam = s._seams()[axis]
                s = s._along(
                    axis,
                    lambda p, k, h, ax, t=t, sm=seam: _periodic.elevate_degree(
                        p, k, h, t, sm, axis=ax
                    ),
                )
            elif t:
                s = s._along(
                    axis, lambda p, k, h, ax, t=t: _degree.elevate_degree(p, k, h, t, axis=ax)
                )
        return s

    def to_nurbs(self) -> Surface:
        """The exact equivalent classic NURBS of a GNURBS surface, degrees ``(k p, k q)``.

        The tensor-product extension of the Theorem of Taheri et al. Sec. 2.1:
        with ``k`` distinct weight columns the common denominator is the product
        of ``k`` tensor-product splines. B-splines and NURBS are returned unchanged.
        """
        if not self.is_gnurbs:
            return self
        from ..algorithms.convert import gnurbs_to_nurbs

        seams = self._seams()
        if seams != (None, None):  # built on the extended spline, the periodic windows cut out
            degs, kn, h = _periodic.gnurbs_to_nurbs(
                self.degrees,
                tuple(np.asarray(k) for k in self.knots),
                np.asarray(self.homogeneous),
                seams,
                dim=self.dim,
            )
            return Surface._from_homogeneous((degs[0], degs[1]), kn, h, self.dim, 1)
        degs, kn, cp, w = gnurbs_to_nurbs(
            self.degrees,
            tuple(np.asarray(k) for k in self.knots),
            np.asarray(self.control_points),
            np.asarray(self.weights),
        )
        return Surface._make(
            (degs[0], degs[1]),
            tuple(frozen(np.array(k)) for k in kn),
            frozen(np.array(cp)),
            frozen(np.array(w)),
        )

    def split(
        self, *, u: float | ArrayLike | None = None, v: float | ArrayLike | None = None
    ) -> tuple[Surface, ...]:
        """Split at parameters ``u`` or ``v`` into open pieces (exact), as :meth:`Curve.split`.

        In an open direction ``k`` interior parameters give ``k + 1`` pieces; a
        periodic direction is opened: one parameter gives one surface open and
        clamped over the full period from there, ``k`` parameters ``k`` pieces.
        """
        from ..algorithms import split

        if (u is None) == (v is None):
            raise ParameterError("split needs exactly one of u= or v=")
        axis, t = (0, u) if u is not None else (1, v)
        assert t is not None
        degs, p = self.degrees, self.degrees[axis]
        k, h = np.asarray(self.knots[axis]), np.asarray(self.homogeneous)
        seam = self._seams()[axis]
        if seam is not None:
            pieces = _periodic.split_periodic(p, k, h, t, seam, axis=axis)
        else:
            pieces = []
            for x in np.unique(np.atleast_1d(np.asarray(t, dtype=np.float64))).tolist():
                left, (k, h) = split.split(p, k, h, x, axis=axis)
                pieces.append(left)
            pieces.append((k, h))
        out = []
        for kk, hh in pieces:
            kn = list(self.knots)
            kn[axis] = kk
            out.append(
                Surface._from_homogeneous(degs, tuple(kn), hh, self.dim, self.n_weight_columns)
            )
        return tuple(out)

    def reverse(self, *, u: bool = False, v: bool = False) -> Surface:
        """Reverse the u and/or v direction."""
        from ..algorithms import split

        s = self
        for axis, t in ((0, u), (1, v)):
            if t:
                s = s._along(axis, lambda p, k, h, ax: (p, *split.reverse(p, k, h, axis=ax)))
        return s

    def to_bezier(self) -> list[list[Surface]]:
        """Bezier patches ``[i][j]`` for u-span ``i`` and v-span ``j``."""
        from ..algorithms import bezier

        (p, q), (ku, kv) = self.degrees, self.knots
        h = np.asarray(self.homogeneous)
        rows = bezier.decompose(p, np.asarray(ku), h, axis=0)
        out = []
        for kk_u, hu in rows:
            cols = bezier.decompose(q, np.asarray(kv), hu, axis=1)
            out.append(
                [
                    Surface._from_homogeneous(
                        (p, q), (kk_u, kk_v), hh, self.dim, self.n_weight_columns
                    )
                    for kk_v, hh in cols
                ]
            )
        return out

    def translate(self, offset: ArrayLike) -> Surface:
        """Translate by ``offset`` (exact for NURBS and GNURBS)."""
        o = _vector(offset, "offset", self.dim)
        with np.errstate(all="ignore"):  # overflow is reported below
            raw = np.asarray(self.control_points) + o
        cp = _moved(raw, "translate")
        return Surface._make(self.degrees, self.knots, cp, self.weights)

    def scale(self, factors: ArrayLike) -> Surface:
        """Axis-aligned scaling about the origin (exact for NURBS and GNURBS)."""
        f = _vector(factors, "factors", self.dim, broadcast=True)
        with np.errstate(all="ignore"):  # overflow is reported below
            raw = np.asarray(self.control_points) * f
        cp = _moved(raw, "scale")
        return Surface._make(self.degrees, self.knots, cp, self.weights)

    def transform(self, matrix: ArrayLike, offset: ArrayLike | None = None) -> Surface:
        """Affine map ``x -> matrix @ x + offset`` (GNURBS: see :meth:`Curve.transform`)."""
        from .._errors import OperationError

        m = real_array(matrix, "matrix", error=ShapeError)
        if m.shape != (self.dim, self.dim):
            raise ShapeError(f"matrix must have shape {(self.dim, self.dim)}: got {m.shape}")
        o = np.zeros(self.dim) if offset is None else _vector(offset, "offset", self.dim)
        if self.is_gnurbs and not np.all(m == np.diag(np.diag(m))):
            to_nurbs = getattr(self, "to_nurbs", None)
            if to_nurbs is None:
                raise OperationError(
                    "a GNURBS is not affinely invariant: a non-diagonal matrix cannot act on its "
                    "control points; convert it with to_nurbs() first"
                )
            return to_nurbs().transform(m, o)
        with np.errstate(all="ignore"):  # overflow is reported below
            raw = np.asarray(self.control_points) @ m.T + o
        cp = _moved(raw, "transform")
        return Surface._make(self.degrees, self.knots, cp, self.weights)


def _check_n(n_derivs: Any) -> int:
    if isinstance(n_derivs, bool) or not isinstance(n_derivs, int | np.integer) or n_derivs < 0:
        raise ParameterError(f"n_derivs must be a non-negative integer: got {n_derivs!r}")
    return bounded_int(
        n_derivs, "n_derivs", high=MAX_DERIVATIVE_ORDER, limit_name="MAX_DERIVATIVE_ORDER"
    )


def _set(obj: Surface, degrees: Any, knots: Any, cp: Any, w: Any) -> None:
    object.__setattr__(obj, "_h", None)
    object.__setattr__(obj, "_seam", None)
    object.__setattr__(obj, "degrees", (int(degrees[0]), int(degrees[1])))
    object.__setattr__(obj, "knots", tuple(knots))
    object.__setattr__(obj, "control_points", cp)
    object.__setattr__(obj, "weights", w)


def _flatten(s: Surface) -> tuple[Any, Any]:
    keys = jax.tree_util.GetAttrKey
    children = (
        (keys("knots"), s.knots),
        (keys("control_points"), s.control_points),
        (keys("weights"), s.weights),
    )
    return children, (s.degrees, _aux_seams(s, s.degrees, s.knots))


def _unflatten(aux: Any, children: Any) -> Surface:
    knots, cp, w = children
    s = Surface._make(aux[0], knots, cp, w)
    _keep_seams(s, aux[1], children)
    return s


jax.tree_util.register_pytree_with_keys(Surface, _flatten, _unflatten)
