"""The lab page in headless Chromium (Debian's /usr/bin/chromium, driven by Playwright).

One ``gnurbs lab FILE`` server and one browser page for the whole module; every check of
geometry goes through ``GET /api/document`` and gnurbs, never through the page's pixels
(except the screenshot structure checks).
"""

from __future__ import annotations

import io
import json
import signal
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("playwright")
pytest.importorskip("uvicorn")

import gnurbs  # noqa: E402
import gnurbs.io  # noqa: E402
from lab_common import CHROMIUM, chromium, start_lab  # noqa: E402

if not CHROMIUM.exists():  # pragma: no cover
    pytest.fail("/usr/bin/chromium is missing: apt-get install -y chromium", pytrace=False)

U200 = np.linspace(0, 1, 200)


@pytest.fixture(scope="module")
def env(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("lab")
    file = tmp / "curve.json"
    first = start_lab(tmp, str(file))
    state = {"lab": first, "file": file, "tmp": tmp}
    try:  # the lab process stops even when the page's setup fails
        with chromium() as browser:
            page = browser.new_page(viewport={"width": 1300, "height": 900}, accept_downloads=True)
            errors: list[str] = []
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto(state["lab"].url)
            assert page.evaluate("typeof window.gnurbsLab") == "object", errors
            page.evaluate("window.gnurbsLab.ready")
            state |= {"page": page, "errors": errors}
            yield state
    finally:
        first.stop()
        state["lab"].stop()  # the one test_sigkill_and_restart_restore_the_last_edit started


def _idle(page) -> None:
    page.evaluate("window.gnurbsLab.idle()")


def _load(env, name: str) -> gnurbs.Curve:
    page = env["page"]
    page.select_option("#example", name)
    _idle(page)
    return gnurbs.io.loads(json.dumps(env["lab"].document()))


def test_page_loads_without_console_errors(env):
    page = env["page"]
    assert page.title() == "GNURBS Lab"
    assert page.locator("#main-view circle.ctrl").count() == 4
    assert env["errors"] == []


def test_drag_control_point_2_moves_exactly_that_point(env):
    page, lab = env["page"], env["lab"]
    c0 = _load(env, "fig4_gnurbs")
    p = page.evaluate("window.gnurbsLab.controlPointScreen(2)")
    page.mouse.move(p["x"], p["y"])
    page.mouse.down()
    page.mouse.move(p["x"] + 50, p["y"] - 30, steps=6)
    page.mouse.up()
    _idle(page)
    c1 = gnurbs.io.loads(json.dumps(lab.document()))
    moved = np.flatnonzero(np.any(c1.control_points != c0.control_points, axis=1))
    assert moved.tolist() == [2]
    d = c1.control_points[2] - c0.control_points[2]
    assert d[0] > 0 and d[1] > 0  # right and up on the screen
    assert np.array_equal(c1.weights, c0.weights) and np.array_equal(c1.knots, c0.knots)
    q = page.evaluate("window.gnurbsLab.controlPointScreen(2)")  # the point follows the mouse
    assert abs(q["x"] - p["x"] - 50) < 1.5 and abs(q["y"] - p["y"] + 30) < 1.5
    _same_as_a_full_render(page)
    # one drag, one undo step
    page.click("#undo")
    _idle(page)
    assert gnurbs.io.loads(json.dumps(lab.document())).allclose(c0, atol=0)
    _same_as_a_full_render(page)


def _same_as_a_full_render(page) -> None:
    """The main view, patched scene after scene during the drag, is the DOM that Chromium parses
    from the full markup of the current state."""
    dom, full, n = page.evaluate(
        """() => {
      const main = document.querySelector('#main-view');
      const t = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
      t.innerHTML = window.gnurbsLab.mainMarkup();
      return [main.innerHTML, t.innerHTML, main.childElementCount];
    }"""
    )
    assert n > 20 and dom == full


def test_drag_along_x_with_snap(env):
    page, lab = env["page"], env["lab"]
    c0 = _load(env, "fig4_gnurbs")
    page.select_option("#constraint", "x")
    page.check("#snap")
    try:
        p = page.evaluate("window.gnurbsLab.controlPointScreen(1)")
        page.mouse.move(p["x"], p["y"])
        page.mouse.down()
        page.mouse.move(p["x"] + 37, p["y"] + 41, steps=4)
        page.mouse.up()
        _idle(page)
    finally:
        page.select_option("#constraint", "free")
        page.uncheck("#snap")
    c1 = gnurbs.io.loads(json.dumps(lab.document()))
    assert c1.control_points[1, 1] == c0.control_points[1, 1]  # y kept
    x = c1.control_points[1, 0]
    assert x > c0.control_points[1, 0]
    steps = x / np.array([0.01, 0.02, 0.05, 0.1, 0.2, 0.5])
    assert np.any(np.abs(steps - np.round(steps)) < 1e-9)  # on a grid step


def test_editing_one_weight_component_changes_only_it(env):
    page, lab = env["page"], env["lab"]
    c0 = _load(env, "fig4_gnurbs")
    cell = page.locator('#table input[data-i="1"][data-c="wy"]')
    cell.fill("0.625")
    cell.press("Enter")
    _idle(page)
    c1 = gnurbs.io.loads(json.dumps(lab.document()))
    expected = np.array(c0.weights)
    expected[1, 1] = 0.625
    assert np.array_equal(c1.weights, expected)
    assert np.array_equal(c1.control_points, c0.control_points)
    # the mouse wheel on the selected point scales one component (w^x by default)
    p = page.evaluate("window.gnurbsLab.controlPointScreen(1)")
    page.mouse.move(p["x"], p["y"] + 40)
    page.mouse.wheel(0, -200)
    _idle(page)
    c2 = gnurbs.io.loads(json.dumps(lab.document()))
    assert c2.weights[1, 0] > c1.weights[1, 0] and c2.weights[1, 1] == 0.625
    changed = np.argwhere(c2.weights != c1.weights).tolist()
    assert changed == [[1, 0]]


def test_insert_and_elevate_keep_the_curve_and_the_equivalent(env):
    page, lab = env["page"], env["lab"]
    c0 = _load(env, "fig1_arch")
    page.fill("#knot-u", "0.45")
    page.click("#insert")
    _idle(page)
    page.click("#elevate")
    _idle(page)
    c1 = gnurbs.io.loads(json.dumps(lab.document()))
    assert c1.degree == c0.degree + 1 and 0.45 in c1.knots.tolist()
    assert np.max(np.abs(c1.evaluate(U200) - c0.evaluate(U200))) < 1e-12
    status, body = lab.api("GET", "/api/equivalent")
    eq = gnurbs.io.loads(body)
    assert not eq.is_gnurbs and eq.degree == 2 * c1.degree
    assert np.max(np.abs(eq.evaluate(U200) - c1.evaluate(U200))) < 1e-12
    info = page.locator("#info").inner_text()
    assert f"equivalent NURBS: degree {eq.degree}" in info


def test_typed_knots_show_the_library_error(env):
    page, lab = env["page"], env["lab"]
    _load(env, "fig4_gnurbs")
    before = lab.document()
    page.fill("#knots-input", "0, 0, 0, 0.9, 0.5, 1, 1, 1")
    page.click("#apply-knots")
    _idle(page)
    text = page.locator("#status.error").inner_text()
    with pytest.raises(gnurbs.GnurbsError) as exc:
        gnurbs.Curve(2, [0, 0, 0, 0.9, 0.5, 1, 1, 1], np.zeros((4, 2)))
    assert text == str(exc.value)
    assert lab.document() == before


def test_knot_ruler_drag_moves_the_knot_in_order(env):
    page, lab = env["page"], env["lab"]
    _load(env, "fig4_gnurbs")
    knot = page.locator('#ruler path.knot.interior[data-k="3"]')
    box = knot.bounding_box()
    assert box is not None
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 120, y, steps=3)
    page.mouse.up()
    _idle(page)
    k = lab.document()["knots"]
    assert 0.5 < k[3] < 1.0 and k == sorted(k)
    x = knot.bounding_box()["x"]  # type: ignore[index]
    page.mouse.move(x + 2, y)
    page.mouse.down()
    page.mouse.move(x + 780, y, steps=4)  # past the end: clamped at 1, which the library refuses
    page.mouse.up()
    _idle(page)
    k2 = lab.document()["knots"]
    assert k2[3] < 1.0 and k2 == sorted(k2)
    assert "multiplicity" in page.locator("#status.error").inner_text()


