"""Compiled stages: a fast first compile, an optimized one in the background, a persistent store.

XLA's CPU backend spends most of an energy's first evaluation in LLVM: the
value and gradient of the surface curvature variation on the 6 x 6 torus
take about 4.3 s CPU to compile at LLVM's default optimization level and
1.4 s at level 0, where the compiled code runs about 3x slower (measured on
this project's 2-core machine, one XLA thread). A :class:`Stage` therefore

1. traces and lowers its function once per argument structure and compiles
   it at XLA backend optimization level 0 (:meth:`Stage.__call__`): the
   first result comes quickly;
2. compiles the optimized executable (XLA's default level) only for callers
   that ask for it (:meth:`Stage.run` with level 2; every evaluation of an
   optimization run does, :data:`gnurbs.optimize.RUN_LEVEL`), and prepares it
   in a background thread once a stage has been called :data:`UPGRADE_AFTER`
   times at level 0. The level is the caller's choice, never the history's, so
   a call's floating-point result never depends on what ran before (the levels
   agree to rounding, not bit for bit);
3. when JAX's persistent compilation cache is on
   (``jax_compilation_cache_dir``, see :func:`gnurbs._config.enable_compilation_cache`),
   stores each executable under a *structural* key and loads it in a later
   process without tracing or lowering anything;
4. for a composite computation whose stages feed each other (the samples,
   integrands and adjoint of :mod:`gnurbs.energy.staging`), a :class:`Plan`
   stores which stages its first call ran and with which argument shapes, so a
   later process starts loading all of them at once, before the first stage's
   result exists to give the next stage's shapes: in one daemon thread per
   core (XLA's deserialization releases the GIL for most of its work), the
   largest executable first to the least loaded thread, each thread in the
   order of the calls, and each executable run once on zeros after it loads
   (the first run's extra cost leaves the caller's path).

The structural key (:func:`stable_key`) is built from the stage's name, the
structure of the functional (built-in functions by qualified name, options
by value), the argument shapes and dtypes, the compile options, the JAX,
jaxlib and platform versions, ``XLA_FLAGS`` and a hash of gnurbs' own source
files (names, sizes, modification times), so an edited gnurbs never loads a
stale program. Stages whose
structure involves a user function (known only by identity) are not stored.
"""

from __future__ import annotations

import atexit
import hashlib
import json
import os
import platform
import queue
import struct
import threading
from collections.abc import Callable, Hashable, Sequence
from pathlib import Path
from typing import Any, Generic, NamedTuple, TypeVar

import jax
import numpy as np

__all__ = [
    "Plan",
    "Stage",
    "spec_of",
    "stable_key",
    "UPGRADE_AFTER",
    "compile_options",
    "wait_upgrades",
]

UPGRADE_AFTER = int(os.environ.get("GNURBS_JIT_UPGRADE_AFTER", "16"))
"""Level-0 calls of one stage after which its optimized executable is compiled in the background
(0: never)."""

_MAGIC = b"GNURBSX2"
_PLAN_MAGIC = b"GNURBSP1"


def compile_options(level: int) -> dict[str, Any]:
    """XLA options: ``level`` 0 (fast compile) or 2 (XLA's default, fast code).

    On CPU the classic loop emitters are used at both levels (they compile
    elementwise kernels in about 60 % of the time of the fusion emitters,
    with the same arithmetic).

    Parameters
    ----------
    level : {0, 2}

    Returns
    -------
    dict
        XLA option names to values (empty off CPU).
    """
    if jax.default_backend() != "cpu":
        return {}
    opts: dict[str, Any] = {"xla_cpu_use_fusion_emitters": False}
    if level == 0:
        opts["xla_backend_optimization_level"] = 0
    return opts


class Unstable(Exception):
    """A key part that is not the same across processes (a user function, an object)."""


