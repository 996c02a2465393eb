"""``gnurbs convert``: the exact classic NURBS equivalent of every GNURBS in a file."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from .._errors import ParameterError
from ..core.curve import Curve
from ..core.surface import Surface
from .common import load_items

__all__ = ["add_parser", "run"]


def add_parser(sub: Any) -> None:
    """Declare ``gnurbs convert`` on the subparsers ``sub``.

    Parameters
    ----------
    sub : argparse subparsers action
    """
    p = sub.add_parser(
        "convert",
        help="convert between formats (by extension); GNURBS become their exact NURBS",
        description="Read IN and write OUT, each in the format of its extension (.json, .step, "
        ".iges, .3dm, .stl, .obj, .ply, .vtk, .vtu; docs/formats.md). GNURBS curves and "
        "surfaces become their exact equivalent classic NURBS (Taheri et al., Theorem of Sec. "
        "2.1: degree k * p for k distinct weight columns); B-splines and NURBS are copied "
        "unchanged. To a mesh format, surfaces are tessellated (--sag, --max-edge).",
    )
    p.add_argument("input", type=Path, metavar="IN")
    p.add_argument("output", type=Path, metavar="OUT")
    p.add_argument("--sag", type=float, metavar="S", help="mesh output: chord-height tolerance")
    p.add_argument("--max-edge", type=float, metavar="L", help="mesh output: longest edge")
    p.add_argument(
        "--force", action="store_true", help="allow OUT to be IN (overwrite the input file)"
    )
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run ``gnurbs convert``; returns the exit status.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
    """
    from .. import io

    same = args.output.exists() and args.input.exists() and args.output.samefile(args.input)
    if same and not args.force:
        raise ParameterError(
            f"OUT {args.output} is the input file: refusing to overwrite it (pass --force)"
        )
    items = load_items(args.input)
    out = [o.to_nurbs() if isinstance(o, Curve | Surface) else o for o in items]
    io.save(out[0] if len(out) == 1 else out, args.output, sag=args.sag, max_edge=args.max_edge)
    for i, (a, b) in enumerate(zip(items, out, strict=True)):
        if not isinstance(a, Curve | Surface):
            print(f"[{i}] {type(a).__name__.lower()}: copied")
            continue
        da = a.degree if isinstance(a, Curve) else a.degrees
        db = b.degree if isinstance(b, Curve) else b.degrees
        kind = "GNURBS -> NURBS" if a.is_gnurbs else "unchanged"
        name = type(a).__name__.lower()
        print(f"[{i}] {name}: {kind}, degree {da} -> {db}, n_ctrl {a.n_ctrl} -> {b.n_ctrl}")
    print(f"wrote {args.output}")
    return 0
