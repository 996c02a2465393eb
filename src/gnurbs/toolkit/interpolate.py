"""Global interpolation of points by B-spline curves and surfaces (Piegl & Tiller Sec. 9.2).

* :func:`interpolate`: a curve of any degree through ``m`` points (A9.1), with
  optional first derivatives at both ends (Sec. 9.2.2) or closed with
  periodic ``C^(degree-1)`` continuity across the seam.
* :func:`interpolate_surface`: a tensor-product surface through a grid (A9.4):
  curve interpolation along ``u`` for every column, then along ``v``.

The collocation system ``N(t) P = Q`` is banded (``degree + 1`` non-zeros per
row) and is solved by a sparse LU factorization; a singular system (the
parameters and knots break the Schoenberg-Whitney condition) raises
:class:`gnurbs.ParameterError`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import DegreeError, KnotVectorError, ParameterError, ShapeError
from .._guards import int_pair, real_array
from ..core.basis import design_matrix
from ..core.curve import Curve
from ..core.knots import validate_degree, validate_knots
from ..core.surface import Surface
from .parameterize import as_points, grid_parameters, interpolation_knots, resolve_parameters

if TYPE_CHECKING:
    from scipy import sparse


__all__ = ["interpolate", "interpolate_surface", "solve_collocation", "periodic_design_matrix"]


def solve_collocation(a: Any, rhs: NDArray[np.float64]) -> NDArray[np.float64]:
    """Solve the square sparse system ``A X = rhs`` (sparse LU); singular: ParameterError.

    Parameters
    ----------
    a : sparse array, shape (n, n)
    rhs : ndarray, shape (n, r)

    Returns
    -------
    ndarray, shape (n, r)
    """
    from scipy import sparse
    from scipy.sparse.linalg import splu

    try:
        lu = splu(sparse.csc_array(a))
        x = lu.solve(np.ascontiguousarray(rhs))
    except RuntimeError as err:  # "Factor is exactly singular"
        raise ParameterError(
            "the collocation matrix is singular: the parameters and knots break the "
            "Schoenberg-Whitney condition (every basis function needs a parameter in its support)"
        ) from err
    if not np.all(np.isfinite(x)):
        raise ParameterError("the collocation system is numerically singular (non-finite solution)")
    return x


def _check_degree(degree: Any, m: int, *, name: str = "degree") -> int:
    p = validate_degree(degree, name=name)
    if p > m - 1:
        raise DegreeError(f"{name} must be at most the number of points - 1 = {m - 1}: got {p}")
    return p


def _given_knots(knots: ArrayLike, p: int, n_ctrl: int) -> NDArray[np.float64]:
    k = validate_knots(knots, p)
    if k.size != n_ctrl + p + 1:
        raise KnotVectorError(
            f"knots must have n_ctrl + degree + 1 = {n_ctrl + p + 1} entries here: got {k.size}"
        )
    return k


def _periodic(q: NDArray[np.float64], p: int, parameters: Any, knots: ArrayLike | None) -> Curve:
    if np.array_equal(q[0], q[-1]):
        q = q[:-1]
    n = q.shape[0]
    if n < p + 1:
        raise DegreeError(
            f"degree must be at most the number of distinct points - 1 = {n - 1} for a "
            f"periodic curve: got {p}"
        )
    t = resolve_parameters(q, parameters, closed=True)
    k = interpolation_knots(t, p, periodic=True) if knots is None else _given_knots(knots, p, n + p)
    ctrl = solve_collocation(periodic_design_matrix(k, p, t[:-1]), q)
    return Curve(p, k, np.concatenate([ctrl, ctrl[:p]]))


def periodic_design_matrix(knots: ArrayLike, degree: int, u: ArrayLike) -> sparse.csr_array:
    """Collocation matrix of a periodic spline on its ``n_unique`` distinct control points.

    The columns of the wrapped control points ``n_unique .. n_ctrl - 1`` (copies of
    the first ``degree``) are added to those they repeat.

    Parameters
    ----------
    knots : array_like
        Periodic knot vector.
    degree : int
    u : array_like, shape (m,)

    Returns
    -------
    scipy.sparse.csr_array, shape (m, n_ctrl - degree)

    >>> a = periodic_design_matrix([-0.5, 0, 0.5, 1, 1.5], 1, [0.25, 0.75])
    >>> a.toarray().tolist()
    [[0.5, 0.5], [0.5, 0.5]]
    """
    from scipy import sparse

    k = np.asarray(knots, dtype=np.float64)
    n_ctrl = k.size - degree - 1
    n = n_ctrl - degree
    fold = sparse.csr_array(
        (np.ones(n_ctrl), (np.arange(n_ctrl), np.arange(n_ctrl) % n)), shape=(n_ctrl, n)
    )
    return sparse.csr_array(design_matrix(k, degree, u) @ fold)


def interpolate(
    points: ArrayLike,
    degree: int = 3,
    *,
    parameters: Any = "chord",
    periodic: bool = False,
    end_derivatives: tuple[ArrayLike, ArrayLike] | None = None,
    knots: ArrayLike | None = None,
) -> Curve:
    """The B-spline curve of ``degree`` through ``points`` (Piegl & Tiller A9.1).

    Parameters
    ----------
    points : array_like, shape (m, dim)
    degree : int
        ``1 <= degree <= m - 1`` (``m`` distinct points when ``periodic``).
    parameters : {"chord", "centripetal", "uniform"} or array_like, shape (m,)
        Parameter of each point (:func:`~gnurbs.toolkit.curve_parameters`), or
        the values themselves (``m + 1`` for a periodic curve, the last closing).
    periodic : bool
        A closed curve, ``C^(degree-1)`` across the seam, stored unclamped with
        the first ``degree`` control points repeated (as
        :func:`gnurbs.periodic_curve`). A last point equal to the first is dropped.
    end_derivatives : (array_like, array_like), optional
        First derivatives ``C'(0)`` and ``C'(1)``, shape ``(dim,)`` each, with
        respect to the curve parameter on ``[0, 1]``; two more control points
        (Sec. 9.2.2, knots by eq. 9.22).
    knots : array_like, optional
        Knot vector to use instead of the averaging rule (eq. 9.8), of length
        ``n_ctrl + degree + 1``.

    Returns
    -------
    Curve
        Non-rational, ``C(t_k) = Q_k`` to rounding, domain ``[0, 1]``.

    Examples
    --------
    >>> q = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0], [5.0, 1.0]])
    >>> c = interpolate(q, 3)
    >>> from gnurbs.toolkit import curve_parameters
    >>> t = curve_parameters(q)
    >>> bool(np.allclose(c.evaluate(t), q, atol=1e-13))
    True
    """
    q = as_points(points)
    if periodic:
        if end_derivatives is not None:
            raise ParameterError("end_derivatives cannot be combined with periodic=True")
        return _periodic(q, validate_degree(degree), parameters, knots)
    m = q.shape[0]
    p = _check_degree(degree, m + (2 if end_derivatives is not None else 0))
    t = resolve_parameters(q, parameters)
    if end_derivatives is None:
        k = interpolation_knots(t, p) if knots is None else _given_knots(knots, p, m)
        return Curve(p, k, solve_collocation(design_matrix(k, p, t), q))
    d = [np.asarray(x, dtype=np.float64).reshape(-1) for x in end_derivatives]
    if len(d) != 2 or any(x.shape != (q.shape[1],) for x in d):
        raise ShapeError(
            f"end_derivatives must be two vectors of shape ({q.shape[1]},): got "
            f"{[x.shape for x in d]}"
        )
    if p < 1:
        raise DegreeError("end_derivatives need degree >= 1: got 0")
    k = (
        interpolation_knots(t, p, end_derivatives=True)
        if knots is None
        else (_given_knots(knots, p, m + 2))
    )
    from scipy import sparse

    a = design_matrix(k, p, t)
    da = design_matrix(k, p, t[[0, -1]], deriv=1)
    rows = sparse.vstack([a[:1], da[:1], a[1:-1], da[1:], a[-1:]])
    rhs = np.concatenate([q[:1], d[0][None], q[1:-1], d[1][None], q[-1:]])
    return Curve(p, k, solve_collocation(rows, rhs))


def interpolate_surface(
    points: ArrayLike,
    degrees: tuple[int, int] = (3, 3),
    *,
    parameters: Any = "chord",
) -> Surface:
    """The B-spline surface through a grid of points (Piegl & Tiller A9.4).

    Parameters are the averaged ones of :func:`~gnurbs.toolkit.grid_parameters`
    (A9.3), knots by averaging (eq. 9.8) in each direction. The control net is
    ``N_v^-1 (N_u^-1 Q)``: one curve interpolation along ``u`` for each column,
    then along ``v`` for each row of the intermediate net.

    Parameters
    ----------
    points : array_like, shape (n_u, n_v, dim)
    degrees : (int, int)
        ``degrees[0] <= n_u - 1``, ``degrees[1] <= n_v - 1``.
    parameters : {"chord", "centripetal", "uniform"} or (array_like, array_like)
        A method for :func:`~gnurbs.toolkit.grid_parameters`, or the
        parameters ``(u, v)`` of shapes ``(n_u,)`` and ``(n_v,)``.

    Returns
    -------
    Surface
        Non-rational, ``S(u_k, v_l) = Q_kl`` to rounding.

    Examples
    --------
    >>> u, v = np.linspace(0, 1, 5), np.linspace(0, 1, 4)
    >>> g = np.stack(np.meshgrid(u, v, indexing="ij"), axis=-1)
    >>> g = np.concatenate([g, np.sin(g[..., :1] + 2 * g[..., 1:])], axis=-1)
    >>> s = interpolate_surface(g, (3, 2))
    >>> from gnurbs.toolkit import grid_parameters
    >>> tu, tv = grid_parameters(g)
    >>> bool(np.allclose(s.evaluate_grid(tu, tv), g, atol=1e-13))
    True
    """
    q = real_array(points, "points", finite=False)
    if q.ndim != 3:
        raise ShapeError(f"points must have shape (n_u, n_v, dim): got {q.shape}")
    n_u, n_v, dim = q.shape
    if isinstance(parameters, str):
        tu, tv = grid_parameters(q, parameters)  # type: ignore[arg-type]
    else:
        tu = resolve_parameters(q[:, 0], parameters[0])
        tv = resolve_parameters(q[0], parameters[1])
    degs = int_pair(degrees, "degrees", error=DegreeError)
    p = _check_degree(degs[0], n_u, name="degrees[0]")
    r = _check_degree(degs[1], n_v, name="degrees[1]")
    ku, kv = interpolation_knots(tu, p), interpolation_knots(tv, r)
    mid = solve_collocation(design_matrix(ku, p, tu), q.reshape(n_u, -1)).reshape(n_u, n_v, dim)
    rows = np.swapaxes(mid, 0, 1).reshape(n_v, -1)
    net = solve_collocation(design_matrix(kv, r, tv), rows).reshape(n_v, n_u, dim)
    return Surface((p, r), (ku, kv), np.swapaxes(net, 0, 1))
