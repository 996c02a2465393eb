"""Sculpting tools in headless Chromium (issue 11): fix a row of the net, run an energy, stop
it (the fixed row unchanged bit for bit through ``GET /api/document``); the colour maps and
their legend; the periodic seam of the Fig. 9 torus; the background compilation status;
streamed frames; a curve dragged by a point on it and fitted to pasted samples; curve
control points fixed and freed (the fixed one unchanged bit for bit by a fairing); no console
errors. One server and one browser for the module."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("playwright")
pytest.importorskip("uvicorn")

import gnurbs.io  # noqa: E402
from lab_common import CHROMIUM, geometry, lab_page, until  # noqa: E402

if not CHROMIUM.exists():  # pragma: no cover
    pytest.fail("/usr/bin/chromium is missing: apt-get install -y chromium", pytrace=False)


@pytest.fixture(scope="module")
def env(tmp_path_factory):
    with lab_page(tmp_path_factory.mktemp("labsculpt"), "doc.json") as e:
        yield e


def _load(page, name: str) -> None:
    page.select_option("#example", name)
    page.evaluate("window.gnurbsLab.idle()")
    kind = "curve" if name == "fig4_gnurbs" else "surface"
    until(page, f"window.gnurbsLab.scene() && window.gnurbsLab.scene().type === '{kind}'")


def test_the_page_says_it_compiles_in_the_background(env):
    page = env["page"]
    text = page.locator("#warmup").inner_text()
    assert "compil" in text  # "compiling the drag ... in the background" or "compiled: ..."
    until(page, "document.querySelector('#warmup').dataset.state === 'ready'")


def test_fix_a_row_run_an_energy_stop_it(env):
    page, lab = env["page"], env["lab"]
    _load(page, "fig8_patch")
    s0 = geometry(lab)
    page.check("#select-mode")
    p = page.evaluate("window.gnurbsLab.netPointScreen(0, 2)")
    page.mouse.click(p["x"], p["y"])
    page.click("#sel-row")
    page.click("#fix-sel")
    assert page.locator("#fixed-info").inner_text().startswith("6 selected, 6 fixed")
    page.uncheck("#select-mode")
    page.fill("#energy-iterations", "5000")
    page.fill('input[data-energy="thin_plate"]', "0.1")
    page.click("#run-energy")
    until(
        page,
        "(() => { const l = window.gnurbsLab.lastSculpt(); return l && l.request.op === 'minimize'"
        " && window.gnurbsLab.frames().filter((f) => f.job === l.job).length >= 2; })()",
    )
    req = page.evaluate("window.gnurbsLab.lastSculpt()")["request"]
    assert req["fixed"] == [[0, j] for j in range(6)]
    assert {t["energy"]: t["coefficient"] for t in req["terms"]} == {
        "curvature_variation": 1.0,
        "thin_plate": 0.1,
    }
    # the live plot draws (redrawn at most every 200 ms: surface.ts PLOT_MS)
    page.wait_for_selector("#energy-plot path.series", timeout=5000)
    page.click("#stop-job")
    page.evaluate("window.gnurbsLab.sculptIdle()")
    assert "(stopped)" in page.locator("#job-status").inner_text()
    s1 = geometry(lab)
    cp0, cp1 = np.asarray(s0.control_points), np.asarray(s1.control_points)
    assert np.array_equal(cp1[0], cp0[0])  # the fixed row, bit for bit
    w1 = np.ones((6, 6)) if s1.weights is None else np.asarray(s1.weights)
    assert np.array_equal(w1[0], np.ones(6))  # the B-spline's weights stay 1 there
    assert not np.array_equal(cp1, cp0)  # the rest moved
    for k, p_ in zip(s1.knots, s1.degrees, strict=True):
        assert np.all(np.diff(np.asarray(k)) >= 0) and len(k) == len(s0.knots[0])
        del p_


def _colours(png: bytes) -> int:
    """Distinct colours of a screenshot (structure check: a shaded, coloured mesh)."""
    import io

    from PIL import Image

    im = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).reshape(-1, 3)
    return len(np.unique(im // 8, axis=0))


@pytest.mark.parametrize(("colour", "label"), [("cv", "CV density"), ("weight", "W")])
def test_colour_maps_and_legend_render(env, colour, label):
    page = env["page"]
    _load(page, "weighted_surface")
    page.select_option("#surface-colour", colour)
    until(
        page,
        f"window.gnurbsLab.scene().colour && window.gnurbsLab.scene().colour.name === '{colour}'",
    )
    assert page.locator("#legend-name").inner_text() == label
    lo, hi = (float(page.locator(f"#legend-{x}").inner_text()) for x in ("lo", "hi"))
    rng = page.evaluate("window.gnurbsLab.scene().colour.range")
    assert lo <= hi and abs(lo - rng[0]) <= 1e-3 * max(1, abs(rng[0]))
    assert page.locator("#legend-bar").is_visible()
    assert _colours(page.locator("#view3d").screenshot()) > 20


def test_the_periodic_torus_seam_closes(env):
    page = env["page"]
    _load(page, "fig9_torus")
    for axis in (0, 1):
        gap = page.evaluate(f"window.gnurbsLab.seamGap({axis})")
        assert gap == {"position": 0, "normal": 0}


def test_a_curve_dragged_by_a_point_and_fitted_to_samples(env):
    page, lab = env["page"], env["lab"]
    _load(page, "fig4_gnurbs")
    page.check("#curve-sculpt")
    s = page.evaluate("window.gnurbsLab.scene()")
    k = len(s["u"]) // 2
    u = s["u"][k]
    box = page.locator("#main-view").bounding_box()
    # the screen point of the drawn sample k: the page's own projection of a control point
    # is linear, so map through two control points
    p0 = page.evaluate("window.gnurbsLab.controlPointScreen(0)")
    p3 = page.evaluate("window.gnurbsLab.controlPointScreen(3)")
    c0, c3 = np.asarray(s["control_points"][0]), np.asarray(s["control_points"][3])
    sx = (p3["x"] - p0["x"]) / (c3[0] - c0[0])
    sy = (p3["y"] - p0["y"]) / (c3[1] - c0[1]) if c3[1] != c0[1] else -sx
    q = np.asarray(s["points"][k])
    x, y = p0["x"] + sx * (q[0] - c0[0]), p0["y"] + sy * (q[1] - c0[1])
    assert box is not None
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 10, y - 25, steps=3)
    page.mouse.up()
    page.evaluate("window.gnurbsLab.sculptIdle()")
    req = page.evaluate("window.gnurbsLab.lastSculpt()")["request"]
    assert req["op"] == "move_point" and abs(req["u"] - u) < 1e-12 and "v" not in req
    c = geometry(lab)
    assert np.max(np.abs(np.asarray(c.evaluate([req["u"]]))[0] - req["target"])) < 1e-9
    page.uncheck("#curve-sculpt")
    t = np.linspace(0, 1.5, 25)
    text = "x,y\n" + "\n".join(f"{np.cos(a)},{np.sin(a)}" for a in t)
    page.fill("#samples-text", text)
    page.fill("#fit-n", "5")
    page.click("#fit-samples")
    page.evaluate("window.gnurbsLab.sculptIdle()")
    until(page, "window.gnurbsLab.scene().samples")
    info = page.locator("#samples-info").inner_text()
    assert info.startswith("25 samples: distance to the curve max")
    assert page.locator("#main-view circle.sample").count() == 25
    fitted = geometry(lab)
    assert fitted.n_ctrl == 5 and fitted.degree == 3


def test_curve_control_points_fixed_and_freed(env):
    page, lab = env["page"], env["lab"]
    _load(page, "fig4_gnurbs")
    c0 = geometry(lab)

    def click(i: int) -> None:  # selects control point i (a click: no drag, no edit)
        p = page.evaluate(f"window.gnurbsLab.controlPointScreen({i})")
        page.mouse.click(p["x"], p["y"])

    for i in (1, 2):
        click(i)
        page.click("#curve-fix")
    assert page.locator("#curve-fixed-info").inner_text() == "fixed: 1, 2"
    page.click("#curve-free")  # point 2 is still the selected one
    assert page.locator("#curve-fixed-info").inner_text() == "fixed: 1"
    assert gnurbs.io.dumps(geometry(lab)) == gnurbs.io.dumps(c0)  # clicks edited nothing
    page.click("#fair-curve")
    page.evaluate("window.gnurbsLab.sculptIdle()")
    req = page.evaluate("window.gnurbsLab.lastSculpt()")["request"]
    assert req["op"] == "minimize" and req["fixed"] == [1]
    c1 = geometry(lab)
    cp0, cp1 = np.asarray(c0.control_points), np.asarray(c1.control_points)
    assert np.array_equal(cp1[1], cp0[1])  # bit for bit
    assert np.array_equal(np.asarray(c1.weights)[1], np.asarray(c0.weights)[1])
    assert not np.array_equal(np.delete(cp1, 1, axis=0), np.delete(cp0, 1, axis=0))
    page.click("#curve-free-all")
    assert page.locator("#curve-fixed-info").inner_text() == ""
    page.click("#fair-curve")
    page.evaluate("window.gnurbsLab.sculptIdle()")
    assert "fixed" not in page.evaluate("window.gnurbsLab.lastSculpt()")["request"]


def test_no_console_errors(env):
    assert env["errors"] == []
