"""The decision MDP of a task: its decision epochs, episode ends and rewards, built
exactly from the GSPN reachability graph (:func:`decision_mdp`).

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
sparse LU factorisation, ``X = (I - P_NN)^-1 P_NE``, never by enumerating paths (its
right-hand sides solved a block of columns at a time, and only the rows that are read
kept, so memory stays bounded for a team's thousands of decisions). Markings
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
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import breadth_first_order, connected_components

from gkdsl.analysis.graph import Condition, ReachabilityGraph, Semantics
from gkdsl.analysis.quantitative.ctmc.condition import holds
from gkdsl.analysis.quantitative.ctmc.firing import edge_values
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import error
from gkdsl.source.span import Span


class End(StrEnum):
    """How an episode ends; the columns of the end distributions, in this order."""

    GOAL = "goal"  # a marking where the goal condition holds (a terminal condition)
    TERMINAL = "terminal"  # another terminal condition
    DEAD = "dead"  # no transition enabled
    NEVER = "never"  # nothing left to decide and no end reachable: runs forever


ENDS = tuple(End)
GOAL_COLUMN, TERMINAL_COLUMN, DEAD_COLUMN, NEVER_COLUMN = range(4)  # index of each End in ENDS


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
    column[terminal & goal_mask] = size + GOAL_COLUMN
    column[terminal & ~goal_mask] = size + TERMINAL_COLUMN
    column[dead] = size + DEAD_COLUMN
    column[never] = size + NEVER_COLUMN

    total = np.bincount(src, weights=value, minlength=n)
    prob = value / total[src]
    impulse = np.zeros(src.size)
    for amount, condition, _ in rewards:
        held = holds(graph, condition)
        impulse += amount * (held[dst] & ~held[src])

    inner_at = np.full(n, -1, dtype=np.int64)
    inner_states = np.flatnonzero(inner)
    inner_at[inner_states] = np.arange(inner_states.size)
    # legs are read only from the initial marking and from a decision's successors
    leaving = np.concatenate([[0], *(dst[ptr[s]:ptr[s + 1]] for s in states.tolist())])
    solved = _solve_legs(inner_at, inner_states.size, src, dst, prob, impulse, column, size,
                         inner_at[leaving])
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
            rows = solved.rows(here[~direct])
            out += w @ rows[:, :-1]
            reward += float(w @ rows[:, -1])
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


@dataclass(frozen=True)
class _Legs:
    """The solved legs of the markings between epochs that are read: row ``at[k]`` of
    ``table`` for in-between marking ``k`` (-1: not kept), sparse."""

    at: np.ndarray  # (in-between markings,)
    table: sp.csr_matrix  # (kept, width + 1)

    def rows(self, inner: np.ndarray) -> np.ndarray:
        return np.asarray(self.table[self.at[inner]].toarray())


# Right-hand sides solved at once: a block of columns of the in-between markings,
# at most this many numbers (128 MB). All at once, the whole team's MDP (206,376
# in-between markings, 5,633 decisions) needed 9.3 GB for the right-hand side and
# as much again for the solution.
_BLOCK_NUMBERS = 1 << 24


def _solve_legs(inner_at: np.ndarray, size_n: int, src: np.ndarray, dst: np.ndarray,
                prob: np.ndarray, impulse: np.ndarray, column: np.ndarray, size: int,
                wanted: np.ndarray) -> _Legs:
    """For the ``wanted`` markings between epochs (their in-between index; -1s are
    ignored): the distribution over the epoch each reaches first (columns: decisions,
    then the four ends) and, last column, the expected reward collected on the way.
    One sparse LU of I - P_NN, its right-hand sides solved a block of columns at a
    time, of each block's solution only the wanted rows kept. Every such marking
    reaches an epoch, so the matrix is nonsingular."""
    width = size + len(ENDS)
    kept = np.unique(wanted[wanted >= 0])
    at = np.full(size_n, -1, dtype=np.int64)
    at[kept] = np.arange(kept.size)
    if size_n == 0:
        return _Legs(at, sp.csr_matrix((0, width + 1)))
    from_inner = inner_at[src] >= 0
    s, t, p, c = src[from_inner], dst[from_inner], prob[from_inner], impulse[from_inner]
    rows = inner_at[s]
    to_inner = inner_at[t] >= 0
    p_nn = sp.csr_matrix((p[to_inner], (rows[to_inner], inner_at[t[to_inner]])),
                         shape=(size_n, size_n))
    lu = spla.splu((sp.identity(size_n, format="csc") - p_nn).tocsc())
    out_rows, out_cols, out_p = rows[~to_inner], column[t[~to_inner]], p[~to_inner]
    step = max(1, _BLOCK_NUMBERS // size_n)
    blocks = []
    for lo in range(0, width + 1, step):
        hi = min(lo + step, width + 1)
        rhs = np.zeros((size_n, hi - lo))
        # np.add.at sums in edge order within each block, as one solve of all columns did
        here = (out_cols >= lo) & (out_cols < hi)
        np.add.at(rhs, (out_rows[here], out_cols[here] - lo), out_p[here])
        if hi == width + 1:
            np.add.at(rhs[:, -1], rows, p * c)
        blocks.append(sp.csr_matrix(np.asarray(lu.solve(rhs), dtype=float)[kept]))
    return _Legs(at, sp.csr_matrix(sp.hstack(blocks, format="csr")))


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
