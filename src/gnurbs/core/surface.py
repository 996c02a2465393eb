"""``Surface``: tensor-product B-spline, NURBS and GNURBS surfaces.

``weights`` is ``None``, of shape ``(n_u, n_v)`` (NURBS) or ``(n_u, n_v, dim)``
(GNURBS). Evaluation runs through homogeneous coordinates; every exact
algorithm is the curve algorithm applied along axis 0 (u) or 1 (v) of the
homogeneous control grid, through the shared base
:class:`gnurbs.core.geometry.Geometry`. A ``Surface`` is a JAX pytree like
``Curve``. The argument conventions are the curve's: parameters ``u`` / ``v``
positional or keyword, counts ``times`` (``times_u`` / ``times_v`` where the
two directions differ), options keyword-only.
"""

from __future__ import annotations

from typing import Any, Literal, overload

import jax.numpy as jnp
import numpy as np
from numpy.typing import ArrayLike

from .._errors import ControlPointError, ParameterError, ShapeError
from .._guards import MAX_GRID_POINTS, bounded_int
from . import kernels as _kernels
from .curve import Curve, toolkit_method
from .differential import SurfaceDifferential
from .evaluation import grid_hders as _grid_hders
from .evaluation import surface_hders as _surface_hders
from .geometry import (
    Array,
    check_derivative_order,
    deprecated_keyword,
    positional_deprecated,
    register_pytree,
)
from .homogeneous import rational_surface_derivatives, to_homogeneous
from .knots import validate_degree, validate_knots, wrap_parameters
from .validation import as_control_points, as_weights

__all__ = ["Surface"]


