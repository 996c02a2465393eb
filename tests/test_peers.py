"""Differential tests against peer libraries: scipy, splipy and geomdl.

Random cases (seeded ``numpy`` generators, one per test id) cover degrees
1-7, dimensions 1-4, interior knots repeated up to the degree, clamped and
unclamped vectors and weights in [0.2, 5]. Points and derivatives (up to
order 3 or the degree) must agree within ``1e-12 * max(1, |net|, |ref_k|)``
for derivative order ``k``: derivatives grow like ``|net| / h^k`` for knot
spacing ``h``, so their rounding error is relative to their own size.

Peer conventions used here (read from their sources):

* ``scipy.interpolate.BSpline(t, c, k)`` / ``NdBSpline``: plain B-splines, so
  rational geometry goes through homogeneous coefficients ``[w P, w]`` and the
  quotient rule (P&T eq. 4.8 / 4.20, written out in ``tests/reference.py``).
* ``splipy``: ``BSplineBasis(order=p + 1, knots)``; with ``rational=True`` the
  control points are stored pre-multiplied, ``[w x, w y, ..., w]`` (weight
  last); surface control points are read in column-major order (u fastest);
  rational derivatives exist up to order 3 for curves and total order 1 for
  surfaces; parameters within 1e-10 of a knot are snapped to it.
* ``geomdl``: ``NURBS.Curve(normalize_kv=False)`` with ``ctrlptsw`` weighted
  (``[w x, w y, w]``); surface points are listed with v fastest;
  ``derivatives(u, order)`` returns rational derivatives (A4.2 / A4.4);
  dimension 1 is rejected; slow, so few points.
"""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest
from scipy.interpolate import BSpline, NdBSpline

from gnurbs import Curve, Surface
from reference import rational_curve_derivatives, rational_surface_derivatives

N_CURVE = 120
N_SURFACE = 60
N_GNURBS = 30


# ---------------------------------------------------------------------------
# random cases
# ---------------------------------------------------------------------------
def _knot_vector(rng, p, n_ctrl, clamped):
    """Knots on domain [0, 1] with interior multiplicities in 1..p."""
    n_inner = n_ctrl - p - 1
    mults = [0]
    while sum(mults) < n_inner:
        mults.append(int(rng.integers(1, max(p, 1) + 1)))
    mults[-1] -= sum(mults) - n_inner
    mults = mults[1:] if len(mults) > 1 else []
    vals = np.sort(rng.choice(np.arange(1, 40), size=len(mults), replace=False)) / 40.0
    vals = vals + rng.uniform(-0.01, 0.01, vals.size)
    inner = np.repeat(vals, mults)
    if clamped:
        return np.concatenate([[0.0] * (p + 1), inner, [1.0] * (p + 1)])
    left = np.sort(rng.uniform(-1.0, -0.05, p))
    right = np.sort(rng.uniform(1.05, 2.0, p))
    return np.concatenate([left, [0.0], inner, [1.0], right])


