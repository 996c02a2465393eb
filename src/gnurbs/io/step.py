"""STEP (ISO 10303-21, AP214) B-spline curves and surfaces through OpenCASCADE.

Writing: each curve becomes an edge and each surface a face on its exact
OpenCASCADE B-spline (:func:`gnurbs.interop.to_occ`), written by
``STEPControl_Writer`` (entities ``B_SPLINE_CURVE_WITH_KNOTS``,
``B_SPLINE_SURFACE_WITH_KNOTS`` and their ``RATIONAL_`` forms). OpenCASCADE
prints reals with 12 significant digits, so gnurbs then rewrites the knots,
weights and control points of those entities with Python's shortest
round-tripping ``repr`` (17 significant digits at most): a round trip is
bit-exact. Each entity's name and the file's ``FILE_DESCRIPTION`` record what
it is (``gnurbs item 0: surface, exact NURBS equivalent of a GNURBS ...``).

Reading: ``STEPControl_Reader``; every face and free edge of every root (see
:mod:`gnurbs.io._brep`: trimmed faces load their underlying surface and are
flagged, analytic faces come in as their exact NURBS).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from .._errors import FormatError, OperationError
from .._guards import atomic_write
from ..interop._occ import occ_module
from . import _part21
from ._brep import read_with, shape_of
from ._formats import ReadResult, build_result, checked_file, prepare_for_cad

__all__ = ["write", "read"]


def _quiet(mod: Any) -> None:
    """Silence OpenCASCADE's console messages (transfer statistics)."""
    msg = occ_module("Message")
    printers = msg.Message.DefaultMessenger_s().Printers()
    for i in range(1, printers.Length() + 1):
        printers.Value(i).SetTraceLevel(msg.Message_Gravity.Message_Fail)
    del mod


def write(items: list[Any], path: str | os.PathLike[str]) -> None:
    """Write curves and surfaces to a STEP file (see the module docstring).

    Parameters
    ----------
    items : list of Curve and Surface
    path : str or os.PathLike
        Written atomically.
    """
    stepc, iface = occ_module("STEPControl"), occ_module("IFSelect")
    _quiet(stepc)
    prepared = [prepare_for_cad(o, path, i) for i, o in enumerate(items)]
    writer = stepc.STEPControl_Writer()
    for i, (geom, _) in enumerate(prepared):
        try:
            shape = shape_of(geom)
        except OperationError as exc:
            raise FormatError(f"{path}: item {i}: cannot be written to STEP: {exc}") from None
        status = writer.Transfer(shape, stepc.STEPControl_StepModelType.STEPControl_AsIs)
        if status != iface.IFSelect_ReturnStatus.IFSelect_RetDone:
            raise FormatError(f"{path}: item {i}: OpenCASCADE could not transfer it to STEP")
    notes = [record for _, record in prepared]

    def write_tmp(tmp: Path) -> None:
        if writer.Write(str(tmp)) != iface.IFSelect_ReturnStatus.IFSelect_RetDone:
            raise FormatError(f"{path}: OpenCASCADE could not write the STEP file")
        text = _part21.exact_step(
            tmp.read_text(encoding="latin-1"), [g for g, _ in prepared], notes
        )
        tmp.write_text(text, encoding="latin-1")

    atomic_write(path, write_tmp)


def read(path: str | os.PathLike[str]) -> ReadResult:
    """Every face and free edge of a STEP file, as a :class:`ReadResult`.

    Parameters
    ----------
    path : str or os.PathLike
        A STEP file (``.step``, ``.stp``).

    Returns
    -------
    ReadResult
    """
    stepc = occ_module("STEPControl")
    _quiet(stepc)
    p, data = checked_file(path, "STEP", read=True)
    if not data.lstrip().startswith(b"ISO-10303-21") or b"END-ISO-10303-21" not in data:
        raise FormatError(
            f"{p}: not a complete STEP file (ISO-10303-21 header or END-ISO-10303-21 missing: "
            "truncated or another format)"
        )
    reader = stepc.STEPControl_Reader()
    found = read_with(reader, p, "STEP")
    return build_result(found, data.decode("latin-1"), "step")
