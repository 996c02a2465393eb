"""OpenCASCADE ``Geom_BSplineCurve`` / ``Geom_BSplineSurface`` handles (``cadquery-ocp``).

OpenCASCADE stores a knot vector as distinct values plus multiplicities and a
rational B-spline by Cartesian poles plus one weight per pole, exactly the
classic NURBS of Piegl & Tiller (eq. 4.2), so both directions are exact: the
same float64 numbers go in and come out. A GNURBS goes out as its exact NURBS
equivalent (``to_nurbs()``, degree ``k * p``).

The knot vector of one direction is converted by one function each way
(:func:`knots_to_occ`, :func:`knots_from_occ`). A periodic gnurbs direction
goes out as a periodic OpenCASCADE one (``IsPeriodic``: the knots of one period,
first and last multiplicity the seam's, the ``L`` distinct poles); periodic
OpenCASCADE input is made non-periodic exactly (``SetNotPeriodic``), which
gives the periodic gnurbs window itself (cyclic knots, wrapped poles), so it
comes back with ``is_periodic`` True.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._errors import ArgumentTypeError, MissingDependencyError, OperationError
from ..core import knots as _knots
from ..core.curve import Curve
from ..core.surface import Surface

__all__ = ["to_occ", "from_occ", "knots_to_occ", "knots_from_occ", "occ_module"]

_INSTALL = "pip install 'gnurbs[cad]' (or: pip install cadquery-ocp)"


def occ_module(name: str = "") -> Any:
    """The OCP module ``OCP.<name>`` (``OCP`` itself by default).

    Raises :class:`MissingDependencyError`, saying what to install, when
    ``cadquery-ocp`` is missing. (OCP ships no type stubs, so gnurbs reaches its
    classes through this function.)
    """
    import importlib

    try:
        return importlib.import_module(f"OCP.{name}" if name else "OCP")
    except ImportError:
        raise MissingDependencyError(
            f"OpenCASCADE (the OCP package of cadquery-ocp) is not installed: {_INSTALL}"
        ) from None


def _arrays() -> dict[str, Any]:
    """OpenCASCADE's array classes (OCP >= 8: ``Array1_double``...; OCP 7.x: ``TColStd_``...)."""
    occ_module()
    try:
        c = occ_module("OCP.collections")
        names = (
            "Array1_double",
            "Array1_int",
            "Array2_double",
            "Array1_gp_Pnt",
            "Array2_gp_Pnt",
            "Array1_gp_Pnt2d",
        )
        mods = (c,) * 6
    except MissingDependencyError:  # pragma: no cover - OCP 7.x
        std, gp = occ_module("TColStd"), occ_module("TColgp")
        names = (
            "TColStd_Array1OfReal",
            "TColStd_Array1OfInteger",
            "TColStd_Array2OfReal",
            "TColgp_Array1OfPnt",
            "TColgp_Array2OfPnt",
            "TColgp_Array1OfPnt2d",
        )
        mods = (std, std, std, gp, gp, gp)
    keys = ("real1", "int1", "real2", "pnt1", "pnt2", "pnt2d1")
    return {k: getattr(m, n) for k, m, n in zip(keys, mods, names, strict=True)}


def knots_to_occ(
    knots: NDArray[np.float64], degree: int, *, periodic: bool = False
) -> tuple[Any, Any]:
    """One direction's knot vector as OpenCASCADE ``(knots, multiplicities)`` arrays.

    Parameters
    ----------
    knots : ndarray, shape (n_ctrl + degree + 1,)
        A gnurbs (flat, non-decreasing) knot vector.
    degree : int
    periodic : bool, keyword-only
        ``knots`` is a periodic window (:func:`gnurbs.knots.cyclic_structure`):
        the knots of one period ``[a, b]`` are returned, ``b`` with the seam's
        multiplicity, as OpenCASCADE's periodic B-splines store them.

    Returns
    -------
    (Array1_double, Array1_int)
        Distinct knot values and their multiplicities (1-based OpenCASCADE arrays).
    """
    a = _arrays()
    if periodic:
        from ..algorithms.periodic import period_knots

        cs = _knots.cyclic_structure(knots, degree)
        if cs is None:
            raise OperationError("periodic=True: knots are not a periodic (cyclic) window")
        values, mults = _knots.unique_knots(period_knots(degree, knots, cs[0]))
        mults[-1] = mults[0]
    else:
        values, mults = _knots.unique_knots(knots)
    kv, km = a["real1"](1, int(values.size)), a["int1"](1, int(values.size))
    for i, (x, m) in enumerate(zip(values.tolist(), mults.tolist(), strict=True)):
        kv.SetValue(i + 1, float(x))
        km.SetValue(i + 1, int(m))
    return kv, km


