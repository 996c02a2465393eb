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

import jax
import jax.numpy as jnp
import numpy as np
from numpy.typing import NDArray

from ..core.homogeneous import rational_derivatives, to_homogeneous
from ..core.knots import Array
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

    Parameters
    ----------
    degree : int
        The degree ``p``.
    nodes : ndarray, shape (n_points,)
        Points of ``[0, 1]``.
    n_derivs : int
        Highest derivative order.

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


def _offsets(degree: int) -> NDArray[np.intp]:
    """Knot offsets ``t_{s+o}`` a span ``s`` reads: ``o = 1 - p .. p`` (and always 0, 1)."""
    return np.arange(min(1 - degree, 0), max(degree, 1) + 1, dtype=np.intp)


def _windows(degree: int, knots: Any) -> tuple[Any, int]:
    """Knots ``t_{s+o}`` of every span ``s``, one gather: shape ``(n_el, n_offsets)``.

    Returns the windows and the column of offset 0 (``t_s``).
    """
    n_ctrl = knots.shape[0] - degree - 1
    off = _offsets(degree)
    return knots[_spans(degree, n_ctrl)[:, None] + off[None, :]], int(-off[0])


def _local_basis(win: Any, zero: int, degree: int, u: Any, xp: Any) -> Any:
    """``N_{s-p+j,p}(u)`` for ``j = 0..p`` on each window's span (P&T A2.2, span given).

    ``win`` has shape ``(n_el, n_offsets)`` (:func:`_windows`), ``u`` shape
    ``(n_el, m)``; returns shape ``(n_el, m, p + 1)``.
    """
    p = degree
    col = lambda o: win[:, zero + o, None]  # noqa: E731  t_{s+o}, shape (n_el, 1)
    left: list[Any] = [None] + [u - col(1 - j) for j in range(1, p + 1)]
    right: list[Any] = [None] + [col(j) - u for j in range(1, p + 1)]
    n = [xp.ones_like(u)]
    for j in range(1, p + 1):
        saved = xp.zeros_like(u)
        new = []
        for r in range(j):
            den = right[r + 1] + left[j - r]
            nz = den != 0
            temp = xp.where(nz, n[r] / xp.where(nz, den, 1.0), 0.0)
            new.append(saved + right[r + 1] * temp)
            saved = left[j - r] * temp
        new.append(saved)
        n = new
    return xp.stack(n, axis=-1)


def _extraction(degree: int, win: Any, zero: int, xp: Any) -> Any:
    p = degree
    a = win[:, zero]
    length = win[:, zero + 1] - a
    x, vinv = _interpolation(p)
    u = a[:, None] + length[:, None] * xp.asarray(x)[None, :]
    values = _local_basis(win, zero, p, u, xp)  # (n_el, p + 1 nodes, p + 1)
    return xp.einsum("ij,ejk->eik", xp.asarray(vinv), values)


def extraction_matrices(degree: int, knots: Any, *, xp: Any = jnp) -> Array:
    """Extraction matrices ``M_e`` of all spans (Xie & Qin eq. 7), differentiable in ``knots``.

    Parameters
    ----------
    degree : int
    knots : array, shape (n_ctrl + degree + 1,)
    xp : module, default jax.numpy
        The array module (``numpy`` or ``jax.numpy``).

    Returns
    -------
    ndarray or jax.Array, shape (n_ctrl - degree, degree + 1, degree + 1)
        ``Q_e = M[e] @ H[e : e + degree + 1]`` are the Bezier coefficients of span
        ``e + degree`` (all spans, zero-length ones included).

    >>> m = extraction_matrices(2, np.array([0, 0, 0, 0.5, 1, 1, 1.0]), xp=np)
    >>> (np.round(m[0], 12) + 0.0).tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.5, 0.5]]
    """
    win, zero = _windows(degree, knots)
    return _extraction(degree, win, zero, xp)


