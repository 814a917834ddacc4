"""Behavioural properties read off a complete reachability graph.

Every function here is pure: it takes a :class:`ReachabilityGraph` and returns
a small frozen record. The graphs can have millions of states, so the work is
done on the numpy arrays and with scipy's sparse graph routines (BFS, strongly
connected components); no per-state Python objects are made, except for the
few markings that are reported with a firing sequence.

Liveness rests on one fact: from every reachable marking some bottom strongly
connected component (one that no edge leaves) is reachable, and inside it
every edge can be taken again and again. So a transition is live (L4) iff
every bottom component contains an edge labelled with it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import breadth_first_order, connected_components, dijkstra

from gkdsl.analysis.graph import Condition, NetProperty, PropertyKind, ReachabilityGraph
from gkdsl.source.diagnostics import error

Trace = tuple[int, ...]  # transition indices, fired in order from the initial marking


# -- records ---------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Bounds:
    per_place: tuple[int, ...]  # the most tokens each place holds, in net place order
    max_in_place: int  # the MCC's max_token_in_place
    max_per_marking: int  # the MCC's max_token_per_marking
    safe: bool  # no place ever holds more than one token


@dataclass(frozen=True, slots=True)
class DeadMarking:
    state: int
    marking: tuple[int, ...]  # tokens per place, in net place order
    trace: Trace  # a shortest firing sequence from the initial marking
    terminal: bool  # satisfies one of the terminal conditions: an intended end


@dataclass(frozen=True, slots=True)
class DeadMarkings:
    deadlocks: tuple[DeadMarking, ...]  # dead and not terminal: the bad ones
    terminal: tuple[DeadMarking, ...]
    deadlock_count: int  # may exceed len(deadlocks) when a limit was given
    terminal_count: int


@dataclass(frozen=True, slots=True)
class Liveness:
    fires: tuple[bool, ...]  # per transition: L1, it fires on some edge
    live: tuple[bool, ...]  # per transition: L4, it can always fire again
    dead_transitions: tuple[str, ...]  # ids of transitions that never fire
    non_live_transitions: tuple[str, ...]  # ids of transitions that are not L4
    quasi_live: bool  # every transition is L1 (the MCC's QuasiLiveness)
    live_net: bool  # every transition is L4 (the MCC's Liveness)


@dataclass(frozen=True, eq=False)
class Reversibility:
    reversible: bool  # the initial marking is reachable from every reachable marking
    components: int  # strongly connected components of the graph
    # States reachable from every reachable marking (the bottom component, when there is
    # exactly one); None when there are several bottom components and so no home state.
    home_states: np.ndarray | None


@dataclass(frozen=True, slots=True)
class PropertyResult:
    property: NetProperty
    holds: bool
    # For a failed safe/bounded/always/never/deadlock_free/live/reversible: a shortest
    # sequence to a marking that shows it; for a reachable that holds: one reaching it.
    trace: Trace | None = None
    state: int | None = None  # the state the trace ends in
    message: str = ""


# -- shared structure ------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class _Components:
    labels: np.ndarray  # (states,) component of each state
    count: int
    bottom: np.ndarray  # (count,) bool: no edge leaves the component


@dataclass(frozen=True, eq=False)
class _Tree:
    """A BFS tree from state 0: the last edge of a shortest path to each state."""

    parent: np.ndarray  # (states,) previous state, -1 for the root and unreachable ones
    via: np.ndarray  # (states,) transition fired from the parent, -1 likewise
    # (states,) edges from state 0, -1 if unreachable; None when the states are numbered
    # in BFS order (build_graph's tree), so that a lower index is never farther away.
    depth: np.ndarray | None

    def trace(self, state: int) -> Trace:
        steps: list[int] = []
        while self.parent[state] >= 0:
            steps.append(int(self.via[state]))
            state = int(self.parent[state])
        return tuple(reversed(steps))

    def nearest(self, mask: np.ndarray) -> int | None:
        """The state in ``mask`` closest to the initial marking (lowest index on ties)."""
        if self.depth is None:
            first = int(np.argmax(mask)) if mask.size else 0
            return first if mask.size and mask[first] else None
        candidates = np.flatnonzero(mask & (self.depth >= 0))
        if candidates.size == 0:
            return None
        return int(candidates[np.argmin(self.depth[candidates])])

    def by_distance(self, states: np.ndarray) -> np.ndarray:
        if self.depth is None:
            return np.sort(states)
        return states[np.argsort(self.depth[states], kind="stable")]


def _adjacency(graph: ReachabilityGraph) -> csr_matrix:
    """The edges as a CSR matrix with int32 indices, what scipy's graph routines work
    on, so that they convert no copy of their own. The column indices are graph.dst
    itself when it is int32 and listed by source (build_graph's), and the weights are
    one float64 1.0 seen through a zero stride: breadth-first search and the strong
    components read the structure only, so neither costs 12 bytes an edge."""
    n = graph.states
    index = np.int32 if max(n, graph.edges) < 2**31 else np.int64
    indptr = np.zeros(n + 1, dtype=index)
    np.cumsum(np.bincount(graph.src, minlength=n), out=indptr[1:])
    if graph.edges and not bool(np.all(graph.src[1:] >= graph.src[:-1])):
        # build_graph lists edges by source; a graph made elsewhere may not
        order = np.argsort(graph.src, kind="stable")
        indices = graph.dst[order].astype(index)
    else:
        indices = np.asarray(graph.dst, dtype=index)
    ones = np.broadcast_to(np.float64(1.0), (graph.edges,))
    return csr_matrix((ones, indices, indptr), shape=(n, n))


def _merged(adjacency: csr_matrix) -> csr_matrix:
    """A copy without parallel edges, with real weights: scipy's strong components loop
    for ever on repeated column indices, and merging them writes the indices and
    weights in place (which may be graph.dst's and a read-only view)."""
    merged = csr_matrix((np.ones(adjacency.indices.size), adjacency.indices.copy(),
                         adjacency.indptr.copy()), shape=adjacency.shape)
    merged.sum_duplicates()
    return merged


def _out_degree(graph: ReachabilityGraph) -> np.ndarray:
    """Edges leaving each state. build_graph lists edges by source: then a search of the
    sorted sources, which reads them once, where a count converts them all to intp."""
    src, n = graph.src, graph.states
    if src.size and bool(np.all(src[1:] >= src[:-1])):
        ends = np.searchsorted(src, np.arange(n + 1, dtype=src.dtype))
        degree: np.ndarray = np.diff(ends)
        return degree
    return np.bincount(src, minlength=n)


def _components(graph: ReachabilityGraph, out_degree: np.ndarray | None = None) -> _Components:
    """Strongly connected components and which of them are bottom ones.

    Two common shapes are told in linear time without the general algorithm, which
    costs twenty times a breadth-first search: no edge leads to a lower state number
    (then there is no cycle but self-loops, every state a component of its own), and
    every state reaches the initial one back (then the graph is one component).
    Otherwise scipy's strongly connected components, linear too."""
    n, src, dst = graph.states, graph.src, graph.dst
    if n == 0:
        return _Components(np.zeros(0, dtype=np.int32), 0, np.zeros(0, dtype=bool))
    if not bool((dst < src).any()):
        labels = np.arange(n, dtype=np.int32)
        # a state is a bottom component iff each of its edges is a self-loop
        degree = _out_degree(graph) if out_degree is None else out_degree
        bottom = degree == np.bincount(src[src == dst], minlength=n)
        return _Components(labels, n, bottom)
    adjacency = _adjacency(graph)  # built only now: the acyclic case does without it
    if _everyone_reached(adjacency) and _everyone_reached(_reversed(adjacency)):
        return _Components(np.zeros(n, dtype=np.int32), 1, np.ones(1, dtype=bool))
    count, labels = connected_components(_merged(adjacency), directed=True,
                                         connection="strong")
    source_label = labels[src]
    leaving = source_label != labels[dst]
    bottom = np.ones(count, dtype=bool)
    bottom[source_label[leaving]] = False
    return _Components(labels, int(count), bottom)


def _reversed(adjacency: csr_matrix) -> csr_matrix:
    """The edges turned round, by scipy's counting sort over one-byte weights (a float64
    copy of them would cost 8 bytes an edge); the result shares the zero-stride ones."""
    edges = adjacency.indices.size
    marks = csr_matrix((np.ones(edges, dtype=np.int8), adjacency.indices, adjacency.indptr),
                       shape=adjacency.shape)
    flipped = marks.T.tocsr()
    return csr_matrix((adjacency.data[:edges], flipped.indices, flipped.indptr),
                      shape=flipped.shape)


def _everyone_reached(adjacency: csr_matrix) -> bool:
    """Every state is reached from state 0 along the edges of ``adjacency``."""
    order = breadth_first_order(adjacency, 0, directed=True, return_predecessors=False)
    return bool(order.size == adjacency.shape[0])


def _tree(graph: ReachabilityGraph) -> _Tree:
    if graph.parent is not None and graph.parent_transition is not None:
        return _Tree(graph.parent, graph.parent_transition, None)
    # Unweighted Dijkstra is a BFS done in C; it returns hop counts and predecessors
    # without a Python loop over the (possibly millions of) states.
    distances, predecessors = dijkstra(
        _adjacency(graph), directed=True, indices=0, unweighted=True, return_predecessors=True
    )
    parent = np.where(predecessors < 0, -1, predecessors).astype(np.int64)
    depth = np.where(np.isfinite(distances), distances, -1).astype(np.int64)
    return _Tree(parent, _tree_edges(graph, parent), depth)


def _tree_edges(graph: ReachabilityGraph, parent: np.ndarray) -> np.ndarray:
    """The transition on an edge parent[v] -> v, for every v with a parent."""
    n = np.int64(graph.states)
    keys = graph.src.astype(np.int64) * n + graph.dst.astype(np.int64)
    order = np.argsort(keys, kind="stable")
    children = np.flatnonzero(parent >= 0)
    wanted = parent[children] * n + children
    found = order[np.searchsorted(keys[order], wanted)]
    via = np.full(graph.states, -1, dtype=np.int64)
    via[children] = graph.transition[found]
    return via


class Analysis:
    """The structure the properties share (BFS tree, components, out-degrees) for one
    graph, each piece computed once, when a property first needs it: pass one
    Analysis to every check of the same graph instead of the graph itself."""

    def __init__(self, graph: ReachabilityGraph) -> None:
        self.graph = graph

    @cached_property
    def tree(self) -> _Tree:
        return _tree(self.graph)

    @cached_property
    def components(self) -> _Components:
        return _components(self.graph, self.out_degree)

    @cached_property
    def out_degree(self) -> np.ndarray:
        return _out_degree(self.graph)


_Analysis = Analysis


def _analysis(of: ReachabilityGraph | Analysis) -> Analysis:
    return of if isinstance(of, Analysis) else Analysis(of)


# -- bounds and stability ------------------------------------------------------------


def bounds(graph: ReachabilityGraph) -> Bounds:
    markings = graph.markings
    if markings.shape[1] == 0:
        return Bounds((), 0, 0, True)
    per_place = markings.max(axis=0)
    max_in_place = int(per_place.max())
    max_per_marking = int(markings.sum(axis=1, dtype=np.int64).max())
    return Bounds(
        tuple(int(k) for k in per_place), max_in_place, max_per_marking, max_in_place <= 1
    )


def stable_places(graph: ReachabilityGraph) -> tuple[str, ...]:
    """Places whose token count is the same in every reachable marking."""
    markings = graph.markings
    same = markings.min(axis=0) == markings.max(axis=0)
    return tuple(graph.net.places[i].id for i in np.flatnonzero(same))


def stable_marking(graph: ReachabilityGraph) -> bool:
    """The MCC's StableMarking: some place never changes its token count."""
    return bool(stable_places(graph))


# -- conditions --------------------------------------------------------------------


def satisfying(
    graph: ReachabilityGraph, condition: Condition, prop: NetProperty | None = None
) -> np.ndarray:
    """(states,) bool: the markings where every test of the conjunction holds."""
    mask = np.ones(graph.states, dtype=bool)
    index = graph.net.place_index
    for test in condition:
        if test.place not in index:
            where = f"property '{prop.name}'" if prop else "a condition"
            raise error(
                "GK101",
                f"{where} reads place '{test.place}', which is not in the net",
                prop.span if prop else None,
            )
        column = graph.markings[:, index[test.place]]
        mask &= (column > 0) if test.positive else (column == 0)
    return mask


def _any_of(graph: ReachabilityGraph, conditions: Iterable[Condition]) -> np.ndarray:
    mask = np.zeros(graph.states, dtype=bool)
    for condition in conditions:
        mask |= satisfying(graph, condition)
    return mask


# -- dead markings ---------------------------------------------------------------------


def dead_markings(
    graph: ReachabilityGraph | Analysis, terminal: Sequence[Condition] = (),
    limit: int | None = None
) -> DeadMarkings:
    """Markings without a successor, each with a shortest firing sequence to it.

    A dead marking satisfying any of the ``terminal`` conditions is an intended end
    (the task finished), the others are deadlocks. With ``limit``, only that many of
    each kind get a record (those nearest the initial marking); the counts are exact.
    """
    return _dead_markings(_analysis(graph), terminal, limit)


def _dead_markings(
    analysis: _Analysis, terminal: Sequence[Condition], limit: int | None
) -> DeadMarkings:
    graph = analysis.graph
    dead = analysis.out_degree == 0
    ends = _any_of(graph, terminal) & dead
    stuck = dead & ~ends
    return DeadMarkings(
        deadlocks=_records(analysis, stuck, False, limit),
        terminal=_records(analysis, ends, True, limit),
        deadlock_count=int(stuck.sum()),
        terminal_count=int(ends.sum()),
    )


def _records(
    analysis: _Analysis, mask: np.ndarray, terminal: bool, limit: int | None
) -> tuple[DeadMarking, ...]:
    states = np.flatnonzero(mask)
    if states.size == 0:
        return ()
    tree = analysis.tree
    states = tree.by_distance(states)[:limit]
    markings = analysis.graph.markings
    return tuple(
        DeadMarking(int(s), tuple(int(k) for k in markings[s]), tree.trace(int(s)), terminal)
        for s in states
    )


# -- liveness and reversibility ----------------------------------------------------------


def liveness(graph: ReachabilityGraph | Analysis) -> Liveness:
    return _liveness(_analysis(graph))


def _live_mask(analysis: _Analysis) -> np.ndarray:
    """(transitions,) bool: t labels an edge inside every bottom component.

    Marked in a (bottom components x transitions) table of flags, linear in the
    edges, rather than by sorting the (component, transition) pairs; only a table
    too large for memory falls back to the sort."""
    graph, components = analysis.graph, analysis.components
    transitions = len(graph.net.transitions)
    bottom_ids = np.flatnonzero(components.bottom)
    if bottom_ids.size == 0 or transitions == 0:
        return np.zeros(transitions, dtype=bool)
    if components.count == 1:  # one component, a bottom one: every edge is inside it
        return np.asarray(np.bincount(graph.transition, minlength=transitions) > 0)
    if bool((analysis.out_degree == 0).any()):  # a dead state: a bottom one with no edge
        return np.zeros(transitions, dtype=bool)
    inside = components.bottom[components.labels[graph.src]]
    rank = np.full(components.count, -1, dtype=np.int64)  # bottom components as 0..b-1
    rank[bottom_ids] = np.arange(bottom_ids.size)
    which = rank[components.labels[graph.src[inside]]]
    fired = graph.transition[inside]
    if which.size < bottom_ids.size:  # then some bottom component has no edge: a dead state
        return np.zeros(transitions, dtype=bool)
    if bottom_ids.size * transitions <= _LIVE_TABLE:
        table = np.zeros((bottom_ids.size, transitions), dtype=bool)
        table[which, fired] = True
        return np.asarray(table.all(axis=0))
    pairs = np.unique(which * transitions + fired.astype(np.int64))
    return np.bincount(pairs % transitions, minlength=transitions) == bottom_ids.size


_LIVE_TABLE = 1 << 26  # flags (bytes) in the component x transition table


def _liveness(analysis: _Analysis) -> Liveness:
    graph = analysis.graph
    count = len(graph.net.transitions)
    fires = np.zeros(count, dtype=bool)
    fires[graph.transition] = True
    live = _live_mask(analysis)
    ids = [t.id for t in graph.net.transitions]
    return Liveness(
        fires=tuple(bool(f) for f in fires),
        live=tuple(bool(x) for x in live),
        dead_transitions=tuple(ids[i] for i in np.flatnonzero(~fires)),
        non_live_transitions=tuple(ids[i] for i in np.flatnonzero(~live)),
        quasi_live=bool(fires.all()),
        live_net=bool(live.all()),
    )


def reversibility(graph: ReachabilityGraph | Analysis) -> Reversibility:
    components = _analysis(graph).components
    bottoms = np.flatnonzero(components.bottom)
    home = np.flatnonzero(components.labels == bottoms[0]) if bottoms.size == 1 else None
    return Reversibility(components.count == 1, components.count, home)


# -- declared properties --------------------------------------------------------------------


def evaluate(
    graph: ReachabilityGraph | Analysis,
    properties: Sequence[NetProperty],
    terminal: Sequence[Condition] = (),
) -> tuple[PropertyResult, ...]:
    """Check each declared property on the graph; the graph must be complete."""
    analysis = _analysis(graph)
    return tuple(_check(analysis, prop, terminal) for prop in properties)


def check(
    graph: ReachabilityGraph, prop: NetProperty, terminal: Sequence[Condition] = ()
) -> PropertyResult:
    return _check(_Analysis(graph), prop, terminal)


def _check(analysis: _Analysis, prop: NetProperty, terminal: Sequence[Condition]) -> PropertyResult:
    graph = analysis.graph
    kind = prop.kind
    if kind in (PropertyKind.SAFE, PropertyKind.BOUNDED):
        return _bounded(analysis, prop, 1 if kind is PropertyKind.SAFE else _bound(prop))
    if kind is PropertyKind.ALWAYS:
        return _violation(
            analysis,
            prop,
            ~satisfying(graph, _condition(prop), prop),
            "a reachable marking breaks it",
        )
    if kind is PropertyKind.NEVER:
        return _violation(
            analysis,
            prop,
            satisfying(graph, _condition(prop), prop),
            "a reachable marking satisfies it",
        )
    if kind is PropertyKind.REACHABLE:
        return _reachable(analysis, prop)
    if kind is PropertyKind.DEADLOCK_FREE:
        dead = (analysis.out_degree == 0) & ~_any_of(graph, terminal)
        return _violation(analysis, prop, dead, "a reachable marking is dead and not terminal")
    if kind is PropertyKind.QUASI_LIVE:
        return _quasi_live(analysis, prop)
    if kind is PropertyKind.LIVE:
        return _live(analysis, prop)
    return _reversible(analysis, prop)


def _bound(prop: NetProperty) -> int:
    if prop.bound is None:
        raise ValueError(f"property {prop.name!r} is 'bounded' without a bound")
    return prop.bound


def _condition(prop: NetProperty) -> Condition:
    if prop.condition is None:
        raise ValueError(f"property {prop.name!r} needs a condition")
    return prop.condition


def _violation(analysis: _Analysis, prop: NetProperty, bad: np.ndarray, why: str) -> PropertyResult:
    """Holds iff no state is ``bad``; otherwise the shortest way to a bad one."""
    state = analysis.tree.nearest(bad)
    if state is None:
        return PropertyResult(prop, True)
    trace = analysis.tree.trace(state)
    return PropertyResult(prop, False, trace, state, f"{why} (after {len(trace)} firings)")


def _bounded(analysis: _Analysis, prop: NetProperty, k: int) -> PropertyResult:
    over = np.asarray((analysis.graph.markings > k).any(axis=1))
    return _violation(analysis, prop, over, f"a place holds more than {k} tokens")


def _reachable(analysis: _Analysis, prop: NetProperty) -> PropertyResult:
    state = analysis.tree.nearest(satisfying(analysis.graph, _condition(prop), prop))
    if state is None:
        return PropertyResult(prop, False, message="no reachable marking satisfies it")
    trace = analysis.tree.trace(state)
    return PropertyResult(prop, True, trace, state, f"reached after {len(trace)} firings")


def _quasi_live(analysis: _Analysis, prop: NetProperty) -> PropertyResult:
    result = _liveness(analysis)
    if result.quasi_live:
        return PropertyResult(prop, True)
    names = ", ".join(result.dead_transitions)
    return PropertyResult(prop, False, message=f"transitions that never fire: {names}")


def _live(analysis: _Analysis, prop: NetProperty) -> PropertyResult:
    live = _live_mask(analysis)
    if live.all():
        return PropertyResult(prop, True)
    # A witness: the nearest marking in a bottom component where some non-live
    # transition can never fire again.
    graph, components = analysis.graph, analysis.components
    missing = _bottoms_lacking(analysis, int(np.flatnonzero(~live)[0]))
    state = analysis.tree.nearest(np.isin(components.labels, missing))
    ids = [graph.net.transitions[i].id for i in np.flatnonzero(~live)]
    message = f"not live: {', '.join(ids)}"
    if state is None:  # cannot happen on a graph whose states are all reachable
        return PropertyResult(prop, False, message=message)
    trace = analysis.tree.trace(state)
    message += f"; after {len(trace)} firings '{ids[0]}' can never fire again"
    return PropertyResult(prop, False, trace, state, message)


def _bottoms_lacking(analysis: _Analysis, transition: int) -> np.ndarray:
    graph, components = analysis.graph, analysis.components
    on_t = graph.transition == transition
    having = np.unique(components.labels[graph.src[on_t]])
    bottoms = np.flatnonzero(components.bottom)
    return bottoms[~np.isin(bottoms, having)]


def _reversible(analysis: _Analysis, prop: NetProperty) -> PropertyResult:
    components = analysis.components
    outside = np.asarray(components.labels != components.labels[0])
    return _violation(
        analysis, prop, outside, "a reachable marking from which the initial one cannot be reached"
    )


@dataclass(frozen=True, slots=True)
class Summary:
    """Everything the MCC reports about a state space, in one pass."""

    states: int
    edges: int
    bounds: Bounds
    deadlock: bool  # a dead marking is reachable
    stable_marking: bool
    stable_places: tuple[str, ...]
    liveness: Liveness
    reversible: bool


def summary(graph: ReachabilityGraph) -> Summary:
    analysis = _Analysis(graph)
    stable = stable_places(graph)
    return Summary(
        states=graph.states,
        edges=graph.edges,
        bounds=bounds(graph),
        deadlock=bool((analysis.out_degree == 0).any()),
        stable_marking=bool(stable),
        stable_places=stable,
        liveness=_liveness(analysis),
        reversible=analysis.components.count == 1,
    )
