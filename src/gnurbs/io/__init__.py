"""Reading and writing geometry, the format chosen by the file extension.

============  ==================  =====================================================
format        extensions          through
============  ==================  =====================================================
JSON          ``.json``           :mod:`gnurbs.io.json` (canonical, lossless, strict)
STEP          ``.step .stp``      OpenCASCADE (``gnurbs[cad]``), exact digits
IGES          ``.iges .igs``      written by gnurbs (entities 126/128), read by OpenCASCADE
Rhino         ``.3dm``            rhino3dm (``gnurbs[cad]``)
meshes        ``.stl .obj .ply``  meshio (``gnurbs[mesh]``), from a tessellation with a
              ``.vtk .vtu``       sag tolerance and a maximum edge length
============  ==================  =====================================================

:func:`save` and :func:`load` dispatch by extension; :func:`read` returns a
:class:`ReadResult` (items, trimmed-face flags, the file's notes). Errors: an
unknown extension or a file the format cannot parse or hold raises
:class:`~gnurbs.FormatError`; a missing optional library raises
:class:`~gnurbs.MissingDependencyError` naming what to install. Every write
goes to a temporary file renamed over the target, so a failed write leaves no
half-written file. Optional libraries are imported only when their format is used.

Examples
--------
>>> import gnurbs
>>> c = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 1.0]], [1.0, 3.0])
>>> c2 = gnurbs.io.loads(gnurbs.io.dumps(c))
>>> c2.weights.tolist()
[1.0, 3.0]
"""

from __future__ import annotations

import importlib
import os
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from .._errors import FormatError
from .._guards import finite_scalar
from . import json as json
from ._formats import FORMATS, Format, ReadResult, TrimmedFaceWarning, format_for
from .json import MAX_BYTES, MAX_NUMBERS, SCHEMA_VERSION, dumps, from_document, loads, to_document

if TYPE_CHECKING:
    from ..core.curve import Curve
    from ..core.surface import Surface
    from .tessellate import Mesh


__all__ = [
    "SCHEMA_VERSION",
    "MAX_BYTES",
    "MAX_NUMBERS",
    "dumps",
    "loads",
    "save",
    "load",
    "read",
    "to_document",
    "from_document",
    "json",
    "FORMATS",
    "Format",
    "ReadResult",
    "TrimmedFaceWarning",
    "format_for",
]


def _module(fmt: Format) -> Any:
    return importlib.import_module(f".{fmt.module}", __name__)


def save(
    obj: Any,
    path: str | os.PathLike[str],
    *,
    sag: float | None = None,
    max_edge: float | None = None,
) -> Path:
    """Write a curve, a surface or a list of them; the format follows the extension.

    Parameters
    ----------
    obj : Curve, Surface, Mesh or sequence of them
        CAD formats hold curves and surfaces (a GNURBS as its exact NURBS, noted
        in the file); mesh formats hold surfaces (tessellated) and meshes.
    path : str or path-like
    sag, max_edge : float, keyword-only, optional
        Mesh formats only: the chord-height tolerance and the maximum edge
        length of the tessellation (see :func:`gnurbs.io.tessellate.tessellate`).

    Returns
    -------
    Path
        The written path.

    Raises
    ------
    FormatError
        Unknown extension, or an object the format cannot hold.
    MissingDependencyError
        The format's library is not installed.

    Examples
    --------
    >>> import tempfile, pathlib, gnurbs
    >>> d = pathlib.Path(tempfile.mkdtemp())
    >>> g = gnurbs.Curve(2, [0, 0, 0, 1, 1, 1], [[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]],
    ...                  [[1.0, 1.0], [2.0, 0.5], [1.0, 1.0]])     # a GNURBS
    >>> result = read(save(g, d / "arc.step"))
    >>> (back,) = result.items
    >>> back.degree, back.dim, back.is_gnurbs, result.notes[0][:41]
    (4, 2, False, 'curve, exact NURBS equivalent of a GNURBS')
    """
    fmt = format_for(path)
    for name, value in (("sag", sag), ("max_edge", max_edge)):
        if value is not None:
            finite_scalar(value, name, error=FormatError, low=0.0, low_open=True)
    if not fmt.mesh and (sag is not None or max_edge is not None):
        raise FormatError(f"{path}: sag and max_edge apply to mesh formats only, not {fmt.name}")
    if fmt.name == "json":  # atomic too
        return json.save(list(obj) if isinstance(obj, list | tuple) else obj, path)
    items = list(obj) if isinstance(obj, Sequence) else [obj]
    mod = _module(fmt)  # each module's write is atomic (gnurbs._guards.atomic_write)
    if fmt.mesh:
        mod.write(items, path, sag=sag, max_edge=max_edge)
    else:
        mod.write(items, path)
    return Path(path)


def read(path: str | os.PathLike[str]) -> ReadResult:
    """Everything a file holds, with trimmed-face flags and notes (see :class:`ReadResult`).

    A trimmed face comes in as its underlying (untrimmed) surface, flagged in
    ``trimmed`` and announced by a :class:`TrimmedFaceWarning`.

    Parameters
    ----------
    path : str or os.PathLike
        The format is chosen by the extension (:func:`format_for`).

    Returns
    -------
    ReadResult
    """
    return _read(path, 3)


def _read(path: str | os.PathLike[str], stacklevel: int) -> ReadResult:
    fmt = format_for(path)
    p = Path(path)
    if fmt.name == "json":
        value = json.load(p)
        items = tuple(value) if isinstance(value, list) else (value,)
        return ReadResult(items, (False,) * len(items), ("",) * len(items), "json")
    if not p.is_file():
        raise FileNotFoundError(f"{p}: no such file")
    result = _module(fmt).read(p)
    cut = [i for i, t in enumerate(result.trimmed) if t]
    if cut:
        warnings.warn(
            f"{p}: {len(cut)} trimmed face(s) (items {cut[:10]}): their underlying surfaces "
            "were loaded and the trimming curves dropped (ReadResult.trimmed flags them)",
            TrimmedFaceWarning,
            stacklevel=stacklevel,
        )
    return result


def load(path: str | os.PathLike[str]) -> Curve | Surface | Mesh | list[Any]:
    """The curve or surface of a file, or a list when it holds several (see :func:`read`).

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    Curve, Surface, Mesh or list of them
    """
    return _read(path, 3).value
