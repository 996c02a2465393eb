"""Sculpting operations of Xie & Qin (2001, Sec. 7) on top of :func:`gnurbs.optimize`.

Each operation is a function of a geometry (or of a built-in example) that
sets up an energy, a free set and constraints, runs the optimizer and returns
a :class:`~gnurbs.sculpt.result.SculptResult` with the start, the result, the
optimizer reports and the measured quantities.
"""

from __future__ import annotations

from .result import SculptResult, Step

__all__ = ["SculptResult", "Step"]
