"""Lab surface mode: ``POST /api/sculpt`` jobs checked against direct :mod:`gnurbs.sculpt` calls."""

from __future__ import annotations

import time

import numpy as np
import pytest

pytest.importorskip("starlette")
pytest.importorskip("httpx2")  # what starlette.testclient imports (the [test] extra installs it)

from starlette.testclient import TestClient  # noqa: E402

import gnurbs  # noqa: E402
import gnurbs.io  # noqa: E402
import gnurbs.sculpt  # noqa: E402
from gnurbs.lab.document import Document  # noqa: E402
from gnurbs.lab.examples import EXAMPLES, example  # noqa: E402
from gnurbs.lab.scene import surface_scene  # noqa: E402
from gnurbs.lab.server import create_app  # noqa: E402
from gnurbs.paper.examples import bump_surface  # noqa: E402

TOKEN = "test-token-0123456789"
H = {"X-Gnurbs-Token": TOKEN}


@pytest.fixture
def lab(tmp_path):
    doc = Document.open(tmp_path / "surface.json")
    app = create_app(doc, token=TOKEN, hosts={"testserver"})
    with TestClient(app) as client:
        load = {"op": "load_example", "args": {"name": "fig8_patch"}}
        r = client.post("/api/op", headers=H, json=load)
        assert r.status_code == 200, r.text
        yield client, doc


def _same(a: gnurbs.Surface, b: gnurbs.Surface) -> bool:
    """Equal bit for bit (control points, weights, knots, degrees)."""
    return gnurbs.io.dumps(a) == gnurbs.io.dumps(b)


def _doc(client) -> gnurbs.Surface:
    return gnurbs.io.loads(client.get("/api/document", headers=H).text)


def _wait(client, job: str, timeout: float = 300.0) -> dict:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        state = client.get(f"/api/jobs/{job}", headers=H).json()
        if state["done"]:
            return state
        time.sleep(0.05)
    raise AssertionError(f"job {job} not done in {timeout} s")


def _sculpt(client, body: dict) -> dict:
    r = client.post("/api/sculpt", headers=H, json=body)
    assert r.status_code == 200, r.text
    state = _wait(client, r.json()["job"])
    assert state["error"] is None, state
    return state


FIXED = [[0, j] for j in range(6)]  # the row u = 0 of the 6 x 6 net


def test_move_point_equals_the_direct_call_lands_and_keeps_fixed_points(lab):
    client, doc = lab
    s0 = _doc(client)
    assert _same(s0, bump_surface())
    target = [1.0, 1.1, 1.6]
    body = {
        "op": "move_point",
        "u": 1.5,
        "v": 1.4,
        "target": target,
        "fixed": FIXED,
        "free": ["control_points", "weights"],
        "max_iterations": 300,
    }
    state = _sculpt(client, body)
    s1 = _doc(client)
    fixed = np.zeros((6, 6), dtype=bool)
    fixed[0, :] = True
    direct = gnurbs.sculpt.move_point(s0, 1.5, 1.4, target, fixed=fixed, max_iterations=300)
    g = direct.geometry
    assert np.max(np.abs(np.asarray(s1.control_points) - np.asarray(g.control_points))) < 1e-10
    assert np.max(np.abs(np.asarray(s1.weights) - np.asarray(g.weights))) < 1e-10
    # the landing, checked by evaluating the served document
    assert np.max(np.abs(np.asarray(s1.evaluate([1.5], [1.4]))[0] - target)) < 1e-9
    # fixed control points and weights unchanged bit for bit; knots were not free
    assert np.array_equal(np.asarray(s1.control_points)[0], np.asarray(s0.control_points)[0])
    assert np.all(np.asarray(s1.weights)[0] == 1.0)
    assert all(np.array_equal(a, b) for a, b in zip(s1.knots, s0.knots, strict=True))
    assert state["iterations"] > 0 and state["violation"] < 1e-9 and state["energy"] > 0
    # one undo step back to the start, bit for bit
    assert client.post("/api/undo", headers=H).json()["done"] is True
    assert _same(_doc(client), s0)


def test_minimize_curvature_variation_equals_the_direct_call(lab):
    client, _ = lab
    s0 = _doc(client)
    body = {
        "op": "minimize",
        "terms": [{"energy": "curvature_variation", "coefficient": 1.0}],
        "free": ["control_points", "knots"],
        "max_iterations": 5,
    }
    _sculpt(client, body)
    s1 = _doc(client)
    g = gnurbs.sculpt.minimize_curvature_variation(s0, knots=True, max_iterations=5).geometry
    assert np.max(np.abs(np.asarray(s1.control_points) - np.asarray(g.control_points))) < 1e-10
    for a, b in zip(s1.knots, g.knots, strict=True):
        assert np.max(np.abs(np.asarray(a) - np.asarray(b))) < 1e-10
    b0 = gnurbs.sculpt.operations.boundary_mask(s0)
    assert np.array_equal(np.asarray(s1.control_points)[b0], np.asarray(s0.control_points)[b0])


