"""Regression tests of issue 13, items 2, 5, 6, 7 and 9 (each failed on main before the fix).

References: closed forms (a line, the control points of a translated curve),
the GNURBS itself (a whole weight column's factor leaves it unchanged), and
the host path (which raises where the traced path now gives NaN).
"""

from __future__ import annotations

import os
import re
import stat
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest

import gnurbs
from gnurbs import (
    ControlPointError,
    Curve,
    KnotVectorError,
    ParameterError,
    ShapeError,
    Surface,
    WeightError,
)
from gnurbs._guards import atomic_write
from gnurbs.cli import main

PARABOLA = Curve(2, [0, 0, 0, 1, 1, 1], [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])


# ---------------------------------------------------------------- item 2: traced extrapolation
def test_traced_evaluation_outside_the_domain_is_nan():
    out = jax.jit(PARABOLA.evaluate)(jnp.array([1.5, -3.0, 0.5]))
    assert np.all(np.isnan(out[:2]))
    np.testing.assert_allclose(out[2], [1.0, 0.5], rtol=0, atol=1e-15)  # B(0.5) by hand
    with pytest.raises(ParameterError):
        PARABOLA.evaluate([1.5])  # the host path raises
    s = Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), np.arange(12.0).reshape(2, 2, 3))
    out = jax.jit(s.evaluate)(jnp.array([1.5, 0.5]), jnp.array([0.5, 0.5]))
    assert np.all(np.isnan(out[0])) and np.allclose(out[1], [4.5, 5.5, 6.5])


