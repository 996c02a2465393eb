"""Exact conversions to and from the Python spline libraries and OpenCASCADE.

Every peer is an optional dependency, imported only inside the function that
needs it (a missing one raises :class:`~gnurbs.MissingDependencyError` naming
what to install). Each conversion copies the same float64 numbers (knots,
control points, weights), so both directions are exact; a GNURBS, which no
peer represents, goes out as its exact NURBS equivalent (``to_nurbs()``,
degree ``k * p``), except for SciPy's homogeneous form, which holds it as is.

========================  ==============================  ==================================
peer                      to                              from
========================  ==============================  ==================================
SciPy                     :func:`to_scipy`                :func:`from_scipy`
geomdl                    :func:`to_geomdl`               :func:`from_geomdl`
splipy                    :func:`to_splipy`               :func:`from_splipy`
OpenCASCADE (OCP)         :func:`to_occ`                  :func:`from_occ`
========================  ==============================  ==================================

Examples
--------
>>> import gnurbs
>>> from gnurbs import interop
>>> c = gnurbs.circle([0, 0, 0], 1.0)
>>> back = interop.from_geomdl(interop.to_geomdl(c))
>>> bool((back.control_points == c.control_points).all())
True
"""

from __future__ import annotations

from ._geomdl import from_geomdl, to_geomdl
from ._occ import from_occ, to_occ
from ._scipy import from_scipy, to_scipy
from ._splipy import from_splipy, to_splipy

__all__ = [
    "to_scipy",
    "from_scipy",
    "to_geomdl",
    "from_geomdl",
    "to_splipy",
    "from_splipy",
    "to_occ",
    "from_occ",
]
