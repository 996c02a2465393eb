"""The canonical gnurbs JSON format (schema version 2), documented in ``docs/schema.md``.

A document is one JSON object::

    {"format": "gnurbs", "schema_version": 2, "type": "curve", "degree": 2,
     "knots": [...], "control_points": [[...], ...], "weights": null, "periodic": false}

``type`` is ``"curve"``, ``"surface"`` (``degrees``, ``knots`` as a pair of
vectors) or ``"collection"`` (``items``: a list of curve and surface objects).
``weights`` is ``null`` (B-spline), an array shaped like the control grid
(NURBS) or shaped like the control points (GNURBS, one weight per coordinate).
``periodic`` (``[u, v]`` for surfaces, new in version 2) states whether the
geometry is periodic (:attr:`gnurbs.Curve.is_periodic`); the reader checks it
against the data. Version 1 files (no ``periodic``) are read as well.

Floats are written with Python's shortest round-tripping ``repr``, so a
save/load cycle reproduces every float64 bit for bit (subnormals and ``-0.0``
included). Reading is strict: every malformed document raises
:class:`~gnurbs.SchemaError` whose message starts with the path of the bad
field (``"items[1].knots[0]: must be non-decreasing: ..."``).
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._errors import (
    ArgumentTypeError,
    ControlPointError,
    DegreeError,
    GnurbsError,
    KnotVectorError,
    SchemaError,
    ShapeError,
    WeightError,
)
from .._guards import as_path, atomic_write, bounded_int
from ..core.curve import Curve
from ..core.surface import Surface
from ._numeric import Numeric, restore, split_numeric

__all__ = [
    "SCHEMA_VERSION",
    "MAX_BYTES",
    "MAX_NUMBERS",
    "dumps",
    "loads",
    "save",
    "load",
    "to_document",
    "from_document",
]

SCHEMA_VERSION = 2
"""The schema version this module writes; it reads this one and version 1."""

MAX_BYTES = 2**28
"""Default largest document :func:`load` and :func:`loads` read (256 MiB; ``max_bytes=``)."""

MAX_NUMBERS = 2**25
"""Default largest count of numbers in one document (33,554,432; ``max_numbers=``)."""

_MAX_INT_DIGITS = 400  # integers longer than this are beyond float64 (and any degree)

_READABLE = (1, 2)
_FORMAT = "gnurbs"
_HEADER = ("format", "schema_version")
_FIELDS_V1 = {
    "curve": ("type", "degree", "knots", "control_points", "weights"),
    "surface": ("type", "degrees", "knots", "control_points", "weights"),
    "collection": ("type", "items"),
}
_FIELDS = {
    "curve": (*_FIELDS_V1["curve"], "periodic"),
    "surface": (*_FIELDS_V1["surface"], "periodic"),
    "collection": ("type", "items"),
}

Geometry = Curve | Surface


# --------------------------------------------------------------------------- writing


def _floats(a: Any) -> Any:
    """Nested lists of Python floats (exact: ``float64 -> float`` loses nothing)."""
    return np.asarray(a, dtype=np.float64).tolist()


def _geometry_document(obj: Any, path: str) -> dict[str, Any]:
    if isinstance(obj, Curve):
        return {
            "type": "curve",
            "degree": int(obj.degree),
            "knots": _floats(obj.knots),
            "control_points": _floats(obj.control_points),
            "weights": None if obj.weights is None else _floats(obj.weights),
            "periodic": bool(obj.is_periodic),
        }
    if isinstance(obj, Surface):
        return {
            "type": "surface",
            "degrees": [int(obj.degrees[0]), int(obj.degrees[1])],
            "knots": [_floats(obj.knots[0]), _floats(obj.knots[1])],
            "control_points": _floats(obj.control_points),
            "weights": None if obj.weights is None else _floats(obj.weights),
            "periodic": [bool(obj.is_periodic[0]), bool(obj.is_periodic[1])],
        }
    raise ArgumentTypeError(
        f"{path}: cannot serialize {type(obj).__name__}: expected a Curve, a Surface or a "
        "list of them"
    )


def to_document(obj: Geometry | Sequence[Geometry]) -> dict[str, Any]:
    """The JSON-ready ``dict`` of a curve, a surface or a list of them.

    Parameters
    ----------
    obj : Curve, Surface, or sequence of Curve and Surface
        A sequence is stored as ``"type": "collection"``.

    Returns
    -------
    dict
        Plain Python values (``int``, ``float``, ``str``, ``list``, ``None``).
    """
    if isinstance(obj, Curve | Surface):
        body = _geometry_document(obj, "document")
    elif isinstance(obj, list | tuple):
        body = {
            "type": "collection",
            "items": [_geometry_document(o, f"items[{i}]") for i, o in enumerate(obj)],
        }
    else:
        body = _geometry_document(obj, "document")
    return {"format": _FORMAT, "schema_version": SCHEMA_VERSION, **body}


def _is_leaf_list(value: Any) -> bool:
    return isinstance(value, list) and not any(isinstance(x, list | dict) for x in value)


def _format(value: Any, indent: int) -> str:
    """JSON text; lists of scalars on one line, deeper lists one element per line."""
    if isinstance(value, dict):
        pad = " " * (indent + 2)
        inner = ",\n".join(
            f"{pad}{json.dumps(k)}: {_format(v, indent + 2)}" for k, v in value.items()
        )
        return "{\n" + inner + "\n" + " " * indent + "}"
    if isinstance(value, list) and value and not _is_leaf_list(value):
        pad = " " * (indent + 2)
        inner = ",\n".join(pad + _format(v, indent + 2) for v in value)
        return "[\n" + inner + "\n" + " " * indent + "]"
    # json.dumps writes float.__repr__, the shortest string that round-trips.
    return json.dumps(value, allow_nan=False)


def dumps(obj: Geometry | Sequence[Geometry]) -> str:
    """Serialize a curve, a surface or a list of them to JSON text.

    Parameters
    ----------
    obj : Curve, Surface, or sequence of Curve and Surface

    Returns
    -------
    str
        The JSON text, ending with a newline.

    Examples
    --------
    >>> from gnurbs import Curve
    >>> c = Curve(1, [0, 0, 1, 1], [[0.1, 0.0], [1.0, 2.0]])
    >>> c2 = loads(dumps(c))
    >>> c2.knots.tolist(), c2.control_points.tolist(), c2.weights
    ([0.0, 0.0, 1.0, 1.0], [[0.1, 0.0], [1.0, 2.0]], None)
    """
    try:
        return _format(to_document(obj), 0) + "\n"
    except ValueError as exc:  # NaN or infinity from an unvalidated object
        if isinstance(exc, GnurbsError):
            raise
        raise SchemaError(f"document: cannot serialize non-finite values: {exc}") from None


def save(obj: Geometry | Sequence[Geometry], path: str | os.PathLike[str]) -> Path:
    """Write ``dumps(obj)`` to ``path`` (UTF-8, no byte-order mark) and return the path.

    The write is atomic (a temporary file in the same directory, then a
    rename): a crash or a full disk never leaves a truncated file.

    Parameters
    ----------
    obj : Curve, Surface, or sequence of Curve and Surface
    path : str or os.PathLike

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    return atomic_write(path, dumps(obj))