# ---------------------------------------------------------------- item 5: extreme but valid input
@pytest.mark.parametrize("factor", [1e160, 1e-170, 1e300, 1e-300])
def test_to_nurbs_with_a_weight_column_scaled_to_the_float64_ends(factor):
    rng = np.random.default_rng(5)
    knots = [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1]
    base = Curve(3, knots, rng.standard_normal((6, 3)), rng.uniform(0.2, 3.0, (6, 3)))
    w = np.array(base.weights)
    w[:, 1] *= factor  # the same GNURBS: each coordinate is its own rational function
    c = Curve(3, knots, base.control_points, w)
    nurbs = c.to_nurbs()
    u = np.linspace(0, 1, 11)
    assert np.all(np.isfinite(nurbs.weights)) and np.all(nurbs.weights > 0)
    np.testing.assert_allclose(nurbs.evaluate(u), base.evaluate(u), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize(
    ("method", "arg", "error"),
    [
        ("translate", [np.nan, 0.0], ParameterError),
        ("translate", [np.inf, 0.0], ParameterError),
        ("translate", [1.0, 2.0, 3.0], ShapeError),
        ("translate", [1j, 0.0], ParameterError),
        ("scale", [np.nan, 1.0], ParameterError),
        ("scale", np.inf, ParameterError),
        ("transform", [[np.nan, 0.0], [0.0, 1.0]], ShapeError),
    ],
)
def test_affine_maps_refuse_non_finite_and_wrong_arguments(method, arg, error):
    with pytest.raises(error):
        getattr(PARABOLA, method)(arg)


def test_affine_map_overflow_is_an_error_not_inf():
    c = Curve(1, [0, 0, 1, 1], [[1e300, 0.0], [1.0, 1.0]])
    with pytest.raises(ControlPointError, match="scale overflows float64"):
        c.scale(1e10)
    assert c.translate([1.0, 2.0]).control_points.tolist() == [[1e300, 2.0], [2.0, 3.0]]


@pytest.mark.parametrize(
    ("kwargs", "error", "pattern"),
    [
        ({"control_points": [[0.0, 1j], [1.0, 1.0]]}, ControlPointError, "must be real numbers"),
        ({"knots": [0, 0, 1j, 1]}, KnotVectorError, "must be real numbers"),
        ({"weights": [1.0, 1 + 1j]}, WeightError, "must be real numbers"),
        (
            {"weights": [1e307, 1.0], "control_points": [[100.0, 0.0], [1.0, 1.0]]},
            WeightError,
            "overflows float64",
        ),
    ],
)
def test_complex_and_overflowing_inputs_are_refused(kwargs, error, pattern):
    args = {"knots": [0, 0, 1, 1], "control_points": [[0.0, 0.0], [1.0, 1.0]], "weights": None}
    args.update(kwargs)
    with pytest.raises(error, match=pattern):
        Curve(1, args["knots"], args["control_points"], args["weights"])


# ---------------------------------------------------------------- item 6: work limits
def test_derivative_order_above_the_degree_is_zero_and_bounded():
    d = PARABOLA.derivatives([0.25], 40)
    assert d.shape == (41, 1, 2)
    np.testing.assert_array_equal(d[3:], 0.0)
    np.testing.assert_allclose(d[2, 0], [0.0, -4.0])  # C'' of the parabola by hand
    traced = jax.jit(lambda c: c.derivatives(jnp.array([0.25]), 40))(PARABOLA)
    np.testing.assert_array_equal(np.asarray(traced), d)
    with pytest.raises(ParameterError, match=r"n_derivs must be <= 64 \(MAX_DERIVATIVE_ORDER"):
        PARABOLA.derivatives([0.25], 10**9)


@pytest.mark.parametrize(
    ("call", "pattern"),
    [
        (lambda: PARABOLA.elevate_degree(10**6), r"times must be <= 64 \(MAX_ELEVATION"),
        (lambda: PARABOLA.insert_knot(0.5, 10**9), "times must be <= 3"),
        (lambda: PARABOLA.refine(np.full(10**8 + 1, 0.5)), "exceed MAX_GRID_POINTS"),
    ],
)
def test_work_arguments_are_checked_before_allocation(call, pattern):
    with pytest.raises(ParameterError, match=pattern):
        call()


# ---------------------------------------------------------------- item 7: bare exceptions
@pytest.mark.parametrize(
    ("call", "error", "pattern"),
    [
        (lambda: PARABOLA.evaluate(["a"]), ParameterError, "^u must be an array of real numbers"),
        (lambda: PARABOLA.evaluate([0.5j]), ParameterError, "^u must be real numbers"),
        (lambda: PARABOLA.insert_knot([0.5]), ParameterError, "^u must be a real number"),
        (lambda: PARABOLA.insert_knot("0.5"), ParameterError, "^u must be a real number"),
        (lambda: PARABOLA.insert_knot(None), ParameterError, "^u must be a real number"),
        (lambda: PARABOLA.refine([1j]), ParameterError, "^new_knots must be real numbers"),
        (lambda: PARABOLA.split(1j), ParameterError, "^u must be real numbers"),
        (
            lambda: PARABOLA.insert_knot(-1.0),
            ParameterError,
            r"^u must lie in the domain \[0.0, 1.0\]: got u=-1.0$",
        ),
        (
            lambda: PARABOLA.split(0.0),
            ParameterError,
            r"^u must lie strictly inside the domain \(0.0, 1.0\): got u=0.0$",
        ),
        (lambda: PARABOLA.reparameterize((0.0, 1j)), KnotVectorError, "must be real numbers"),
        (lambda: PARABOLA.curvature([0.5j]), ParameterError, "^u must be real numbers"),
    ],
)
def test_public_methods_raise_gnurbs_errors_naming_the_argument(call, error, pattern):
    with pytest.raises(error, match=pattern):
        call()


def test_curvature_where_the_speed_vanishes_is_an_error():
    line = Curve(1, [0, 0, 1, 1], [[0.0], [0.0]])
    with pytest.raises(ParameterError, match="speed vanishes"):
        line.curvature([0.5])


# ------------------------------------- item 5: derivatives and curvature of extreme valid input
NEAR = [0, 0, 0, 0, 0.5, 0.5 + 2**-52, 0.5 + 2**-51, 1, 1, 1, 1]  # near-duplicate knots
P7 = np.random.default_rng(5).standard_normal((7, 2))
AT = np.array([0.5 + 2**-52, 0.25])


def test_huge_coordinates_over_near_duplicate_knots_give_exact_derivatives_or_an_error():
    small, big = Curve(3, NEAR, P7), Curve(3, NEAR, np.ldexp(P7, 960))
    d = big.derivatives(AT, 2)  # |d2| ~ 2**(960 + 56): finite
    np.testing.assert_array_equal(d, np.ldexp(small.derivatives(AT, 2), 960))  # linear in P
    with pytest.raises(
        gnurbs.OperationError, match=r"d\^3/du\^3 at u=0\.5000000000000002 is outside"
    ):
        big.derivatives(AT, 3)  # |d3| ~ 2**(960 + 108): beyond float64 (was inf)


def test_huge_weights_over_near_duplicate_knots_leave_the_derivatives_unchanged():
    w = np.random.default_rng(6).uniform(1, 2, 7)
    ref = Curve(3, NEAR, P7, w).derivatives(AT, 3)
    for e in (1000, -1000):  # a common factor of the weights leaves a NURBS unchanged
        np.testing.assert_array_equal(Curve(3, NEAR, P7, np.ldexp(w, e)).derivatives(AT, 3), ref)
    g = np.c_[np.ldexp(w, 1000), w]  # GNURBS: one column scaled
    np.testing.assert_array_equal(Curve(3, NEAR, P7, g).derivatives(AT, 3), ref)


@pytest.mark.parametrize("r", [1e-150, 1e150, 2.0**-1000, 2.0**1000])
def test_circle_and_sphere_curvature_at_extreme_radii(r):
    """Closed forms: kappa = 1/r, K = 1/r^2, H = -1/r (was NaN: |C'|^2 under/overflowed)."""
    u = np.array([0.1, 0.3, 0.8])
    np.testing.assert_allclose(gnurbs.circle([0, 0], r).curvature(u), 1 / r, rtol=1e-14)
    s = gnurbs.sphere([0, 0, 0], r)
    v = np.array([0.2, 0.45, 0.7])
    with np.errstate(over="ignore", divide="ignore"):  # 1/r^2 of 2**-1000 overflows: the point
        k_exact = 1 / np.float64(r) ** 2
    if np.isfinite(k_exact):
        np.testing.assert_allclose(s.gaussian_curvature(u, v), k_exact, rtol=1e-13)
    else:
        with pytest.raises(gnurbs.OperationError, match="Gaussian curvature is outside"):
            s.gaussian_curvature(u, v)
    np.testing.assert_allclose(s.mean_curvature(u, v), -1 / r, rtol=1e-13)
    # k1,2 = H +- sqrt(H^2 - K): H^2 - K = 0 on a sphere, so sqrt(rounding) ~ 1e-8 |H| at any r
    np.testing.assert_allclose(s.principal_curvatures(u, v), -1 / r, rtol=1e-7)
    n = s.normal(u, v)
    np.testing.assert_allclose(n, s.evaluate(u, v) / r, atol=1e-14)  # outward (H < 0)


@pytest.mark.parametrize("e", [-1000, 1000])
def test_curvature_and_frames_do_not_depend_on_the_parameter_scale(e):
    """A knot vector times 2**e is the same curve: equal curvature, torsion, frames."""
    rng = np.random.default_rng(7)
    kn = np.array([0, 0, 0, 0, 0.4, 1, 1, 1, 1.0])
    pts, w = rng.standard_normal((5, 3)), rng.uniform(1, 2, 5)
    u = np.array([0.3, 0.7])
    ref, c = Curve(3, kn, pts, w), Curve(3, np.ldexp(kn, e), pts, w)
    for name in ("curvature", "torsion", "tangent", "normal", "binormal"):
        got, want = getattr(c, name)(np.ldexp(u, e)), getattr(ref, name)(u)
        np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-15, err_msg=name)
    d, d_ref = c.derivatives(np.ldexp(u, e), 1), ref.derivatives(u, 1)
    np.testing.assert_array_equal(d, np.ldexp(d_ref, [[[0]], [[-e]]]))  # dC/du scales by 2**-e
    if e < 0:  # d2 = 2**2000 d2_ref exists only beyond float64: an error, not inf
        with pytest.raises(gnurbs.OperationError, match="d\\^2/du\\^2 at u=.* is outside"):
            c.derivatives(np.ldexp(u, e), 2)


