"""Bad input raises the specific ``ValueError`` subclass, naming argument and value.

Each case is a distinct malformed input; ``match`` checks that the message
names the offending argument and shows the bad value (and, where the code
states one, the rule).
"""

from __future__ import annotations

import re

import numpy as np
import pytest

import gnurbs
from gnurbs import (
    ControlPointError,
    Curve,
    DegreeError,
    KnotVectorError,
    OperationError,
    ParameterError,
    ShapeError,
    Surface,
    WeightError,
    basis,
    knots,
)

KV = [0, 0, 0, 0.5, 1, 1, 1]  # degree 2, 4 control points
PTS = [[0, 0], [1, 2], [3, 2], [4, 0]]
W = [1, 2, 0.5, 1]
GOOD = Curve(2, KV, PTS, W)
SURF = Surface((1, 2), ([0, 0, 1, 1], [0, 0, 0, 1, 1, 1]), np.zeros((2, 3, 3)))


def e(s):
    return re.escape(s)


CASES = [
    # (id, callable, exception, pattern)
    (
        "decreasing knots",
        lambda: Curve(2, [0, 0, 0, 0.6, 0.2, 1, 1, 1], PTS + [[5, 5]]),
        KnotVectorError,
        e("knots must be non-decreasing: knots[4]=0.2 < knots[3]=0.6"),
    ),
    (
        "wrong knot count",
        lambda: Curve(2, [0, 0, 0, 0.5, 0.7, 1, 1, 1], PTS),
        KnotVectorError,
        e("knots must have n_ctrl + degree + 1 = 4 + 2 + 1 = 7 entries: got 8"),
    ),
    (
        "multiplicity above degree + 1",
        lambda: Curve(1, [0, 0, 0.5, 0.5, 0.5, 1, 1], PTS[:3] + [[1, 1], [2, 2]]),
        KnotVectorError,
        e("knots: knot 0.5 has multiplicity 3 > degree + 1 = 2"),
    ),
    (
        "infinite knot",
        lambda: Curve(2, [0, 0, 0, np.inf, 1, 1, 1], PTS),
        KnotVectorError,
        e("knots must be finite: knots[3]=inf"),
    ),
    (
        "NaN knot",
        lambda: Curve(2, [0, 0, 0, np.nan, 1, 1, 1], PTS),
        KnotVectorError,
        e("knots must be finite: knots[3]=nan"),
    ),
    (
        "2-D knots",
        lambda: Curve(2, [KV, KV], PTS),
        KnotVectorError,
        e("knots must be one-dimensional: got shape (2, 7)"),
    ),
    (
        "empty domain",
        lambda: Curve(2, [0, 1, 1, 1, 2, 3], PTS[:3]),
        KnotVectorError,
        e("knots must span a non-empty domain: knots[2]=1.0 == knots[3]=1.0"),
    ),
    (
        "zero weight",
        lambda: Curve(2, KV, PTS, [1, 0, 1, 1]),
        WeightError,
        e("weights must be finite and positive: weights[(1,)]=0.0"),
    ),
    (
        "negative weight",
        lambda: Curve(2, KV, PTS, [1, 1, -2, 1]),
        WeightError,
        e("weights must be finite and positive: weights[(2,)]=-2.0"),
    ),
    (
        "NaN weight",
        lambda: Curve(2, KV, PTS, [1, 1, 1, np.nan]),
        WeightError,
        e("weights must be finite and positive: weights[(3,)]=nan"),
    ),
    (
        "infinite weight",
        lambda: Curve(2, KV, PTS, [np.inf, 1, 1, 1]),
        WeightError,
        e("weights must be finite and positive: weights[(0,)]=inf"),
    ),
    (
        "bad GNURBS weight",
        lambda: Curve(2, KV, PTS, np.array([[1, 1], [1, 1], [1, 0], [1, 1]])),
        WeightError,
        e("weights must be finite and positive: weights[(2, 1)]=0.0"),
    ),
    (
        "non-numeric weights",
        lambda: Curve(2, KV, PTS, ["a", "b", "c", "d"]),
        WeightError,
        e("weights must be an array of real numbers"),
    ),
    (
        "mismatched weight shape",
        lambda: Curve(2, KV, PTS, [1, 1, 1]),
        ShapeError,
        e("weights must have shape (4,) (NURBS) or (4, 2) (GNURBS") + ".*" + e("got shape (3,)"),
    ),
    (
        "NaN control point",
        lambda: Curve(2, KV, [[0, 0], [np.nan, 1], [1, 1], [2, 0]]),
        ControlPointError,
        e("control_points must be finite: control_points[(1, 0)]=nan"),
    ),
    (
        "control points of wrong rank",
        lambda: Curve(1, [0, 0, 1, 1], [0.0, 1.0]),
        ControlPointError,
        e("control_points must have shape (n_ctrl, dim): got shape (2,)"),
    ),
    (
        "ragged control points",
        lambda: Curve(1, [0, 0, 1, 1], [[0.0, 1.0], [1.0]]),
        ControlPointError,
        e("control_points must be an array of real numbers"),
    ),
    (
        "too few control points",
        lambda: Curve(3, [0, 0, 0, 0, 1, 1], [[0, 0], [1, 1]]),
        ControlPointError,
        e("control_points must have at least degree + 1 = 4 rows: got 2"),
    ),
    (
        "negative degree",
        lambda: Curve(-1, KV, PTS),
        DegreeError,
        e("degree must be non-negative: degree=-1 < 0"),
    ),
    (
        "non-integer degree",
        lambda: Curve(2.5, KV, PTS),  # type: ignore[arg-type]
        DegreeError,
        e("degree must be an integer: got 2.5"),
    ),
    (
        "boolean degree",
        lambda: Curve(True, KV, PTS),
        DegreeError,
        e("degree must be an integer: got True"),
    ),
    (
        "parameter outside the domain",
        lambda: GOOD.evaluate([0.5, 1.5]),
        ParameterError,
        e("u must lie in the domain [0.0, 1.0]: u[1]=1.5"),
    ),
    (
        "parameter below the domain",
        lambda: GOOD.derivatives(np.array([-1e-3]), 1),
        ParameterError,
        e("u must lie in the domain [0.0, 1.0]: u[0]=-0.001"),
    ),
    (
        "NaN parameter",
        lambda: GOOD.evaluate([np.nan]),
        ParameterError,
        e("u must be finite: u[0]=nan"),
    ),
    (
        "negative n_derivs",
        lambda: GOOD.derivatives([0.5], -1),
        ParameterError,
        e("n_derivs must be a non-negative integer: got -1"),
    ),
    (
        "float n_derivs",
        lambda: GOOD.derivatives([0.5], 1.0),  # type: ignore[arg-type]
        ParameterError,
        e("n_derivs must be a non-negative integer: got 1.0"),
    ),
    (
        "arc length bounds",
        lambda: GOOD.arc_length(0.0, 2.0),
        ParameterError,
        e("(a, b) must lie in the domain [0.0, 1.0]: (a, b)[1]=2.0"),
    ),
    (
        "surface degrees not a pair",
        lambda: Surface(3, ([0, 1], [0, 1]), np.zeros((2, 2, 3))),  # type: ignore[arg-type]
        ShapeError,
        e("degrees must be a pair (p, q): got 3"),
    ),
    (
        "surface degree negative",
        lambda: Surface((1, -2), ([0, 0, 1, 1], [0, 0, 1, 1]), np.zeros((2, 2, 3))),
        DegreeError,
        e("degrees[1] must be non-negative: degrees[1]=-2 < 0"),
    ),
    (
        "surface knots not a pair",
        lambda: Surface((1, 1), [0, 0, 1, 1], np.zeros((2, 2, 3))),  # type: ignore[arg-type]
        ShapeError,
        e("knots must be a pair (U, V) of knot vectors: got"),
    ),
    (
        "surface v knots wrong count",
        lambda: Surface((1, 1), ([0, 0, 1, 1], [0, 0, 0.5, 1, 1]), np.zeros((2, 2, 3))),
        KnotVectorError,
        e("knots[1] must have n_ctrl + degree + 1 = 2 + 1 + 1 = 4 entries: got 5"),
    ),
    (
        "surface control grid of wrong rank",
        lambda: Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), np.zeros((4, 3))),
        ControlPointError,
        e("control_points must have shape (n_u, n_v, dim): got shape (4, 3)"),
    ),
    (
        "surface weights wrong shape",
        lambda: Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), np.zeros((2, 2, 3)), np.ones((2, 3))),
        ShapeError,
        e("weights must have shape (2, 2) (NURBS) or (2, 2, 3)") + ".*" + e("got shape (2, 3)"),
    ),
    (
        "surface v outside the domain",
        lambda: SURF.evaluate([0.5], [1.25]),
        ParameterError,
        e("v must lie in the domain [0.0, 1.0]: v[0]=1.25"),
    ),
    (
        "surface negative n_derivs",
        lambda: SURF.derivatives([0.5], [0.5], -2),
        ParameterError,
        e("n_derivs must be a non-negative integer: got -2"),
    ),
    (
        "isocurve needs one direction",
        lambda: SURF.isocurve(u=0.5, v=0.5),
        ParameterError,
        e("isocurve needs exactly one of u= or v="),
    ),
    (
        "binormal of a planar-space curve",
        lambda: GOOD.binormal([0.5]),
        OperationError,
        e("binormal needs a 3-D curve: dim=2"),
    ),
    (
        "basis parameter outside",
        lambda: basis.basis_functions(KV, 2, [1.01]),
        ParameterError,
        e("u must lie in the domain [0.0, 1.0]: u[0]=1.01"),
    ),
    (
        "bernstein t outside [0, 1]",
        lambda: basis.bernstein(3, [-0.5]),
        ParameterError,
        e("t must lie in the domain [0.0, 1.0]: t[0]=-0.5"),
    ),
    (
        "clamped_uniform too few",
        lambda: knots.clamped_uniform(2, 3),
        KnotVectorError,
        e("n_ctrl must be at least degree + 1 = 4: got 2"),
    ),
    (
        "periodic too few",
        lambda: knots.periodic_knots(2, 3),
        KnotVectorError,
        e("n_unique must be at least degree + 1 = 4 for a periodic spline: got 2"),
    ),
    (
        "reparameterize empty domain",
        lambda: knots.reparameterize(KV, 2, (1.0, 1.0)),
        KnotVectorError,
        e("new_domain must satisfy a < b: got (1.0, 1.0)"),
    ),
    (
        "coincident points",
        lambda: knots.chord_length_parameters([[1, 1], [1, 1]]),
        ParameterError,
        e("points: all points coincide"),
    ),
]


@pytest.mark.parametrize(
    ("fn", "exc", "pattern"), [c[1:] for c in CASES], ids=[c[0] for c in CASES]
)
def test_bad_input_raises_specific_error(fn, exc, pattern):
    with pytest.raises(exc, match=pattern) as info:
        fn()
    assert isinstance(info.value, ValueError) and isinstance(info.value, gnurbs.GnurbsError)


def test_many_distinct_cases():
    assert len({c[0] for c in CASES}) == len(CASES) >= 15
    assert len({c[2] for c in CASES}) >= 6  # several specific subclasses
