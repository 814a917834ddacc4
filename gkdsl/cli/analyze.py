"""gkdsl analyze: exact steady-state, transient and reachability measures of the full GSPN."""

from __future__ import annotations

import argparse

from gkdsl.cli.common import (
    EXIT_OK,
    SubParsers,
    add_target_arguments,
    argv_span,
    default_measures,
    load_net,
    time_value,
)
from gkdsl.cli.output import dumps as strict_json
from gkdsl.source.diagnostics import SourceCache


def register(sub: SubParsers) -> None:
    c = sub.add_parser("analyze", help="exact steady-state, transient and reachability "
                       "measures of the full GSPN")
    add_target_arguments(c)
    c.add_argument("--measure", action="append", metavar="M",
                   help="P(ever C), time(ever C), P(C), P(C at T), P(C within T), E(place), "
                   "X(transition); repeatable (default: the spec's terminal and reward "
                   "conditions)")
    c.add_argument("--time", type=time_value, nargs="+", metavar="T",
                   help="also give P(C at T) for each condition at these times")
    c.add_argument("--format", choices=["text", "json"], default="text")
    c.set_defaults(handler=run)


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl.analysis.quantitative import exact as analysis
    from gkdsl.analysis.quantitative.measures import parse_measure

    net, unit = load_net(args.target, args.root, sources, args.werror, args.set,
                          args.import_path, args.robot)
    texts = args.measure or default_measures(unit, net)
    measures = [parse_measure(net, text, argv_span(text)) for text in texts]
    report = analysis.analyze(net, str(args.target), measures, args.time or (),
                              args.max_states)
    if args.format == "json":
        print(strict_json(analysis.to_json(report)))
    else:
        print(analysis.render_text(report), end="")
    return EXIT_OK
