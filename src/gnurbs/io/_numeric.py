"""Fast, strict reading of the large numeric arrays of a JSON document.

:func:`json.loads` builds one Python float (24 bytes) and one list per row of
numbers, about 16 times the size of the text for a control net, at about
15 MB/s. The arrays of a gnurbs document are rectangular nested lists of
numbers, so :func:`split_numeric` finds each large one in the text (outside
strings), checks it is rectangular and that every token is a JSON number
(RFC 8259 grammar, checked with vectorized byte classes), parses all of its
numbers at once with NumPy (``np.fromstring``: the same correctly rounded
conversion as ``float()``) and replaces it in the text by a placeholder
string. The rest of the document, now small, goes through :mod:`json`.

A group that fails any check stays in the text, so :mod:`json` and the
schema checks report the error as they would without this module.
"""

from __future__ import annotations

import re
import secrets
import warnings
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["Numeric", "split_numeric", "restore"]

MIN_GROUP_BYTES = 512
"""Groups shorter than this stay in the text (parsed by :mod:`json`)."""

_STRING_OR_GROUP = re.compile(
    rb'"(?:[^"\\]|\\.)*"|\[[0-9eE.+\- \t\n\r,\[\]]{%d,}\]' % (MIN_GROUP_BYTES - 2), re.DOTALL
)
_DELETE_NUMBERS = b"0123456789.eE+- \t\n\r"
_BRACKETS_TO_SPACE = bytes.maketrans(b"[]", b"  ")

# Byte classes: 0 separator (comma, space, bracket), 1 digit 1-9, 2 '.', 3 'e'/'E',
# 4 '+', 5 '-', 6 digit 0.
_CLASS = np.zeros(256, np.uint8)
_CLASS[ord("1") : ord("9") + 1] = 1
_CLASS[ord(".")] = 2
_CLASS[ord("e")] = _CLASS[ord("E")] = 3
_CLASS[ord("+")] = 4
_CLASS[ord("-")] = 5
_CLASS[ord("0")] = 6

# Allowed (previous, current) class pairs of the JSON number grammar.
_OK_PAIR = np.zeros(64, bool)
for _prev, _cur in [
    (0, 0), (0, 1), (0, 6), (0, 5),
    (1, 0), (1, 1), (1, 6), (1, 2), (1, 3),
    (6, 0), (6, 1), (6, 6), (6, 2), (6, 3),
    (2, 1), (2, 6),
    (3, 1), (3, 6), (3, 4), (3, 5),
    (4, 1), (4, 6),
    (5, 1), (5, 6),
]:  # fmt: skip
    _OK_PAIR[_prev * 8 + _cur] = True


class Numeric:
    """A parsed rectangular array standing where the document had nested lists."""

    __slots__ = ("array",)

    def __init__(self, array: NDArray[np.float64]) -> None:
        self.array = array


def _shape(skeleton: bytes) -> tuple[int, ...] | None:
    """Shape of a rectangular nested list from its skeleton (``b"[[,,],[,,]]"``), else None."""
    depth = len(skeleton) - len(skeleton.lstrip(b"["))
    if depth == 0 or b"[]" in skeleton:
        return None
    lengths = []
    for k in range(depth):
        end = skeleton.find(b"]" * (depth - k))
        if end < 0:
            return None
        lengths.append(end + (depth - k) - k)
    shape: list[int] = []
    child = 0  # skeleton length of a number
    for length in reversed(lengths):
        n, rem = divmod(length - 1, child + 1)
        if rem or n < 1:
            return None
        shape.append(n)
        child = length
    shape.reverse()
    # Canonical skeleton of that shape; equality proves the group rectangular.
    text = b""
    for n in reversed(shape):
        text = b"[" + b",".join([text] * n) + b"]"
    return tuple(shape) if text == skeleton else None


