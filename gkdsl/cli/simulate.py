"""gkdsl simulate: the Monte Carlo token game, with 95% confidence intervals."""

from __future__ import annotations

import argparse
import math

from gkdsl.cli.common import (
    EXIT_OK,
    SubParsers,
    add_target_arguments,
    add_worker_flags,
    argv_span,
    default_measures,
    horizon,
    load_net,
    runs_of,
    seed,
    workers_of,
)
from gkdsl.cli.output import dumps as strict_json
from gkdsl.source.diagnostics import SourceCache


def register(sub: SubParsers) -> None:
    c = sub.add_parser("simulate", help="Monte Carlo token game with confidence intervals")
    add_target_arguments(c)
    c.add_argument("--runs", type=runs_of, default=1000, help="runs, at least 2 (default 1000)")
    c.add_argument("--seed", type=seed, default=1, help="random seed (default 1)")
    c.add_argument("--horizon", type=horizon, default=None,
                   help="simulated time per run (default 1000)")
    c.add_argument("--measure", action="append", metavar="M", help="as for analyze")
    c.add_argument("--format", choices=["text", "json"], default="text")
    add_worker_flags(c, "batches of runs")
    c.set_defaults(handler=run)


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl.analysis.quantitative.estimate import DEFAULT_HORIZON, estimate
    from gkdsl.analysis.quantitative.measures import parse_measure
    from gkdsl.analysis.quantitative.tokengame import simulate

    net, unit = load_net(args.target, args.root, sources, args.werror, args.set,
                          args.import_path, args.robot)
    texts = args.measure or default_measures(unit, net)[::2]
    measures = [parse_measure(net, text, argv_span(text)) for text in texts]
    until = args.horizon or DEFAULT_HORIZON
    workers = workers_of(args)
    estimates = estimate(net, measures, args.runs, args.seed, until, workers)
    whole = simulate(net, args.runs, until, args.seed, warmup=until / 2, workers=workers)
    if args.format == "json":
        print(strict_json({
            "target": str(args.target), "net": net.name, "runs": args.runs,
            "seed": args.seed, "horizon": until, "firings": whole.firings,
            "measures": {m.text: _estimate_json(e) for m, e in zip(measures, estimates,
                                                                   strict=True)},
            "expected_tokens": {p.id: _estimate_json(e)
                                for p, e in zip(net.places, whole.tokens, strict=True)},
            "throughput": {t.id: _estimate_json(e)
                           for t, e in zip(net.transitions, whole.throughput, strict=True)},
        }))
        return EXIT_OK
    print(f"{args.target}: net {net.name}: {args.runs:,} runs to time {until:g}, "
          f"seed {args.seed}, 95% confidence intervals")
    for m, e in zip(measures, estimates, strict=True):
        print(f"  {m.text} = {e.mean:.6g}  [{e.low:.6g}, {e.high:.6g}]")
    return EXIT_OK


def _estimate_json(e: object) -> dict[str, float | None]:
    """Strict JSON: a figure simulation cannot give is null, not NaN."""
    from gkdsl.analysis.quantitative.tokengame import Estimate

    assert isinstance(e, Estimate)
    return {k: (v if math.isfinite(v) else None) for k, v in
            (("mean", e.mean), ("low", e.low), ("high", e.high))}
