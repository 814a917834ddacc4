"""gkdsl explain: what a diagnostic code means, or the table of every code."""

from __future__ import annotations

import argparse

from gkdsl.cli.common import EXIT_OK, Parser, SubParsers, flag_diagnostic
from gkdsl.source.diagnostics import CODES, GkError, SourceCache, explain


def register(sub: SubParsers) -> None:
    e = sub.add_parser("explain", help="explain a diagnostic code")
    e.add_argument("code", nargs="?")
    e.set_defaults(handler=run)


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    if args.code is None:
        for c in CODES.values():
            print(f"{c.code}  {c.severity.value:<7}  {c.title}")
        return EXIT_OK
    if args.code.upper() not in CODES:
        raise GkError(flag_diagnostic(f"unknown diagnostic code '{args.code}' "
                                      "(`gkdsl explain` lists them)", Parser.argv, args.code,
                                      code="GK005"))
    print(explain(args.code), end="")
    return EXIT_OK
