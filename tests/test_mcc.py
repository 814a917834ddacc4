"""The Model Checking Contest nets: every state-space figure and verdict we compute.

Each net is read with the project's PNML reader, explored with P/T semantics and
checked against the contest's consensus answers in ``expected.csv``. The two
largest nets are benchmarks, not tests.
"""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from gkdsl.analysis.graph import Semantics
from gkdsl.analysis.qualitative.properties import summary
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.net.pnml.read import read_pnml

MCC = Path(__file__).parent / "data" / "mcc"
if not (MCC / "expected.csv").exists():
    MCC = Path("/work/shared/reference/mcc")


def _rows() -> list[dict[str, str]]:
    with (MCC / "expected.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    largest = sorted(rows, key=lambda r: int(r["states"]))[-2:]
    return [r for r in rows if r not in largest]


def _flag(value: str) -> bool:
    assert value in ("TRUE", "FALSE"), value
    return value == "TRUE"


@pytest.mark.parametrize("row", _rows(), ids=lambda r: r["model"])
def test_mcc_net(row: dict[str, str]) -> None:
    net = read_pnml(MCC / f"{row['model']}.pnml")
    s = summary(build_graph(net, Semantics.PT))
    got = {
        "states": s.states,
        "rg_edges": s.edges,
        "max_token_in_place": s.bounds.max_in_place,
        "max_token_per_marking": s.bounds.max_per_marking,
        "ReachabilityDeadlock": s.deadlock,
        "OneSafe": s.bounds.safe,
        "StableMarking": s.stable_marking,
        "Liveness": s.liveness.live_net,
        "QuasiLiveness": s.liveness.quasi_live,
    }
    expected = {
        key: _flag(row[key]) if isinstance(value, bool) else int(row[key])
        for key, value in got.items()
    }
    assert got == expected
