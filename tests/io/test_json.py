"""gnurbs.io JSON: bit-exact round trips and strict, field-naming schema errors."""

from __future__ import annotations

import copy
import json
import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

import gnurbs
from gnurbs import Curve, GnurbsError, SchemaError, Surface
from gnurbs import io as gio

# Every finite float64, subnormals, -0.0 and the extremes included.
FLOATS = st.floats(allow_nan=False, allow_infinity=False, width=64)
POSITIVE = st.floats(min_value=5e-324, max_value=1.7976931348623157e308, allow_subnormal=True)
# Weights of generated geometry: weights * control_points must stay finite (docs/limits.md), so
# with coordinates up to float64's largest the weights stay <= 1 (the ends of the range are
# covered by test_extreme_floats_round_trip_bitwise).
WEIGHTS = st.floats(min_value=5e-324, max_value=1.0, allow_subnormal=True)
EXTREMES = [5e-324, -5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, -0.0, 0.1, 1 / 3]


def bits(a) -> bytes:
    """The raw float64 bytes of an array (a bitwise comparison, -0.0 != 0.0)."""
    a = np.asarray(a)
    assert a.dtype == np.float64
    return a.tobytes()


def assert_bitwise_equal(a, b) -> None:
    assert type(a) is type(b)
    if isinstance(a, Curve):
        assert a.degree == b.degree
        pairs = [(a.knots, b.knots)]
    else:
        assert a.degrees == b.degrees
        pairs = list(zip(a.knots, b.knots, strict=True))
    pairs.append((a.control_points, b.control_points))
    assert (a.weights is None) == (b.weights is None)
    if a.weights is not None:
        pairs.append((a.weights, b.weights))
    for x, y in pairs:
        assert np.shape(x) == np.shape(y)
        assert bits(x) == bits(y)


@st.composite
def knot_vectors(draw, degree: int, n_ctrl: int):
    k = sorted(draw(st.lists(FLOATS, min_size=n_ctrl + degree + 1, max_size=n_ctrl + degree + 1)))
    return k


@st.composite
def curves(draw, kind: str):
    degree = draw(st.integers(0, 3))
    n_ctrl = draw(st.integers(degree + 1, degree + 4))
    dim = draw(st.integers(1, 3))
    knots = draw(knot_vectors(degree, n_ctrl))
    cp = draw(
        st.lists(st.lists(FLOATS, min_size=dim, max_size=dim), min_size=n_ctrl, max_size=n_ctrl)
    )
    shape = {"bspline": None, "nurbs": (n_ctrl,), "gnurbs": (n_ctrl, dim)}[kind]
    w = None
    if shape is not None:
        w = np.array(draw(st.lists(WEIGHTS, min_size=math.prod(shape), max_size=math.prod(shape))))
        w = w.reshape(shape)
    try:
        return Curve(degree, knots, cp, w)
    except GnurbsError:  # e.g. an empty domain or a knot of excess multiplicity
        assume(False)
        raise


@st.composite
def surfaces(draw, kind: str):
    p, q = draw(st.integers(0, 2)), draw(st.integers(0, 2))
    n_u, n_v = draw(st.integers(p + 1, p + 3)), draw(st.integers(q + 1, q + 3))
    dim = draw(st.integers(1, 3))
    ku, kv = draw(knot_vectors(p, n_u)), draw(knot_vectors(q, n_v))
    n_cp = n_u * n_v * dim
    cp = np.array(draw(st.lists(FLOATS, min_size=n_cp, max_size=n_cp))).reshape(n_u, n_v, dim)
    shape = {"bspline": None, "nurbs": (n_u, n_v), "gnurbs": (n_u, n_v, dim)}[kind]
    w = None
    if shape is not None:
        w = np.array(draw(st.lists(WEIGHTS, min_size=math.prod(shape), max_size=math.prod(shape))))
        w = w.reshape(shape)
    try:
        return Surface((p, q), (ku, kv), cp, w)
    except GnurbsError:
        assume(False)
        raise


KINDS = ["bspline", "nurbs", "gnurbs"]


@pytest.mark.parametrize("kind", KINDS)
@settings(derandomize=True, deadline=None, max_examples=40)
@given(data=st.data())
def test_curve_round_trip_is_bitwise(kind, data):
    c = data.draw(curves(kind))
    assert_bitwise_equal(gio.loads(gio.dumps(c)), c)


