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

Every XLA compile of the run uses the CPU backend's classic loop emitters
(``--xla_cpu_use_fusion_emitters=false`` added to ``XLA_FLAGS`` before JAX starts its
backend, inherited by the lab processes the tests start): the library's own staged programs
use them already (:func:`gnurbs.energy.compiled.compile_options`), and the eager operations
(``energy.measure``, the fuzz sweeps) then compile in half the time with the same arithmetic
(tests/energy/test_measure.py, test_hardening.py and test_fuzz_api.py: XLA compile 44.3 ->
22.2 s, CPU 64.9 -> 42.2 s, benchmarks/pytest_profile.py, empty caches).

Numba kernels (``cache=True``) are compiled once per run, not once per xdist
worker: :func:`_compile_numba_once` makes a worker that needs a kernel another
worker is compiling wait for it and load numba's cache file (measured on main
at 9ebac7b: both workers compiled the same ``to_nurbs`` / removal / Bezier
kernels side by side in their first minute, 84 and 105 s wall).
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import threading
import time
from pathlib import Path

import pytest
from hypothesis import settings

_CLASSIC = "--xla_cpu_use_fusion_emitters=false"
if _CLASSIC.split("=")[0] not in os.environ.get("XLA_FLAGS", ""):
    os.environ["XLA_FLAGS"] = (os.environ.get("XLA_FLAGS", "") + " " + _CLASSIC).strip()

import jax  # noqa: E402  (after XLA_FLAGS: the backend reads them when it starts)

_ROOT = Path(__file__).resolve().parent.parent

# Share compiled JAX code between tests and xdist workers of one run (and between runs of a
# checkout): identical energies traced by different tests compile once.
if not jax.config.jax_compilation_cache_dir:
    jax.config.update(
        "jax_compilation_cache_dir",
        str(_ROOT / ".pytest_cache" / "jax"),
    )
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.0)


def _compile_numba_once(lock_dir: Path, *, wait_s: float = 300.0) -> None:
    """Serialize each numba kernel's compilation across processes with a lock file.

    Numba's ``Dispatcher.compile`` first tries the on-disk cache, then compiles
    and saves it; holding a per-kernel-and-signature ``flock`` around it means the
    second worker finds the first one's cache file. Only dispatchers with a disk
    cache (``cache=True``) take the lock; a lock not granted within ``wait_s``
    seconds is skipped (the kernel then compiles as before). The compiled code is
    the same either way.
    """
    try:
        from numba.core.caching import FunctionCache
        from numba.core.dispatcher import Dispatcher
    except ImportError:  # numba is optional
        return
    if getattr(Dispatcher.compile, "_gnurbs_once", False):
        return
    original = Dispatcher.compile
    held = threading.local()

    def compile_once(self, sig):
        if not isinstance(self._cache, FunctionCache):
            return original(self, sig)
        key = f"{self.py_func.__module__}.{self.py_func.__qualname__}:{sig}"
        mine = held.__dict__.setdefault("keys", set())
        if key in mine:  # recursion within this process
            return original(self, sig)
        lock_dir.mkdir(parents=True, exist_ok=True)
        path = lock_dir / (hashlib.sha1(key.encode()).hexdigest() + ".lock")
        with open(path, "w") as f:
            deadline = time.monotonic() + wait_s
            locked = False
            while not locked and time.monotonic() < deadline:
                try:
                    fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
                    locked = True
                except BlockingIOError:
                    time.sleep(0.05)
            mine.add(key)
            try:
                return original(self, sig)
            finally:
                mine.discard(key)
                if locked:
                    fcntl.flock(f, fcntl.LOCK_UN)

    compile_once._gnurbs_once = True  # type: ignore[attr-defined]
    Dispatcher.compile = compile_once


_compile_numba_once(_ROOT / ".pytest_cache" / "numba-locks")

settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True)

if os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no"):
    settings.load_profile("ci")


_IN_CI = os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    """In CI, a test skipped because a module could not be imported fails the run.

    The ``[test]`` extra installs every peer the tests use; a skip by
    ``pytest.importorskip`` in CI means a test silently stopped running (the lab's
    server tests once skipped on ``httpx`` while starlette's TestClient had moved
    to ``httpx2``).
    """
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if not _IN_CI or reporter is None:
        return
    missing = sorted(
        {
            str(r.longrepr[2]) if isinstance(r.longrepr, tuple) else str(r.longrepr)
            for r in reporter.stats.get("skipped", [])
            if "could not import" in str(r.longrepr)
        }
    )
    if missing:
        reporter.write_line(
            "tests skipped for a missing module in CI: " + "; ".join(missing), red=True
        )
        session.exitstatus = pytest.ExitCode.TESTS_FAILED
