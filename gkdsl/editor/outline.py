"""Document symbols: the outline of one file (predicates, groups, constants, events,
actions, and tasks with their choice points)."""

from __future__ import annotations

from lsprotocol import types as lsp

from gkdsl.editor.convert import to_range
from gkdsl.editor.workspace import Analysis
from gkdsl.language import ast
from gkdsl.language.symbols import LOCAL, Symbol

_KINDS = {
    "predicate": lsp.SymbolKind.Boolean, "exclusive group": lsp.SymbolKind.Enum,
    "constant": lsp.SymbolKind.Constant, "event": lsp.SymbolKind.Event,
    "action": lsp.SymbolKind.Function, "task": lsp.SymbolKind.Module,
    "choice point": lsp.SymbolKind.Operator, "alternative": lsp.SymbolKind.EnumMember,
}


def _symbol(s: Symbol, children: list[lsp.DocumentSymbol] | None = None) -> lsp.DocumentSymbol:
    whole = s.decl.span if isinstance(s.decl, ast.Task | ast.Choose | ast.Option) else s.span
    return lsp.DocumentSymbol(name=s.name, detail=s.kind, kind=_KINDS[s.kind],
                              range=to_range(whole), selection_range=to_range(s.span),
                              children=children)


def outline(analysis: Analysis, file: str) -> list[lsp.DocumentSymbol]:
    symbols = analysis.symbols.in_file(file)
    out = []
    for s in symbols:
        if s.kind == "task":
            out.append(_symbol(s, [_choice(c, symbols) for c in symbols
                                   if c.kind == "choice point" and c.within == s.name]))
        elif s.kind not in LOCAL:
            out.append(_symbol(s))
    return out


def _choice(point: Symbol, symbols: tuple[Symbol, ...]) -> lsp.DocumentSymbol:
    assert isinstance(point.decl, ast.Choose)
    options = [s for s in symbols if s.kind == "alternative" and s.decl in point.decl.options]
    return _symbol(point, [_symbol(o) for o in options])
