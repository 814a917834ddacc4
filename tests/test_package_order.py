"""Inside the split packages, a module imports only modules below it in the declared order."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# Top first: each module may import only the ones after it.
ORDER = {
    "gkdsl.analysis.statespace": (
        "explorer", "unbounded", "paths", "timing", "kernel", "index", "bounds", "packing",
    ),
    "gkdsl.net.pnml": ("read", "iso", "pipe", "draft", "values", "xmltree"),
}  # fmt: skip


def _imports(path: Path, package: str) -> set[str]:
    """Sibling modules of ``package`` that the module at ``path`` imports."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        names: list[str] = []
        if isinstance(node, ast.ImportFrom) and node.module:
            names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        found.update(n.split(".")[-1] for n in names if n.rpartition(".")[0] == package)
    return found


@pytest.mark.parametrize("package", sorted(ORDER))
def test_modules_import_only_downward(package: str) -> None:
    order = ORDER[package]
    folder = ROOT.joinpath(*package.split("."))
    on_disk = {p.stem for p in folder.glob("*.py")} - {"__init__"}
    assert on_disk == set(order), "declare every module of the package in ORDER"
    assert (folder / "__init__.py").read_text().count("\n") == 1  # a one-line docstring only
    for rank, module in enumerate(order):
        upward = _imports(folder / f"{module}.py", package) - set(order[rank + 1 :])
        assert not upward, f"{package}.{module} imports {sorted(upward)} from above it"