def stable_key(key: Any) -> str:
    """A process-independent text for a structural key; raises :class:`Unstable`.

    Strings, numbers, bytes, ``None``, tuples of them and gnurbs' module-level
    functions (by qualified name) are stable.

    Parameters
    ----------
    key : hashable
        A structural key.

    Returns
    -------
    str

    Raises
    ------
    Unstable
        When a part of ``key`` differs between processes.

    Examples
    --------
    >>> from gnurbs.energy import surfaces
    >>> stable_key(("primitive", surfaces.area_impl, (("n_gauss", 4),)))
    "('primitive', 'gnurbs.energy.surfaces:area_impl', (('n_gauss', 4),))"
    """
    if key is None or isinstance(key, bool | int | float | str | bytes):
        return repr(key)
    if isinstance(key, tuple | list):
        inner = ", ".join(stable_key(k) for k in key)
        return f"({inner},)" if len(key) == 1 else f"({inner})"
    if isinstance(key, np.ndarray):
        return repr(("array", key.shape, key.dtype.str, key.tobytes()))
    mod, qual = getattr(key, "__module__", None), getattr(key, "__qualname__", "")
    if callable(key) and isinstance(mod, str) and mod.startswith("gnurbs."):
        if "<" not in qual:  # not a lambda or a local function
            return repr(f"{mod}:{qual}")
    raise Unstable(repr(key)[:80])


def _dtype(x: Any) -> Any:
    dt = getattr(x, "dtype", None)
    return np.dtype(dt) if dt is not None else np.result_type(x)


def _leaf(x: Any) -> tuple[Any, ...]:
    if type(x) is np.ndarray:  # the common leaves first (the same tuple, without the lookups)
        return (x.shape, x.dtype.str, False)
    if isinstance(x, jax.Array):
        return (x.shape, x.dtype.str, bool(getattr(x, "weak_type", False)))
    weak = bool(getattr(x, "weak_type", False)) or isinstance(x, int | float | complex)
    return (np.shape(x), _dtype(x).str, weak)


def _spec(args: tuple[Any, ...]) -> Hashable:
    leaves, tree = jax.tree_util.tree_flatten(args)
    return tree, tuple(_leaf(x) for x in leaves)


_SOURCE: list[str] = []


def _source_hash() -> str:
    if not _SOURCE:
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        rows = []
        for folder, dirs, files in os.walk(root):  # names, sizes and modification times: cheap
            dirs[:] = [d for d in dirs if d != "__pycache__"]
            rel = os.path.relpath(folder, root)
            for name in files:
                if name.endswith(".py"):
                    st = os.stat(os.path.join(folder, name))
                    rows.append(f"{os.path.join(rel, name)}:{st.st_size}:{st.st_mtime_ns};")
        _SOURCE.append(hashlib.sha256("".join(sorted(rows)).encode()).hexdigest())
    return _SOURCE[0]


def _store_dir() -> Path | None:
    base = getattr(jax.config, "jax_compilation_cache_dir", None)
    return Path(base) / "gnurbs-stages" if base else None


_ENV: list[tuple[Any, ...]] = []


def _env() -> tuple[Any, ...]:
    if not _ENV:
        from importlib.metadata import version

        _ENV.append(
            (
                jax.__version__,
                version("jaxlib"),
                jax.default_backend(),
                platform.machine(),
                str(jax.devices()[0].device_kind),
                os.environ.get("XLA_FLAGS", ""),
                _source_hash(),
            )
        )
    return _ENV[0] + (bool(jax.config.read("jax_enable_x64")),)


def _digest(name: str, key: str, spec: Any, level: int) -> str:
    opts = compile_options(level)
    text = repr((_MAGIC, name, key, str(spec[0]), spec[1], opts, KEEP_LOCATIONS, _env()))
    return hashlib.sha256(text.encode()).hexdigest()


