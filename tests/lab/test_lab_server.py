"""Lab server: contract, operations (checked with gnurbs), security and fuzzed messages."""

from __future__ import annotations

import json
import random

import numpy as np
import pytest

pytest.importorskip("starlette")
pytest.importorskip("httpx2")  # what starlette.testclient imports (the [test] extra installs it)

from starlette.testclient import TestClient  # noqa: E402
from starlette.websockets import WebSocketDisconnect  # noqa: E402

import gnurbs  # noqa: E402
import gnurbs.io  # noqa: E402
from gnurbs.lab.document import Document, autosave_path  # noqa: E402
from gnurbs.lab.examples import EXAMPLES, example  # noqa: E402
from gnurbs.lab.protocol import MAX_CURVE_CTRL, MAX_MESSAGE_BYTES  # noqa: E402
from gnurbs.lab.server import allowed_hosts, create_app  # noqa: E402

TOKEN = "test-token-0123456789"
H = {"X-Gnurbs-Token": TOKEN}
U200 = np.linspace(0, 1, 200)


@pytest.fixture
def lab(tmp_path):
    doc = Document.open(tmp_path / "curve.json")
    app = create_app(doc, token=TOKEN, hosts={"testserver"})
    with TestClient(app) as client:
        yield client, doc


def _curve(client) -> gnurbs.Curve:
    r = client.get("/api/document", headers=H)
    assert r.status_code == 200
    return gnurbs.io.loads(r.text)


def _op(client, op, **args):
    return client.post("/api/op", headers=H, json={"op": op, "args": args})


# ----------------------------------------------------------------- contract


def test_document_equivalent_undo_redo_save(lab, tmp_path):
    client, doc = lab
    c0 = _curve(client)
    assert c0.is_gnurbs and c0.n_ctrl == 4
    eq = gnurbs.io.loads(client.get("/api/equivalent", headers=H).text)
    assert eq.degree == 4 and not eq.is_gnurbs
    assert np.max(np.abs(eq.evaluate(U200) - c0.evaluate(U200))) < 1e-12
    quarter = gnurbs.quarter_circle(2.0)
    r = client.put("/api/document", headers=H, content=gnurbs.io.dumps(quarter))
    assert r.status_code == 200, r.text
    assert _curve(client).allclose(quarter, atol=0)
    assert client.post("/api/undo", headers=H).json()["done"] is True
    assert _curve(client).allclose(c0, atol=0)
    assert client.post("/api/redo", headers=H).json()["done"] is True
    assert _curve(client).allclose(quarter, atol=0)
    assert client.post("/api/redo", headers=H).json()["done"] is False
    assert not (tmp_path / "curve.json").exists()  # FILE changes only on save
    assert client.post("/api/save", headers=H).status_code == 200
    assert gnurbs.io.load(tmp_path / "curve.json").allclose(quarter, atol=0)


def test_put_invalid_is_400_and_changes_nothing(lab):
    client, doc = lab
    before, v = doc.dumps(), doc.version
    bad = json.loads(gnurbs.io.dumps(example("fig4_gnurbs")))
    bad["knots"] = [0, 0, 0, 0.7, 0.5, 1, 1, 1]
    for body in (b"{", b"[]", b"null", json.dumps(bad).encode(), b'{"format": "gnurbs"}'):
        r = client.put("/api/document", headers=H, content=body)
        assert r.status_code == 400 and r.json()["error"], body
    assert doc.dumps() == before and doc.version == v


def test_insert_and_elevate_keep_the_curve_and_the_equivalent_matches(lab):
    client, _ = lab
    for name in EXAMPLES:
        if not isinstance(example(name), gnurbs.Curve):
            continue  # surface examples: tests/lab/test_lab_sculpt.py
        assert _op(client, "load_example", name=name).status_code == 200
        c0 = _curve(client)
        assert _op(client, "insert_knot", u=0.3, times=2).status_code == 200
        assert _op(client, "elevate_degree", times=1).status_code == 200
        c1 = _curve(client)
        assert c1.degree == c0.degree + 1 and c1.n_ctrl > c0.n_ctrl + 2
        assert np.max(np.abs(c1.evaluate(U200) - c0.evaluate(U200))) < 1e-12, name
        eq = gnurbs.io.loads(client.get("/api/equivalent", headers=H).text)
        assert np.max(np.abs(eq.evaluate(U200) - c1.evaluate(U200))) < 1e-12, name


