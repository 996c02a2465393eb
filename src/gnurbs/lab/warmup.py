"""The lab's background compilation, in a separate low-priority process.

Compiling a document's drag and curvature-variation energy (JAX tracing, XLA's
LLVM) takes seconds of CPU. Run in a thread of the server, it holds the GIL
while it traces and its compile threads compete with the browser for the
cores, so a control-point drag made meanwhile was about twice as slow
(benchmarks/bench_lab.py). :class:`Child` therefore compiles in a child
process at the lowest CPU priority (``nice 19``) that writes JAX's persistent
compilation cache and gnurbs' stage store (:mod:`gnurbs.energy.compiled`); the
server then *loads* the same executables from there (:func:`compile_for`,
about a second of CPU instead of several, no LLVM), at a moment when no edit
has come for a while.

The child is ``python -m gnurbs.lab.warmup CACHE_DIR`` with the document as
gnurbs JSON on stdin; it exits 0 when done, 1 with one line ``error: ...`` on
stderr when the compilation failed, and is ended when its parent (the server)
is gone, even after a SIGKILL (:func:`_die_with_parent`).
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
from pathlib import Path
from typing import Any, NoReturn

__all__ = ["Child", "compile_for", "structures", "cache_dir", "lower_priority", "WHAT"]

WHAT = "drag (move_point) and curvature variation"
"""What :func:`compile_for` compiles, as the page says it."""

NICE = 19
PARENT_POLL_S = 0.5
PARENT_ENV = "GNURBS_LAB_WARMUP_PARENT"  # the server's process id, given to the child


def structures(geometry: Any) -> list[Any]:
    """The geometries :func:`compile_for` compiles for: ``geometry`` and, for a B-spline, the
    NURBS with unit weights it becomes.

    The page's default drag frees the weights, so the first drag of a B-spline document makes
    it a NURBS (:func:`gnurbs.sculpt.move_point` starts from unit weights): its energies then
    have a new structure, compiled with the document's (not in the middle of the drag).

    Parameters
    ----------
    geometry : gnurbs.Curve or gnurbs.Surface

    Returns
    -------
    list
        ``[geometry]`` for a NURBS or GNURBS, ``[geometry, unit-weight NURBS]`` for a B-spline
        (weights None).
    """
    from ..optimize.freedom import Freedom

    if geometry.weights is not None:
        return [geometry]
    return [geometry, Freedom(geometry, {"weights": True}).geometry]  # the drag's own start


def compile_for(geometry: Any) -> None:
    """Compile (or load from the caches) the drag and the curvature variation of ``geometry``.

    The page's default drag (control points and weights free, nothing fixed) and the
    curvature-variation energy of ``Fair`` (parameter measure, 6 Gauss points on surfaces), as
    :meth:`gnurbs.sculpt.live.Session.warmup` runs them; for a B-spline also the curvature
    variation of the NURBS its first drag makes of it (:func:`structures`; the drag itself is
    the same code, it starts from unit weights). Returns once the background upgrades of
    their programs (:func:`gnurbs.energy.compiled.wait_upgrades`) are done as well.

    Parameters
    ----------
    geometry : gnurbs.Curve or gnurbs.Surface
        The document: the compiled code is keyed by its structure (kind, shapes), so any
        geometry of the same structure reuses it.
    """
    from .. import energy as en
    from ..core.curve import Curve
    from ..energy.compiled import wait_upgrades
    from ..sculpt.live import Session

    cv = en.curvature_variation
    if not isinstance(geometry, Curve):
        cv = cv.using(measure="parameter", n_gauss=6)
    Session(geometry, weights=True).warmup(energy=cv, wait=True)
    for g in structures(geometry)[1:]:
        cv.value_and_grad(g)
    # the level-2 programs too (gnurbs.energy.compiled compiles level 0 first and upgrades in a
    # thread): the child would exit before them, so the server compiled them, in its first drag
    wait_upgrades()


def cache_dir() -> Path | None:
    """The persistent compilation cache in use in this process (None: off).

    Returns
    -------
    pathlib.Path or None
        JAX's ``jax_compilation_cache_dir`` setting, None when it is unset or empty.
    """
    import jax

    d = getattr(jax.config, "jax_compilation_cache_dir", None)
    return Path(d) if d else None


def lower_priority(thread: bool = False) -> None:
    """Lower the CPU priority of this process (or, ``thread``, of the calling thread only, which
    Linux allows) to nice 19; threads started afterwards inherit it. A no-op where the OS has no
    such call.

    Parameters
    ----------
    thread : bool, default False
        Lower the calling thread only (Linux); elsewhere with ``thread`` nothing changes.
        An :class:`OSError` of the call is ignored.
    """
    try:
        if thread and hasattr(threading, "get_native_id") and sys.platform.startswith("linux"):
            os.setpriority(os.PRIO_PROCESS, threading.get_native_id(), NICE)
        elif not thread and hasattr(os, "nice"):
            os.nice(NICE)
    except OSError:
        pass


class Child:
    """One warm-up process for one geometry (see the module docstring).

    Parameters
    ----------
    geometry : gnurbs.Curve or gnurbs.Surface
    cache : path-like
        The persistent compilation cache the child writes (the server's own).
    """

    def __init__(self, geometry: Any, cache: Path) -> None:
        from .. import io as _io

        env = dict(os.environ)
        src = str(Path(__file__).resolve().parents[2])  # the gnurbs this server runs
        env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
        env[PARENT_ENV] = str(os.getpid())
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "gnurbs.lab.warmup", str(cache)],
            stdin=subprocess.PIPE,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
            env=env,
        )
        self._text = _io.dumps(geometry)
        self._stopped = False

    @property
    def pid(self) -> int:
        """The child's process id."""
        return self.proc.pid

    def wait(self) -> str | None:
        """Block until the child ends; ``None`` when it compiled, else the error (its stderr's
        last line, or how it ended).

        Sends the document to the child's stdin first.

        Returns
        -------
        str or None
            None on exit status 0; ``"stopped"`` after :meth:`stop`; else the last
            non-empty line of its stderr without the ``error: `` prefix, or ``"the
            compilation process ended with status RC"`` when it wrote none.
        """
        try:
            _, err = self.proc.communicate(self._text)
        except (OSError, ValueError):  # stopped meanwhile (pipes closed)
            self.proc.wait()
            err = ""
        rc = self.proc.returncode
        if rc == 0:
            return None
        if self._stopped:
            return "stopped"
        lines = [ln for ln in (err or "").splitlines() if ln.strip()]
        last = lines[-1].removeprefix("error: ") if lines else ""
        return last or f"the compilation process ended with status {rc}"

    def stop(self) -> None:
        """End the child (SIGTERM, then SIGKILL after 2 s) and reap it."""
        self._stopped = True
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=2)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


