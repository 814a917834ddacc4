"""The gkdsl command line: compile, check, analyze, simulate, sweep, learn, explain.

Every failure a user can cause ends in a positioned diagnostic and exit status
2, never a traceback: argparse errors are routed through the same renderer,
with a caret under the offending argument.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import NoReturn

from gkdsl import diagnostics
from gkdsl.diagnostics import CODES, Diagnostic, GkError, SourceCache, render
from gkdsl.emit import Format
from gkdsl.source import Span

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 70
COMMAND_LINE = "<command line>"


class _Parser(argparse.ArgumentParser):
    """argparse that reports through GK004 instead of its own usage error."""

    argv: list[str] = []

    def error(self, message: str) -> NoReturn:
        d = _flag_diagnostic(message, self.argv)
        help_hint = f"`{self.prog} --help` lists what it takes"
        raise GkError(replace(d, notes=(*d.notes, help_hint)))


def _flag_diagnostic(message: str, argv: Sequence[str], culprit: str | None = None,
                     code: str = "GK004") -> Diagnostic:
    """A diagnostic with a caret under the argument it is about, when there is one."""
    return Diagnostic(code, message, _argument_span(message, argv, culprit))


def _argument_span(message: str, argv: Sequence[str], culprit: str | None = None
                   ) -> Span | None:
    """Where on the command line the culprit is: the argument given, else the one
    the message quotes, else the part of an argument it quotes (`--format=x`), else
    the longest argument it names. Columns are counted from the argument's place in
    argv, so that an argument that is also a substring of another one (`-o o`,
    `gkdsl explain k`) is found where it really is."""
    starts = [len("gkdsl ") + sum(len(a) + 1 for a in argv[:i]) + 1 for i in range(len(argv))]
    if culprit is not None:
        index = max((i for i, a in enumerate(argv) if a == culprit), default=None)
        if index is not None:
            return Span(COMMAND_LINE, 1, starts[index], 1, starts[index] + max(len(culprit), 1))
        fragments = [culprit]
    else:
        quoted = [i for i, a in enumerate(argv) if a and f"'{a}'" in message]
        if quoted:
            index = max(quoted, key=lambda i: len(argv[i]))
            return Span(COMMAND_LINE, 1, starts[index], 1, starts[index] + len(argv[index]))
        fragments = re.findall(r"'([^']+)'", message)
    for fragment in fragments:
        index = max((i for i, a in enumerate(argv) if fragment in a), default=None)
        if index is not None:
            column = starts[index] + argv[index].rfind(fragment)
            return Span(COMMAND_LINE, 1, column, 1, column + len(fragment))
    if culprit is None:
        named = [i for i, a in enumerate(argv) if a and a in message]
        if named:
            index = max(named, key=lambda i: len(argv[i]))
            return Span(COMMAND_LINE, 1, starts[index], 1, starts[index] + len(argv[index]))
    return None


def _on_command_line(d: Diagnostic, args: argparse.Namespace) -> Diagnostic:
    """An unknown --root, or a spec file that cannot be read, has no place in any
    source file: point at the argument that named it instead."""
    if d.span is not None:
        return d
    argv = _Parser.argv
    index = None
    if d.code == "GK104" and args.root is not None:
        index = max((i for i, a in enumerate(argv) if a in (args.root, f"--root={args.root}")),
                    default=None)
    elif d.code == "GK001":  # the only unplaced GK001 of a compile: the spec itself
        index = max((i for i, a in enumerate(argv) if a and Path(a) == args.spec),
                    default=None)
    if index is None:
        return d
    column = len("gkdsl ") + sum(len(a) + 1 for a in argv[:index]) + 1
    return replace(d, span=Span(COMMAND_LINE, 1, column, 1, column + len(argv[index])))


# Codes whose unplaced diagnostics are about something named on the command line
# (a file, --root, --set): a caret under that argument is the best place to show.
# (GK105, a spec without a root, is about what the file lacks: no caret.)
_ABOUT_ARGUMENTS = {"GK001", "GK101", "GK103", "GK104", "GK301"}


def _placed(d: Diagnostic, argv: Sequence[str]) -> Diagnostic:
    if d.span is not None or d.code not in _ABOUT_ARGUMENTS:
        return d
    span = _argument_span(d.message, argv)
    return d if span is None else replace(d, span=span)


def _formats(text: str) -> tuple[Format, ...]:
    choices = ", ".join(f.value for f in Format)
    try:
        formats = tuple(dict.fromkeys(Format(f.strip()) for f in text.split(",") if f.strip()))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"unknown format in '{text}'; choose from {choices}"
        ) from None
    if not formats:  # `--format ,` would compile and write nothing, successfully
        raise argparse.ArgumentTypeError(f"no format in '{text}'; choose from {choices}")
    return formats


def _build_parser() -> _Parser:
    p = _Parser(prog="gkdsl", description="Compile and analyse robot task Petri nets.")
    from gkdsl import __version__
    p.add_argument("--version", action="version", version=f"gkdsl {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    c = sub.add_parser("compile", help="compile a .gk spec to PNML (PIPE and ISO) and dot")
    c.add_argument("spec", type=Path)
    c.add_argument("-o", "--output", type=Path, default=Path("."), help="output directory")
    c.add_argument("--root", help="task to build instead of the spec's root")
    c.add_argument("--format", type=_formats, default=(Format.PIPE, Format.PNML),
                   help="comma-separated: pipe, pnml, dot (default pipe,pnml)")
    c.add_argument("--layers", action="store_true", help="also write each layer's net")
    c.add_argument("--werror", action="store_true", help="treat warnings as errors")

    e = sub.add_parser("explain", help="explain a diagnostic code")
    e.add_argument("code", nargs="?")

    from gkdsl import commands  # late: analysis commands pull in numpy and scipy
    commands.add_set_flag(c)
    commands.add_analysis_commands(sub)
    return p


def _compile(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl.emit import render as render_net
    from gkdsl.output import write_all
    from gkdsl.pipeline import compile_spec

    try:
        unit = compile_spec(args.spec, args.root, sources, args.set)
    except GkError as exc:
        raise GkError(*(_on_command_line(d, args) for d in exc.diagnostics)) from None
    if _report_warnings(unit.warnings, sources, args.werror):
        return EXIT_BAD_INPUT
    assert unit.net is not None and unit.layers is not None
    nets = [(unit.stem, unit.net)]
    if args.layers:
        nets += [(f"{unit.stem}.{n.name.rsplit('.', 1)[-1]}", n) for n in unit.layers.all()]
    files = {args.output / f"{stem}{fmt.suffix}": render_net(net, fmt)
             for stem, net in nets for fmt in args.format}
    write_all(files)
    for path in files:
        print(path)
    return EXIT_OK


def _report_warnings(warnings: Sequence[Diagnostic], sources: SourceCache, werror: bool) -> bool:
    """Print warnings; True when --werror turns them into a failed build."""
    for w in warnings:
        print(render(w, sources), file=sys.stderr)
    if werror and warnings:
        print(f"gkdsl: {len(warnings)} warning(s) treated as errors (--werror)", file=sys.stderr)
        return True
    return False


def _explain(args: argparse.Namespace, sources: SourceCache) -> int:
    if args.code is None:
        for c in CODES.values():
            print(f"{c.code}  {c.severity.value:<7}  {c.title}")
        return EXIT_OK
    if args.code.upper() not in CODES:
        raise GkError(_flag_diagnostic(f"unknown diagnostic code '{args.code}' "
                                       "(`gkdsl explain` lists them)", _Parser.argv, args.code,
                                       code="GK005"))
    print(diagnostics.explain(args.code), end="")
    return EXIT_OK


HANDLERS: dict[str, Callable[[argparse.Namespace, SourceCache], int]] = {
    "compile": _compile,
    "explain": _explain,
}


def main(argv: Sequence[str] | None = None) -> int:
    args_list = list(sys.argv[1:] if argv is None else argv)
    sources = SourceCache()
    sources.add(COMMAND_LINE, " ".join(["gkdsl", *args_list]))
    _Parser.argv = args_list
    try:
        args = _build_parser().parse_args(args_list)
        handler = HANDLERS.get(args.command)
        if handler is None:
            from gkdsl import commands
            handler = commands.HANDLERS[args.command]
        return handler(args, sources)
    except GkError as exc:
        diagnostics.emit([_placed(d, args_list) for d in exc.diagnostics], sources)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("gkdsl: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except RecursionError:
        diagnostics.emit([Diagnostic("GK007", "the spec nests sub-tasks too deeply to expand "
                                     "(a chain of calls hundreds deep); flatten it")], sources)
        return EXIT_BAD_INPUT
    except MemoryError:
        print("gkdsl: error: out of memory; for check and analyze, lower --max-states",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    except Exception as exc:  # a bug in gkdsl: say so plainly, no traceback unless asked
        if os.environ.get("GKDSL_DEBUG"):
            raise
        print(f"gkdsl: internal error: {type(exc).__name__}: {exc}\n"
              "  this is a bug in gkdsl, not in your input; rerun with GKDSL_DEBUG=1 for "
              "the traceback and report it", file=sys.stderr)
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
