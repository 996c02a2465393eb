"""What :class:`~gnurbs.Curve` and :class:`~gnurbs.Surface` share: the base class :class:`Geometry`.

A geometry is a tensor product over ``len(degrees)`` parameter directions
(one for a curve, two for a surface) of homogeneous coefficients
``[w P, w]`` (:mod:`gnurbs.core.homogeneous`). Everything that does not depend
on the number of directions lives here once:

- the properties (``dim``, ``kind``, ``n_weight_columns``, ``is_rational``,
  ``is_gnurbs``, ``homogeneous``), immutability, ``repr`` and ``allclose``;
- the affine maps ``translate`` / ``scale`` / ``transform``;
- the exact algorithms applied along one direction (``axis``) of the
  homogeneous coefficients, each dispatching to the periodic kernel
  (:mod:`gnurbs.algorithms.periodic`) when that direction is periodic:
  knot insertion and refinement (Piegl & Tiller A5.1, A5.4), removal (A5.8),
  degree elevation (A5.9, and Taheri et al. Sec. 3 with a multiplier),
  splitting and reversal, and the GNURBS to NURBS conversion
  (Taheri et al. Sec. 2.1);
- parameter checks (the domain, periodic wrapping, the traced policy);
- the JAX pytree plumbing (:func:`register_pytree`).

The subclasses hold the direction-specific public signatures
(``Curve.insert_knot(u)``, ``Surface.insert_knot(u, v)``) and the evaluation
kernels.
"""

from __future__ import annotations

import functools
import inspect
import warnings
from collections.abc import Callable
from typing import Any, ClassVar, Self, TypeAlias, TypeVar

import jax
import jax.numpy as jnp
import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _config
from .._errors import OperationError, ParameterError, ShapeError, WeightError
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
from ..algorithms import periodic as _periodic
from .basis import check_parameters
from .homogeneous import from_homogeneous, to_homogeneous
from .knots import wrap_parameters
from .validation import frozen, is_traced

__all__ = [
    "Array",
    "Geometry",
    "register_pytree",
    "check_derivative_order",
    "check_multiplier",
    "deprecated_keyword",
    "owned",
    "homogeneous_of",
    "np_or_none",
    "seams_of",
    "aux_seams",
    "keep_seams",
]

#: A float64 array: NumPy on the host, a JAX array when traced (``jit``, ``grad``).
Array: TypeAlias = NDArray[np.float64] | jax.Array

#: ``fn(degree, knots, h, axis) -> (degree, knots, h)``: one exact algorithm along one direction.
AxisOperation: TypeAlias = Callable[[int, Any, Any, int], tuple[int, Any, Any]]


