"""Background jobs: long computations that run beside the server and can be stopped.

A job runs ``fn(progress, stop)`` in a worker thread: ``progress(**state)`` records
its latest state (iterations, energy, ...), ``stop`` is a :class:`threading.Event`
the function polls between iterations. The result (a geometry) is handed to
``on_done`` (the lab commits it to the document as one undo step). Live sculpting
(issue 11, ``POST /api/sculpt``, ``GET /api/jobs/ID``, ``POST /api/jobs/ID/stop``)
runs its :mod:`gnurbs.sculpt` sessions here.

>>> jobs = Jobs()
>>> def count(progress, stop):
...     for i in range(3):
...         progress(iterations=i + 1)
...     return "result"
>>> job = jobs.start("count", count)
>>> job.wait(5.0), job.state()["iterations"], job.state()["done"]
('result', 3, True)
"""

from __future__ import annotations

import itertools
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Generic, TypeVar

from .._errors import ParameterError

__all__ = ["Job", "Jobs"]

T = TypeVar("T")
"""The result type of a job's function."""


@dataclass
class Job(Generic[T]):
    """One background computation; read it with :meth:`state`.

    ``result`` is what the job's function returned (``None`` until then, and when it
    raised); ``error`` is ``"ExceptionType: message"`` when it (or ``on_done``) raised.
    """

    id: str
    kind: str
    stop_event: threading.Event = field(default_factory=threading.Event)
    _state: dict[str, Any] = field(default_factory=dict)
    _done: threading.Event = field(default_factory=threading.Event)
    _lock: threading.Lock = field(default_factory=threading.Lock)
    result: T | None = None
    error: str | None = None

    def progress(self, **state: Any) -> None:
        """Record the job's latest state (the ``progress`` the job's function is given).

        Parameters
        ----------
        **state
            JSON-able values (``iterations=3``, ``energy=0.5``, ...), merged into the
            state :meth:`state` reports (a key given again replaces its old value).
        """
        with self._lock:
            self._state.update(state)

    def state(self) -> dict[str, Any]:
        """``{"id", "kind", "done", "stopped", "error", ...latest progress}``.

        Returns
        -------
        dict of str to object
            A new dict: ``done`` (the function has ended), ``stopped`` (a stop was asked),
            ``error`` (None or ``"ExceptionType: message"``) and the keys given to
            :meth:`progress` so far.
        """
        with self._lock:
            return {
                "id": self.id,
                "kind": self.kind,
                "done": self._done.is_set(),
                "stopped": self.stop_event.is_set(),
                "error": self.error,
                **self._state,
            }

    def stop(self) -> None:
        """Ask the job to stop: sets :attr:`stop_event`, which its function polls; returns at
        once."""
        self.stop_event.set()

    def wait(self, timeout: float | None = None) -> T | None:
        """Block until the job's function has ended (or ``timeout`` has passed).

        Parameters
        ----------
        timeout : float or None, default None
            Seconds to wait at most; ``None``: until the end.

        Returns
        -------
        T or None
            :attr:`result`: what the function returned, ``None`` when it raised or has
            not ended within ``timeout``.
        """
        self._done.wait(timeout)
        return self.result


class Jobs:
    """The jobs of one lab server (thread-safe)."""

    def __init__(self) -> None:
        self._jobs: dict[str, Job[Any]] = {}
        self._ids = itertools.count(1)
        self._lock = threading.Lock()

    def start(
        self,
        kind: str,
        fn: Callable[[Callable[..., None], threading.Event], T],
        *,
        on_done: Callable[[T], None] | None = None,
        job_id: str | None = None,
    ) -> Job[T]:
        """Run ``fn(progress, stop)`` in a daemon thread; returns its :class:`Job` (its id
        ``job_id`` when given, from :meth:`new_id`).

        Parameters
        ----------
        kind : str
            What the job does (``"sculpt:move_point"``, ...), reported in its state.
        fn : callable
            ``fn(progress, stop) -> result``: ``progress`` is the job's :meth:`Job.progress`,
            ``stop`` its :attr:`Job.stop_event`.
        on_done : callable, optional
            ``on_done(result)``, called in the job's thread when ``fn`` returned (not when
            it raised); an exception it raises becomes the job's ``error``.
        job_id : str, optional
            The job's id; default the next number of this :class:`Jobs` (``"1"``, ``"2"``,
            ...).

        Returns
        -------
        Job
            The job, registered under its id and already started.
        """
        with self._lock:
            job: Job[T] = Job(id=job_id or str(next(self._ids)), kind=kind)
            self._jobs[job.id] = job

        def run() -> None:
            try:
                job.result = fn(job.progress, job.stop_event)
                if on_done is not None:
                    on_done(job.result)
            except Exception as exc:  # reported through the job's state
                job.error = f"{type(exc).__name__}: {exc}"
            finally:
                job._done.set()

        threading.Thread(target=run, name=f"gnurbs-lab-job-{job.id}", daemon=True).start()
        return job

    def new_id(self) -> str:
        """A fresh job id (for a function that must know its job's id before it starts).

        Returns
        -------
        str
            The next number of this :class:`Jobs`, as a string; pass it as ``job_id`` to
            :meth:`start`.
        """
        with self._lock:
            return str(next(self._ids))

    def get(self, job_id: str) -> Job[Any]:
        """The job of id ``job_id`` (finished jobs stay registered).

        Parameters
        ----------
        job_id : str

        Returns
        -------
        Job

        Raises
        ------
        ParameterError
            When no job has that id.
        """
        with self._lock:
            job = self._jobs.get(job_id)
        if job is None:
            raise ParameterError(f"no job with id {job_id!r}")
        return job

    def stop_all(self) -> None:
        """Ask every job to stop (:meth:`Job.stop`); does not wait for them."""
        with self._lock:
            jobs = list(self._jobs.values())
        for job in jobs:
            job.stop()
