"""IGES 5.3 rational B-spline curves (entity 126) and surfaces (entity 128).

Writing is done here, not by OpenCASCADE (whose IGES writer prints 10
significant digits): the parameter data of entities 126 and 128 (IGES 5.3,
Sec. 4.23 and 4.24) are written with Python's shortest round-tripping
``repr``, so a round trip is bit-exact. The Start section records what each
item is (``gnurbs item 0: curve, exact NURBS equivalent of a GNURBS ...``).

Reading: ``IGESControl_Reader`` (OpenCASCADE) and :mod:`gnurbs.io._brep`
(trimmed surfaces, entity 144, load their underlying surface and are flagged).
"""

from __future__ import annotations

import os
import time
from typing import Any

import numpy as np

from .._errors import FormatError
from .._guards import atomic_write
from ..core.curve import Curve
from ..core.surface import Surface
from ..interop._occ import occ_module
from ._brep import read_with
from ._formats import ReadResult, build_result, checked_file, prepare_for_cad

__all__ = ["write", "read"]


def _real(x: float) -> str:
    s = repr(float(x)).upper()
    mant, _, exp = s.partition("E")
    return (mant if "." in mant else mant + ".") + ("E" + exp if exp else "")


def _hollerith(s: str) -> str:
    return f"{len(s)}H{s}"


def _lines(tokens: list[str], width: int) -> list[str]:
    """Pack tokens (each ending in its delimiter) into lines of at most ``width`` columns."""
    lines, cur = [], ""
    for t in tokens:
        if cur and len(cur) + len(t) > width:
            lines.append(cur)
            cur = ""
        cur += t
    lines.append(cur)
    return lines


def _params(geom: Curve | Surface) -> list[str]:
    w = None if geom.weights is None else np.asarray(geom.weights, dtype=np.float64)
    cp = np.asarray(geom.control_points, dtype=np.float64)
    if isinstance(geom, Curve):
        n, p = geom.n_ctrl, geom.degree
        wl = np.ones(n) if w is None else w
        planar = int(bool(np.all(cp[:, 2] == cp[0, 2])))
        a, b = geom.domain
        normal = [0.0, 0.0, 1.0] if planar else [0.0, 0.0, 0.0]
        head = [126, n - 1, p, planar, 0, int(w is None), 0]
        nums = [*np.asarray(geom.knots).tolist(), *wl.tolist(), *cp.reshape(-1).tolist()]
        nums += [a, b, *normal]
    else:
        (nu, nv), (p, q) = geom.n_ctrl, geom.degrees
        wl = np.ones((nu, nv)) if w is None else w
        head = [128, nu - 1, nv - 1, p, q, 0, 0, int(w is None), 0, 0]
        (ua, ub), (va, vb) = geom.domain
        # IGES orders weights and points with the first (u) index varying fastest.
        nums = [*np.asarray(geom.knots[0]).tolist(), *np.asarray(geom.knots[1]).tolist()]
        nums += [*wl.T.reshape(-1).tolist(), *cp.transpose(1, 0, 2).reshape(-1).tolist()]
        nums += [ua, ub, va, vb]
    tokens = [f"{h}," for h in head] + [f"{_real(x)}," for x in nums]
    tokens[-1] = tokens[-1][:-1] + ";"
    return tokens


def _section(lines: list[str], letter: str, width: int = 72) -> list[str]:
    return [f"{s:<{width}}{letter}{i + 1:7d}" for i, s in enumerate(lines)]


def iges_text(items: list[Curve | Surface], notes: list[str]) -> str:
    """The IGES file of 3-D NURBS ``items`` (one entity 126 or 128 each).

    Parameters
    ----------
    items : list of Curve and Surface
        3-D NURBS or B-spline geometry.
    notes : list of str
        Lines for the start section.

    Returns
    -------
    str
        The whole file.
    """
    stamp = time.strftime("%Y%m%d.%H%M%S", time.gmtime())
    start = ["gnurbs IGES 5.3 export (entities 126 and 128, full float64 precision)"]
    for n in notes:
        n += ";"
        start += [n[i : i + 72] for i in range(0, len(n), 72)]
    size = max([1.0] + [float(np.abs(np.asarray(g.control_points)).max()) for g in items])
    glob = [
        ",",
        ",",
        _hollerith("gnurbs") + ",",
        _hollerith("gnurbs.igs") + ",",
        _hollerith("gnurbs") + ",",
        _hollerith("gnurbs") + ",",
        "32,",
        "308,",
        "15,",
        "308,",
        "15,",
        _hollerith("gnurbs") + ",",
        "1.,",
        "2,",
        _hollerith("MM") + ",",
        "1,",
        "0.01,",
        _hollerith(stamp) + ",",
        "1E-10,",
        f"{_real(size)},",
        _hollerith("gnurbs") + ",",
        ",",
        "11,",
        "0,",
        _hollerith(stamp) + ";",
    ]
    directory, params = [], []
    for i, geom in enumerate(items):
        plines = _lines(_params(geom), 64)
        de = 2 * i + 1
        first = len(params) + 1
        params += [f"{s:<64}{de:8d}" for s in plines]
        etype = 126 if isinstance(geom, Curve) else 128
        label = f"GNURBS{i}"[-8:]
        directory.append(f"{etype:8d}{first:8d}{0:8d}{0:8d}{0:8d}{0:8d}{0:8d}{0:8d}{'00000000':>8}")
        directory.append(
            f"{etype:8d}{0:8d}{0:8d}{len(plines):8d}{0:8d}{'':8}{'':8}{label:>8}{0:8d}"
        )
    s, g = _section(start, "S"), _section(_lines(glob, 72), "G")
    d, p = _section(directory, "D"), _section(params, "P")
    t = _section([f"S{len(s):7d}G{len(g):7d}D{len(d):7d}P{len(p):7d}"], "T")
    return "\n".join(s + g + d + p + t) + "\n"


def write(items: list[Any], path: str | os.PathLike[str]) -> None:
    """Write curves and surfaces to an IGES file (see the module docstring).

    Parameters
    ----------
    items : list of Curve and Surface
    path : str or os.PathLike
        Written atomically.
    """
    prepared = [prepare_for_cad(o, path, i) for i, o in enumerate(items)]
    notes = [record for _, record in prepared]
    atomic_write(path, iges_text([g for g, _ in prepared], notes).encode("ascii"))


def _start_text(data: str) -> str:
    return "".join(line[:72] for line in data.splitlines() if line[72:73] == "S")


def read(path: str | os.PathLike[str]) -> ReadResult:
    """Every face and free edge of an IGES file, as a :class:`ReadResult`.

    Parameters
    ----------
    path : str or os.PathLike
        An IGES file (``.iges``, ``.igs``).

    Returns
    -------
    ReadResult
    """
    igesc = occ_module("IGESControl")
    p, data = checked_file(path, "IGES", read=True)
    text = data.decode("latin-1")
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if not lines or len(lines[-1].rstrip()) < 73 or lines[-1][72] != "T":
        raise FormatError(
            f"{p}: not a complete IGES file (no Terminate section: truncated or another format)"
        )
    # Keep C0 B-splines whole (OpenCASCADE splits them at C0 knots by default).
    # The reader is made first: it registers the static parameters.
    reader = igesc.IGESControl_Reader()
    occ_module("Interface").Interface_Static.SetIVal_s("read.iges.bspline.continuity", 0)
    return build_result(read_with(reader, p, "IGES"), _start_text(text), "iges")
