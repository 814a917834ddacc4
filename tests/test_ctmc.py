"""The tangible CTMC of a GSPN: vanishing elimination, steady state, transient, reaching.

The Ajmone Marsan et al. net (Fig. 6.9) is checked against its published figures
(tests/data/ajmone_fig6_9.json), small nets against answers worked out by hand,
and the elimination against a dense solution of the whole embedded chain.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import scipy.linalg

from gkdsl.analysis.graph import PlaceTest, ReachabilityGraph, Semantics
from gkdsl.analysis.quantitative.ctmc import vanishing
from gkdsl.analysis.quantitative.ctmc.chain import TangibleChain, tangible_chain
from gkdsl.analysis.quantitative.ctmc.longrun import (
    expected_tokens,
    mean_recurrence_time,
    probability,
    throughput,
    visit_rates,
)
from gkdsl.analysis.quantitative.ctmc.reach import reach, reach_within
from gkdsl.analysis.quantitative.ctmc.steady import SteadyState, steady_state
from gkdsl.analysis.quantitative.ctmc.transient import probability_at, transient
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.net.model import Arc, Kind, Net, Origin, Place, Server, Transition
from gkdsl.source.diagnostics import GkError

AJMONE = json.loads((Path(__file__).parent / "data" / "ajmone_fig6_9.json").read_text())


def make_net(
    name: str, initial: Mapping[str, int], transitions: Sequence[Mapping[str, Any]]
) -> Net:
    """A net from transition records: id, kind, rate, in, out (place lists; a place
    listed twice means arc weight 2) and optionally server, priority, inhibit, origin."""
    names = sorted(
        {p for t in transitions for key in ("in", "out", "inhibit") for p in t.get(key, ())}
        | set(initial)
    )
    places = tuple(Place(p, p, initial.get(p, 0)) for p in names)
    nodes = []
    arcs: list[Arc] = []
    for t in transitions:
        origin = Origin(t["origin"]) if "origin" in t else None
        server = Server(t.get("server", "single"))
        kind = Kind(t["kind"])
        nodes.append(
            Transition(
                t["id"], t["id"], kind, t["rate"], t.get("priority", 1), server, origin=origin
            )
        )
        arcs += [Arc(p, t["id"], t["in"].count(p)) for p in dict.fromkeys(t["in"])]
        arcs += [Arc(t["id"], p, t["out"].count(p)) for p in dict.fromkeys(t["out"])]
        arcs += [Arc(p, t["id"], 1, inhibitor=True) for p in t.get("inhibit", ())]
    return Net(name, places, tuple(nodes), tuple(arcs))


def exp(tid: str, rate: float, ins: list[str], outs: list[str], **extra: Any) -> dict[str, Any]:
    return {"id": tid, "kind": "exponential", "rate": rate, "in": ins, "out": outs, **extra}


def imm(tid: str, weight: float, ins: list[str], outs: list[str], **extra: Any) -> dict[str, Any]:
    return {"id": tid, "kind": "immediate", "rate": weight, "in": ins, "out": outs, **extra}


def gspn(net: Net) -> ReachabilityGraph:
    return build_graph(net, Semantics.GSPN)


def state_of(graph: ReachabilityGraph, marking: Sequence[int]) -> int:
    rows = np.flatnonzero(np.all(graph.markings == np.array(marking), axis=1))
    assert rows.size == 1, marking
    return int(rows[0])


@pytest.fixture(scope="module")
def ajmone() -> SteadyState:
    net = make_net("ajmone", AJMONE["initial"], AJMONE["transitions"])
    assert [p.id for p in net.places] == AJMONE["places"]
    return steady_state(tangible_chain(gspn(net)))


# -- the published example ------------------------------------------------------


def test_ajmone_state_space(ajmone: SteadyState) -> None:
    answers = AJMONE["answers"]
    chain = ajmone.chain
    assert chain.graph.states == answers["markings"]
    assert chain.size == answers["tangible"]
    assert chain.vanishing.size == answers["vanishing"]
    assert ajmone.ergodic
    assert ajmone.residual < 1e-12


def test_ajmone_expected_tokens(ajmone: SteadyState) -> None:
    tokens = expected_tokens(ajmone)
    net = ajmone.chain.graph.net
    for place, value in AJMONE["answers"]["expected_tokens"].items():
        assert round(tokens[net.place_index[place]], 5) == value, place
    # P-invariant: each of the two jobs is in p1, p2, (p3 or p5), p7, p8 or p9
    branch = [net.place_index[p] for p in ("p1", "p2", "p3", "p5", "p7", "p8", "p9")]
    assert tokens[branch].sum() == pytest.approx(2.0)


def test_ajmone_throughputs(ajmone: SteadyState) -> None:
    thr = throughput(ajmone)
    net = ajmone.chain.graph.net
    for transition, value in AJMONE["answers"]["throughput"].items():
        assert round(thr[net.transition_index[transition]], 5) == value, transition
    # immediate transitions, through vanishing markings: what comes in goes out
    at = net.transition_index
    assert thr[at["tstart"]] == pytest.approx(thr[at["Tndata"]] + thr[at["Tcheck"]])
    assert thr[at["tsyn"]] == pytest.approx(thr[at["Tpar1"]])
    assert thr[at["tOK"]] == pytest.approx(0.99 * thr[at["tsyn"]])
    assert thr[at["tKO"]] == pytest.approx(thr[at["Tcheck"]])


def test_ajmone_embedded_and_tangible_distributions(ajmone: SteadyState) -> None:
    graph = ajmone.chain.graph
    visits = visit_rates(ajmone)
    psi = visits / visits.sum()
    for row in AJMONE["answers"]["embedded_stationary"]:
        s = state_of(graph, row["marking"])
        assert round(psi[s], 5) == row["psi"]
        assert round(ajmone.distribution[ajmone.chain.index[s]], 5) == row["eta"]


def test_ajmone_cycle_time_and_misprinted_probability(ajmone: SteadyState) -> None:
    answers = AJMONE["answers"]
    m0 = state_of(ajmone.chain.graph, [2, 0, 0, 0, 0, 0, 0, 0, 0])
    assert round(mean_recurrence_time(ajmone, m0), 5) == answers["mean_cycle_time_M0"]
    neither = probability(ajmone, (PlaceTest("p5", False), PlaceTest("p6", False)))
    assert round(1 - neither, 5) == answers["p5_or_p6_marked"]


def test_ajmone_infinite_server_doubles_the_rate(ajmone: SteadyState) -> None:
    chain = ajmone.chain
    m0 = chain.index[state_of(chain.graph, [2, 0, 0, 0, 0, 0, 0, 0, 0])]
    assert -chain.generator[m0, m0] == pytest.approx(2 * 0.2)


def test_pt_graph_gives_the_same_chain(ajmone: SteadyState) -> None:
    """A PT graph has more edges (and markings) than GSPN semantics allow; the
    chain keeps only the GSPN firings and the markings they reach."""
    pt = steady_state(tangible_chain(build_graph(ajmone.chain.graph.net, Semantics.PT)))
    assert pt.chain.size == ajmone.chain.size
    np.testing.assert_allclose(expected_tokens(pt), expected_tokens(ajmone), atol=1e-12)
    np.testing.assert_allclose(throughput(pt), throughput(ajmone), atol=1e-12)


def assert_matches_dense(chain: TangibleChain) -> None:
    """Q = R_TT + R_TV (I - P_VV)^-1 P_VT, here solved densely from the edges."""
    graph = chain.graph
    weights = np.zeros((graph.states, graph.states))
    np.add.at(weights, (graph.src, graph.dst), chain.edge_value)
    t, v = chain.tangible, chain.vanishing
    absorb = np.linalg.solve(np.eye(v.size) - weights[np.ix_(v, v)], weights[np.ix_(v, t)])
    np.testing.assert_allclose(chain.exits.toarray(), absorb, atol=1e-13)
    rates = weights[np.ix_(t, t)] + weights[np.ix_(t, v)] @ absorb
    np.fill_diagonal(rates, 0.0)
    dense = rates - np.diag(rates.sum(axis=1))
    np.testing.assert_allclose(chain.generator.toarray(), dense, atol=1e-12)


def test_elimination_matches_dense_embedded_chain(ajmone: SteadyState) -> None:
    assert_matches_dense(ajmone.chain)


# -- vanishing loops and timeless traps ------------------------------------------


def test_vanishing_loop_is_solved_not_enumerated() -> None:
    """a <-> b immediate loop with exits: from a, P(x) solves
    P_a(x) = 1/2 P_b(x) + 1/2, P_b(x) = 1/4 P_a(x)  =>  P_a(x) = 4/7."""
    net = make_net(
        "loop",
        {"idle": 1},
        [
            exp("go", 1.0, ["idle"], ["a"]),
            imm("ab", 1.0, ["a"], ["b"]),
            imm("ax", 1.0, ["a"], ["x"]),
            imm("ba", 1.0, ["b"], ["a"]),
            imm("by", 3.0, ["b"], ["y"]),
            exp("xback", 2.0, ["x"], ["idle"]),
            exp("yback", 2.0, ["y"], ["idle"]),
        ],
    )
    steady = steady_state(tangible_chain(gspn(net)))
    at = net.transition_index
    thr = throughput(steady)
    assert thr[at["xback"]] / thr[at["go"]] == pytest.approx(4 / 7)
    assert thr[at["ab"]] == pytest.approx(thr[at["ba"]] + thr[at["by"]])
    # visits to a: each arrival plus each return from b; P(return) per visit = 1/2 * 1/4
    assert thr[at["ax"]] + thr[at["ab"]] == pytest.approx(thr[at["go"]] / (1 - 1 / 8))


def looped_ring(customers: int, loop: int) -> Net:
    """A 3-queue ring whose first server hands each customer to a loop of
    ``loop`` immediate places; every loop place may leave to queue 1 or 2."""
    transitions = [
        exp("T0", 1.0, ["q0"], ["r0"]),
        exp("T1", 2.0, ["q1"], ["q2"]),
        exp("T2", 3.0, ["q2"], ["q0"], server="infinite"),
    ]
    for j in range(loop):
        transitions.append(imm(f"next{j}", 4.0 + j, [f"r{j}"], [f"r{(j + 1) % loop}"]))
        transitions.append(imm(f"out{j}", 1.0, [f"r{j}"], [f"q{1 + j % 2}"]))
    return make_net("looped", {"q0": customers}, transitions)


@pytest.mark.parametrize("loop", [3, vanishing.SMALL_LOOP + 4])
def test_loops_of_vanishing_markings_match_dense(loop: int) -> None:
    """Many small loops (one per marking of the queues, solved as one batch), or
    large ones (one sparse LU each)."""
    chain = tangible_chain(gspn(looped_ring(4, loop)))
    assert chain.vanishing.size > 3 * loop
    assert_matches_dense(chain)


def test_small_and_large_loops_on_one_level() -> None:
    size = vanishing.SMALL_LOOP + 2
    transitions = [
        exp("T0", 1.0, ["q0"], ["fork"]),
        exp("T1", 2.0, ["q1"], ["q0"]),
        imm("toA", 1.0, ["fork"], ["a0"]),
        imm("toB", 2.0, ["fork"], ["b0"]),
    ]
    for name, n in (("a", 3), ("b", size)):
        for j in range(n):
            transitions.append(imm(f"{name}n{j}", 3.0, [f"{name}{j}"], [f"{name}{(j + 1) % n}"]))
            transitions.append(imm(f"{name}x{j}", 1.0 + j, [f"{name}{j}"], ["q1"]))
    chain = tangible_chain(gspn(make_net("mixed", {"q0": 3}, transitions)))
    assert_matches_dense(chain)


def test_small_loops_in_chunks(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(vanishing, "LOOP_CHUNK", 10)
    assert_matches_dense(tangible_chain(gspn(looped_ring(4, 3))))


def test_timeless_trap_names_its_transitions() -> None:
    net = make_net(
        "trap",
        {"idle": 1},
        [
            exp("start", 1.0, ["idle"], ["a"]),
            imm("flip", 1.0, ["a"], ["b"], origin="ball seen"),
            imm("flop", 1.0, ["b"], ["a"], origin="ball lost"),
        ],
    )
    with pytest.raises(GkError) as caught:
        tangible_chain(gspn(net))
    diagnostic = caught.value.diagnostics[0]
    assert diagnostic.code == "GK504"
    assert "'flip' (ball seen)" in diagnostic.message
    assert "'flop' (ball lost)" in diagnostic.message


def test_immediate_self_loop_with_no_exit_is_a_trap() -> None:
    net = make_net("spin", {"p": 1}, [imm("spin", 1.0, ["p"], ["p"])])
    with pytest.raises(GkError, match="spin") as caught:
        tangible_chain(gspn(net))
    assert caught.value.diagnostics[0].code == "GK504"


def test_trap_that_can_be_avoided_is_still_refused() -> None:
    """Time stops in the trap on the runs that enter it, so no long-run measure exists."""
    net = make_net(
        "maybe",
        {"idle": 1},
        [
            exp("start", 1.0, ["idle"], ["fork"]),
            imm("safe", 1.0, ["fork"], ["idle"]),
            imm("doom", 1.0, ["fork"], ["a"]),
            imm("loop", 1.0, ["a"], ["a"]),
        ],
    )
    with pytest.raises(GkError) as caught:
        tangible_chain(gspn(net))
    assert caught.value.diagnostics[0].code == "GK504"
    assert "'loop'" in caught.value.diagnostics[0].message


def test_immediate_self_loop_with_an_exit_is_not_a_trap() -> None:
    net = make_net(
        "retry",
        {"idle": 1},
        [
            exp("try", 1.0, ["idle"], ["busy"]),
            imm("again", 9.0, ["busy"], ["busy"]),
            imm("done", 1.0, ["busy"], ["idle"]),
        ],
    )
    steady = steady_state(tangible_chain(gspn(net)))
    thr = throughput(steady)
    at = net.transition_index
    assert thr[at["done"]] == pytest.approx(1.0)
    assert thr[at["again"]] == pytest.approx(9.0)  # ten visits per arrival, nine repeats


def test_priority_decides_before_weight() -> None:
    net = make_net(
        "prio",
        {"idle": 1},
        [
            exp("go", 1.0, ["idle"], ["fork"]),
            imm("high", 1.0, ["fork"], ["a"], priority=2),
            imm("low", 100.0, ["fork"], ["b"]),
            exp("aback", 1.0, ["a"], ["idle"]),
            exp("bback", 1.0, ["b"], ["idle"]),
        ],
    )
    for semantics in (Semantics.GSPN, Semantics.PT):
        steady = steady_state(tangible_chain(build_graph(net, semantics)))
        thr = throughput(steady)
        assert thr[net.transition_index["low"]] == 0.0
        assert thr[net.transition_index["high"]] == pytest.approx(0.5)


# -- non-ergodic chains ------------------------------------------------------------


def two_ends() -> Net:
    return make_net(
        "ends",
        {"start": 1},
        [exp("toA", 1.0, ["start"], ["A"]), exp("toB", 3.0, ["start"], ["B"])],
    )


def test_two_absorbing_states() -> None:
    chain = tangible_chain(gspn(two_ends()))
    steady = steady_state(chain)
    assert not steady.ergodic
    a = chain.index[state_of(chain.graph, [1, 0, 0])]  # places A, B, start
    b = chain.index[state_of(chain.graph, [0, 1, 0])]
    assert steady.absorption[steady.component[a]] == pytest.approx(0.25)
    assert steady.absorption[steady.component[b]] == pytest.approx(0.75)
    assert steady.distribution[a] == pytest.approx(0.25)
    assert steady.component[chain.index[0]] == -1  # transient
    assert throughput(steady).sum() == 0.0


def test_vanishing_start_into_two_recurrent_classes() -> None:
    """The initial marking is vanishing: a 1:3 choice into two cycles."""
    net = make_net(
        "fork",
        {"s": 1},
        [
            imm("left", 1.0, ["s"], ["l1"]),
            imm("right", 3.0, ["s"], ["r1"]),
            exp("l12", 1.0, ["l1"], ["l2"]),
            exp("l21", 2.0, ["l2"], ["l1"]),
            exp("r12", 5.0, ["r1"], ["r2"]),
            exp("r21", 5.0, ["r2"], ["r1"]),
        ],
    )
    chain = tangible_chain(gspn(net))
    assert chain.initial.sum() == pytest.approx(1.0)
    steady = steady_state(chain)
    assert sorted(steady.absorption) == pytest.approx([0.25, 0.75])
    assert probability(steady, (PlaceTest("l1"),)) == pytest.approx(0.25 * 2 / 3)
    assert probability(steady, (PlaceTest("r2"),)) == pytest.approx(0.75 / 2)
    assert steady.residual < 1e-14


# -- transient -------------------------------------------------------------------


def test_transient_starts_at_the_initial_distribution_and_converges(
    ajmone: SteadyState,
) -> None:
    chain = ajmone.chain
    at = transient(chain, [0.0, 2.0, 400.0])
    np.testing.assert_array_equal(at[0], chain.initial)
    np.testing.assert_allclose(at[2], ajmone.distribution, atol=1e-9)
    dense = chain.initial @ scipy.linalg.expm(chain.generator.toarray() * 2.0)
    np.testing.assert_allclose(at[1], dense, atol=1e-12)


def test_transient_times_in_any_order(ajmone: SteadyState) -> None:
    chain = ajmone.chain
    forward = transient(chain, [1.0, 3.0])
    backward = transient(chain, [3.0, 1.0])
    np.testing.assert_allclose(forward, backward[::-1], atol=1e-13)


def test_transient_digits_do_not_depend_on_numpy_global_generator() -> None:
    """scipy's expm_multiply estimates norms with random vectors from numpy's global
    generator: a sweep's point computed in another worker gave other last digits.
    The answer is the same whatever that generator's state, which is left alone."""
    chain = tangible_chain(gspn(looped_ring(60, 3)))  # 1,891 tangible markings
    np.random.seed(1)
    first = transient(chain, [40.0])
    np.random.seed(2)
    np.random.random(17)
    state = np.random.get_state()
    second = transient(chain, [40.0])
    np.testing.assert_array_equal(first, second)
    after = np.random.get_state()
    assert after[1].tolist() == state[1].tolist() and after[2] == state[2]