def _chunk_tokens(flat: bytes) -> int:
    """Number of tokens of ``flat`` if each is a JSON number, else -1."""
    cls = _CLASS[np.frombuffer(flat, np.uint8)]
    pad = np.zeros(cls.size + 2, np.uint8)
    pad[1:-1] = cls
    pair = pad[:-1] * np.uint8(8)
    pair += pad[1:]
    if not _OK_PAIR[pair].all():
        return -1
    del pair
    starts = np.flatnonzero(pad[1:-1].astype(bool) & ~pad[:-2].astype(bool))
    # Leading zero of the integer part ("01", "-01").
    first = starts + (cls[starts] == 5)
    nxt = cls[np.minimum(first + 1, cls.size - 1)]
    if np.any((cls[first] == 6) & ((nxt == 1) | (nxt == 6)) & (first + 1 < cls.size)):
        return -1
    # At most one '.' and one exponent per token, the '.' before the exponent.
    dots = np.flatnonzero(cls == 2)
    exps = np.flatnonzero(cls == 3)
    dot_tok = np.searchsorted(starts, dots, side="right")
    exp_tok = np.searchsorted(starts, exps, side="right")
    if np.any(np.diff(dot_tok) == 0) or np.any(np.diff(exp_tok) == 0):
        return -1
    if dots.size and exps.size:
        i = np.minimum(np.searchsorted(dot_tok, exp_tok), dot_tok.size - 1)
        same = dot_tok[i] == exp_tok
        if np.any(dots[i[same]] > exps[same]):
            return -1
    return int(starts.size)


_CHUNK = 1 << 22


def _numbers_valid(flat: bytes, count: int) -> bool:
    """Every token of ``flat`` (brackets blanked) is a JSON number and there are ``count``.

    Checked in chunks of about 4 MB cut at commas (tokens never span a comma),
    so the byte-class arrays stay small whatever the document's size.
    """
    total, begin = 0, 0
    while begin < len(flat):
        end = len(flat) if len(flat) - begin <= _CHUNK else flat.find(b",", begin + _CHUNK) + 1
        if end <= 0:
            end = len(flat)
        n = _chunk_tokens(flat[begin:end])
        if n < 0:
            return False
        total, begin = total + n, end
    return total == count


def _parse_group(group: bytes) -> NDArray[np.float64] | None:
    skeleton = group.translate(None, _DELETE_NUMBERS)
    shape = _shape(skeleton)
    if shape is None:
        return None
    count = int(np.prod(shape))
    flat = group.translate(_BRACKETS_TO_SPACE)
    if not _numbers_valid(flat, count):
        return None
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            values = np.fromstring(flat, dtype=np.float64, sep=",")
        except (ValueError, DeprecationWarning):
            return None
    if values.size != count:
        return None
    return values.reshape(shape)


def split_numeric(data: bytes) -> tuple[bytes, str, list[NDArray[np.float64]]]:
    """Replace each large rectangular numeric group of ``data`` by a placeholder string.

    Returns the new text, the placeholder prefix (random per call, so no
    string of the document can collide with it) and the parsed arrays.
    """
    tag = "\u0001gnurbs-" + secrets.token_hex(8) + ":"
    tag_bytes = tag.encode("ascii").replace(b"\x01", b"\\u0001")
    pieces: list[bytes] = []
    arrays: list[NDArray[np.float64]] = []
    last = 0
    for m in _STRING_OR_GROUP.finditer(data):
        if data[m.start()] == 0x22:  # a string: skipped whole, groups inside it are text
            continue
        parsed = _parse_group(m.group())
        if parsed is None:
            continue
        pieces += [data[last : m.start()], b'"', tag_bytes, str(len(arrays)).encode(), b'"']
        arrays.append(parsed)
        last = m.end()
    if not arrays:
        return data, tag, arrays
    pieces.append(data[last:])
    return b"".join(pieces), tag, arrays


def restore(doc: Any, tag: str, arrays: list[NDArray[np.float64]]) -> Any:
    """Replace the placeholder strings of a parsed document by :class:`Numeric` arrays."""
    if isinstance(doc, str):
        if doc.startswith(tag):
            return Numeric(arrays[int(doc[len(tag) :])])
        return doc
    if isinstance(doc, dict):
        return {k: restore(v, tag, arrays) for k, v in doc.items()}
    if isinstance(doc, list):
        if doc and not any(isinstance(x, str | list | dict) for x in doc):
            return doc
        return [restore(v, tag, arrays) for v in doc]
    return doc
