"""Shared helpers for the tests (imported as `util`: tests/ is on sys.path)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data"


def run_gkdsl(*args: str | Path, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    """The real command, as a user runs it, with a random hash seed."""
    env = {**os.environ, "PYTHONHASHSEED": "random"}
    return subprocess.run([sys.executable, "-m", "gkdsl", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, env=env, timeout=600)
