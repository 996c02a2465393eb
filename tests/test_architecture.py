"""The package's layering (docs/architecture.md), checked on the source's imports.

Every ``import`` and ``from ... import`` of ``src/gnurbs`` is parsed with
:mod:`ast` (function-level and ``TYPE_CHECKING`` imports included) and
resolved to the gnurbs module it names. Three rules:

1. no import cycle between modules;
2. every import points to the same or a lower layer of :data:`LAYERS`;
3. no ``from .x import _private`` across modules (a name shared by several
   modules is public in its module, whose own name may be private).

A new module belongs to the layer of its longest listed prefix; a new
top-level module or package must be added to :data:`LAYERS` (and to
docs/architecture.md), else :func:`test_every_module_has_a_layer` fails.
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"

# Lowest first. Within a layer any import is allowed (rule 1 still applies).
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("base", ("gnurbs._errors", "gnurbs._config", "gnurbs._version", "gnurbs._guards")),
    (
        "core arrays",
        (
            "gnurbs.core",
            "gnurbs.core.knots",
            "gnurbs.core.basis",
            "gnurbs.core.homogeneous",
            "gnurbs.core.validation",
            "gnurbs.core.evaluation",
            "gnurbs.core.kernels",
        ),
    ),
    ("algorithms", ("gnurbs.algorithms",)),
    (
        "core geometry",
        (
            "gnurbs.core.geometry",
            "gnurbs.core.differential",
            "gnurbs.core.curve",
            "gnurbs.core.surface",
        ),
    ),
    (
        "shapes and products",
        (
            "gnurbs.knots",
            "gnurbs.basis",
            "gnurbs.shapes",
            "gnurbs.periodic",
            "gnurbs.domains",
            "gnurbs.operations",
            "gnurbs.properties",
        ),
    ),
    ("fit and toolkit", ("gnurbs.fit", "gnurbs.toolkit")),
    ("energy", ("gnurbs.energy",)),
    ("optimize", ("gnurbs.optimize",)),
    ("sculpt", ("gnurbs.sculpt",)),
    ("io", ("gnurbs.io", "gnurbs.interop", "gnurbs.plotting")),
    ("applications", ("gnurbs.paper", "gnurbs.cli", "gnurbs.lab")),
    ("public API", ("gnurbs",)),
)


@cache
def modules() -> dict[str, Path]:
    """``{module name: file}`` of every module under src/gnurbs."""
    out = {}
    for path in sorted((SRC / "gnurbs").rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def layer(module: str) -> int | None:
    """Index in :data:`LAYERS` of the longest listed prefix of ``module``."""
    best, best_len = None, -1
    for i, (_, prefixes) in enumerate(LAYERS):
        for prefix in prefixes:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > best_len:
                best, best_len = i, len(prefix)
    return best


@cache
def imports() -> tuple[tuple[str, str, tuple[str, ...], int], ...]:
    """``(importer, imported module, names taken from it, line)`` of every import."""
    mods = modules()
    out = []
    for name, path in mods.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            if isinstance(node, ast.Import):
                out += [
                    (name, a.name, (), node.lineno)
                    for a in node.names
                    if a.name.split(".")[0] == "gnurbs"
                ]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = package.split(".")[: len(package.split(".")) - node.level + 1]
                    target = ".".join(base + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                if target.split(".")[0] != "gnurbs":
                    continue
                for a in node.names:
                    sub = f"{target}.{a.name}"
                    if sub in mods:
                        out.append((name, sub, (), node.lineno))
                    else:
                        out.append((name, target, (a.name,), node.lineno))
    return tuple(out)


def test_the_parser_sees_function_level_imports() -> None:
    """Sanity of the checker: a known function-level import of the CLI is found."""
    found = {(a, b) for a, b, _, _ in imports()}
    assert ("gnurbs.cli.reproduce", "gnurbs.paper.reproduce") in found
    assert len(modules()) > 60


def test_every_module_has_a_layer() -> None:
    missing = sorted(m for m in modules() if layer(m) is None)
    assert not missing, f"add these modules to LAYERS (and docs/architecture.md): {missing}"


def test_imports_point_down() -> None:
    bad = []
    for importer, target, _, line in imports():
        a, b = layer(importer), layer(target)
        if a is not None and b is not None and b > a:
            bad.append(f"{importer}:{line} ({LAYERS[a][0]}) imports {target} ({LAYERS[b][0]})")
    assert not bad, "upward imports:\n" + "\n".join(bad)


def test_no_private_names_across_modules() -> None:
    bad = [
        f"{importer}:{line} takes {', '.join(names)} from {target}"
        for importer, target, names, line in imports()
        if names
        and importer != target
        and any(n.startswith("_") and not n.startswith("__") for n in names)
    ]
    assert not bad, "private names imported across modules:\n" + "\n".join(bad)


def _cycle() -> list[str] | None:
    """One import cycle between distinct modules (a package's ``__init__`` included), or None."""
    graph: dict[str, set[str]] = {m: set() for m in modules()}
    for importer, target, _, _ in imports():
        if target in graph and target != importer:
            # importing gnurbs.a.b runs gnurbs.a first: a package importing its own
            # submodule is the package's job, not a cycle
            graph[importer].add(target)
    for m in graph:  # a submodule's import of its parent package is not an edge back
        graph[m] = {t for t in graph[m] if not m.startswith(t + ".")}
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(m: str) -> list[str] | None:
        state[m] = 1
        stack.append(m)
        for t in sorted(graph[m]):
            if state.get(t) == 1:
                return [*stack[stack.index(t) :], t]
            if t not in state:
                found = visit(t)
                if found:
                    return found
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state:
            found = visit(m)
            if found:
                return found
    return None


def test_no_import_cycles() -> None:
    cycle = _cycle()
    assert cycle is None, "import cycle: " + " -> ".join(cycle or [])


@pytest.mark.parametrize(
    ("importer", "target", "expect_up"),
    [("gnurbs.core.curve", "gnurbs.energy.curves", True), ("gnurbs.sculpt", "gnurbs.fit", False)],
)
def test_layer_order(importer: str, target: str, expect_up: bool) -> None:
    """The rule itself: core importing energy is upward, sculpt importing fit is not."""
    a, b = layer(importer), layer(target)
    assert a is not None and b is not None
    assert (b > a) is expect_up