def test_probability_at_closed_form() -> None:
    chain = tangible_chain(gspn(two_ends()))
    times = [0.0, 0.1, 1.0]
    got = probability_at(chain, (PlaceTest("A"),), times)
    np.testing.assert_allclose(got, [0.25 * (1 - math.exp(-4 * t)) for t in times], atol=1e-12)


def test_negative_time_is_refused(ajmone: SteadyState) -> None:
    with pytest.raises(GkError) as caught:
        transient(ajmone.chain, [-1.0])
    assert caught.value.diagnostics[0].code == "GK004"


# -- reaching a condition ----------------------------------------------------------


def test_reach_uncertain() -> None:
    r = reach(gspn(two_ends()), (PlaceTest("A"),))
    assert r.probability == pytest.approx(0.25)
    assert not r.certain
    assert r.mean_time == math.inf
    assert r.conditional_mean_time == pytest.approx(0.25)  # leaving start takes Exp(4)


def test_reach_never() -> None:
    net = make_net("never", {"a": 1}, [exp("t", 1.0, ["a"], ["b"])])
    r = reach(gspn(net), (PlaceTest("a"), PlaceTest("b")))
    assert r.probability == 0.0 and not r.certain and math.isnan(r.conditional_mean_time)


def test_reach_a_condition_true_only_in_vanishing_markings(ajmone: SteadyState) -> None:
    """p7 is marked only in vanishing markings: steady-state probability 0, but it
    is reached, after Tndata (Exp(0.4)) then both Tpar (E max(Exp 2, Exp 1) = 7/6)."""
    graph = ajmone.chain.graph
    assert probability(ajmone, (PlaceTest("p7"),)) == 0.0
    r = reach(graph, (PlaceTest("p7"),))
    assert r.certain and r.probability == pytest.approx(1.0)
    assert r.mean_time == pytest.approx(2.5 + 7 / 6)