class Geometry:
    """Base of :class:`~gnurbs.Curve` and :class:`~gnurbs.Surface` (not built directly).

    Subclasses set ``_grid_ndim`` (the number of parameter directions) and
    implement ``_degs``, ``_kns`` and ``_new``, which present the degrees and
    knots as tuples over the directions.

    Examples
    --------
    >>> import gnurbs
    >>> c = gnurbs.circle([0, 0], 1.0)
    >>> isinstance(c, Geometry), c.kind, c.dim
    (True, 'NURBS', 2)
    """

    __slots__ = ("knots", "control_points", "weights", "_h", "_seam")

    _grid_ndim: ClassVar[int] = 1
    _static_name: ClassVar[str] = "degree"

    knots: Any
    control_points: Any
    weights: Any

    # -- hooks of the subclasses --
    @property
    def _degs(self) -> tuple[int, ...]:
        raise NotImplementedError

    @property
    def _kns(self) -> tuple[Any, ...]:
        raise NotImplementedError

    @classmethod
    def _normalize(cls, static: Any, knots: Any) -> tuple[Any, Any]:
        """``(degree, knots)`` of a curve / ``(degrees, (U, V))`` of a surface as stored."""
        raise NotImplementedError

    @classmethod
    def _pack(cls, degs: tuple[int, ...], kns: tuple[Any, ...]) -> tuple[Any, Any]:
        """The stored ``(static, knots)`` of per-direction tuples."""
        raise NotImplementedError

    # -- construction without validation (internal, and pytree unflattening) --
    @classmethod
    def _make(cls, static: Any, knots: Any, cp: Any, w: Any, *, seams: Any = None) -> Self:
        obj = object.__new__(cls)
        static, knots = cls._normalize(static, knots)
        object.__setattr__(obj, cls._static_name, static)
        obj._store(knots, cp, w)
        if seams is not None:  # known periodicity (e.g. tied variables of traced geometry)
            object.__setattr__(obj, "_seam", tuple(seams))
        return obj

    @classmethod
    def _new(
        cls, degs: tuple[int, ...], kns: tuple[Any, ...], cp: Any, w: Any, *, seams: Any = None
    ) -> Self:
        static, knots = cls._pack(degs, kns)
        return cls._make(static, knots, cp, w, seams=seams)

    def _static_repr(self) -> str:
        raise NotImplementedError

    # -- construction --
    def _store(self, knots: Any, cp: Any, w: Any) -> None:
        object.__setattr__(self, "_h", None)
        object.__setattr__(self, "_seam", None)
        object.__setattr__(self, "knots", knots)
        object.__setattr__(self, "control_points", cp)
        object.__setattr__(self, "weights", w)

    @classmethod
    def _from_parts(
        cls, degs: tuple[int, ...], kns: tuple[Any, ...], h: Any, dim: int, k: int
    ) -> Self:
        """The geometry of homogeneous coefficients ``h`` with ``k`` weight columns."""
        xp = jnp if is_traced(h, *kns) else np
        cp, w = from_homogeneous(h, dim, k, xp)
        if xp is np:
            kns = tuple(owned(kk) for kk in kns)
            cp = owned(cp) if k else frozen(np.array(cp, dtype=np.float64))
            w = None if w is None else owned(w)
        return cls._new(degs, kns, cp, w)

    def _with_points(self, cp: Any) -> Self:
        return self._new(self._degs, self._kns, cp, self.weights)

    def __setattr__(self, name: str, value: Any) -> None:
        cls = type(self).__name__
        raise AttributeError(
            f"{cls} is immutable: cannot set {name!r}; operations return new {cls.lower()}s"
        )

    def __repr__(self) -> str:
        return (
            f"{type(self).__name__}({self.kind}, {self._static_repr()}, n_ctrl={self.n_ctrl}, "
            f"dim={self.dim}, domain={self.domain})"
        )

    # -- properties --
    @property
    def n_ctrl(self) -> int | tuple[int, int]:
        """Number of control points (per direction for a surface)."""
        raise NotImplementedError

    @property
    def domain(self) -> tuple[float, float] | tuple[tuple[float, float], tuple[float, float]]:
        """The parameter domain (per direction for a surface)."""
        raise NotImplementedError

    @property
    def dim(self) -> int:
        """Dimension of the space the geometry lives in."""
        return int(self.control_points.shape[-1])

    @property
    def n_weight_columns(self) -> int:
        """0 (B-spline), 1 (NURBS) or ``dim`` (GNURBS)."""
        if self.weights is None:
            return 0
        return 1 if self.weights.ndim == self._grid_ndim else self.dim

    @property
    def kind(self) -> str:
        """``"B-spline"``, ``"NURBS"`` or ``"GNURBS"`` (read off the shape of ``weights``)."""
        return {0: "B-spline", 1: "NURBS"}.get(self.n_weight_columns, "GNURBS")

    @property
    def is_rational(self) -> bool:
        """True for NURBS and GNURBS geometry."""
        return self.weights is not None

    @property
    def is_gnurbs(self) -> bool:
        """True when the weights carry one column per coordinate."""
        return self.weights is not None and self.weights.ndim == self._grid_ndim + 1

    @property
    def homogeneous(self) -> Array:
        """Homogeneous coefficients ``[w * P, w]``, shape ``grid + (dim + k,)`` (read-only)."""
        return homogeneous_of(self)

    def _host_seams(self) -> tuple[Any, ...]:
        return seams_of(self, self._degs, self._kns)

    def _domains(self) -> tuple[tuple[float, float], ...]:
        shape = np.shape(self.control_points)
        return tuple(
            (float(k[p]), float(k[shape[ax]]))
            for ax, (p, k) in enumerate(zip(self._degs, self._kns, strict=True))
        )

    # -- parameters --
    def _parameters(self, values: tuple[Any, ...], names: tuple[str, ...]) -> tuple[Any, Any]:
        """Each direction's parameters, wrapped if periodic and checked on the host.

        Traced (any input a JAX tracer): ``jax.numpy`` arrays, periodic directions
        wrapped with the traced knots, no domain check (the callers put NaN
        outside); host: float64 arrays checked in the closed domain.
        """
        seams = self._host_seams()
        shape = np.shape(self.control_points)
        if is_traced(*values, *self._kns, self.control_points, self.weights):
            _config.require_x64()
            out = []
            for ax, (t, s) in enumerate(zip(values, seams, strict=True)):
                x = jnp.asarray(t, dtype=jnp.float64)
                if s is not None:
                    k, p = jnp.asarray(self._kns[ax]), self._degs[ax]
                    x = wrap_parameters(x, (k[p], k[shape[ax]]), xp=jnp)
                out.append(x)
            return tuple(out), jnp
        checked = tuple(
            check_parameters(t if s is None else wrap_parameters(t, dom, name=n), dom, name=n)
            for t, s, dom, n in zip(values, seams, self._domains(), names, strict=True)
        )
        return checked, np

    def _traced_outside(self, xs: tuple[Any, ...]) -> Any:
        """Traced policy (docs/limits.md): True where a parameter is outside its domain or
        not finite; the caller returns NaN there (as scipy's ``extrapolate=False``)."""
        shape = np.shape(self.control_points)
        bad = jnp.zeros(jnp.shape(xs[0]), dtype=bool)
        for ax, x in enumerate(xs):
            k, p = jnp.asarray(self._kns[ax]), self._degs[ax]
            bad = bad | (x < k[p]) | (x > k[shape[ax]]) | ~jnp.isfinite(x)
        return bad

    def _knot_parameter(self, axis: int, value: Any, name: str, *, strict: bool = False) -> float:
        """One knot value (insertion, removal, split) checked against direction ``axis``.

        Periodic directions take any real value; open ones the closed domain
        (``strict``: the open domain, as a split needs).
        """
        t = finite_scalar(value, name)
        if self._host_seams()[axis] is not None:
            return t
        a, b = self._domains()[axis]
        if strict and not a < t < b:
            raise ParameterError(
                f"{name} must lie strictly inside the domain ({a}, {b}): got {name}={t}"
            )
        if not a <= t <= b:
            raise ParameterError(f"{name} must lie in the domain [{a}, {b}]: got {name}={t}")
        return t

    # -- exact algorithms along one direction --
    def _along(self, axis: int, fn: AxisOperation) -> Self:
        """Apply ``fn(degree, knots, h, axis) -> (degree, knots, h)`` in direction ``axis``."""
        degs, kns = list(self._degs), list(self._kns)
        d, kns[axis], h = fn(degs[axis], np.asarray(kns[axis]), np.asarray(self.homogeneous), axis)
        degs[axis] = d
        return self._from_parts(tuple(degs), tuple(kns), h, self.dim, self.n_weight_columns)

    def _insert_along(self, axis: int, t: float, times: int) -> Self:
        """Insert ``t`` ``times`` times in direction ``axis`` (A5.1; periodic: the copies too)."""
        from ..algorithms import insertion

        seam = self._host_seams()[axis]
        if seam is not None:
            return self._along(
                axis,
                lambda p, k, h, ax: (p, *_periodic.insert_knot(p, k, h, t, times, seam, axis=ax)),
            )
        return self._along(
            axis, lambda p, k, h, ax: (p, *insertion.insert_knot(p, k, h, t, times, axis=ax))
        )

    def _refine_along(self, axis: int, new_knots: Any, name: str) -> Self:
        """Insert many knots in direction ``axis`` (A5.4; periodic: with their cyclic copies)."""
        from ..algorithms import insertion

        size = real_array(new_knots, name, finite=False).size  # real numbers only
        if size > MAX_GRID_POINTS:
            raise ParameterError(
                f"{name}: {size} knots exceed MAX_GRID_POINTS={MAX_GRID_POINTS} (docs/limits.md)"
            )
        if size == 0:
            return self
        seam = self._host_seams()[axis]
        if seam is not None:
            return self._along(
                axis, lambda p, k, h, ax: (p, *_periodic.refine(p, k, h, new_knots, seam, axis=ax))
            )
        return self._along(
            axis, lambda p, k, h, ax: (p, *insertion.refine(p, k, h, new_knots, axis=ax))
        )

    def _remove_along(self, axis: int, t: float, times: int, tol: float) -> tuple[Self, int]:
        """Remove ``t`` up to ``times`` times within ``tol`` in direction ``axis`` (A5.8)."""
        from ..algorithms import removal

        # "up to times": a knot has multiplicity <= degree + 1, so more is the same request
        times = min(bounded_int(times, "times", low=1), self._degs[axis] + 1)
        tol = finite_scalar(tol, "tol", low=0.0)
        seam = self._host_seams()[axis]
        opts = {"tol": tol, "dim": self.dim, "n_weight_columns": self.n_weight_columns}
        got: list[int] = []

        def fn(p: int, k: Any, h: Any, ax: int) -> tuple[int, Any, Any]:
            if seam is not None:  # the copies too; the seam keeps one copy
                k2, h2, n = _periodic.remove_knot(p, k, h, t, times, seam, axis=ax, **opts)
            else:
                k2, h2, n = removal.remove_knot(p, k, h, t, times, axis=ax, **opts)
            got.append(n)
            return p, k2, h2

        out = self._along(axis, fn)
        return out, got[0]

    def _elevate_along(self, axis: int, times: int, multiplier: Any, name: str) -> Self:
        """Raise the degree of direction ``axis`` by ``times`` (A5.9, or Taheri et al. Sec. 3)."""
        from ..algorithms import degree as _degree
        from ..algorithms.generalized import elevate_with_multiplier

        times = bounded_int(times, name, high=MAX_ELEVATION, limit_name="MAX_ELEVATION")
        seam = self._host_seams()[axis]
        if multiplier is None:
            if times == 0:
                return self
            if seam is not None:
                return self._along(
                    axis,
                    lambda p, k, h, ax: _periodic.elevate_degree(p, k, h, times, seam, axis=ax),
                )
            return self._along(
                axis, lambda p, k, h, ax: _degree.elevate_degree(p, k, h, times, axis=ax)
            )
        fk, fc = check_multiplier(multiplier, times, self._domains()[axis], name=name)
        h = np.asarray(self.homogeneous)
        k = self.n_weight_columns
        if k == 0:  # a B-spline becomes a NURBS
            h = np.concatenate([h, np.ones(h.shape[:-1] + (1,))], axis=-1)
            k = 1
        seam_f = multiplier._host_seams()[0]
        p, kn = self._degs[axis], np.asarray(self._kns[axis])
        if seam is not None and seam_f is not None:  # periodic times periodic: periodic
            d, kn2, h2 = _periodic.elevate_with_multiplier(
                p, kn, h, times, fk, fc, seam, seam_f, axis=axis
            )
        else:
            d, kn2, h2 = elevate_with_multiplier(p, kn, h, times, fk, fc, axis=axis)
        degs, kns = list(self._degs), list(self._kns)
        degs[axis], kns[axis] = d, kn2
        return self._from_parts(tuple(degs), tuple(kns), h2, self.dim, k)

    def _split_along(self, axis: int, u: Any, name: str) -> Self | tuple[Self, ...]:
        """Split direction ``axis`` at ``u`` (one value or several); see ``Curve.split``."""
        from ..algorithms import split

        x = real_array(u, name, ndim=(0, 1))
        seam = self._host_seams()[axis]
        p, k, h = self._degs[axis], np.asarray(self._kns[axis]), np.asarray(self.homogeneous)
        if seam is not None:
            pieces = _periodic.split_periodic(p, k, h, x if x.ndim else float(x), seam, axis=axis)
        else:
            pieces = []
            for t in np.unique(x.reshape(-1)).tolist():
                self._knot_parameter(axis, t, name, strict=True)
                left, (k, h) = split.split(p, k, h, t, axis=axis)
                pieces.append(left)
            pieces.append((k, h))
        out = []
        for kk, hh in pieces:
            kns = list(self._kns)
            kns[axis] = kk
            out.append(
                self._from_parts(self._degs, tuple(kns), hh, self.dim, self.n_weight_columns)
            )
        if seam is not None and x.ndim == 0:  # opened at one parameter: one geometry
            return out[0]
        return tuple(out)

    def _reverse_along(self, axis: int) -> Self:
        from ..algorithms import split

        return self._along(axis, lambda p, k, h, ax: (p, *split.reverse(p, k, h, axis=ax)))

    # -- conversion --
    def to_nurbs(self) -> Self:
        """The exact equivalent classic NURBS of a GNURBS (Taheri et al., Theorem of Sec. 2.1).

        The degree of each direction becomes ``k * degree`` with ``k`` the number
        of distinct weight columns (``2p`` in 2-D or for partial decoupling in
        3-D, ``3p`` for full decoupling in 3-D): the common denominator is the
        product of the ``k`` weight functions. A periodic direction stays
        periodic (built on the extended spline, the window cut out).

        Returns
        -------
        Curve or Surface
            A NURBS (weights of the grid's shape); B-splines and NURBS are
            returned unchanged.

        Examples
        --------
        >>> import gnurbs
        >>> g = gnurbs.Curve(1, [0, 0, 1, 1], [[0, 0], [1, 1]], [[1, 1], [2, 1]])
        >>> n = g.to_nurbs()
        >>> n.kind, n.degree
        ('NURBS', 2)
        >>> bool(abs(n.evaluate([0.3]) - g.evaluate([0.3])).max() < 1e-14)
        True
        """
        if not self.is_gnurbs:
            return self
        from ..algorithms.convert import gnurbs_to_nurbs

        seams = self._host_seams()
        kns = tuple(np.asarray(k) for k in self._kns)
        if any(s is not None for s in seams):
            degs, kn, h = _periodic.gnurbs_to_nurbs(
                self._degs, kns, np.asarray(self.homogeneous), seams, dim=self.dim
            )
            return self._from_parts(tuple(degs), tuple(kn), h, self.dim, 1)
        degs, kn, cp, w = gnurbs_to_nurbs(
            self._degs, kns, np.asarray(self.control_points), np.asarray(self.weights)
        )
        return self._new(
            tuple(int(d) for d in degs),
            tuple(frozen(np.array(k)) for k in kn),
            frozen(np.array(cp)),
            frozen(np.array(w)),
        )

    # -- transformations (honest about GNURBS) --
    def translate(self, offset: ArrayLike) -> Self:
        """Translate by ``offset`` (exact for B-splines, NURBS and GNURBS).

        Parameters
        ----------
        offset : array_like, shape (dim,)
            Finite real numbers.

        Returns
        -------
        Curve or Surface
            The same kind, control points moved by ``offset``.

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [1, 0]).translate([0, 2]).evaluate(0.5).tolist()
        [0.5, 2.0]
        """
        o = _vector(offset, "offset", self.dim)
        with np.errstate(all="ignore"):  # overflow is reported below
            raw = np.asarray(self.control_points) + o
        return self._with_points(_moved(raw, "translate"))

    def scale(self, factors: ArrayLike) -> Self:
        """Axis-aligned scaling about the origin (exact for B-splines, NURBS and GNURBS).

        Parameters
        ----------
        factors : float or array_like, shape (dim,)
            One factor for every axis, or one per axis.

        Returns
        -------
        Curve or Surface

        Examples
        --------
        >>> import gnurbs
        >>> gnurbs.line([0, 0], [1, 1]).scale([2, 3]).evaluate(1.0).tolist()
        [2.0, 3.0]
        """
        f = _vector(factors, "factors", self.dim, broadcast=True)
        with np.errstate(all="ignore"):  # overflow is reported below
            raw = np.asarray(self.control_points) * f
        return self._with_points(_moved(raw, "scale"))

    def transform(self, matrix: ArrayLike, offset: ArrayLike | None = None) -> Self:
        """Apply the affine map ``x -> matrix @ x + offset``.

        B-splines and NURBS are affinely invariant, so the map acts on the
        control points. A GNURBS is not (Taheri et al. Sec. 2.1, property 1):
        an axis-aligned (diagonal) map still acts on the control points; any
        other map is applied to the exact equivalent NURBS (``to_nurbs``).

        Parameters
        ----------
        matrix : array_like, shape (dim, dim)
        offset : array_like, shape (dim,), optional
            Default zero.

        Returns
        -------
        Curve or Surface
            A NURBS for a GNURBS under a non-diagonal map, else the same kind.

        Examples
        --------
        >>> import gnurbs
        >>> quarter = [[0, -1], [1, 0]]
        >>> gnurbs.line([0, 0], [1, 0]).transform(quarter).evaluate(1.0).tolist()
        [0.0, 1.0]
        """
        m = real_array(matrix, "matrix", error=ShapeError)
        if m.shape != (self.dim, self.dim):
            raise ShapeError(f"matrix must have shape {(self.dim, self.dim)}: got {m.shape}")
        o = np.zeros(self.dim) if offset is None else _vector(offset, "offset", self.dim)
        if self.is_gnurbs and not np.all(m == np.diag(np.diag(m))):
            return self.to_nurbs().transform(m, o)
        with np.errstate(all="ignore"):  # overflow is reported below
            raw = np.asarray(self.control_points) @ m.T + o
        return self._with_points(_moved(raw, "transform"))

    # -- comparisons --
    def allclose(self, other: Geometry, *, atol: float = 1e-12) -> bool:
        """True when degrees, knots, control points and weights agree within ``atol``.

        Parameters
        ----------
        other : Curve or Surface
        atol : float
            Absolute tolerance on every entry (keyword-only).

        Returns
        -------
        bool
            False for geometry of another class, kind or shape.

        Examples
        --------
        >>> import gnurbs
        >>> c = gnurbs.circle([0, 0], 1.0)
        >>> c.allclose(c.insert_knot(0.3).remove_knot(0.3, tol=1e-12))
        True
        """
        atol = finite_scalar(atol, "atol", low=0.0)
        if type(self) is not type(other) or self._degs != other._degs:
            return False
        if self.n_weight_columns != other.n_weight_columns:
            return False
        pairs = [
            *zip(self._kns, other._kns, strict=True),
            (self.control_points, other.control_points),
        ]
        if self.weights is not None:
            pairs.append((self.weights, other.weights))
        return all(
            np.shape(a) == np.shape(b) and bool(np.allclose(a, b, rtol=0, atol=atol))
            for a, b in pairs
        )


