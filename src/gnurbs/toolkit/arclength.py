"""Arc length: parameter at a length, equally spaced points, arc-length reparameterization.

The arc length ``L(u) = int_a^u |C'(t)| dt`` is tabulated once per knot span
(each span cut into ``n_sub`` pieces, Gauss-Legendre with ``n_gauss`` nodes on
each); :func:`parameter_at_length` then solves ``L(u) = s`` for many ``s`` at
once by Newton's method (``L'(u) = |C'(u)|``) safeguarded by bisection inside
the table interval that brackets ``s``, with the length from the interval's
left end evaluated by the same quadrature.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._errors import ParameterError
from .._guards import (
    MAX_GRID_POINTS,
    MAX_ITERATIONS,
    MAX_QUADRATURE_POINTS,
    MAX_SUBDIVISIONS,
    bounded_int,
    expect_type,
    finite_scalar,
    plain,
    real_array,
)
from ..core.curve import Curve

__all__ = ["parameter_at_length", "equally_spaced", "arc_length_parameterization", "length_table"]


def length_table(
    curve: Curve, *, n_sub: int = 4, n_gauss: int = 16
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Breakpoints ``u_j`` and cumulative lengths ``L(u_j)`` (Gauss-Legendre per piece).

    Parameters
    ----------
    curve : Curve
    n_sub : int
        Pieces per knot span.
    n_gauss : int
        Gauss-Legendre points per piece.

    Returns
    -------
    u : ndarray, shape (n,)
    length : ndarray, shape (n,)
        ``length[0] = 0``, ``length[-1]`` the total length.

    >>> import gnurbs
    >>> u, s = length_table(gnurbs.line([0, 0], [3, 4]))
    >>> float(s[-1])
    5.0
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    n_sub = bounded_int(n_sub, "n_sub", low=1, high=MAX_SUBDIVISIONS, limit_name="MAX_SUBDIVISIONS")
    n_gauss = bounded_int(
        n_gauss, "n_gauss", low=1, high=MAX_QUADRATURE_POINTS, limit_name="MAX_QUADRATURE_POINTS"
    )
    a, b = curve.domain
    brk = np.unique(np.asarray(curve.knots, dtype=np.float64))
    brk = brk[(brk >= a) & (brk <= b)]
    f = np.linspace(0.0, 1.0, n_sub + 1)[:-1]
    u = np.concatenate([(brk[:-1, None] + np.diff(brk)[:, None] * f).reshape(-1), [b]])
    pieces = _lengths(curve, u[:-1], u[1:], n_gauss)
    return u, np.concatenate([[0.0], np.cumsum(pieces)])


def _lengths(curve: Curve, lo: Any, hi: Any, n_gauss: int) -> NDArray[np.float64]:
    x, w = np.polynomial.legendre.leggauss(n_gauss)
    half = 0.5 * (hi - lo)
    t = (0.5 * (hi + lo))[:, None] + half[:, None] * x[None, :]
    speed = np.linalg.norm(curve.derivatives(t.reshape(-1), 1)[1], axis=-1).reshape(t.shape)
    return np.sum(half[:, None] * w[None, :] * speed, axis=1)


def parameter_at_length(
    curve: Curve, s: ArrayLike, *, n_sub: int = 4, n_gauss: int = 16, max_iter: int = 50
) -> NDArray[np.float64]:
    """Parameters ``u`` with ``L(u) = s``, the arc length from the domain start (vectorized).

    Parameters
    ----------
    curve : Curve
    s : array_like, shape (m,) or scalar
        Lengths in ``[0, L]`` (``L`` the length of the domain). On a periodic
        curve any real ``s``: ``s = k L + r`` with ``0 <= r < L`` and integer
        ``k`` gives ``u(r) + k T`` (``T`` the period), the parameter reached
        after ``k`` more (or, for ``k < 0``, fewer) turns; negative lengths run
        backwards from the domain start. The result may then lie outside the
        domain; the periodic curve evaluates there.
    n_sub, n_gauss : int
        Pieces per knot span and Gauss nodes per piece of the length table.
    max_iter : int

    Returns
    -------
    ndarray, same shape as ``s``

    Examples
    --------
    >>> import gnurbs
    >>> c = gnurbs.circle([0, 0], 1.0)
    >>> u = parameter_at_length(c, np.pi / 2)
    >>> (np.round(c.evaluate(u), 12) + 0.0).tolist()
    [0.0, 1.0]
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    max_iter = bounded_int(max_iter, "max_iter", high=MAX_ITERATIONS, limit_name="MAX_ITERATIONS")
    sv = real_array(s, "s", finite=False)
    flat = sv.reshape(-1)
    tu, tl = length_table(curve, n_sub=n_sub, n_gauss=n_gauss)
    total = float(tl[-1])
    turns = np.zeros_like(flat)
    if curve.is_periodic and np.all(np.isfinite(flat)) and total > 0:
        turns = np.floor(flat / total)
        flat = np.clip(flat - turns * total, 0.0, total)
    bad = ~np.isfinite(flat) | (flat < 0) | (flat > total * (1 + 1e-12))
    if np.any(bad):
        raise ParameterError(
            f"s must lie in [0, L] = [0, {total}]: got {float(flat[np.flatnonzero(bad)[0]])}"
        )
    j = np.clip(np.searchsorted(tl, flat, side="right") - 1, 0, tu.size - 2)
    lo, hi = tu[j].copy(), tu[j + 1].copy()
    target = flat - tl[j]
    u = lo + (hi - lo) * np.clip(target / np.maximum(tl[j + 1] - tl[j], 1e-300), 0, 1)
    for _ in range(max_iter):
        g = _lengths(curve, tu[j], u, n_gauss) - target
        lo, hi = np.where(g < 0, u, lo), np.where(g > 0, u, hi)
        speed = np.linalg.norm(curve.derivatives(u, 1)[1], axis=-1)
        with np.errstate(divide="ignore", invalid="ignore"):
            nxt = u - g / speed
        inside = np.isfinite(nxt) & (nxt > lo) & (nxt < hi)
        nxt = np.where(inside, nxt, 0.5 * (lo + hi))
        if np.all(np.abs(nxt - u) <= 4e-16 * np.maximum(np.abs(u), 1.0)):
            u = nxt
            break
        u = nxt
    d0, d1 = curve.domain
    return (u + turns * (d1 - d0)).reshape(sv.shape)


