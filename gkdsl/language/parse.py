"""Pass 1: text -> syntax tree. Reads a .gk file and, transitively, its imports.

The grammar lives in grammar.lark. Lark's parse tree is turned into the frozen
dataclasses of :mod:`gkdsl.ast`, each carrying its source span. Syntax errors
become GK002 diagnostics that name the expected tokens in words.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

from lark import Lark, Token, Transformer, Tree, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.tree import Meta

from gkdsl.language import ast
from gkdsl.source.diagnostics import SourceCache, error
from gkdsl.source.files import MAX_SPEC_BYTES, ImportRoots, locate_import, read_capped
from gkdsl.source.span import Span


@cache
def _parser() -> Lark:
    grammar = (Path(__file__).parent / "grammar.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", propagate_positions=True, maybe_placeholders=False)


def _token_span(file: str, tok: Token) -> Span:
    return Span(file, tok.line or 1, tok.column or 1,
                tok.end_line or tok.line or 1, tok.end_column or (tok.column or 1) + 1)


def _meta_span(file: str, meta: Meta) -> Span:
    return Span(file, meta.line, meta.column, meta.end_line, meta.end_column)


@dataclass(frozen=True, slots=True)
class _UntilClause:
    """Marks an `until` among a step's children (a repeat's body is steps too)."""

    disjuncts: ast.Until


class _ToAst(Transformer[Token, Any]):
    """Builds ast nodes bottom-up; every node gets the span of its text."""

    def __init__(self, file: str, text: str) -> None:
        super().__init__()
        self.file = file
        self.text = text

    def _span(self, meta: Meta) -> Span:
        return _meta_span(self.file, meta)

    def _name(self, tok: Token) -> ast.Name:
        return ast.Name(str(tok), _token_span(self.file, tok))

    # -- leaves ------------------------------------------------------------
    def NUMBER_LIKE(self, tok: Token) -> ast.Value:  # noqa: N802 (lark's naming)
        return ast.Value(str(tok), _token_span(self.file, tok), is_name=False)

    @v_args(meta=True)
    def literal(self, meta: Meta, children: list[Token]) -> ast.Literal:
        return ast.Literal(self._name(children[-1]), len(children) == 1, self._span(meta))

    def condition(self, children: list[ast.Literal]) -> ast.Condition:
        return tuple(children)

    def _value(self, v: Token | ast.Value) -> ast.Value:
        if isinstance(v, ast.Value):
            return v
        return ast.Value(str(v), _token_span(self.file, v), is_name=True)

    # -- declarations ------------------------------------------------------
    @v_args(meta=True)
    def import_decl(self, meta: Meta, children: list[Token]) -> ast.Import:
        return ast.Import(str(children[0])[1:-1], self._span(meta))

    def model_decl(self, children: list[Token]) -> ast.ModelName:
        return ast.ModelName(self._name(children[0]))

    def const_decl(self, children: list[Any]) -> ast.Const:
        return ast.Const(self._name(children[0]), self._value(children[1]))

    # -- teams ---------------------------------------------------------------
    def team_decl(self, children: list[Token]) -> ast.TeamName:
        return ast.TeamName(self._name(children[0]))

    @v_args(meta=True)
    def role_decl(self, meta: Meta, children: list[Token]) -> ast.Role:
        return ast.Role(self._name(children[0]), str(children[1])[1:-1], self._span(meta))

    @v_args(meta=True)
    def world_file(self, meta: Meta, children: list[Token]) -> ast.World:
        return ast.World(str(children[0])[1:-1], (), self._span(meta))

    @v_args(meta=True)
    def world_names(self, meta: Meta, children: list[Token]) -> ast.World:
        return ast.World(None, tuple(self._name(t) for t in children), self._span(meta))

    def binding(self, children: list[Token]) -> ast.Binding:
        return ast.Binding(self._name(children[0]), self._name(children[1]))

    @v_args(meta=True)
    def robot_decl(self, meta: Meta, children: list[Any]) -> ast.Robot:
        return ast.Robot(self._name(children[0]), self._name(children[1]),
                         tuple(children[2:]), self._span(meta))

    @v_args(meta=True)
    def restrict_decl(self, meta: Meta, children: list[Any]) -> ast.Restrict:
        return ast.Restrict(tuple(self._name(t) for t in children[:-1]), children[-1],
                            self._span(meta))

    def predicate_item(self, children: list[Token]) -> ast.PredicateDecl:
        initial = None if len(children) == 1 else str(children[1]) == "true"
        return ast.PredicateDecl(self._name(children[0]), initial)

    def predicate_decl(self, children: list[ast.PredicateDecl]) -> list[ast.PredicateDecl]:
        return children

    def exclusive_decl(self, children: list[Token]) -> ast.Exclusive:
        return ast.Exclusive(self._name(children[0]), tuple(self._name(t) for t in children[1:]))

    def when_clause(self, c: list[ast.Condition]) -> tuple[str, ast.Condition]:
        return ("when", c[0])

    def then_clause(self, c: list[ast.Condition]) -> tuple[str, ast.Condition]:
        return ("then", c[0])

    def running_clause(self, c: list[ast.Condition]) -> tuple[str, ast.Condition]:
        return ("running", c[0])

    def effects_clause(self, c: list[ast.Condition]) -> tuple[str, ast.Condition]:
        return ("effects", c[0])

    def rate_clause(self, c: list[Any]) -> tuple[str, ast.Value]:
        return ("rate", self._value(c[0]))

    def effect_rate(self, c: list[Any]) -> ast.EffectRate:
        return ast.EffectRate(c[0], self._value(c[1]))

    def effect_rates(self, c: list[ast.EffectRate]) -> tuple[str, tuple[ast.EffectRate, ...]]:
        return ("rates", tuple(c))

    def event_decl(self, children: list[Any]) -> ast.Event:
        clauses = dict(children[1:])
        return ast.Event(self._name(children[0]), clauses.get("when", ()), clauses["then"],
                         clauses["rate"])

    def action_decl(self, children: list[Any]) -> ast.Action:
        clauses = dict(children[1:])
        return ast.Action(self._name(children[0]), clauses.get("running", ()),
                          clauses["effects"], clauses.get("rate"), clauses.get("rates", ()))

    # -- tasks -------------------------------------------------------------
    def until_clause(self, c: list[ast.Condition]) -> _UntilClause:
        return _UntilClause(tuple(c))

    @v_args(meta=True)
    def do_step(self, meta: Meta, children: list[Any]) -> ast.Do:
        until = children[1].disjuncts if len(children) > 1 else None
        return ast.Do(self._name(children[0]), until, self._span(meta))

    def block(self, children: list[ast.Step]) -> tuple[ast.Step, ...]:
        return tuple(children)

    @v_args(meta=True)
    def option(self, meta: Meta, children: list[Any]) -> ast.Option:
        return ast.Option(self._name(children[0]), self._value(children[1]), children[2],
                          self._span(meta))

    @v_args(meta=True)
    def choose_step(self, meta: Meta, children: list[Any]) -> ast.Choose:
        return ast.Choose(self._name(children[0]), tuple(children[1:]), self._span(meta))

    @v_args(meta=True)
    def arm(self, meta: Meta, children: list[Any]) -> ast.Arm:
        return ast.Arm(children[0], children[1], self._span(meta))

    @v_args(meta=True)
    def branch_step(self, meta: Meta, children: list[ast.Arm]) -> ast.Branch:
        return ast.Branch(tuple(children), self._span(meta))

    @v_args(meta=True)
    def repeat_step(self, meta: Meta, children: list[Any]) -> ast.Repeat:
        until = children.pop().disjuncts if children and isinstance(children[-1],
                                                                    _UntilClause) else None
        return ast.Repeat(tuple(children), until, self._span(meta))

    @v_args(meta=True)
    def task_decl(self, meta: Meta, children: list[Any]) -> ast.Task:
        return ast.Task(self._name(children[0]), tuple(children[1:]), self._span(meta))

    # -- plan-level declarations -----------------------------------------
    @v_args(meta=True)
    def initial_decl(self, meta: Meta, c: list[ast.Condition]) -> ast.Initial:
        return ast.Initial(c[0], self._span(meta))

    def root_decl(self, c: list[Token]) -> ast.Root:
        return ast.Root(self._name(c[0]))

    @v_args(meta=True)
    def terminal_decl(self, meta: Meta, c: list[ast.Condition]) -> ast.Terminal:
        return ast.Terminal(c[0], self._span(meta))

    @v_args(meta=True)
    def reward_decl(self, meta: Meta, c: list[Any]) -> ast.Reward:
        return ast.Reward(self._value(c[0]), c[1], self._span(meta))

    def _as_written(self, meta: Meta) -> str:
        return " ".join(self.text[meta.start_pos:meta.end_pos].split()[1:])

    @v_args(meta=True)
    def check_plain(self, meta: Meta, c: list[Token]) -> ast.Check:
        return ast.Check(str(c[0]), None, None, self._as_written(meta), self._span(meta))

    @v_args(meta=True)
    def check_bounded(self, meta: Meta, c: list[Any]) -> ast.Check:
        return ast.Check("bounded", self._value(c[0]), None, self._as_written(meta),
                         self._span(meta))

    @v_args(meta=True)
    def check_condition(self, meta: Meta, c: list[Any]) -> ast.Check:
        return ast.Check(str(c[0]), None, c[1], self._as_written(meta), self._span(meta))

    def start(self, children: list[Any]) -> list[ast.Item]:
        items: list[ast.Item] = []
        for child in children:
            items.extend(child if isinstance(child, list) else [child])
        return items


# -- syntax errors in words ---------------------------------------------------
_WORDS = {
    "NAME": "a name", "QUALIFIED": "a name", "NUMBER_LIKE": "a number",
    "STRING": "a quoted file name",
    "BOOL": "true or false", "CHECK_PLAIN": "a property",
    "CHECK_COND": "always, never or reachable",
    "$END": "the end of the file", "NOT": "'not'",
}


def _describe(terminal: str) -> str:
    if terminal in _WORDS:
        return _WORDS[terminal]
    try:
        pattern = _parser().get_terminal(terminal).pattern
    except KeyError:
        return terminal.lower()
    return f"'{pattern.value}'" if pattern.type == "str" else terminal.lower()


def _expected(names: set[str]) -> str:
    words = sorted({_describe(n) for n in names if not n.startswith("__")})
    if not words:
        return ""
    if len(words) == 1:
        return f"; expected {words[0]}"
    return "; expected " + ", ".join(words[:-1]) + f" or {words[-1]}"


def _syntax_error(file: str, exc: UnexpectedInput) -> Exception:
    line, column = max(exc.line, 1), max(exc.column, 1)
    if isinstance(exc, UnexpectedToken):
        tok = exc.token
        if tok.type == "$END":  # lark puts it at the start of the last token: go past it
            return error("GK002", "unexpected end of file" + _expected(exc.expected),
                         Span.point(file, tok.end_line or line, tok.end_column or column))
        found = f"'{tok}'" if tok.type != "NAME" else f"name '{tok}'"
        return error("GK002", f"unexpected {found}" + _expected(exc.expected),
                     _token_span(file, tok))
    if isinstance(exc, UnexpectedCharacters):
        message = f"unexpected character {exc.char!r}" + _expected(exc.allowed)
        return error("GK002", message, Span.point(file, line, column))
    if isinstance(exc, UnexpectedEOF):
        return error("GK002", "unexpected end of file" + _expected(set(exc.expected)),
                     Span.point(file, line, column))
    return error("GK002", str(exc).splitlines()[0], Span.point(file, line, column))


# Steps nest by recursion in every pass (the tree transformer, resolve, the layer
# builder); past a few hundred levels Python's recursion limit would end the
# compile in a traceback. No task model nests this deep.
MAX_NESTING = 64
_NESTED_STEPS = frozenset({"repeat_step", "choose_step", "branch_step"})


def _check_nesting(tree: Tree[Token], file: str) -> None:
    """GK002 at the first step nested more than MAX_NESTING deep (iteratively)."""
    stack: list[tuple[Tree[Token], int]] = [(tree, 0)]
    while stack:
        node, depth = stack.pop()
        if node.data in _NESTED_STEPS:
            depth += 1
            if depth > MAX_NESTING:
                keyword = str(node.data).removesuffix("_step")
                raise error("GK002", f"steps nested more than {MAX_NESTING} deep",
                            Span.point(file, node.meta.line, node.meta.column, len(keyword)))
        stack.extend((c, depth) for c in reversed(node.children) if isinstance(c, Tree))


def parse_text(text: str, file: str) -> ast.Module:
    """Parse one file's text. Raises GkError (GK002) on a syntax error."""
    try:
        tree = _parser().parse(text)
    except UnexpectedInput as exc:
        raise _syntax_error(file, exc) from None
    _check_nesting(tree, file)
    items = _ToAst(file, text).transform(tree)
    return ast.Module(file, tuple(items))


