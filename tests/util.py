"""Shared helpers for the tests (imported as `util`: tests/ is on sys.path)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from gkdsl.net.model import Arc, Kind, Net, Place, Transition

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"


def run_gkdsl(*args: str | Path, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    """The real command, as a user runs it, with a random hash seed."""
    env = {**os.environ, "PYTHONHASHSEED": "random"}
    return subprocess.run([sys.executable, "-m", "gkdsl", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, env=env, timeout=600)


def make_net(places: dict[str, int], transitions: dict[str, tuple[str, str]]) -> Net:
    """A small P/T net for tests: transitions as (inputs, outputs), each a
    space-separated list of places; a place written twice has arc weight 2."""
    arcs: list[Arc] = []
    for t, (inputs, outputs) in transitions.items():
        arcs += [Arc(p, t) for p in inputs.split()]
        arcs += [Arc(t, p) for p in outputs.split()]
    return Net(
        "test",
        tuple(Place(p, p, m) for p, m in places.items()),
        tuple(Transition(t, t, Kind.EXPONENTIAL, 1.0) for t in transitions),
        tuple(arcs),
    )
