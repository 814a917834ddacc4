"""generated/ is the committed compiler output for every spec and root the
README mentions; it must match what the compiler writes today."""

from __future__ import annotations

import shlex
from pathlib import Path

import pytest
from util import ROOT, run_gkdsl

GENERATED = ROOT / "generated"


def _targets() -> list[list[str]]:
    lines = (GENERATED / "targets.txt").read_text(encoding="utf-8").splitlines()
    return [shlex.split(line) for line in lines if line.strip() and not line.startswith("#")]


@pytest.mark.parametrize("target", _targets(), ids=" ".join)
def test_generated_is_up_to_date(target: list[str], tmp_path: Path) -> None:
    result = run_gkdsl("compile", *target, "-o", tmp_path, "--format", "pipe,pnml,dot,svg",
                       "--layers")
    assert result.returncode == 0, result.stderr
    written = sorted(p.name for p in tmp_path.iterdir())
    assert written, "the compiler wrote nothing"
    stale = [name for name in written
             if not (GENERATED / name).exists()
             or (GENERATED / name).read_bytes() != (tmp_path / name).read_bytes()]
    assert not stale, f"stale files in generated/: {stale}; run scripts/regenerate"


def test_no_orphans_in_generated(tmp_path: Path) -> None:
    """Every file in generated/ comes from a target (or is an experiment output)."""
    for target in _targets():
        run_gkdsl("compile", *target, "-o", tmp_path, "--format", "pipe,pnml,dot,svg", "--layers")
    expected = {p.name for p in tmp_path.iterdir()} | {"targets.txt"}
    present = {p.name for p in GENERATED.iterdir() if p.is_file()}
    assert present - expected == set()
