"""Surface mode in headless Chromium: drag a point of the Fig. 8 patch, check the landing
through ``GET /api/document`` (evaluated by gnurbs), the legend and one undo step."""

from __future__ import annotations

import json

import numpy as np
import pytest

pytest.importorskip("playwright")
pytest.importorskip("uvicorn")

import gnurbs  # noqa: E402
import gnurbs.io  # noqa: E402
from gnurbs.sculpt.examples import bump_surface  # noqa: E402
from lab_common import CHROMIUM, chromium, start_lab  # noqa: E402

if not CHROMIUM.exists():  # pragma: no cover
    pytest.fail("/usr/bin/chromium is missing: apt-get install -y chromium", pytrace=False)


@pytest.fixture(scope="module")
def env(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("labsurf")
    lab = start_lab(tmp, str(tmp / "surface.json"))
    with chromium() as browser:
        page = browser.new_page(viewport={"width": 1300, "height": 900})
        errors: list[str] = []
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.goto(lab.url)
        page.evaluate("window.gnurbsLab.ready")
        try:
            yield {"lab": lab, "page": page, "errors": errors}
        finally:
            lab.stop()


def _surface(lab) -> gnurbs.Surface:
    return gnurbs.io.loads(json.dumps(lab.document()))


def test_drag_a_point_of_the_fig8_patch_lands_on_the_target(env):
    page, lab = env["page"], env["lab"]
    page.select_option("#example", "fig8_patch")
    page.evaluate("window.gnurbsLab.idle()")
    s0 = _surface(lab)
    assert gnurbs.io.dumps(s0) == gnurbs.io.dumps(bump_surface())
    page.wait_for_timeout(200)
    assert page.locator("#surface-tools").is_visible()
    assert page.locator("#legend-name").inner_text() == "K"
    lo, hi = (float(page.locator(f"#legend-{x}").inner_text()) for x in ("lo", "hi"))
    assert lo < 0 < hi  # the bump has saddles around its dome
    p = page.evaluate("window.gnurbsLab.surfacePointScreen(1.5, 1.5)")
    page.mouse.move(p["x"], p["y"])
    picked = page.evaluate("([x, y]) => window.gnurbsLab.surfacePick(x, y)", [p["x"], p["y"]])
    back = page.evaluate("([u, v]) => window.gnurbsLab.surfacePointScreen(u, v)", picked)
    assert abs(back["x"] - p["x"]) < 0.5 and abs(back["y"] - p["y"]) < 0.5  # pick = inverse
    page.mouse.down()
    page.mouse.move(p["x"] + 30, p["y"] - 20, steps=4)
    page.mouse.up()
    page.evaluate("window.gnurbsLab.sculptIdle()")
    page.evaluate("window.gnurbsLab.idle()")
    last = page.evaluate("window.gnurbsLab.lastSculpt()")
    req = last["request"]
    assert req["op"] == "move_point" and abs(req["u"] - 1.5) < 0.2 and abs(req["v"] - 1.5) < 0.2
    s1 = _surface(lab)
    landed = np.asarray(s1.evaluate([req["u"]], [req["v"]]))[0]
    assert np.max(np.abs(landed - np.asarray(req["target"]))) < 1e-9
    assert np.max(np.abs(landed - np.asarray(s0.evaluate([req["u"]], [req["v"]]))[0])) > 0.05
    # the page shows the moved surface: the point is under the released pointer
    page.wait_for_function(f"window.gnurbsLab.version() >= {lab_version(lab)}")
    q = page.evaluate(f"window.gnurbsLab.surfacePointScreen({req['u']}, {req['v']})")
    assert abs(q["x"] - p["x"] - 30) < 4 and abs(q["y"] - p["y"] + 20) < 4
    # the whole drag is one undo step
    status, _ = lab.api("POST", "/api/undo")
    assert status == 200
    assert gnurbs.io.dumps(_surface(lab)) == gnurbs.io.dumps(s0)


def lab_version(lab) -> int:
    status, body = lab.api("GET", "/api/scene")
    assert status == 200
    return json.loads(body)["version"]


def test_no_console_errors(env):
    assert env["errors"] == []