class Surface(SurfaceDifferential):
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
    >>> s.evaluate(0.5, 0.5).tolist()
    [0.5, 0.5, 0.25]
    >>> s.evaluate([0.5], [0.5]).tolist()
    [[0.5, 0.5, 0.25]]
    """

    __slots__ = ("degrees",)
    _grid_ndim = 2
    _static_name = "degrees"

    degrees: tuple[int, int]
    knots: tuple[Any, Any]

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
        object.__setattr__(self, "degrees", (p, q))
        self._store((ku, kv), cp, w)

    @classmethod
    def _normalize(cls, static: Any, knots: Any) -> tuple[Any, Any]:
        return (int(static[0]), int(static[1])), tuple(knots)

    @classmethod
    def _pack(cls, degs: tuple[int, ...], kns: tuple[Any, ...]) -> tuple[Any, Any]:
        return (degs[0], degs[1]), tuple(kns)

    @classmethod
    def _from_homogeneous(
        cls, degrees: tuple[int, int], knots: Any, h: Any, dim: int, k: int
    ) -> Surface:
        return cls._from_parts(tuple(degrees), tuple(knots), h, dim, k)

    @property
    def _degs(self) -> tuple[int, ...]:
        return self.degrees

    @property
    def _kns(self) -> tuple[Any, ...]:
        return self.knots

    def _static_repr(self) -> str:
        return f"degrees={self.degrees}"

    # -- properties --
    @property
    def n_ctrl(self) -> tuple[int, int]:
        """Control grid size ``(n_u, n_v)``."""
        return int(self.control_points.shape[0]), int(self.control_points.shape[1])

    @property
    def domain(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """``((u0, u1), (v0, v1))``."""
        du, dv = self._domains()
        return du, dv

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
        su, sv = self._host_seams()
        return su, sv

    # -- evaluation --
    def _paired(self, u: ArrayLike, v: ArrayLike) -> tuple[Any, Any, bool, Any]:
        """Paired parameters: equal lengths, or one of them a scalar (ShapeError else)."""
        nu, nv = np.ndim(u), np.ndim(v)
        if nu > 1 or nv > 1:
            raise ShapeError(
                f"u and v must be scalars or 1-D arrays: got shapes {np.shape(u)} and {np.shape(v)}"
            )
        if nu == 1 and nv == 1 and np.shape(u) != np.shape(v):
            raise ShapeError(
                f"u and v must have the same length (paired parameters (u[i], v[i])): got "
                f"len(u)={np.shape(u)[0]} and len(v)={np.shape(v)[0]}; use evaluate_grid for "
                "the grid u x v"
            )
        (x, y), xp = self._parameters((u, v), ("u", "v"))
        scalar = x.ndim == 0 and y.ndim == 0
        x, y = xp.broadcast_arrays(xp.atleast_1d(x), xp.atleast_1d(y))
        if xp is np:  # own arrays: numpy's broadcast views warn when their flags are read
            x, y = np.array(x), np.array(y)
        return x, y, scalar, xp

    def derivatives(self, u: ArrayLike, v: ArrayLike, n_derivs: int) -> Array:
        """Partial derivatives at paired parameters (Piegl & Tiller A3.6, A4.4).

        Parameters
        ----------
        u, v : float or array_like, shape (m,)
            Paired parameters ``(u[i], v[i])``: equal lengths, or one a scalar
            (broadcast); any real value in a periodic direction. Outside the
            domain: :class:`~gnurbs.ParameterError` on the host, NaN traced.
        n_derivs : int
            At most ``MAX_DERIVATIVE_ORDER`` (64, docs/limits.md).

        Returns
        -------
        ndarray, shape (n_derivs + 1, n_derivs + 1, m, dim)
            ``[a, b]`` is ``d^(a+b) S / du^a dv^b`` at ``(u[i], v[i])``; shape
            ``(n_derivs + 1, n_derivs + 1, dim)`` when both are scalars.

        Examples
        --------
        >>> import gnurbs
        >>> s = gnurbs.Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]),
        ...                    [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])
        >>> s.derivatives(0.5, 0.5, 1)[1, 0].tolist()
        [1.0, 0.0, 0.5]
        """
        n = check_derivative_order(n_derivs)
        x, y, scalar, xp = self._paired(u, v)
        p, q = self.degrees
        if xp is np:
            out = _kernels.surface_derivatives(
                self.knots[0],
                self.knots[1],
                p,
                q,
                self.homogeneous,
                x,
                y,
                n,
                self.dim,
                self.n_weight_columns,
            )
        else:
            ku, kv = (jnp.asarray(k) for k in self.knots)
            w = None if self.weights is None else jnp.asarray(self.weights)
            h = to_homogeneous(jnp.asarray(self.control_points), w, jnp)
            hd = _surface_hders(ku, kv, p, q, h, x, y, n, xp)
            out = rational_surface_derivatives(hd, self.dim, self.n_weight_columns, xp)
            # traced outside the domain: NaN (the host path raises), see Curve.evaluate
            out = jnp.where(self._traced_outside((x, y))[None, None, :, None], jnp.nan, out)
        return out[:, :, 0] if scalar else out

    def evaluate(self, u: ArrayLike, v: ArrayLike) -> Array:
        """Points at paired parameters ``(u[i], v[i])``.

        Parameters
        ----------
        u, v : float or array_like, shape (m,)
            As in :meth:`derivatives`.

        Returns
        -------
        ndarray, shape (m, dim), or (dim,) when both are scalars (as ``Curve.evaluate``)

        Examples
        --------
        >>> import gnurbs
        >>> [round(x, 12) for x in gnurbs.sphere([0, 0, 0], 2.0).evaluate(0.0, 0.3).tolist()]
        [0.0, 0.0, 2.0]
        """
        return self.derivatives(u, v, 0)[0, 0]

    def derivatives_grid(self, u: ArrayLike, v: ArrayLike, n_derivs: int) -> Array:
        """Partial derivatives on the grid ``u x v`` (Piegl & Tiller A3.6, A4.4).

        Parameters
        ----------
        u : array_like, shape (m_u,)
        v : array_like, shape (m_v,)
            At most ``MAX_GRID_POINTS`` (10^8, docs/limits.md) nodes ``m_u * m_v``.
        n_derivs : int

        Returns
        -------
        ndarray, shape (n_derivs + 1, n_derivs + 1, m_u, m_v, dim)
            A scalar ``u`` or ``v`` counts as length 1.

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.sphere([0, 0, 0], 1.0).derivatives_grid([0.1, 0.2], [0.3], 1).shape
        (2, 2, 2, 1, 3)
        """
        n = check_derivative_order(n_derivs)
        (x, y), xp = self._parameters((u, v), ("u", "v"))
        x, y = xp.atleast_1d(x), xp.atleast_1d(y)
        m_u, m_v = max(int(np.size(x)), 1), max(int(np.size(y)), 1)
        if m_u * m_v > MAX_GRID_POINTS:
            raise ParameterError(
                f"u x v: a grid of {m_u} x {m_v} = {m_u * m_v} nodes exceeds "
                f"MAX_GRID_POINTS={MAX_GRID_POINTS} (docs/limits.md)"
            )
        if x.ndim != 1 or y.ndim != 1:
            raise ShapeError(f"u and v must be 1-D: got shapes {x.shape} and {y.shape}")
        (p, q), (ku, kv) = self.degrees, self.knots
        if xp is np:
            return _kernels.grid_derivatives(
                ku, kv, p, q, self.homogeneous, x, y, n, self.dim, self.n_weight_columns
            )
        w = None if self.weights is None else jnp.asarray(self.weights)
        h = to_homogeneous(jnp.asarray(self.control_points), w, jnp)
        hd = _grid_hders(jnp.asarray(ku), jnp.asarray(kv), p, q, h, x, y, n, xp)
        return rational_surface_derivatives(hd, self.dim, self.n_weight_columns, xp)

    def evaluate_grid(self, u: ArrayLike, v: ArrayLike) -> Array:
        """Points on the grid ``u x v``.

        Parameters
        ----------
        u : array_like, shape (m_u,)
        v : array_like, shape (m_v,)
            At most ``MAX_GRID_POINTS`` (10^8) nodes ``m_u * m_v`` (docs/limits.md).

        Returns
        -------
        ndarray, shape (m_u, m_v, dim)

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.sphere([0, 0, 0], 1.0).evaluate_grid([0.1, 0.2], [0.3, 0.4, 0.5]).shape
        (2, 3, 3)
        """
        return self.derivatives_grid(u, v, 0)[0, 0]

    # -- toolkit methods (implemented in gnurbs.toolkit, see TOOLKIT_METHODS) --
    def project(self, points: ArrayLike) -> tuple[Array, Array, Array, Array]:
        """Closest points on the surface (global; :func:`gnurbs.toolkit.project_surface`).

        Parameters
        ----------
        points : array_like, shape (m, dim)

        Returns
        -------
        u, v : ndarray, shape (m,)
        closest : ndarray, shape (m, dim)
        distance : ndarray, shape (m,)

        Examples
        --------
        >>> import gnurbs
        >>> s = gnurbs.sphere([0, 0, 0], 1.0)
        >>> round(float(s.project([[0.0, 0.0, 3.0]])[3][0]), 12)
        2.0
        """
        return toolkit_method("Surface.project")(self, points)

    def derivative(
        self, order_u: int = 1, order_v: int = 0, *, u: int | None = None, v: int | None = None
    ) -> Surface:
        """The partial ``d^(order_u + order_v) S / du^order_u dv^order_v`` as an exact surface.

        :func:`gnurbs.toolkit.derivative_surface`.

        Parameters
        ----------
        order_u, order_v : int
            Derivative orders in u and v (as ``Curve.derivative(order)``).
        u, v : int, optional
            Deprecated names of ``order_u`` / ``order_v`` (a DeprecationWarning;
            removed in the next release): ``u`` / ``v`` are parameters elsewhere.

        Returns
        -------
        Surface

        Examples
        --------
        >>> import gnurbs
        >>> s = gnurbs.sphere([0, 0, 0], 1.0)
        >>> d = s.derivative(0, 1).evaluate([0.3], [0.6]) - s.derivatives([0.3], [0.6], 1)[0, 1]
        >>> bool(abs(d).max() < 1e-12)
        True
        """
        order_u = deprecated_keyword("u", "order_u", u, order_u, 1)
        order_v = deprecated_keyword("v", "order_v", v, order_v, 0)
        return toolkit_method("Surface.derivative")(self, order_u, order_v)

    def isocurve(self, u: float | None = None, v: float | None = None) -> Curve:
        """The exact curve ``S(u, .)`` (pass ``u``) or ``S(., v)`` (pass ``v``).

        Parameters
        ----------
        u, v : float, optional
            Exactly one, in its domain (any real value in a periodic direction).

        Returns
        -------
        Curve
            In v (given ``u``) or in u (given ``v``), of the same kind.

        Examples
        --------
        >>> import gnurbs
        >>> s = gnurbs.sphere([0, 0, 0], 1.0)
        >>> c = s.isocurve(u=0.3)
        >>> bool(abs(c.evaluate(0.6) - s.evaluate(0.3, 0.6)).max() < 1e-14)
        True
        """
        if (u is None) == (v is None):
            raise ParameterError("isocurve needs exactly one of u= or v=")
        from .basis import basis_functions

        axis, t, name = (0, u, "u") if u is not None else (1, v, "v")
        t = self._knot_parameter(axis, t, name)
        if self._seams()[axis] is not None:
            t = float(wrap_parameters([t], self.domain[axis], name=name)[0])
        vals, span = basis_functions(self.knots[axis], self.degrees[axis], [t])
        p = self.degrees[axis]
        rows = np.take(np.asarray(self.homogeneous), range(span[0] - p, span[0] + 1), axis=axis)
        hh = np.tensordot(vals[0], rows, axes=(0, axis))
        other = 1 - axis
        return Curve._from_homogeneous(
            self.degrees[other], self.knots[other], hh, self.dim, self.n_weight_columns
        )

    # -- exact algorithms along an axis (dispatch in Geometry) --
    def _directions(self, u: Any, v: Any) -> list[tuple[int, Any, str]]:
        return [(ax, t, n) for ax, t, n in ((0, u, "u"), (1, v, "v")) if t is not None]

    def _one_direction(self, u: Any, v: Any, op: str) -> tuple[int, Any, str]:
        given = self._directions(u, v)
        if len(given) != 1:
            raise ParameterError(f"{op} needs exactly one of u= or v=")
        return given[0]

    @positional_deprecated("times")
    def insert_knot(
        self, u: float | None = None, v: float | None = None, *, times: int = 1
    ) -> Surface:
        """Insert the knot ``u`` and/or ``v`` ``times`` times (Piegl & Tiller A5.3).

        Parameters
        ----------
        u, v : float, optional
            Knots to insert in u and/or v (at least one), in the domain; any
            real value in a periodic direction (its cyclic copies too).
        times : int
            ``1 .. degree + 1`` of each direction given.

        Returns
        -------
        Surface
            The same geometry.

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.sphere([0, 0, 0], 1.0).insert_knot(u=0.3, v=0.6).n_ctrl
        (6, 10)
        """
        given = self._directions(u, v)
        if not given:
            raise ParameterError("insert_knot needs u= and/or v=")
        s = self
        for axis, t, name in given:
            x = s._knot_parameter(axis, t, name)
            n = bounded_int(times, "times", low=1, high=s.degrees[axis] + 1)
            s = s._insert_along(axis, x, n)
        return s

    def refine(self, u: ArrayLike | None = None, v: ArrayLike | None = None) -> Surface:
        """Insert many knots in u and/or v (Piegl & Tiller A5.5).

        Parameters
        ----------
        u, v : array_like, shape (r_u,) / (r_v,), optional
            Non-decreasing knots in each direction's domain; at most
            ``MAX_GRID_POINTS`` (10^8, docs/limits.md) each.

        Returns
        -------
        Surface
            The same geometry.

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.sphere([0, 0, 0], 1.0).refine(u=[0.3], v=[0.2, 0.6]).n_ctrl
        (6, 11)
        """
        s = self
        for axis, t, name in self._directions(u, v):
            s = s._refine_along(axis, t, name)
        return s

    @overload
    def remove_knot(
        self,
        u: float | None = None,
        v: float | None = None,
        *,
        times: int = 1,
        tol: float = 1e-9,
        return_count: Literal[False] = False,
    ) -> Surface: ...

    @overload
    def remove_knot(
        self,
        u: float | None = None,
        v: float | None = None,
        *,
        times: int = 1,
        tol: float = 1e-9,
        return_count: Literal[True],
    ) -> tuple[Surface, int]: ...

    @positional_deprecated("times", "tol")
    def remove_knot(
        self,
        u: float | None = None,
        v: float | None = None,
        *,
        times: int = 1,
        tol: float = 1e-9,
        return_count: bool = False,
    ) -> Surface | tuple[Surface, int]:
        """Remove a u or v knot up to ``times`` times within ``tol`` (A5.8 along rows).

        Parameters
        ----------
        u, v : float, optional
            Exactly one: the knot to remove, in that direction.
        times : int
            ``>= 1``; above ``degree + 1`` it means ``degree + 1``.
        tol : float
            ``>= 0``, in the surface's units.
        return_count : bool
            Keyword-only. True: also return how many times the knot was removed
            (what ``remove_knot`` returned before 0.3, see CHANGELOG.md).

        Returns
        -------
        Surface
            Or ``(surface, n_removed)`` with ``return_count=True``.

        Examples
        --------
        >>> import gnurbs
        >>> s = gnurbs.sphere([0, 0, 0], 1.0)
        >>> s.insert_knot(v=0.3).remove_knot(v=0.3).allclose(s)
        True
        """
        axis, t, name = self._one_direction(u, v, "remove_knot")
        out, n = self._remove_along(axis, self._knot_parameter(axis, t, name), times, tol)
        return (out, n) if return_count else out

    def elevate_degree(
        self,
        times_u: int = 0,
        times_v: int = 0,
        *,
        multiplier_u: Curve | None = None,
        multiplier_v: Curve | None = None,
        u: int | None = None,
        v: int | None = None,
    ) -> Surface:
        """Raise the degrees by ``times_u`` and ``times_v`` without changing the geometry (A5.9).

        Parameters
        ----------
        times_u, times_v : int
            Degree increases in u and v, each ``0 .. MAX_ELEVATION`` (64,
            docs/limits.md).
        multiplier_u, multiplier_v : Curve, optional
            Scalar curves of degree ``times_u`` / ``times_v`` on that direction's
            domain: the generalized order elevation of Taheri et al. Sec. 3 in
            that direction, as in :meth:`Curve.elevate_degree` (every homogeneous
            coefficient is multiplied by ``f(u)`` or ``f(v)``). A periodic
            direction stays periodic with a periodic multiplier.
        u, v : int, optional
            Deprecated names of ``times_u`` / ``times_v`` (a DeprecationWarning;
            removed in the next release): ``u`` / ``v`` are parameters in
            ``insert_knot(u=...)``.

        Returns
        -------
        Surface
            Of degrees ``(p + times_u, q + times_v)``.

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.sphere([0, 0, 0], 1.0).elevate_degree(1, 2).degrees
        (3, 4)
        """
        times_u = deprecated_keyword("u", "times_u", u, times_u, 0)
        times_v = deprecated_keyword("v", "times_v", v, times_v, 0)
        s = self
        for axis, t, mult, name in (
            (0, times_u, multiplier_u, "times_u"),
            (1, times_v, multiplier_v, "times_v"),
        ):
            s = s._elevate_along(axis, t, mult, name)
        return s

    def split(
        self, u: float | ArrayLike | None = None, v: float | ArrayLike | None = None
    ) -> Surface | tuple[Surface, ...]:
        """Split at parameters ``u`` or ``v`` into open pieces (exact), as :meth:`Curve.split`.

        In an open direction ``k`` interior parameters give ``k + 1`` pieces; a
        periodic direction is opened: one parameter (a scalar) gives ONE
        surface, open and clamped over the full period from there; an array of
        ``k`` parameters ``k`` pieces.

        Parameters
        ----------
        u, v : float or array_like, shape (k,), optional
            Exactly one (positional or keyword, as in :meth:`insert_knot`).

        Returns
        -------
        Surface or tuple of Surface

        Examples
        --------
        >>> import gnurbs
        >>> low, high = gnurbs.sphere([0, 0, 0], 1.0).split(v=0.5)
        >>> low.domain[1], high.domain[1]
        ((0.0, 0.5), (0.5, 1.0))
        """
        axis, t, name = self._one_direction(u, v, "split")
        return self._split_along(axis, t, name)

    def reverse(self, *, u: bool = False, v: bool = False) -> Surface:
        """Reverse the u and/or v direction.

        Parameters
        ----------
        u, v : bool
            Keyword-only: which directions to reverse.

        Returns
        -------
        Surface
            The same surface, its parameterization mirrored in those directions.

        Examples
        --------
        >>> import gnurbs
        >>> s = gnurbs.sphere([0, 0, 0], 1.0)
        >>> bool(abs(s.reverse(u=True).evaluate(0.2, 0.3) - s.evaluate(0.8, 0.3)).max() < 1e-14)
        True
        """
        s = self
        for axis, t, name in ((0, u, "u"), (1, v, "v")):
            if not isinstance(t, bool | np.bool_):
                raise ParameterError(
                    f"{name} must be True or False: got {type(t).__name__} {t!r:.40}"
                )
            if t:
                s = s._reverse_along(axis)
        return s

    def to_bezier(self) -> list[list[Surface]]:
        """Bezier patches ``[i][j]`` for u-span ``i`` and v-span ``j`` (Piegl & Tiller A5.6).

        Returns
        -------
        list of list of Surface

        Examples
        --------
        >>> import gnurbs
        >>> patches = gnurbs.sphere([0, 0, 0], 1.0).to_bezier()
        >>> len(patches), len(patches[0])
        (2, 4)
        """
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


register_pytree(Surface)
