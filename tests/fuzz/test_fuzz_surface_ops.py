"""Fuzz: the surface operations with hostile arguments (hypothesis; derandomized in CI).

Small valid B-spline, NURBS and GNURBS surfaces get NaN, infinities, complex
values, strings, ``None``, lists, huge counts and ragged ``u``/``v``; each case
returns finite geometry or raises a gnurbs error naming the argument (see
``fuzzlib``).
"""

from __future__ import annotations

import numpy as np
from fuzzlib import run_case
from hypothesis import given
from hypothesis import strategies as st
from test_fuzz_geometry import HOSTILE, reals
from test_fuzz_surfaces import FUZZ

from gnurbs import Surface

ARGS = st.one_of(
    reals, st.sampled_from(HOSTILE), st.integers(-2, 5), st.sampled_from([10**6, 10**9])
)
SURFACE_OPS = [
    "insert_knot",
    "refine",
    "remove_knot",
    "elevate_degree",
    "split",
    "isocurve",
    "evaluate_ragged",
    "derivatives",
    "derivatives_grid",
    "evaluate",
    "evaluate_grid",
    "derivative",
    "translate",
    "scale",
    "transform",
    "reverse",
    "to_nurbs",
    "gaussian_curvature",
    "fundamental_forms",
]


@st.composite
def small_surfaces(draw):
    p, q = draw(st.integers(1, 2)), draw(st.integers(1, 2))
    nu, nv = draw(st.integers(p + 1, p + 2)), draw(st.integers(q + 1, q + 2))
    dim = draw(st.sampled_from([1, 3]))
    ku = np.r_[[0.0] * (p + 1), np.linspace(0, 1, nu - p + 1)[1:-1], [1.0] * (p + 1)]
    kv = np.r_[[0.0] * (q + 1), np.linspace(0, 1, nv - q + 1)[1:-1], [1.0] * (q + 1)]
    cp = np.random.default_rng(draw(st.integers(0, 99))).standard_normal((nu, nv, dim))
    kind = draw(st.sampled_from(["b", "n", "g"]))
    w = None if kind == "b" else np.full((nu, nv) if kind == "n" else (nu, nv, dim), 1.5)
    return Surface((p, q), (ku, kv), cp, w)


def _surface_call(s: Surface, op: str, a, b):  # noqa: PLR0911 (one dispatch table)
    if op == "insert_knot":
        return s.insert_knot(u=a, times=b if isinstance(b, int) and not isinstance(b, bool) else 1)
    if op == "refine":
        return s.refine(v=[a] if not isinstance(a, list) else a)
    if op == "remove_knot":
        return s.remove_knot(u=a, times=b if isinstance(b, int) and not isinstance(b, bool) else 1)
    if op == "elevate_degree":
        return s.elevate_degree(
            times_u=a, times_v=b if isinstance(b, int) and not isinstance(b, bool) else 0
        )
    if op == "split":
        return s.split(v=a)
    if op == "derivatives":
        return s.derivatives([0.5], [0.5], a)
    if op == "derivatives_grid":
        return s.derivatives_grid([0.5, a], [b], 1)
    if op == "evaluate":
        return s.evaluate(a, b)
    if op == "evaluate_ragged":
        return s.evaluate([0.1, 0.5, 0.7], [0.2, 0.4])
    if op == "evaluate_grid":
        return s.evaluate_grid(a, [0.5])
    if op == "isocurve":
        return s.isocurve(u=a)
    if op == "derivative":
        return s.derivative(a, b if isinstance(b, int) else 0)
    if op in ("translate", "scale"):
        return getattr(s, op)([a] * s.dim)
    if op == "transform":
        return s.transform(np.diag([a if isinstance(a, float) else 1.0] * s.dim), [b] * s.dim)
    if op == "reverse":
        return s.reverse(u=a)
    if op == "to_nurbs":
        return s.to_nurbs()
    if op == "gaussian_curvature":
        return s.gaussian_curvature([a], [b])
    return s.first_fundamental_form([a], [b]), s.second_fundamental_form([a], [b])


@FUZZ
@given(small_surfaces(), st.sampled_from(SURFACE_OPS), ARGS, ARGS)
def test_surface_operations(s, op, a, b):
    run_case("surface-ops", f"{op}({a!r}, {b!r}) on {s!r:.120}", lambda: _surface_call(s, op, a, b))
