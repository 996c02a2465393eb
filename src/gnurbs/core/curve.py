"""``Curve``: B-spline, NURBS and GNURBS curves in any dimension.

One immutable value type covers the three kinds, distinguished by the shape
of ``weights``: ``None`` (B-spline), ``(n_ctrl,)`` (NURBS) or
``(n_ctrl, dim)`` (GNURBS, one weight per coordinate, Taheri et al. eq. 5-7).
Evaluation runs through homogeneous coordinates with one kernel for all
three. A ``Curve`` is a JAX pytree (``degree`` static; ``knots``,
``control_points`` and ``weights`` leaves), so ``jax.grad`` of a function of a
curve returns a curve-shaped gradient, knots included. What curves share with
surfaces (properties, affine maps, the exact algorithms along one direction,
the pytree plumbing) is in :class:`gnurbs.core.geometry.Geometry`.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Literal, overload

import jax.numpy as jnp
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import ControlPointError, ParameterError
from .._guards import (
    MAX_GRID_POINTS,
    MAX_QUADRATURE_POINTS,
    bounded_int,
    finite_scalar,
    real_array,
)
from ..algorithms import insertion as _insertion
from . import kernels as _kernels
from .basis import check_parameters
from .differential import CurveDifferential
from .evaluation import curve_hders as _curve_hders
from .geometry import Array, check_derivative_order, positional_deprecated, register_pytree
from .geometry import check_multiplier as check_multiplier
from .homogeneous import rational_derivatives, to_homogeneous
from .knots import validate_degree, validate_knots, wrap_parameters
from .validation import as_control_points, as_weights, frozen, is_traced

__all__ = ["Curve", "TOOLKIT_METHODS", "toolkit_method"]

#: Implementations of the methods ``Curve.project``, ``Curve.derivative``,
#: ``Curve.parameter_at_length``, ``Surface.project`` and ``Surface.derivative``:
#: :mod:`gnurbs.toolkit` (a higher layer, which the core may not import) registers
#: them when it is imported, as ``import gnurbs`` does.
TOOLKIT_METHODS: dict[str, Any] = {}


def toolkit_method(name: str) -> Callable[..., Any]:
    """The registered implementation of ``name`` (e.g. ``"Curve.project"``).

    Parameters
    ----------
    name : str
        ``"Class.method"``.

    Returns
    -------
    callable
        The function :mod:`gnurbs.toolkit` registered.

    Examples
    --------
    >>> toolkit_method("Curve.project").__name__
    'project_curve'
    """
    fn = TOOLKIT_METHODS.get(name)
    if fn is None:
        from .._errors import OperationError

        raise OperationError(f"{name} is implemented by gnurbs.toolkit: import gnurbs.toolkit")
    return fn


class Curve(CurveDifferential):
    """A B-spline, NURBS or GNURBS curve.

    Parameters
    ----------
    degree : int
        Polynomial degree ``p >= 0``.
    knots : array_like, shape (n_ctrl + degree + 1,)
        Non-decreasing knot vector (clamped, unclamped or periodic).
    control_points : array_like, shape (n_ctrl, dim)
    weights : array_like, shape (n_ctrl,) or (n_ctrl, dim), optional
        ``None`` for a B-spline, one weight per control point for a NURBS, one
        weight per control point and coordinate for a GNURBS. Positive.

    Examples
    --------
    A quarter circle as a quadratic rational Bezier curve:

    >>> import numpy as np
    >>> c = Curve(2, [0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], [1, 2 ** -0.5, 1])
    >>> bool(np.allclose(np.linalg.norm(c.evaluate(np.linspace(0, 1, 5)), axis=1), 1))
    True
    """

    __slots__ = ("degree",)
    _grid_ndim = 1

    degree: int

    def __init__(
        self,
        degree: int,
        knots: ArrayLike,
        control_points: ArrayLike,
        weights: ArrayLike | None = None,
    ) -> None:
        p = validate_degree(degree)
        cp = as_control_points(control_points, grid_ndim=1)
        n_ctrl = cp.shape[0]
        if n_ctrl < p + 1:
            from .._errors import ControlPointError

            raise ControlPointError(
                f"control_points must have at least degree + 1 = {p + 1} rows: got {n_ctrl}"
            )
        k = validate_knots(knots, p, n_ctrl)
        w = as_weights(weights, cp)
        object.__setattr__(self, "degree", p)
        self._store(k, cp, w)

    @classmethod
    def _normalize(cls, static: Any, knots: Any) -> tuple[Any, Any]:
        return static, knots

    @classmethod
    def _pack(cls, degs: tuple[int, ...], kns: tuple[Any, ...]) -> tuple[Any, Any]:
        return degs[0], kns[0]

    @classmethod
    def _from_homogeneous(cls, degree: int, knots: Any, h: Any, dim: int, k: int) -> Curve:
        return cls._from_parts((degree,), (knots,), h, dim, k)

    @property
    def _degs(self) -> tuple[int, ...]:
        return (self.degree,)

    @property
    def _kns(self) -> tuple[Any, ...]:
        return (self.knots,)

    def _static_repr(self) -> str:
        return f"degree={self.degree}"

    # -- basic properties --
    @property
    def n_ctrl(self) -> int:
        """Number of control points."""
        return int(self.control_points.shape[0])

    @property
    def domain(self) -> tuple[float, float]:
        """Parameter domain ``(knots[degree], knots[n_ctrl])``."""
        return float(self.knots[self.degree]), float(self.knots[self.n_ctrl])

    @property
    def is_periodic(self) -> bool:
        """True for a periodic curve: cyclic knots, the last rows repeating the first.

        The knots are a window of a periodic sequence ``knots[i + L] = knots[i] + T``
        (:func:`gnurbs.knots.cyclic_structure`) and the last ``n_ctrl - L``
        control points and weights equal the first; evaluation then takes any
        real ``u`` modulo the period and every operation keeps it periodic.
        Computed once (curves are immutable).

        >>> import gnurbs
        >>> gnurbs.periodic_curve(2, [[1, 0], [0, 1], [-1, 0], [0, -1]]).is_periodic
        True
        """
        return self._host_seams()[0] is not None

    @property
    def seam_continuity(self) -> int | None:
        """``r`` of a periodic curve (``C^r`` across the seam ``domain[0]``), else None."""
        s = self._host_seams()[0]
        return None if s is None else s.continuity

    def _host_seam(self) -> Any:
        return self._host_seams()[0]

    @property
    def is_closed(self) -> bool:
        """True when the two end points coincide (to 1e-12 of the control net size)."""
        a, b = self.domain
        ends = np.asarray(self.evaluate(np.array([a, b])))
        scale = max(float(np.abs(np.asarray(self.control_points)).max()), 1.0)
        return bool(np.linalg.norm(ends[1] - ends[0]) <= 1e-12 * scale)

    # -- evaluation --
    def derivatives(self, u: ArrayLike, n_derivs: int) -> Array:
        """Point and derivatives up to ``n_derivs`` (Piegl & Tiller A3.2, A4.2).

        Parameters
        ----------
        u : float or array_like, shape (m,)
            Parameters as in :meth:`evaluate`.
        n_derivs : int
            At most ``MAX_DERIVATIVE_ORDER`` (64, docs/limits.md); above the
            degree of a B-spline the rows are zeros, computed without more work.

        Returns
        -------
        ndarray, shape (n_derivs + 1, m, dim), or (n_derivs + 1, dim) for a scalar ``u``
            ``[k]`` is the ``k``-th derivative with respect to ``u``.

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [2, 0]).derivatives(0.5, 1).tolist()
        [[1.0, 0.0], [2.0, 0.0]]
        """
        n_derivs = check_derivative_order(n_derivs)
        if n_derivs > self.degree and not self.is_rational:
            # a polynomial's derivatives above its degree vanish: no larger graph or table
            low = self.derivatives(u, self.degree)
            xp = jnp if is_traced(low) else np
            pad = xp.zeros((n_derivs - self.degree, *low.shape[1:]), dtype=low.dtype)
            return xp.concatenate([low, pad], axis=0)
        (x,), xp = self._parameters((u,), ("u",))
        scalar = x.ndim == 0
        x = xp.atleast_1d(x)
        if xp is np:
            out = _kernels.curve_derivatives(
                self.knots,
                self.degree,
                self.homogeneous,
                x,
                n_derivs,
                self.dim,
                self.n_weight_columns,
            )
        else:
            w = None if self.weights is None else jnp.asarray(self.weights)
            h = to_homogeneous(jnp.asarray(self.control_points), w, jnp)
            hd = _curve_hders(jnp.asarray(self.knots), self.degree, h, x, n_derivs, xp)
            out = rational_derivatives(hd, self.dim, self.n_weight_columns, xp)
            # Traced policy outside the domain (docs/limits.md): NaN, as scipy's
            # extrapolate=False, never the extended end polynomials.
            out = jnp.where(self._traced_outside((x,))[None, :, None], jnp.nan, out)
        return out[:, 0] if scalar else out

    def evaluate(self, u: ArrayLike) -> Array:
        """Points on the curve.

        Parameters
        ----------
        u : float or array_like, shape (m,)
            Parameters in the closed domain; any real values for a periodic
            curve (taken modulo the period). Outside the domain the host path
            raises :class:`~gnurbs.ParameterError`; traced (``jit``, ``grad``)
            the points there are NaN (no silent extrapolation).

        Returns
        -------
        ndarray, shape (m, dim), or (dim,) for a scalar ``u``

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [2, 0]).evaluate(0.25).tolist()
        [0.5, 0.0]
        """
        return self.derivatives(u, 0)[0]

    __call__ = evaluate

    def arc_length(
        self,
        a: float | None = None,
        b: float | None = None,
        *,
        n_gauss: int = 16,
        rtol: float = 1e-12,
    ) -> float:
        """Arc length between parameters ``a`` and ``b`` (default: the whole domain).

        Composite Gauss-Legendre quadrature, ``n_gauss`` points on each of
        ``2**level`` equal pieces of every knot span inside ``[a, b]``, the
        level doubled until two successive values agree to ``rtol`` (relative;
        at most 2**12 pieces per span). For the error estimate and a
        verdict, use :func:`gnurbs.energy.measure` with ``energy.arc_length``.

        The length is that of the path traced while the parameter runs from
        ``a`` to ``b``, so ``arc_length(a, b) == arc_length(b, a) >= 0``. On an
        open curve ``a`` and ``b`` must lie in the domain. On a periodic curve
        (:attr:`is_periodic`, period ``T``) they may be any real numbers: the
        curve is followed around its period, so a parameter interval holding
        ``k`` whole periods plus a remainder ``r`` has length
        ``k L + L(a', a' + r)`` (``L`` the length of one period, ``a'`` the
        smaller of ``a, b`` wrapped into the domain, the piece past the domain
        end continued from its start).

        Parameters
        ----------
        a, b : float, optional
            Parameters (default the domain's ends); swapped if ``b < a``.
        n_gauss : int
            Gauss-Legendre points per piece.
        rtol : float
            Relative agreement of two successive levels that stops the doubling.

        Returns
        -------
        float

        Examples
        --------
        >>> import gnurbs
        >>> round(gnurbs.circle([0, 0], 1.0).arc_length() / 3.141592653589793, 13)
        2.0
        >>> c = gnurbs.periodic_curve(2, [[1, 0], [0, 1], [-1, 0], [0, -1]])
        >>> t0, t1 = c.domain
        >>> one = c.arc_length()
        >>> round(c.arc_length(t1 + 0.25 * (t1 - t0), t0 - 2 * (t1 - t0)) / one, 10)
        3.25
        """
        d0, d1 = self.domain
        a = d0 if a is None else finite_scalar(a, "a")
        b = d1 if b is None else finite_scalar(b, "b")
        n_gauss = bounded_int(
            n_gauss,
            "n_gauss",
            low=1,
            high=MAX_QUADRATURE_POINTS,
            limit_name="MAX_QUADRATURE_POINTS",
        )
        rtol = finite_scalar(rtol, "rtol", low=0.0)
        if b < a:
            a, b = b, a
        if not self.is_periodic:
            check_parameters(np.array([a, b]), self.domain, name="(a, b)")
            return self._span_length(a, b, n_gauss, rtol)
        check_parameters(np.array([a, b]), (-np.inf, np.inf), name="(a, b)")
        period = d1 - d0
        turns = np.floor((b - a) / period)
        rest = (b - a) - turns * period
        start = float(wrap_parameters(np.array([a]), self.domain)[0])
        end = start + rest
        length = turns * self._span_length(d0, d1, n_gauss, rtol) if turns else 0.0
        if end <= d1:
            return float(length + self._span_length(start, end, n_gauss, rtol))
        head = self._span_length(start, d1, n_gauss, rtol)
        return float(length + head + self._span_length(d0, min(d0 + end - d1, d1), n_gauss, rtol))

    def _span_length(self, a: float, b: float, n_gauss: int, rtol: float) -> float:
        """Length over ``[a, b]`` inside the domain, ``a <= b`` (see :meth:`arc_length`)."""
        brk = np.unique(np.concatenate([[a, b], np.asarray(self.knots, dtype=np.float64)]))
        brk = brk[(brk >= a) & (brk <= b)]
        if brk.size < 2:
            return 0.0
        x, wq = np.polynomial.legendre.leggauss(n_gauss)
        prev = np.nan
        value = 0.0
        for level in range(13):
            cuts = np.linspace(0.0, 1.0, 2**level + 1)
            lo = (brk[:-1, None] + np.diff(brk)[:, None] * cuts[None, :-1]).reshape(-1)
            hi = (brk[:-1, None] + np.diff(brk)[:, None] * cuts[None, 1:]).reshape(-1)
            half = 0.5 * (hi - lo)
            t = (0.5 * (hi + lo))[:, None] + half[:, None] * x[None, :]
            d = np.asarray(self.derivatives(t.reshape(-1), 1)[1])
            speed = np.linalg.norm(d, axis=-1).reshape(t.shape)
            value = float(np.sum(half[:, None] * wq[None, :] * speed))
            if abs(value - prev) <= rtol * abs(value):
                break
            prev = value
        return value

    # -- toolkit methods (implemented in gnurbs.toolkit, see TOOLKIT_METHODS) --
    def project(self, points: ArrayLike) -> tuple[Array, Array, Array]:
        """Closest points on the curve (global, vectorized; :func:`gnurbs.toolkit.project_curve`).

        Parameters
        ----------
        points : array_like, shape (m, dim)

        Returns
        -------
        u : ndarray, shape (m,)
        closest : ndarray, shape (m, dim)
        distance : ndarray, shape (m,)

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [2, 0]).project([[1.0, 1.0]])[0].tolist()
        [0.5]
        """
        return toolkit_method("Curve.project")(self, points)

    def derivative(self, order: int = 1) -> Curve:
        """The ``order``-th derivative as an exact curve (:func:`gnurbs.toolkit.derivative_curve`).

        Parameters
        ----------
        order : int

        Returns
        -------
        Curve

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [2, 0]).derivative().evaluate([0.5]).tolist()
        [[2.0, 0.0]]
        """
        return toolkit_method("Curve.derivative")(self, order)

    def parameter_at_length(self, s: ArrayLike) -> Array:
        """Parameters at arc lengths ``s`` from the domain start (vectorized).

        :func:`gnurbs.toolkit.parameter_at_length`.

        Parameters
        ----------
        s : array_like, shape (m,)

        Returns
        -------
        ndarray, shape (m,)

        Examples
        --------
        >>> import gnurbs
        >>> import numpy as np
        >>> np.round(gnurbs.line([0, 0], [2, 0]).parameter_at_length([1.0]), 12).tolist()
        [0.5]
        """
        return toolkit_method("Curve.parameter_at_length")(self, s)

    # -- exact algorithms (array kernels in gnurbs.algorithms, dispatch in Geometry) --
    def insert_knot(self, u: float, times: int = 1) -> Curve:
        """Insert ``u`` ``times`` times (Piegl & Tiller A5.1); the geometry is unchanged.

        Parameters
        ----------
        u : float
            In the domain (any real value on a periodic curve: the cyclic copies
            are inserted too).
        times : int
            ``1 .. degree + 1``.

        Returns
        -------
        Curve

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [1, 0]).insert_knot(0.5).knots.tolist()
        [0.0, 0.0, 0.5, 1.0, 1.0]
        """
        u = self._knot_parameter(0, u, "u")
        times = bounded_int(times, "times", low=1, high=self.degree + 1)
        return self._insert_along(0, u, times)

    def refine(self, new_knots: ArrayLike) -> Curve:
        """Insert many knots at once (Piegl & Tiller A5.4); periodic: with their cyclic copies.

        Parameters
        ----------
        new_knots : array_like, shape (r,)
            Non-decreasing values in the domain; at most ``MAX_GRID_POINTS``.

        Returns
        -------
        Curve

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [1, 0]).refine([0.25, 0.5]).n_ctrl
        4
        """
        size = real_array(new_knots, "new_knots", finite=False).size  # real numbers only
        if size > MAX_GRID_POINTS:
            raise ParameterError(
                f"new_knots: {size} knots exceed MAX_GRID_POINTS={MAX_GRID_POINTS} (docs/limits.md)"
            )
        if self._host_seam() is None:
            # one compiled call for host data and valid knots; the result needs no re-validation
            res = _insertion.refine_cartesian(
                self.degree,
                self.knots,
                np.asarray(self.homogeneous),
                new_knots,
                dim=self.dim,
                n_weight_columns=self.n_weight_columns,
            )
            if res is not None:
                return Curve._make(self.degree, *res)
        return self._refine_along(0, new_knots, "new_knots")

    @overload
    def remove_knot(
        self, u: float, times: int = 1, *, tol: float = 1e-9, return_count: Literal[False] = False
    ) -> Curve: ...

    @overload
    def remove_knot(
        self, u: float, times: int = 1, *, tol: float = 1e-9, return_count: Literal[True]
    ) -> tuple[Curve, int]: ...

    @positional_deprecated("tol")
    def remove_knot(
        self, u: float, times: int = 1, *, tol: float = 1e-9, return_count: bool = False
    ) -> Curve | tuple[Curve, int]:
        """Remove ``u`` up to ``times`` times within ``tol`` (Piegl & Tiller A5.8).

        Removal is value-dependent and runs on the host: each removal is kept
        only when the curve moves by at most ``tol`` (the bound of P&T eq. 5.30).

        Parameters
        ----------
        u : float
            An interior knot (any real value on a periodic curve: its cyclic
            copies go too).
        times : int
            ``>= 1``; above ``degree + 1`` it means ``degree + 1``.
        tol : float
            Keyword-only, ``>= 0``, in the curve's units. Passing it by position
            (``remove_knot(u, times, tol)``) still works in this release, with a
            :class:`DeprecationWarning`.
        return_count : bool
            Keyword-only. True: also return how many times the knot was removed.
            Before 0.3 ``remove_knot`` always returned ``(curve, n_removed)``;
            such code passes ``return_count=True`` now (CHANGELOG.md).

        Returns
        -------
        Curve
            Or ``(curve, n_removed)`` with ``return_count=True``.

        Examples
        --------
        >>> import gnurbs
        >>> c = gnurbs.circle([0, 0], 1.0)
        >>> c.insert_knot(0.3).remove_knot(0.3, return_count=True)[1]
        1
        """
        t = self._knot_parameter(0, u, "u")
        out, n = self._remove_along(0, t, times, tol)
        return (out, n) if return_count else out

    def elevate_degree(self, times: int = 1, *, multiplier: Curve | None = None) -> Curve:
        """Raise the degree by ``times`` without changing the geometry (Piegl & Tiller A5.9).

        Parameters
        ----------
        times : int
            Degree increase ``0 <= times <= MAX_ELEVATION`` (64, docs/limits.md).
        multiplier : Curve, optional
            The generalized order elevation of Taheri et al. (Sec. 3, eq. 27-34):
            a scalar (dim 1, non-rational) curve ``f = sum B_{i,q} w^z_i`` of degree
            ``times`` on the same domain, with positive coefficients. Numerator and
            denominator are multiplied by ``f`` (Lemma 1 / Lemma 2), so the curve and
            its parameterization are unchanged while the new weights depend on
            ``w^z``. ``f = 1`` gives the classic elevation. A B-spline becomes a NURBS.
            A periodic curve stays periodic with a periodic ``f`` (``C^min(r, r_f)`` at
            the seam); with an open ``f`` the weights are not periodic, nor the result.

        Returns
        -------
        Curve
            Of degree ``degree + times``.

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [1, 0]).elevate_degree(2).degree
        3
        """
        return self._elevate_along(0, times, multiplier, "times")

    def add_coordinate(self, values: ArrayLike) -> Curve:
        """Append a coordinate carried by the same rational basis (isoparametric, eq. 33).

        Parameters
        ----------
        values : array_like, shape (n_ctrl,)
            The new coordinate of each control point (e.g. a height ``Z_i``).

        Returns
        -------
        Curve
            Of dimension ``dim + 1``, same weights.

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [1, 0]).add_coordinate([0, 2]).evaluate(0.5).tolist()
        [0.5, 0.0, 1.0]
        """
        from .._errors import OperationError, ShapeError

        z = real_array(values, "values", error=ControlPointError)
        if z.shape != (self.n_ctrl,):
            raise ShapeError(f"values must have shape ({self.n_ctrl},): got {z.shape}")
        if self.is_gnurbs:
            raise OperationError(
                "add_coordinate needs one weight per control point (B-spline or NURBS): "
                "for a GNURBS, stack control points and a weight column instead"
            )
        cp = frozen(np.concatenate([np.asarray(self.control_points), z[:, None]], axis=1))
        return Curve(self.degree, self.knots, cp, self.weights)

    def to_bezier(self) -> list[Curve]:
        """Bezier segments, one per non-empty knot span (Piegl & Tiller A5.6).

        Returns
        -------
        list of Curve
            Each on its span's domain, of the same degree and kind.

        Examples
        --------
        >>> import gnurbs
        >>> len(gnurbs.circle([0, 0], 1.0).to_bezier())
        4
        """
        from ..algorithms import bezier

        p = self.degree
        segs = bezier.decompose(p, np.asarray(self.knots), np.asarray(self.homogeneous))
        return [
            Curve._from_homogeneous(p, kk, hh, self.dim, self.n_weight_columns) for kk, hh in segs
        ]

    def bezier_extraction(self) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
        """Element Bezier extraction operators (Borden et al. 2011).

        Returns
        -------
        operators : ndarray, shape (n_elements, degree + 1, degree + 1)
            ``C[e]`` maps the ``degree + 1`` B-spline basis functions supported
            on element ``e`` to Bernstein polynomials: ``N_e = C[e] @ B``.
        first : ndarray of int, shape (n_elements,)
            Index of the first control point of each element.

        Examples
        --------
        >>> import gnurbs
        >>> ops, first = gnurbs.circle([0, 0], 1.0).bezier_extraction()
        >>> ops.shape, first.tolist()
        ((4, 3, 3), [0, 2, 4, 6])
        """
        from ..algorithms import bezier

        return bezier.extraction_operators(self.degree, np.asarray(self.knots))

    def split(self, u: float | ArrayLike) -> Curve | tuple[Curve, ...]:
        """Split at parameters ``u`` into open curves (exact).

        An open curve is cut at one or more interior parameters into
        ``len(u) + 1`` pieces. A periodic curve is *opened*: one parameter
        (a scalar) gives ONE open, clamped curve covering a full period
        ``[u, u + T]`` from there (as splipy's ``split``); an array of ``k``
        parameters the ``k`` pieces between them (taken modulo the period, the
        last piece ending at the first plus ``T``).

        Parameters
        ----------
        u : float or array_like, shape (k,)
            Strictly inside the domain for an open curve; any real values for
            a periodic one.

        Returns
        -------
        Curve or tuple of Curve
            A tuple of ``k + 1`` (open) or ``k`` (periodic) pieces; one Curve for
            a periodic curve opened at a scalar ``u``.

        Examples
        --------
        >>> import gnurbs
        >>> left, right = gnurbs.line([0, 0], [1, 0]).split(0.25)
        >>> left.domain, right.domain
        ((0.0, 0.25), (0.25, 1.0))
        >>> opened = gnurbs.periodic_curve(2, [[1, 0], [0, 1], [-1, 0], [0, -1]]).split(0.5)
        >>> opened.is_periodic, opened.domain
        (False, (0.5, 1.5))
        """
        return self._split_along(0, u, "u")

    def reverse(self) -> Curve:
        """The same curve traversed backwards on the same domain.

        Returns
        -------
        Curve

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [1, 0]).reverse().evaluate(0.0).tolist()
        [1.0, 0.0]
        """
        return self._reverse_along(0)

    def reparameterize(self, new_domain: tuple[float, float]) -> Curve:
        """The same curve on a new parameter domain (affine reparameterization).

        Parameters
        ----------
        new_domain : (float, float)
            ``a < b``.

        Returns
        -------
        Curve

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [1, 0]).reparameterize((0, 2)).evaluate(1.0).tolist()
        [0.5, 0.0]
        """
        from .knots import reparameterize

        k = reparameterize(np.asarray(self.knots), self.degree, new_domain)
        return Curve._make(self.degree, k, self.control_points, self.weights)


register_pytree(Curve)
