"""Fuzz: constructors and the public operations' arguments (hypothesis; derandomized in CI).

Inputs mix valid values with the hostile and the extreme: NaN, infinities,
complex numbers, strings, booleans, huge and tiny magnitudes (1e-300, 1e300,
float64's ends), near-duplicate knots, wrong shapes and types. Each case must
return finite geometry or raise a gnurbs error (see ``fuzzlib``).
"""

from __future__ import annotations

import os

import numpy as np
import pytest
from fuzzlib import run_case
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gnurbs import Curve, Surface

FUZZ = settings(
    max_examples=int(os.environ.get("GNURBS_FUZZ_EXAMPLES", "1200")),
    deadline=None,
    suppress_health_check=list(HealthCheck),
    database=None,
)

EXTREME = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    1e-300,
    -1e-300,
    5e-324,
    1e300,
    -1e300,
    1.7976931348623157e308,
]
EXTREME += [2.2250738585072014e-308, 1e-170, 1e160, 1 + 2**-52, 1 - 2**-53]
HOSTILE = [float("nan"), float("inf"), -float("inf"), 1j, 1 + 1e-9j, "0.5", None, True, [0.5]]

scalars = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False, min_value=-4, max_value=4),
    st.sampled_from(EXTREME),
    st.sampled_from(HOSTILE),
    st.integers(-3, 8),
)
reals = st.one_of(st.floats(min_value=-2, max_value=3), st.sampled_from(EXTREME))


@st.composite
def curve_args(draw):
    degree = draw(st.one_of(st.integers(0, 4), st.sampled_from([-1, 2.0, True, "2", 10**30, None])))
    p = (
        degree
        if isinstance(degree, int) and not isinstance(degree, bool) and 0 <= degree <= 4
        else 2
    )
    n = draw(st.integers(p + 1, p + 5))
    dim = draw(st.integers(1, 3))
    inner = sorted(draw(st.lists(st.floats(0.0, 1.0), min_size=n - p - 1, max_size=n - p - 1)))
    knots: list = [0.0] * (p + 1) + inner + [1.0] * (p + 1)
    mode = draw(st.integers(0, 9))
    if mode == 0:  # one hostile/extreme knot
        knots[draw(st.integers(0, len(knots) - 1))] = draw(scalars)
    elif mode == 1:  # scaled / shifted knot vectors near the ends of float64
        s = draw(st.sampled_from([1e-300, 1e-170, 1e160, 1e300, 5e-324]))
        knots = [k * s for k in knots]
    elif mode == 2:  # near-duplicate knots
        knots = [0.0] * (p + 1) + [0.5 + i * 2**-52 for i in range(n - p - 1)] + [1.0] * (p + 1)
    elif mode == 3:
        knots = knots[: draw(st.integers(0, len(knots)))]
    cp = np.array(draw(st.lists(st.floats(-3, 3), min_size=n * dim, max_size=n * dim))).reshape(
        n, dim
    )
    cp = cp.astype(object)
    mode = draw(st.integers(0, 7))
    if mode == 0:
        cp[draw(st.integers(0, n - 1)), draw(st.integers(0, dim - 1))] = draw(scalars)
    elif mode == 1:
        cp = cp * draw(st.sampled_from([1e300, 1e-300, 1e154, 1e-170]))
    elif mode == 2:
        cp = cp.reshape(-1)
    wkind = draw(st.sampled_from(["none", "nurbs", "gnurbs", "bad"]))
    w: object = None
    if wkind == "nurbs":
        w = np.array(draw(st.lists(st.floats(0.1, 10), min_size=n, max_size=n)))
    elif wkind == "gnurbs":
        w = np.array(draw(st.lists(st.floats(0.1, 10), min_size=n * dim, max_size=n * dim)))
        w = w.reshape(n, dim)
    elif wkind == "bad":
        w = draw(st.sampled_from([[1.0], [[1.0, 2.0]], "w", [0.0] * n, [-1.0] * n, [1j] * n]))
    if w is not None and not isinstance(w, str | list) and draw(st.booleans()):
        w = w * draw(st.sampled_from([1e160, 1e-170, 1e300, 1e-300, 1e307]))
    return degree, knots, cp.tolist(), w


def _cp_list(cp):
    return cp


@st.composite
def curves(draw):
    p = draw(st.integers(1, 3))
    n = draw(st.integers(p + 1, p + 4))
    dim = draw(st.integers(1, 3))
    inner = sorted(
        draw(st.lists(st.floats(0.05, 0.95), min_size=n - p - 1, max_size=n - p - 1, unique=True))
    )
    knots = np.r_[[0.0] * (p + 1), inner, [1.0] * (p + 1)]
    cp = np.array(draw(st.lists(st.floats(-3, 3), min_size=n * dim, max_size=n * dim))).reshape(
        n, dim
    )
    kind = draw(st.sampled_from(["b", "n", "g"]))
    w = None
    if kind == "n":
        w = np.array(draw(st.lists(st.floats(0.2, 5), min_size=n, max_size=n)))
    elif kind == "g":
        w = np.array(draw(st.lists(st.floats(0.2, 5), min_size=n * dim, max_size=n * dim)))
        w = w.reshape(n, dim)
    return Curve(p, knots, cp, w)


