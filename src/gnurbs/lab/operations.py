"""The operation registry: every edit the page (or a script) can ask for.

An :class:`Operation` has a name, argument specs (:mod:`.protocol`), the kinds of
geometry it applies to (``"curve"``, later ``"surface"``) and a function
``fn(geometry, args) -> Edit``. Every function builds a *new* geometry with
gnurbs's public API (``Curve(...)``, ``insert_knot``, ``elevate_degree``,
``remove_knot``, :mod:`gnurbs.knots`): invalid edits raise the library's own
error, which the page shows as it is. Live sculpting (issue 11) registers its
operations the same way; long-running ones go through :mod:`.jobs`.

>>> from .examples import example
>>> c = example("fig4_gnurbs")
>>> e = apply("insert_knot", c, {"u": 0.25})
>>> e.geometry.n_ctrl, bool(np.allclose(e.geometry.evaluate([0.1]), c.evaluate([0.1])))
(5, True)
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._errors import OperationError, ParameterError, ShapeError
from ..core import knots as _knots
from ..core.curve import Curve
from ..core.surface import Surface
from ..io import from_document
from .examples import EXAMPLES, example
from .protocol import MAX_CURVE_CTRL, MAX_DEGREE, MAX_SURFACE_CTRL, ProtocolError, Spec, parse_args

__all__ = ["Edit", "Operation", "OPERATIONS", "register", "apply", "check_geometry"]

Geometry = Curve | Surface


@dataclass(frozen=True)
class Edit:
    """The result of an operation: the new geometry, a note for the page, a merge key.

    Consecutive edits with the same non-empty ``merge`` key (one mouse drag) form
    one undo step.
    """

    geometry: Geometry
    note: str = ""
    merge: str = ""


@dataclass(frozen=True)
class Operation:
    """A named, validated edit."""

    name: str
    specs: dict[str, Spec]
    fn: Callable[[Any, dict[str, Any]], Edit]
    kinds: tuple[str, ...] = ("curve",)
    doc: str = ""


OPERATIONS: dict[str, Operation] = {}


def register(op: Operation) -> Operation:
    """Add ``op`` to :data:`OPERATIONS` (names are unique).

    Parameters
    ----------
    op : Operation

    Returns
    -------
    Operation
        ``op`` itself.

    Raises
    ------
    OperationError
        When an operation of that name is already registered.
    """
    if op.name in OPERATIONS:
        raise OperationError(f"operation {op.name!r} is already registered")
    OPERATIONS[op.name] = op
    return op


def kind_of(geometry: Geometry) -> str:
    """The kind of ``geometry`` that :attr:`Operation.kinds` names.

    Parameters
    ----------
    geometry : gnurbs.Curve or gnurbs.Surface

    Returns
    -------
    str
        ``"curve"`` for a :class:`~gnurbs.Curve`, ``"surface"`` otherwise.
    """
    return "curve" if isinstance(geometry, Curve) else "surface"


def check_geometry(geometry: Any) -> Geometry:
    """The lab's size limits (:mod:`.protocol`); :class:`ProtocolError` when exceeded.

    Parameters
    ----------
    geometry : object
        A decoded gnurbs document (anything :func:`gnurbs.io.from_document` returns).

    Returns
    -------
    gnurbs.Curve or gnurbs.Surface
        ``geometry`` itself: a curve of 2 or 3 coordinates with at most
        :data:`~gnurbs.lab.protocol.MAX_CURVE_CTRL` control points, or a surface with at
        most :data:`~gnurbs.lab.protocol.MAX_SURFACE_CTRL`; degrees at most
        :data:`~gnurbs.lab.protocol.MAX_DEGREE`.

    Raises
    ------
    ProtocolError
        When a limit is exceeded, or ``geometry`` is neither a curve nor a surface (a
        collection).
    """
    if isinstance(geometry, Curve):
        if geometry.dim not in (2, 3):
            raise ProtocolError(f"the lab edits 2-D and 3-D curves: got dim={geometry.dim}")
        if geometry.n_ctrl > MAX_CURVE_CTRL:
            raise ProtocolError(
                f"a curve may have at most {MAX_CURVE_CTRL} control points: got {geometry.n_ctrl}"
            )
        if geometry.degree > MAX_DEGREE:
            raise ProtocolError(f"degree must be at most {MAX_DEGREE}: got {geometry.degree}")
        return geometry
    if isinstance(geometry, Surface):
        n = int(np.prod(np.asarray(geometry.control_points).shape[:2]))
        if n > MAX_SURFACE_CTRL:
            raise ProtocolError(
                f"a surface may have at most {MAX_SURFACE_CTRL} control points: got {n}"
            )
        if max(geometry.degrees) > MAX_DEGREE:
            raise ProtocolError(f"degrees must be at most {MAX_DEGREE}: got {geometry.degrees}")
        return geometry
    raise ProtocolError("the document must be one curve or one surface, not a collection")


def apply(name: str, geometry: Geometry, args: Any) -> Edit:
    """Validate ``args`` for operation ``name`` and apply it to ``geometry``.

    Parameters
    ----------
    name : str
        A key of :data:`OPERATIONS`.
    geometry : gnurbs.Curve or gnurbs.Surface
        The current geometry (not modified: operations build a new one).
    args : dict
        The operation's arguments (a decoded JSON object), checked by
        :func:`~gnurbs.lab.protocol.parse_args` against its specs.

    Returns
    -------
    Edit
        The new geometry (within the lab's limits, :func:`check_geometry`), its note and
        merge key.

    Raises
    ------
    ProtocolError
        For an unknown operation, one that does not apply to this kind of geometry,
        arguments that fail their specs, or a result over the lab's limits.
    gnurbs.GnurbsError
        The library's own error (a :class:`~gnurbs.ParameterError`, ...) when it refuses
        the edit.
    """
    op = OPERATIONS.get(name)
    if op is None:
        raise ProtocolError(f"unknown operation {name!r}: expected one of {sorted(OPERATIONS)}")
    kind = kind_of(geometry)
    if kind not in op.kinds and op.kinds != ("any",):
        raise ProtocolError(f"operation {name!r} applies to {list(op.kinds)}, not to a {kind}")
    edit = op.fn(geometry, parse_args(op.specs, args))
    check_geometry(edit.geometry)
    return edit


# ------------------------------------------------------------------ helpers


def _weights(c: Curve) -> np.ndarray | None:
    return None if c.weights is None else np.array(c.weights, dtype=np.float64)


def _rebuild(c: Curve, *, cp: Any = None, w: Any = "same", knots: Any = None, degree: int = -1):
    return Curve(
        c.degree if degree < 0 else degree,
        c.knots if knots is None else knots,
        c.control_points if cp is None else cp,
        _weights(c) if isinstance(w, str) else w,
    )


def _index(c: Curve, i: int, what: str = "index") -> int:
    if not 0 <= i < c.n_ctrl:
        raise ParameterError(f"args.{what} must be in [0, {c.n_ctrl}): got {i}")
    return i


def _point(c: Curve, p: list[float], what: str = "point") -> np.ndarray:
    if len(p) != c.dim:
        raise ShapeError(f"args.{what} must have {c.dim} coordinates: got {len(p)}")
    return np.array(p, dtype=np.float64)


def _drag(args: dict[str, Any], prefix: str) -> str:
    d = args.get("drag")
    return f"{prefix}:{d}" if d else ""


DRAG = Spec("str", optional=True, default="")


# ------------------------------------------------------------------ control points


def _move_point(c: Curve, a: dict[str, Any]) -> Edit:
    i = _index(c, a["index"])
    cp = np.array(c.control_points, dtype=np.float64)
    cp[i] = _point(c, a["point"])
    return Edit(_rebuild(c, cp=cp), merge=_drag(a, f"move_point:{i}"))


def _add_point(c: Curve, a: dict[str, Any]) -> Edit:
    cp = np.concatenate([np.asarray(c.control_points), _point(c, a["point"])[None]], axis=0)
    w = _weights(c)
    if w is not None:
        w = np.concatenate([w, np.ones((1,) + w.shape[1:])], axis=0)
    kn = _knots.clamped_uniform(len(cp), c.degree)
    return Edit(Curve(c.degree, kn, cp, w), note="knots reset to a clamped uniform vector")


def _delete_point(c: Curve, a: dict[str, Any]) -> Edit:
    i = _index(c, a["index"])
    cp = np.delete(np.asarray(c.control_points), i, axis=0)
    w = _weights(c)
    w = None if w is None else np.delete(w, i, axis=0)
    kn = _knots.clamped_uniform(len(cp), c.degree)
    return Edit(Curve(c.degree, kn, cp, w), note="knots reset to a clamped uniform vector")


def _new_curve(_: Any, a: dict[str, Any]) -> Edit:
    pts = np.array(a["points"], dtype=np.float64)
    if len({len(p) for p in a["points"]}) != 1:
        raise ShapeError("args.points must all have the same number of coordinates")
    degree = min(a["degree"], len(pts) - 1)
    if degree < 1:
        raise ParameterError(f"args.points must hold at least 2 points: got {len(pts)}")
    kn = _knots.clamped_uniform(len(pts), degree)
    return Edit(Curve(degree, kn, pts), note=f"new B-spline of degree {degree}")


# ------------------------------------------------------------------ weights


def _column(c: Curve, coord: int | None) -> tuple[np.ndarray, tuple[int, ...]]:
    w = _weights(c)
    if w is None:
        raise OperationError("a B-spline has no weights: switch to NURBS or GNURBS first")
    if w.ndim == 1:
        if coord not in (None, 0):
            raise ParameterError(
                f"args.coord must be null for a NURBS (one weight per point): got {coord}"
            )
        return w, ()
    if coord is None or not 0 <= coord < c.dim:
        raise ParameterError(f"args.coord must be in [0, {c.dim}) for a GNURBS: got {coord}")
    return w, (coord,)


def _set_weight(c: Curve, a: dict[str, Any]) -> Edit:
    i = _index(c, a["index"])
    w, col = _column(c, a["coord"])
    w[(i, *col)] = a["value"]
    return Edit(_rebuild(c, w=w), merge=_drag(a, f"set_weight:{i}:{a['coord']}"))


def _scale_weight(c: Curve, a: dict[str, Any]) -> Edit:
    i = _index(c, a["index"])
    w, col = _column(c, a["coord"])
    w[(i, *col)] *= a["factor"]
    return Edit(_rebuild(c, w=w), merge=_drag(a, f"scale_weight:{i}:{a['coord']}"))


def _set_weight_mode(c: Curve, a: dict[str, Any]) -> Edit:
    mode = a["mode"]
    w = _weights(c)
    n, dim = c.n_ctrl, c.dim
    if mode == "bspline":
        same = w is None or bool(np.all(w == w.flat[0]))
        note = "" if same else "weights dropped: the curve changed"
        return Edit(_rebuild(c, w=None), note=note)
    if mode == "nurbs":
        if w is None:
            return Edit(_rebuild(c, w=np.ones(n)), note="coupled weights, all 1")
        if w.ndim == 1:
            return Edit(c)
        same = bool(np.all(w == w[:, :1]))
        note = "" if same else "decoupled weights averaged per point: the curve changed"
        return Edit(_rebuild(c, w=w.mean(axis=1)), note=note)
    if w is None:
        return Edit(_rebuild(c, w=np.ones((n, dim))), note="decoupled weights, all 1")
    if w.ndim == 2:
        return Edit(c)
    return Edit(_rebuild(c, w=np.repeat(w[:, None], dim, axis=1)), note="same curve, decoupled")


# ------------------------------------------------------------------ knots and degree


def _move_knot(c: Curve, a: dict[str, Any]) -> Edit:
    k = np.array(c.knots, dtype=np.float64)
    i, p = a["index"], c.degree
    if not p + 1 <= i <= len(k) - p - 2:
        raise ParameterError(
            f"args.index must be an interior knot index in [{p + 1}, {len(k) - p - 2}]: got {i}"
        )
    lo, hi = float(k[i - 1]), float(k[i + 1])
    if not lo <= a["value"] <= hi:
        raise ParameterError(
            f"args.value must stay between the neighbouring knots [{lo}, {hi}]: got {a['value']}"
        )
    k[i] = a["value"]
    return Edit(_rebuild(c, knots=k), merge=_drag(a, f"move_knot:{i}"))


def _insert_knot(c: Curve, a: dict[str, Any]) -> Edit:
    return Edit(c.insert_knot(a["u"], a["times"]), note="knot inserted: same curve")


def _elevate_degree(c: Curve, a: dict[str, Any]) -> Edit:
    if c.degree + a["times"] > MAX_DEGREE:
        raise ParameterError(f"degree must stay at most {MAX_DEGREE}: got {c.degree + a['times']}")
    return Edit(c.elevate_degree(a["times"]), note="degree elevated: same curve")


def _remove_knot(c: Curve, a: dict[str, Any]) -> Edit:
    out, n = c.remove_knot(a["u"], a["times"], tol=a["tol"], return_count=True)
    if n == 0:
        raise OperationError(
            f"knot {a['u']} cannot be removed within tol={a['tol']}: the curve would move"
        )
    return Edit(out, note=f"knot {a['u']} removed {n} time(s) within tol={a['tol']}")


def _set_knots(c: Curve, a: dict[str, Any]) -> Edit:
    return Edit(_rebuild(c, knots=a["knots"]))


def _set_surface_knots(s: Surface, a: dict[str, Any]) -> Edit:
    """The knot vector of one direction replaced (the net kept): the surface's own checks."""
    d = a["direction"]
    knots = [np.asarray(k, dtype=np.float64) for k in s.knots]
    knots[d] = np.asarray(a["knots"], dtype=np.float64)
    out = Surface(s.degrees, (knots[0], knots[1]), s.control_points, s.weights)
    return Edit(out, note=f"{'uv'[d]} knots set")


def _set_degree(c: Curve, a: dict[str, Any]) -> Edit:
    kn = _knots.clamped_uniform(c.n_ctrl, a["degree"])
    return Edit(_rebuild(c, knots=kn, degree=a["degree"]), note="knots reset to clamped uniform")


# ------------------------------------------------------------------ documents


def _load_example(_: Any, a: dict[str, Any]) -> Edit:
    return Edit(example(a["name"]), note=EXAMPLES[a["name"]][0])


def _replace(_: Any, a: dict[str, Any]) -> Edit:
    return Edit(check_geometry(from_document(a["document"])))


_IDX = Spec("int")
_COORD = Spec("int", optional=True)
for _op in (
    Operation("move_point", {"index": _IDX, "point": Spec("point"), "drag": DRAG}, _move_point),
    Operation("add_point", {"point": Spec("point")}, _add_point),
    Operation("delete_point", {"index": _IDX}, _delete_point),
    Operation(
        "new_curve",
        {"points": Spec("points"), "degree": Spec("int", low=1, high=MAX_DEGREE)},
        _new_curve,
        ("any",),
    ),
    Operation(
        "set_weight",
        {"index": _IDX, "coord": _COORD, "value": Spec("float", low=1e-12), "drag": DRAG},
        _set_weight,
    ),
    Operation(
        "scale_weight",
        {"index": _IDX, "coord": _COORD, "factor": Spec("float", low=1e-3, high=1e3), "drag": DRAG},
        _scale_weight,
    ),
    Operation(
        "set_weight_mode",
        {"mode": Spec("str", choices=("bspline", "nurbs", "gnurbs"))},
        _set_weight_mode,
    ),
    Operation("move_knot", {"index": _IDX, "value": Spec("float"), "drag": DRAG}, _move_knot),
    Operation(
        "insert_knot",
        {
            "u": Spec("float"),
            "times": Spec("int", optional=True, default=1, low=1, high=MAX_DEGREE),
        },
        _insert_knot,
    ),
    Operation(
        "elevate_degree",
        {"times": Spec("int", optional=True, default=1, low=1, high=MAX_DEGREE)},
        _elevate_degree,
    ),
    Operation(
        "remove_knot",
        {
            "u": Spec("float"),
            "times": Spec("int", optional=True, default=1, low=1, high=MAX_DEGREE),
            "tol": Spec("float", optional=True, default=1e-9, low=0.0),
        },
        _remove_knot,
    ),
    Operation("set_knots", {"knots": Spec("floats")}, _set_knots),
    Operation("set_degree", {"degree": Spec("int", low=1, high=MAX_DEGREE)}, _set_degree),
    Operation(
        "set_surface_knots",
        {"direction": Spec("int", low=0, high=1), "knots": Spec("floats")},
        _set_surface_knots,
        ("surface",),
    ),
    Operation(
        "load_example",
        {"name": Spec("str", choices=tuple(EXAMPLES))},
        _load_example,
        ("any",),
    ),
    Operation("replace", {"document": Spec("object")}, _replace, ("any",)),
):
    register(_op)