def bezier_elements(geometry: Any) -> jax.Array:
    """Homogeneous Bezier coefficients of every element of a curve or surface.

    Parameters
    ----------
    geometry : Curve or Surface
        Concrete or traced; ``k`` is its number of weight columns.

    Returns
    -------
    jax.Array
        Curve: shape ``(n_elements, p + 1, dim + k)``; surface: shape
        ``(n_el_u, n_el_v, p + 1, q + 1, dim + k)`` (Xie & Qin eq. 7-8). Rows of
        zero-length spans are included (their coefficients are meaningless).
    """
    from ..core.curve import Curve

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


class _Direction(NamedTuple):
    """One parametric direction sampled at a rule's nodes on every span."""

    basis: Any  # (n_derivs + 1, n_el, n_pts, n_ctrl): d^a N_I / du^a at the nodes
    live: Any  # (n_el,): span of positive length
    u: Any  # (n_el, n_pts): parameters of the nodes
    weights: Any  # (n_el, n_pts): L_e w_g, 0 on dead spans


@lru_cache(maxsize=64)
def _scatter(degree: int, n_ctrl: int) -> NDArray[np.float64]:
    """One-hot ``S[e, k, I] = [I == e + k]``: local basis index ``k`` of span ``e`` to ``I``."""
    n_el = n_ctrl - degree
    out = np.zeros((n_el, degree + 1, n_ctrl))
    e, k = np.meshgrid(np.arange(n_el), np.arange(degree + 1), indexing="ij")
    out[e, k, e + k] = 1.0
    out.setflags(write=False)
    return out


def _direction(degree: int, knots: Any, rule: Rule, n_derivs: int) -> _Direction:
    """Dense basis derivatives at the nodes of every span (Xie & Qin eq. 7, Sec. 5.1).

    On span ``e`` the basis functions are ``B M_e`` (Bernstein polynomials of
    the extraction matrix, :func:`extraction_matrices`) and ``d^a/du^a =
    L_e^-a d^a/dx^a``; the local rows are scattered into a dense
    ``(n_el, n_pts, n_ctrl)`` matrix per order by a constant one-hot tensor, so
    the samples are plain matrix products of the control net (no gather of
    control points, and a traced graph of fixed size whatever the number of
    spans).
    """
    p = degree
    n_ctrl = knots.shape[0] - p - 1
    win, zero = _windows(p, knots)
    a = win[:, zero]
    length = win[:, zero + 1] - a
    live = length > 0
    inv = jnp.where(live, 1.0 / jnp.where(live, length, 1.0), 1.0)
    u = a[:, None] + length[:, None] * jnp.asarray(rule.nodes)[None, :]
    w = jnp.where(live, length, 0.0)[:, None] * jnp.asarray(rule.weights)[None, :]
    table = jnp.asarray(bernstein_table(p, rule.nodes, n_derivs))  # (n+1, g, i)
    scale = inv[None, :] ** jnp.arange(n_derivs + 1, dtype=np.float64)[:, None]  # (n+1, n_el)
    local = jnp.einsum("agi,eik,ae->aegk", table, _extraction(p, win, zero, jnp), scale)
    dense = jnp.einsum("aegk,ekI->aegI", local, jnp.asarray(_scatter(p, n_ctrl)))
    return _Direction(dense, live, u, w)


def _standin_table(
    tables: tuple[NDArray[np.float64], ...], dim: int, k: int
) -> NDArray[np.float64]:
    """Homogeneous derivatives of :func:`_standin` at the nodes, component axis first.

    ``tables[i]`` has shape ``(n + 1, n_pts_i, degree_i + 1)``; the result has
    shape ``(n + 1,) * len(tables) + (dim + k,) + (n_pts_i, ...)``.
    """
    q = _standin(tuple(t.shape[2] for t in tables), dim, k)
    if len(tables) == 1:
        return np.einsum("agi,ic->acg", tables[0], q)
    return np.einsum("agi,bhj,ijc->abcgh", tables[0], tables[1], q)


