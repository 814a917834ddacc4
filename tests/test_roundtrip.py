"""The compiler reads its own PNML back, in both dialects, into the same net."""

from __future__ import annotations

from pathlib import Path

import pytest
from util import DATA, ROOT

from gkdsl.compile.emit import Format, render
from gkdsl.compile.pipeline import compile_spec
from gkdsl.net.model import Layer, Net
from gkdsl.net.pnml.read import read_pnml

SPECS = [(ROOT / "specs" / "goalkeeper.gk", None), (ROOT / "specs" / "goalkeeper.gk", "LeaveGoal"),
         *((p, None) for p in sorted((DATA / "golden").glob("*.gk")))]


def _structure(net: Net) -> tuple[object, ...]:
    """What both dialects carry: nodes, kinds, rates, markings, positions, arcs."""
    places = tuple((p.id, p.label, p.initial, p.capacity, p.position) for p in net.places)
    transitions = tuple((t.id, t.label, t.kind, t.rate, t.priority, t.server, t.position)
                        for t in net.transitions)
    return places, transitions, net.arcs


@pytest.mark.parametrize(("spec", "root"), SPECS, ids=lambda v: getattr(v, "stem", str(v)))
@pytest.mark.parametrize("fmt", [Format.PIPE, Format.PNML])
def test_round_trip(spec: Path, root: str | None, fmt: Format, tmp_path: Path,
                    monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    net = compile_spec(spec.relative_to(ROOT), root).net
    assert net is not None
    path = tmp_path / f"net{fmt.suffix}"
    path.write_text(render(net, fmt), encoding="utf-8")
    back = read_pnml(path)
    assert _structure(back) == _structure(net)
    if fmt is Format.PNML:  # the ISO file also keeps layers and spec positions
        assert [(p.layer, p.origin) for p in back.places] == [(p.layer, p.origin)
                                                              for p in net.places]
        assert [(t.layer, t.origin, t.decision) for t in back.transitions] == [
            (t.layer, t.origin, t.decision) for t in net.transitions]
    else:
        assert all(p.layer is Layer.EXTERNAL for p in back.places)
    # and writing what was read gives the same file again
    assert render(back, fmt) == path.read_text(encoding="utf-8")
