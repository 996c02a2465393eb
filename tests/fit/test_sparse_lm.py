"""Bounded Levenberg-Marquardt on sparse normal equations (gnurbs.fit.sparse_lm)."""

from __future__ import annotations

import numpy as np
from scipy import sparse
from scipy.optimize import least_squares, lsq_linear

from gnurbs.fit.sparse_lm import bounded_sparse_lm


def test_bounded_linear_least_squares_matches_bvls() -> None:
    rng = np.random.default_rng(0)
    a = sparse.random_array((200, 30), density=0.2, random_state=rng) + sparse.eye_array(200, 30)
    a = sparse.csr_array(a)
    b = rng.normal(size=200)
    lo, hi = np.full(30, -0.2), np.full(30, 0.3)
    lo[:5] = -np.inf
    res = bounded_sparse_lm(
        lambda x: a @ x - b, lambda x: a, np.zeros(30), lo, hi, max_nfev=200, ftol=1e-15
    )
    ref = lsq_linear(a.toarray(), b, bounds=(lo, hi), method="bvls", tol=1e-14)
    assert res.status > 0
    assert np.allclose(res.x, ref.x, atol=1e-8)
    assert np.array_equal(res.active_mask != 0, ref.active_mask != 0)


def test_bounded_nonlinear_problem_matches_trust_region_reflective() -> None:
    # a bounded rational fit, z ~ (c0 + c1 t) / (1 + w t), w in [0, 0.5] (bound active)
    t = np.linspace(0, 1, 50)
    z = np.exp(2 * t)

    def fun(x: np.ndarray) -> np.ndarray:
        return (x[0] + x[1] * t) / (1 + x[2] * t) - z

    def jac(x: np.ndarray) -> sparse.csr_array:
        d = 1 + x[2] * t
        num = x[0] + x[1] * t
        return sparse.csr_array(np.column_stack([1 / d, t / d, -num * t / d**2]))

    lo, hi = np.array([-np.inf, -np.inf, 0.0]), np.array([np.inf, np.inf, 0.5])
    x0 = np.array([1.0, 1.0, 0.2])
    res = bounded_sparse_lm(fun, jac, x0, lo, hi, max_nfev=200, ftol=1e-15, xtol=1e-15)
    ref = least_squares(
        fun, x0, jac=lambda x: jac(x).toarray(), bounds=(lo, hi), xtol=1e-15, ftol=1e-15
    )
    assert res.status > 0
    assert np.allclose(res.x, ref.x, atol=1e-8)
    assert res.cost <= ref.cost * (1 + 1e-10)
