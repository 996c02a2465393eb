"""``gnurbs lab`` as a process: the stdout line, signals, SIGKILL and restore."""

from __future__ import annotations

import json
import signal
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("uvicorn")

import gnurbs  # noqa: E402
import gnurbs.io  # noqa: E402
from lab_common import start_lab  # noqa: E402


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_one_stdout_line_and_a_clean_stop(tmp_path, sig):
    lab = start_lab(tmp_path)
    assert lab.url.startswith("http://127.0.0.1:") and "/?token=" in lab.url
    assert lab.api("GET", "/api/document")[0] == 200
    assert lab.stop(sig) == 0
    assert lab.rest == ""  # exactly one line on stdout


def test_sigkill_then_restart_restores_the_last_edit(tmp_path):
    file = tmp_path / "arc.json"
    gnurbs.io.save(gnurbs.quarter_circle(), file)
    lab = start_lab(tmp_path, str(file))
    body = json.dumps({"op": "move_point", "args": {"index": 1, "point": [2.0, 3.0]}}).encode()
    assert lab.api("POST", "/api/op", body)[0] == 200
    edited = lab.document()
    lab.stop(signal.SIGKILL)
    assert gnurbs.io.load(file).allclose(gnurbs.quarter_circle(), atol=0)  # FILE only on save
    again = start_lab(tmp_path, str(file))
    try:
        assert again.document() == edited
        assert "restored the last unsaved edit" in again.stderr()
        assert again.api("POST", "/api/save")[0] == 200
        assert np.array_equal(gnurbs.io.load(file).control_points[1], [2.0, 3.0])
    finally:
        assert again.stop() == 0


def test_foreign_host_warns(tmp_path):
    lab = start_lab(tmp_path, "--host", "0.0.0.0")
    try:
        assert "warning: listening on 0.0.0.0" in lab.stderr()
    finally:
        lab.stop()


def test_the_page_ships_inside_the_package_and_the_readme_shows_it():
    from importlib.resources import files

    static = files("gnurbs.lab") / "static"
    html = (static / "index.html").read_text()
    assert "/static/lab.js?token=__GNURBS_TOKEN__" in html and "https://" not in html
    assert (static / "lab.js").read_bytes()[:1] and (static / "lab.css").is_file()
    root = Path(__file__).resolve().parents[2]
    readme = (root / "README.md").read_text()
    assert ".venv/bin/gnurbs lab curve.json" in readme and "(docs/lab.png)" in readme
    assert (root / "docs" / "lab.png").read_bytes()[:4] == b"\x89PNG"
    pyproject = (root / "pyproject.toml").read_text()
    assert '"gnurbs.lab" = ["static/*"]' in pyproject
