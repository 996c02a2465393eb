"""``gnurbs reproduce``: the experiments of Taheri et al. Sec. 4 (:mod:`gnurbs.paper.reproduce`)."""

from __future__ import annotations

import argparse
from typing import Any

__all__ = ["add_parser"]


def add_parser(sub: Any) -> argparse.ArgumentParser:
    """Declare ``gnurbs reproduce`` (arguments and runner of :mod:`gnurbs.paper.reproduce`).

    Parameters
    ----------
    sub : argparse subparsers action

    Returns
    -------
    argparse.ArgumentParser
    """
    from ..paper import reproduce

    return reproduce.add_parser(sub)
