"""Triangle meshes (STL binary and ASCII, OBJ, PLY, VTK, VTU) through ``meshio``.

Surfaces are written as the mesh of
:func:`gnurbs.io.tessellate.tessellate` (``sag``, ``max_edge``), with
their exact vertex normals where the format stores them (OBJ ``vn``, PLY
``nx ny nz``, VTK/VTU point data ``Normals``; STL keeps facet normals only);
several surfaces go into one mesh. :class:`~gnurbs.io.tessellate.Mesh`
objects are written as they are. Reading gives one ``Mesh`` per file
(triangles; quads are split in two). Curves have no mesh form
(:class:`~gnurbs.FormatError`). meshio offers no glTF writer.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import Any

import numpy as np

from .._errors import FormatError, MissingDependencyError
from .._guards import atomic_write
from ..core.curve import Curve
from ..core.surface import Surface
from ._formats import ReadResult, checked_file
from .tessellate import Mesh, tessellate

__all__ = ["write", "read", "to_mesh", "Mesh"]

_FORMATS = {".stl": "stl", ".obj": "obj", ".ply": "ply", ".vtk": "vtk", ".vtu": "vtu"}


def _meshio() -> Any:
    import importlib

    try:
        return importlib.import_module("meshio")
    except ImportError:
        raise MissingDependencyError(
            "meshio is not installed: pip install 'gnurbs[mesh]' (or: pip install meshio)"
        ) from None


def to_mesh(
    items: list[Any], *, sag: float | None = None, max_edge: float | None = None, where: str = ""
) -> Mesh:
    """One mesh of surfaces (tessellated) and meshes.

    ``sag`` defaults to 1e-3 of the largest bounding-box side of the surfaces'
    control points.

    Parameters
    ----------
    items : list of Surface and Mesh
    sag : float, optional
        Largest distance between a triangle and the surface.
    max_edge : float, optional
        Longest triangle edge.
    where : str
        Prefix of error messages (the file name).

    Returns
    -------
    Mesh
    """
    parts: list[Mesh] = []
    for i, obj in enumerate(items):
        if isinstance(obj, Mesh):
            parts.append(obj)
        elif isinstance(obj, Surface) and obj.dim == 3:
            tol = sag
            if tol is None:
                cp = np.asarray(obj.control_points).reshape(-1, 3)
                tol = 1e-3 * (float(np.ptp(cp, axis=0).max()) or 1.0)
            parts.append(tessellate(obj, sag=tol, max_edge=max_edge))
        else:
            kind = "a curve" if isinstance(obj, Curve) else type(obj).__name__
            raise FormatError(
                f"{where}item {i}: {kind} cannot be written to a mesh format (3-D surfaces "
                "and meshes only)"
            )
    if not parts:
        raise FormatError(f"{where}nothing to write")
    offsets = np.cumsum([0] + [m.n_vertices for m in parts[:-1]])
    normals = None
    if all(m.normals is not None for m in parts):
        normals = np.concatenate([np.asarray(m.normals) for m in parts])
    return Mesh(
        np.concatenate([m.vertices for m in parts]),
        np.concatenate([m.triangles + o for m, o in zip(parts, offsets, strict=True)]),
        normals,
    )


def write(
    items: list[Any],
    path: str | os.PathLike[str],
    *,
    sag: float | None = None,
    max_edge: float | None = None,
    binary: bool = True,
) -> None:
    """Write surfaces and meshes to a mesh file; STL is binary unless ``binary=False``.

    Parameters
    ----------
    items : list of Surface and Mesh
    path : str or os.PathLike
        ``.stl``, ``.obj`` or ``.ply`` (see :data:`FORMATS`); written atomically.
    sag, max_edge : float, optional
        Tessellation accuracy (see :func:`to_mesh`).
    binary : bool, default True
        Binary STL.
    """
    meshio = _meshio()
    p = Path(path)
    fmt = _FORMATS.get(p.suffix.lower())
    if fmt is None:
        raise FormatError(f"{p}: not a mesh extension: {', '.join(_FORMATS)}")
    m = to_mesh(items, sag=sag, max_edge=max_edge, where=f"{p}: ")
    data: dict[str, Any] = {}
    if m.normals is not None:
        n = np.asarray(m.normals)
        if fmt == "obj":
            data["obj:vn"] = n
        elif fmt == "ply":
            data.update(nx=n[:, 0], ny=n[:, 1], nz=n[:, 2])
        elif fmt in ("vtk", "vtu"):
            data["Normals"] = n
    tris = np.asarray(m.triangles, dtype=np.int32 if fmt == "ply" else np.int64)
    mesh = meshio.Mesh(np.asarray(m.vertices), [("triangle", tris)], point_data=data)
    if fmt in ("stl", "ply"):
        atomic_write(p, lambda tmp: meshio.write(str(tmp), mesh, file_format=fmt, binary=binary))
    else:
        atomic_write(p, lambda tmp: meshio.write(str(tmp), mesh, file_format=fmt))


def read(path: str | os.PathLike[str]) -> ReadResult:
    """The triangle mesh of a mesh file, as a :class:`ReadResult` of one :class:`Mesh`.

    Parameters
    ----------
    path : str or os.PathLike
        A mesh file (``.stl``, ``.obj``, ``.ply``, ``.vtk``, ``.vtu``).

    Returns
    -------
    ReadResult
    """
    meshio = _meshio()
    p, _ = checked_file(path, "mesh", read=False)
    fmt = _FORMATS.get(p.suffix.lower())
    try:
        with warnings.catch_warnings():  # meshio's format sniffing overflows numpy scalars
            warnings.simplefilter("ignore", RuntimeWarning)
            mesh = meshio.read(str(p), file_format=fmt)
    except (Exception, SystemExit) as exc:  # meshio raises many kinds, and may sys.exit(1)
        raise FormatError(f"{p}: meshio cannot parse this {fmt} file: {exc}") from None
    tris = []
    for block in mesh.cells:
        if block.type == "triangle":
            tris.append(np.asarray(block.data))
        elif block.type == "quad":
            q = np.asarray(block.data)
            tris += [q[:, [0, 1, 2]], q[:, [0, 2, 3]]]
    if not tris:
        raise FormatError(f"{p}: the {fmt} file holds no triangles or quads")
    pts = np.asarray(mesh.points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] not in (2, 3):
        raise FormatError(f"{p}: points of shape {pts.shape}: expected (n, 3)")
    if pts.shape[1] == 2:
        pts = np.concatenate([pts, np.zeros((pts.shape[0], 1))], axis=1)
    pd = mesh.point_data
    normals = pd.get("Normals", pd.get("obj:vn"))
    if normals is None and all(k in pd for k in ("nx", "ny", "nz")):
        normals = np.stack([pd["nx"], pd["ny"], pd["nz"]], axis=1)
    if normals is not None and np.shape(normals) != pts.shape:
        normals = None
    try:
        m = Mesh(pts, np.concatenate(tris), normals)
    except ValueError as exc:
        raise FormatError(f"{p}: {exc}") from None
    return ReadResult((m,), (False,), ("",), fmt or "mesh")
