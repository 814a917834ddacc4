"""The report of a learning run: :class:`LearnReport`, its text, its JSON, and the
comment header of a written spec."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from gkdsl.analysis.learning.mdp import ENDS, DecisionMDP
from gkdsl.analysis.learning.montecarlo import Simulated
from gkdsl.analysis.learning.optimum import Optimum
from gkdsl.analysis.learning.policy import Evaluation, greedy
from gkdsl.analysis.learning.projection import Projection, format_weight
from gkdsl.analysis.learning.qlearning import Learning
from gkdsl.analysis.learning.settings import Settings

SHOWN_DIFFERENCES = 10  # differing markings listed in the text report


@dataclass(frozen=True)
class Row:
    """One line of the before/after/optimal table."""

    name: str
    policy: str
    evaluation: Evaluation
    p_goal_ctmc: float | None = None
    simulated: Simulated | None = None


@dataclass(frozen=True)
class LearnReport:
    spec: str
    root: str
    command: str
    settings: Settings
    mdp: DecisionMDP
    learning: Learning
    optimum: Optimum
    learned: np.ndarray  # (D,) rows of the learned (greedy) policy
    rows: dict[str, Row]
    projection: Projection
    curve: list[dict[str, float]]
    build_seconds: float
    spec_text: str | None = None
    notes: tuple[str, ...] = field(default=())


def header_lines(report: LearnReport) -> list[str]:
    """The comment that opens a written spec: where its weights came from."""
    s = report.settings
    rows = report.rows
    proj = report.projection
    out = [
        f"Choice weights learned by GKQ_learning on task {report.root}, written by:",
        f"  {report.command}",
        f"{s.repeats} repeats x {s.episodes:,} episodes of Q-learning (seed {s.seed}, gamma "
        f"{s.gamma:g}, alpha {s.alpha:g}, epsilon {s.epsilon:g}), Q-tables averaged.",
    ]
    if s.temperature is None:
        out += [
            "Rule: the policy chooses per marking, a weight is per option. At each choice point",
            "the option the learned greedy policy picks at the decision markings with the most",
            "expected visits (under that policy) gets weight 1; the others get "
            f"{format_weight(s.min_weight)}, which",
            "stands for 0 (a .gk weight must be positive, GK301): taken about once in "
            f"{1 / s.min_weight:,.0f} decisions.",
        ]
    else:
        out += [
            f"Rule: softmax of the averaged Q-values at temperature {s.temperature:g} at each",
            "decision marking, averaged over the markings of each choice point weighted by",
            f"their expected visits under that softmax policy; floor {format_weight(s.min_weight)} "
            "(GK301).",
        ]
    for cp, share in proj.share.items():
        if cp in proj.unvisited:
            out.append(f"  {cp}: never reached under the learned policy: the spec's weights kept")
            continue
        parts = ", ".join(f"{o} {100 * v:.1f}%" for o, v in share.items())
        marks = ", ".join(f"{o} {k}" for o, k in proj.markings[cp].items())
        out.append(f"  {cp}: share of expected visits {parts}; markings choosing {marks}")
    goal = report.mdp.goal
    written = rows["written"].p_goal_ctmc or 0.0
    learned = rows["after"].evaluation.p_goal
    out += [
        f"Exact P({goal}): the spec's weights {rows['before'].evaluation.p_goal:.6f}; this file "
        f"{written:.6f}; the learned policy {learned:.6f}; the optimal policy "
        f"{rows['optimal'].evaluation.p_goal:.6f}.",
    ]
    if abs(written - learned) > 1e-5:
        out.append("The learned policy chooses per marking; these per-option weights cannot "
                   "express it exactly.")
    return out


def _listed(policy: list[dict[str, Any]], differing: list[dict[str, Any]],
            limit: int | None) -> tuple[list[dict[str, Any]], list[dict[str, Any]],
                                        dict[str, Any] | None]:
    """At most ``limit`` decision markings of each list: the ones the learned policy
    visits most, and the differing ones it reaches with the largest value gaps. A
    large MDP's full tables (the team's: 2,165 markings, 2.8 MB) say little to a
    reader that the weights, the values and these do not."""
    if limit is None or (len(policy) <= limit and len(differing) <= limit):
        return policy, differing, None
    shown = sorted(policy, key=lambda e: (-e["visits_learned"], e["state"]))[:limit]
    gaps = sorted(differing, key=lambda x: (not x["reached"], -abs(x["value_gap"]),
                                            x["state"]))[:limit]
    return shown, gaps, {
        "policy": len(shown), "states_differing": len(gaps), "of": len(policy),
        "rule": "policy: the decision markings with the most expected visits under the "
                "learned policy; states_differing: reached ones first, largest value gap "
                "first (--list-markings)"}


def to_json(report: LearnReport, limit: int | None = None) -> dict[str, Any]:
    """The report as JSON; ``limit``: list at most that many decision markings in
    `policy` and in `gap.states_differing` (see _listed), else all of them."""
    mdp, opt, s = report.mdp, report.optimum, report.settings
    rows = report.rows
    after = rows["after"].evaluation
    best = rows["optimal"].evaluation

    def row_json(row: Row) -> dict[str, Any]:
        e = row.evaluation
        out: dict[str, Any] = {"policy": row.policy, "p_goal": e.p_goal, "value": e.value,
                               "ends": dict(zip((k.value for k in ENDS), e.ends.tolist(),
                                                strict=True))}
        if row.p_goal_ctmc is not None:
            out["p_goal_ctmc"] = row.p_goal_ctmc
        if row.simulated is not None:
            m = row.simulated
            out["p_goal_simulated"] = {"estimate": m.estimate, "low": m.low, "high": m.high,
                                       "runs": m.runs, "censored": m.censored}
            out["value_simulated"] = {"estimate": m.value, "half_width": m.value_half_width}
        return out

    policy = []
    differing = []
    finals = [greedy(mdp, table) for table in report.learning.tables]
    for d in range(mdp.size):
        lo, hi = int(mdp.first[d]), int(mdp.first[d + 1])
        names = mdp.options_of(d)
        learned_row, optimal_rows = int(report.learned[d]), [
            r for r in range(lo, hi) if opt.optimal_rows[r]]
        agrees = bool(opt.optimal_rows[learned_row])
        entry = {
            "state": int(mdp.states[d]),
            "choice_point": mdp.choice_points[int(mdp.choice[d])].name,
            "marking": mdp.marking_text(d),
            "options": names,
            "reward": dict(zip(names, mdp.reward[lo:hi].tolist(), strict=True)),
            "q_learned": dict(zip(names, report.learning.q[lo:hi].tolist(), strict=True)),
            "q_optimal": dict(zip(names, opt.q[lo:hi].tolist(), strict=True)),
            "updates": dict(zip(names, report.learning.updates[lo:hi].tolist(), strict=True)),
            "learned": mdp.option_name(learned_row),
            "optimal": [mdp.option_name(r) for r in optimal_rows],
            "agrees": agrees,
            "repeats_agreeing": int(sum(int(f[d]) == learned_row for f in finals)),
            "value_learned": float(after.values[d]),
            "value_optimal": float(best.values[d]),
            "value_gap": float(best.values[d] - after.values[d]),
            "visits_learned": float(after.visits[d]),
            "visits_optimal": float(best.visits[d]),
        }
        policy.append(entry)
        if not agrees:
            differing.append({"state": entry["state"], "choice_point": entry["choice_point"],
                              "learned": entry["learned"], "optimal": entry["optimal"],
                              "value_gap": entry["value_gap"],
                              "q_loss": float(opt.values[d] - opt.q[learned_row]),
                              "visits_learned": entry["visits_learned"],
                              "visits_optimal": entry["visits_optimal"],
                              "reached": bool(after.visits[d] > 0 or best.visits[d] > 0)})
    gaps = best.values - after.values
    shown, shown_differing, listed = _listed(policy, differing, limit)
    doc = {
        "spec": report.spec,
        "root": report.root,
        "command": report.command,
        "goal": mdp.goal,
        "settings": {
            "episodes": s.episodes, "repeats": s.repeats, "gamma": s.gamma, "alpha": s.alpha,
            "epsilon": s.epsilon, "seed": s.seed, "max_steps": s.max_steps,
            "curve_every": s.curve_every, "temperature": s.temperature, "runs": s.runs,
            "min_weight": s.min_weight,
            "sampling": "next decision marking drawn from the exact epoch distribution",
        },
        "rewards": [{"value": v, "when": c} for v, c in mdp.rewards],
        "reward_timing": "each time its condition becomes true (on the firing after which "
                         "it holds and before which it did not); r(s, a) is the exact "
                         "expected sum until the next decision or the end",
        "markings": mdp.markings,
        "decision_markings": {cp.name: int(np.count_nonzero(mdp.choice == c))
                              for c, cp in enumerate(mdp.choice_points)},
        "q_table_size": mdp.rows,
        "reward_before_first_decision": mdp.start_reward,
        "before": row_json(rows["before"]),
        "after": row_json(rows["after"]),
        "written": {**row_json(rows["written"]), "weights": report.projection.weights},
        "optimal": {**row_json(rows["optimal"]),
                    "policy_iterations": opt.policy_iterations,
                    "value_iterations": opt.value_iterations,
                    "value_iteration_gap": opt.value_iteration_gap,
                    "bellman_residual": opt.residual},
        "weights": report.projection.weights,
        "projection": {
            "rule": ("softmax" if s.temperature is not None else "most visited option gets 1"),
            "chosen": report.projection.chosen,
            "share_of_visits": report.projection.share,
            "markings_choosing": report.projection.markings,
            "unvisited": list(report.projection.unvisited),
            "visits": "discounted" if report.projection.visits_discounted else "expected",
        },
        "gap": {
            "value": best.value - after.value,
            "p_goal": after.p_goal - best.p_goal,
            "states": mdp.size,
            "differing": len(differing),
            # markings where the learned or the optimal policy goes: the others cannot
            # change either policy's value from the start (only from where they are)
            "differing_reached": sum(1 for x in differing if x["reached"]),
            "max_state_value_gap": float(gaps.max(initial=0.0)),
            "states_differing": shown_differing,
        },
        "policy": shown,
        "learning_curve": report.curve,
        "learning": {"decisions": report.learning.steps, "truncated": report.learning.truncated},
        "notes": list(report.notes),
    }
    if listed is not None:
        doc["listed"] = listed
    return doc


def render_text(report: LearnReport) -> str:
    mdp, s, rows = report.mdp, report.settings, report.rows
    m = mdp.markings
    per_cp = ", ".join(f"{cp.name} {int(np.count_nonzero(mdp.choice == c))}"
                       for c, cp in enumerate(mdp.choice_points) if np.any(mdp.choice == c))
    rewards = "; ".join(f"{v:g} when {c}" for v, c in mdp.rewards)
    out = [
        f"gkdsl learn: {report.spec}, task {report.root}",
        f"  decision MDP: {m['states']:,} markings ({m['vanishing']:,} vanishing), "
        f"{m['decision']} decision markings ({per_cp}), Q-table {mdp.rows} state-option pairs",
        f"  rewards: {rewards}; paid each time the condition becomes true",
        f"  Q-learning: {s.repeats} repeats x {s.episodes:,} episodes, gamma {s.gamma:g}, "
        f"alpha {s.alpha:g}, epsilon {s.epsilon:g}, seed {s.seed}; Q-tables averaged",
        "",
        f"  {'':<28}{'P(' + mdp.goal + ') exact':>22}   {'simulated, 95% CI':<30}"
        f"{'value':>9}",
    ]
    labels = {"before": "before (spec weights)", "after": "after (learned policy)",
              "written": "written spec (weights)", "optimal": "optimal policy"}
    for key, row in rows.items():
        e = row.evaluation
        p = row.p_goal_ctmc if key == "written" and row.p_goal_ctmc is not None else e.p_goal
        if row.simulated is not None:
            sim = row.simulated
            simulated = f"{sim.estimate:.4f} [{sim.low:.4f}, {sim.high:.4f}]"
            if sim.censored:
                simulated += f" ({sim.censored} censored)"
        else:
            simulated = "-"
        out.append(f"  {labels[key]:<28}{p:>22.6f}   {simulated:<30}{e.value:>9.3f}")
    before = rows["before"]
    if before.p_goal_ctmc is not None:
        out.append(f"  spec weights by gkdsl.ctmc: {before.p_goal_ctmc:.12f} (MDP "
                   f"{before.evaluation.p_goal:.12f}, difference "
                   f"{abs(before.p_goal_ctmc - before.evaluation.p_goal):.1e})")
    doc = to_json(report)
    gap = doc["gap"]
    out += ["", f"  learned policy vs optimal: {mdp.size - gap['differing']} of {mdp.size} "
            f"decision markings agree; value gap "
            f"{0.0 if abs(gap['value']) < 1e-9 else gap['value']:.3g} "
            f"(largest per marking {gap['max_state_value_gap']:.4g})"]
    shown = [x for x in gap["states_differing"] if x["reached"]]
    for diff in shown[:SHOWN_DIFFERENCES]:
        out.append(f"    state {diff['state']} ({diff['choice_point']}): learned "
                   f"{diff['learned']}, optimal {'/'.join(diff['optimal'])}, loses "
                   f"{diff['q_loss']:.4g} in Q, visits {diff['visits_learned']:.3g} (learned) "
                   f"{diff['visits_optimal']:.3g} (optimal)")
    if len(shown) > SHOWN_DIFFERENCES:
        out.append(f"    ... {len(shown) - SHOWN_DIFFERENCES} more (--format json lists all)")
    unreached = gap["differing"] - gap["differing_reached"]
    if unreached:
        out.append(f"    {unreached} differing marking(s) that neither policy reaches from "
                   "the start (the value from the start is unaffected; --format json lists "
                   "them)")
    out.append("  weights written:")
    for cp, weights in report.projection.weights.items():
        text = ", ".join(f"{o} {format_weight(w)}" for o, w in weights.items())
        if cp in report.projection.unvisited:
            out.append(f"    {cp}: {text} (the policy never reaches it: the spec's weights)")
            continue
        share = ", ".join(f"{o} {100 * v:.1f}%" for o, v in report.projection.share[cp].items())
        out.append(f"    {cp}: {text} (share of visits: {share})")
    curve = report.curve
    if curve:
        picks = curve[:: max(1, len(curve) // 5)]
        if picks[-1] is not curve[-1]:
            picks.append(curve[-1])
        points = ", ".join(f"{c['episodes']:,}: {c['value']:.3f}" for c in picks)
        out.append(f"  learning curve (exact value of the greedy policy, mean of repeats; "
                   f"optimal {rows['optimal'].evaluation.value:.3f}): {points}")
    out += [f"  note: {n}" for n in report.notes]
    return "\n".join(out) + "\n"
