"""`--robot R` on every command that reads a spec: one robot of a team with the world
(its own view), through the real CLI. The view is smaller than the team, and the
errors are the same whichever command is given the flag."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from util import DATA, ROOT, run_gkdsl

TEAM = ROOT / "specs" / "team.gk"
FIELD = ROOT / "specs" / "field.gk"
DUO = DATA / "team" / "duo.gk"

_MARKINGS = re.compile(r"([\d,]+) markings")


def _markings(text: str) -> int:
    found = _MARKINGS.search(text)
    assert found is not None, text
    return int(found[1].replace(",", ""))


def _ok(*args: str | Path) -> str:
    result = run_gkdsl(*args)
    assert result.returncode == 0, result.stdout + result.stderr
    return result.stdout


@pytest.mark.parametrize("command", ["check", "analyze"])
def test_robot_view_has_fewer_markings(command: str) -> None:
    team = _markings(_ok(command, DUO))
    alone = _markings(_ok(command, DUO, "--robot", "A"))
    assert alone < team
    assert _markings(_ok(command, DUO, "--robot=B")) == alone  # one role, one graph


def test_check_robot_keeper_of_the_team() -> None:
    out = _ok("check", TEAM, "--robot", "Keeper")
    assert _markings(out) < _markings(_ok("check", TEAM))
    assert "Back." not in out
    assert "all declared properties hold" in out


def test_simulate_robot_view() -> None:
    doc = json.loads(_ok("simulate", DUO, "--robot", "A", "--runs", "20", "--horizon", "20",
                         "--format", "json"))
    places = set(doc["expected_tokens"])
    assert any(p.startswith("A.") for p in places)
    assert not any(p.startswith("B.") for p in places)
    assert "P(ever A.HasBall)" in doc["measures"]
    assert "P(ever B.HasBall)" not in doc["measures"]


def test_sweep_robot_view() -> None:
    out = _ok("sweep", DUO, "--robot", "A", "--choice", "A.Approach", "--weights", "0:1:0.5",
              "--runs", "0")
    assert "A.HasBall" in out and "B.HasBall" not in out
    result = run_gkdsl("sweep", DUO, "--robot", "A", "--choice", "B.Approach", "--runs", "0")
    assert result.returncode == 2 and "error[GK101]" in result.stderr  # B is not in A's view


def test_learn_robot_view() -> None:
    team = json.loads(_ok("learn", DUO, "--episodes", "300", "--repeats", "1", "--runs", "0",
                          "--format", "json"))
    alone = json.loads(_ok("learn", DUO, "--robot", "A", "--episodes", "300", "--repeats",
                           "1", "--runs", "0", "--format", "json"))
    assert alone["markings"]["states"] < team["markings"]["states"]
    assert set(alone["weights"]) == {"A.Approach"}
    assert set(team["weights"]) == {"A.Approach", "B.Approach"}


def test_draw_robot_view(tmp_path: Path) -> None:
    _ok("draw", DUO, "-o", tmp_path / "team.svg")
    _ok("draw", DUO, "--robot", "A", "-o", tmp_path / "a.svg")
    _ok("draw", DUO, "--robot", "A", "--layer", "executor", "-o", tmp_path / "ax.svg")
    assert "B.Play" in (tmp_path / "team.svg").read_text(encoding="utf-8")
    for name in ("a.svg", "ax.svg"):
        text = (tmp_path / name).read_text(encoding="utf-8")
        assert "B.Play" not in text and "A." in text
    # a team's executor layers are one per robot: which one is not guessed
    result = run_gkdsl("draw", DUO, "--layer", "executor", "-o", tmp_path / "x.svg")
    assert result.returncode == 2 and "--robot" in result.stderr
    assert not (tmp_path / "x.svg").exists()


_COMMANDS = [
    ["compile", "-o", "{out}"],
    ["check"],
    ["analyze"],
    ["simulate", "--runs", "2"],
    ["sweep", "--choice", "A.Approach"],
    ["learn"],
    ["draw", "-o", "{out}/x.svg"],
]


def _command(argv: list[str], target: Path, tmp_path: Path) -> list[str]:
    return [argv[0], str(target), *(a.replace("{out}", str(tmp_path)) for a in argv[1:])]


@pytest.mark.parametrize("argv", _COMMANDS, ids=[c[0] for c in _COMMANDS])
def test_unknown_robot_has_a_caret_under_it(argv: list[str], tmp_path: Path) -> None:
    args = [*_command(argv, DUO, tmp_path), "--robot", "Striker"]
    result = run_gkdsl(*args)
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    assert "error[GK602]: --robot Striker: the team places no robot 'Striker'" in result.stderr
    assert "robots of the team: A, B" in result.stderr
    line = " ".join(["gkdsl", *args])
    column = line.rindex("Striker")
    assert f"<command line>:1:{column + 1}: " in result.stderr
    assert "\n" + " " * (column + 7) + "^" * len("Striker") + "\n" in result.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("argv", _COMMANDS, ids=[c[0] for c in _COMMANDS])
def test_robot_on_a_one_robot_spec(argv: list[str], tmp_path: Path) -> None:
    args = [*_command(argv, FIELD, tmp_path), "--robot=Keeper"]
    result = run_gkdsl(*args)
    assert result.returncode == 2, result.stderr
    assert "error[GK602]: --robot Keeper: " in result.stderr
    assert "is not a team spec" in result.stderr and "Traceback" not in result.stderr
    column = " ".join(["gkdsl", *args]).rindex("Keeper")
    assert f"<command line>:1:{column + 1}: " in result.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("command", ["check", "analyze", "simulate", "draw"])
def test_robot_on_a_pnml_file(command: str, tmp_path: Path) -> None:
    _ok("compile", DUO, "-o", tmp_path, "--format", "pnml")
    extra = ["-o", str(tmp_path / "x.svg")] if command == "draw" else []
    result = run_gkdsl(command, tmp_path / "duo.pnml", "--robot", "A", *extra)
    assert result.returncode == 2
    assert "error[GK004]: --robot applies to .gk specs, not to PNML files" in result.stderr


def test_root_robot_task_on_the_command_line(tmp_path: Path) -> None:
    """A team's --root is Robot.Task (the team experiment learns on
    Keeper.BallInterception): the flag's type lets it through."""
    out = _ok("compile", TEAM, "--root", "Keeper.BallInterception", "-o", tmp_path,
              "--format", "pnml")
    assert (tmp_path / "team.Keeper.BallInterception.pnml").is_file(), out
    assert _markings(_ok("check", DUO, "--root", "A.Play")) == _markings(_ok("check", DUO))
    result = run_gkdsl("check", DUO, "--root", "C.Play")
    assert result.returncode == 2 and "error[GK104]" in result.stderr
