"""Validation of the lab's messages: sizes, JSON, operation arguments.

A message is a JSON object ``{"op": NAME, "args": {...}}`` (plus an optional
integer ``id`` echoed in the reply and an optional ``view`` object of display
options). Each operation declares its arguments as a mapping ``name -> Spec``;
:func:`parse_args` checks presence, type, finiteness and range and raises
:class:`ProtocolError` (a :class:`~gnurbs.ParameterError`) naming the argument,
the value and the rule. Nothing is applied before the whole message is valid.

Limits (documented in ``docs/lab.md``): a request body or WebSocket message holds
at most :data:`MAX_MESSAGE_BYTES` (8 MiB, larger ones get HTTP 413); a curve has at
most :data:`MAX_CURVE_CTRL` control points, degree at most :data:`MAX_DEGREE`,
2 or 3 coordinates; a surface at most :data:`MAX_SURFACE_CTRL` control points.

>>> parse_args({"u": Spec("float")}, {"u": 0.5})
{'u': 0.5}
>>> parse_args({"u": Spec("float")}, {"u": "x"})
Traceback (most recent call last):
...
gnurbs.lab.protocol.ProtocolError: args.u must be a finite number: got 'x'
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import Any, TypeAlias

from .._errors import ParameterError

__all__ = [
    "MAX_MESSAGE_BYTES",
    "MAX_CURVE_CTRL",
    "MAX_SURFACE_CTRL",
    "MAX_DEGREE",
    "ProtocolError",
    "TooLarge",
    "Spec",
    "parse_message",
    "parse_args",
]

MAX_MESSAGE_BYTES = 8 * 1024 * 1024
MAX_CURVE_CTRL = 1000
MAX_SURFACE_CTRL = 100 * 100
MAX_DEGREE = 10

JSONValue: TypeAlias = "dict[str, JSONValue] | list[JSONValue] | str | int | float | bool | None"
"""A decoded JSON value (what :func:`loads` returns)."""


class ProtocolError(ParameterError):
    """A message that is not valid JSON or fails the operation's argument rules."""


class TooLarge(ProtocolError):
    """A body or message over :data:`MAX_MESSAGE_BYTES` (HTTP 413)."""


@dataclass(frozen=True)
class Spec:
    """The rule of one argument.

    Parameters
    ----------
    kind : {"int", "float", "str", "bool", "point", "floats", "points", "object"}
        ``point``: a list of ``dim`` finite numbers (2 or 3); ``floats``: a list of
        finite numbers; ``points``: a list of points; ``object``: any JSON object.
    optional : bool
        May be missing (or null); the parsed value is then ``default``.
    low, high : float, optional
        Inclusive bounds of an ``int`` or ``float``.
    choices : tuple of str, optional
        Allowed values of a ``str``.
    default : object
        Value of a missing optional argument.
    """

    kind: str
    optional: bool = False
    low: float | None = None
    high: float | None = None
    choices: tuple[str, ...] | None = None
    default: Any = None


def _number(x: Any) -> bool:
    if not isinstance(x, int | float) or isinstance(x, bool):
        return False
    try:
        return math.isfinite(x)
    except OverflowError:  # an integer beyond float range
        return False


def _short(x: Any) -> str:
    text = repr(x)
    return text if len(text) <= 60 else text[:57] + "..."


def _in_range(x: int | float, low: float | None, high: float | None) -> bool:
    return (low is None or x >= low) and (high is None or x <= high)


def _check(name: str, spec: Spec, x: Any) -> Any:
    where = f"args.{name}"
    k = spec.kind
    if k == "int":
        if not isinstance(x, int) or isinstance(x, bool):
            raise ProtocolError(f"{where} must be an integer: got {_short(x)}")
    elif k == "float":
        if not _number(x):
            raise ProtocolError(f"{where} must be a finite number: got {_short(x)}")
        x = float(x)
    elif k == "str":
        if not isinstance(x, str) or (spec.choices is not None and x not in spec.choices):
            rule = f"one of {list(spec.choices)}" if spec.choices else "a string"
            raise ProtocolError(f"{where} must be {rule}: got {_short(x)}")
    elif k == "bool":
        if not isinstance(x, bool):
            raise ProtocolError(f"{where} must be true or false: got {_short(x)}")
    elif k == "point":
        if not (isinstance(x, list) and len(x) in (2, 3) and all(_number(c) for c in x)):
            raise ProtocolError(f"{where} must be a list of 2 or 3 finite numbers: got {_short(x)}")
        x = [float(c) for c in x]
    elif k == "floats":
        if not (isinstance(x, list) and all(_number(c) for c in x)):
            raise ProtocolError(f"{where} must be a list of finite numbers: got {_short(x)}")
        x = [float(c) for c in x]
    elif k == "points":
        ok = isinstance(x, list) and all(
            isinstance(p, list) and len(p) in (2, 3) and all(_number(c) for c in p) for p in x
        )
        if not ok:
            raise ProtocolError(
                f"{where} must be a list of points (2 or 3 numbers): got {_short(x)}"
            )
        x = [[float(c) for c in p] for p in x]
    elif k == "object":
        if not isinstance(x, dict):
            raise ProtocolError(f"{where} must be a JSON object: got {_short(x)}")
    if isinstance(x, int | float) and not _in_range(x, spec.low, spec.high):
        raise ProtocolError(f"{where} must be in [{spec.low}, {spec.high}]: got {_short(x)}")
    return x


