"""Every public function and method of gnurbs is documented and typed (issue 15 point 3).

An AST scan of every module under ``src/gnurbs`` (no import, so no optional
dependency is needed). A function or method is public when neither its name,
its class's name nor any part of its module's path starts with an underscore
(``__init__`` and ``__main__`` modules count as public; dunder methods are
exempt: numpydoc documents a class's constructor in the class docstring).
Each public one needs

- a docstring;
- a numpydoc ``Parameters`` section when it takes arguments other than
  ``self``/``cls`` (properties exempt);
- a ``Returns`` (or ``Yields``) section when it returns a value (properties
  exempt: their docstring is the value's description);
- a return annotation that is not ``Any``.

``KNOWN_GAPS`` lists the functions that did not meet the rule when the scan was
written: it may only shrink. A new public function that misses a section fails
the test; the entries fixed since are reported by ``test_known_gaps_are_current``'s
message only when the list has to be rewritten (the count may not grow).
The lab application (``src/gnurbs/lab``) is scanned like every other package.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "gnurbs"


def _section(name: str) -> re.Pattern[str]:
    return re.compile(rf"^\s*{name}\s*\n\s*-{{3,}}\s*$", re.M)


PARAMETERS, RETURNS, YIELDS = _section("Parameters"), _section("Returns"), _section("Yields")


def _public_module(rel: Path) -> bool:
    parts = rel.with_suffix("").parts
    return all(not p.startswith("_") or p in ("__init__", "__main__") for p in parts)


def _returns_value(fn: ast.FunctionDef | ast.AsyncFunctionDef) -> bool:
    """A ``return <value>`` (not ``None``) or a ``yield`` in ``fn``, not in nested functions."""
    todo: list[ast.AST] = list(fn.body)
    while todo:
        node = todo.pop()
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.Lambda | ast.ClassDef):
            continue
        if isinstance(node, ast.Yield | ast.YieldFrom):
            return True
        if isinstance(node, ast.Return) and node.value is not None:
            if not (isinstance(node.value, ast.Constant) and node.value.value is None):
                return True
        todo.extend(ast.iter_child_nodes(node))
    return False


def _functions(tree: ast.Module):
    for node in tree.body:
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            yield node.name, node, False
        elif isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            for sub in node.body:
                if isinstance(sub, ast.FunctionDef | ast.AsyncFunctionDef):
                    yield f"{node.name}.{sub.name}", sub, True


def _gaps_of(fn: ast.FunctionDef | ast.AsyncFunctionDef, method: bool) -> list[str]:
    decorators = [ast.unparse(d) for d in fn.decorator_list]
    is_property = any(
        d in ("property", "cached_property", "functools.cached_property") or d.endswith(".setter")
        for d in decorators
    )
    doc = ast.get_docstring(fn) or ""
    args = [a.arg for a in fn.args.posonlyargs + fn.args.args + fn.args.kwonlyargs]
    if method and "staticmethod" not in decorators and args and args[0] in ("self", "cls"):
        args = args[1:]
    if fn.args.vararg or fn.args.kwarg:
        args.append("*")
    gaps = []
    if not doc:
        gaps.append("docstring")
    if not is_property:
        if args and not PARAMETERS.search(doc):
            gaps.append("Parameters")
        if _returns_value(fn) and not (RETURNS.search(doc) or YIELDS.search(doc)):
            gaps.append("Returns")
    if fn.returns is None:
        gaps.append("annotation")
    elif ast.unparse(fn.returns).strip("'\"") in ("Any", "typing.Any"):
        gaps.append("Any")
    return gaps


def scan() -> dict[str, tuple[str, ...]]:
    """``{"path::qualname": gaps}`` of every public function or method missing something."""
    out: dict[str, tuple[str, ...]] = {}
    for path in sorted(SRC.rglob("*.py")):
        rel = path.relative_to(SRC)
        if not _public_module(rel):
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        for qualname, fn, method in _functions(tree):
            if qualname.split(".")[-1].startswith("_"):
                continue
            if any(ast.unparse(d).endswith("overload") for d in fn.decorator_list):
                continue
            gaps = _gaps_of(fn, method)
            if gaps:
                out[f"{rel.as_posix()}::{qualname}"] = tuple(gaps)
    return out


# The public functions that missed part of the rule when the scan was written (it may only
# shrink; see the module docstring). Regenerate with:
#   python -c "import tests.test_docstrings as t; t.print_known()"
KNOWN_GAPS: dict[str, tuple[str, ...]] = {}


def print_known() -> None:  # pragma: no cover (maintenance helper)
    for key, gaps in sorted(scan().items()):
        print(f"    {key!r}: {gaps!r},")


def test_no_new_undocumented_public_function():
    new = {k: v for k, v in scan().items() if not set(v) <= set(KNOWN_GAPS.get(k, ()))}
    assert not new, "public functions missing docstring sections or annotations:\n" + "\n".join(
        f"  {k}: {', '.join(v)}" for k, v in sorted(new.items())
    )


def test_known_gaps_only_shrink():
    assert len(scan()) <= len(KNOWN_GAPS)


def test_the_scan_sees_a_gap_and_a_documented_function():
    """The scanner itself: a hand-made module with one gap of each kind and one clean function."""
    tree = ast.parse(
        '''
def clean(x: int) -> int:
    """Double.

    Parameters
    ----------
    x : int

    Returns
    -------
    int
    """
    return 2 * x

def bare(x):
    return x

def any_typed(x: int) -> Any:
    """Doc.

    Parameters
    ----------
    x : int
    """
    return x
'''
    )
    found = {name: _gaps_of(fn, method) for name, fn, method in _functions(tree)}
    assert found["clean"] == []
    assert found["bare"] == ["docstring", "Parameters", "Returns", "annotation"]
    assert found["any_typed"] == ["Returns", "Any"]
    assert _public_module(Path("core/curve.py")) and not _public_module(Path("core/_x.py"))
    assert _public_module(Path("lab/server.py")) and _public_module(Path("lab/__init__.py"))
