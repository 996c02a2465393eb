"""What :class:`~gnurbs.Curve` and :class:`~gnurbs.Surface` share.

Helpers on either class (duck-typed on ``control_points``, ``weights`` and the
cached homogeneous array ``_h`` and seams ``_seam``): the cached homogeneous
coefficients, read-only ownership of kernel results, and the periodic seams
(:mod:`gnurbs.algorithms.periodic`) kept on host data and through pytrees.
"""

from __future__ import annotations

from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from numpy.typing import NDArray

from ..algorithms import periodic as _periodic
from .homogeneous import to_homogeneous
from .validation import frozen, is_traced

__all__ = ["owned", "homogeneous_of", "np_or_none", "seams_of", "aux_seams", "keep_seams"]


def owned(a: Any) -> NDArray[np.float64]:
    """A read-only float64 array that no caller can mutate: ``a`` itself when it is a
    fresh float64 result of a kernel (not user input), else a copy."""
    if isinstance(a, np.ndarray) and a.dtype == np.float64:
        out = a.view()
        out.setflags(write=False)
        return out
    return frozen(np.array(a, dtype=np.float64))


def homogeneous_of(obj: Any) -> Any:
    """``[w P, w]`` of a curve or surface; computed once for host (NumPy) geometry."""
    h = obj._h
    if h is not None:
        return h
    if is_traced(obj.control_points, obj.weights):
        return to_homogeneous(obj.control_points, obj.weights, jnp)
    h = to_homogeneous(np.asarray(obj.control_points), np_or_none(obj.weights), np)
    if h is not obj.control_points:
        h.setflags(write=False)
    if isinstance(obj.control_points, np.ndarray):
        object.__setattr__(obj, "_h", h)
    return h


def np_or_none(w: Any) -> Any:
    """``None`` or ``w`` as a NumPy array."""
    return None if w is None else np.asarray(w)


def seams_of(obj: Any, degrees: tuple[int, ...], knots: tuple[Any, ...]) -> tuple[Any, ...]:
    """Per direction the :class:`~gnurbs.algorithms.periodic.Seam` or None, cached on host data.

    Traced control points with concrete knots: the knots' structure alone (the
    rows cannot be compared); traced knots: None.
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
    h = cp
    out = tuple(
        _periodic.seam(p, np.asarray(k), h, axis=ax)
        for ax, (p, k) in enumerate(zip(degrees, knots, strict=True))
    )
    if isinstance(obj.control_points, np.ndarray):
        object.__setattr__(obj, "_seam", out)
    return out


def aux_seams(obj: Any, degrees: tuple[int, ...], knots: tuple[Any, ...]) -> tuple[Any, ...]:
    """The seams recorded in the pytree structure: None where they cannot be told (pytrees
    of other shapes that JAX builds from a geometry's structure, e.g. Jacobians)."""
    try:
        return seams_of(obj, degrees, knots)
    except (ValueError, TypeError, IndexError):
        return (None,) * len(degrees)


def keep_seams(obj: Any, seams: Any, children: Any) -> None:
    """Traced leaves carry the periodicity of the geometry they were flattened from."""
    if is_traced(*jax.tree_util.tree_leaves(children)):
        object.__setattr__(obj, "_seam", seams)
