"""The nets read: measured from the written PIPE files with PIPE's geometry (geometry.py).

For every file `gkdsl compile specs/goalkeeper.gk --layers` writes for the three
roots: no arc passes over a node, no two arcs lie on top of each other, no
name covers another or a node, and there are no more crossings than a plain
layered (Sugiyama) layout of the same graph gives.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from geometry import (
    Drawing,
    arcs_over_nodes,
    crossings,
    overlapping_arcs,
    overlapping_labels,
    plain_layered,
    read_pipe,
)
from util import ROOT, run_gkdsl

from gkdsl.compile.emit import Format, render
from gkdsl.compile.layout.engine import layout
from gkdsl.compile.pipeline import ANALYSE, compile_spec
from gkdsl.net.model import Arc, Kind, Net, Place, Transition
from gkdsl.net.pnml.read import read_pnml

ROOTS = [[], ["--root", "LeaveGoal"], ["--root", "BallInterception"]]
FILES = ["", ".coordinator", ".executor", ".environment"]


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("pipe")
    for root in ROOTS:
        result = run_gkdsl("compile", "specs/goalkeeper.gk", *root, "--layers", "-o", out,
                           "--format", "pipe")
        assert result.returncode == 0, result.stderr
    return out


def _cases() -> list[str]:
    stems = ["goalkeeper", "goalkeeper.LeaveGoal", "goalkeeper.BallInterception"]
    return [f"{stem}{part}.pipe.xml" for stem in stems for part in FILES]


@pytest.fixture(scope="module", params=_cases())
def drawing(request: pytest.FixtureRequest, written: Path) -> Drawing:
    return read_pipe(written / request.param)


def test_no_arc_passes_over_a_node(drawing: Drawing) -> None:
    assert arcs_over_nodes(drawing) == 0


def test_no_two_arcs_overlap(drawing: Drawing) -> None:
    assert overlapping_arcs(drawing) == 0


def test_no_name_covers_a_name_or_a_node(drawing: Drawing) -> None:
    assert overlapping_labels(drawing) == 0


def test_no_more_crossings_than_a_plain_layered_layout(drawing: Drawing) -> None:
    assert crossings(drawing) <= crossings(plain_layered(drawing))


# -- the measures themselves catch what they should ------------------------------

def _tiny(points: tuple[tuple[float, float], ...] = ()) -> Net:
    places = (Place("A", "A", 1, position=(0.0, 0.0)), Place("B", "B", position=(200.0, 0.0)),
              Place("C", "C", position=(100.0, 0.0)))
    t = (Transition("T", "T", Kind.IMMEDIATE, 1.0, position=(100.0, 100.0)),)
    arcs = (Arc("A", "T", points=points), Arc("T", "B"), Arc("T", "C"))
    return Net("tiny", places, t, arcs)


def test_the_measures_see_a_bad_drawing(tmp_path: Path) -> None:
    path = tmp_path / "bad.pipe.xml"
    path.write_text(render(_tiny(), Format.PIPE), encoding="utf-8")
    bad = read_pipe(path)
    assert overlapping_labels(bad) > 0  # names at offset (0, 0) cover their nodes
    line = Net("line", (Place("A", "A", position=(0.0, 0.0)),
                        Place("B", "B", position=(200.0, 0.0)),
                        Place("C", "C", position=(300.0, 0.0))),
               (Transition("T", "T", Kind.IMMEDIATE, 1.0, position=(100.0, 0.0)),),
               (Arc("A", "T"), Arc("T", "C"), Arc("T", "B")))
    path.write_text(render(line, Format.PIPE), encoding="utf-8")
    drawn = read_pipe(path)
    assert arcs_over_nodes(drawn) == 1  # T -> C runs over B
    assert overlapping_arcs(drawn) == 1  # T -> C runs along T -> B


def test_a_route_through_arc_points_is_measured(tmp_path: Path) -> None:
    path = tmp_path / "bent.pipe.xml"
    path.write_text(render(_tiny(((15.0, 300.0), (115.0, 300.0))), Format.PIPE),
                    encoding="utf-8")
    arcpaths = ET.parse(path).getroot().findall("net/arc/arcpath")
    assert len(arcpaths) == 4  # the two ends, at the centres, and the two bends
    assert read_pipe(path).edges[0].points == ((15.0, 15.0), (15.0, 300.0), (115.0, 300.0),
                                               (115.0, 115.0))


# -- any net: deterministic, and a net from elsewhere is laid out plainly --------

def test_layout_is_a_function_of_the_net() -> None:
    net = compile_spec(ROOT / "specs" / "goalkeeper.gk", "BallInterception").net
    assert net is not None
    assert render(layout(net), Format.PIPE) == render(net, Format.PIPE)


def test_layout_changes_only_positions_name_offsets_and_arc_points() -> None:
    """engine.py makes each node anew with its constructor: no other field may be lost."""
    from dataclasses import replace

    net = compile_spec(ROOT / "specs" / "team.gk", passes=ANALYSE).net
    assert net is not None
    laid = layout(net)

    def bare(n: Place | Transition) -> Place | Transition:
        return replace(n, position=None, label_offset=(0.0, 0.0))

    assert [bare(n) for n in (*laid.places, *laid.transitions)] == \
        [bare(n) for n in (*net.places, *net.transitions)]
    assert [replace(a, points=()) for a in laid.arcs] == [replace(a, points=()) for a in net.arcs]
    assert all(n.position is not None for n in (*laid.places, *laid.transitions))


# small ones: the measures compare every pair of segments
@pytest.mark.parametrize("model", ["Philosophers-PT-000010", "DoubleExponent-PT-001",
                                   "ERK-PT-000001"])
def test_a_net_from_elsewhere_is_laid_out_readably(model: str, tmp_path: Path) -> None:
    """MCC nets carry no gkdsl layers: a plain layered layout, as readable."""
    net = layout(read_pnml(ROOT / "tests" / "data" / "mcc" / f"{model}.pnml"))
    path = tmp_path / "mcc.pipe.xml"
    path.write_text(render(net, Format.PIPE), encoding="utf-8")
    drawn = read_pipe(path)
    assert arcs_over_nodes(drawn) == 0 and overlapping_arcs(drawn) == 0
    assert overlapping_labels(drawn) == 0


# -- a team: each robot's plan in a band of rows of its own -------------------------

def _robot_of(label: str, robots: set[str]) -> str:
    """The robot a label names (task.R.N, action.R.N, predicate.[NOT_]R.N, R.Task...), or ""."""
    for kind in ("predicate.NOT_", "predicate.", "action.", "task."):
        if label.startswith(kind):
            label = label[len(kind):]
            break
    head, _, tail = label.partition(".")
    return head if head in robots and tail else ""


@pytest.mark.parametrize("spec", ["specs/team.gk", "tests/data/team/duo.gk"])
def test_each_robot_stands_in_rows_of_its_own(spec: str, tmp_path: Path) -> None:
    result = run_gkdsl("compile", spec, "-o", tmp_path, "--format", "pipe")
    assert result.returncode == 0, result.stderr
    (path,) = tmp_path.glob("*.pipe.xml")
    nodes = [(el.find("name/value").text or "",  # type: ignore[union-attr]
              float(el.find("graphics/position").get("y", "nan")))  # type: ignore[union-attr]
             for el in ET.parse(path).getroot().iter() if el.tag in ("place", "transition")]
    robots = {label.split(".")[1] for label, _ in nodes
              if label.startswith("task.") and label.count(".") >= 2}
    assert len(robots) >= 2
    spans: dict[str, tuple[float, float]] = {}
    for label, y in nodes:
        who = _robot_of(label, robots)
        low, high = spans.get(who, (y, y))
        spans[who] = (min(low, y), max(high, y + 30.0))  # a node is 30 px tall
    ordered = sorted((span, who) for who, span in spans.items() if who)
    for (a, first), (b, second) in zip(ordered, ordered[1:], strict=False):
        assert a[1] <= b[0], f"{first} {a} and {second} {b} share rows"
    assert spans[""][1] <= ordered[0][0][0], "the world's band is not above the robots'"
