"""Core evaluation and algorithm timings of gnurbs against peer libraries.

Run: ``.venv/bin/python benchmarks/bench_core.py [--quick] [--warm-cache]``

Cases (the targets of the performance issue; ratios gnurbs / fastest peer
measured in the same run, process pinned to one core):

* cubic rational 3-D curve, 50 control points, ``curve.evaluate(u)`` at 1e3,
  1e5, 1e6 random unsorted parameters (target: 1e3 ratio <= 1, the whole
  public call with validation; 1e6 ratio <= 0.5);
* ``curve.derivatives(u, 2)`` at 1e5 (ratio <= 0.5);
* bicubic rational 30x30 surface, ``surface.evaluate_grid(u, v)`` on
  300x300 and 1000x1000 grids (1000x1000 ratio <= 0.5);
* ``curve.refine`` with 100 new knots and ``curve.elevate_degree(2)``
  (3 -> 5): ratio to OpenCASCADE's C++ <= 3.

Peers: scipy.interpolate.BSpline on the homogeneous coefficients, divided
(and the quotient rule for derivatives; design matrices for the grid),
splipy, geomdl and OpenCASCADE (OCP; point loops in Python). A peer timed on
fewer points than gnurbs (geomdl always, OCP point loops at the largest
sizes) is reported as throughput with the count it was timed on, and is left
out of the ratio: nothing is extrapolated. Every peer's result is checked
against gnurbs on the points it evaluated (``ok`` column) before timing.

Each time is the median of several repeats after one warm-up call; the
contenders of one case run interleaved repeat by repeat, so that load from
other processes hits all of them alike; the garbage collector is run before
and disabled during each timed call (as ``timeit`` does). The first call of
each gnurbs case is reported separately: by default numba's cache goes to a
fresh temporary folder, so that first call includes compilation
(``--warm-cache`` uses the project's normal ``__pycache__``, as users see it
on a second run).
"""

from __future__ import annotations

import argparse
import gc
import os
import statistics
import sys
import tempfile
import time
from collections.abc import Callable
from typing import Any

# one thread everywhere, before numpy / numba / jax are imported
for _var in ("NUMBA_NUM_THREADS", "OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"
os.environ["XLA_FLAGS"] = "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"
if "--warm-cache" not in sys.argv:
    os.environ["NUMBA_CACHE_DIR"] = tempfile.mkdtemp(prefix="gnurbs-bench-numba-")

import numpy as np  # noqa: E402

import gnurbs  # noqa: E402
from gnurbs import Curve, Surface  # noqa: E402

N_CTRL = 50
DEGREE = 3
GRID_CTRL = 30


# ---------------------------------------------------------------------------
# timing
# ---------------------------------------------------------------------------


class Contender:
    """One library's way of computing a case, timed on ``n_points`` points."""

    def __init__(self, name: str, fn: Callable[[], Any] | None, n_points: int, note: str = ""):
        self.name = name
        self.fn = fn
        self.n_points = n_points
        self.note = note
        self.times: list[float] = []
        self.ok = "-"

    @property
    def median(self) -> float:
        return statistics.median(self.times) if self.times else float("nan")


def _run(
    contenders: list[Contender],
    repeats: int,
    setup: Callable[[], Any] | None = None,
    *,
    batch: int = 1,
) -> None:
    """Warm up each contender once, then time them interleaved ``repeats`` times.

    With ``batch > 1`` a repeat is ``batch`` back-to-back calls (warm caches,
    as a loop of small calls sees them) and its time is their mean; short
    calls then measure the call, not the timer or the previous contender's
    cache footprint.
    """
    live = [c for c in contenders if c.fn is not None]
    for c in live:
        if setup is not None:
            setup()
        c.fn()  # type: ignore[misc]
    for _ in range(repeats):
        for c in live:
            if setup is not None:
                setup()
            gc.collect()
            gc.disable()  # as timeit does: no collector pauses left by another library
            try:
                t0 = time.perf_counter()
                for _ in range(batch):
                    c.fn()  # type: ignore[misc]
                c.times.append((time.perf_counter() - t0) / batch)
            finally:
                gc.enable()


def _first_call(fn: Callable[[], Any]) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def _agree(a: Any, b: Any, *, tol: float = 1e-9) -> str:
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.shape != b.shape:
        return f"shape {a.shape} != {b.shape}"
    err = float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))
    return "ok" if err <= tol else f"err {err:.1e}"


