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
"""

from __future__ import annotations

from typing import Any

import jax.numpy as jnp
import numpy as np
from numpy.typing import NDArray

from .._errors import ParameterError, ShapeError
from .._validation import frozen

__all__ = ["Freedom"]

_KEYS = ("control_points", "weights", "knots")


def _is_curve(geometry: Any) -> bool:
    from ..curve import Curve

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
    """

    def __init__(self, geometry: Any, free: dict[str, Any] | None) -> None:
        from ..curve import Curve
        from ..surface import Surface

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
        cm = _mask(free.get("control_points", False), grid, "control_points")
        self.cp_index = np.flatnonzero(np.broadcast_to(cm[..., None], cp.shape))
        if w is None:
            self.w_index = np.zeros(0, dtype=np.intp)
        else:
            wm = _mask(wspec, grid, "weights")
            if w.ndim == cp.ndim:  # GNURBS: every column of a masked control point
                wm = np.broadcast_to(wm[..., None], (*grid, dim))
            self.w_index = np.flatnonzero(wm)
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
        def put(base: NDArray[np.float64], idx: NDArray[np.intp], vals: Any) -> Any:
            if xp is np:
                out = base.ravel().copy()
                out[idx] = vals
                return out.reshape(base.shape)
            return jnp.asarray(base).ravel().at[idx].set(vals).reshape(base.shape)

        cp = put(self.cp0, self.cp_index, x[self.block(0)])
        w = None if self.w0 is None else put(self.w0, self.w_index, x[self.block(1)])
        knots = [
            put(k, idx, x[self.block(2 + d)])
            for d, (k, idx) in enumerate(zip(self.knots0, self.knot_index, strict=True))
        ]
        return cp, w, knots

    def _build_np(self, cp: Any, w: Any, knots: list[Any]) -> Any:
        from ..curve import Curve
        from ..surface import Surface

        cp = frozen(np.array(cp, dtype=np.float64))
        w = None if w is None else frozen(np.array(w, dtype=np.float64))
        knots = [frozen(np.array(k, dtype=np.float64)) for k in knots]
        if self.is_curve:
            return Curve._make(self.degrees[0], knots[0], cp, w)
        return Surface._make((self.degrees[0], self.degrees[1]), tuple(knots), cp, w)

    def unpack(self, x: Any) -> Any:
        """Geometry with free variables ``x`` (``jax.numpy``, traceable, differentiable)."""
        from ..curve import Curve
        from ..surface import Surface

        cp, w, knots = self._arrays(jnp.asarray(x), jnp)
        if self.is_curve:
            return Curve._make(self.degrees[0], knots[0], cp, w)
        return Surface._make((self.degrees[0], self.degrees[1]), tuple(knots), cp, w)

    def unpack_np(self, x: NDArray[np.float64]) -> Any:
        """Geometry with free variables ``x`` as NumPy arrays (no validation)."""
        return self._build_np(*self._arrays(np.asarray(x, dtype=np.float64), np))

    def finish(self, x: NDArray[np.float64]) -> Any:
        """Validated geometry (public constructor) with free variables ``x``."""
        from ..curve import Curve
        from ..surface import Surface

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