# --------------------------------------------------------------------------- reading


def _reject_constant(name: str) -> Any:
    raise SchemaError(f"document: {name} is not a valid JSON number (values must be finite)")


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in pairs:
        if k in out:
            raise SchemaError(f"{k}: field appears more than once")
        out[k] = v
    return out


def _is_number(x: Any) -> bool:
    return isinstance(x, int | float) and not isinstance(x, bool)


def _path(field: str, index: Sequence[int]) -> str:
    return field + "".join(f"[{i}]" for i in index)


def _numeric_array(value: Numeric, field: str, ndim: int, what: str) -> NDArray[np.float64]:
    a = value.array
    if a.ndim < ndim:
        idx = (0,) * a.ndim
        raise SchemaError(
            f"{_path(field, idx)}: must be a list (an array of {what}): "
            f"got number {float(a[idx])!r}"
        )
    if a.ndim > ndim:
        raise SchemaError(f"{_path(field, (0,) * ndim)}: must be a number: got array")
    return _finite(a, field)


def _finite(a: NDArray[np.float64], field: str) -> NDArray[np.float64]:
    bad = np.argwhere(~np.isfinite(a))
    if bad.size:
        idx = tuple(int(i) for i in bad[0])
        raise SchemaError(f"{_path(field, idx)}: number out of the float64 range")
    return a


