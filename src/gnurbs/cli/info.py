"""``gnurbs info``: describe the curves and surfaces of a gnurbs JSON file."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

import numpy as np

from ..core.curve import Curve
from .common import kind, load_items, num

__all__ = ["add_parser", "run"]


def _knot_summary(knots: Any, degree: int) -> str:
    from ..core.knots import is_clamped, is_periodic, unique_knots

    k = np.asarray(knots)
    values, mults = unique_knots(k)
    parts = [
        f"{num(x)}" + (f" (x{m})" if m > 1 else "") for x, m in zip(values, mults, strict=True)
    ]
    if len(parts) > 9:
        parts = [*parts[:4], f"... {len(parts) - 8} more ...", *parts[-4:]]
    form = (
        "clamped"
        if is_clamped(k, degree)
        else ("periodic" if is_periodic(k, degree) else "unclamped")
    )
    return f"{k.size} knots, {values.size} distinct, {form}: " + ", ".join(parts)


def _describe(obj: Any) -> dict[str, Any]:
    from ..io.tessellate import Mesh

    if isinstance(obj, Mesh):
        return {
            "type": "mesh",
            "n_vertices": obj.n_vertices,
            "n_triangles": obj.n_triangles,
            "watertight": obj.is_watertight,
            "normals": obj.normals is not None,
        }
    if isinstance(obj, Curve):
        d: dict[str, Any] = {
            "type": "curve",
            "kind": kind(obj),
            "degree": obj.degree,
            "n_ctrl": obj.n_ctrl,
            "dim": obj.dim,
            "domain": list(obj.domain),
            "knots": _knot_summary(obj.knots, obj.degree),
        }
    else:
        d = {
            "type": "surface",
            "kind": kind(obj),
            "degrees": list(obj.degrees),
            "n_ctrl": list(obj.n_ctrl),
            "dim": obj.dim,
            "domain": [list(obj.domain[0]), list(obj.domain[1])],
            "knots": [
                _knot_summary(obj.knots[0], obj.degrees[0]),
                _knot_summary(obj.knots[1], obj.degrees[1]),
            ],
        }
    if obj.weights is not None:
        w = np.asarray(obj.weights)
        d["weights"] = [float(w.min()), float(w.max())]
    return d


def add_parser(sub: Any) -> None:
    """Declare ``gnurbs info`` on the subparsers ``sub``.

    Parameters
    ----------
    sub : argparse subparsers action
    """
    p = sub.add_parser(
        "info",
        help="describe the curves, surfaces or mesh in a file of any format gnurbs reads "
        "(.json, .step, .iges, .3dm, .stl, .obj, .ply, .vtk, .vtu)",
    )
    p.add_argument("file", type=Path, metavar="FILE")
    p.add_argument("--json", action="store_true", help="print a JSON object instead of text")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run ``gnurbs info``; returns the exit status.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
    """
    items = load_items(args.file)
    described = [_describe(o) for o in items]
    if args.json:
        print(json.dumps({"file": str(args.file), "items": described}, indent=2))
        return 0
    for i, d in enumerate(described):
        head = f"{args.file}" + (f" [{i}]" if len(items) > 1 else "")
        if d["type"] == "mesh":
            print(f"{head}: triangle mesh")
            print(f"  vertices: {d['n_vertices']}, triangles: {d['n_triangles']}")
            print(f"  watertight: {d['watertight']}, vertex normals: {d['normals']}")
            continue
        print(f"{head}: {d['type']} ({d['kind']})")
        if d["type"] == "curve":
            (a, b) = d["domain"]
            print(f"  degree: {d['degree']}")
            print(f"  control points: {d['n_ctrl']}, dim {d['dim']}")
            print(f"  knots: {d['knots']}")
            print(f"  domain: [{num(a)}, {num(b)}]")
        else:
            (ua, ub), (va, vb) = d["domain"]
            print(f"  degrees: ({d['degrees'][0]}, {d['degrees'][1]})")
            print(f"  control points: {d['n_ctrl'][0]} x {d['n_ctrl'][1]}, dim {d['dim']}")
            print(f"  knots u: {d['knots'][0]}")
            print(f"  knots v: {d['knots'][1]}")
            print(f"  domain: u [{num(ua)}, {num(ub)}] x v [{num(va)}, {num(vb)}]")
        if "weights" in d:
            lo, hi = d["weights"]
            print(f"  weights: min {num(lo)}, max {num(hi)}")
    return 0