def _die_with_parent(parent: int) -> None:
    """Leave once the server is gone. Linux: the kernel sends SIGKILL when the thread that started
    this process ends (``PR_SET_PDEATHSIG``; the server's warm-up thread waits for this process,
    so it ends only with the server), which works while a compile holds the GIL. Elsewhere, and
    as well, a thread polls the parent process id every :data:`PARENT_POLL_S`."""
    if sys.platform.startswith("linux"):
        try:
            import ctypes
            import signal

            ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGKILL), 0, 0, 0)
        except (OSError, AttributeError):
            pass
    if os.getppid() != parent:  # gone before the call above
        os._exit(3)
    _watch_parent(parent)


def _watch_parent(parent: int) -> None:
    """Leave (exit status 3) once the parent process is gone (its children are re-parented)."""
    import time

    def loop() -> None:
        while True:
            time.sleep(PARENT_POLL_S)
            if os.getppid() != parent:
                os._exit(3)

    threading.Thread(target=loop, name="gnurbs-lab-warmup-parent", daemon=True).start()


def main(argv: list[str]) -> NoReturn:
    """The child: ``python -m gnurbs.lab.warmup CACHE_DIR < document.json``.

    Lowers its priority to nice 19, arranges to end with its parent
    (:func:`_die_with_parent`), turns on the persistent compilation cache ``CACHE_DIR``,
    reads the document (gnurbs JSON) from stdin and runs :func:`compile_for` on it. It never
    returns: it leaves by :func:`os._exit` with status 0 when done, or 1 after printing
    ``error: ExceptionType: message`` on stderr (status 3 when the parent is gone).

    Parameters
    ----------
    argv : list of str
        The command-line arguments after the module: exactly one, ``CACHE_DIR``.
    """
    lower_priority()
    _die_with_parent(int(os.environ.get(PARENT_ENV) or os.getppid()))
    try:
        from .. import io as _io
        from .._config import enable_compilation_cache

        if len(argv) != 1:
            raise ValueError(f"usage: python -m gnurbs.lab.warmup CACHE_DIR (got {argv!r})")
        if enable_compilation_cache(argv[0]) is None:
            raise OSError(f"cannot create the compilation cache {argv[0]!r}")
        geometry = _io.loads(sys.stdin.read())
        compile_for(geometry)
    except Exception as exc:  # noqa: BLE001 - reported to the server, which says so in the page
        print(f"error: {type(exc).__name__}: {exc}", file=sys.stderr, flush=True)
        sys.stderr.flush()
        os._exit(1)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)  # XLA's threads may still be winding down: never abort in the interpreter's exit


if __name__ == "__main__":
    main(sys.argv[1:])
