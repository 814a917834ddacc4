"""Team specs: robots playing roles on one world, compiled, checked, analysed, learned.

specs/team.gk is the real team (the goalkeeper and a defender); its state space
is half a million markings, so the commands that solve chains run on the small
team tests/data/team/duo.gk (two robots of one role), and specs/team.gk gets
`check` (its declared properties) and `simulate`.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from util import DATA, ROOT, run_gkdsl

from gkdsl.analysis.graph import Semantics
from gkdsl.analysis.qualitative.check import run_check, target_from_spec
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.compile.pipeline import ANALYSE, compile_spec
from gkdsl.language.team import local
from gkdsl.net.model import Kind, Layer

TEAM = ROOT / "specs" / "team.gk"
KEEPER = ROOT / "specs" / "goalkeeper.gk"
DUO = DATA / "team" / "duo.gk"


def _graph_size(path: Path, robot: str | None = None) -> tuple[int, int]:
    unit = compile_spec(path, passes=ANALYSE, robot=robot)
    assert unit.net is not None
    g = build_graph(unit.net, Semantics.GSPN, 10_000_000)
    return g.states, g.edges


def test_team_check_proves_its_properties() -> None:
    result = run_gkdsl("check", TEAM)
    assert result.returncode == 0, result.stdout + result.stderr
    markings = int(re.search(r"([\d,]+) markings", result.stdout)[1].replace(",", ""))
    assert markings > _graph_size(KEEPER)[0]  # the team is larger than the keeper alone
    unit = compile_spec(TEAM, passes=ANALYSE)
    assert unit.spec is not None and unit.spec.team is not None
    robots = {r.name for r in unit.spec.team.robots}
    conditions = [c for c in unit.spec.checks if c.condition]
    assert len(unit.spec.checks) >= 3
    about_both = [c for c in conditions
                  if {unit.spec.team.robot_of(lit.predicate) for lit in c.condition or ()}
                  >= robots]
    assert about_both, "no declared property names both robots"
    for c in unit.spec.checks:
        assert f"[ok] {c.text}" in result.stdout
    assert "conserved (P-invariants proved on the net): " in result.stdout
    assert unit.net is not None
    claims = [c.name for c in target_from_spec(unit.spec, unit.net).claims]
    for robot in robots:  # each robot's plan keeps one control token
        assert any(c.startswith(f"robot {robot}: one plan token") for c in claims)


def test_duo_claims_are_proved() -> None:
    unit = compile_spec(DUO, passes=ANALYSE)
    assert unit.spec is not None and unit.net is not None
    report = run_check(target_from_spec(unit.spec, unit.net))
    assert report.ok
    names = [claim.name for claim, _ in report.claims]
    assert any(n.startswith("robot A: one plan token") for n in names)
    assert any(n.startswith("robot B: one plan token") for n in names)
    assert all(c.conserved and c.constant == claim.expected for claim, c in report.claims)


def test_labels_name_each_robot() -> None:
    unit = compile_spec(TEAM)
    assert unit.net is not None
    labels = {p.label for p in unit.net.places} | {t.label for t in unit.net.transitions}
    for label in ("predicate.Keeper.GKHasBall", "predicate.NOT_Keeper.GKHasBall",
                  "predicate.Back.DefHasBall", "action.Keeper.CatchBall",
                  "action.Back.TackleAttacker", "task.Keeper.GKTask", "task.Back.Engage",
                  "predicate.BallInPenaltyArea", "Keeper.plan.done", "OpponentShoots",
                  "Keeper.GKLosesSightOfBall", "Back.PassCollected"):
        assert label in labels, label
    ids = {p.id for p in unit.net.places}
    assert {"Keeper.GKHasBall", "NOT_Keeper.GKHasBall", "BallStopped"} <= ids
    # the world is one copy: no robot owns the ball
    assert not any(label.startswith(("predicate.Keeper.Ball", "predicate.Back.Ball"))
                   for label in labels)
    # every plan step is its robot's: a coordinator transition's label starts with it
    for t in unit.net.transitions:
        if t.layer is Layer.COORDINATOR:
            assert t.label.split(".")[0] in {"Keeper", "Back"}, t.label


def test_pipe_file_names_each_robot(tmp_path: Path) -> None:
    result = run_gkdsl("compile", TEAM, "-o", tmp_path, "--format", "pipe")
    assert result.returncode == 0, result.stderr
    text = (tmp_path / "team.pipe.xml").read_text(encoding="utf-8")
    assert "predicate.Keeper.GKHasBall" in text and "predicate.Back.DefHasBall" in text
    assert 'id="Keeper.GKHasBall"' in text


def test_robots_move_in_turn() -> None:
    """The first robot's plan steps have the higher priority; events keep 1."""
    unit = compile_spec(TEAM, passes=ANALYSE)
    assert unit.net is not None
    prio = {t.label.split(".")[0]: t.priority for t in unit.net.transitions
            if t.kind is Kind.IMMEDIATE}
    assert prio == {"Keeper": 2, "Back": 1}
    assert {t.priority for t in unit.net.transitions if t.kind is Kind.EXPONENTIAL} == {1}


def test_layers_per_robot(tmp_path: Path) -> None:
    result = run_gkdsl("compile", TEAM, "-o", tmp_path, "--layers", "--format", "pnml")
    assert result.returncode == 0, result.stderr
    written = sorted(p.name for p in tmp_path.iterdir())
    assert written == sorted(["team.pnml", "team.environment.pnml",
                              "team.Keeper.executor.pnml", "team.Keeper.coordinator.pnml",
                              "team.Back.executor.pnml", "team.Back.coordinator.pnml"])