def test_surface_derivative_overflow_names_u_and_v():
    g = 2.0**-52
    s = Surface(
        (2, 2),
        ([0, 0, 0, 0.5, 0.5 + g, 1, 1, 1], [0, 0, 0, 1, 1, 1]),
        np.ldexp(np.random.default_rng(8).standard_normal((5, 3, 3)), 1000),
    )
    assert np.isfinite(s.derivatives([0.5 + g / 2], [0.5], 1)).all()
    with pytest.raises(gnurbs.OperationError, match=r"d\^2/du\^2 at u=0\.5000000000000001, v=0\.5"):
        s.derivatives([0.5 + g / 2], [0.5], 2)
    with pytest.raises(gnurbs.OperationError, match=r"at u=0\.5000000000000001, v=0\.25"):
        s.derivatives_grid([0.5 + g / 2], [0.25], 2)


def test_exact_derivative_orders_are_bounded_before_any_work():
    """A B-spline's hodographs end at the zero curve (degree + 1 steps, not 10**9); a rational
    derivative doubles the degree per order, so its order is checked (was a hang)."""
    zero = PARABOLA.derivative(10**9)
    assert zero.degree == 0 and np.all(zero.control_points == 0)
    arc = Curve(2, [0, 0, 0, 1, 1, 1], [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], [1, 0.5**0.5, 1])
    with pytest.raises(ParameterError, match=r"<= 256 \(MAX_RESULT_DEGREE.*got 1000000000"):
        arc.derivative(10**9)
    assert arc.derivative(7).degree == 256  # 2 * 2**7, the limit itself
    with pytest.raises(ParameterError, match="MAX_RESULT_DEGREE.*got u=1000000000, v=0"):
        gnurbs.sphere([0, 0, 0], 1.0).derivative(10**9, 0)


@pytest.mark.parametrize(
    "call, error, pattern",
    [
        (lambda: gnurbs.io.load(None), gnurbs.FormatError, "path must be a str or os.PathLike"),
        (lambda: gnurbs.io.read(3), gnurbs.FormatError, "got int 3"),
        (lambda: gnurbs.io.json.load(None), gnurbs.SchemaError, "path must be"),
        (lambda: gnurbs.io.save(PARABOLA, None), gnurbs.FormatError, "got NoneType"),
        (lambda: gnurbs.io.json.save(PARABOLA, 1.5), ParameterError, "got float 1.5"),
        (lambda: gnurbs.io.loads("{}", max_bytes=None), gnurbs.SchemaError, "max_bytes must"),
        (lambda: gnurbs.io.loads("{}", max_numbers=-1), gnurbs.SchemaError, "max_numbers must"),
        (
            lambda: gnurbs.io.save(gnurbs.sphere([0, 0, 0], 1.0), "s.stl", sag="x"),
            gnurbs.FormatError,
            "sag must be a real number",
        ),
        (
            lambda: gnurbs.io.save(gnurbs.sphere([0, 0, 0], 1.0), "s.stl", max_edge=-1.0),
            gnurbs.FormatError,
            "max_edge must be > 0.0",
        ),
    ],
)
def test_io_entry_points_name_wrong_arguments(call, error, pattern):
    """Were TypeError / ValueError / bare numpy errors (issue 13 item 7, io)."""
    with pytest.raises(error, match=pattern):
        call()


