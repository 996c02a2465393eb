"""Rational surface fits (NURBS and GNURBS weights fitted by Ma & Kruth's linear method).

References independent of the fit: the exact NURBS sphere and torus of
:func:`gnurbs.sphere` / :func:`gnurbs.torus` (closed-form nets, P&T A7.1 +
A8.1), and the distance of every sample from a fitted surface by dense
samples refined with scipy's bounded L-BFGS-B minimizer (not the toolkit's
projection).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from scipy.optimize import minimize

import gnurbs
from gnurbs import Surface
from gnurbs.toolkit import fit_surface, least_squares_surface


def _distance(s: Surface, q: Any, n: int = 81) -> np.ndarray:
    (a, b), (c, d) = s.domain
    u, v = np.linspace(a, b, n), np.linspace(c, d, n)
    x = s.evaluate_grid(u, v).reshape(-1, 3)
    uu, vv = (g.reshape(-1) for g in np.meshgrid(u, v, indexing="ij"))
    out = np.empty(q.shape[0])
    for i, p in enumerate(q):  # the reference, point by point
        j = int(np.argmin(np.sum((x - p) ** 2, axis=1)))
        r = minimize(
            lambda z, p=p: float(np.sum((s.evaluate([z[0]], [z[1]])[0] - p) ** 2)),
            [uu[j], vv[j]],
            method="L-BFGS-B",
            bounds=[(a, b), (c, d)],
            options={"ftol": 1e-20, "gtol": 1e-14},
        )
        out[i] = np.sqrt(min(float(r.fun), float(np.sum((x[j] - p) ** 2))))
    return out


@pytest.mark.parametrize("shape", ["sphere", "torus"])
@pytest.mark.parametrize("kind", ["nurbs", "gnurbs"])
def test_exact_nurbs_surface_is_recovered(shape: str, kind: Any) -> None:
    """Samples at the surface's own parameters, its knots: the surface back to 1e-9."""
    if shape == "sphere":
        s = gnurbs.sphere([0.1, 0.2, -0.3], 1.5)
    else:
        s = gnurbs.torus([0.0, 0.5, 0.0], 3.0, 1.0, axis=[0.0, 1.0, 1.0])
    (a, b), (c, d) = s.domain
    u, v = np.linspace(a, b, 25), np.linspace(c, d, 29)  # >= 2 degree + 1 per span
    fit = least_squares_surface(
        s.evaluate_grid(u, v), s.degrees, knots=s.knots, parameters=(u, v), kind=kind
    )
    assert fit.kind == ("NURBS" if kind == "nurbs" else "GNURBS")
    w = np.asarray(fit.weights)
    assert np.all(w > 0)
    uu, vv = np.linspace(a, b, 203), np.linspace(c, d, 199)  # between the samples too
    assert np.abs(fit.evaluate_grid(uu, vv) - s.evaluate_grid(uu, vv)).max() <= 1e-9
    if kind == "nurbs":
        ref = np.asarray(s.weights)
        assert np.abs(w / w[0, 0] - ref / ref[0, 0]).max() <= 1e-9
        assert np.abs(np.asarray(fit.control_points) - np.asarray(s.control_points)).max() <= 1e-9


@pytest.mark.parametrize("kind", ["nurbs", "gnurbs"])
def test_rational_surface_tolerance_fit(kind: Any) -> None:
    """A sphere patch from chord parameters: the tolerance by an independent distance."""
    s = gnurbs.sphere([0.0, 0.0, 0.0], 1.0)
    g = s.evaluate_grid(np.linspace(0.15, 0.45, 11), np.linspace(0.05, 0.3, 9))
    tol = 1e-4
    res = fit_surface(g, (2, 2), tolerance=tol, kind=kind)
    f = res.geometry
    assert f.kind == ("NURBS" if kind == "nurbs" else "GNURBS")
    assert np.all(np.asarray(f.weights) > 0)
    d = _distance(f, g.reshape(-1, 3))
    assert d.max() <= tol * (1 + 1e-9)
    assert res.max_error == pytest.approx(d.max(), rel=1e-6)
    plain = fit_surface(g, (2, 2), tolerance=tol).geometry
    assert np.prod(f.n_ctrl) <= np.prod(plain.n_ctrl)
    # no poles between the (coarse, 11 x 9) samples: the patch stays near the unit sphere
    (a, b), (c, e) = f.domain
    x = f.evaluate_grid(np.linspace(a, b, 61), np.linspace(c, e, 61))
    assert np.abs(np.linalg.norm(x, axis=-1) - 1).max() <= 1e-2


def test_approximate_surface_kind() -> None:
    s = gnurbs.torus([0, 0, 0], 3, 1)
    g = s.evaluate_grid(np.linspace(0.1, 0.4, 9), np.linspace(0.0, 0.2, 8))
    f = gnurbs.approximate_surface(g, (2, 2), tolerance=1e-3, kind="gnurbs")
    assert f.kind == "GNURBS"
    assert _distance(f, g.reshape(-1, 3)).max() <= 1e-3 * (1 + 1e-9)
    n = gnurbs.approximate_surface(g, (2, 2), n_ctrl=(4, 4), kind="nurbs")
    assert n.kind == "NURBS" and n.n_ctrl == (4, 4)
    with pytest.raises(gnurbs.ParameterError, match="kind"):
        gnurbs.approximate_surface(g, (2, 2), n_ctrl=(4, 4), kind="nurb")  # type: ignore[arg-type]
