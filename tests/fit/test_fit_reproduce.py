"""Smaller versions of the paper's experiments, checked independently (and against the paper)."""

from __future__ import annotations

import argparse
import io
import json
import math
from contextlib import redirect_stdout
from fractions import Fraction

import numpy as np
import pytest
from fit_helpers import arc_angle, arc_speed, dense_fixed_lstsq, quad_error, rational_basis

from gnurbs.domains import quarter_circle
from gnurbs.fit import fit_ma
from gnurbs.paper import reproduce
from reference import basis_matrix


def _independent_nurbs_error(degree: int, spans: int, z, points=None) -> float:
    """Dense scipy lstsq on the naive rational basis, eq. 52 by scipy quad."""
    base = quarter_circle(1.0, degree=degree, n_spans=spans)
    knots, w = list(base.knots), np.asarray(base.weights)
    u = np.linspace(0, 1, 100)
    r = rational_basis(knots, degree, w, u)
    zc = dense_fixed_lstsq(
        r, z(u), {0: float(z(np.array([0.0]))[0]), base.n_ctrl - 1: float(z(np.array([1.0]))[0])}
    )

    def zhat(t: float) -> float:
        return float((rational_basis(knots, degree, w, np.array([t])) @ zc)[0])

    return quad_error(zhat, lambda t: float(z(np.array([t]))[0]), arc_speed, points=points)[0]


def test_table1_small_against_independent_and_paper() -> None:
    rows = reproduce.table1(degrees=(2, 4))
    ref = _independent_nurbs_error(2, 1, arc_angle)
    assert rows[0]["r_bezier"] == pytest.approx(ref, rel=1e-5)
    # the paper's printed values (3 digits) as a second, independent source
    assert rows[0]["r_bezier"] == pytest.approx(2.41e-2, rel=5e-3)
    assert rows[1]["r_bezier"] == pytest.approx(1.50e-4, rel=5e-3)
    assert rows[1]["gr_bezier"] == pytest.approx(1.23e-6, rel=5e-3)
    assert rows[1]["gr_converged"] and min(rows[1]["gr_weights"]) > 0
    # reading phi = (pi/2) xi: the helix height is linear in xi, so degree 4 is exact
    par = reproduce.table1(degrees=(4,), phi="parameter")
    assert par[0]["r_bezier"] < 1e-13


def test_table2_p2_alpha400_against_independent() -> None:
    rows = reproduce.table2(degrees=(2,), alpha=400.0)
    z = reproduce.rapid(arc_angle, 400.0)
    ref = _independent_nurbs_error(2, 16, z, points=list(np.arange(1, 16) / 16))
    assert rows[0]["nurbs"] == pytest.approx(ref, rel=1e-5)
    assert rows[0]["nurbs"] == pytest.approx(6.86e-2, rel=5e-3)
    assert rows[0]["gnurbs"] <= 7.43e-3 * 1.005 and rows[0]["min_weight"] > 0
    # here the residual over the samples and the eq. 52 error agree on the polished fit
    assert rows[0]["selected"] == "Ma + polish" and rows[0]["remark"] is None


def test_fig11_small_rates() -> None:
    res = reproduce.fig11(levels=(4, 8))
    # NURBS p = 2 converges like h^3: the error ratio between 4 and 8 spans is close to 8
    e = [lv["nurbs"] for lv in res["levels"]]
    ref = [
        _independent_nurbs_error(2, s, arc_angle, points=list(np.arange(1, s) / s)) for s in (4, 8)
    ]
    assert np.allclose(e, ref, rtol=1e-5)
    assert res["rate_nurbs_h"] == pytest.approx(math.log2(ref[0] / ref[1]), rel=1e-5)
    assert res["levels"][1]["gnurbs"] < res["levels"][1]["nurbs"] / 50


def test_fig4_exact_weights() -> None:
    res = reproduce.fig4()
    exact = [
        Fraction(1),
        Fraction(7, 4),
        Fraction(55, 24),
        Fraction(51, 16),
        Fraction(61, 16),
        Fraction(97, 24),
        Fraction(21, 4),
        Fraction(6),
    ]
    assert np.allclose(res["weights"], [float(f) for f in exact], atol=1e-14)


