"""One naming scheme for the result types (issue 15): n_iterations, converged, stop_reason."""

from __future__ import annotations

import pytest

import gnurbs
from gnurbs.fit import SolverReport
from gnurbs.optimize import OptimizeResult, Report
from gnurbs.sculpt.result import SculptResult, Step


def _result(reason: str) -> OptimizeResult:
    c = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 0.0]])
    rep = Report("cg", [2.0, 1.0], [1.0, 0.0], 0.0, 0.5, reason)
    return OptimizeResult(c, 1.0, True, 1, rep)


def test_optimize_and_sculpt_results_share_the_names():
    r = _result("gradient norm below gtol")
    assert r.stop_reason == "gradient norm below gtol" and r.n_iterations == 1
    s = SculptResult("x", "d", r.geometry, r.geometry, [Step("a", _result("a")), Step("b", r)])
    assert s.stop_reason == "gradient norm below gtol"
    assert s.n_iterations == 2 and s.converged
    assert SculptResult("x", "d", r.geometry, r.geometry, []).stop_reason == ""


def test_solver_report_old_names_are_deprecated_aliases():
    rep = SolverReport("gr", 7, False, "max_nfev reached", 0.25)
    assert (rep.n_iterations, rep.converged, rep.stop_reason) == (7, False, "max_nfev reached")
    with pytest.warns(DeprecationWarning, match="n_iterations"):
        assert rep.iterations == 7
    with pytest.warns(DeprecationWarning, match="stop_reason"):
        assert rep.message == "max_nfev reached"
