"""Free variables of a curve or surface as one flat vector (Xie & Qin 2001, Sec. 3.4, 6.1).

``free`` says which entries of a geometry the optimizer may move::

    {"control_points": True | mask, "weights": True | mask, "knots": True | mask}

A missing key means fixed; ``free=None`` frees control points and weights.
Masks are boolean, per control point for control points and weights (shape
``(n_ctrl,)`` or ``(n_u, n_v)``; a GNURBS frees all weight columns of a masked
control point) and per knot for knots (shape ``(n_knots,)``, or a pair of such
masks for a surface; ``True`` frees every interior knot in both directions).

The end knots, the first and last ``degree + 1`` of each knot vector (they
carry the clamping and the domain), are never free: a mask that frees them is
silently restricted to the interior knots. A B-spline whose weights are freed
becomes a NURBS with unit weights.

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
with them and the geometry stays closed with its continuity at the seam.
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np
from numpy.typing import NDArray

from .._errors import ParameterError, ShapeError
from ..core.validation import frozen

__all__ = ["Freedom"]

_KEYS = ("control_points", "weights", "knots")


def _is_curve(geometry: Any) -> bool:
    from ..core.curve import Curve

    return isinstance(geometry, Curve)


def _mask(spec: Any, shape: tuple[int, ...], name: str) -> NDArray[np.bool_]:
    if spec is True or spec is False:
        return np.full(shape, bool(spec))
    m = np.asarray(spec)
    if m.dtype != np.bool_ or m.shape != shape:
        raise ShapeError(
            f"free[{name!r}] must be True, False or a boolean mask of shape {shape}: got "
            f"{'dtype ' + str(m.dtype) if m.dtype != np.bool_ else 'shape ' + str(m.shape)}"
        )
    return m.copy()


class Freedom:
    """Map between a geometry and the vector of its free variables.

    Parameters
    ----------
    geometry : Curve or Surface
    free : dict or None
        See the module docstring.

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
    """

    def __init__(
        self,
        geometry: Any,
        free: dict[str, Any] | None,
        *,
        cyclic: bool | tuple[bool, ...] | None = None,
    ) -> None:
        from ..core.curve import Curve
        from ..core.surface import Surface

        if not isinstance(geometry, Curve | Surface):
            raise ParameterError(f"geometry must be a Curve or Surface: got {type(geometry)}")
        if free is None:
            free = {"control_points": True, "weights": True}
        if not isinstance(free, dict) or set(free) - set(_KEYS):
            raise ParameterError(
                f"free must be None or a dict with keys among {_KEYS}: got {free!r}"
            )
        self.is_curve = _is_curve(geometry)
        cp = np.asarray(geometry.control_points, dtype=np.float64)
        w = None if geometry.weights is None else np.asarray(geometry.weights, dtype=np.float64)
        wspec = free.get("weights", False)
        if w is None and wspec is not False:
            w = np.ones(cp.shape[:-1])
        knots = (
            [np.asarray(geometry.knots, dtype=np.float64)]
            if self.is_curve
            else [np.asarray(k, dtype=np.float64) for k in geometry.knots]
        )
        self.degrees: tuple[int, ...] = (
            (geometry.degree,) if isinstance(geometry, Curve) else tuple(geometry.degrees)
        )
        self.cp0, self.w0, self.knots0 = cp, w, knots
        self.geometry = self._build_np(cp, w, knots)
        grid = cp.shape[:-1]
        dim = cp.shape[-1]
        self.cyclic = _cyclic_directions(cyclic, geometry, len(self.degrees))
        self.period = tuple(
            _period_count(knots[d], self.degrees[d]) if c else 0 for d, c in enumerate(self.cyclic)
        )
        from ..algorithms.periodic import knot_seam

        # the ties keep the cyclic directions periodic: traced geometry knows it (and wraps u)
        self.seams = tuple(
            knot_seam(self.degrees[d], knots[d], cp.shape[d]) if c else None
            for d, c in enumerate(self.cyclic)
        )
        master = _master_grid(grid, self.period)
        cm = _tie_mask(_mask(free.get("control_points", False), grid, "control_points"), master)
        self.cp_index, self.cp_copies = _ties(cm, master, dim)
        if w is None:
            self.w_index = np.zeros(0, dtype=np.intp)
            self.w_copies = (np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp))
        else:
            wm = _tie_mask(_mask(wspec, grid, "weights"), master)
            # GNURBS: every column of a masked control point
            self.w_index, self.w_copies = _ties(wm, master, dim if w.ndim == cp.ndim else 0)
        kspec = free.get("knots", False)
        if self.is_curve or kspec is True or kspec is False:
            kspecs = [kspec] * len(knots) if not self.is_curve else [kspec]
        else:
            if not isinstance(kspec, tuple | list) or len(kspec) != 2:
                raise ShapeError(
                    f"free['knots'] of a surface must be True, False or a pair of masks: got "
                    f"{kspec!r}"
                )
            kspecs = list(kspec)
        self.knot_index = []
        for d, (k, spec) in enumerate(zip(knots, kspecs, strict=True)):
            km = _mask(spec, k.shape, "knots" if self.is_curve else f"knots[{d}]")
            p = self.degrees[d]
            km[: p + 1] = False
            km[len(k) - p - 1 :] = False
            self.knot_index.append(np.flatnonzero(km))
        self.knot_copies = [
            _knot_copies(k, idx, self.period[d], self.degrees[d])
            for d, (k, idx) in enumerate(zip(knots, self.knot_index, strict=True))
        ]
        sizes = [len(self.cp_index), len(self.w_index), *(len(i) for i in self.knot_index)]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.n_free = int(self.offsets[-1])
        self.kind = np.concatenate(
            [np.full(s, min(j, 1) if j < 2 else j, dtype=int) for j, s in enumerate(sizes)]
        )

    # -- slices of x --
    def block(self, j: int) -> slice:
        """Slice of ``x`` for block ``j`` (0 control points, 1 weights, 2 + d knots)."""
        return slice(int(self.offsets[j]), int(self.offsets[j + 1]))

    def pack(self, geometry: Any) -> NDArray[np.float64]:
        """Free variables of ``geometry`` (same structure as the start), shape ``(n_free,)``."""
        cp = np.asarray(geometry.control_points, dtype=np.float64).ravel()
        parts = [cp[self.cp_index]]
        if self.w0 is not None:
            w = self.w0 if geometry.weights is None else np.asarray(geometry.weights)
            parts.append(np.asarray(w, dtype=np.float64).ravel()[self.w_index])
        else:
            parts.append(np.zeros(0))
        ks = [geometry.knots] if self.is_curve else list(geometry.knots)
        for k, idx in zip(ks, self.knot_index, strict=True):
            parts.append(np.asarray(k, dtype=np.float64)[idx])
        return np.concatenate(parts)

    def _arrays(self, x: Any, xp: Any) -> tuple[Any, Any, list[Any]]:
        def put(
            base: NDArray[np.float64],
            idx: NDArray[np.intp],
            copies: tuple[NDArray[Any], ...],
            vals: Any,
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

        ``grads = (d/d control_points, d/d weights or None, d/d knots...)``; a
        tied copy adds its gradient to its master's.
        """
        gcp, gw, *gk = grads

        def one(g: Any, idx: NDArray[np.intp], copies: tuple[NDArray[Any], ...]) -> Any:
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

    def _build_np(self, cp: Any, w: Any, knots: list[Any]) -> Any:
        from ..core.curve import Curve
        from ..core.surface import Surface

        cp = frozen(np.array(cp, dtype=np.float64))
        w = None if w is None else frozen(np.array(w, dtype=np.float64))
        knots = [frozen(np.array(k, dtype=np.float64)) for k in knots]
        if self.is_curve:
            return Curve._make(self.degrees[0], knots[0], cp, w)
        return Surface._make((self.degrees[0], self.degrees[1]), tuple(knots), cp, w)

    def unpack(self, x: Any) -> Any:
        """Geometry with free variables ``x`` (``jax.numpy``, traceable, differentiable)."""
        from ..core.curve import Curve
        from ..core.surface import Surface

        cp, w, knots = self._arrays(jnp.asarray(x), jnp)
        if self.is_curve:
            return Curve._make(self.degrees[0], knots[0], cp, w, seams=self.seams)
        degrees = (self.degrees[0], self.degrees[1])
        return Surface._make(degrees, tuple(knots), cp, w, seams=self.seams)

    def unpack_np(self, x: NDArray[np.float64]) -> Any:
        """Geometry with free variables ``x`` as NumPy arrays (no validation)."""
        return self._build_np(*self._arrays(np.asarray(x, dtype=np.float64), np))

    def finish(self, x: NDArray[np.float64]) -> Any:
        """Validated geometry (public constructor) with free variables ``x``."""
        from ..core.curve import Curve
        from ..core.surface import Surface

        cp, w, knots = self._arrays(np.asarray(x, dtype=np.float64), np)
        if self.is_curve:
            return Curve(self.degrees[0], knots[0], cp, w)
        return Surface((self.degrees[0], self.degrees[1]), (knots[0], knots[1]), cp, w)

    # -- hard constraints (Xie & Qin Sec. 5.3) --
    def knot_pairs(self, x: NDArray[np.float64], *, knot_gap: float) -> list[tuple[Any, ...]]:
        """Adjacent knot pairs that involve a free knot, per direction.

        Returns a list of ``(left, right, gap, floor)`` per direction: ``left``
        and ``right`` are positions in ``x`` (``-1`` for a fixed knot), ``gap``
        the current ``t_{i+1} - t_i`` and ``floor`` the smallest gap allowed,
        ``min(knot_gap * domain length, initial gap)``.
        """
        out = []
        for d, (k0, idx) in enumerate(zip(self.knots0, self.knot_index, strict=True)):
            pos = np.full(len(k0), -1)
            pos[idx] = np.arange(len(idx)) + int(self.offsets[2 + d])
            k = k0.copy()
            k[idx] = x[self.block(2 + d)]
            involved = (pos[:-1] >= 0) | (pos[1:] >= 0)
            p = self.degrees[d]
            length = k0[len(k0) - p - 1] - k0[p]
            g0 = np.diff(k0)
            floor = np.minimum(knot_gap * length, g0)
            out.append(
                (pos[:-1][involved], pos[1:][involved], np.diff(k)[involved], floor[involved])
            )
        return out


# -- cyclic (periodic) ties --
def _period_count(knots: NDArray[np.float64], degree: int) -> int:
    """``L``, the knots of one period of a periodic direction."""
    from ..core.knots import cyclic_structure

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
    master_free: NDArray[np.bool_], master: NDArray[np.intp], dim: int
) -> tuple[NDArray[np.intp], tuple[NDArray[np.intp], NDArray[np.intp]]]:
    """Raw flat indices of the free masters, and ``(copy index, master position)`` of copies.

    ``dim > 0`` expands per-point indices to ``dim`` coordinates (C order).
    """
    m = master.ravel()
    is_master = m == np.arange(m.size)
    free_pts = np.flatnonzero(master_free.ravel() & is_master)
    copy_pts = np.flatnonzero(~is_master & master_free.ravel()[m])
    pos = np.full(m.size, -1)
    pos[free_pts] = np.arange(len(free_pts))
    src = pos[m[copy_pts]]
    if dim:
        c = np.arange(dim)
        free_idx = (free_pts[:, None] * dim + c).ravel()
        copy_idx = (copy_pts[:, None] * dim + c).ravel()
        src = (src[:, None] * dim + c).ravel()
        return free_idx, (copy_idx, src)
    return free_pts, (copy_pts, src)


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
