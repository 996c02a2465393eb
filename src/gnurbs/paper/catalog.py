"""The built-in sculpting examples by name (what ``gnurbs sculpt NAME`` runs).

Every example is a function ``run_<name>(*, method, max_iterations, callback)``
returning a :class:`~gnurbs.sculpt.result.SculptResult`, defined in
:mod:`gnurbs.paper.examples` (Figs 8 and 11 and reverse engineering),
:mod:`gnurbs.paper.torus` (Fig. 9) and :mod:`gnurbs.paper.bottle`
(Fig. 10). Its command-line name drops ``run_`` and writes ``-`` for ``_``.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable
from typing import Any

from .._errors import ParameterError

__all__ = ["MODULES", "examples", "get"]

MODULES = ("examples", "torus", "bottle")


def examples() -> dict[str, Callable[..., Any]]:
    """``{name: run function}`` of every built-in example, in module and source order.

    Returns
    -------
    dict
        Example name to its ``run_*`` function.
    """
    out: dict[str, Callable[..., Any]] = {}
    for mod_name in MODULES:
        mod = importlib.import_module(f"{__package__}.{mod_name}")
        fns = [
            (inspect.getsourcelines(f)[1], n, f)
            for n, f in vars(mod).items()
            if n.startswith("run_") and inspect.isfunction(f) and f.__module__ == mod.__name__
        ]
        for _, n, f in sorted(fns):
            out[n[4:].replace("_", "-")] = f
    return out


def get(name: str) -> Callable[..., Any]:
    """The run function of example ``name``; :class:`ParameterError` naming the choices.

    Parameters
    ----------
    name : str
        An example name (:func:`examples`).

    Returns
    -------
    callable
        Its ``run_*`` function.
    """
    table = examples()
    if name not in table:
        raise ParameterError(f"unknown sculpting example {name!r}: choose from {sorted(table)}")
    return table[name]