def knots_from_occ(values: Any, mults: Any, degree: int, *, periodic: bool = False) -> Any:
    """The flat gnurbs knot vector of OpenCASCADE ``(knots, multiplicities)`` arrays.

    ``periodic=True`` reads the knots of one period of a periodic handle and
    returns the periodic window (:func:`gnurbs.knots.periodic_window`).
    """
    v = [values.Value(i) for i in range(values.Lower(), values.Upper() + 1)]
    m = [mults.Value(i) for i in range(mults.Lower(), mults.Upper() + 1)]
    if periodic:
        t = np.repeat(np.asarray(v[:-1], dtype=np.float64), np.asarray(m[:-1], dtype=np.int64))
        return _knots.periodic_window(np.append(t, v[-1]), degree)
    return np.repeat(np.asarray(v, dtype=np.float64), np.asarray(m, dtype=np.int64))


def _distinct_rows(g: Any, axis: int) -> int | None:
    """``L`` of a periodic direction of a gnurbs geometry in canonical layout, else None."""
    seams = (g._host_seam(),) if isinstance(g, Curve) else g._seams()
    s = seams[axis]
    if s is None:
        return None
    if s.n_wrapped != s.continuity + 1:
        raise OperationError(
            "a periodic direction with more wrapped rows than its seam needs: bring it to the "
            "canonical window first (gnurbs.algorithms.periodic.canonical)"
        )
    return int(s.n_period)


def _max_degree(degree: int, what: str) -> None:
    Geom_BSplineCurve = occ_module("Geom").Geom_BSplineCurve

    top = int(Geom_BSplineCurve.MaxDegree_s())
    if degree > top:
        raise OperationError(
            f"{what}: degree {degree} exceeds OpenCASCADE's maximum B-spline degree {top}"
        )


def _curve_to_occ(c: Curve) -> Any:
    Geom_BSplineCurve = occ_module("Geom").Geom_BSplineCurve
    Geom2d_BSplineCurve = occ_module("Geom2d").Geom2d_BSplineCurve
    gp_Pnt = occ_module("gp").gp_Pnt
    gp_Pnt2d = occ_module("gp").gp_Pnt2d

    if c.dim not in (2, 3):
        raise OperationError(
            f"curve: dim={c.dim}: OpenCASCADE curves are 2-D (Geom2d) or 3-D (Geom)"
        )
    _max_degree(c.degree, "curve")
    a = _arrays()
    cp = np.asarray(c.control_points, dtype=np.float64)
    n_period = _distinct_rows(c, 0)
    periodic = n_period is not None
    n = int(cp.shape[0]) if n_period is None else n_period
    cp = cp[:n]
    poles = a["pnt1" if c.dim == 3 else "pnt2d1"](1, n)
    make = gp_Pnt if c.dim == 3 else gp_Pnt2d
    for i, row in enumerate(cp.tolist()):
        poles.SetValue(i + 1, make(*row))
    kv, km = knots_to_occ(np.asarray(c.knots), c.degree, periodic=periodic)
    cls = Geom_BSplineCurve if c.dim == 3 else Geom2d_BSplineCurve
    if c.weights is None:
        return cls(poles, kv, km, c.degree, periodic)
    w = a["real1"](1, n)
    for i, x in enumerate(np.asarray(c.weights, dtype=np.float64)[:n].tolist()):
        w.SetValue(i + 1, float(x))
    return cls(poles, w, kv, km, c.degree, periodic)


def _surface_to_occ(s: Surface) -> Any:
    Geom_BSplineSurface = occ_module("Geom").Geom_BSplineSurface
    gp_Pnt = occ_module("gp").gp_Pnt

    if s.dim != 3:
        raise OperationError(f"surface: dim={s.dim}: OpenCASCADE surfaces are 3-D")
    p, q = s.degrees
    _max_degree(max(p, q), "surface")
    a = _arrays()
    cp = np.asarray(s.control_points, dtype=np.float64)
    lu, lv = _distinct_rows(s, 0), _distinct_rows(s, 1)
    nu = int(cp.shape[0]) if lu is None else lu
    nv = int(cp.shape[1]) if lv is None else lv
    cp = cp[:nu, :nv]
    pu, pv = lu is not None, lv is not None
    poles = a["pnt2"](1, nu, 1, nv)
    for i, plane in enumerate(cp.tolist()):
        for j, row in enumerate(plane):
            poles.SetValue(i + 1, j + 1, gp_Pnt(*row))
    ku, mu = knots_to_occ(np.asarray(s.knots[0]), p, periodic=pu)
    kv, mv = knots_to_occ(np.asarray(s.knots[1]), q, periodic=pv)
    if s.weights is None:
        return Geom_BSplineSurface(poles, ku, kv, mu, mv, p, q, pu, pv)
    w = a["real2"](1, nu, 1, nv)
    for i, plane in enumerate(np.asarray(s.weights, dtype=np.float64)[:nu, :nv].tolist()):
        for j, x in enumerate(plane):
            w.SetValue(i + 1, j + 1, float(x))
    return Geom_BSplineSurface(poles, w, ku, kv, mu, mv, p, q, pu, pv)


