"""The fitting toolkit against OpenCASCADE in the same run.

Run: ``.venv/bin/python benchmarks/bench_toolkit.py [--quick]``

1. Projection: ``10^5`` query points (surface points moved off the surface by
   up to 0.05 along random directions) projected onto a bicubic B-spline
   surface with a ``30 x 30`` control net: ``gnurbs.toolkit.project_surface``
   (vectorized) vs ``GeomAPI_ProjectPointOnSurf`` (one call per point, the
   surface's extrema object built once and reused with ``Perform``). The
   distances of the two are compared.
2. Tolerance fit: ``10^4`` samples of a 3-D spiral, degree 3, tolerances
   ``1e-3`` and ``1e-4``: ``gnurbs.toolkit.fit_curve`` vs
   ``GeomAPI_PointsToBSpline(points, 3, 3, C2, tol)``; control-point counts of
   both and the largest distance of the samples from each result (by gnurbs's
   projection; OCC's curve converted exactly to a gnurbs ``Curve``).
3. Surface tolerance fit: a ``40 x 30`` grid of ``sin(3u) cos(2v)``, degrees 3,
   tolerances ``1e-3`` and ``1e-4``: ``gnurbs.toolkit.fit_surface`` (with
   Hoschek parameter correction) vs ``GeomAPI_PointsToBSplineSurface``; control
   nets and the largest distance of the grid points from each result.

Wall and CPU (``time.process_time``) seconds, best of the repeats; one
thread. The ratio is gnurbs / OpenCASCADE (below 1: gnurbs faster).
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from gnurbs import Curve, Surface  # noqa: E402
from gnurbs.knots import clamped_uniform  # noqa: E402
from gnurbs.toolkit import fit_curve, fit_surface, project_curve, project_surface  # noqa: E402


def _timed(fn, repeat: int = 1):
    """Best wall and CPU time of ``repeat`` calls, and the last result."""
    wall, cpu, out = np.inf, np.inf, None
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        out = fn()
        wall = min(wall, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    return wall, cpu, out


def _surface(n: int = 30) -> Surface:
    rng = np.random.default_rng(0)
    u, v = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    z = 0.3 * np.sin(4 * u) * np.cos(3 * v) + 0.02 * rng.normal(size=u.shape)
    k = clamped_uniform(n, 3)
    return Surface((3, 3), (k, k), np.stack([u, v, z], -1))


def _occ_surface(s: Surface):
    from OCP.Geom import Geom_BSplineSurface
    from OCP.gp import gp_Pnt
    from OCP.OCP.collections import Array1_double, Array1_int, Array2_gp_Pnt

    nu, nv = s.n_ctrl
    poles = Array2_gp_Pnt(1, nu, 1, nv)
    for i in range(nu):
        for j in range(nv):
            poles.SetValue(i + 1, j + 1, gp_Pnt(*map(float, s.control_points[i, j])))
    arrays = []
    for k in s.knots:
        vals, mult = np.unique(np.asarray(k), return_counts=True)
        a, m = Array1_double(1, vals.size), Array1_int(1, vals.size)
        for i, (x, c) in enumerate(zip(vals, mult, strict=True)):
            a.SetValue(i + 1, float(x))
            m.SetValue(i + 1, int(c))
        arrays.append((a, m))
    (ku, mu), (kv, mv) = arrays
    return Geom_BSplineSurface(poles, ku, kv, mu, mv, 3, 3)


def projection(n_points: int, repeat: int) -> None:
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Pnt

    s = _surface()
    rng = np.random.default_rng(1)
    on = s.evaluate(rng.random(n_points), rng.random(n_points))
    q = on + rng.uniform(-0.05, 0.05, size=on.shape)
    project_surface(s, q[:100])  # compile the numba kernels outside the timing
    w, c, (_, _, _, d) = _timed(lambda: project_surface(s, q), repeat)
    occ_s = _occ_surface(s)

    def occ():
        proj = GeomAPI_ProjectPointOnSurf()
        proj.Init(occ_s, 0.0, 1.0, 0.0, 1.0)
        out = np.empty(n_points)
        for i, p in enumerate(q):  # OCC has no vectorized call
            proj.Perform(gp_Pnt(*map(float, p)))
            out[i] = proj.LowerDistance() if proj.NbPoints() else np.inf
        return out

    wo, co, d_occ = _timed(occ, repeat)
    print(f"\n1. projection of {n_points} points onto a bicubic 30 x 30 surface")
    print(f"{'':24}{'wall s':>10}{'cpu s':>10}")
    print(f"{'gnurbs project_surface':24}{w:10.3f}{c:10.3f}")
    print(f"{'OCC ProjectPointOnSurf':24}{wo:10.3f}{co:10.3f}")
    print(f"ratio gnurbs / OCC: wall {w / wo:.3f}, cpu {c / co:.3f}")
    miss = np.isinf(d_occ)
    print(
        f"distances: max(gnurbs - OCC) = {np.max(d[~miss] - d_occ[~miss]):.2e}, "
        f"max(OCC - gnurbs) = {np.max(d_occ[~miss] - d[~miss]):.2e}, OCC found none: {miss.sum()}"
    )


def _occ_fit(q: np.ndarray, tol: float):
    from OCP.GeomAbs import GeomAbs_C2
    from OCP.GeomAPI import GeomAPI_PointsToBSpline
    from OCP.gp import gp_Pnt
    from OCP.OCP.collections import Array1_gp_Pnt

    arr = Array1_gp_Pnt(1, len(q))
    for i, p in enumerate(q):  # building the input is part of using OCC from Python
        arr.SetValue(i + 1, gp_Pnt(*map(float, p)))
    return GeomAPI_PointsToBSpline(arr, 3, 3, GeomAbs_C2, tol).Curve()


def _as_curve(oc) -> Curve:
    idx = range(1, oc.NbKnots() + 1)
    knots = np.repeat([oc.Knot(i) for i in idx], [oc.Multiplicity(i) for i in idx])
    poles = [[oc.Pole(i).X(), oc.Pole(i).Y(), oc.Pole(i).Z()] for i in range(1, oc.NbPoles() + 1)]
    return Curve(oc.Degree(), knots, poles)


def tolerance_fit(m: int, repeat: int) -> None:
    t = np.linspace(0, 1, m)
    q = np.c_[
        np.cos(4 * np.pi * t) * (1 + t), np.sin(4 * np.pi * t) * (1 + t), np.sin(3 * np.pi * t) / 2
    ]
    print(f"\n2. tolerance fit of {m} samples (3-D spiral), degree 3")
    head = f"{'tol':>8}{'gnurbs s':>10}{'cpu':>8}{'OCC s':>9}{'cpu':>8}{'wall r':>8}{'cpu r':>7}"
    print(head + f"{'n_ctrl ours':>13}{'n_ctrl OCC':>12}{'max dist ours':>15}{'max dist OCC':>14}")
    fit_curve(q[:200], 3, tolerance=1e-2)  # compile outside the timing
    for tol in (1e-3, 1e-4):
        w, c, res = _timed(lambda tol=tol: fit_curve(q, 3, tolerance=tol), repeat)
        wo, co, oc = _timed(lambda tol=tol: _occ_fit(q, tol), repeat)
        d_ours = project_curve(res.geometry, q)[2].max()
        d_occ = project_curve(_as_curve(oc), q)[2].max()
        print(
            f"{tol:8.0e}{w:10.3f}{c:8.3f}{wo:9.3f}{co:8.3f}{w / wo:8.2f}{c / co:7.2f}"
            f"{res.geometry.n_ctrl:13d}{oc.NbPoles():12d}{d_ours:15.2e}{d_occ:14.2e}"
        )


def surface_fit(repeat: int) -> None:
    from OCP.GeomAbs import GeomAbs_C2
    from OCP.GeomAPI import GeomAPI_PointsToBSplineSurface
    from OCP.gp import gp_Pnt
    from OCP.OCP.collections import Array2_gp_Pnt

    from gnurbs.interop import from_occ

    u, v = np.meshgrid(np.linspace(0, 1, 40), np.linspace(0, 1, 30), indexing="ij")
    g = np.stack([u, v, np.sin(3 * u) * np.cos(2 * v)], -1)

    def occ(tol: float):
        arr = Array2_gp_Pnt(1, 40, 1, 30)
        for i in range(40):
            for j in range(30):
                arr.SetValue(i + 1, j + 1, gp_Pnt(*map(float, g[i, j])))
        return GeomAPI_PointsToBSplineSurface(arr, 3, 3, GeomAbs_C2, tol).Surface()

    fit_surface(g[::2, ::2], (3, 3), tolerance=1e-2)  # compile outside the timing
    print("\n3. surface tolerance fit of a 40 x 30 grid, degrees 3")
    head = f"{'tol':>8}{'gnurbs s':>10}{'cpu':>8}{'OCC s':>9}{'cpu':>8}{'wall r':>8}{'cpu r':>7}"
    print(head + f"{'net ours':>10}{'net OCC':>10}{'max dist ours':>15}{'max dist OCC':>14}")
    for tol in (1e-3, 1e-4):
        w, c, res = _timed(lambda tol=tol: fit_surface(g, (3, 3), tolerance=tol), repeat)
        wo, co, oc = _timed(lambda tol=tol: occ(tol), repeat)
        d_ours = project_surface(res.geometry, g.reshape(-1, 3))[3].max()
        d_occ = project_surface(from_occ(oc), g.reshape(-1, 3))[3].max()
        nu, nv = res.geometry.n_ctrl
        print(
            f"{tol:8.0e}{w:10.3f}{c:8.3f}{wo:9.3f}{co:8.3f}{w / wo:8.2f}{c / co:7.2f}"
            f"{f'{nu}x{nv}':>10}{f'{oc.NbUPoles()}x{oc.NbVPoles()}':>10}{d_ours:15.2e}{d_occ:14.2e}"
        )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="10^4 query points, 2000 samples")
    ap.add_argument("--repeats", type=int, default=1)
    args = ap.parse_args()
    projection(10_000 if args.quick else 100_000, args.repeats)
    tolerance_fit(2_000 if args.quick else 10_000, args.repeats)
    surface_fit(args.repeats)


if __name__ == "__main__":
    main()