def curve_samples(curve: Any, rule: Rule, n_derivs: int) -> CurveSamples:
    """Derivatives up to ``n_derivs`` at ``rule``'s nodes on every span (Xie & Qin eq. 7).

    Differentiable (JAX) in control points, weights and knots.

    Parameters
    ----------
    curve : Curve
        Concrete or traced.
    rule : Rule
        Quadrature rule on each span (``n_points`` nodes).
    n_derivs : int
        Highest derivative order.

    Returns
    -------
    CurveSamples
        ``ders`` of shape ``(n_derivs + 1, n_elements, n_points, dim)``, ``u`` and
        ``weights`` of shape ``(n_elements, n_points)`` (weights 0 on zero-length spans).
    """
    p = curve.degree
    h = _homogeneous(curve)
    dim, k = curve.dim, curve.n_weight_columns
    d = _direction(p, jnp.asarray(curve.knots), rule, n_derivs)
    hd = jnp.einsum("aegI,Ic->aegc", d.basis, h)
    standin = _standin_table((bernstein_table(p, rule.nodes, n_derivs),), dim, k)
    hd = jnp.where(d.live[None, :, None, None], hd, np.moveaxis(standin, 1, -1)[:, None])
    return CurveSamples(rational_derivatives(hd, dim, k, jnp), d.u, d.weights)


def _rational_triangle(hd: Any, dim: int, k: int, n: int) -> list[list[Any]]:
    """Cartesian partials ``d^(a+b) S`` for ``a + b <= n`` from homogeneous ones (P&T A4.4).

    ``hd`` has shape ``(n + 1, n + 1, dim + k, ...)``; returns nested lists
    ``d[a][b]``, a tuple of ``dim`` arrays of shape ``(n_points,)`` (one per
    coordinate) for ``a + b <= n`` and ``None`` above.
    """
    skl: dict[tuple[int, int], Any] = {}
    n_c = dim + k
    # one split, not many slices: the adjoint of a split is one concatenation, whereas
    # each slice's adjoint pads a full-size array (measured 60 ms on the bottle)
    flat = jnp.split(hd.reshape(((n + 1) * (n + 1) * n_c, -1)), (n + 1) * (n + 1) * n_c)
    part = [x.reshape(-1) for x in flat]

    def at(a: int, b: int, c: int) -> Any:
        return part[(a * (n + 1) + b) * n_c + c]

    w = [[[at(a, b, dim + c) for c in range(k)] for b in range(n + 1)] for a in range(n + 1)]
    inv = [1.0 / x for x in w[0][0]] if k else []
    for a in range(n + 1):
        for b in range(n + 1 - a):
            out = []
            for c in range(dim):
                v = at(a, b, c)
                if k:
                    wc = c if k > 1 else 0
                    for i in range(a + 1):
                        for j in range(b + 1):
                            if i or j:
                                v = v - comb(a, i) * comb(b, j) * w[i][j][wc] * skl[a - i, b - j][c]
                    v = v * inv[wc]
                out.append(v)
            skl[a, b] = tuple(out)
    return [[skl.get((a, b)) for b in range(n + 1)] for a in range(n + 1)]


class _SurfaceData(NamedTuple):
    """Samples at flattened points, one array per coordinate.

    ``ders[a][b]`` (``a + b <= n``) is a tuple of ``dim`` arrays of shape
    ``(n_points,)``, ``weights`` has shape ``(n_points,)`` with ``n_points = eu
    * ev * gu * gv`` in the order of ``shape = (eu, ev, gu, gv)``; ``u``, ``v``
    as in :class:`SurfaceSamples`.
    """

    ders: list[list[Any]]
    u: Any
    v: Any
    weights: Any
    shape: tuple[int, ...]


