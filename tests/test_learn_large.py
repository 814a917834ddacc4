"""gkdsl learn on large MDPs: the legs between decisions solved a block of columns
at a time (bounded memory), and a JSON report that lists a capped sample of the
decision markings instead of all of them."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from util import DATA, ROOT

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
