"""Document symbols: the outline of one file (predicates, groups, constants, events,
actions, and tasks with their choice points)."""

from __future__ import annotations

from lsprotocol import types as lsp

from gkdsl.editor.convert import to_range
from gkdsl.editor.workspace import Analysis
from gkdsl.language import ast
from gkdsl.language.symbols import Symbol

_KINDS = {
    "predicate": lsp.SymbolKind.Boolean, "exclusive group": lsp.SymbolKind.Enum,
    "constant": lsp.SymbolKind.Constant, "event": lsp.SymbolKind.Event,
    "action": lsp.SymbolKind.Function, "task": lsp.SymbolKind.Module,
    "choice point": lsp.SymbolKind.Operator,
}


def _symbol(s: Symbol, children: list[lsp.DocumentSymbol] | None = None) -> lsp.DocumentSymbol:
    whole = s.decl.span if isinstance(s.decl, ast.Task | ast.Choose) else s.span
    return lsp.DocumentSymbol(name=s.name, detail=s.kind, kind=_KINDS[s.kind],
                              range=to_range(whole), selection_range=to_range(s.span),
                              children=children)


def outline(analysis: Analysis, file: str) -> list[lsp.DocumentSymbol]:
    symbols = analysis.symbols.in_file(file)
    out = []
    for s in symbols:
        if s.kind == "choice point":
            continue
        if s.kind == "task":
            points = [_symbol(c) for c in symbols if c.kind == "choice point" and c.task == s.name]
            out.append(_symbol(s, points))
        else:
            out.append(_symbol(s))
    return out
