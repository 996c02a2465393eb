"""Sculpting jobs of the lab (issue 11): ``POST /api/sculpt`` run by :mod:`gnurbs.sculpt`.

A request is a JSON object ``{"op": NAME, ...}``; :func:`parse` checks it and
returns a :class:`Request`, whose :meth:`Request.run` calls the
:mod:`gnurbs.sculpt` operation with the same options the request names (so a
result equals the direct call). Operations:

* ``move_point``: ``u``, ``v``, ``target`` (3 numbers), ``free`` (a list among
  ``"control_points"``, ``"weights"``, ``"knots"``; default control points and
  weights), ``fixed`` (a list of ``[i, j]`` control-point indices, default none),
  optional ``normal`` and ``keep_area`` -> :func:`gnurbs.sculpt.move_point`;
* ``set_normal``: ``u``, ``v``, ``normal`` (the point stays) -> ``move_point(normal=)``;
* ``set_curvature``: ``u``, ``v``, ``kind`` (``"gaussian"`` | ``"mean"``), ``value``
  -> ``move_point(curvature=(kind, value))``, the point stays;
* ``change_area``: ``value`` -> :func:`gnurbs.sculpt.change_area`;
* ``fit``: ``samples`` (a list of 2-D or 3-D points), ``degree``, ``n_ctrl`` -> the
  least-squares curve of :func:`gnurbs.toolkit.least_squares_curve` (Piegl & Tiller A9.6,
  chord-length parameters, end points interpolated): reverse engineering from samples;
* ``example``: ``name``, a ``gnurbs sculpt`` example (:mod:`gnurbs.paper.catalog`), run as
  ``gnurbs sculpt NAME`` runs it (its own start geometry and iteration count unless
  ``max_iterations`` is given); its result becomes the document;
* ``minimize``: ``terms``, a list of ``{"energy": NAME, "coefficient": c}`` with NAME
  among :data:`ENERGIES` (``point_curvature`` also takes ``u``, ``v``, ``kind``). One
  ``curvature_variation`` term of coefficient 1 is
  :func:`gnurbs.sculpt.minimize_curvature_variation`, one ``point_curvature`` term
  :func:`gnurbs.sculpt.minimize_point_curvature`; any other combination is minimized
  by :func:`gnurbs.optimize.optimize` over the same free set.

Every operation also takes ``max_iterations`` (default 200, at most 5000), ``method``
(``"cg"`` | ``"lbfgs"``) and ``drag`` (a key: successive results of one drag merge
into one undo step). The job stops between two iterations when asked; the last
iterate (a valid geometry: the optimizer keeps knots ordered and weights above
the floor) becomes the document.

>>> r = parse({"op": "change_area", "value": 2.0}, dim=3, grid=(4, 4))
>>> r.op, r.options["value"], r.fixed is None
('change_area', 2.0, True)
>>> parse({"op": "spin"}, dim=3, grid=(4, 4))
Traceback (most recent call last):
...
gnurbs.lab.protocol.ProtocolError: op must be one of ['change_area', 'example', 'fit', 'minimize', \
'move_point', 'set_curvature', 'set_normal']: got 'spin'
"""

from __future__ import annotations

import functools
import math
import operator
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..core.curve import Curve
from ..core.surface import Surface
from .protocol import ProtocolError

if TYPE_CHECKING:
    from ..energy import Functional
    from ..optimize.result import OptimizeResult
    from ..sculpt.result import SculptResult

__all__ = ["Request", "parse", "terms_energy", "ENERGIES", "OPS", "Stopped"]

OPS = ("change_area", "example", "fit", "minimize", "move_point", "set_curvature", "set_normal")
MAX_SAMPLES = 100_000
ENERGIES = ("curvature_variation", "thin_plate", "membrane", "point_curvature", "least_motion")
_FREE = ("control_points", "weights", "knots")
MAX_ITERATIONS = 5000


class Stopped(Exception):
    """Raised inside the optimizer's callback when the job is asked to stop."""

    def __init__(self, geometry: Any) -> None:
        super().__init__("stopped")
        self.geometry = geometry


def _num(a: dict[str, Any], key: str, default: Any = None) -> float:
    x = a.get(key, default)
    if isinstance(x, bool) or not isinstance(x, int | float) or not math.isfinite(x):
        raise ProtocolError(f"{key} must be a finite number: got {x!r}")
    return float(x)


def _vec(a: dict[str, Any], key: str, dim: int) -> tuple[float, ...]:
    x = a.get(key)
    if not isinstance(x, list) or len(x) != dim:
        raise ProtocolError(f"{key} must be a list of {dim} numbers: got {x!r}")
    return tuple(_num({key: t}, key) for t in x)


