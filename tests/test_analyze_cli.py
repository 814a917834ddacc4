"""`gkdsl analyze` and `gkdsl sweep` as users run them."""

from __future__ import annotations

import csv
import io
import json

import pytest
from util import run_gkdsl

LEAVE_GOAL = ("specs/goalkeeper.gk", "--root", "LeaveGoal")


@pytest.fixture(scope="module")
def leave_goal() -> dict[str, object]:
    result = run_gkdsl("analyze", *LEAVE_GOAL, "--format", "json", "--time", "5",
                       "--measure", "P(ever BallInGoal)", "--measure", "E(GKHasBall)",
                       "--measure", "X(LeaveGoal.start.CatchBall)",
                       "--measure", "P(BallInGoal at 30)", "--measure", "P(GKHasBall)")
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)  # type: ignore[no-any-return]


def test_analyze_json_has_every_measure(leave_goal: dict[str, object]) -> None:
    r = leave_goal
    assert {"tangible", "vanishing", "steady_state", "expected_tokens", "throughput",
            "conditions"} <= r.keys()
    assert r["tangible"] + r["vanishing"] == r["states"]  # type: ignore[operator]
    steady = r["steady_state"]
    assert isinstance(steady, dict)
    assert abs(sum(steady.values()) - 1.0) < 1e-9
    # markings are named by what holds in them
    assert all("GameOver" in marking for marking in steady)  # the game always ends
    conditions = r["conditions"]
    assert isinstance(conditions, dict)
    assert 0.0 < conditions["P(ever BallInGoal)"] < 1.0
    # long-run tokens of a predicate place = long-run probability of the predicate
    assert conditions["E(GKHasBall)"] == pytest.approx(conditions["P(GKHasBall)"], abs=1e-12)
    assert r["expected_tokens"]["GKHasBall"] == pytest.approx(  # type: ignore[index]
        conditions["E(GKHasBall)"], abs=1e-12)
    # reaching by time 30 cannot beat reaching ever
    assert conditions["P(BallInGoal at 30)"] <= conditions["P(ever BallInGoal)"] + 1e-12


def test_sweep_point_at_the_specs_own_weights_equals_analyze() -> None:
    analyze = run_gkdsl("analyze", *LEAVE_GOAL, "--format", "json",
                        "--measure", "P(ever BallInGoal)")
    sweep = run_gkdsl("sweep", *LEAVE_GOAL, "--choice", "KickOrCatch", "--option", "T1",
                      "--weights", "0,0.5,1", "--runs", "0", "--measure", "P(ever BallInGoal)")
    assert analyze.returncode == sweep.returncode == 0, sweep.stderr
    rows = list(csv.DictReader(io.StringIO(sweep.stdout)))
    assert [r["KickOrCatch.T1"] for r in rows] == ["0.0", "0.5", "1.0"]
    assert [r["weight T2"] for r in rows] == ["1.0", "0.5", "0.0"]
    exact = json.loads(analyze.stdout)["conditions"]["P(ever BallInGoal)"]
    assert float(rows[1]["P(ever BallInGoal) exact"]) == pytest.approx(exact, rel=1e-12)
    # only kicking, the keeper never holds the ball, so every run ends in a goal or
    # at the end of the game
    assert float(rows[2]["P(ever BallInGoal) exact"]) > float(rows[0]["P(ever BallInGoal) exact"])


def test_sweep_fix_holds_an_option_and_writes_csv(tmp_path: object) -> None:
    from pathlib import Path

    out = Path(str(tmp_path)) / "fig9.csv"
    result = run_gkdsl("sweep", "specs/goalkeeper.gk", "--root", "BallInterception",
                       "--choice", "LeaveOrStay", "--option", "T0", "--fix", "Back=0",
                       "--weights", "0:1:0.5", "--runs", "0", "-o", out,
                       "--measure", "P(ever BallInGoal)")
    assert result.returncode == 0, result.stderr
    assert out.read_text(encoding="utf-8") == result.stdout
    rows = list(csv.DictReader(io.StringIO(result.stdout)))
    assert [(r["LeaveOrStay.T0"], r["weight Back"], r["weight T1"]) for r in rows] == [
        ("0.0", "0.0", "1.0"), ("0.5", "0.0", "0.5"), ("1.0", "0.0", "0.0")]


@pytest.mark.parametrize(("args", "code", "words"), [
    (["--choice", "Nope"], "GK101", "no choice point 'Nope'"),
    (["--choice", "KickOrCatch", "--option", "T9"], "GK101", "has no option 'T9'"),
    (["--choice", "KickOrCatch", "--weights", "1:0:0.1"], "GK004", "not start:stop:step"),
    (["--choice", "KickOrCatch", "--weights", "0,2"], "GK004", "must lie in [0, 1]"),
    (["--choice", "KickOrCatch", "--measure", "P(ever Nobody)"], "GK101", "'Nobody'"),
    (["--choice", "KickOrCatch", "--measure", "Q(x)"], "GK006", "cannot read measure"),
])
def test_sweep_bad_input(args: list[str], code: str, words: str) -> None:
    result = run_gkdsl("sweep", *LEAVE_GOAL, "--runs", "0", *args)
    assert result.returncode == 2
    assert f"error[{code}]" in result.stderr and words in result.stderr
    assert "Traceback" not in result.stderr


def test_set_overrides_a_constant_and_rejects_anything_else() -> None:
    base = ["analyze", "specs/goalkeeper.gk", "--root", "BallInterception", "--format", "json",
            "--measure", "P(ever BallInGoal)"]
    default = json.loads(run_gkdsl(*base).stdout)["conditions"]["P(ever BallInGoal)"]
    same = json.loads(run_gkdsl(*base, "--set", "save_on_line=0.6").stdout)
    assert same["conditions"]["P(ever BallInGoal)"] == default  # the spec's own value
    better = json.loads(run_gkdsl(*base, "--set", "save_on_line=3").stdout)
    assert better["conditions"]["P(ever BallInGoal)"] < default  # more saves, fewer goals
    for flag, code in (("nope=1", "GK101"), ("GKHasBall=2", "GK103"),
                       ("save_on_line=0", "GK301"), ("save_on_line=x", "GK004")):
        result = run_gkdsl(*base, "--set", flag)
        assert result.returncode == 2 and f"error[{code}]" in result.stderr, flag
