"""The gnurbs command line, called in process through main(argv) (one subprocess smoke test)."""

from __future__ import annotations

import json
import re
import struct
import subprocess
import sys

import numpy as np
import pytest

import gnurbs
from gnurbs import Curve, Surface, shapes
from gnurbs import io as gio
from gnurbs.cli import main

R, r = 2.0, 0.5
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(scope="module")
def demo_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo")
    code = main(["demo", "--out", str(out), "--resolution", "21"])
    return out, code


def test_demo_writes_the_exact_torus(demo_dir):
    out, code = demo_dir
    assert code == 0
    torus = gio.load(out / "torus.json")
    assert isinstance(torus, Surface)
    ref = shapes.torus([0.0, 0.0, 0.0], R, r)
    for a, b in [
        *zip(torus.knots, ref.knots, strict=True),
        (torus.control_points, ref.control_points),
        (torus.weights, ref.weights),
    ]:
        assert np.asarray(a).tobytes() == np.asarray(b).tobytes()
    # Independent check: the implicit equation of the torus, (rho - R)^2 + z^2 = r^2.
    rng = np.random.default_rng(7)
    u, v = rng.uniform(0, 1, 200), rng.uniform(0, 1, 200)
    p = torus.evaluate(u, v)
    rho = np.hypot(p[:, 0], p[:, 1])
    np.testing.assert_allclose((rho - R) ** 2 + p[:, 2] ** 2, r**2, rtol=0, atol=1e-14)


def test_demo_writes_a_png(demo_dir):
    out, _ = demo_dir
    data = (out / "torus.png").read_bytes()
    assert data[:8] == PNG_SIGNATURE
    assert data[12:16] == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    assert width > 100 and height > 100
    assert len(data) > 10_000


def test_demo_report(tmp_path, capsys):
    code, out, err = run(capsys, "demo", "--out", str(tmp_path), "--resolution", "5", "--no-png")
    assert code == 0, err
    assert not (tmp_path / "torus.png").exists()
    assert "control net 9 x 9 (81 points)" in out
    assert "bit for bit" in out
    implicit = float(re.search(r"implicit equation .* grid: max (\S+)", out).group(1))
    assert implicit < 1e-13
    lo, hi = (float(x) for x in re.search(r"grid: \[(\S+), (\S+)\] \(exact", out).groups())
    # K = cos(phi) / (r (R + r cos(phi))): extremes at the equators phi = 0, pi, both on the
    # 5 x 5 grid (u = 0 and u = 1/2 are the outer and inner equator).
    assert lo == pytest.approx(-1 / (r * (R - r)), rel=1e-10)
    assert hi == pytest.approx(1 / (r * (R + r)), rel=1e-10)
    err_circle = float(re.search(r"max radius error (\S+)", out).group(1))
    assert err_circle < 1e-14


def test_demo_rejects_bad_radii(tmp_path, capsys):
    code, _, err = run(
        capsys,
        "demo",
        "--out",
        str(tmp_path),
        "--major-radius",
        "1",
        "--minor-radius",
        "2",
        "--no-png",
    )
    assert code == 1
    assert "gnurbs demo: error:" in err and "minor radius < major radius" in err


@pytest.fixture
def files(tmp_path):
    quarter = Curve(2, [0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], [1, 2**-0.5, 1])
    bilinear = Surface(
        (1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]
    )
    gnurbs = Curve(1, [0, 0, 0.5, 1, 1], [[0, 0], [1, 1], [2, 0]], [[1, 2], [1, 1], [3, 1]])
    paths = {
        "quarter": gio.save(quarter, tmp_path / "quarter.json"),
        "bilinear": gio.save(bilinear, tmp_path / "bilinear.json"),
        "gnurbs": gio.save(gnurbs, tmp_path / "gnurbs.json"),
        "many": gio.save([quarter, bilinear], tmp_path / "many.json"),
    }
    return {k: str(v) for k, v in paths.items()}


def test_info_curve(files, capsys):
    code, out, _ = run(capsys, "info", files["quarter"])
    assert code == 0
    lines = out.splitlines()
    assert lines[0].endswith("quarter.json: curve (NURBS)")
    assert "  degree: 2" in lines
    assert "  control points: 3, dim 2" in lines
    assert "  knots: 6 knots, 2 distinct, clamped: 0 (x3), 1 (x3)" in lines
    assert "  domain: [0, 1]" in lines
    assert "  weights: min 0.707106781187, max 1" in lines


