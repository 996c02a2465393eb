"""A small ISO 10303-21 (STEP physical file) reader/writer for B-spline entities.

Used after OpenCASCADE has written a file: the B-spline curve and surface
entities that match the written geometry (same degrees, multiplicities and
pole counts; knots, poles and weights equal to the 12 printed digits) get
their exact values back, printed with ``repr`` (shortest round-tripping
float64 text), and a name; ``FILE_DESCRIPTION`` lists the notes.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core import knots as _knots
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = ["exact_step", "step_real"]

_TOKEN = re.compile(
    r"\s*(?:(?P<str>'(?:[^']|'')*')|(?P<enum>\.[A-Z_0-9]+\.)|(?P<ref>#\d+)"
    r"|(?P<num>[+-]?\d+(?:\.\d*)?(?:[EeDd][+-]?\d+)?)|(?P<kw>[A-Za-z_][A-Za-z0-9_]*)"
    r"|(?P<punct>[(),$*]))"
)


@dataclass
class Typed:
    """``KEYWORD(params)``."""

    name: str
    params: list[Any]


class Raw(str):
    """A token written back verbatim (strings, enumerations, references, ``$``, ``*``)."""


def step_real(x: float) -> str:
    """A float64 as a Part 21 REAL with every digit of ``repr``: ``1.``, ``-2.5E-07``."""
    s = repr(float(x)).upper()
    mant, _, exp = s.partition("E")
    if "." not in mant:
        mant += "."
    return mant + ("E" + exp if exp else "")


def _tokens(text: str) -> list[tuple[str, str]]:
    out, pos = [], 0
    text = text.strip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            raise ValueError(f"unexpected text {text[pos : pos + 20]!r}")
        kind = m.lastgroup or ""
        out.append((kind, m.group(kind)))
        pos = m.end()
        while pos < len(text) and text[pos].isspace():
            pos += 1
    return out


def _parse(tokens: list[tuple[str, str]], i: int) -> tuple[Any, int]:
    kind, tok = tokens[i]
    if kind == "punct" and tok == "(":
        items: list[Any] = []
        i += 1
        while tokens[i] != ("punct", ")"):
            if tokens[i] == ("punct", ","):
                i += 1
                continue
            value, i = _parse(tokens, i)
            items.append(value)
        return items, i + 1
    if kind == "kw":
        params, i = _parse(tokens, i + 1)
        return Typed(tok, params), i
    if kind == "num":
        return (
            float(tok.replace("D", "E")) if "." in tok or "E" in tok.upper() else int(tok)
        ), i + 1
    return Raw(tok), i + 1


def _write(value: Any) -> str:
    if isinstance(value, Typed):
        return f"{value.name}({','.join(_write(v) for v in value.params)})"
    if isinstance(value, list):
        return "(" + ",".join(_write(v) for v in value) + ")"
    if isinstance(value, bool):  # pragma: no cover - never produced by _parse
        raise TypeError("bool")
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return step_real(value)
    return str(value)


def _entities(data: str) -> list[tuple[int, int, int, str]]:
    """``(start, end, id, body)`` of each ``#id = body;`` (quotes respected)."""
    out, i, n = [], 0, len(data)
    head = re.compile(r"#(\d+)\s*=\s*")
    while True:
        m = head.search(data, i)
        if m is None:
            return out
        j, quoted = m.end(), False
        while j < n and (quoted or data[j] != ";"):
            if data[j] == "'":
                quoted = not quoted
            j += 1
        out.append((m.start(), j + 1, int(m.group(1)), data[m.end() : j]))
        i = j + 1


def _parts(tree: Any) -> dict[str, list[Any]]:
    """``{KEYWORD: params}`` of a simple or complex entity."""
    if isinstance(tree, Typed):
        return {tree.name: tree.params}
    return {t.name: t.params for t in tree if isinstance(t, Typed)}


def _bspline(parts: dict[str, list[Any]]) -> dict[str, Any] | None:
    """The fields of a B-spline entity, as references into ``parts`` for patching."""
    for kind, ndim in (("CURVE", 1), ("SURFACE", 2)):
        wk = parts.get(f"B_SPLINE_{kind}_WITH_KNOTS")
        if wk is None:
            continue
        if f"B_SPLINE_{kind}" in parts:  # complex entity
            base, knots = parts[f"B_SPLINE_{kind}"], wk
            rational = parts.get(f"RATIONAL_B_SPLINE_{kind}")
            name = parts.get("REPRESENTATION_ITEM")
            head = base[: ndim + 1]
        else:
            base, knots, rational, name = wk[1:], wk[2 * ndim + 4 :], None, wk
            head = wk[1 : ndim + 2]
        return {
            "kind": kind,
            "degrees": head[:ndim],
            "poles": head[ndim],
            "mults": knots[:ndim],
            "knots": knots[ndim : 2 * ndim],
            "weights": rational,
            "name": name,
        }
    return None


