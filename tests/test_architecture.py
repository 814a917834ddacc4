"""The tree shows the architecture: stages import only downward, no import circles,
no module over 600 lines (docs/architecture.md). Imports inside functions count too:
a late import is still a dependency."""

from __future__ import annotations

import ast
from pathlib import Path

import networkx as nx
import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "gkdsl"

# Each stage and the stages it may import (besides itself). Siblings on one floor
# (net and language; compile and analysis) stay independent of each other.
MAY_IMPORT: dict[str, set[str]] = {
    "source": set(),
    "net": {"source"},
    "language": {"source"},
    "compile": {"source", "net", "language"},
    "analysis": {"source", "net", "language"},
    # the language server: a front end like the CLI, which only starts it (`gkdsl lsp`)
    "editor": {"source", "net", "language", "compile", "analysis"},
    "cli": {"source", "net", "language", "compile", "analysis", "editor"},
}
TOP_LEVEL = {"__init__", "__main__"}

# Inside the split packages, top first: each module may import only the ones after it.
ORDER = {
    "gkdsl.analysis.statespace": (
        "explorer", "unbounded", "paths", "timing", "kernel", "index", "bounds", "packing",
    ),
    "gkdsl.net.pnml": ("read", "iso", "pipe", "draft", "values", "xmltree"),
    "gkdsl.compile.layout": ("engine", "blocks", "route", "place", "order", "rank", "owner",
                             "geometry"),
}  # fmt: skip


def _modules() -> dict[str, Path]:
    modules = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        modules[name] = path
    return modules


def _imports(path: Path, name: str, known: set[str]) -> set[str]:
    """The gkdsl modules that ``path`` imports, anywhere in it."""
    found: set[str] = set()
    is_package = path.name == "__init__.py"
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.startswith("gkdsl")}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = name.split(".") if is_package else name.split(".")[:-1]
                anchor = anchor[: len(anchor) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            if not base.startswith("gkdsl"):
                continue
            for alias in node.names:  # `from gkdsl.cli import check` names a module
                sub = f"{base}.{alias.name}"
                found.add(sub if sub in known else base)
    return found - {name}


def _stage(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] not in TOP_LEVEL else None


def _graph() -> nx.DiGraph:
    modules = _modules()
    graph = nx.DiGraph()
    for name, path in modules.items():
        graph.add_node(name)
        for target in _imports(path, name, set(modules)):
            graph.add_edge(name, target)
    return graph


def test_every_module_belongs_to_a_known_stage() -> None:
    stages = {_stage(m) for m in _modules()} - {None}
    assert stages <= set(MAY_IMPORT), f"stages without import rules: {stages - set(MAY_IMPORT)}"
    assert len(stages) >= 3


def _upward(graph: nx.DiGraph) -> list[str]:
    wrong = []
    for source, target in graph.edges:
        a, b = _stage(source), _stage(target)
        if a is None or b is None or a == b:
            continue
        if b not in MAY_IMPORT[a]:
            wrong.append(f"{source} -> {target}")
    return sorted(wrong)


def test_stages_import_only_downward() -> None:
    wrong = _upward(_graph())
    assert not wrong, "imports that run up or sideways:\n" + "\n".join(wrong)


def test_no_import_circles() -> None:
    graph = _graph()
    # a package imports nothing from its own modules except through explicit names
    cycles = [c for c in nx.simple_cycles(graph) if len(c) > 1]
    assert not cycles, f"import circles: {cycles[:5]}"


@pytest.mark.parametrize("path", sorted(PACKAGE.rglob("*.py")),
                         ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_module_over_600_lines(path: Path) -> None:
    lines = len(path.read_text(encoding="utf-8").splitlines())
    assert lines <= 600, f"{path.relative_to(PACKAGE.parent)} has {lines} lines"


@pytest.mark.parametrize("package", sorted(ORDER))
def test_split_packages_import_in_their_declared_order(package: str) -> None:
    order = ORDER[package]
    modules = _modules()
    inside = {m.rpartition(".")[2] for m in modules if m.rpartition(".")[0] == package}
    assert inside == set(order), "declare every module of the package in ORDER"
    for rank, name in enumerate(order):
        module = f"{package}.{name}"
        siblings = {m.rpartition(".")[2] for m in _imports(modules[module], module, set(modules))
                    if m.rpartition(".")[0] == package}
        upward = siblings - set(order[rank + 1:])
        assert not upward, f"{module} imports {sorted(upward)} from above it"


def test_package_faces_are_one_line() -> None:
    """An __init__.py says what its stage does and re-exports nothing."""
    for path in PACKAGE.rglob("__init__.py"):
        if path.parent == PACKAGE:
            continue
        body = ast.parse(path.read_text(encoding="utf-8")).body
        assert len(body) == 1 and isinstance(body[0], ast.Expr), path
        assert path.read_text(encoding="utf-8").count("\n") == 1, path


def test_the_checker_sees_upward_and_sideways_imports() -> None:
    graph = nx.DiGraph([("gkdsl.analysis.graph", "gkdsl.cli.common"),
                        ("gkdsl.net.model", "gkdsl.language.ir"),
                        ("gkdsl.cli.main", "gkdsl.compile.emit"),
                        ("gkdsl.__main__", "gkdsl.cli.main")])
    assert _upward(graph) == ["gkdsl.analysis.graph -> gkdsl.cli.common",
                              "gkdsl.net.model -> gkdsl.language.ir"]


def test_late_and_relative_imports_are_seen(tmp_path: Path) -> None:
    module = tmp_path / "x.py"
    module.write_text("def f():\n    from gkdsl.cli import main\n    from . import ir\n")
    known = {"gkdsl.cli.main", "gkdsl.language.ir"}
    assert _imports(module, "gkdsl.language.x", known) == {
        "gkdsl.cli.main", "gkdsl.language.ir"}
