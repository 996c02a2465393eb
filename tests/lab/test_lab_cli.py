"""``gnurbs lab`` as a process: the stdout line, signals, SIGKILL and restore."""

from __future__ import annotations

import json
import signal
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("uvicorn")

import gnurbs  # noqa: E402
import gnurbs.io  # noqa: E402
from lab_common import start_lab  # noqa: E402


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_one_stdout_line_and_a_clean_stop(tmp_path, sig):
    lab = start_lab(tmp_path)
    assert lab.url.startswith("http://127.0.0.1:") and "/?token=" in lab.url
    assert lab.api("GET", "/api/document")[0] == 200
    assert lab.stop(sig) == 0
    assert lab.rest == ""  # exactly one line on stdout


def test_sigkill_then_restart_restores_the_last_edit(tmp_path):
    file = tmp_path / "arc.json"
    gnurbs.io.save(gnurbs.quarter_circle(), file)
    lab = start_lab(tmp_path, str(file))
    body = json.dumps({"op": "move_point", "args": {"index": 1, "point": [2.0, 3.0]}}).encode()
    assert lab.api("POST", "/api/op", body)[0] == 200
    edited = lab.document()
    lab.stop(signal.SIGKILL)
    assert gnurbs.io.load(file).allclose(gnurbs.quarter_circle(), atol=0)  # FILE only on save
    again = start_lab(tmp_path, str(file))
    try:
        assert again.document() == edited
        assert "restored the last unsaved edit" in again.stderr()
        assert again.api("POST", "/api/save")[0] == 200
        assert np.array_equal(gnurbs.io.load(file).control_points[1], [2.0, 3.0])
    finally:
        assert again.stop() == 0


def test_foreign_host_warns(tmp_path):
    lab = start_lab(tmp_path, "--host", "0.0.0.0")
    try:
        assert "warning: listening on 0.0.0.0" in lab.stderr()
    finally:
        lab.stop()


def test_the_page_ships_inside_the_package_and_the_readme_shows_it():
    from importlib.resources import files

    static = files("gnurbs.lab") / "static"
    html = (static / "index.html").read_text()
    assert "/static/lab.js?token=__GNURBS_TOKEN__" in html and "https://" not in html
    assert (static / "lab.js").read_bytes()[:1] and (static / "lab.css").is_file()
    root = Path(__file__).resolve().parents[2]
    readme = (root / "README.md").read_text()
    assert ".venv/bin/gnurbs lab curve.json" in readme and "(docs/lab.png)" in readme
    assert (root / "docs" / "lab.png").read_bytes()[:4] == b"\x89PNG"
    pyproject = (root / "pyproject.toml").read_text()
    assert '"gnurbs.lab" = ["static/*"]' in pyproject


def _children(pid: int) -> dict[int, int]:
    """``{child pid: nice}`` of the processes whose parent is ``pid`` (Linux /proc)."""
    import os

    out = {}
    for p in os.listdir("/proc"):
        if not p.isdigit():
            continue
        try:
            st = Path(f"/proc/{p}/stat").read_text().rsplit(")", 1)[1].split()
            cmd = Path(f"/proc/{p}/cmdline").read_bytes()
        except OSError:
            continue
        if int(st[1]) == pid and b"gnurbs.lab.warmup" in cmd:
            out[int(p)] = int(st[16])
    return out


def _alive(pid: int) -> bool:
    try:
        st = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return False
    return st[0] != "Z"