# ---------------------------------------------------------------------------
# test geometry and the peers' versions of it
# ---------------------------------------------------------------------------


def _curve(rng: np.random.Generator) -> Curve:
    knots = gnurbs.knots.clamped_uniform(N_CTRL, DEGREE)
    cp = rng.uniform(-1, 1, (N_CTRL, 3))
    return Curve(DEGREE, knots, cp, rng.uniform(0.5, 2.0, N_CTRL))


def _surface(rng: np.random.Generator) -> Surface:
    k = gnurbs.knots.clamped_uniform(GRID_CTRL, 3)
    cp = rng.uniform(-1, 1, (GRID_CTRL, GRID_CTRL, 3))
    return Surface((3, 3), (k, k), cp, rng.uniform(0.5, 2.0, (GRID_CTRL, GRID_CTRL)))


def _scipy_curve(c: Curve) -> tuple[Any, Callable[[Any], Any], Callable[[Any], Any]]:
    from scipy.interpolate import BSpline

    b = BSpline(np.asarray(c.knots), np.asarray(c.homogeneous), c.degree)

    def points(u: Any) -> Any:
        h = b(u)
        return h[:, :3] / h[:, 3:]

    def ders2(u: Any) -> Any:
        a0, a1, a2 = b(u), b(u, nu=1), b(u, nu=2)
        w0, w1, w2 = a0[:, 3:], a1[:, 3:], a2[:, 3:]
        c0 = a0[:, :3] / w0
        c1 = (a1[:, :3] - w1 * c0) / w0
        c2 = (a2[:, :3] - 2 * w1 * c1 - w2 * c0) / w0
        return np.stack([c0, c1, c2])

    return b, points, ders2


def _scipy_grid(s: Surface) -> Callable[[Any, Any], Any]:
    from scipy.interpolate import BSpline

    ku, kv = (np.asarray(k) for k in s.knots)
    h = np.asarray(s.homogeneous)
    n_u, n_v, c = h.shape

    def grid(u: Any, v: Any) -> Any:
        bu = BSpline.design_matrix(u, ku, 3)
        bv = BSpline.design_matrix(v, kv, 3)
        a = (bu @ h.reshape(n_u, -1)).reshape(len(u), n_v, c)
        r = (bv @ a.transpose(1, 0, 2).reshape(n_v, -1)).reshape(len(v), len(u), c)
        r = r.transpose(1, 0, 2)
        return r[..., :3] / r[..., 3:]

    return grid


def _splipy_curve(c: Curve) -> Any:
    import splipy

    basis = splipy.BSplineBasis(c.degree + 1, np.asarray(c.knots))
    return splipy.Curve(basis, np.asarray(c.homogeneous), rational=True)


def _splipy_surface(s: Surface) -> Any:
    import splipy

    bu, bv = (splipy.BSplineBasis(4, np.asarray(k)) for k in s.knots)
    h = np.asarray(s.homogeneous)
    # splipy orders control points with the first parametric direction fastest
    return splipy.Surface(bu, bv, h.transpose(1, 0, 2).reshape(-1, h.shape[-1]), rational=True)


def _geomdl_curve(c: Curve) -> Any:
    from geomdl import NURBS

    g = NURBS.Curve()
    g.degree = c.degree
    g.ctrlpts = np.asarray(c.control_points).tolist()
    g.weights = np.asarray(c.weights).tolist()
    g.knotvector = np.asarray(c.knots).tolist()
    return g


def _geomdl_surface(s: Surface) -> Any:
    from geomdl import NURBS

    g = NURBS.Surface()
    g.degree_u, g.degree_v = s.degrees
    n_u, n_v = s.n_ctrl
    g.ctrlpts_size_u, g.ctrlpts_size_v = n_u, n_v
    g.ctrlpts = np.asarray(s.control_points).reshape(-1, 3).tolist()
    g.weights = np.asarray(s.weights).reshape(-1).tolist()
    g.knotvector_u = np.asarray(s.knots[0]).tolist()
    g.knotvector_v = np.asarray(s.knots[1]).tolist()
    return g


def _ocp() -> Any:
    try:
        import OCP.OCP as ocp  # noqa: F401
    except ImportError:
        return None
    return ocp


