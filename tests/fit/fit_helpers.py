"""Independent references for the fit tests: naive bases, dense solves, quad errors."""

from __future__ import annotations

import math

import numpy as np
from scipy import integrate

from reference import basis_matrix


def arc_points(t: np.ndarray, r: float = 1.0) -> np.ndarray:
    """Quadratic rational quarter arc: ((1-t)^2 P0 + 2t(1-t) w P1 + t^2 P2) / denominator."""
    t = np.asarray(t, dtype=np.float64)
    w = math.sqrt(0.5)
    b0, b1, b2 = (1 - t) ** 2, 2 * t * (1 - t) * w, t**2
    den = b0 + b1 + b2
    return r * np.stack([(b0 + b1) / den, (b1 + b2) / den], axis=-1)


def arc_angle(t: np.ndarray) -> np.ndarray:
    p = arc_points(np.atleast_1d(t))
    return np.arctan2(p[:, 1], p[:, 0])


def arc_speed(t: float, r: float = 1.0, h: float = 1e-6) -> float:
    """|C'(t)| by the chain rule of the angle: r dphi/dt (central difference of phi)."""
    lo, hi = max(t - h, 0.0), min(t + h, 1.0)
    return float(r * (arc_angle(np.array([hi]))[0] - arc_angle(np.array([lo]))[0]) / (hi - lo))


def rational_basis(knots, degree: int, weights: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Dense R_i(u) from the naive Cox-de Boor recursion."""
    n = basis_matrix(list(knots), degree, list(u)) * np.asarray(weights)[None, :]
    return n / n.sum(axis=1, keepdims=True)


def dense_fixed_lstsq(a: np.ndarray, b: np.ndarray, fixed: dict[int, float]) -> np.ndarray:
    """scipy.linalg.lstsq with fixed unknowns moved to the right-hand side."""
    from scipy.linalg import lstsq

    n = a.shape[1]
    x = np.zeros(n)
    for i, v in fixed.items():
        x[i] = v
    free = [i for i in range(n) if i not in fixed]
    sol = lstsq(a[:, free], b - a @ x)[0]
    x[free] = sol
    return x


def quad_error(zhat, z, speed, *, points=None) -> tuple[float, float]:
    """Eq. 52 and its root variant by adaptive quadrature (scipy.integrate.quad)."""
    opts = {"limit": 200, "epsabs": 1e-15, "epsrel": 1e-12}
    num = integrate.quad(lambda t: (zhat(t) - z(t)) ** 2 * speed(t), 0, 1, points=points, **opts)
    den = integrate.quad(lambda t: z(t) * speed(t), 0, 1, points=points, **opts)
    den2 = integrate.quad(lambda t: z(t) ** 2 * speed(t), 0, 1, points=points, **opts)
    return math.sqrt(num[0]) / den[0], math.sqrt(num[0] / den2[0])
