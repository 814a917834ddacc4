"""Start-up stays cheap: the command line imports the scientific stack, the parser
generator and the template engine only when a command that needs them runs.

Each case runs a fresh interpreter (the test process has long imported everything)
and lists which of the heavy modules it ended up with. Not timed: the speed itself
is measured in benchmarks/bench_startup.py."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HEAVY = ("numpy", "scipy", "sympy", "networkx", "lark", "jinja2")


def _loaded(code: str) -> set[str]:
    probe = f"{code}\nimport sys\nprint(' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True,
                          text=True, check=True)
    return set(done.stdout.split())


def test_importing_the_entry_point_loads_nothing_heavy() -> None:
    assert _loaded("import gkdsl.cli.main") == set()


def test_the_probe_sees_a_heavy_import() -> None:
    # the check above would pass vacuously if the probe could not see modules at all
    assert "numpy" in _loaded("import gkdsl.cli.main, gkdsl.analysis.statespace.explorer")


@pytest.mark.parametrize("argv", [["--version"], ["explain"], ["explain", "GK503"]])
def test_light_commands_load_nothing_heavy(argv: list[str]) -> None:
    code = ("import contextlib, io\nfrom gkdsl.cli.main import main\n"
            "with contextlib.redirect_stdout(io.StringIO()):\n"
            f"    assert main({argv!r}) == 0")
    assert _loaded(code) == set()


def test_building_the_whole_parser_loads_nothing_heavy() -> None:
    # every command registers its flags for `gkdsl --help`; none may import its engine
    assert _loaded("from gkdsl.cli.main import build_parser\nbuild_parser()") == set()
