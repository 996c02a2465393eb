"""Linear least squares on the fixed rational basis (eq. 36-37)."""

from __future__ import annotations

import numpy as np
import pytest
from fit_helpers import dense_fixed_lstsq, rational_basis
from hypothesis import given, settings
from hypothesis import strategies as st

from gnurbs import ParameterError
from gnurbs.domains import quarter_circle
from gnurbs.fit import fit_linear, lstsq_fixed, rational_design_matrix


@settings(derandomize=True, deadline=None, max_examples=25)
@given(
    degree=st.integers(2, 5),
    spans=st.integers(1, 6),
    seed=st.integers(0, 10_000),
    fix_ends=st.booleans(),
)
def test_height_in_the_spline_space_is_reproduced(
    degree: int, spans: int, seed: int, fix_ends: bool
) -> None:
    rng = np.random.default_rng(seed)
    base = quarter_circle(1.3, degree=degree, n_spans=spans)
    zc = rng.normal(size=base.n_ctrl)
    u = np.linspace(0, 1, 4 * base.n_ctrl)
    # the samples come from the naive rational basis, not from gnurbs
    z = rational_basis(base.knots, degree, np.asarray(base.weights), u) @ zc
    res = fit_linear(base, u, z, fix_ends=fix_ends)
    assert np.allclose(res.geometry.control_points[:, 2], zc, atol=1e-10)
    assert np.allclose(res.geometry.control_points[:, :2], base.control_points, atol=0)
    assert res.report.converged and res.error_kind == "samples"
    assert np.max(np.abs(res.residual)) < 1e-10


def test_matches_dense_scipy_lstsq_with_weights_and_fixed_ends() -> None:
    base = quarter_circle(1.0, degree=3, n_spans=4)
    u = np.linspace(0, 1, 60)
    z = np.cos(4 * u) + u**2
    c = np.linspace(0.5, 2.0, u.size)
    res = fit_linear(base, u, z, sample_weights=c)
    r = rational_basis(base.knots, 3, np.asarray(base.weights), u)
    s = np.sqrt(c)[:, None]
    ref = dense_fixed_lstsq(s * r, np.sqrt(c) * z, {0: z[0], base.n_ctrl - 1: z[-1]})
    assert np.allclose(res.geometry.control_points[:, 2], ref, atol=1e-12)
    assert res.geometry.control_points[0, 2] == z[0]
    assert res.geometry.control_points[-1, 2] == z[-1]


def test_sparse_and_dense_solvers_agree() -> None:
    base = quarter_circle(1.0, degree=2, n_spans=10)
    u = np.linspace(0, 1, 500)
    z = np.sin(5 * u)
    a = rational_design_matrix(base, u)
    fixed = {0: 0.0}
    xd = lstsq_fixed(a, z, fixed, solver="dense")
    xs = lstsq_fixed(a, z, fixed, solver="sparse")
    assert np.allclose(xd, xs, atol=1e-10)
    assert np.allclose(a.toarray(), rational_basis(base.knots, 2, base.weights, u), atol=1e-14)


def test_fix_ends_needs_end_samples_or_exact() -> None:
    base = quarter_circle(1.0)
    u = np.linspace(0.1, 0.9, 10)
    with pytest.raises(ParameterError, match="fix_ends"):
        fit_linear(base, u, u)
    res = fit_linear(base, u, u, exact=lambda t: np.asarray(t))
    assert res.geometry.control_points[-1, 2] == 1.0 and res.error_kind == "eq52"