@pytest.mark.parametrize("kind", KINDS)
@settings(derandomize=True, deadline=None, max_examples=25)
@given(data=st.data())
def test_surface_round_trip_is_bitwise(kind, data):
    s = data.draw(surfaces(kind))
    assert_bitwise_equal(gio.loads(gio.dumps(s)), s)


def test_extreme_floats_round_trip_bitwise():
    # Subnormals, the largest float, -0.0 and non-terminating binary fractions.
    n = len(EXTREMES)
    # knots: no positive gap below the smallest normal float64 (a KnotVectorError); the
    # subnormals stay in the control points and weights
    tiny = 2.2250738585072014e-308
    knots = [-1.0, -1.0, -tiny, -0.0, tiny, 0.1, 1 / 3, 1.0, 1.7976931348623157e308] + [
        1.7976931348623157e308
    ]
    cp = np.array([[x, -x] for x in EXTREMES] + [[0.5, 1.0]])
    # weights at both ends of the range, each with coordinates that keep w * P finite
    w = np.array(
        [[min(abs(x), 1.0) or 5e-324, 1.0] for x in EXTREMES] + [[1.7976931348623157e308, 7.0]]
    )
    c = Curve(1, knots, cp, w)
    assert c.n_ctrl == n + 1
    back = gio.loads(gio.dumps(c))
    assert_bitwise_equal(back, c)
    assert math.copysign(1.0, float(back.control_points[4, 0])) == -1.0  # -0.0 kept its sign
    assert float(back.control_points[0, 0]) == 5e-324


def test_document_layout_and_weight_shapes():
    n_u, n_v, dim = 3, 2, 3
    cp = np.arange(n_u * n_v * dim, dtype=float).reshape(n_u, n_v, dim)
    ku, kv = [0, 0, 0.5, 1, 1], [0, 0, 1, 1]
    for w, shape in [
        (None, None),
        (np.full((n_u, n_v), 2.0), [n_u, n_v]),
        (np.full((n_u, n_v, dim), 2.0), [n_u, n_v, dim]),
    ]:
        doc = json.loads(gio.dumps(Surface((1, 1), (ku, kv), cp, w)))
        assert doc["format"] == "gnurbs"
        assert doc["schema_version"] == 2 == gio.SCHEMA_VERSION
        assert doc["periodic"] == [False, False]
        assert doc["type"] == "surface"
        assert doc["degrees"] == [1, 1]
        assert doc["knots"] == [[0.0, 0.0, 0.5, 1.0, 1.0], [0.0, 0.0, 1.0, 1.0]]
        assert doc["control_points"] == cp.tolist()
        assert (doc["weights"] is None) == (shape is None)
        if shape is not None:
            assert list(np.shape(doc["weights"])) == shape
    doc = json.loads(gio.dumps(Curve(1, [0, 0, 1, 1], [[0, 1], [2, 3]], [1, 4])))
    assert set(doc) == {
        "format",
        "schema_version",
        "type",
        "degree",
        "knots",
        "control_points",
        "weights",
        "periodic",
    }
    assert doc["weights"] == [1.0, 4.0]
    assert doc["periodic"] is False


def test_collection_round_trip(tmp_path):
    c1 = Curve(2, [0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], [1, 2**-0.5, 1])
    c2 = Curve(1, [0, 0, 1, 1], [[0.1], [0.2]], [[1.5], [2.5]])
    s = Surface(
        (1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]
    )
    path = gio.save([c1, s, c2], tmp_path / "many.json")
    assert path == tmp_path / "many.json"
    doc = json.loads(path.read_text(encoding="utf-8"))
    assert doc["type"] == "collection"
    assert [it["type"] for it in doc["items"]] == ["curve", "surface", "curve"]
    back = gio.load(path)
    assert isinstance(back, list) and len(back) == 3
    for a, b in zip(back, [c1, s, c2], strict=True):
        assert_bitwise_equal(a, b)
    assert gio.loads(gio.dumps([])) == []
    assert_bitwise_equal(gio.loads(gio.dumps((c1,)))[0], c1)


def test_save_load_file_and_error_names_the_file(tmp_path):
    c = Curve(1, [0, 0, 1, 1], [[0.0], [1.0]])
    p = gio.save(c, str(tmp_path / "c.json"))
    assert_bitwise_equal(gio.load(p), c)
    bad = tmp_path / "bad.json"
    bad.write_text(p.read_text().replace('"degree": 1', '"degree": "one"'), encoding="utf-8")
    with pytest.raises(SchemaError, match=r"bad\.json: degree: must be an integer"):
        gio.load(bad)


