"""Free variables of a curve or surface as one flat vector (Xie & Qin 2001, Sec. 3.4, 6.1).

The one model of free variables of gnurbs: the optimizer
(:func:`gnurbs.optimize.minimize`), the constraints' Jacobians
(:meth:`gnurbs.energy.Constraint.jacobian`), least motion
(:func:`gnurbs.energy.least_motion`) and linear reduction
(:class:`gnurbs.energy.Reduction`) all read it. ``free`` says which entries of
a geometry may move::

    {"control_points": spec, "weights": spec, "knots": spec}

A missing key (or ``None``/``False``) means fixed; ``free=None`` frees control
points and weights. A ``spec`` of control points or weights is ``True``, a
boolean mask per control point (shape ``(n_ctrl,)`` or ``(n_u, n_v)``; a GNURBS
frees all weight columns of a masked control point) or of the leaf's full
shape (per coordinate), or integer indices of points (``[i, ...]`` for a
curve, ``[[i, j], ...]`` for a surface). A ``spec`` of knots is ``True`` or
``"interior"`` (every knot but the first and last ``degree + 1``), ``"all"``
(every knot, the ends too: for linear reductions, not for the optimizer), a
boolean mask of shape ``(n_knots,)`` or knot indices, or for a surface a pair
of such specs (``True`` frees the interior knots of both directions).

The end knots, the first and last ``degree + 1`` of each knot vector (they
carry the clamping and the domain), are free only with ``"all"``: a mask that
frees them is restricted to the interior knots. A B-spline whose weights are
freed becomes a NURBS with unit weights.

The flat vector ``x`` lists the free control point coordinates, then the free
weights, then the free knots (``u`` then ``v``), each in C order.

Closed (periodic) directions (Xie & Qin Sec. 7, Fig. 9: "cyclic knot vectors
``u_i = u_{i+n}``"). A direction is *cyclic* when the geometry is periodic
there (:attr:`gnurbs.Curve.is_periodic`, :attr:`gnurbs.Surface.is_periodic`):
its knots satisfy ``t_{i+L} - t_i = T`` (``T`` the domain length, ``L`` the
knots of one period) and its last ``n_ctrl - L`` rows of control points (and
weights) repeat the first, as :func:`gnurbs.periodic_surface` and
:func:`gnurbs.periodic_curve` build them. ``cyclic=None`` reads that property;
then the wrapped rows are the same variables as the rows they repeat (a pair
is free when either is marked free) and the free knots are the interior knots
of the domain (one period): every other knot follows by
``t_{m + kL} = t_m + kT``, so the knots left and right of the domain move
with them and the geometry stays closed with its continuity at the seam. The
unpacked geometry, traced or not, knows it is periodic, so it evaluates any
parameter modulo the period even when its knots are traced.

Examples
--------
>>> import numpy as np
>>> import gnurbs
>>> c = gnurbs.Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 1], [2, 1], [3, 0]])
>>> fr = Freedom(c, {"control_points": True, "knots": True})
>>> fr.n_free  # 8 coordinates and the one interior knot
9
>>> bool(np.allclose(fr.unpack(fr.pack(c)).knots, c.knots))
True
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from numpy.typing import NDArray

from .._errors import ParameterError, ShapeError
from ..algorithms.periodic import knot_seam
from ..core.curve import Curve
from ..core.knots import cyclic_structure, knot_gap_floor
from ..core.surface import Surface
from ..core.validation import frozen, is_traced

__all__ = ["Freedom"]

_KEYS = ("control_points", "weights", "knots")
_Copies = tuple[NDArray[Any], ...]


class VectorMap:
    """A map from a flat vector of variables to a geometry: the base of :class:`Freedom`.

    :class:`Freedom` and :class:`gnurbs.energy.dof.Reduction` (its linear
    reduction ``x = x0 + N z``) implement :meth:`unpack`; both offer
    :meth:`objective` from it.
    """

    def unpack(self, x: Any) -> Curve | Surface:
        """The geometry of the vector ``x``; each subclass defines it.

        Parameters
        ----------
        x : array_like
            The subclass's vector: free variables (:class:`Freedom`) or ``z``
            (:class:`~gnurbs.energy.dof.Reduction`).
        """
        raise NotImplementedError

    def objective(self, functional: Callable[[Any], Any]) -> Callable[[Any], Any]:
        """``x -> functional(unpack(x))``: a function of the vector for an optimizer.

        Parameters
        ----------
        functional : callable
            ``functional(geometry) -> scalar``.

        Returns
        -------
        callable
        """
        return lambda x: functional(self.unpack(x))


class Freedom(VectorMap):
    """Map between a geometry and the vector of its free variables.

    Parameters
    ----------
    geometry : Curve or Surface
        The start; it also supplies the values of the fixed entries.
    free : dict or None
        See the module docstring.
    cyclic : bool or tuple of bool, optional
        Closed directions to tie; ``None`` reads ``geometry.is_periodic``,
        ``False`` ties nothing.

    Attributes
    ----------
    geometry : Curve or Surface
        The start (NURBS with unit weights if a B-spline's weights are freed).
    n_free : int
    kind : ndarray of int, shape (n_free,)
        ``0`` control point coordinate, ``1`` weight, ``2 + d`` knot of direction ``d``.
    knot_index : list of ndarray of int
        Free knot indices per direction (ascending).
    cyclic : tuple of bool
        Per direction, whether it is closed and tied (see the module docstring).

    Examples
    --------
    >>> import gnurbs
    >>> c = gnurbs.periodic_curve(3, [[1, 0], [0, 1], [-1, 0], [0, -1]])
    >>> fr = Freedom(c, {"control_points": True, "knots": True})
    >>> fr.cyclic, fr.n_free  # 4 distinct points, the 3 knots inside one period
    ((True,), 11)
    """

    def __init__(
        self,
        geometry: Curve | Surface,
        free: dict[str, Any] | None = None,
        *,
        cyclic: bool | tuple[bool, ...] | None = None,
    ) -> None:
        free = _check_free(geometry, free)
        self.is_curve = isinstance(geometry, Curve)
        self.degrees: tuple[int, ...] = (
            (geometry.degree,) if isinstance(geometry, Curve) else tuple(geometry.degrees)
        )
        cp, w, knots = _start_arrays(geometry, free.get("weights", False))
        self.cp0, self.w0, self.knots0 = cp, w, knots
        self.geometry = self._build_np(cp, w, knots)
        self.cyclic = _cyclic_directions(cyclic, geometry, len(self.degrees))
        self.period = tuple(
            _period_count(knots[d], self.degrees[d]) if c else 0 for d, c in enumerate(self.cyclic)
        )
        self._tie_rows(free)
        self._tie_knots(free.get("knots", False))
        # the ties keep the cyclic directions periodic: traced geometry knows it (and wraps u)
        self.seams = (
            tuple(
                knot_seam(self.degrees[d], knots[d], cp.shape[d]) if c else None
                for d, c in enumerate(self.cyclic)
            )
            if any(self.cyclic)
            else None
        )
        sizes = [len(self.cp_index), len(self.w_index), *(len(i) for i in self.knot_index)]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.n_free = int(self.offsets[-1])
        self.kind = np.concatenate(
            [np.full(s, min(j, 1) if j < 2 else j, dtype=int) for j, s in enumerate(sizes)]
        )
        full = [cp.size, 0 if w is None else w.size, *(k.size for k in knots)]
        self._full_offsets = np.concatenate([[0], np.cumsum(full)]).astype(int)

    def _tie_rows(self, free: dict[str, Any]) -> None:
        """Free control point coordinates and weights, and their tied copies."""
        cp, w = self.cp0, self.w0
        grid = cp.shape[:-1]
        master = _master_grid(grid, self.period)
        master_cp = master[..., None] * cp.shape[-1] + np.arange(cp.shape[-1])
        cm = _tie_mask(
            _mask(free.get("control_points", False), cp.shape, "control_points"), master_cp
        )
        self.cp_index, self.cp_copies = _ties(cm, master_cp)
        if w is None:
            self.w_index = np.zeros(0, dtype=np.intp)
            self.w_copies = (np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp))
            return
        master_w = master_cp if w.ndim == cp.ndim else master
        wm = _tie_mask(_mask(free.get("weights", False), w.shape, "weights"), master_w)
        self.w_index, self.w_copies = _ties(wm, master_w)

    def _tie_knots(self, spec: Any) -> None:
        """Free knot indices per direction and the cyclic copies they carry."""
        specs = _knot_specs(spec, self.is_curve)
        self.knot_index = []
        for d, (k, s) in enumerate(zip(self.knots0, specs, strict=True)):
            name = "knots" if self.is_curve else f"knots[{d}]"
            km = _knot_mask(s, k, self.degrees[d], name)
            if self.cyclic[d] and (
                km[: self.degrees[d] + 1].any() or km[-self.degrees[d] - 1 :].any()
            ):
                raise ParameterError(
                    f"free[{name!r}]='all' frees the end knots of the cyclic direction {d}: "
                    "its knots outside the domain follow the interior ones; use 'interior'"
                )
            self.knot_index.append(np.flatnonzero(km))
        self.knot_copies = [
            _knot_copies(k, idx, self.period[d], self.degrees[d])
            for d, (k, idx) in enumerate(zip(self.knots0, self.knot_index, strict=True))
        ]

    # -- slices of x --
    def block(self, j: int) -> slice:
        """Slice of ``x`` for block ``j``.

        Parameters
        ----------
        j : int
            ``0`` control points, ``1`` weights, ``2 + d`` knots of direction ``d``.

        Returns
        -------
        slice
        """
        return slice(int(self.offsets[j]), int(self.offsets[j + 1]))

    def _leaves(self, geometry: Curve | Surface) -> list[Any]:
        """Raw leaves of ``geometry``: control points, weights (if any), knots per direction."""
        out = [geometry.control_points]
        if self.w0 is not None:
            out.append(self.w0 if geometry.weights is None else geometry.weights)
        out.extend([geometry.knots] if self.is_curve else list(geometry.knots))
        return out

    def pack(self, geometry: Curve | Surface) -> NDArray[np.float64] | jax.Array:
        """Free variables of ``geometry`` (same structure as the start).

        Parameters
        ----------
        geometry : Curve or Surface

        Returns
        -------
        ndarray, shape (n_free,)
            NumPy for host geometry, ``jax.numpy`` (differentiable) for traced geometry.
        """
        leaves = self._leaves(geometry)
        xp: Any = jnp if is_traced(*leaves) else np
        idx = [self.cp_index] + ([self.w_index] if self.w0 is not None else []) + self.knot_index
        parts = [
            xp.asarray(v, dtype=np.float64).ravel()[i] for v, i in zip(leaves, idx, strict=True)
        ]
        if self.w0 is None:
            parts.insert(1, xp.zeros(0))
        return xp.concatenate(parts)

    def leaves(self, x: Any) -> tuple[Any, Any, list[Any]]:
        """``(control_points, weights or None, [knots per direction])`` for ``x``.

        Parameters
        ----------
        x : array_like, shape (n_free,)
            NumPy gives NumPy arrays; anything else ``jax.numpy`` arrays.

        Returns
        -------
        tuple
        """
        xp: Any = np if isinstance(x, np.ndarray) else jnp
        return self._arrays(x, xp)

    def _arrays(self, x: Any, xp: Any) -> tuple[Any, Any, list[Any]]:
        def put(
            base: NDArray[np.float64], idx: NDArray[np.intp], copies: _Copies, vals: Any
        ) -> Any:
            # masters at idx, then every tied copy: copy = its master's value (+ shift)
            rows = np.concatenate([idx, copies[0]])
            src = np.concatenate([np.arange(len(idx)), copies[1]])
            v = vals[src]
            if len(copies) > 2:
                v = v + np.concatenate([np.zeros(len(idx)), copies[2]])
            if xp is np:
                out = base.ravel().copy()
                out[rows] = v
                return out.reshape(base.shape)
            return jnp.asarray(base).ravel().at[rows].set(v).reshape(base.shape)

        cp = put(self.cp0, self.cp_index, self.cp_copies, x[self.block(0)])
        w = None if self.w0 is None else put(self.w0, self.w_index, self.w_copies, x[self.block(1)])
        knots = [
            put(k, idx, cc, x[self.block(2 + d)])
            for d, (k, idx, cc) in enumerate(
                zip(self.knots0, self.knot_index, self.knot_copies, strict=True)
            )
        ]
        return cp, w, knots

    def gather(self, grads: tuple[Any, ...]) -> NDArray[np.float64]:
        """Gradient over ``x`` from the gradients over the raw leaves.

        Parameters
        ----------
        grads : tuple
            ``(d/d control_points, d/d weights or None, d/d knots...)``; a
            tied copy adds its gradient to its master's.

        Returns
        -------
        ndarray, shape (n_free,)
        """
        gcp, gw, *gk = grads

        def one(g: Any, idx: NDArray[np.intp], copies: _Copies) -> NDArray[np.float64]:
            flat = np.asarray(g, dtype=np.float64).ravel()
            out = flat[idx].copy()
            if len(copies[0]):
                out += np.bincount(copies[1], weights=flat[copies[0]], minlength=len(idx))
            return out

        parts = [one(gcp, self.cp_index, self.cp_copies)]
        parts.append(np.zeros(0) if gw is None else one(gw, self.w_index, self.w_copies))
        for g, idx, cc in zip(gk, self.knot_index, self.knot_copies, strict=True):
            parts.append(one(g, idx, cc))
        return np.concatenate(parts).astype(np.float64)

    def _build_np(self, cp: Any, w: Any, knots: list[Any]) -> Curve | Surface:
        cp = frozen(np.array(cp, dtype=np.float64))
        w = None if w is None else frozen(np.array(w, dtype=np.float64))
        knots = [frozen(np.array(k, dtype=np.float64)) for k in knots]
        return self._kind._new(self.degrees, tuple(knots), cp, w)

    @property
    def _kind(self) -> type[Curve] | type[Surface]:
        return Curve if self.is_curve else Surface

    def unpack(self, x: Any) -> Curve | Surface:
        """Geometry with free variables ``x`` (``jax.numpy``, traceable, differentiable).

        Parameters
        ----------
        x : array_like, shape (n_free,)

        Returns
        -------
        Curve or Surface
            Tied (cyclic) directions are known periodic, so the geometry
            evaluates parameters modulo the period even when its knots are traced.
        """
        cp, w, knots = self._arrays(jnp.asarray(x), jnp)
        return self._kind._new(self.degrees, tuple(knots), cp, w, seams=self.seams)

    def unpack_np(self, x: NDArray[np.float64]) -> Curve | Surface:
        """Geometry with free variables ``x`` as NumPy arrays (no validation).

        Parameters
        ----------
        x : ndarray, shape (n_free,)

        Returns
        -------
        Curve or Surface
        """
        return self._build_np(*self._arrays(np.asarray(x, dtype=np.float64), np))

    def finish(self, x: NDArray[np.float64]) -> Curve | Surface:
        """Validated geometry (public constructor) with free variables ``x``.

        Parameters
        ----------
        x : ndarray, shape (n_free,)

        Returns
        -------
        Curve or Surface
        """
        cp, w, knots = self._arrays(np.asarray(x, dtype=np.float64), np)
        if self.is_curve:
            return Curve(self.degrees[0], knots[0], cp, w)
        return Surface((self.degrees[0], self.degrees[1]), (knots[0], knots[1]), cp, w)

    # -- the full raw vector y (control points, weights, knots; for linear reductions) --
    @property
    def n_full(self) -> int:
        """Length of the full raw vector ``y`` (all control points, weights, knots)."""
        return int(self._full_offsets[-1])

    def full(self, geometry: Curve | Surface) -> jax.Array:
        """The full raw vector ``y`` of ``geometry``.

        Parameters
        ----------
        geometry : Curve or Surface

        Returns
        -------
        jax.Array, shape (n_full,)
        """
        return jnp.concatenate([jnp.asarray(v).reshape(-1) for v in self._leaves(geometry)])

    def _full_blocks(self) -> list[tuple[int, NDArray[np.intp], _Copies]]:
        """``(offset in y, free indices, copies)`` per leaf present in ``y``."""
        blocks: list[tuple[int, NDArray[np.intp], _Copies]] = [(0, self.cp_index, self.cp_copies)]
        if self.w0 is not None:
            blocks.append((int(self._full_offsets[1]), self.w_index, self.w_copies))
        for d, (idx, cc) in enumerate(zip(self.knot_index, self.knot_copies, strict=True)):
            blocks.append((int(self._full_offsets[2 + d]), idx, cc))
        return blocks

    def selection(self) -> NDArray[np.float64]:
        """Matrix ``S`` with ``y = y_fixed + S x`` (tied copies follow their masters).

        Returns
        -------
        ndarray, shape (n_full, n_free)
        """
        s = np.zeros((self.n_full, self.n_free))
        starts = [0, *([int(self.offsets[1])] if self.w0 is not None else [])]
        starts += [int(self.offsets[2 + d]) for d in range(len(self.knot_index))]
        for (off, idx, cc), col in zip(self._full_blocks(), starts, strict=True):
            s[off + idx, col + np.arange(idx.size)] = 1.0
            s[off + cc[0], col + cc[1]] = 1.0
        return s

    def fixed_vector(self) -> NDArray[np.float64]:
        """``y_fixed``: the start's raw vector with the free entries zeroed (copies: shifts).

        Returns
        -------
        ndarray, shape (n_full,)
        """
        leaves = [self.cp0, *([] if self.w0 is None else [self.w0]), *self.knots0]
        y = np.concatenate([v.ravel() for v in leaves])
        for off, idx, cc in self._full_blocks():
            y[off + idx] = 0.0
            y[off + cc[0]] = cc[2] if len(cc) > 2 else 0.0  # pyright: ignore[reportGeneralTypeIssues]
        return y

    def position(self, leaf: str, index: Any, *, direction: int = 0) -> int:
        """Position in the full raw vector ``y`` of an entry.

        Parameters
        ----------
        leaf : {"control_points", "weights", "knots"}
        index : int or tuple of int
            Index into that array.
        direction : int
            ``0``/``1`` picks U/V knots of a surface.

        Returns
        -------
        int
        """
        names = ["control_points"] + ([] if self.w0 is None else ["weights"])
        if leaf == "knots":
            j = len(names) + direction
        elif leaf in names:
            j = names.index(leaf)
        else:
            raise ParameterError(
                f"leaf must be 'control_points', 'weights' or 'knots': got {leaf!r}"
            )
        shapes = [self.cp0.shape, *([] if self.w0 is None else [self.w0.shape])]
        shapes += [k.shape for k in self.knots0]
        starts = [0, *([int(self._full_offsets[1])] if self.w0 is not None else [])]
        starts += [int(self._full_offsets[2 + d]) for d in range(len(self.knots0))]
        flat = int(np.ravel_multi_index(tuple(np.atleast_1d(index)), shapes[j]))
        return starts[j] + flat

    def masks(self) -> tuple[NDArray[np.float64], NDArray[np.float64] | None, list[Any]]:
        """Which raw entries move: free ones and their tied copies.

        Returns
        -------
        tuple
            ``(control_points mask, weights mask or None, [knot masks])`` as
            float arrays of the leaves' shapes.
        """

        def one(base: NDArray[np.float64], idx: NDArray[np.intp], cc: _Copies) -> Any:
            m = np.zeros(base.size)
            m[idx] = 1.0
            m[cc[0]] = 1.0
            return m.reshape(base.shape)

        w = None if self.w0 is None else one(self.w0, self.w_index, self.w_copies)
        knots = [
            one(k, i, c)
            for k, i, c in zip(self.knots0, self.knot_index, self.knot_copies, strict=True)
        ]
        return one(self.cp0, self.cp_index, self.cp_copies), w, knots

    # -- hard constraints (Xie & Qin Sec. 5.3) --
    def knot_pairs(self, x: NDArray[np.float64], *, knot_gap: float) -> list[tuple[Any, ...]]:
        """Adjacent knot pairs that involve a free knot, per direction.

        Parameters
        ----------
        x : ndarray, shape (n_free,)
        knot_gap : float
            Smallest gap, relative to the domain length.

        Returns
        -------
        list of tuple
            ``(left, right, gap, floor)`` per direction: ``left`` and ``right``
            are positions in ``x`` (``-1`` for a fixed knot), ``gap`` the
            current ``t_{i+1} - t_i`` and ``floor`` the smallest gap allowed,
            ``min(knot_gap * domain length, initial gap)``.
        """
        out = []
        for d, (k0, idx) in enumerate(zip(self.knots0, self.knot_index, strict=True)):
            pos = np.full(len(k0), -1)
            pos[idx] = np.arange(len(idx)) + int(self.offsets[2 + d])
            k = k0.copy()
            k[idx] = x[self.block(2 + d)]
            involved = (pos[:-1] >= 0) | (pos[1:] >= 0)
            floor = knot_gap_floor(k0, self.degrees[d], knot_gap)
            out.append(
                (pos[:-1][involved], pos[1:][involved], np.diff(k)[involved], floor[involved])
            )
        return out


# -- the spec --
def _check_free(geometry: Any, free: dict[str, Any] | None) -> dict[str, Any]:
    if not isinstance(geometry, Curve | Surface):
        raise ParameterError(f"geometry must be a Curve or Surface: got {type(geometry)}")
    if free is None:
        return {"control_points": True, "weights": True}
    if not isinstance(free, dict) or set(free) - set(_KEYS):
        raise ParameterError(f"free must be None or a dict with keys among {_KEYS}: got {free!r}")
    return {k: (False if v is None else v) for k, v in free.items()}


def _start_arrays(
    geometry: Curve | Surface, wspec: Any
) -> tuple[NDArray[np.float64], NDArray[np.float64] | None, list[NDArray[np.float64]]]:
    """Control points, weights (unit weights for a B-spline with weights freed) and knots."""
    cp = np.asarray(geometry.control_points, dtype=np.float64)
    w = None if geometry.weights is None else np.asarray(geometry.weights, dtype=np.float64)
    if w is None and wspec is not False:
        w = np.ones(cp.shape[:-1])
    if isinstance(geometry, Curve):
        return cp, w, [np.asarray(geometry.knots, dtype=np.float64)]
    return cp, w, [np.asarray(k, dtype=np.float64) for k in geometry.knots]


def _mask(spec: Any, shape: tuple[int, ...], name: str) -> NDArray[np.bool_]:
    """A boolean mask of ``shape`` from True/False, a boolean array (broadcast) or indices."""
    if spec is None or spec is False or spec is True:
        return np.full(shape, bool(spec))
    a = np.asarray(spec)
    if a.dtype == bool:
        try:
            while a.ndim < len(shape):
                a = a[..., None]
            return np.broadcast_to(a, shape).copy()
        except ValueError:
            raise ShapeError(
                f"free[{name!r}] must be True, False, a boolean mask or indices of shape "
                f"{shape}: got a mask of shape {np.shape(spec)}"
            ) from None
    if not np.issubdtype(a.dtype, np.integer):
        raise ParameterError(
            f"free[{name!r}] must be a bool, a boolean mask or integer indices: got {spec!r}"
        )
    m = np.zeros(shape, dtype=bool)
    idx = a.reshape(-1, a.shape[-1]) if a.ndim > 1 else a.reshape(-1, 1)
    if idx.shape[1] > len(shape):
        raise ShapeError(f"free[{name!r}] indices have {idx.shape[1]} components for shape {shape}")
    try:
        for row in idx:
            m[tuple(int(i) for i in row)] = True
    except IndexError:
        raise ShapeError(f"free[{name!r}]: an index is out of range for shape {shape}") from None
    return m


def _knot_specs(spec: Any, is_curve: bool) -> list[Any]:
    """One knot spec per direction (a surface takes one for both or a pair)."""
    if is_curve:
        return [spec]
    pair = (
        isinstance(spec, tuple | list)
        and len(spec) == 2
        and not all(
            isinstance(s, int | np.integer) and not isinstance(s, bool | np.bool_) for s in spec
        )
    )
    if pair:
        return [False if s is None else s for s in spec]
    if spec is True or spec is False or isinstance(spec, str):
        return [spec, spec]
    raise ShapeError(
        f"free['knots'] of a surface must be True, False, 'interior', 'all' or a pair of "
        f"specs: got {spec!r}"
    )


def _knot_mask(spec: Any, knots: NDArray[np.float64], degree: int, name: str) -> NDArray[np.bool_]:
    """Free knots; the end knots only with ``"all"``."""
    n = knots.size
    if isinstance(spec, str):
        if spec == "all":
            return np.ones(n, dtype=bool)
        if spec != "interior":
            raise ParameterError(
                f"free[{name!r}] must be 'interior', 'all', a bool, a mask or indices: got {spec!r}"
            )
        spec = True
    m = _mask(spec, (n,), name)
    m[: degree + 1] = False
    m[n - degree - 1 :] = False
    return m


# -- cyclic (periodic) ties --
def _period_count(knots: NDArray[np.float64], degree: int) -> int:
    """``L``, the knots of one period of a periodic direction."""
    cs = cyclic_structure(knots, degree)
    assert cs is not None
    return cs[0]


def _cyclic_directions(
    spec: bool | tuple[bool, ...] | None, geometry: Any, nd: int
) -> tuple[bool, ...]:
    """Which directions are closed: the geometry's ``is_periodic``, or given and checked."""
    periodic = geometry.is_periodic
    found = [bool(periodic)] if isinstance(periodic, bool) else [bool(f) for f in periodic]
    if spec is None:
        return tuple(found)
    want = (bool(spec),) * nd if isinstance(spec, bool) else tuple(bool(c) for c in spec)
    if len(want) != nd:
        raise ShapeError(f"cyclic must be a bool or {nd} bools: got {spec!r}")
    for d, (c, f) in enumerate(zip(want, found, strict=True)):
        if c and not f:
            raise ParameterError(
                f"cyclic[{d}]=True but direction {d} is not periodic (is_periodic): its knots "
                "must satisfy knots[i + L] - knots[i] = period and its last rows of control "
                "points and weights must repeat the first (gnurbs.periodic_surface)"
            )
    return want


def _master_grid(grid: tuple[int, ...], period: tuple[int, ...]) -> NDArray[np.intp]:
    """Flat index of the master (original) control point of every grid point."""
    axes = [np.arange(n) % L if L else np.arange(n) for n, L in zip(grid, period, strict=True)]
    mesh = np.meshgrid(*axes, indexing="ij")
    return np.ravel_multi_index(tuple(mesh), grid).reshape(grid)


def _tie_mask(mask: NDArray[np.bool_], master: NDArray[np.intp]) -> NDArray[np.bool_]:
    """Free masters: a master is free when it or any of its copies is marked free."""
    out = np.zeros(mask.size, dtype=bool)
    out[master.ravel()[mask.ravel()]] = True
    return out.reshape(mask.shape)


def _ties(
    master_free: NDArray[np.bool_], master: NDArray[np.intp]
) -> tuple[NDArray[np.intp], tuple[NDArray[np.intp], NDArray[np.intp]]]:
    """Raw flat indices of the free masters, and ``(copy index, master position)`` of copies."""
    m = master.ravel()
    is_master = m == np.arange(m.size)
    free_pts = np.flatnonzero(master_free.ravel() & is_master)
    copy_pts = np.flatnonzero(~is_master & master_free.ravel()[m])
    pos = np.full(m.size, -1)
    pos[free_pts] = np.arange(len(free_pts))
    return free_pts, (copy_pts, pos[m[copy_pts]])


def _knot_copies(
    knots: NDArray[np.float64], idx: NDArray[np.intp], period: int, degree: int
) -> tuple[NDArray[np.intp], NDArray[np.intp], NDArray[np.float64]]:
    """``(copy index, master position, shift)`` of the knots tied to free knots ``idx``.

    In a cyclic direction with ``L = period`` distinct rows, knot ``m + kL`` is
    ``knots[m] + kT``; ``T`` is the domain length.
    """
    empty = np.zeros(0, dtype=np.intp)
    if not period or not len(idx):
        return empty, empty, np.zeros(0)
    n_k = len(knots)
    t_len = float(knots[n_k - degree - 1] - knots[degree])
    rows, src, shift = [], [], []
    for j, m in enumerate(idx):
        for k in range(-(m // period) - 1, (n_k - m) // period + 2):
            i = m + k * period
            if k != 0 and 0 <= i < n_k:
                rows.append(i)
                src.append(j)
                shift.append(k * t_len)
    return np.asarray(rows, dtype=np.intp), np.asarray(src, dtype=np.intp), np.asarray(shift)
