"""The ``gnurbs`` command.

Each subcommand is a module of this package (:mod:`.demo`, :mod:`.info`,
:mod:`.evaluate`, :mod:`.convert`, :mod:`.reproduce`, :mod:`.sculpt`,
:mod:`.lab`) with
``add_parser(subparsers)``, which declares its arguments and sets
``run=<function>``; ``run(args) -> int`` does the work and returns the exit
status. To add a subcommand, write its module and append it to
:data:`SUBCOMMANDS`. Input errors (:class:`~gnurbs.GnurbsError`, unreadable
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
import sys
from collections.abc import Sequence

import numpy as np  # noqa: F401  (the doctest above)

from .._errors import GnurbsError
from . import convert, demo, evaluate, info, lab, reproduce, sculpt

__all__ = ["main", "build_parser", "SUBCOMMANDS"]

SUBCOMMANDS = (demo, info, evaluate, convert, reproduce, sculpt, lab)
"""The subcommand modules, in the order ``gnurbs --help`` lists them."""


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``gnurbs`` with all subcommands.

    Returns
    -------
    argparse.ArgumentParser
    """
    from .._version import __version__

    parser = argparse.ArgumentParser(
        prog="gnurbs", description="Exact, differentiable NURBS and GNURBS curves and surfaces."
    )
    parser.add_argument("--version", action="version", version=f"gnurbs {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in SUBCOMMANDS:
        command.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``gnurbs`` command line; returns the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments after the program name (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status: 0 on success, 1 for a gnurbs error or an OS error (one
        line on stderr); a usage error exits with status 2 (argparse).
    """
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args))
    except (GnurbsError, OSError) as exc:
        print(f"gnurbs {args.command}: error: {exc}", file=sys.stderr)
        return 1