@pytest.mark.parametrize(
    "call, error, pattern",
    [
        (lambda: gnurbs.toolkit.project_curve(PARABOLA, "x"), ParameterError, "points must be"),
        (lambda: gnurbs.toolkit.project_curve(PARABOLA, np.zeros((0, 2))), ShapeError, "m >= 1"),
        (lambda: gnurbs.toolkit.curve_parameters([[0.0, 1j]]), ParameterError, "points must be"),
        (
            lambda: gnurbs.toolkit.interpolate([[0, 0], [1, "a"], [2, 0]], 2),
            ParameterError,
            "points",
        ),
        (lambda: gnurbs.toolkit.parameter_at_length(PARABOLA, 1j), ParameterError, "s must be"),
        (lambda: gnurbs.toolkit.equally_spaced(PARABOLA, 10**9), ParameterError, "MAX_GRID_POINTS"),
    ],
)
def test_toolkit_entry_points_name_wrong_arguments(call, error, pattern):
    """Were ValueError/TypeError from numpy, IndexError, MemoryError (issue 13 item 7, toolkit)."""
    with pytest.raises(error, match=pattern):
        call()


@pytest.mark.parametrize(
    "call, error, pattern",
    [
        (lambda: gnurbs.io.dumps(None), gnurbs.ArgumentTypeError, "document: cannot serialize"),
        (lambda: gnurbs.toolkit.derivative_curve(None), gnurbs.ArgumentTypeError, "curve must be"),
        (lambda: gnurbs.toolkit.derivative_curve("x"), gnurbs.ArgumentTypeError, "got str 'x'"),
        (lambda: gnurbs.toolkit.interpolation_knots("x", 2), ParameterError, "params must be"),
        (lambda: gnurbs.toolkit.interpolation_knots([0, 1, 0.5], 2), ParameterError, "decreas"),
        (lambda: gnurbs.toolkit.interpolation_knots([0, np.nan, 1], 2), ParameterError, "finite"),
        (lambda: gnurbs.toolkit.interpolation_knots(np.eye(3), 2), ParameterError, "axes"),
        (lambda: gnurbs.toolkit.approximation_knots([0, 1, 0, 1], 1, 3), ParameterError, "decr"),
        (lambda: PARABOLA.arc_length("x"), ParameterError, "a must be a real number: got str"),
        (lambda: PARABOLA.arc_length(0.0, 1j), ParameterError, "b must be a real number"),
        (lambda: PARABOLA.arc_length([0.5]), ParameterError, "a must be a real number"),
        (lambda: PARABOLA.arc_length(n_gauss=10**9), ParameterError, "MAX_QUADRATURE_POINTS"),
        (lambda: PARABOLA.arc_length(rtol=float("nan")), ParameterError, "rtol must be a finite"),
        (lambda: gnurbs.revolve(None), gnurbs.ArgumentTypeError, "profile must be"),
    ],
)
def test_leftover_bare_errors_are_gnurbs_errors(call, error, pattern):
    """Were TypeError, AttributeError, numpy ValueError or a silent result (issue 13 item 7)."""
    with pytest.raises(error, match=pattern):
        call()


def test_argument_type_error_is_both_a_value_and_a_type_error():
    assert issubclass(gnurbs.ArgumentTypeError, gnurbs.GnurbsError)
    assert issubclass(gnurbs.ArgumentTypeError, ValueError)
    assert issubclass(gnurbs.ArgumentTypeError, TypeError)  # older `except TypeError` still holds


def test_arc_length_takes_a_zero_dimensional_array():
    # The parabola x(t) = 2t, y(t) = 2t(1 - t) has speed 2 sqrt(1 + (1 - 2t)^2);
    # its length is sqrt(2) + asinh(1) (closed form), half of it up to t = 0.5 by symmetry.
    full = np.sqrt(2.0) + np.arcsinh(1.0)
    assert PARABOLA.arc_length(np.array(0.0), np.array(0.5)) == pytest.approx(full / 2, rel=1e-12)


def test_fit_curve_with_the_smallest_tolerance_interpolates():
    pts = np.random.default_rng(9).standard_normal((10, 2))
    res = gnurbs.toolkit.fit_curve(pts, tolerance=5e-324)  # was OverflowError (err / tol = inf)
    assert res.max_error <= 1e-12  # the interpolant: through every point


