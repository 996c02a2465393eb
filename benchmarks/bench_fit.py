"""Time and iterations of the height fits of ``gnurbs.fit``.

Run: ``.venv/bin/python benchmarks/bench_fit.py [--quick]``

1. The Table 2 setting (quarter circle, 16 uniform spans, 100 samples,
   ``alpha = 20`` and ``400``, degrees 2-5): linear NURBS fit, Ma's method,
   Ma + polish (time of the fit; eq. 52 computed afterwards).
2. Cost growth of the curve fits with the number of samples (``10^3 .. 10^5``)
   and of control points (``20 .. 320``), with the growth exponent between
   consecutive rows (1.0 = linear) and the route of Ma's step 1.
3. A surface fit with ``10^5`` scattered samples on a ``40 x 40`` control grid
   (quadratic, planar base): linear (sparse normal equations), Ma (sparse
   Schur complement, shift-invert Lanczos, no dense ``1600 x 1600`` matrix),
   Ma + polish and the 2nd GNURBS with ``q = (1, 1)`` (Levenberg-Marquardt on
   sparse normal equations).
4. Surface cost growth: samples ``4 10^3 .. 10^5`` on ``20 x 20``, then
   control grids ``10 x 10 .. 80 x 80`` with ``10^5`` samples.

Dense routes (QR/SVD, ``least_squares`` trf) are used while samples x unknowns
is at most ``gnurbs.fit.linear.DENSE_LIMIT``; sparse ones above. One thread;
the growth tables report the best of 3 runs.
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
from gnurbs.fit import (  # noqa: E402
    error_pair,
    fit_gr_surface,
    fit_linear,
    fit_ma,
    fit_surface_linear,
    fit_surface_ma,
)
from gnurbs.knots import clamped_uniform  # noqa: E402
from gnurbs.paper.reproduce import polar_angle, rapid  # noqa: E402


def _timed(fn, repeat: int = 1):
    """Best wall time of ``repeat`` calls (the machine is shared) and the last result."""
    best, out = np.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def table2_setting(alphas: tuple[float, ...]) -> None:
    u = np.linspace(0, 1, 100)
    warm = quarter_circle(1.0, degree=2, n_spans=4)
    fit_ma(warm, u, u, polish=True)  # warm-up: imports, caches
    for alpha in alphas:
        z = rapid(polar_angle(1.0), alpha)
        zs = z(u)
        print(f"Table 2 setting (16 spans, 100 samples, alpha = {alpha:g})")
        print("  deg  method      time [s]  iterations  converged  error (eq. 52)  min w/max w")
        for p in (2, 3, 4, 5):
            base = quarter_circle(1.0, degree=p, n_spans=16)
            for name, fn in (
                ("linear", lambda b=base, zs=zs: fit_linear(b, u, zs)),
                ("ma", lambda b=base, zs=zs: fit_ma(b, u, zs)),
                ("ma+polish", lambda b=base, zs=zs: fit_ma(b, u, zs, polish=True)),
            ):
                t, r = _timed(fn)
                e = error_pair(r.geometry, z)[0]
                w = r.height_weights
                print(
                    f"  {p:>3}  {name:<10} {t:9.4f}  {r.report.n_iterations:>10}  "
                    f"{str(r.report.converged):>9}  {e:.4e}      {w.min() / w.max():.1e}"
                )


def _exponent(t: float, t_prev: float, ratio: float) -> str:
    return f"{np.log(t / t_prev) / np.log(ratio):5.2f}"


def growth(quick: bool) -> None:
    z = rapid(polar_angle(1.0), 20.0)
    print("Curve growth with samples (p = 3, 64 spans; exponent vs the previous row)")
    base = quarter_circle(1.0, degree=3, n_spans=64)
    prev = None
    for m in (1_000, 10_000) if quick else (1_000, 10_000, 100_000):
        u = np.linspace(0, 1, m)
        zs = z(u)
        tl, _ = _timed(lambda u=u, zs=zs: fit_linear(base, u, zs), 3)
        tm, r = _timed(lambda u=u, zs=zs: fit_ma(base, u, zs), 3)
        expo = "" if prev is None else f"  exponents {_exponent(tl, prev[0], 10)}, "
        expo += "" if prev is None else _exponent(tm, prev[1], 10)
        print(f"  m = {m:>6}: linear {tl:.4f} s, ma {tm:.4f} s ({r.extra['route']}){expo}")
        prev = (tl, tm)
    print("Curve growth with control points (p = 3, 20 000 samples)")
    u = np.linspace(0, 1, 20_000)
    zs = z(u)
    prev = None
    for n in (20, 80) if quick else (20, 80, 320):
        b = quarter_circle(1.0, degree=3, n_spans=n - 3)
        tl, _ = _timed(lambda b=b: fit_linear(b, u, zs), 3)
        tm, r = _timed(lambda b=b: fit_ma(b, u, zs), 3)
        expo = "" if prev is None else f"  exponents {_exponent(tl, prev[0], 4)}, "
        expo += "" if prev is None else _exponent(tm, prev[1], 4)
        print(f"  n_ctrl = {n:>4}: linear {tl:.4f} s, ma {tm:.4f} s ({r.extra['route']}){expo}")
        prev = (tl, tm)


def _surface_case(n: int, m: int, seed: int = 0):
    xy = np.stack(np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij"), -1)
    base = Surface((2, 2), (clamped_uniform(n, 2), clamped_uniform(n, 2)), xy)
    rng = np.random.default_rng(seed)
    u, v = rng.uniform(0, 1, m), rng.uniform(0, 1, m)
    return base, u, v, _surface_height(u, v)


def _surface_height(s, t):
    return np.sin(3 * s) * np.cos(2 * t) + np.exp(-40 * ((s - 0.5) ** 2 + (t - 0.4) ** 2))


def surface(quick: bool) -> None:
    n = 20 if quick else 40
    m = 20_000 if quick else 100_000
    base, u, v, z = _surface_case(n, m)
    fit_surface_ma(*_surface_case(6, 500)[:4])  # warm-up
    print(
        f"Surface: {m} samples, {n} x {n} control points, degrees (2, 2) (fit time; eq. 52 after)"
    )
    print("  method        time [s]  iterations  converged  error (eq. 52)  route / message")
    for name, fn in (
        ("linear", lambda: fit_surface_linear(base, u, v, z)),
        ("ma", lambda: fit_surface_ma(base, u, v, z)),
        ("ma+polish", lambda: fit_surface_ma(base, u, v, z, polish=True, max_nfev=100)),
        ("gr (1, 1)", lambda: fit_gr_surface(base, u, v, z, q=(1, 1), max_nfev=100)),
    ):
        t, r = _timed(fn)
        e = error_pair(r.geometry, _surface_height)[0]
        note = r.report.stop_reason[:70] or "-"
        print(
            f"  {name:<11} {t:9.3f}  {r.report.n_iterations:>10}  {str(r.report.converged):>9}  "
            f"{e:.4e}      {note}"
        )


def surface_growth(quick: bool) -> None:
    print("Surface cost growth (degrees (2, 2); Ma's step 1 on the sparse route; exponent vs")
    print("the previous row in samples m or control points n_u n_v)")
    print("  samples  grid     linear [s]  ma [s]  ma route  exp(linear)  exp(ma)")
    rows = [(20, m) for m in ((4_000, 20_000) if quick else (4_000, 10_000, 30_000, 100_000))]
    rows += [(n, 20_000 if quick else 100_000) for n in ((10, 20) if quick else (10, 20, 40, 80))]
    prev = None
    for n, m in rows:
        base, u, v, z = _surface_case(n, m)
        tl, _ = _timed(lambda b=base, u=u, v=v, z=z: fit_surface_linear(b, u, v, z), 3)
        tm, r = _timed(lambda b=base, u=u, v=v, z=z: fit_surface_ma(b, u, v, z), 3)
        route = "dense" if r.extra["route"].startswith("dense") else "sparse"
        expo = ""
        if prev is not None and (prev[0] == n) != (prev[1] == m):
            ratio = m / prev[1] if prev[0] == n else (n / prev[0]) ** 2
            expo = f"   {_exponent(tl, prev[2], ratio)}        {_exponent(tm, prev[3], ratio)}"
        print(f"  {m:>7}  {n:>2}x{n:<3} {tl:10.3f} {tm:7.3f}  {route:<8}{expo}")
        prev = (n, m, tl, tm)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes")
    args = ap.parse_args()
    table2_setting((400.0,) if args.quick else (20.0, 400.0))
    growth(args.quick)
    surface(args.quick)
    surface_growth(args.quick)


if __name__ == "__main__":
    main()
