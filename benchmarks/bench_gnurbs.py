"""Time of ``to_nurbs()`` (GNURBS -> exact NURBS) against the number of control points.

Run: ``.venv/bin/python benchmarks/bench_gnurbs.py [--quick]``

Curves with 10, 100, 1000 and 10000 control points (degrees 2 and 3, 2-D and
3-D with full decoupling), and a 30x30 GNURBS surface (partial decoupling).
Prints the median time, the time per control point, and the growth exponent
fitted between consecutive sizes (1.0 means linear cost). The process is
pinned to one core.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import gnurbs  # noqa: E402
from gnurbs import Curve, Surface  # noqa: E402


def _median_time(fn, repeats: int) -> float:
    fn()  # warm-up (compilation, caches)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _curve(n: int, degree: int, dim: int, rng) -> Curve:
    knots = gnurbs.knots.clamped_uniform(n, degree)
    return Curve(degree, knots, rng.normal(size=(n, dim)), rng.uniform(0.5, 2.0, (n, dim)))


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="fewer repeats and sizes")
    args = ap.parse_args(argv)
    try:
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    except (AttributeError, OSError):
        pass
    rng = np.random.default_rng(0)
    sizes = [10, 100, 1000] if args.quick else [10, 100, 1000, 10000]
    print(f"{'case':<28}{'n_ctrl':>8}{'median [ms]':>14}{'us / ctrl pt':>14}{'growth':>9}")
    for degree in (2, 3):
        for dim in (2, 3):
            prev = None
            for n in sizes:
                c = _curve(n, degree, dim, rng)
                reps = 3 if n >= 10000 else (5 if args.quick else 9)
                t = _median_time(c.to_nurbs, reps)
                growth = "" if prev is None else f"{np.log(t / prev[1]) / np.log(n / prev[0]):9.2f}"
                case = f"curve p={degree} {dim}-D"
                print(f"{case:<28}{n:>8}{t * 1e3:>14.3f}{t / n * 1e6:>14.2f}{growth}")
                prev = (n, t)
    p = q = 3
    n_u = n_v = 30
    cp = rng.normal(size=(n_u, n_v, 3))
    w = rng.uniform(0.5, 2, (n_u, n_v, 3))
    w[..., 1] = w[..., 0]
    s = Surface(
        (p, q),
        (gnurbs.knots.clamped_uniform(n_u, p), gnurbs.knots.clamped_uniform(n_v, q)),
        cp,
        w,
    )
    t = _median_time(s.to_nurbs, 3)
    n = n_u * n_v
    print(f"{'surface 30x30 bicubic 3-D':<28}{n:>8}{t * 1e3:>14.3f}{t / n * 1e6:>14.2f}")


if __name__ == "__main__":
    main()
