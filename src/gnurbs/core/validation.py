"""Validation at the public boundary, and host/traced dispatch helpers."""

from __future__ import annotations

from typing import Any

import numpy as np
from jax.core import Tracer
from numpy.typing import NDArray

from .._errors import ControlPointError, ShapeError, WeightError
from .._guards import real_array

__all__ = ["is_traced", "as_control_points", "as_weights", "frozen"]


def is_traced(*values: Any) -> bool:
    """True when any value is a JAX tracer (inside ``jit``, ``grad``, ``vmap``...).

    Parameters
    ----------
    *values : object

    Returns
    -------
    bool
    """
    return any(isinstance(v, Tracer) for v in values)


def frozen(a: NDArray[Any]) -> NDArray[Any]:
    """Mark a NumPy array read-only and return it.

    Parameters
    ----------
    a : ndarray

    Returns
    -------
    ndarray
        ``a`` itself, now read-only.
    """
    a.setflags(write=False)
    return a


def as_control_points(
    control_points: Any, *, grid_ndim: int, name: str = "control_points"
) -> NDArray[np.float64]:
    """Float64 copy of control points of shape ``grid + (dim,)``, checked finite.

    Parameters
    ----------
    control_points : array_like
    grid_ndim : int
        1 for a curve, 2 for a surface.
    name : str
        Argument name used in messages.

    Returns
    -------
    ndarray, shape grid + (dim,)
        Read-only float64.
    """
    p = np.array(real_array(control_points, name, error=ControlPointError, finite=False))
    if p.ndim != grid_ndim + 1:
        shape = "(n_ctrl, dim)" if grid_ndim == 1 else "(n_u, n_v, dim)"
        raise ControlPointError(f"{name} must have shape {shape}: got shape {p.shape}")
    if p.shape[-1] < 1:
        raise ControlPointError(f"{name} must have at least one coordinate: got shape {p.shape}")
    bad = np.argwhere(~np.isfinite(p))
    if bad.size:
        idx = tuple(int(i) for i in bad[0])
        raise ControlPointError(f"{name} must be finite: {name}[{idx}]={p[idx]}")
    return frozen(p)


def as_weights(
    weights: Any, control_points: NDArray[np.float64], *, name: str = "weights"
) -> NDArray[np.float64] | None:
    """Float64 copy of weights, shape ``grid`` (NURBS) or ``grid + (dim,)`` (GNURBS).

    Raises :class:`WeightError` for NaN, infinite, zero or negative weights and
    :class:`ShapeError` when the shape fits neither form.

    Parameters
    ----------
    weights : array_like or None
    control_points : ndarray, shape grid + (dim,)
    name : str
        Argument name used in messages.

    Returns
    -------
    ndarray or None
        Read-only float64; None for a B-spline.
    """
    if weights is None:
        return None
    w = np.array(real_array(weights, name, error=WeightError, finite=False))
    grid = control_points.shape[:-1]
    if w.shape != grid and w.shape != control_points.shape:
        raise ShapeError(
            f"{name} must have shape {grid} (NURBS) or {control_points.shape} (GNURBS, one "
            f"weight per coordinate) to match control_points: got shape {w.shape}"
        )
    bad = np.argwhere(~(np.isfinite(w) & (w > 0)))
    if bad.size:
        idx = tuple(int(i) for i in bad[0])
        raise WeightError(f"{name} must be finite and positive: {name}[{idx}]={w[idx]}")
    # The homogeneous form W * P must be finite (docs/limits.md): a common factor of the
    # weights (per column for a GNURBS) leaves the geometry unchanged, so scale them down.
    with np.errstate(over="ignore"):
        wp = (w[..., None] if w.shape == grid else w) * control_points
    bad = np.argwhere(~np.isfinite(wp))
    if bad.size:
        idx = tuple(int(i) for i in bad[0])
        raise WeightError(
            f"{name} times control_points overflows float64 at {idx}: "
            f"{float(w[idx[: w.ndim]])} * {float(control_points[idx])} (divide the weights by a "
            "common factor: that leaves the geometry unchanged)"
        )
    return frozen(w)
