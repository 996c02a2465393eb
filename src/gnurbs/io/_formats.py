"""The format registry, the result of a read, atomic writes and the metadata gnurbs records.

Every format is a :class:`Format`: a name, its file extensions, the module
that reads and writes it and the optional dependency it needs. Files are
written through :func:`gnurbs._guards.atomic_write` (re-exported here: a
temporary file in the target's folder, renamed over the target only once
complete), so a failing write never leaves a half-written file.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .._errors import FormatError, GnurbsError
from .._guards import as_path, atomic_write
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = [
    "Format",
    "FORMATS",
    "ReadResult",
    "TrimmedFaceWarning",
    "format_for",
    "atomic_write",
    "describe_item",
    "parse_descriptions",
    "prepare_for_cad",
    "restore_dim",
    "build_result",
    "checked_file",
]


class TrimmedFaceWarning(UserWarning):
    """A face was trimmed: its underlying surface was loaded and the trimming curves dropped."""


@dataclass(frozen=True)
class Format:
    """A file format: ``name``, ``extensions`` (lower case, dot included), the module."""

    name: str
    extensions: tuple[str, ...]
    module: str
    install: str
    mesh: bool = False


FORMATS: tuple[Format, ...] = (
    Format("json", (".json",), "json", ""),
    Format("step", (".step", ".stp"), "step", "pip install 'gnurbs[cad]'"),
    Format("iges", (".iges", ".igs"), "iges", "pip install 'gnurbs[cad]'"),
    Format("3dm", (".3dm",), "rhino", "pip install 'gnurbs[cad]'"),
    Format("stl", (".stl",), "mesh", "pip install 'gnurbs[mesh]'", mesh=True),
    Format("obj", (".obj",), "mesh", "pip install 'gnurbs[mesh]'", mesh=True),
    Format("ply", (".ply",), "mesh", "pip install 'gnurbs[mesh]'", mesh=True),
    Format("vtk", (".vtk",), "mesh", "pip install 'gnurbs[mesh]'", mesh=True),
    Format("vtu", (".vtu",), "mesh", "pip install 'gnurbs[mesh]'", mesh=True),
)
"""Every format gnurbs reads and writes, chosen by file extension."""


def format_for(path: str | os.PathLike[str]) -> Format:
    """The :class:`Format` of a path by its extension (case-insensitive).

    Raises
    ------
    FormatError
        For an extension no format claims; the message lists the known ones.

    Examples
    --------
    >>> format_for("part.STP").name
    'step'
    """
    ext = as_path(path, FormatError).suffix.lower()
    for f in FORMATS:
        if ext in f.extensions:
            return f
    known = ", ".join(e for f in FORMATS for e in f.extensions)
    raise FormatError(f"{path}: unknown file extension {ext!r}: gnurbs reads and writes {known}")


@dataclass(frozen=True)
class ReadResult:
    """What a file held, with what gnurbs had to say about each item.

    Attributes
    ----------
    items : tuple of Curve, Surface or Mesh
        In file order (faces of a solid one after another).
    trimmed : tuple of bool
        ``True`` where an item is the underlying surface of a trimmed face whose
        trimming curves were dropped.
    notes : tuple of str
        Per item: the name or description the file gave it ("" when none), e.g.
        ``"gnurbs: exact NURBS of a GNURBS ..."``.
    format : str
        The :class:`Format` name.
    """

    items: tuple[Any, ...]
    trimmed: tuple[bool, ...]
    notes: tuple[str, ...]
    format: str

    @property
    def value(self) -> Any:
        """The single item, or a list of the items when there are several (as ``load``)."""
        return self.items[0] if len(self.items) == 1 else list(self.items)


# --------------------------------------------------------------------------- metadata

_NOTE = re.compile(r"gnurbs item (\d+): ([^;'\n]*)")


def prepare_for_cad(
    obj: Curve | Surface, path: str | os.PathLike[str], index: int
) -> tuple[Curve | Surface, str]:
    """The NURBS a CAD format stores for item ``index`` and the record that describes it.

    A GNURBS becomes its exact NURBS equivalent (``to_nurbs()``, degree ``k * p``);
    curves of dimension 1 or 2 get zero coordinates up to 3 (the note records the
    dimension, so gnurbs reads them back at their own dimension).

    Parameters
    ----------
    obj : Curve or Surface
    path : str or os.PathLike
        The file written (named in the messages).
    index : int
        The item's place in the file.

    Returns
    -------
    geometry : Curve or Surface
        A 3-D B-spline or NURBS.
    record : str
        ``"gnurbs item <index>: <note>"``, the text :func:`parse_descriptions` reads back.

    Raises
    ------
    FormatError
        For a dimension above 3 or an object that is not a curve or a surface.
    """
    where = f"{path}: item {index}"
    if not isinstance(obj, Curve | Surface):
        raise FormatError(
            f"{where}: cannot write {type(obj).__name__}: expected a Curve or Surface"
        )
    if obj.dim > 3 or (isinstance(obj, Surface) and obj.dim != 3):
        raise FormatError(
            f"{where}: a {type(obj).__name__.lower()} of dim={obj.dim} cannot be written to a CAD "
            "format (3-D geometry; curves may also be 1-D or 2-D)"
        )
    geom = obj.to_nurbs() if obj.is_gnurbs else obj
    note = describe_item(obj, geom)
    if geom.dim < 3:
        cp = np.asarray(geom.control_points, dtype=np.float64)
        cp = np.concatenate([cp, np.zeros((cp.shape[0], 3 - geom.dim))], axis=1)
        geom = Curve(geom.degree, geom.knots, cp, geom.weights)  # type: ignore[union-attr]
    return geom, f"gnurbs item {index}: {note}"


def describe_item(obj: Curve | Surface, geom: Curve | Surface) -> str:
    """The note of one written item, e.g. ``"surface, exact NURBS of a GNURBS, ..."``."""
    name = type(obj).__name__.lower()
    deg = (lambda g: g.degree) if isinstance(obj, Curve) else (lambda g: tuple(g.degrees))
    if obj.is_gnurbs:
        text = (
            f"{name}, exact NURBS equivalent of a GNURBS (Taheri et al. Sec. 2.1): degree "
            f"{deg(obj)} -> {deg(geom)}, {obj.n_weight_columns} weight columns"
        )
    else:
        text = f"{name}, {'NURBS' if obj.is_rational else 'B-spline'}"
    return f"{text}, dim {obj.dim}"


def parse_descriptions(text: str) -> dict[int, str]:
    """``{index: note}`` of the ``gnurbs item i: note`` records found in a file's text."""
    return {int(m.group(1)): m.group(2).strip() for m in _NOTE.finditer(text)}


