"""``gkdsl learn`` on a compiled unit: the decision MDP of its task (:func:`unit_mdp`),
the whole run (:func:`learn`) and :func:`learn_unit`, everything the command does."""

from __future__ import annotations

import shlex
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from gkdsl.analysis.fanout import SERIAL, Workers
from gkdsl.analysis.graph import Condition
from gkdsl.analysis.learning.mdp import ChoicePoint, DecisionMDP, decision_mdp
from gkdsl.analysis.learning.montecarlo import simulate
from gkdsl.analysis.learning.optimum import solve_optimal
from gkdsl.analysis.learning.policy import Evaluation, deterministic, evaluate, greedy
from gkdsl.analysis.learning.projection import (
    learned_spec_text,
    project,
    reweighted,
    softmax_policy,
    weights_policy,
)
from gkdsl.analysis.learning.qlearning import Learning, q_learning
from gkdsl.analysis.learning.report import LearnReport, Row, header_lines
from gkdsl.analysis.learning.settings import Settings
from gkdsl.analysis.learning.spec import literal_condition
from gkdsl.analysis.quantitative.ctmc.reach import reach
from gkdsl.language import ir
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import error


def _p_goal_ctmc(mdp: DecisionMDP, net: Net, goal: Condition) -> float:
    """P(goal before any other end) by the ctmc package: the graph of ``net`` (the same
    markings and edges as the MDP's, maybe other weights) with every terminal and
    never-ending marking made dead (as the MDP ends episodes there), then ``reach``."""

    graph = mdp.graph if net is mdp.net else replace(mdp.graph, net=net)
    cut = ~mdp.ending[graph.src]
    cut_graph = replace(graph, src=graph.src[cut], dst=graph.dst[cut],
                        transition=graph.transition[cut], parent=None, parent_transition=None)
    return float(reach(cut_graph, goal).probability)


def learn(mdp: DecisionMDP, settings: Settings, *, spec: str, root: str, command: str,
          goal: Condition, build_seconds: float = 0.0, workers: Workers = SERIAL) -> LearnReport:
    """Learn (the repeats shared among ``workers``), solve exactly, evaluate every
    policy, project to weights."""
    learning = q_learning(mdp, settings, workers)
    optimum = solve_optimal(mdp, settings.gamma)
    learned = greedy(mdp, learning.q)
    gamma = settings.gamma
    policies = {
        "before": ("the spec's weights", mdp.spec_policy),
        "after": ("learned (greedy on the averaged Q-table)", deterministic(mdp, learned)),
        "optimal": ("optimal (policy iteration)", deterministic(mdp, optimum.chosen)),
    }
    soft = settings.temperature is not None
    proj_probs = (softmax_policy(mdp, learning.q, settings.temperature)
                  if settings.temperature is not None else policies["after"][1])
    projection = project(mdp, proj_probs, gamma, settings.min_weight, soft)
    sim_seeds = np.random.SeedSequence([settings.seed, 1]).spawn(len(policies))
    rows: dict[str, Row] = {}
    for (name, (text, probs)), seed in zip(policies.items(), sim_seeds, strict=True):
        simulated = (simulate(mdp, probs, settings.runs, gamma, np.random.default_rng(seed))
                     if settings.runs > 0 else None)
        ctmc_p = _p_goal_ctmc(mdp, mdp.net, goal) if name == "before" else None
        rows[name] = Row(name, text, evaluate(mdp, probs, gamma), ctmc_p, simulated)
    written = weights_policy(mdp, projection.weights)
    rows["written"] = Row("written", "the written spec's weights", evaluate(mdp, written, gamma),
                          _p_goal_ctmc(mdp, reweighted(mdp.net, projection.weights), goal))
    rows = {k: rows[k] for k in ("before", "after", "written", "optimal")}
    notes: list[str] = []
    if mdp.competing:
        notes.append(f"{mdp.competing} decision marking(s) also enable immediate transitions "
                     "that are not alternatives; they race with the chosen option")
    if learning.truncated:
        notes.append(f"{learning.truncated} episode(s) stopped at --max-steps "
                     f"{settings.max_steps}")
    return LearnReport(spec=spec, root=root, command=command, settings=settings, mdp=mdp,
                       learning=learning, optimum=optimum, learned=learned, rows=rows,
                       projection=projection, curve=_curve(mdp, learning, gamma),
                       build_seconds=build_seconds, notes=tuple(notes))


