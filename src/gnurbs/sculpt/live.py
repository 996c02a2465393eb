"""Live sculpting: optimizations in a worker thread that stream their iterates (Xie & Qin Sec. 7).

Xie and Qin's interactive system lets a designer drag a surface point and
watch control points, weights and knots follow "in real time". A
:class:`Session` holds the current geometry and runs one job at a time in a
worker thread:

* :meth:`Session.move_point` runs :func:`gnurbs.sculpt.move_point` (least
  motion under a point constraint; the free set chosen at construction) from
  the current iterate toward a target. A new target cancels the running job
  and restarts from its last accepted iterate. The compiled code is cached by
  structure (:mod:`gnurbs.energy.staging`, :mod:`gnurbs.optimize.constraints`),
  targets being traced arguments, so a new target recompiles nothing.
* :meth:`Session.minimize` runs :func:`gnurbs.optimize.optimize` on an energy
  (any :class:`gnurbs.energy.Functional`, e.g. ``1.0 * curvature_variation +
  0.1 * least_motion(g)``).

Every accepted step is streamed as an :class:`Iterate` (geometry, energy,
gradient norm, constraint violation) to ``callback`` (called in the worker
thread) and to a queue read by :meth:`Session.next_iterate`. :meth:`pause`,
:meth:`resume` and :meth:`stop` act before the next energy evaluation (one
evaluation, a few milliseconds, on the 6 x 6 torus and the 10 x 13 bottle).
:meth:`warmup` compiles a drag in the background (``state == "compiling"``
meanwhile). :meth:`hold` keeps the worker at its next evaluation while the
caller draws an iterate (the worker's Python work and the drawing share one
interpreter lock: the first frame of a new target is drawn without waiting
for it). A job run to its end gives the same result as the same
:mod:`gnurbs.sculpt` or :mod:`gnurbs.optimize` call made directly: it is that
call, with a monitor and a stop flag.

Examples
--------
>>> import numpy as np, gnurbs
>>> from gnurbs.sculpt.live import Session
>>> c = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]])
>>> s = Session(c, fixed=np.array([True, False, True]), weights=False)
>>> job = s.move_point(0.5, None, [1.0, 0.8])
>>> result = s.wait(timeout=120)
>>> bool(abs(s.geometry.evaluate([0.5])[0, 1] - 0.8) < 1e-9)
True
>>> s.close()
"""

from __future__ import annotations

import contextlib
import queue
import threading
import time
from collections.abc import Callable, Iterator
from typing import TYPE_CHECKING, Any, NamedTuple, TypeAlias

import numpy as np

from .._errors import ParameterError

if TYPE_CHECKING:
    from ..core.curve import Curve
    from ..core.surface import Surface
    from ..optimize.result import OptimizeResult
    from .result import SculptResult

JobResult: TypeAlias = "SculptResult[Any] | OptimizeResult[Any]"
"""What a job returns: a :meth:`Session.move_point` job a SculptResult, a
:meth:`Session.minimize` job an OptimizeResult."""

__all__ = ["Iterate", "Session", "HOLD_S"]

HOLD_S = 0.05
"""The longest a :meth:`Session.hold` keeps the worker waiting (seconds): a held job still
stops, pauses or restarts within this (issue 11: cancellable within 100 ms)."""


class Iterate(NamedTuple):
    """One streamed step of a job.

    Attributes
    ----------
    job : int
        The job's number (1, 2, ... in order of :meth:`Session.move_point` /
        :meth:`Session.minimize` calls).
    iteration : int
        Accepted steps of the job so far.
    geometry : Curve or Surface
    energy : float
        The energy without the constraint terms.
    gradient_norm : float
    violation : float
        Constraint violation ``|c|_inf`` (0 without constraints).
    time : float
        Seconds since the job was requested.
    """

    job: int
    iteration: int
    geometry: Any
    energy: float
    gradient_norm: float
    violation: float
    time: float


class _Job:
    def __init__(self, number: int, run: Callable[..., Any]) -> None:
        self.number = number
        self.run = run
        self.cancel = threading.Event()
        self.stopped = threading.Event()  # streams nothing more (its stop() said so, or done)
        self.done = threading.Event()
        self.t0 = time.perf_counter()
        self.result: Any = None
        self.error: BaseException | None = None
        self.last: Any = None


