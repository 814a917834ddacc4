"""Where each name of a spec is declared and where it is used.

Built from the syntax trees alone, so that it exists even when resolve finds
errors (an editor needs go-to-definition most while the spec is broken). The
names are those of resolve's one namespace (predicates, events, actions, tasks,
constants, exclusive groups) plus the choice points of tasks and their
alternatives, which are local (to their task, to their choice point) but shown
in outlines and hovers.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import cached_property

from gkdsl.language import ast
from gkdsl.source.span import Span

# What a reference expects to find, by where it stands.
PREDICATE_USE = "predicate"  # a condition, an effect, an exclusive group's member
RUN_USE = "run"  # `do NAME`: an action or a task
VALUE_USE = "value"  # a rate, a weight, a constant's value: a constant
ROOT_USE = "root"  # `root NAME`: a task

Declaration = (ast.PredicateDecl | ast.Event | ast.Action | ast.Task | ast.Const
               | ast.Exclusive | ast.Choose | ast.Option)

KIND_OF = {
    ast.PredicateDecl: "predicate", ast.Event: "event", ast.Action: "action",
    ast.Task: "task", ast.Const: "constant", ast.Exclusive: "exclusive group",
    ast.Choose: "choice point", ast.Option: "alternative",
}
LOCAL = frozenset({"choice point", "alternative"})  # not in the shared namespace


@dataclass(frozen=True, slots=True)
class Symbol:
    name: str
    kind: str  # KIND_OF's words
    span: Span  # the name where it is declared
    decl: Declaration
    within: str | None = None  # a choice point's task, an alternative's choice point


@dataclass(frozen=True, slots=True)
class Reference:
    name: str
    span: Span
    use: str  # PREDICATE_USE, RUN_USE, VALUE_USE or ROOT_USE


def _contains(span: Span, line: int, column: int) -> bool:
    """Is (line, column) on the span or just after it (a cursor at a name's end)?"""
    return (span.line, span.column) <= (line, column) <= (span.end_line, span.end_column)


@dataclass(frozen=True)
class SymbolTable:
    symbols: tuple[Symbol, ...]
    references: tuple[Reference, ...]

    @cached_property
    def _by_name(self) -> dict[str, Symbol]:
        first: dict[str, Symbol] = {}
        for s in self.symbols:
            if s.kind not in LOCAL:
                first.setdefault(s.name, s)
        return first

    def lookup(self, name: str) -> Symbol | None:
        """The (first) declaration of a name of the shared namespace."""
        return self._by_name.get(name)

    def references_to(self, name: str) -> tuple[Reference, ...]:
        return tuple(r for r in self.references if r.name == name)

    def at(self, file: str, line: int, column: int) -> Symbol | Reference | None:
        """The declaration or use whose name is under (line, column) of ``file``."""
        for s in self.symbols:
            if s.span.file == file and _contains(s.span, line, column):
                return s
        for r in self.references:
            if r.span.file == file and _contains(r.span, line, column):
                return r
        return None

    def in_file(self, file: str) -> tuple[Symbol, ...]:
        return tuple(s for s in self.symbols if s.span.file == file)


def symbol_table(modules: Iterable[ast.Module]) -> SymbolTable:
    symbols: list[Symbol] = []
    refs: list[Reference] = []
    for module in modules:
        for item in module.items:
            symbols.extend(_declared(item))
            refs.extend(_used(item))
    return SymbolTable(tuple(symbols), tuple(refs))


def _declared(item: ast.Item) -> Iterator[Symbol]:
    if isinstance(item, ast.PredicateDecl | ast.Event | ast.Action | ast.Task | ast.Const
                  | ast.Exclusive):
        yield Symbol(item.name.text, KIND_OF[type(item)], item.name.span, item)
    if isinstance(item, ast.Task):
        for step in walk_steps(item.body):
            if isinstance(step, ast.Choose):
                yield Symbol(step.name.text, "choice point", step.name.span, step,
                             item.name.text)
                for option in step.options:
                    yield Symbol(option.name.text, "alternative", option.name.span, option,
                                 step.name.text)


def walk_steps(steps: Iterable[ast.Step]) -> Iterator[ast.Step]:
    """Every step, nested ones after the step holding them."""
    for step in steps:
        yield step
        if isinstance(step, ast.Choose):
            for option in step.options:
                yield from walk_steps(option.body)
        elif isinstance(step, ast.Branch):
            for arm in step.arms:
                yield from walk_steps(arm.body)
        elif isinstance(step, ast.Repeat):
            yield from walk_steps(step.body)


def _condition(cond: ast.Condition | None) -> Iterator[Reference]:
    for lit in cond or ():
        yield Reference(lit.name.text, lit.name.span, PREDICATE_USE)


def _value(value: ast.Value | None) -> Iterator[Reference]:
    if value is not None and value.is_name:
        yield Reference(value.text, value.span, VALUE_USE)


def _used(item: ast.Item) -> Iterator[Reference]:
    if isinstance(item, ast.Const):
        yield from _value(item.value)
    elif isinstance(item, ast.Exclusive):
        yield from (Reference(m.text, m.span, PREDICATE_USE) for m in item.members)
    elif isinstance(item, ast.Event):
        yield from (*_condition(item.when), *_condition(item.then), *_value(item.rate))
    elif isinstance(item, ast.Action):
        yield from (*_condition(item.running), *_condition(item.effects), *_value(item.rate))
        for er in item.effect_rates:
            yield from (*_condition((er.literal,)), *_value(er.rate))
    elif isinstance(item, ast.Task):
        for step in walk_steps(item.body):
            yield from _step_uses(step)
    elif isinstance(item, ast.Initial):
        yield from _condition(item.literals)
    elif isinstance(item, ast.Root):
        yield Reference(item.name.text, item.name.span, ROOT_USE)
    elif isinstance(item, ast.Terminal | ast.Reward):
        yield from _condition(item.condition)
        if isinstance(item, ast.Reward):
            yield from _value(item.value)
    elif isinstance(item, ast.Check):  # a bound is a whole number, never a constant
        yield from _condition(item.condition)


def _step_uses(step: ast.Step) -> Iterator[Reference]:
    if isinstance(step, ast.Do):
        yield Reference(step.target.text, step.target.span, RUN_USE)
        for cond in step.until or ():
            yield from _condition(cond)
    elif isinstance(step, ast.Choose):
        for option in step.options:
            yield from _value(option.weight)
    elif isinstance(step, ast.Branch):
        for arm in step.arms:
            yield from _condition(arm.guard)
    else:
        for cond in step.until or ():
            yield from _condition(cond)