def test_stopped_job_leaves_a_valid_geometry_and_a_working_undo(lab):
    client, _ = lab
    s0 = _doc(client)
    body = {
        "op": "move_point",
        "u": 1.5,
        "v": 1.5,
        "target": [2.0, 2.0, 3.0],
        "max_iterations": 5000,
    }
    job = client.post("/api/sculpt", headers=H, json=body).json()["job"]
    t0 = time.monotonic()
    while client.get(f"/api/jobs/{job}", headers=H).json().get("iterations", 0) < 2:
        assert time.monotonic() - t0 < 300
        time.sleep(0.02)
    stopped = client.post(f"/api/jobs/{job}/stop", headers=H).json()
    assert stopped["stopped"] is True
    state = _wait(client, job)
    assert state["error"] is None and state["done"]
    s1 = _doc(client)
    assert not _same(s1, s0)
    for k, p in zip(s1.knots, s1.degrees, strict=True):
        assert np.all(np.diff(np.asarray(k)) >= 0) and len(k) == len(s0.knots[0])
        del p
    assert np.all(np.asarray(s1.weights) >= 1e-4)
    assert client.post("/api/undo", headers=H).json()["done"] is True
    assert _same(_doc(client), s0)


def test_bad_sculpt_requests_are_refused_and_change_nothing(lab):
    client, doc = lab
    before = doc.dumps()
    for body in (
        {"op": "spin"},
        {"op": "move_point", "u": 1.5, "v": 1.5, "target": [1, 2]},
        {"op": "move_point", "u": 1.5, "v": 1.5, "target": [1, 2, 3], "fixed": [[9, 0]]},
        {"op": "move_point", "u": 1.5, "v": 1.5, "target": [1, 2, 3], "free": ["weights"]},
        {"op": "minimize", "terms": [{"energy": "nope"}]},
        {"op": "change_area", "value": "big"},
        [1, 2],
    ):
        r = client.post("/api/sculpt", headers=H, json=body)
        assert r.status_code == 400 and r.json()["error"], body
    assert doc.dumps() == before


def test_surface_examples_and_their_curvature_colours():
    names = [n for n in EXAMPLES if isinstance(example(n), gnurbs.Surface)]
    assert {"fig8_patch", "weighted_surface", "torus", "sphere"} <= set(names)
    sphere = surface_scene(example("sphere"))
    assert abs(sphere["gaussian_range"][0] - 1.0) < 1e-9  # K = 1 / r^2
    assert abs(sphere["gaussian_range"][1] - 1.0) < 1e-9
    torus = surface_scene(example("torus"))
    # torus R = 2, r = 0.7: K = cos(phi) / (r (R + r cos(phi))) from -1/(0.7*1.3) to 1/(0.7*2.7)
    k = np.array([x for row in torus["gaussian"] for x in row if x is not None])
    assert abs(k.min() + 1 / (0.7 * 1.3)) < 1e-6 and abs(k.max() - 1 / (0.7 * 2.7)) < 1e-6


@pytest.mark.parametrize(
    ("body", "direct"),
    [
        (
            {"op": "set_normal", "u": 1.5, "v": 1.4, "normal": [0.2, -0.1, 1.0]},
            lambda s: gnurbs.sculpt.move_point(
                s,
                1.5,
                1.4,
                np.asarray(s.evaluate([1.5], [1.4]))[0],
                normal=[0.2, -0.1, 1.0],
                max_iterations=8,
            ),
        ),
        pytest.param(
            {"op": "set_curvature", "u": 1.5, "v": 1.4, "kind": "mean", "value": -1.0},
            lambda s: gnurbs.sculpt.move_point(
                s,
                1.5,
                1.4,
                np.asarray(s.evaluate([1.5], [1.4]))[0],
                curvature=("mean", -1.0),
                max_iterations=8,
            ),
            marks=pytest.mark.slow,  # the curvature constraint compiles ~1-2 min here
            id="set_curvature",
        ),
        (
            {"op": "change_area", "value": 12.0},
            lambda s: gnurbs.sculpt.change_area(s, 12.0, max_iterations=8),
        ),
    ],
    ids=["set_normal", "set_curvature", "change_area"],
)
def test_other_operations_equal_the_direct_calls(lab, body, direct):
    client, _ = lab
    s0 = _doc(client)
    _sculpt(client, {**body, "max_iterations": 8})
    s1 = _doc(client)
    g = direct(s0).geometry
    assert np.max(np.abs(np.asarray(s1.control_points) - np.asarray(g.control_points))) < 1e-10
    assert np.max(np.abs(np.asarray(s1.weights) - np.asarray(g.weights))) < 1e-10
    assert not _same(s1, s0)


def test_terms_energy_is_the_weighted_sum_of_the_library_functionals():
    """``minimize``'s terms: each name is the library's functional, times its coefficient."""
    from gnurbs import energy as en
    from gnurbs.lab.sculpting import terms_energy
    from gnurbs.sculpt.operations import point_curvature_energy

    s0 = bump_surface()
    cp = np.array(s0.control_points)
    cp[2, 3] += [0.1, -0.2, 0.3]  # an interior point moved: least motion is not 0
    s1 = gnurbs.Surface(s0.degrees, s0.knots, cp, weights=s0.weights)
    terms = [
        {"energy": "thin_plate", "coefficient": 2.0},
        {"energy": "membrane", "coefficient": 0.5},
        {"energy": "least_motion", "coefficient": 3.0},
        {"energy": "point_curvature", "coefficient": 0.25, "u": 1.5, "v": 1.4, "kind": "mean"},
    ]
    got = float(terms_energy(terms, s0)(s1))
    parts = [
        2.0 * float(en.thin_plate_energy(s1)),
        0.5 * float(en.membrane_energy(s1)),
        3.0 * float(en.least_motion(s0)(s1)),
        0.25 * float(point_curvature_energy(1.5, 1.4, kind="mean")(s1)),
    ]
    assert min(parts) > 0
    assert abs(got - sum(parts)) <= 1e-12 * sum(parts)
