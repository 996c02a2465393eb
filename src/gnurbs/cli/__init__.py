"""The ``gnurbs`` command.

Each subcommand is a pair of functions: ``_add_<name>(subparsers)`` declares
its arguments and sets ``run=_run_<name>``; ``_run_<name>(args) -> int``
does the work and returns the exit status. To add a subcommand (``reproduce``,
``convert``, ``sculpt``...), write the pair and append the adder to
``_SUBCOMMANDS``. Input errors (:class:`~gnurbs.GnurbsError`, unreadable
files) print ``gnurbs <command>: error: ...`` on stderr and exit with 1;
usage errors exit with 2 (argparse).

Examples
--------
>>> args = build_parser().parse_args(["eval", "torus.json", "--u", "0:1:3", "--v", "0.5"])
>>> args.command, np.concatenate(args.u).tolist()
('eval', [0.0, 0.5, 1.0])
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ._errors import GnurbsError, ParameterError
from .curve import Curve
from .surface import Surface

__all__ = ["main", "build_parser"]


def _num(x: float) -> str:
    """Short, readable number: 12 significant digits."""
    return f"{float(x):.12g}"


def _kind(obj: Curve | Surface) -> str:
    return {0: "B-spline", 1: "NURBS"}.get(obj.n_weight_columns, "GNURBS")


def _load_items(path: Path) -> list[Curve | Surface]:
    from .io import load

    obj = load(path)
    return obj if isinstance(obj, list) else [obj]


def _select(path: Path, index: int | None) -> tuple[int, Curve | Surface]:
    items = _load_items(path)
    if index is None:
        if len(items) != 1:
            raise ParameterError(
                f"{path} holds a collection of {len(items)} objects: choose one with --index"
            )
        index = 0
    if not -len(items) <= index < len(items):
        raise ParameterError(f"--index {index} is out of range for {len(items)} objects")
    return index % len(items), items[index]


# --------------------------------------------------------------------------- demo


def _add_demo(sub: Any) -> None:
    p = sub.add_parser(
        "demo",
        help="build an exact torus, save it as JSON and render it coloured by Gaussian curvature",
        description="Build the exact NURBS torus of gnurbs.shapes, write DIR/torus.json and "
        "DIR/torus.png (shaded, Gaussian curvature as colour map) and print a short report: "
        "control net size, the torus' implicit-equation error on a grid, curvature range.",
    )
    p.add_argument("--out", type=Path, required=True, metavar="DIR", help="output directory")
    p.add_argument("--major-radius", type=float, default=2.0, metavar="R")
    p.add_argument("--minor-radius", type=float, default=0.5, metavar="r")
    p.add_argument(
        "--resolution", type=int, default=101, metavar="N", help="grid samples per direction"
    )
    p.add_argument("--no-png", action="store_true", help="skip the picture (no matplotlib needed)")
    p.set_defaults(run=_run_demo)


def _run_demo(args: argparse.Namespace) -> int:
    from . import io, shapes

    big, small, n = float(args.major_radius), float(args.minor_radius), int(args.resolution)
    if not 0.0 < small < big:
        raise ParameterError(f"need 0 < minor radius < major radius: got r={small!r}, R={big!r}")
    if n < 2:
        raise ParameterError(f"--resolution must be at least 2: got {n}")
    center = np.zeros(3)
    torus = shapes.torus(center, big, small)
    circle = shapes.circle(center, small)

    (u0, u1), (v0, v1) = torus.domain
    u, v = np.linspace(u0, u1, n), np.linspace(v0, v1, n)
    pts = np.asarray(torus.evaluate_grid(u, v)) - center
    rho = np.hypot(pts[..., 0], pts[..., 1])
    implicit = np.abs((rho - big) ** 2 + pts[..., 2] ** 2 - small**2)
    uu, vv = (a.reshape(-1) for a in np.meshgrid(u, v, indexing="ij"))
    gauss = np.asarray(torus.gaussian_curvature(uu, vv))
    k_lo, k_hi = -1.0 / (small * (big - small)), 1.0 / (small * (big + small))

    c0, c1 = circle.domain
    cpts = np.asarray(circle.evaluate(np.linspace(c0, c1, 4 * n))) - center[: circle.dim]
    circle_err = np.abs(np.linalg.norm(cpts, axis=-1) - small).max()

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    json_path = io.save(torus, out / "torus.json")
    back = io.load(json_path)
    exact = all(
        np.asarray(a).tobytes() == np.asarray(b).tobytes()
        for a, b in zip(
            (*torus.knots, torus.control_points, torus.weights),
            (*back.knots, back.control_points, back.weights),
            strict=True,
        )
    )
    n_u, n_v = torus.n_ctrl
    print(f"torus: center (0, 0, 0), major radius R={_num(big)}, minor radius r={_num(small)}")
    print(
        f"  {_kind(torus)} surface, degrees {torus.degrees}, control net {n_u} x {n_v} "
        f"({n_u * n_v} points)"
    )
    print(
        f"  implicit equation |(sqrt(x^2+y^2) - R)^2 + z^2 - r^2| on a {n} x {n} grid: "
        f"max {implicit.max():.3g}"
    )
    print(
        f"  Gaussian curvature on the grid: [{_num(gauss.min())}, {_num(gauss.max())}] "
        f"(exact [-1/(r(R-r)), 1/(r(R+r))] = [{_num(k_lo)}, {_num(k_hi)}])"
    )
    print(
        f"circle: radius r={_num(small)}, {_kind(circle)} degree {circle.degree}, "
        f"{circle.n_ctrl} control points, max radius error {circle_err:.3g}"
    )
    print(f"wrote {json_path} (reads back {'bit for bit' if exact else 'NOT exactly'})")
    if not args.no_png:
        from .plotting import save_surface_png

        png = save_surface_png(
            torus,
            out / "torus.png",
            resolution=min(n, 120),
            title=f"NURBS torus R={_num(big)}, r={_num(small)}: Gaussian curvature",
        )
        print(f"wrote {png}")
    return 0 if exact else 1


# --------------------------------------------------------------------------- info


def _knot_summary(knots: Any, degree: int) -> str:
    from .knots import is_clamped, is_periodic, unique_knots

    k = np.asarray(knots)
    values, mults = unique_knots(k)
    parts = [
        f"{_num(x)}" + (f" (x{m})" if m > 1 else "") for x, m in zip(values, mults, strict=True)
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
    from .io.tessellate import Mesh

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
            "kind": _kind(obj),
            "degree": obj.degree,
            "n_ctrl": obj.n_ctrl,
            "dim": obj.dim,
            "domain": list(obj.domain),
            "knots": _knot_summary(obj.knots, obj.degree),
        }
    else:
        d = {
            "type": "surface",
            "kind": _kind(obj),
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


def _add_info(sub: Any) -> None:
    p = sub.add_parser(
        "info",
        help="describe the curves, surfaces or mesh in a file of any format gnurbs reads "
        "(.json, .step, .iges, .3dm, .stl, .obj, .ply, .vtk, .vtu)",
    )
    p.add_argument("file", type=Path, metavar="FILE")
    p.add_argument("--json", action="store_true", help="print a JSON object instead of text")
    p.set_defaults(run=_run_info)


def _run_info(args: argparse.Namespace) -> int:
    items = _load_items(args.file)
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
            print(f"  domain: [{_num(a)}, {_num(b)}]")
        else:
            (ua, ub), (va, vb) = d["domain"]
            print(f"  degrees: ({d['degrees'][0]}, {d['degrees'][1]})")
            print(f"  control points: {d['n_ctrl'][0]} x {d['n_ctrl'][1]}, dim {d['dim']}")
            print(f"  knots u: {d['knots'][0]}")
            print(f"  knots v: {d['knots'][1]}")
            print(f"  domain: u [{_num(ua)}, {_num(ub)}] x v [{_num(va)}, {_num(vb)}]")
        if "weights" in d:
            lo, hi = d["weights"]
            print(f"  weights: min {_num(lo)}, max {_num(hi)}")
    return 0


# --------------------------------------------------------------------------- eval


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


def _add_eval(sub: Any) -> None:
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
    p.set_defaults(run=_run_eval)


def _run_eval(args: argparse.Namespace) -> int:
    _, obj = _select(args.file, args.index)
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


# --------------------------------------------------------------------------- convert


def _add_convert(sub: Any) -> None:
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
    p.set_defaults(run=_run_convert)


def _run_convert(args: argparse.Namespace) -> int:
    from . import io

    same = args.output.exists() and args.input.exists() and args.output.samefile(args.input)
    if same and not args.force:
        raise ParameterError(
            f"OUT {args.output} is the input file: refusing to overwrite it (pass --force)"
        )
    items = _load_items(args.input)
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


# --------------------------------------------------------------------------- main


def _add_reproduce(sub: Any) -> None:
    from . import reproduce

    reproduce.add_parser(sub)


def _add_sculpt(sub: Any) -> None:
    from .sculpt import cli as sculpt_cli

    sculpt_cli.add_parser(sub)


def _add_lab(sub: Any) -> None:
    from .lab import cli as lab_cli

    lab_cli.add_parser(sub)


_SUBCOMMANDS: tuple[Callable[[Any], None], ...] = (
    _add_demo,
    _add_info,
    _add_eval,
    _add_convert,
    _add_reproduce,
    _add_sculpt,
    _add_lab,
)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``gnurbs`` with all subcommands."""
    from . import __version__

    parser = argparse.ArgumentParser(
        prog="gnurbs", description="Exact, differentiable NURBS and GNURBS curves and surfaces."
    )
    parser.add_argument("--version", action="version", version=f"gnurbs {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for add in _SUBCOMMANDS:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``gnurbs`` command line; returns the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments after the program name (default: ``sys.argv[1:]``).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args))
    except (GnurbsError, OSError) as exc:
        print(f"gnurbs {args.command}: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
