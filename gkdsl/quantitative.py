"""The quantitative commands: analyze, simulate, sweep (registered by gkdsl.commands)."""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path

from gkdsl.commands import EXIT_OK, _positive_int, add_set_flag, argv_span, load_net
from gkdsl.diagnostics import SourceCache
from gkdsl.net import Net


def default_measures(unit: object, net: Net) -> list[str]:
    """For a spec: reaching each terminal and reward condition, and its mean time."""
    from gkdsl import ir
    from gkdsl.pipeline import Unit

    if not isinstance(unit, Unit) or unit.spec is None:
        return []
    conditions = [*unit.spec.terminals, *(r.condition for r in unit.spec.rewards)]
    texts = list(dict.fromkeys(ir.describe(c) for c in conditions))
    return [m for text in texts for m in (f"P(ever {text})", f"time(ever {text})")]


def _analyze(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl import analyze as analysis
    from gkdsl.measures import parse_measure

    net, unit = load_net(args.target, args.root, sources, args.werror, args.set)
    texts = args.measure or default_measures(unit, net)
    measures = [parse_measure(net, text, argv_span(text)) for text in texts]
    report = analysis.analyze(net, str(args.target), measures, args.time or (),
                              args.max_states)
    if args.format == "json":
        print(json.dumps(analysis.to_json(report), indent=2))
    else:
        print(analysis.render_text(report), end="")
    return EXIT_OK


def _horizon(text: str) -> float:
    value = _time_value(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"a horizon must be a positive time, got {text}")
    return value


def _runs(text: str) -> int:
    value = _positive_int(text)
    if value < 2:
        raise argparse.ArgumentTypeError("a confidence interval needs at least 2 runs")
    return value


def _runs_or_none(text: str) -> int:
    return 0 if text.strip() == "0" else _runs(text)


def _time_value(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a time") from None
    if not (value >= 0 and value != float("inf")):
        raise argparse.ArgumentTypeError(f"a time must be finite and >= 0, got {text}")
    return value


def target_arguments(c: argparse.ArgumentParser) -> None:
    c.add_argument("target", type=Path, help="a .gk spec or a PNML file (PIPE or ISO)")
    c.add_argument("--root", help="task to build instead of the spec's root")
    c.add_argument("--max-states", type=_positive_int, default=10_000_000,
                   help="stop with exit 2 past this many markings (default 10,000,000)")
    c.add_argument("--werror", action="store_true", help="treat spec warnings as errors")
    add_set_flag(c)


def _add_analyze(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    c = sub.add_parser("analyze", help="exact steady-state, transient and reachability "
                       "measures of the full GSPN")
    target_arguments(c)
    c.add_argument("--measure", action="append", metavar="M",
                   help="P(ever C), time(ever C), P(C), P(C at T), P(C within T), E(place), "
                   "X(transition); repeatable (default: the spec's terminal and reward "
                   "conditions)")
    c.add_argument("--time", type=_time_value, nargs="+", metavar="T",
                   help="also give P(C at T) for each condition at these times")
    c.add_argument("--format", choices=["text", "json"], default="text")


# -- simulate -------------------------------------------------------------------------
def _simulate(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl.measures import parse_measure
    from gkdsl.simulate import simulate
    from gkdsl.simulation import DEFAULT_HORIZON, estimate

    net, unit = load_net(args.target, args.root, sources, args.werror, args.set)
    texts = args.measure or default_measures(unit, net)[::2]
    measures = [parse_measure(net, text, argv_span(text)) for text in texts]
    horizon = args.horizon or DEFAULT_HORIZON
    estimates = estimate(net, measures, args.runs, args.seed, horizon)
    whole = simulate(net, args.runs, horizon, args.seed, warmup=horizon / 2)
    if args.format == "json":
        print(json.dumps({
            "target": str(args.target), "net": net.name, "runs": args.runs,
            "seed": args.seed, "horizon": horizon, "firings": whole.firings,
            "measures": {m.text: _estimate_json(e) for m, e in zip(measures, estimates,
                                                                   strict=True)},
            "expected_tokens": {p.id: _estimate_json(e)
                                for p, e in zip(net.places, whole.tokens, strict=True)},
            "throughput": {t.id: _estimate_json(e)
                           for t, e in zip(net.transitions, whole.throughput, strict=True)},
        }, indent=2))
        return EXIT_OK
    print(f"{args.target}: net {net.name}: {args.runs:,} runs to time {horizon:g}, "
          f"seed {args.seed}, 95% confidence intervals")
    for m, e in zip(measures, estimates, strict=True):
        print(f"  {m.text} = {e.mean:.6g}  [{e.low:.6g}, {e.high:.6g}]")
    return EXIT_OK


def _estimate_json(e: object) -> dict[str, float | None]:
    """Strict JSON: a figure simulation cannot give is null, not NaN."""
    from gkdsl.simulate import Estimate

    assert isinstance(e, Estimate)
    return {k: (v if math.isfinite(v) else None) for k, v in
            (("mean", e.mean), ("low", e.low), ("high", e.high))}


def _add_simulate(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    c = sub.add_parser("simulate", help="Monte Carlo token game with confidence intervals")
    target_arguments(c)
    c.add_argument("--runs", type=_runs, default=1000, help="runs, at least 2 (default 1000)")
    c.add_argument("--seed", type=int, default=1, help="random seed (default 1)")
    c.add_argument("--horizon", type=_horizon, default=None,
                   help="simulated time per run (default 1000)")
    c.add_argument("--measure", action="append", metavar="M", help="as for analyze")
    c.add_argument("--format", choices=["text", "json"], default="text")


# -- sweep --------------------------------------------------------------------------
def _weight_range(text: str) -> tuple[float, ...]:
    from gkdsl.sweep import parse_range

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


def _sweep(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl.analyze import ExactModel
    from gkdsl.commands import _cli_error
    from gkdsl.diagnostics import GkError
    from gkdsl.measures import parse_measure
    from gkdsl.output import write_all
    from gkdsl.sweep import SweepRow, options_of, plot_png, to_csv, weights_at, with_choice_weights

    net, unit = load_net(args.target, args.root, sources, args.werror, args.set)
    options = options_of(net, args.choice)
    swept = args.option or next(iter(options))
    fixed = dict(args.fix or ())
    for name in (swept, *fixed):
        if name not in options:
            raise GkError(_cli_error(f"choice point {args.choice} has no option '{name}' "
                                     f"(options: {', '.join(options)})", name, "GK101"))
    texts = args.measure or default_measures(unit, net)[::2]
    measures = [parse_measure(net, text, argv_span(text)) for text in texts]
    from gkdsl.simulation import within_horizon

    horizon_measures = [within_horizon(m, args.horizon) for m in measures]
    rows = []
    for w in args.weights:
        weights = weights_at(options, swept, w, fixed)
        if any(v < -1e-12 for v in weights.values()):
            raise GkError(_cli_error(f"the fixed weights leave {1 - w - sum(fixed.values()):g} "
                                     f"for the other options at {swept}={w:g}", "--fix"))
        point = with_choice_weights(net, args.choice, weights)
        model = ExactModel(point, args.max_states)
        exact = tuple(model.value(m).value for m in measures)
        simulated = _simulated(point, measures, args) if args.runs else ()
        within = tuple(model.value(h).value if h is not None else None
                       for h in horizon_measures) if args.runs else ()
        rows.append(SweepRow(w, tuple(weights.items()), exact, simulated, within))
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
    write_all(files)
    print(text, end="")
    return EXIT_OK


def _simulated(net: Net, measures: list, args: argparse.Namespace  # type: ignore[type-arg]
               ) -> tuple[tuple[float, float, float], ...]:
    from gkdsl.simulation import estimate

    return tuple((e.mean, e.low, e.high)
                 for e in estimate(net, measures, args.runs, args.seed, args.horizon))


def _add_sweep(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    c = sub.add_parser("sweep", help="vary the weights of one choice point; measures exactly "
                       "and by simulation, as CSV (and a PNG plot with the plot extra)")
    target_arguments(c)
    c.add_argument("--choice", required=True, help="the choice point, as named in the spec")
    c.add_argument("--option", help="the option whose weight is swept (default: the first)")
    c.add_argument("--weights", type=_weight_range, default=_weight_range("0:1:0.1"),
                   help="start:stop:step or a list (default 0:1:0.1)")
    c.add_argument("--fix", type=_fixed_weight, action="append", metavar="OPTION=W",
                   help="hold another option's weight fixed (e.g. Back=0)")
    c.add_argument("--measure", action="append", metavar="M",
                   help="as for analyze (default: P(ever C) for the spec's terminal and "
                   "reward conditions)")
    c.add_argument("--runs", type=_runs_or_none, default=1000,
                   help="simulation runs per point (at least 2), 0 for exact figures only "
                   "(default 1000)")
    c.add_argument("--seed", type=int, default=1, help="simulation seed (default 1)")
    c.add_argument("--horizon", type=_horizon, default=None,
                   help="simulated time per run (default 1000)")
    c.add_argument("-o", "--output", type=Path, help="write the CSV here too")
    c.add_argument("--plot", type=Path, help="write a PNG plot here (needs matplotlib)")


HANDLERS: dict[str, Callable[[argparse.Namespace, SourceCache], int]] = {
    "analyze": _analyze,
    "simulate": _simulate,
    "sweep": _sweep,
}


def add_commands(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    _add_analyze(sub)
    _add_simulate(sub)
    _add_sweep(sub)