def _ocp_knots(knots: Any) -> tuple[Any, Any]:
    from OCP.OCP.collections import Array1_double, Array1_int

    vals, mults = np.unique(np.asarray(knots), return_counts=True)
    kk = Array1_double(1, len(vals))
    mm = Array1_int(1, len(vals))
    for i, (a, b) in enumerate(zip(vals, mults, strict=True)):
        kk.SetValue(i + 1, float(a))
        mm.SetValue(i + 1, int(b))
    return kk, mm


def _ocp_curve(c: Curve) -> Any:
    from OCP.OCP.collections import Array1_double, Array1_gp_Pnt
    from OCP.OCP.Geom import Geom_BSplineCurve
    from OCP.OCP.gp import gp_Pnt

    n = c.n_ctrl
    poles = Array1_gp_Pnt(1, n)
    weights = Array1_double(1, n)
    for i in range(n):
        poles.SetValue(i + 1, gp_Pnt(*map(float, c.control_points[i])))
        weights.SetValue(i + 1, float(c.weights[i]))
    kk, mm = _ocp_knots(c.knots)
    return Geom_BSplineCurve(poles, weights, kk, mm, c.degree)


def _ocp_surface(s: Surface) -> Any:
    from OCP.OCP.collections import Array2_double, Array2_gp_Pnt
    from OCP.OCP.Geom import Geom_BSplineSurface
    from OCP.OCP.gp import gp_Pnt

    n_u, n_v = s.n_ctrl
    poles = Array2_gp_Pnt(1, n_u, 1, n_v)
    weights = Array2_double(1, n_u, 1, n_v)
    for i in range(n_u):
        for j in range(n_v):
            poles.SetValue(i + 1, j + 1, gp_Pnt(*map(float, s.control_points[i, j])))
            weights.SetValue(i + 1, j + 1, float(s.weights[i, j]))
    ku, mu = _ocp_knots(s.knots[0])
    kv, mv = _ocp_knots(s.knots[1])
    return Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, 3, 3)


def _ocp_points(g: Any, u: Any) -> Any:
    from OCP.OCP.gp import gp_Pnt

    p = gp_Pnt()
    out = np.empty((len(u), 3))
    for i, x in enumerate(u.tolist()):
        g.D0(x, p)
        out[i] = p.X(), p.Y(), p.Z()
    return out


def _ocp_d2(g: Any, u: Any) -> Any:
    from OCP.OCP.gp import gp_Pnt, gp_Vec

    p, v1, v2 = gp_Pnt(), gp_Vec(), gp_Vec()
    out = np.empty((3, len(u), 3))
    for i, x in enumerate(u.tolist()):
        g.D2(x, p, v1, v2)
        out[0, i] = p.X(), p.Y(), p.Z()
        out[1, i] = v1.X(), v1.Y(), v1.Z()
        out[2, i] = v2.X(), v2.Y(), v2.Z()
    return out


def _ocp_grid(g: Any, u: Any, v: Any) -> Any:
    from OCP.OCP.gp import gp_Pnt

    p = gp_Pnt()
    out = np.empty((len(u), len(v), 3))
    vl = v.tolist()
    for i, x in enumerate(u.tolist()):
        for j, y in enumerate(vl):
            g.D0(x, y, p)
            out[i, j] = p.X(), p.Y(), p.Z()
    return out


# ---------------------------------------------------------------------------
# cases
# ---------------------------------------------------------------------------


class Row:
    def __init__(self, case: str, n_points: int, target: float | None, vs_ocp: bool = False):
        self.case = case
        self.n_points = n_points
        self.target = target
        self.vs_ocp = vs_ocp
        self.gnurbs: Contender | None = None
        self.peers: list[Contender] = []
        self.first_call = float("nan")
        self.setup: Callable[[], Any] | None = None


