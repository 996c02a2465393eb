"""``gnurbs lab``: the GNURBS Lab in the browser (:mod:`gnurbs.lab.cli`)."""

from __future__ import annotations

import argparse
from typing import Any

__all__ = ["add_parser"]


def add_parser(sub: Any) -> argparse.ArgumentParser:
    """Declare ``gnurbs lab`` (arguments and runner of :mod:`gnurbs.lab.cli`).

    Parameters
    ----------
    sub : argparse subparsers action

    Returns
    -------
    argparse.ArgumentParser
    """
    from ..lab import cli as lab_cli

    return lab_cli.add_parser(sub)
