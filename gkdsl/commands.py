"""The analysis commands (check, analyze, simulate, sweep, learn), wired to the CLI."""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from gkdsl.diagnostics import Diagnostic, GkError, SourceCache
from gkdsl.graph import Condition, NetProperty, PropertyKind, Semantics
from gkdsl.net import Net
from gkdsl.source import Span

if TYPE_CHECKING:
    from gkdsl.check import CheckReport

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
COMMAND_LINE = "<command line>"


def _positive_int(text: str) -> int:
    try:
        value = int(text.replace("_", ""))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {text}")
    return value


def _bound(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"a bound must be >= 0, got {text}")
    return value


# -- targets: a spec or a PNML file ---------------------------------------------
def load_net(target: Path, root: str | None, sources: SourceCache,
             werror: bool = False, constants: Sequence[tuple[str, float]] = ()
             ) -> tuple[Net, object]:
    """The full net of TARGET and, for a spec, the compiled unit (else the path)."""
    from gkdsl.pipeline import ANALYSE, compile_spec
    from gkdsl.pnml_read import read_pnml

    if target.suffix == ".gk":
        unit = compile_spec(target, root, sources, constants, ANALYSE)
        for w in unit.warnings:
            from gkdsl.diagnostics import render
            print(render(w, sources), file=sys.stderr)
        if werror and unit.warnings:
            raise GkError(Diagnostic("GK004", f"{len(unit.warnings)} warning(s) treated as "
                                     "errors (--werror)"))
        assert unit.net is not None
        return unit.net, unit
    if root is not None:
        raise GkError(_cli_error("--root applies to .gk specs, not to PNML files", "--root"))
    if constants:
        raise GkError(_cli_error("--set applies to .gk specs, not to PNML files", "--set"))
    return read_pnml(target), target


def constant_setting(text: str) -> tuple[str, float]:
    """NAME=VALUE for --set."""
    name, sep, value = text.partition("=")
    try:
        number = float(value)
    except ValueError:
        number = math.nan
    if not sep or not name.strip() or not math.isfinite(number):
        raise argparse.ArgumentTypeError(f"'{text}' is not NAME=NUMBER")
    return name.strip(), number


def add_set_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--set", type=constant_setting, action="append", default=[],
                        metavar="NAME=VALUE",
                        help="override a `const` of the spec (repeatable), e.g. --set shot=0.5")


def _cli_error(message: str, culprit: str | None = None, code: str = "GK004") -> Diagnostic:
    return Diagnostic(code, message, argv_span(culprit) if culprit else None)


def _argv() -> list[str]:
    from gkdsl.cli import _Parser
    return _Parser.argv


def _flag_condition(net: Net, text: str) -> Condition:
    """'X, not Y' from a flag, over predicate names, place ids or place labels."""
    from gkdsl.measures import condition_of

    return condition_of(net, text, argv_span(text))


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
                                     condition=_flag_condition(net, text)))
    return tuple(props)


# -- check ----------------------------------------------------------------------
class _Progress:
    """States, edges and states/s on a terminal; silent when stderr is not one."""

    def __init__(self) -> None:
        self.started = time.perf_counter()
        self.shown = False

    def __call__(self, states: int, edges: int) -> None:
        rate = states / max(time.perf_counter() - self.started, 1e-9)
        print(f"\rexploring: {states:,} states, {edges:,} edges, {rate:,.0f} states/s ",
              end="", file=sys.stderr, flush=True)
        self.shown = True

    def done(self) -> None:
        if self.shown:
            print("\r\033[K", end="", file=sys.stderr, flush=True)


def _check_one(target_path: Path, args: argparse.Namespace, sources: SourceCache
               ) -> CheckReport:
    from dataclasses import replace

    from gkdsl import check as checking

    net, unit = load_net(target_path, args.root, sources, args.werror, args.set)
    if isinstance(unit, Path):
        target = checking.target_from_net(net, str(target_path))
    else:
        from gkdsl.pipeline import Unit
        assert isinstance(unit, Unit) and unit.spec is not None
        target = checking.target_from_spec(unit.spec, net)
    terminals = tuple(_flag_condition(net, t) for t in args.terminal or ())
    target = replace(target, properties=target.properties + _flag_properties(args, net),
                     terminals=target.terminals + terminals)
    progress = _Progress() if sys.stderr.isatty() else None
    try:
        return checking.run_check(target, Semantics(args.semantics), args.max_states, progress)
    finally:
        if progress is not None:
            progress.done()