def _fixed(a: dict[str, Any], grid: tuple[int, ...]) -> np.ndarray | None:
    x = a.get("fixed")
    if x is None:
        return None
    if not isinstance(x, list) or len(x) > math.prod(grid):
        raise ProtocolError(f"fixed must be a list of control-point indices: got {x!r}")
    mask = np.zeros(grid, dtype=bool)
    for idx in x:
        idx = [idx] if isinstance(idx, int) else idx
        ok = isinstance(idx, list) and len(idx) == len(grid)
        ok = ok and all(isinstance(i, int) and not isinstance(i, bool) for i in idx)
        if not ok or not all(0 <= i < n for i, n in zip(idx, grid, strict=True)):
            raise ProtocolError(
                f"fixed indices must be {len(grid)} integers inside the grid {grid}: got {idx!r}"
            )
        mask[tuple(idx)] = True
    return mask


def _free(a: dict[str, Any], default: tuple[str, ...]) -> dict[str, bool]:
    x = a.get("free", list(default))
    if not isinstance(x, list) or not all(isinstance(t, str) and t in _FREE for t in x):
        raise ProtocolError(f"free must be a list among {list(_FREE)}: got {x!r}")
    if "control_points" not in x:
        raise ProtocolError(f"free must include 'control_points': got {x!r}")
    return {"weights": "weights" in x, "knots": "knots" in x}


def _terms(a: dict[str, Any]) -> tuple[dict[str, Any], ...]:
    x = a.get("terms")
    if not isinstance(x, list) or not 1 <= len(x) <= 8:
        raise ProtocolError(f"terms must be a list of 1 to 8 energy terms: got {x!r}")
    out = []
    for t in x:
        if not isinstance(t, dict) or t.get("energy") not in ENERGIES:
            raise ProtocolError(f"each term needs an energy among {list(ENERGIES)}: got {t!r}")
        term = {"energy": t["energy"], "coefficient": _num(t, "coefficient", 1.0)}
        if t["energy"] == "point_curvature":
            term |= {"u": _num(t, "u"), "v": _num(t, "v"), "kind": _kind(t)}
        out.append(term)
    return tuple(out)


def _kind(a: dict[str, Any]) -> str:
    k = a.get("kind", "gaussian")
    if k not in ("gaussian", "mean"):
        raise ProtocolError(f"kind must be 'gaussian' or 'mean': got {k!r}")
    return k


