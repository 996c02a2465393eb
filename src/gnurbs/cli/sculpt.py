"""``gnurbs sculpt``: run the sculpting examples of Xie & Qin (2001) Sec. 7.

``gnurbs sculpt [NAME ...] [--method cg|lbfgs|both] [--out DIR] [--json]``
runs each named example (all when none is named; ``--list`` names them) and,
for each, prints its report (the optimizer steps, the measured quantities and
the verdict), writes ``DIR/NAME.json`` (a gnurbs collection: the start, then
the result; :func:`gnurbs.io.load` reads it), ``DIR/NAME.png`` (start and
result shaded with the curvature or weight map, control net with fixed points
in red, knot vectors before and after) and ``DIR/report.json`` (every
example's metrics; keys below). With ``--input FILE`` the example's operation
starts from the surface (or curve) in the gnurbs JSON file instead of the
built-in one, for the examples that accept a geometry. Progress (iteration
count and elapsed time) goes to stderr during long runs. Compiled energies are
kept in JAX's persistent compilation cache
(:func:`gnurbs._config.enable_compilation_cache`; ``--no-cache`` skips it), so
a second run starts in seconds instead of tens of seconds.

``report.json`` is ``{"examples": [{"name", "method", "description",
"converged", "n_iterations", "time", "compile_time", "time_per_iteration",
"metrics": {...},
"verdict", "steps": [{"name", "n_iterations", "energy", "converged",
"stop_reason", "constraint_violation", "time"}]}]}``; ``time`` is wall-clock
seconds with compilation, ``compile_time`` the first (compiling) evaluation of
every step, ``time_per_iteration`` excludes it.
"""

from __future__ import annotations

import argparse
import inspect
import json
import sys
import time
from pathlib import Path
from typing import Any

from .._errors import ParameterError
from .._guards import atomic_write

__all__ = ["add_parser", "run"]


class _Progress:
    """``callback(geometry)`` that prints the iteration count about once a second."""

    def __init__(self, label: str, *, enabled: bool) -> None:
        self.label, self.enabled = label, enabled
        self.n, self.t0, self.last = 0, time.perf_counter(), time.perf_counter()

    def __call__(self, geometry: Any) -> None:
        del geometry
        self.n += 1
        now = time.perf_counter()
        if self.enabled and now - self.last >= 1.0:
            self.last = now
            print(
                f"\r  {self.label}: {self.n} iterations, {now - self.t0:.1f} s",
                end="",
                file=sys.stderr,
                flush=True,
            )

    def done(self) -> None:
        if self.enabled and self.last > self.t0:
            print(file=sys.stderr)


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``sculpt`` on an argparse subparsers object; sets ``run``.

    Parameters
    ----------
    subparsers : argparse subparsers action

    Returns
    -------
    argparse.ArgumentParser
    """
    p = subparsers.add_parser(
        "sculpt",
        help="run the sculpting examples of Xie & Qin Sec. 7 (JSON, PNG and a report)",
        description=__doc__.split("\n\n")[1] if __doc__ else None,
    )
    p.add_argument("names", nargs="*", metavar="NAME", help="examples to run (all when none)")
    p.add_argument("--list", action="store_true", help="list the examples and exit")
    p.add_argument(
        "--method",
        choices=["cg", "lbfgs", "both"],
        default="cg",
        help="the paper's conjugate gradient (default), L-BFGS, or both in turn",
    )
    p.add_argument("--max-iterations", type=int, default=None, help="per optimizer step")
    p.add_argument("--out", type=Path, default=Path("out/sculpt"), help="output directory")
    p.add_argument("--input", type=Path, default=None, help="start from this gnurbs JSON file")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr")
    p.add_argument(
        "--no-cache",
        action="store_true",
        help="do not use the persistent JAX compilation cache (~/.cache/gnurbs/jax, or "
        "$GNURBS_CACHE_DIR)",
    )
    p.set_defaults(run=run)
    return p


def _entry(result: Any, method: str) -> dict[str, Any]:
    steps = [
        {
            "name": s.name,
            "n_iterations": s.result.n_iterations,
            "energy": s.result.energy,
            "converged": s.result.converged,
            "stop_reason": s.result.report.stop_reason,
            "constraint_violation": s.result.report.constraint_violation,
            "time": s.result.report.time,
        }
        for s in result.steps
    ]
    n_it = result.n_iterations
    first = sum(s.result.report.first_evaluation_time for s in result.steps)
    return {
        "name": result.name,
        "method": method,
        "description": result.description,
        "converged": result.converged,
        "n_iterations": n_it,
        "time": result.time,
        "compile_time": first,
        "time_per_iteration": (result.time - first) / n_it if n_it else None,
        "metrics": {k: float(v) for k, v in result.metrics.items()},
        "verdict": result.verdict,
        "steps": steps,
    }


def run(args: argparse.Namespace) -> int:
    """Run the examples named in ``args``; print reports; write files; return 0.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
    """
    from .._config import enable_compilation_cache
    from ..io import load, save
    from ..paper import catalog

    if not args.no_cache:
        enable_compilation_cache()
    table = catalog.examples()
    if args.list:
        for name, fn in table.items():
            doc = (inspect.getdoc(fn) or "").split("\n")[0]
            print(f"{name:28s} {doc}")
        return 0
    names = list(args.names) or list(table)
    for n in names:
        if n not in table:
            raise ParameterError(f"unknown sculpting example {n!r}: choose from {sorted(table)}")
    if args.max_iterations is not None and args.max_iterations < 1:
        raise ParameterError(f"--max-iterations must be >= 1: got {args.max_iterations}")
    geometry = None
    if args.input is not None:
        geometry = load(args.input)
        if isinstance(geometry, list):
            raise ParameterError(f"--input {args.input} must hold one curve or surface")
    methods = ["cg", "lbfgs"] if args.method == "both" else [args.method]
    args.out.mkdir(parents=True, exist_ok=True)
    entries = []
    for name in names:
        fn = table[name]
        params = inspect.signature(fn).parameters
        for method in methods:
            opts: dict[str, Any] = {"method": method}
            if args.max_iterations is not None:
                opts["max_iterations"] = args.max_iterations
            if geometry is not None:
                if "geometry" not in params:
                    raise ParameterError(f"example {name!r} does not accept --input")
                opts["geometry"] = geometry
            progress = _Progress(f"{name} ({method})", enabled=not args.quiet)
            if "callback" in params:
                opts["callback"] = progress
            result = fn(**opts)
            progress.done()
            stem = name if len(methods) == 1 else f"{name}-{method}"
            save([result.start, result.geometry], args.out / f"{stem}.json")
            if not args.no_figures:
                from ..paper.figures import save_result_png

                save_result_png(result, args.out / f"{stem}.png")
            entries.append(_entry(result, method))
            if not args.json:
                print(result.summary())
                print(f"  wrote {args.out / (stem + '.json')}", end="")
                print("" if args.no_figures else f" and {stem}.png")
    report = {"examples": entries}
    atomic_write(args.out / "report.json", json.dumps(report, indent=2) + "\n")
    if args.json:
        print(json.dumps(report, indent=2))
    return 0
