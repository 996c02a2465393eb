"""The built-in sculpting examples by name (what ``gnurbs sculpt NAME`` runs).

Every example is a function ``run_<name>(*, method, max_iterations, callback)``
returning a :class:`~gnurbs.sculpt.result.SculptResult`, defined in
:mod:`gnurbs.paper.examples` (Figs 8 and 11 and reverse engineering),
:mod:`gnurbs.paper.torus` (Fig. 9) and :mod:`gnurbs.paper.bottle`
(Fig. 10). Its command-line name drops ``run_`` and writes ``-`` for ``_``.

The run functions that take only those options (``geometry`` as well for a
surface example) are made by :func:`example` and :func:`surface_example` from
their body, a function of :class:`RunOptions`: one signature and one
``Parameters`` section for all of them.
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

from .._errors import ParameterError
from ..core.surface import Surface
from ..sculpt.result import SculptResult

__all__ = [
    "MODULES",
    "examples",
    "get",
    "Callback",
    "RunOptions",
    "Run",
    "SurfaceRun",
    "example",
    "surface_example",
]

MODULES = ("examples", "torus", "bottle")

Callback = Callable[[Any], None] | None


@dataclass(frozen=True)
class RunOptions:
    """The options of one call of a run function, as its body sees them.

    Attributes
    ----------
    name : str
        The example's name with ``_`` (``run_<name>``).
    method : {"cg", "lbfgs"}
        Optimizer of :func:`gnurbs.minimize`.
    max_iterations : int
        Iterations of each optimization step.
    callback : callable or None
        Called with each :class:`gnurbs.optimize.Progress`.
    geometry : Surface or None
        The user's start surface (surface examples only), else None.
    """

    name: str
    method: str
    max_iterations: int
    callback: Callback
    geometry: Surface | None = None


class Run(Protocol):
    """A run function made by :func:`example`."""

    def __call__(
        self, *, method: str = ..., max_iterations: int = ..., callback: Callback = ...
    ) -> SculptResult: ...


class SurfaceRun(Protocol):
    """A run function made by :func:`surface_example`."""

    def __call__(
        self,
        *,
        method: str = ...,
        max_iterations: int = ...,
        callback: Callback = ...,
        geometry: Surface | None = ...,
    ) -> SculptResult: ...


_PARAMETERS = """Parameters
----------
method : {"cg", "lbfgs"}
    Optimizer of :func:`gnurbs.minimize`.
max_iterations : int
    Iterations of each optimization step.
callback : callable, optional
    Called with each :class:`gnurbs.optimize.Progress`."""

_GEOMETRY = """
geometry : Surface, optional
    Start from this surface instead of the example's own."""

_RETURNS = """Returns
-------
SculptResult
    The steps, the final geometry, the metrics and the verdict."""


def _named(run: Any, name: str, doc: str, module: str, *, geometry: bool) -> None:
    """Name ``run`` ``run_<name>`` of ``module``; its docstring ``doc`` plus the shared sections."""
    run.__name__ = run.__qualname__ = f"run_{name}"
    run.__module__ = module
    params = _PARAMETERS + (_GEOMETRY if geometry else "")
    run.__doc__ = f"{inspect.cleandoc(doc)}\n\n{params}\n\n{_RETURNS}\n"


def example(
    name: str,
    body: Callable[[RunOptions], SculptResult],
    *,
    max_iterations: int,
    doc: str,
    module: str,
) -> Run:
    """The run function ``run_<name>(*, method="cg", max_iterations, callback=None)``.

    Parameters
    ----------
    name : str
        The example's name with ``_``.
    body : callable
        ``body(options: RunOptions) -> SculptResult``: the example itself.
    max_iterations : int
        The default of ``max_iterations``.
    doc : str
        The docstring's summary and description (cleaned by
        :func:`inspect.cleandoc`); the ``Parameters`` and ``Returns`` sections
        are appended.
    module : str
        The defining module's ``__name__``.

    Returns
    -------
    Run
        The run function.
    """
    default = max_iterations

    def run(
        *, method: str = "cg", max_iterations: int = default, callback: Callback = None
    ) -> SculptResult:
        return body(RunOptions(name, method, max_iterations, callback))

    _named(run, name, doc, module, geometry=False)
    return run


def surface_example(
    name: str,
    body: Callable[[RunOptions], SculptResult],
    *,
    max_iterations: int,
    doc: str,
    module: str,
) -> SurfaceRun:
    """As :func:`example`, with ``geometry=None``: a user's surface to start from.

    Parameters
    ----------
    name, body, max_iterations, doc, module
        As in :func:`example`; ``body`` gets the ``geometry`` in its options.

    Returns
    -------
    SurfaceRun
        The run function ``run_<name>(*, method, max_iterations, callback, geometry)``.
    """
    default = max_iterations

    def run(
        *,
        method: str = "cg",
        max_iterations: int = default,
        callback: Callback = None,
        geometry: Surface | None = None,
    ) -> SculptResult:
        return body(RunOptions(name, method, max_iterations, callback, geometry))

    _named(run, name, doc, module, geometry=True)
    return run


def examples() -> dict[str, Callable[..., Any]]:
    """``{name: run function}`` of every built-in example, in module and ``__all__`` order.

    Returns
    -------
    dict
        Example name to its ``run_*`` function.
    """
    out: dict[str, Callable[..., Any]] = {}
    for mod_name in MODULES:
        mod = importlib.import_module(f"{__package__}.{mod_name}")
        for n in mod.__all__:
            if n.startswith("run_"):
                out[n[4:].replace("_", "-")] = getattr(mod, n)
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