def read_source(path: Path, sources: SourceCache, span: Span | None = None) -> str:
    """The text of a spec file, read as untrusted input (see gkdsl.source.files)."""
    data = read_capped(path, MAX_SPEC_BYTES, span, ".gk file")
    try:
        text = data.decode("utf-8-sig")  # a leading BOM is not part of the text
    except UnicodeDecodeError as exc:
        raise error("GK001", f"not UTF-8 text: {path} (byte {exc.start})", span) from None
    sources.add(str(path), text)
    return text


def parse(path: str | Path, sources: SourceCache,
          search: Sequence[Path] = ()) -> tuple[ast.Module, ...]:
    """The file and everything it imports, each once, imports before importers.

    Imports may only reach .gk files under the spec's folder or a ``search``
    folder (--import-path), so a spec cannot make gkdsl read and quote any file."""
    loaded: dict[Path, ast.Module] = {}
    roots = ImportRoots.of(Path(path), search)
    _load(Path(path), sources, loaded, stack=(), span=None, roots=roots)
    return tuple(loaded.values())


def _load(path: Path, sources: SourceCache, loaded: dict[Path, ast.Module],
          stack: tuple[Path, ...], span: Span | None, roots: ImportRoots) -> None:
    key = path.resolve()
    if key in stack:
        chain = " -> ".join(p.name for p in (*stack[stack.index(key):], key))
        raise error("GK003", f"import cycle: {chain}", span)
    if key in loaded:
        return
    module = parse_text(read_source(path, sources, span), str(path))
    for item in module.items:
        if isinstance(item, ast.Import):
            found = locate_import(item.path, path, roots, item.span)
            _load(found, sources, loaded, (*stack, key), item.span, roots)
    loaded[key] = module