def _curve(mdp: DecisionMDP, learning: Learning, gamma: float) -> list[dict[str, float]]:
    """Exact value and P(goal) of each repeat's greedy policy at each checkpoint."""
    cache: dict[bytes, Evaluation] = {}
    out = []
    for k, episodes in enumerate(learning.checkpoints):
        values, goals = [], []
        for rep in range(learning.snapshots.shape[0]):
            chosen = learning.snapshots[rep, k]
            key = chosen.tobytes()
            if key not in cache:
                cache[key] = evaluate(mdp, deterministic(mdp, chosen), gamma)
            values.append(cache[key].value)
            goals.append(cache[key].p_goal)
        out.append({"episodes": episodes, "value": float(np.mean(values)),
                    "value_min": float(np.min(values)), "value_max": float(np.max(values)),
                    "p_goal": float(np.mean(goals))})
    return out


def command_line(argv: Sequence[str]) -> str:
    return " ".join(["gkdsl", *(shlex.quote(a) for a in argv)])


def _choice_points(spec: ir.Spec, net: Net) -> list[ChoicePoint]:
    """The spec's choice points that have alternatives in ``net``, in declared order."""
    present = {t.decision[0] for t in net.transitions if t.decision is not None}
    seen: dict[str, ChoicePoint] = {}
    for task in spec.tasks:
        # a team robot's choice point is its own: `Keeper.LeaveOrStay` (layers._choice_name)
        robot = spec.team.robot_of(task.name) if spec.team is not None else None
        for choice in (s for s in ir.walk(task.body) if isinstance(s, ir.Choice)):
            name = choice.name if robot is None else f"{robot}.{choice.name}"
            if name in present and name not in seen:
                seen[name] = ChoicePoint(name, tuple(o.name for o in choice.options),
                                         tuple(o.weight.value for o in choice.options))
    return list(seen.values())


def unit_mdp(unit: Any, goal: tuple[Condition, str] | None = None,
             max_states: int = 10_000_000) -> tuple[DecisionMDP, Condition]:
    """The decision MDP of a compiled unit (gkdsl.pipeline.Unit) and its goal test.

    The goal is ``goal`` or the spec's first terminal condition. Raises GK701 (no
    choice point), GK702 (no reward), GK706 (no goal) and what decision_mdp raises.
    """
    spec, net = unit.spec, unit.net
    assert spec is not None and net is not None
    root = unit.root or spec.root or (spec.team.name if spec.team is not None else "")
    root_span = next((t.span for t in spec.tasks if t.name == root), spec.root_span)
    choice_points = _choice_points(spec, net)
    if not choice_points:
        raise error("GK701", f"task {root} has no choice point to learn: its net has no "
                    "alternatives of a `choose` block", root_span)
    if not spec.rewards:
        raise error("GK702", "no rewards declared: learning needs at least one "
                    "`reward VALUE when CONDITION`", root_span)
    rewards = []
    for r in spec.rewards:
        condition = literal_condition(net, spec, r.condition)
        if condition is not None:
            rewards.append((r.value, condition, ir.describe(r.condition)))
    terminals = [c for c in (literal_condition(net, spec, t) for t in spec.terminals)
                 if c is not None]
    if goal is None:
        if not spec.terminals:
            raise error("GK706", "no goal to measure: declare `terminal CONDITION` (the first "
                        "one is the goal whose probability is reported, e.g. BallInGoal) or "
                        "pass --goal", root_span)
        first = literal_condition(net, spec, spec.terminals[0])
        if first is None:
            raise error("GK706", f"the goal {ir.describe(spec.terminals[0])} can never hold "
                        f"in task {root}", spec.terminals[0][0].span)
        goal = (first, ir.describe(spec.terminals[0]))
    mdp = decision_mdp(net, choice_points, rewards, terminals, goal[0], goal[1], max_states,
                       root_span)
    return mdp, goal[0]


def learn_unit(unit: Any, settings: Settings, command: str,
               goal: tuple[Condition, str] | None = None, max_states: int = 10_000_000,
               out: Path | None = None, workers: Workers = SERIAL) -> LearnReport:
    """Everything ``gkdsl learn`` does on a compiled unit (gkdsl.pipeline.Unit)."""
    started = time.perf_counter()
    mdp, test = unit_mdp(unit, goal, max_states)
    built = time.perf_counter() - started
    assert unit.spec is not None
    team = unit.spec.team
    root = unit.root or unit.spec.root or (team.name if team is not None else "")
    report = learn(mdp, settings, spec=str(unit.path), root=root, command=command,
                   goal=test, build_seconds=built, workers=workers)
    if out is not None:
        text = learned_spec_text(Path(unit.path), unit.spec, unit.modules,
                                 report.projection.weights, header_lines(report), out,
                                 unit.search)
        report = replace(report, spec_text=text)
    return report
