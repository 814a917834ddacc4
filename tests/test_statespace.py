"""The reachability-graph engine: MCC figures, GSPN rules, limits, and a naive oracle."""

from __future__ import annotations

from collections import deque

import numpy as np
import pytest
from _mcc_loader import MCC_DIR, Expected, expected, load
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gkdsl.analysis.graph import ReachabilityGraph, Semantics
from gkdsl.analysis.statespace.bounds import place_bounds
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.analysis.statespace.packing import lane_layout
from gkdsl.analysis.statespace.paths import path_from_parents, shortest_path
from gkdsl.net.model import Arc, Kind, Net, Origin, Place, Transition
from gkdsl.source.diagnostics import GkError

BENCHMARKS = {"Philosophers-PT-000010", "RobotManipulation-PT-00005"}
SMALL = [e for e in expected() if e.model not in BENCHMARKS]


# -- helpers -------------------------------------------------------------------------


def _net(
    places: dict[str, int],
    transitions: list[tuple[str, Kind, int]],
    arcs: list[tuple[str, str, int]],
    inhibitors: list[tuple[str, str, int]] = (),  # type: ignore[assignment]
    capacity: dict[str, int] | None = None,
) -> Net:
    cap = capacity or {}
    return Net(
        "test",
        tuple(Place(p, p, m, capacity=cap.get(p, 0)) for p, m in places.items()),
        tuple(Transition(t, t, kind, 1.0, priority) for t, kind, priority in transitions),
        tuple(Arc(s, d, w) for s, d, w in arcs)
        + tuple(Arc(s, d, w, inhibitor=True) for s, d, w in inhibitors),
    )


def _exp(name: str) -> tuple[str, Kind, int]:
    return (name, Kind.EXPONENTIAL, 1)


def _imm(name: str, priority: int = 1) -> tuple[str, Kind, int]:
    return (name, Kind.IMMEDIATE, priority)


def _code(excinfo: pytest.ExceptionInfo[GkError]) -> str:
    return excinfo.value.diagnostics[0].code


def _edges(graph: ReachabilityGraph) -> set[tuple[int, int, int]]:
    return set(zip(graph.src.tolist(), graph.transition.tolist(), graph.dst.tolist(), strict=True))


def _check_consistent(graph: ReachabilityGraph) -> None:
    """Structural facts every graph must have, whatever the net."""
    net = graph.net
    m = graph.markings.astype(np.int64)
    assert np.array_equal(m[0], net.initial_marking)
    assert np.all(np.diff(graph.src) >= 0), "edges ordered by source"
    assert np.array_equal(m[graph.dst], m[graph.src] + net.incidence[graph.transition])
    assert np.unique(m, axis=0).shape[0] == graph.states, "one state per marking"
    pairs = graph.src * max(1, len(net.transitions)) + graph.transition
    assert np.unique(pairs).size == pairs.size, "one edge per (state, transition)"
    assert graph.parent is not None and graph.parent_transition is not None
    assert graph.parent[0] == -1
    for s in np.linspace(0, graph.states - 1, num=min(graph.states, 25)).astype(int):
        replay = m[0].copy()
        for t in shortest_path(graph, int(s)):
            replay = replay + net.incidence[t]
        assert np.array_equal(replay, m[s])


# -- the Model Checking Contest nets -------------------------------------------------------


@pytest.mark.parametrize("case", SMALL, ids=[e.model for e in SMALL])
def test_mcc_state_space(case: Expected) -> None:
    graph = build_graph(load(MCC_DIR / f"{case.model}.pnml"))
    assert (graph.states, graph.edges) == (case.states, case.rg_edges)
    markings = graph.markings.astype(np.int64)
    assert int(markings.max()) == case.max_token_in_place
    assert int(markings.sum(axis=1).max()) == case.max_token_per_marking
    dead = np.bincount(graph.src, minlength=graph.states) == 0
    assert bool(dead.any()) == case.deadlock
    assert graph.markings.dtype.kind == "u"
    assert not graph.vanishing.any()  # MCC nets have no immediate transitions
    _check_consistent(graph)