def test_undo_redo_save_and_reload(env):
    page, lab = env["page"], env["lab"]
    c0 = _load(env, "quarter_circle")
    page.click("#elevate")
    _idle(page)
    c1 = gnurbs.io.loads(json.dumps(lab.document()))
    page.click("#undo")
    _idle(page)
    assert gnurbs.io.loads(json.dumps(lab.document())).allclose(c0, atol=0)
    page.click("#redo")
    _idle(page)
    assert gnurbs.io.loads(json.dumps(lab.document())).allclose(c1, atol=0)
    page.click("#save")
    _idle(page)
    assert gnurbs.io.load(env["file"]).allclose(c1, atol=0)
    page.reload()
    page.evaluate("window.gnurbsLab.ready")
    assert page.locator("#undo").is_enabled()  # the history lives on the server
    page.click("#undo")
    _idle(page)
    assert gnurbs.io.loads(json.dumps(lab.document())).allclose(c0, atol=0)


def test_new_curve_by_clicking(env):
    page, lab = env["page"], env["lab"]
    _load(env, "fig4_gnurbs")
    page.click("#new")
    box = page.locator("#main-view").bounding_box()
    assert box is not None
    for dx, dy in ((100, 400), (300, 150), (500, 420)):
        page.mouse.click(box["x"] + dx, box["y"] + dy)
        _idle(page)
    page.click("#new")
    c = gnurbs.io.loads(json.dumps(lab.document()))
    assert c.n_ctrl == 3 and c.degree == 2 and c.weights is None
    xs = c.control_points[:, 0]
    assert xs[0] < xs[1] < xs[2] and c.control_points[1, 1] > c.control_points[0, 1], (
        c.control_points
    )


