"""Where the test suite's time goes: a pytest plugin (issue 15 point 6).

Per test (setup + call + teardown) it records the wall time, the process's CPU time
(all threads: background compiles included) and, from JAX's monitoring events, the
seconds spent tracing and lowering (``jaxpr_trace``, ``jaxpr_to_mlir_module``) and
compiling in XLA (``backend_compile``), with the number of backend compiles and the
seconds of those made by the background upgrades of :mod:`gnurbs.energy.compiled`
(thread ``gnurbs-jit-upgrade``). Each xdist worker writes ``DIR/profile-<worker>.json``;
``summarize`` adds them up::

    GNURBS_TEST_PROFILE=/tmp/prof PYTHONPATH=benchmarks \\
        .venv/bin/python -m pytest -p pytest_profile
    .venv/bin/python benchmarks/pytest_profile.py /tmp/prof

It measures only: no test changes its behaviour when the plugin is loaded.
"""

from __future__ import annotations

import collections
import json
import os
import sys
import threading
import time
from pathlib import Path
from typing import Any

import pytest

_EVENTS = {
    "/jax/core/compile/jaxpr_trace_duration": "trace",
    "/jax/core/compile/jaxpr_to_mlir_module_duration": "lower",
    "/jax/core/compile/backend_compile_duration": "compile",
}
_now: dict[str, float] = collections.defaultdict(float)
_rows: dict[str, dict[str, float]] = {}


def _listen(event: str, seconds: float, **_: Any) -> None:
    name = _EVENTS.get(event)
    if name is not None:
        _now[name] += seconds
        if name == "compile":
            _now["n_compiles"] += 1
            if threading.current_thread().name == "gnurbs-jit-upgrade":
                _now["upgrade"] += seconds


def pytest_configure(config: pytest.Config) -> None:
    import jax.monitoring

    jax.monitoring.register_event_duration_secs_listener(_listen)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item: pytest.Item, nextitem: pytest.Item | None) -> Any:
    before = dict(_now)
    start = time.time()
    w, c = time.perf_counter(), time.process_time()
    yield
    row = {
        k: _now[k] - before.get(k, 0.0)
        for k in ("trace", "lower", "compile", "n_compiles", "upgrade")
    }
    row |= {"wall": time.perf_counter() - w, "cpu": time.process_time() - c, "start": start}
    _rows[item.nodeid] = row


def pytest_sessionfinish(session: pytest.Session) -> None:
    out = os.environ.get("GNURBS_TEST_PROFILE")
    if not out or not _rows:
        return
    worker = os.environ.get("PYTEST_XDIST_WORKER", "main")
    Path(out).mkdir(parents=True, exist_ok=True)
    (Path(out) / f"profile-{worker}.json").write_text(json.dumps(_rows))


def _timeline(per_worker: dict[str, dict[str, dict[str, float]]]) -> None:
    """Each worker's first start, last end and busy time (wall seconds from the first start)."""
    stamped = {w: r for w, r in per_worker.items() if r and all("start" in x for x in r.values())}
    if not stamped:
        return
    t0 = min(x["start"] for r in stamped.values() for x in r.values())
    for w, r in sorted(stamped.items()):
        first = min(x["start"] for x in r.values()) - t0
        last = max(x["start"] + x["wall"] for x in r.values()) - t0
        busy = sum(x["wall"] for x in r.values())
        print(f"{w}: tests from {first:.1f} s to {last:.1f} s, {busy:.1f} s in {len(r)} tests")


def summarize(folder: str, top: int = 40) -> None:
    """Print the totals, each worker's span and the ``top`` tests and files by CPU time."""
    rows: dict[str, dict[str, float]] = {}
    per_worker: dict[str, dict[str, dict[str, float]]] = {}
    for p in sorted(Path(folder).glob("profile-*.json")):
        per_worker[p.stem.removeprefix("profile-")] = json.loads(p.read_text())
        rows |= per_worker[p.stem.removeprefix("profile-")]
    keys = ("wall", "cpu", "compile", "trace", "lower", "n_compiles", "upgrade")
    total = {k: sum(r[k] for r in rows.values()) for k in keys}
    print(f"{len(rows)} tests: " + ", ".join(f"{k} {total[k]:.1f}" for k in keys))
    _timeline(per_worker)
    files: dict[str, dict[str, float]] = collections.defaultdict(lambda: dict.fromkeys(keys, 0.0))
    for node, r in rows.items():
        for k in keys:
            files[node.split("::")[0]][k] += r[k]
    for title, table in (("tests", rows), ("files", files)):
        print(f"\ntop {top} {title} by CPU s: cpu wall compile upgrade trace+lower n_compiles")
        for name, r in sorted(table.items(), key=lambda kv: -kv[1]["cpu"])[:top]:
            tl = r["trace"] + r["lower"]
            print(
                f"{r['cpu']:7.1f} {r['wall']:7.1f} {r['compile']:7.1f} {r['upgrade']:7.1f} "
                f"{tl:6.1f} {int(r['n_compiles']):5d}  {name}"
            )


if __name__ == "__main__":
    summarize(sys.argv[1], *(int(a) for a in sys.argv[2:3]))
