"""Per-element (rational Bezier) evaluation, differentiable in knots (Xie & Qin, Sec. 4, 6).

Every knot span ``[t_s, t_{s+1}]`` of a degree-``p`` curve is a rational Bezier
element. Its homogeneous Bezier coefficients are ``Q_e = M_e H_e`` where
``H_e`` are the ``p + 1`` homogeneous control points on the span and
``M_e = M(t_{s-p+1}, ..., t_{s+p})`` is the extraction matrix of Xie & Qin
eq. 7 (for surfaces one matrix per direction, eq. 8). On span ``s`` every
B-spline basis function is a polynomial of degree ``p``, so ``M_e`` follows
from the basis values at ``p + 1`` fixed nodes ``t_s + L x_j``
(``L = t_{s+1} - t_s``; P&T A2.2 with the span index given, not searched)
and the constant inverse Bernstein-Vandermonde matrix, ``M_e = V^-1 N_e``;
it is a differentiable function of the knots with no division by the span
length. The Bernstein polynomials and their derivatives at the quadrature
nodes on ``[0, 1]`` are tabulated once; at run time an element costs one
small matrix product (Xie & Qin, Sec. 5.1). Derivatives with respect to the
global parameter are ``d^k/du^k = L^-k d^k/dx^k``.

Span indices are static (all spans ``p .. n_ctrl - 1``, zero-length ones
included), so gradients are those of the piecewise-smooth map. A zero-length
span gets weight 0 and a fixed, regular stand-in element (double ``where``),
so its contribution and its gradients are exactly 0, never NaN.
"""

from __future__ import annotations

from functools import lru_cache
from math import comb
from typing import Any, NamedTuple

import jax.numpy as jnp
import numpy as np
from numpy.typing import NDArray

from .._homogeneous import rational_derivatives, to_homogeneous
from ..basis import _basis_kernel
from .quadrature import Rule

__all__ = [
    "extraction_matrices",
    "bezier_elements",
    "bernstein_table",
    "CurveSamples",
    "SurfaceSamples",
    "curve_samples",
    "surface_samples",
]


