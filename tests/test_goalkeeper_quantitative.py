"""Exact and simulated figures agree on the goalkeeper's nets (both base tasks)."""

from __future__ import annotations

import json

import pytest
from util import ROOT, run_gkdsl

from gkdsl.analysis.quantitative.estimate import estimate, within_horizon
from gkdsl.analysis.quantitative.exact import ExactModel
from gkdsl.analysis.quantitative.measures import parse_measure
from gkdsl.compile.pipeline import compile_spec

HORIZON = 300.0
MEASURES = ["P(ever BallInGoal)", "P(ever GKHasBall, not BallInGoal)", "P(BallInGoal within 20)"]


@pytest.mark.parametrize("root", ["LeaveGoal", "BallInterception"])
def test_exact_figures_lie_in_the_simulated_intervals(root: str) -> None:
    net = compile_spec(ROOT / "specs" / "goalkeeper.gk", root).net
    assert net is not None
    model = ExactModel(net)
    measures = [parse_measure(net, m) for m in MEASURES]
    # 99.9% intervals over 3,000 seeded runs: a miss is a bug, not bad luck
    from gkdsl.analysis.quantitative.tokengame import simulate

    for m in measures:
        counterpart = within_horizon(m, HORIZON) or m
        exact = model.value(counterpart).value
        horizon = m.time if m.time is not None else HORIZON
        sim = simulate(net, 3000, horizon, seed=11, condition=m.condition, confidence=0.999)
        assert sim.reach is not None
        assert sim.reach.low <= exact <= sim.reach.high, (m.text, exact, sim.reach)
    # and the figure over unbounded time is the horizon's, once the chain has settled
    ever = model.value(measures[0]).value
    assert model.value(within_horizon(measures[0], HORIZON)).value == pytest.approx(  # type: ignore[arg-type]
        ever, abs=1e-6)


def test_estimates_follow_the_measures() -> None:
    net = compile_spec(ROOT / "specs" / "goalkeeper.gk", "LeaveGoal").net
    assert net is not None
    measures = [parse_measure(net, m) for m in ("E(GKHasBall)", "time(ever BallInGoal)")]
    tokens, time_to = estimate(net, measures, 200, 1, 100.0)
    # a safe place's time-average lies in [0, 1]; its normal-approximation interval
    # may reach past 1 when the mean is near it
    assert tokens.low <= tokens.mean <= tokens.high and 0.0 <= tokens.mean <= 1.0
    assert time_to.mean != time_to.mean  # NaN: a finite run gives no mean time to reach


def test_simulate_command_json() -> None:
    result = run_gkdsl("simulate", "specs/goalkeeper.gk", "--root", "LeaveGoal", "--runs", "300",
                       "--seed", "2", "--horizon", "100", "--format", "json",
                       "--measure", "P(ever BallInGoal)")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    est = doc["measures"]["P(ever BallInGoal)"]
    assert est["low"] <= est["mean"] <= est["high"]
    assert {"expected_tokens", "throughput", "runs", "seed", "horizon"} <= doc.keys()
    again = run_gkdsl("simulate", "specs/goalkeeper.gk", "--root", "LeaveGoal", "--runs", "300",
                      "--seed", "2", "--horizon", "100", "--format", "json",
                      "--measure", "P(ever BallInGoal)")
    assert again.stdout == result.stdout  # seeded: the same figures every time


@pytest.mark.parametrize(("flag", "words"), [(("--runs", "1"), "at least 2 runs"),
                                             (("--horizon", "0"), "positive time")])
def test_simulate_refuses_what_gives_no_interval(flag: tuple[str, str], words: str) -> None:
    result = run_gkdsl("simulate", "specs/goalkeeper.gk", *flag)
    assert result.returncode == 2 and "error[GK004]" in result.stderr and words in result.stderr
