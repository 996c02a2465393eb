"""Fuzz: JSON documents, by a seeded mutation fuzzer and by hypothesis (issue 13).

The mutation fuzzer starts from valid documents (B-spline, NURBS, GNURBS
curves, a surface, a collection; small ones and one large enough for the bulk
numeric path) and applies random edits: byte flips, insertions and deletions,
token swaps (numbers for ``NaN``, ``1e999``, huge integers, strings, ``null``,
nested lists), truncation, duplication of a field, BOMs and invalid UTF-8.
Every case must load as finite geometry or raise ``SchemaError``. The seed is
fixed, so CI runs the same cases every time.
"""

from __future__ import annotations

import json
import random

import numpy as np
from fuzzlib import run_case
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gnurbs
from gnurbs import SchemaError
from gnurbs import io as gio

N_MUTATIONS = 3000


def _seeds() -> list[bytes]:
    rng = np.random.default_rng(0)
    c = gnurbs.Curve(2, [0, 0, 0, 0.5, 1, 1, 1], [[0, 0], [1, 2], [2, -1], [3, 0]])
    n = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], [1, 0.7071067811865476, 1])
    g = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 1.0], [2.0, 3.0]], [[1.0, 2.0], [3.0, 0.5]])
    s = gnurbs.Surface((1, 1), ([0, 0, 1, 1], [0, 0, 1, 1]), rng.standard_normal((2, 2, 3)))
    big = gnurbs.Curve(
        3, np.r_[[0] * 3, np.linspace(0, 1, 58), [1] * 3], rng.standard_normal((60, 3))
    )
    docs = [gio.dumps(x) for x in (c, n, g, s, [c, s], big)]
    return [d.encode() for d in docs]


TOKENS = [
    b"NaN",
    b"1e999",
    b"-1e999",
    b"9" * 400,
    b"9" * 5000,
    b'"x"',
    b"null",
    b"true",
    b"[]",
    b"[[1]]",
    b"{}",
    b"-0",
    b"1e-400",
    b"0.5",
    b"-1",
    b"2",
    b"01",
    b"+1",
    b".5",
    b"1e",
    b"1.7976931348623157e308",
    b"5e-324",
    b'"curve"',
    b'"surface"',
    b'"collection"',
    b"\xef\xbb\xbf",
    b"\xff",
    b"\xc3",
    b"\\u0000",
    b'"\\ud800"',
    b"[" * 50,
    b"]" * 5,
]


def _mutate(rng: random.Random, data: bytes) -> bytes:
    b = bytearray(data)
    for _ in range(rng.randint(1, 3)):
        op = rng.randrange(7)
        i = rng.randrange(len(b) + 1)
        if op == 0 and b:  # flip a byte
            b[min(i, len(b) - 1)] = rng.randrange(256)
        elif op == 1:  # insert a token
            b[i:i] = rng.choice(TOKENS)
        elif op == 2 and b:  # delete a run
            del b[i : i + rng.randint(1, 8)]
        elif op == 3:  # replace one number by a token
            text = bytes(b)
            starts = [
                k
                for k in range(1, len(text))
                if text[k] in b"0123456789" and text[k - 1] in b" [,-"
            ]
            if starts:
                k = rng.choice(starts)
                end = k
                while end < len(text) and text[end] in b"0123456789.eE+-":
                    end += 1
                b[k:end] = rng.choice(TOKENS)
        elif op == 4:  # truncate
            del b[i:]
        elif op == 5:  # duplicate a slice
            j = rng.randrange(len(b) + 1)
            lo, hi = min(i, j), max(i, j)
            b[hi:hi] = b[lo:hi][:200]
        else:  # BOM or an invalid byte at the start
            b[0:0] = rng.choice([b"\xef\xbb\xbf", b"\xfe\xff", b"\x00", b" "])
    return bytes(b)


def _check(out, label):
    items = out if isinstance(out, list) else [out]
    for x in items:
        assert isinstance(x, gnurbs.Curve | gnurbs.Surface), label
        gnurbs_finite(x, label)


def gnurbs_finite(x, label):
    from fuzzlib import finite

    finite(x, label)


def test_mutated_documents_load_or_raise_schema_error():
    rng = random.Random(13)
    seeds = _seeds()
    for k in range(N_MUTATIONS):
        data = _mutate(rng, rng.choice(seeds))
        as_text = k % 2 == 1
        if as_text:
            try:
                payload: bytes | str = data.decode("utf-8")
            except UnicodeDecodeError:
                payload = data
        else:
            payload = data
        out = run_case(
            "json-mutation",
            f"loads(mutation {k}: {data[:120]!r})",
            lambda p=payload: gio.loads(p),
            check=_check,
        )
        if out is not None and isinstance(payload, bytes):
            # what loads accepted, the standard library parser also reads the same way
            ref = gio.from_document(json.loads(payload.removeprefix(b"\xef\xbb\xbf")))
            a = out if isinstance(out, list) else [out]
            b = ref if isinstance(ref, list) else [ref]
            assert len(a) == len(b)
            for x, y in zip(a, b, strict=True):
                assert np.array_equal(x.control_points, y.control_points)


json_values = st.recursive(
    st.one_of(
        st.none(), st.booleans(), st.floats(allow_nan=False), st.integers(), st.text(max_size=5)
    ),
    lambda inner: st.one_of(
        st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=8), inner, max_size=4)
    ),
    max_leaves=12,
)
FIELDS = [
    "format",
    "schema_version",
    "type",
    "degree",
    "degrees",
    "knots",
    "control_points",
    "weights",
    "items",
    "periodic",
]


@settings(max_examples=1500, deadline=None, database=None, suppress_health_check=list(HealthCheck))
@given(
    st.dictionaries(st.sampled_from(FIELDS), json_values, max_size=8), st.sampled_from([0, 1, 2])
)
def test_arbitrary_documents_raise_schema_error(doc, header):
    if header:
        doc = {"format": "gnurbs", "schema_version": header, **doc}
    text = json.dumps(doc)
    out = run_case("json-hypothesis", f"loads({text[:150]})", lambda: gio.loads(text), check=_check)
    del out


def test_schema_error_is_what_the_mutations_raise():
    # the fuzzer's reference property, on one explicit case
    try:
        gio.loads(b"\xff")
    except SchemaError as exc:
        assert str(exc).startswith("document: not UTF-8 text")