def test_jax_arrays_serialize_like_numpy():
    c = Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 2], [3, 1], [4, 0]], [1, 0.5, 2, 1])
    cj = jax.tree_util.tree_map(jnp.asarray, c)
    assert gio.dumps(cj) == gio.dumps(c)


def test_dumps_rejects_other_objects():
    # A gnurbs error that is also a TypeError (issue 13 item 7: was a bare TypeError).
    with pytest.raises(gnurbs.ArgumentTypeError, match="document: cannot serialize NoneType"):
        gio.dumps(None)  # type: ignore[arg-type]
    with pytest.raises(TypeError, match="cannot serialize dict"):
        gio.dumps({"degree": 1})  # type: ignore[arg-type]
    with pytest.raises(TypeError, match=r"items\[1\]: cannot serialize int"):
        gio.dumps([Curve(0, [0, 1], [[0.0]]), 3])  # type: ignore[list-item]


def test_loaded_geometry_evaluates_like_the_original():
    # The quarter circle of P&T Ex. 7.1: every loaded point lies on the unit circle.
    c = gio.loads(
        gio.dumps(Curve(2, [0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], [1, 2**-0.5, 1]))
    )
    r = np.linalg.norm(c.evaluate(np.linspace(0, 1, 17)), axis=1)
    np.testing.assert_allclose(r, 1.0, rtol=0, atol=1e-15)


# --------------------------------------------------------------------------- malformed documents


def curve_doc():
    return {
        "format": "gnurbs",
        "schema_version": 1,
        "type": "curve",
        "degree": 2,
        "knots": [0, 0, 0, 0.5, 1, 1, 1],
        "control_points": [[0, 0], [1, 2], [3, 1], [4, 0]],
        "weights": [1, 0.5, 2, 1],
    }


def surface_doc():
    return {
        "format": "gnurbs",
        "schema_version": 1,
        "type": "surface",
        "degrees": [1, 1],
        "knots": [[0, 0, 1, 1], [0, 0, 0.5, 1, 1]],
        "control_points": [[[0, 0, 0], [0, 1, 0], [0, 2, 0]], [[1, 0, 0], [1, 1, 1], [1, 2, 0]]],
        "weights": None,
    }


def edit(base, **changes):
    doc = copy.deepcopy(base())
    for k, v in changes.items():
        if v is KeyError:
            del doc[k]
        else:
            doc[k] = v
    return doc


