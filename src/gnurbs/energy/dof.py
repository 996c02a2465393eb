"""Linear reduction of free variables and constraint functions (Xie & Qin, Sec. 3.4, 4.1).

The free variables of a geometry are a :class:`~gnurbs.energy.freedom.Freedom`
(the one model of free variables, shared with the optimizer): which control
point coordinates, weights and knots move, packed into one vector ``x`` (the
paper's ``p`` of eq. 4). ``Freedom.pack`` and ``Freedom.unpack`` are
differentiable, so ``jax.grad(lambda x: f(fr.unpack(x)))`` is the gradient over
exactly the free variables. :class:`Dof` is its deprecated keyword form.

Linear equality constraints ``A y = b`` on the full raw vector ``y`` of a
geometry (its control points, weights and knots, flattened in that order) are
imposed by reduction (Xie & Qin Sec. 3.4, "dimensional reduction of DOFs"):
``x = x0 + N z`` with ``N`` an orthonormal basis of the null space
(:class:`Reduction`). :func:`cyclic_constraints` gives the relations of a
periodic (cyclic) knot vector ``t_{i+L} - t_i = T`` and wrapped control points.
General equality constraints (a point at a target, a normal, an area value)
are :class:`Constraint` functions with exact Jacobians from JAX.

Examples
--------
>>> import numpy as np
>>> import gnurbs
>>> c = gnurbs.Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 1], [2, 1], [3, 0]])
>>> fr = Freedom(c, {"control_points": True, "knots": "all"}, cyclic=False)
>>> a = np.zeros((1, fr.n_full))
>>> a[0, fr.position("knots", 3)] = 1.0  # keep the interior knot at 0.5
>>> red = Reduction(fr, a, [0.5])
>>> red.n_reduced  # 8 coordinates and 7 knots, one relation
14
>>> float(red.unpack(np.zeros(red.n_reduced)).knots[3])
0.5
"""

from __future__ import annotations

import functools
import warnings
from collections.abc import Callable
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from numpy.typing import NDArray

from .._errors import ParameterError, ShapeError
from .._guards import (
    MAX_QUADRATURE_POINTS,
    bounded_int,
    finite_scalar,
    real_array,
    require_x64,
)
from ..core.curve import Curve
from ..core.surface import Surface
from ..core.validation import is_traced
from .compiled import compile_options
from .freedom import Freedom, VectorMap

__all__ = [
    "Freedom",
    "Dof",
    "Reduction",
    "cyclic_constraints",
    "Constraint",
    "point_constraint",
    "normal_constraint",
    "area_constraint",
]


def _is_curve(geometry: Any) -> bool:
    return isinstance(geometry, Curve)


class Dof(Freedom):
    """Deprecated keyword form of :class:`~gnurbs.energy.freedom.Freedom`.

    ``Dof(g, control_points=c, weights=w, knots=k)`` is
    ``Freedom(g, {"control_points": c, "weights": w, "knots": k}, cyclic=False)``
    (weights ignored for a B-spline); it will be removed in the next release.

    Parameters
    ----------
    reference : Curve or Surface
        Supplies the shapes and the values of the fixed entries.
    control_points, weights : bool, mask or indices
        As in :class:`~gnurbs.energy.freedom.Freedom`.
    knots : "interior", "all", None, mask or indices; for a surface a pair for (U, V)

    Examples
    --------
    >>> import warnings
    >>> import gnurbs
    >>> c = gnurbs.Curve(1, [0, 0, 1, 1], [[0, 0], [1, 0]])
    >>> with warnings.catch_warnings(record=True):
    ...     warnings.simplefilter("always")
    ...     Dof(c, knots=None).n_free
    4
    """

    def __init__(
        self,
        reference: Curve | Surface,
        *,
        control_points: Any = True,
        weights: Any = True,
        knots: Any = "interior",
    ) -> None:
        warnings.warn(
            "gnurbs.energy.Dof is deprecated and will be removed in the next release; use "
            "gnurbs.energy.Freedom(geometry, {'control_points': ..., 'weights': ..., "
            "'knots': ...}, cyclic=False)",
            DeprecationWarning,
            stacklevel=2,
        )
        free = {
            "control_points": control_points,
            "weights": False if reference.weights is None else weights,
            "knots": knots,
        }
        super().__init__(reference, free, cyclic=False)
        self.reference = reference


