#!/usr/bin/env python3
"""Reproduce the paper's experiments (Figs. 7-10) into generated/experiments/.

Every figure is made by the real command line (printed before it runs), so the
README can quote the commands. The rate-sensitivity part bisects a spec
constant (via --set) for the value at which a verdict would flip.

    python scripts/experiments.py            # everything, ~1 minute on 2 cores
"""

from __future__ import annotations

import json
import shlex
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = Path("generated/experiments")
SPEC = "specs/goalkeeper.gk"
SIM = ["--runs", "2000", "--seed", "7", "--horizon", "300"]


def gkdsl(*args: str, stdout: Path | None = None) -> str:
    shown = " ".join(shlex.quote(a) for a in ("gkdsl", *args))
    print(f"$ {shown}" + (f" > {stdout}" if stdout else ""), file=sys.stderr)
    result = subprocess.run([sys.executable, "-m", "gkdsl", *args], cwd=ROOT,
                            capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"failed ({result.returncode}):\n{result.stderr}")
    if stdout is not None:
        (ROOT / stdout).write_text(result.stdout, encoding="utf-8")
    return result.stdout


def sweeps() -> None:
    leave_goal = [SPEC, "--root", "LeaveGoal", "--choice", "KickOrCatch", "--option", "T1",
                  "--weights", "0:1:0.1", *SIM]
    gkdsl("sweep", *leave_goal, "--measure", "P(ever BallInGoal)",
          "-o", str(OUT / "fig7-leave-goal-goals.csv"),
          "--plot", str(OUT / "fig7-leave-goal-goals.png"))
    gkdsl("sweep", *leave_goal, "--measure", "P(ever GKHasBall, not BallInGoal)",
          "-o", str(OUT / "fig8-leave-goal-possession.csv"),
          "--plot", str(OUT / "fig8-leave-goal-possession.png"))
    gkdsl("sweep", SPEC, "--root", "BallInterception", "--choice", "LeaveOrStay",
          "--option", "T0", "--fix", "Back=0", "--weights", "0:1:0.1", *SIM,
          "--measure", "P(ever BallInGoal)",
          "-o", str(OUT / "fig9-ball-interception-goals.csv"),
          "--plot", str(OUT / "fig9-ball-interception-goals.png"))


def p_goal(root: str, choice: str, weights: str, *extra: str) -> list[float]:
    """Exact P(ever BallInGoal) at each weight of the first option."""
    text = gkdsl("sweep", SPEC, "--root", root, "--choice", choice, "--weights", weights,
                 "--runs", "0", "--measure", "P(ever BallInGoal)", *extra)
    return [float(line.split(",")[-1]) for line in text.splitlines()[1:]]


def _fig9_ends(*settings: str) -> tuple[float, float]:
    """Exact P(goal) for leaving (T0 = 1) and staying (T1 = 1) in Ball Interception."""
    stay, leave = p_goal("BallInterception", "LeaveOrStay", "0,1", "--option", "T0",
                         "--fix", "Back=0", *settings)
    return leave, stay


def _fig7_ends(*settings: str) -> tuple[float, float]:
    """Exact P(goal) for catching only (T1 = 0) and kicking only (T1 = 1) in Leave Goal."""
    catch, kick = p_goal("LeaveGoal", "KickOrCatch", "0,1", "--option", "T1", *settings)
    return catch, kick


GRID = (0.3, 0.6, 1.2, 2.4, 4.8, 9.6, 19.2)


def sensitivity() -> dict[str, object]:
    """Does any value of the rates the verdicts turn on make the paper's claim true?"""
    fig9 = [{"save_on_line": v, **dict(zip(("leave", "stay"),
                                         _fig9_ends("--set", f"save_on_line={v}"),
                                         strict=True))} for v in GRID]
    fig9_off = [{"save_off_line": v, **dict(zip(("leave", "stay"),
                                              _fig9_ends("--set", f"save_off_line={v}"),
                                              strict=True))} for v in GRID]
    fig7 = [{"catch_rate": v, **dict(zip(("catch", "kick"),
                                       _fig7_ends("--set", f"catch_rate={v}"),
                                       strict=True))} for v in GRID]
    return {
        "fig9_stay_beats_leave_for_some_save_on_line": any(r["stay"] < r["leave"] for r in fig9),
        "fig9_stay_beats_leave_for_some_save_off_line": any(
            r["stay"] < r["leave"] for r in fig9_off),
        "fig7_kick_beats_catch_for_some_catch_rate": any(r["kick"] < r["catch"] for r in fig7),
        "fig9_by_save_on_line": fig9, "fig9_by_save_off_line": fig9_off,
        "fig7_by_catch_rate": fig7,
    }


def learning() -> None:
    gkdsl("learn", SPEC, "--root", "BallInterception", "-o",
          str(OUT / "goalkeeper.learned.gk"), "--format", "json",
          stdout=OUT / "learn-BallInterception.json")
    gkdsl("learn", SPEC, "--root", "BallInterception", "--format", "json",
          "--reward", "100 when GKHasBall", "--reward", "100 when BallStopped",
          stdout=OUT / "learn-BallInterception-paper-rewards.json")


def main() -> None:
    (ROOT / OUT).mkdir(parents=True, exist_ok=True)
    sweeps()
    learning()
    found = sensitivity()
    (ROOT / OUT / "sensitivity.json").write_text(json.dumps(found, indent=2) + "\n",
                                                encoding="utf-8")
    print(json.dumps(found, indent=2))


if __name__ == "__main__":
    main()
