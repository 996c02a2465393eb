"""Live sculpting in the lab (issue 11): drags and energy runs through ``gnurbs.sculpt.live``,
streamed frames, pause/resume/stop, the scene's colours and pick checked by independent
formulas, the periodic seam, reverse engineering, knot edits and the ``gnurbs sculpt``
examples, each against the direct library call."""

from __future__ import annotations

import json
import time

import numpy as np
import pytest

pytest.importorskip("starlette")
pytest.importorskip("httpx2")  # what starlette.testclient imports (the [test] extra installs it)

from starlette.testclient import TestClient  # noqa: E402

import gnurbs  # noqa: E402
import gnurbs.io  # noqa: E402
from gnurbs import energy as en  # noqa: E402
from gnurbs.core.basis import design_matrix  # noqa: E402
from gnurbs.energy import staging  # noqa: E402
from gnurbs.lab.document import Document  # noqa: E402
from gnurbs.lab.examples import example  # noqa: E402
from gnurbs.lab.scene import curvature_variation_density, pick, surface_scene  # noqa: E402
from gnurbs.lab.server import create_app  # noqa: E402
from gnurbs.paper import catalog  # noqa: E402
from gnurbs.toolkit import least_squares_curve, project_curve  # noqa: E402

TOKEN = "test-token-live-0123456789"
H = {"X-Gnurbs-Token": TOKEN}
ROW = [[0, j] for j in range(6)]


@pytest.fixture(scope="module")
def lab(tmp_path_factory):
    doc = Document.open(tmp_path_factory.mktemp("live") / "surface.json")
    app = create_app(doc, token=TOKEN, hosts={"testserver"})
    with TestClient(app) as client:
        yield client, doc


def _load(client, name: str) -> gnurbs.Surface:
    r = client.post("/api/op", headers=H, json={"op": "load_example", "args": {"name": name}})
    assert r.status_code == 200, r.text
    return _doc(client)


def _doc(client):
    return gnurbs.io.loads(client.get("/api/document", headers=H).text)


def _state(client, job: str) -> dict:
    return client.get(f"/api/jobs/{job}", headers=H).json()


def _wait(client, job: str, *, until=lambda s: s["done"], timeout: float = 600.0) -> dict:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        state = _state(client, job)
        if until(state):
            return state
        time.sleep(0.02)
    raise AssertionError(f"job {job} did not reach the state in {timeout} s: {state}")


def _post(client, body: dict) -> str:
    r = client.post("/api/sculpt", headers=H, json=body)
    assert r.status_code == 200, r.text
    return r.json()["job"]


def _cp(g) -> np.ndarray:
    return np.asarray(g.control_points)


def test_a_drag_streams_restarts_without_recompiling_and_lands(lab):
    client, _ = lab
    s0 = _load(client, "fig8_patch")
    base = {"op": "move_point", "u": 1.5, "v": 1.4, "fixed": ROW, "drag": "drag-1"}
    p0 = np.asarray(s0.evaluate([1.5], [1.4]))[0]
    with client.websocket_connect(f"/ws?token={TOKEN}") as ws:
        first = _post(client, {**base, "target": (p0 + [0.3, 0.0, 0.5]).tolist()})
        _wait(client, first, until=lambda s: s["done"] or s.get("iterations", 0) >= 1)
        while (msg := ws.receive_json())["type"] != "frame":
            pass
        assert msg["job"] == first and msg["scene"]["type"] == "surface"
        assert len(msg["stats"]) >= 1 and msg["energy"] is not None
        traces = staging.n_traces()
        target = (p0 + [0.2, -0.1, 0.6]).tolist()
        second = _post(client, {**base, "target": target})
        state = _wait(client, second)
    assert staging.n_traces() == traces  # the new target recompiled nothing
    assert state["error"] is None and state["live"] is True and state["iterations"] > 0
    assert _state(client, first)["done"]
    s1 = _doc(client)
    landed = np.asarray(s1.evaluate([1.5], [1.4]))[0]
    assert np.max(np.abs(landed - target)) < 1e-9
    assert np.array_equal(_cp(s1)[0], _cp(s0)[0])  # the fixed row, bit for bit
    w1 = np.ones((6, 6)) if s1.weights is None else np.asarray(s1.weights)
    assert np.array_equal(w1[0], np.ones(6))  # the B-spline's weights stay 1 there
    assert client.post("/api/undo", headers=H).json()["done"]  # the whole drag: one step
    assert gnurbs.io.dumps(_doc(client)) == gnurbs.io.dumps(s0)


