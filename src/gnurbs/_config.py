"""Float64 policy.

gnurbs computes in float64 everywhere. NumPy kernels use float64 arrays
explicitly. For JAX, importing :mod:`gnurbs` enables JAX's 64-bit mode
(``jax.config.update("jax_enable_x64", True)``): without it every traced
array would silently be float32, gradients with respect to knots would lose
half their digits, and the library's guarantee "exact to rounding" would be
false. This is the one process-wide setting gnurbs changes, and it changes it
once, at import; a user who needs 32-bit JAX elsewhere in the same process
cannot mix it with gnurbs. :func:`ensure_x64` is called again by every JAX
entry point, so a user who disables x64 after importing gnurbs gets it
re-enabled (never silently float32 results).
"""

from __future__ import annotations

import jax

__all__ = ["ensure_x64"]


def ensure_x64() -> None:
    """Enable JAX 64-bit mode if it is off (idempotent, cheap)."""
    if not jax.config.read("jax_enable_x64"):
        jax.config.update("jax_enable_x64", True)


ensure_x64()