def _array(value: Any, field: str, ndim: int, what: str) -> NDArray[np.float64]:
    """Check a rectangular nested list of numbers of depth ``ndim``; return float64.

    Paths of bad entries are built only when an error is raised.
    """
    if isinstance(value, Numeric):
        return _numeric_array(value, field, ndim, what)
    level: list[Any] = [value]
    shape: list[int] = []

    def where(j: int) -> str:
        # Index path of the j-th item of the current level (recomputed on error only).
        idx: list[int] = []
        for n in reversed(shape):
            j, r = divmod(j, n) if n else (j, 0)
            idx.append(r)
        return _path(field, tuple(reversed(idx)))

    for _ in range(ndim):
        n = None
        next_level: list[Any] = []
        for j, item in enumerate(level):
            if isinstance(item, Numeric):
                raise SchemaError(f"{where(j)}: bad shape: a nested array is too large or ragged")
            if not isinstance(item, list):
                raise SchemaError(
                    f"{where(j)}: must be a list (an array of {what}): got {_json_type(item)}"
                )
            if n is None:
                n = len(item)
            elif len(item) != n:
                raise SchemaError(
                    f"{where(j)}: bad shape: expected {n} entries like its siblings, got "
                    f"{len(item)} ({field} must be a rectangular array of {what})"
                )
            next_level.extend(item)
        shape.append(0 if n is None else n)
        level = next_level
    for j, item in enumerate(level):
        if not _is_number(item):
            raise SchemaError(f"{where(j)}: must be a number: got {_json_type(item)}")
    try:
        a = np.array(level, dtype=np.float64).reshape(shape)
    except OverflowError:  # an integer beyond the float64 range
        j = next(j for j, x in enumerate(level) if isinstance(x, int) and abs(x) > 2**1024)
        raise SchemaError(f"{where(j)}: number out of the float64 range") from None
    return _finite(a, field)


def _json_type(x: Any) -> str:
    if x is None:
        return "null"
    if isinstance(x, bool):
        return f"boolean {json.dumps(x)}"
    if isinstance(x, str):
        return f"string {json.dumps(x)[:40]}"
    if isinstance(x, dict):
        return "object"
    if isinstance(x, list | Numeric):
        return "array"
    return f"number {x!r}"


def _get(doc: dict[str, Any], key: str, prefix: str) -> Any:
    if key not in doc:
        raise SchemaError(f"{prefix}{key}: missing required field")
    return doc[key]


def _check_fields(doc: dict[str, Any], allowed: Sequence[str], prefix: str) -> None:
    for key in doc:
        if key not in allowed:
            raise SchemaError(f"{prefix}{key}: unknown field (allowed: {', '.join(allowed)})")
    for key in allowed:
        _get(doc, key, prefix)


def _check_header(doc: dict[str, Any], prefix: str, *, required: bool) -> int | None:
    if required or "format" in doc:
        fmt = _get(doc, "format", prefix)
        if fmt != _FORMAT:
            raise SchemaError(f'{prefix}format: must be "{_FORMAT}": got {_json_type(fmt)}')
    if required or "schema_version" in doc:
        ver = _get(doc, "schema_version", prefix)
        if not isinstance(ver, int) or isinstance(ver, bool):
            raise SchemaError(f"{prefix}schema_version: must be an integer: got {_json_type(ver)}")
        if ver not in _READABLE:
            raise SchemaError(
                f"{prefix}schema_version: unsupported version {ver}: this gnurbs reads versions "
                f"{', '.join(map(str, _READABLE))}"
            )
        return int(ver)
    return None


def _check_periodic(obj: Any, doc: dict[str, Any], prefix: str, version: int) -> Any:
    """The ``periodic`` field of version 2 must state what the data are."""
    if version < 2:
        return obj
    flag = doc["periodic"]
    found = obj.is_periodic
    if isinstance(obj, Curve):
        if not isinstance(flag, bool):
            raise SchemaError(f"{prefix}periodic: must be true or false: got {_json_type(flag)}")
        ok = flag == found
    else:
        if not (
            isinstance(flag, list) and len(flag) == 2 and all(isinstance(f, bool) for f in flag)
        ):
            raise SchemaError(
                f"{prefix}periodic: must be a list of two booleans [u, v]: got {_json_type(flag)}"
            )
        ok = tuple(flag) == found
    if not ok:
        raise SchemaError(
            f"{prefix}periodic: says {json.dumps(flag)} but the data are "
            f"{json.dumps(found if isinstance(found, bool) else list(found))}: periodic means "
            "knots with knots[i + L] = knots[i] + period and the last control rows (and weights) "
            "repeating the first (gnurbs.Curve.is_periodic)"
        )
    return obj


