"""JSON reading throughput and memory of ``gnurbs.io.loads`` against the standard parser.

Run: ``.venv/bin/python benchmarks/bench_json.py [--points N]``

For a cubic GNURBS 3-D curve of N control points (default 1e6), written by
``gnurbs.io.dumps``, it reports for ``gnurbs.io.loads`` (the whole read: bulk
numeric path, schema checks, curve validation) and for ``json.loads`` alone
(parsing only, no validation, the peer of the same run): CPU seconds
(``time.process_time``), wall seconds, MB/s of CPU time and the peak traced
memory (``tracemalloc``) as a multiple of the document size. Two documents:
"short" numbers (two decimals, the issue's 10 MB for 1e6 points) and
full-precision floats (shortest round-trip ``repr``). Targets (issue 13):
>= 20 MB/s and a peak of a few times the document size.
"""

from __future__ import annotations

import argparse
import json
import time
import tracemalloc

import numpy as np

import gnurbs
from gnurbs import io as gio


def _document(n: int, decimals: int | None) -> bytes:
    rng = np.random.default_rng(0)
    knots = np.r_[[0.0] * 3, np.linspace(0, 1, n - 2), [1.0] * 3]
    cp = rng.standard_normal((n, 3))
    w = rng.uniform(0.5, 2.0, (n, 3))
    if decimals is not None:
        cp, w = np.round(cp, decimals), np.round(w, decimals)  # knots stay distinct
    return gio.dumps(gnurbs.Curve(3, knots, cp, w)).encode()


def _measure(fn, data: bytes) -> tuple[float, float, float]:
    tracemalloc.start()
    t0, c0 = time.perf_counter(), time.process_time()
    fn(data)
    cpu, wall = time.process_time() - c0, time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return cpu, wall, peak / len(data)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=10**6)
    args = parser.parse_args()
    print(
        f"{'document':<28} {'reader':<16} {'cpu s':>7} {'wall s':>7} {'MB/s':>7} {'peak/size':>9}"
    )
    for label, decimals in (("short numbers", 2), ("full precision", None)):
        data = _document(args.points, decimals)
        name = f"{label} {len(data) / 1e6:.0f} MB"
        for reader, fn in (("gnurbs.io.loads", gio.loads), ("json.loads", json.loads)):
            cpu, wall, peak = _measure(fn, data)
            mbs = len(data) / 1e6 / cpu
            print(f"{name:<28} {reader:<16} {cpu:7.2f} {wall:7.2f} {mbs:7.1f} {peak:9.1f}")


if __name__ == "__main__":
    main()
