"""Host (NumPy) evaluation kernels behind ``Curve`` and ``Surface``.

These are the fast paths for concrete float64 inputs. The reference
implementation is the array-namespace-generic code in :mod:`gnurbs.curve`
and :mod:`gnurbs.surface` (also used, with ``jax.numpy``, for differentiable
evaluation); tests check that both agree.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def curve_hders(knots: Any, degree: int, h: Any, u: Any, n_derivs: int) -> Any:
    """Homogeneous curve derivatives, shape ``(n_derivs + 1, m, c)``."""
    from .curve import _curve_hders

    return _curve_hders(knots, degree, h, u, n_derivs, np)


def surface_hders(ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int) -> Any:
    """Homogeneous surface derivatives at paired parameters, ``(n+1, n+1, m, c)``."""
    from .surface import _surface_hders

    return _surface_hders(ku, kv, p, q, h, u, v, n, np)


def grid_hders(ku: Any, kv: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int) -> Any:
    """Homogeneous surface derivatives on a grid, ``(n+1, n+1, m_u, m_v, c)``."""
    from .surface import _grid_hders

    return _grid_hders(ku, kv, p, q, h, u, v, n, np)