# ---------------------------------------------------------------- item 9: commands that lose work
def test_convert_refuses_to_overwrite_its_input(tmp_path, capsys):
    g = Curve(1, [0, 0, 1, 1], [[0.0, 1.0], [2.0, 3.0]], [[1.0, 2.0], [3.0, 0.5]])
    p = gnurbs.io.save(g, tmp_path / "a.json")
    before = p.read_bytes()
    assert main(["convert", str(p), str(p)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "refusing to overwrite it (pass --force)" in err[0]
    assert p.read_bytes() == before
    assert main(["convert", str(p), str(tmp_path / "." / "a.json")]) == 1  # the same file
    assert main(["convert", "--force", str(p), str(p)]) == 0
    assert not gnurbs.io.load(p).is_gnurbs  # converted in place when asked


def _failing_writer(tmp):
    tmp.write_bytes(b"half a file")
    raise OSError("disk full")


def test_a_failing_write_leaves_the_old_file_and_no_temporary(tmp_path):
    p = atomic_write(tmp_path / "r.json", "old\n")
    for data in (_failing_writer, lambda tmp: None):  # raises / writes nothing
        with pytest.raises((OSError, gnurbs.GnurbsError)):
            atomic_write(p, data)
        assert p.read_text() == "old\n"
        assert [x.name for x in tmp_path.iterdir()] == ["r.json"]


def test_atomic_write_keeps_the_mode_or_applies_the_umask(tmp_path):
    old = os.umask(0o027)
    try:
        new = atomic_write(tmp_path / "new.txt", b"x")
        assert stat.S_IMODE(new.stat().st_mode) == 0o640  # 0o666 & ~umask, as open() gives
        os.chmod(new, 0o604)
        atomic_write(new, "y")
        assert stat.S_IMODE(new.stat().st_mode) == 0o604 and new.read_text() == "y"
    finally:
        os.umask(old)
    link = tmp_path / "link.txt"
    link.symlink_to(new)
    atomic_write(link, "z")  # the link stays a link; its target is replaced
    assert link.is_symlink() and new.read_text() == "z"


def test_every_file_writer_goes_through_atomic_write():
    """No direct file writes in src/gnurbs outside gnurbs._guards (figures, reports, CAD, JSON)."""
    src = Path(gnurbs.__file__).parent
    direct = re.compile(r"\.savefig\(|\.write_(text|bytes)\(|open\([^)]*[\"'][wax]b?[\"']")
    found = [
        f"{f.relative_to(src)}:{i}: {line.strip()}"
        for f in sorted(src.rglob("*.py"))
        if f.name != "_guards.py"
        for i, line in enumerate(f.read_text().splitlines(), 1)
        if direct.search(line) and "tmp" not in line
    ]
    assert found == []


def test_a_failing_figure_write_keeps_the_old_png(tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    from gnurbs.plotting import save_curve_png

    p = save_curve_png(PARABOLA, tmp_path / "c.png", resolution=8, dpi=20)
    before = p.read_bytes()
    assert before[:8] == b"\x89PNG\r\n\x1a\n"
    monkeypatch.setattr(Figure, "savefig", lambda self, path, **kw: _failing_writer(Path(path)))
    with pytest.raises(OSError, match="disk full"):
        save_curve_png(PARABOLA, p, resolution=8, dpi=20)
    assert p.read_bytes() == before and [x.name for x in tmp_path.iterdir()] == ["c.png"]


def test_a_failing_cad_write_keeps_the_old_file(tmp_path, monkeypatch):
    p = gnurbs.io.save(PARABOLA, tmp_path / "c.igs")  # written by gnurbs itself (no library)
    before = p.read_bytes()
    monkeypatch.setattr(os, "replace", lambda a, b: _failing_writer(Path(a)))
    with pytest.raises(OSError, match="disk full"):
        gnurbs.io.iges.write([PARABOLA.translate([1.0, 0.0])], p)  # the module's own writer
    assert p.read_bytes() == before and [x.name for x in tmp_path.iterdir()] == ["c.igs"]


# ---------------------------------------------------------------- docs/limits.md matches the code
def _documented_limits() -> dict[str, int]:
    text = (Path(__file__).resolve().parents[1] / "docs" / "limits.md").read_text()
    out = {}
    for name, base, exp in re.findall(r"^\| `(MAX_[A-Z_]+)` \| (\d+)(?:\^(\d+))?", text, re.M):
        out[name] = int(base) ** int(exp) if exp else int(base)
    return out


def test_every_limit_constant_is_documented_with_its_default():
    """Each ``MAX_*`` constant of the library has a row in docs/limits.md with its value."""
    import importlib

    modules = [
        "gnurbs._guards",
        "gnurbs.io.json",
        "gnurbs.energy.measure",
        "gnurbs.optimize.checks",
    ]
    found = {}
    for m in modules:
        mod = importlib.import_module(m)
        consts = {k: v for k, v in vars(mod).items() if k.startswith("MAX_") and type(v) is int}
        found.update(consts)
    documented = _documented_limits()
    assert set(found) <= set(documented), sorted(set(found) - set(documented))
    for name, value in found.items():
        assert documented[name] == value, (name, documented[name], value)


# ---------------------------------------------------------------- keyword-only options (issue 15.3)
def test_surface_knot_options_are_keyword_only_with_a_deprecation_path():
    s = gnurbs.sphere([0, 0, 0], 1.0)
    new = s.insert_knot(u=0.3, times=2)
    with pytest.warns(DeprecationWarning, match=r"passing times to Surface.insert_knot"):
        old = s.insert_knot(0.3, None, 2)
    assert old.allclose(new, atol=0) and old.n_ctrl == (s.n_ctrl[0] + 2, s.n_ctrl[1])
    with pytest.warns(DeprecationWarning, match=r"passing times, tol to Surface.remove_knot"):
        back = new.remove_knot(0.3, None, 2, 1e-9)
    assert back.n_ctrl == s.n_ctrl  # the two inserted copies leave again (inserted, so exact)
    with pytest.raises(ParameterError, match="got times twice"):
        s.insert_knot(0.3, None, 2, times=2)
    with pytest.raises(ParameterError, match="at most 2 positional"):
        s.insert_knot(0.3, None, 2, 3)


def test_curve_remove_knot_tol_is_keyword_only_with_a_deprecation_path():
    c = gnurbs.circle([0, 0], 1.0)
    twice = c.insert_knot(0.3, 2)
    with pytest.warns(DeprecationWarning, match=r"passing tol to Curve.remove_knot"):
        old, n_old = twice.remove_knot(0.3, 2, 1e-9, return_count=True)
    new, n_new = twice.remove_knot(0.3, 2, tol=1e-9, return_count=True)
    # the two inserted copies leave again, by either call: the circle's own net comes back
    assert n_old == n_new == 2 and old.n_ctrl == new.n_ctrl == c.n_ctrl
    assert np.array_equal(np.asarray(old.control_points), np.asarray(new.control_points))
    with pytest.raises(ParameterError, match="got tol twice"):
        twice.remove_knot(0.3, 2, 1e-9, tol=1e-9)
    with pytest.raises(ParameterError, match="at most 2 positional"):
        twice.remove_knot(0.3, 2, 1e-9, 5)


# ------------------------------------------------------------ found by tests/fuzz/test_fuzz_api.py
_K = [0, 0, 0, 0.5, 1, 1, 1]


@pytest.mark.parametrize(
    "call, error, pattern",
    [
        # were MemoryError / numpy "Maximum allowed size" (unbounded counts)
        (lambda: gnurbs.circle([0, 0], 1.0, n_arcs=10**9), ParameterError, "MAX_GRID_POINTS"),
        (lambda: gnurbs.quarter_circle(n_spans=10**9), ParameterError, "MAX_GRID_POINTS"),
        (lambda: gnurbs.knots.clamped([0.5], 10**9), gnurbs.DegreeError, "MAX_GRID_POINTS"),
        (lambda: gnurbs.knots.clamped_uniform(10**9, 2), KnotVectorError, "MAX_GRID_POINTS"),
        (lambda: gnurbs.knots.uniform_parameters(10**30), ParameterError, "MAX_GRID_POINTS"),
        # were hangs (a loop over 10**9 derivative rows / a 10**9-degree table)
        (
            lambda: gnurbs.basis.basis_derivatives(_K, 2, [0.5], 10**9),
            ParameterError,
            "MAX_DERIVATIVE_ORDER",
        ),
        (lambda: gnurbs.basis.bernstein(10**9, [0.5]), gnurbs.DegreeError, "MAX_RESULT_DEGREE"),
        # were AttributeError / TypeError / IndexError
        (lambda: gnurbs.make_periodic(None), gnurbs.ArgumentTypeError, "geometry must be"),
        (
            lambda: gnurbs.make_periodic(gnurbs.circle([0, 0], 1.0), continuity="x"),
            ParameterError,
            "continuity must be an integer",
        ),
        (lambda: gnurbs.lift("x", [1.0]), gnurbs.ArgumentTypeError, "base must be a gnurbs.Curve"),
        (lambda: gnurbs.lift_surface(None, [1.0]), gnurbs.ArgumentTypeError, "base must be"),
        (lambda: gnurbs.quarter_circle("x"), ParameterError, "radius must be a real number"),
        (
            lambda: gnurbs.periodic_surface(None, np.zeros((4, 4, 3))),
            ShapeError,
            "degrees must be a pair",
        ),
        (lambda: gnurbs.knots.domain(None, 2), KnotVectorError, "knots must be an array"),
        (lambda: gnurbs.knots.domain(_K, None), gnurbs.DegreeError, "degree"),
        (lambda: gnurbs.knots.breakpoints("x", 2), KnotVectorError, "knots must be"),
        (lambda: gnurbs.knots.multiplicity(_K, 1j), KnotVectorError, "u must be a real number"),
        (lambda: gnurbs.knots.is_periodic(_K, "x"), gnurbs.DegreeError, "degree"),
        (lambda: gnurbs.knots.knot_gap_floor(_K, 2, None), ParameterError, "knot_gap must be"),
        (lambda: gnurbs.knots.periodic_knots("x", 2), KnotVectorError, "n_unique must be"),
        (lambda: gnurbs.knots.wrap_parameters([0.5], np.array(0.5)), KnotVectorError, "pair"),
        (lambda: gnurbs.knots.chord_length_parameters("x"), ParameterError, "points must be"),
        (lambda: gnurbs.knots.greville([1, 0, 0, 1], 1), KnotVectorError, "non-decreasing"),
        (lambda: gnurbs.basis.check_parameters([0.5], None), ParameterError, "domain must be"),
        (lambda: PARABOLA.allclose(PARABOLA, atol="x"), ParameterError, "atol must be"),
        (lambda: PARABOLA.add_coordinate(["x"] * 3), ControlPointError, "values must be"),
        (
            lambda: gnurbs.sphere([0, 0, 0], 1.0).reverse(u=np.zeros(3)),
            ParameterError,
            "u must be True or False",
        ),
        (lambda: gnurbs.properties.weight_support(None, 1), gnurbs.ArgumentTypeError, "curve"),
        (lambda: gnurbs.properties.as_nurbs("x"), gnurbs.ArgumentTypeError, "curve must be"),
        (lambda: gnurbs.fit.fit_linear(None, [0.5], [1.0]), gnurbs.ArgumentTypeError, "base"),
        (lambda: gnurbs.fit.rational_design_matrix("x", [0.5]), gnurbs.ArgumentTypeError, "base"),
        (
            lambda: gnurbs.fit.surface_design_matrix(None, [0.5], [0.5]),
            gnurbs.ArgumentTypeError,
            "base must be a gnurbs.Surface",
        ),
        (
            lambda: gnurbs.fit.relative_l2_error(None, lambda u: u),
            gnurbs.ArgumentTypeError,
            "fitted must be",
        ),
    ],
)
def test_sweep_findings_are_gnurbs_errors(call, error, pattern):
    """Each was a bare exception, a hang or a MemoryError on main before this change."""
    with pytest.raises(error, match=pattern):
        call()


_PTS = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.5], [3.0, 2.0], [4.0, 1.0], [5.0, 0.0]])
_GRID = np.array([[[i, j, np.sin(i + j)] for j in range(5)] for i in range(5)], dtype=float)
_LINE = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0], [1.0]])


