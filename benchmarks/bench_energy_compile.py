"""Compile time of the energies and the live sculpting session (issue 11, point 2).

For every built-in energy (and a linear combination) on the Fig. 9 torus fit
(6 x 6 patches, 9 x 9 stored control points) and the Fig. 10 bottle (10 x 13
patches), each case in a fresh Python process:

* ``cold``: the first ``functional.value_and_grad(geometry)`` (trace, lower,
  XLA compile, first run) with an empty persistent JAX compilation cache;
* ``cached``: the same first call in a second fresh process that finds the
  persistent cache filled by the first;
* ``ms/eval``: one value-and-gradient evaluation afterwards (best of 10);
  ``opt``: the same with ``optimized=True`` (the executables every
  evaluation of an optimization run uses, :data:`gnurbs.optimize.RUN_LEVEL`;
  absent in trees from before the fast-compile stages).

Each time is given as wall and process CPU seconds (``time.process_time``):
on a shared, loaded machine the CPU time is the figure to compare. The
``move_point`` rows time ``gnurbs.sculpt.move_point`` (least motion, point
constraint, control points and weights free): its compile (the report's
``first_evaluation_time``, which counts the objective, the constraint
residuals and their Jacobian) and its time per iteration. The ``live`` rows
(only when :mod:`gnurbs.sculpt.live` exists) time a
:class:`gnurbs.sculpt.live.Session`: warm-up (compiling), the latency from a
new target to its first streamed iterate, and the streaming rate.

Run: ``python benchmarks/bench_energy_compile.py [--quick] [--json FILE] [--repeat N]
[--energies NAME ...] [--geometries NAME ...]`` (``--quick``: torus only, a few energies;
``--repeat N``: N cached processes per case, their median wall and CPU reported with the
spread, since one fresh process on a loaded machine varies by tens of percent;
``--energies`` / ``--geometries``: a subset, e.g. ``--energies curvature_variation
--geometries torus --repeat 9`` for the cached goal of issue 11, at most 0.3 s). XLA is
pinned to one thread. With
``PYTHONPATH=OTHER_TREE/src`` the same script times another checkout (trees
from before ``gnurbs.paper`` included) for before/after figures.
"""

from __future__ import annotations

import os

os.environ.setdefault(
    "XLA_FLAGS", "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"
)

import argparse  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from typing import Any  # noqa: E402

ENERGIES = (
    "curvature_variation",
    "thin_plate_energy",
    "membrane_energy",
    "area",
    "area_variation",
    "principal_curvature_energy",
    "point_curvature",
    "least_motion",
    "combination",
)
QUICK = ("curvature_variation", "thin_plate_energy", "combination")
GEOMETRIES = ("torus", "bottle")


def _geometry(name: str):
    import importlib

    try:  # trees from before gnurbs.paper kept the examples in gnurbs.sculpt
        mod = importlib.import_module(f"gnurbs.paper.{name}")
    except ImportError:
        mod = importlib.import_module(f"gnurbs.sculpt.{name}")
    return mod.torus_surface() if name == "torus" else mod.bottle_surface()


def _functional(name: str, geometry):
    from gnurbs import energy
    from gnurbs.sculpt import operations

    if name == "point_curvature":
        return operations.point_curvature_energy(0.3, 0.4)
    if name == "least_motion":
        return energy.least_motion(geometry)
    if name == "combination":
        return 1.0 * energy.curvature_variation + 0.1 * energy.thin_plate_energy
    return getattr(energy, name)


def _case_energy(geometry_name: str, energy_name: str) -> dict[str, float]:
    import jax

    g = _geometry(geometry_name)
    f = _functional(energy_name, g)
    t, c = time.perf_counter(), time.process_time()
    v, grad = f.value_and_grad(g)
    jax.block_until_ready(grad)
    first = (time.perf_counter() - t, time.process_time() - c)
    out = {"wall": first[0], "cpu": first[1], "value": float(v)}
    variants = [("eval", {})]
    try:  # the optimized executables (after this work), compiled apart, outside the timing
        f.value_and_grad(g, optimized=True)
        variants.append(("eval_opt", {"optimized": True}))
    except TypeError:
        pass
    for label, kw in variants:
        best, best_cpu = float("inf"), float("inf")
        for _ in range(10):
            t, c = time.perf_counter(), time.process_time()
            v, grad = f.value_and_grad(g, **kw)
            jax.block_until_ready(grad)
            best = min(best, time.perf_counter() - t)
            best_cpu = min(best_cpu, time.process_time() - c)
        out[f"{label}_ms"], out[f"{label}_cpu_ms"] = best * 1e3, best_cpu * 1e3
    return out