def test_reach_within_closed_form() -> None:
    graph = gspn(two_ends())
    times = [0.0, 0.5, 5.0]
    got = reach_within(graph, (PlaceTest("B"),), times)
    np.testing.assert_allclose(got, [0.75 * (1 - math.exp(-4 * t)) for t in times], atol=1e-12)


def test_reach_holds_at_start() -> None:
    r = reach(gspn(two_ends()), (PlaceTest("start"),))
    assert (r.probability, r.certain, r.mean_time) == (1.0, True, 0.0)


def test_reach_through_a_vanishing_start() -> None:
    """The condition holds only in the vanishing initial choice's left branch."""
    net = make_net(
        "start",
        {"s": 1},
        [
            imm("left", 1.0, ["s"], ["l"]),
            imm("right", 1.0, ["s"], ["r"]),
            imm("lgo", 1.0, ["l"], ["done"]),
        ],
    )
    r = reach(gspn(net), (PlaceTest("l"),))
    assert r.probability == pytest.approx(0.5) and not r.certain
    assert r.conditional_mean_time == 0.0


# -- solvers and bad input -----------------------------------------------------------


def ring(customers: int, stations: int = 4) -> Net:
    transitions = [
        exp(f"T{i}", 1.0 + i, [f"q{i}"], [f"q{(i + 1) % stations}"]) for i in range(stations)
    ]
    transitions[-1]["server"] = "infinite"
    return make_net("ring", {"q0": customers}, transitions)


