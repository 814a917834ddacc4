"""The canonical layout of a .gk file: what `gkdsl fmt` writes.

One declaration per line; the clauses of events and actions, the steps of
tasks, the alternatives of choice points and the arms of branches each on their
own line, indented by four spaces; per-effect rates one per line, aligned under
the first; trailing comments of consecutive lines aligned, two spaces after the
longest line. Comments stay where they were written: a comment that ended a
line of code ends the line holding that code, a comment on its own line stays
on its own line, before the same token.

The grammar ignores comments, so the layout is printed from a concrete syntax
tree (lark's ``keep_all_tokens``) while the lexer hands every comment to a
callback; the two are merged by source position. The text is parsed by
:func:`gkdsl.language.parse.parse_text` first, so bad input is the same
positioned GK002 as for every other command.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from lark import Lark, Token, Tree

from gkdsl.language.parse import parse_text

INDENT = 4
_NO_SPACE_BEFORE = frozenset({",", ":"})
# `head {` then one child per line: steps, alternatives, arms, clauses
_BRACED = frozenset({"task_decl", "choose_step", "branch_step", "repeat_step", "event_decl",
                     "action_decl"})

_comments: list[Token] = []
_lock = threading.Lock()  # the lexer callback fills one shared list


@cache
def _cst_parser() -> Lark:
    grammar = (Path(__file__).parent / "grammar.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", propagate_positions=True, maybe_placeholders=False,
                keep_all_tokens=True, lexer_callbacks={"COMMENT": _comments.append})


# -- the layout stream: tokens and structure, before comments are merged --------------
@dataclass(frozen=True, slots=True)
class _Tok:
    text: str
    pos: int  # where comments are merged: those that start before pos come first
    line: int


@dataclass(frozen=True, slots=True)
class _Newline:
    pass


@dataclass(frozen=True, slots=True)
class _Indent:
    width: int


@dataclass(frozen=True, slots=True)
class _Dedent:
    pass


_Event = _Tok | _Newline | _Indent | _Dedent
NL, DEDENT = _Newline(), _Dedent()


class _Layout:
    """Walks the concrete syntax tree and lays its tokens out."""

    def __init__(self) -> None:
        self.out: list[_Event] = []

    def tok(self, t: Token) -> None:
        self.out.append(_Tok(str(t), t.start_pos or 0, t.line or 1))

    def node(self, n: Tree[Token] | Token) -> None:
        if isinstance(n, Token):
            self.tok(n)
            return
        handler = getattr(self, f"_{n.data}", None)
        if handler is not None:
            handler(n.children)
        elif n.data in _BRACED:
            self._braced_lines(n.children)
        else:
            for c in n.children:
                self.node(c)

    def _start(self, items: list[Tree[Token] | Token]) -> None:
        for item in items:
            self.node(item)
            self.out.append(NL)

    def _braced_lines(self, children: list[Tree[Token] | Token]) -> None:
        """`head {` then one child per line, indented, then `} tail`."""
        opening = next(i for i, c in enumerate(children) if c == "{")
        closing = max(i for i, c in enumerate(children) if c == "}")
        for c in children[:opening + 1]:
            self.node(c)
        self.out.append(_Indent(INDENT))
        for c in children[opening + 1:closing]:
            self.out.append(NL)
            self.node(c)
        self.out.append(NL)  # before the dedent: comments above `}` stay inside
        self.out.append(DEDENT)
        for c in children[closing:]:
            self.node(c)

    def _block(self, children: list[Tree[Token] | Token]) -> None:
        if children and children[0] == "{":
            self._braced_lines(children)
        else:
            for c in children:
                self.node(c)

    def _exclusive_decl(self, children: list[Tree[Token] | Token]) -> None:
        for i, c in enumerate(children):
            if c == "," and children[i + 1] == "}":
                continue  # a trailing comma in a one-line list says nothing
            self.node(c)

    def _effect_rates(self, children: list[Tree[Token] | Token]) -> None:
        """`rate { A: 1,` then each further rate on its own line under the first."""
        self.node(children[0])
        self.node(children[1])
        entries = [c for c in children if isinstance(c, Tree)]
        self.out.append(_Indent(len("rate { ")))
        for i, entry in enumerate(entries):
            if i:
                self.out.append(NL)
            self.node(entry)
            if i < len(entries) - 1:
                comma = children[children.index(entry) + 1]
                assert isinstance(comma, Token)
                self.tok(comma)
        self.out.append(DEDENT)
        self.node(children[-1])


# -- merging comments and printing ----------------------------------------------------
@dataclass
class _Line:
    indent: int
    code: str
    comment: str = ""


class _Printer:
    def __init__(self, text: str, comments: list[Token]) -> None:
        self.text = text
        self.comments = sorted(comments, key=lambda c: c.start_pos or 0)
        self.next_comment = 0
        self.lines: list[_Line | None] = []  # None: a blank line
        self.current: list[str] = []
        self.line_indent = 0  # fixed by the current line's first token
        self.indents: list[int] = []
        self.continued = False  # the current line goes on a construct a comment broke
        self.last_line = 0  # source line of the last token or comment printed
        self.last_code_line: int | None = None  # index in self.lines of the last token's line

    @property
    def indent(self) -> int:
        return sum(self.indents) + (INDENT if self.continued else 0)

    def flush(self) -> None:
        if self.current:
            code = " ".join(self.current).replace(" \0", "").replace("\0", "")
            self.lines.append(_Line(self.line_indent, code))
            self.current = []

    def blank_before(self, line: int) -> None:
        if line - self.last_line >= 2 and self.lines and self.lines[-1] is not None:
            self.lines.append(None)

    def pull_comments(self, before: int, at_newline: bool) -> None:
        while self.next_comment < len(self.comments):
            c = self.comments[self.next_comment]
            if (c.start_pos or 0) >= before:
                return
            self.next_comment += 1
            text = str(c).rstrip()
            line = c.line or 1
            if line == self.last_line and self.last_code_line is not None:
                if self.current:  # the code this comment ends goes out first
                    self.flush()
                    self.last_code_line = len(self.lines) - 1
                    self.continued = not at_newline
                target = self.lines[self.last_code_line]
                assert target is not None
                target.comment = text
            else:
                if self.current:
                    self.flush()
                    self.continued = not at_newline
                self.blank_before(line)
                self.lines.append(_Line(self.indent, text))
                self.last_code_line = None
            self.last_line = c.end_line or line

    def token(self, t: _Tok) -> None:
        self.pull_comments(t.pos, at_newline=False)
        if not self.current:
            if not self.continued:
                self.blank_before(t.line)
            self.line_indent = self.indent
        # "\0" marks a token that sticks to the one before it (`,` and `:`)
        self.current.append("\0" + t.text if t.text in _NO_SPACE_BEFORE else t.text)
        self.last_line = t.line
        self.last_code_line = len(self.lines)

    def newline(self, next_pos: int) -> None:
        self.flush()
        self.continued = False
        self.pull_comments(next_pos, at_newline=True)

    def print(self, events: list[_Event]) -> str:
        next_pos = _next_positions(events, len(self.text))
        for i, e in enumerate(events):
            if isinstance(e, _Tok):
                self.token(e)
            elif isinstance(e, _Newline):
                self.newline(next_pos[i])
            elif isinstance(e, _Indent):
                self.indents.append(e.width)
            else:
                self.indents.pop()
        self.newline(len(self.text) + 1)
        while self.lines and self.lines[-1] is None:
            self.lines.pop()
        return _render(self.lines)


def _next_positions(events: list[_Event], end: int) -> list[int]:
    """For each event, the source position of the next token after it."""
    out = [end + 1] * len(events)
    following = end + 1
    for i in range(len(events) - 1, -1, -1):
        out[i] = following
        e = events[i]
        if isinstance(e, _Tok):
            following = e.pos
    return out


def _render(lines: list[_Line | None]) -> str:
    """Trailing comments of consecutive lines start in one column."""
    widths: dict[int, int] = {}
    run: list[_Line] = []
    for line in [*lines, None]:
        if line is not None and line.comment and line.code:
            run.append(line)
            continue
        width = max((r.indent + len(r.code) for r in run), default=0)
        widths.update((id(r), width) for r in run)
        run = []
    out = []
    for line in lines:
        if line is None:
            out.append("")
        elif line.comment:
            pad = widths[id(line)] - line.indent - len(line.code) + 2
            out.append(" " * line.indent + line.code + " " * pad + line.comment)
        else:
            out.append(" " * line.indent + line.code)
    return "\n".join(out) + "\n" if out else ""


def format_text(text: str, file: str = "<text>") -> str:
    """The canonical layout of ``text``; raises GkError (GK002) if it does not parse."""
    parse_text(text, file)
    with _lock:
        _comments.clear()
        tree = _cst_parser().parse(text)
        comments = list(_comments)
    layout = _Layout()
    layout.node(tree)
    printer = _Printer(text, comments)
    return printer.print(layout.out)


def comments(text: str) -> list[str]:
    """The comments of ``text``, in order, as the lexer sees them (not inside strings)."""
    with _lock:
        _comments.clear()
        _cst_parser().parse(text)
        return [str(c).rstrip() for c in _comments]