def _target(g):
    import numpy as np

    n = np.asarray(g.normal([0.3], [0.4]))[0]
    p = np.asarray(g.evaluate([0.3], [0.4]))[0]
    return p + 0.05 * n


def _case_move(geometry_name: str) -> dict[str, float]:
    import numpy as np

    from gnurbs import sculpt

    g = _geometry(geometry_name)
    t, c = time.perf_counter(), time.process_time()
    r = sculpt.move_point(g, 0.3, 0.4, _target(g), max_iterations=200)
    wall, cpu = time.perf_counter() - t, time.process_time() - c
    rep = r.steps[0].result.report
    out = {
        "wall": wall,
        "cpu": cpu,
        "compile": rep.first_evaluation_time,
        "iter_ms": rep.time_per_iteration * 1e3,
        "iterations": r.n_iterations,
    }
    # warm: a new target in the same process (restart without compiling), per iteration
    t, c = time.perf_counter(), time.process_time()
    r = sculpt.move_point(
        g, 0.3, 0.4, _target(g) + np.array([0.01, -0.01, 0.0]), max_iterations=200
    )
    wall, cpu = time.perf_counter() - t, time.process_time() - c
    n = max(r.n_iterations, 1)
    out |= {"warm_iter_ms": wall / n * 1e3, "warm_iter_cpu_ms": cpu / n * 1e3}
    out["warm_evals_per_iter"] = r.steps[0].result.report.n_evaluations / n
    return out


def _case_live(geometry_name: str) -> dict[str, float]:
    import numpy as np

    from gnurbs.sculpt import live

    g = _geometry(geometry_name)
    session = live.Session(g)
    t, c = time.perf_counter(), time.process_time()
    session.warmup(wait=True)
    warm = (time.perf_counter() - t, time.process_time() - c)
    p0 = _target(g)
    latencies, rates = [], []
    for k in range(4):
        target = p0 + 0.01 * k * np.array([1.0, -1.0, 0.5])
        t = time.perf_counter()
        session.move_point(0.3, 0.4, target, max_iterations=200)
        first = session.next_iterate(timeout=30.0)
        latencies.append(time.perf_counter() - t)
        n, t1 = 1, time.perf_counter()
        while session.next_iterate(timeout=30.0) is not None and n < 60:
            n += 1
        dt = time.perf_counter() - t1
        if n > 5 and first is not None:
            rates.append((n - 1) / max(dt, 1e-9))
    session.close()
    return {
        "warmup_wall": warm[0],
        "warmup_cpu": warm[1],
        "first_iterate_ms": float(np.median(latencies[1:])) * 1e3,
        "iterates_per_s": float(np.median(rates)) if rates else float("nan"),
    }


def _run(args: list[str], cache: str) -> dict[str, float]:
    env = dict(os.environ, GNURBS_BENCH_CACHE=cache)
    out = subprocess.run(
        [sys.executable, __file__, "--case", *args],
        env=env,
        capture_output=True,
        text=True,
        check=False,
    )
    if out.returncode:
        return {"error": out.stderr.strip().splitlines()[-1] if out.stderr else "failed"}
    return json.loads(out.stdout.strip().splitlines()[-1])


def _case(argv: list[str]) -> None:
    import jax

    jax.config.update("jax_compilation_cache_dir", os.environ["GNURBS_BENCH_CACHE"])
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.0)
    jax.config.update("jax_persistent_cache_min_entry_size_bytes", 0)
    kind, geometry = argv[0], argv[1]
    if kind == "energy":
        res = _case_energy(geometry, argv[2])
    elif kind == "move":
        res = _case_move(geometry)
    else:
        res = _case_live(geometry)
    print(json.dumps(res))


def _fmt(r: dict[str, float], key: str = "") -> str:
    if "error" in r:
        return f"error: {r['error'][:40]}"
    return f"{r['wall']:6.2f} / {r['cpu']:5.2f}"