def test_mcc_nets_are_all_listed() -> None:
    on_disk = {p.stem for p in MCC_DIR.glob("*.pnml")}
    assert on_disk == {e.model for e in expected()}


def test_place_bounds_hold_and_double_exponent_is_not_structurally_bounded() -> None:
    net = load(MCC_DIR / "RobotManipulation-PT-00001.pnml")
    bounds = place_bounds(net)
    assert bounds is not None
    assert np.all(build_graph(net).markings.max(axis=0) <= bounds)
    assert place_bounds(load(MCC_DIR / "DoubleExponent-PT-001.pnml")) is None


# -- GSPN rules ----------------------------------------------------------------------------


def _race() -> Net:
    """p0 can leave by a timed transition or two immediate ones of different priority."""
    return _net(
        {"p0": 1, "slow": 0, "low": 0, "high": 0},
        [_exp("t_slow"), _imm("t_low", 1), _imm("t_high", 2)],
        [("p0", "t_slow", 1), ("t_slow", "slow", 1), ("p0", "t_low", 1), ("t_low", "low", 1)]
        + [("p0", "t_high", 1), ("t_high", "high", 1)],
    )


def test_gspn_fires_only_the_highest_priority_immediate_transitions() -> None:
    graph = build_graph(_race(), Semantics.GSPN)
    assert graph.states == 2
    assert _edges(graph) == {(0, 2, 1)}
    assert graph.vanishing.tolist() == [True, False]


def test_pt_semantics_ignores_kinds_but_still_marks_vanishing() -> None:
    graph = build_graph(_race(), Semantics.PT)
    assert graph.states == 4
    assert {t for _, t, _ in _edges(graph)} == {0, 1, 2}
    assert graph.vanishing.tolist() == [True, False, False, False]


def test_gspn_equal_priorities_all_fire_and_tangible_markings_fire_timed_ones() -> None:
    net = _net(
        {"a": 1, "b": 0, "c": 0, "d": 0},
        [_imm("i1"), _imm("i2"), _exp("e1"), _exp("e2")],
        [("a", "i1", 1), ("i1", "b", 1), ("a", "i2", 1), ("i2", "c", 1)]
        + [("b", "e1", 1), ("e1", "d", 1), ("b", "e2", 1), ("e2", "a", 1)],
    )
    graph = build_graph(net, Semantics.GSPN)
    m = graph.markings.tolist()
    by_marking = {tuple(row): i for i, row in enumerate(m)}
    b = by_marking[(0, 1, 0, 0)]
    assert {t for s, t, _ in _edges(graph) if s == 0} == {0, 1}
    assert {t for s, t, _ in _edges(graph) if s == b} == {2, 3}
    assert graph.vanishing[0] and not graph.vanishing[b]


def test_immediate_priority_beats_an_enabled_timed_transition_elsewhere() -> None:
    net = _net(
        {"x": 1, "y": 1, "x2": 0, "y2": 0},
        [_exp("timed"), _imm("instant", 3)],
        [("x", "timed", 1), ("timed", "x2", 1), ("y", "instant", 1), ("instant", "y2", 1)],
    )
    graph = build_graph(net, Semantics.GSPN)
    assert {t for s, t, _ in _edges(graph) if s == 0} == {1}
    assert graph.states == 3  # then the timed transition, from the tangible marking


# -- inhibitor arcs and capacities ---------------------------------------------------------


def test_inhibitor_arc_bounds_a_counter_and_lanes_widen() -> None:
    net = _net({"count": 0}, [_exp("add")], [("add", "count", 1)], [("count", "add", 300)])
    graph = build_graph(net)
    assert graph.states == 301 and graph.edges == 300
    assert graph.markings[:, 0].tolist() == list(range(301))
    assert graph.markings.dtype == np.uint16
    _check_consistent(graph)


def test_inhibitor_arc_with_weights_and_normal_arcs() -> None:
    net = _net(
        {"p": 2, "q": 0, "block": 0},
        [_exp("move"), _exp("lock")],
        [("p", "move", 1), ("move", "q", 1), ("lock", "block", 1)],
        [("q", "move", 1), ("block", "lock", 1)],
    )
    graph = build_graph(net)
    # move is inhibited once q holds a token, lock once block does: (p, q, block) in
    # {2,1} x {0,1} x {0,1}, minus nothing: four markings.
    assert sorted(map(tuple, graph.markings.tolist())) == [
        (1, 1, 0),
        (1, 1, 1),
        (2, 0, 0),
        (2, 0, 1),
    ]
    _check_consistent(graph)


