"""Time and iterations of the height fits of ``gnurbs.fit``.

Run: ``.venv/bin/python benchmarks/bench_fit.py [--quick]``

1. The Table 2 setting (quarter circle, 16 uniform spans, 100 samples,
   ``alpha = 400``, degrees 2-5): linear NURBS fit, Ma's method, Ma + polish.
2. Cost growth of the curve fits with the number of samples (``10^3 .. 10^5``)
   and of control points (``20 .. 320``), with the fitted growth exponent
   between consecutive sizes (1.0 = linear).
3. A surface fit with ``10^5`` scattered samples on a ``40 x 40`` control grid
   (quadratic, planar base): linear (sparse normal equations) and Ma (dense
   ``1600 x 1600`` eigenproblem formed from sparse normal equations).

Linear solves switch to sparse normal equations (SuperLU) above
``gnurbs.fit.linear.DENSE_LIMIT`` (samples x unknowns). One core.
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from gnurbs import Surface  # noqa: E402
from gnurbs.domains import quarter_circle  # noqa: E402
from gnurbs.fit import fit_linear, fit_ma, fit_surface_linear, fit_surface_ma  # noqa: E402
from gnurbs.knots import clamped_uniform  # noqa: E402
from gnurbs.reproduce import polar_angle, rapid  # noqa: E402


def _timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def table2_setting() -> None:
    z = rapid(polar_angle(1.0), 400.0)
    u = np.linspace(0, 1, 100)
    zs = z(u)
    warm = quarter_circle(1.0, degree=2, n_spans=4)
    fit_ma(warm, u, zs, exact=z, polish=True)  # warm-up: imports, caches
    print("Table 2 setting (16 spans, 100 samples, alpha = 400)")
    print("  deg  method      time [s]  iterations  converged  error")
    for p in (2, 3, 4, 5):
        base = quarter_circle(1.0, degree=p, n_spans=16)
        for name, fn in (
            ("linear", lambda b=base: fit_linear(b, u, zs, exact=z)),
            ("ma", lambda b=base: fit_ma(b, u, zs, exact=z)),
            ("ma+polish", lambda b=base: fit_ma(b, u, zs, exact=z, polish=True)),
        ):
            t, r = _timed(fn)
            print(
                f"  {p:>3}  {name:<10} {t:9.4f}  {r.report.iterations:>10}  "
                f"{str(r.report.converged):>9}  {r.error:.3e}"
            )


def growth(quick: bool) -> None:
    z = rapid(polar_angle(1.0), 20.0)
    print("Growth with samples (p = 3, 64 spans)")
    base = quarter_circle(1.0, degree=3, n_spans=64)
    prev = None
    for m in (1_000, 10_000) if quick else (1_000, 10_000, 100_000):
        u = np.linspace(0, 1, m)
        zs = z(u)
        tl, _ = _timed(lambda u=u, zs=zs: fit_linear(base, u, zs))
        tm, _ = _timed(lambda u=u, zs=zs: fit_ma(base, u, zs))
        expo = (
            ""
            if prev is None
            else (
                f"  exponents {np.log(tl / prev[0]) / np.log(10):.2f}, "
                f"{np.log(tm / prev[1]) / np.log(10):.2f}"
            )
        )
        print(f"  m = {m:>6}: linear {tl:.4f} s, ma {tm:.4f} s{expo}")
        prev = (tl, tm)
    print("Growth with control points (p = 3, 20 000 samples)")
    u = np.linspace(0, 1, 20_000)
    zs = z(u)
    prev = None
    for n in (20, 80) if quick else (20, 80, 320):
        b = quarter_circle(1.0, degree=3, n_spans=n - 3)
        tl, _ = _timed(lambda b=b: fit_linear(b, u, zs))
        tm, _ = _timed(lambda b=b: fit_ma(b, u, zs))
        expo = (
            ""
            if prev is None
            else (
                f"  exponents {np.log(tl / prev[0]) / np.log(4):.2f}, "
                f"{np.log(tm / prev[1]) / np.log(4):.2f}"
            )
        )
        print(f"  n_ctrl = {n:>4}: linear {tl:.4f} s, ma {tm:.4f} s{expo}")
        prev = (tl, tm)


def surface(quick: bool) -> None:
    n = 20 if quick else 40
    m = 20_000 if quick else 100_000
    xy = np.stack(np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij"), -1)
    base = Surface((2, 2), (clamped_uniform(n, 2), clamped_uniform(n, 2)), xy)
    rng = np.random.default_rng(0)
    u, v = rng.uniform(0, 1, m), rng.uniform(0, 1, m)

    def exact(s, t):
        return np.sin(3 * s) * np.cos(2 * t) + np.exp(-40 * ((s - 0.5) ** 2 + (t - 0.4) ** 2))

    z = exact(u, v)
    print(f"Surface: {m} samples, {n} x {n} control points, degrees (2, 2)")
    for name, fn in (
        ("linear", lambda: fit_surface_linear(base, u, v, z, exact=exact)),
        ("ma", lambda: fit_surface_ma(base, u, v, z, exact=exact)),
    ):
        t, r = _timed(fn)
        print(
            f"  {name:<7} {t:8.3f} s  iterations {r.report.iterations}  "
            f"converged {r.report.converged}  error {r.error:.3e}  ({r.report.message or '-'})"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes")
    args = ap.parse_args()
    table2_setting()
    growth(args.quick)
    surface(args.quick)


if __name__ == "__main__":
    main()
