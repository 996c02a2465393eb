"""gnurbs.io JSON: bulk parsing of large arrays, limits, encodings and atomic writes (issue 13).

The bulk path (``gnurbs.io._numeric``) must agree with :mod:`json` bit for bit
on valid documents and refuse exactly what :mod:`json` refuses.
"""

from __future__ import annotations

import json
import os
import tracemalloc

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import gnurbs
from gnurbs import Curve, SchemaError, Surface
from gnurbs import io as gio

FLOATS = st.floats(allow_nan=False, allow_infinity=False, width=64)


def _curve(n: int, dim: int = 3, seed: int = 0) -> Curve:
    rng = np.random.default_rng(seed)
    knots = np.r_[[0.0] * 3, np.linspace(0, 1, n - 2), [1.0] * 3]
    return Curve(3, knots, rng.standard_normal((n, dim)), rng.uniform(0.5, 2.0, (n, dim)))


def _reference(text: str):
    """The document read through the standard library parser only (no bulk path)."""
    return gio.from_document(json.loads(text))


@settings(max_examples=40)
@given(st.lists(FLOATS, min_size=3 * 60, max_size=3 * 60), st.sampled_from([None, "n", "g"]))
def test_bulk_path_is_bitwise_the_standard_parser(values, kind):
    cp = np.array(values).reshape(60, 3)
    w = {None: None, "n": np.full(60, 0.5), "g": np.full((60, 3), 0.25)}[kind]
    c = Curve(2, np.r_[0, 0, np.linspace(0, 1, 59), 1, 1], cp, w)
    text = gio.dumps(c)
    a, b = gio.loads(text), _reference(text)
    assert a.control_points.tobytes() == b.control_points.tobytes() == cp.tobytes()
    assert a.knots.tobytes() == b.knots.tobytes()
    assert (a.weights is None) == (w is None)
    if w is not None:
        assert a.weights.tobytes() == b.weights.tobytes()


# Tokens the JSON grammar refuses but C's strtod (np.fromstring) would read.
BAD_TOKENS = ["01", "-01", "+1", ".5", "5.", "1.e5", "1e", "1e+", "1.2.3", "1e5e5", "--1", "1-2"]
BAD_TOKENS += ["1 2", "", "0x10", "inf", "1_000", "١"]
GOOD_TOKENS = ["1E+5", "-0", "0.5e-3", "1e05", "-0.0", "123456789012345678901234567890"]


@pytest.mark.parametrize("token", BAD_TOKENS + GOOD_TOKENS)
def test_bulk_path_refuses_exactly_what_json_refuses(token):
    c = _curve(100)
    text = gio.dumps(c)
    target = repr(float(c.control_points[7, 1]))
    assert text.count(target) == 1
    mutated = text.replace(target, token)
    try:
        expected = _reference(mutated)
    except (ValueError, json.JSONDecodeError):
        with pytest.raises(SchemaError):
            gio.loads(mutated)
        return
    got = gio.loads(mutated)
    # Values equal (json reads the integer "-0" as 0, the bulk path as -0.0).
    assert np.array_equal(got.control_points, expected.control_points)


def test_memory_is_a_few_times_the_file_size():
    # 1e5 control points with short numbers (~7 MB): main's reader peaked at ~10.7x the text.
    c0 = _curve(100_000)
    c = Curve(3, c0.knots, np.round(c0.control_points, 2), np.round(c0.weights, 2))
    data = gio.dumps(c).encode()
    tracemalloc.start()
    try:
        back = gio.loads(data)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert back.control_points.tobytes() == c.control_points.tobytes()
    assert peak < 5 * len(data), peak / len(data)