def test_an_energy_sum_equals_the_direct_minimize_and_pauses_resumes_stops(lab):
    client, _ = lab
    s0 = _load(client, "fig8_patch")
    terms = [
        {"energy": "curvature_variation", "coefficient": 1.0},
        {"energy": "thin_plate", "coefficient": 0.1},
    ]
    body = {"op": "minimize", "terms": terms, "fixed": ROW, "max_iterations": 4}
    assert _wait(client, _post(client, body))["error"] is None
    fixed = np.zeros((6, 6), dtype=bool)
    fixed[0] = True
    direct = gnurbs.minimize(
        1.0 * en.curvature_variation + 0.1 * en.thin_plate_energy,
        s0,
        free={"control_points": ~fixed},
        method="cg",
        max_iterations=4,
    ).geometry
    assert np.max(np.abs(_cp(_doc(client)) - _cp(direct))) < 1e-10
    # a long run: pause holds it, resume lets it go on, stop leaves a valid geometry
    s1 = _doc(client)
    job = _post(client, {**body, "max_iterations": 5000})
    _wait(client, job, until=lambda s: s.get("iterations", 0) >= 2)
    assert client.post(f"/api/jobs/{job}/pause", headers=H).json()["paused"] is True
    time.sleep(0.2)
    held = _state(client, job)["iterations"]
    time.sleep(0.5)
    assert _state(client, job)["iterations"] == held and not _state(client, job)["done"]
    assert client.post(f"/api/jobs/{job}/resume", headers=H).json()["paused"] is False
    _wait(client, job, until=lambda s: s["iterations"] > held)
    t0 = time.perf_counter()
    client.post(f"/api/jobs/{job}/stop", headers=H)
    state = _wait(client, job)
    assert time.perf_counter() - t0 < 5.0  # CI is shared; the stop acts before the next step
    assert state["stopped"] and state["error"] is None
    s2 = _doc(client)
    assert np.array_equal(_cp(s2)[0], _cp(s0)[0]) and not np.array_equal(_cp(s2), _cp(s1))
    assert client.post("/api/undo", headers=H).json()["done"]
    assert gnurbs.io.dumps(_doc(client)) == gnurbs.io.dumps(s1)
    r = client.post("/api/jobs/999/pause", headers=H)
    assert r.status_code == 404


def test_a_sculpt_example_job_equals_the_catalog_call(lab):
    client, _ = lab
    info = client.get("/api/info", headers=H).json()
    assert set(info["sculpt_examples"]) == set(catalog.examples())
    job = _post(client, {"op": "example", "name": "curvature-variation", "max_iterations": 2})
    assert _wait(client, job)["error"] is None
    direct = catalog.get("curvature-variation")(max_iterations=2).geometry
    got = _doc(client)
    assert np.max(np.abs(_cp(got) - _cp(direct))) < 1e-10
    for a, b in zip(got.knots, direct.knots, strict=True):
        assert np.max(np.abs(np.asarray(a) - np.asarray(b))) < 1e-10
    r = client.post("/api/sculpt", headers=H, json={"op": "example", "name": "nope"})
    assert r.status_code == 400 and "curvature-variation" in r.json()["error"]


