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
    # well-conditioned: both routes agree to rounding (the sparse one never forms M)
    base = quarter_circle(1.0, degree=3, n_spans=3)
    u = np.linspace(0, 1, 40)
    n = basis_matrix(list(base.knots), 3, list(u))
    wz = np.linspace(1, 2, base.n_ctrl)
    z = _rational_height(n, np.sin(np.arange(base.n_ctrl)), wz) + 1e-3 * np.cos(7 * u)
    from scipy import sparse

    wd, info_d = ma_weights(sparse.csr_array(n), z, {0: z[0]}, dense=True)
    ws, info_s = ma_weights(sparse.csr_array(n), z, {0: z[0]}, dense=False)
    assert info_d["strategy"] == info_s["strategy"] == "eigenvector"
    assert info_s["route"].startswith("sparse")
    assert np.allclose(wd, ws, rtol=1e-10, atol=0)
    # the two smallest eigenvalues against numpy's dense eigh of the explicit Schur complement
    a_z = n[:, 1:]
    a_w = -z[:, None] * n
    a_w[:, 0] += z[0] * n[:, 0]
    m = a_w.T @ a_w - a_w.T @ a_z @ np.linalg.solve(a_z.T @ a_z, a_z.T @ a_w)
    lam = np.linalg.eigvalsh(m)[:2]
    assert np.allclose(info_s["eigenvalues"], lam, rtol=1e-6)


def test_ma_weights_sparse_bounded_qp_matches_dense_nnls() -> None:
    # a noisy surface height with two prescribed values: mixed signs, the bounded QP
    from gnurbs import Surface
    from gnurbs.fit.surfaces import surface_design_matrix
    from gnurbs.knots import clamped_uniform

    grid = np.stack(np.meshgrid(np.linspace(0, 1, 6), np.linspace(0, 2, 5), indexing="ij"), -1)
    base = Surface((2, 2), (clamped_uniform(6, 2), clamped_uniform(5, 2)), grid)
    rng = np.random.default_rng(3)
    wz = np.exp(rng.uniform(-0.7, 0.7, base.n_ctrl)).reshape(-1)
    zc = rng.normal(size=base.n_ctrl).reshape(-1)
    u, v = rng.uniform(0, 1, 400), rng.uniform(0, 1, 400)
    n = surface_design_matrix(base, u, v, rational=False)
    z = _rational_height(n.toarray(), zc, wz)
    fixed = {0: 1.0, 7: 0.3}
    wd, info_d = ma_weights(n, z, fixed, dense=True)
    ws, info_s = ma_weights(n, z, fixed, dense=False)
    assert info_d["strategy"] == info_s["strategy"] == "qp"
    assert info_s["qp_success"]
    assert np.allclose(wd, ws, rtol=1e-8, atol=0)
    # and without constraints the exact weights come back on the sparse route
    ws, info_s = ma_weights(n, z, dense=False)
    assert info_s["strategy"] == "eigenvector"
    assert np.allclose(ws / ws.sum(), wz / wz.sum(), rtol=1e-9)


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
        # unknowns: z^w_1..4 (z_0 = 2 fixed: z^w_0 = 2 w_0), then all weights w_0..w_4
        w = x[4:]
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


def test_polish_converges_when_the_infimum_is_at_a_vanishing_weight_ratio() -> None:
    # a Table 2 setting (eq. 54 with phi = pi t / 2, alpha = 400, degree 4, 16 spans, 100
    # samples): eq. 36 decreases as a weight ratio tends to 0, so the polish must stop on the
    # ratio bound, converged (a KKT point).
    phi = lambda t: np.arctan2(np.sin(np.pi * t / 2), np.cos(np.pi * t / 2))  # noqa: E731
    base = quarter_circle(1.0, degree=4, n_spans=16)
    u = np.linspace(0, 1, 100)
    f = phi(u)
    z = f * (1 + np.exp(-400 * (f - 0.5) ** 2) + np.exp(-400 * (f - 0.8) ** 2))
    res = fit_ma(base, u, z, polish=True, max_nfev=400)
    assert res.report.converged
    w = res.height_weights
    assert w.min() / w.max() >= 1e-6 * (1 - 1e-9)
    # independent first-order check with JAX: the gradient of eq. 36 in (z^w, w / max w)
    # vanishes on the free unknowns; at the bound it points into the feasible box
    nj = jnp.asarray(basis_matrix(list(base.knots), 4, list(u)))
    zc = res.geometry.control_points[:, 2]
    ws = w / w.max()
    x = jnp.asarray(np.concatenate([(zc * ws)[1:-1], ws]))
    z0, z1 = z[0], z[-1]

    def cost(x):
        wt = x[base.n_ctrl - 2 :]
        zw = jnp.concatenate([z0 * wt[:1], x[: base.n_ctrl - 2], z1 * wt[-1:]])
        return 0.5 * jnp.sum(((nj @ zw) / (nj @ wt) - z) ** 2)

    g = np.asarray(jax.grad(cost)(x))
    gw = g[base.n_ctrl - 2 :]
    at_low, at_high = ws <= 1e-6 * (1 + 1e-6), ws >= 1 - 1e-12
    inner = ~(at_low | at_high)
    scale = np.abs(np.asarray(jax.grad(cost)(x * 0.9 + 0.1 * np.abs(x)))).max()
    assert np.abs(g[: base.n_ctrl - 2]).max() <= 1e-6 * scale
    assert np.abs(gw[inner] * ws[inner]).max() <= 1e-6 * scale
    assert np.all(gw[at_low] >= -1e-6 * scale) and np.all(gw[at_high] <= 1e-6 * scale)
    assert at_low.any()  # the infimum is on the ratio bound


def test_sparse_route_polish_matches_dense_route(monkeypatch: pytest.MonkeyPatch) -> None:
    # the sparse route (sparse Schur eigenvector, LM on sparse normal equations) against the
    # dense one (QR + SVD, least_squares trf) on the same small problem
    base = quarter_circle(1.0, degree=2, n_spans=8)
    u = np.linspace(0, 1, 100)
    z = u * (1 + np.exp(-100 * (u - 0.4) ** 2))
    dense = fit_ma(base, u, z, polish=True)
    monkeypatch.setattr("gnurbs.fit.ma.DENSE_LIMIT", 0)
    sparse_ = fit_ma(base, u, z, polish=True)
    assert sparse_.extra["route"].startswith("sparse")
    assert dense.report.converged and sparse_.report.converged
    assert sparse_.report.cost == pytest.approx(dense.report.cost, rel=1e-8)
    wd, ws = dense.height_weights, sparse_.height_weights
    assert np.allclose(ws / ws.max(), wd / wd.max(), rtol=1e-4, atol=1e-6)