@pytest.fixture(scope="module", autouse=True)
def _compiled():
    """Compile the numba kernels once, so the time bound measures the cases, not the JIT."""
    for w in (None, [1.0, 2.0, 1.0], [[1.0, 2.0], [2.0, 1.0], [1.0, 1.0]]):
        c = Curve(2, [0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], w)
        c.evaluate([0.5]), c.derivatives([0.5], 2), c.insert_knot(0.5), c.refine([0.2, 0.7])
        c.elevate_degree(1), c.split(0.5), c.to_nurbs(), c.insert_knot(0.5).remove_knot(0.5)
        c.arc_length()
        s = Surface((2, 1), ([0, 0, 0, 1, 1, 1], [0, 0, 1, 1]), np.zeros((3, 2, 2)))
        s.evaluate([0.5], [0.5])


@FUZZ
@given(curve_args(), st.lists(reals, min_size=1, max_size=4))
def test_curve_constructor_and_evaluation(args, us):
    c = run_case("constructors", f"Curve{args!r:.200}", lambda: Curve(*args))
    if c is not None:
        run_case("constructors", f"evaluate {us!r}", lambda: c.evaluate(np.asarray(us)))


@FUZZ
@given(
    curve_args(), st.lists(reals, min_size=1, max_size=3), st.lists(reals, min_size=1, max_size=3)
)
def test_surface_constructor_and_evaluation(args, us, vs):
    degree, knots, cp, w = args

    def build():
        grid = np.asarray(cp, dtype=object)
        if grid.ndim != 2:
            return Surface((degree, 1), (knots, [0, 0, 1, 1]), [cp, cp], w)
        g = np.stack([grid, grid], axis=1).tolist()
        ww = w
        if isinstance(w, np.ndarray):
            ww = np.stack([w, w], axis=1)
        return Surface((degree, 1), (knots, [0, 0, 1, 1]), g, ww)

    s = run_case("constructors", f"Surface{args!r:.200}", build)
    if s is not None:
        n = min(len(us), len(vs))
        run_case("constructors", "surface evaluate", lambda: s.evaluate(us[:n], vs[:n]))


ARGS = st.one_of(
    reals, st.sampled_from(HOSTILE), st.integers(-2, 5), st.sampled_from([10**6, 10**9])
)


@FUZZ
@given(
    curves(),
    st.sampled_from(
        [
            "insert_knot",
            "refine",
            "elevate_degree",
            "split",
            "derivatives",
            "translate",
            "scale",
            "transform",
            "to_nurbs",
            "remove_knot",
            "reparameterize",
            "arc_length",
            "curvature",
            "evaluate",
        ]
    ),
    ARGS,
    ARGS,
)
def test_curve_operations(c, op, a, b):
    dim = c.dim

    def call():
        if op == "insert_knot":
            return c.insert_knot(
                a, b if isinstance(b, int) and not isinstance(b, bool) and 0 < b < 4 else 1
            )
        if op == "refine":
            return c.refine([a] if not isinstance(a, list) else a)
        if op == "elevate_degree":
            return c.elevate_degree(a)
        if op == "split":
            return c.split(a)
        if op == "derivatives":
            return c.derivatives([0.5], a)
        if op == "translate":
            return c.translate([a] * dim)
        if op == "scale":
            return c.scale([a] * dim)
        if op == "transform":
            return c.transform(
                np.diag([a if isinstance(a, float) else 1.0] * dim),
                [b] * dim if isinstance(b, float) else None,
            )
        if op == "to_nurbs":
            if c.weights is not None and isinstance(a, float) and a > 0:
                with np.errstate(over="ignore"):
                    w = c.weights * a
                return Curve(c.degree, c.knots, c.control_points, w).to_nurbs()
            return c.to_nurbs()
        if op == "remove_knot":
            return c.remove_knot(a)
        if op == "reparameterize":
            return c.reparameterize((a, b))
        if op == "arc_length":
            return c.arc_length(a if isinstance(a, float) and 0 <= a <= 1 else None)
        if op == "curvature":
            return c.curvature([a])
        return c.evaluate(a)

    run_case("operations", f"{op}({a!r}, {b!r}) on {c!r:.120}", call)


@FUZZ
@given(curves(), st.sampled_from([1e160, 1e-170, 1e300, 1e-300, 1e100]))
def test_to_nurbs_of_scaled_weight_columns(c, s):
    if not c.is_gnurbs:
        return
    w = np.array(c.weights)
    w[:, 0] *= s
    g = Curve(c.degree, c.knots, c.control_points, w)
    out = run_case("operations", f"to_nurbs column x {s}", g.to_nurbs)
    if out is not None:
        u = np.linspace(0, 1, 7)
        ref = c.evaluate(u)  # scaling a whole column leaves a GNURBS unchanged
        np.testing.assert_allclose(
            out.evaluate(u), ref, rtol=1e-9, atol=1e-9 * (1 + np.abs(ref).max())
        )
