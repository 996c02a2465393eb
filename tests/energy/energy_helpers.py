"""Hand-built exact shapes and naive algorithms for the energy tests (tests only)."""

from __future__ import annotations

import numpy as np

import gnurbs

S2 = np.sqrt(0.5)
CIRCLE_KNOTS = [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]
SQUARE = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0)]
CIRCLE_W = [1, S2, 1, S2, 1, S2, 1, S2, 1]


def circle(r: float, center=(0.0, 0.0)) -> gnurbs.Curve:
    """Exact quadratic NURBS circle: 9 control points on the square, weights 1, sqrt(2)/2."""
    cp = r * np.array(SQUARE, dtype=float) + np.asarray(center)
    return gnurbs.Curve(2, CIRCLE_KNOTS, cp, CIRCLE_W)


def sphere(r: float) -> gnurbs.Surface:
    """Exact biquadratic NURBS sphere: a semicircle (u) revolved about z (v)."""
    prof = [(0, -1), (1, -1), (1, 0), (1, 1), (0, 1)]  # (radius, z), pole to pole
    wp = [1, S2, 1, S2, 1]
    cp = np.zeros((5, 9, 3))
    w = np.zeros((5, 9))
    for i, (rad, z) in enumerate(prof):
        for j, (x, y) in enumerate(SQUARE):
            cp[i, j] = (r * rad * x, r * rad * y, r * z)
            w[i, j] = wp[i] * CIRCLE_W[j]
    return gnurbs.Surface((2, 2), ([0, 0, 0, 0.5, 0.5, 1, 1, 1], CIRCLE_KNOTS), cp, w)


def insert_knot(curve: gnurbs.Curve, u: float) -> gnurbs.Curve:
    """Boehm insertion of ``u`` once (Piegl & Tiller A5.1), on homogeneous points."""
    p, k = curve.degree, np.asarray(curve.knots, dtype=float)
    h = np.asarray(curve.homogeneous, dtype=float)
    s = int(np.searchsorted(k, u, side="right") - 1)
    q = np.empty((h.shape[0] + 1, h.shape[1]))
    q[: s - p + 1] = h[: s - p + 1]
    q[s + 1 :] = h[s:]
    for i in range(s - p + 1, s + 1):
        a = (u - k[i]) / (k[i + p] - k[i])
        q[i] = a * h[i] + (1 - a) * h[i - 1]
    k2 = np.concatenate([k[: s + 1], [u], k[s + 1 :]])
    return _from_h(curve, p, k2, q)


def elevate_bezier(curve: gnurbs.Curve) -> gnurbs.Curve:
    """Degree elevation of a (rational) Bezier curve by one (P&T eq. 5.36)."""
    p = curve.degree
    h = np.asarray(curve.homogeneous, dtype=float)
    q = np.empty((p + 2, h.shape[1]))
    q[0], q[-1] = h[0], h[-1]
    for i in range(1, p + 1):
        a = i / (p + 1)
        q[i] = a * h[i - 1] + (1 - a) * h[i]
    a0, a1 = np.asarray(curve.knots)[0], np.asarray(curve.knots)[-1]
    return _from_h(curve, p + 1, [a0] * (p + 2) + [a1] * (p + 2), q)


def _from_h(curve: gnurbs.Curve, p: int, knots, q: np.ndarray) -> gnurbs.Curve:
    d, kw = curve.dim, curve.n_weight_columns
    if kw == 0:
        return gnurbs.Curve(p, knots, q)
    w = q[:, d:]
    return gnurbs.Curve(p, knots, q[:, :d] / w, w[:, 0] if kw == 1 else w)


def random_curve(seed: int, *, degree: int = 3, n_ctrl: int = 6, dim: int = 3, kind: str = "nurbs"):
    """A random clamped curve with distinct interior knots on [0, 1]."""
    rng = np.random.default_rng(seed)
    inner = np.sort(rng.uniform(0.15, 0.85, n_ctrl - degree - 1))
    knots = np.concatenate([[0.0] * (degree + 1), inner, [1.0] * (degree + 1)])
    cp = rng.normal(size=(n_ctrl, dim))
    w = {
        "bspline": None,
        "nurbs": rng.uniform(0.6, 1.6, n_ctrl),
        "gnurbs": rng.uniform(0.6, 1.6, (n_ctrl, dim)),
    }[kind]
    return gnurbs.Curve(degree, knots, cp, w)


def random_surface(seed: int, *, degrees=(2, 2), n_ctrl=(4, 4), kind: str = "nurbs"):
    """A random clamped 3-D surface, a bumpy graph over the unit square (regular everywhere)."""
    rng = np.random.default_rng(seed)
    ks = []
    for p, n in zip(degrees, n_ctrl, strict=True):
        inner = np.sort(rng.uniform(0.2, 0.8, n - p - 1))
        ks.append(np.concatenate([[0.0] * (p + 1), inner, [1.0] * (p + 1)]))
    gu, gv = np.meshgrid(np.linspace(0, 1, n_ctrl[0]), np.linspace(0, 1, n_ctrl[1]), indexing="ij")
    cp = np.stack([gu, gv, np.zeros_like(gu)], -1) + 0.15 * rng.normal(size=n_ctrl + (3,))
    cp[..., 2] += 0.5 * rng.normal(size=n_ctrl)
    shape = {"bspline": None, "nurbs": n_ctrl, "gnurbs": n_ctrl + (3,)}[kind]
    w = None if shape is None else rng.uniform(0.6, 1.6, shape)
    return gnurbs.Surface(tuple(degrees), tuple(ks), cp, w)


def smooth_curve(seed: int, *, n_ctrl: int = 6, kind: str = "nurbs") -> gnurbs.Curve:
    """A regular (no near-cusp) cubic: control points near a helix, weights near 1."""
    rng = np.random.default_rng(seed)
    t = np.linspace(0, 2.5, n_ctrl)
    cp = np.stack([np.cos(t), np.sin(t), 0.4 * t], 1) + 0.05 * rng.normal(size=(n_ctrl, 3))
    inner = np.sort(rng.uniform(0.25, 0.75, n_ctrl - 4))
    knots = np.concatenate([[0.0] * 4, inner, [1.0] * 4])
    w = rng.uniform(0.85, 1.15, n_ctrl if kind == "nurbs" else (n_ctrl, 3))
    return gnurbs.Curve(3, knots, cp, w)