MALFORMED = {
    "missing format": (edit(curve_doc, format=KeyError), r"^format: missing required field"),
    "wrong format": (edit(curve_doc, format="nurbs"), r'^format: must be "gnurbs": got string'),
    "future schema": (edit(curve_doc, schema_version=3), r"^schema_version: unsupported version 3"),
    "periodic in version 1": (edit(curve_doc, periodic=False), r"^periodic: unknown field"),
    "version 2 without periodic": (
        edit(curve_doc, schema_version=2),
        r"^periodic: missing required field",
    ),
    "periodic not a bool": (
        edit(curve_doc, schema_version=2, periodic=0),
        r"^periodic: must be true or false",
    ),
    "periodic claimed for open data": (
        edit(curve_doc, schema_version=2, periodic=True),
        r"^periodic: says true but the data are false",
    ),
    "surface periodic not a pair": (
        edit(surface_doc, schema_version=2, periodic=[False]),
        r"^periodic: must be a list of two booleans",
    ),
    "schema as string": (
        edit(curve_doc, schema_version="1"),
        r"^schema_version: must be an integer",
    ),
    "missing type": (edit(curve_doc, type=KeyError), r"^type: missing required field"),
    "unknown type": (edit(curve_doc, type="volume"), r'^type: must be "curve", "surface"'),
    "missing knots": (edit(curve_doc, knots=KeyError), r"^knots: missing required field"),
    "missing weights": (edit(curve_doc, weights=KeyError), r"^weights: missing required field"),
    "unknown field": (edit(curve_doc, colour="red"), r"^colour: unknown field"),
    "float degree": (edit(curve_doc, degree=2.0), r"^degree: must be an integer: got number 2.0"),
    "boolean degree": (edit(curve_doc, degree=True), r"^degree: must be an integer: got boolean"),
    "negative degree": (edit(curve_doc, degree=-1), r"^degree: must be non-negative"),
    "decreasing knots": (
        edit(curve_doc, knots=[0, 0, 0, 0.7, 0.5, 1, 1]),
        r"^knots: must be non-decreasing: knots\[4\]=0.5 < knots\[3\]=0.7",
    ),
    "knots too short": (
        edit(curve_doc, knots=[0, 0, 0, 1, 1, 1]),
        r"^knots: must have n_ctrl \+ degree \+ 1 = 4 \+ 2 \+ 1 = 7 entries: got 6",
    ),
    "knot multiplicity": (
        edit(curve_doc, knots=[0, 0, 0, 0, 1, 1, 1]),
        r"^knots: knot 0.0 has multiplicity 4 > degree \+ 1 = 3",
    ),
    "string knot": (
        edit(curve_doc, knots=[0, 0, "0", 0.5, 1, 1, 1]),
        r"^knots\[2\]: must be a number",
    ),
    "knots object": (edit(curve_doc, knots={"a": 1}), r"^knots: must be a list"),
    "ragged control points": (
        edit(curve_doc, control_points=[[0, 0], [1, 2, 5], [3, 1], [4, 0]]),
        r"^control_points\[1\]: bad shape: expected 2 entries",
    ),
    "flat control points": (
        edit(curve_doc, control_points=[0, 1, 3, 4]),
        r"^control_points\[0\]: must be a list",
    ),
    "null coordinate": (
        edit(curve_doc, control_points=[[0, 0], [1, None], [3, 1], [4, 0]]),
        r"^control_points\[1\]\[1\]: must be a number: got null",
    ),
    "too few control points": (
        edit(curve_doc, control_points=[[0, 0], [1, 2]], weights=None, knots=[0, 0, 0, 1, 1]),
        r"^control_points: must have at least degree \+ 1 = 3 rows: got 2",
    ),
    "huge integer": (
        edit(curve_doc, control_points=[[0, 0], [1, 10**400], [3, 1], [4, 0]]),
        r"^control_points\[1\]\[1\]: number out of the float64 range",
    ),
    "negative weight": (
        edit(curve_doc, weights=[1, -0.5, 2, 1]),
        r"^weights: must be finite and positive: weights\[\(1,\)\]=-0.5",
    ),
    "zero gnurbs weight": (
        edit(curve_doc, weights=[[1, 1], [1, 0], [1, 1], [1, 1]]),
        r"^weights: must be finite and positive",
    ),
    "weights wrong length": (
        edit(curve_doc, weights=[1, 2, 3]),
        r"^weights: must have shape \(4,\)",
    ),
    "weights too deep": (
        edit(curve_doc, weights=[[[1]]] * 4),
        r"^weights\[0\]: must be a number: got array",
    ),
    "weights string": (edit(curve_doc, weights="uniform"), r"^weights: must be a list"),
    "surface degrees": (
        edit(surface_doc, degrees=[1]),
        r"^degrees: must be a list of two integers",
    ),
    "surface degree type": (
        edit(surface_doc, degrees=[1, "1"]),
        r"^degrees\[1\]: must be an integer",
    ),
    "surface one knot vector": (
        edit(surface_doc, knots=[[0, 0, 1, 1]]),
        r"^knots: must be a list of two knot vectors \[U, V\]: got 1 entries",
    ),
    "surface decreasing v knots": (
        edit(surface_doc, knots=[[0, 0, 1, 1], [0, 0, 0.5, 0.25, 1]]),
        r"^knots\[1\]: must be non-decreasing: knots\[1\]\[3\]=0.25 < knots\[1\]\[2\]=0.5",
    ),
    "surface knots length": (
        edit(surface_doc, knots=[[0, 0, 0.5, 1, 1], [0, 0, 0.5, 1, 1]]),
        r"^knots\[0\]: must have n_ctrl \+ degree \+ 1 = 2 \+ 1 \+ 1 = 4 entries: got 5",
    ),
    "surface curve-shaped control points": (
        edit(surface_doc, control_points=[[0, 0, 0], [1, 1, 1]]),
        r"^control_points\[0\]\[0\]: must be a list",
    ),
    "surface weights shape": (
        edit(surface_doc, weights=[[1, 1], [1, 1]]),
        r"^weights: must have shape \(2, 3\) \(NURBS\) or \(2, 3, 3\)",
    ),
    "collection items not a list": (
        {"format": "gnurbs", "schema_version": 1, "type": "collection", "items": {}},
        r"^items: must be a list of objects",
    ),
    "collection bad item": (
        {
            "format": "gnurbs",
            "schema_version": 1,
            "type": "collection",
            "items": [curve_doc(), edit(curve_doc, knots=[0, 0, 0, 0.7, 0.5, 1, 1])],
        },
        r"^items\[1\]\.knots: must be non-decreasing",
    ),
    "nested collection": (
        {
            "format": "gnurbs",
            "schema_version": 1,
            "type": "collection",
            "items": [{"type": "collection", "items": []}],
        },
        r'^items\[0\]\.type: must be "curve" or "surface"',
    ),
    "item wrong schema": (
        {
            "format": "gnurbs",
            "schema_version": 1,
            "type": "collection",
            "items": [edit(curve_doc, schema_version=0)],
        },
        r"^items\[0\]\.schema_version: unsupported version 0",
    ),
    "item not an object": (
        {"format": "gnurbs", "schema_version": 1, "type": "collection", "items": [[1, 2]]},
        r"^items\[0\]: must be a JSON object: got array",
    ),
    "top-level array": ([curve_doc()], r"^document: must be a JSON object: got array"),
}


