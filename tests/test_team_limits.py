"""The limits applied before a plan is expanded (compile/expansion.py) hold for each
robot of a team as for a one-robot spec: a positioned GK007, never a RecursionError."""

from __future__ import annotations

import shutil
from pathlib import Path

from util import DATA, run_gkdsl

DEPTH = 400  # past MAX_CALL_DEPTH (100), and deep enough to exhaust Python's recursion


def _deep_team(tmp_path: Path) -> Path:
    shutil.copy(DATA / "team" / "world.gk", tmp_path / "world.gk")
    lines = ["model Deep", 'import "world.gk"', "predicate Near",
             "action Go { running BallLoose effects Near rate 1 }"]
    lines += [f"task T{i} {{ do T{i + 1} }}" for i in range(DEPTH)]
    lines += [f"task T{DEPTH} {{ do Go }}", "root T0"]
    (tmp_path / "deep.gk").write_text("\n".join(lines) + "\n", encoding="utf-8")
    (tmp_path / "team.gk").write_text(
        'team Deeps\nrole Deep from "deep.gk"\nrole Chaser from "chaser.gk"\n'
        'world "world.gk"\nrobot C plays Chaser\nrobot D plays Deep\n', encoding="utf-8")
    shutil.copy(DATA / "team" / "chaser.gk", tmp_path / "chaser.gk")
    return tmp_path / "team.gk"


def test_a_robots_call_chain_past_the_limit_is_a_positioned_gk007(tmp_path: Path) -> None:
    team = _deep_team(tmp_path)
    # the step at level 100 of the chain: `do T100` in task T99, on line 5 + 99
    where = f"deep.gk:{5 + 99}:{len('task T99 { ') + 1}: error[GK007]: "
    for args in (["compile", team, "-o", tmp_path / "out"], ["check", team],
                 ["check", team, "--robot", "D"]):
        result = run_gkdsl(*args, cwd=tmp_path)
        assert result.returncode == 2, result.stderr
        assert where + "sub-tasks call each other" in result.stderr, result.stderr
        assert "Traceback" not in result.stderr
    assert not (tmp_path / "out").exists()
    # the other robot alone is within the limits
    assert run_gkdsl("check", team, "--robot", "C", cwd=tmp_path).returncode == 0