def restore_dim(obj: Any, note: str) -> Any:
    """Drop the zero coordinates a 1-D or 2-D curve got on the way out (see the note)."""
    m = re.search(r"dim (\d)\b", note)
    if not (m and isinstance(obj, Curve)) or int(m.group(1)) >= obj.dim:
        return obj
    dim = int(m.group(1))
    cp = np.asarray(obj.control_points)
    if np.any(cp[:, dim:] != 0.0):
        return obj
    return Curve(obj.degree, obj.knots, cp[:, :dim], obj.weights)


def reraise_as_format_error(exc: GnurbsError, path: Any, entity: str) -> FormatError:
    """A :class:`FormatError` naming the file and the entity for an error raised inside."""
    return FormatError(f"{path}: {entity}: {exc}")


def build_result(found: list[tuple[Any, bool, str]], text: str, fmt: str) -> ReadResult:
    """The :class:`ReadResult` of ``(geometry, trimmed, entity)`` triples and the file's notes."""
    notes = parse_descriptions(text)
    if len(notes) != len(found):
        notes = {}
    items, trimmed, names = [], [], []
    for i, (obj, cut, entity) in enumerate(found):
        note = notes.get(i, "")
        try:
            items.append(restore_dim(obj, note))
        except GnurbsError:  # pragma: no cover - a note that does not fit the entity
            items.append(obj)
        trimmed.append(cut)
        names.append(note or entity)
    return ReadResult(tuple(items), tuple(trimmed), tuple(names), fmt)


def checked_file(path: str | os.PathLike[str], kind: str, *, read: bool) -> tuple[Path, bytes]:
    """The :class:`~pathlib.Path` of a file to read (and its bytes), checked not to be empty.

    Parameters
    ----------
    path : str or os.PathLike
    kind : str
        The format's name in the message (``"STEP"``, ``"3dm"``, ``"mesh"``).
    read : bool
        True (text formats): read the bytes, and a file of white space only is
        empty too. False (binary formats, read by their library): only the size
        is checked, ``data`` is ``b""``.

    Returns
    -------
    path : pathlib.Path
    data : bytes

    Raises
    ------
    FormatError
        For an empty file.
    """
    p = Path(path)
    data = p.read_bytes() if read else b""
    if (not data.strip()) if read else p.stat().st_size == 0:
        raise FormatError(f"{p}: empty file (0 bytes of {kind} data)")
    return p, data