def test_fit_samples_equals_the_toolkit_and_reports_distances(lab):
    client, _ = lab
    t = np.linspace(0.0, 2.0, 40)
    samples = np.stack([np.cos(t), np.sin(t)], axis=1)
    job = _post(client, {"op": "fit", "samples": samples.tolist(), "degree": 3, "n_ctrl": 6})
    state = _wait(client, job)
    assert state["error"] is None
    got = _doc(client)
    direct = least_squares_curve(samples, 3, n_ctrl=6)
    assert np.max(np.abs(_cp(got) - _cp(direct))) < 1e-10
    d = project_curve(direct, samples)[2]
    assert abs(state["metrics"]["max_distance"] - float(d.max())) < 1e-10
    sc = client.get("/api/scene", headers=H).json()["scene"]
    assert abs(sc["samples"]["max"] - float(d.max())) < 1e-10
    # every sample lies within the reported distance of the curve (dense check by gnurbs)
    dense = np.asarray(direct.evaluate(np.linspace(0, 1, 20001)))
    naive = np.min(np.linalg.norm(samples[:, None] - dense[None], axis=-1), axis=1)
    assert np.all(naive >= d - 1e-12) and np.max(naive - d) < 1e-4  # d is the minimum
    for bad in (
        {"op": "fit", "samples": [[0, 0]], "n_ctrl": 2},
        {"op": "fit", "samples": [[0, 0], [1, "x"]], "n_ctrl": 2},
        {"op": "fit", "samples": samples.tolist(), "n_ctrl": 99},
    ):
        r = client.post("/api/sculpt", headers=H, json=bad)
        assert r.status_code == 400, r.text
    # a live drag on the fitted curve (curve mode) lands on its target
    target = [0.2, 1.2]
    job = _post(client, {"op": "move_point", "u": 0.5, "target": target, "drag": "c1"})
    assert _wait(client, job)["error"] is None
    assert np.max(np.abs(np.asarray(_doc(client).evaluate([0.5]))[0] - target)) < 1e-9


def test_surface_knots_edit_and_pick(lab):
    client, _ = lab
    s0 = _load(client, "torus")
    knots = np.asarray(s0.knots[1]).tolist()
    knots[4] = knots[4] + 0.01  # an interior knot moved (order kept)
    r = client.post(
        "/api/op",
        headers=H,
        json={"op": "set_surface_knots", "args": {"direction": 1, "knots": knots}},
    )
    assert r.status_code == 200, r.text
    assert np.asarray(_doc(client).knots[1]).tolist() == knots
    bad = client.post(
        "/api/op",
        headers=H,
        json={"op": "set_surface_knots", "args": {"direction": 1, "knots": knots[::-1]}},
    )
    assert bad.status_code == 400 and bad.json()["error"]
    assert client.post("/api/undo", headers=H).json()["done"]
    p = client.get("/api/pick?u=0.3&v=0.2", headers=H).json()
    _torus_closed_form(p, big=2.0, small=0.7)
    assert client.get("/api/pick?u=2&v=0.2", headers=H).status_code == 400
    assert client.get("/api/pick?u=0.5", headers=H).status_code == 400


def _torus_closed_form(p: dict, *, big: float, small: float) -> None:
    """K, H and the normal of a torus about the z axis at the picked point, by geometry."""
    x = np.asarray(p["point"])
    rho = np.hypot(x[0], x[1])
    centre = np.array([x[0] / rho * big, x[1] / rho * big, 0.0])
    assert abs(np.linalg.norm(x - centre) - small) < 1e-12  # on the tube
    cos_phi = (rho - big) / small
    k = cos_phi / (small * (big + small * cos_phi))
    h = (big + 2 * small * cos_phi) / (2 * small * (big + small * cos_phi))
    n = (x - centre) / small
    assert abs(p["gaussian"] - k) < 1e-10
    assert abs(abs(p["mean"]) - h) < 1e-10
    assert np.max(np.abs(np.abs(np.dot(p["normal"], n)) - 1.0)) < 1e-10


