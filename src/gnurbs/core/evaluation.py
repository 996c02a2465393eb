"""Reference evaluation of homogeneous B-spline curves and surfaces, in any array namespace.

The array-namespace-generic code (``xp`` is :mod:`numpy` or :mod:`jax.numpy`)
behind :meth:`gnurbs.Curve.derivatives` and :meth:`gnurbs.Surface.derivatives`
on traced values, and the reference of the compiled host kernels of
:mod:`gnurbs.core.kernels` (which fall back to it without numba). Inputs are
the homogeneous coefficients ``h = [W * P, W]`` (:mod:`.homogeneous`); loops
run over the degree, never over the evaluation points.
"""

from __future__ import annotations

from typing import Any

from .basis import basis_derivatives_kernel, basis_kernel
from .knots import Array, find_span

__all__ = ["curve_hders", "surface_hders", "grid_hders"]


def _span_basis(knots: Any, degree: int, u: Any, n_derivs: int, xp: Any) -> tuple[Any, Any]:
    """Spans of ``u`` (A2.1) and the non-zero basis functions with their derivatives (A2.2/A2.3).

    Returns ``(span, nb)``, ``nb`` of shape ``(n_derivs + 1,) + u.shape + (degree + 1,)``.
    """
    span = find_span(knots, degree, u, xp=xp)
    if n_derivs == 0:
        return span, basis_kernel(knots, degree, u, span, xp)[None]
    return span, basis_derivatives_kernel(knots, degree, u, span, n_derivs, xp)


def curve_hders(knots: Any, degree: int, h: Any, u: Any, n_derivs: int, xp: Any) -> Array:
    """Derivatives of the homogeneous curve: shape ``(n_derivs + 1, m, c)`` (P&T A3.2).

    Parameters
    ----------
    knots : array, shape (n_ctrl + degree + 1,)
    degree : int
    h : array, shape (n_ctrl, c)
        Homogeneous control points (``c = dim + k``).
    u : array, shape (m,)
        Parameters in the domain.
    n_derivs : int
    xp : module
        ``numpy`` or ``jax.numpy``.

    Returns
    -------
    array, shape (n_derivs + 1, m, c)
        ``out[k, i]`` is the ``k``-th derivative at ``u[i]``.
    """
    span, nb = _span_basis(knots, degree, u, n_derivs, xp)
    out: Any = 0.0
    for j in range(degree + 1):
        out = out + nb[..., j, None] * h[span - degree + j]
    return out


def surface_hders(
    knots_u: Any, knots_v: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int, xp: Any
) -> Array:
    """Homogeneous derivatives at paired ``(u, v)``: shape ``(n+1, n+1, m, c)`` (P&T A3.6).

    Parameters
    ----------
    knots_u, knots_v : array
        Knot vectors of the two directions.
    p, q : int
        Degrees in ``u`` and ``v``.
    h : array, shape (n_u, n_v, c)
        Homogeneous control points.
    u, v : array, shape (m,)
        Paired parameters.
    n : int
        Highest derivative order in each direction.
    xp : module
        ``numpy`` or ``jax.numpy``.

    Returns
    -------
    array, shape (n + 1, n + 1, m, c)
        ``out[a, b, i]`` is ``d^(a+b) H / du^a dv^b`` at ``(u[i], v[i])``.
    """
    su, nu = _span_basis(knots_u, p, u, n, xp)  # nu: (n+1, m, p+1)
    sv, nv = _span_basis(knots_v, q, v, n, xp)  # nv: (n+1, m, q+1)
    iu = (su - p)[:, None] + xp.arange(p + 1)
    iv = (sv - q)[:, None] + xp.arange(q + 1)
    patch = h[iu[:, :, None], iv[:, None, :]]  # one gather: (m, p+1, q+1, c)
    return xp.einsum("ami,bmj,mijc->abmc", nu, nv, patch)


def grid_hders(
    knots_u: Any, knots_v: Any, p: int, q: int, h: Any, u: Any, v: Any, n: int, xp: Any
) -> Array:
    """Homogeneous derivatives on the grid ``u x v``: shape ``(n+1, n+1, m_u, m_v, c)``.

    Parameters
    ----------
    knots_u, knots_v : array
        Knot vectors of the two directions.
    p, q : int
        Degrees in ``u`` and ``v``.
    h : array, shape (n_u, n_v, c)
        Homogeneous control points.
    u : array, shape (m_u,)
    v : array, shape (m_v,)
    n : int
        Highest derivative order in each direction.
    xp : module
        ``numpy`` or ``jax.numpy``.

    Returns
    -------
    array, shape (n + 1, n + 1, m_u, m_v, c)
    """
    su, nu = _span_basis(knots_u, p, u, n, xp)
    sv, nv = _span_basis(knots_v, q, v, n, xp)
    rows = []
    for a in range(n + 1):
        # contract u first: (m_u, n_v, c)
        r = nu[a, :, 0, None, None] * h[su - p]
        for i in range(1, p + 1):
            r = r + nu[a, :, i, None, None] * h[su - p + i]
        row = []
        for b in range(n + 1):
            acc = 0.0
            for j in range(q + 1):
                acc = acc + nv[b, None, :, j, None] * r[:, sv - q + j]
            row.append(acc)
        rows.append(xp.stack(row))
    return xp.stack(rows)
