"""Go to definition, find references and rename, across every file of the spec."""

from __future__ import annotations

import re
from pathlib import Path

from lsprotocol import types as lsp

from gkdsl.editor.convert import path_to_uri, to_location, to_range
from gkdsl.editor.workspace import Analysis
from gkdsl.language import ast
from gkdsl.language.symbols import LOCAL, Reference, Symbol
from gkdsl.source.span import Span

RENAMABLE = frozenset({"predicate", "action", "task", "event", "constant"})
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
KEYWORDS = frozenset({
    "import", "model", "const", "predicate", "exclusive", "event", "action", "task",
    "initial", "root", "terminal", "check", "reward", "when", "then", "rate", "running",
    "effects", "do", "until", "or", "choose", "weight", "branch", "repeat", "not", "true",
    "false", "bounded", "safe", "live", "quasi_live", "deadlock_free", "reversible",
    "always", "never", "reachable",
})


class RenameRefused(ValueError):
    """The rename cannot be done; the message says why (the editor shows it)."""


def _target(analysis: Analysis, file: str, line: int, column: int) -> Symbol | None:
    found = analysis.symbols.at(file, line, column)
    if isinstance(found, Reference):
        return analysis.symbols.lookup(found.name)
    return found


def definition(analysis: Analysis, file: str, line: int, column: int) -> lsp.Location | None:
    symbol = _target(analysis, file, line, column)
    if symbol is not None:
        return to_location(symbol.span)
    target = imported_file(analysis, file, line, column)
    if target is None:
        return None
    return lsp.Location(path_to_uri(target), to_range(Span.point(str(target), 1, 1, 0)))


def imported_file(analysis: Analysis, file: str, line: int, column: int) -> Path | None:
    """The file an `import` under the cursor names."""
    for module in analysis.modules:
        if module.file != file:
            continue
        for item in module.items:
            if isinstance(item, ast.Import) and _on(item.span, line, column):
                return Path(file).parent / item.path
    return None


def _on(span: Span, line: int, column: int) -> bool:
    return (span.line, span.column) <= (line, column) <= (span.end_line, span.end_column)


def _spans(analysis: Analysis, symbol: Symbol, declaration: bool) -> list[Span]:
    spans = [symbol.span] if declaration else []
    if symbol.kind not in LOCAL:  # a choice point's or alternative's name is used nowhere else
        spans += [r.span for r in analysis.symbols.references_to(symbol.name)]
    return spans


def references(analysis: Analysis, file: str, line: int, column: int,
               declaration: bool) -> list[lsp.Location]:
    symbol = _target(analysis, file, line, column)
    if symbol is None:
        return []
    return [to_location(s) for s in _spans(analysis, symbol, declaration)]


def prepare_rename(analysis: Analysis, file: str, line: int, column: int) -> lsp.Range | None:
    symbol = _target(analysis, file, line, column)
    if symbol is None or symbol.kind not in RENAMABLE:
        return None
    found = analysis.symbols.at(file, line, column)
    assert found is not None
    return to_range(found.span)


def rename(analysis: Analysis, file: str, line: int, column: int,
           new_name: str) -> lsp.WorkspaceEdit:
    symbol = _target(analysis, file, line, column)
    if symbol is None:
        raise RenameRefused("no declared name here")
    if symbol.kind not in RENAMABLE:
        raise RenameRefused(f"a {symbol.kind} cannot be renamed")
    if not _NAME.match(new_name) or new_name in KEYWORDS:
        raise RenameRefused(f"'{new_name}' is not a name")
    clash = analysis.symbols.lookup(new_name)
    if clash is not None and new_name != symbol.name:
        raise RenameRefused(f"'{new_name}' is already declared ({clash.kind}, "
                            f"{clash.span})")
    edits: dict[str, list[lsp.TextEdit]] = {}
    for span in _spans(analysis, symbol, declaration=True):
        edits.setdefault(path_to_uri(span.file), []).append(
            lsp.TextEdit(to_range(span), new_name))
    return lsp.WorkspaceEdit(changes=edits)
