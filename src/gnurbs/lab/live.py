"""Live sculpting in the lab: drags and energy runs streamed through :mod:`gnurbs.sculpt.live`.

Xie & Qin (Sec. 7) let the designer drag a surface point and watch the control
points, weights and knots follow "in real time". :class:`Live` holds one
:class:`gnurbs.sculpt.live.Session` (a worker thread) for the document:

* a ``move_point`` request (no ``normal``, no ``keep_area``) calls
  :meth:`Session.move_point`: the running job is cancelled (before its next
  evaluation) and the new target starts from its last accepted iterate; the
  compiled code is keyed by structure, so a new target recompiles nothing;
* a ``minimize`` request (any sum of the lab's energies, except a lone point
  curvature term) calls :meth:`Session.minimize` with the same functional and
  free set as :mod:`gnurbs.lab.sculpting` (so its result equals the direct
  :func:`gnurbs.sculpt.minimize_curvature_variation` / :func:`gnurbs.minimize`
  call);
* every accepted iterate is recorded in the lab job's state (iterations,
  energy, gradient norm, violation) and the newest one is sent to the page as a
  *frame* (``{"type": "frame", "job", "iteration", "stats", "scene", "clock",
  ...}``) by a frame thread, which drops iterates it cannot draw in time: a
  job's first iterate is drawn at once, later ones at most every
  :data:`FRAME_S`, and the iterates of a superseded target not at all (their
  statistics go with the next frame). ``clock`` holds epoch seconds of the
  request's arrival (``posted``), its job's start (``began``, ``started``), the
  iterate's acceptance (``iterate``) and the scene's end (``drawn``): the
  page's latency trace (``benchmarks/bench_lab.py --sculpt``). While the first
  frame of a session job is drawn the optimizer waits at its next evaluation
  (:meth:`gnurbs.sculpt.live.Session.hold`), so the two do not take turns on the
  interpreter lock for it; later frames do (the optimizer keeps its rate);
* the result of a job (or the last iterate of a stopped or superseded one)
  becomes the document; successive jobs of one drag merge into one undo step.
  A commit happens only while the document is the one the session started
  from, so an edit made meanwhile (undo, PUT) wins, and the next request starts
  a new session from it.

:meth:`Live.warmup` compiles the document's drag and its curvature-variation
energy in the background, in a low-priority process (:mod:`gnurbs.lab.warmup`);
the page says so while :meth:`Live.status` is ``compiling``.

>>> from gnurbs.lab.sculpting import parse
>>> handles(parse({"op": "move_point", "u": 0.5, "v": 0.5, "target": [0, 0, 1]},
...               dim=3, grid=(4, 4)))
True
>>> handles(parse({"op": "set_normal", "u": 0.5, "v": 0.5, "normal": [0, 0, 1]},
...               dim=3, grid=(4, 4)))
False
"""

from __future__ import annotations

import contextlib
import itertools
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..core.curve import Curve
from .operations import Edit
from .scene import scene
from .sculpting import Request, terms_energy

if TYPE_CHECKING:
    from ..energy import Functional

__all__ = ["Live", "handles", "energy_of", "default_fixed"]

POLL_S = 0.005  # how often a lab job looks at its session job (ends, stop requests)
QUIET_S = 0.5  # the warm-up loads into the server once no edit came for this long (no job runs)
# Frames of one job are drawn at most every FRAME_S (30 per second: above the 20 Hz of
# issue 11, below what a page can show; drawing a surface scene takes ~4 ms CPU).
# A job's first frame is drawn at once.
FRAME_S = 1.0 / 30.0


def handles(request: Request) -> bool:
    """Whether ``request`` runs as a live session job (streamed, restartable).

    Parameters
    ----------
    request : gnurbs.lab.sculpting.Request
        A checked sculpting request.

    Returns
    -------
    bool
        True for a ``move_point`` without ``normal`` and without ``keep_area``, and for a
        ``minimize`` other than a lone ``point_curvature`` term; False for every other
        operation.
    """
    o = request.options
    if request.op == "move_point":
        return "normal" not in o and not o.get("keep_area")
    if request.op == "minimize":
        t = request.terms
        return not (len(t) == 1 and t[0]["energy"] == "point_curvature")
    return False


