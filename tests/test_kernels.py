"""The numba host kernels against the generic NumPy kernels and naive references.

The generic array-namespace code (``gnurbs.core.evaluation.curve_hders``,
``gnurbs.core.evaluation.surface_hders`` / ``_grid_hders`` with ``xp=numpy``, and
``gnurbs.core.homogeneous.rational_*derivatives``) is the reference for every
fast path: the four-lane point loops, the per-span Taylor form used for
degree <= 3 and many points, the A3.3/A3.4 derivative path and the fused
rational division. Inputs have repeated knots, unclamped ends, parameters
exactly at knots and at both domain ends. The brute-force Cox-de Boor
evaluation of ``tests/reference.py`` is an independent second check.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import reference
from gnurbs import Curve, Surface
from gnurbs.core import kernels as _kernels
from gnurbs.core.evaluation import curve_hders as _curve_hders
from gnurbs.core.evaluation import grid_hders as _grid_hders
from gnurbs.core.evaluation import surface_hders as _surface_hders
from gnurbs.core.homogeneous import rational_derivatives, rational_surface_derivatives
from gnurbs.knots import find_span

TOL = 1e-13


def _rel(a: np.ndarray, b: np.ndarray) -> float:
    assert a.shape == b.shape, (a.shape, b.shape)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


def _knots(degree: int, n_ctrl: int, rng: np.random.Generator, *, clamped: bool = True):
    """Knot vector with a double and (if room) a ``degree``-fold interior knot."""
    n_inner = n_ctrl - degree - 1
    inner = np.sort(rng.uniform(0.05, 0.95, n_inner))
    if n_inner >= 3:
        inner[1] = inner[0]  # double knot
    if n_inner >= 3 + degree and degree > 0:
        inner[3 : 3 + degree] = inner[3]  # knot of multiplicity `degree` (C0)
    inner = np.sort(inner)
    if clamped:
        return np.r_[np.zeros(degree + 1), inner, np.ones(degree + 1)]
    lo = -np.arange(degree + 1, 0, -1) * 0.1
    return np.r_[lo, inner, 1.0 + np.arange(1, degree + 2) * 0.1]


def _params(knots: np.ndarray, degree: int, m: int, rng: np.random.Generator) -> np.ndarray:
    """``m`` random parameters in the domain plus every knot inside it and both ends."""
    n_ctrl = knots.size - degree - 1
    a, b = knots[degree], knots[n_ctrl]
    inside = knots[(knots >= a) & (knots <= b)]
    near = np.nextafter(inside, b)  # just above each knot
    u = np.r_[rng.uniform(a, b, m), inside, near[near <= b], a, b]
    rng.shuffle(u)
    return u


def _coefs(shape: tuple[int, ...], k: int, rng: np.random.Generator) -> np.ndarray:
    """Homogeneous coefficients: ``dim`` free columns and ``k`` positive weight columns."""
    h = rng.uniform(-1.0, 1.0, shape)
    if k:
        h[..., -k:] = rng.uniform(0.5, 2.0, (*shape[:-1], k))
    return h


KINDS = [(3, 0), (3, 1), (2, 2), (1, 1), (3, 3), (5, 1)]  # (dim, k): c = dim + k columns


# ---------------------------------------------------------------------------
# span search
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("degree", [0, 1, 3, 5])
@pytest.mark.parametrize("clamped", [True, False])
def test_span_search_matches_find_span(degree: int, clamped: bool) -> None:
    rng = np.random.default_rng(degree)
    knots = _knots(degree, 30, rng, clamped=clamped)
    # clustered knots: many in one bucket of the look-up table
    knots[degree + 5 : degree + 12] = np.linspace(0.5, 0.5 + 1e-9, 7)
    knots = np.sort(knots)
    n_ctrl = knots.size - degree - 1
    u = _params(knots, degree, 2000, rng)
    a, b = knots[degree], knots[n_ctrl]
    u = np.r_[u, np.nextafter(knots[degree : n_ctrl + 1], a).clip(a, b)]
    table, scale = _kernels.span_table(knots, degree, n_ctrl)
    got = np.array([_kernels.find_in_table(knots, degree, table, scale, x) for x in u])
    np.testing.assert_array_equal(got, find_span(knots, degree, u))
    naive = [reference.naive_span(knots.tolist(), degree, float(x)) for x in u[:300]]
    np.testing.assert_array_equal(got[:300], naive)


def test_repeated_knot_at_domain_end() -> None:
    """Unclamped, domain [2, 3] with knots[3] == knots[4] == 3: the end is in span 2."""
    knots = np.array([0, 1, 2, 3, 3, 4, 5.0])
    table, scale = _kernels.span_table(knots, 2, 4)
    u = np.array([2.0, 2.5, np.nextafter(3.0, 0.0), 3.0])
    got = [_kernels.find_in_table(knots, 2, table, scale, x) for x in u]
    assert got == [reference.naive_span(knots.tolist(), 2, float(x)) for x in u] == [2, 2, 2, 2]
    pts = np.array([[0.0, 1.0], [2.0, 3.0], [5.0, -1.0], [7.0, 4.0]])
    x = np.r_[np.linspace(2, 3, 40), 3.0]  # > 4 n_ctrl points: Taylor path too
    for uu in (x[-3:], x):
        want = reference.nurbs_curve_derivatives(knots.tolist(), 2, pts, None, uu.tolist(), 2)
        assert _rel(_kernels.curve_derivatives(knots, 2, pts, uu, 2, 2, 0), want) <= TOL
        assert _rel(_kernels.curve_hders(knots, 2, pts, uu, 0), want[:1]) <= TOL


# ---------------------------------------------------------------------------
# curves
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("degree", [0, 1, 2, 3, 4, 7])
@pytest.mark.parametrize("m", [7, 600])  # below / above the Taylor-form threshold (4 n_ctrl)
def test_curve_matches_generic(degree: int, m: int) -> None:
    rng = np.random.default_rng(10 * degree + m)
    n_ctrl = degree + 1 + 12
    for clamped in (True, False):
        knots = _knots(degree, n_ctrl, rng, clamped=clamped)
        u = _params(knots, degree, m, rng)
        for dim, k in KINDS:
            h = _coefs((n_ctrl, dim + k), k, rng)
            for n in (0, 1, 2, degree + 1):
                ref = _curve_hders(knots, degree, h, u, n, np)
                assert _rel(_kernels.curve_hders(knots, degree, h, u, n), ref) <= TOL
                got = _kernels.curve_derivatives(knots, degree, h, u, n, dim, k)
                want = rational_derivatives(ref, dim, k, np)
                scale = np.max(np.abs(want), axis=(1, 2), keepdims=True) + 1.0
                assert _rel(got / scale, want / scale) <= TOL, (dim, k, n, clamped)


def test_curve_against_cox_de_boor() -> None:
    """Independent check: brute-force recursive basis, rational quotient by Leibniz."""
    rng = np.random.default_rng(5)
    for degree in (2, 3):
        knots = _knots(degree, 12, rng)
        u = _params(knots, degree, 150, rng)  # > 4 n_ctrl: Taylor path
        pts = rng.uniform(-1, 1, (12, 3))
        w = rng.uniform(0.5, 2.0, 12)
        h = np.concatenate([pts * w[:, None], w[:, None]], axis=1)
        want = reference.nurbs_curve_derivatives(knots.tolist(), degree, pts, w, u.tolist(), 2)
        got = _kernels.curve_derivatives(knots, degree, h, u, 2, 3, 1)
        scale = np.max(np.abs(want), axis=(1, 2), keepdims=True)
        assert _rel(got / scale, want / scale) <= 1e-12


def test_curve_input_layouts() -> None:
    """Read-only, strided, integer and multi-dimensional inputs give the generic result."""
    rng = np.random.default_rng(1)
    knots = _knots(3, 10, rng)
    h = _coefs((10, 4), 1, rng)
    u = _params(knots, 3, 40, rng)
    ref = _curve_hders(knots, 3, h, u, 1, np)
    ro = u.copy()
    ro.setflags(write=False)
    hs = np.asfortranarray(h)
    assert _rel(_kernels.curve_hders(knots, 3, hs, ro, 1), ref) <= TOL
    wide = np.repeat(u, 2)[::2]
    assert _rel(_kernels.curve_hders(knots, 3, h, wide, 1), ref) <= TOL
    u2 = u[:40].reshape(5, 8)
    got = _kernels.curve_hders(knots, 3, h, u2, 1)
    assert got.shape == (2, 5, 8, 4)
    assert _rel(got, _curve_hders(knots, 3, h, u2, 1, np)) <= TOL
    kint = np.array([0, 0, 1, 2, 3, 3])
    hint = np.arange(8).reshape(4, 2)
    ui = np.array([0.0, 1.0, 1.5, 3.0])
    np.testing.assert_allclose(
        _kernels.curve_hders(kint, 1, hint, ui, 0), _curve_hders(kint, 1, hint, ui, 0, np)
    )


@settings(derandomize=True, deadline=None, max_examples=40)
@given(
    degree=st.integers(0, 4),
    extra=st.integers(0, 6),
    mults=st.lists(st.integers(1, 4), min_size=0, max_size=5),
    seed=st.integers(0, 2**16),
    many=st.booleans(),
)
def test_curve_property(degree: int, extra: int, mults: list[int], seed: int, many: bool) -> None:
    rng = np.random.default_rng(seed)
    inner: list[float] = []
    for mult in mults:
        inner += [float(rng.uniform(0.01, 0.99))] * min(mult, degree + 1 if degree else 1)
    inner = sorted(inner + list(rng.uniform(0.01, 0.99, extra)))
    knots = np.r_[np.zeros(degree + 1), inner, np.ones(degree + 1)]
    n_ctrl = knots.size - degree - 1
    u = _params(knots, degree, 5 * n_ctrl if many else 3, rng)
    h = _coefs((n_ctrl, 4), 1, rng)
    for n in (0, 2):
        ref = _curve_hders(knots, degree, h, u, n, np)
        got = _kernels.curve_derivatives(knots, degree, h, u, n, 3, 1)
        want = rational_derivatives(ref, 3, 1, np)
        scale = np.max(np.abs(want), axis=(1, 2), keepdims=True) + 1.0
        assert _rel(got / scale, want / scale) <= TOL


# ---------------------------------------------------------------------------
# surfaces
# ---------------------------------------------------------------------------
@pytest.mark.parametrize("degrees", [(3, 3), (0, 2), (2, 1), (4, 3)])
def test_surface_matches_generic(degrees: tuple[int, int]) -> None:
    p, q = degrees
    rng = np.random.default_rng(p * 7 + q)
    n_u, n_v = p + 6, q + 8
    ku = _knots(p, n_u, rng)
    kv = _knots(q, n_v, rng, clamped=False)
    u = _params(ku, p, 15, rng)
    v = _params(kv, q, 15, rng)
    m = min(u.size, v.size)
    up, vp = u[:m], v[:m]
    for dim, k in KINDS[:5]:
        h = _coefs((n_u, n_v, dim + k), k, rng)
        for n in (0, 1, 2):
            ref = _surface_hders(ku, kv, p, q, h, up, vp, n, np)
            assert _rel(_kernels.surface_hders(ku, kv, p, q, h, up, vp, n), ref) <= TOL
            got = _kernels.surface_derivatives(ku, kv, p, q, h, up, vp, n, dim, k)
            want = rational_surface_derivatives(ref, dim, k, np)
            scale = np.max(np.abs(want), axis=(2, 3), keepdims=True) + 1.0
            assert _rel(got / scale, want / scale) <= TOL, (dim, k, n)

            ref = _grid_hders(ku, kv, p, q, h, u, v, n, np)
            assert _rel(_kernels.grid_hders(ku, kv, p, q, h, u, v, n), ref) <= TOL
            got = _kernels.grid_derivatives(ku, kv, p, q, h, u, v, n, dim, k)
            want = rational_surface_derivatives(ref, dim, k, np)
            scale = np.max(np.abs(want), axis=(2, 3, 4), keepdims=True) + 1.0
            assert _rel(got / scale, want / scale) <= TOL, (dim, k, n)


def test_surface_against_cox_de_boor() -> None:
    rng = np.random.default_rng(11)
    ku, kv = _knots(3, 8, rng), _knots(2, 7, rng)
    pts = rng.uniform(-1, 1, (8, 7, 3))
    w = rng.uniform(0.5, 2.0, (8, 7))
    h = np.concatenate([pts * w[..., None], w[..., None]], axis=-1)
    u = np.array([0.0, 0.3, ku[5], 1.0])
    v = np.array([0.0, kv[4], 0.7])
    want = np.stack(
        [
            reference.nurbs_surface_derivatives(
                (ku.tolist(), kv.tolist()), (3, 2), pts, w, [a] * v.size, v.tolist(), 0
            )[0, 0]
            for a in u
        ]
    )
    got = _kernels.grid_derivatives(ku, kv, 3, 2, h, u, v, 0, 3, 1)[0, 0]
    assert _rel(got, want) <= 1e-12


# ---------------------------------------------------------------------------
# public methods and the fallback without numba
# ---------------------------------------------------------------------------
def test_public_methods_use_equal_paths() -> None:
    rng = np.random.default_rng(3)
    knots = _knots(3, 20, rng)
    pts = rng.uniform(-1, 1, (20, 3))
    w = rng.uniform(0.5, 2.0, (20, 3))  # GNURBS
    c = Curve(3, knots, pts, w)
    u = _params(knots, 3, 200, rng)
    want = reference.nurbs_curve_derivatives(knots.tolist(), 3, pts, w, u.tolist(), 2)
    assert _rel(c.derivatives(u, 2), want) <= 1e-12
    ks = _knots(2, 6, rng)
    s = Surface((2, 2), (ks, ks), rng.uniform(-1, 1, (6, 6, 3)), rng.uniform(0.5, 2, (6, 6)))
    x = np.linspace(0, 1, 9)
    grid = s.evaluate_grid(x, x)
    paired = s.evaluate(np.repeat(x, 9), np.tile(x, 9)).reshape(9, 9, 3)
    assert _rel(grid, paired) <= TOL


def test_kernels_match_the_numpy_reference() -> None:
    """The compiled kernels against the generic NumPy evaluation (core/evaluation.py)."""
    from gnurbs.core.evaluation import curve_hders, grid_hders, surface_hders
    from gnurbs.core.homogeneous import rational_derivatives, rational_surface_derivatives

    rng = np.random.default_rng(4)
    knots = _knots(2, 9, rng)
    h = _coefs((9, 3), 1, rng)
    u = _params(knots, 2, 30, rng)
    fast = _kernels.curve_derivatives(knots, 2, h, u, 2, 2, 1)
    kv = _knots(1, 5, rng)
    hs = _coefs((9, 5, 3), 1, rng)
    v = _params(kv, 1, 30, rng)[: u.size]
    v = np.resize(v, u.size)
    fast_s = _kernels.surface_derivatives(knots, kv, 2, 1, hs, u, v, 1, 2, 1)
    fast_g = _kernels.grid_derivatives(knots, kv, 2, 1, hs, u[:5], v[:4], 1, 2, 1)
    ref = rational_derivatives(curve_hders(knots, 2, h, u, 2, np), 2, 1, np)
    assert _rel(ref, fast) <= TOL
    ref_s = surface_hders(knots, kv, 2, 1, hs, u, v, 1, np)
    assert _rel(rational_surface_derivatives(ref_s, 2, 1, np), fast_s) <= TOL
    ref_g = grid_hders(knots, kv, 2, 1, hs, u[:5], v[:4], 1, np)
    assert _rel(rational_surface_derivatives(ref_g, 2, 1, np), fast_g) <= TOL


def test_numba_is_required_everywhere() -> None:
    """numba is a dependency in pyproject.toml and no module guards its import."""
    import ast
    import tomllib
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    deps = tomllib.loads((root / "pyproject.toml").read_text())["project"]["dependencies"]
    assert any(d.startswith("numba") for d in deps)
    guarded = []
    for path in (root / "src" / "gnurbs").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Try):
                names = [
                    a.name
                    for n in node.body
                    if isinstance(n, ast.Import | ast.ImportFrom)
                    for a in n.names
                ] + [n.module for n in node.body if isinstance(n, ast.ImportFrom)]
                if "numba" in names:
                    guarded.append(str(path.relative_to(root)))
    assert guarded == []
    assert _kernels.HAVE_NUMBA


def test_kernels_compile_once_for_read_only_and_writable_inputs() -> None:
    """A geometry's arrays are read-only, a user's fresh ones writable: one compile for both.

    Numba keys a compiled kernel by the argument types, writability included. The wrappers
    pass input arrays through :func:`gnurbs.core.kernels.common.read_only_view`, so the insertion,
    Bezier-extraction and fitting kernels keep one signature (each compile costs 2-6 s).
    The results agree bit for bit.
    """
    from gnurbs.algorithms import bezier, insertion
    from gnurbs.toolkit import kernels as toolkit_kernels

    def both(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        ro = np.array(a, dtype=np.float64)
        ro.flags.writeable = False
        return np.array(a, dtype=np.float64), ro

    knots = [0, 0, 0, 0.4, 1, 1, 1.0]
    cp = np.array([[0.0, 1.0], [1.0, 2.0], [2.0, 1.5], [3.0, 1.0]])  # (x w, w) for refine_cartesian
    results = []
    for k, h in zip(both(knots), both(cp), strict=True):
        results.append(insertion.refine(2, k, h, np.array([0.7, 0.2])))
        results.append(insertion.refine_cartesian(2, k, h, [0.5], dim=1, n_weight_columns=1))
        results.append(bezier.extraction_operators(2, k))
        t = np.array([0.1, 0.5, 0.9])
        results.append(toolkit_kernels.banded_normal_equations(k, 2, t, h[:3]))
        results.append(toolkit_kernels.curve_feet(k, 2, h, h[:3] + 0.1, t, iterations=3))
    half = len(results) // 2
    for a, b in zip(results[:half], results[half:], strict=True):
        for x, y in zip(a, b, strict=True):
            np.testing.assert_array_equal(x, y)
    for kernel in (
        insertion._refine_fused,
        bezier._extraction_kernel,
        toolkit_kernels._assemble,
        toolkit_kernels._feet,
    ):
        assert len(kernel.signatures) == 1, (kernel.py_func.__name__, kernel.signatures)
