"""The Monte Carlo token game against the exact CTMC figures.

Seeded, so every run of the suite draws the same numbers: each exact figure must
lie inside the simulated 99% interval.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_ctmc import AJMONE, exp, gspn, imm, make_net

from gkdsl.analysis.graph import PlaceTest
from gkdsl.analysis.quantitative.ctmc.chain import tangible_chain
from gkdsl.analysis.quantitative.ctmc.longrun import expected_tokens, probability, throughput
from gkdsl.analysis.quantitative.ctmc.reach import reach_within
from gkdsl.analysis.quantitative.ctmc.steady import steady_state
from gkdsl.analysis.quantitative.tokengame import Estimate, Simulation, simulate
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import GkError


def robot() -> Net:
    """Two robots search (infinite server), find the ball, then shoot or pass
    (weights 3:1); no one searches anew while a kick is under way (inhibitor)."""
    return make_net(
        "robot",
        {"idle": 2},
        [
            exp("search", 0.5, ["idle"], ["searching"], server="infinite", inhibit=["kick"]),
            exp("found", 1.0, ["searching"], ["fork"]),
            imm("shoot", 3.0, ["fork"], ["kick"]),
            imm("pass", 1.0, ["fork"], ["idle"]),
            exp("kicked", 2.0, ["kick"], ["idle"]),
        ],
    )


def assert_inside(exact: np.ndarray, estimates: tuple[Estimate, ...]) -> None:
    for i, (value, estimate) in enumerate(zip(exact, estimates, strict=True)):
        assert value in estimate, (i, value, estimate)


def check_steady(net: Net, sim: Simulation, condition: tuple[PlaceTest, ...]) -> None:
    steady = steady_state(tangible_chain(gspn(net)))
    assert_inside(expected_tokens(steady), sim.tokens)
    assert_inside(throughput(steady), sim.throughput)
    assert sim.probability is not None
    assert probability(steady, condition) in sim.probability


def test_ajmone_long_run_figures() -> None:
    net = make_net("ajmone", AJMONE["initial"], AJMONE["transitions"])
    cond = (PlaceTest("p5"),)
    sim = simulate(net, runs=200, horizon=1000.0, warmup=50.0, seed=1, condition=cond,
                   confidence=0.99)  # fmt: skip
    check_steady(net, sim, cond)
    tokens = expected_tokens(steady_state(tangible_chain(gspn(net))))
    assert tokens[0] == pytest.approx(AJMONE["answers"]["expected_tokens"]["p1"], abs=1e-5)


def test_ajmone_reach_within_horizon() -> None:
    """P(a failed check, p8, within 20 time units), vanishing-free; and p7, marked
    only in vanishing markings, which must count as reached too."""
    net = make_net("ajmone", AJMONE["initial"], AJMONE["transitions"])
    graph = gspn(net)
    for place, horizon in (("p8", 20.0), ("p7", 3.0)):
        cond = (PlaceTest(place),)
        sim = simulate(net, runs=4000, horizon=horizon, seed=2, condition=cond, confidence=0.99)
        exact = float(reach_within(graph, cond, [horizon])[0])
        assert sim.reach is not None and exact in sim.reach, (place, exact, sim.reach)
        assert exact > 0.01


def test_small_net_with_inhibitor_and_infinite_server() -> None:
    net = robot()
    cond = (PlaceTest("kick"), PlaceTest("searching", False))
    sim = simulate(net, runs=100, horizon=400.0, warmup=20.0, seed=3, condition=cond,
                   confidence=0.99)  # fmt: skip
    check_steady(net, sim, cond)
    reach = (PlaceTest("fork"),)  # vanishing only
    short = simulate(net, runs=3000, horizon=1.0, seed=4, condition=reach, confidence=0.99)
    exact = float(reach_within(gspn(net), reach, [1.0])[0])
    assert short.reach is not None and exact in short.reach


def test_seed_makes_runs_repeatable() -> None:
    a = simulate(robot(), runs=20, horizon=50.0, seed=7)
    b = simulate(robot(), runs=20, horizon=50.0, seed=7)
    c = simulate(robot(), runs=20, horizon=50.0, seed=8)
    assert a == b
    assert a != c


def test_dead_marking_keeps_its_tokens_to_the_horizon() -> None:
    net = make_net("ends", {"start": 1}, [exp("toA", 1.0, ["start"], ["A"]),
                                         exp("toB", 3.0, ["start"], ["B"])])  # fmt: skip
    sim = simulate(net, runs=2000, horizon=10.0, seed=5, condition=(PlaceTest("A"),),
                   confidence=0.99)  # fmt: skip
    assert sim.reach is not None and 0.25 in sim.reach
    # the time-average of A over [0, 10]: 0.25 * (1 - (1 - e^-40) / 40)
    assert 0.25 * (1 - 1 / 40) in sim.tokens[0]


def test_timeless_trap_is_reported() -> None:
    net = make_net("trap", {"idle": 1}, [exp("start", 1.0, ["idle"], ["a"]),
                                        imm("flip", 1.0, ["a"], ["b"], origin="ball seen"),
                                        imm("flop", 1.0, ["b"], ["a"])])  # fmt: skip
    with pytest.raises(GkError) as caught:
        simulate(net, runs=3, horizon=100.0, max_immediate=1000)
    assert caught.value.diagnostics[0].code == "GK504"
    assert "'flip' (ball seen)" in caught.value.diagnostics[0].message


@pytest.mark.parametrize(
    "kwargs",
    [{"runs": 0}, {"horizon": -1.0}, {"horizon": float("inf")}, {"warmup": 200.0},
     {"confidence": 1.0}],
)  # fmt: skip
def test_bad_arguments_are_diagnostics(kwargs: dict[str, float]) -> None:
    with pytest.raises(GkError) as caught:
        simulate(robot(), **kwargs)  # type: ignore[arg-type]
    assert caught.value.diagnostics[0].code == "GK004"


def test_unknown_place_in_condition() -> None:
    with pytest.raises(GkError) as caught:
        simulate(robot(), condition=(PlaceTest("nowhere"),))
    assert caught.value.diagnostics[0].code == "GK101"