def default_fixed(geometry: Any) -> NDArray[np.bool_]:
    """The boundary of the control net (a curve's end points): held by default in ``minimize``.

    Parameters
    ----------
    geometry : gnurbs.Curve or gnurbs.Surface

    Returns
    -------
    ndarray of bool, shape (n_ctrl,) or (n_u, n_v)
        For a curve, True at the first and last control points; for a surface, True on the
        border rows and columns of the net (:func:`gnurbs.sculpt.operations.boundary_mask`).
    """
    if isinstance(geometry, Curve):
        m = np.zeros(geometry.n_ctrl, dtype=bool)
        m[[0, -1]] = True
        return m
    from ..sculpt.operations import boundary_mask

    return boundary_mask(geometry)


def energy_of(request: Request, geometry: Any) -> Functional:
    """The :class:`gnurbs.energy.Functional` a ``minimize`` request names.

    One ``curvature_variation`` term of coefficient 1 is the functional of
    :func:`gnurbs.sculpt.minimize_curvature_variation` (parameter measure, 6
    Gauss points) on surfaces; other sums are ``sum c_i E_i`` as in
    :mod:`gnurbs.lab.sculpting`.

    Parameters
    ----------
    request : gnurbs.lab.sculpting.Request
        A ``minimize`` request (its ``terms``).
    geometry : gnurbs.Curve or gnurbs.Surface
        The geometry minimized: whether it is a curve chooses the lone
        ``curvature_variation`` term's options, and ``least_motion`` is taken about it.

    Returns
    -------
    gnurbs.energy.Functional
    """
    from .. import energy as en

    t = request.terms
    cv = en.curvature_variation
    if not isinstance(geometry, Curve):
        cv = cv.using(measure="parameter", n_gauss=6)
    if len(t) == 1 and t[0]["coefficient"] == 1.0 and t[0]["energy"] == "curvature_variation":
        return cv
    return terms_energy(t, geometry)


@dataclass
class _Entry:
    """A lab job's view of one session job."""

    seq: int
    job_id: str
    progress: Callable[..., None]
    drag: str
    op: str
    last: Any = None
    iterations: int = 0
    committed: bool = False
    wake: threading.Event = field(default_factory=threading.Event)
    clock: dict[str, float] = field(default_factory=dict)  # epoch seconds (see frames)


def _key(request: Request, geometry: Any) -> tuple[Any, ...]:
    o = request.options
    fixed = request.fixed
    if fixed is None and request.op == "minimize":
        fixed = default_fixed(geometry)
    fx = None if fixed is None else (fixed.shape, fixed.tobytes())
    return (fx, bool(o.get("weights")), bool(o.get("knots")), o["method"])


