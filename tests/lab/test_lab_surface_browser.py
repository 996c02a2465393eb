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
from gnurbs.paper.examples import bump_surface  # noqa: E402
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


def _visible_point(page, s: gnurbs.Surface, first: tuple[float, float]) -> tuple[dict, list]:
    """A parameter whose drawn point is the front-most surface point under it (round trip
    through surfacePick within half a pixel): ``first``, else a point of a 9 x 9 grid."""
    (a, b), (c, d) = s.domain
    grid = [
        (a + (b - a) * i / 10, c + (d - c) * j / 10) for i in range(1, 10) for j in range(1, 10)
    ]
    for u, v in [first, *grid]:
        p = page.evaluate("([u, v]) => window.gnurbsLab.surfacePointScreen(u, v)", [u, v])
        picked = page.evaluate("([x, y]) => window.gnurbsLab.surfacePick(x, y)", [p["x"], p["y"]])
        if picked is None:
            continue
        back = page.evaluate("([u, v]) => window.gnurbsLab.surfacePointScreen(u, v)", picked)
        if abs(back["x"] - p["x"]) < 0.5 and abs(back["y"] - p["y"]) < 0.5:
            return p, picked
    raise AssertionError("no visible surface point")


@pytest.mark.parametrize(("name", "first"), [("fig8_patch", (1.5, 1.5)), ("torus", (0.5, 0.5))])
def test_drag_a_surface_point_lands_on_the_target(env, name, first):
    page, lab = env["page"], env["lab"]
    page.select_option("#example", name)
    page.evaluate("window.gnurbsLab.idle()")
    s0 = _surface(lab)
    if name == "fig8_patch":
        assert gnurbs.io.dumps(s0) == gnurbs.io.dumps(bump_surface())
    page.wait_for_timeout(200)
    assert page.locator("#surface-tools").is_visible()
    assert page.locator("#legend-name").inner_text() == "K"
    lo, hi = (float(page.locator(f"#legend-{x}").inner_text()) for x in ("lo", "hi"))
    assert lo < 0 < hi  # both have saddle (K < 0) and elliptic (K > 0) regions
    p, picked = _visible_point(page, s0, first)
    page.mouse.move(p["x"], p["y"])
    page.mouse.down()
    page.mouse.move(p["x"] + 30, p["y"] - 20, steps=4)
    page.mouse.up()
    page.evaluate("window.gnurbsLab.sculptIdle()")
    page.evaluate("window.gnurbsLab.idle()")
    req = page.evaluate("window.gnurbsLab.lastSculpt()")["request"]
    assert req["op"] == "move_point"
    assert abs(req["u"] - picked[0]) < 1e-3 and abs(req["v"] - picked[1]) < 1e-3
    s1 = _surface(lab)
    landed = np.asarray(s1.evaluate([req["u"]], [req["v"]]))[0]
    job = page.evaluate("window.gnurbsLab.lastSculpt()")["job"]
    state = lab.api("GET", f"/api/jobs/{job}")[1].decode()
    status = page.locator("#status").inner_text()
    assert np.max(np.abs(landed - np.asarray(req["target"]))) < 1e-9, (state, status)
    assert np.max(np.abs(landed - np.asarray(s0.evaluate([req["u"]], [req["v"]]))[0])) > 0.05
    # the page shows the moved surface: the point is under the released pointer
    version = lab_version(lab)  # (polled: the page's CSP refuses wait_for_function's eval)
    while page.evaluate("window.gnurbsLab.version()") < version:
        page.wait_for_timeout(50)
    q = page.evaluate("([u, v]) => window.gnurbsLab.surfacePointScreen(u, v)", [req["u"], req["v"]])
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
