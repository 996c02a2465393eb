"""The optimizer's free variables: :class:`gnurbs.energy.freedom.Freedom`, re-exported.

The one model of free variables lives in :mod:`gnurbs.energy.freedom` (the
energies' constraints and reductions use it too); this module keeps the import
path ``gnurbs.optimize.freedom.Freedom`` working.
"""

from __future__ import annotations

from ..energy.freedom import Freedom

__all__ = ["Freedom"]