@pytest.mark.parametrize(
    ("name", "colour"),
    [
        ("fig9_torus", "gaussian"),  # periodic: the closing rows copied
        ("sphere", "mean"),  # degenerate poles: None in the lists, nan in the arrays
        ("fig10_bottle", "cv"),
        ("gnurbs_patch", "weight_y"),
        ("weighted_surface", "weight"),
    ],
)
def test_a_frame_scene_of_arrays_is_the_same_json_text(name, colour):
    """Streamed frames give orjson the scene's arrays (``arrays=True``, no ``tolist``): the
    text must be the lists' text byte for byte, and the standard json module must read it as
    the lists' scene (None where not finite)."""
    from gnurbs.lab.server import _dumps

    s = example(name)
    view = {"colour": colour}
    lists = surface_scene(s, view=view)
    arrays = surface_scene(s, view=view, arrays=True)
    assert isinstance(arrays["grid"], np.ndarray) and isinstance(lists["grid"], list)
    text = _dumps({"type": "frame", "scene": arrays})
    assert text == _dumps({"type": "frame", "scene": lists})
    assert json.loads(text)["scene"] == json.loads(json.dumps(lists))
    # a frame's scene leaves out the curvature grids, nothing else
    frame = surface_scene(s, view=view, arrays=True, curvatures=False)
    rest = {k: x for k, x in lists.items() if k not in ("gaussian", "mean")}
    assert _dumps(frame) == _dumps(rest) and "gaussian_range" in frame
    if name == "sphere":
        assert None in np.ravel(np.array(lists["gaussian"], dtype=object)).tolist()


def test_colours_by_independent_formulas_and_the_periodic_seam():
    s = example("fig8_patch")
    # the curvature-variation density integrates to the energy (Gauss-Legendre per span)
    x, w = np.polynomial.legendre.leggauss(8)
    (a, b), (c, d) = s.domain
    total = 0.0
    ku, kv = (np.unique(np.asarray(k)) for k in s.knots)
    for u0, u1 in zip(ku[:-1], ku[1:], strict=True):
        for v0, v1 in zip(kv[:-1], kv[1:], strict=True):
            uu = 0.5 * (u1 - u0) * (x + 1) + u0
            vv = 0.5 * (v1 - v0) * (x + 1) + v0
            gu, gv = (t.ravel() for t in np.meshgrid(uu, vv, indexing="ij"))
            f = curvature_variation_density(s, gu, gv).reshape(8, 8)
            total += 0.25 * (u1 - u0) * (v1 - v0) * float(w @ f @ w)
    ref = float(en.curvature_variation.using(measure="parameter", n_gauss=8)(s))
    assert abs(total - ref) < 1e-8 * abs(ref)
    # per-coordinate denominators of a GNURBS: sum N_i(u) M_j(v) w^c_ij by the design matrices
    g = example("gnurbs_patch")
    sc = surface_scene(g, view={"colour": "weight_z"})
    assert sc["kind"] == "GNURBS" and sc["colour"]["label"] == "W^z"
    nu = design_matrix(g.knots[0], g.degrees[0], np.asarray(sc["u"])).toarray()
    nv = design_matrix(g.knots[1], g.degrees[1], np.asarray(sc["v"])).toarray()
    naive = nu @ np.asarray(g.weights)[..., 2] @ nv.T
    assert np.max(np.abs(np.asarray(sc["colour"]["values"]) - naive)) < 1e-12
    assert sc["colour"]["range"][1] > 1.2  # w^z = 2.5 on the middle points shows
    # knot lines: the images of the interior knots lie on the surface
    line = np.asarray(sc["knot_lines"][0])
    u_knot = float(np.unique(np.asarray(g.knots[0]))[1])
    ref_line = np.asarray(g.evaluate_grid([u_knot], sc["v"])).reshape(-1, 3)
    assert np.max(np.abs(line - ref_line)) < 1e-6
    # a periodic surface closes: its last grid row and column are its first, normals too
    t = surface_scene(example("fig9_torus"))
    assert t["periodic"] == [True, True]
    grid, normals = np.asarray(t["grid"]), np.asarray(t["normals"])
    assert np.array_equal(grid[0], grid[-1]) and np.array_equal(grid[:, 0], grid[:, -1])
    assert np.array_equal(normals[0], normals[-1]) and np.array_equal(normals[:, 0], normals[:, -1])
    assert np.max(np.abs(np.linalg.norm(normals, axis=-1) - 1.0)) < 1e-6
    # pick on the exact sphere: K = H^2 = 1, the normal along the radius
    p = pick(example("sphere"), 0.4, 0.3)
    assert abs(p["gaussian"] - 1.0) < 1e-10 and abs(abs(p["mean"]) - 1.0) < 1e-10
    assert abs(abs(np.dot(p["normal"], p["point"])) - 1.0) < 1e-10
    json.dumps(sc, allow_nan=False)  # what the page receives is strict JSON