def test_info_kinds_and_json(files, capsys):
    code, out, _ = run(capsys, "info", files["gnurbs"], "--json")
    assert code == 0
    item = json.loads(out)["items"][0]
    assert item["kind"] == "GNURBS"
    assert item["degree"] == 1 and item["n_ctrl"] == 3 and item["dim"] == 2
    assert item["domain"] == [0.0, 1.0]
    assert item["weights"] == [1.0, 3.0]
    code, out, _ = run(capsys, "info", files["bilinear"], "--json")
    item = json.loads(out)["items"][0]
    assert item["kind"] == "B-spline" and item["degrees"] == [1, 1] and item["n_ctrl"] == [2, 2]
    assert "weights" not in item
    code, out, _ = run(capsys, "info", files["many"])
    assert code == 0
    assert "many.json [0]: curve (NURBS)" in out and "many.json [1]: surface (B-spline)" in out
    assert "  domain: u [0, 1] x v [0, 1]" in out


def quarter_circle(u: np.ndarray) -> np.ndarray:
    """Rational quadratic Bezier of P&T Ex. 7.1, evaluated from its definition."""
    w1 = 2**-0.5
    b0, b1, b2 = (1 - u) ** 2, 2 * u * (1 - u) * w1, u**2
    den = b0 + b1 + b2
    return np.stack([(b0 + b1) / den, (b1 + b2) / den], axis=-1)


def test_eval_curve_text_and_json(files, capsys):
    code, out, _ = run(capsys, "eval", files["quarter"], "--u", "0", "0.25", "0.5:1:3")
    assert code == 0
    rows = np.array([[float(x) for x in line.split()] for line in out.splitlines()])
    u = np.array([0, 0.25, 0.5, 0.75, 1])
    np.testing.assert_array_equal(rows[:, 0], u)
    np.testing.assert_allclose(rows[:, 1:], quarter_circle(u), rtol=0, atol=1e-15)
    code, out, _ = run(capsys, "eval", files["quarter"], "--u", "0.3", "--json")
    doc = json.loads(out)
    assert doc["u"] == [0.3]
    np.testing.assert_allclose(doc["points"], quarter_circle(np.array([0.3])), rtol=0, atol=1e-15)


def test_eval_surface_paired_and_grid(files, capsys):
    # The bilinear patch is S(u, v) = (u, v, u v).
    code, out, _ = run(
        capsys, "eval", files["bilinear"], "--u", "0.2", "0.6", "--v", "0.5", "--json"
    )
    assert code == 0
    doc = json.loads(out)
    assert doc["u"] == [0.2, 0.6] and doc["v"] == [0.5, 0.5]
    np.testing.assert_allclose(doc["points"], [[0.2, 0.5, 0.1], [0.6, 0.5, 0.3]], atol=1e-15)
    code, out, _ = run(
        capsys, "eval", files["bilinear"], "--u", "0:1:3", "--v", "0.25", "1", "--grid", "--json"
    )
    doc = json.loads(out)
    uu, vv = np.meshgrid([0, 0.5, 1], [0.25, 1], indexing="ij")
    np.testing.assert_allclose(doc["points"], np.stack([uu, vv, uu * vv], -1), atol=1e-15)
    code, out, _ = run(capsys, "eval", files["many"], "--index", "1", "--u", "1", "--v", "1")
    assert code == 0
    assert out.split() == ["1.0", "1.0", "1.0", "1.0", "1.0"]


@pytest.mark.parametrize(
    ("name", "argv", "message"),
    [
        ("bilinear", ["--u", "0.5"], "a surface needs --v"),
        ("quarter", ["--u", "0.5", "--v", "0.5"], "a curve takes --u only"),
        ("quarter", ["--u", "1.5"], "u"),
        ("bilinear", ["--u", "0", "1", "--v", "0", "0.5", "1"], "same number of values"),
        ("many", ["--u", "0.5"], "choose one with --index"),
        ("many", ["--index", "5", "--u", "0.5"], "out of range"),
    ],
)
def test_eval_errors(files, capsys, name, argv, message):
    code, out, err = run(capsys, "eval", files[name], *argv)
    assert code == 1
    assert out == ""
    assert err.startswith("gnurbs eval: error:") and message in err