def _save(path: Path, compiled: Any) -> None:
    from jax.experimental import serialize_executable

    from .._guards import atomic_write

    try:
        payload, in_tree, out_tree = serialize_executable.serialize(compiled)
        trees = (in_tree.serialize_using_proto(), out_tree.serialize_using_proto())
        header = struct.pack("<8sQQQ", _MAGIC, len(payload), len(trees[0]), len(trees[1]))
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(path, header + bytes(payload) + trees[0] + trees[1])
    except Exception:  # noqa: BLE001  a store that cannot be written is only slower
        return


def _load(path: Path) -> Any:
    from jax.experimental import serialize_executable

    try:
        data = path.read_bytes()
    except OSError:
        return None
    try:
        magic, n_p, n_i, n_o = struct.unpack_from("<8sQQQ", data)
        if magic != _MAGIC or len(data) != 32 + n_p + n_i + n_o:
            return None
        reg = jax.tree_util.default_registry
        load = jax.tree_util.PyTreeDef.deserialize_using_proto
        payload = data[32 : 32 + n_p]
        in_tree = load(reg, data[32 + n_p : 32 + n_p + n_i])
        out_tree = load(reg, data[32 + n_p + n_i :])
        return serialize_executable.deserialize_and_load(payload, in_tree, out_tree)
    except Exception:  # noqa: BLE001  a damaged or foreign entry is recompiled
        return None


def _named(fn: Callable[..., Any], name: str, stored: bool) -> Callable[..., Any]:
    """``fn`` under a name that carries gnurbs' source hash when the store is used.

    The name is part of the lowered module and so of JAX's own cache key: a
    program of an edited gnurbs is never taken from JAX's cache (an executable
    loaded from there cannot be serialized again, so it could not be stored).
    """

    def stage(*args: Any) -> Any:
        return fn(*args)

    stage.__name__ = stage.__qualname__ = (
        f"gnurbs_{name}_{_source_hash()[:12]}" if stored else f"gnurbs_{name}"
    )
    return stage


_HITS = threading.local()


def _on_event(event: str, **_: Any) -> None:
    if event == "/jax/compilation_cache/cache_hits":
        _HITS.n = getattr(_HITS, "n", 0) + 1


jax.monitoring.register_event_listener(_on_event)


KEEP_LOCATIONS = bool(os.environ.get("GNURBS_HLO_LOCATIONS"))
"""Keep the source locations (op names, Python frames) in the stages' programs
(``GNURBS_HLO_LOCATIONS=1``, for reading XLA dumps and profiles); by default they are
dropped (:func:`_drop_locations`)."""


def _drop_locations(lowered: Any) -> None:
    """Strip the source locations from ``lowered``'s module, in place, before it compiles.

    XLA keeps them in the compiled program as metadata (an op name and a
    Python frame per instruction): about 20 % of a stored executable. Without
    them the integrands of the torus' curvature variation store 824 KB instead
    of 1036 KB, load about 20 % faster and compile at level 0 about 25 % faster
    (``benchmarks/bench_energy_compile.py``); the arithmetic is the same.
    ``Lowered.compiler_ir()`` returns the module that ``Lowered.compile`` compiles
    (JAX 0.10); should it return a copy, nothing is stripped and only the speed
    is lost (``tests/energy/test_energy_compiled.py`` checks it).
    """
    if KEEP_LOCATIONS:
        return
    try:
        from jax.extend.mlir import passmanager

        module = lowered.compiler_ir("stablehlo")
        with module.context:
            passmanager.PassManager.parse("builtin.module(strip-debuginfo)").run(module.operation)
    except Exception:  # noqa: BLE001  locations kept: only slower
        return


def _compile_storable(lowered: Any, level: int) -> tuple[Any, bool]:
    """Compile; also says whether the executable was compiled here (not from JAX's cache)."""
    _HITS.n = 0
    exe = lowered.compile(compile_options(level))
    return exe, not getattr(_HITS, "n", 0)


