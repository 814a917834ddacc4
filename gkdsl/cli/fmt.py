"""gkdsl fmt: rewrite specs in the canonical layout, or (--check) say which would change."""

from __future__ import annotations

import argparse
from pathlib import Path

from gkdsl.cli.common import (
    EXIT_BAD_INPUT,
    EXIT_FAILED,
    EXIT_OK,
    SubParsers,
    argv,
    file_name,
    placed,
)
from gkdsl.source.diagnostics import Diagnostic, GkError, SourceCache, emit


def register(sub: SubParsers) -> None:
    f = sub.add_parser("fmt", help="lay specs out canonically (indentation, one declaration "
                       "per line, aligned comments); comments are kept")
    f.add_argument("files", type=file_name, nargs="+", metavar="FILE", help=".gk files to format")
    f.add_argument("--check", action="store_true",
                   help="change nothing; name the files that would change and exit 1 if any")
    f.set_defaults(handler=run)


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    """Every file is formatted in memory first: one that does not parse means none is written."""
    from gkdsl.cli.output import write_all
    from gkdsl.language.format import format_text
    from gkdsl.language.parse import read_source

    changed: dict[Path, str] = {}
    problems: list[Diagnostic] = []
    for path in args.files:
        try:
            text = read_source(path, sources)
            formatted = format_text(text, str(path))
        except GkError as exc:
            problems.extend(exc.diagnostics)
            continue
        if formatted != text:
            changed[path] = formatted
    if problems:  # a file that cannot be read gets a caret under its argument
        emit([placed(d, argv()) for d in problems], sources)
        return EXIT_BAD_INPUT
    if args.check:
        for path in changed:
            print(f"would reformat {path}")
        return EXIT_FAILED if changed else EXIT_OK
    write_all(changed)
    for path in changed:
        print(f"reformatted {path}")
    return EXIT_OK