class Reduction(VectorMap):
    """Linear equality constraints by reduction: ``x = x0 + N z`` (Xie & Qin Sec. 3.4).

    :meth:`objective` (``z -> functional(unpack(z))``) comes from
    :class:`~gnurbs.energy.freedom.VectorMap`.

    Parameters
    ----------
    dof : Freedom
    a : array_like, shape (n_rows, n_full)
        Constraint rows on the full raw vector ``y`` (see :meth:`Dof.position`).
    b : array_like, shape (n_rows,)
    tol : float
        Relative singular-value cutoff for the rank.
    """

    def __init__(self, dof: Freedom, a: Any, b: Any, *, tol: float = 1e-12) -> None:
        a = np.atleast_2d(np.asarray(a, dtype=np.float64))
        b = np.asarray(b, dtype=np.float64).reshape(-1)
        if a.shape != (b.size, dof.n_full):
            raise ShapeError(f"a must have shape ({b.size}, {dof.n_full}): got {a.shape}")
        ax = a @ dof.selection()
        rhs = b - a @ dof.fixed_vector()
        x0, *_ = np.linalg.lstsq(ax, rhs, rcond=None)
        if np.linalg.norm(ax @ x0 - rhs) > 1e-9 * max(1.0, np.linalg.norm(rhs)):
            raise ParameterError("the linear constraints cannot be met by the free variables")
        _, sv, vt = np.linalg.svd(ax) if ax.size else (None, np.zeros(0), np.eye(dof.n_free))
        rank = int(np.sum(sv > tol * (sv[0] if sv.size else 1.0)))
        self.dof = dof
        self.x0 = x0
        self.basis = vt[rank:].T  # (n_free, n_reduced), orthonormal columns

    @property
    def n_reduced(self) -> int:
        """Length of the reduced vector ``z``."""
        return int(self.basis.shape[1])

    def pack(self, geometry: Curve | Surface) -> jax.Array:
        """``z = N^T (x - x0)`` (exact when the geometry meets the constraints).

        Parameters
        ----------
        geometry : Curve or Surface

        Returns
        -------
        jax.Array, shape (n_reduced,)
        """
        return jnp.asarray(self.basis.T) @ (self.dof.pack(geometry) - self.x0)

    def unpack(self, z: Any) -> Curve | Surface:
        """The geometry for the reduced vector ``z``; it meets the constraints exactly.

        Parameters
        ----------
        z : array_like, shape (n_reduced,)

        Returns
        -------
        Curve or Surface
        """
        return self.dof.unpack(jnp.asarray(self.x0) + jnp.asarray(self.basis) @ z)


