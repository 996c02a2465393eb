"""Fuzz: derivatives and curvature of extreme geometry, and the surface operations (issue 13).

Curves and surfaces are drawn valid but extreme (coordinates and weights scaled
towards the ends of float64, knot vectors scaled by 2**-1000 .. 2**1000,
near-duplicate knots); their derivatives, curvatures and frames must be finite
or raise a gnurbs error (the policy of ``docs/limits.md``: exact rescaling, then
``OperationError``; ``ParameterError`` where a frame or a curvature is undefined).
"""

from __future__ import annotations

import os

import numpy as np
from fuzzlib import run_case
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gnurbs import Curve, Surface

FUZZ = settings(
    max_examples=int(os.environ.get("GNURBS_FUZZ_EXAMPLES", "1200")) // 2,
    deadline=None,
    suppress_health_check=list(HealthCheck),
    database=None,
)

SCALES = [0, 0, 0, -1000, 1000, -500, 500, 996, -1020]  # powers of two; 0 most often


def _knots(draw, p: int, n: int) -> np.ndarray:
    mode = draw(st.integers(0, 3))
    if mode == 0:  # near-duplicate interior knots
        inner = [0.5 + i * 2**-52 for i in range(n - p - 1)]
    else:
        inner = sorted(
            draw(
                st.lists(st.floats(0.05, 0.95), min_size=n - p - 1, max_size=n - p - 1, unique=True)
            )
        )
    return np.ldexp(np.r_[[0.0] * (p + 1), inner, [1.0] * (p + 1)], draw(st.sampled_from(SCALES)))


def _weights(draw, shape: tuple[int, ...], dim: int) -> np.ndarray | None:
    kind = draw(st.sampled_from(["b", "n", "g"]))
    if kind == "b":
        return None
    full = (*shape, dim) if kind == "g" else shape
    w = np.array(
        draw(st.lists(st.floats(0.2, 5), min_size=int(np.prod(full)), max_size=int(np.prod(full))))
    )
    return np.ldexp(w.reshape(full), draw(st.sampled_from(SCALES)))


def _points(draw, shape: tuple[int, ...]) -> np.ndarray:
    size = int(np.prod(shape))
    cp = np.array(draw(st.lists(st.floats(-3, 3), min_size=size, max_size=size))).reshape(shape)
    return np.ldexp(cp, draw(st.sampled_from(SCALES)))


@st.composite
def extreme_curves(draw):
    p = draw(st.integers(1, 3))
    n = draw(st.integers(p + 1, p + 4))
    dim = draw(st.integers(2, 3))
    return p, _knots(draw, p, n), _points(draw, (n, dim)), _weights(draw, (n,), dim)


@st.composite
def extreme_surfaces(draw):
    p, q = draw(st.integers(1, 2)), draw(st.integers(1, 2))
    nu, nv = draw(st.integers(p + 1, p + 3)), draw(st.integers(q + 1, q + 2))
    dim = draw(st.sampled_from([1, 3, 3]))
    knots = (_knots(draw, p, nu), _knots(draw, q, nv))
    return (p, q), knots, _points(draw, (nu, nv, dim)), _weights(draw, (nu, nv), dim)


def _inside(knots: np.ndarray, t: float) -> float:
    """The domain point at fraction ``t`` (exact for power-of-two scaled knot vectors)."""
    return float(knots[0] + (knots[-1] - knots[0]) * t)


@FUZZ
@given(extreme_curves(), st.lists(st.floats(0, 1), min_size=1, max_size=3), st.integers(1, 4))
def test_derivatives_and_curvature_of_extreme_curves(args, ts, order):
    c = run_case("derivatives", f"Curve{args!r:.160}", lambda: Curve(*args))
    if c is None:
        return
    u = np.array([_inside(np.asarray(c.knots), t) for t in ts])
    label = f"on {c!r:.100} at {u.tolist()}"
    run_case("derivatives", f"derivatives({order}) {label}", lambda: c.derivatives(u, order))
    for name in ("curvature", "tangent", "normal") + (
        ("torsion", "binormal") if c.dim == 3 else ()
    ):
        run_case("derivatives", f"{name} {label}", lambda f=name: getattr(c, f)(u))


@FUZZ
@given(extreme_surfaces(), st.floats(0, 1), st.floats(0, 1), st.integers(1, 3))
def test_derivatives_and_curvature_of_extreme_surfaces(args, a, b, order):
    s = run_case("derivatives", f"Surface{args!r:.160}", lambda: Surface(*args))
    if s is None:
        return
    u, v = [_inside(np.asarray(k), t) for k, t in zip(s.knots, (a, b), strict=True)]
    label = f"on {s!r:.100} at ({u}, {v})"
    run_case("derivatives", f"derivatives({order}) {label}", lambda: s.derivatives([u], [v], order))
    run_case("derivatives", f"grid({order}) {label}", lambda: s.derivatives_grid([u], [v], order))
    if s.dim == 3:
        for name in ("normal", "gaussian_curvature", "mean_curvature", "principal_curvatures"):
            run_case("derivatives", f"{name} {label}", lambda f=name: getattr(s, f)([u], [v]))
