"""Behavioural properties on small nets whose answers are known by hand."""

from __future__ import annotations

from collections import deque
from collections.abc import Callable

import numpy as np
import pytest
from util import make_net

from gkdsl.analysis.graph import NetProperty, PlaceTest, PropertyKind, ReachabilityGraph, Semantics
from gkdsl.analysis.qualitative.properties import (
    bounds,
    check,
    dead_markings,
    evaluate,
    liveness,
    reversibility,
    stable_marking,
    stable_places,
    summary,
)
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import GkError


def explore(net: Net) -> ReachabilityGraph:
    """Breadth-first P/T reachability graph (state 0 is initial), for the tests only."""
    start = tuple(int(m) for m in net.initial_marking)
    index = {start: 0}
    queue = deque([start])
    src: list[int] = []
    dst: list[int] = []
    fired: list[int] = []
    while queue:
        marking = np.array(queue.popleft())
        for t in range(len(net.transitions)):
            if np.all(marking >= net.pre[t]):
                after = tuple(int(m) for m in marking + net.incidence[t])
                if after not in index:
                    index[after] = len(index)
                    queue.append(after)
                src.append(index[tuple(int(m) for m in marking)])
                dst.append(index[after])
                fired.append(t)
    markings = np.array(sorted(index, key=index.__getitem__), dtype=np.uint32)
    return ReachabilityGraph(
        net,
        Semantics.PT,
        markings.reshape(len(index), len(net.places)),
        np.array(src, dtype=np.int64),
        np.array(dst, dtype=np.int64),
        np.array(fired, dtype=np.int32),
        np.zeros(len(index), dtype=bool),
    )


Builder = Callable[[Net], ReachabilityGraph]


def _engine(net: Net) -> ReachabilityGraph:
    graph: ReachabilityGraph = build_graph(net, Semantics.PT)
    return graph


@pytest.fixture(params=["naive", "statespace"])
def build(request: pytest.FixtureRequest) -> Builder:
    """Every test runs on graphs from the naive explorer above (no BFS tree recorded)
    and from statespace.explorer (with its tree), which must agree."""
    return explore if request.param == "naive" else _engine


def prop(kind: PropertyKind, *tests: str, bound: int | None = None) -> NetProperty:
    """Tests as place ids, '!' in front for 'holds no token'."""
    condition = tuple(PlaceTest(t.lstrip("!"), not t.startswith("!")) for t in tests)
    return NetProperty(kind.value, kind, bound, condition if tests else None)


def replay(net: Net, trace: tuple[int, ...]) -> tuple[int, ...]:
    marking = net.initial_marking.copy()
    for t in trace:
        assert np.all(marking >= net.pre[t]), "trace fires a disabled transition"
        marking = marking + net.incidence[t]
    return tuple(int(m) for m in marking)


# Idle <-> Busy: safe, live, reversible.
CYCLE = make_net({"Idle": 1, "Busy": 0}, {"start": ("Idle", "Busy"), "finish": ("Busy", "Idle")})
# A choice in p0: t0;t1 ends in p2, t2 ends in p3; p2 can be marked terminal.
CHOICE = make_net(
    {"p0": 1, "p1": 0, "p2": 0, "p3": 0},
    {"t0": ("p0", "p1"), "t1": ("p1", "p2"), "t2": ("p0", "p3")},
)
# a/b cycle between p0 and p1; c leaves for p2, where d loops forever (d reads and
# writes p2 and q, which it never changes).
TRAP = make_net(
    {"p0": 1, "p1": 0, "p2": 0, "q": 1},
    {"a": ("p0", "p1"), "b": ("p1", "p0"), "c": ("p0", "p2"), "d": ("p2 q", "p2 q")},
)
# Two tokens on the cycle: bounded by 2, not safe.
TWO = make_net({"Idle": 2, "Busy": 0}, {"start": ("Idle", "Busy"), "finish": ("Busy", "Idle")})


