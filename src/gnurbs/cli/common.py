"""Helpers shared by the subcommands of ``gnurbs``: loading, selecting, printing."""

from __future__ import annotations

from pathlib import Path
from typing import cast

from .._errors import ParameterError
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = ["num", "kind", "load_items", "select"]


def num(x: float) -> str:
    """Short, readable number: 12 significant digits.

    Parameters
    ----------
    x : float

    Returns
    -------
    str
    """
    return f"{float(x):.12g}"


def kind(obj: Curve | Surface) -> str:
    """``"B-spline"``, ``"NURBS"`` or ``"GNURBS"`` by the shape of the weights.

    Parameters
    ----------
    obj : Curve or Surface

    Returns
    -------
    str
    """
    return {0: "B-spline", 1: "NURBS"}.get(obj.n_weight_columns, "GNURBS")


def load_items(path: Path) -> list[Curve | Surface]:
    """The objects of a file of any format gnurbs reads, as a list (one object or several).

    Parameters
    ----------
    path : pathlib.Path

    Returns
    -------
    list of Curve and Surface
    """
    from ..io import load

    obj = load(path)
    # a mesh file gives a Mesh: the commands that take one check the kind themselves
    return cast(list[Curve | Surface], obj if isinstance(obj, list) else [obj])


def select(path: Path, index: int | None) -> tuple[int, Curve | Surface]:
    """Object ``index`` of the file (required when it holds several), with its index.

    Parameters
    ----------
    path : pathlib.Path
    index : int or None
        Position in the file's collection.

    Returns
    -------
    index : int
    obj : Curve or Surface
    """
    items = load_items(path)
    if index is None:
        if len(items) != 1:
            raise ParameterError(
                f"{path} holds a collection of {len(items)} objects: choose one with --index"
            )
        index = 0
    if not -len(items) <= index < len(items):
        raise ParameterError(f"--index {index} is out of range for {len(items)} objects")
    return index % len(items), items[index]