# -- JAX pytree plumbing (shared by Curve and Surface) --
def register_pytree(cls: type[Geometry]) -> None:
    """Register ``cls`` as a JAX pytree: its ``degree`` / ``degrees`` and the
    periodic seams in the aux data; ``knots``, ``control_points``, ``weights`` leaves.

    Traced leaves carry the periodicity of the geometry they were flattened from.

    Parameters
    ----------
    cls : type
        :class:`~gnurbs.Curve` or :class:`~gnurbs.Surface`.
    """
    keys = jax.tree_util.GetAttrKey

    def flatten(g: Geometry) -> tuple[Any, Any]:
        children = (
            (keys("knots"), g.knots),
            (keys("control_points"), g.control_points),
            (keys("weights"), g.weights),
        )
        return children, (getattr(g, cls._static_name), aux_seams(g, g._degs, g._kns))

    def unflatten(aux: Any, children: Any) -> Geometry:
        knots, cp, w = children
        g = cls._make(aux[0], knots, cp, w)
        keep_seams(g, aux[1], children)
        return g

    jax.tree_util.register_pytree_with_keys(cls, flatten, unflatten)


def check_derivative_order(n_derivs: Any) -> int:
    """``n_derivs`` as an int in ``0 .. MAX_DERIVATIVE_ORDER`` (docs/limits.md).

    Parameters
    ----------
    n_derivs : int
        Requested derivative order.

    Returns
    -------
    int
        ``n_derivs`` as a Python int.

    >>> check_derivative_order(2)
    2
    """
    if isinstance(n_derivs, bool) or not isinstance(n_derivs, int | np.integer) or n_derivs < 0:
        raise ParameterError(f"n_derivs must be a non-negative integer: got {n_derivs!r}")
    return bounded_int(
        n_derivs, "n_derivs", high=MAX_DERIVATIVE_ORDER, limit_name="MAX_DERIVATIVE_ORDER"
    )