@dataclass(frozen=True)
class Request:
    """A checked sculpting request (see the module docstring)."""

    op: str
    options: dict[str, Any]
    fixed: np.ndarray | None = None
    drag: str = ""
    terms: tuple[dict[str, Any], ...] = field(default=())

    def run(
        self,
        geometry: Any,
        callback: Callable[[Any], None] | None = None,
        *,
        monitor: Callable[[Any], None] | None = None,
        stop: Callable[[], bool] | None = None,
    ) -> SculptResult[Any] | OptimizeResult[Any] | Curve:
        """Call the :mod:`gnurbs.sculpt` operation; returns its ``SculptResult`` (or, for a
        combined ``minimize``, the ``OptimizeResult``). ``monitor`` and ``stop`` (the
        optimizer's per-step progress and cancel) reach the ``move_point`` family.

        Parameters
        ----------
        geometry : gnurbs.Curve or gnurbs.Surface
            The start geometry (unused by ``fit`` and ``example``, which bring their own).
        callback : callable, optional
            ``callback(geometry)`` with every accepted iterate (not called by ``fit``).
        monitor : callable, optional
            ``monitor(progress)`` with the optimizer's per-step progress (``energy``,
            ``violation``, ``gradient_norm``); ``move_point``, ``set_normal`` and
            ``set_curvature`` only.
        stop : callable, optional
            ``stop() -> bool``, asked by the optimizer before every evaluation and after
            every accepted step: True ends the run at its last accepted iterate; the
            ``move_point`` family only.

        Returns
        -------
        SculptResult or OptimizeResult or gnurbs.Curve
            :func:`gnurbs.sculpt.move_point` (``move_point``, ``set_normal``,
            ``set_curvature``), :func:`gnurbs.sculpt.change_area`, the example's run
            function, :func:`gnurbs.sculpt.minimize_curvature_variation` or
            :func:`gnurbs.sculpt.minimize_point_curvature` give a ``SculptResult``; a
            combined ``minimize`` gives the ``OptimizeResult`` of
            :func:`gnurbs.optimize.minimize`; ``fit`` gives the least-squares
            :class:`~gnurbs.Curve`.
        """
        from .. import sculpt

        o, fx = dict(self.options), self.fixed
        if self.op in ("move_point", "set_normal", "set_curvature"):
            u, v = o.pop("u"), o.pop("v")
            target = o.pop("target", None)
            if target is None:  # the point stays where it is
                target = np.asarray(geometry.evaluate([u], [v]))[0]
            return sculpt.move_point(
                geometry, u, v, target, fixed=fx, callback=callback, monitor=monitor, stop=stop, **o
            )
        if self.op == "change_area":
            return sculpt.change_area(geometry, o.pop("value"), fixed=fx, callback=callback, **o)
        if self.op == "fit":
            from ..toolkit import least_squares_curve

            return least_squares_curve(o["samples"], o["degree"], n_ctrl=o["n_ctrl"])
        if self.op == "example":
            from ..paper.catalog import get

            run = get(o.pop("name"))
            if o["max_iterations"] is None:
                del o["max_iterations"]
            return run(callback=callback, **o)
        return self._minimize(geometry, callback)

    def _minimize(self, geometry: Any, callback: Any) -> Any:
        from .. import sculpt
        from ..optimize import minimize
        from ..sculpt.operations import boundary_mask

        o, fx, t = dict(self.options), self.fixed, self.terms
        if len(t) == 1 and t[0]["coefficient"] == 1.0 and t[0]["energy"] == "curvature_variation":
            return sculpt.minimize_curvature_variation(geometry, fixed=fx, callback=callback, **o)
        if len(t) == 1 and t[0]["coefficient"] == 1.0 and t[0]["energy"] == "point_curvature":
            u, v, kind = t[0]["u"], t[0]["v"], t[0]["kind"]
            return sculpt.minimize_point_curvature(
                geometry, u, v, kind=kind, fixed=fx, callback=callback, **o
            )
        energy = terms_energy(t, geometry)
        fx = boundary_mask(geometry) if fx is None else fx
        free: dict[str, Any] = {"control_points": ~fx}
        if o.get("weights"):
            free["weights"] = ~fx
        if o.get("knots"):
            free["knots"] = True
        return minimize(
            energy,
            geometry,
            free=free,
            method=o["method"],
            max_iterations=o["max_iterations"],
            callback=callback,
        )


def terms_energy(terms: Sequence[dict[str, Any]], geometry: Any) -> Functional:
    """The functional ``c_1 E_1 + c_2 E_2 + ...`` of a ``minimize`` request's terms.

    Parameters
    ----------
    terms : sequence of dict
        At least one term, as :attr:`Request.terms` holds them: ``{"energy": NAME,
        "coefficient": c}`` with NAME among :data:`ENERGIES` (``point_curvature`` also with
        ``u``, ``v`` and ``kind``).
    geometry : gnurbs.Curve or gnurbs.Surface
        The geometry minimized: ``least_motion`` is taken about it.

    Returns
    -------
    gnurbs.energy.Functional
        The sum of each term's coefficient times its functional: ``curvature_variation``,
        ``thin_plate_energy``, ``membrane_energy`` and ``least_motion(geometry)`` of
        :mod:`gnurbs.energy`, :func:`gnurbs.sculpt.operations.point_curvature_energy`
        at ``(u, v)``.
    """
    from .. import energy as en
    from ..sculpt.operations import point_curvature_energy

    prim: dict[str, Callable[[dict[str, Any]], Any]] = {
        "curvature_variation": lambda _: en.curvature_variation,
        "thin_plate": lambda _: en.thin_plate_energy,
        "membrane": lambda _: en.membrane_energy,
        "least_motion": lambda _: en.least_motion(geometry),
        "point_curvature": lambda s: point_curvature_energy(s["u"], s["v"], kind=s["kind"]),
    }
    parts = [s["coefficient"] * prim[s["energy"]](s) for s in terms]
    return functools.reduce(operator.add, parts[1:], parts[0])


