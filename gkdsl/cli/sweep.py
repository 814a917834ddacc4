"""gkdsl sweep: vary the weights of one choice point, measured exactly and by simulation."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from gkdsl.cli.common import (
    EXIT_OK,
    SubParsers,
    add_target_arguments,
    add_worker_flags,
    argv_span,
    cli_error,
    default_measures,
    horizon,
    inputs_of,
    load_net,
    runs_of,
    seed,
    workers_of,
)
from gkdsl.source.diagnostics import GkError, SourceCache


def _weight_range(text: str) -> tuple[float, ...]:
    from gkdsl.analysis.quantitative.sweep import parse_range

    try:
        return parse_range(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _fixed_weight(text: str) -> tuple[str, float]:
    name, _, value = text.partition("=")
    try:
        weight = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not OPTION=WEIGHT") from None
    if not name or not 0 <= weight <= 1:
        raise argparse.ArgumentTypeError(f"'{text}' is not OPTION=WEIGHT with 0 <= WEIGHT <= 1")
    return name, weight


def _runs_or_none(text: str) -> int:
    return 0 if text.strip() == "0" else runs_of(text)


def register(sub: SubParsers) -> None:
    c = sub.add_parser("sweep", help="vary the weights of one choice point; measures exactly "
                       "and by simulation, as CSV (and a PNG plot with the plot extra)")
    add_target_arguments(c)
    c.add_argument("--choice", required=True, help="the choice point, as named in the spec")
    c.add_argument("--option", help="the option whose weight is swept (default: the first)")
    c.add_argument("--weights", type=_weight_range, default="0:1:0.1",
                   help="start:stop:step or a list (default 0:1:0.1)")
    c.add_argument("--fix", type=_fixed_weight, action="append", metavar="OPTION=W",
                   help="hold another option's weight fixed (e.g. Back=0)")
    c.add_argument("--measure", action="append", metavar="M",
                   help="as for analyze (default: P(ever C) for the spec's terminal and "
                   "reward conditions)")
    c.add_argument("--runs", type=_runs_or_none, default=1000,
                   help="simulation runs per point (at least 2), 0 for exact figures only "
                   "(default 1000)")
    c.add_argument("--seed", type=seed, default=1, help="simulation seed (default 1)")
    c.add_argument("--horizon", type=horizon, default=None,
                   help="simulated time per run (default 1000)")
    c.add_argument("-o", "--output", type=Path, help="write the CSV here too")
    c.add_argument("--plot", type=Path, help="write a PNG plot here (needs matplotlib)")
    add_worker_flags(c, "points of the sweep")
    c.set_defaults(handler=run)


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl.analysis.quantitative.estimate import within_horizon
    from gkdsl.analysis.quantitative.measures import parse_measure
    from gkdsl.analysis.quantitative.sweep import (
        SweepPoint,
        measure_points,
        options_of,
        plot_png,
        to_csv,
        with_choice_weights,
    )
    from gkdsl.cli.output import write_all

    net, unit = load_net(args.target, args.root, sources, args.werror, args.set,
                          args.import_path, args.robot)
    options = options_of(net, args.choice)
    swept = args.option or next(iter(options))
    fixed = dict(args.fix or ())
    for name in (swept, *fixed):
        if name not in options:
            raise GkError(cli_error(f"choice point {args.choice} has no option '{name}' "
                                    f"(options: {', '.join(options)})", name, "GK101"))
    _check_fixed(args, options, swept, fixed)
    texts = args.measure or default_measures(unit, net)[::2]
    measures = [parse_measure(net, text, argv_span(text)) for text in texts]
    horizon_measures = [within_horizon(m, args.horizon) for m in measures]
    # Every point is checked before the first is analysed: a bad one fails at once.
    points = []
    for w in args.weights:
        weights = _point_weights(args, options, swept, w, fixed)
        points.append(SweepPoint(w, tuple(weights.items()),
                                 with_choice_weights(net, args.choice, weights),
                                 tuple(measures), tuple(horizon_measures), args.max_states,
                                 args.runs, args.seed, args.horizon))
    rows = measure_points(points, workers_of(args))
    text = to_csv(args.choice, swept, [m.text for m in measures], rows)
    files: dict[Path, str | bytes] = {}
    if args.output is not None:
        files[args.output] = text
    if args.plot is not None:
        png = plot_png(args.choice, swept, [m.text for m in measures], rows)
        if png is None:
            print("gkdsl: no plot: matplotlib is not installed (pip install 'gkdsl[plot]')",
                  file=sys.stderr)
        else:
            files[args.plot] = png
    write_all(files, inputs_of(sources, args.target),
              {path: str(path) for path in files})
    print(text, end="")
    return EXIT_OK


def _check_fixed(args: argparse.Namespace, options: dict[str, float], swept: str,
                 fixed: dict[str, float]) -> None:
    """--fix weights are shares of 1: together they must leave room for the swept one."""
    if swept in fixed:
        raise GkError(cli_error(f"--fix holds {swept}, the option being swept", swept))
    total = math.fsum(fixed.values())
    if total > 1 + 1e-12:
        raise GkError(cli_error(f"the --fix weights sum to {total:g}, more than 1", "--fix"))


def _point_weights(args: argparse.Namespace, options: dict[str, float], swept: str,
                   w: float, fixed: dict[str, float]) -> dict[str, float]:
    from gkdsl.analysis.quantitative.sweep import weights_at

    weights = weights_at(options, swept, w, fixed)
    if any(v < -1e-12 for v in weights.values()):
        raise GkError(cli_error(f"the fixed weights leave {1 - w - sum(fixed.values()):g} "
                                f"for the other options at {swept}={w:g}", "--fix"))
    if not any(v > 0 for v in weights.values()):
        raise GkError(cli_error(f"at {swept}={w:g} every option of {args.choice} has "
                                "weight 0: the choice could not be made", "--weights"))
    return weights

