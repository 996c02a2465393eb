"""B-spline and Bernstein basis functions, vectorized over parameters.

The kernels take an array namespace ``xp`` (``numpy`` or ``jax.numpy``) so the
same code serves fast host evaluation and differentiable evaluation, where
knots may be traced JAX values. Loops run over the degree, never over the
parameters.
"""

from __future__ import annotations

import numbers
from math import comb
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import DegreeError, ParameterError
from .._guards import MAX_DERIVATIVE_ORDER, MAX_RESULT_DEGREE, bounded_int, real_array
from .knots import Array, domain, find_span, validate_degree, validate_knots

if TYPE_CHECKING:
    from scipy import sparse


__all__ = [
    "basis_functions",
    "basis_derivatives",
    "design_matrix",
    "bernstein",
    "check_parameters",
]


def _safe_div(a: Any, b: Any, xp: Any) -> Any:
    """``a / b`` with 0 where ``b == 0`` (double ``where``: finite gradients too)."""
    if xp is np:
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(b == 0, 0.0, a / np.where(b == 0, 1.0, b))
    nz = b != 0
    return xp.where(nz, a / xp.where(nz, b, 1.0), 0.0)


def check_parameters(
    u: ArrayLike, dom: tuple[float, float], *, name: str = "u"
) -> NDArray[np.float64]:
    """Return ``u`` as a float64 array after checking it is finite and inside ``dom``.

    Parameters
    ----------
    u : array_like, shape (m,)
    dom : (float, float)
        The closed domain.
    name : str
        The argument's name in messages (keyword-only).

    Returns
    -------
    ndarray, shape (m,)
        ``u`` as float64.

    Raises
    ------
    ParameterError
        If a parameter is NaN, infinite or outside the closed domain.
    """
    x = real_array(u, name, finite=False)
    if np.shape(dom) != (2,) or not all(isinstance(d, numbers.Real) for d in dom):
        raise ParameterError(f"domain must be a pair of real numbers (a, b): got {dom!r:.60}")
    a, b = dom
    if x.size and a <= x.min() and x.max() <= b:  # fast path: NaN and inf fail these tests
        return x
    bad = ~np.isfinite(x)
    if bad.any():
        i = int(np.flatnonzero(bad.reshape(-1))[0])
        raise ParameterError(f"{name} must be finite: {name}[{i}]={float(x.reshape(-1)[i])}")
    out = (x < a) | (x > b)
    if out.any():
        i = int(np.flatnonzero(out.reshape(-1))[0])
        raise ParameterError(
            f"{name} must lie in the domain [{float(a)!r}, {float(b)!r}]: "
            f"{name}[{i}]={float(x.reshape(-1)[i])!r}"
        )
    return x


def basis_kernel(knots: Any, degree: int, u: Any, span: Any, xp: Any) -> Array:
    """Non-zero basis functions at ``u`` in ``span`` (Piegl & Tiller A2.2).

    Returns an array of shape ``u.shape + (degree + 1,)`` holding
    ``N[span - p + j, p](u)`` for ``j = 0..p``.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int
    u : array, shape (m,)
    span : array of int, shape (m,)
    xp : module
        ``numpy`` or ``jax.numpy``.

    Returns
    -------
    array, shape (m, degree + 1)
        ``N[span - p + j, p](u)`` for ``j = 0..p``.
    """
    p = degree
    left: list[Any] = [None] + [u - knots[span + 1 - j] for j in range(1, p + 1)]
    right: list[Any] = [None] + [knots[span + j] - u for j in range(1, p + 1)]
    n = [xp.ones_like(u)]
    for j in range(1, p + 1):
        saved = xp.zeros_like(u)
        new = []
        for r in range(j):
            temp = _safe_div(n[r], right[r + 1] + left[j - r], xp)
            new.append(saved + right[r + 1] * temp)
            saved = left[j - r] * temp
        new.append(saved)
        n = new
    return xp.stack(n, axis=-1)


