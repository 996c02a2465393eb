"""GNURBS Lab: the browser front end of gnurbs (``gnurbs lab``).

A local web server (Starlette + uvicorn, imported only when the lab starts)
holds one *document* (a :class:`~gnurbs.Curve` now, a :class:`~gnurbs.Surface`
later) with its undo/redo history and an atomic autosave; the page (TypeScript,
three.js, built into ``static/``) draws what the server computes and sends
edit intents. Every piece of geometry is computed by gnurbs on the server.

Modules
-------
examples    the built-in examples (Fig. 1 arch, Fig. 4 GNURBS, eq. 35 arc, Fig. 5 lift)
document    the document model: geometry, history, autosave, save
protocol    message validation (the argument specs of every operation)
operations  the operation registry (name -> validated edit of the geometry)
scene       what the page draws: samples, equivalent NURBS, basis, overlays
jobs        background jobs (cancellable), the slot live sculpting uses
server      the ASGI application and its security guard
cli         ``gnurbs lab [FILE] [--host] [--port] [--open]``

The HTTP contract is documented in ``docs/lab.md``.
"""

from __future__ import annotations

__all__: list[str] = []
