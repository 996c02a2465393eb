"""Ma's two-step method for the 1st GNURBS (eq. 38-49), positivity and polish."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gnurbs import WeightError
from gnurbs.domains import lift, quarter_circle
from gnurbs.fit import fit_ma, ma_weights
from gnurbs.fit.ma import rational_polish
from reference import basis_matrix


def _rational_height(n: np.ndarray, z: np.ndarray, w: np.ndarray) -> np.ndarray:
    return (n @ (z * w)) / (n @ w)


@settings(derandomize=True, deadline=None, max_examples=20)
@given(degree=st.integers(2, 4), spans=st.integers(1, 4), seed=st.integers(0, 10_000))
def test_recovers_weights_of_a_rational_height(degree: int, spans: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    base = quarter_circle(1.0, degree=degree, n_spans=spans)
    n_ctrl = base.n_ctrl
    wz = np.exp(rng.uniform(-1, 1, n_ctrl))
    zc = rng.normal(size=n_ctrl)
    u = np.linspace(0, 1, 5 * n_ctrl)
    n = basis_matrix(list(base.knots), degree, list(u))  # naive Cox-de Boor
    z = _rational_height(n, zc, wz)
    res = fit_ma(base, u, z)
    w = res.height_weights
    assert np.allclose(w / w.sum(), wz / wz.sum(), rtol=1e-7)
    assert np.allclose(res.geometry.control_points[:, 2], zc, atol=1e-7)
    assert np.allclose(res.geometry.weights[:, 0], base.weights, atol=0)  # base untouched
    assert res.extra["ma_strategy"] == "eigenvector"


def test_mixed_signs_use_the_bounded_qp() -> None:
    # a sharp, non-rational-like height: the smallest eigenvector has mixed signs
    base = quarter_circle(1.0, degree=2, n_spans=16)
    u = np.linspace(0, 1, 100)
    z = u * (1 + np.exp(-400 * (u - 0.3) ** 2) + np.exp(-400 * (u - 0.5) ** 2))
    with pytest.raises(WeightError, match="mixed signs"):
        fit_ma(base, u, z, positivity="raise")
    res = fit_ma(base, u, z)
    assert res.extra["ma_strategy"] == "qp"
    w = res.height_weights
    assert np.all(w > 0) and w.mean() == pytest.approx(1.0)
    # independent check of the QP: SLSQP on min w^T M w, w >= 1e-6, sum w = n
    from scipy.optimize import minimize

    n = basis_matrix(list(base.knots), 2, list(u))
    nn = base.n_ctrl
    a_z = n[:, 1:-1]
    a_w = -z[:, None] * n
    a_w[:, 0] += z[0] * n[:, 0]
    a_w[:, -1] += z[-1] * n[:, -1]
    proj = a_w - a_z @ np.linalg.lstsq(a_z, a_w, rcond=None)[0]
    m = proj.T @ proj
    m /= np.trace(m)
    ref = minimize(
        lambda x: x @ m @ x,
        np.ones(nn),
        jac=lambda x: 2 * m @ x,
        method="SLSQP",
        bounds=[(1e-6, None)] * nn,
        constraints=[{"type": "eq", "fun": lambda x: x.sum() - nn}],
        options={"ftol": 1e-15, "maxiter": 1000},
    )
    assert w @ m @ w <= ref.fun * (1 + 1e-6) + 1e-14


def test_ma_weights_sparse_route_matches_dense() -> None:
    base = quarter_circle(1.0, degree=3, n_spans=3)
    u = np.linspace(0, 1, 40)
    n = basis_matrix(list(base.knots), 3, list(u))
    wz = np.linspace(1, 2, base.n_ctrl)
    z = _rational_height(n, np.sin(np.arange(base.n_ctrl)), wz)
    from scipy import sparse

    wd, _ = ma_weights(sparse.csr_array(n), z, {0: z[0]}, dense=True)
    ws, _ = ma_weights(sparse.csr_array(n), z, {0: z[0]}, dense=False)
    assert np.allclose(wd, ws, rtol=1e-6)


def test_polish_jacobian_matches_jax() -> None:
    base = quarter_circle(1.0, degree=2, n_spans=3)
    u = np.linspace(0, 1, 30)
    n = basis_matrix(list(base.knots), 2, list(u))
    z = np.sin(3 * u) + 2
    captured = {}
    import scipy.optimize

    real = scipy.optimize.least_squares

    def spy(fun, x0, jac, **kw):
        captured["fun"], captured["jac"], captured["x0"] = fun, jac, x0
        return real(fun, x0, jac=jac, **kw)

    scipy.optimize.least_squares = spy
    try:
        rational_polish(n, z, np.ones(5), np.linspace(1, 2, 5), {0: 2.0}, max_nfev=3)
    finally:
        scipy.optimize.least_squares = real
    x = captured["x0"] + 0.1
    nj = jnp.asarray(n)

    def fun_jax(x):
        # unknowns: z^w_1..4 (z_0 = 2 fixed: z^w_0 = 2 w_0), then w_0..w_3 (w_4, the largest, held)
        w = jnp.concatenate([x[4:], jnp.array([2.0])])
        zw = jnp.concatenate([2.0 * w[:1], x[:4]])
        return (nj @ zw) / (nj @ w) - z

    assert np.allclose(captured["fun"](x), fun_jax(jnp.asarray(x)), atol=1e-14)
    assert np.allclose(captured["jac"](x), jax.jacfwd(fun_jax)(jnp.asarray(x)), atol=1e-12)


def test_polish_lowers_eq36_and_keeps_weights_positive() -> None:
    base = quarter_circle(1.0, degree=2, n_spans=8)
    u = np.linspace(0, 1, 100)
    z = u * (1 + np.exp(-100 * (u - 0.4) ** 2))
    ma = fit_ma(base, u, z)
    pol = fit_ma(base, u, z, polish=True, n_random_starts=1)
    assert pol.report.cost <= ma.report.cost
    assert np.all(pol.height_weights > 0)
    # the reported residual is the GNURBS height minus the data
    zz = np.asarray(
        lift(base, pol.geometry.control_points[:, 2], height_weights=pol.height_weights).evaluate(u)
    )[:, 2]
    assert np.allclose(pol.residual, zz - z, atol=1e-12)