def test_remove_knot_within_tolerance_or_says_it_cannot(lab):
    client, _ = lab
    c0 = _curve(client)
    assert _op(client, "insert_knot", u=0.3).status_code == 200
    r = _op(client, "remove_knot", u=0.3)
    assert r.status_code == 200 and "removed 1 time" in r.json()["note"]
    assert _curve(client).allclose(c0, atol=1e-12)
    r = _op(client, "remove_knot", u=0.5)  # the Fig. 4 GNURBS needs its knot
    assert r.status_code == 400 and "cannot be removed" in r.json()["error"]


def test_typed_knots_and_degree_show_the_library_errors(lab):
    client, doc = lab
    r = _op(client, "set_knots", knots=[0, 0, 0, 0.7, 1, 1])
    with pytest.raises(gnurbs.GnurbsError) as exc:
        gnurbs.Curve(2, [0, 0, 0, 0.7, 1, 1], np.zeros((4, 2)), np.ones((4, 2)))
    assert r.status_code == 400 and r.json()["error"] == str(exc.value)
    r = _op(client, "set_degree", degree=4)
    with pytest.raises(gnurbs.GnurbsError) as exc:
        gnurbs.knots.clamped_uniform(4, 4)
    assert r.status_code == 400 and r.json()["error"] == str(exc.value)
    assert _op(client, "set_knots", knots=[0, 0, 0, 0.25, 1, 1, 1]).status_code == 200
    assert _curve(client).knots.tolist() == [0, 0, 0, 0.25, 1, 1, 1]


def test_weights_one_component_and_coupling(lab):
    client, _ = lab
    c0 = _curve(client)
    assert _op(client, "set_weight", index=2, coord=1, value=0.75).status_code == 200
    w = np.array(c0.weights)
    w[2, 1] = 0.75
    assert np.array_equal(_curve(client).weights, w)
    assert _op(client, "set_weight_mode", mode="nurbs").status_code == 200
    assert _curve(client).weights.shape == (4,)
    assert _op(client, "set_weight_mode", mode="gnurbs").status_code == 200
    c = _curve(client)
    assert c.weights.shape == (4, 2) and gnurbs.properties.is_nurbs_inclusion(c)


def test_a_drag_is_one_undo_step(lab):
    client, _ = lab
    c0 = _curve(client)
    for k in range(5):
        r = _op(client, "move_point", index=1, point=[1.0 + k, 2.0], drag="d1")
        assert r.status_code == 200
    c1 = _curve(client)
    assert c1.control_points[1].tolist() == [5.0, 2.0]
    expected = np.array(c0.control_points)
    expected[1] = [5.0, 2.0]
    assert np.array_equal(c1.control_points, expected)
    client.post("/api/undo", headers=H)
    assert _curve(client).allclose(c0, atol=0)


def test_move_knot_keeps_the_order(lab):
    client, _ = lab
    assert _op(client, "move_knot", index=3, value=0.6).status_code == 200
    assert _curve(client).knots[3] == 0.6
    r = _op(client, "move_knot", index=3, value=1.5)
    assert r.status_code == 400 and "neighbouring knots" in r.json()["error"]
    r = _op(client, "move_knot", index=1, value=0.0)
    assert r.status_code == 400 and "interior" in r.json()["error"]


def test_scene_deboor_scaffolding_is_repeated_insertion(lab):
    client, _ = lab
    s = client.post("/api/op", headers=H, json={"op": "scene", "view": {"deboor": 0.3}}).json()
    levels = s["scene"]["deboor"]["levels"]
    c = _curve(client)
    assert len(levels) == c.degree
    # the last level is the single point C(t) (de Boor's triangle apex)
    assert np.max(np.abs(np.array(levels[-1][0]) - c.evaluate([0.3])[0])) < 1e-12
    eq = s["scene"]["equivalent"]
    assert eq["degree"] == 4 and len(eq["control_points"]) == 8