def test_capacity_limits_a_source_transition() -> None:
    net = _net({"p": 0}, [_exp("make")], [("make", "p", 1)], capacity={"p": 2})
    graph = build_graph(net)
    assert graph.markings[:, 0].tolist() == [0, 1, 2]
    assert graph.edges == 2


# -- limits ------------------------------------------------------------------------------


def test_state_limit_gives_gk503_with_the_limit_and_the_count() -> None:
    net = load(MCC_DIR / "RobotManipulation-PT-00001.pnml")
    with pytest.raises(GkError) as excinfo:
        build_graph(net, max_states=50)
    assert _code(excinfo) == "GK503"
    message = excinfo.value.diagnostics[0].message
    assert "50" in message and "found" in message


def test_limit_equal_to_the_state_count_is_enough() -> None:
    net = load(MCC_DIR / "RobotManipulation-PT-00001.pnml")
    assert build_graph(net, max_states=110).states == 110


def test_huge_initial_marking_is_a_diagnostic_not_a_crash() -> None:
    with pytest.raises(GkError) as excinfo:
        build_graph(_net({"p": 2**62}, [], []))
    assert _code(excinfo) == "GK503"


def test_negative_marking_or_weight_is_a_diagnostic() -> None:
    with pytest.raises(GkError) as excinfo:
        build_graph(_net({"p": -1}, [], []))
    assert _code(excinfo) == "GK502"
    with pytest.raises(GkError) as excinfo:
        build_graph(_net({"p": 1}, [_exp("t")], [("p", "t", -2)]))
    assert _code(excinfo) == "GK502"


def test_source_transition_is_unbounded_gk505() -> None:
    net = Net(
        "src",
        (Place("p", "tokens", 0, origin=Origin("the token pile")),),
        (Transition("t", "produce", Kind.EXPONENTIAL, 1.0, origin=Origin("action produce")),),
        (Arc("t", "p"),),
    )
    with pytest.raises(GkError) as excinfo:
        build_graph(net)
    d = excinfo.value.diagnostics[0]
    assert d.code == "GK505"
    assert "'tokens'" in d.message and "produce" in d.message
    assert any("action produce" in n for n in d.notes)


def test_gk505_shows_the_prefix_and_the_pumping_loop() -> None:
    net = _net(
        {"idle": 1, "running": 0, "done": 0, "pile": 0},
        [_exp("start"), _exp("work"), _exp("rest")],
        [("idle", "start", 1), ("start", "running", 1), ("running", "work", 1)]
        + [("work", "done", 1), ("done", "rest", 1), ("rest", "running", 1), ("rest", "pile", 1)],
    )
    with pytest.raises(GkError) as excinfo:
        build_graph(net)
    d = excinfo.value.diagnostics[0]
    assert d.code == "GK505"
    assert "'pile'" in d.message
    assert "fire [start], then [work, rest] can repeat" in d.message
    fired = [n for n in d.notes if "fire" in n]
    assert [n.split("'")[1] for n in fired] == ["start", "work", "rest"]


def test_unbounded_with_inhibitors_is_proved_when_the_tested_place_is_unchanged() -> None:
    """t pumps p while q, which inhibits t, stays empty: repeating t meets the same
    inhibitor test each time, so the covering is a proof (it used to run to the limit)."""
    net = _net({"p": 0, "q": 0}, [_exp("t")], [("t", "p", 1)], [("q", "t", 1)])
    with pytest.raises(GkError) as excinfo:
        build_graph(net, max_states=1000)
    assert _code(excinfo) == "GK505"


def test_unbounded_with_an_inhibitor_on_the_growing_place_stops_at_the_limit() -> None:
    """s is inhibited by p, the place that grows: covering proves nothing there."""
    net = _net({"p": 0, "q": 0}, [_exp("t"), _exp("s")], [("t", "p", 1), ("s", "q", 1)],
               [("q", "t", 1), ("p", "s", 1)])
    with pytest.raises(GkError) as excinfo:
        build_graph(net, max_states=1000)
    assert _code(excinfo) == "GK503"


