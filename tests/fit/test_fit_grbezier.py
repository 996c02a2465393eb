"""2nd GNURBS (GR-Bezier / GR-NURBS): eq. 50 operator, q = 0, Jacobian, exact recovery."""

from __future__ import annotations

from math import comb

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from fit_helpers import arc_points

from gnurbs import Curve
from gnurbs.domains import quarter_circle
from gnurbs.fit import elevation_operator, fit_gr, fit_linear
from reference import basis_matrix


@pytest.mark.parametrize("q", [0, 1, 2, 3])
def test_operator_is_eq50_for_bezier(q: int) -> None:
    base = quarter_circle(1.0)
    p, wxy = 2, np.asarray(base.weights)
    deg, _, lam, _ = elevation_operator(base, q)
    ref = np.zeros((p + q + 1, q + 1))
    for i in range(p + q + 1):
        for k in range(q + 1):
            if i - p <= k <= i:
                ref[i, k] = comb(p, i - k) * comb(q, k) / comb(p + q, i) * wxy[i - k]
    assert deg == p + q and np.allclose(lam, ref, atol=1e-15)


def test_q0_equals_the_r_bezier_fit() -> None:
    base = quarter_circle(1.0)
    u = np.linspace(0, 1, 100)
    z = np.arctan2(*arc_points(u)[:, ::-1].T)
    gr = fit_gr(base, u, z, q=0)
    lin = fit_linear(base, u, z)
    assert np.allclose(gr.geometry.control_points, lin.geometry.control_points, atol=1e-10)
    assert gr.report.converged


@pytest.mark.parametrize("q", [1, 2])
def test_recovers_a_gr_representable_height(q: int) -> None:
    base = quarter_circle(1.0)
    f = np.array([1.0, 1.6, 0.7])[: q + 1]
    elevated = base.elevate_degree(
        q, multiplier=Curve(q, [0] * (q + 1) + [1] * (q + 1), f[:, None])
    )
    zc = np.linspace(0.2, 1.5, 3 + q) ** 2
    u = np.linspace(0, 1, 100)
    n = basis_matrix(list(elevated.knots), 2 + q, list(u))
    w = np.asarray(elevated.weights)
    z = (n @ (w * zc)) / (n @ w)
    res = fit_gr(base, u, z, q=q, initial="linear")
    assert res.rms < 1e-10
    # in-plane geometry and parameterization unchanged
    assert np.allclose(np.asarray(res.geometry.evaluate(u))[:, :2], arc_points(u), atol=1e-13)


def test_gr_nurbs_with_internal_knots_keeps_the_arc() -> None:
    base = quarter_circle(1.0, degree=2, n_spans=3)
    u = np.linspace(0, 1, 100)
    z = np.arctan2(*arc_points(u)[:, ::-1].T)
    res = fit_gr(base, u, z, q=2, multiplier_knots=[0, 0, 0, 0.5, 1, 1, 1])
    lin = fit_linear(base.elevate_degree(2), u, z)
    assert res.report.cost <= lin.report.cost * (1 + 1e-9)
    assert np.allclose(np.asarray(res.geometry.evaluate(u))[:, :2], arc_points(u), atol=1e-13)
    assert np.all(res.height_weights > 0)


def test_jacobian_matches_jax() -> None:
    base = quarter_circle(1.0)
    u = np.linspace(0, 1, 25)
    z = np.exp(u)
    q = 2
    captured = {}
    import scipy.optimize

    real = scipy.optimize.least_squares

    def spy(fun, x0, jac, **kw):
        captured["fun"], captured["jac"], captured["x0"] = fun, jac, x0
        return real(fun, x0, jac=jac, **kw)

    scipy.optimize.least_squares = spy
    try:
        fit_gr(base, u, z, q=q, max_nfev=2)
    finally:
        scipy.optimize.least_squares = real
    _, kh, lam, _ = elevation_operator(base, q)
    nj = jnp.asarray(basis_matrix(list(kh), 2 + q, list(u)))
    lj = jnp.asarray(lam)
    z0, z4 = float(z[0]), float(z[-1])

    def fun_jax(x):
        # unknowns: Z_1..Z_3 (Z_0, Z_4 fixed), theta_0, theta_2 (theta_1 = 0 gauge)
        zz = jnp.concatenate([jnp.array([z0]), x[:3], jnp.array([z4])])
        f = jnp.exp(jnp.array([x[3], 0.0, x[4]]))
        w = lj @ f
        return (nj @ (w * zz)) / (nj @ w) - z

    x = np.asarray(captured["x0"]) + np.array([0.3, -0.2, 0.5, 0.2, -0.4])
    assert np.allclose(captured["fun"](x), fun_jax(jnp.asarray(x)), atol=1e-13)
    assert np.allclose(captured["jac"](x), jax.jacfwd(fun_jax)(jnp.asarray(x)), atol=1e-12)