class Live:
    """The live sculpting of one lab document (see the module docstring).

    Parameters
    ----------
    doc : gnurbs.lab.document.Document
    emit : callable
        ``emit(message)`` sends a JSON-able message to the page (called from
        worker threads).
    draw : callable, optional
        ``draw(geometry, view) -> scene`` of a frame; default
        :func:`gnurbs.lab.scene.scene` (the server adds the fit's sample distances).
    """

    def __init__(
        self,
        doc: Any,
        emit: Callable[[dict[str, Any]], None],
        draw: Callable[[Any, dict[str, Any]], Any] = lambda g, view: scene(g, view=view),
    ) -> None:
        self.doc, self.emit, self.draw = doc, emit, draw
        self._lock = threading.RLock()  # session, base, entries, commits
        self._plock = threading.Lock()  # streamed iterates (taken by the worker's callback)
        self._session: Any = None
        self._sid = 0
        self._key: tuple[Any, ...] | None = None
        self._base: Any = None  # the document geometry the session's state continues
        self._entries: dict[int, _Entry] = {}
        self._current = 0
        self._seq = itertools.count(1)
        self._order = itertools.count(1)
        self._started = 0
        self._committed_seq = 0
        self._latest: tuple[_Entry, Any, float] | None = None
        self._stats: list[list[float]] = []
        self._wake = threading.Event()
        self._urgent = threading.Event()  # an iterate of a job not drawn yet (first frame)
        self._newest = 0  # the newest session entry: older ones' frames are not drawn
        self._drawn_entry: _Entry | None = None
        self._drawn_at = 0.0
        self._frames: threading.Thread | None = None
        self.view: dict[str, Any] = {}
        self._warm: dict[str, Any] = {"state": "idle", "seconds": None, "what": "", "error": None}
        self._warm_shapes: set[tuple[Any, ...]] = set()  # what the last warm-up covers
        self._warm_gen = 0
        self._child: Any = None  # the warm-up process (gnurbs.lab.warmup.Child)
        self._touched = 0.0
        self._closed = False

    # ---------------------------------------------------------------- sessions

    def _session_for(self, request: Request) -> Any:
        from ..sculpt.live import Session

        geometry = self.doc.geometry
        key = _key(request, geometry)
        if self._session is not None and key == self._key and geometry is self._base:
            return self._session
        if self._session is not None:  # keep what the old session reached, then replace it
            old = self._session
            old.stop(wait=True)
            entry = self._entries.get(self._current)
            if entry is not None:
                self._commit(entry, entry.last, stopped=True)
            old.close()
        geometry = self.doc.geometry
        fixed = request.fixed
        if fixed is None and request.op == "minimize":
            fixed = default_fixed(geometry)
        o = request.options
        self._sid += 1
        sid = self._sid
        self._session = Session(
            geometry,
            fixed=fixed,
            weights=bool(o.get("weights")),
            knots=bool(o.get("knots")),
            method=o["method"],
            callback=lambda it: self._on_iterate(sid, it),
        )
        self._key, self._base, self._entries = key, geometry, {}
        return self._session

    def job_function(
        self, request: Request, view: dict[str, Any], job_id: str
    ) -> Callable[[Callable[..., None], threading.Event], None]:
        """``fn(progress, stop)`` for :meth:`gnurbs.lab.jobs.Jobs.start` (job ``job_id``):
        starts the session job, follows it, commits its result and returns ``None``.

        Requests start in the order this method was called (the server calls it as requests
        arrive): a job whose thread comes after a newer request's has already started is
        superseded before it starts (its target is stale).

        Parameters
        ----------
        request : gnurbs.lab.sculpting.Request
            A request :func:`handles` accepts (``move_point`` or ``minimize``).
        view : dict
            The display options (:func:`gnurbs.lab.scene.parse_view`) the frames are drawn
            with; they become :attr:`view` when the job starts.
        job_id : str
            The lab job's id, sent with every frame.

        Returns
        -------
        callable
            ``fn(progress, stop) -> None``. It reuses the session when the document and
            the request's structure (fixed set, free weights and knots, method) are those
            of the running one, otherwise starts a new session (committing what the old one
            reached). It returns when the session job ends (its result committed), when
            ``stop`` is set (the last iterate committed) or when a newer job supersedes it
            (its last iterate committed); a commit happens only while the document is still
            the one the session continues.
        """
        order = next(self._order)
        posted = time.time()

        def fn(progress: Callable[..., None], stop: threading.Event) -> None:
            progress(iterations=0, energy=None, violation=None, gradient_norm=None, live=True)
            began = time.time()
            with self._lock:
                if order < self._started:
                    progress(superseded=True)
                    return None
                self._started = order
                self.view = dict(view)
                session = self._session_for(request)
                entry = _Entry(next(self._seq), job_id, progress, request.drag, request.op)
                entry.clock = {"posted": posted, "began": began}
                o = request.options
                if request.op == "move_point":
                    target = np.asarray(o["target"], dtype=np.float64)
                    n = session.move_point(
                        o["u"], o["v"], target, max_iterations=o["max_iterations"]
                    )
                else:
                    energy = energy_of(request, session.geometry)
                    n = session.minimize(energy, max_iterations=o["max_iterations"])
                entry.clock["started"] = time.time()
                self._entries[n] = entry
                self._current = n
                self._newest = entry.seq
            return self._follow(session, n, entry, stop)

        return fn

    def _follow(self, session: Any, n: int, entry: _Entry, stop: threading.Event) -> Any:
        while True:
            with self._lock:
                if self._session is not session or self._current != n:  # superseded
                    self._commit(entry, entry.last, stopped=True)
                    return None
                if stop.is_set():
                    session.stop(wait=False)
                try:
                    result = session.wait(timeout=0)
                except TimeoutError:
                    result = None
                if result is not None:
                    self._finish(entry, result, stopped=stop.is_set())
                    return None
            entry.wake.wait(POLL_S)
            entry.wake.clear()

    def _finish(self, entry: _Entry, result: Any, *, stopped: bool) -> None:
        steps = getattr(result, "steps", None)
        res = steps[-1].result if steps else result
        report = getattr(res, "report", None)
        metrics = {k: float(x) for k, x in getattr(result, "metrics", {}).items()}
        entry.progress(
            energy=float(res.energy),
            violation=float(getattr(report, "constraint_violation", 0.0) or 0.0),
            converged=bool(getattr(report, "converged", False)),
            metrics=metrics,
        )
        self._commit(entry, result.geometry, stopped=stopped)

    def _commit(self, entry: _Entry, geometry: Any, *, stopped: bool) -> None:
        """Make ``geometry`` the document (once per entry, in job order, only while the
        document is still the session's)."""
        if entry.committed or geometry is None or entry.seq <= self._committed_seq:
            return
        entry.committed = True
        if self.doc.geometry is not self._base:
            return  # the document changed meanwhile (undo, PUT): that edit wins
        self._committed_seq = entry.seq
        note = f"sculpt {entry.op}" + (" (stopped)" if stopped else "")
        self.doc.commit(Edit(geometry, note=note, merge=entry.drag))
        self._base = geometry

    def stop(self) -> None:
        """Stop the running session job (its last iterate becomes the document)."""
        with self._lock:
            if self._session is not None:
                self._session.stop(wait=False)

    def pause(self) -> None:
        """Hold the running job before its next evaluation."""
        with self._lock:
            if self._session is not None:
                self._session.pause()

    def resume(self) -> None:
        """Let a paused job go on."""
        with self._lock:
            if self._session is not None:
                self._session.resume()

    def state(self) -> str:
        """The session's state: ``compiling``, ``running``, ``paused`` or ``idle``.

        Returns
        -------
        str
            ``"idle"`` before the first live job, else
            :attr:`gnurbs.sculpt.live.Session.state`.
        """
        s = self._session
        return "idle" if s is None else s.state

    def close(self) -> None:
        """Close the session and end the warm-up process."""
        with self._lock:
            self._closed = True
            if self._session is not None:
                self._session.close()
        self._stop_child()

    # ---------------------------------------------------------------- frames

    def _on_iterate(self, sid: int, it: Any) -> None:
        """The session's callback (its worker thread): record, wake the frame thread."""
        if sid != self._sid:
            return
        entry = self._entries.get(it.job)
        if entry is None:
            return
        entry.last, entry.iterations = it.geometry, it.iteration
        entry.progress(
            iterations=it.iteration,
            energy=it.energy,
            gradient_norm=it.gradient_norm,
            violation=it.violation,
            seconds=it.time,
        )
        with self._plock:
            self._stats.append([it.iteration, it.energy, it.gradient_norm, it.violation])
            self._latest = (entry, it, time.time())
        if entry is not self._drawn_entry:
            self._urgent.set()
        self._wake_frames()

    def sink(self, job_id: str, op: str) -> Callable[[Any, int], None]:
        """``frame(geometry, iteration)`` for a job that is not a session job (the page sees
        its iterates too).

        Parameters
        ----------
        job_id : str
            The lab job's id, sent with its frames.
        op : str
            The sculpting operation (its name).

        Returns
        -------
        callable
            ``frame(geometry, iteration) -> None``: hands the iterate to the frame thread,
            which draws and sends it as a frame (paced like a session job's, energy,
            gradient norm and violation null).
        """
        from ..sculpt.live import Iterate

        entry = _Entry(0, job_id, lambda **_: None, "", op)
        t0 = time.perf_counter()

        def frame(geometry: Any, iteration: int) -> None:
            nan = float("nan")
            it = Iterate(0, iteration, geometry, nan, nan, nan, time.perf_counter() - t0)
            with self._plock:
                self._latest = (entry, it, time.time())
            if entry is not self._drawn_entry:
                self._urgent.set()
            self._wake_frames()

        return frame

    def _wake_frames(self) -> None:
        self._wake.set()
        if self._frames is None:
            self._frames = threading.Thread(
                target=self._frame_loop, name="gnurbs-lab-frames", daemon=True
            )
            self._frames.start()

    def _frame_loop(self) -> None:
        while True:
            self._wake.wait()
            self._wake.clear()
            # pace a job's frames; an iterate of a job not drawn yet (urgent) goes at once
            wait = self._drawn_at + FRAME_S - time.perf_counter()
            if wait > 0:
                self._urgent.wait(wait)
            self._urgent.clear()
            with self._plock:
                latest, stats = self._latest, self._stats
                self._latest, self._stats = None, []
            if latest is None:
                continue
            entry, it, accepted = latest
            if 0 < entry.seq < self._newest:  # a superseded target: the new job's iterate is next
                with self._plock:
                    self._stats = stats + self._stats  # its statistics go with the next frame
                continue
            # a target's first frame (its latency) is drawn with the optimizer held at its next
            # evaluation; later, paced frames take turns with it (its iterates per second)
            hold = entry.seq > 0 and entry is not self._drawn_entry
            session = self._session if hold else None
            self._drawn_entry, self._drawn_at = entry, time.perf_counter()
            try:
                with session.hold() if session is not None else contextlib.nullcontext():
                    drawn = self.draw(it.geometry, self.view)
            except Exception:  # noqa: BLE001 - a frame that cannot be drawn is sent without
                drawn = None
            clock = {**entry.clock, "iterate": accepted, "drawn": time.time()}
            self._send(
                {
                    "type": "frame",
                    "job": entry.job_id,
                    "drag": entry.drag,
                    "iteration": it.iteration,
                    "energy": _finite(it.energy),
                    "gradient_norm": _finite(it.gradient_norm),
                    "violation": _finite(it.violation),
                    "time": it.time,
                    "stats": [[_finite(x) for x in row] for row in stats],
                    "version": self.doc.version,
                    "clock": clock,
                    "scene": drawn,
                }
            )

    def _send(self, message: dict[str, Any]) -> None:
        try:
            self.emit(message)
        except Exception:  # noqa: BLE001 - a page that cannot be reached misses a frame
            pass

    # ---------------------------------------------------------------- warm-up

    def status(self) -> dict[str, Any]:
        """The background compilation: ``{"state": "idle"|"compiling"|"ready"|"failed",
        "seconds", "what", "error"}``.

        Returns
        -------
        dict of str to object
            A copy: ``state``; ``seconds`` (float, the wall time of the finished warm-up,
            None before); ``what`` (:data:`gnurbs.lab.warmup.WHAT`, ``""`` before the
            first); ``error`` (None or ``"ExceptionType: message"``, or the warm-up
            process's error).
        """
        return dict(self._warm)

    def touch(self) -> None:
        """Note that the page just sent an edit (the warm-up's in-process step waits for a
        pause of :data:`QUIET_S`)."""
        self._touched = time.monotonic()

    def warmup(self) -> threading.Thread | None:
        """Compile the open document's drag and curvature-variation energy in the background
        (once per shape of document); returns the thread that follows it, or None when this
        shape is done or under way.

        With a persistent compilation cache (``gnurbs lab`` turns it on) the compiling is done
        by a :class:`gnurbs.lab.warmup.Child` process at nice 19, then the server loads the
        executables from the cache once no edit has come for :data:`QUIET_S` (so a drag made
        meanwhile does not compete with it for the GIL and the cores). Without a cache the
        compiling runs in the thread itself, at nice 19 where the OS allows.

        A B-spline's warm-up also covers the NURBS its first drag makes of it
        (:func:`gnurbs.lab.warmup.structures`). The server's loading also waits while a live
        job runs (its executables are loaded already; the loading would take the cores and
        the interpreter lock from it).

        Returns
        -------
        threading.Thread or None
            The daemon thread ``gnurbs-lab-warmup``, already started; None when the
            document has a shape (kind, net, weights, degree) the last warm-up started
            covers, finished or not.
        """
        from .warmup import structures

        geometry = self.doc.geometry
        if _shape(geometry) in self._warm_shapes:
            return None
        self._warm_shapes = {_shape(g) for g in structures(geometry)}
        self._warm_gen += 1
        gen = self._warm_gen
        self._stop_child()
        self._set_warm(gen, "compiling", None, None)
        thread = threading.Thread(
            target=self._warm_work, args=(gen, geometry), name="gnurbs-lab-warmup", daemon=True
        )
        thread.start()
        return thread

    def _warm_work(self, gen: int, geometry: Any) -> None:
        from . import warmup as _w

        t0 = time.perf_counter()
        cache = _w.cache_dir()
        state, error = "ready", None
        try:
            if cache is not None:
                error = self._warm_child(gen, geometry, cache)
            if error is None and gen == self._warm_gen:
                self._wait_quiet(gen)
                if cache is None:
                    _w.lower_priority(thread=True)
                if gen == self._warm_gen and not self._closed:
                    _w.compile_for(geometry)  # with a cache: loads what the child compiled
        except Exception as exc:  # reported to the page; sculpting still works (slower)
            error = f"{type(exc).__name__}: {exc}"
        if error is not None:
            state = "failed"
        self._set_warm(gen, state, round(time.perf_counter() - t0, 2), error)

    def _warm_child(self, gen: int, geometry: Any, cache: Any) -> str | None:
        from . import warmup as _w

        with self._lock:
            if gen != self._warm_gen or self._closed:
                return None
            child = self._child = _w.Child(geometry, cache)
        error = child.wait()
        with self._lock:
            if self._child is child:
                self._child = None
        return error

    def _wait_quiet(self, gen: int) -> None:
        """Until no edit came for :data:`QUIET_S` and no live job runs (or a newer warm-up)."""
        while gen == self._warm_gen and not self._closed:
            left = self._touched + QUIET_S - time.monotonic()
            if left <= 0 and self.state() != "running":
                return
            time.sleep(min(left, QUIET_S) if left > 0 else POLL_S * 10)

    def _set_warm(self, gen: int, state: str, seconds: float | None, error: str | None) -> None:
        from .warmup import WHAT

        if gen != self._warm_gen or (self._closed and state != "compiling"):
            return
        self._warm = {"state": state, "seconds": seconds, "what": WHAT, "error": error}
        self.emit({"type": "warmup", **self._warm})

    def _stop_child(self) -> None:
        with self._lock:
            child, self._child = self._child, None
        if child is not None:
            child.stop()

    def warmup_pid(self) -> int | None:
        """The process id of the running warm-up process (None when there is none).

        Returns
        -------
        int or None
        """
        child = self._child
        return None if child is None else child.pid


def _shape(g: Any) -> tuple[Any, ...]:
    w = None if g.weights is None else np.shape(g.weights)
    return (
        type(g).__name__,
        np.shape(g.control_points),
        w,
        str(g.degree if isinstance(g, Curve) else g.degrees),
    )


def _finite(x: Any) -> float | None:
    x = float(x)
    return x if np.isfinite(x) else None