def _warm_lab(tmp_path):
    import os
    import time

    # a fresh cache: the child has real compiling to do, so it is there to be seen
    os.environ["GNURBS_CACHE_DIR"] = str(tmp_path / "cache")
    try:
        file = tmp_path / "arc.json"
        gnurbs.io.save(gnurbs.quarter_circle(), file)
        lab = start_lab(tmp_path, str(file))
    finally:
        del os.environ["GNURBS_CACHE_DIR"]
    t0 = time.monotonic()
    kids: dict[int, int] = {}
    while not kids or 0 in kids.values():  # nice is set by the child's first statement
        assert time.monotonic() - t0 < 60, "no warm-up process"
        kids = _children(lab.proc.pid)
        time.sleep(0.05)
    return lab, kids


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc (Linux)")
def test_the_warmup_compiles_in_a_nice_19_process_then_the_page_hears_ready(tmp_path):
    import time

    lab, kids = _warm_lab(tmp_path)
    try:
        assert list(kids.values()) == [19]
        state = json.loads(lab.api("GET", "/api/live")[1])["warmup"]
        assert state["state"] == "compiling" and "curvature variation" in state["what"]
        t0 = time.monotonic()
        while state["state"] == "compiling":
            assert time.monotonic() - t0 < 600, "warm-up not done in 10 min"
            time.sleep(0.2)
            state = json.loads(lab.api("GET", "/api/live")[1])["warmup"]
        assert state["state"] == "ready", state
        assert state["seconds"] > 0 and state["error"] is None
        assert _children(lab.proc.pid) == {}  # the process is gone once done
        assert any((tmp_path / "cache" / "gnurbs-stages").iterdir())  # it wrote the store
    finally:
        assert lab.stop() == 0


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc (Linux)")
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_the_warmup_process_ends_with_the_server(tmp_path, sig):
    import time

    lab, kids = _warm_lab(tmp_path)
    (child,) = kids
    lab.stop(sig)
    t0 = time.monotonic()
    while _alive(child):  # SIGTERM: the server ends it; SIGKILL: it sees its parent gone
        assert time.monotonic() - t0 < 10, f"warm-up process {child} outlived the server ({sig})"
        time.sleep(0.05)


def test_a_failed_background_compilation_is_reported(tmp_path, monkeypatch):
    from gnurbs.lab import warmup
    from gnurbs.lab.live import Live

    blocker = tmp_path / "a-file"
    blocker.write_text("")
    # the warm-up process is told to use a cache it cannot create (a path under a file)
    monkeypatch.setattr(warmup, "cache_dir", lambda: blocker / "cache")
    sent: list[dict] = []
    from gnurbs.lab.document import Document

    live = Live(Document(geometry=gnurbs.quarter_circle()), sent.append)
    thread = live.warmup()
    assert thread is not None and live.status()["state"] == "compiling"
    assert live.warmup() is None  # the same shape is not started twice
    thread.join(300)
    state = live.status()
    assert state["state"] == "failed", state
    assert "cannot create the compilation cache" in state["error"]
    assert str(blocker) in state["error"]
    assert [m["state"] for m in sent] == ["compiling", "failed"]
    assert all(m["type"] == "warmup" for m in sent)
    assert live.warmup_pid() is None  # the process is gone
    live.close()


def test_a_b_spline_warmup_covers_the_nurbs_its_first_drag_makes(tmp_path, monkeypatch):
    """The page's default drag frees the weights: the first drag of a B-spline document makes
    it the NURBS with unit weights. That shape is warmed with the document's, so no second
    compilation starts in the middle of the drag (it did: bottle drag, 3 alternating runs,
    first-iterate median 108/111/95 -> 92/96/87 ms)."""
    from gnurbs.lab import warmup
    from gnurbs.lab.document import Document
    from gnurbs.lab.examples import example
    from gnurbs.lab.live import Live
    from gnurbs.lab.operations import Edit

    bottle = example("fig10_bottle")
    assert bottle.weights is None
    plain, nurbs = warmup.structures(bottle)
    assert plain is bottle and nurbs.weights is not None
    assert np.array_equal(nurbs.weights, np.ones(bottle.n_ctrl))
    u = np.linspace(*bottle.domain[0], 7)
    v = np.linspace(*bottle.domain[1], 7)
    np.testing.assert_allclose(nurbs.evaluate(u, v), bottle.evaluate(u, v), rtol=0, atol=1e-14)
    assert warmup.structures(nurbs) == [nurbs]
    arc = gnurbs.quarter_circle()
    (c,) = warmup.structures(arc)  # rational already
    _, unit = warmup.structures(gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]]))
    assert c is arc and np.array_equal(unit.weights, [1.0, 1.0, 1.0])

    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setattr(warmup, "cache_dir", lambda: blocker / "cache")  # fails at once
    doc = Document(geometry=bottle)
    live = Live(doc, lambda m: None)
    thread = live.warmup()
    assert thread is not None
    thread.join(300)
    doc.commit(Edit(nurbs, note="sculpt move_point"))  # what the first drag commits
    assert live.warmup() is None
    doc.commit(Edit(gnurbs.quarter_circle(), note="another shape"))
    other = live.warmup()
    assert other is not None
    other.join(300)
    live.close()