class Session:
    """An interactive sculpting session on one geometry (see the module docstring).

    Parameters
    ----------
    geometry : Curve or Surface
        The start.
    fixed : array of bool, optional
        Control points held fixed (shape of the control net without the last
        axis); default none.
    weights, knots : bool
        Whether the (free points') weights and the interior knots are free in
        :meth:`move_point` and :meth:`minimize`.
    method : {"cg", "lbfgs"}
    stiffness, weight_stiffness : float
        Least-motion stiffness of control points and weights (:meth:`move_point`).
    callback : callable, optional
        ``callback(iterate)`` for every :class:`Iterate`, in the worker thread.
    """

    def __init__(
        self,
        geometry: Any,
        *,
        fixed: Any = None,
        weights: bool = True,
        knots: bool = False,
        method: str = "cg",
        stiffness: float = 1.0,
        weight_stiffness: float = 1.0,
        callback: Callable[[Iterate], None] | None = None,
    ) -> None:
        self._geometry = geometry
        self.fixed = None if fixed is None else np.array(fixed, dtype=bool)
        self.weights, self.knots, self.method = bool(weights), bool(knots), method
        self.stiffness, self.weight_stiffness = float(stiffness), float(weight_stiffness)
        self.callback = callback
        self._queue: queue.Queue[Iterate | None] = queue.Queue()
        self._lock = threading.Lock()
        self._resume = threading.Event()
        self._resume.set()
        self._job: _Job | None = None
        self._count = 0
        self._warm: threading.Thread | None = None
        self._closed = False
        self.compiling = False
        self._gate = threading.Lock()  # held by hold(): the worker waits before evaluating
        self._ending: list[_Job] = []  # cancelled jobs still finishing their result

    # -- state --
    @property
    def geometry(self) -> Curve | Surface:
        """The current geometry: the last accepted iterate of the last job (or the start)."""
        with self._lock:
            return self._geometry

    @property
    def state(self) -> str:
        """``"compiling"``, ``"running"``, ``"paused"`` or ``"idle"``."""
        job = self._job
        if job is not None and not job.done.is_set():
            return "running" if self._resume.is_set() else "paused"
        return "compiling" if self.compiling else "idle"

    @property
    def result(self) -> JobResult | None:
        """The last finished job's result (:class:`~gnurbs.sculpt.result.SculptResult` or
        :class:`~gnurbs.optimize.OptimizeResult`), ``None`` before."""
        job = self._job
        return None if job is None or not job.done.is_set() else job.result

    # -- jobs --
    def move_point(
        self, u: float, v: float | None, target: Any, *, max_iterations: int = 500
    ) -> int:
        """Drag the point at ``u`` (curve) or ``(u, v)`` to ``target``; returns the job number.

        Cancels the running job and starts from its last accepted iterate.
        The result of a job run to its end equals ``gnurbs.sculpt.move_point(
        session.geometry_at_start, u, v, target, fixed=..., weights=...,
        knots=..., stiffness=..., weight_stiffness=..., method=...,
        max_iterations=...)``.

        Parameters
        ----------
        u : float
        v : float or None
            ``None`` for a curve.
        target : array_like, shape (dim,)
        max_iterations : int, default 500

        Returns
        -------
        int
            The job number (1, 2, ... in this session).
        """
        from . import operations

        tgt = np.array(target, dtype=np.float64)

        def run(start: Any, monitor: Any, stop: Any) -> Any:
            return operations.move_point(
                start,
                u,
                v,
                tgt,
                fixed=self.fixed,
                weights=self.weights,
                knots=self.knots,
                stiffness=self.stiffness,
                weight_stiffness=self.weight_stiffness,
                method=self.method,
                max_iterations=max_iterations,
                monitor=monitor,
                stop=stop,
            )

        return self._start(run)

    def minimize(self, energy: Any, *, max_iterations: int = 500) -> int:
        """Minimize ``energy`` over the session's free set; returns the job number.

        The result of a job run to its end equals ``gnurbs.minimize(
        energy, start, free=session.free(start), method=...,
        max_iterations=...)``.

        Parameters
        ----------
        energy : Functional or callable
            A scalar function of the geometry.
        max_iterations : int, default 500

        Returns
        -------
        int
            The job number.
        """
        from ..optimize import minimize

        def run(start: Any, monitor: Any, stop: Any) -> Any:
            return minimize(
                energy,
                start,
                free=self.free(start),
                method=self.method,
                max_iterations=max_iterations,
                monitor=monitor,
                stop=stop,
            )

        return self._start(run)

    def free(self, geometry: Curve | Surface) -> dict[str, Any]:
        """The ``free`` dictionary of :func:`gnurbs.optimize.optimize` for ``geometry``.

        Parameters
        ----------
        geometry : Curve or Surface
            Its control net must have the shape of ``fixed``.

        Returns
        -------
        dict
            ``{"control_points": mask, "weights": mask, "knots": True}`` (masks of
            shape ``(n_ctrl,)`` or ``(n_u, n_v)``; ``weights`` and ``knots`` when free).

        Raises
        ------
        ParameterError
            When ``fixed`` does not have the net's shape.
        """
        grid = tuple(np.shape(geometry.control_points)[:-1])
        fx = np.zeros(grid, dtype=bool) if self.fixed is None else self.fixed
        if fx.shape != grid:
            raise ParameterError(f"fixed has shape {fx.shape}; the control net is {grid}")
        out: dict[str, Any] = {"control_points": ~fx}
        if self.weights:
            out["weights"] = ~fx
        if self.knots:
            out["knots"] = True
        return out

    def _start(self, run: Callable[..., Any]) -> int:
        if self._closed:
            raise ParameterError("the session is closed")
        self._cancel_current()
        with self._lock:  # (a cancelled job ends under this lock: before or after, not during)
            while True:  # what the cancelled job streamed is stale now
                try:
                    self._queue.get_nowait()
                except queue.Empty:
                    break
            self._count += 1
            job = _Job(self._count, run)
            self._job = job
            start = self._geometry
        threading.Thread(target=self._work, args=(job, start), daemon=True).start()
        return job.number

    def _work(self, job: _Job, start: Any) -> None:
        def monitor(p: Any) -> None:
            it = Iterate(
                job.number,
                int(p.iteration),
                p.geometry,
                float(p.energy),
                float(p.gradient_norm),
                float(p.violation),
                time.perf_counter() - job.t0,
            )
            job.last = p.geometry
            with self._lock:
                self._geometry = p.geometry
            self._queue.put(it)
            if self.callback is not None:
                self.callback(it)

        def stop() -> bool:
            if self._gate.locked() and not job.cancel.is_set():  # an iterate being drawn
                if self._gate.acquire(timeout=HOLD_S):
                    self._gate.release()
            while not self._resume.wait(0.005):
                if job.cancel.is_set():
                    break
            if job.cancel.is_set():
                job.stopped.set()  # the run raises now: no iterate after this
                return True
            return False

        try:
            job.result = job.run(start, monitor, stop)
        except BaseException as exc:  # noqa: BLE001 - reported by wait()
            job.error = exc
        finally:
            with self._lock:  # a job superseded meanwhile leaves the session's state alone
                if self._job is job:
                    if job.result is not None:
                        self._geometry = job.result.geometry
                    self._queue.put(None)
            job.stopped.set()
            job.done.set()

    def _cancel_current(self) -> None:
        """Cancel the running job; return once it streams nothing more.

        Its last accepted iterate is the session's geometry from then on; its
        result (a last evaluation, the report) is finished in its own thread
        while the next job starts, and :meth:`close` joins it.
        """
        job = self._job
        if job is not None and not job.done.is_set():
            job.cancel.set()
            job.stopped.wait()
            self._ending.append(job)
        self._ending = [j for j in self._ending if not j.done.is_set()]

    def next_iterate(self, timeout: float | None = None) -> Iterate | None:
        """The next streamed :class:`Iterate`; ``None`` at a job's end or after ``timeout`` s.

        Parameters
        ----------
        timeout : float, optional
            Seconds to wait; ``None`` waits as long as it takes.

        Returns
        -------
        Iterate or None
        """
        try:
            return self._queue.get(timeout=timeout)
        except queue.Empty:
            return None

    def wait(self, timeout: float | None = None) -> JobResult | None:
        """Wait for the current job; returns its result (raises the job's exception).

        Parameters
        ----------
        timeout : float, optional
            Seconds to wait; ``None`` waits as long as it takes.

        Returns
        -------
        SculptResult or OptimizeResult or None
            ``None`` when no job was started.

        Raises
        ------
        TimeoutError
            When the job is still running after ``timeout`` seconds.
        """
        job = self._job
        if job is None:
            return None
        if not job.done.wait(timeout):
            raise TimeoutError(f"job {job.number} still running after {timeout} s")
        if job.error is not None:
            raise job.error
        return job.result

    def pause(self) -> None:
        """Hold the running job before its next evaluation."""
        self._resume.clear()

    def resume(self) -> None:
        """Let a paused job go on."""
        self._resume.set()

    def stop(self, *, wait: bool = True) -> None:
        """Stop the running job at its last accepted iterate (a valid geometry).

        Parameters
        ----------
        wait : bool, default True
            Return only once the job has stopped.
        """
        job = self._job
        if job is not None:
            job.cancel.set()
            if wait:
                job.done.wait()

    def close(self) -> None:
        """Stop the running job (and wait for the cancelled ones); no more jobs after this."""
        self._closed = True
        self.stop()
        self._resume.set()
        for job in self._ending:
            job.done.wait()
        self._ending = []

    @contextlib.contextmanager
    def hold(self) -> Iterator[None]:
        """Keep the worker at its next energy evaluation while the ``with`` block runs.

        For drawing an iterate: the worker's Python work would otherwise take
        turns with the drawing on the interpreter lock. The worker waits at most
        :data:`HOLD_S` per evaluation, and not at all once its job is cancelled.

        Yields
        ------
        None

        Examples
        --------
        >>> import gnurbs
        >>> s = Session(gnurbs.Curve(1, [0, 0, 1, 1], [[0, 0], [1, 1]]))
        >>> with s.hold():
        ...     pass
        >>> s.close()
        """
        with self._gate:
            yield

    # -- compiling in the background --
    def warmup(self, *, energy: Any = None, wait: bool = False) -> threading.Thread:
        """Compile a drag (and ``energy``'s value and gradient) in a background thread.

        Runs a short :func:`gnurbs.sculpt.move_point` on a copy of the current
        geometry (toward a point ``1e-3`` of the bounding box away) so the
        objective, the constraint residuals and their Jacobian are compiled and
        cached; ``state`` is ``"compiling"`` meanwhile. Returns the thread.

        Parameters
        ----------
        energy : Functional, optional
            Also compile this energy's value and gradient.
        wait : bool, default False
            Join the thread before returning.

        Returns
        -------
        threading.Thread
        """
        geometry = self.geometry

        def work() -> None:
            from . import operations

            try:
                u, v = _middle(geometry)
                pts = np.asarray(geometry.control_points)
                step = 1e-3 * float(np.ptp(pts.reshape(-1, pts.shape[-1]), axis=0).max() or 1.0)
                p = _point(geometry, u, v)
                operations.move_point(
                    geometry,
                    u,
                    v,
                    p + step,
                    fixed=self.fixed,
                    weights=self.weights,
                    knots=self.knots,
                    stiffness=self.stiffness,
                    weight_stiffness=self.weight_stiffness,
                    method=self.method,
                    max_iterations=50,
                    # a job's monitor: each step's constraint residuals (its own program),
                    # compiled here rather than in the first live drag
                    monitor=lambda _progress: None,
                )
                if energy is not None:
                    energy.value_and_grad(geometry)
            finally:
                self.compiling = False

        self.compiling = True
        thread = threading.Thread(target=work, daemon=True)
        thread.start()
        self._warm = thread
        if wait:
            thread.join()
        return thread


def _middle(geometry: Any) -> tuple[float, float | None]:
    dom = geometry.domain
    if np.ndim(dom[0]) == 0:
        return 0.5 * (float(dom[0]) + float(dom[1])), None
    return tuple(0.5 * (float(a) + float(b)) for a, b in dom)  # type: ignore[return-value]


def _point(geometry: Any, u: float, v: float | None) -> Any:
    if v is None:
        return np.asarray(geometry.evaluate([u]))[0]
    return np.asarray(geometry.evaluate([u], [v]))[0]