def test_one_robot_with_the_world_is_the_role_alone() -> None:
    """--robot Keeper leaves out the defender and the team lines about it: what is
    left is the goalkeeper spec, renamed, with the same reachability graph."""
    keeper = compile_spec(KEEPER, passes=ANALYSE).net
    alone = compile_spec(TEAM, passes=ANALYSE, robot="Keeper").net
    assert keeper is not None and alone is not None
    assert (len(alone.places), len(alone.transitions), len(alone.arcs)) == \
        (len(keeper.places), len(keeper.transitions), len(keeper.arcs))
    assert not any(p.label.startswith(("Back.", "predicate.Back.", "predicate.NOT_Back.",
                                       "action.Back.", "task.Back.")) for p in alone.places)
    assert _graph_size(TEAM, "Keeper") == _graph_size(KEEPER)
    # the two robots of the duo are one role: each alone has the same graph
    assert _graph_size(DUO, "A") == _graph_size(DUO, "B")


def test_unknown_robot_flag_is_a_diagnostic(tmp_path: Path) -> None:
    result = run_gkdsl("compile", TEAM, "-o", tmp_path, "--robot", "Striker")
    assert result.returncode == 2
    assert "error[GK602]" in result.stderr and "Traceback" not in result.stderr
    assert "robots of the team: Keeper, Back" in result.stderr
    result = run_gkdsl("compile", KEEPER, "-o", tmp_path, "--robot", "Keeper")
    assert result.returncode == 2 and "error[GK602]" in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_local_names() -> None:
    assert local("Back", "NOT_Back.DefHasBall_NOT_Keeper.GKHasBall") == \
        "NOT_DefHasBall_NOT_Keeper.GKHasBall"
    assert local("Back", "QBack.X") == "QBack.X"
    assert local(None, "Keeper.X") == "Keeper.X"


def test_team_simulates() -> None:
    result = run_gkdsl("simulate", TEAM, "--runs", "20", "--horizon", "100",
                       "--format", "json")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert "Back.DefHasBall" in json.dumps(doc)


@pytest.mark.parametrize("args", [
    ["analyze", DUO],
    ["simulate", DUO, "--runs", "50", "--horizon", "50"],
    ["sweep", DUO, "--choice", "A.Approach", "--weights", "0:1:0.5", "--runs", "0"],
    ["learn", DUO, "--episodes", "500", "--repeats", "1", "--runs", "200"],
])
def test_duo_commands(args: list[str | Path]) -> None:
    result = run_gkdsl(*args)
    assert result.returncode == 0, result.stderr
    assert "Traceback" not in result.stderr


def test_duo_learns_both_robots_choice_points() -> None:
    result = run_gkdsl("learn", DUO, "--episodes", "1000", "--repeats", "1", "--runs", "0",
                       "--format", "json")
    assert result.returncode == 0, result.stderr
    text = result.stdout
    assert "A.Approach" in text and "B.Approach" in text


def test_team_analyzes_a_small_task() -> None:
    """analyze on specs/team.gk itself, on the keeper's GKStop (thousands of markings,
    not the team's half million): both robots are in the chain."""
    result = run_gkdsl("analyze", TEAM, "--root", "Keeper.GKStop", "--measure",
                       "P(ever BallInGoal)", "--measure", "P(ever Back.DefHasBall)",
                       "--format", "json")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert 0 < doc["conditions"]["P(ever BallInGoal)"] < 1
    assert 0 <= doc["conditions"]["P(ever Back.DefHasBall)"] <= 1
    text = json.dumps(doc)
    assert "Keeper." in text and "Back." in text


def test_team_simulates_a_small_task() -> None:
    result = run_gkdsl("simulate", TEAM, "--root", "Keeper.GKStop", "--runs", "50",
                       "--horizon", "50", "--measure", "P(ever BallInGoal)", "--format",
                       "json")
    assert result.returncode == 0, result.stderr
    doc = json.loads(result.stdout)
    assert {"Keeper.GKHasBall", "Back.DefHasBall"} <= set(doc["expected_tokens"])


def test_counterexample_traces_say_which_robot_did_what() -> None:
    """A failed `never B.HasBall` on the duo: every plan step and action of the
    trace names its robot, and the one that takes the ball is B."""
    result = run_gkdsl("check", DUO, "--never", "B.HasBall")
    assert result.returncode == 1
    text = result.stdout.split("[FAIL] never B.HasBall (--never)", 1)[1]
    steps = re.findall(r"^\s+\d+\. (.*) \[", text, re.MULTILINE)
    assert steps, text
    for step in steps:
        assert re.match(r"(A|B)\.Play |action (A|B)\.", step), step
    assert steps[-1] == "action B.Grab achieves B.HasBall"
    assert any(s.startswith("B.Play chooses ") for s in steps)
    doc = json.loads(run_gkdsl("check", DUO, "--never", "B.HasBall", "--format",
                               "json").stdout)
    trace = next(p["trace"] for p in doc["properties"] if p["name"].startswith("never B."))
    assert trace[-1] == "B.Grab.HasBall"
    assert all(t.split(".")[0] in {"A", "B"} for t in trace)
