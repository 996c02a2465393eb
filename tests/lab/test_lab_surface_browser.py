"""Surface mode in headless Chromium: drag a point of the Fig. 8 patch, check the landing
through ``GET /api/document`` (evaluated by gnurbs), the legend and one undo step; select
control points by a box, by row, column and boundary, fix them and set a normal, a curvature
or the area at the picked point (the result checked by gnurbs: normal, mean curvature, an
independent Gauss quadrature of the area; fixed points unchanged bit for bit); edit the knot
vectors in the knot table."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("playwright")
pytest.importorskip("uvicorn")

import gnurbs  # noqa: E402
import gnurbs.io  # noqa: E402
from gnurbs.paper.examples import bump_surface  # noqa: E402
from lab_common import CHROMIUM, geometry, lab_page, shown, until  # noqa: E402

if not CHROMIUM.exists():  # pragma: no cover
    pytest.fail("/usr/bin/chromium is missing: apt-get install -y chromium", pytrace=False)


@pytest.fixture(scope="module")
def env(tmp_path_factory):
    with lab_page(tmp_path_factory.mktemp("labsurf"), "surface.json", height=900) as e:
        yield e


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
    s0 = geometry(lab)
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
    s1 = geometry(lab)
    landed = np.asarray(s1.evaluate([req["u"]], [req["v"]]))[0]
    job = page.evaluate("window.gnurbsLab.lastSculpt()")["job"]
    state = lab.api("GET", f"/api/jobs/{job}")[1].decode()
    status = page.locator("#status").inner_text()
    assert np.max(np.abs(landed - np.asarray(req["target"]))) < 1e-9, (state, status)
    assert np.max(np.abs(landed - np.asarray(s0.evaluate([req["u"]], [req["v"]]))[0])) > 0.05
    # the page shows the moved surface: the point is under the released pointer
    shown(page, lab)
    q = page.evaluate("([u, v]) => window.gnurbsLab.surfacePointScreen(u, v)", [req["u"], req["v"]])
    assert abs(q["x"] - p["x"] - 30) < 4 and abs(q["y"] - p["y"] + 20) < 4
    # the whole drag is one undo step
    status, _ = lab.api("POST", "/api/undo")
    assert status == 200
    assert gnurbs.io.dumps(geometry(lab)) == gnurbs.io.dumps(s0)


def _load(page, name: str) -> None:
    page.select_option("#example", name)
    page.evaluate("window.gnurbsLab.idle()")
    until(page, "window.gnurbsLab.scene() && window.gnurbsLab.scene().type === 'surface'")
    page.click("#sel-clear")
    page.click("#free-all")
    assert page.locator("#fixed-info").inner_text() == "0 selected, 0 fixed"
    page.wait_for_timeout(200)


def _net_screen(page, s: gnurbs.Surface) -> np.ndarray:
    nu, nv = s.n_ctrl
    js = "([i, j]) => window.gnurbsLab.netPointScreen(i, j)"
    return np.array(
        [[[(q := page.evaluate(js, [i, j]))["x"], q["y"]] for j in range(nv)] for i in range(nu)]
    )


def _click_net(page, s: gnurbs.Surface, i: int, j: int) -> None:
    x, y = _net_screen(page, s)[i, j]
    page.mouse.click(x, y)


def _pick(page, s: gnurbs.Surface, first: tuple[float, float]) -> tuple[float, float]:
    """Click a visible surface point (a click picks, it does not drag); returns its (u, v)."""
    p, picked = _visible_point(page, s, first)
    # the readout of an earlier pick would satisfy the wait below at once, and this pick's
    # reply (slow while its code compiles) would then overwrite the normal typed next
    page.evaluate("document.querySelector('#pick-info').textContent = ''")
    page.mouse.click(p["x"], p["y"])
    until(page, "document.querySelector('#pick-info').textContent.startsWith('picked (u, v)')")
    page.evaluate("window.gnurbsLab.sculptIdle()")
    return picked[0], picked[1]


def _fixed_unchanged(s0: gnurbs.Surface, s1: gnurbs.Surface, keys: set) -> None:
    cp0, cp1 = np.asarray(s0.control_points), np.asarray(s1.control_points)
    for i, j in keys:
        assert np.array_equal(cp1[i, j], cp0[i, j]), (i, j)  # bit for bit
    if s0.weights is None:
        w1 = np.ones(s1.n_ctrl) if s1.weights is None else np.asarray(s1.weights)
        assert all(w1[i, j] == 1.0 for i, j in keys)
    else:
        assert all(np.array_equal(s1.weights[i, j], s0.weights[i, j]) for i, j in keys)


def _run(page, button: str) -> dict:
    page.click(button)
    page.evaluate("window.gnurbsLab.sculptIdle()")
    page.evaluate("window.gnurbsLab.idle()")
    last = page.evaluate("window.gnurbsLab.lastSculpt()")
    return last["request"]


def test_box_select_fix_and_set_the_normal(env):
    page, lab = env["page"], env["lab"]
    _load(page, "fig8_patch")
    s0 = geometry(lab)
    page.check("#select-mode")
    xy = _net_screen(page, s0)
    # a box from just beyond the net's corner point (0, 0) part of the way to the net's middle
    # (screen pixels), grown until it holds 2 or more points, all on the boundary ring: away
    # from the point picked below (the bump's interior points can project anywhere on screen,
    # so a box from the screen's extreme corner caught them in one run and the normal could
    # not be reached with them fixed)
    med = np.median(xy.reshape(-1, 2), axis=0)
    lo = xy[0, 0] + 8 * np.sign(xy[0, 0] - med)
    ring = {(i, j) for i in range(6) for j in range(6) if {i, j} & {0, 5}}
    inside: set[tuple[int, int]] = set()
    for f in np.linspace(0.05, 1.0, 20):
        mid = lo + f * (med - lo)
        a, b = np.minimum(lo, mid), np.maximum(lo, mid)
        inside = {
            (i, j)
            for i in range(6)
            for j in range(6)
            if a[0] <= xy[i, j, 0] <= b[0] and a[1] <= xy[i, j, 1] <= b[1]
        }
        if len(inside) >= 2:
            break
    assert 2 <= len(inside) and inside <= ring, inside
    page.mouse.move(*lo)
    page.mouse.down()
    page.mouse.move(*mid, steps=4)
    page.mouse.up()
    n = len(inside)
    assert page.locator("#fixed-info").inner_text() == f"{n} selected, 0 fixed"
    page.click("#fix-sel")
    assert page.locator("#fixed-info").inner_text() == f"{n} selected, {n} fixed"
    page.uncheck("#select-mode")
    u, v = _pick(page, s0, (1.5, 1.5))
    s1 = geometry(lab)
    assert gnurbs.io.dumps(s1) == gnurbs.io.dumps(s0)  # picking changed nothing
    want = np.array([0.3, -0.2, 1.0])
    for k, c in zip("xyz", want, strict=True):
        page.fill(f"#normal-{k}", str(c))
    req = _run(page, "#set-normal")
    assert req["op"] == "set_normal" and abs(req["u"] - u) < 1e-3 and abs(req["v"] - v) < 1e-3
    assert req["normal"] == want.tolist()  # what was typed (a late pick reply overwrote it once)
    u, v = req["u"], req["v"]  # the page's pick (its mesh's interpolated parameters)
    assert sorted(map(tuple, req["fixed"])) == sorted(inside)
    s2 = geometry(lab)
    n = np.asarray(s2.normal([u], [v]))[0]
    job = lab.api("GET", f"/api/jobs/{page.evaluate('window.gnurbsLab.lastSculpt()')['job']}")
    err = np.max(np.abs(n - want / np.linalg.norm(want)))
    assert err < 1e-8, f"err {err} fixed {sorted(inside)} u {u} v {v} job {job}"  # unit normal
    p1, p2 = (np.asarray(s.evaluate([u], [v]))[0] for s in (s1, s2))
    assert np.max(np.abs(p2 - p1)) < 1e-8  # the point stays
    _fixed_unchanged(s1, s2, inside)
    assert not np.array_equal(np.asarray(s2.control_points), np.asarray(s1.control_points))


def _area(s: gnurbs.Surface, n: int = 10) -> float:
    """The area by Gauss-Legendre quadrature (n points per knot span and direction) of
    ``|S_u x S_v|``, from gnurbs's first derivatives: independent of gnurbs.energy."""
    x, w = np.polynomial.legendre.leggauss(n)
    nodes = []
    for k in s.knots:
        b = np.unique(np.asarray(k))
        a0, a1 = b[:-1], b[1:]
        t = (a0[:, None] + a1[:, None]) / 2 + (a1 - a0)[:, None] / 2 * x
        nodes.append((t.ravel(), ((a1 - a0)[:, None] / 2 * w).ravel()))
    (tu, wu), (tv, wv) = nodes
    uu, vv = (g.ravel() for g in np.meshgrid(tu, tv, indexing="ij"))
    d = np.asarray(s.derivatives(uu, vv, 1))
    jac = np.linalg.norm(np.cross(d[1, 0], d[0, 1]), axis=-1)
    return float(np.sum(jac * np.outer(wu, wv).ravel()))