def test_bounds(build: Builder) -> None:
    b = bounds(build(CYCLE))
    assert (b.per_place, b.max_in_place, b.max_per_marking, b.safe) == ((1, 1), 1, 1, True)
    b = bounds(build(TWO))
    assert (b.per_place, b.max_in_place, b.max_per_marking, b.safe) == ((2, 2), 2, 2, False)
    b = bounds(build(CHOICE))
    assert (b.per_place, b.max_in_place, b.max_per_marking, b.safe) == ((1, 1, 1, 1), 1, 1, True)


def test_dead_markings_with_shortest_traces_and_terminal_split(build: Builder) -> None:
    graph = build(CHOICE)
    found = dead_markings(graph)
    assert found.deadlock_count == 2 and found.terminal_count == 0
    traces = {d.trace for d in found.deadlocks}
    assert traces == {(2,), (0, 1)}
    for d in found.deadlocks:
        assert replay(CHOICE, d.trace) == d.marking == tuple(graph.markings[d.state])
    split = dead_markings(graph, terminal=[(PlaceTest("p2"),)])
    assert [d.marking for d in split.deadlocks] == [(0, 0, 0, 1)]
    assert [d.marking for d in split.terminal] == [(0, 0, 1, 0)]
    assert split.terminal[0].terminal and not split.deadlocks[0].terminal
    assert dead_markings(build(CYCLE)).deadlock_count == 0


def test_dead_marking_limit_keeps_the_nearest(build: Builder) -> None:
    limited = dead_markings(build(CHOICE), limit=1)
    assert limited.deadlock_count == 2 and [d.trace for d in limited.deadlocks] == [(2,)]


def test_liveness(build: Builder) -> None:
    cycle = liveness(build(CYCLE))
    assert cycle.live == (True, True) and cycle.live_net and cycle.quasi_live
    trap = liveness(build(TRAP))
    assert trap.fires == (True, True, True, True) and trap.quasi_live
    assert trap.live == (False, False, False, True) and not trap.live_net
    assert trap.non_live_transitions == ("a", "b", "c")
    choice = liveness(build(CHOICE))
    assert choice.live == (False, False, False) and choice.dead_transitions == ()


def test_dead_transition(build: Builder) -> None:
    net = make_net({"p": 1, "q": 0}, {"go": ("p", "q"), "never": ("q q", "p")})
    result = liveness(build(net))
    assert result.fires == (True, False) and result.dead_transitions == ("never",)
    assert not result.quasi_live


def test_reversibility_and_home_states(build: Builder) -> None:
    cycle = reversibility(build(CYCLE))
    assert cycle.reversible and cycle.components == 1
    assert cycle.home_states is not None and list(cycle.home_states) == [0, 1]
    trap = reversibility(build(TRAP))
    assert not trap.reversible and trap.home_states is not None
    graph = build(TRAP)
    assert [tuple(graph.markings[s]) for s in trap.home_states] == [(0, 0, 1, 1)]
    assert reversibility(build(CHOICE)).home_states is None  # two bottom components


def test_stable_places(build: Builder) -> None:
    graph = build(TRAP)
    assert stable_places(graph) == ("q",) and stable_marking(graph)
    assert not stable_marking(build(CYCLE))


def test_summary_matches_the_parts(build: Builder) -> None:
    graph = build(TRAP)
    s = summary(graph)
    assert (s.states, s.edges, s.deadlock, s.stable_marking, s.reversible) == (
        3,
        4,
        False,
        True,
        False,
    )
    assert s.liveness == liveness(graph) and s.bounds == bounds(graph)


def test_hand_built_graph_with_parallel_edges() -> None:
    # Two transitions lead from state 0 to state 1: either is a shortest trace.
    net = make_net({"p": 1, "q": 0}, {"x": ("p", "q"), "y": ("p", "q")})
    graph = ReachabilityGraph(
        net,
        Semantics.PT,
        np.array([[1, 0], [0, 1]], dtype=np.uint8),
        np.array([0, 0], dtype=np.int64),
        np.array([1, 1], dtype=np.int64),
        np.array([1, 0], dtype=np.int32),
        np.zeros(2, dtype=bool),
    )
    (dead,) = dead_markings(graph).deadlocks
    assert dead.state == 1 and dead.trace in {(0,), (1,)}