def parse_args(specs: dict[str, Spec], args: Any) -> dict[str, Any]:
    """Check ``args`` against ``specs``; returns the parsed arguments (all names present).

    Parameters
    ----------
    specs : dict of str to Spec
        The operation's arguments.
    args : dict
        The message's ``args`` (a decoded JSON object); a null value counts as missing.

    Returns
    -------
    dict of str to object
        Every name of ``specs``: the checked value (``float`` for a ``float``, lists of
        ``float`` for ``point``, ``floats`` and ``points``), or the ``default`` of a missing
        optional argument.

    Raises
    ------
    ProtocolError
        When ``args`` is not a dict, names an argument ``specs`` lacks, misses a required
        one, or a value breaks its rule (the message names the argument, the value and the
        rule).
    """
    if not isinstance(args, dict):
        raise ProtocolError(f"args must be a JSON object: got {_short(args)}")
    unknown = sorted(set(args) - set(specs))
    if unknown:
        raise ProtocolError(f"unknown argument(s) {unknown}: expected {sorted(specs)}")
    out: dict[str, Any] = {}
    for name, spec in specs.items():
        x = args.get(name)
        if x is None:
            if not spec.optional:
                raise ProtocolError(f"args.{name} is required")
            out[name] = spec.default
        else:
            out[name] = _check(name, spec, x)
    return out


def _reject_constant(name: str) -> Any:
    raise ProtocolError(f"malformed JSON: {name} is not a number")


def loads(data: bytes | str) -> JSONValue:
    """Strict JSON (no NaN or Infinity), size-checked; :class:`ProtocolError` otherwise.

    Parameters
    ----------
    data : bytes or str
        A request body or WebSocket message.

    Returns
    -------
    JSONValue
        The decoded value.

    Raises
    ------
    TooLarge
        When ``data`` holds more than :data:`MAX_MESSAGE_BYTES` bytes (characters for a
        ``str``).
    ProtocolError
        When ``data`` is not valid JSON, holds ``NaN``, ``Infinity`` or ``-Infinity``, or
        nests too deep for the decoder.
    """
    if len(data) > MAX_MESSAGE_BYTES:
        raise TooLarge(
            f"message of {len(data)} bytes exceeds the limit of {MAX_MESSAGE_BYTES} bytes (8 MiB)"
        )
    try:
        return json.loads(data, parse_constant=_reject_constant)
    except (ValueError, RecursionError) as exc:
        if isinstance(exc, ProtocolError):
            raise
        raise ProtocolError(f"malformed JSON: {exc}") from None


def parse_message(data: bytes | str) -> tuple[int | None, str, JSONValue, dict[str, Any]]:
    """A WebSocket message: ``(id, op, args, view)``; args are checked later, per operation.

    Also the body of ``POST /api/op``.

    Parameters
    ----------
    data : bytes or str
        The JSON object ``{"id"?, "op", "args"?, "view"?}`` (:func:`loads`).

    Returns
    -------
    id : int or None
        The message's ``id`` (echoed in the reply), None when absent.
    op : str
        The operation's name (not checked against the registry here).
    args : JSONValue
        The ``args`` field as decoded, ``{}`` when absent.
    view : dict
        The ``view`` field (display options, checked later by
        :func:`gnurbs.lab.scene.parse_view`), ``{}`` when absent.

    Raises
    ------
    TooLarge
        When ``data`` is over :data:`MAX_MESSAGE_BYTES`.
    ProtocolError
        When ``data`` is not strict JSON, not an object, has a field other than ``id``,
        ``op``, ``args`` and ``view``, or ``id`` is not an integer (or null), ``op`` not a
        string, ``view`` not an object.
    """
    msg = loads(data)
    if not isinstance(msg, dict):
        raise ProtocolError(f"a message must be a JSON object: got {_short(msg)}")
    unknown = sorted(set(msg) - {"id", "op", "args", "view"})
    if unknown:
        raise ProtocolError(f"unknown field(s) {unknown}: a message has id, op, args, view")
    mid = msg.get("id")
    if mid is not None and (not isinstance(mid, int) or isinstance(mid, bool)):
        raise ProtocolError(f"id must be an integer: got {_short(mid)}")
    op = msg.get("op")
    if not isinstance(op, str):
        raise ProtocolError(f"op must be a string: got {_short(op)}")
    view = msg.get("view", {})
    if not isinstance(view, dict):
        raise ProtocolError(f"view must be a JSON object: got {_short(view)}")
    return mid, op, msg.get("args", {}), view
