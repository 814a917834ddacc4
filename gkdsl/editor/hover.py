"""Hover: what a name is and how it is declared, in the spec's own words."""

from __future__ import annotations

from pathlib import Path

from gkdsl.editor.workspace import Analysis
from gkdsl.language import ast
from gkdsl.language.symbols import Reference, Symbol
from gkdsl.source.span import Span

USE_WORDS = {"predicate": "a predicate", "run": "an action or a task",
             "value": "a constant", "root": "a task"}


def _cond(cond: ast.Condition) -> str:
    return ", ".join(("" if lit.positive else "not ") + lit.name.text for lit in cond) \
        or "always"


def _where(symbol: Symbol) -> str:
    return f"declared in {Path(symbol.span.file).name}:{symbol.span.line}"


def _value(analysis: Analysis, value: ast.Value, constants: dict[str, float]) -> str:
    """A rate or weight as written, with a constant's value beside its name."""
    if not value.is_name:
        return value.text
    number = _constant_value(analysis, value.text, constants)
    return value.text if number is None else f"{value.text} (= {number})"


def _constant_value(analysis: Analysis, name: str, constants: dict[str, float],
                    seen: tuple[str, ...] = ()) -> str | None:
    if name in constants:
        return f"{constants[name]:g}"
    symbol = analysis.symbols.lookup(name)
    if symbol is None or not isinstance(symbol.decl, ast.Const) or name in seen:
        return None
    value = symbol.decl.value
    if value.is_name:
        return _constant_value(analysis, value.text, constants, (*seen, name))
    return value.text


def _source(analysis: Analysis, span: Span) -> str:
    """The declaration's text as written (a task's steps, a choice point's options)."""
    text = analysis.text(span.file)
    if text is None:
        return ""
    lines = text.split("\n")[span.line - 1:span.end_line]
    if not lines:
        return ""
    lines[-1] = lines[-1][:span.end_column - 1] if len(lines) > 1 else \
        lines[0][span.column - 1:span.end_column - 1]
    if len(lines) > 1:  # as if the declaration started its line: dedent the rest alike
        lines[0] = lines[0][span.column - 1:]
        indent = span.column - 1
        lines[1:] = [x[indent:] if not x[:indent].strip() else x.lstrip() for x in lines[1:]]
    return "\n".join(lines)


def _predicate(analysis: Analysis, decl: ast.PredicateDecl) -> list[str]:
    name = decl.name.text
    initial = next((p.initial for p in analysis.spec.predicates if p.name == name), None) \
        if analysis.spec is not None else None
    if initial is None:
        initial = bool(decl.initial)
    declared = "" if decl.initial is None else f" (declared `= {str(decl.initial).lower()}`)"
    out = [f"initially **{str(initial).lower()}**{declared}"]
    for module in analysis.modules:
        for item in module.items:
            if isinstance(item, ast.Exclusive) and any(m.text == name for m in item.members):
                members = ", ".join(m.text for m in item.members)
                out.append(f"in exclusive group `{item.name.text}` {{ {members} }}")
    return out


def _action(analysis: Analysis, decl: ast.Action, constants: dict[str, float]) -> list[str]:
    out = [f"running: `{_cond(decl.running)}`", f"effects: `{_cond(decl.effects)}`"]
    if decl.rate is not None:
        out.append(f"rate: {_value(analysis, decl.rate, constants)} for every effect")
    for er in decl.effect_rates:
        out.append(f"rate of `{_cond((er.literal,))}`: {_value(analysis, er.rate, constants)}")
    return out


def _event(analysis: Analysis, decl: ast.Event, constants: dict[str, float]) -> list[str]:
    return [f"when: `{_cond(decl.when)}`", f"then: `{_cond(decl.then)}`",
            f"rate: {_value(analysis, decl.rate, constants)}"]


def _constant(analysis: Analysis, decl: ast.Const, constants: dict[str, float]) -> list[str]:
    out = [f"value: {_value(analysis, decl.value, {})}"]
    if decl.name.text in constants:
        out.append(f"**{constants[decl.name.text]:g}** in this session "
                   f"(`--set {decl.name.text}=...` in the settings)")
    return out


def describe(analysis: Analysis, symbol: Symbol, constants: dict[str, float]) -> str:
    """Markdown: the kind and name, the facts of the declaration, where it is."""
    head = f"**{symbol.kind}** `{symbol.name}`"
    decl = symbol.decl
    facts: list[str] = []
    code = ""
    if isinstance(decl, ast.PredicateDecl):
        facts = _predicate(analysis, decl)
    elif isinstance(decl, ast.Action):
        facts = _action(analysis, decl, constants)
    elif isinstance(decl, ast.Event):
        facts = _event(analysis, decl, constants)
    elif isinstance(decl, ast.Const):
        facts = _constant(analysis, decl, constants)
    elif isinstance(decl, ast.Exclusive):
        facts = [f"exactly one of: {', '.join(m.text for m in decl.members)}"]
    elif isinstance(decl, ast.Option):
        facts = [f"alternative of choice point `{symbol.within}`, weight "
                 f"{_value(analysis, decl.weight, constants)}"]
        code = _source(analysis, decl.span)
    elif isinstance(decl, ast.Task | ast.Choose):
        code = _source(analysis, decl.span)
        if symbol.within is not None:
            facts = [f"in task `{symbol.within}`"]
    body = "\n".join([head, "", *(f"- {f}" for f in facts)]) if facts else head
    if code:
        body += f"\n\n```gk\n{code}\n```"
    return body + f"\n\n_{_where(symbol)}_"


def hover_text(analysis: Analysis, file: str, line: int, column: int,
               constants: dict[str, float]) -> tuple[str, Span] | None:
    found = analysis.symbols.at(file, line, column)
    if found is None:
        return None
    if isinstance(found, Reference):
        symbol = analysis.symbols.lookup(found.name)
        if symbol is None:
            return f"`{found.name}`: undeclared (here it should be {USE_WORDS[found.use]})", \
                found.span
        return describe(analysis, symbol, constants), found.span
    return describe(analysis, found, constants), found.span