# -- small corners --------------------------------------------------------------------------


def test_net_without_places_loops_on_its_one_marking() -> None:
    graph = build_graph(_net({}, [_exp("a"), _exp("b")], []))
    assert graph.states == 1 and graph.markings.shape == (1, 0)
    assert _edges(graph) == {(0, 0, 0), (0, 1, 0)}


def test_net_without_transitions_has_one_dead_marking() -> None:
    graph = build_graph(_net({"p": 3}, [], []))
    assert graph.states == 1 and graph.edges == 0
    assert graph.markings.tolist() == [[3]]


def test_progress_is_reported_with_the_final_counts() -> None:
    calls: list[tuple[int, int]] = []
    graph = build_graph(
        load(MCC_DIR / "FMS-PT-00002.pnml"), progress=lambda s, e: calls.append((s, e))
    )
    assert calls and calls[-1] == (graph.states, graph.edges)


def test_shortest_path_without_a_recorded_tree() -> None:
    graph = build_graph(load(MCC_DIR / "FMS-PT-00002.pnml"))
    bare = ReachabilityGraph(
        graph.net, graph.semantics, graph.markings, graph.src, graph.dst,
        graph.transition, graph.vanishing,
    )  # fmt: skip
    for s in (0, 1, graph.states // 2, graph.states - 1):
        assert shortest_path(bare, s) == shortest_path(graph, s)
    assert path_from_parents(graph.parent, graph.parent_transition, 0) == []  # type: ignore[arg-type]


@settings(max_examples=60, deadline=None)
@given(st.lists(st.integers(0, 9), min_size=1, max_size=9), st.data())
def test_packed_covering_matches_lanewise_comparison(
    widths: list[int], data: st.DataObject
) -> None:
    layout = lane_layout(np.array(widths))
    top = layout.lane_max
    draw = st.lists(st.tuples(*(st.integers(0, int(m)) for m in top)), min_size=1, max_size=20)
    a = np.array(data.draw(draw), dtype=np.int64).reshape(-1, len(widths))
    b = np.array(data.draw(draw), dtype=np.int64).reshape(-1, len(widths))
    n = min(len(a), len(b))
    a, b = a[:n], b[:n]
    assert np.array_equal(layout.unpack(layout.pack(a)).astype(np.int64), a)
    assert layout.covers(layout.pack(a), layout.pack(b)).tolist() == np.all(a >= b, axis=1).tolist()


# -- against a naive explorer ----------------------------------------------------------------


class _TooBig(Exception):
    pass


def _naive(net: Net, semantics: Semantics, limit: int) -> tuple[list[tuple[int, ...]], list]:
    """Dict-based BFS, successors in transition order; markings and (src, t, dst) edges."""
    pre, inhibit, incidence = net.pre, net.inhibit, net.incidence
    cap = np.array([p.capacity for p in net.places], dtype=np.int64)
    start = tuple(int(x) for x in net.initial_marking)
    index = {start: 0}
    markings = [start]
    edges: list[tuple[int, int, int]] = []
    queue = deque([0])
    while queue:
        s = queue.popleft()
        m = np.array(markings[s])
        on = [
            t
            for t in range(len(net.transitions))
            if np.all(m >= pre[t])
            and np.all((inhibit[t] == 0) | (m < inhibit[t]))
            and np.all((cap == 0) | (m + incidence[t] <= cap))
        ]
        instant = [t for t in on if net.transitions[t].immediate]
        if semantics is Semantics.GSPN and instant:
            top = max(net.transitions[t].priority for t in instant)
            on = [t for t in instant if net.transitions[t].priority == top]
        for t in on:
            after = tuple(int(x) for x in m + incidence[t])
            if after not in index:
                if len(markings) >= limit:
                    raise _TooBig
                index[after] = len(markings)
                markings.append(after)
                queue.append(index[after])
            edges.append((s, t, index[after]))
    return markings, edges


@st.composite
def _random_nets(draw: st.DrawFn) -> Net:
    places = draw(st.integers(1, 4))
    transitions = draw(st.integers(1, 4))
    names = [f"p{i}" for i in range(places)]
    arcs: list[Arc] = []
    for t in range(transitions):
        for p in names:
            w_in, w_out = draw(st.integers(0, 2)), draw(st.integers(0, 2))
            if w_in:
                arcs.append(Arc(p, f"t{t}", w_in))
            if w_out:
                arcs.append(Arc(f"t{t}", p, w_out))
            if draw(st.integers(0, 5)) == 0:
                arcs.append(Arc(p, f"t{t}", draw(st.integers(1, 3)), inhibitor=True))
    kinds = [draw(st.sampled_from([Kind.EXPONENTIAL, Kind.IMMEDIATE])) for _ in range(transitions)]
    return Net(
        "random",
        tuple(
            Place(p, p, draw(st.integers(0, 5)), capacity=draw(st.sampled_from([0, 0, 0, 2, 4])))
            for p in names
        ),
        tuple(
            Transition(f"t{t}", f"t{t}", kinds[t], 1.0, draw(st.integers(1, 2)))
            for t in range(transitions)
        ),
        tuple(arcs),
    )


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_random_nets(), st.sampled_from([Semantics.PT, Semantics.GSPN]))
def test_engine_matches_naive_bfs(net: Net, semantics: Semantics) -> None:
    limit = 200
    try:
        markings, edges = _naive(net, semantics, limit)
    except _TooBig:
        with pytest.raises(GkError) as excinfo:
            build_graph(net, semantics, max_states=limit)
        assert _code(excinfo) in {"GK503", "GK505"}
        return
    graph = build_graph(net, semantics, max_states=limit)  # GK505 here would be unsound
    assert [tuple(r) for r in graph.markings.astype(np.int64).tolist()] == markings
    assert (
        list(zip(graph.src.tolist(), graph.transition.tolist(), graph.dst.tolist(), strict=True))
        == edges
    )
    instant = np.array([t.immediate for t in net.transitions])
    on = (graph.markings.astype(np.int64)[:, None, :] >= net.pre[None]).all(axis=2)
    on &= ((net.inhibit == 0)[None] | (graph.markings[:, None, :] < net.inhibit[None])).all(axis=2)
    cap = np.array([p.capacity for p in net.places])
    after = graph.markings.astype(np.int64)[:, None, :] + net.incidence[None]
    on &= ((cap == 0)[None, None] | (after <= cap[None, None])).all(axis=2)
    assert graph.vanishing.tolist() == (on & instant).any(axis=1).tolist()
    _check_consistent(graph)