def test_a_gnurbs_surface_drag_frees_every_weight_component(lab):
    client, _ = lab
    s0 = _load(client, "gnurbs_patch")
    assert np.shape(s0.weights) == (6, 6, 3)
    p0 = np.asarray(s0.evaluate([1.5], [1.5]))[0]
    target = (p0 + [0.1, -0.2, 0.4]).tolist()
    body = {"op": "move_point", "u": 1.5, "v": 1.5, "target": target, "fixed": ROW}
    body |= {"free": ["control_points", "weights"], "max_iterations": 60}
    assert _wait(client, _post(client, body))["error"] is None
    got = _doc(client)
    fixed = np.zeros((6, 6), dtype=bool)
    fixed[0] = True
    direct = gnurbs.sculpt.move_point(
        s0, 1.5, 1.5, np.asarray(target), fixed=fixed, weights=True, max_iterations=60
    ).geometry
    assert np.max(np.abs(_cp(got) - _cp(direct))) < 1e-10
    w0, w1 = np.asarray(s0.weights), np.asarray(got.weights)
    assert np.max(np.abs(w1 - np.asarray(direct.weights))) < 1e-10
    assert np.array_equal(w1[0], w0[0])  # the fixed row keeps its three weight columns
    change = np.abs(w1 - w0)[1:].reshape(-1, 3).max(axis=0)
    assert np.all(change > 1e-6)  # each coordinate's weights moved: all design variables
    assert not np.allclose(w1[..., 0] - w0[..., 0], w1[..., 2] - w0[..., 2])


def test_surface_scene_grid_normals_and_curvatures_match_the_torus_closed_form():
    # the exact torus (big radius 2, tube 0.7, about z): K, H and the normal at every grid
    # point of the scene from the point itself (do Carmo 3.3, Example 4 of Sec. 3-3)
    sc = surface_scene(example("torus"))
    x = np.asarray(sc["grid"]).reshape(-1, 3)
    rho = np.hypot(x[:, 0], x[:, 1])
    centre = np.stack([x[:, 0] / rho * 2.0, x[:, 1] / rho * 2.0, 0 * rho], -1)
    assert np.max(np.abs(np.linalg.norm(x - centre, axis=-1) - 0.7)) < 1e-6  # 7 decimals sent
    cos_phi = (rho - 2.0) / 0.7
    k = cos_phi / (0.7 * (2.0 + 0.7 * cos_phi))
    h = (2.0 + 2 * 0.7 * cos_phi) / (2 * 0.7 * (2.0 + 0.7 * cos_phi))
    got_k = np.asarray(sc["gaussian"], dtype=float).ravel()
    got_h = np.asarray(sc["mean"], dtype=float).ravel()
    assert np.max(np.abs(got_k - k)) < 1e-5 and np.max(np.abs(np.abs(got_h) - h)) < 1e-5
    n = (x - centre) / 0.7
    dots = np.abs(np.sum(np.asarray(sc["normals"]).reshape(-1, 3) * n, axis=-1))
    assert np.max(np.abs(dots - 1.0)) < 1e-6
    assert sc["colour"]["values"] == sc["gaussian"]  # the default colour: K, None where not finite
