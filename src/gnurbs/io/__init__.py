"""Reading and writing geometry.

JSON (:mod:`gnurbs.io.json`, schema in ``docs/schema.md``) is the canonical,
lossless format. Later formats (STEP, IGES, meshes) will live next to it, each
importing its optional dependency inside the functions that need it.

Examples
--------
>>> import gnurbs
>>> c = gnurbs.Curve(1, [0, 0, 1, 1], [[0.0, 0.0], [1.0, 1.0]], [1.0, 3.0])
>>> c2 = gnurbs.io.loads(gnurbs.io.dumps(c))
>>> c2.weights.tolist()
[1.0, 3.0]
"""

from __future__ import annotations

from . import json as json
from .json import SCHEMA_VERSION, dumps, from_document, load, loads, save, to_document

__all__ = [
    "SCHEMA_VERSION",
    "dumps",
    "loads",
    "save",
    "load",
    "to_document",
    "from_document",
    "json",
]