def test_cli_json_keys() -> None:
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="command")
    reproduce.add_parser(sub)
    args = parser.parse_args(
        [
            "reproduce",
            "table1",
            "fig11",
            "fig4",
            "--json",
            "--degrees",
            "2",
            "--levels",
            "1",
            "2",
            "--phi",
            "angle",
        ]
    )
    buf = io.StringIO()
    with redirect_stdout(buf):
        assert args.run(args) == 0
    out = json.loads(buf.getvalue())
    assert {"degree", "r_bezier", "gr_bezier", "paper_r_bezier", "ratio_r_bezier"} <= set(
        out["table1"][0]
    )
    assert {"levels", "rate_nurbs", "rate_gnurbs"} <= set(out["fig11"])
    assert {"spans", "n_ctrl", "nurbs", "gnurbs"} <= set(out["fig11"]["levels"][0])
    assert len(out["fig4"]["weights"]) == 8


def test_table2_p3_alpha400_needs_a_small_weight_ratio() -> None:
    # the paper's 1st-GNURBS value 5.46e-3 is reached only with weight ratios near 1e-9: the
    # error falls as the bound on min w / max w is lowered (the infimum is degenerate)
    loose = reproduce.table2(degrees=(3,), alpha=400.0)[0]
    tight = reproduce.table2(degrees=(3,), alpha=400.0, min_weight=1e-9)[0]
    assert tight["gnurbs"] <= 5.46e-3 * 1.001 < loose["gnurbs"]
    assert tight["min_weight"] > 0 and loose["min_weight"] > 0
    assert tight["converged"] and loose["converged"]


def _naive_height(fit, u):
    """The fitted 1st-GNURBS height at ``u``: naive Cox-de Boor basis, its own weights."""
    c = fit.curve
    n = basis_matrix(list(np.asarray(c.knots)), c.degree, list(np.atleast_1d(u)))
    w = np.asarray(fit.height_weights)
    return (n @ (w * np.asarray(c.control_points)[:, -1])) / (n @ w)


def test_table2_selects_by_the_residual_over_the_samples_not_by_eq52() -> None:
    # 12 samples, 4 spans, degree 3, alpha 20: the polish fits the samples better than Ma's
    # linear method, but Ma's fit has the lower eq. 52 error against the exact height. A user has
    # only the samples, so the polished fit is selected; the other choice is a remark.
    (row,) = reproduce.table2(samples=12, degrees=(3,), spans=4, alpha=20.0, keep=True)
    _, chosen = row["_fits"]
    z = reproduce.rapid(arc_angle, 20.0)
    u = np.linspace(0, 1, 12)
    base = quarter_circle(1.0, degree=3, n_spans=4)
    ma = fit_ma(base, u, z(u), exact=z)
    ss_chosen, ss_ma = (float(np.sum((_naive_height(f, u) - z(u)) ** 2)) for f in (chosen, ma))
    assert row["selected"] == "Ma + polish"
    assert ss_chosen < 0.5 * ss_ma  # measured: 4.0e-6 against 5.2e-5
    # the reported error is the selected fit's, by scipy quad on the naive evaluation
    ref = quad_error(
        lambda t: float(_naive_height(chosen, t)[0]),
        lambda t: float(z(np.array([t]))[0]),
        arc_speed,
        points=[0.25, 0.5, 0.75],
    )[0]
    assert row["gnurbs"] == pytest.approx(ref, rel=1e-5)
    # eq. 52 would have chosen Ma (measured 6.3e-3 against 1.5e-2): said, not used
    assert row["gnurbs_ma"] == pytest.approx(ma.error, rel=1e-12)
    assert row["gnurbs_ma"] < 0.5 * row["gnurbs"]
    assert row["remark"] is not None and "Ma has the lower eq. 52 error" in row["remark"]


def test_fig11_levels_say_what_was_selected() -> None:
    res = reproduce.fig11(levels=(2,))
    (level,) = res["levels"]
    assert level["selected"] == "Ma + polish" and level["remark"] is None
