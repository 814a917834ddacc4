"""P- and T-semiflows: known answers, the defining equations, minimality, the row limit."""

from __future__ import annotations

import itertools
from math import gcd
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from util import make_net

from gkdsl.analysis.qualitative.invariants import (
    Semiflows,
    check_invariant,
    conserved,
    invariant_constant,
    p_semiflows,
    t_semiflows,
)
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.net.model import Arc, Kind, Net, Place, Transition
from gkdsl.net.pnml.read import read_pnml

MCC = Path(__file__).parent / "data" / "mcc"
if not (MCC / "expected.csv").exists():
    MCC = Path("/work/shared/reference/mcc")


def supports(result: Semiflows) -> set[tuple[str, ...]]:
    return {f.support for f in result.flows}


MUTEX = make_net(
    {"idle1": 1, "crit1": 0, "idle2": 1, "crit2": 0, "mutex": 1},
    {
        "enter1": ("idle1 mutex", "crit1"),
        "exit1": ("crit1", "idle1 mutex"),
        "enter2": ("idle2 mutex", "crit2"),
        "exit2": ("crit2", "idle2 mutex"),
    },
)


def test_mutex_semiflows() -> None:
    p = p_semiflows(MUTEX)
    assert p.complete and p.message == ""
    assert supports(p) == {("idle1", "crit1"), ("idle2", "crit2"), ("crit1", "crit2", "mutex")}
    assert {f.support: f.constant for f in p.flows}[("crit1", "crit2", "mutex")] == 1
    assert all(set(f.vector) <= {0, 1} for f in p.flows)
    t = t_semiflows(MUTEX)
    assert supports(t) == {("enter1", "exit1"), ("enter2", "exit2")} and t.complete
    assert all(f.constant is None for f in t.flows)


def test_weighted_arcs_give_weighted_semiflows() -> None:
    # 2A -> B and back: A + 2B is conserved.
    net = make_net({"A": 4, "B": 1}, {"pair": ("A A", "B"), "split": ("B", "A A")})
    (flow,) = p_semiflows(net).flows
    assert flow.vector == (1, 2) and flow.constant == 6
    assert flow.weights == {"A": 1, "B": 2}
    (cycle,) = t_semiflows(net).flows
    assert cycle.vector == (1, 1)


def test_minimal_semiflows_are_normalised() -> None:
    # 3A -> 2B and back: the only minimal P-semiflow is 2A + 3B, not 4A + 6B.
    net = make_net({"A": 3, "B": 0}, {"f": ("A A A", "B B"), "g": ("B B", "A A A")})
    (flow,) = p_semiflows(net).flows
    assert flow.vector == (2, 3) and flow.constant == 6


def test_open_net_has_no_semiflows() -> None:
    net = make_net({"p": 0}, {"produce": ("", "p")})
    assert p_semiflows(net).flows == () and t_semiflows(net).flows == ()


def test_isolated_place_and_self_loop() -> None:
    # A place no transition changes is a P-semiflow alone; a self-loop a T-semiflow alone.
    net = make_net({"p": 1, "q": 2}, {"look": ("q", "q"), "grow": ("p", "p p")})
    assert supports(p_semiflows(net)) == {("q",)}
    assert supports(t_semiflows(net)) == {("look",)}


def test_conserved_and_check_invariant() -> None:
    assert conserved(MUTEX, {"idle1": 1, "crit1": 1})
    assert invariant_constant(MUTEX, {"crit1": 1, "crit2": 1, "mutex": 1}) == 1
    broken = check_invariant(MUTEX, {"idle1": 1, "idle2": 1})
    assert not broken.conserved and broken.constant == 2
    assert broken.breaking == ("enter1", "exit1", "enter2", "exit2")
    assert conserved(MUTEX, {})  # the zero vector trivially
    with pytest.raises(ValueError, match="ghost"):
        conserved(MUTEX, {"ghost": 1})


def test_row_limit_gives_a_clear_partial_result() -> None:
    net = read_pnml(MCC / "TokenRing-PT-005.pnml")
    full = t_semiflows(net)
    assert full.complete and len(full.flows) > 1000
    partial = t_semiflows(net, max_rows=50)
    assert not partial.complete
    assert "more than 50 candidate vectors" in partial.message
    assert {f.vector for f in partial.flows} <= {f.vector for f in full.flows}


