"""``gkdsl learn``: GKQ_learning (Gholami & Sadeghi Bigham 2018, sections 2.2, 4.2, 5)
on the exact decision MDP of a compiled task, with the exact optimum beside it.

Everything below is defined on the GSPN reachability graph of the full net of one
task (``build_graph(net, Semantics.GSPN)``), from its initial marking.

**Decision epochs.** A *decision marking* is a vanishing marking, not terminal, whose
enabled immediate transitions of the highest priority include alternatives of one
choice point (``Transition.decision``) for at least two different options. Its
actions are those options. Everywhere else the net runs by its own GSPN semantics:
immediate transitions by weight, exponential ones racing. Choosing option ``o`` at a
decision marking sets the weights of that choice point's alternatives *at that
marking*: ``o``'s alternatives share the choice point's whole enabled weight, the
others get 0; any other immediate transition enabled there keeps its weight. (With
that rule, choosing at random by the spec's own weights is exactly the GSPN: the
"before" figures below are the spec's net, not an approximation of it.) Markings
where alternatives of two choice points are both open are refused (GK704); the
compiler's plans are sequential, so this does not happen for .gk specs.

**Episode ends.** A marking where a ``terminal`` condition holds (a goal against,
the end of the game), a dead marking, or entering a region of markings from which
neither a decision nor a terminal or dead marking can be reached any more (the net
then runs forever with nothing to decide: "never ends"). Between two epochs the net
passes through vanishing and tangible markings alike; the distribution over the
next epoch is computed through the embedded jump chain of the whole graph by one
sparse LU solve, ``X = (I - P_NN)^-1 P_NE``, never by enumerating paths. Markings
after the last decision (a catch in progress, say) are part of the final leg, so
what happens there, a goal or a catch, still counts.

**Rewards: when they are collected.** ``reward V when C`` pays V *each time C
becomes true*: on every firing after which C holds and before which it did not
(rewards whose conditions become true on the same firing add up: 100 + 100 = 200
when a save and a catch coincide). The reward of a decision, the paper's r(s, a), is
the expected sum of what is collected from that decision until the next epoch,
computed exactly with the same LU solve; the Q-learner receives exactly this
r(s, a), so both use one definition. Why not "the reward of the marking reached at
the next epoch"? An option can be a timeless no-op, waiting for something that
already holds (tests/data/learn/no_op.gk; the goalkeeper had two, kicking a ball it
did not hold and defending a line it already defended, before those actions got
`until` conditions): it leads straight back to the same decision marking. A reward
for *holding* a condition at each epoch pays again on every such loop, and the
"optimal" policy loops forever with no time passing (in that goalkeeper 100 /
(1 - 0.8) = 500, against at most 200 for a real save and catch). And a reward read
off the marking where an episode ends would miss what follows the last decision
(the catch that comes after choosing to catch). Paying on *becoming* true counts
real events (a save, a catch) once each, wherever they happen. A condition holding
in the initial marking has not become true and pays nothing.

**Value.** Discounting is per decision epoch: V(s) = max_a r(s, a) + gamma
E[V(s')], V(end) = 0, equation (3) in expectation. The value of a policy is its
expected discounted reward from the first decision on, averaged over where the
first decision happens. What is collected before the first decision does not depend
on the policy and is reported apart (``reward_before_first_decision``).

**Probability of a goal.** P(the episode ends in a marking where the goal condition
holds), the goal being a terminal condition (the spec's first ``terminal``, e.g.
BallInGoal, or ``--goal``). Under a policy it is an absorption probability of the
MDP's chain; under the spec's weights it is also computed by gkdsl.ctmc on the net
with the terminal and never-ending markings made dead, and the two must agree. A
Monte Carlo estimate (:func:`simulate`) walks the reachability graph itself, marking
by marking, and needs no LU: an independent check of both the probability and the
value.

**Learning.** Tabular Q-learning, Q(s, a) += alpha (r(s, a) + gamma max_a' Q(s', a')
- Q(s, a)) (alpha = 1 is equation (3) literally), epsilon-greedy with random
tie-breaking, Q starting at zero; each episode samples the *same* MDP: the next
decision marking (or the end) is drawn from the exact distribution computed above
(much faster than playing the token game, and the same process). Repeats use
independent streams spawned from one seed (numpy Generator); the Q-tables are
averaged and the learned policy is greedy on the average, ties going to the
option the spec weights most.

**Weights.** A policy chooses per marking, a .gk weight is per option. For each
choice point the written spec gives weight 1 to the option the policy picks at the
decision markings with the largest expected number of visits under that policy
(summed per option), and ``MIN_WEIGHT`` (1e-6: a .gk weight must be positive,
GK301) to the others; with ``temperature`` each option gets the visit-weighted mean
of the softmax probabilities instead. The exact probability of a goal of the
written spec itself (gkdsl.ctmc on the re-weighted net) is reported as its own
row, apart from the state-dependent policy's.
"""

from __future__ import annotations

import math
import os
import shlex
import time
from bisect import bisect_right
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from enum import StrEnum
from pathlib import Path
from typing import Any

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import breadth_first_order, connected_components

from gkdsl.analysis.graph import Condition, PlaceTest, ReachabilityGraph, Semantics
from gkdsl.analysis.quantitative.ctmc.condition import holds
from gkdsl.analysis.quantitative.ctmc.firing import edge_values
from gkdsl.analysis.quantitative.ctmc.reach import reach
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.language import ast, ir
from gkdsl.net.build import predicate_label
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import error
from gkdsl.source.span import Span

__all__ = [
    "DecisionMDP",
    "LearnReport",
    "Settings",
    "decision_mdp",
    "default_root",
    "evaluate",
    "learn",
    "learn_unit",
    "learned_spec_text",
    "q_learning",
    "render_text",
    "simulate",
    "solve_optimal",
    "to_json",
    "unit_mdp",
]

DEFAULT_EPISODES = 10_000
DEFAULT_REPEATS = 10
DEFAULT_GAMMA = 0.8
DEFAULT_ALPHA = 0.1
DEFAULT_EPSILON = 0.2
DEFAULT_MAX_STEPS = 1_000  # decisions per episode
DEFAULT_CURVE_EVERY = 500  # episodes between two points of the learning curve
DEFAULT_RUNS = 10_000  # simulated episodes per policy for the Monte Carlo estimate
MIN_WEIGHT = 1e-6  # stands for 0 in a written spec (GK301 forbids 0)
VALUE_TOLERANCE = 1e-10  # value iteration stops when no value moves more than this
TIE_TOLERANCE = 1e-9  # options within this (relative) of the best are all optimal
SHOWN_DIFFERENCES = 10  # differing markings listed in the text report
WALK_LIMIT = 1_000_000  # markings per simulated episode before it counts as censored
Z95 = 1.959963984540054
_BLOCK = 1 << 16  # uniforms drawn at a time by the learner