def basis_derivatives_kernel(
    knots: Any, degree: int, u: Any, span: Any, n_derivs: int, xp: Any
) -> Array:
    """Basis functions and derivatives (Piegl & Tiller A2.3).

    Returns shape ``(n_derivs + 1,) + u.shape + (degree + 1,)``; entry
    ``[k, ..., j]`` is the ``k``-th derivative of ``N[span - p + j, p]``.
    Derivatives above the degree are zero.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int
    u : array, shape (m,)
    span : array of int, shape (m,)
    n_derivs : int
    xp : module
        ``numpy`` or ``jax.numpy``.

    Returns
    -------
    array, shape (n_derivs + 1, m, degree + 1)
        ``[k]`` the ``k``-th derivatives (Piegl & Tiller A2.3).
    """
    p = degree
    zero = xp.zeros_like(u)
    ndu: dict[tuple[int, int], Any] = {(0, 0): xp.ones_like(u)}
    left: list[Any] = [None] + [u - knots[span + 1 - j] for j in range(1, p + 1)]
    right: list[Any] = [None] + [knots[span + j] - u for j in range(1, p + 1)]
    for j in range(1, p + 1):
        saved = zero
        for r in range(j):
            ndu[j, r] = right[r + 1] + left[j - r]
            temp = _safe_div(ndu[r, j - 1], ndu[j, r], xp)
            ndu[r, j] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        ndu[j, j] = saved
    ders = [[ndu[j, p] for j in range(p + 1)]]
    nd = min(n_derivs, p)
    for _ in range(1, nd + 1):
        ders.append([zero] * (p + 1))
    for r in range(p + 1):
        a_prev: dict[int, Any] = {0: xp.ones_like(u)}
        for k in range(1, nd + 1):
            a_new: dict[int, Any] = {}
            d = zero
            rk, pk = r - k, p - k
            if r >= k:
                a_new[0] = _safe_div(a_prev[0], ndu[pk + 1, rk], xp)
                d = a_new[0] * ndu[rk, pk]
            j1 = 1 if rk >= -1 else -rk
            j2 = k - 1 if r - 1 <= pk else p - r
            for j in range(j1, j2 + 1):
                a_new[j] = _safe_div(a_prev[j] - a_prev[j - 1], ndu[pk + 1, rk + j], xp)
                d = d + a_new[j] * ndu[rk + j, pk]
            if r <= pk:
                a_new[k] = _safe_div(-a_prev[k - 1], ndu[pk + 1, r], xp)
                d = d + a_new[k] * ndu[r, pk]
            ders[k][r] = d
            a_prev = a_new
    out = []
    fac = 1
    for k in range(nd + 1):
        out.append(xp.stack(ders[k], axis=-1) * fac)
        fac *= p - k
    for _ in range(nd + 1, n_derivs + 1):
        out.append(xp.zeros_like(out[0]))
    return xp.stack(out, axis=0)


def _prepare_samples(knots: ArrayLike, degree: int, u: ArrayLike):
    p = validate_degree(degree)
    k = validate_knots(knots, p)
    x = check_parameters(u, domain(k, p))
    span = find_span(k, p, x)
    return p, k, x, span


def basis_functions(
    knots: ArrayLike, degree: int, u: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.intp]]:
    """Non-zero B-spline basis functions at many parameters (Piegl & Tiller A2.2).

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int
    u : array_like, shape (m,)

    Returns
    -------
    values : ndarray, shape (m, degree + 1)
        ``values[i, j] = N[span[i] - degree + j, degree](u[i])``.
    span : ndarray of int, shape (m,)

    >>> vals, span = basis_functions([0, 0, 0, 1, 1, 1], 2, [0.5])
    >>> vals.tolist(), span.tolist()
    ([[0.25, 0.5, 0.25]], [2])
    """
    p, k, x, span = _prepare_samples(knots, degree, u)
    return np.asarray(basis_kernel(k, p, x, span, np)), np.asarray(span)