def surface_data(surface: Any, rule_u: Rule, rule_v: Rule, n_derivs: int) -> _SurfaceData:
    """Partials at the tensor nodes of every patch, one array per coordinate (Xie & Qin eq. 8).

    The homogeneous partials are ``sum_IJ Nu^(a)[x, g, I] Nv^(b)[y, h, J] H[I, J]``
    (two matrix products with the dense per-direction bases of
    :func:`_direction`); patches of zero parameter area get the fixed regular
    :func:`_standin` element (double ``where``: their weight is 0 and so are
    their gradients). Coordinates are kept as separate arrays: the functionals
    then compile to few, purely elementwise kernels.

    Parameters
    ----------
    surface : Surface
        Concrete or traced.
    rule_u, rule_v : Rule
        Quadrature rules of the two directions.
    n_derivs : int
        Highest derivative order per direction.

    Returns
    -------
    _SurfaceData
        ``ders[a][b]``: a tuple of ``dim`` arrays of shape ``(n_points,)`` for
        ``a + b <= n_derivs`` (``None`` above); ``u``, ``v``, ``weights`` at the nodes;
        ``shape`` ``(n_el_u, n_el_v, n_pts_u, n_pts_v)``.
    """
    (p, q), (ku, kv) = surface.degrees, surface.knots
    dim, k = surface.dim, surface.n_weight_columns
    du = _direction(p, jnp.asarray(ku), rule_u, n_derivs)
    dv = _direction(q, jnp.asarray(kv), rule_v, n_derivs)
    h = _homogeneous(surface)
    t = jnp.einsum("byhJ,IJc->bcIyh", dv.basis, h)
    hd = jnp.einsum("axgI,bcIyh->abcxygh", du.basis, t)
    live = du.live[:, None, None, None] & dv.live[None, :, None, None]
    tu = bernstein_table(p, rule_u.nodes, n_derivs)
    tv = bernstein_table(q, rule_v.nodes, n_derivs)
    standin = _standin_table((tu, tv), dim, k)[:, :, :, None, None]
    hd = jnp.where(live, hd, standin)
    shape = hd.shape[3:]  # (eu, ev, gu, gv)
    hd = hd.reshape(hd.shape[:3] + (-1,))
    ders = _rational_triangle(hd, dim, k, n_derivs)
    weights = du.weights[:, None, :, None] * dv.weights[None, :, None, :]
    return _SurfaceData(
        ders, du.u[:, None, :, None], dv.u[None, :, None, :], weights.reshape(-1), shape
    )


def stack_partials(ders: list[list[Any]], shape: tuple[int, ...]) -> jax.Array:
    """The nested per-coordinate partials as one array ``(n + 1, n + 1, *shape, dim)``.

    Parameters
    ----------
    ders : list of list
        ``ders[a][b]``: a tuple of ``dim`` arrays, or ``None`` (stacked as zeros).
    shape : tuple of int
        The node shape each coordinate array is reshaped to.

    Returns
    -------
    jax.Array, shape (n + 1, n + 1, *shape, dim)
    """
    n = len(ders) - 1
    dim = len(ders[0][0])
    zero = jnp.zeros(shape + (dim,), dtype=ders[0][0][0].dtype)
    rows = []
    for a in range(n + 1):
        row = []
        for b in range(n + 1):
            d = ders[a][b]
            row.append(zero if d is None else jnp.stack(d, axis=-1).reshape(shape + (dim,)))
        rows.append(jnp.stack(row))
    return jnp.stack(rows)


def surface_samples(surface: Any, rule_u: Rule, rule_v: Rule, n_derivs: int) -> SurfaceSamples:
    """Partial derivatives up to total order ``n_derivs`` per direction on every patch (eq. 8).

    Differentiable (JAX) in control points, weights and both knot vectors.
    ``ders`` has the component axis last (:class:`SurfaceSamples`); the
    built-in functionals read :func:`surface_data` (one array per coordinate).

    Parameters
    ----------
    surface : Surface
        Concrete or traced.
    rule_u, rule_v : Rule
        Quadrature rules of the two directions.
    n_derivs : int
        Highest derivative order per direction.

    Returns
    -------
    SurfaceSamples
        ``ders`` of shape ``(n + 1, n + 1, n_el_u, n_el_v, n_pts_u, n_pts_v, dim)``,
        ``weights`` of shape ``(n_el_u, n_el_v, n_pts_u, n_pts_v)``, ``u`` and ``v``
        broadcastable to it (see :class:`SurfaceSamples`).
    """
    s = surface_data(surface, rule_u, rule_v, n_derivs)
    return SurfaceSamples(stack_partials(s.ders, s.shape), s.u, s.v, s.weights.reshape(s.shape))