class End(StrEnum):
    """How an episode ends; the columns of the end distributions, in this order."""

    GOAL = "goal"  # a marking where the goal condition holds (a terminal condition)
    TERMINAL = "terminal"  # another terminal condition
    DEAD = "dead"  # no transition enabled
    NEVER = "never"  # nothing left to decide and no end reachable: runs forever


ENDS = tuple(End)
_GOAL, _TERMINAL, _DEAD, _NEVER = range(4)


# -- the decision MDP -----------------------------------------------------------


@dataclass(frozen=True)
class ChoicePoint:
    name: str
    options: tuple[str, ...]  # as declared
    weights: tuple[float, ...]  # the spec's weights, per option


@dataclass(frozen=True)
class DecisionMDP:
    """The decision epochs of a GSPN as a finite discounted MDP.

    ``D`` decision markings, each with its enabled options as consecutive *rows*
    ``first[d]:first[d+1]``, in declared order. ``next_state[row]`` is the
    distribution over the next decision marking, ``end[row]`` the probability that
    the episode ends instead, by kind (``ENDS``); together they sum to one.
    ``reward[row]`` is r(s, a), the expected reward collected until the next epoch.
    """

    net: Net
    graph: ReachabilityGraph
    choice_points: tuple[ChoicePoint, ...]
    rewards: tuple[tuple[float, str], ...]  # (value, condition as written)
    goal: str  # the goal condition as written
    states: np.ndarray  # (D,) graph state of each decision marking
    choice: np.ndarray  # (D,) index into choice_points
    first: np.ndarray  # (D + 1,) row offsets
    row_state: np.ndarray  # (rows,) decision marking of each row
    option: np.ndarray  # (rows,) option index into its choice point's options
    next_state: np.ndarray  # (rows, D)
    end: np.ndarray  # (rows, 4)
    reward: np.ndarray  # (rows,)
    spec_policy: np.ndarray  # (rows,) the spec's weights as choice probabilities
    preference: np.ndarray  # (rows,) tie-break rank: 0 for the option the spec weights most
    start_state: np.ndarray  # (D,) distribution of the first decision marking
    start_end: np.ndarray  # (4,) the episode ends before any decision
    start_reward: float  # expected reward collected before the first decision
    markings: dict[str, int]  # counts: states, vanishing, decision, inner, ends by kind
    competing: int  # decision markings where other immediate transitions race too
    ending: np.ndarray  # (states,) bool: terminal, dead (maybe a self-loop) or never ending
    walk: _Walk  # the graph-level chain, for the Monte Carlo check

    @property
    def size(self) -> int:
        return int(self.states.shape[0])

    @property
    def rows(self) -> int:
        return int(self.row_state.shape[0])

    def option_name(self, row: int) -> str:
        cp = self.choice_points[int(self.choice[self.row_state[row]])]
        return cp.options[int(self.option[row])]

    def options_of(self, d: int) -> list[str]:
        return [self.option_name(r) for r in range(self.first[d], self.first[d + 1])]

    def marking_text(self, d: int) -> list[str]:
        """The predicates that hold at decision marking ``d``, in net order."""
        marking = self.graph.markings[int(self.states[d])]
        return [p.label.removeprefix("predicate.") for p, k in zip(self.net.places, marking,
                                                                   strict=True)
                if k > 0 and p.label.startswith("predicate.")
                and not p.label.startswith("predicate.NOT_")]


@dataclass(frozen=True)
class _Walk:
    """The embedded chain of the whole graph as one CSR of rows: row s < n for
    marking s, row n + r for MDP row r (a decision marking under one option)."""

    ptr: np.ndarray  # (n + rows + 1,)
    dst: np.ndarray  # (entries,)
    cum: np.ndarray  # (entries,) row index + cumulative probability within the row
    gain: np.ndarray  # (entries,) reward collected by the firing
    stop: np.ndarray  # (n,) the walk ends here: an end, or nothing left to collect
    goal: np.ndarray  # (n,) ... with a goal
    decision: np.ndarray  # (n,) decision index of a marking, -1 if none