def parse(a: Any, *, dim: int, grid: tuple[int, ...]) -> Request:
    """Check a request body (a decoded JSON object) against a geometry of ``dim`` coordinates
    and control grid ``grid``; raises :class:`~gnurbs.lab.protocol.ProtocolError`.

    Parameters
    ----------
    a : dict
        The request (see the module docstring); keys no operation reads are ignored.
    dim : int
        The document's number of coordinates (the length of ``target``).
    grid : tuple of int
        The document's control grid: ``(n_ctrl,)`` for a curve, ``(n_u, n_v)`` for a
        surface (the range of ``fixed`` indices; its length tells a surface).

    Returns
    -------
    Request
        ``options`` hold what the :mod:`gnurbs.sculpt` call takes (``method``,
        ``max_iterations``, ``u``, ``v``, ``weights``, ``knots``, ...; for ``fit`` the
        samples as a float64 array of shape ``(m, 2 or 3)``, ``degree`` and ``n_ctrl``; for
        ``example`` its ``name``), ``fixed`` the boolean mask of shape ``grid`` (None when
        not given), ``terms`` the energies of a ``minimize``.

    Raises
    ------
    gnurbs.lab.protocol.ProtocolError
        When ``a`` is not an object, names an unknown ``op`` or ``method``, or a field
        breaks its rule (the message names the field and the value); ``set_normal`` and
        ``set_curvature`` on a curve.
    """
    if not isinstance(a, dict):
        raise ProtocolError(f"a sculpt request must be a JSON object: got {type(a).__name__}")
    op = a.get("op")
    if op not in OPS:
        raise ProtocolError(f"op must be one of {list(OPS)}: got {op!r}")
    method = a.get("method", "cg")
    if method not in ("cg", "lbfgs"):
        raise ProtocolError(f"method must be 'cg' or 'lbfgs': got {method!r}")
    if op == "example":
        return _example(a, method)
    if op == "fit":
        return _fit(a)
    n = a.get("max_iterations", 200)
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= MAX_ITERATIONS:
        raise ProtocolError(
            f"max_iterations must be an integer in [1, {MAX_ITERATIONS}]: got {n!r}"
        )
    drag = a.get("drag", "")
    if not isinstance(drag, str) or len(drag) > 100:
        raise ProtocolError(f"drag must be a string of at most 100 characters: got {drag!r}")
    o: dict[str, Any] = {"method": method, "max_iterations": n}
    surface = len(grid) == 2
    if op in ("move_point", "set_normal", "set_curvature"):
        o["u"] = _num(a, "u")
        o["v"] = _num(a, "v") if surface else None
        o |= _free(a, ("control_points", "weights"))
        if op == "move_point":
            o["target"] = _vec(a, "target", dim)
            if a.get("normal") is not None:
                o["normal"] = _vec(a, "normal", 3)
            o["keep_area"] = bool(a.get("keep_area", False))
        elif op == "set_normal":
            o["normal"] = _vec(a, "normal", 3)
        else:
            o["curvature"] = (_kind(a), _num(a, "value"))
    elif op == "change_area":
        o["value"] = _num(a, "value")
        o["weights"] = _free(a, ("control_points", "weights"))["weights"]
    else:
        o |= _free(a, ("control_points",))
        return Request(op, o, _fixed(a, grid), drag, _terms(a))
    if op in ("set_normal", "set_curvature") and not surface:
        raise ProtocolError(f"{op} needs a surface document")
    return Request(op, o, _fixed(a, grid), drag)


def _fit(a: dict[str, Any]) -> Request:
    x = a.get("samples")
    rows: list[Any] = x if isinstance(x, list) else []
    ok = 2 <= len(rows) <= MAX_SAMPLES
    ok = ok and all(
        isinstance(p, list) and len(p) in (2, 3) and len(p) == len(rows[0]) for p in rows
    )
    if not ok:
        raise ProtocolError(
            f"samples must be a list of 2 to {MAX_SAMPLES} points of 2 or 3 numbers each: "
            f"got {str(x)[:80]}"
        )
    pts = np.array([[_num({"samples": t}, "samples") for t in p] for p in rows], dtype=np.float64)
    degree, n = a.get("degree", 3), a.get("n_ctrl")
    for name, val, lo, hi in (("degree", degree, 1, 10), ("n_ctrl", n, degree + 1, len(pts))):
        if isinstance(val, bool) or not isinstance(val, int) or not lo <= val <= hi:
            raise ProtocolError(f"{name} must be an integer in [{lo}, {hi}]: got {val!r}")
    return Request("fit", {"samples": pts, "degree": degree, "n_ctrl": n})


def _example(a: dict[str, Any], method: str) -> Request:
    from ..paper.catalog import examples

    names = sorted(examples())
    name = a.get("name")
    if name not in names:
        raise ProtocolError(f"name must be a gnurbs sculpt example among {names}: got {name!r}")
    n = a.get("max_iterations")
    ok = n is None or (not isinstance(n, bool) and isinstance(n, int) and 1 <= n <= MAX_ITERATIONS)
    if not ok:
        raise ProtocolError(
            f"max_iterations must be null or an integer in [1, {MAX_ITERATIONS}]: got {n!r}"
        )
    return Request("example", {"name": name, "method": method, "max_iterations": n})