class _Entry:
    """The executables of one argument structure, per optimization level."""

    __slots__ = ("exes", "lowered", "calls", "abstract", "queued", "lock", "waiting")

    def __init__(self, abstract: Any) -> None:
        self.exes: dict[int, Any] = {}
        self.lowered: Any = None
        self.abstract = abstract
        self.calls = 0
        self.queued = False
        self.lock = threading.Lock()
        self.waiting = False  # a caller waits for a load (no warm-up run then)


R = TypeVar("R")


class Stage(Generic[R]):
    """``fn`` jit-compiled per argument structure and optimization level, stored persistently.

    ``stage(*args)`` runs the level-0 executable (fast to compile);
    ``stage.run(2, *args)`` the optimized one (XLA's default level),
    compiling it if the background worker has not done so yet. The level is
    always the caller's choice, never the history's: the same call gives the
    same floating-point result whatever ran before (the two levels agree to
    rounding, not bit for bit). After :data:`UPGRADE_AFTER` level-0 calls the
    optimized executable is compiled in a background thread, ready for
    callers that ask for level 2 (every evaluation of
    :func:`gnurbs.optimize.minimize` does).

    Parameters
    ----------
    fn : callable
        A function of arrays (pytrees of arrays) to compile.
    name : str
        Names the stage in the persistent store.
    key : hashable, optional
        Structural key of what ``fn`` computes (with ``name``, it must
        identify ``fn``); stored persistently only if :func:`stable_key`
        accepts it.

    Examples
    --------
    >>> import jax.numpy as jnp
    >>> s = Stage(lambda x: jnp.sin(x) ** 2, name="doctest")
    >>> float(s(jnp.asarray(0.5))) == float(jnp.sin(0.5) ** 2)
    True
    >>> abs(float(s.run(2, jnp.asarray(0.5))) - float(jnp.sin(0.5) ** 2)) < 1e-15
    True
    """

    def __init__(self, fn: Callable[..., R], *, name: str, key: Hashable = None) -> None:
        self.name = name
        try:
            self._key: str | None = stable_key(key) if key is not None else None
        except Unstable:
            self._key = None
        self._jit = jax.jit(_named(fn, name, self._key is not None and _store_dir() is not None))
        self._entries: dict[Hashable, _Entry] = {}
        self._lock = threading.Lock()

    def __call__(self, *args: Any) -> R:
        return self.run(0, *args)

    def run(self, level: int, *args: Any) -> R:
        """``fn(*args)`` by the executable of optimization ``level`` (0 or 2).

        Parameters
        ----------
        level : {0, 2}
            XLA optimization level of the executable.
        *args
            ``fn``'s arguments (pytrees of arrays).

        Returns
        -------
        R
            ``fn``'s result (a pytree of arrays).
        """
        return self.run_spec(level, _spec(args), args)

    def run_spec(self, level: int, spec: Hashable, args: tuple[Any, ...]) -> R:
        """:meth:`run` with the arguments' structure ``spec`` already computed (:func:`spec_of`).

        Parameters
        ----------
        level : {0, 2}
            XLA optimization level of the executable.
        spec : hashable
            ``spec_of(*args)``.
        args : tuple
            ``fn``'s arguments.

        Returns
        -------
        R
            ``fn``'s result.
        """
        entry = self._entries.get(spec)
        if entry is None:
            with self._lock:
                entry = self._entries.setdefault(spec, _Entry(_abstract(args)))
        exe = entry.exes.get(level)
        if exe is None:
            exe = self._ensure(spec, entry, level, args)
        if level == 0:
            entry.calls += 1
            if entry.calls == UPGRADE_AFTER and 2 not in entry.exes:
                _submit(self, spec, entry)
        return exe(*args)

    def levels(self, *args: Any) -> tuple[int, ...]:
        """Optimization levels compiled (or loaded) so far for arguments like ``args``.

        Parameters
        ----------
        *args
            Arguments of the structure and shapes asked about.

        Returns
        -------
        tuple of int
            Sorted levels, empty before the first call.
        """
        entry = self._entries.get(_spec(args))
        return () if entry is None else tuple(sorted(entry.exes))

    def stored(self) -> bool:
        """Whether this stage's executables go to (and come from) the persistent store.

        Returns
        -------
        bool
        """
        return self._key is not None and _store_dir() is not None

    def preload(self, spec: Hashable, level: int) -> threading.Thread | None:
        """Start loading the stored executable for arguments of structure ``spec``.

        The load runs in a daemon thread that holds the entry's lock, so a call
        of :meth:`run` with such arguments waits for it instead of loading or
        compiling again; an entry that fails to load is compiled by that call,
        as without a preload. Nothing starts when the executable is not stored,
        is already loaded, or is being prepared by another thread.

        Parameters
        ----------
        spec : hashable
            The arguments' structure (:func:`spec_of`).
        level : {0, 2}
            XLA optimization level.

        Returns
        -------
        threading.Thread or None
            The started thread (join it), or ``None``.
        """
        job = self._claim(spec, level)
        started = [] if job is None else _start_loads([[job]], f"gnurbs-load-{self.name}")
        return started[0][0] if started else None

    def _claim(self, spec: Hashable, level: int) -> _Load | None:
        """The load of the stored executable, its entry's lock held (``None``: nothing to load)."""
        path = self._path(spec, level)
        if path is None:
            return None
        try:
            size = path.stat().st_size
        except OSError:  # not stored
            return None
        with self._lock:
            entry = self._entries.get(spec)
            if entry is None:
                entry = self._entries[spec] = _Entry(_abstract_of(spec))
        if level in entry.exes or not entry.lock.acquire(blocking=False):
            return None
        return _Load(entry, path, level, size)

    def _path(self, spec: Hashable, level: int) -> Path | None:
        base = _store_dir()
        if base is None or self._key is None:
            return None
        return base / f"{_digest(self.name, self._key, spec, level)}.bin"

    def _ensure(self, spec: Hashable, entry: _Entry, level: int, args: Any = None) -> Any:
        """The executable of ``level``: loaded from the store, or traced and compiled."""
        entry.waiting = True
        with entry.lock:
            exe = entry.exes.get(level)
            if exe is not None:
                return exe
            path = self._path(spec, level)
            exe = None if path is None else _load(path)
            if exe is None:
                lowered = entry.lowered
                if lowered is None:
                    _QUIET.on = args is None  # a background re-trace is not a new structure
                    try:
                        lowered = self._jit.lower(*(entry.abstract if args is None else args))
                    finally:
                        _QUIET.on = False
                    _drop_locations(lowered)
                    entry.lowered = lowered
                exe, fresh = _compile_storable(lowered, level)
                if path is not None and fresh:
                    _save(path, exe)
            entry.exes[level] = exe
            if len(entry.exes) == 2:
                entry.lowered = None
            return exe


