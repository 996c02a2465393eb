"""Float64 policy.

gnurbs computes in float64 everywhere. NumPy kernels (every call on concrete
arrays) use float64 arrays explicitly, whatever JAX's settings. For JAX,
importing :mod:`gnurbs` enables JAX's 64-bit mode
(``jax.config.update("jax_enable_x64", True)``): without it every traced
array would silently be float32, gradients with respect to knots would lose
half their digits, and "exact to rounding" would be false. This is the one
process-wide setting gnurbs changes, once, at import.

A user who switches x64 off again after importing gnurbs cannot get float64
from a trace: ``jit`` and ``grad`` have already converted their inputs to
float32 before gnurbs code runs. Rather than return float32 silently, the
traced entry points call :func:`require_x64`, which raises
:class:`PrecisionError` naming the setting.
"""

from __future__ import annotations

import os
from pathlib import Path

import jax

from ._errors import GnurbsError

__all__ = ["ensure_x64", "require_x64", "PrecisionError", "enable_compilation_cache"]


class PrecisionError(GnurbsError):
    """JAX's 64-bit mode was switched off after gnurbs enabled it."""


def ensure_x64() -> None:
    """Enable JAX 64-bit mode if it is off (idempotent, cheap)."""
    if not jax.config.read("jax_enable_x64"):
        jax.config.update("jax_enable_x64", True)


def require_x64() -> None:
    """Raise :class:`PrecisionError` when JAX's 64-bit mode is off (called while tracing)."""
    if not jax.config.read("jax_enable_x64"):
        raise PrecisionError(
            "jax_enable_x64 must be True for traced gnurbs evaluation (gnurbs enables it on "
            "import; it was switched off later, so jit/grad would run in float32): call "
            'jax.config.update("jax_enable_x64", True)'
        )


def enable_compilation_cache(path: str | os.PathLike[str] | None = None) -> Path | None:
    """Turn on JAX's persistent compilation cache (opt-in; the ``gnurbs`` commands call it).

    Compiling an energy's gradient (curvature variation of a surface: a few
    seconds) dominates short optimizations; with the cache a second process
    reuses the compiled code. Every program is kept, however fast it compiled:
    the energies compile in several small stages
    (:mod:`gnurbs.energy.staging`), each well under a second. gnurbs never
    turns it on at import. Does nothing when the user already configured a
    cache directory.

    Parameters
    ----------
    path : path-like, optional
        Cache directory; default ``$GNURBS_CACHE_DIR`` or
        ``$XDG_CACHE_HOME/gnurbs/jax`` (``~/.cache/gnurbs/jax``).

    Returns
    -------
    Path or None
        The directory in use, ``None`` when it cannot be created.
    """
    current = getattr(jax.config, "jax_compilation_cache_dir", None)
    if current:
        return Path(current)
    if path is None:
        env = os.environ.get("GNURBS_CACHE_DIR")
        base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        path = env or os.path.join(base, "gnurbs", "jax")
    p = Path(path)
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    jax.config.update("jax_compilation_cache_dir", str(p))
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.0)
    return p


ensure_x64()
