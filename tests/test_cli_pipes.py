"""A reader that stops early (`gkdsl ... | head`) gets no traceback, in any path."""

from __future__ import annotations

import subprocess
import sys

import pytest
from util import ROOT

SPEC = str(ROOT / "specs" / "goalkeeper.gk")


@pytest.mark.parametrize(("args", "status"), [
    (["check", SPEC, "--format", "json", "--root", ""], 2),  # an error, written as JSON too
    (["explain"], 0),
])
def test_a_closed_stdout_is_not_a_traceback(args: list[str], status: int) -> None:
    child = subprocess.Popen([sys.executable, "-m", "gkdsl", *args], cwd=ROOT,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert child.stdout is not None and child.stderr is not None
    child.stdout.close()  # before the command has written anything: start-up takes longer
    err = child.stderr.read().decode()
    assert child.wait(timeout=120) == status
    assert "Traceback" not in err and "Exception ignored" not in err