_ERROR_FIELDS: tuple[tuple[type[GnurbsError], str], ...] = (
    (DegreeError, "degree"),
    (KnotVectorError, "knots"),
    (ControlPointError, "control_points"),
    (WeightError, "weights"),
    (ShapeError, "weights"),
)


def _reword(exc: GnurbsError, prefix: str, fields: Sequence[str], default: str) -> SchemaError:
    """Turn ``"knots[0] must be non-decreasing: ..."`` into ``"knots[0]: must be ..."``."""
    # NumPy 2 scalar reprs (np.float64(0.5)) read as plain numbers in a file's error.
    msg = re.sub(r"np\.(?:float|int)\d+\(([^()]*)\)", r"\1", str(exc))
    head = msg.split(" ", 1)[0].rstrip(":")
    for f in fields:
        if head == f or head.startswith(f + "["):
            rest = msg[len(head) :].lstrip(": ")
            return SchemaError(f"{prefix}{head}: {rest}")
    for cls, f in _ERROR_FIELDS:
        if isinstance(exc, cls):
            default = f
            break
    return SchemaError(f"{prefix}{default}: {msg}")


def _weights(value: Any, field: str, grid_ndim: int) -> NDArray[np.float64] | None:
    if value is None:
        return None
    # NURBS weights have the grid's rank, GNURBS weights one more axis.
    if isinstance(value, Numeric):
        depth = value.array.ndim
        if depth in (grid_ndim, grid_ndim + 1):
            return _array(value, field, depth, "positive numbers")
        return _array(value, field, grid_ndim, "positive numbers")
    depth, item = 0, value
    while isinstance(item, list) and item:
        depth, item = depth + 1, item[0]
        if isinstance(item, Numeric):
            depth += item.array.ndim
            break
    if not isinstance(value, list) or depth not in (grid_ndim, grid_ndim + 1):
        return _array(value, field, grid_ndim, "positive numbers")
    return _array(value, field, depth, "positive numbers")


def _read_curve(doc: dict[str, Any], prefix: str, version: int) -> Curve:
    _check_fields(doc, (_FIELDS if version >= 2 else _FIELDS_V1)["curve"], prefix)
    degree = doc["degree"]
    if not isinstance(degree, int) or isinstance(degree, bool):
        raise SchemaError(f"{prefix}degree: must be an integer: got {_json_type(degree)}")
    knots = _array(doc["knots"], prefix + "knots", 1, "numbers")
    cp = _array(doc["control_points"], prefix + "control_points", 2, "numbers")
    w = _weights(doc["weights"], prefix + "weights", 1)
    try:
        c = Curve(degree, knots, cp, w)
    except GnurbsError as exc:
        fields = ("degree", "knots", "control_points", "weights")
        raise _reword(exc, prefix, fields, "document") from None
    return _check_periodic(c, doc, prefix, version)


def _read_surface(doc: dict[str, Any], prefix: str, version: int) -> Surface:
    _check_fields(doc, (_FIELDS if version >= 2 else _FIELDS_V1)["surface"], prefix)
    degrees = doc["degrees"]
    if not (isinstance(degrees, list) and len(degrees) == 2):
        raise SchemaError(
            f"{prefix}degrees: must be a list of two integers [p, q]: got {_json_type(degrees)}"
        )
    for i, d in enumerate(degrees):
        if not isinstance(d, int) or isinstance(d, bool):
            raise SchemaError(f"{prefix}degrees[{i}]: must be an integer: got {_json_type(d)}")
    knots = doc["knots"]
    if isinstance(knots, Numeric) and knots.array.ndim >= 1:
        knots = [Numeric(row) for row in knots.array]
    if not (isinstance(knots, list) and len(knots) == 2):
        raise SchemaError(
            f"{prefix}knots: must be a list of two knot vectors [U, V]: got "
            f"{_json_type(knots) if not isinstance(knots, list) else f'{len(knots)} entries'}"
        )
    ku = _array(knots[0], prefix + "knots[0]", 1, "numbers")
    kv = _array(knots[1], prefix + "knots[1]", 1, "numbers")
    cp = _array(doc["control_points"], prefix + "control_points", 3, "numbers")
    w = _weights(doc["weights"], prefix + "weights", 2)
    try:
        s = Surface((degrees[0], degrees[1]), (ku, kv), cp, w)
    except GnurbsError as exc:
        fields = ("degrees", "knots", "control_points", "weights")
        raise _reword(exc, prefix, fields, "document") from None
    return _check_periodic(s, doc, prefix, version)