@pytest.mark.parametrize(
    "call, error, pattern",
    [
        # were TypeError / ValueError from unpacking or int() (issue 13 item 7, toolkit)
        (
            lambda: gnurbs.interpolate_surface(_GRID, 3),
            gnurbs.DegreeError,
            r"degrees must be a pair of integers: got int 3",
        ),
        (
            lambda: gnurbs.approximate_surface(_GRID, (2, 2), n_ctrl=(4, 4.5)),
            ParameterError,
            r"n_ctrl\[1\] must be an integer: got float 4.5",
        ),
        (
            lambda: gnurbs.toolkit.fit_surface(_GRID, [], tolerance=0.1),
            gnurbs.DegreeError,
            "degrees must be a pair",
        ),
        # was "unhashable type: 'list'"
        (lambda: gnurbs.toolkit.curve_parameters(_PTS, ["chord"]), ParameterError, "got list"),
        (
            lambda: gnurbs.toolkit.periodic_knots_from_breaks([0, 0.5, 0.5, 1], 1),
            KnotVectorError,
            r"breaks must be increasing: breaks\[1\]=0.5 >= breaks\[2\]=0.5",
        ),
        (
            lambda: gnurbs.toolkit.periodic_knots_from_breaks([1j, 1.0], 1),
            KnotVectorError,
            "breaks must be real numbers",
        ),
        # were AttributeError ('NoneType' object has no attribute 'dim' / 'domain')
        (
            lambda: gnurbs.toolkit.project_curve(None, _PTS),
            gnurbs.ArgumentTypeError,
            "curve must be a gnurbs.Curve: got NoneType None",
        ),
        (
            lambda: gnurbs.toolkit.invert_surface("x", [[0.0, 0.0, 0.0]]),
            gnurbs.ArgumentTypeError,
            "surface must be a gnurbs.Surface: got str 'x'",
        ),
        (
            lambda: gnurbs.toolkit.arc_length_parameterization(PARABOLA, tolerance="x"),
            ParameterError,
            "tolerance must be a real number",
        ),
        (
            lambda: gnurbs.toolkit.parameter_at_length(PARABOLA, [0.5], n_sub=10**9),
            ParameterError,
            r"n_sub must be <= 1024 \(MAX_SUBDIVISIONS",
        ),
        (
            lambda: gnurbs.toolkit.correct_parameters(PARABOLA, _PTS[:3], [0.0, 1.0]),
            ShapeError,
            r"parameters must have shape \(3,\)",
        ),
        # fit: numpy ValueError / TypeError from np.asarray(float), MemoryError at q=10**9
        (
            lambda: gnurbs.fit.fit_linear(_LINE, ["x"], [1.0]),
            ParameterError,
            "u must be an array of real numbers",
        ),
        (lambda: gnurbs.fit.fit_ma(None, [0.5], [1.0]), gnurbs.ArgumentTypeError, "base"),
        (
            lambda: gnurbs.fit.elevation_operator(_LINE, 10**9),
            ParameterError,
            r"q must be <= 64 \(MAX_ELEVATION.*got 1000000000",
        ),
        (
            lambda: gnurbs.fit.surface_design_matrix(
                gnurbs.Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), np.zeros((2, 2, 1))),
                [0.1, 0.2, 0.3],
                [0.5, 0.5],
            ),
            ShapeError,
            "u and v must have one equal length: 3 != 2",
        ),
        (
            lambda: gnurbs.fit.relative_l2_error(_LINE, lambda u: np.ones(len(u))),
            ShapeError,
            "fitted must have base coordinates and a height",
        ),
        (
            lambda: gnurbs.fit.relative_l2_error(PARABOLA, "x"),
            gnurbs.ArgumentTypeError,
            "exact must be callable",
        ),
        (
            lambda: gnurbs.fit.relative_l2_error(PARABOLA, lambda u: u, n_gauss=10**9),
            ParameterError,
            "MAX_QUADRATURE_POINTS",
        ),
        (
            lambda: gnurbs.fit.relative_l2_error(PARABOLA, lambda u: np.ones(3)),
            ShapeError,
            "exact must return one value per node",
        ),
    ],
)
def test_toolkit_and_fit_sweep_findings_are_gnurbs_errors(call, error, pattern):
    """Each was a bare exception or a MemoryError on main before this change."""
    with pytest.raises(error, match=pattern):
        call()


