"""``Curve``: B-spline, NURBS and GNURBS curves in any dimension.

One immutable value type covers the three kinds, distinguished by the shape
of ``weights``: ``None`` (B-spline), ``(n_ctrl,)`` (NURBS) or
``(n_ctrl, dim)`` (GNURBS, one weight per coordinate, Taheri et al. eq. 5-7).
Evaluation runs through homogeneous coordinates with one kernel for all
three. A ``Curve`` is a JAX pytree (``degree`` static; ``knots``,
``control_points`` and ``weights`` leaves), so ``jax.grad`` of a function of a
curve returns a curve-shaped gradient, knots included.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _config
from .._errors import ParameterError
from .._guards import (
    MAX_DERIVATIVE_ORDER,
    MAX_ELEVATION,
    MAX_GRID_POINTS,
    bounded_int,
    finite_scalar,
    real_array,
)
from .._guards import finite_points as _moved
from .._guards import real_vector as _vector
from ..algorithms import insertion as _insertion
from ..algorithms import periodic as _periodic
from . import kernels as _kernels
from .basis import check_parameters
from .evaluation import curve_hders as _curve_hders
from .geometry import aux_seams as _aux_seams
from .geometry import homogeneous_of as _homogeneous_of
from .geometry import keep_seams as _keep_seams
from .geometry import owned as _owned
from .geometry import seams_of as _seams_of
from .homogeneous import from_homogeneous, rational_derivatives, to_homogeneous
from .kernels.scaled import unit, unscale
from .knots import validate_degree, validate_knots, wrap_parameters
from .validation import as_control_points, as_weights, frozen, is_traced

__all__ = ["Curve", "TOOLKIT_METHODS", "toolkit_method"]

#: Implementations of the methods ``Curve.project``, ``Curve.derivative``,
#: ``Curve.parameter_at_length``, ``Surface.project`` and ``Surface.derivative``:
#: :mod:`gnurbs.toolkit` (a higher layer, which the core may not import) registers
#: them when it is imported, as ``import gnurbs`` does.
TOOLKIT_METHODS: dict[str, Any] = {}


def toolkit_method(name: str) -> Any:
    """The registered implementation of ``name`` (e.g. ``"Curve.project"``).

    >>> toolkit_method("Curve.project").__name__
    'project_curve'
    """
    fn = TOOLKIT_METHODS.get(name)
    if fn is None:
        from .._errors import OperationError

        raise OperationError(f"{name} is implemented by gnurbs.toolkit: import gnurbs.toolkit")
    return fn


class Curve:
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

    __slots__ = ("degree", "knots", "control_points", "weights", "_h", "_seam")

    degree: int
    knots: Any
    control_points: Any
    weights: Any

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
        _set(self, p, k, cp, w)

    # -- construction without validation (internal, and pytree unflattening) --
    @classmethod
    def _make(
        cls, degree: int, knots: Any, control_points: Any, weights: Any, *, seams: Any = None
    ) -> Curve:
        obj = object.__new__(cls)
        _set(obj, degree, knots, control_points, weights)
        if seams is not None:  # known periodicity (e.g. tied variables of traced geometry)
            object.__setattr__(obj, "_seam", tuple(seams))
        return obj

    @classmethod
    def _from_homogeneous(cls, degree: int, knots: Any, h: Any, dim: int, k: int) -> Curve:
        xp = jnp if is_traced(h, knots) else np
        cp, w = from_homogeneous(h, dim, k, xp)
        if xp is np:
            knots = _owned(knots)
            cp = _owned(cp) if k else frozen(np.array(cp, dtype=np.float64))
            w = None if w is None else _owned(w)
        return cls._make(degree, knots, cp, w)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(
            f"Curve is immutable: cannot set {name!r}; operations return new curves"
        )

    def __repr__(self) -> str:
        kind = {0: "B-spline", 1: "NURBS"}.get(self.n_weight_columns, "GNURBS")
        return (
            f"Curve({kind}, degree={self.degree}, n_ctrl={self.n_ctrl}, dim={self.dim}, "
            f"domain={self.domain})"
        )

    # -- basic properties --
    @property
    def n_ctrl(self) -> int:
        """Number of control points."""
        return int(self.control_points.shape[0])

    @property
    def dim(self) -> int:
        """Dimension of the space the curve lives in."""
        return int(self.control_points.shape[-1])

    @property
    def n_weight_columns(self) -> int:
        """0 (B-spline), 1 (NURBS) or ``dim`` (GNURBS)."""
        if self.weights is None:
            return 0
        return 1 if self.weights.ndim == 1 else self.dim

    @property
    def is_rational(self) -> bool:
        """True for NURBS and GNURBS curves."""
        return self.weights is not None

    @property
    def is_gnurbs(self) -> bool:
        """True when the weights carry one column per coordinate."""
        return self.weights is not None and self.weights.ndim == 2

    @property
    def domain(self) -> tuple[float, float]:
        """Parameter domain ``(knots[degree], knots[n_ctrl])``."""
        return float(self.knots[self.degree]), float(self.knots[self.n_ctrl])

    @property
    def homogeneous(self) -> Any:
        """Homogeneous coefficients ``[w * P, w]``, shape ``(n_ctrl, dim + k)`` (read-only)."""
        return _homogeneous_of(self)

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
        return _seams_of(self, (self.degree,), (self.knots,))[0] is not None

    @property
    def seam_continuity(self) -> int | None:
        """``r`` of a periodic curve (``C^r`` across the seam ``domain[0]``), else None."""
        s = _seams_of(self, (self.degree,), (self.knots,))[0]
        return None if s is None else s.continuity

    def _host_seam(self) -> Any:
        return _seams_of(self, (self.degree,), (self.knots,))[0]

    @property
    def is_closed(self) -> bool:
        """True when the two end points coincide (to 1e-12 of the control net size)."""
        a, b = self.domain
        ends = self.evaluate(np.array([a, b]))
        scale = max(float(np.abs(np.asarray(self.control_points)).max()), 1.0)
        return bool(np.linalg.norm(ends[1] - ends[0]) <= 1e-12 * scale)

    # -- evaluation --
    def _params(self, u: Any) -> tuple[Any, Any]:
        periodic = self._host_seam() is not None
        if is_traced(u, self.knots, self.control_points, self.weights):
            _config.require_x64()
            x = jnp.asarray(u, dtype=jnp.float64)
            if periodic:
                k = jnp.asarray(self.knots)
                x = wrap_parameters(x, (k[self.degree], k[self.n_ctrl]), xp=jnp)
            return x, jnp
        if periodic:
            u = wrap_parameters(u, self.domain)
        return check_parameters(u, self.domain), np

    def derivatives(self, u: ArrayLike, n_derivs: int) -> Any:
        """Point and derivatives up to ``n_derivs`` (Piegl & Tiller A3.2, A4.2).

        Parameters
        ----------
        u : array_like, shape (m,)
        n_derivs : int
            At most ``MAX_DERIVATIVE_ORDER`` (64, docs/limits.md); above the
            degree of a B-spline the rows are zeros, computed without more work.

        Returns
        -------
        ndarray, shape (n_derivs + 1, m, dim)
            ``[k]`` is the ``k``-th derivative with respect to ``u``.
        """
        if isinstance(n_derivs, bool) or not isinstance(n_derivs, int | np.integer) or n_derivs < 0:
            raise ParameterError(f"n_derivs must be a non-negative integer: got {n_derivs!r}")
        n_derivs = bounded_int(
            n_derivs, "n_derivs", high=MAX_DERIVATIVE_ORDER, limit_name="MAX_DERIVATIVE_ORDER"
        )
        if n_derivs > self.degree and not self.is_rational:
            # a polynomial's derivatives above its degree vanish: no larger graph or table
            low = self.derivatives(u, self.degree)
            xp = jnp if is_traced(low) else np
            pad = xp.zeros((n_derivs - self.degree, *low.shape[1:]), dtype=low.dtype)
            return xp.concatenate([low, pad], axis=0)
        x, xp = self._params(u)
        scalar = x.ndim == 0
        x = xp.atleast_1d(x)
        h = (
            self.homogeneous
            if xp is np
            else to_homogeneous(
                jnp.asarray(self.control_points),
                None if self.weights is None else jnp.asarray(self.weights),
                jnp,
            )
        )
        knots = self.knots if xp is np else jnp.asarray(self.knots)
        if xp is np:
            out = _kernels.curve_derivatives(
                knots, self.degree, h, x, int(n_derivs), self.dim, self.n_weight_columns
            )
        else:
            hd = _curve_hders(knots, self.degree, h, x, int(n_derivs), xp)
            out = rational_derivatives(hd, self.dim, self.n_weight_columns, xp)
            # Traced policy outside the domain (docs/limits.md): NaN, as scipy's
            # extrapolate=False, never the extended end polynomials.
            outside = (x < knots[self.degree]) | (x > knots[self.n_ctrl]) | ~jnp.isfinite(x)
            out = jnp.where(outside[None, :, None], jnp.nan, out)
        return out[:, 0] if scalar else out

    def evaluate(self, u: ArrayLike) -> Any:
        """Points on the curve.

        Parameters
        ----------
        u : array_like, shape (m,)
            Parameters in the closed domain; any real values for a periodic
            curve (taken modulo the period). Outside the domain the host path
            raises :class:`~gnurbs.ParameterError`; traced (``jit``, ``grad``)
            the points there are NaN (no silent extrapolation).

        Returns
        -------
        ndarray, shape (m, dim)
        """
        return self.derivatives(u, 0)[0]

    __call__ = evaluate

    # -- differential geometry --
    def _geometry_derivatives(self, u: ArrayLike, n: int) -> tuple[Any, Any, int]:
        """Derivatives for curvature and frames: host exactly rescaled (kernels.scaled), ``e_h``.

        On the host the curve is ``2**e_h`` times the rescaled curve whose
        derivatives (in a rescaled parameter) are returned; curvatures are
        ``kappa(d) * 2**-e_h``, directions are those of ``d``. Traced: the
        plain derivatives and ``e_h = 0``.
        """
        if is_traced(u, self.knots, self.control_points, self.weights):
            return self.derivatives(u, n), jnp, 0
        x, _ = self._params(u)
        d, e_h = _kernels.curve_derivatives_normalized(
            self.knots, self.degree, self.homogeneous, x, n, self.dim, self.n_weight_columns
        )
        return d, np, e_h

    def _defined(self, u: ArrayLike, zero: Any, xp: Any, what: str, why: str) -> None:
        """Host: ``ParameterError`` where ``zero`` (e.g. the speed) leaves ``what`` undefined."""
        if xp is np and np.any(zero):
            i = int(np.flatnonzero(np.reshape(zero, -1))[0])
            raise ParameterError(
                f"{what} is undefined where the curve's {why} vanishes: at u[{i}]="
                f"{float(np.reshape(np.asarray(u, dtype=np.float64), -1)[i])}"
            )

    def tangent(self, u: ArrayLike) -> Any:
        """Unit tangent, shape ``(m, dim)``."""
        d, xp, _ = self._geometry_derivatives(u, 1)
        t, speed = unit(d[1], xp)
        self._defined(u, speed == 0, xp, "the tangent", "speed")
        return t

    def curvature(self, u: ArrayLike) -> Any:
        """Curvature ``|C' x C''| / |C'|^3`` in any dimension, shape ``(m,)``.

        Computed as ``|C''_perp| / |C'|^2`` with ``C''_perp`` the part of ``C''``
        normal to ``C'``, from exactly rescaled derivatives on the host (huge or
        tiny coordinates and parameters neither overflow nor underflow).

        Raises
        ------
        ParameterError
            Where the speed ``|C'|`` vanishes (host).
        OperationError
            Where ``C''`` is outside the float64 range even rescaled (host).
        """
        d, xp, e_h = self._geometry_derivatives(u, 2)
        t, speed = unit(d[1], xp)
        self._defined(u, speed == 0, xp, "curvature", "speed")
        s = xp.where(speed > 0, speed, 1.0)[..., None]
        with np.errstate(over="ignore", invalid="ignore"):  # unscale() reports an overflow
            a2 = d[2] / s
            perp = unit(a2 - xp.sum(a2 * t, axis=-1, keepdims=True) * t, xp)[1]
            kappa = perp / s[..., 0]
        return unscale(kappa, -e_h, "curvature") if xp is np else kappa

    def normal(self, u: ArrayLike) -> Any:
        """Unit principal normal (Frenet frame), shape ``(m, dim)``, ``dim >= 2``."""
        return self._frame(u)[1]

    def _frame(self, u: ArrayLike) -> tuple[Any, Any, Any]:
        """Host-checked ``(T, N, xp)``: errors where the speed or the curvature vanishes."""
        d, xp, _ = self._geometry_derivatives(u, 2)
        t, speed = unit(d[1], xp)
        self._defined(u, speed == 0, xp, "the Frenet frame", "speed")
        a2 = xp.where(speed[..., None] > 0, d[2], 0.0)
        n, bend = unit(a2 - xp.sum(a2 * t, axis=-1, keepdims=True) * t, xp)
        self._defined(u, bend == 0, xp, "the principal normal", "curvature")
        return t, n, xp

    def binormal(self, u: ArrayLike) -> Any:
        """Unit binormal ``T x N`` of a 3-D curve, shape ``(m, 3)``."""
        from .._errors import OperationError

        if self.dim != 3:
            raise OperationError(f"binormal needs a 3-D curve: dim={self.dim}")
        t, n, xp = self._frame(u)
        return xp.cross(t, n)

    def torsion(self, u: ArrayLike) -> Any:
        """Torsion ``(C' x C'') . C''' / |C' x C''|^2`` of a 3-D curve, shape ``(m,)``.

        From exactly rescaled derivatives on the host, as :meth:`curvature`:
        with ``t = C'/|C'|``, ``b = C''/|C'|``, ``c = C'''/|C'|`` it is
        ``(t x b) . c / |t x b|^2 / |C'|`` (no product of large values).
        """
        from .._errors import OperationError

        if self.dim != 3:
            raise OperationError(f"torsion needs a 3-D curve: dim={self.dim}")
        d, xp, e_h = self._geometry_derivatives(u, 3)
        t, speed = unit(d[1], xp)
        self._defined(u, speed == 0, xp, "torsion", "speed")
        s = xp.where(speed > 0, speed, 1.0)[..., None]
        with np.errstate(over="ignore", invalid="ignore"):  # unscale() reports an overflow
            cr = xp.cross(t, d[2] / s)
            zero = np.all(cr == 0, axis=-1) if xp is np else False
            self._defined(u, zero, xp, "torsion", "curvature")
            tau = xp.sum(cr * (d[3] / s), axis=-1) / xp.sum(cr * cr, axis=-1) / s[..., 0]
        return unscale(tau, -e_h, "torsion") if xp is np else tau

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
        a = d0 if a is None else float(a)
        b = d1 if b is None else float(b)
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
        for level in range(13):
            cuts = np.linspace(0.0, 1.0, 2**level + 1)
            lo = (brk[:-1, None] + np.diff(brk)[:, None] * cuts[None, :-1]).reshape(-1)
            hi = (brk[:-1, None] + np.diff(brk)[:, None] * cuts[None, 1:]).reshape(-1)
            half = 0.5 * (hi - lo)
            t = (0.5 * (hi + lo))[:, None] + half[:, None] * x[None, :]
            d = self.derivatives(t.reshape(-1), 1)[1]
            speed = np.linalg.norm(d, axis=-1).reshape(t.shape)
            value = float(np.sum(half[:, None] * wq[None, :] * speed))
            if abs(value - prev) <= rtol * abs(value):
                break
            prev = value
        return value

    # -- toolkit methods (implemented in gnurbs.toolkit, see TOOLKIT_METHODS) --
    def project(self, points: ArrayLike) -> tuple[Any, Any, Any]:
        """Closest points on the curve (global, vectorized; :func:`gnurbs.toolkit.project_curve`).

        Returns ``(u, closest, distance)`` of shapes ``(m,)``, ``(m, dim)``, ``(m,)``.

        >>> import gnurbs
        >>> gnurbs.line([0, 0], [2, 0]).project([[1.0, 1.0]])[0].tolist()
        [0.5]
        """
        return toolkit_method("Curve.project")(self, points)

    def derivative(self, order: int = 1) -> Curve:
        """The ``order``-th derivative as an exact curve (:func:`gnurbs.toolkit.derivative_curve`).

        >>> import gnurbs
        >>> gnurbs.line([0, 0], [2, 0]).derivative().evaluate([0.5]).tolist()
        [[2.0, 0.0]]
        """
        return toolkit_method("Curve.derivative")(self, order)

    def parameter_at_length(self, s: ArrayLike) -> Any:
        """Parameters at arc lengths ``s`` from the domain start (vectorized).

        :func:`gnurbs.toolkit.parameter_at_length`.

        >>> import gnurbs
        >>> import numpy as np
        >>> np.round(gnurbs.line([0, 0], [2, 0]).parameter_at_length([1.0]), 12).tolist()
        [0.5]
        """
        return toolkit_method("Curve.parameter_at_length")(self, s)

    # -- exact algorithms (array kernels in gnurbs.algorithms) --
    def _apply(self, fn: Any) -> Curve:
        """Apply ``fn(degree, knots, h) -> (degree, knots, h)`` to the homogeneous form."""
        p, k, h = fn(self.degree, np.asarray(self.knots), np.asarray(self.homogeneous))
        return Curve._from_homogeneous(p, k, h, self.dim, self.n_weight_columns)

    def insert_knot(self, u: float, times: int = 1) -> Curve:
        """Insert ``u`` ``times`` times (Piegl & Tiller A5.1); the geometry is unchanged."""
        from ..algorithms import insertion

        u = finite_scalar(u, "u")
        times = bounded_int(times, "times", low=1, high=self.degree + 1)
        s = self._host_seam()
        if s is not None:  # the cyclic copies too
            return self._apply(lambda p, k, h: (p, *_periodic.insert_knot(p, k, h, u, times, s)))
        return self._apply(lambda p, k, h: (p, *insertion.insert_knot(p, k, h, u, times)))

    def refine(self, new_knots: ArrayLike) -> Curve:
        """Insert many knots at once (Piegl & Tiller A5.4); periodic: with their cyclic copies."""
        size = real_array(new_knots, "new_knots", finite=False).size  # real numbers only
        if size > MAX_GRID_POINTS:
            raise ParameterError(
                f"new_knots: {size} knots exceed MAX_GRID_POINTS={MAX_GRID_POINTS} (docs/limits.md)"
            )
        s = self._host_seam()
        if s is not None:
            return self._apply(lambda p, k, h: (p, *_periodic.refine(p, k, h, new_knots, s)))
        w = self.weights
        k = 0 if w is None else (1 if w.ndim == 1 else self.dim)
        # one compiled call for host data and valid knots; the result needs no re-validation
        res = _insertion.refine_cartesian(
            self.degree, self.knots, self.homogeneous, new_knots, dim=self.dim, n_weight_columns=k
        )
        if res is not None:
            return Curve._make(self.degree, *res)
        return self._apply(lambda p, k, h: (p, *_insertion.refine(p, k, h, new_knots)))

    def remove_knot(self, u: float, times: int = 1, tol: float = 1e-9) -> tuple[Curve, int]:
        """Remove ``u`` up to ``times`` times within ``tol`` (Piegl & Tiller A5.8).

        Returns
        -------
        curve : Curve
        n_removed : int
            How many times the knot was actually removed.
        """
        from ..algorithms import removal

        u = finite_scalar(u, "u")
        # "up to times": a knot has multiplicity <= degree + 1, so more is the same request
        times = min(bounded_int(times, "times", low=1), self.degree + 1)
        tol = finite_scalar(tol, "tol", low=0.0)
        out: list[int] = []
        s = self._host_seam()

        def fn(p: int, k: Any, h: Any) -> Any:
            opts = {"tol": tol, "dim": self.dim, "n_weight_columns": self.n_weight_columns}
            if s is not None:  # the copies too; the seam keeps one copy
                k2, h2, n = _periodic.remove_knot(p, k, h, u, times, s, **opts)
            else:
                k2, h2, n = removal.remove_knot(p, k, h, u, times, **opts)
            out.append(n)
            return p, k2, h2

        c = self._apply(fn)
        return c, out[0]

    def elevate_degree(self, times: int = 1, *, multiplier: Curve | None = None) -> Curve:
        """Raise the degree by ``times`` without changing the geometry.

        Parameters
        ----------
        times : int
            Degree increase ``q >= 0``.
        multiplier : Curve, optional
            The generalized order elevation of Taheri et al. (Sec. 3, eq. 27-34):
            a scalar (dim 1, non-rational) curve ``f = sum B_{i,q} w^z_i`` of degree
            ``times`` on the same domain, with positive coefficients. Numerator and
            denominator are multiplied by ``f`` (Lemma 1 / Lemma 2), so the curve and
            its parameterization are unchanged while the new weights depend on
            ``w^z``. ``f = 1`` gives the classic elevation. A B-spline becomes a NURBS.
            A periodic curve stays periodic with a periodic ``f`` (``C^min(r, r_f)`` at
            the seam); with an open ``f`` the weights are not periodic, nor the result.
        """
        from ..algorithms import degree as _degree

        times = bounded_int(times, "times", high=MAX_ELEVATION, limit_name="MAX_ELEVATION")
        s = self._host_seam()
        if multiplier is None and s is not None:
            return self._apply(lambda p, k, h: _periodic.elevate_degree(p, k, h, times, s))
        if multiplier is None:
            return self._apply(lambda p, k, h: _degree.elevate_degree(p, k, h, times))
        from ..algorithms.generalized import elevate_with_multiplier

        f_knots, f_coefs = check_multiplier(multiplier, times, self.domain)
        h = np.asarray(self.homogeneous)
        k = self.n_weight_columns
        if k == 0:
            h = np.concatenate([h, np.ones((h.shape[0], 1))], axis=1)
            k = 1
        s_f = multiplier._host_seam()
        if s is not None and s_f is not None:  # periodic times periodic: periodic
            p, kn, h2 = _periodic.elevate_with_multiplier(
                self.degree, np.asarray(self.knots), h, int(times), f_knots, f_coefs, s, s_f
            )
            return Curve._from_homogeneous(p, kn, h2, self.dim, k)
        p, kn, h2 = elevate_with_multiplier(
            self.degree, np.asarray(self.knots), h, int(times), f_knots, f_coefs
        )
        return Curve._from_homogeneous(p, kn, h2, self.dim, k)

    def to_nurbs(self) -> Curve:
        """The exact equivalent classic NURBS of a GNURBS (Taheri et al., Theorem of Sec. 2.1).

        The degree becomes ``k * degree`` with ``k`` the number of distinct weight
        columns (``2p`` in 2-D or for partial decoupling in 3-D, ``3p`` for full
        decoupling in 3-D). B-splines and NURBS are returned unchanged.
        """
        if not self.is_gnurbs:
            return self
        from ..algorithms.convert import gnurbs_to_nurbs

        s = self._host_seam()
        if s is not None:  # built on the extended spline, the periodic window cut out
            (p,), (kn,), h = _periodic.gnurbs_to_nurbs(
                (self.degree,),
                (np.asarray(self.knots),),
                np.asarray(self.homogeneous),
                (s,),
                dim=self.dim,
            )
            return Curve._from_homogeneous(p, kn, h, self.dim, 1)
        (p,), (kn,), cp, w = gnurbs_to_nurbs(
            (self.degree,),
            (np.asarray(self.knots),),
            np.asarray(self.control_points),
            np.asarray(self.weights),
        )
        return Curve._make(p, frozen(np.array(kn)), frozen(np.array(cp)), frozen(np.array(w)))

    def add_coordinate(self, values: ArrayLike) -> Curve:
        """Append a coordinate carried by the same rational basis (isoparametric, eq. 33).

        Parameters
        ----------
        values : array_like, shape (n_ctrl,)
            The new coordinate of each control point (e.g. a height ``Z_i``).
        """
        from .._errors import OperationError, ShapeError

        z = np.asarray(values, dtype=np.float64)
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
        """Bezier segments, one per non-empty knot span (Piegl & Tiller A5.6)."""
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
        """
        from ..algorithms import bezier

        return bezier.extraction_operators(self.degree, np.asarray(self.knots))

    def split(self, u: float | ArrayLike) -> tuple[Curve, ...]:
        """Split at parameters ``u`` into open curves (exact).

        An open curve is cut at one or more interior parameters into
        ``len(u) + 1`` pieces. A periodic curve is *opened*: one parameter gives
        one open, clamped curve covering a full period ``[u, u + T]`` from there
        (as splipy's ``split``), ``k`` parameters the ``k`` pieces between them
        (taken modulo the period, the last piece ending at the first plus ``T``).

        Returns
        -------
        tuple of Curve
        """
        from ..algorithms import split

        p, d, kw = self.degree, self.dim, self.n_weight_columns
        s = self._host_seam()
        k, h = np.asarray(self.knots), np.asarray(self.homogeneous)
        if s is not None:
            pieces = _periodic.split_periodic(p, k, h, u, s)
        else:
            pieces = []
            for t in np.unique(real_array(u, "u", ndim=(0, 1)).reshape(-1)).tolist():
                left, (k, h) = split.split(p, k, h, t)
                pieces.append(left)
            pieces.append((k, h))
        return tuple(Curve._from_homogeneous(p, kk, hh, d, kw) for kk, hh in pieces)

    def reverse(self) -> Curve:
        """The same curve traversed backwards on the same domain."""
        from ..algorithms import split

        return self._apply(lambda p, k, h: (p, *split.reverse(p, k, h)))

    def reparameterize(self, new_domain: tuple[float, float]) -> Curve:
        """The same curve on a new parameter domain (affine reparameterization)."""
        from .knots import reparameterize

        k = reparameterize(np.asarray(self.knots), self.degree, new_domain)
        return Curve._make(self.degree, k, self.control_points, self.weights)

    # -- transformations (honest about GNURBS) --
    def translate(self, offset: ArrayLike) -> Curve:
        """Translate by ``offset`` (exact for NURBS and GNURBS)."""
        o = _vector(offset, "offset", self.dim)
        with np.errstate(all="ignore"):  # overflow is reported below
            raw = np.asarray(self.control_points) + o
        cp = _moved(raw, "translate")
        return Curve._make(self.degree, self.knots, cp, self.weights)

    def scale(self, factors: ArrayLike) -> Curve:
        """Axis-aligned scaling about the origin (exact for NURBS and GNURBS)."""
        f = _vector(factors, "factors", self.dim, broadcast=True)
        with np.errstate(all="ignore"):  # overflow is reported below
            raw = np.asarray(self.control_points) * f
        cp = _moved(raw, "scale")
        return Curve._make(self.degree, self.knots, cp, self.weights)

    def transform(self, matrix: ArrayLike, offset: ArrayLike | None = None) -> Curve:
        """Apply the affine map ``x -> matrix @ x + offset``.

        B-splines and NURBS are affinely invariant, so the map acts on the
        control points. A GNURBS is not (Taheri et al. Sec. 2.1, property 1):
        an axis-aligned (diagonal) map still acts on the control points; any
        other map is applied to the exact equivalent NURBS (``to_nurbs``).
        """
        from .._errors import OperationError, ShapeError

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
        return Curve._make(self.degree, self.knots, cp, self.weights)

    # -- comparisons --
    def allclose(self, other: Curve, *, atol: float = 1e-12) -> bool:
        """True when degree, knots, control points and weights agree within ``atol``."""
        if self.degree != other.degree or self.n_weight_columns != other.n_weight_columns:
            return False
        if np.shape(self.knots) != np.shape(other.knots):
            return False
        if np.shape(self.control_points) != np.shape(other.control_points):
            return False
        ok = np.allclose(self.knots, other.knots, rtol=0, atol=atol) and np.allclose(
            self.control_points, other.control_points, rtol=0, atol=atol
        )
        if self.weights is not None:
            if np.shape(self.weights) != np.shape(other.weights):
                return False
            ok = ok and np.allclose(self.weights, other.weights, rtol=0, atol=atol)
        return bool(ok)


def check_multiplier(
    multiplier: Any, times: int, dom: tuple[float, float]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Validate the multiplier of generalized order elevation; return its knots and coefficients."""
    from .._errors import OperationError, WeightError

    if not isinstance(multiplier, Curve):
        raise OperationError(f"multiplier must be a gnurbs.Curve: got {type(multiplier).__name__}")
    if multiplier.dim != 1 or multiplier.is_rational:
        raise OperationError(
            f"multiplier must be a scalar non-rational curve (dim 1, weights None): got "
            f"dim={multiplier.dim}, rational={multiplier.is_rational}"
        )
    if multiplier.degree != times:
        raise OperationError(
            f"multiplier degree must equal times: multiplier.degree={multiplier.degree} != "
            f"times={times}"
        )
    if multiplier.domain != dom:
        raise OperationError(
            f"multiplier must live on the curve's domain {dom}: got {multiplier.domain}"
        )
    coefs = np.asarray(multiplier.control_points, dtype=np.float64)[:, 0]
    if not np.all(coefs > 0):
        i = int(np.flatnonzero(~(coefs > 0))[0])
        raise WeightError(
            f"multiplier coefficients (w^z) must be positive: multiplier.control_points[{i}]="
            f"{coefs[i]}"
        )
    return np.asarray(multiplier.knots, dtype=np.float64), coefs


def _set(obj: Curve, degree: int, knots: Any, cp: Any, w: Any) -> None:
    object.__setattr__(obj, "_h", None)
    object.__setattr__(obj, "_seam", None)
    object.__setattr__(obj, "degree", degree)
    object.__setattr__(obj, "knots", knots)
    object.__setattr__(obj, "control_points", cp)
    object.__setattr__(obj, "weights", w)


def _flatten(c: Curve) -> tuple[Any, Any]:
    keys = jax.tree_util.GetAttrKey
    children = (
        (keys("knots"), c.knots),
        (keys("control_points"), c.control_points),
        (keys("weights"), c.weights),
    )
    return children, (c.degree, _aux_seams(c, (c.degree,), (c.knots,)))


def _unflatten(aux: Any, children: Any) -> Curve:
    knots, cp, w = children
    c = Curve._make(aux[0], knots, cp, w)
    _keep_seams(c, aux[1], children)
    return c


jax.tree_util.register_pytree_with_keys(Curve, _flatten, _unflatten)