# -- batch grouping and its exact fallback ------------------------------------------------


def test_group_rows_groups_equal_rows_led_by_their_first() -> None:
    from gkdsl.analysis.statespace.index import group_rows, hash_rows

    words = np.array([[5, 1], [7, 2], [5, 1], [9, 9], [7, 2], [5, 1]], dtype=np.uint64)
    grouped = group_rows(words, hash_rows(words))
    assert grouped is not None
    leaders, group = grouped
    assert sorted(leaders.tolist()) == [0, 1, 3]
    assert [int(leaders[g]) for g in group] == [0, 1, 0, 3, 1, 0]


def test_group_rows_gives_up_on_rows_that_share_a_hash() -> None:
    from gkdsl.analysis.statespace.index import group_rows

    words = np.array([[1], [2], [1]], dtype=np.uint64)
    same = np.full(3, 12345, dtype=np.uint64)  # two different rows, one hash
    assert group_rows(words, same) is None


@pytest.mark.parametrize("model", ["FMS-PT-00002", "Dekker-PT-010", "ResAllocation-PT-R003C002"])
def test_the_exact_probing_path_builds_the_same_graph(
    model: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    from gkdsl.analysis.statespace import explorer

    net = load(MCC_DIR / f"{model}.pnml")
    grouped = build_graph(net)
    monkeypatch.setattr(explorer, "group_rows", lambda words, hashes: None)
    probed = build_graph(net)
    for field in ("markings", "src", "dst", "transition", "parent", "parent_transition"):
        assert np.array_equal(getattr(grouped, field), getattr(probed, field)), field
