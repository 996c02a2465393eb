"""GNURBS Lab responsiveness in Chromium: drag-step latency and time to interactive.

Run: ``.venv/bin/python benchmarks/bench_lab.py [--steps 300] [--json] [--sculpt]``

Needs ``.[test]`` (starlette, uvicorn, playwright) and Debian's ``/usr/bin/chromium``.

1. *Time to interactive*: wall time from starting ``gnurbs lab FILE`` (a new process) to the
   stdout line, and to ``window.gnurbsLab.ready`` resolved in the page (first scene drawn),
   with warm caches (a first run of the same command warms numba's on-disk cache first).
2. *Drag step*: a 20-control-point quadratic 2-D GNURBS; control point 7 is dragged by pointer
   events dispatched in the page; one step is the time from the pointermove event to the DOM
   redrawn with the server's reply (WebSocket message, ``move_point``, the scene with
   ``to_nurbs``, the basis panel, JSON, parse, SVG redraw of the view, ruler, basis panel and
   hodograph), and to the next animation frame (what the user sees). The goal of issue 10 is a
   95th percentile under 30 ms. The drag starts right after the page is ready, while the
   lab's background compilation of the document's energies (issue 11, a nice-19 process,
   :mod:`gnurbs.lab.warmup`) runs: that server gets an empty compilation cache of its own, so
   the compiling really overlaps the drag (``--warm-cache``: the user's cache, where a
   previous run left the executables to load). The CPU time per step of the server process
   and of Chromium's renderer processes (Linux /proc) is reported beside the wall times: it is
   less sensitive to other load on the machine.
3. The same step on the server alone, in this process (``Document.apply`` + ``scene`` +
   the reply's JSON encoding), wall and CPU time, the reference for the page's figure.
4. ``--sculpt`` (issue 11): live sculpting of the 6 x 6 periodic torus (Fig. 9) and the
   10 x 13 bottle (Fig. 10) in the page. After the background compilation is reported done
   (its wall time is recorded), a surface point is dragged by pointer events dispatched in
   the page: *first-iterate latency* is the time from a pointermove to the page receiving
   the first streamed frame of the job that target started (POST, ``gnurbs.sculpt.live``
   restart from the current iterate, first accepted step, scene, WebSocket); the
   *streaming rate* counts, for the last target (a long move), the iterates per second the
   frames report and the frames per second the page receives and draws. Goals: < 100 ms,
   >= 20 Hz. Load-insensitive figures beside them: the page's drawing time per frame, the
   renderer's main-thread busy time and the GPU process's CPU (SwiftShader) per render, the
   server's CPU per target, and the median of each stage of the first-iterate path (page
   marks against the frames' server clock); the 1-minute load average before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

import gnurbs
import gnurbs.io

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from lab_common import chromium, start_lab  # noqa: E402

DRAG_JS = """async (n) => {
  const lab = window.gnurbsLab;
  const p = lab.controlPointScreen(7);
  const el = document.querySelector('#main-view circle.ctrl[data-i="7"]');
  el.dispatchEvent(new PointerEvent('pointerdown', {bubbles: true, clientX: p.x, clientY: p.y}));
  const dom = [], frame = [];
  for (let i = 0; i < n; i++) {
    const t0 = performance.now();
    window.dispatchEvent(new PointerEvent('pointermove',
      {clientX: p.x + 40 * Math.sin(i / 15), clientY: p.y + 30 * Math.cos(i / 11)}));
    await lab.idle();
    dom.push(performance.now() - t0);
    await new Promise((r) => requestAnimationFrame(() => r()));
    frame.push(performance.now() - t0);
  }
  window.dispatchEvent(new PointerEvent('pointerup', {}));
  await lab.idle();
  return {dom, frame};
}"""


def gnurbs20() -> gnurbs.Curve:
    """The benchmark's curve: 20 control points on a wave, degree 2, decoupled weights."""
    rng = np.random.default_rng(10)
    x = np.linspace(0, 10, 20)
    cp = np.stack([x, np.sin(x) + 0.2 * rng.standard_normal(20)], axis=1)
    w = rng.uniform(0.5, 2.0, (20, 2))
    return gnurbs.Curve(2, gnurbs.knots.clamped_uniform(20, 2), cp, w)


