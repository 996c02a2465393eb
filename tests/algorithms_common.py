"""Shared helpers of the tests in tests/algorithms/ (references and random inputs)."""

from __future__ import annotations

import numpy as np
from scipy.interpolate import BSpline

from gnurbs import Curve

__all__ = ["design_matrix", "project", "tol", "random_knots", "random_curve"]


def design_matrix(u, knots, p):
    """SciPy's B-spline design matrix (peer library), dense, shape ``(m, n_ctrl)``.

    SciPy puts ``u == knots[n_ctrl]`` in the span ``[knots[n_ctrl - 1], knots[n_ctrl]]``,
    empty when an unclamped vector repeats its end knot; those rows are taken from
    the mirrored spline at its left end instead.
    """
    u = np.asarray(u, dtype=float)
    t = np.asarray(knots, dtype=float)
    out = BSpline.design_matrix(u, t, p).toarray()
    end = u == t[t.size - p - 1]
    if end.any():
        out[end] = BSpline.design_matrix(-u[end], -t[::-1], p).toarray()[:, ::-1]
    return out


def project(h, dim):
    """Cartesian points from homogeneous ``(..., dim + k)`` with k in (0, 1, dim)."""
    k = h.shape[-1] - dim
    return h if k == 0 else h[..., :dim] / h[..., dim:]


def tol(cp):
    """The exactness tolerance of the algorithm tests: 1e-12 of the control net's size."""
    return 1e-12 * max(1.0, float(np.abs(np.asarray(cp)).max()))


def random_knots(rng, p, *, clamped, n_distinct, discontinuous, max_mult=None):
    """Knot vector with ``n_distinct`` interior values of random multiplicity.

    The multiplicity is at most ``max_mult``, by default ``max(p, 1) + 1`` when
    ``discontinuous`` (jumps allowed) and ``max(p, 1)`` otherwise. Unclamped ends
    get ``p`` random outer knots on each side.
    """
    a = float(rng.uniform(-1.0, 0.5))
    b = a + float(rng.uniform(0.5, 2.0))
    inner = np.sort(rng.uniform(a, b, n_distinct))
    if max_mult is None:
        max_mult = max(p, 1) + (1 if discontinuous else 0)
    inner = np.repeat(inner, rng.integers(1, max_mult + 1, n_distinct))
    if clamped:
        left, right = np.full(p + 1, a), np.full(p + 1, b)
    else:
        left = np.append(a - np.cumsum(rng.uniform(0.1, 0.5, p))[::-1], a)
        right = np.insert(b + np.cumsum(rng.uniform(0.1, 0.5, p)), 0, b)
    return np.concatenate([left, inner, right])


def random_curve(seed, p, dim, kind, clamped, *, discontinuous):
    """A random B-spline / NURBS / GNURBS curve and the generator that made it."""
    rng = np.random.default_rng(seed)
    knots = random_knots(
        rng, p, clamped=clamped, n_distinct=int(rng.integers(0, 4)), discontinuous=discontinuous
    )
    n_ctrl = knots.size - p - 1
    cp = rng.normal(size=(n_ctrl, dim)) * float(rng.choice([1.0, 10.0]))
    w = {
        "bspline": None,
        "nurbs": rng.uniform(0.5, 2.0, n_ctrl),
        "gnurbs": rng.uniform(0.5, 2.0, (n_ctrl, dim)),
    }[kind]
    return Curve(p, knots, cp, w), rng