def _abstract(args: Any) -> Any:
    return jax.tree_util.tree_map(
        lambda x: jax.ShapeDtypeStruct(np.shape(x), _dtype(x), weak_type=_leaf(x)[2]), args
    )


def _abstract_of(spec: Any) -> Any:
    """Abstract arguments (``ShapeDtypeStruct`` leaves) of the structure ``spec``."""
    treedef, leaves = spec
    structs = [jax.ShapeDtypeStruct(s, np.dtype(d), weak_type=w) for s, d, w in leaves]
    return jax.tree_util.tree_unflatten(treedef, structs)


class _Load(NamedTuple):
    """A claimed load (:meth:`Stage._claim`): ``entry.lock`` is held until it is done."""

    entry: _Entry
    path: Path
    level: int
    size: int


def _fill(job: _Load) -> Any:
    """Load ``job``'s executable into its entry and release the entry; the executable or None."""
    exe = None
    try:
        exe = _load(job.path)
        if exe is not None:
            exe = job.entry.exes.setdefault(job.level, exe)
    finally:
        job.entry.lock.release()
    return exe


def _warm(exe: Any, entry: _Entry) -> None:
    """Run ``exe`` once on zeros of the entry's argument shapes (the result dropped).

    This takes the first execution's extra cost (5-15 ms for an energy's
    stages: the new code's pages, the buffers) off the caller's first call.
    Skipped when a caller was already waiting for the executable (it runs it
    now anyway). Every gnurbs stage terminates on any input (its loops have
    fixed trip counts); a run that fails is only not done.
    """
    if entry.waiting:
        return
    try:
        jax.block_until_ready(exe(*_zeros(entry.abstract)))
    except Exception:  # noqa: BLE001  a warm-up only saves time
        pass


