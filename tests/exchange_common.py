"""Random curves and surfaces and parameter samples shared by tests/io and tests/interop."""

from __future__ import annotations

import numpy as np

from gnurbs import Curve, Surface

__all__ = [
    "KINDS",
    "random_knot_vector",
    "random_curve",
    "random_surface",
    "curve_params",
    "surface_params",
    "scale",
]

KINDS = ("bspline", "nurbs", "gnurbs")


def random_knot_vector(rng, degree, n_ctrl):
    """Clamped knots on a random interval with random (non-uniform) interior values."""
    a = float(rng.uniform(-2.0, 1.0))
    b = a + float(rng.uniform(0.5, 3.0))
    inner = np.sort(rng.uniform(a, b, n_ctrl - degree - 1))
    return np.concatenate([np.full(degree + 1, a), inner, np.full(degree + 1, b)])


def _weights(rng, kind, shape, dim):
    if kind == "bspline":
        return None
    if kind == "nurbs":
        return rng.uniform(0.5, 2.0, shape)
    return rng.uniform(0.5, 2.0, (*shape, dim))


def random_curve(rng, kind, *, dim=3, degree=None, n_ctrl=None):
    """A random clamped curve of the given kind (``"bspline"``, ``"nurbs"``, ``"gnurbs"``)."""
    p = int(rng.integers(1, 4)) if degree is None else degree
    n = int(rng.integers(p + 1, p + 6)) if n_ctrl is None else n_ctrl
    cp = rng.uniform(-3.0, 3.0, (n, dim))
    return Curve(p, random_knot_vector(rng, p, n), cp, _weights(rng, kind, (n,), dim))


def random_surface(rng, kind, *, degrees=None, n_ctrl=None):
    """A random clamped 3-D surface of the given kind."""
    p, q = (int(rng.integers(1, 4)), int(rng.integers(1, 4))) if degrees is None else degrees
    if n_ctrl is None:
        n_ctrl = (int(rng.integers(p + 1, p + 4)), int(rng.integers(q + 1, q + 4)))
    nu, nv = n_ctrl
    cp = rng.uniform(-3.0, 3.0, (nu, nv, 3))
    knots = (random_knot_vector(rng, p, nu), random_knot_vector(rng, q, nv))
    return Surface((p, q), knots, cp, _weights(rng, kind, (nu, nv), 3))


def curve_params(curve, n=1000):
    """``n`` parameters spread over the curve's domain, both ends included."""
    a, b = curve.domain
    return np.linspace(a, b, n)


def surface_params(surface, n=1000, *, seed=0):
    """``n`` random (u, v) pairs in the domain, the four corners included."""
    (ua, ub), (va, vb) = surface.domain
    rng = np.random.default_rng(seed)
    u, v = rng.uniform(ua, ub, n), rng.uniform(va, vb, n)
    u[:4], v[:4] = [ua, ua, ub, ub], [va, vb, va, vb]
    return u, v


def scale(points):
    """Size of a point set, for relative tolerances (at least 1)."""
    return max(1.0, float(np.abs(np.asarray(points)).max()))