def test_an_integer_tolerance_past_float64_ufuncs_is_its_float():
    """``tolerance=10**30`` (a Python int numpy cannot take) was a TypeError; now it is 1e30."""
    a = gnurbs.toolkit.fit_curve(_PTS, 2, tolerance=10**30).geometry
    b = gnurbs.toolkit.fit_curve(_PTS, 2, tolerance=1e30).geometry
    assert a.allclose(b, atol=0)
    # any fit meets 1e30: the fewest control points, degree + 1 (one Bezier piece)
    assert a.n_ctrl == 3


@pytest.mark.parametrize(
    "call, pattern",
    [
        (
            lambda: gnurbs.properties.in_bounding_boxes(PARABOLA, np.array(0.5)),
            "u must have 1 axes",
        ),
        (lambda: gnurbs.properties.in_bounding_boxes(PARABOLA, [1.5]), "u must lie in the domain"),
        (lambda: gnurbs.properties.in_convex_hull(PARABOLA, ["x"]), "u must be an array"),
        (lambda: gnurbs.properties.in_convex_hull(PARABOLA, [0.5], atol=None), "atol must be"),
        (lambda: gnurbs.properties.weight_support(PARABOLA, None), "index must be an integer"),
    ],
)
def test_properties_check_their_arguments(call, pattern):
    """Were numpy AxisError, ValueError and TypeError (found by the API sweep)."""
    with pytest.raises(ParameterError, match=pattern):
        call()


