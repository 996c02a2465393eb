"""Sculpting operations of Xie & Qin (2001, Sec. 7) on top of :func:`gnurbs.minimize`.

Each operation is a function of a geometry that sets up an energy, a free set
and constraints, runs the optimizer and returns a
:class:`~gnurbs.sculpt.result.SculptResult` with the start, the result, the
optimizer reports and the measured quantities:

- :func:`minimize_point_curvature` (Fig. 8b), :func:`minimize_curvature_variation` (Fig. 8c),
- :func:`move_point` (Fig. 11a-b; also a normal, a curvature and the area kept there),
  :func:`change_area` (Fig. 11c),
- :func:`fit_samples` (reverse engineering from samples, knots and weights free).

The paper's examples are applications of these operations, in
:mod:`gnurbs.paper`: ``run_*`` functions in :mod:`gnurbs.paper.examples` (Figs
8, 11, the circle), :mod:`gnurbs.paper.torus` (Fig. 9) and
:mod:`gnurbs.paper.bottle` (Fig. 10), listed by :mod:`gnurbs.paper.catalog`
and run by ``gnurbs sculpt``; :mod:`gnurbs.paper.figures` draws them.
"""

from __future__ import annotations

from .operations import (
    change_area,
    curvature_constraint,
    fit_samples,
    minimize_curvature_variation,
    minimize_point_curvature,
    move_point,
)
from .result import SculptResult, Step

__all__ = [
    "SculptResult",
    "Step",
    "minimize_point_curvature",
    "minimize_curvature_variation",
    "move_point",
    "change_area",
    "fit_samples",
    "curvature_constraint",
]
