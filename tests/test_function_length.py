"""Issue 15 point 4: no function of ``src/gnurbs`` over 80 lines without a reason in its docstring.

Lines are counted from the first statement after the docstring to the function's last line
(comments and blank lines inside included: they are what a reader scrolls through). A longer
function states why in its docstring, in a paragraph that starts with ``Length:``.
"""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "gnurbs"
MAX_LINES = 80


def _code_lines(node: ast.FunctionDef | ast.AsyncFunctionDef) -> int:
    first = node.body[0]
    has_doc = ast.get_docstring(node) is not None
    start = (first.end_lineno or first.lineno) + 1 if has_doc else first.lineno
    return (node.end_lineno or start) - start + 1


def long_functions(root: Path = SRC) -> list[str]:
    """``path:line name (n lines)`` of every function over :data:`MAX_LINES` without a reason."""
    out = []
    for path in sorted(root.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                n = _code_lines(node)
                doc = ast.get_docstring(node) or ""
                if n > MAX_LINES and "Length:" not in doc:
                    rel = path.relative_to(root.parent)
                    out.append(f"{rel}:{node.lineno} {node.name} ({n} lines)")
    return out


def test_no_function_over_80_lines_without_a_reason() -> None:
    assert long_functions() == []


def test_the_count_sees_a_long_function_and_its_reason(tmp_path: Path) -> None:
    body = "\n".join(f"    x{i} = {i}" for i in range(MAX_LINES + 1))
    (tmp_path / "m.py").write_text(
        f'def short():\n    """Doc."""\n    return 1\n\n\ndef long():\n    """Doc."""\n{body}\n\n\n'
        f'def explained():\n    """Doc.\n\n    Length: one table.\n    """\n{body}\n',
        encoding="utf-8",
    )
    assert long_functions(tmp_path) == [f"{tmp_path.name}/m.py:6 long ({MAX_LINES + 1} lines)"]