def basis_derivatives(
    knots: ArrayLike, degree: int, u: ArrayLike, n_derivs: int
) -> tuple[NDArray[np.float64], NDArray[np.intp]]:
    """Basis functions and their derivatives up to ``n_derivs`` (Piegl & Tiller A2.3).

    Returns
    -------
    ders : ndarray, shape (n_derivs + 1, m, degree + 1)
        ``ders[k, i, j]`` is the ``k``-th derivative of ``N[span[i] - degree + j]`` at ``u[i]``.
    span : ndarray of int, shape (m,)

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int
    u : array_like, shape (m,)
    n_derivs : int

    >>> d, _ = basis_derivatives([0, 0, 1, 1], 1, [0.25], 1)
    >>> d[:, 0].tolist()
    [[0.75, 0.25], [-1.0, 1.0]]
    """
    p, k, x, span = _prepare_samples(knots, degree, u)
    n = bounded_int(
        n_derivs, "n_derivs", high=MAX_DERIVATIVE_ORDER, limit_name="MAX_DERIVATIVE_ORDER"
    )
    return np.asarray(basis_derivatives_kernel(k, p, x, span, n, np)), np.asarray(span)


def design_matrix(
    knots: ArrayLike, degree: int, u: ArrayLike, *, deriv: int = 0
) -> sparse.csr_array:
    """Sparse collocation matrix ``A[i, j] = N_j^(deriv)(u[i])``.

    Parameters
    ----------
    knots : array_like, shape (n_ctrl + degree + 1,)
    degree : int
    u : array_like, shape (m,)
        Parameters in the domain.
    deriv : int, default 0
        Derivative order of the basis functions.

    Returns
    -------
    scipy.sparse.csr_array, shape (m, n_ctrl)

    >>> design_matrix([0, 0, 1, 1], 1, [0.0, 0.5]).toarray().tolist()
    [[1.0, 0.0], [0.5, 0.5]]
    """
    from scipy import sparse

    p, k, x, span = _prepare_samples(knots, degree, np.atleast_1d(u))
    x = x.reshape(-1)
    span = span.reshape(-1)
    deriv = bounded_int(
        deriv, "deriv", high=MAX_DERIVATIVE_ORDER, limit_name="MAX_DERIVATIVE_ORDER"
    )
    vals = basis_derivatives_kernel(k, p, x, span, deriv, np)[deriv]
    n_ctrl = k.size - p - 1
    rows = np.repeat(np.arange(x.size), p + 1)
    cols = (span[:, None] - p + np.arange(p + 1)).reshape(-1)
    return sparse.csr_array((vals.reshape(-1), (rows, cols)), shape=(x.size, n_ctrl))


def _bernstein_kernel(degree: int, t: Any, xp: Any) -> Any:
    """Bernstein polynomials ``B[i, p](t)`` by the triangular recurrence (P&T A1.3)."""
    b = [xp.ones_like(t)]
    t1 = 1.0 - t
    for j in range(1, degree + 1):
        saved = xp.zeros_like(t)
        new = []
        for k in range(j):
            temp = b[k]
            new.append(saved + t1 * temp)
            saved = t * temp
        new.append(saved)
        b = new
    return xp.stack(b, axis=-1)


def bernstein(degree: int, t: ArrayLike) -> NDArray[np.float64]:
    """Bernstein polynomials of degree ``p`` on [0, 1] (Piegl & Tiller A1.3).

    Returns
    -------
    ndarray, shape (m, degree + 1)
        ``B[i, j] = binom(p, j) t_i^j (1 - t_i)^(p - j)``.

    Parameters
    ----------
    degree : int
    t : array_like, shape (m,)
        Parameters in ``[0, 1]``.

    >>> bernstein(2, [0.5]).tolist()
    [[0.25, 0.5, 0.25]]
    """
    p = validate_degree(degree)
    if p > MAX_RESULT_DEGREE:
        raise DegreeError(
            f"degree must be <= {MAX_RESULT_DEGREE} (MAX_RESULT_DEGREE, docs/limits.md): got {p}"
        )
    x = check_parameters(t, (0.0, 1.0), name="t")
    return _bernstein_kernel(p, x, np)


def _binomials(n: int) -> list[list[int]]:
    return [[comb(i, j) for j in range(n + 1)] for i in range(n + 1)]