def test_the_warmup_returns_once_the_level_2_upgrades_are_done(monkeypatch):
    """gnurbs.energy.compiled runs level-0 programs first and upgrades them in a thread: the
    warm-up process exited before those upgrades, so the server compiled them in its first
    drag (a cold cache, torus: 0.38 s of CPU in the upgrade thread during the drag)."""
    from gnurbs.energy import compiled
    from gnurbs.lab import warmup

    calls = []
    real = compiled.wait_upgrades
    monkeypatch.setattr(compiled, "wait_upgrades", lambda: (calls.append(1), real())[1])
    warmup.compile_for(gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]]))
    assert calls == [1]
    assert compiled._QUEUE.unfinished_tasks == 0  # nothing left to upgrade


def test_after_the_warmup_a_live_drag_queues_no_upgrade(monkeypatch):
    """The warm-up's drag runs with a monitor, as live jobs do: each step's constraint
    residuals are a program of their own, which was compiled and upgraded in the first live
    drag (cold cache, torus: 0.42 s of upgrade CPU in the drag and 13 frames/s before, none
    and 29 frames/s after)."""
    from gnurbs.energy import compiled
    from gnurbs.lab import warmup
    from gnurbs.sculpt.live import Session

    curve = gnurbs.Curve(3, [0, 0, 0, 0, 0.4, 1, 1, 1, 1], np.arange(10.0).reshape(5, 2) ** 1.5)
    warmup.compile_for(curve)
    queued = []
    real = compiled._submit
    monkeypatch.setattr(compiled, "_submit", lambda *a: (queued.append(a[0]), real(*a))[1])
    s = Session(curve, weights=True)
    s.move_point(0.5, None, np.asarray(curve.evaluate([0.5]))[0] + 0.01, max_iterations=20)
    s.wait(timeout=120)
    s.close()
    assert queued == []


def test_the_servers_warmup_load_waits_while_a_live_job_runs(monkeypatch):
    """The in-process load of the warm-up waits for a pause of QUIET_S without edits *and*
    for the live job to end (it would take the cores and the interpreter lock from a drag)."""
    import threading
    import time

    from gnurbs.lab import live as live_mod
    from gnurbs.lab.document import Document

    live = live_mod.Live(Document(geometry=gnurbs.quarter_circle()), lambda m: None)

    class Running:
        state = "running"

    live._session = Running()
    live._warm_gen = 1
    returned = threading.Event()
    t = threading.Thread(target=lambda: (live._wait_quiet(1), returned.set()), daemon=True)
    t.start()
    assert not returned.wait(3 * live_mod.QUIET_S)  # quiet long enough, but a job runs
    Running.state = "paused"
    assert returned.wait(5)
    Running.state = "running"
    live.touch()  # an edit: the quiet time starts again
    returned.clear()
    t0 = time.monotonic()
    t = threading.Thread(target=lambda: (live._wait_quiet(1), returned.set()), daemon=True)
    t.start()
    live._session = None  # no session: only the quiet time counts
    assert returned.wait(5)
    assert time.monotonic() - t0 >= live_mod.QUIET_S * 0.9
    live.close()


def test_the_lab_socket_sends_without_nagle_delay() -> None:
    """Accepted connections get TCP_NODELAY (asyncio sets it only when the listening socket's
    proto is IPPROTO_TCP; with proto 0 each drag reply waited on Nagle: 37-39 ms round trips
    against 13-21 ms, measured by a WebSocket client on the lab)."""
    import asyncio
    import socket

    from gnurbs.lab.cli import _socket

    sock = _socket("127.0.0.1", 0)
    seen: list[int] = []

    async def main() -> None:
        def accepted(reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
            s = writer.get_extra_info("socket")
            seen.append(s.getsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY))
            writer.close()

        server = await asyncio.start_server(accepted, sock=sock)
        _, writer = await asyncio.open_connection(*sock.getsockname())
        for _ in range(100):
            if seen:
                break
            await asyncio.sleep(0.01)
        writer.close()
        server.close()
        await server.wait_closed()

    asyncio.run(main())
    assert seen and seen[0] != 0