def test_row_column_boundary_selection_and_change_the_area(env):
    page, lab = env["page"], env["lab"]
    _load(page, "fig8_patch")
    s0 = geometry(lab)
    page.check("#select-mode")
    _click_net(page, s0, 2, 3)
    assert page.locator("#fixed-info").inner_text() == "1 selected, 0 fixed"
    page.click("#sel-row")  # the row through (2, 3)
    page.click("#fix-sel")
    page.click("#sel-clear")
    _click_net(page, s0, 4, 1)
    page.click("#sel-col")  # the column through (4, 1)
    assert page.locator("#fixed-info").inner_text() == "6 selected, 6 fixed"
    page.click("#fix-sel")
    page.click("#sel-boundary")
    page.click("#fix-sel")
    page.uncheck("#select-mode")
    row = {(2, j) for j in range(6)}
    col = {(i, 1) for i in range(6)}
    border = {(i, j) for i in range(6) for j in range(6) if i in (0, 5) or j in (0, 5)}
    fixed = row | col | border
    assert page.locator("#fixed-info").inner_text() == f"20 selected, {len(fixed)} fixed"
    target = round(1.02 * _area(s0), 6)
    page.fill("#area-value", str(target))
    req = _run(page, "#change-area")
    assert req["op"] == "change_area" and req["value"] == target
    assert sorted(map(tuple, req["fixed"])) == sorted(fixed)
    s1 = geometry(lab)
    assert abs(_area(s1) - target) < 1e-7 * target
    _fixed_unchanged(s0, s1, fixed)
    page.click("#sel-clear")
    page.check("#select-mode")
    page.click("#free-sel")  # nothing selected: frees nothing
    assert page.locator("#fixed-info").inner_text() == f"0 selected, {len(fixed)} fixed"
    page.click("#sel-boundary")
    page.click("#free-sel")
    page.uncheck("#select-mode")
    assert page.locator("#fixed-info").inner_text() == f"20 selected, {len(fixed - border)} fixed"