def _cached(args: list[str], cache: str, repeat: int) -> dict[str, Any]:
    """``repeat`` fresh processes on the filled cache: the median wall and CPU, and all runs."""
    runs = [_run(args, cache) for _ in range(repeat)]
    ok = [r for r in runs if "error" not in r]
    if not ok:
        return runs[0]
    out: dict[str, Any] = dict(ok[0])
    for k in ("wall", "cpu"):
        xs = sorted(r[k] for r in ok)
        out[k] = statistics.median(xs)
        out[f"{k}_runs"] = xs
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--json", default=None)
    parser.add_argument("--case", nargs="+", default=None)
    parser.add_argument("--repeat", type=int, default=1, help="cached processes per case")
    parser.add_argument("--energies", nargs="+", default=None, choices=ENERGIES)
    parser.add_argument("--geometries", nargs="+", default=None, choices=GEOMETRIES)
    args = parser.parse_args()
    if args.case:
        _case(args.case)
        return
    try:
        import gnurbs.sculpt.live  # noqa: F401

        has_live = True
    except ImportError:
        has_live = False
    geometries = args.geometries or (("torus",) if args.quick else GEOMETRIES)
    energies = args.energies or (QUICK if args.quick else ENERGIES)
    subset = args.energies is not None  # only those energies: no move_point / live rows
    print(f"load average at start: {open('/proc/loadavg').read().split()[:3]}; 1 XLA thread")
    print("times: wall s / process CPU s of the first value_and_grad (fresh process)")
    if args.repeat > 1:
        print(f"cached: the median of {args.repeat} fresh processes")
    print(
        f"{'geometry':8s} {'energy':28s} {'cold':>15s} {'cached':>15s} {'ms/eval':>8s} {'opt':>8s}"
    )
    rows: list[dict[str, object]] = []
    for geo in geometries:
        for name in energies:
            with tempfile.TemporaryDirectory() as cache:
                cold = _run(["energy", geo, name], cache)
                warm = _cached(["energy", geo, name], cache, max(args.repeat, 1))
            ms = cold.get("eval_ms", float("nan"))
            opt = cold.get("eval_opt_ms", float("nan"))
            print(f"{geo:8s} {name:28s} {_fmt(cold):>15s} {_fmt(warm):>15s} {ms:8.2f} {opt:8.2f}")
            if "wall_runs" in warm and len(warm["wall_runs"]) > 1:
                walls = ", ".join(f"{x:.2f}" for x in warm["wall_runs"])
                cpus = ", ".join(f"{x:.2f}" for x in warm["cpu_runs"])
                print(f"{'':37s} cached runs: wall {walls}; CPU {cpus}")
            rows.append({"geometry": geo, "energy": name, "cold": cold, "cached": warm})
        if subset:
            continue
        with tempfile.TemporaryDirectory() as cache:
            cold = _run(["move", geo], cache)
            warm = _run(["move", geo], cache)
        for label, r in (("cold", cold), ("cached", warm)):
            if "error" in r:
                print(f"{geo:8s} move_point ({label}): {r['error']}")
                continue
            print(
                f"{geo:8s} move_point ({label:6s}) total {r['wall']:6.2f} s wall / "
                f"{r['cpu']:5.2f} s CPU, compile {r['compile']:5.2f} s, "
                f"{r['iter_ms']:6.2f} ms/iteration, {r['iterations']} iterations; new target: "
                f"{r.get('warm_iter_ms', 0):6.2f} ms wall / {r.get('warm_iter_cpu_ms', 0):6.2f} "
                f"ms CPU per iteration"
            )
        rows.append({"geometry": geo, "energy": "move_point", "cold": cold, "cached": warm})
        if has_live:
            with tempfile.TemporaryDirectory() as cache:
                r = _run(["live", geo], cache)
            if "error" in r:
                print(f"{geo:8s} live: {r['error']}")
            else:
                print(
                    f"{geo:8s} live session: warmup {r['warmup_wall']:5.2f} s wall / "
                    f"{r['warmup_cpu']:5.2f} s CPU, first iterate {r['first_iterate_ms']:6.1f} ms "
                    f"after a new target, {r['iterates_per_s']:6.1f} iterates/s"
                )
            rows.append({"geometry": geo, "energy": "live", "cold": r})
    print(f"load average at end: {open('/proc/loadavg').read().split()[:3]}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=1)


if __name__ == "__main__":
    main()
