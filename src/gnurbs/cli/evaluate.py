"""``gnurbs eval``: evaluate a curve or surface at parameters."""

from __future__ import annotations

import argparse
import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._errors import ParameterError
from ..core.curve import Curve
from .common import select

__all__ = ["add_parser", "run"]


_MAX_PARAMETERS = 10**6  # values one start:stop:num range may ask for (docs/limits.md)


def _parameter_token(text: str) -> NDArray[np.float64]:
    """``"0.5"`` or ``"start:stop:num"`` (``numpy.linspace``, ends included)."""
    try:
        if ":" in text:
            a, b, n = text.split(":")
            num = int(n)
            if not 1 <= num <= _MAX_PARAMETERS:
                raise ValueError(f"num must be in [1, {_MAX_PARAMETERS}]")
            return np.linspace(float(a), float(b), num)
        return np.array([float(text)])
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected a number or start:stop:num, got {text!r}"
        ) from None


def _params(tokens: Sequence[NDArray[np.float64]] | None) -> NDArray[np.float64] | None:
    if tokens is not None and not tokens:
        raise ParameterError("--u and --v need at least one value")
    return None if tokens is None else np.concatenate(list(tokens))


def add_parser(sub: Any) -> None:
    """Declare ``gnurbs eval`` on the subparsers ``sub``.

    Parameters
    ----------
    sub : argparse subparsers action
    """
    p = sub.add_parser(
        "eval",
        help="evaluate a curve or surface at parameters",
        description="Evaluate points. Parameters are numbers or start:stop:num ranges (write "
        "--u=-1:1:5 when a range starts with a minus sign). For a surface, u and v are paired "
        "(a single value is repeated), or form a grid with --grid.",
    )
    p.add_argument("file", type=Path, metavar="FILE")
    p.add_argument("--u", type=_parameter_token, nargs="+", required=True, metavar="U")
    p.add_argument("--v", type=_parameter_token, nargs="+", metavar="V")
    p.add_argument("--grid", action="store_true", help="surfaces: evaluate on the grid u x v")
    p.add_argument("--index", type=int, metavar="I", help="object of a collection (0-based)")
    p.add_argument("--json", action="store_true", help="print a JSON object instead of text")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run ``gnurbs eval``; returns the exit status.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
    """
    _, obj = select(args.file, args.index)
    u, v = _params(args.u), _params(args.v)
    assert u is not None
    doc: dict[str, Any]
    if isinstance(obj, Curve):
        if v is not None or args.grid:
            raise ParameterError("a curve takes --u only (no --v, no --grid)")
        pts = np.asarray(obj.evaluate(u))
        doc = {"type": "curve", "u": u.tolist(), "points": pts.tolist()}
        rows = [(f"{x!r}",) for x in u.tolist()]
    else:
        if v is None:
            raise ParameterError("a surface needs --v as well as --u")
        if args.grid:
            pts = np.asarray(obj.evaluate_grid(u, v))
            doc = {"type": "surface", "grid": True, "u": u.tolist(), "v": v.tolist()}
            doc["points"] = pts.tolist()
            uu, vv = (a.reshape(-1) for a in np.meshgrid(u, v, indexing="ij"))
            pts = pts.reshape(-1, obj.dim)
        else:
            if u.size != v.size and 1 not in (u.size, v.size):
                raise ParameterError(
                    f"--u and --v must have the same number of values (or one of them a single "
                    f"value), or use --grid: got {u.size} and {v.size}"
                )
            uu, vv = np.broadcast_arrays(u, v)
            pts = np.asarray(obj.evaluate(uu, vv))
            doc = {"type": "surface", "grid": False, "u": uu.tolist(), "v": vv.tolist()}
            doc["points"] = pts.tolist()
        rows = [(f"{a!r}", f"{b!r}") for a, b in zip(uu.tolist(), vv.tolist(), strict=True)]
    if args.json:
        print(json.dumps(doc))
        return 0
    flat = np.asarray(pts).reshape(-1, obj.dim).tolist()
    for params, point in zip(rows, flat, strict=True):
        print(" ".join(params) + "  " + " ".join(repr(x) for x in point))
    return 0