def test_size_limit_for_geometry(lab):
    client, doc = lab
    n = MAX_CURVE_CTRL + 1
    big = gnurbs.Curve(1, gnurbs.knots.clamped_uniform(n, 1), np.zeros((n, 2)))
    r = client.put("/api/document", headers=H, content=gnurbs.io.dumps(big))
    assert r.status_code == 400 and "at most" in r.json()["error"]


# ----------------------------------------------------------------- security


def test_token_host_origin_are_checked(lab):
    client, doc = lab
    assert client.get("/api/document").status_code == 401
    assert client.get("/api/document", headers={"X-Gnurbs-Token": "wrong"}).status_code == 401
    assert client.get(f"/api/document?token={TOKEN}").status_code == 200
    assert client.get("/", headers=H).status_code == 200
    r = client.get("/api/document", headers={**H, "Host": "evil.example:80"})
    assert r.status_code == 403 and "rebinding" in r.json()["error"]
    r = client.put(
        "/api/document",
        headers={**H, "Origin": "http://evil.example"},
        content=gnurbs.io.dumps(gnurbs.quarter_circle()),
    )
    assert r.status_code == 403 and "Origin" in r.json()["error"]
    assert (
        client.get("/api/document", headers={**H, "Origin": "http://testserver"}).status_code == 200
    )
    for bad in ({}, {"Host": "evil.example"}, {"Origin": "http://evil.example"}):
        url = "/ws" if "Host" in bad or "Origin" in bad else "/ws"
        q = "" if not bad else f"?token={TOKEN}"
        with pytest.raises(WebSocketDisconnect):
            with client.websocket_connect(url + q, headers=bad) as ws:
                ws.receive_text()
    assert client.get("/static/../document.py", headers=H).status_code == 404
    assert doc.version == 0


def test_allowed_hosts():
    assert allowed_hosts("127.0.0.1", 8000) == {"127.0.0.1:8000", "localhost:8000", "[::1]:8000"}
    assert "192.168.1.5:80" in allowed_hosts("192.168.1.5", 80)


def test_oversized_bodies_and_messages_are_413(lab):
    client, doc = lab
    big = b" " * (MAX_MESSAGE_BYTES + 1)
    r = client.put("/api/document", headers=H, content=big)
    assert r.status_code == 413 and "8 MiB" in r.json()["error"]

    def chunks():  # no Content-Length: the streamed body is counted
        for _ in range(9):
            yield b" " * (1024 * 1024)

    r = client.put("/api/document", headers=H, content=chunks())
    assert r.status_code == 413
    with client.websocket_connect(f"/ws?token={TOKEN}") as ws:
        ws.send_text(" " * (MAX_MESSAGE_BYTES + 1))
        reply = json.loads(ws.receive_text())
        assert reply["ok"] is False and reply["status"] == 413 and "8 MiB" in reply["error"]
        ws.send_text(json.dumps({"id": 1, "op": "scene"}))
        assert json.loads(ws.receive_text())["ok"] is True
    assert doc.version == 0


# ----------------------------------------------------------------- fuzz


def _bad_values(rng: random.Random) -> list:
    return [
        None if rng.random() < 0.1 else "x" * rng.randint(0, 5),
        [],
        {},
        True,
        [[[]]],
        {"a": [1, {"b": None}]},
        "NaN",
        -(10**400) if rng.random() < 0.5 else 10**30,
        [1e308, -1e308, "1"],
        rng.choice([-1, 10**9, -(10**9), -5, 10**6]),
    ]


