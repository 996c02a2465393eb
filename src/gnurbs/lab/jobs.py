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
from typing import Any

from .._errors import ParameterError

__all__ = ["Job", "Jobs"]


@dataclass
class Job:
    """One background computation; read it with :meth:`state`."""

    id: str
    kind: str
    stop_event: threading.Event = field(default_factory=threading.Event)
    _state: dict[str, Any] = field(default_factory=dict)
    _done: threading.Event = field(default_factory=threading.Event)
    _lock: threading.Lock = field(default_factory=threading.Lock)
    result: Any = None
    error: str | None = None

    def progress(self, **state: Any) -> None:
        with self._lock:
            self._state.update(state)

    def state(self) -> dict[str, Any]:
        """``{"id", "kind", "done", "stopped", "error", ...latest progress}``."""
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
        self.stop_event.set()

    def wait(self, timeout: float | None = None) -> Any:
        self._done.wait(timeout)
        return self.result


class Jobs:
    """The jobs of one lab server (thread-safe)."""

    def __init__(self) -> None:
        self._jobs: dict[str, Job] = {}
        self._ids = itertools.count(1)
        self._lock = threading.Lock()

    def start(
        self,
        kind: str,
        fn: Callable[[Callable[..., None], threading.Event], Any],
        *,
        on_done: Callable[[Any], None] | None = None,
        job_id: str | None = None,
    ) -> Job:
        """Run ``fn(progress, stop)`` in a daemon thread; returns its :class:`Job` (its id
        ``job_id`` when given, from :meth:`new_id`)."""
        with self._lock:
            job = Job(id=job_id or str(next(self._ids)), kind=kind)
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
        """A fresh job id (for a function that must know its job's id before it starts)."""
        with self._lock:
            return str(next(self._ids))

    def get(self, job_id: str) -> Job:
        with self._lock:
            job = self._jobs.get(job_id)
        if job is None:
            raise ParameterError(f"no job with id {job_id!r}")
        return job

    def stop_all(self) -> None:
        with self._lock:
            jobs = list(self._jobs.values())
        for job in jobs:
            job.stop()