def equally_spaced(curve: Curve, n: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``n >= 2`` points equally spaced along the curve, both ends included.

    Parameters
    ----------
    curve : Curve
    n : int
        Number of points, ``2 <= n <= MAX_GRID_POINTS``.

    Returns
    -------
    u : ndarray, shape (n,)
    points : ndarray, shape (n, dim)

    >>> import gnurbs
    >>> u, x = equally_spaced(gnurbs.polyline([[0, 0], [1, 0], [1, 3]]), 5)
    >>> (np.round(x, 12) + 0.0).tolist()
    [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [1.0, 2.0], [1.0, 3.0]]
    """
    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    n = bounded_int(n, "n", low=2, high=MAX_GRID_POINTS, limit_name="MAX_GRID_POINTS")
    total = length_table(curve)[1][-1]
    u = parameter_at_length(curve, np.linspace(0.0, total, int(n)))
    return u, np.asarray(curve.evaluate(u))


def arc_length_parameterization(
    curve: Curve, *, tolerance: float, degree: int = 3, n_samples: int | None = None
) -> Curve:
    """A B-spline ``D(s)``, ``s`` in ``[0, L]``, with ``|D(s) - C(u(s))| <= tolerance``.

    ``u(s)`` is the exact arc-length parameter (:func:`parameter_at_length`);
    ``D`` is a least-squares fit (to half the tolerance) of ``C(u(s_k))`` at the
    parameters ``s_k`` themselves (no parameter correction: the parameter is
    what is approximated), checked at 8 times as many points; the samples are
    doubled until the check passes.

    Parameters
    ----------
    curve : Curve
    tolerance : float
    degree : int
    n_samples : int, optional
        Samples of ``s`` (default ``32`` per knot span of ``curve``, at least 101); at most
        ``MAX_GRID_POINTS / 8``, which also caps the doubling.

    Returns
    -------
    Curve
        Domain ``[0, L]``; ``|D'(s)| = 1`` up to the fit's accuracy.

    Raises
    ------
    ParameterError
        When the fit misses ``tolerance`` after 7 doublings of the samples (or at the cap),
        instead of returning a curve that does not meet it.

    Examples
    --------
    >>> import gnurbs
    >>> c = gnurbs.circle([0, 0], 1.0)
    >>> d = arc_length_parameterization(c, tolerance=1e-6)
    >>> d.domain[1] == 2 * np.pi or abs(d.domain[1] - 2 * np.pi) < 1e-12
    True
    >>> bool(np.allclose(np.linalg.norm(d.evaluate([0.5, 2.0]), axis=1), 1, atol=1e-6))
    True
    """
    from .approximate import fit_curve

    expect_type(curve, "curve", Curve, "a gnurbs.Curve")
    tolerance = finite_scalar(tolerance, "tolerance", low=0.0, low_open=True)
    top = MAX_GRID_POINTS // 8  # the check evaluates 8 points per sample
    if n_samples is not None:
        n_samples = bounded_int(
            n_samples, "n_samples", low=2, high=top, limit_name="MAX_GRID_POINTS / 8"
        )
    total = float(length_table(curve)[1][-1])
    spans = np.unique(np.asarray(curve.knots)).size
    m = int(n_samples or max(101, 32 * spans))
    for _ in range(8):  # densify the samples until the check between them passes
        s = np.linspace(0.0, total, m)
        x = curve.evaluate(parameter_at_length(curve, s))
        res = fit_curve(
            x,
            degree,
            tolerance=0.5 * float(tolerance),
            parameters=s / total,
            correction_iterations=0,
        )
        fit = res.geometry
        check = np.linspace(0.0, total, 8 * m)
        err = np.linalg.norm(
            fit.evaluate(check / total) - curve.evaluate(parameter_at_length(curve, check)), axis=1
        ).max()
        if err <= tolerance:
            break
        if m >= top:
            break
        m = min(2 * m, top)
    if err > tolerance:
        raise ParameterError(
            f"tolerance {plain(tolerance)} not reached by the arc-length parameterization with "
            f"{m} samples (largest deviation {plain(err)}): ask for a larger tolerance"
        )
    k = np.asarray(fit.knots) * total
    return Curve(fit.degree, k, fit.control_points)
