"""Knot vectors: validation, span search, multiplicities and constructors.

The public entry of :mod:`gnurbs.core.knots` (where the code and its
documentation live): ``import gnurbs.knots`` and ``from gnurbs.knots import
find_span`` give the same functions. See ``docs/architecture.md``.
"""

from __future__ import annotations

from ..core.knots import *  # noqa: F403  (the public names, listed by core.knots.__all__)
from ..core.knots import __all__ as __all__