def test_errors_on_bad_files(tmp_path, capsys):
    code, _, err = run(capsys, "info", str(tmp_path / "missing.json"))
    assert code == 1 and "gnurbs info: error:" in err and "missing.json" in err
    doc = gio.to_document(Curve(1, [0, 0, 1, 1], [[0.0], [1.0]]))
    doc["knots"] = [0, 0, 1, 0.5]
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc), encoding="utf-8")
    code, _, err = run(capsys, "info", str(bad))
    assert code == 1 and "knots: must be non-decreasing" in err


def test_usage_errors_exit_2(files, capsys):
    for argv in (["eval", files["quarter"], "--u", "zero"], ["frobnicate"], []):
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 2
    capsys.readouterr()


def test_console_entry_point_runs(files):
    # A real process: exit code and stdout through `python -m gnurbs.cli`.
    res = subprocess.run(
        [sys.executable, "-m", "gnurbs.cli", "eval", files["quarter"], "--u", "1"],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert res.returncode == 0, res.stderr
    assert res.stdout.split() == ["1.0", "0.0", "1.0"]


def test_convert_writes_the_exact_nurbs(tmp_path, capsys):
    import gnurbs
    from gnurbs import io
    from gnurbs.cli import main

    g = gnurbs.lift(
        gnurbs.quarter_circle(2.0, degree=3, n_spans=4),
        np.linspace(0, 1, 7),
        height_weights=np.linspace(1, 3, 7),
    )
    src, dst = tmp_path / "g.json", tmp_path / "n.json"
    io.save(g, src)
    assert main(["convert", str(src), str(dst)]) == 0
    assert "GNURBS -> NURBS, degree 3 -> 6" in capsys.readouterr().out
    n = io.load(dst)
    assert not n.is_gnurbs and n.degree == 6
    u = np.linspace(0, 1, 101)
    # independent check: the GNURBS coordinates as classic NURBS (eq. 8-9)
    from scipy.interpolate import BSpline

    k, cp, w = np.asarray(g.knots), np.asarray(g.control_points), np.asarray(g.weights)
    uu = np.minimum(u, np.nextafter(1.0, 0))
    ref = np.stack(
        [BSpline(k, cp[:, d] * w[:, d], 3)(uu) / BSpline(k, w[:, d], 3)(uu) for d in range(3)], 1
    )
    np.testing.assert_allclose(n.evaluate(u), ref, rtol=0, atol=1e-12)


def test_convert_and_info_across_formats(tmp_path, capsys):
    """gnurbs convert between CAD and mesh formats by extension; gnurbs info on each."""
    g = gnurbs.lift(
        gnurbs.quarter_circle(2.0, degree=3, n_spans=4),
        np.linspace(0, 1, 7),
        height_weights=np.linspace(1, 3, 7),
    )
    src = tmp_path / "g.json"
    gio.save(g, src)
    assert main(["convert", str(src), str(tmp_path / "g.step")]) == 0
    assert "GNURBS -> NURBS" in capsys.readouterr().out
    assert main(["convert", str(tmp_path / "g.step"), str(tmp_path / "g.3dm")]) == 0
    capsys.readouterr()
    assert main(["info", str(tmp_path / "g.3dm"), "--json"]) == 0
    (item,) = json.loads(capsys.readouterr().out)["items"]
    assert item["kind"] == "NURBS" and item["degree"] == g.to_nurbs().degree and item["dim"] == 3
    torus = tmp_path / "torus.json"
    gio.save(shapes.torus([0.0, 0.0, 0.0], R, r), torus)
    stl = tmp_path / "torus.stl"
    assert main(["convert", str(torus), str(stl), "--sag", "0.01", "--max-edge", "0.5"]) == 0
    capsys.readouterr()
    assert main(["info", str(stl)]) == 0
    out = capsys.readouterr().out
    assert "triangle mesh" in out and "watertight: True" in out
    assert main(["convert", str(stl), str(tmp_path / "torus.vtu")]) == 0
    assert main(["convert", str(torus), str(tmp_path / "t.step"), "--sag", "0.1"]) == 1
    assert "apply to mesh formats only" in capsys.readouterr().err
    assert main(["info", str(tmp_path / "nothing.dxf")]) == 1
    assert "unknown file extension" in capsys.readouterr().err