def _reaching(n: int, src: np.ndarray, dst: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """States with a path (along the given edges) into the boolean mask ``targets``."""
    roots = np.flatnonzero(targets)
    if roots.size == 0:
        return np.zeros(n, dtype=bool)
    rows = np.concatenate([dst, np.full(roots.size, n)])
    cols = np.concatenate([src, roots])
    reverse = sp.csr_matrix((np.ones(rows.size), (rows, cols)), shape=(n + 1, n + 1))
    order = breadth_first_order(reverse, n, directed=True, return_predecessors=False)
    seen = np.zeros(n + 1, dtype=bool)
    seen[order] = True
    return seen[:n]


def decision_mdp(
    net: Net,
    choice_points: Sequence[ChoicePoint],
    rewards: Sequence[tuple[float, Condition, str]],
    terminals: Sequence[Condition],
    goal: Condition,
    goal_text: str,
    max_states: int = 10_000_000,
    span: Span | None = None,
) -> DecisionMDP:
    """Build the decision MDP of ``net`` (see the module docstring for the rules).

    ``goal`` is added to the terminals. Raises GK703 when no decision marking is
    reachable and GK704 when two choice points are open in one marking.
    """
    graph = build_graph(net, Semantics.GSPN, max_states)
    n = graph.states
    value = edge_values(graph)
    keep = graph.src != graph.dst  # a firing that changes nothing changes no epoch
    src, dst, fired, value = graph.src[keep], graph.dst[keep], graph.transition[keep], value[keep]
    order = np.argsort(src, kind="stable")
    src, dst, fired, value = src[order], dst[order], fired[order], value[order]
    ptr = np.searchsorted(src, np.arange(n + 1))

    goal_mask = holds(graph, goal)
    terminal = goal_mask.copy()
    for t in terminals:
        terminal |= holds(graph, t)

    # -- which markings are decisions ------------------------------------------------
    cp_index = {cp.name: i for i, cp in enumerate(choice_points)}
    opt_index = [{o: j for j, o in enumerate(cp.options)} for cp in choice_points]
    t_choice = np.full(len(net.transitions), -1, dtype=np.int64)
    t_option = np.full(len(net.transitions), -1, dtype=np.int64)
    for i, tr in enumerate(net.transitions):
        if tr.decision is not None and tr.decision[0] in cp_index:
            c = cp_index[tr.decision[0]]
            t_choice[i], t_option[i] = c, opt_index[c].get(tr.decision[1], -1)
    e_choice, e_option = t_choice[fired], t_option[fired]
    alt = (e_choice >= 0) & (e_option >= 0) & ~terminal[src]
    pairs = np.unique(np.stack([src[alt], e_choice[alt], e_option[alt]]), axis=1)
    per_choice = np.unique(pairs[:2], axis=1, return_counts=True)
    open_pairs = per_choice[0][:, per_choice[1] >= 2]  # (state, choice) with >= 2 options
    states, counts = np.unique(open_pairs[0], return_counts=True)
    if np.any(counts > 1):
        s = int(states[np.argmax(counts > 1)])
        names = sorted(choice_points[int(c)].name for c in open_pairs[1][open_pairs[0] == s])
        raise error("GK704", f"choice points {' and '.join(names)} are open in the same "
                    f"marking (state {s}); learn decides one choice point per marking", span)
    decision_choice = open_pairs[1][np.searchsorted(open_pairs[0], states)]
    is_decision = np.zeros(n, dtype=bool)
    is_decision[states] = True
    if not states.size:
        raise error("GK703", "no decision is reachable: no marking reachable from the "
                    "initial marking opens two alternatives of a choice point", span)
    d_of = np.full(n, -1, dtype=np.int64)
    d_of[states] = np.arange(states.size)
    size = int(states.size)

    # -- epochs, ends and the markings in between --------------------------------------
    dead = (np.diff(ptr) == 0) & ~terminal
    epoch = is_decision | terminal | dead
    through = ~epoch[src]
    can_end = _reaching(n, src[through], dst[through], epoch)
    never = ~epoch & ~can_end
    inner = ~epoch & ~never
    column = np.full(n, -1, dtype=np.int64)
    column[states] = np.arange(size)
    column[terminal & goal_mask] = size + _GOAL
    column[terminal & ~goal_mask] = size + _TERMINAL
    column[dead] = size + _DEAD
    column[never] = size + _NEVER

    total = np.bincount(src, weights=value, minlength=n)
    prob = value / total[src]
    impulse = np.zeros(src.size)
    for amount, condition, _ in rewards:
        held = holds(graph, condition)
        impulse += amount * (held[dst] & ~held[src])

    inner_at = np.full(n, -1, dtype=np.int64)
    inner_states = np.flatnonzero(inner)
    inner_at[inner_states] = np.arange(inner_states.size)
    solved = _solve_legs(inner_at, inner_states.size, src, dst, prob, impulse, column, size)
    support = _epoch_support(inner_at, inner_states.size, src, dst, column)
    width = size + len(ENDS)

    def leg(targets: np.ndarray, weights: np.ndarray, immediate: np.ndarray
            ) -> tuple[np.ndarray, float]:
        """Distribution over epoch columns and expected reward after stepping to
        ``targets`` with probabilities ``weights``, collecting ``immediate`` on the way."""
        out = np.zeros(width)
        here = inner_at[targets]
        direct = here < 0
        np.add.at(out, column[targets[direct]], weights[direct])
        reward = float(weights @ immediate)
        if np.any(~direct):
            w = weights[~direct]
            out += w @ solved[here[~direct], :-1]
            reward += float(w @ solved[here[~direct], -1])
            # Rounding in the LU leaves ~1e-17 on epochs that no path reaches: a
            # no-op loop back to the same decision must not "end" with that mass.
            bits = 0
            for k in here[~direct].tolist():
                bits |= support[k]
            for c in column[targets[direct]].tolist():
                bits |= 1 << c
            out *= _bit_mask(bits, width)
        return out, reward

    # -- rows: one per (decision marking, enabled option) ------------------------------
    rows_state: list[int] = []
    rows_option: list[int] = []
    dists: list[np.ndarray] = []
    rewards_of: list[float] = []
    spec_p: list[float] = []
    walk_rows: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
    first = [0]
    competing = 0
    for d, s in enumerate(states.tolist()):
        lo, hi = int(ptr[s]), int(ptr[s + 1])
        c = int(decision_choice[d])
        mine = e_choice[lo:hi] == c
        options = np.unique(e_option[lo:hi][mine])
        w = value[lo:hi]
        alt_total = float(w[mine].sum())
        competing += bool(np.any(~mine))
        for o in options.tolist():
            chosen = mine & (e_option[lo:hi] == o)
            share = float(w[chosen].sum())
            weights = np.where(chosen, w * alt_total / share, np.where(mine, 0.0, w))
            p = weights / weights.sum()
            dist, r = leg(dst[lo:hi], p, impulse[lo:hi])
            rows_state.append(d)
            rows_option.append(o)
            dists.append(dist)
            rewards_of.append(r)
            spec_p.append(share / alt_total)
            walk_rows.append((dst[lo:hi][p > 0], p[p > 0], impulse[lo:hi][p > 0]))
        first.append(len(rows_state))
    start_dist, start_reward = leg(np.array([0]), np.ones(1), np.zeros(1))
    if column[0] >= 0:  # the initial marking is itself an epoch: nothing collected
        start_dist, start_reward = np.zeros(width), 0.0
        start_dist[column[0]] = 1.0
    table = np.array(dists)
    table = np.clip(table, 0.0, None)
    table /= table.sum(axis=1, keepdims=True)
    start_dist = np.clip(start_dist, 0.0, None)
    start_dist /= start_dist.sum()

    row_state = np.array(rows_state, dtype=np.int64)
    option = np.array(rows_option, dtype=np.int64)
    preference = _preference(row_state, option, np.array(first), choice_points, decision_choice)
    # A walk may stop early where neither a goal nor any reward can come any more.
    going = ~terminal[src] & ~never[src]
    rewarding = np.zeros(n, dtype=bool)
    rewarding[src[impulse != 0]] = True
    worthless = ~_reaching(n, src[going], dst[going], (terminal & goal_mask) | rewarding)
    walk = _walk(n, ptr, dst, prob, impulse, walk_rows, terminal | dead | never | worthless,
                 terminal & goal_mask, d_of)
    markings = {
        "states": n,
        "vanishing": int(graph.vanishing.sum()),
        "decision": size,
        "between_decisions": int(inner.sum()),
        "goal": int((terminal & goal_mask).sum()),
        "terminal": int((terminal & ~goal_mask).sum()),
        "dead": int(dead.sum()),
        "never_ending": int(never.sum()),
    }
    return DecisionMDP(
        net=net, graph=graph, choice_points=tuple(choice_points),
        rewards=tuple((v, text) for v, _, text in rewards), goal=goal_text,
        states=states.astype(np.int64), choice=decision_choice.astype(np.int64),
        first=np.array(first, dtype=np.int64), row_state=row_state, option=option,
        next_state=table[:, :size], end=table[:, size:], reward=np.array(rewards_of),
        spec_policy=np.array(spec_p), preference=preference,
        start_state=start_dist[:size], start_end=start_dist[size:], start_reward=start_reward,
        markings=markings, competing=competing, ending=terminal | dead | never, walk=walk,
    )


def _solve_legs(inner_at: np.ndarray, size_n: int, src: np.ndarray, dst: np.ndarray,
                prob: np.ndarray, impulse: np.ndarray, column: np.ndarray, size: int
                ) -> np.ndarray:
    """For every marking between epochs: the distribution over the epoch it reaches
    first (columns: decisions, then the four ends) and, last column, the expected
    reward collected on the way. One sparse LU of I - P_NN, all right-hand sides at
    once. Every such marking reaches an epoch, so the matrix is nonsingular."""
    width = size + len(ENDS)
    if size_n == 0:
        return np.zeros((0, width + 1))
    from_inner = inner_at[src] >= 0
    s, t, p, c = src[from_inner], dst[from_inner], prob[from_inner], impulse[from_inner]
    rows = inner_at[s]
    to_inner = inner_at[t] >= 0
    p_nn = sp.csr_matrix((p[to_inner], (rows[to_inner], inner_at[t[to_inner]])),
                         shape=(size_n, size_n))
    rhs = np.zeros((size_n, width + 1))
    np.add.at(rhs, (rows[~to_inner], column[t[~to_inner]]), p[~to_inner])
    np.add.at(rhs[:, -1], rows, p * c)
    lu = spla.splu((sp.identity(size_n, format="csc") - p_nn).tocsc())
    return np.asarray(lu.solve(rhs), dtype=float)


def _epoch_support(inner_at: np.ndarray, size_n: int, src: np.ndarray, dst: np.ndarray,
                   column: np.ndarray) -> list[int]:
    """For every marking between epochs, the epoch columns some path reaches first, as
    a bit set: exact zeros for the solved distributions. Propagated over the strongly
    connected components of the in-between markings, sinks first."""
    if size_n == 0:
        return []
    from_inner = inner_at[src] >= 0
    s, t = inner_at[src[from_inner]], dst[from_inner]
    to_inner = inner_at[t] >= 0
    a, b = s[to_inner], inner_at[t[to_inner]]
    adjacency = sp.csr_matrix((np.ones(a.size), (a, b)), shape=(size_n, size_n))
    count, labels = connected_components(adjacency, directed=True, connection="strong")
    bits = [0] * count
    hits = np.unique(np.stack([labels[s[~to_inner]], column[t[~to_inner]]]), axis=1)
    for comp, col in hits.T.tolist():
        bits[comp] |= 1 << col
    links = np.unique(np.stack([labels[a], labels[b]]), axis=1)
    links = links[:, links[0] != links[1]]
    waiting = np.bincount(links[0], minlength=count).tolist()  # successors not yet done
    preds: list[list[int]] = [[] for _ in range(count)]
    for u, v in links.T.tolist():
        preds[v].append(u)
    ready = [c for c in range(count) if waiting[c] == 0]
    while ready:
        c = ready.pop()
        for u in preds[c]:
            bits[u] |= bits[c]
            waiting[u] -= 1
            if waiting[u] == 0:
                ready.append(u)
    return [bits[c] for c in labels.tolist()]


def _bit_mask(bits: int, width: int) -> np.ndarray:
    raw = np.frombuffer(bits.to_bytes((width + 7) // 8, "little"), dtype=np.uint8)
    return np.unpackbits(raw, bitorder="little")[:width].astype(float)


def _preference(row_state: np.ndarray, option: np.ndarray, first: np.ndarray,
                choice_points: Sequence[ChoicePoint], choice: np.ndarray) -> np.ndarray:
    """Rank of each row within its state: the spec's heaviest option first, then
    declared order. Breaks ties of learned Q-values deterministically."""
    rank = np.zeros(row_state.size, dtype=np.int64)
    for d in range(first.size - 1):
        lo, hi = int(first[d]), int(first[d + 1])
        weights = choice_points[int(choice[d])].weights
        keys = sorted(range(lo, hi), key=lambda r: (-weights[int(option[r])], int(option[r])))
        for k, r in enumerate(keys):
            rank[r] = k
    return rank


def _walk(n: int, ptr: np.ndarray, dst: np.ndarray, prob: np.ndarray, gain: np.ndarray,
          decision_rows: list[tuple[np.ndarray, np.ndarray, np.ndarray]], stop: np.ndarray,
          goal: np.ndarray, d_of: np.ndarray) -> _Walk:
    lengths = np.concatenate([np.diff(ptr), [t.size for t, _, _ in decision_rows]])
    lengths = lengths.astype(np.int64)
    all_dst = np.concatenate([dst, *(t for t, _, _ in decision_rows)])
    all_p = np.concatenate([prob, *(p for _, p, _ in decision_rows)])
    all_gain = np.concatenate([gain, *(g for _, _, g in decision_rows)])
    row_of = np.repeat(np.arange(lengths.size), lengths)
    starts = np.concatenate([[0], np.cumsum(lengths)])
    running = np.concatenate([[0.0], np.cumsum(all_p)])
    within = running[1:] - np.repeat(running[starts[:-1]], lengths)
    within[starts[1:][lengths > 0] - 1] = 1.0
    return _Walk(ptr=starts.astype(np.int64), dst=all_dst.astype(np.int64),
                 cum=row_of + within, gain=all_gain, stop=stop, goal=goal, decision=d_of)


# -- policies and their exact values ---------------------------------------------


@dataclass(frozen=True)
class Evaluation:
    """A policy's exact figures on the MDP."""

    values: np.ndarray  # (D,) V(s)
    value: float  # from the first decision on
    ends: np.ndarray  # (4,) P(episode ends so), by ENDS
    visits: np.ndarray  # (D,) expected visits (discounted when some are infinite)
    visits_discounted: bool

    @property
    def p_goal(self) -> float:
        return float(self.ends[_GOAL])


def deterministic(mdp: DecisionMDP, chosen: np.ndarray) -> np.ndarray:
    """(rows,) probabilities of the policy choosing row ``chosen[d]`` at each d."""
    probs = np.zeros(mdp.rows)
    probs[chosen] = 1.0
    return probs


def _policy_rows(mdp: DecisionMDP, probs: np.ndarray) -> sp.csr_matrix:
    return sp.csr_matrix((probs, (mdp.row_state, np.arange(mdp.rows))),
                         shape=(mdp.size, mdp.rows))


def _lu(a: np.ndarray) -> spla.SuperLU:
    """Sparse LU of a small dense system. The MDP's matrices are small and mostly
    sparse, and a sparse LU avoids the BLAS thread start-up that makes a dense solve
    of 100 unknowns take milliseconds on a busy machine."""
    return spla.splu(sp.csc_matrix(a))


def _solve(lu: spla.SuperLU, b: np.ndarray, trans: str = "N") -> np.ndarray:
    return np.asarray(lu.solve(np.ascontiguousarray(b, dtype=float), trans=trans), dtype=float)


def evaluate(mdp: DecisionMDP, probs: np.ndarray, gamma: float) -> Evaluation:
    """Exact value, end probabilities and expected visits of a (stochastic) policy."""
    pi = _policy_rows(mdp, probs)
    t = np.asarray(pi @ mdp.next_state)
    r = np.asarray(pi @ mdp.reward).ravel()
    e = np.asarray(pi @ mdp.end)
    size = mdp.size
    eye = np.eye(size)
    discounted_lu = _lu(eye - gamma * t)
    values = _solve(discounted_lu, r)
    # Absorption: only states that can still end take part; the others loop for ever.
    ok = _can_end(t, e.sum(axis=1) > 0)
    ends = np.zeros((size, len(ENDS)))
    ends[~ok, _NEVER] = 1.0
    lu = _lu(eye[np.ix_(ok, ok)] - t[np.ix_(ok, ok)]) if ok.any() else None
    if lu is not None:
        ends[ok] = _solve(lu, e[ok])
    total = mdp.start_end + mdp.start_state @ ends
    discounted = bool(np.any(mdp.start_state[~ok] > 0)) or _reaches_loop(t, ok, mdp.start_state)
    if discounted:
        visits = _solve(discounted_lu, mdp.start_state, trans="T")
    else:
        visits = np.zeros(size)
        if lu is not None:
            visits[ok] = _solve(lu, mdp.start_state[ok], trans="T")
    return Evaluation(values=values, value=float(mdp.start_state @ values),
                      ends=np.clip(total, 0.0, 1.0), visits=np.clip(visits, 0.0, None),
                      visits_discounted=discounted)


def _can_end(t: np.ndarray, ending: np.ndarray) -> np.ndarray:
    reach = ending.copy()
    step = t > 0
    while True:
        grown = reach | step[:, reach].any(axis=1)
        if np.array_equal(grown, reach):
            return reach
        reach = grown


def _reaches_loop(t: np.ndarray, ok: np.ndarray, start: np.ndarray) -> bool:
    """Whether a state that never ends is reachable from the start distribution."""
    if ok.all():
        return False
    seen = start > 0
    step = t > 0
    while True:
        grown = seen | step[seen].any(axis=0)
        if np.array_equal(grown, seen):
            return bool(np.any(seen & ~ok))
        seen = grown


def _greedy(mdp: DecisionMDP, q: np.ndarray) -> np.ndarray:
    """The row of each state with the largest Q; exact ties go to the spec's preference."""
    order = np.lexsort((mdp.preference, -q, mdp.row_state))
    return order[mdp.first[:-1]]  # rows sorted by state: each state's first is its best


def _state_max(mdp: DecisionMDP, q: np.ndarray) -> np.ndarray:
    return np.maximum.reduceat(q, mdp.first[:-1])


@dataclass(frozen=True)
class Optimum:
    chosen: np.ndarray  # (D,) an optimal row per state
    values: np.ndarray  # (D,) V*
    q: np.ndarray  # (rows,) Q*
    optimal_rows: np.ndarray  # (rows,) bool: within TIE_TOLERANCE of the best
    policy_iterations: int
    value_iterations: int
    value_iteration_gap: float  # max |V_vi - V_pi|
    residual: float  # max |V - max_a Q(V)|, the Bellman residual of the answer
    seconds: float


def solve_optimal(mdp: DecisionMDP, gamma: float) -> Optimum:
    """Policy iteration (exact), checked by value iteration to VALUE_TOLERANCE."""
    started = time.perf_counter()
    chosen = _greedy(mdp, np.zeros(mdp.rows))  # the spec's favourite everywhere
    iterations = 0
    while True:
        iterations += 1
        values = evaluate_values(mdp, chosen, gamma)
        q = mdp.reward + gamma * (mdp.next_state @ values)
        best = _state_max(mdp, q)
        scale = 1.0 + np.abs(best)
        improved = chosen.copy()
        for d in range(mdp.size):
            if q[chosen[d]] < best[d] - 1e-12 * scale[d]:
                # among the (near-)best rows, the spec's favourite: rounding must not
                # pick between options that are exactly as good
                lo, hi = int(mdp.first[d]), int(mdp.first[d + 1])
                near = [r for r in range(lo, hi) if q[r] >= best[d] - TIE_TOLERANCE * scale[d]]
                improved[d] = min(near, key=lambda r: int(mdp.preference[r]))
        if np.array_equal(improved, chosen) or iterations > 10 * mdp.rows + 100:
            break
        chosen = improved
    v = np.zeros(mdp.size)
    sweeps = 0
    while True:
        sweeps += 1
        new = _state_max(mdp, mdp.reward + gamma * (mdp.next_state @ v))
        moved = float(np.max(np.abs(new - v)))
        v = new
        if moved < VALUE_TOLERANCE or sweeps > 1_000_000:
            break
    residual = float(np.max(np.abs(values - best)))
    tolerance = TIE_TOLERANCE * (1.0 + np.abs(best[mdp.row_state]))
    return Optimum(chosen=chosen, values=values, q=q,
                   optimal_rows=q >= best[mdp.row_state] - tolerance,
                   policy_iterations=iterations, value_iterations=sweeps,
                   value_iteration_gap=float(np.max(np.abs(v - values))), residual=residual,
                   seconds=time.perf_counter() - started)


def evaluate_values(mdp: DecisionMDP, chosen: np.ndarray, gamma: float) -> np.ndarray:
    """V of a deterministic policy (rows ``chosen``): one dense solve."""
    t = mdp.next_state[chosen]
    return _solve(_lu(np.eye(mdp.size) - gamma * t), mdp.reward[chosen])


# -- Q-learning -------------------------------------------------------------------


@dataclass(frozen=True)
class Settings:
    episodes: int = DEFAULT_EPISODES
    repeats: int = DEFAULT_REPEATS
    gamma: float = DEFAULT_GAMMA
    alpha: float = DEFAULT_ALPHA
    epsilon: float = DEFAULT_EPSILON
    seed: int = 0
    max_steps: int = DEFAULT_MAX_STEPS
    curve_every: int = DEFAULT_CURVE_EVERY
    temperature: float | None = None
    runs: int = DEFAULT_RUNS  # simulated episodes per policy; 0: no simulation
    min_weight: float = MIN_WEIGHT


@dataclass(frozen=True)
class Learning:
    q: np.ndarray  # (rows,) averaged over the repeats
    tables: np.ndarray  # (repeats, rows)
    updates: np.ndarray  # (rows,) Q updates of each row, over all repeats
    checkpoints: tuple[int, ...]  # episodes done at each point of the curve
    snapshots: np.ndarray  # (repeats, points, D) greedy rows at each checkpoint
    truncated: int  # episodes stopped by max_steps, over all repeats
    steps: int  # decisions taken, over all repeats
    seconds: float


@dataclass(frozen=True)
class _Tables:
    """The MDP as plain Python lists: the learner's inner loop is pure Python."""

    first: list[int]
    succ: list[list[int]]  # next decision marking, -1 for the end of the episode
    cdf: list[list[float]]
    reward: list[float]
    start_succ: list[int]
    start_cdf: list[float]


def _tables(mdp: DecisionMDP) -> _Tables:
    def row(next_state: np.ndarray, end: float) -> tuple[list[int], list[float]]:
        nz = np.flatnonzero(next_state > 0)
        succ, p = nz.tolist(), next_state[nz].tolist()
        if end > 0:
            succ.append(-1)
            p.append(end)
        cdf = np.cumsum(p)
        cdf /= cdf[-1]
        out = cdf.tolist()
        out[-1] = 1.0
        return succ, out

    succ, cdf = [], []
    for r in range(mdp.rows):
        s, c = row(mdp.next_state[r], float(mdp.end[r].sum()))
        succ.append(s)
        cdf.append(c)
    ss, sc = row(mdp.start_state, float(mdp.start_end.sum()))
    return _Tables(first=mdp.first.tolist(), succ=succ, cdf=cdf, reward=mdp.reward.tolist(),
                   start_succ=ss, start_cdf=sc)


def _uniforms(rng: np.random.Generator) -> Iterator[float]:
    while True:
        yield from rng.random(_BLOCK).tolist()


def _q_run(tables: _Tables, mdp: DecisionMDP, s: Settings, rng: np.random.Generator,
           checkpoints: Sequence[int]) -> tuple[list[float], list[int], list[np.ndarray], int,
                                                 int]:
    """One repeat: ``s.episodes`` episodes of epsilon-greedy Q-learning."""
    first, succ, cdf, rew = tables.first, tables.succ, tables.cdf, tables.reward
    q = [0.0] * len(rew)
    best = [0.0] * (len(first) - 1)
    updates = [0] * len(rew)
    u = _uniforms(rng).__next__
    gamma, alpha, eps, cap = s.gamma, s.alpha, s.epsilon, s.max_steps
    snapshots: list[np.ndarray] = []
    marks = set(checkpoints)
    truncated = steps = 0
    for episode in range(1, s.episodes + 1):
        state = tables.start_succ[bisect_right(tables.start_cdf, u())]
        taken = 0
        while state >= 0:
            if taken == cap:
                truncated += 1
                break
            lo, hi = first[state], first[state + 1]
            if u() < eps:
                row = lo + int(u() * (hi - lo))
            else:
                top = best[state]
                tied = [r for r in range(lo, hi) if q[r] == top]
                row = tied[0] if len(tied) == 1 else tied[int(u() * len(tied))]
            nxt = succ[row][bisect_right(cdf[row], u())]
            target = rew[row] + gamma * best[nxt] if nxt >= 0 else rew[row]
            q[row] += alpha * (target - q[row])
            updates[row] += 1
            best[state] = max(q[lo:hi])
            state = nxt
            taken += 1
        steps += taken
        if episode in marks:
            snapshots.append(_greedy(mdp, np.array(q)))
    return q, updates, snapshots, truncated, steps


def q_learning(mdp: DecisionMDP, settings: Settings) -> Learning:
    """``settings.repeats`` independent runs, seeded from one SeedSequence."""
    started = time.perf_counter()
    tables = _tables(mdp)
    every = settings.curve_every
    checkpoints = tuple(sorted({*range(every, settings.episodes + 1, every), settings.episodes}))
    streams = np.random.SeedSequence(settings.seed).spawn(settings.repeats)
    q_all, snaps = [], []
    updates = np.zeros(mdp.rows, dtype=np.int64)
    truncated = steps = 0
    for stream in streams:
        q, up, snapshots, cut, taken = _q_run(tables, mdp, settings,
                                              np.random.default_rng(stream), checkpoints)
        q_all.append(q)
        snaps.append(np.array(snapshots))
        updates += np.array(up, dtype=np.int64)
        truncated += cut
        steps += taken
    tables_q = np.array(q_all)
    return Learning(q=tables_q.mean(axis=0), tables=tables_q, updates=updates,
                    checkpoints=checkpoints, snapshots=np.array(snaps), truncated=truncated,
                    steps=steps, seconds=time.perf_counter() - started)


# -- Monte Carlo check -------------------------------------------------------------


@dataclass(frozen=True)
class Simulated:
    runs: int
    goals: int
    censored: int  # episodes still running after WALK_LIMIT markings (counted as no goal)
    low: float  # 95% Wilson interval of P(goal)
    high: float
    value: float  # mean discounted reward from the first decision on
    value_half_width: float  # of its 95% normal interval

    @property
    def estimate(self) -> float:
        return self.goals / self.runs


def simulate(mdp: DecisionMDP, probs: np.ndarray, runs: int, gamma: float,
             rng: np.random.Generator, limit: int = WALK_LIMIT) -> Simulated:
    """Play ``runs`` episodes on the reachability graph itself: the token game of the
    embedded chain, marking by marking, the policy choosing at decision markings,
    rewards paid on the firings that make their conditions true, discounted by
    ``gamma`` per decision. Counts goals (95% Wilson interval) and estimates the
    value (95% normal interval). Independent of the epoch construction (no LU)."""
    w = mdp.walk
    n = w.stop.size
    policy_cum = mdp.row_state + _within_cumsum(probs, mdp.first)
    at = np.zeros(runs, dtype=np.int64)
    discount = np.zeros(runs)  # 0 until the first decision, then gamma^decisions
    total = np.zeros(runs)
    active = np.arange(runs)
    goals = 0
    for _ in range(limit):
        here = at[active]
        done = w.stop[here]
        goals += int(np.count_nonzero(w.goal[here[done]]))
        active, here = active[~done], here[~done]
        if not active.size:
            break
        row = here.copy()
        dec = w.decision[here]
        chooser = dec >= 0
        if chooser.any():
            d = dec[chooser]
            who = active[chooser]
            discount[who] = np.where(discount[who] > 0, discount[who] * gamma, 1.0)
            pick = np.searchsorted(policy_cum, d + rng.random(d.size), side="right")
            pick = np.clip(pick, mdp.first[d], mdp.first[d + 1] - 1)
            row[chooser] = n + pick
        k = np.searchsorted(w.cum, row + rng.random(row.size), side="right")
        k = np.clip(k, w.ptr[row], w.ptr[row + 1] - 1)
        total[active] += discount[active] * w.gain[k]
        at[active] = w.dst[k]
    censored = int(np.count_nonzero(~w.stop[at[active]])) if active.size else 0
    low, high = _wilson(goals, runs)
    spread = float(total.std(ddof=1)) if runs > 1 else math.inf
    return Simulated(runs=runs, goals=goals, censored=censored, low=low, high=high,
                     value=float(total.mean()), value_half_width=Z95 * spread / math.sqrt(runs))


def _within_cumsum(values: np.ndarray, first: np.ndarray) -> np.ndarray:
    out = np.empty_like(values, dtype=float)
    for d in range(first.size - 1):
        lo, hi = int(first[d]), int(first[d + 1])
        c = np.cumsum(values[lo:hi])
        out[lo:hi] = c / c[-1]
        out[hi - 1] = 1.0
    return out


def _wilson(k: int, n: int) -> tuple[float, float]:
    if n == 0:
        return 0.0, 1.0
    p = k / n
    z2 = Z95 * Z95
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = Z95 * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return max(0.0, centre - half), min(1.0, centre + half)


# -- from a policy to .gk weights --------------------------------------------------


@dataclass(frozen=True)
class Projection:
    """Per-option weights for each choice point, and why."""

    weights: dict[str, dict[str, float]]
    chosen: dict[str, str | None]  # the option given weight 1 (None with a temperature)
    share: dict[str, dict[str, float]]  # fraction of the expected visits choosing each option
    markings: dict[str, dict[str, int]]  # decision markings choosing each option
    unvisited: tuple[str, ...]  # choice points the policy never reaches: spec weights kept
    visits_discounted: bool


def _softmax_policy(mdp: DecisionMDP, q: np.ndarray, temperature: float) -> np.ndarray:
    probs = np.empty(mdp.rows)
    for d in range(mdp.size):
        lo, hi = int(mdp.first[d]), int(mdp.first[d + 1])
        z = (q[lo:hi] - q[lo:hi].max()) / temperature
        e = np.exp(z)
        probs[lo:hi] = e / e.sum()
    return probs


def project(mdp: DecisionMDP, probs: np.ndarray, gamma: float, min_weight: float,
            soft: bool) -> Projection:
    """The rule of the module docstring: by expected visits under ``probs``."""
    visits = evaluate(mdp, probs, gamma)
    weights: dict[str, dict[str, float]] = {}
    chosen: dict[str, str | None] = {}
    share: dict[str, dict[str, float]] = {}
    markings: dict[str, dict[str, int]] = {}
    unvisited: list[str] = []
    for c, cp in enumerate(mdp.choice_points):
        mass = dict.fromkeys(cp.options, 0.0)
        count = dict.fromkeys(cp.options, 0)
        for r in range(mdp.rows):
            d = int(mdp.row_state[r])
            if mdp.choice[d] != c:
                continue
            name = cp.options[int(mdp.option[r])]
            mass[name] += float(visits.visits[d] * probs[r])
            count[name] += int(probs[r] == probs[mdp.first[d]:mdp.first[d + 1]].max())
        total = sum(mass.values())
        if not np.any(mdp.choice == c):
            continue
        markings[cp.name] = count
        if total <= 0:
            unvisited.append(cp.name)
            weights[cp.name] = dict(zip(cp.options, cp.weights, strict=True))
            chosen[cp.name] = None
            share[cp.name] = dict.fromkeys(cp.options, 0.0)
            continue
        share[cp.name] = {o: m / total for o, m in mass.items()}
        if soft:
            weights[cp.name] = {o: max(min_weight, m / total) for o, m in mass.items()}
            chosen[cp.name] = None
        else:
            rank = {o: (-mass[o], -cp.weights[i], i) for i, o in enumerate(cp.options)}
            pick = min(cp.options, key=lambda o: rank[o])
            weights[cp.name] = {o: 1.0 if o == pick else min_weight for o in cp.options}
            chosen[cp.name] = pick
    return Projection(weights=weights, chosen=chosen, share=share, markings=markings,
                      unvisited=tuple(unvisited), visits_discounted=visits.visits_discounted)


def weights_policy(mdp: DecisionMDP, weights: Mapping[str, Mapping[str, float]]) -> np.ndarray:
    """The choice probabilities of a net whose alternatives carry ``weights``."""
    probs = np.empty(mdp.rows)
    for d in range(mdp.size):
        lo, hi = int(mdp.first[d]), int(mdp.first[d + 1])
        cp = mdp.choice_points[int(mdp.choice[d])]
        w = np.array([weights.get(cp.name, {}).get(cp.options[int(mdp.option[r])],
                                                   cp.weights[int(mdp.option[r])])
                      for r in range(lo, hi)])
        # several enabled instances of one option would add up; the spec's own policy
        # already accounts for them, so rescale it rather than start from scratch
        spec = mdp.spec_policy[lo:hi]
        base = np.array([cp.weights[int(mdp.option[r])] for r in range(lo, hi)])
        p = spec * w / base
        probs[lo:hi] = p / p.sum()
    return probs


def reweighted(net: Net, weights: Mapping[str, Mapping[str, float]]) -> Net:
    """The net the written spec compiles to: the same, with new choice weights."""
    transitions = tuple(
        replace(t, rate=weights[t.decision[0]][t.decision[1]])
        if t.decision is not None and t.decision[0] in weights
        and t.decision[1] in weights[t.decision[0]] else t
        for t in net.transitions)
    return net.with_nodes(transitions=transitions)


# -- the spec side -----------------------------------------------------------------


def spec_choices(spec: ir.Spec) -> list[ir.Choice]:
    """Every choose block of the spec, in declaration order."""
    return [s for task in spec.tasks for s in ir.walk(task.body) if isinstance(s, ir.Choice)]


def default_root(spec: ir.Spec) -> str:
    """The innermost task whose net contains every choice point of the spec (the one
    no other such task is a sub-task of; declaration order breaks ties): for
    specs/goalkeeper.gk, BallInterception. The spec's root if it declares no choice."""
    calls = {t.name: {s.task for s in ir.walk(t.body) if isinstance(s, ir.RunTask)}
             for t in spec.tasks}
    own = {t.name: {s.name for s in ir.walk(t.body) if isinstance(s, ir.Choice)}
           for t in spec.tasks}
    below: dict[str, set[str]] = {}

    def subtasks(name: str) -> set[str]:
        if name not in below:
            below[name] = {name}
            for child in calls.get(name, ()):
                below[name] |= subtasks(child)
        return below[name]

    every = set().union(*own.values()) if own else set()
    if not every:
        return spec.root or (spec.tasks[0].name if spec.tasks else "")
    covers = {t.name: set().union(*(own[s] for s in subtasks(t.name))) for t in spec.tasks}
    most = max(len(c) for c in covers.values())
    candidates = [t.name for t in spec.tasks if len(covers[t.name]) == most]
    innermost = [t for t in candidates
                 if not any(c != t and c in subtasks(t) for c in candidates)]
    return innermost[0]


def literal_condition(net: Net, spec: ir.Spec, condition: ir.Condition) -> Condition | None:
    """Spec literals as place tests; None when a literal can never hold in this net
    (its predicate has no place here and its constant initial value contradicts it)."""
    tests: list[PlaceTest] = []
    initial = {p.name: p.initial for p in spec.predicates}
    for lit in condition:
        pos = net.place_by_label(predicate_label(lit.predicate, lit.positive))
        neg = net.place_by_label(predicate_label(lit.predicate, not lit.positive))
        if pos is not None:
            tests.append(PlaceTest(pos.id, True))
        elif neg is not None:
            tests.append(PlaceTest(neg.id, False))
        elif initial.get(lit.predicate, False) != lit.positive:
            return None  # never set in this net, and false from the start
    return tuple(tests)


def _fmt(value: float) -> str:
    return f"{value:.6g}"


def learned_spec_text(path: Path, spec: ir.Spec, modules: Sequence[ast.Module],
                      weights: Mapping[str, Mapping[str, float]], header: Sequence[str],
                      out: Path) -> str:
    """The spec at ``path`` with the choice weights replaced, a comment header, and its
    imports made relative to ``out``'s folder, so that the written file compiles."""
    text = path.read_text(encoding="utf-8-sig")
    lines = text.split("\n")
    starts = np.cumsum([0] + [len(line) + 1 for line in lines]).tolist()
    here = path.resolve()

    def offset(line: int, column: int) -> int:
        return int(starts[line - 1]) + column - 1

    edits: list[tuple[int, int, str]] = []
    notes: dict[int, str] = {}
    for choice in spec_choices(spec):
        if choice.name not in weights:
            continue
        for opt in choice.options:
            span = opt.weight.span
            if Path(span.file).resolve() != here:
                raise error("GK705", f"choice point {choice.name} is declared in {span.file}, "
                            f"not in {path}; learn -o rewrites the weights of one file", span)
            edits.append((offset(span.line, span.column), offset(span.end_line, span.end_column),
                          _fmt(weights[choice.name][opt.name])))
            notes[span.end_line] = f"learned weight (the spec had {opt.weight.value:g})"
    main = next((m for m in modules if Path(m.file).resolve() == here), None)
    for item in main.items if main is not None else ():
        if isinstance(item, ast.Import):
            lo = offset(item.span.line, item.span.column)
            hi = offset(item.span.end_line, item.span.end_column)
            q1 = text.index('"', lo)
            q2 = text.index('"', q1 + 1)
            if q2 > hi:
                continue
            target = (path.parent / item.path).resolve()
            relative = Path(os.path.relpath(target, out.parent.resolve())).as_posix()
            edits.append((q1 + 1, q2, relative))
    for begin, end, replacement in sorted(edits, reverse=True):
        text = text[:begin] + replacement + text[end:]
    lines = text.split("\n")
    for line, note in notes.items():
        lines[line - 1] = f"{lines[line - 1]}  # {note}"
    head = [f"# {h}" if h else "#" for h in header]
    return "\n".join([*head, "", *lines])


# -- the whole run -------------------------------------------------------------------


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


def _p_goal_ctmc(mdp: DecisionMDP, net: Net, goal: Condition) -> float:
    """P(goal before any other end) by gkdsl.ctmc: the graph of ``net`` (the same
    markings and edges as the MDP's, maybe other weights) with every terminal and
    never-ending marking made dead (as the MDP ends episodes there), then ``reach``."""

    graph = mdp.graph if net is mdp.net else replace(mdp.graph, net=net)
    cut = ~mdp.ending[graph.src]
    cut_graph = replace(graph, src=graph.src[cut], dst=graph.dst[cut],
                        transition=graph.transition[cut], parent=None, parent_transition=None)
    return float(reach(cut_graph, goal).probability)


def learn(mdp: DecisionMDP, settings: Settings, *, spec: str, root: str, command: str,
          goal: Condition, build_seconds: float = 0.0) -> LearnReport:
    """Learn, solve exactly, evaluate every policy, project to weights."""
    learning = q_learning(mdp, settings)
    optimum = solve_optimal(mdp, settings.gamma)
    learned = _greedy(mdp, learning.q)
    gamma = settings.gamma
    policies = {
        "before": ("the spec's weights", mdp.spec_policy),
        "after": ("learned (greedy on the averaged Q-table)", deterministic(mdp, learned)),
        "optimal": ("optimal (policy iteration)", deterministic(mdp, optimum.chosen)),
    }
    soft = settings.temperature is not None
    proj_probs = (_softmax_policy(mdp, learning.q, settings.temperature)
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
            f"{_fmt(s.min_weight)}, which",
            "stands for 0 (a .gk weight must be positive, GK301): taken about once in "
            f"{1 / s.min_weight:,.0f} decisions.",
        ]
    else:
        out += [
            f"Rule: softmax of the averaged Q-values at temperature {s.temperature:g} at each",
            "decision marking, averaged over the markings of each choice point weighted by",
            f"their expected visits under that softmax policy; floor {_fmt(s.min_weight)} "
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


def to_json(report: LearnReport) -> dict[str, Any]:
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
    finals = [_greedy(mdp, table) for table in report.learning.tables]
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
    return {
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
            "states_differing": differing,
        },
        "policy": policy,
        "learning_curve": report.curve,
        "learning": {"decisions": report.learning.steps, "truncated": report.learning.truncated},
        "notes": list(report.notes),
    }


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
        text = ", ".join(f"{o} {_fmt(w)}" for o, w in weights.items())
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


def command_line(argv: Sequence[str]) -> str:
    return " ".join(["gkdsl", *(shlex.quote(a) for a in argv)])


def _choice_points(spec: ir.Spec, net: Net) -> list[ChoicePoint]:
    """The spec's choice points that have alternatives in ``net``, in declared order."""
    present = {t.decision[0] for t in net.transitions if t.decision is not None}
    seen: dict[str, ChoicePoint] = {}
    for choice in spec_choices(spec):
        if choice.name in present and choice.name not in seen:
            seen[choice.name] = ChoicePoint(choice.name, tuple(o.name for o in choice.options),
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
    root = unit.root or spec.root or ""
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
               out: Path | None = None) -> LearnReport:
    """Everything ``gkdsl learn`` does on a compiled unit (gkdsl.pipeline.Unit)."""
    started = time.perf_counter()
    mdp, test = unit_mdp(unit, goal, max_states)
    built = time.perf_counter() - started
    assert unit.spec is not None
    root = unit.root or unit.spec.root or ""
    report = learn(mdp, settings, spec=str(unit.path), root=root, command=command,
                   goal=test, build_seconds=built)
    if out is not None:
        text = learned_spec_text(Path(unit.path), unit.spec, unit.modules,
                                 report.projection.weights, header_lines(report), out)
        report = replace(report, spec_text=text)
    return report