def _curve_eval_rows(rng: np.random.Generator, quick: bool) -> list[Row]:
    c = _curve(rng)
    _, sp_points, _ = _scipy_curve(c)
    spl = _splipy_curve(c)
    gdl = _geomdl_curve(c)
    ocp = _ocp()
    g_ocp = _ocp_curve(c) if ocp else None
    rows = []
    sizes = [10**3, 10**5] if quick else [10**3, 10**5, 10**6]
    for m in sizes:
        u = rng.uniform(0.0, 1.0, m)
        row = Row(
            f"curve.evaluate   m={m:.0e}", m, 1.0 if m == 10**3 else (0.5 if m == 10**6 else None)
        )
        if m == sizes[0]:
            row.first_call = _first_call(lambda u=u: c.evaluate(u[:5]))
        ref = c.evaluate(u)
        row.gnurbs = Contender("gnurbs", lambda u=u: c.evaluate(u), m)
        m_small = min(m, 1000)
        m_ocp = min(m, 10**5)
        row.peers = [
            Contender("scipy", lambda u=u: sp_points(u), m),
            Contender("splipy", lambda u=u: spl(u), m),
            Contender("geomdl", lambda u=u, n=m_small: gdl.evaluate_list(u[:n].tolist()), m_small),
            Contender(
                "OCP", (lambda u=u, n=m_ocp: _ocp_points(g_ocp, u[:n])) if ocp else None, m_ocp
            ),
        ]
        checks = {
            "scipy": sp_points(u[:100]),
            "splipy": spl(u[:100]),
            "geomdl": gdl.evaluate_list(u[:100].tolist()),
            "OCP": _ocp_points(g_ocp, u[:100]) if ocp else None,
        }
        for p in row.peers:
            if checks[p.name] is not None:
                p.ok = _agree(checks[p.name], ref[:100])
        rows.append(row)
    return rows


def _curve_ders_rows(rng: np.random.Generator, quick: bool) -> list[Row]:
    c = _curve(rng)
    _, _, sp_d2 = _scipy_curve(c)
    spl = _splipy_curve(c)
    gdl = _geomdl_curve(c)
    ocp = _ocp()
    g_ocp = _ocp_curve(c) if ocp else None
    m = 10**5
    u = rng.uniform(0.0, 1.0, m)
    row = Row(f"curve.derivatives(u, 2) m={m:.0e}", m, 0.5)
    row.first_call = _first_call(lambda: c.derivatives(u[:5], 2))
    ref = c.derivatives(u, 2)

    def spl_d2(x: Any) -> Any:
        return np.stack([spl(x), spl.derivative(x, d=1), spl.derivative(x, d=2)])

    def gdl_d2(x: Any) -> Any:
        return np.array([gdl.derivatives(float(t), order=2) for t in x]).transpose(1, 0, 2)

    m_small = 1000
    row.gnurbs = Contender("gnurbs", lambda: c.derivatives(u, 2), m)
    row.peers = [
        Contender("scipy", lambda: sp_d2(u), m),
        Contender("splipy", lambda: spl_d2(u), m),
        Contender("geomdl", lambda: gdl_d2(u[:m_small]), m_small),
        Contender("OCP", (lambda: _ocp_d2(g_ocp, u)) if ocp else None, m),
    ]
    checks = {
        "scipy": sp_d2(u[:100]),
        "splipy": spl_d2(u[:100]),
        "geomdl": gdl_d2(u[:100]),
        "OCP": _ocp_d2(g_ocp, u[:100]) if ocp else None,
    }
    scale = np.max(np.abs(ref[:, :100]), axis=(1, 2), keepdims=True)
    for p in row.peers:
        if checks[p.name] is not None:
            p.ok = _agree(checks[p.name] / scale, ref[:, :100] / scale)
    return [row]


