"""Sculpting benchmark: the paper's conjugate gradient against L-BFGS (Xie & Qin 2001, Sec. 7).

Part 1, the interactive case of issue 6: one optimizer iteration on a closed
6x6-patch bicubic torus and on the 10x13-patch bottle, every DOF free (control
points, weights, knots; cyclic ties on), curvature variation and thin-plate
energies. Time per iteration excludes the first (compiling) evaluation
(``Report.time_per_iteration``, wall) and is also given as process CPU time
(``time.process_time`` over the timed run divided by its iterations: on a
shared, loaded machine the figure to compare). ``first s`` is the compile of
the first run, wall / CPU (empty in-memory caches; the persistent cache is
not enabled). Target: under 20 ms per iteration on one core.

Part 2, every built-in example of ``gnurbs sculpt`` (``gnurbs.paper.catalog``)
with both methods in the same run: iterations, evaluations, time per
iteration, total time with and without the first (compiling) evaluation.

XLA is pinned to one thread; pin the process too for one-core figures:
``taskset -c 0 .venv/bin/python benchmarks/bench_sculpt.py [--quick] [--interactive] [NAME ...]``.
``--quick`` caps every optimizer step at 20 iterations; ``--interactive`` runs part 1 only.
The script also runs on trees from before gnurbs.paper existed (the bottle from
``gnurbs.sculpt.bottle``), for before/after figures on the same machine.
"""

from __future__ import annotations

import os

os.environ.setdefault(
    "XLA_FLAGS", "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"
)

import sys  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

import gnurbs  # noqa: E402
from gnurbs import energy  # noqa: E402

try:  # noqa: E402
    from gnurbs.optimize import minimize
except ImportError:  # trees from before gnurbs.optimize.minimize: the function itself
    from gnurbs import optimize as minimize  # type: ignore[assignment]


def _torus(n: int = 6, major: float = 2.0, minor: float = 0.7) -> gnurbs.Surface:
    a = 2 * np.pi * np.arange(n) / n
    cu, su = np.cos(a)[:, None], np.sin(a)[:, None]
    cv, sv = np.cos(a)[None, :], np.sin(a)[None, :]
    rho = major + minor * cv
    cp = np.stack(np.broadcast_arrays(rho * cu, rho * su, minor * sv + 0 * cu), -1)
    cp = cp + 0.03 * np.random.default_rng(0).standard_normal(cp.shape)
    return gnurbs.periodic_surface((3, 3), cp, np.ones((n, n)), periodic=(True, True))


def _bottle() -> gnurbs.Surface | None:
    try:
        from gnurbs.paper import bottle
    except ImportError:  # pragma: no cover  (trees before gnurbs.paper)
        try:
            from gnurbs.sculpt import bottle  # type: ignore[no-redef]
        except ImportError:
            return None
    build = getattr(bottle, "bottle_surface", None) or getattr(bottle, "deformed_bottle", None)
    return None if build is None else build()


def interactive(n_iterations: int = 20) -> None:
    print("== interactive case: one iteration, all DOF free (control points, weights, knots)")
    cases = [("torus 6x6 patches", _torus())]
    b = _bottle()
    if b is not None:
        cases.append((f"bottle {b.n_ctrl[0] - 3}x{b.n_ctrl[1] - 3} patches", b))
    free = {"control_points": True, "weights": True, "knots": True}
    print(
        f"{'case':24s} {'energy':22s} {'method':6s} {'it':>4s} {'ev/it':>6s} {'ms/it':>8s} "
        f"{'cpu ms/it':>9s} {'first s (wall/cpu)':>18s}"
    )
    for label, s in cases:
        for name, fn in (
            ("curvature_variation", energy.curvature_variation),
            ("thin_plate_energy", energy.thin_plate_energy),
        ):
            for method in ("cg", "lbfgs"):
                t, c = time.perf_counter(), time.process_time()
                minimize(fn, s, free=free, method=method, max_iterations=1)  # compile
                first = (time.perf_counter() - t, time.process_time() - c)
                c = time.process_time()
                r = minimize(fn, s, free=free, method=method, max_iterations=n_iterations)
                cpu = time.process_time() - c
                rep = r.report
                it = max(r.n_iterations, 1)
                print(
                    f"{label:24s} {name:22s} {method:6s} {r.n_iterations:4d} "
                    f"{rep.n_evaluations / it:6.2f} {rep.time_per_iteration * 1e3:8.2f} "
                    f"{cpu / it * 1e3:9.2f} {first[0]:8.2f} / {first[1]:6.2f}"
                )


def examples(names: list[str], *, quick: bool) -> None:
    print("\n== gnurbs sculpt examples, cg against lbfgs in the same run")
    print(
        f"{'example':26s} {'method':6s} {'it':>5s} {'evals':>6s} {'ms/it':>8s} "
        f"{'total s':>8s} {'compile s':>9s} {'conv':>5s}"
    )
    from gnurbs.paper import catalog

    table = catalog.examples()
    for name in names or list(table):
        fn = table[name]
        for method in ("cg", "lbfgs"):
            opts: dict[str, object] = {"method": method}
            if quick:
                opts["max_iterations"] = 20
            t = time.perf_counter()
            res = fn(**opts)
            total = time.perf_counter() - t
            n_it = res.n_iterations
            n_ev = sum(s.result.report.n_evaluations for s in res.steps)
            first = sum(s.result.report.first_evaluation_time for s in res.steps)
            run = sum(s.result.report.time for s in res.steps) - first
            per = run / max(n_it, 1) * 1e3
            print(
                f"{name:26s} {method:6s} {n_it:5d} {n_ev:6d} {per:8.2f} {total:8.2f} "
                f"{first:9.2f} {str(res.converged):>5s}"
            )


def main(argv: list[str]) -> None:
    quick = "--quick" in argv
    names = [a for a in argv if not a.startswith("--")]
    print(f"load average: {open('/proc/loadavg').read().split()[:3]}")
    if not names:
        interactive()
    if "--interactive" not in argv:
        examples(names, quick=quick)
    print(f"load average at end: {open('/proc/loadavg').read().split()[:3]}")


if __name__ == "__main__":
    main(sys.argv[1:])
