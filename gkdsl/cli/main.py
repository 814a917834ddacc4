"""gkdsl's entry point: build the parser from the command modules, run one, and turn
every failure a user can cause into a positioned diagnostic and exit status 2, never a
traceback (argparse errors go through the same renderer, with a caret under the
offending argument)."""

from __future__ import annotations

import os
import sys
from collections.abc import Sequence

from gkdsl.cli import analyze, check, compile, explain, learn, simulate, sweep
from gkdsl.cli.common import (
    COMMAND_LINE,
    EXIT_BAD_INPUT,
    EXIT_INTERNAL,
    EXIT_OK,
    Handler,
    Parser,
    placed,
)
from gkdsl.source.diagnostics import Diagnostic, GkError, SourceCache, emit

# The commands, in the order `gkdsl --help` lists them.
COMMANDS = (compile, explain, check, analyze, simulate, sweep, learn)


def build_parser() -> Parser:
    from gkdsl import __version__

    p = Parser(prog="gkdsl", description="Compile and analyse robot task Petri nets.")
    p.add_argument("--version", action="version", version=f"gkdsl {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=Parser)
    for command in COMMANDS:
        command.register(sub)
    return p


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
        emit([placed(d, args_list) for d in exc.diagnostics], sources)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("gkdsl: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except RecursionError:
        emit([Diagnostic("GK007", "the spec nests sub-tasks too deeply to expand "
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
