"""Independent references shared by the sculpting tests, and the examples run once per worker.

References: the brute-force rational evaluation of tests/reference.py (naive
Cox-de Boor and the quotient rule) for points and curvatures (``K = (LN -
M^2) / (EG - F^2)``, ``H`` likewise, assembled here in NumPy), composite
16-point Gauss-Legendre area in NumPy, central differences of ``evaluate``
for the normal.
"""

from __future__ import annotations

import functools

import numpy as np

import gnurbs
from reference import nurbs_surface_derivatives


def ref_ders(g, u, v, n):
    """Naive derivatives ``d[a, b] = S_{u^a v^b}(u, v)`` up to order ``n``: ``(n+1, n+1, dim)``."""
    return nurbs_surface_derivatives(
        tuple(np.asarray(k) for k in g.knots),
        g.degrees,
        np.asarray(g.control_points),
        None if g.weights is None else np.asarray(g.weights),
        [u],
        [v],
        n,
    )[:, :, 0]


def ref_point(g, u, v):
    return ref_ders(g, u, v, 0)[0, 0]


def ref_curvatures(g, u, v):
    """``(K, H)`` at ``(u, v)`` from the naive second derivatives."""
    d = ref_ders(g, u, v, 2)
    su, sv = d[1, 0], d[0, 1]
    n = np.cross(su, sv)
    n /= np.linalg.norm(n)
    e, f, gg = su @ su, su @ sv, sv @ sv
    ll, mm, nn = d[2, 0] @ n, d[1, 1] @ n, d[0, 2] @ n
    k = (ll * nn - mm * mm) / (e * gg - f * f)
    h = (e * nn - 2 * f * mm + gg * ll) / (2 * (e * gg - f * f))
    return k, h


def check_invariants(g, floor=1e-4) -> bool:
    """Knots non-decreasing, weights above the floor (asserted); ``True`` for callbacks."""
    knots = [g.knots] if isinstance(g, gnurbs.Curve) else list(g.knots)
    for k in knots:
        assert np.all(np.diff(np.asarray(k)) >= 0)
    if g.weights is not None:
        assert np.all(np.asarray(g.weights) >= floor)
    return True


def fd_normal(g, u, v, h=1e-5):
    """Unit normal from central differences of ``evaluate`` (truncation ~1e-10)."""

    def p(a, b):
        return np.asarray(g.evaluate([a], [b]))[0]

    su = (p(u + h, v) - p(u - h, v)) / (2 * h)
    sv = (p(u, v + h) - p(u, v - h)) / (2 * h)
    n = np.cross(su, sv)
    return n / np.linalg.norm(n)


def ref_area(g, n=16):
    """Area by composite ``n``-point Gauss-Legendre per span, naive first derivatives."""
    x, w = np.polynomial.legendre.leggauss(n)

    def nodes(k):
        k = np.unique(np.asarray(k))
        a, b = k[:-1, None], k[1:, None]
        return ((b - a) / 2 * x + (a + b) / 2).ravel(), ((b - a) / 2 * w).ravel()

    (uq, wu), (vq, wv) = nodes(g.knots[0]), nodes(g.knots[1])
    uu, vv = (a.ravel() for a in np.meshgrid(uq, vq, indexing="ij"))
    d = nurbs_surface_derivatives(
        tuple(np.asarray(k) for k in g.knots),
        g.degrees,
        np.asarray(g.control_points),
        None if g.weights is None else np.asarray(g.weights),
        list(uu),
        list(vv),
        1,
    )
    dens = np.linalg.norm(np.cross(d[1, 0], d[0, 1]), axis=-1)
    return float(np.sum(np.outer(wu, wv).ravel() * dens))


@functools.cache
def example(name: str, method: str = "cg"):
    """``gnurbs sculpt NAME``'s run (its default iteration count), once per worker."""
    from gnurbs.paper import catalog

    return catalog.get(name)(method=method)