SCULPT_JS = """async ([x, y, n, pauseMs]) => {
  const lab = window.gnurbsLab;
  const el = document.querySelector('#view3d canvas');
  const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
  const until = async (f, ms) => {
    const t = performance.now();
    for (;;) {
      const v = f();
      if (v) return v;
      if (performance.now() - t > ms) return null;
      await sleep(2);
    }
  };
  el.dispatchEvent(new PointerEvent('pointerdown', {bubbles: true, clientX: x, clientY: y}));
  const lat = [], shown = [], trace = [];
  for (let i = 1; i <= n; i++) {
    const t0 = performance.now();
    window.dispatchEvent(new PointerEvent('pointermove',
      {clientX: x + 12 * Math.sin(i / 3), clientY: y - 10 * Math.cos(i / 4)}));
    const first = () => {
      const l = lab.lastSculpt();
      return l && l.sent >= t0 && lab.frames().find((f) => f.job === l.job && f.at >= t0);
    };
    const f = await until(first, 10000);
    lat.push(f ? f.at - t0 : null);
    // the first frame drawn (a frame received before the page's next animation frame may be
    // replaced by a newer one of the same job, never drawn itself)
    const drawn = () => lab.frames().find((g) => g.job === f.job && g.at >= t0 && g.drawn);
    const d = f && await until(drawn, 10000);
    shown.push(d ? d.drawn - t0 : null);
    const l = lab.lastSculpt();
    if (f) trace.push({t0: performance.timeOrigin + t0, sent: performance.timeOrigin + l.sent,
                       at: performance.timeOrigin + f.at, clock: f.clock});
    await sleep(pauseMs);
  }
  window.dispatchEvent(new PointerEvent('pointermove', {clientX: x + 60, clientY: y - 45}));
  window.dispatchEvent(new PointerEvent('pointerup', {clientX: x + 60, clientY: y - 45}));
  await lab.sculptIdle();
  const job = lab.lastSculpt().job;
  const fr = lab.frames().filter((f) => f.job === job);
  const all = lab.frames().filter((f) => f.draw !== undefined);
  return {lat, shown, trace, frames: fr.map((f) => [f.iteration, f.at, f.drawn ?? null]),
          draw: all.map((f) => f.draw)};
}"""


def _visible(page) -> tuple[float, float]:
    """A screen point whose pick round-trips (the front-most surface point there)."""
    s = page.evaluate("window.gnurbsLab.scene()")
    for fu in (0.5, 0.4, 0.6, 0.3, 0.7):
        for fv in (0.5, 0.3, 0.7, 0.2, 0.8):
            u = s["u"][0] + fu * (s["u"][-1] - s["u"][0])
            v = s["v"][0] + fv * (s["v"][-1] - s["v"][0])
            p = page.evaluate("([u, v]) => window.gnurbsLab.surfacePointScreen(u, v)", [u, v])
            q = page.evaluate("([x, y]) => window.gnurbsLab.surfacePick(x, y)", [p["x"], p["y"]])
            if q is not None and abs(q[0] - u) < 1e-3 and abs(q[1] - v) < 1e-3:
                return p["x"], p["y"]
    raise AssertionError("no visible surface point")


def _stages(trace: list[dict]) -> dict[str, float]:
    """Median milliseconds of each stage of the first-iterate path, from the page's marks
    (performance.timeOrigin + now) and the frames' server clock (epoch seconds, same host)."""
    stages = {
        "pointermove_to_post": lambda t: t["sent"] - t["t0"],
        "post_to_server": lambda t: t["clock"]["posted"] * 1e3 - t["sent"],
        "server_to_job_started": lambda t: (t["clock"]["started"] - t["clock"]["posted"]) * 1e3,
        "job_started_to_iterate": lambda t: (t["clock"]["iterate"] - t["clock"]["started"]) * 1e3,
        "iterate_to_scene": lambda t: (t["clock"]["drawn"] - t["clock"]["iterate"]) * 1e3,
        "scene_to_page": lambda t: t["at"] - t["clock"]["drawn"] * 1e3,
    }
    out = {}
    for name, f in stages.items():
        xs = [f(t) for t in trace if t.get("clock") and "started" in t["clock"]]
        out[name] = statistics.median(xs) if xs else float("nan")
    return out