def check_multiplier(
    multiplier: Any, times: int, dom: tuple[float, float], *, name: str = "times"
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Validate the multiplier of generalized order elevation; return its knots and coefficients.

    Parameters
    ----------
    multiplier : Curve
        Scalar (dim 1) non-rational curve of degree ``times`` on ``dom``, with
        positive coefficients (Taheri et al. Sec. 3, eq. 27-34).
    times : int
    dom : (float, float)
    name : str
        The name of the elevation count in messages.

    Returns
    -------
    knots : ndarray, shape (n + times + 1,)
    coefficients : ndarray, shape (n,)
    """
    if not isinstance(multiplier, Geometry) or multiplier._grid_ndim != 1:
        raise OperationError(f"multiplier must be a gnurbs.Curve: got {type(multiplier).__name__}")
    if multiplier.dim != 1 or multiplier.is_rational:
        raise OperationError(
            f"multiplier must be a scalar non-rational curve (dim 1, weights None): got "
            f"dim={multiplier.dim}, rational={multiplier.is_rational}"
        )
    if multiplier._degs[0] != times:
        raise OperationError(
            f"multiplier degree must equal {name}: multiplier.degree={multiplier._degs[0]} != "
            f"{name}={times}"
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


T = TypeVar("T")
F = TypeVar("F", bound=Callable[..., Any])


def positional_deprecated(*names: str) -> Callable[[F], F]:
    """Let the keyword-only options ``names`` still come by position, for one release.

    The decorated method declares ``names`` keyword-only (after ``*``); a call
    that passes them by position, in that order, after the positional
    parameters still works and gets a :class:`DeprecationWarning`.

    Parameters
    ----------
    *names : str
        The keyword-only parameters that used to be positional, in their old order.

    Returns
    -------
    callable
        The decorator.
    """

    def decorate(fn: F) -> F:
        params = inspect.signature(fn).parameters.values()
        n_positional = sum(p.kind is p.POSITIONAL_OR_KEYWORD for p in params)

        @functools.wraps(fn)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            if len(args) > n_positional:
                extra = args[n_positional:]
                if len(extra) > len(names):
                    raise ParameterError(
                        f"{fn.__qualname__} takes at most {n_positional - 1} positional "
                        f"arguments; pass {', '.join(n + '=' for n in names)} by keyword"
                    )
                moved = names[: len(extra)]
                for name, value in zip(moved, extra, strict=True):
                    if name in kwargs:
                        raise ParameterError(f"{fn.__qualname__} got {name} twice")
                    kwargs[name] = value
                warnings.warn(
                    f"passing {', '.join(moved)} to {fn.__qualname__} by position is deprecated "
                    f"(keyword-only in the next release): use "
                    f"{', '.join(n + '=' for n in moved)}",
                    DeprecationWarning,
                    stacklevel=2,
                )
                args = args[:n_positional]
            return fn(*args, **kwargs)

        return wrapper  # type: ignore[return-value]

    return decorate


def deprecated_keyword(old: str, new: str, value: T | None, current: T, default: T) -> T:
    """The value of a renamed keyword: ``new``'s, or ``old``'s with a DeprecationWarning.

    Parameters
    ----------
    old, new : str
        The deprecated and the current keyword's names.
    value : object or None
        What was passed as ``old`` (None: not passed).
    current : object
        What was passed as ``new``.
    default : object
        ``new``'s default (passing both ``old`` and a non-default ``new`` is a
        :class:`~gnurbs.ParameterError`).

    Returns
    -------
    object
        The value to use.
    """
    if value is None:
        return current
    if current != default:
        raise ParameterError(f"pass {new}= only (the deprecated {old}= means the same)")
    warnings.warn(
        f"the keyword {old}= is deprecated (removed in the next release): use {new}=",
        DeprecationWarning,
        stacklevel=3,
    )
    return value


# -- helpers on either class --
def owned(a: Any) -> NDArray[np.float64]:
    """A read-only float64 array that no caller can mutate: ``a`` itself when it is a
    fresh float64 result of a kernel (not user input), else a copy.

    Parameters
    ----------
    a : array_like

    Returns
    -------
    ndarray
        Read-only float64.
    """
    if isinstance(a, np.ndarray) and a.dtype == np.float64:
        out = a.view()
        out.setflags(write=False)
        return out
    return frozen(np.array(a, dtype=np.float64))


def homogeneous_of(obj: Any) -> Array:
    """``[w P, w]`` of a curve or surface; computed once for host (NumPy) geometry.

    Parameters
    ----------
    obj : Curve or Surface

    Returns
    -------
    array, shape grid + (dim + k,)
        NumPy for host geometry (cached on ``obj``), JAX when traced.
    """
    h = obj._h
    if h is not None:
        return h
    if is_traced(obj.control_points, obj.weights):
        return to_homogeneous(obj.control_points, obj.weights, jnp)
    h = np.asarray(to_homogeneous(np.asarray(obj.control_points), np_or_none(obj.weights), np))
    if h is not obj.control_points:
        h.setflags(write=False)
    if isinstance(obj.control_points, np.ndarray):
        object.__setattr__(obj, "_h", h)
    return h


def np_or_none(w: Any) -> NDArray[np.float64] | None:
    """``None`` or ``w`` as a NumPy array.

    Parameters
    ----------
    w : array_like or None

    Returns
    -------
    ndarray or None
    """
    return None if w is None else np.asarray(w)


def seams_of(obj: Any, degrees: tuple[int, ...], knots: tuple[Any, ...]) -> tuple[Any, ...]:
    """Per direction the :class:`~gnurbs.algorithms.periodic.Seam` or None, cached on host data.

    Traced control points with concrete knots: the knots' structure alone (the
    rows cannot be compared); traced knots: None.

    Parameters
    ----------
    obj : Curve or Surface
    degrees : tuple of int
        Degree per direction.
    knots : tuple of array
        Knot vector per direction.

    Returns
    -------
    tuple of Seam or None
        One entry per direction.
    """
    cached = obj._seam
    if cached is not None:
        return cached
    if is_traced(*knots):
        return (None,) * len(degrees)
    grid = np.shape(obj.control_points)
    if is_traced(obj.control_points, obj.weights):
        return tuple(
            _periodic.knot_seam(p, np.asarray(k), grid[ax])
            for ax, (p, k) in enumerate(zip(degrees, knots, strict=True))
        )
    cp = np.asarray(obj.control_points)
    if obj.weights is not None:  # compare points and weights (no products: no overflow)
        w = np.asarray(obj.weights)
        cp = np.concatenate([cp, w[..., None] if w.ndim == cp.ndim - 1 else w], axis=-1)
    out = tuple(
        _periodic.seam(p, np.asarray(k), cp, axis=ax)
        for ax, (p, k) in enumerate(zip(degrees, knots, strict=True))
    )
    if isinstance(obj.control_points, np.ndarray):
        object.__setattr__(obj, "_seam", out)
    return out


def aux_seams(obj: Any, degrees: tuple[int, ...], knots: tuple[Any, ...]) -> tuple[Any, ...]:
    """The seams recorded in the pytree structure: None where they cannot be told (pytrees
    of other shapes that JAX builds from a geometry's structure, e.g. Jacobians).

    Parameters
    ----------
    obj : Curve or Surface
    degrees : tuple of int
        Degree per direction.
    knots : tuple of array
        Knot vector per direction.

    Returns
    -------
    tuple of Seam or None
        One entry per direction.
    """
    try:
        return seams_of(obj, degrees, knots)
    except (ValueError, TypeError, IndexError):
        return (None,) * len(degrees)


def keep_seams(obj: Any, seams: Any, children: Any) -> None:
    """Traced leaves carry the periodicity of the geometry they were flattened from.

    Parameters
    ----------
    obj : Curve or Surface
        The geometry being unflattened.
    seams : tuple of Seam or None
        The seams from the pytree's aux data.
    children : tuple
        The pytree leaves.
    """
    if is_traced(*jax.tree_util.tree_leaves(children)):
        object.__setattr__(obj, "_seam", seams)