def test_iterative_solver_agrees_with_direct() -> None:
    chain = tangible_chain(gspn(ring(20)))  # C(23, 3) = 1771 markings
    assert chain.size == 1771
    direct = steady_state(chain, method="direct")
    iterative = steady_state(chain, method="iterative")
    assert "GMRES" in iterative.method and "LU" in direct.method
    np.testing.assert_allclose(iterative.distribution, direct.distribution, atol=1e-13)
    assert iterative.residual < 1e-12


def test_iterative_reach_agrees_with_direct() -> None:
    graph = gspn(ring(12))
    cond = (PlaceTest("q0", False), PlaceTest("q1", False))
    direct = reach(graph, cond, method="direct")
    iterative = reach(graph, cond, method="iterative")
    assert direct.certain and iterative.certain
    assert iterative.mean_time == pytest.approx(direct.mean_time, rel=1e-10)


def test_bad_rate_is_a_diagnostic() -> None:
    net = make_net("zero", {"a": 1}, [exp("t", 0.0, ["a"], ["b"])])
    with pytest.raises(GkError) as caught:
        tangible_chain(gspn(net))
    assert caught.value.diagnostics[0].code == "GK301"


def test_unknown_place_in_condition_is_a_diagnostic(ajmone: SteadyState) -> None:
    with pytest.raises(GkError) as caught:
        probability(ajmone, (PlaceTest("nowhere"),))
    assert caught.value.diagnostics[0].code == "GK101"


def test_dead_initial_marking() -> None:
    net = make_net("dead", {"a": 1}, [exp("t", 1.0, ["b"], ["a"])])
    steady = steady_state(tangible_chain(gspn(net)))
    assert steady.distribution.tolist() == [1.0]
    assert expected_tokens(steady).tolist() == [1.0, 0.0]