def _read_geometry(doc: Any, prefix: str, *, top: bool, version: int = SCHEMA_VERSION) -> Any:
    where = prefix.rstrip(".") or "document"
    if not isinstance(doc, dict):
        raise SchemaError(f"{where}: must be a JSON object: got {_json_type(doc)}")
    own = _check_header(doc, prefix, required=top)
    version = version if own is None else own
    body = {k: v for k, v in doc.items() if k not in _HEADER}
    kind = _get(body, "type", prefix)
    if kind == "curve":
        return _read_curve(body, prefix, version)
    if kind == "surface":
        return _read_surface(body, prefix, version)
    if kind == "collection" and top:
        _check_fields(body, _FIELDS["collection"], prefix)
        items = body["items"]
        if not isinstance(items, list):
            raise SchemaError(f"{prefix}items: must be a list of objects: got {_json_type(items)}")
        return [
            _read_geometry(it, f"{prefix}items[{i}].", top=False, version=version)
            for i, it in enumerate(items)
        ]
    allowed = '"curve", "surface" or "collection"' if top else '"curve" or "surface"'
    raise SchemaError(f"{prefix}type: must be {allowed}: got {_json_type(kind)}")


def from_document(doc: Any) -> Geometry | list[Geometry]:
    """Curve, Surface or list of them from a parsed JSON document (see :func:`loads`).

    Parameters
    ----------
    doc : dict
        A parsed JSON document.

    Returns
    -------
    Curve, Surface, or list of Curve and Surface
    """
    return _read_geometry(doc, "", top=True)


class _HugeInteger(float):
    """An integer literal beyond float64 (and any degree): infinite, named by its length."""

    digits: int

    def __repr__(self) -> str:
        return f"(an integer of {self.digits} digits, out of range)"


def _parse_int(text: str) -> int | float:
    """Python ints, except literals too long for ``int()``'s digit limit and float64."""
    digits = len(text.lstrip("-"))
    if digits > _MAX_INT_DIGITS:
        huge = _HugeInteger(float("-inf") if text.startswith("-") else float("inf"))
        huge.digits = digits
        return huge
    return int(text)


def _as_bytes(text: str | bytes | bytearray | memoryview, max_bytes: int) -> bytes:
    """UTF-8 bytes of a document, its byte-order mark removed, checked against ``max_bytes``."""
    if isinstance(text, str):
        if len(text) > max_bytes:
            raise SchemaError(
                f"document: {len(text)} characters exceed max_bytes={max_bytes} (docs/limits.md)"
            )
        try:
            data = text.encode("utf-8")
        except UnicodeEncodeError as exc:
            raise SchemaError(f"document: not valid Unicode text: {exc.reason}") from None
    elif isinstance(text, bytes | bytearray | memoryview):
        data = bytes(text)
    else:
        raise SchemaError(f"document: must be str or bytes: got {type(text).__name__}")
    if len(data) > max_bytes:
        raise SchemaError(
            f"document: {len(data)} bytes exceed max_bytes={max_bytes} (docs/limits.md)"
        )
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    return data


def _count_numbers(doc: Any, max_numbers: int) -> None:
    total = 0
    stack = [doc]
    while stack:
        item = stack.pop()
        if isinstance(item, Numeric):
            total += item.array.size
        elif isinstance(item, dict):
            stack.extend(item.values())
        elif isinstance(item, list):
            total += len(item)
            stack.extend(x for x in item if isinstance(x, list | dict | Numeric))
        if total > max_numbers:
            raise SchemaError(
                f"document: more than max_numbers={max_numbers} numbers (docs/limits.md)"
            )


