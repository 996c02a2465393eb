"""Rational (GNURBS) tolerance fits: conic arcs need fewer control points than B-splines.

Every reported error is checked by an independent distance (dense samples of
the fitted curve, refined by scipy's bounded scalar minimizer).
"""

from __future__ import annotations

import numpy as np
import pytest

from gnurbs.toolkit import fit_curve
from reference import curve_distance


def _arc() -> np.ndarray:
    t = np.linspace(0, np.pi / 2, 120)
    return np.c_[np.cos(t), np.sin(t)]


def _ellipse() -> np.ndarray:
    t = np.linspace(0.2, 2.2, 100)
    return np.c_[2 * np.cos(t), np.sin(t)]


@pytest.mark.parametrize(
    ("name", "degree", "tol"),
    [("arc", 2, 1e-5), ("arc", 3, 1e-7), ("ellipse", 2, 1e-5), ("ellipse", 3, 1e-6)],
)
def test_gnurbs_fit_uses_fewer_control_points(name: str, degree: int, tol: float) -> None:
    q = _arc() if name == "arc" else _ellipse()
    plain = fit_curve(q, degree, tolerance=tol)
    rational = fit_curve(q, degree, tolerance=tol, kind="gnurbs")
    g = rational.geometry
    assert g.n_weight_columns == q.shape[1]  # one weight vector per coordinate
    assert np.all(np.asarray(g.weights) > 0)
    assert g.n_ctrl < plain.geometry.n_ctrl
    for res in (plain, rational):
        d = curve_distance(res.geometry, q)
        assert d.max() <= tol * (1 + 1e-9)
        # the reported error is the true point-to-curve distance, not a residual bound
        assert res.max_error == pytest.approx(d.max(), rel=1e-7)
    # between the samples the rational fit stays on the conic too (no poles, no loops)
    x = g.evaluate(np.linspace(*g.domain, 4001))
    axes = (1.0, 1.0) if name == "arc" else (2.0, 1.0)
    assert np.abs(np.hypot(x[:, 0] / axes[0], x[:, 1] / axes[1]) - 1).max() <= 2 * tol


def test_gnurbs_fit_of_a_conic_is_on_the_conic() -> None:
    """The cubic GNURBS fit of quarter-circle samples stays on the circle between them."""
    res = fit_curve(_arc(), 3, tolerance=1e-6, kind="gnurbs")
    x = res.geometry.evaluate(np.linspace(0, 1, 5001))
    assert np.abs(np.linalg.norm(x, axis=1) - 1).max() <= 2e-6
    assert res.geometry.n_ctrl <= 5


def test_kind_is_checked() -> None:
    from gnurbs import ParameterError

    with pytest.raises(ParameterError, match="kind"):
        fit_curve(_arc(), 3, tolerance=1e-3, kind="nurbz")  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="periodic"):
        fit_curve(_arc(), 3, tolerance=1e-3, kind="gnurbs", periodic=True)