def _zeros(abstract: Any) -> Any:
    """Arguments of the structure ``abstract`` (``ShapeDtypeStruct`` leaves), all zero."""

    def zero(s: Any) -> Any:
        if s.weak_type and s.shape == ():
            return np.dtype(s.dtype).type(0).item()  # a Python scalar is weakly typed
        return np.zeros(s.shape, s.dtype)

    return jax.tree_util.tree_map(zero, abstract)


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def _schedule(jobs: Sequence[tuple[int, _Load]], n_threads: int) -> list[list[_Load]]:
    """``jobs`` (call order, load) in at most ``n_threads`` lists, longest first to the lightest.

    Each list keeps the order of the calls, so a thread loads first what the
    computation needs first; the largest executable (the longest load, most
    often the last to be needed) shares its thread with as little as possible.
    """
    n = max(1, min(n_threads, len(jobs)))
    bins: list[list[tuple[int, _Load]]] = [[] for _ in range(n)]
    work = [0] * n
    for order, job in sorted(jobs, key=lambda j: -j[1].size):
        k = work.index(min(work))
        bins[k].append((order, job))
        work[k] += job.size
    return [[job for _, job in sorted(b, key=lambda j: j[0])] for b in bins if b]


def _start_loads(
    bins: list[list[_Load]], name: str
) -> list[tuple[threading.Thread, threading.Event]]:
    """One daemon thread per list: it loads its jobs in order (:func:`_fill`), running each
    once after it loads (:func:`_warm`); the event is set when every load is done (the warm-up
    runs may go on)."""

    def run(jobs: list[_Load], loaded: threading.Event) -> None:
        try:
            for i, job in enumerate(jobs):
                exe = _fill(job)
                if i == len(jobs) - 1:
                    loaded.set()
                if exe is not None:
                    _warm(exe, job.entry)
        finally:
            loaded.set()

    out = []
    for jobs in bins:
        loaded = threading.Event()
        thread = threading.Thread(target=run, args=(jobs, loaded), name=name, daemon=True)
        try:
            thread.start()
        except RuntimeError:  # no thread available: the calls load them themselves
            for job in jobs:
                job.entry.lock.release()
            continue
        out.append((thread, loaded))
    return out


def spec_of(*args: Any) -> Hashable:
    """The structure of ``args`` that selects a :class:`Stage`'s executable.

    The pytree structure and each leaf's shape, dtype and weak type: two
    argument tuples with equal specs run the same executable.

    Parameters
    ----------
    *args
        Arguments (pytrees of arrays).

    Returns
    -------
    tuple
        ``(treedef, ((shape, dtype string, weak), ...))``.
    """
    return _spec(args)


_QUIET = threading.local()


def quiet() -> bool:
    """True while a background upgrade re-traces a stage (not counted by trace counters).

    Returns
    -------
    bool
    """
    return bool(getattr(_QUIET, "on", False))


_QUEUE: queue.Queue[Any] = queue.Queue()
_WORKER: list[threading.Thread] = []
_BUSY = threading.Event()
_STOP = threading.Event()