def _check(args: argparse.Namespace, sources: SourceCache) -> int:
    """Check every target; bad input in one is reported and the others still run."""
    from gkdsl import check as checking
    from gkdsl.diagnostics import emit
    from gkdsl.output import write_all

    reports: list[CheckReport] = []
    bad_input = False
    for target_path in args.targets:
        try:
            reports.append(_check_one(target_path, args, sources))
        except GkError as exc:
            if len(args.targets) == 1:
                raise
            emit(exc.diagnostics, sources)
            bad_input = True
    if args.junit is not None:
        write_all({args.junit: checking.junit_xml(reports)})
    if args.format == "json":
        documents = [checking.to_json(r) for r in reports]
        print(json.dumps(documents[0] if len(args.targets) == 1 else documents, indent=2))
    else:
        print("\n".join(checking.render_text(r) for r in reports), end="")
    if bad_input:
        return EXIT_BAD_INPUT
    return EXIT_OK if all(r.ok for r in reports) else EXIT_FAILED


def _add_check(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    c = sub.add_parser("check", help="prove boundedness, liveness, deadlock freedom and "
                       "declared properties on the full net")
    c.add_argument("targets", type=Path, nargs="+", metavar="TARGET",
                   help="a .gk spec or a PNML file (PIPE or ISO); several are checked in turn")
    c.add_argument("--root", help="task to build instead of the spec's root")
    add_set_flag(c)
    c.add_argument("--semantics", choices=[s.value for s in Semantics], default="gspn",
                   help="gspn: immediate transitions first (default); pt: plain firing")
    c.add_argument("--max-states", type=_positive_int, default=10_000_000,
                   help="stop with exit 2 past this many markings (default 10,000,000)")
    c.add_argument("--format", choices=["text", "json"], default="text")
    c.add_argument("--junit", type=Path, help="also write a JUnit XML report here")
    c.add_argument("--werror", action="store_true", help="treat spec warnings as errors")
    g = c.add_argument_group("properties to check besides those the spec declares")
    g.add_argument("--safe", action="store_true")
    g.add_argument("--bounded", type=_bound, metavar="K")
    g.add_argument("--live", action="store_true")
    g.add_argument("--quasi-live", action="store_true")
    g.add_argument("--deadlock-free", action="store_true")
    g.add_argument("--reversible", action="store_true")
    g.add_argument("--always", action="append", metavar="COND")
    g.add_argument("--never", action="append", metavar="COND")
    g.add_argument("--reachable", action="append", metavar="COND")
    g.add_argument("--terminal", action="append", metavar="COND",
                   help="dead markings satisfying COND are intended ends, not deadlocks")


# -- learn ----------------------------------------------------------------------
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


def _learn(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl import learn
    from gkdsl.output import write_all
    from gkdsl.pipeline import parse_pass, resolve_pass, run

    if args.spec.suffix != ".gk":
        raise GkError(_cli_error("learn needs a .gk spec: rewards, terminal conditions and "
                                 "choice points are declared there", str(args.spec)))
    root = args.root
    if root is None:
        spec = run(args.spec, None, (parse_pass, resolve_pass), sources).spec
        assert spec is not None
        root = learn.default_root(spec)
    net, unit = load_net(args.spec, root, sources, args.werror, args.set)
    if args.reward:
        unit = _with_rewards(unit, args.reward)
    goal = None if args.goal is None else (_flag_condition(net, args.goal), args.goal)
    settings = learn.Settings(
        episodes=args.episodes, repeats=args.repeats, gamma=args.gamma, alpha=args.alpha,
        epsilon=args.epsilon, seed=args.seed, max_steps=args.max_steps,
        curve_every=args.curve_every, temperature=args.temperature, runs=args.runs,
        min_weight=args.min_weight)
    report = learn.learn_unit(unit, settings, learn.command_line(_argv()), goal,
                              args.max_states, args.output)
    if args.output is not None:
        assert report.spec_text is not None
        write_all({args.output: report.spec_text})
    if args.format == "json":
        print(json.dumps(learn.to_json(report), indent=2))
    else:
        print(learn.render_text(report), end="")
        if args.output is not None:
            print(f"  wrote {args.output}")
    return EXIT_OK


def _with_rewards(unit: object, texts: list[str]) -> object:
    """The unit with its spec's rewards replaced by --reward 'V when C' flags."""
    from dataclasses import replace

    from gkdsl import ir
    from gkdsl.pipeline import Unit

    assert isinstance(unit, Unit) and unit.spec is not None
    known = {p.name for p in unit.spec.predicates}
    rewards = []
    for text in texts:
        span = argv_span(text)
        value_text, sep, cond_text = text.partition(" when ")
        try:
            value = float(value_text)
        except ValueError:
            value = math.nan
        if not sep or not math.isfinite(value) or value == 0:
            raise GkError(_cli_error(f"--reward takes 'VALUE when CONDITION' with a nonzero "
                                     f"number, got '{text}'", text))
        literals = []
        for part in (p.strip() for p in cond_text.split(",")):
            name = part.removeprefix("not ").strip()
            if name not in known:
                raise GkError(_cli_error(f"no predicate named '{name}'", name, "GK101"))
            assert span is not None
            literals.append(ir.Literal(name, not part.startswith("not "), span))
        assert span is not None
        rewards.append(ir.Reward(value, tuple(literals), span))
    return replace(unit, spec=replace(unit.spec, rewards=tuple(rewards)))


def argv_span(text: str) -> Span | None:
    """Where ``text`` stands on the command line (its last occurrence), for carets."""
    line = " ".join(["gkdsl", *_argv()])
    col = line.rfind(text) + 1
    return Span(COMMAND_LINE, 1, col, 1, col + len(text)) if text and col > 0 else None


def _add_learn(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    from gkdsl import learn

    c = sub.add_parser("learn", help="learn choice weights by Q-learning on the decision MDP "
                       "of a task (GKQ_learning), beside the exact optimum")
    add_set_flag(c)
    c.add_argument("spec", type=Path, metavar="SPEC", help="a .gk spec with `reward` lines")
    c.add_argument("--root", help="task to learn on (default: the innermost task containing "
                   "every choice point, e.g. BallInterception for the goalkeeper)")
    c.add_argument("--episodes", type=_positive_int, default=learn.DEFAULT_EPISODES,
                   help=f"episodes per repeat (default {learn.DEFAULT_EPISODES:,})")
    c.add_argument("--repeats", type=_positive_int, default=learn.DEFAULT_REPEATS,
                   help=f"independent runs whose Q-tables are averaged "
                   f"(default {learn.DEFAULT_REPEATS})")
    c.add_argument("--gamma", type=_unit_interval(True, True), default=learn.DEFAULT_GAMMA,
                   help=f"discount per decision, in (0, 1) (default {learn.DEFAULT_GAMMA})")
    c.add_argument("--alpha", type=_unit_interval(True, False), default=learn.DEFAULT_ALPHA,
                   help=f"learning rate, in (0, 1]; 1 is equation (3) verbatim "
                   f"(default {learn.DEFAULT_ALPHA})")
    c.add_argument("--epsilon", type=_unit_interval(False, False),
                   default=learn.DEFAULT_EPSILON,
                   help=f"exploration: a random option with this probability "
                   f"(default {learn.DEFAULT_EPSILON})")
    c.add_argument("--seed", type=_bound, default=0, help="seed of every random stream "
                   "(default 0)")
    c.add_argument("--temperature", type=_positive_float,
                   help="write softmax weights at this temperature instead of 1 / "
                   f"{learn.MIN_WEIGHT:g}")
    c.add_argument("--max-steps", type=_positive_int, default=learn.DEFAULT_MAX_STEPS,
                   help=f"decisions per episode before it is cut "
                   f"(default {learn.DEFAULT_MAX_STEPS:,})")
    c.add_argument("--curve-every", type=_positive_int, default=learn.DEFAULT_CURVE_EVERY,
                   help=f"episodes between learning-curve points "
                   f"(default {learn.DEFAULT_CURVE_EVERY})")
    c.add_argument("--runs", type=_bound, default=learn.DEFAULT_RUNS,
                   help=f"simulated episodes per policy for the Monte Carlo check; 0: none "
                   f"(default {learn.DEFAULT_RUNS:,})")
    c.add_argument("--min-weight", type=_unit_interval(True, True), default=learn.MIN_WEIGHT,
                   help=f"weight written for options the policy never picks "
                   f"(default {learn.MIN_WEIGHT:g})")
    c.add_argument("--reward", action="append", metavar="'V when C'",
                   help="use these rewards instead of the spec's (repeatable), e.g. "
                   "--reward '100 when GKHasBall'")
    c.add_argument("--goal", metavar="COND", help="the outcome whose probability is "
                   "reported; ends episodes (default: the spec's first `terminal`)")
    c.add_argument("-o", "--output", type=Path, metavar="OUT.gk",
                   help="write the spec with the learned weights here")
    c.add_argument("--format", choices=["text", "json"], default="text")
    c.add_argument("--max-states", type=_positive_int, default=10_000_000,
                   help="stop with exit 2 past this many markings (default 10,000,000)")
    c.add_argument("--werror", action="store_true", help="treat spec warnings as errors")


HANDLERS: dict[str, Callable[[argparse.Namespace, SourceCache], int]] = {
    "check": _check, "learn": _learn}


def add_analysis_commands(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    from gkdsl import quantitative

    _add_check(sub)
    quantitative.add_commands(sub)
    HANDLERS.update(quantitative.HANDLERS)
    _add_learn(sub)