def _pixels(png: bytes) -> np.ndarray:
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def _count(img: np.ndarray, rgb: tuple[int, int, int], tol: int = 40) -> int:
    return int(np.sum(np.all(np.abs(img - np.array(rgb)) <= tol, axis=-1)))


@pytest.mark.parametrize("name", ["fig1_arch", "fig4_gnurbs", "quarter_circle", "fig5_lift"])
def test_example_screenshots_have_structure(env, name):
    page = env["page"]
    c = _load(env, name)
    view = "#view3d" if c.dim == 3 else "#main-view"
    page.wait_for_timeout(200 if c.dim == 3 else 0)
    img = _pixels(page.locator(view).screenshot())
    white = np.all(img > 245, axis=-1).mean()
    assert 0.5 < white < 0.995  # not blank, mostly background
    assert _count(img, (0x1F, 0x77, 0xB4)) > (150 if c.dim == 2 else 50)  # the curve (blue)
    if c.dim == 2:
        assert _count(img, (0x77, 0x77, 0x77), 25) > 40  # the control polygon (grey)
        assert page.locator("#main-view circle.ctrl").count() == c.n_ctrl
    else:
        assert _count(img, (0x7F, 0x7F, 0x7F), 30) + _count(img, (0x33, 0x33, 0x33), 30) > 40
        box = page.locator(view).bounding_box()
        assert box is not None
        for i in range(c.n_ctrl):  # every control point projects inside the 3-D view
            p = page.evaluate(f"window.gnurbsLab.controlPointScreen({i})")
            assert box["x"] < p["x"] < box["x"] + box["width"]
            assert box["y"] < p["y"] < box["y"] + box["height"]
    if c.is_gnurbs:
        assert _count(img, (0xFF, 0x7F, 0x0E), 50) > 20  # the equivalent NURBS (orange)


def test_overlays_and_exports(env):
    page = env["page"]
    _load(env, "fig1_arch")
    for key in ("comb", "bbox", "hulls", "deboor"):
        page.check(f'input[data-overlay="{key}"]')
    _idle(page)
    svg = page.locator("#main-view")
    for cls in ("comb", "bbox", "span-box", "hull", "hull-eq", "deboor-point", "joint"):
        assert svg.locator(f".{cls}").count() >= 1, cls
    page.select_option("#labels", "blossoms")
    assert "P(0,0,0)" in svg.inner_html()
    with page.expect_download() as d:
        page.click("#export-svg")
    text = Path(d.value.path()).read_text()
    assert text.startswith("<svg") and 'class="curve"' in text
    with page.expect_download() as d:
        page.click("#export-png")
    assert Path(d.value.path()).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with page.expect_download() as d:
        page.click("#export-json")
    items = gnurbs.io.loads(Path(d.value.path()).read_text())
    assert len(items) == 2 and items[0].is_gnurbs and not items[1].is_gnurbs
    assert np.max(np.abs(items[0].evaluate(U200) - items[1].evaluate(U200))) < 1e-12
    for key in ("comb", "bbox", "hulls", "deboor"):
        page.uncheck(f'input[data-overlay="{key}"]')
    page.select_option("#labels", "indices")


def test_sigkill_and_restart_restore_the_last_edit(env):
    page, lab = env["page"], env["lab"]
    _load(env, "fig4_gnurbs")
    cell = page.locator('#table input[data-i="3"][data-c="x"]')
    cell.fill("4.5")
    cell.press("Enter")
    _idle(page)
    edited = lab.document()
    lab.stop(signal.SIGKILL)
    again = start_lab(env["tmp"], str(env["file"]))
    env["lab"] = again
    assert "restored the last unsaved edit" in again.stderr()
    assert again.document() == edited
    page.goto(again.url)
    page.evaluate("window.gnurbsLab.ready")
    assert page.locator('#table input[data-i="3"][data-c="x"]').input_value() == "4.5"


def test_drag_a_3d_control_point(env):
    page, lab = env["page"], env["lab"]
    c0 = _load(env, "fig5_lift")
    page.wait_for_timeout(200)
    p = page.evaluate("window.gnurbsLab.controlPointScreen(1)")
    page.mouse.move(p["x"], p["y"])
    page.mouse.down()
    page.mouse.move(p["x"] + 40, p["y"] - 25, steps=5)
    page.mouse.up()
    _idle(page)
    c1 = gnurbs.io.loads(json.dumps(lab.document()))
    moved = np.flatnonzero(np.any(c1.control_points != c0.control_points, axis=1))
    assert moved.tolist() == [1]  # that point only, not an orbit of the camera
    q = page.evaluate("window.gnurbsLab.controlPointScreen(1)")
    assert abs(q["x"] - p["x"] - 40) < 2 and abs(q["y"] - p["y"] + 25) < 2


def test_no_console_errors_at_the_end(env):
    assert env["errors"] == []