def _cpu_by_kind(root: int) -> dict[str, float]:
    """CPU seconds (user + system) of the descendants of process ``root`` by kind: Chromium's
    GPU process (SwiftShader rasterizes there), its renderers, the lab server, the rest."""
    import os

    children: dict[int, list[tuple[int, float, str]]] = {}
    tick = os.sysconf("SC_CLK_TCK")
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            rest = Path(f"/proc/{d}/stat").read_text().rsplit(")", 1)[1].split()
            cmd = Path(f"/proc/{d}/cmdline").read_text()
        except OSError:
            continue
        cpu = (int(rest[11]) + int(rest[12])) / tick
        children.setdefault(int(rest[1]), []).append((int(d), cpu, cmd))
    out: dict[str, float] = {}
    todo = [root]
    while todo:
        for pid, cpu, cmd in children.get(todo.pop(), []):
            todo.append(pid)
            kind = (
                "gpu"
                if "--type=gpu-process" in cmd
                else "renderer"
                if "--type=renderer" in cmd
                else "lab"
                if "gnurbs.cli" in cmd
                else "other"
            )
            out[kind] = out.get(kind, 0.0) + cpu
    return out


def sculpt_case(browser, tmp: Path, name: str, targets: int) -> dict[str, float]:
    import os

    from gnurbs.lab.examples import example

    file = tmp / f"{name}.json"
    gnurbs.io.save(example(name), file)
    t0 = time.perf_counter()
    lab = start_lab(tmp, str(file))
    page = browser.new_page(viewport={"width": 1300, "height": 1000})
    page.goto(lab.url)
    page.evaluate("window.gnurbsLab.ready")
    # polled: the page's CSP refuses wait_for_function's eval of a string predicate
    while (state := page.evaluate("document.querySelector('#warmup').dataset.state")) != "ready":
        assert state != "failed", page.locator("#warmup").inner_text()
        assert time.perf_counter() - t0 < 1200, "background compilation not done in 20 min"
        page.wait_for_timeout(100)
    warm = time.perf_counter() - t0
    x, y = _visible(page)
    page.evaluate(SCULPT_JS, [x, y, 3, 300])  # the first jobs of a drag (compiled already)
    page.evaluate("window.gnurbsLab.idle()")
    x, y = _visible(page)  # that drag moved the surface: a point on it now
    cdp = page.context.new_cdp_session(page)
    cdp.send("Performance.enable")

    def busy() -> float:
        metrics = cdp.send("Performance.getMetrics")["metrics"]
        return next(m["value"] for m in metrics if m["name"] == "TaskDuration")

    load0, b0, k0 = os.getloadavg()[0], busy(), _cpu_by_kind(os.getpid())
    n0 = page.evaluate("window.gnurbsLab.renders()")
    res = page.evaluate(SCULPT_JS, [x, y, targets, 250])
    b1, k1, load1 = busy(), _cpu_by_kind(os.getpid()), os.getloadavg()[0]
    renders = page.evaluate("window.gnurbsLab.renders()") - n0
    page.close()
    lab.stop()
    cpu = {k: k1[k] - k0.get(k, 0.0) for k in k1}
    lat = [t for t in res["lat"] if t is not None]
    shown = [t for t in res["shown"] if t is not None]
    fr = res["frames"]
    span = (fr[-1][1] - fr[0][1]) / 1e3 if len(fr) > 1 else float("nan")
    drawn = [f for f in fr if f[2] is not None]
    nan = float("nan")
    return {
        "warmup_wall_s": warm,
        "targets": targets,
        "missed": len(res["lat"]) - len(lat),
        "first_iterate_median_ms": statistics.median(lat) if lat else nan,
        "first_iterate_p95_ms": pct(lat, 95) if lat else nan,
        "first_iterate_drawn_median_ms": statistics.median(shown) if shown else nan,
        "stages_median_ms": _stages(res["trace"]),
        "iterates_per_s": (fr[-1][0] - fr[0][0]) / span if len(fr) > 1 else nan,
        "frames_per_s": (len(fr) - 1) / span if len(fr) > 1 else nan,
        "frames_drawn_per_s": len(drawn) / span if len(fr) > 1 else nan,
        "last_job_iterations": fr[-1][0] if fr else 0,
        "page_draw_median_ms": statistics.median(res["draw"]) if res["draw"] else nan,
        "renders": renders,
        "renderer_busy_per_render_ms": (b1 - b0) * 1e3 / renders if renders else nan,
        "gpu_process_cpu_per_render_ms": cpu.get("gpu", nan) * 1e3 / renders if renders else nan,
        # the optimizer's iterations toward each target included (the job runs until the next)
        "server_cpu_per_target_ms": cpu.get("lab", nan) * 1e3 / (targets + 1),
        "loadavg_1min": [load0, load1],
    }