@lru_cache(maxsize=64)
def _interpolation(degree: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Nodes ``x_j`` on [0, 1] (Chebyshev-Lobatto) and the inverse Bernstein-Vandermonde matrix.

    A polynomial of degree ``p`` with values ``f_j = f(x_j)`` has Bernstein
    coefficients ``Q = V^-1 f`` with ``V[j, i] = B_{i,p}(x_j)``.
    """
    p = degree
    if p == 0:
        x = np.array([0.5])
    else:
        x = 0.5 * (1.0 - np.cos(np.pi * np.arange(p + 1) / p))
    vinv = np.linalg.inv(bernstein_table(p, x, 0)[0])
    x.setflags(write=False)
    vinv.setflags(write=False)
    return x, vinv


def bernstein_table(degree: int, nodes: NDArray[np.float64], n_derivs: int) -> NDArray[np.float64]:
    """Bernstein polynomials and derivatives at ``nodes`` (P&T eq. 1.8-1.9).

    Returns
    -------
    ndarray, shape (n_derivs + 1, n_points, degree + 1)
        ``[k, g, i]`` is the ``k``-th derivative of ``B_{i,p}`` at ``nodes[g]``.

    >>> bernstein_table(1, np.array([0.25]), 1).tolist()
    [[[0.75, 0.25]], [[-1.0, 1.0]]]
    """
    p = degree
    x = np.asarray(nodes, dtype=np.float64)
    out = np.zeros((n_derivs + 1, x.size, p + 1))
    poly = np.polynomial.Polynomial
    for i in range(p + 1):
        b = comb(p, i) * poly([0.0, 1.0]) ** i * poly([1.0, -1.0]) ** (p - i)
        for k in range(n_derivs + 1):
            out[k, :, i] = b.deriv(k)(x) if k else b(x)
    return out


def _spans(degree: int, n_ctrl: int) -> NDArray[np.intp]:
    return np.arange(degree, n_ctrl, dtype=np.intp)


def extraction_matrices(degree: int, knots: Any, *, xp: Any = jnp) -> Any:
    """Extraction matrices ``M_e`` of all spans (Xie & Qin eq. 7), differentiable in ``knots``.

    Parameters
    ----------
    degree : int
    knots : array, shape (n_ctrl + degree + 1,)

    Returns
    -------
    array, shape (n_ctrl - degree, degree + 1, degree + 1)
        ``Q_e = M[e] @ H[e : e + degree + 1]`` are the Bezier coefficients of span
        ``e + degree`` (all spans, zero-length ones included).

    >>> m = extraction_matrices(2, np.array([0, 0, 0, 0.5, 1, 1, 1.0]), xp=np)
    >>> (np.round(m[0], 12) + 0.0).tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.5, 0.5]]
    """
    p = degree
    n_ctrl = knots.shape[0] - p - 1
    spans = _spans(p, n_ctrl)
    a = knots[spans]
    length = knots[spans + 1] - a
    x, vinv = _interpolation(p)
    u = a[:, None] + length[:, None] * xp.asarray(x)[None, :]
    values = _basis_kernel(knots, p, u, spans[:, None], xp)  # (n_el, p + 1 nodes, p + 1)
    return xp.einsum("ij,ejk->eik", xp.asarray(vinv), values)


def bezier_elements(geometry: Any) -> Any:
    """Homogeneous Bezier coefficients of every element of a curve or surface.

    Returns
    -------
    array
        Curve: shape ``(n_elements, p + 1, dim + k)``; surface: shape
        ``(n_el_u, n_el_v, p + 1, q + 1, dim + k)`` (Xie & Qin eq. 7-8). Rows of
        zero-length spans are included (their coefficients are meaningless).
    """
    from ..curve import Curve

    if isinstance(geometry, Curve):
        p = geometry.degree
        knots = jnp.asarray(geometry.knots)
        h = _homogeneous(geometry)
        m = extraction_matrices(p, knots)
        return jnp.einsum("eij,ejc->eic", m, h[_gather(p, h.shape[0])])
    (p, q), (ku, kv) = geometry.degrees, geometry.knots
    h = _homogeneous(geometry)
    mu = extraction_matrices(p, jnp.asarray(ku))
    mv = extraction_matrices(q, jnp.asarray(kv))
    iu, iv = _gather(p, h.shape[0]), _gather(q, h.shape[1])
    patches = h[iu[:, None, :, None], iv[None, :, None, :]]  # (eu, ev, p+1, q+1, c)
    return jnp.einsum("aik,bjl,abklc->abijc", mu, mv, patches)


def _gather(degree: int, n_ctrl: int) -> NDArray[np.intp]:
    return _spans(degree, n_ctrl)[:, None] - degree + np.arange(degree + 1)


def _homogeneous(geometry: Any) -> Any:
    w = None if geometry.weights is None else jnp.asarray(geometry.weights)
    return to_homogeneous(jnp.asarray(geometry.control_points), w, jnp)


def _standin(shape_ij: tuple[int, ...], dim: int, k: int) -> NDArray[np.float64]:
    """A fixed regular (curved, non-planar, non-umbilic) Bezier element for dead spans."""
    grids = np.meshgrid(*[np.linspace(0.0, 1.0, n) for n in shape_ij], indexing="ij")
    coords = []
    for c in range(dim):
        x = sum((0.37 * (c + 1) + 0.61 * j) * g ** (1 + (c + j) % 3) for j, g in enumerate(grids))
        coords.append(x + (c + 1.0) * (grids[c % len(grids)]))
    pts = np.stack(coords, axis=-1)
    return pts if k == 0 else np.concatenate([pts, np.ones(pts.shape[:-1] + (k,))], axis=-1)


class CurveSamples(NamedTuple):
    """A curve's derivatives at the quadrature nodes of every element.

    Attributes
    ----------
    ders : array, shape (n_derivs + 1, n_elements, n_points, dim)
        ``ders[k]`` is ``d^k C / du^k``.
    u : array, shape (n_elements, n_points)
        Parameters of the nodes.
    weights : array, shape (n_elements, n_points)
        Quadrature weights ``L_e w_g`` (0 on zero-length spans).
    """

    ders: Any
    u: Any
    weights: Any


class SurfaceSamples(NamedTuple):
    """A surface's partial derivatives at the tensor quadrature nodes of every patch.

    Attributes
    ----------
    ders : array, shape (n + 1, n + 1, n_el_u, n_el_v, n_pts_u, n_pts_v, dim)
        ``ders[a, b]`` is ``d^(a+b) S / du^a dv^b``.
    u : array, shape (n_el_u, 1, n_pts_u, 1)
    v : array, shape (1, n_el_v, 1, n_pts_v)
    weights : array, shape (n_el_u, n_el_v, n_pts_u, n_pts_v)
        Quadrature weights (0 on patches of zero area in the parameter domain).
    """

    ders: Any
    u: Any
    v: Any
    weights: Any


def _span_data(degree: int, knots: Any, rule: Rule) -> tuple[Any, Any, Any, Any]:
    n_ctrl = knots.shape[0] - degree - 1
    spans = _spans(degree, n_ctrl)
    a = knots[spans]
    length = knots[spans + 1] - a
    live = length > 0
    inv = jnp.where(live, 1.0 / jnp.where(live, length, 1.0), 1.0)
    u = a[:, None] + length[:, None] * jnp.asarray(rule.nodes)[None, :]
    w = jnp.where(live, length, 0.0)[:, None] * jnp.asarray(rule.weights)[None, :]
    return live, inv, u, w


def curve_samples(curve: Any, rule: Rule, n_derivs: int) -> CurveSamples:
    """Derivatives up to ``n_derivs`` at ``rule``'s nodes on every span (Xie & Qin eq. 7).

    Differentiable (JAX) in control points, weights and knots.
    """
    p = curve.degree
    knots = jnp.asarray(curve.knots)
    h = _homogeneous(curve)
    dim, k = curve.dim, curve.n_weight_columns
    q = jnp.einsum("eij,ejc->eic", extraction_matrices(p, knots), h[_gather(p, h.shape[0])])
    live, inv, u, w = _span_data(p, knots, rule)
    q = jnp.where(live[:, None, None], q, jnp.asarray(_standin((p + 1,), dim, k))[None])
    table = jnp.asarray(bernstein_table(p, rule.nodes, n_derivs))
    scale = inv[None, :] ** jnp.arange(n_derivs + 1, dtype=np.float64)[:, None]  # (n+1, n_el)
    hd = jnp.einsum("kgi,eic->kegc", table, q) * scale[:, :, None, None]
    return CurveSamples(rational_derivatives(hd, dim, k, jnp), u, w)


def _rational_triangle(hd: dict[tuple[int, int], Any], dim: int, k: int, n: int) -> Any:
    """Cartesian partials ``d^(a+b) S`` for ``a + b <= n`` from homogeneous ones (P&T A4.4).

    Returns shape ``(n + 1, n + 1, ..., dim)``; entries with ``a + b > n`` are zero.
    """
    skl: dict[tuple[int, int], Any] = {}
    for a in range(n + 1):
        for b in range(n + 1 - a):
            h = hd[a, b]
            if k == 0:
                skl[a, b] = h
                continue
            v = h[..., :dim]
            for i in range(a + 1):
                for j in range(b + 1):
                    if i or j:
                        v = v - comb(a, i) * comb(b, j) * hd[i, j][..., dim:] * skl[a - i, b - j]
            skl[a, b] = v / hd[0, 0][..., dim:]
    zero = jnp.zeros_like(skl[0, 0])
    return jnp.stack(
        [jnp.stack([skl.get((a, b), zero) for b in range(n + 1)]) for a in range(n + 1)]
    )


def surface_samples(surface: Any, rule_u: Rule, rule_v: Rule, n_derivs: int) -> SurfaceSamples:
    """Partial derivatives up to total order ``n_derivs`` per direction on every patch (eq. 8).

    Differentiable (JAX) in control points, weights and both knot vectors.
    """
    (p, q_deg), (ku, kv) = surface.degrees, surface.knots
    ku, kv = jnp.asarray(ku), jnp.asarray(kv)
    dim, k = surface.dim, surface.n_weight_columns
    qc = bezier_elements(surface)
    live_u, inv_u, u, wu = _span_data(p, ku, rule_u)
    live_v, inv_v, v, wv = _span_data(q_deg, kv, rule_v)
    live = live_u[:, None] & live_v[None, :]
    standin = jnp.asarray(_standin((p + 1, q_deg + 1), dim, k))
    qc = jnp.where(live[:, :, None, None, None], qc, standin[None, None])
    tu = jnp.asarray(bernstein_table(p, rule_u.nodes, n_derivs))
    tv = jnp.asarray(bernstein_table(q_deg, rule_v.nodes, n_derivs))
    hd: dict[tuple[int, int], Any] = {}
    for a in range(n_derivs + 1):
        # contract u first: (eu, ev, gu, q+1, c)
        r = jnp.einsum("gi,xyijc->xygjc", tu[a], qc) * (inv_u**a)[:, None, None, None, None]
        for b in range(n_derivs + 1 - a):
            s = jnp.einsum("hj,xygjc->xyghc", tv[b], r)
            hd[a, b] = s * (inv_v**b)[None, :, None, None, None]
    ders = _rational_triangle(hd, dim, k, n_derivs)
    weights = wu[:, None, :, None] * wv[None, :, None, :]
    return SurfaceSamples(ders, u[:, None, :, None], v[None, :, None, :], weights)
