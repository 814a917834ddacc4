"""gkdsl's entry point: build the parser from the command modules, run one, and turn
every failure a user can cause into a positioned diagnostic and exit status 2, never a
traceback (argparse errors go through the same renderer, with a caret under the
offending argument)."""

from __future__ import annotations

import os
import sys
from collections.abc import Sequence

from gkdsl.cli import analyze, check, compile, draw, explain, fmt, learn, lsp, simulate, sweep
from gkdsl.cli.common import (
    COMMAND_LINE,
    EXIT_BAD_INPUT,
    EXIT_INTERNAL,
    EXIT_OK,
    Handler,
    Parser,
    placed,
)
from gkdsl.cli.output import json_errors
from gkdsl.source.diagnostics import Diagnostic, GkError, SourceCache, emit

# The commands, in the order `gkdsl --help` lists them.
COMMANDS = (compile, draw, explain, check, analyze, simulate, sweep, learn, fmt, lsp)


def build_parser() -> Parser:
    from gkdsl import __version__

    p = Parser(prog="gkdsl", description="Compile and analyse robot task Petri nets.")
    p.add_argument("--version", action="version", version=f"gkdsl {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser)
    for command in COMMANDS:
        command.register(sub)
    return p


# The commands whose --format json makes errors a JSON object on stdout too.
_JSON_COMMANDS = {"check", "analyze", "simulate", "learn"}


def wants_json(args: Sequence[str]) -> bool:
    """Whether this run asked for JSON (read from argv: the parse itself may have failed)."""
    if not args or args[0] not in _JSON_COMMANDS:
        return False
    pairs = zip(args, [*args[1:], ""], strict=True)
    return "--format=json" in args or any(a == "--format" and b == "json" for a, b in pairs)


def main(argv: Sequence[str] | None = None) -> int:
    args_list = list(sys.argv[1:] if argv is None else argv)
    if args_list == ["--version"]:  # answered before any command module is even registered
        from gkdsl import __version__

        print(f"gkdsl {__version__}")
        return EXIT_OK
    sources = SourceCache()
    sources.add(COMMAND_LINE, " ".join(["gkdsl", *args_list]))
    Parser.argv = args_list
    try:
        args = build_parser().parse_args(args_list)
        handler: Handler = args.handler
        return handler(args, sources)
    except GkError as exc:
        return _bad_input([placed(d, args_list) for d in exc.diagnostics], sources, args_list)
    except KeyboardInterrupt:
        print("gkdsl: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        _stdout_gone()
        return EXIT_OK
    except RecursionError:
        # The spec's own nesting is measured before it is expanded (a positioned GK007);
        # this is the backstop for any other input nested deeper than Python recurses.
        return _bad_input([Diagnostic("GK007", "the input is nested too deeply to process "
                                      "(hundreds of levels)")], sources, args_list)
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


def _bad_input(diagnostics: list[Diagnostic], sources: SourceCache, args: list[str]) -> int:
    emit(diagnostics, sources)
    if wants_json(args):
        try:
            print(json_errors(diagnostics), flush=True)
        except BrokenPipeError:  # the reader stopped early (`| head`): the exit status says it
            _stdout_gone()
    return EXIT_BAD_INPUT


def _stdout_gone() -> None:
    """Point stdout at /dev/null, so that the interpreter's last flush of a pipe whose
    reader has gone does not print a traceback of its own."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    os.close(devnull)


if __name__ == "__main__":
    sys.exit(main())