def _grid_rows(rng: np.random.Generator, quick: bool) -> list[Row]:
    s = _surface(rng)
    sp_grid = _scipy_grid(s)
    spl = _splipy_surface(s)
    gdl = _geomdl_surface(s)
    ocp = _ocp()
    g_ocp = _ocp_surface(s) if ocp else None
    rows = []
    sizes = [300] if quick else [300, 1000]
    for m in sizes:
        u = np.linspace(0.0, 1.0, m)
        v = np.linspace(0.0, 1.0, m)
        row = Row(f"surface.evaluate_grid {m}x{m}", m * m, 0.5 if m == 1000 else None)
        if m == sizes[0]:
            row.first_call = _first_call(lambda u=u, v=v: s.evaluate_grid(u[:3], v[:3]))
        ref = s.evaluate_grid(u, v)
        m_gdl = 30
        ug, vg = u[:: max(1, m // m_gdl)][:m_gdl], v[:: max(1, m // m_gdl)][:m_gdl]
        m_ocp = min(m, 300)
        uo, vo = u[:: max(1, m // m_ocp)][:m_ocp], v[:: max(1, m // m_ocp)][:m_ocp]

        def gdl_grid(x: Any, y: Any) -> Any:
            pts = gdl.evaluate_list([(a, b) for a in x.tolist() for b in y.tolist()])
            return np.array(pts).reshape(len(x), len(y), 3)

        row.gnurbs = Contender("gnurbs", lambda u=u, v=v: s.evaluate_grid(u, v), m * m)
        row.peers = [
            Contender("scipy", lambda u=u, v=v: sp_grid(u, v), m * m, "design matrices"),
            Contender("splipy", lambda u=u, v=v: spl(u, v), m * m),
            Contender("geomdl", lambda ug=ug, vg=vg: gdl_grid(ug, vg), len(ug) * len(vg)),
            Contender(
                "OCP",
                (lambda uo=uo, vo=vo: _ocp_grid(g_ocp, uo, vo)) if ocp else None,
                len(uo) * len(vo),
            ),
        ]
        sub = slice(0, m, max(1, m // 20))
        checks = {
            "scipy": (sp_grid(u[sub], v[sub]), ref[sub, sub]),
            "splipy": (spl(u[sub], v[sub]), ref[sub, sub]),
            "geomdl": (gdl_grid(u[sub], v[sub]), ref[sub, sub]),
            "OCP": (_ocp_grid(g_ocp, u[sub], v[sub]), ref[sub, sub]) if ocp else None,
        }
        for p in row.peers:
            chk = checks[p.name]
            if chk is not None:
                p.ok = _agree(*chk)
        rows.append(row)
    return rows


def _algorithm_rows(rng: np.random.Generator, quick: bool) -> list[Row]:
    c = _curve(rng)
    ocp = _ocp()
    g_ocp = _ocp_curve(c) if ocp else None
    new_knots = np.sort(rng.uniform(0.0, 1.0, 100))
    rows = []

    # knot refinement
    row = Row("curve.refine(100 knots)", 100, 3.0, vs_ocp=True)
    try:
        from gnurbs.algorithms import insertion  # noqa: F401

        c.refine(new_knots[:2])
        available = True
    except (ImportError, AttributeError, NotImplementedError):
        available = False
    row.gnurbs = Contender("gnurbs", (lambda: c.refine(new_knots)) if available else None, 100)
    if available:
        row.first_call = _first_call(lambda: c.refine(new_knots[:3]))
    work: dict[str, Any] = {}
    if ocp:
        from OCP.OCP.collections import Array1_double, Array1_int
        from OCP.OCP.Geom import Geom_BSplineCurve

        kk = Array1_double(1, len(new_knots))
        mm = Array1_int(1, len(new_knots))
        for i, x in enumerate(new_knots):
            kk.SetValue(i + 1, float(x))
            mm.SetValue(i + 1, 1)

        def fresh() -> None:
            work["g"] = Geom_BSplineCurve(g_ocp)

        def ocp_refine() -> None:
            work["g"].InsertKnots(kk, mm, 0.0, True)

        def ocp_elevate() -> None:
            work["g"].IncreaseDegree(5)

    else:
        fresh = ocp_refine = ocp_elevate = None  # type: ignore[assignment]
    row.peers = [Contender("OCP", ocp_refine, 100, "C++ InsertKnots")]
    if available and ocp:
        fresh()  # type: ignore[misc]
        ocp_refine()  # type: ignore[misc]
        g2 = c.refine(new_knots)
        row.peers[0].ok = (
            "ok" if work["g"].NbPoles() == g2.n_ctrl else f"n_ctrl {work['g'].NbPoles()}"
        )
    row.setup = fresh
    rows.append(row)

    # degree elevation
    row = Row("curve.elevate_degree(2) 3->5", N_CTRL, 3.0, vs_ocp=True)
    try:
        from gnurbs.algorithms import degree  # noqa: F401

        c.elevate_degree(1)
        available = True
    except (ImportError, AttributeError, NotImplementedError):
        available = False
    row.gnurbs = Contender("gnurbs", (lambda: c.elevate_degree(2)) if available else None, N_CTRL)
    if available:
        row.first_call = _first_call(lambda: c.elevate_degree(2))
    row.peers = [Contender("OCP", ocp_elevate, N_CTRL, "C++ IncreaseDegree")]
    if available and ocp:
        fresh()  # type: ignore[misc]
        ocp_elevate()  # type: ignore[misc]
        e = c.elevate_degree(2)
        g = work["g"]
        x = np.linspace(0, 1, 7)
        row.peers[0].ok = (
            _agree(_ocp_points(g, x), e.evaluate(x))
            if g.NbPoles() == e.n_ctrl
            else f"n_ctrl {g.NbPoles()} != {e.n_ctrl}"
        )
    row.setup = fresh
    rows.append(row)
    return rows


# ---------------------------------------------------------------------------
# report
# ---------------------------------------------------------------------------


def _fmt_time(t: float) -> str:
    if t != t:  # nan
        return "n/a"
    if t < 1e-3:
        return f"{t * 1e6:.1f} us"
    if t < 1.0:
        return f"{t * 1e3:.2f} ms"
    return f"{t:.2f} s"


def _cell(c: Contender, n_points: int) -> str:
    if c.fn is None or not c.times:
        return "n/a"
    s = _fmt_time(c.median)
    if c.n_points != n_points:
        s += f" @{c.n_points:.0e} ({c.n_points / c.median / 1e6:.3g} M/s)"
    if c.ok not in ("ok", "-"):
        s += f" [{c.ok}]"
    return s


def _report(rows: list[Row]) -> int:
    names = ["scipy", "splipy", "geomdl", "OCP"]
    head = ["case", "gnurbs", *names, "ratio", "target", "result", "1st call"]
    table = []
    n_fail = 0
    for r in rows:
        g = r.gnurbs
        cells = {p.name: p for p in r.peers}
        if r.vs_ocp:
            eligible = [p for p in r.peers if p.name == "OCP" and p.times]
        else:
            eligible = [p for p in r.peers if p.times and p.n_points == r.n_points and p.ok == "ok"]
        ratio = float("nan")
        best = ""
        if g is not None and g.times and eligible:
            fastest = min(eligible, key=lambda p: p.median / p.n_points)
            ratio = (g.median / g.n_points) / (fastest.median / fastest.n_points)
            best = fastest.name
        if r.target is None:
            verdict = "info"
        elif ratio != ratio:
            verdict = "n/a"
        else:
            verdict = "PASS" if ratio <= r.target else "FAIL"
            n_fail += verdict == "FAIL"
        table.append(
            [
                r.case,
                _cell(g, r.n_points) if g is not None else "n/a",
                *[_cell(cells[n], r.n_points) if n in cells else "" for n in names],
                f"{ratio:.2f} vs {best}" if ratio == ratio else "n/a",
                "-" if r.target is None else f"<= {r.target:g}",
                verdict,
                _fmt_time(r.first_call),
            ]
        )
    widths = [max(len(str(x)) for x in col) for col in zip(head, *table, strict=True)]
    line = "  ".join(h.ljust(w) for h, w in zip(head, widths, strict=True))
    print(line)
    print("-" * len(line))
    for t in table:
        print("  ".join(str(x).ljust(w) for x, w in zip(t, widths, strict=True)))
    return n_fail


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="smaller sizes, fewer repeats")
    ap.add_argument("--warm-cache", action="store_true", help="use numba's normal cache")
    ap.add_argument("--repeats", type=int, default=None, help="timed repeats per case")
    args = ap.parse_args(argv)
    try:
        os.sched_setaffinity(0, {0})
    except (AttributeError, OSError):
        pass
    from gnurbs.core import kernels as _kernels

    print(
        f"gnurbs {gnurbs.__version__}, numpy {np.__version__}, numba kernels: "
        f"{_kernels.HAVE_NUMBA}, OPENBLAS_CORETYPE={os.environ.get('OPENBLAS_CORETYPE')!r}, "
        f"pinned to core 0, load average {os.getloadavg()[0]:.1f}"
    )
    rng = np.random.default_rng(20261213)
    repeats = args.repeats or (3 if args.quick else 7)
    rows: list[Row] = []
    for build in (_curve_eval_rows, _curve_ders_rows, _grid_rows, _algorithm_rows):
        for row in build(rng, args.quick):
            reps = repeats if row.n_points < 10**6 else max(3, repeats // 2)
            batch = 1
            if row.case.startswith("curve.evaluate   m=1e+03"):
                reps, batch = repeats * 3, 20
            elif row.vs_ocp:
                reps = repeats * 10  # short calls; OCP needs a fresh copy per call
            contenders = [c for c in [row.gnurbs, *row.peers] if c is not None]
            _run(contenders, reps, row.setup, batch=batch)
            rows.append(row)
    print()
    n_fail = _report(rows)
    print(
        "\nratio: gnurbs time per point / fastest peer's, peers timed on the same points "
        "and agreeing with gnurbs (refine / elevate: vs OCP). "
        "'@N (M/s)': timed on N points only, not in the ratio."
    )
    return 1 if n_fail else 0


if __name__ == "__main__":
    raise SystemExit(main())
