"""gkdsl learn on large MDPs: the legs between decisions solved a block of columns
at a time (bounded memory), and a JSON report that lists a capped sample of the
decision markings instead of all of them."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from util import DATA, ROOT, run_gkdsl

import gkdsl.analysis.learning.mdp as mdp_module
from gkdsl.analysis.learning.mdp import DecisionMDP
from gkdsl.analysis.learning.unit import unit_mdp
from gkdsl.compile.pipeline import ANALYSE, compile_spec

GOALKEEPER = ROOT / "specs" / "goalkeeper.gk"
DUO = DATA / "team" / "duo.gk"

_FIELDS = ("next_state", "end", "reward", "spec_policy", "start_state", "start_end")


def _mdp(path: Path, root: str | None) -> DecisionMDP:
    return unit_mdp(compile_spec(path, root, passes=ANALYSE))[0]


@pytest.mark.parametrize(("path", "root"), [(GOALKEEPER, "BallInterception"), (DUO, None)])
def test_legs_solved_in_blocks_are_the_legs_solved_at_once(
        path: Path, root: str | None, monkeypatch: pytest.MonkeyPatch) -> None:
    whole = _mdp(path, root)
    # these MDPs are small: their columns fit one block, as before blocks existed
    inner = whole.markings["between_decisions"]
    assert inner * (whole.size + 5) <= mdp_module._BLOCK_NUMBERS
    monkeypatch.setattr(mdp_module, "_BLOCK_NUMBERS", 3 * inner)  # 3 columns a block
    blocks = _mdp(path, root)
    for name in _FIELDS:
        a, b = np.asarray(getattr(whole, name)), np.asarray(getattr(blocks, name))
        assert a.shape == b.shape, name
        # the same sums, but a triangular solve of 3 right-hand sides may round
        # differently from one of all of them
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-15, err_msg=name)
        assert np.array_equal(a > 0, b > 0), name  # the same support: no stray mass
    assert blocks.start_reward == pytest.approx(whole.start_reward, abs=1e-12)


def test_list_markings_caps_the_json_tables() -> None:
    args = ["learn", GOALKEEPER, "--root", "BallInterception", "--episodes", "2000",
            "--repeats", "1", "--runs", "0", "--format", "json"]
    full = run_gkdsl(*args)
    capped = run_gkdsl(*args, "--list-markings", "5")
    assert full.returncode == 0 and capped.returncode == 0, full.stderr + capped.stderr
    a, b = json.loads(full.stdout), json.loads(capped.stdout)
    assert "listed" not in a and len(a["policy"]) == a["markings"]["decision"] > 5
    assert b["listed"]["policy"] == len(b["policy"]) == 5
    assert b["listed"]["of"] == a["markings"]["decision"]
    # the most visited markings under the learned policy, and the same entries
    visits = sorted((p["visits_learned"] for p in a["policy"]), reverse=True)[:5]
    assert [p["visits_learned"] for p in b["policy"]] == visits
    by_state = {p["state"]: p for p in a["policy"]}
    assert all(by_state[p["state"]] == p for p in b["policy"])
    differing = a["gap"]["states_differing"]
    assert len(b["gap"]["states_differing"]) == min(5, len(differing))
    # everything else is the full report's
    for key in ("weights", "before", "after", "optimal", "written", "markings"):
        assert a[key] == b[key], key
    assert {k: v for k, v in a["gap"].items() if k != "states_differing"} == \
        {k: v for k, v in b["gap"].items() if k != "states_differing"}
    text = run_gkdsl("learn", GOALKEEPER, "--list-markings", "0")
    assert text.returncode == 2 and "error[GK004]" in text.stderr
