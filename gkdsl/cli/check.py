"""gkdsl check: prove boundedness, liveness, deadlock freedom and declared properties."""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

from gkdsl.analysis.graph import NetProperty, PropertyKind, Semantics
from gkdsl.cli.common import (
    EXIT_BAD_INPUT,
    EXIT_FAILED,
    EXIT_OK,
    SubParsers,
    add_import_path,
    add_max_states,
    add_robot,
    add_root,
    add_set_flag,
    bound,
    file_name,
    flag_condition,
    inputs_of,
    load_net,
    reuse_freed_memory,
)
from gkdsl.cli.output import dumps as strict_json
from gkdsl.source.diagnostics import GkError, SourceCache

if TYPE_CHECKING:
    from gkdsl.analysis.qualitative.check import CheckReport
    from gkdsl.net.model import Net


def register(sub: SubParsers) -> None:
    c = sub.add_parser("check", help="prove boundedness, liveness, deadlock freedom and "
                       "declared properties on the full net")
    c.add_argument("targets", type=file_name, nargs="+", metavar="TARGET",
                   help="a .gk spec or a PNML file (PIPE or ISO); several are checked in turn")
    add_root(c)
    add_robot(c)
    add_set_flag(c)
    add_import_path(c)
    c.add_argument("--semantics", choices=[s.value for s in Semantics], default="gspn",
                   help="gspn: immediate transitions first (default); pt: plain firing")
    add_max_states(c)
    c.add_argument("--format", choices=["text", "json"], default="text")
    c.add_argument("--junit", type=Path, help="also write a JUnit XML report here")
    c.add_argument("--werror", action="store_true", help="treat spec warnings as errors")
    g = c.add_argument_group("properties to check besides those the spec declares")
    g.add_argument("--safe", action="store_true")
    g.add_argument("--bounded", type=bound, metavar="K")
    g.add_argument("--live", action="store_true")
    g.add_argument("--quasi-live", action="store_true")
    g.add_argument("--deadlock-free", action="store_true")
    g.add_argument("--reversible", action="store_true")
    g.add_argument("--always", action="append", metavar="COND")
    g.add_argument("--never", action="append", metavar="COND")
    g.add_argument("--reachable", action="append", metavar="COND")
    g.add_argument("--terminal", action="append", metavar="COND",
                   help="dead markings satisfying COND are intended ends, not deadlocks")
    c.set_defaults(handler=run)


def _flag_properties(args: argparse.Namespace, net: Net) -> tuple[NetProperty, ...]:
    props: list[NetProperty] = []
    for flag, kind in (("safe", PropertyKind.SAFE), ("live", PropertyKind.LIVE),
                       ("quasi_live", PropertyKind.QUASI_LIVE),
                       ("deadlock_free", PropertyKind.DEADLOCK_FREE),
                       ("reversible", PropertyKind.REVERSIBLE)):
        if getattr(args, flag):
            props.append(NetProperty(f"{kind.value} (--{flag.replace('_', '-')})", kind))
    if args.bounded is not None:
        props.append(NetProperty(f"bounded {args.bounded} (--bounded)", PropertyKind.BOUNDED,
                                 bound=args.bounded))
    for kind in (PropertyKind.ALWAYS, PropertyKind.NEVER, PropertyKind.REACHABLE):
        for text in getattr(args, kind.value) or ():
            props.append(NetProperty(f"{kind.value} {text} (--{kind.value})", kind,
                                     condition=flag_condition(net, text)))
    return tuple(props)


class _Progress:
    """States, edges and states/s on a terminal; silent when stderr is not one."""

    def __init__(self) -> None:
        self.started = time.perf_counter()
        self.shown = False
        self.of = ""  # what the P-invariant bounds say, once known

    def __call__(self, states: int, edges: int) -> None:
        rate = states / max(time.perf_counter() - self.started, 1e-9)
        print(f"\rexploring: {states:,} states{self.of}, {edges:,} edges, {rate:,.0f} "
              "states/s ", end="", file=sys.stderr, flush=True)
        self.shown = True

    def done(self) -> None:
        if self.shown:
            print("\r\033[K", end="", file=sys.stderr, flush=True)


def _estimate_heard(progress: _Progress | None, max_states: int
                    ) -> Callable[[int | None], None]:
    """What check says of the bound before exploring, on the progress line: whether
    the run fits --max-states. Never a warning: the bound is loose by orders of
    magnitude on compiled specs (predicate pairs multiply: the team spec's bound is
    2e16 for 575,141 markings), so a warning would cry wolf on nets that fit."""
    from gkdsl.analysis.qualitative.check import big_number

    def heard(bound: int | None) -> None:
        if progress is not None and bound is not None:
            fits = "fits" if bound <= max_states else "may exceed"
            progress.of = f" (at most {big_number(bound)}: {fits} --max-states)"

    return heard


def _check_one(target_path: Path, args: argparse.Namespace, sources: SourceCache
               ) -> CheckReport:
    from gkdsl.analysis.qualitative import check as checking

    net, unit = load_net(target_path, args.root, sources, args.werror, args.set,
                         args.import_path, args.robot)
    if isinstance(unit, Path):
        target = checking.target_from_net(net, str(target_path))
    else:
        spec = getattr(unit, "spec", None)  # a compiled Unit (its import is for specs)
        assert spec is not None
        target = checking.target_from_spec(spec, net)
    terminals = tuple(flag_condition(net, t) for t in args.terminal or ())
    target = replace(target, properties=target.properties + _flag_properties(args, net),
                     terminals=target.terminals + terminals)
    progress = _Progress() if sys.stderr.isatty() else None
    heard = _estimate_heard(progress, args.max_states)
    reuse_freed_memory()
    try:
        return checking.run_check(target, Semantics(args.semantics), args.max_states, progress,
                                  heard)
    finally:
        if progress is not None:
            progress.done()


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    """Check every target; bad input in one is reported and the others still run."""
    from gkdsl.analysis.qualitative import check as checking
    from gkdsl.cli.output import json_errors, write_all
    from gkdsl.source.diagnostics import emit

    reports: list[CheckReport] = []
    documents: list[object] = []  # for --format json: each report, or the target's error
    bad_input = False
    for target_path in args.targets:
        try:
            reports.append(_check_one(target_path, args, sources))
            documents.append(checking.to_json(reports[-1]))
        except GkError as exc:
            if len(args.targets) == 1:
                raise
            emit(exc.diagnostics, sources)
            documents.append({"target": str(target_path), **json.loads(
                json_errors(list(exc.diagnostics)))})
            bad_input = True
    if args.junit is not None:
        write_all({args.junit: checking.junit_xml(reports)},
                  inputs_of(sources, *args.targets), {args.junit: str(args.junit)})
    if args.format == "json":
        print(strict_json(documents[0] if len(args.targets) == 1 else documents))
    else:
        print("\n".join(checking.render_text(r) for r in reports), end="")
    if bad_input:
        return EXIT_BAD_INPUT
    return EXIT_OK if all(r.ok for r in reports) else EXIT_FAILED