@pytest.mark.parametrize("path", sorted(MCC.glob("*.pnml")), ids=lambda p: p.stem)
def test_mcc_semiflows_satisfy_their_equations(path: Path) -> None:
    net = read_pnml(path)
    c = net.incidence  # (transitions, places)
    p = p_semiflows(net)
    assert p.complete and p.flows
    for flow in p.flows:
        assert not np.any(c @ np.array(flow.vector, dtype=np.int64))
        assert flow.constant == int(np.dot(flow.vector, net.initial_marking))
    for flow in t_semiflows(net).flows:
        assert not np.any(np.array(flow.vector, dtype=np.int64) @ c)


def test_p_semiflows_are_constant_on_the_reachable_markings() -> None:
    net = read_pnml(MCC / "Philosophers-PT-000005.pnml")
    graph = build_graph(net)
    flows = p_semiflows(net).flows
    assert len(flows) == 10  # a fork and a philosopher cycle per seat
    for flow in flows:
        totals = graph.markings.astype(np.int64) @ np.array(flow.vector, dtype=np.int64)
        assert set(totals.tolist()) == {flow.constant}


# -- random nets ---------------------------------------------------------------------


@st.composite
def small_nets(draw: st.DrawFn) -> Net:
    places = draw(st.integers(1, 4))
    transitions = draw(st.integers(1, 4))
    weights = st.lists(st.integers(0, 2), min_size=places, max_size=places)
    arcs: list[Arc] = []
    for t in range(transitions):
        for p, w in enumerate(draw(weights)):
            if w:
                arcs.append(Arc(f"p{p}", f"t{t}", w))
        for p, w in enumerate(draw(weights)):
            if w:
                arcs.append(Arc(f"t{t}", f"p{p}", w))
    return Net(
        "random",
        tuple(Place(f"p{p}", f"p{p}", draw(st.integers(0, 2))) for p in range(places)),
        tuple(Transition(f"t{t}", f"t{t}", Kind.EXPONENTIAL, 1.0) for t in range(transitions)),
        tuple(arcs),
    )


def _indices(flow_support: tuple[str, ...], ids: list[str]) -> frozenset[int]:
    return frozenset(ids.index(i) for i in flow_support)


def _check_minimal_family(result: Semiflows, matrix: np.ndarray, ids: list[str]) -> None:
    """``matrix @ v == 0`` for each v, v >= 0, gcd 1, and no support inside another."""
    assert result.complete
    found = [frozenset(np.flatnonzero(f.vector)) for f in result.flows]
    for flow in result.flows:
        v = np.array(flow.vector, dtype=np.int64)
        assert np.all(v >= 0) and v.any()
        assert not np.any(matrix @ v)
        assert gcd(*flow.vector) == 1
        assert _indices(flow.support, ids) == frozenset(np.flatnonzero(v))
    for a, b in itertools.permutations(found, 2):
        assert not a <= b, "a support contains another: not minimal"
    # Completeness on small vectors: every semiflow with entries up to 3 contains a
    # returned support (so, with the line above, the returned ones are the minimal ones).
    for candidate in itertools.product(range(4), repeat=matrix.shape[1]):
        v = np.array(candidate, dtype=np.int64)
        if v.any() and not np.any(matrix @ v):
            support = frozenset(np.flatnonzero(v))
            assert any(s <= support for s in found), f"semiflow {candidate} not covered"


@settings(max_examples=150, deadline=None)
@given(small_nets())
def test_random_p_semiflows(net: Net) -> None:
    # y^T C = 0 in the book's orientation is incidence @ y = 0 here.
    _check_minimal_family(p_semiflows(net), net.incidence, [p.id for p in net.places])


@settings(max_examples=150, deadline=None)
@given(small_nets())
def test_random_t_semiflows(net: Net) -> None:
    # C x = 0 in the book's orientation is incidence.T @ x = 0 here.
    _check_minimal_family(t_semiflows(net), net.incidence.T, [t.id for t in net.transitions])


@settings(max_examples=100, deadline=None)
@given(small_nets())
def test_conserved_agrees_with_the_semiflows(net: Net) -> None:
    for flow in p_semiflows(net).flows:
        weights = flow.weights
        assert conserved(net, weights)
        assert invariant_constant(net, weights) == flow.constant


def test_exponential_net_stops_at_the_default_limit() -> None:
    # A ring of 6 places, each left by 10 parallel transitions: 10^6 minimal
    # T-semiflows. The default limit must stop this in seconds, not run for hours.
    places = {f"p{i}": int(i == 0) for i in range(6)}
    transitions = {f"t{i}_{j}": (f"p{i}", f"p{(i + 1) % 6}") for i in range(6) for j in range(10)}
    result = t_semiflows(make_net(places, transitions))
    assert not result.complete and "T-semiflows" in result.message
    assert p_semiflows(make_net(places, transitions)).complete  # one P-semiflow: the ring
