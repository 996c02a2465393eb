"""The run functions of the ``gnurbs sculpt`` examples: signatures and docstrings (issue 15).

Most run functions are made by :func:`gnurbs.paper.catalog.example` and
:func:`~gnurbs.paper.catalog.surface_example` (module-level assignments, which
tests/test_docstrings.py's AST scan does not see), so their numpydoc sections
are checked here on the objects themselves, against their signatures.
"""

from __future__ import annotations

import inspect
import re

import pytest

from gnurbs.paper import catalog


def _section_names(doc: str, section: str) -> list[str]:
    """Parameter names of a numpydoc section (``a : type`` or ``a, b : type`` lines)."""
    m = re.search(rf"^{section}\n-+\n(.*?)(?:\n\n[A-Z]\w+\n-+\n|\Z)", doc, re.S | re.M)
    assert m, f"no {section} section in:\n{doc}"
    names = []
    for line in m.group(1).splitlines():
        if line and not line[0].isspace():
            names += [n.strip() for n in line.split(" : ")[0].split(",")]
    return names


@pytest.mark.parametrize("name", list(catalog.examples()))
def test_run_function_documents_its_signature(name):
    fn = catalog.get(name)
    sig = inspect.signature(fn)
    assert all(p.kind is p.KEYWORD_ONLY for p in sig.parameters.values())
    assert sig.parameters["method"].default == "cg"
    assert sig.parameters["callback"].default is None
    assert isinstance(sig.parameters["max_iterations"].default, int)
    assert fn.__name__ == "run_" + name.replace("-", "_")
    doc = inspect.getdoc(fn) or ""
    assert doc.splitlines()[0].startswith("Fig.") or name == "circle"
    assert _section_names(doc, "Parameters") == list(sig.parameters)
    assert re.search(r"^Returns\n-+\nSculptResult$", doc, re.M)


def test_catalog_order_and_modules():
    table = catalog.examples()
    assert list(table)[:3] == ["curvature-point", "mean-curvature-point", "curvature-variation"]
    assert list(table)[-5:] == [
        "torus-knots",
        "torus-half",
        "torus-half-motion",
        "bottle-two-step",
        "bottle-one-step",
    ]
    assert {f.__module__ for f in table.values()} == {
        "gnurbs.paper.examples",
        "gnurbs.paper.torus",
        "gnurbs.paper.bottle",
    }


def test_surface_example_passes_its_options_to_the_body():
    seen = []
    run = catalog.surface_example(
        "probe",
        lambda o: seen.append(o) or "result",
        max_iterations=7,
        doc="""
        Summary line.

        More text.
        """,
        module="somewhere",
    )
    assert run.__name__ == "run_probe" and run.__module__ == "somewhere"
    assert inspect.signature(run).parameters["max_iterations"].default == 7
    assert run(method="lbfgs", geometry="g") == "result"
    assert run(max_iterations=3) == "result"
    assert seen == [
        catalog.RunOptions("probe", "lbfgs", 7, None, "g"),
        catalog.RunOptions("probe", "cg", 3, None, None),
    ]
    doc = inspect.getdoc(run) or ""
    assert doc.startswith("Summary line.\n\nMore text.\n\nParameters\n")
    assert _section_names(doc, "Parameters") == ["method", "max_iterations", "callback", "geometry"]


def test_example_has_no_geometry():
    run = catalog.example("probe", lambda o: o, max_iterations=2, doc="S.", module="m")
    assert list(inspect.signature(run).parameters) == ["method", "max_iterations", "callback"]
    assert run() == catalog.RunOptions("probe", "cg", 2, None)
    with pytest.raises(TypeError):
        run(geometry=None)