@pytest.mark.parametrize("name", list(MALFORMED))
def test_malformed_document_raises_schema_error(name):
    doc, pattern = MALFORMED[name]
    text = json.dumps(doc)
    with pytest.raises(SchemaError, match=pattern):
        gio.loads(text)
    with pytest.raises(SchemaError, match=pattern):
        gio.from_document(json.loads(text))


@pytest.mark.parametrize(
    ("text", "pattern"),
    [
        ("", r"^document: not valid JSON"),
        ('{"format": "gnurbs",', r"^document: not valid JSON"),
        (
            json.dumps(curve_doc()).replace('"weights": [1, 0.5', '"weights": [1, NaN'),
            r"^document: NaN is not a valid JSON number",
        ),
        (
            json.dumps(curve_doc()).replace("[1, 2]", "[1, 1e999]"),  # parses as inf
            r"^control_points\[1\]\[1\]: number out of the float64 range",
        ),
        (
            json.dumps(curve_doc()).replace("[1, 0.5,", "[1, -Infinity,"),
            r"-Infinity is not a valid",
        ),
        (
            json.dumps(curve_doc()).replace('"degree": 2,', '"degree": 2, "knots": [0, 1],'),
            r"^knots: field appears more than once",
        ),
    ],
)
def test_invalid_json_text(text, pattern):
    with pytest.raises(SchemaError, match=pattern):
        gio.loads(text)


def test_schema_error_is_a_value_error_and_valid_docs_load():
    assert issubclass(SchemaError, ValueError)
    assert isinstance(gio.loads(json.dumps(curve_doc())), Curve)
    s = gio.loads(json.dumps(surface_doc()))
    assert isinstance(s, Surface) and s.weights is None
    # S(u, v) of the bilinear-in-u, linear-in-v net above at (1/2, 1/4): by hand (0.5, 0.5, 0.25).
    np.testing.assert_allclose(s.evaluate([0.5], [0.25]), [[0.5, 0.5, 0.25]], rtol=0, atol=1e-15)
    assert gnurbs.io.json.SCHEMA_VERSION == 2  # version 1 files (curve_doc) still load


# --------------------------------------------------------------------------- periodic geometry


def test_periodic_flag_round_trips_and_version_1_files_are_detected():
    c = gnurbs.periodic_curve(3, [[1, 0], [0, 1], [-1, 0], [0, -1], [0.5, -1]], [1, 2, 1, 2, 1])
    doc = json.loads(gio.dumps(c))
    assert doc["periodic"] is True
    back = gio.loads(gio.dumps(c))
    assert back.is_periodic and back.allclose(c, atol=0)
    assert np.array_equal(back.evaluate([1.25, -3.75]), c.evaluate([0.25, 0.25]))
    old = {k: v for k, v in doc.items() if k != "periodic"} | {"schema_version": 1}
    assert gio.loads(json.dumps(old)).is_periodic  # version 1: detected from the data
    lie = doc | {"periodic": False}
    with pytest.raises(SchemaError, match=r"^periodic: says false but the data are true"):
        gio.loads(json.dumps(lie))
    s = gnurbs.periodic_surface((2, 1), np.arange(24.0).reshape(4, 2, 3), periodic=(False, True))
    sdoc = json.loads(gio.dumps(s))
    assert sdoc["periodic"] == [False, True]
    assert gio.loads(json.dumps(sdoc)).is_periodic == (False, True)
