"""The bound on the number of markings that check knows before exploring: never below
the real count (on the MCC nets and random nets), exact where every distribution of
the tokens the P-invariants allow is reachable, and said by `gkdsl check`."""

from __future__ import annotations

import csv
import itertools
from pathlib import Path

import numpy as np
import pytest
from util import make_net, run_gkdsl

from gkdsl.analysis.graph import Semantics
from gkdsl.analysis.qualitative.check import estimate_markings
from gkdsl.analysis.qualitative.invariants import p_semiflows
from gkdsl.analysis.statespace.bounds import _solutions
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.net.model import Net
from gkdsl.net.pnml.read import read_pnml

MCC = Path(__file__).parent / "data" / "mcc"
if not (MCC / "expected.csv").exists():
    MCC = Path("/work/shared/reference/mcc")


def _bound(net: Net) -> int | None:
    return estimate_markings(net, p_semiflows(net))[0]


def _rows() -> list[dict[str, str]]:
    with (MCC / "expected.csv").open(newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("row", _rows(), ids=lambda r: r["model"])
def test_never_below_the_contest_count(row: dict[str, str]) -> None:
    net = read_pnml(MCC / f"{row['model']}.pnml")
    bound = _bound(net)
    assert bound is None or bound >= int(row["states"])


def _complete_moves(tokens: dict[str, int], group: str) -> dict[str, tuple[str, str]]:
    """A transition moving one token between every ordered pair of places."""
    return {f"{group}{a}_{b}": (a, b) for a, b in itertools.permutations(tokens, 2)}


def test_exact_when_every_distribution_is_reachable() -> None:
    # 4 tokens among 3 places, all moves: C(4 + 2, 2) = 15 markings; and beside it,
    # independent of it, 2 tokens among 2 places: 3 markings; 45 in all
    first = {"a": 4, "b": 0, "c": 0}
    second = {"x": 1, "y": 1}
    net = make_net({**first, **second},
                   {**_complete_moves(first, "t"), **_complete_moves(second, "u")})
    assert build_graph(net, Semantics.PT).states == 45
    assert _bound(net) == 45


def test_exact_on_a_ring_with_one_token_per_place_of_it() -> None:
    places = {f"p{i}": int(i == 0) for i in range(6)}
    ring = {f"t{i}": (f"p{i}", f"p{(i + 1) % 6}") for i in range(6)}
    net = make_net(places, ring)
    assert build_graph(net, Semantics.PT).states == _bound(net) == 6


def test_no_bound_for_a_place_no_invariant_bounds() -> None:
    net = make_net({"p": 1, "q": 0}, {"t": ("p", "p q")})  # q grows without end
    assert _bound(net) is None


def test_never_below_the_count_on_random_bounded_nets() -> None:
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(60):
        places = {f"p{i}": int(rng.integers(0, 3)) for i in range(5)}
        names = list(places)
        transitions = {}
        for k in range(5):
            ins = " ".join(rng.choice(names, int(rng.integers(1, 3))))
            outs = " ".join(rng.choice(names, len(ins.split())))  # tokens kept
            transitions[f"t{k}"] = (ins, outs)
        net = make_net(places, transitions)
        bound = _bound(net)
        if bound is not None:
            assert bound >= build_graph(net, Semantics.PT).states
            checked += 1
    assert checked > 30


def test_weighted_counts_match_brute_force() -> None:
    rng = np.random.default_rng(3)
    for _ in range(200):
        n = int(rng.integers(1, 5))
        weights = [int(w) for w in rng.integers(1, 4, n)]
        caps = [int(c) for c in rng.integers(0, 6, n)]
        total = int(rng.integers(0, 13))
        brute = sum(1 for v in itertools.product(*(range(c + 1) for c in caps))
                    if sum(w * x for w, x in zip(weights, v, strict=True)) == total)
        assert _solutions(weights, caps, total) == brute


def test_check_says_the_bound_and_never_warns_on_it() -> None:
    net = MCC / "Philosophers-PT-000010.pnml"  # 59,049 markings; bound about 1e11
    result = run_gkdsl("check", net, "--semantics", "pt", "--max-states", "1000")
    assert result.returncode == 2
    assert "warning" not in result.stderr  # an upper bound proves nothing: GK503 says it
    assert "error[GK503]" in result.stderr
    report = run_gkdsl("check", MCC / "Philosophers-PT-000005.pnml", "--semantics", "pt")
    assert report.stderr == ""  # 204,800 at most: within the default limit
    assert "before exploring: at most 204,800 markings by the P-invariant bounds" in report.stdout