def test_toolkit_work_arguments_are_bounded_before_any_allocation() -> None:
    """Projection sample counts and iteration limits, the fits' rounds: checked up front
    (before: a huge ``n_samples`` allocated the start grid, ``max_rounds`` / ``max_iter`` were
    read with ``int()``), and an arc-length parameterization that misses its tolerance says so
    (before: the last fit was returned without a word)."""
    from gnurbs.toolkit import arclength, project
    from gnurbs.toolkit.approximate import fit_curve
    from gnurbs.toolkit.approximate_surface import fit_surface

    c = gnurbs.circle([0.0, 0.0], 1.0)
    s = gnurbs.sphere([0.0, 0.0, 0.0], 1.0)
    with pytest.raises(ParameterError, match="n_samples=100000 gives"):
        project.project_surface(s, [[0.0, 0.0, 2.0]], n_samples=10**5)
    with pytest.raises(ParameterError, match="max_iter must be <= 10000000"):
        project.project_curve(c, [[2.0, 0.0]], max_iter=10**12)
    with pytest.raises(ParameterError, match="max_iter must be an integer"):
        project.refine_curve_parameters(c, [[2.0, 0.0]], [0.1], max_iter=2.5)
    x = c.evaluate(np.linspace(0.0, 1.0, 40))[:-1]
    with pytest.raises(ParameterError, match="max_rounds must be <= 10000000"):
        fit_curve(x, 3, tolerance=1e-3, knot_placement="insert", max_rounds=10**9)
    with pytest.raises(ParameterError, match="correction_iterations must be >= 0"):
        fit_curve(x, 3, tolerance=1e-3, correction_iterations=-1)
    g = np.stack(np.meshgrid(np.linspace(0, 1, 8), np.linspace(0, 1, 7), indexing="ij"), -1)
    g = np.concatenate([g, (g[..., :1] * g[..., 1:])], axis=-1)
    with pytest.raises(ParameterError, match="max_rounds must be >= 1"):
        fit_surface(g, (3, 3), tolerance=1e-3, max_rounds=0)
    with pytest.raises(ParameterError, match="not reached by the arc-length parameterization"):
        arclength.arc_length_parameterization(c, tolerance=1e-300, degree=1, n_samples=4)


def test_a_fit_with_one_free_control_point_solves_it() -> None:
    """Fixed ends and one free control point (3 in all): scipy's banded solver refuses the
    1 x 1 system (bare ValueError before); the fit then interpolates 4 samples exactly."""
    from gnurbs.toolkit.approximate import fit_curve

    t = np.linspace(0.0, 1.0, 4)
    x = gnurbs.circle([0.0, 0.0], 1.0).evaluate(t)
    res = fit_curve(x, 1, tolerance=1e-14, parameters=t, correction_iterations=0)
    np.testing.assert_allclose(res.geometry.evaluate(t), x, atol=1e-14)


def test_surface_derivatives_of_no_points_with_a_scalar_partner() -> None:
    """An empty ``u`` paired with a scalar ``v``: an empty result (before: numpy's FutureWarning
    on a broadcast view, an error under warnings-as-errors)."""
    s = gnurbs.sphere([0.0, 0.0, 0.0], 1.0)
    assert s.derivatives([], 0.4, 2).shape == (3, 3, 0, 3)
    assert s.evaluate(0.4, []).shape == (0, 3)


def test_the_functionals_fixed_rule_and_measure_differ_as_documented() -> None:
    """The energy module's docstring: the exact sphere's area by the fixed default rule is off
    by ~8.5e-8 relative; ``energy.measure`` reaches 1e-12 (closed form 4 pi r^2)."""
    from gnurbs import energy

    s = gnurbs.sphere([0.0, 0.0, 0.0], 2.0)
    exact = 16.0 * np.pi
    fixed = abs(float(energy.area(s)) - exact) / exact
    assert 1e-8 < fixed < 1e-7
    m = energy.measure(energy.area, s)
    assert m.converged and abs(m.value - exact) / exact < 1e-12