@cache
def curve_case(seed):
    rng = np.random.default_rng([1234, seed])
    p = 1 + seed % 7
    dim = 1 + (seed // 7) % 4
    n_ctrl = p + 1 + int(rng.integers(0, 7))
    clamped = seed % 5 != 4
    kv = _knot_vector(rng, p, n_ctrl, clamped)
    pts = rng.uniform(-3, 3, (n_ctrl, dim))
    w = rng.uniform(0.2, 5.0, n_ctrl) if seed % 2 else None
    inner = np.unique(kv[(kv > 0) & (kv < 1)])
    u = np.concatenate([rng.uniform(0, 1, 6), inner[:3], [0.0, 1.0]])
    return Curve(p, kv, pts, w), u, min(3, p)


@cache
def surface_case(seed):
    rng = np.random.default_rng([5678, seed])
    p, q = 1 + seed % 4, 1 + (seed // 4) % 4
    dim = 1 + (seed // 3) % 4
    n_u = p + 1 + int(rng.integers(0, 4))
    n_v = q + 1 + int(rng.integers(0, 4))
    ku = _knot_vector(rng, p, n_u, seed % 5 != 3)
    kv = _knot_vector(rng, q, n_v, seed % 7 != 5)
    pts = rng.uniform(-3, 3, (n_u, n_v, dim))
    w = rng.uniform(0.2, 5.0, (n_u, n_v)) if seed % 2 else None
    u = np.concatenate([rng.uniform(0, 1, 4), [0.0, 1.0]])
    v = np.concatenate([rng.uniform(0, 1, 4), [1.0, 0.0]])
    return Surface((p, q), (ku, kv), pts, w), u, v, 2


def _assert_orders(got, want, net, label):
    """Compare derivative stacks order by order with the module tolerance."""
    for k in range(want.shape[0]):
        tol = 1e-12 * max(1.0, net, float(np.abs(want[k]).max()))
        np.testing.assert_allclose(got[k], want[k], rtol=0, atol=tol, err_msg=f"{label} order {k}")


# ---------------------------------------------------------------------------
# peers on curves
# ---------------------------------------------------------------------------
def scipy_curve_derivatives(c, u, n):
    h = np.asarray(c.homogeneous)
    b = BSpline(np.asarray(c.knots), h, c.degree)
    hd = np.stack([b(u, nu=k) for k in range(n + 1)])
    if c.weights is None:
        return hd
    d = c.dim
    return rational_curve_derivatives(hd[..., :d], hd[..., d:])


def splipy_curve_derivatives(c, u, n):
    import splipy

    basis = splipy.BSplineBasis(order=c.degree + 1, knots=np.asarray(c.knots))
    cp = np.asarray(c.homogeneous)  # splipy's rational convention: [w P, w]
    sc = splipy.Curve(basis, cp, rational=c.weights is not None)
    m, d = u.size, c.dim
    out = [np.asarray(sc.evaluate(u.copy())).reshape(m, d)]
    out += [np.asarray(sc.derivative(u.copy(), d=k)).reshape(m, d) for k in range(1, n + 1)]
    return np.stack(out)


def geomdl_curve_derivatives(c, u, n):
    from geomdl import NURBS
    from geomdl import BSpline as GB

    if c.weights is None:
        g = GB.Curve(normalize_kv=False)
        g.degree = c.degree
        g.ctrlpts = np.asarray(c.control_points).tolist()
    else:
        g = NURBS.Curve(normalize_kv=False)
        g.degree = c.degree
        g.ctrlptsw = np.asarray(c.homogeneous).tolist()
    g.knotvector = np.asarray(c.knots).tolist()
    ders = np.array([g.derivatives(float(x), n) for x in u])  # (m, n + 1, dim)
    return ders.transpose(1, 0, 2)


@pytest.mark.parametrize("seed", range(N_CURVE))
def test_curve_vs_scipy(seed):
    c, u, n = curve_case(seed)
    _assert_orders(
        c.derivatives(u, n),
        scipy_curve_derivatives(c, u, n),
        float(np.abs(c.control_points).max()),
        "scipy",
    )


@pytest.mark.parametrize("seed", range(N_CURVE))
def test_curve_vs_splipy(seed):
    c, u, n = curve_case(seed)
    _assert_orders(
        c.derivatives(u, n),
        splipy_curve_derivatives(c, u, n),
        float(np.abs(c.control_points).max()),
        "splipy",
    )


@pytest.mark.parametrize("seed", range(N_CURVE))
def test_curve_vs_geomdl(seed):
    c, u, n = curve_case(seed)
    if c.dim == 1:
        pytest.skip("geomdl rejects 1-D control points")
    u = u[::2]  # geomdl is slow: fewer points
    _assert_orders(
        c.derivatives(u, n),
        geomdl_curve_derivatives(c, u, n),
        float(np.abs(c.control_points).max()),
        "geomdl",
    )


@pytest.mark.parametrize("seed", range(N_GNURBS))
def test_gnurbs_curve_vs_scipy_and_splipy_per_coordinate(seed):
    """A GNURBS coordinate i is the 1-D NURBS (P[:, i], W[:, i]) (Taheri et al. eq. 5-7)."""
    base, u, n = curve_case(seed)
    rng = np.random.default_rng([99, seed])
    w = rng.uniform(0.2, 5.0, (base.n_ctrl, base.dim))
    c = Curve(base.degree, base.knots, base.control_points, w)
    got = c.derivatives(u, n)
    net = float(np.abs(c.control_points).max())
    for i in range(c.dim):
        ci = Curve(c.degree, c.knots, c.control_points[:, i : i + 1], w[:, i])
        _assert_orders(got[..., i : i + 1], scipy_curve_derivatives(ci, u, n), net, f"scipy {i}")
        _assert_orders(got[..., i : i + 1], splipy_curve_derivatives(ci, u, n), net, f"splipy {i}")


# ---------------------------------------------------------------------------
# peers on surfaces
# ---------------------------------------------------------------------------
def scipy_surface_derivatives(s, u, v, n, *, grid=False):
    h = np.asarray(s.homogeneous)
    nd = NdBSpline(tuple(np.asarray(k) for k in s.knots), h, s.degrees)
    if grid:
        uu, vv = np.meshgrid(u, v, indexing="ij")
        xi = np.stack([uu.ravel(), vv.ravel()], 1)
    else:
        xi = np.stack([u, v], 1)
    hd = np.stack([np.stack([nd(xi, nu=(a, b)) for b in range(n + 1)]) for a in range(n + 1)])
    if grid:
        hd = hd.reshape(n + 1, n + 1, u.size, v.size, -1)
    if s.weights is None:
        return hd
    d = s.dim
    return rational_surface_derivatives(hd[..., :d], hd[..., d:])


def _assert_surface(got, want, net, label, pairs):
    for a, b in pairs:
        tol = 1e-12 * max(1.0, net, float(np.abs(want[a, b]).max()))
        np.testing.assert_allclose(
            got[a, b], want[a, b], rtol=0, atol=tol, err_msg=f"{label} d/du^{a} d/dv^{b}"
        )


def _all_pairs(n):
    return [(a, b) for a in range(n + 1) for b in range(n + 1)]


@pytest.mark.parametrize("seed", range(N_SURFACE))
def test_surface_vs_scipy_paired_and_grid(seed):
    s, u, v, n = surface_case(seed)
    net = float(np.abs(s.control_points).max())
    _assert_surface(
        s.derivatives(u, v, n),
        scipy_surface_derivatives(s, u, v, n),
        net,
        "scipy paired",
        _all_pairs(n),
    )
    _assert_surface(
        s.derivatives_grid(u, v[:5], n),
        scipy_surface_derivatives(s, u, v[:5], n, grid=True),
        net,
        "scipy grid",
        _all_pairs(n),
    )


@pytest.mark.parametrize("seed", range(N_SURFACE))
def test_surface_vs_splipy(seed):
    import splipy

    s, u, v, n = surface_case(seed)
    (p, q), (ku, kv) = s.degrees, s.knots
    h = np.asarray(s.homogeneous)
    c = h.shape[-1]
    rational = s.weights is not None
    ss = splipy.Surface(
        splipy.BSplineBasis(order=p + 1, knots=np.asarray(ku)),
        splipy.BSplineBasis(order=q + 1, knots=np.asarray(kv)),
        h.transpose(1, 0, 2).reshape(-1, c),  # column-major: u fastest
        rational=rational,
    )
    m, d = u.size, s.dim
    net = float(np.abs(s.control_points).max())
    # splipy: rational derivatives of total order <= 1 only
    pairs = [(a, b) for a, b in _all_pairs(n) if not rational or a + b <= 1]
    want = np.zeros((n + 1, n + 1, m, d))
    for a, b in pairs:
        if a == b == 0:
            want[0, 0] = np.asarray(ss.evaluate(u.copy(), v.copy(), tensor=False)).reshape(m, d)
        else:
            want[a, b] = np.asarray(
                ss.derivative(u.copy(), v.copy(), d=(a, b), tensor=False)
            ).reshape(m, d)
    _assert_surface(s.derivatives(u, v, n), want, net, "splipy paired", pairs)
    grid = np.asarray(ss.evaluate(u.copy(), v[:5].copy())).reshape(m, 5, d)
    tol = 1e-12 * max(1.0, net)
    np.testing.assert_allclose(s.evaluate_grid(u, v[:5]), grid, rtol=0, atol=tol)


@pytest.mark.parametrize("seed", range(N_SURFACE))
def test_surface_vs_geomdl(seed):
    from geomdl import NURBS
    from geomdl import BSpline as GB

    s, u, v, n = surface_case(seed)
    if s.dim == 1:
        pytest.skip("geomdl rejects 1-D control points")
    (p, q), (ku, kv) = s.degrees, s.knots
    n_u, n_v = s.n_ctrl
    g = NURBS.Surface(normalize_kv=False) if s.is_rational else GB.Surface(normalize_kv=False)
    g.degree_u, g.degree_v = p, q
    g.ctrlpts_size_u, g.ctrlpts_size_v = n_u, n_v
    flat = np.asarray(s.homogeneous).reshape(n_u * n_v, -1).tolist()  # v fastest
    if s.is_rational:
        g.ctrlptsw = flat
    else:
        g.ctrlpts = flat
    g.knotvector_u = np.asarray(ku).tolist()
    g.knotvector_v = np.asarray(kv).tolist()
    u, v = u[:3], v[:3]  # geomdl is slow
    skl = np.array([g.derivatives(float(a), float(b), n) for a, b in zip(u, v, strict=True)])
    want = skl.transpose(1, 2, 0, 3)  # (n+1, n+1, m, dim), valid for a + b <= n
    pairs = [(a, b) for a, b in _all_pairs(n) if a + b <= n]
    _assert_surface(
        s.derivatives(u, v, n), want, float(np.abs(s.control_points).max()), "geomdl", pairs
    )
    pts = np.array(g.evaluate_list([(float(a), float(b)) for a, b in zip(u, v, strict=True)]))
    np.testing.assert_allclose(
        s.evaluate(u, v), pts, rtol=0, atol=1e-12 * max(1.0, float(np.abs(s.control_points).max()))
    )


@pytest.mark.parametrize("seed", range(0, N_SURFACE, 6))
def test_gnurbs_surface_vs_scipy_per_coordinate(seed):
    base, u, v, n = surface_case(seed)
    rng = np.random.default_rng([77, seed])
    w = rng.uniform(0.2, 5.0, base.control_points.shape)
    s = Surface(base.degrees, base.knots, base.control_points, w)
    got = s.derivatives(u, v, n)
    net = float(np.abs(s.control_points).max())
    for i in range(s.dim):
        si = Surface(s.degrees, s.knots, s.control_points[..., i : i + 1], w[..., i])
        _assert_surface(
            got[..., i : i + 1],
            scipy_surface_derivatives(si, u, v, n),
            net,
            f"scipy coordinate {i}",
            _all_pairs(n),
        )
