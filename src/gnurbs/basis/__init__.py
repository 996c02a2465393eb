"""B-spline basis functions, their derivatives and design matrices.

The public entry of :mod:`gnurbs.core.basis` (where the code and its
documentation live): ``import gnurbs.basis`` and ``from gnurbs.basis import
basis_functions`` give the same functions. See ``docs/architecture.md``.
"""

from __future__ import annotations

from ..core.basis import *  # noqa: F403  (the public names, listed by core.basis.__all__)
from ..core.basis import __all__ as __all__