def _submit(stage: Stage, spec: Hashable, entry: _Entry) -> None:
    if entry.queued or _STOP.is_set():
        return
    entry.queued = True
    _QUEUE.put((stage, spec, entry))
    if not _WORKER:
        t = threading.Thread(target=_work, name="gnurbs-jit-upgrade", daemon=True)
        _WORKER.append(t)
        t.start()


def _work() -> None:
    while not _STOP.is_set():
        item = _QUEUE.get()
        if item is None:
            return
        _BUSY.set()
        try:
            stage, spec, entry = item
            stage._ensure(spec, entry, 2)
        except Exception:  # noqa: BLE001  the level-0 program stays in use
            pass
        finally:
            _BUSY.clear()
            _QUEUE.task_done()


def wait_upgrades() -> None:
    """Block until the queued background re-optimizations are done."""
    if _WORKER:
        _QUEUE.join()


def _encode_plan(calls: Sequence[tuple[int, Any]]) -> bytes | None:
    """The stored form of a plan (``None`` if a structure cannot be serialized)."""
    try:
        rows = [
            [i, spec[0].serialize_using_proto().hex(), [[list(s), d, w] for s, d, w in spec[1]]]
            for i, spec in calls
        ]
    except Exception:  # noqa: BLE001  a custom pytree node: no plan, only slower
        return None
    return _PLAN_MAGIC + json.dumps(rows).encode()


def _decode_plan(data: bytes, n_stages: int) -> list[tuple[int, Hashable]] | None:
    """The calls of a stored plan, or ``None`` for a damaged or foreign one."""
    if not data.startswith(_PLAN_MAGIC):
        return None
    try:
        calls = []
        load = jax.tree_util.PyTreeDef.deserialize_using_proto
        for i, tree, leaves in json.loads(data[len(_PLAN_MAGIC) :]):
            if not (isinstance(i, int) and 0 <= i < n_stages):
                return None
            treedef = load(jax.tree_util.default_registry, bytes.fromhex(tree))
            spec = tuple((tuple(int(n) for n in s), str(d), bool(w)) for s, d, w in leaves)
            calls.append((i, (treedef, spec)))
        return calls
    except Exception:  # noqa: BLE001  damaged: the call runs as without a plan
        return None