def to_occ(obj: Curve | Surface) -> Any:
    """An OpenCASCADE B-spline handle equal to a gnurbs curve or surface.

    Parameters
    ----------
    obj : Curve or Surface
        A curve of dimension 2 (``Geom2d_BSplineCurve``) or 3 (``Geom_BSplineCurve``),
        or a 3-D surface (``Geom_BSplineSurface``). A GNURBS is converted to its
        exact NURBS (``to_nurbs()``, degree ``k * p``) first.

    Returns
    -------
    Geom_BSplineCurve, Geom2d_BSplineCurve or Geom_BSplineSurface

    Raises
    ------
    OperationError
        For a dimension or a degree OpenCASCADE cannot hold (degree > 25).
    MissingDependencyError
        When ``cadquery-ocp`` is not installed.

    Examples
    --------
    >>> import gnurbs
    >>> h = to_occ(gnurbs.circle([0, 0, 0], 2.0))
    >>> p = h.Value(0.0)
    >>> round(p.X(), 12), round(p.Y(), 12), h.IsRational()
    (2.0, 0.0, True)
    """
    occ_module()
    Standard_Failure = occ_module("Standard").Standard_Failure

    geom = obj.to_nurbs() if obj.is_gnurbs else obj
    try:
        if isinstance(geom, Curve):
            return _curve_to_occ(geom)
        if isinstance(geom, Surface):
            return _surface_to_occ(geom)
    except Standard_Failure as exc:
        what = type(obj).__name__.lower()
        raise OperationError(f"{what}: OpenCASCADE refused it: {exc}") from None
    raise ArgumentTypeError(f"obj: expected a gnurbs Curve or Surface, got {type(obj).__name__}")


def _poles1(h: Any, dim: int) -> NDArray[np.float64]:
    n = h.NbPoles()
    if dim == 3:
        return np.array([[(pt := h.Pole(i)).X(), pt.Y(), pt.Z()] for i in range(1, n + 1)])
    return np.array([[(pt := h.Pole(i)).X(), pt.Y()] for i in range(1, n + 1)])


def _curve_from_occ(h: Any, dim: int) -> Curve:
    if h.IsPeriodic():
        h = h.Copy()
        h.SetNotPeriodic()
    p = int(h.Degree())
    knots = knots_from_occ(h.Knots(), h.Multiplicities(), p)
    cp = _poles1(h, dim)
    w = None
    if h.IsRational():
        w = np.array([h.Weight(i) for i in range(1, h.NbPoles() + 1)], dtype=np.float64)
    return Curve(p, knots, cp, w)


def _surface_from_occ(h: Any) -> Surface:
    if h.IsUPeriodic() or h.IsVPeriodic():
        h = h.Copy()
        if h.IsUPeriodic():
            h.SetUNotPeriodic()
        if h.IsVPeriodic():
            h.SetVNotPeriodic()
    p, q = int(h.UDegree()), int(h.VDegree())
    ku = knots_from_occ(h.UKnots(), h.UMultiplicities(), p)
    kv = knots_from_occ(h.VKnots(), h.VMultiplicities(), q)
    nu, nv = int(h.NbUPoles()), int(h.NbVPoles())
    cp = np.empty((nu, nv, 3))
    w = np.empty((nu, nv)) if h.IsURational() or h.IsVRational() else None
    for i in range(nu):
        for j in range(nv):
            pt = h.Pole(i + 1, j + 1)
            cp[i, j] = (pt.X(), pt.Y(), pt.Z())
            if w is not None:
                w[i, j] = h.Weight(i + 1, j + 1)
    return Surface((p, q), (ku, kv), cp, w)


def from_occ(handle: Any) -> Curve | Surface:
    """A gnurbs curve or surface equal to an OpenCASCADE B-spline handle.

    Parameters
    ----------
    handle : Geom_BSplineCurve, Geom2d_BSplineCurve or Geom_BSplineSurface
        Periodic handles are made non-periodic first (exact, on a copy).

    Returns
    -------
    Curve or Surface
        NURBS when the handle is rational, B-spline otherwise.

    Examples
    --------
    >>> import gnurbs
    >>> c = from_occ(to_occ(gnurbs.circle([0, 0, 0], 2.0)))
    >>> c.degree, c.n_ctrl, c.is_rational
    (2, 9, True)
    """
    occ_module()
    Geom_BSplineCurve = occ_module("Geom").Geom_BSplineCurve
    Geom_BSplineSurface = occ_module("Geom").Geom_BSplineSurface
    Geom2d_BSplineCurve = occ_module("Geom2d").Geom2d_BSplineCurve

    if isinstance(handle, Geom_BSplineCurve):
        return _curve_from_occ(handle, 3)
    if isinstance(handle, Geom2d_BSplineCurve):
        return _curve_from_occ(handle, 2)
    if isinstance(handle, Geom_BSplineSurface):
        return _surface_from_occ(handle)
    raise OperationError(
        f"handle: {type(handle).__name__} is not a B-spline: expected Geom_BSplineCurve, "
        "Geom2d_BSplineCurve or Geom_BSplineSurface (convert analytic geometry with "
        "GeomConvert first)"
    )