def test_set_the_mean_curvature_at_the_picked_point(env):
    page, lab = env["page"], env["lab"]
    _load(page, "fig8_patch")
    s0 = geometry(lab)
    u, v = _pick(page, s0, (1.5, 1.5))
    h0 = float(np.asarray(s0.mean_curvature([u], [v]))[0])
    want = round(h0 + 0.2 * np.sign(h0 or 1.0), 6)
    page.select_option("#curv-kind", "mean")
    page.fill("#curv-value", str(want))
    req = _run(page, "#set-curvature")
    assert req["op"] == "set_curvature" and req["kind"] == "mean" and req["value"] == want
    assert abs(req["u"] - u) < 1e-3 and abs(req["v"] - v) < 1e-3
    u, v = req["u"], req["v"]
    s1 = geometry(lab)
    h1 = float(np.asarray(s1.mean_curvature([u], [v]))[0])
    assert abs(abs(h1) - abs(want)) < 1e-7  # H's sign follows the normal's orientation
    p0, p1 = (np.asarray(s.evaluate([u], [v]))[0] for s in (s0, s1))
    assert np.max(np.abs(p1 - p0)) < 1e-8  # the point stays


def test_the_knot_table_edits_a_knot_vector(env):
    page, lab = env["page"], env["lab"]
    _load(page, "fig8_patch")
    s0 = geometry(lab)
    ku = [float(x) for x in s0.knots[0]]
    field = page.locator('#knot-table input[data-dir="0"]')
    assert [float(t) for t in field.input_value().split(",")] == ku
    new = [*ku[:4], 1.2, 1.9, *ku[6:]]
    field.fill(", ".join(map(str, new)))
    page.click('#knot-table button[data-apply="0"]')
    page.evaluate("window.gnurbsLab.idle()")
    s1 = geometry(lab)
    assert [float(x) for x in s1.knots[0]] == new
    assert np.array_equal(np.asarray(s1.knots[1]), np.asarray(s0.knots[1]))
    assert np.array_equal(np.asarray(s1.control_points), np.asarray(s0.control_points))
    until(page, "document.querySelector('#knot-table input[data-dir=\"0\"]').value.includes('1.9')")
    # a decreasing knot vector is refused with the surface's own message; nothing changes
    field.fill(", ".join(map(str, [*ku[:4], 2.0, 1.0, *ku[6:]])))
    page.click('#knot-table button[data-apply="0"]')
    page.evaluate("window.gnurbsLab.idle()")
    assert page.locator("#status").get_attribute("class") == "error"
    assert "knot" in page.locator("#status").inner_text().lower()
    assert gnurbs.io.dumps(geometry(lab)) == gnurbs.io.dumps(s1)


def test_no_console_errors(env):
    assert env["errors"] == []