def sample_distances(curve: Curve, samples: Any) -> dict[str, Any]:
    """Distances of ``samples`` (shape ``(m, dim)``) to ``curve`` by global closest points
    (:func:`gnurbs.toolkit.project_curve`): ``{"points", "distances", "max", "rms"}``.

    Parameters
    ----------
    curve : gnurbs.Curve
    samples : array_like, shape (m, dim)
        ``m >= 1`` points of the curve's dimension.

    Returns
    -------
    dict of str to object
        ``points`` (the samples, a list of ``m`` lists), ``distances`` (``m`` floats), and
        their ``max`` and root mean square ``rms`` (floats).
    """
    from ..toolkit import project_curve

    pts = np.asarray(samples, dtype=np.float64)
    d = np.asarray(project_curve(curve, pts)[2], dtype=np.float64)
    return {
        "points": pts.tolist(),
        "distances": d.tolist(),
        "max": float(d.max()),
        "rms": float(np.sqrt(np.mean(d * d))),
    }


def job_function(
    request: Request,
    geometry: Curve | Surface,
    frame: Callable[[Any, int], None] | None = None,
) -> Callable[[Callable[..., None], threading.Event], tuple[Curve | Surface, bool]]:
    """``fn(progress, stop)`` for :meth:`gnurbs.lab.jobs.Jobs.start`: runs ``request`` from
    ``geometry``, reports ``iterations`` (and, at the end, ``energy``, ``violation``,
    ``metrics``) and returns ``(geometry, stopped)``. ``frame(geometry, iteration)`` is
    called with each iterate (the page's stream).

    Parameters
    ----------
    request : Request
        A checked request (:func:`parse`).
    geometry : gnurbs.Curve or gnurbs.Surface
        The start geometry (the document's).
    frame : callable, optional
        ``frame(geometry, iteration)``, called with each accepted iterate and its number
        (1, 2, ...).

    Returns
    -------
    callable
        ``fn(progress, stop) -> (geometry, stopped)``. ``progress`` receives
        ``iterations`` and ``seconds`` after every iterate (and ``energy``, ``violation``,
        ``gradient_norm`` per step for the ``move_point`` family), then ``energy``,
        ``violation``, ``converged`` and ``metrics`` at the end (a ``fit``: ``iterations=1``
        and ``metrics`` ``max_distance``, ``rms_distance``). ``stopped`` is True when
        ``stop`` was set: the ``move_point`` family ends through the optimizer's ``stop``,
        the others raise :class:`Stopped` at the next iterate, whose geometry is returned
        (a ``fit`` has no iterates: ``stopped`` is False).
    """

    def fn(progress: Callable[..., None], stop: threading.Event) -> tuple[Curve | Surface, bool]:
        count = [0]
        t0 = time.perf_counter()

        def callback(g: Any) -> None:
            count[0] += 1
            progress(iterations=count[0], seconds=time.perf_counter() - t0)
            if frame is not None:
                frame(g, count[0])
            if stop.is_set() and not monitored:
                raise Stopped(g)

        def monitor(p: Any) -> None:
            progress(
                energy=float(p.energy),
                violation=float(p.violation),
                gradient_norm=float(p.gradient_norm),
            )

        monitored = request.op in ("move_point", "set_normal", "set_curvature")
        progress(iterations=0, energy=None, violation=None)
        try:  # res: a SculptResult, an OptimizeResult or (fit) a Curve, read by duck typing
            res: Any = request.run(geometry, callback, monitor=monitor, stop=stop.is_set)
        except Stopped as s:
            return s.geometry, True
        if request.op == "fit":  # a curve, not an optimizer result
            d = sample_distances(res, request.options["samples"])
            progress(iterations=1, metrics={"max_distance": d["max"], "rms_distance": d["rms"]})
            return res, False
        report = getattr(res, "report", None)
        if report is None:  # a SculptResult: its (last) optimizer step
            report = res.steps[-1].result.report
            m = {k: float(x) for k, x in res.metrics.items()}
        else:
            m = {}
        progress(
            energy=float(res.steps[-1].result.energy if hasattr(res, "steps") else res.energy),
            violation=float(getattr(report, "constraint_violation", 0.0) or 0.0),
            converged=bool(getattr(report, "converged", False)),
            metrics=m,
        )
        return res.geometry, stop.is_set()

    return fn
