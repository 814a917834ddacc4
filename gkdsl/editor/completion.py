"""Completion: the names that can stand where the cursor is, and keywords.

The text before the cursor is read with a small tokenizer rather than the parser:
while a line is being typed the file rarely parses. The names come from the last
analysis whose file parsed.
"""

from __future__ import annotations

import re

from lsprotocol import types as lsp

from gkdsl.editor.workspace import Analysis
from gkdsl.language.symbols import SymbolTable

_TOKEN = re.compile(r'#[^\n]*|//[^\n]*|"[^"\n]*"?|[A-Za-z_][A-Za-z0-9_]*|[^\s\w]|[\w.+-]+')
_PARTIAL = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")

TOP_LEVEL = ("import", "model", "const", "predicate", "exclusive", "event", "action", "task",
             "initial", "root", "terminal", "check", "reward")
IN_BODY = {
    "event": ("when", "then", "rate"), "action": ("running", "effects", "rate"),
    "task": ("do", "choose", "branch", "repeat", "until", "or", "when", "weight", "not"),
}
CHECKS = ("safe", "live", "quasi_live", "deadlock_free", "reversible", "bounded", "always",
          "never", "reachable")
_CONDITION_AFTER = frozenset({"when", "then", "running", "effects", "until", "initial",
                              "terminal", "always", "never", "reachable", "or", "not"})
# what a comma continues: the nearest of these before it
_ANCHORS = _CONDITION_AFTER | {"{", "}", ":", "do", "rate", "weight", *TOP_LEVEL}
_ITEM_KINDS = {
    "predicate": lsp.CompletionItemKind.Variable, "action": lsp.CompletionItemKind.Function,
    "task": lsp.CompletionItemKind.Module, "constant": lsp.CompletionItemKind.Constant,
}


def _tokens(before: str) -> list[str]:
    return [t for t in _TOKEN.findall(before) if not t.startswith(("#", "//"))]


def _context(tokens: list[str]) -> tuple[str, str | None]:
    """(what may stand here, the declaration keyword the cursor is inside)."""
    depth, owner, opener = 0, None, None
    for i, t in enumerate(tokens):
        if t == "{":
            if depth == 0:
                owner = next((x for x in reversed(tokens[:i]) if x in TOP_LEVEL), None)
            opener = tokens[i - 1] if i else None
            depth += 1
        elif t == "}":
            depth = max(depth - 1, 0)
            owner = owner if depth else None
    last = tokens[-1] if tokens else ""
    if last == "do":
        return "run", owner
    if last == "root":
        return "task", owner
    if last == "=" and tokens[-3:-2] != ["const"]:
        return "bool", owner
    if last in {"rate", "weight", "="} or (last == ":" and opener == "rate"):
        return "value", owner
    if last == "check":
        return "check", owner
    if last in _CONDITION_AFTER:
        return "predicate", owner
    if last in {",", "{"}:
        anchor = next((t for t in reversed(tokens[:-1]) if t in _ANCHORS), "") \
            if last == "," else last
        in_list = owner == "exclusive" or (opener == "rate" and depth > 1)
        if anchor in _CONDITION_AFTER or (anchor in {"{", ":"} and in_list):
            return "predicate", owner
    return "keyword", owner if depth else None


def _names(symbols: SymbolTable, kinds: set[str]) -> list[lsp.CompletionItem]:
    seen: set[str] = set()
    out = []
    for s in symbols.symbols:
        if s.kind in kinds and s.name not in seen:
            seen.add(s.name)
            out.append(lsp.CompletionItem(s.name, kind=_ITEM_KINDS.get(s.kind),
                                          detail=s.kind))
    return out


def _keywords(words: tuple[str, ...] | list[str]) -> list[lsp.CompletionItem]:
    return [lsp.CompletionItem(w, kind=lsp.CompletionItemKind.Keyword) for w in words]


def complete(analysis: Analysis, text: str, line: int, column: int) -> list[lsp.CompletionItem]:
    """``line`` and ``column`` from 1, as in spans."""
    lines = text.split("\n")
    head = "\n".join(lines[:line - 1] + [lines[line - 1][:column - 1] if line <= len(lines)
                                         else ""])
    head = head[:len(head) - len(m.group())] if (m := _PARTIAL.search(head)) else head
    what, owner = _context(_tokens(head))
    symbols = analysis.symbols
    if what == "run":
        return _names(symbols, {"action", "task"})
    if what == "task":
        return _names(symbols, {"task"})
    if what == "value":
        return _names(symbols, {"constant"})
    if what == "bool":
        return _keywords(["true", "false"])
    if what == "check":
        return _keywords(CHECKS)
    if what == "predicate":
        return [*_names(symbols, {"predicate"}), *_keywords(["not"])]
    if owner is None:
        return _keywords(TOP_LEVEL)
    return _keywords(IN_BODY.get(owner, ()))
