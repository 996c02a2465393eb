"""The canonical gnurbs JSON format (schema version 1), documented in ``docs/schema.md``.

A document is one JSON object::

    {"format": "gnurbs", "schema_version": 1, "type": "curve",
     "degree": 2, "knots": [...], "control_points": [[...], ...], "weights": null}

``type`` is ``"curve"``, ``"surface"`` (``degrees``, ``knots`` as a pair of
vectors) or ``"collection"`` (``items``: a list of curve and surface objects).
``weights`` is ``null`` (B-spline), an array shaped like the control grid
(NURBS) or shaped like the control points (GNURBS, one weight per coordinate).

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
    ControlPointError,
    DegreeError,
    GnurbsError,
    KnotVectorError,
    SchemaError,
    ShapeError,
    WeightError,
)
from ..curve import Curve
from ..surface import Surface

__all__ = ["SCHEMA_VERSION", "dumps", "loads", "save", "load", "to_document", "from_document"]

SCHEMA_VERSION = 1
"""The schema version this module writes and reads."""

_FORMAT = "gnurbs"
_HEADER = ("format", "schema_version")
_FIELDS = {
    "curve": ("type", "degree", "knots", "control_points", "weights"),
    "surface": ("type", "degrees", "knots", "control_points", "weights"),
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
        }
    if isinstance(obj, Surface):
        return {
            "type": "surface",
            "degrees": [int(obj.degrees[0]), int(obj.degrees[1])],
            "knots": [_floats(obj.knots[0]), _floats(obj.knots[1])],
            "control_points": _floats(obj.control_points),
            "weights": None if obj.weights is None else _floats(obj.weights),
        }
    raise TypeError(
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
    """Write ``dumps(obj)`` to ``path`` (UTF-8) and return the path."""
    p = Path(path)
    p.write_text(dumps(obj), encoding="utf-8")
    return p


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


def _array(value: Any, field: str, ndim: int, what: str) -> NDArray[np.float64]:
    """Check a rectangular nested list of numbers of depth ``ndim``; return float64."""
    level = [value]
    shape: list[int] = []
    names = [field]
    for depth in range(ndim):
        n = None
        next_level: list[Any] = []
        next_names: list[str] = []
        for item, name in zip(level, names, strict=True):
            if not isinstance(item, list):
                raise SchemaError(
                    f"{name}: must be a list (an array of {what}): got {_json_type(item)}"
                )
            if n is None:
                n = len(item)
            elif len(item) != n:
                raise SchemaError(
                    f"{name}: bad shape: expected {n} entries like its siblings, got {len(item)} "
                    f"({field} must be a rectangular array of {what})"
                )
            next_level.extend(item)
            next_names.extend(f"{name}[{i}]" for i in range(len(item)))
        shape.append(0 if n is None else n)
        level, names = next_level, next_names
        if depth == ndim - 1:
            for item, name in zip(level, names, strict=True):
                if not _is_number(item):
                    raise SchemaError(f"{name}: must be a number: got {_json_type(item)}")
    try:
        return np.array(level, dtype=np.float64).reshape(shape)
    except OverflowError as exc:  # an integer beyond the float64 range
        raise SchemaError(f"{field}: number out of the float64 range: {exc}") from None


def _json_type(x: Any) -> str:
    if x is None:
        return "null"
    if isinstance(x, bool):
        return f"boolean {json.dumps(x)}"
    if isinstance(x, str):
        return f"string {json.dumps(x)[:40]}"
    if isinstance(x, dict):
        return "object"
    if isinstance(x, list):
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


def _check_header(doc: dict[str, Any], prefix: str, *, required: bool) -> None:
    if required or "format" in doc:
        fmt = _get(doc, "format", prefix)
        if fmt != _FORMAT:
            raise SchemaError(f'{prefix}format: must be "{_FORMAT}": got {_json_type(fmt)}')
    if required or "schema_version" in doc:
        ver = _get(doc, "schema_version", prefix)
        if not isinstance(ver, int) or isinstance(ver, bool):
            raise SchemaError(f"{prefix}schema_version: must be an integer: got {_json_type(ver)}")
        if ver != SCHEMA_VERSION:
            raise SchemaError(
                f"{prefix}schema_version: unsupported version {ver}: this gnurbs reads version "
                f"{SCHEMA_VERSION}"
            )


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
    depth, item = 0, value
    while isinstance(item, list) and item:
        depth, item = depth + 1, item[0]
    if not isinstance(value, list) or depth not in (grid_ndim, grid_ndim + 1):
        return _array(value, field, grid_ndim, "positive numbers")
    return _array(value, field, depth, "positive numbers")


def _read_curve(doc: dict[str, Any], prefix: str) -> Curve:
    _check_fields(doc, _FIELDS["curve"], prefix)
    degree = doc["degree"]
    if not isinstance(degree, int) or isinstance(degree, bool):
        raise SchemaError(f"{prefix}degree: must be an integer: got {_json_type(degree)}")
    knots = _array(doc["knots"], prefix + "knots", 1, "numbers")
    cp = _array(doc["control_points"], prefix + "control_points", 2, "numbers")
    w = _weights(doc["weights"], prefix + "weights", 1)
    try:
        return Curve(degree, knots, cp, w)
    except GnurbsError as exc:
        fields = ("degree", "knots", "control_points", "weights")
        raise _reword(exc, prefix, fields, "document") from None


def _read_surface(doc: dict[str, Any], prefix: str) -> Surface:
    _check_fields(doc, _FIELDS["surface"], prefix)
    degrees = doc["degrees"]
    if not (isinstance(degrees, list) and len(degrees) == 2):
        raise SchemaError(
            f"{prefix}degrees: must be a list of two integers [p, q]: got {_json_type(degrees)}"
        )
    for i, d in enumerate(degrees):
        if not isinstance(d, int) or isinstance(d, bool):
            raise SchemaError(f"{prefix}degrees[{i}]: must be an integer: got {_json_type(d)}")
    knots = doc["knots"]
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
        return Surface((degrees[0], degrees[1]), (ku, kv), cp, w)
    except GnurbsError as exc:
        fields = ("degrees", "knots", "control_points", "weights")
        raise _reword(exc, prefix, fields, "document") from None


def _read_geometry(doc: Any, prefix: str, *, top: bool) -> Any:
    where = prefix.rstrip(".") or "document"
    if not isinstance(doc, dict):
        raise SchemaError(f"{where}: must be a JSON object: got {_json_type(doc)}")
    _check_header(doc, prefix, required=top)
    body = {k: v for k, v in doc.items() if k not in _HEADER}
    kind = _get(body, "type", prefix)
    if kind == "curve":
        return _read_curve(body, prefix)
    if kind == "surface":
        return _read_surface(body, prefix)
    if kind == "collection" and top:
        _check_fields(body, _FIELDS["collection"], prefix)
        items = body["items"]
        if not isinstance(items, list):
            raise SchemaError(f"{prefix}items: must be a list of objects: got {_json_type(items)}")
        return [_read_geometry(it, f"{prefix}items[{i}].", top=False) for i, it in enumerate(items)]
    allowed = '"curve", "surface" or "collection"' if top else '"curve" or "surface"'
    raise SchemaError(f"{prefix}type: must be {allowed}: got {_json_type(kind)}")


def from_document(doc: Any) -> Any:
    """Curve, Surface or list of them from a parsed JSON document (see :func:`loads`)."""
    return _read_geometry(doc, "", top=True)


def loads(text: str | bytes) -> Any:
    """Read a curve, a surface or a list of them from JSON text.

    Returns
    -------
    Curve, Surface, or list of Curve and Surface
        A list for ``"type": "collection"``.

    Raises
    ------
    SchemaError
        For invalid JSON and any departure from the schema; the message starts
        with the path of the offending field.

    Examples
    --------
    >>> loads('{"format": "gnurbs", "schema_version": 1, "type": "curve", "degree": 1, '
    ...       '"knots": [0, 0, 1, 0.5], "control_points": [[0], [1]], "weights": null}')
    Traceback (most recent call last):
    ...
    gnurbs._errors.SchemaError: knots: must be non-decreasing: knots[3]=0.5 < knots[2]=1.0
    """
    try:
        doc = json.loads(text, object_pairs_hook=_no_duplicates, parse_constant=_reject_constant)
    except json.JSONDecodeError as exc:
        raise SchemaError(f"document: not valid JSON: {exc}") from None
    except RecursionError:
        raise SchemaError("document: nested too deeply") from None
    return from_document(doc)


def load(path: str | os.PathLike[str]) -> Any:
    """Read a file written by :func:`save`; see :func:`loads`.

    The :class:`~gnurbs.SchemaError` message is prefixed by the file name.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise SchemaError(f"{p}: document: not UTF-8 text: {exc}") from None
    try:
        return loads(text)
    except SchemaError as exc:
        raise SchemaError(f"{p}: {exc}") from None