def _parse(data: bytes, max_numbers: int) -> Any:
    try:
        if not data.isascii():
            data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SchemaError(
            f"document: not UTF-8 text: byte 0x{data[exc.start]:02x} at offset {exc.start}"
        ) from None
    try:
        skeleton, tag, arrays = split_numeric(data)
        if sum(a.size for a in arrays) > max_numbers:
            raise SchemaError(
                f"document: more than max_numbers={max_numbers} numbers (docs/limits.md)"
            )
        doc = json.loads(
            skeleton.decode("utf-8"),
            object_pairs_hook=_no_duplicates,
            parse_constant=_reject_constant,
            parse_int=_parse_int,
        )
    except json.JSONDecodeError as exc:
        raise SchemaError(f"document: not valid JSON: {exc}") from None
    except RecursionError:
        raise SchemaError("document: nested too deeply") from None
    except MemoryError:
        raise SchemaError(
            "document: out of memory while parsing (lower max_bytes / max_numbers, docs/limits.md)"
        ) from None
    doc = restore(doc, tag, arrays) if arrays else doc
    _count_numbers(doc, max_numbers)
    return doc


def loads(
    text: str | bytes,
    *,
    max_bytes: int = MAX_BYTES,
    max_numbers: int = MAX_NUMBERS,
) -> Geometry | list[Geometry]:
    """Read a curve, a surface or a list of them from JSON text.

    Large arrays of numbers are parsed in bulk (NumPy), so reading runs at tens
    of MB/s and needs a few times the document's size in memory.

    Parameters
    ----------
    text : str or bytes
        The document; bytes must be UTF-8. A leading byte-order mark
        (``U+FEFF``) is ignored, here as in :func:`load`.
    max_bytes : int, default MAX_BYTES (256 MiB)
        Largest accepted document size.
    max_numbers : int, default MAX_NUMBERS (2**25)
        Largest accepted count of numbers.

    Returns
    -------
    Curve, Surface, or list of Curve and Surface
        A list for ``"type": "collection"``.

    Raises
    ------
    SchemaError
        For invalid JSON or UTF-8, a document past a limit, and any departure
        from the schema; the message starts with the path of the offending field.

    Examples
    --------
    >>> loads('{"format": "gnurbs", "schema_version": 2, "type": "curve", "degree": 1, '
    ...       '"knots": [0, 0, 1, 0.5], "control_points": [[0], [1]], "weights": null, '
    ...       '"periodic": false}')
    Traceback (most recent call last):
    ...
    gnurbs._errors.SchemaError: knots: must be non-decreasing: knots[3]=0.5 < knots[2]=1.0
    """
    _check_limits(max_bytes, max_numbers)
    data = _as_bytes(text, max_bytes)
    return from_document(_parse(data, max_numbers))


def _check_limits(max_bytes: Any, max_numbers: Any) -> None:
    bounded_int(max_bytes, "max_bytes", low=0, error=SchemaError)
    bounded_int(max_numbers, "max_numbers", low=0, error=SchemaError)


def load(
    path: str | os.PathLike[str],
    *,
    max_bytes: int = MAX_BYTES,
    max_numbers: int = MAX_NUMBERS,
) -> Geometry | list[Geometry]:
    """Read a file written by :func:`save`; see :func:`loads` (same limits, same BOM rule).

    The size is checked before the file is read. The :class:`~gnurbs.SchemaError`
    message is prefixed by the file name.

    Parameters
    ----------
    path : str or os.PathLike
    max_bytes, max_numbers : int
        The limits of :func:`loads`.

    Returns
    -------
    Curve, Surface, or list of Curve and Surface
    """
    p = as_path(path, SchemaError)
    _check_limits(max_bytes, max_numbers)
    try:
        size = p.stat().st_size
        if size > max_bytes:
            raise SchemaError(
                f"document: {size} bytes exceed max_bytes={max_bytes} (docs/limits.md)"
            )
        data = p.read_bytes()
        return loads(data, max_bytes=max_bytes, max_numbers=max_numbers)
    except SchemaError as exc:
        raise SchemaError(f"{p}: {exc}") from None
