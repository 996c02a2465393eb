"""``gnurbs sculpt``: files, report and progress, on a small stand-in example; the weight map.

The stand-in example runs a real (small, fast) optimization: a 4x4 bicubic
patch whose interior control points minimize the membrane energy. The
written JSON is read back and compared with the returned geometry; the
report's numbers are compared with the SculptResult they came from. The
denominator of the weight map is checked against a naive Cox-de Boor basis.
"""

from __future__ import annotations

import json
import struct

import numpy as np
import pytest

import gnurbs
from gnurbs import energy
from gnurbs import io as gio
from gnurbs.cli import main
from gnurbs.optimize import minimize
from gnurbs.paper import catalog
from gnurbs.paper.figures import denominator
from gnurbs.sculpt import SculptResult, Step
from reference import basis_matrix

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _patch() -> gnurbs.Surface:
    g = np.linspace(0.0, 1.0, 4)
    x, y = np.meshgrid(g, g, indexing="ij")
    z = np.zeros_like(x)
    z[1:3, 1:3] = 0.5
    w = np.ones((4, 4))
    w[1, 2] = 2.0
    knots = [0, 0, 0, 0, 1, 1, 1, 1]
    return gnurbs.Surface((3, 3), (knots, knots), np.stack([x, y, z], -1), w)


def run_tiny(*, method: str = "cg", max_iterations: int = 50, callback=None) -> SculptResult:
    """Membrane energy of a bicubic patch, interior control points free."""
    s = _patch()
    free = np.zeros((4, 4), dtype=bool)
    free[1:3, 1:3] = True
    r = minimize(
        energy.membrane_energy,
        s,
        free={"control_points": free},
        method=method,
        max_iterations=max_iterations,
        callback=callback,
    )
    e0 = float(energy.membrane_energy(s))
    return SculptResult(
        name="tiny",
        description="membrane energy, interior points free",
        start=s,
        geometry=r.geometry,
        steps=[Step("control points", r)],
        metrics={"energy_start": e0, "energy_result": r.energy},
        verdict="",
        fixed=~free,
        color="weights",
    )


@pytest.fixture
def tiny_catalog(monkeypatch):
    monkeypatch.setattr(catalog, "examples", lambda: {"tiny": run_tiny})


def test_sculpt_writes_json_png_and_report(tiny_catalog, tmp_path, capsys):
    out = tmp_path / "out"
    code = main(["sculpt", "tiny", "--method", "both", "--out", str(out)])
    text, err = capsys.readouterr()
    assert code == 0, err
    report = json.loads((out / "report.json").read_text())
    assert [e["method"] for e in report["examples"]] == ["cg", "lbfgs"]
    for e in report["examples"]:
        stem = f"tiny-{e['method']}"
        start, result = gio.load(out / f"{stem}.json")
        # the file holds the start and the optimized geometry
        assert np.array_equal(start.control_points, _patch().control_points)
        assert float(energy.membrane_energy(result)) == pytest.approx(
            e["metrics"]["energy_result"], rel=1e-12
        )
        assert e["metrics"]["energy_result"] < e["metrics"]["energy_start"]
        assert e["n_iterations"] == sum(s["n_iterations"] for s in e["steps"]) > 0
        png = (out / f"{stem}.png").read_bytes()
        assert png[:8] == PNG_SIGNATURE
        width, height = struct.unpack(">II", png[16:24])
        assert width > 600 and height > 300
        # fixed boundary points unchanged
        assert np.array_equal(result.control_points[0], start.control_points[0])
    assert "tiny: membrane energy" in text and "energy_result" in text


def test_sculpt_json_flag_and_errors(tiny_catalog, tmp_path, capsys):
    code = main(["sculpt", "tiny", "--json", "--no-figures", "--quiet", "--out", str(tmp_path)])
    text, _ = capsys.readouterr()
    assert code == 0
    assert json.loads(text)["examples"][0]["name"] == "tiny"
    assert not list(tmp_path.glob("*.png"))
    assert main(["sculpt", "nothing", "--out", str(tmp_path)]) == 1
    assert "unknown sculpting example 'nothing'" in capsys.readouterr().err
    surface_file = tmp_path / "s.json"
    gio.save(_patch(), surface_file)
    assert main(["sculpt", "tiny", "--input", str(surface_file), "--out", str(tmp_path)]) == 1
    assert "does not accept --input" in capsys.readouterr().err


def test_catalog_lists_the_paper_examples():
    names = set(catalog.examples())
    for expected in ("torus-knots", "torus-half", "torus-half-motion", "bottle-two-step"):
        assert expected in names


def test_denominator_matches_naive_basis():
    s = _patch()
    u = np.linspace(0.0, 1.0, 7)
    v = np.linspace(0.0, 1.0, 5)
    ku, kv = s.knots
    expected = basis_matrix(ku, 3, u) @ np.asarray(s.weights) @ basis_matrix(kv, 3, v).T
    np.testing.assert_allclose(denominator(s, u, v), expected, rtol=1e-14, atol=1e-14)
    plain = gnurbs.Surface(s.degrees, s.knots, s.control_points)
    assert np.array_equal(denominator(plain, u, v), np.ones((7, 5)))


def test_sculpt_input_file_runs_the_operation_on_the_users_surface(tmp_path, capsys):
    from reference import nurbs_surface_derivatives

    s = _patch()
    path = tmp_path / "mine.json"
    gio.save(s, path)
    out = tmp_path / "out"
    argv = ["sculpt", "move-point", "--input", str(path), "--method", "lbfgs", "--quiet"]
    code = main([*argv, "--no-figures", "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    start, result = gio.load(out / "move-point.json")
    assert np.array_equal(start.control_points, s.control_points)

    def point(g):  # the naive Cox-de Boor evaluation at the middle of the domain
        return nurbs_surface_derivatives(
            tuple(np.asarray(k) for k in g.knots),
            g.degrees,
            np.asarray(g.control_points),
            np.asarray(g.weights),
            [0.5],
            [0.5],
            0,
        )[0, 0, 0]

    target = point(s) + np.array([0.3, -0.2, 0.6])
    assert np.max(np.abs(point(result) - target)) <= 1e-9
    assert np.all(np.asarray(result.weights) > 0)
