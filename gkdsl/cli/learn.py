"""gkdsl learn: Q-learning of the choice weights (GKQ_learning), beside the exact optimum."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable
from pathlib import Path

from gkdsl.analysis.learning.settings import (
    DEFAULT_ALPHA,
    DEFAULT_CURVE_EVERY,
    DEFAULT_EPISODES,
    DEFAULT_EPSILON,
    DEFAULT_GAMMA,
    DEFAULT_MAX_STEPS,
    DEFAULT_REPEATS,
    DEFAULT_RUNS,
    MIN_WEIGHT,
    Settings,
)
from gkdsl.cli.common import (
    EXIT_OK,
    SubParsers,
    add_import_path,
    add_max_states,
    add_robot,
    add_root,
    add_set_flag,
    add_worker_flags,
    argv,
    argv_span,
    bound,
    cli_error,
    compile_target,
    file_name,
    flag_condition,
    inputs_of,
    load_net,
    positive_int,
    seed,
    without_worker_flags,
    workers_of,
)
from gkdsl.cli.output import dumps as strict_json
from gkdsl.source.diagnostics import GkError, SourceCache


def _unit_interval(low_open: bool, high_open: bool) -> Callable[[str], float]:
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
        low_ok = value > 0 if low_open else value >= 0
        high_ok = value < 1 if high_open else value <= 1
        if not (low_ok and high_ok):
            lo, hi = "(" if low_open else "[", ")" if high_open else "]"
            raise argparse.ArgumentTypeError(f"must be in {lo}0, 1{hi}, got {text}")
        return value
    return parse


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number") from None
    if not (value > 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"must be a positive number, got {text}")
    return value


def register(sub: SubParsers) -> None:
    c = sub.add_parser("learn", help="learn choice weights by Q-learning on the decision MDP "
                       "of a task (GKQ_learning), beside the exact optimum")
    add_set_flag(c)
    c.add_argument("spec", type=file_name, metavar="SPEC", help="a .gk spec with `reward` lines")
    add_root(c, "task to learn on (default: the innermost task containing every choice "
             "point, e.g. BallInterception for the goalkeeper)")
    add_robot(c, "of a team spec: learn this robot's choice points, with the world only "
              "(its own view)")
    add_import_path(c)
    c.add_argument("--episodes", type=positive_int, default=DEFAULT_EPISODES,
                   help=f"episodes per repeat (default {DEFAULT_EPISODES:,})")
    c.add_argument("--repeats", type=positive_int, default=DEFAULT_REPEATS,
                   help=f"independent runs whose Q-tables are averaged "
                   f"(default {DEFAULT_REPEATS})")
    c.add_argument("--gamma", type=_unit_interval(True, True), default=DEFAULT_GAMMA,
                   help=f"discount per decision, in (0, 1) (default {DEFAULT_GAMMA})")
    c.add_argument("--alpha", type=_unit_interval(True, False), default=DEFAULT_ALPHA,
                   help=f"learning rate, in (0, 1]; 1 is equation (3) verbatim "
                   f"(default {DEFAULT_ALPHA})")
    c.add_argument("--epsilon", type=_unit_interval(False, False),
                   default=DEFAULT_EPSILON,
                   help=f"exploration: a random option with this probability "
                   f"(default {DEFAULT_EPSILON})")
    c.add_argument("--seed", type=seed, default=0, help="seed of every random stream "
                   "(default 0)")
    c.add_argument("--temperature", type=_positive_float,
                   help="write softmax weights at this temperature instead of 1 / "
                   f"{MIN_WEIGHT:g}")
    c.add_argument("--max-steps", type=positive_int, default=DEFAULT_MAX_STEPS,
                   help=f"decisions per episode before it is cut "
                   f"(default {DEFAULT_MAX_STEPS:,})")
    c.add_argument("--curve-every", type=positive_int, default=DEFAULT_CURVE_EVERY,
                   help=f"episodes between learning-curve points "
                   f"(default {DEFAULT_CURVE_EVERY})")
    c.add_argument("--runs", type=bound, default=DEFAULT_RUNS,
                   help=f"simulated episodes per policy for the Monte Carlo check; 0: none "
                   f"(default {DEFAULT_RUNS:,})")
    c.add_argument("--min-weight", type=_unit_interval(True, True), default=MIN_WEIGHT,
                   help=f"weight written for options the policy never picks "
                   f"(default {MIN_WEIGHT:g})")
    c.add_argument("--reward", action="append", metavar="'V when C'",
                   help="use these rewards instead of the spec's (repeatable), e.g. "
                   "--reward '100 when GKHasBall'")
    c.add_argument("--goal", metavar="COND", help="the outcome whose probability is "
                   "reported; ends episodes (default: the spec's first `terminal`)")
    c.add_argument("-o", "--output", type=Path, metavar="OUT.gk",
                   help="write the spec with the learned weights here")
    c.add_argument("--format", choices=["text", "json"], default="text")
    c.add_argument("--list-markings", type=positive_int, metavar="N",
                   help="with --format json, list at most N decision markings in `policy` "
                   "(the most visited) and in `gap.states_differing` (the largest gaps); "
                   "default: all")
    add_max_states(c)
    add_worker_flags(c, "repeats")
    c.add_argument("--werror", action="store_true", help="treat spec warnings as errors")
    c.set_defaults(handler=run)


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    # numpy and scipy load only here, when learn actually runs
    from gkdsl.analysis.learning.report import render_text, to_json
    from gkdsl.analysis.learning.spec import default_root
    from gkdsl.analysis.learning.unit import command_line, learn_unit
    from gkdsl.cli.output import write_all
    from gkdsl.compile.pipeline import parse_pass, resolve_pass

    if args.spec.suffix != ".gk":
        raise GkError(cli_error("learn needs a .gk spec: rewards, terminal conditions and "
                                "choice points are declared there", str(args.spec)))
    root = args.root
    if root is None:
        spec = compile_target(args.spec, None, sources, search=args.import_path,
                              robot=args.robot, passes=(parse_pass, resolve_pass)).spec
        assert spec is not None
        # a team has no root: every robot's plan is in its net, every choice point learned
        root = None if spec.team is not None else default_root(spec)
    net, unit = load_net(args.spec, root, sources, args.werror, args.set,
                         args.import_path, args.robot)
    if args.reward:
        unit = _with_rewards(unit, args.reward)
    goal = None if args.goal is None else (flag_condition(net, args.goal), args.goal)
    settings = Settings(
        episodes=args.episodes, repeats=args.repeats, gamma=args.gamma, alpha=args.alpha,
        epsilon=args.epsilon, seed=args.seed, max_steps=args.max_steps,
        curve_every=args.curve_every, temperature=args.temperature, runs=args.runs,
        min_weight=args.min_weight)
    # The report and the written spec quote the command, less where it ran: they are
    # the same whatever the workers.
    report = learn_unit(unit, settings, command_line(without_worker_flags(argv())), goal,
                        args.max_states, args.output, workers_of(args))
    if args.output is not None:
        assert report.spec_text is not None
        write_all({args.output: report.spec_text}, inputs_of(sources, args.spec),
                  {args.output: str(args.output)})
    if args.format == "json":
        print(strict_json(to_json(report, args.list_markings)))
    else:
        print(render_text(report), end="")
        if args.output is not None:
            print(f"  wrote {args.output}")
    return EXIT_OK


def _with_rewards(unit: object, texts: list[str]) -> object:
    """The unit with its spec's rewards replaced by --reward 'V when C' flags."""
    from dataclasses import replace

    from gkdsl.compile.pipeline import Unit
    from gkdsl.language import ir

    assert isinstance(unit, Unit) and unit.spec is not None
    known = {p.name for p in unit.spec.predicates}
    from gkdsl.language.resolve import MAX_NUMBER  # here: every command pays a top import

    rewards = []
    for text in texts:
        span = argv_span(text)
        value_text, sep, cond_text = text.partition(" when ")
        try:
            value = float(value_text)
        except ValueError:
            value = math.nan
        if not sep or not math.isfinite(value) or value == 0 or abs(value) > MAX_NUMBER:
            raise GkError(cli_error(f"--reward takes 'VALUE when CONDITION' with a nonzero "
                                    f"number up to {MAX_NUMBER:g}, got '{text}'", text))
        literals = []
        for part in (p.strip() for p in cond_text.split(",")):
            name = part.removeprefix("not ").strip()
            if name not in known:
                raise GkError(cli_error(f"no predicate named '{name}'", name, "GK101"))
            assert span is not None
            literals.append(ir.Literal(name, not part.startswith("not "), span))
        assert span is not None
        rewards.append(ir.Reward(value, tuple(literals), span))
    return replace(unit, spec=replace(unit.spec, rewards=tuple(rewards)))