def sculpt_main(targets: int, as_json: bool) -> int:
    tmp = Path(tempfile.mkdtemp(prefix="bench-lab-sculpt-"))
    out = {}
    with chromium() as browser:
        for name in ("fig9_torus", "fig10_bottle"):
            out[name] = sculpt_case(browser, tmp, name, targets)
    if as_json:
        print(json.dumps(out, indent=2))
        return 0
    print("GNURBS Lab live sculpting (Chromium headless, SwiftShader WebGL)")
    for name, r in out.items():
        print(
            f"  {name}: compiled in the background in {r['warmup_wall_s']:.1f} s wall; "
            f"first iterate after a pointermove median {r['first_iterate_median_ms']:.0f} ms, "
            f"p95 {r['first_iterate_p95_ms']:.0f} ms ({r['missed']} of {r['targets']} missed), "
            f"drawn {r['first_iterate_drawn_median_ms']:.0f} ms; "
            f"stream {r['iterates_per_s']:.0f} iterates/s, {r['frames_per_s']:.0f} frames/s "
            f"received, {r['frames_drawn_per_s']:.0f} drawn (goals < 100 ms, >= 20 Hz)"
        )
        st = ", ".join(f"{k} {v:.0f}" for k, v in r["stages_median_ms"].items())
        print(f"    stages (median ms): {st}")
        print(
            f"    per render: page draw {r['page_draw_median_ms']:.1f} ms, renderer main thread "
            f"{r['renderer_busy_per_render_ms']:.1f} ms, GPU process (SwiftShader) "
            f"{r['gpu_process_cpu_per_render_ms']:.1f} ms CPU; server "
            f"{r['server_cpu_per_target_ms']:.0f} ms CPU per target (its iterations "
            "included); load "
            f"{r['loadavg_1min'][0]:.1f} -> {r['loadavg_1min'][1]:.1f}"
        )
    return 0


def pct(xs: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(xs), q))


def _drag_lab(tmp: Path, file: Path, *, warm: bool) -> Any:
    """The lab of the drag benchmark; unless ``warm``, with an empty compilation cache."""
    if warm:
        return start_lab(tmp, str(file))
    old = os.environ.get("GNURBS_CACHE_DIR")
    os.environ["GNURBS_CACHE_DIR"] = tempfile.mkdtemp(prefix="jax-", dir=tmp)
    try:
        return start_lab(tmp, str(file))
    finally:
        if old is None:
            del os.environ["GNURBS_CACHE_DIR"]
        else:
            os.environ["GNURBS_CACHE_DIR"] = old


def time_to_interactive(browser, tmp: Path, file: Path) -> dict[str, float]:
    t0 = time.perf_counter()
    lab = start_lab(tmp, str(file))
    t_line = time.perf_counter() - t0
    page = browser.new_page(viewport={"width": 1300, "height": 900})
    page.goto(lab.url)
    page.evaluate("window.gnurbsLab.ready")
    t_ready = time.perf_counter() - t0
    cpu = _cpu_seconds(lab.proc.pid)
    page.close()
    lab.stop()
    return {"stdout_line_s": t_line, "interactive_s": t_ready, "server_cpu_s": cpu}


