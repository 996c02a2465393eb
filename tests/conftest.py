"""Shared pytest configuration.

Hypothesis profiles: ``ci`` (derandomized, no deadline) is loaded when the
``CI`` environment variable is set to anything but ``""``, ``0`` or ``false``,
so CI runs are reproducible; locally hypothesis keeps its defaults (tests set
their own ``@settings`` anyway).

JAX's persistent compilation cache is pointed at ``.pytest_cache/jax`` (unless
the environment configured one), so an energy that several tests or xdist
workers compile is compiled once per run (and once per checkout across runs;
CI starts from an empty one). Compilation is most of the suite's CPU time
(measured per test: XLA's backend compile dominates the energy, optimizer
and sculpting tests); the tests' own one-off jits use
:func:`compile_options.quick_jit`.
"""

from __future__ import annotations

import os
from pathlib import Path

import jax
from hypothesis import settings

# Share compiled JAX code between tests and xdist workers of one run (and between runs of a
# checkout): identical energies traced by different tests compile once.
if not jax.config.jax_compilation_cache_dir:
    jax.config.update(
        "jax_compilation_cache_dir",
        str(Path(__file__).resolve().parent.parent / ".pytest_cache" / "jax"),
    )
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.0)

settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)

if os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no"):
    settings.load_profile("ci")