def _fuzzed(rng: random.Random, doc: Document) -> bytes | str:
    """A message that must be refused (every branch breaks a rule)."""
    good = [
        ("move_point", {"index": 2, "point": [1.0, 2.0]}),
        ("set_weight", {"index": 1, "coord": 0, "value": 2.0}),
        ("insert_knot", {"u": 0.25}),
        ("remove_knot", {"u": 0.5}),
        ("move_knot", {"index": 3, "value": 0.4}),
        ("set_knots", {"knots": [0, 0, 0, 0.5, 1, 1, 1]}),
        ("set_degree", {"degree": 2}),
        ("scale_weight", {"index": 0, "coord": 1, "factor": 1.1}),
        ("elevate_degree", {"times": 1}),
        ("load_example", {"name": "fig1_arch"}),
        ("replace", {"document": json.loads(doc.dumps())}),
    ]
    op, args = rng.choice(good)
    args = json.loads(json.dumps(args))
    kind = rng.randrange(9)
    if kind == 0:  # not JSON / broken JSON
        text = json.dumps({"op": op, "args": args})
        return rng.choice([text[: rng.randrange(len(text))], "\x00\xff", "NaN", "{'op': 1}"])
    if kind == 1:  # JSON but not an object
        return json.dumps(rng.choice([[op, args], op, 3, None, True, [[]]]))
    if kind == 2:  # unknown operation
        return json.dumps({"op": op + rng.choice(["_", "X", " ", "s"]), "args": args})
    if kind == 3:  # unknown argument
        args["zz" + str(rng.randrange(100))] = 1
        return json.dumps({"op": op, "args": args})
    if kind == 4:  # a required argument missing (replace has one, others too)
        name = rng.choice(sorted(args))
        if op in ("elevate_degree",):
            args["times"] = rng.choice([0, -3, 11, "2", 1.5])
        else:
            del args[name]
        return json.dumps({"op": op, "args": args})
    if kind == 5:  # a wrong value for one argument
        name = rng.choice(sorted(args))
        value = rng.choice(_bad_values(rng))
        if name in ("document",):
            value = rng.choice([{}, {"format": "gnurbs"}, {"type": "curve"}, [1]])
        if name == "u" and isinstance(value, int) and not isinstance(value, bool):
            value = rng.choice([5.0, -2.0, "a"])
        if name == "coord" and value is None:
            value = 7
        if name in ("knots",) and value in ([],):
            value = [1, 0]
        args[name] = value
        return json.dumps({"op": op, "args": args})
    if kind == 6:  # NaN / Infinity literals
        args["nan"] = 0.125
        text = json.dumps({"op": op, "args": args})
        return text.replace("0.125", rng.choice(["NaN", "Infinity", "-Infinity"]))
    if kind == 7:  # bad envelope
        msg = {"op": op, "args": args}
        field, value = rng.choice(
            [("id", "1"), ("id", 1.5), ("view", []), ("args", [1]), ("extra", 1), ("op", 3)]
        )
        msg[field] = value
        if field == "view":
            msg["view"] = rng.choice([[], {"deboor": "x"}, {"samples": 1}, {"zoom": 1}])
        return json.dumps(msg)
    # kind 8: deeply nested junk
    depth = rng.randint(50, 3000)
    return "[" * depth + "]" * depth


@pytest.mark.parametrize("channel", ["websocket", "http"])
def test_fuzzed_messages_are_refused_and_change_nothing(lab, channel):
    client, doc = lab
    rng = random.Random(20261216 + (channel == "http"))
    before, version = doc.dumps(), doc.version
    n = 1200 if channel == "websocket" else 800
    refused = 0
    if channel == "websocket":
        with client.websocket_connect(f"/ws?token={TOKEN}") as ws:
            for _ in range(n):
                msg = _fuzzed(rng, doc)
                text = msg if isinstance(msg, str) else msg.decode("latin-1")
                if rng.random() < 0.15:  # binary frames too, some not UTF-8
                    ws.send_bytes(text.encode() + (b"\xff\xfe" if rng.random() < 0.5 else b""))
                else:
                    ws.send_text(text)
                reply = json.loads(ws.receive_text())
                assert reply.get("ok") is False and reply["error"], (msg, reply)
                assert reply["status"] in (400, 413)
                refused += 1
            ws.send_text(json.dumps({"id": 7, "op": "scene"}))
            assert json.loads(ws.receive_text())["id"] == 7
    else:
        for _ in range(n):
            msg = _fuzzed(rng, doc)
            r = client.post("/api/op", headers=H, content=msg)
            assert r.status_code == 400 and r.json()["error"], msg
            path = rng.choice(["/api/document"])
            r = client.put(path, headers=H, content=msg)
            assert r.status_code == 400, msg
            refused += 1
    assert refused == n
    assert doc.dumps() == before and doc.version == version
    assert client.get("/api/document", headers=H).text == before


# ----------------------------------------------------------------- autosave


