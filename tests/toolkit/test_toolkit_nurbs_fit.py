"""Classic NURBS fits (one weight per control point) by Ma & Kruth's shared-weight method.

Independent references: the exact NURBS arcs of :func:`gnurbs.arc` (closed-form
control points and weights, P&T A7.1), and a point-to-curve distance from
dense samples refined by scipy's bounded scalar minimizer on each sample (not
the toolkit's projection).
"""

from __future__ import annotations

import numpy as np
import pytest

import gnurbs
from gnurbs.core.basis import design_matrix
from gnurbs.fit import ma_solve
from gnurbs.fit.ma import ma_solve_shared
from gnurbs.toolkit import fit_curve, least_squares_curve
from reference import curve_distance


@pytest.mark.parametrize(
    ("sweep", "dim"), [(np.pi / 2, 2), (np.pi, 2), (1.5 * np.pi, 3), (2 * np.pi, 2)]
)
def test_exact_nurbs_arc_is_recovered_from_its_samples(sweep: float, dim: int) -> None:
    """Samples at the arc's own parameters, its knots: the arc back to rounding."""
    centre = [0.3, -0.2] if dim == 2 else [0.3, -0.2, 0.5]
    extra = {} if dim == 2 else {"normal": [1.0, 1.0, 1.0]}
    c = gnurbs.arc(centre, 1.7, 0.4, 0.4 + sweep, **extra)
    assert c.kind == "NURBS"
    t = np.linspace(*c.domain, 60)
    fit = least_squares_curve(c.evaluate(t), c.degree, knots=c.knots, parameters=t, kind="nurbs")
    w = np.asarray(fit.weights)
    assert w.shape == (c.n_ctrl,) and np.all(w > 0)
    w_ref = np.asarray(c.weights)
    assert np.abs(w / w[0] - w_ref / w_ref[0]).max() <= 1e-10
    assert np.abs(np.asarray(fit.control_points) - np.asarray(c.control_points)).max() <= 1e-10
    s = np.linspace(*c.domain, 1001)
    assert np.abs(fit.evaluate(s) - c.evaluate(s)).max() <= 1e-10


def test_shared_weights_agree_with_the_one_column_method() -> None:
    """One column: the shared-weight hook gives Ma's weights (the same eigenproblem)."""
    rng = np.random.default_rng(3)
    knots = np.r_[0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1]
    t = np.sort(rng.random(80))
    z = np.sin(3 * t) + 0.01 * rng.normal(size=t.size)
    a = design_matrix(knots, 3, t)
    _, w1, _ = ma_solve(a, z)
    for dense in (True, False):
        _, w2, _ = ma_solve_shared(a, z[:, None], dense=dense)
        assert np.abs(w2 - w1).max() <= 1e-8 * np.abs(w1).max()


def test_dense_and_sparse_routes_agree() -> None:
    c = gnurbs.arc([0.0, 0.0], 2.0, 0.0, 1.8 * np.pi)
    t = np.linspace(*c.domain, 300)
    rng = np.random.default_rng(0)
    q = c.evaluate(t) + 1e-3 * rng.normal(size=(t.size, 2))
    a = design_matrix(np.asarray(c.knots), c.degree, t)
    p1, w1, i1 = ma_solve_shared(a, q, dense=True)
    p2, w2, i2 = ma_solve_shared(a, q, dense=False)
    assert i1["route"].startswith("dense") and i2["route"].startswith("sparse")
    assert np.abs(w1 - w2).max() <= 1e-7
    assert np.abs(p1 - p2).max() <= 1e-7


@pytest.mark.parametrize(("degree", "tol"), [(2, 1e-4), (3, 1e-6)])
def test_nurbs_tolerance_fit_meets_the_tolerance(degree: int, tol: float) -> None:
    """Chord parameters on an ellipse arc: tolerance met by an independent distance."""
    th = np.linspace(0.2, 2.9, 150)
    q = np.c_[2 * np.cos(th), np.sin(th)]
    res = fit_curve(q, degree, tolerance=tol, kind="nurbs")
    g = res.geometry
    assert g.kind == "NURBS" and np.all(np.asarray(g.weights) > 0)
    d = curve_distance(g, q)
    assert d.max() <= tol * (1 + 1e-9)
    assert res.max_error == pytest.approx(d.max(), rel=1e-7)
    assert g.n_ctrl <= fit_curve(q, degree, tolerance=tol).geometry.n_ctrl


def test_approximate_selects_the_kind() -> None:
    th = np.linspace(0, np.pi / 2, 100)
    q = np.c_[np.cos(th), np.sin(th)]
    c = gnurbs.approximate(q, 2, tolerance=1e-6, kind="nurbs")
    assert c.kind == "NURBS" and np.all(np.asarray(c.weights) > 0)
    assert curve_distance(c, q).max() <= 1e-6 * (1 + 1e-9)
    g = gnurbs.approximate(q, 2, tolerance=1e-6, kind="gnurbs")
    assert g.kind == "GNURBS"
    n = gnurbs.approximate(q, 2, n_ctrl=3, kind="nurbs")
    assert n.kind == "NURBS" and np.all(np.asarray(n.weights) > 0)


def test_kind_rules() -> None:
    from gnurbs import ParameterError

    q = np.c_[np.linspace(0, 1, 20), np.linspace(0, 1, 20) ** 2]
    with pytest.raises(ParameterError, match="kind"):
        least_squares_curve(q, 2, n_ctrl=4, kind="nurbz")  # type: ignore[arg-type]
    with pytest.raises(ParameterError, match="periodic"):
        least_squares_curve(q, 2, n_ctrl=4, kind="nurbs", periodic=True)
    with pytest.raises(ParameterError, match="periodic"):
        fit_curve(q, 2, tolerance=1e-3, kind="nurbs", periodic=True)