def test_size_limits_are_keyword_options_and_raise_schema_error(tmp_path):
    c = _curve(100)
    text = gio.dumps(c)
    with pytest.raises(SchemaError, match=r"^document: \d+ characters exceed max_bytes=1000"):
        gio.loads(text, max_bytes=1000)
    with pytest.raises(SchemaError, match=r"^document: more than max_numbers=500 numbers"):
        gio.loads(text, max_numbers=500)
    small = gio.dumps(Curve(1, [0, 0, 1, 1], [[0.0], [1.0]]))
    with pytest.raises(SchemaError, match="more than max_numbers=3 numbers"):
        gio.loads(small, max_numbers=3)  # counted on the standard-parser path too
    p = gio.save(c, tmp_path / "c.json")
    with pytest.raises(SchemaError, match=r"c\.json: document: \d+ bytes exceed max_bytes=10"):
        gio.json.load(p, max_bytes=10)
    assert gio.MAX_BYTES == 2**28 and gio.json.MAX_NUMBERS == 2**25
    assert gio.load(p).degree == 3


def test_huge_integer_degree_is_a_schema_error():
    text = gio.dumps(Curve(1, [0, 0, 1, 1], [[0.0], [1.0]]))
    huge = text.replace('"degree": 1', '"degree": ' + "7" * 5000)
    with pytest.raises(SchemaError, match=r"^degree: must be an integer: got .*5000 digits"):
        gio.loads(huge)


def test_non_utf8_and_byte_order_marks_agree_between_load_and_loads(tmp_path):
    c = Curve(1, [0, 0, 1, 1], [[0.0, 1.0], [1.0, 2.0]])
    data = gio.dumps(c).encode()
    for payload in (b"\xef\xbb\xbf" + data, data):
        p = tmp_path / "bom.json"
        p.write_bytes(payload)
        a, b = gio.load(p), gio.loads(payload)
        assert a.control_points.tolist() == b.control_points.tolist() == [[0.0, 1.0], [1.0, 2.0]]
    assert gio.loads("\ufeff" + data.decode()).degree == 1
    bad = data.replace(b'"curve"', b'"curv\xe9"')
    with pytest.raises(SchemaError, match=r"^document: not UTF-8 text: byte 0xe9 at offset \d+"):
        gio.loads(bad)
    (tmp_path / "bad.json").write_bytes(bad)
    with pytest.raises(SchemaError, match=r"bad\.json: document: not UTF-8 text: byte 0xe9"):
        gio.load(tmp_path / "bad.json")
    with pytest.raises(SchemaError, match="not UTF-8"):
        gio.loads(gio.dumps(c).encode("utf-16"))  # files are UTF-8 only, in both readers
    with pytest.raises(SchemaError, match="must be str or bytes"):
        gio.loads(12)  # type: ignore[arg-type]


def test_numbers_inside_strings_stay_strings():
    arr = "[" + ", ".join(["1.5"] * 300) + "]"
    text = gio.dumps(_curve(50)).replace('"curve"', '"curve", "note": "' + arr + '"', 1)
    with pytest.raises(SchemaError, match="^note: unknown field"):
        gio.loads(text)


def test_equal_length_surface_knots_are_split_back():
    u = np.r_[0, 0, 0, np.linspace(0, 1, 31)[1:-1], 1, 1, 1]
    rng = np.random.default_rng(3)
    s = Surface((2, 2), (u, u), rng.standard_normal((32, 32, 3)), rng.uniform(1, 2, (32, 32, 3)))
    back = gio.loads(gio.dumps([s, _curve(40)]))
    assert back[0].knots[1].tobytes() == s.knots[1].tobytes()
    assert back[0].weights.tobytes() == s.weights.tobytes()
    assert isinstance(back[1], Curve)


def test_save_is_atomic(tmp_path, monkeypatch):
    p = gio.save(Curve(1, [0, 0, 1, 1], [[0.0], [1.0]]), tmp_path / "c.json")
    before = p.read_bytes()

    def fail(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", fail)
    with pytest.raises(OSError, match="disk full"):
        gio.save(_curve(30), p)
    assert p.read_bytes() == before  # the old file is intact
    assert sorted(x.name for x in tmp_path.iterdir()) == ["c.json"]  # no temporary left
    assert isinstance(gnurbs.io.load(p), Curve)