def test_autosave_is_atomic_and_restored(tmp_path):
    file = tmp_path / "c.json"
    gnurbs.io.save(gnurbs.quarter_circle(), file)
    doc = Document.open(file)
    assert doc.messages == []
    doc.apply("insert_knot", {"u": 0.5})
    doc.apply("move_point", {"index": 1, "point": [3.0, 4.0]})
    saved = doc.dumps()
    assert autosave_path(file).read_text() == saved
    assert [p.name for p in tmp_path.iterdir() if p.suffix == ".tmp"] == []
    assert gnurbs.io.load(file).allclose(gnurbs.quarter_circle(), atol=0)  # FILE untouched
    again = Document.open(file)  # as after a crash
    assert again.dumps() == saved and "restored" in again.messages[0]
    again.save()
    assert gnurbs.io.load(file).allclose(gnurbs.io.loads(saved), atol=0)
    assert Document.open(file).messages == []


def test_corrupt_autosave_is_ignored_with_a_message(tmp_path):
    file = tmp_path / "c.json"
    gnurbs.io.save(gnurbs.quarter_circle(), file)
    autosave_path(file).write_text("{broken")
    doc = Document.open(file)
    assert "ignored" in doc.messages[0]
    assert isinstance(doc.geometry, gnurbs.Curve)
    assert doc.geometry.allclose(gnurbs.quarter_circle(), atol=0)


def _inside(hull_points: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Point-in-convex-polygon by scipy's Delaunay triangulation (independent of the scene)."""
    from scipy.spatial import Delaunay

    return Delaunay(hull_points).find_simplex(points, tol=1e-12) >= 0


def test_fig1_hulls_the_gnurbs_leaves_its_own_but_not_the_equivalents(lab):
    client, _ = lab
    assert _op(client, "load_example", name="fig1_arch").status_code == 200
    s = client.get("/api/scene", headers=H).json()["scene"]
    pts = np.array(s["points"])
    own = np.array(s["control_points"])[s["hull"]]
    eq = np.array(s["equivalent"]["control_points"])[s["equivalent"]["hull"]]
    assert not _inside(own, pts).all()  # Fig. 1(b): outside the GNURBS polygon's hull
    assert _inside(eq, pts).all()  # the equivalent NURBS keeps the strong hull property
    c = _curve(client)
    u = np.linspace(*s["domain"], len(pts))
    assert np.max(np.abs(pts - c.evaluate(u))) < 1e-6  # the drawn points (7 decimals)
    # bounding-box property span by span (Taheri et al. property 4): each span's points in its box
    boxes = np.array(s["span_boxes"])
    breaks = np.unique(c.knots)
    assert len(boxes) == len(breaks) - 1 == 3
    exact = c.evaluate(u)
    for j, (lo, hi) in enumerate(boxes):
        on = (u >= breaks[j]) & (u <= breaks[j + 1])
        assert np.all(exact[on] >= lo - 1e-12) and np.all(exact[on] <= hi + 1e-12)


def test_a_surface_document_and_the_jobs_slot(lab):
    client, doc = lab
    torus = gnurbs.torus([0, 0, 0], 2.0, 0.5)
    assert client.put("/api/document", headers=H, content=gnurbs.io.dumps(torus)).status_code == 200
    got = gnurbs.io.loads(client.get("/api/document", headers=H).text)
    assert isinstance(got, gnurbs.Surface) and np.array_equal(
        got.control_points, torus.control_points
    )
    s = client.get("/api/scene", headers=H).json()["scene"]
    assert s["type"] == "surface" and len(s["grid"]) == 41
    r = _op(client, "insert_knot", u=0.5)  # curve operations refuse a surface
    assert r.status_code == 400 and "applies to ['curve']" in r.json()["error"]
    jobs = client.app.app.state.lab.jobs  # type: ignore[attr-defined]

    def slow(progress, stop):
        for i in range(10_000):
            progress(iterations=i + 1)
            if stop.wait(0.01):
                return "stopped"
        return "done"

    job = jobs.start("test", slow)
    state = client.get(f"/api/jobs/{job.id}", headers=H).json()
    assert state["id"] == job.id and state["done"] is False
    assert client.post(f"/api/jobs/{job.id}/stop", headers=H).json()["stopped"] is True
    assert job.wait(5.0) == "stopped"
    assert client.get(f"/api/jobs/{job.id}", headers=H).json()["done"] is True
    assert client.get("/api/jobs/nope", headers=H).status_code == 404