def _cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process so far (Linux /proc), NaN elsewhere."""
    import os

    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return float("nan")
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _tree_cpu(root: int, server: int) -> dict[str, float]:
    """CPU seconds so far of the lab ``server`` (its own, children apart), of its warm-up
    children, and of the Chromium renderers among the descendants of ``root`` (Linux /proc)."""
    import os

    tck = os.sysconf("SC_CLK_TCK")
    info: dict[int, tuple[int, bytes, float]] = {}
    reaped_s = 0.0
    for p in Path("/proc").iterdir():
        if not p.name.isdigit():
            continue
        try:
            st = (p / "stat").read_text().rsplit(")", 1)[1].split()
            # utime + stime; for the server also cutime + cstime (its warm-up children reaped)
            own, reaped = int(st[11]) + int(st[12]), int(st[13]) + int(st[14])
            info[int(p.name)] = (int(st[1]), (p / "cmdline").read_bytes(), own / tck)
            if int(p.name) == server:
                reaped_s = reaped / tck
        except (OSError, IndexError):
            continue

    def under(pid: int, top: int) -> bool:
        while pid in info and pid > 1:
            if pid == top:
                return True
            pid = info[pid][0]
        return False

    out = {"server": 0.0, "warmup": reaped_s, "renderer": 0.0}
    for pid, (_, cmd, t) in info.items():
        if pid == server:
            out["server"] += t
        elif under(pid, server):
            out["warmup"] += t
        elif b"--type=renderer" in cmd and under(pid, root):
            out["renderer"] += t
    return out


def server_step(n: int) -> dict[str, float]:
    from gnurbs.lab.document import Document
    from gnurbs.lab.scene import scene
    from gnurbs.lab.server import _dumps

    doc = Document(geometry=gnurbs20())
    p0 = np.asarray(doc.geometry.control_points)[7]
    wall, cpu = [], []
    for i in range(n):
        t0, c0 = time.perf_counter(), time.process_time()
        point = [float(p0[0] + 0.3 * np.sin(i / 15)), float(p0[1] + 0.2 * np.cos(i / 11))]
        doc.apply("move_point", {"index": 7, "point": point, "drag": "bench"})
        _dumps({"type": "reply", "scene": scene(doc.geometry)})
        wall.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.process_time() - c0) * 1e3)
    return {
        "median_ms": statistics.median(wall),
        "p95_ms": pct(wall, 95),
        "cpu_median_ms": statistics.median(cpu),
        "cpu_p95_ms": pct(cpu, 95),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--webgl", action="store_true", help="launch with SwiftShader WebGL")
    ap.add_argument("--sculpt", action="store_true", help="only the live-sculpting figures")
    ap.add_argument("--targets", type=int, default=20, help="drag targets per sculpt case")
    ap.add_argument(
        "--warm-cache",
        action="store_true",
        help="drag with the user's compilation cache (default: an empty one, so the background "
        "compilation runs during the drag)",
    )
    args = ap.parse_args()
    if args.sculpt:
        return sculpt_main(args.targets, args.json)
    tmp = Path(tempfile.mkdtemp(prefix="bench-lab-"))
    file = tmp / "gnurbs20.json"
    gnurbs.io.save(gnurbs20(), file)
    out: dict[str, Any] = {}
    with chromium(webgl=args.webgl) as browser:
        time_to_interactive(browser, tmp, file)  # warms numba's cache and the OS caches
        out["time_to_interactive"] = time_to_interactive(browser, tmp, file)
        lab = _drag_lab(tmp, file, warm=args.warm_cache)
        page = browser.new_page(viewport={"width": 1300, "height": 900})
        page.goto(lab.url)
        page.evaluate("window.gnurbsLab.ready")
        page.evaluate(DRAG_JS, 20)  # warm-up
        warm0 = page.evaluate("document.querySelector('#warmup').dataset.state")
        cdp = page.context.new_cdp_session(page)
        cdp.send("Performance.enable")

        def busy() -> float:
            metrics = cdp.send("Performance.getMetrics")["metrics"]
            return next(m["value"] for m in metrics if m["name"] == "TaskDuration")

        n0 = len(page.evaluate("window.gnurbsLab.renderTimes()"))
        b0, c0 = busy(), _tree_cpu(os.getpid(), lab.proc.pid)
        res = page.evaluate(DRAG_JS, args.steps)
        b1, c1 = busy(), _tree_cpu(os.getpid(), lab.proc.pid)
        warm1 = page.evaluate("document.querySelector('#warmup').dataset.state")
        draw = page.evaluate("window.gnurbsLab.renderTimes()")[n0:]
        doc = gnurbs.io.loads(json.dumps(lab.document()))
        page.close()
        lab.stop()
    moved = np.flatnonzero(np.any(doc.control_points != gnurbs20().control_points, axis=1))
    assert moved.tolist() == [7], moved  # the drag edited exactly the dragged point
    out["drag_step_ms"] = {
        "steps": args.steps,
        "to_dom_median": statistics.median(res["dom"]),
        "to_dom_p95": pct(res["dom"], 95),
        "to_frame_median": statistics.median(res["frame"]),
        "to_frame_p95": pct(res["frame"], 95),
        "page_draw_median": statistics.median(draw),
        "page_draw_p95": pct(draw, 95),
        "renderer_busy_per_step": (b1 - b0) * 1e3 / args.steps,
        "cpu_per_step": {k: (c1[k] - c0[k]) * 1e3 / args.steps for k in c1},
        "warmup_state": [warm0, warm1],  # at the drag's start and end
        "cache": "user's" if args.warm_cache else "empty",
    }
    out["server_only_ms"] = server_step(args.steps)
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    tti, d, s = out["time_to_interactive"], out["drag_step_ms"], out["server_only_ms"]
    print("GNURBS Lab, 20-control-point quadratic 2-D GNURBS (Chromium headless)")
    print(
        f"  time to interactive: stdout line {tti['stdout_line_s']:.2f} s, "  # type: ignore[index]
        f"page ready {tti['interactive_s']:.2f} s (goal < 5 s); "  # type: ignore[index]
        f"server CPU until then {tti['server_cpu_s']:.2f} s"
    )  # type: ignore[index]
    print(
        f"  drag step to DOM:   median {d['to_dom_median']:.1f} ms, "  # type: ignore[index]
        f"p95 {d['to_dom_p95']:.1f} ms (goal p95 < 30 ms)"
    )  # type: ignore[index]
    print(
        f"  drag step to frame: median {d['to_frame_median']:.1f} ms, "  # type: ignore[index]
        f"p95 {d['to_frame_p95']:.1f} ms"
    )  # type: ignore[index]
    print(
        f"  page drawing a scene: median {d['page_draw_median']:.1f} ms, "  # type: ignore[index]
        f"p95 {d['page_draw_p95']:.1f} ms; renderer main thread busy "  # type: ignore[index]
        f"{d['renderer_busy_per_step']:.1f} ms per step"
    )  # type: ignore[index]
    cpu, ws = d["cpu_per_step"], d["warmup_state"]  # type: ignore[index]
    print(
        f"  CPU per step: server {cpu['server']:.1f} ms, renderer {cpu['renderer']:.1f} ms, "
        f"background compilation {cpu['warmup']:.1f} ms; compilation {ws[0]} at the drag's "
        f"start, {ws[1]} at its end ({d['cache']} compilation cache)"  # type: ignore[index]
    )
    print(
        f"  server alone:       median {s['median_ms']:.1f} ms, p95 {s['p95_ms']:.1f} ms; "  # type: ignore[index]
        f"CPU median {s['cpu_median_ms']:.1f} ms, p95 {s['cpu_p95_ms']:.1f} ms"
    )  # type: ignore[index]
    return 0


if __name__ == "__main__":
    sys.exit(main())