class Plan:
    """The stages that one call of a composite computation runs, kept in the persistent store.

    A computation made of stages that feed each other (the samples, integrands
    and adjoint of an energy, :mod:`gnurbs.energy.staging`) knows the argument
    shapes of a later stage only from an earlier stage's result, so a fresh
    process would load their stored executables one after the other. On the
    first call at each level in a process, :meth:`begin` reads the plan stored
    by an earlier process (the stages called and the structure of their
    arguments, :func:`spec_of`) and starts loading every one of them at once,
    spread over one thread per core (:func:`_schedule`); :meth:`PlanCall.run` runs the
    stages and records
    their calls, and :meth:`PlanCall.finish` waits for the planned loads and
    stores the plan when it is new.

    A plan only says what to load. Each executable is still found under its
    own structural key (:meth:`Stage.run` selects it by the structure of the
    arguments it receives), so a stale or damaged plan costs time, never a
    wrong result: an executable loaded for other shapes is never used, and one
    that is missing or damaged is compiled as without a plan.

    Parameters
    ----------
    stages : sequence of Stage
        The stages, in a fixed order (the plan stores their indices).
    name : str
        Names the computation in the store.
    key : hashable
        Structural key of the computation (with ``name``); plans are stored only
        if :func:`stable_key` accepts it and every stage is stored.

    Examples
    --------
    >>> import jax.numpy as jnp
    >>> square = Stage(lambda x: x * x, name="doctest_square")
    >>> plan = Plan([square], name="doctest_plan", key=None)
    >>> call = plan.begin(0, (jnp.asarray(3.0),))
    >>> y = call.run(0, 0, jnp.asarray(3.0))
    >>> call.finish()
    >>> float(y)
    9.0
    """

    def __init__(self, stages: Sequence[Stage], *, name: str, key: Hashable) -> None:
        self.stages = tuple(stages)
        self.name = name
        try:
            self._key: str | None = None if key is None else stable_key(key)
        except Unstable:
            self._key = None
        self._begun: set[int] = set()
        self._lock = threading.Lock()

    def begin(self, level: int, args: tuple[Any, ...]) -> PlanCall | None:
        """Start the first call at ``level`` in this process (``None`` on later calls).

        Parameters
        ----------
        level : {0, 2}
            XLA optimization level of the stages the call runs.
        args : tuple
            The computation's own arguments (their structure selects the plan).

        Returns
        -------
        PlanCall or None
            Runs and records the stages; ``None`` when ``level`` was begun
            before (then call the stages directly).
        """
        with self._lock:
            if level in self._begun:
                return None
            self._begun.add(level)
        path = self._path(level, args)
        stored = None
        loads: list[threading.Event] = []
        if path is not None:
            try:
                stored = _decode_plan(path.read_bytes(), len(self.stages))
            except OSError:
                stored = None
            jobs = []
            for order, (i, spec) in enumerate(stored or ()):
                try:
                    job = self.stages[i]._claim(spec, level)
                except Exception:  # noqa: BLE001  a structure that cannot be rebuilt
                    job = None
                if job is not None:
                    jobs.append((order, job))
            loads = [e for _, e in _start_loads(_schedule(jobs, _cores()), "gnurbs-load")]
        return PlanCall(self, path, stored, loads)

    def _path(self, level: int, args: tuple[Any, ...]) -> Path | None:
        base = _store_dir()
        if base is None or self._key is None or not all(s.stored() for s in self.stages):
            return None
        digest = _digest(f"plan:{self.name}", self._key, _spec(args), level)
        return base / f"{digest}.plan"


class PlanCall:
    """One recorded call of a :class:`Plan`'s stages (made by :meth:`Plan.begin`)."""

    def __init__(
        self,
        plan: Plan,
        path: Path | None,
        stored: list[tuple[int, Hashable]] | None,
        loads: list[threading.Event],
    ) -> None:
        self._plan = plan
        self._path = path
        self._stored = stored
        self._loads = loads
        self.calls: list[tuple[int, Hashable]] = []

    def run(self, index: int, level: int, *args: Any) -> object:
        """``plan.stages[index].run(level, *args)``, recorded.

        Parameters
        ----------
        index : int
            The stage's position in the plan.
        level : {0, 2}
            XLA optimization level.
        *args
            The stage's arguments.

        Returns
        -------
        object
            The stage's result (a pytree of arrays).
        """
        spec = _spec(args)
        self.calls.append((index, spec))
        return self._plan.stages[index].run_spec(level, spec, args)

    def finish(self, *, store: bool = True) -> None:
        """Wait for the planned loads; store the plan if it differs from the stored one.

        Parameters
        ----------
        store : bool, default True
            ``False`` after a failed call: nothing is stored.
        """
        for loaded in self._loads:
            loaded.wait()
        self._loads = []
        if not store or self._path is None or self.calls == self._stored:
            return
        data = _encode_plan(self.calls)
        if data is None:
            return
        from .._guards import atomic_write

        try:
            atomic_write(self._path, data, fsync=False)
        except Exception:  # noqa: BLE001  a plan that cannot be written is only slower
            return


@atexit.register
def _shutdown() -> None:
    # never leave a compile running in a thread while the interpreter tears XLA down
    _STOP.set()
    if _WORKER:
        while True:
            try:
                _QUEUE.get_nowait()
                _QUEUE.task_done()
            except queue.Empty:
                break
        _QUEUE.put(None)
        _WORKER[0].join()