def cyclic_constraints(
    dof: Freedom, *, direction: int = 0, wrap_control_points: bool = True
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Rows ``(a, b)`` of a periodic geometry's linear relations.

    For degree ``p`` with ``n_ctrl`` control points the period has
    ``L = n_ctrl - p`` spans; the cyclic knot vector satisfies
    ``t_{i+L} - t_i = t_{p+L} - t_p`` for every ``i`` (so intervals repeat,
    ``u_i = u_{i+L}``), and with ``wrap_control_points`` the last ``p`` control
    points (and weights) equal the first ``p``. For a surface ``direction``
    picks U (0) or V (1) and rows wrap along that direction.

    Parameters
    ----------
    dof : Freedom
        Free variables with the knots of ``direction`` free (``"all"``) and
        ``cyclic=False`` (the ties are then these rows).
    direction : int
        ``0`` (U) or ``1`` (V).
    wrap_control_points : bool
        Also tie the wrapped control rows and weights.

    Returns
    -------
    a : ndarray, shape (n_rows, n_full)
    b : ndarray, shape (n_rows,)
        Zeros: the relations are ``a @ y = 0``.
    """
    ref = dof.geometry
    p = dof.degrees[direction]
    n_ctrl = int(np.shape(ref.control_points)[direction])
    per = n_ctrl - p
    rows: list[NDArray[np.float64]] = []
    n_knots = n_ctrl + p + 1

    def row(pairs: list[tuple[int, float]]) -> None:
        r = np.zeros(dof.n_full)
        for pos, c in pairs:
            r[pos] += c
        rows.append(r)

    kp = lambda i: dof.position("knots", i, direction=direction)  # noqa: E731
    for i in range(n_knots - per):
        if i != p:
            row([(kp(i + per), 1.0), (kp(i), -1.0), (kp(p + per), -1.0), (kp(p), 1.0)])
    if wrap_control_points:
        cp_shape = np.shape(ref.control_points)
        leaves = [("control_points", cp_shape)]
        if ref.weights is not None:
            leaves.append(("weights", np.shape(ref.weights)))
        for name, shape in leaves:
            for idx in np.ndindex(*shape):
                if idx[direction] < p:
                    other = list(idx)
                    other[direction] += per
                    row([(dof.position(name, idx), 1.0), (dof.position(name, tuple(other)), -1.0)])
    a = np.array(rows) if rows else np.zeros((0, dof.n_full))
    return a, np.zeros(a.shape[0])


_HOST: dict[Any, Callable[[Any, Any], jax.Array]] = {}


def _host_evaluator(key: Any, fn: Callable[..., Any]) -> Callable[[Any, Any], jax.Array]:
    """``atleast_1d(fn(geometry, params))`` as one compiled program, shared by structural key.

    A keyed constraint called on a concrete geometry (the sculpt operations' metrics, a
    user's check) would otherwise run op by op: the area constraint's quadrature compiled
    99 small programs on its first call (``tests/energy/test_energy_dof.py``). Equal keys
    compute the same function (:class:`Constraint`), so the first ``fn`` of a key serves them
    all; XLA's fast-compile level, as the other one-off evaluations
    (:func:`.compiled.compile_options`).
    """
    evaluator = _HOST.get(key)
    if evaluator is None:
        evaluator = jax.jit(
            lambda geometry, params: jnp.atleast_1d(fn(geometry, params)),
            compiler_options=compile_options(0),
        )
        _HOST[key] = evaluator
    return evaluator


class Constraint:
    """An equality constraint ``g(geometry) = 0`` with an exact Jacobian.

    Parameters
    ----------
    fn : callable
        ``fn(geometry) -> residual`` of shape ``(m,)`` (``jax.numpy``), or
        ``fn(geometry, params)`` when ``key`` is given.
    name : str
    check : callable, optional
        ``check(geometry, name)`` raising when the constraint cannot apply.
    key : hashable, optional
        Structural key: constraints with equal keys compute the same function
        of ``(geometry, params)``, so compiled code is shared between them
        (``params`` are traced arguments: a new target does not recompile).
    params : pytree of arrays, optional
        The data of a keyed constraint (targets, parameters).
    """

    def __init__(
        self,
        fn: Callable[..., Any],
        *,
        name: str = "constraint",
        check: Callable[[Any, str], None] | None = None,
        key: Any = None,
        params: Any = None,
    ) -> None:
        self.fn = fn
        self.name = name
        self._check = check
        self.key = key
        self.params = params

    def check(self, geometry: Any, *, name: str = "constraint") -> None:
        """Raise a :class:`~gnurbs.GnurbsError` when the constraint cannot apply to ``geometry``.

        :func:`gnurbs.optimize.minimize` calls it before tracing anything (a
        point constraint outside the domain, or of the wrong dimension).

        Parameters
        ----------
        geometry : Curve or Surface
        name : str
            How messages name the constraint (``constraints[0]``).
        """
        if self._check is not None:
            self._check(geometry, name)

    def __call__(self, geometry: Curve | Surface) -> jax.Array:
        """Residual, shape ``(m,)``."""
        return self.evaluate(geometry, self.params)

    def evaluate(self, geometry: Curve | Surface, params: Any) -> jax.Array:
        """Residual with the given ``params`` (ignored by an unkeyed constraint).

        Parameters
        ----------
        geometry : Curve or Surface
        params : pytree of arrays
            Replaces :attr:`params` (traced: a new target does not recompile).

        Returns
        -------
        jax.Array, shape (m,)
        """
        require_x64()
        if self.key is None:
            return jnp.atleast_1d(self.fn(geometry))
        if not is_traced(*jax.tree_util.tree_leaves((geometry, params))):
            return _host_evaluator(self.key, self.fn)(geometry, params)
        return jnp.atleast_1d(self.fn(geometry, params))

    def jacobian(
        self, geometry: Curve | Surface, dof: Freedom | Reduction
    ) -> tuple[jax.Array, jax.Array]:
        """``(residual, J)`` with ``J`` of shape ``(m, n_free)`` (or ``(m, n_reduced)``) by JAX.

        Parameters
        ----------
        geometry : Curve or Surface
            Where to linearize.
        dof : Freedom or Reduction
            The variables ``J`` differentiates by.

        Returns
        -------
        residual : jax.Array, shape (m,)
        J : jax.Array, shape (m, n)
        """
        x = dof.pack(geometry)

        def g(xx: Any) -> Any:
            return self(dof.unpack(xx))

        return jax.jit(lambda xx: (g(xx), jax.jacfwd(g)(xx)))(x)

    def __repr__(self) -> str:
        return f"Constraint({self.name})"


def _in_domain(value: float, domain: tuple[float, float], periodic: bool, label: str) -> None:
    lo, hi = float(domain[0]), float(domain[1])
    if not periodic and not lo <= value <= hi:
        raise ParameterError(f"{label} must be in the domain [{lo}, {hi}]: got {value}")


def _point_check(t: NDArray[np.float64], u: float, v: float | None) -> Callable[[Any, str], None]:
    def check(geometry: Any, name: str) -> None:
        dim = int(np.shape(geometry.control_points)[-1])
        if t.size != dim:
            raise ShapeError(
                f"{name}: target must have the geometry's dimension {dim}: got {t.size} values"
            )
        if _is_curve(geometry):
            if v is not None:
                raise ParameterError(f"{name}: v must be None for a curve: got {v}")
            _in_domain(u, geometry.domain, bool(geometry.is_periodic), f"{name}: u")
            return
        if v is None:
            raise ParameterError(f"{name}: a surface point constraint needs v")
        per = geometry.is_periodic
        _in_domain(u, geometry.domain[0], bool(per[0]), f"{name}: u")
        _in_domain(v, geometry.domain[1], bool(per[1]), f"{name}: v")

    return check


def point_constraint(target: Any, u: float, v: float | None = None) -> Constraint:
    """``C(u) - target`` (curve) or ``S(u, v) - target`` (surface); shape ``(dim,)``.

    ``target``, ``u`` and ``v`` are checked finite and real here;
    :meth:`Constraint.check` (run by :func:`gnurbs.optimize.optimize`) checks
    ``u`` (and ``v``) in the domain of a non-periodic direction and the target's
    dimension. ``target``, ``u`` and ``v`` are the constraint's parameters:
    constraints that differ only in them share compiled code.

    Parameters
    ----------
    target : array_like, shape (dim,)
    u : float
    v : float, optional
        Required for a surface, None for a curve.

    Returns
    -------
    Constraint

    Examples
    --------
    >>> point_constraint([0.0, 1.0], float("nan"))
    Traceback (most recent call last):
    ...
    gnurbs._errors.ParameterError: u must be a finite real number: got nan
    """
    t = real_array(target, "target", ndim=(0, 1)).reshape(-1)
    u = finite_scalar(u, "u")
    v = None if v is None else finite_scalar(v, "v")

    params = (t, np.float64(u), np.float64(0.0 if v is None else v))
    return Constraint(
        _point, name="point", check=_point_check(t, u, v), key=("point", t.shape), params=params
    )


def _point(geometry: Any, params: Any) -> Any:
    t, u, v = params
    if _is_curve(geometry):
        return geometry.evaluate(jnp.reshape(u, (1,)))[0] - t
    return geometry.evaluate(jnp.reshape(u, (1,)), jnp.reshape(v, (1,)))[0] - t


def normal_constraint(target: Any, u: float, v: float) -> Constraint:
    """Unit normal of a surface at ``(u, v)`` minus the unit ``target``; shape ``(3,)``.

    Parameters
    ----------
    target : array_like, shape (3,)
        Nonzero; normalized here.
    u, v : float

    Returns
    -------
    Constraint
    """
    t = real_array(target, "target", ndim=1)
    if t.shape != (3,) or not np.linalg.norm(t) > 0:
        raise ParameterError(f"target must be a nonzero 3-vector: got {t.tolist()}")
    t = t / np.linalg.norm(t)
    u, v = finite_scalar(u, "u"), finite_scalar(v, "v")

    def check(surface: Any, name: str) -> None:
        if _is_curve(surface) or np.shape(surface.control_points)[-1] != 3:
            raise ShapeError(f"{name}: a normal constraint applies to a 3-D surface")
        per = surface.is_periodic
        _in_domain(u, surface.domain[0], bool(per[0]), f"{name}: u")
        _in_domain(v, surface.domain[1], bool(per[1]), f"{name}: v")

    params = (t, np.float64(u), np.float64(v))
    return Constraint(_normal, name="normal", check=check, key=("normal",), params=params)


def _normal(surface: Any, params: Any) -> Any:
    from .motion import unit_normal

    t, u, v = params
    d = surface.derivatives(jnp.reshape(u, (1,)), jnp.reshape(v, (1,)), 1)
    return unit_normal(surface, d)[0] - t


def _area_residual(geometry: Any, params: Any, n_gauss: int) -> Any:
    from .curves import arc_length_impl
    from .surfaces import area_impl

    f = arc_length_impl if _is_curve(geometry) else area_impl
    return f(geometry, n_gauss=n_gauss) - params


def area_constraint(value: float, *, n_gauss: int = 6) -> Constraint:
    """``area(surface) - value`` (or arc length of a curve); shape ``(1,)``.

    Parameters
    ----------
    value : float
    n_gauss : int
        Gauss points per span (and direction), ``1 .. MAX_QUADRATURE_POINTS``.

    Returns
    -------
    Constraint
    """
    n = bounded_int(
        n_gauss, "n_gauss", low=1, high=MAX_QUADRATURE_POINTS, limit_name="MAX_QUADRATURE_POINTS"
    )
    fn = functools.partial(_area_residual, n_gauss=n)
    return Constraint(
        fn, name="area", key=("area", n), params=np.float64(finite_scalar(value, "value"))
    )