def _matches(f: dict[str, Any], geom: Curve | Surface, points: dict[int, list[float]]) -> bool:
    is_curve = isinstance(geom, Curve)
    if f["kind"] != ("CURVE" if is_curve else "SURFACE"):
        return False
    degrees = [geom.degree] if isinstance(geom, Curve) else list(geom.degrees)
    if list(f["degrees"]) != degrees or (f["weights"] is not None) != geom.is_rational:
        return False
    kv = [geom.knots] if isinstance(geom, Curve) else list(geom.knots)
    for m, k, g in zip(f["mults"], f["knots"], kv, strict=True):
        values, mults = _knots.unique_knots(g)
        if list(m) != mults.tolist() or len(k) != values.size:
            return False
        if not np.allclose(k, values, rtol=1e-9, atol=1e-9 * max(1.0, np.abs(values).max())):
            return False
    refs = np.array(f["poles"], dtype=object)
    cp = np.asarray(geom.control_points)
    if refs.shape != cp.shape[:-1]:
        return False
    try:
        got = np.array([points[int(str(r)[1:])] for r in refs.reshape(-1)], dtype=np.float64)
    except (KeyError, ValueError):
        return False
    scale = max(1.0, float(np.abs(cp).max()))
    return bool(np.allclose(got, cp.reshape(-1, 3), rtol=0, atol=1e-9 * scale))


def _patch(f: dict[str, Any], geom: Curve | Surface, name: str, points: dict[int, Any]) -> None:
    kv = [geom.knots] if isinstance(geom, Curve) else list(geom.knots)
    for k, g in zip(f["knots"], kv, strict=True):
        k[:] = _knots.unique_knots(g)[0].tolist()
    if f["weights"] is not None:
        f["weights"][0] = np.asarray(geom.weights, dtype=np.float64).tolist()
    cp = np.asarray(geom.control_points, dtype=np.float64).reshape(-1, 3)
    refs = np.array(f["poles"], dtype=object).reshape(-1)
    for r, xyz in zip(refs.tolist(), cp.tolist(), strict=True):
        points[int(str(r)[1:])] = xyz
    if f["name"] is not None:
        f["name"][0] = Raw("'" + name.replace("'", "''") + "'")


def exact_step(text: str, geoms: list[Curve | Surface], notes: list[str]) -> str:
    """``text`` with the written B-splines' numbers made exact and named (see module)."""
    ents = _entities(text)
    trees: dict[int, Any] = {}
    points: dict[int, list[float]] = {}
    for _, _, eid, body in ents:
        if "CARTESIAN_POINT" in body or "B_SPLINE" in body:
            trees[eid] = _parse(_tokens(body), 0)[0]
            parts = _parts(trees[eid])
            if "CARTESIAN_POINT" in parts and len(parts) == 1:
                points[eid] = [float(x) for x in parts["CARTESIAN_POINT"][1]]
    done: set[int] = set()
    exact: dict[int, Any] = {}
    for tree in trees.values():
        f = _bspline(_parts(tree))
        if f is None:
            continue
        for i, geom in enumerate(geoms):
            if i not in done and _matches(f, geom, points):
                _patch(f, geom, notes[i], exact)
                done.add(i)
                break
    out, last = [], 0
    for start, end, eid, _ in ents:
        if eid in exact:
            tree = trees[eid]
            tree.params[1] = [float(x) for x in exact[eid]]
        if eid in exact or _bspline(_parts(trees.get(eid, []))) is not None:
            tree = trees[eid]
            body = (
                _write(tree)
                if isinstance(tree, Typed)
                else (
                    "(" + " ".join(_write(t) for t in tree) + ")"  # complex entity: no commas
                )
            )
            out.append(text[last:start] + f"#{eid} = {body};")
            last = end
    out.append(text[last:])
    data = "".join(out)
    desc = ",".join("'" + n.replace("'", "''") + "'" for n in notes)
    return re.sub(
        r"FILE_DESCRIPTION\(\(.*?\),",
        lambda m: f"FILE_DESCRIPTION(({desc}),",
        data,
        count=1,
        flags=re.S,
    )