# -- declared properties ---------------------------------------------------------


def test_safe_and_bounded(build: Builder) -> None:
    two = build(TWO)
    assert check(build(CYCLE), prop(PropertyKind.SAFE)).holds
    assert check(two, prop(PropertyKind.BOUNDED, bound=2)).holds
    over = check(two, prop(PropertyKind.BOUNDED, bound=1))
    assert not over.holds and over.trace is not None
    assert max(replay(TWO, over.trace)) > 1


def test_safe_witness_is_shortest(build: Builder) -> None:
    # Idle starts with 2 tokens, so the initial marking itself is not safe.
    result = check(build(TWO), prop(PropertyKind.SAFE))
    assert not result.holds and result.trace == () and result.state == 0


def test_always_never_reachable(build: Builder) -> None:
    graph = build(CHOICE)
    never = check(graph, prop(PropertyKind.NEVER, "p2"))
    assert not never.holds and never.trace == (0, 1)
    assert replay(CHOICE, never.trace)[2] == 1
    reach = check(graph, prop(PropertyKind.REACHABLE, "p3", "!p0"))
    assert reach.holds and reach.trace == (2,)
    assert not check(graph, prop(PropertyKind.REACHABLE, "p2", "p3")).holds
    always = check(graph, prop(PropertyKind.ALWAYS, "!p2"))
    assert not always.holds and always.trace == (0, 1)
    assert check(build(CYCLE), prop(PropertyKind.NEVER, "Idle", "Busy")).holds
    assert check(build(CYCLE), prop(PropertyKind.ALWAYS, "!Idle", "!Busy")).trace == ()


def test_deadlock_free_respects_terminal_markings(build: Builder) -> None:
    graph = build(CHOICE)
    result = check(graph, prop(PropertyKind.DEADLOCK_FREE))
    assert not result.holds and result.trace == (2,)
    ends = [(PlaceTest("p2"),), (PlaceTest("p3"),)]
    assert check(graph, prop(PropertyKind.DEADLOCK_FREE), terminal=ends).holds
    only_p2 = check(graph, prop(PropertyKind.DEADLOCK_FREE), terminal=ends[:1])
    assert not only_p2.holds and only_p2.trace == (2,)


def test_live_quasi_live_reversible_with_witnesses(build: Builder) -> None:
    graph = build(TRAP)
    results = evaluate(
        graph,
        [prop(PropertyKind.LIVE), prop(PropertyKind.QUASI_LIVE), prop(PropertyKind.REVERSIBLE)],
    )
    live, quasi, reversible = results
    assert not live.holds and live.trace == (2,) and "'a' can never fire again" in live.message
    assert quasi.holds
    assert not reversible.holds and reversible.trace == (2,)
    cycle = evaluate(build(CYCLE), [prop(PropertyKind.LIVE), prop(PropertyKind.REVERSIBLE)])
    assert all(r.holds and r.trace is None for r in cycle)


def test_quasi_live_failure_names_the_dead_transition(build: Builder) -> None:
    net = make_net({"p": 1, "q": 0}, {"go": ("p", "q"), "never": ("q q", "p")})
    result = check(build(net), prop(PropertyKind.QUASI_LIVE))
    assert not result.holds and "never" in result.message


def test_unknown_place_in_a_condition_is_gk101(build: Builder) -> None:
    bad = NetProperty("never Ghost", PropertyKind.NEVER, condition=(PlaceTest("Ghost"),))
    with pytest.raises(GkError) as info:
        check(build(CYCLE), bad)
    assert info.value.diagnostics[0].code == "GK101"
