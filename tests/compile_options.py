"""``quick_jit``: ``jax.jit`` for the tests' own one-off compilations, at XLA optimization level 0.

A test that compiles a large function (a three-way gradient check of ten
energies at once) and evaluates it a few times spends its time in XLA's LLVM
backend. Level 0 halves that and slows the compiled code by ~10x, measured on
the torus's curvature variation (value and gradient, 9 x 9 bicubic): compile
8.1 -> 4.2 s CPU, one evaluation 3.2 -> 32 ms. So it is used only where a
function is evaluated a handful of times, never for optimizations (the
library's own jits keep XLA's defaults). The numbers compared are the same
float64 operations; every tolerance is unchanged.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import jax

from gnurbs.energy.compiled import compile_options

QUICK = compile_options(0)
"""The library's own fast-compile options (:func:`gnurbs.energy.compiled.compile_options`):
level 0 and, on CPU, XLA's classic loop emitters (the jacfwd of the seven surface energies of
``tests/energy/test_energy_gradients.py`` compiles in 2.7 s CPU with them, 6.2 s without)."""


def quick_jit(fun: Callable[..., Any]) -> Any:
    """``jax.jit(fun)`` compiled with :data:`QUICK` (XLA backend optimization level 0)."""
    return jax.jit(fun, compiler_options=QUICK)
