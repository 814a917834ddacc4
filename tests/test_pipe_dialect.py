"""The PIPE file follows every rule of PIPE 5's reader (see docs/pipe.md).

Each assertion is one fact about PIPE 5's JAXB reader: what it needs, and
what it silently gets wrong when it is missing.
"""

from __future__ import annotations

import os
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from util import ROOT, run_gkdsl

GOALKEEPER, TEAM = "specs/goalkeeper.gk", "specs/team.gk"
TARGETS = [[GOALKEEPER], [GOALKEEPER, "--root", "LeaveGoal"],
           [GOALKEEPER, "--root", "BallInterception"], [TEAM]]


@pytest.fixture(scope="module", params=TARGETS,
                ids=lambda t: " ".join(t[1:]) or ("team" if t[0] == TEAM else "GKTask"))
def pipe_file(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("pipe")
    result = run_gkdsl("compile", *request.param, "-o", out, "--format", "pipe")
    assert result.returncode == 0, result.stderr
    (path,) = out.glob("*.pipe.xml")
    return path


def _value(elem: ET.Element, child: str) -> str:
    node = elem.find(f"{child}/value")
    assert node is not None and node.text is not None, f"{elem.get('id')}: no {child}/value"
    return node.text


def test_root_has_no_namespace_and_one_pt_net(pipe_file: Path) -> None:
    text = pipe_file.read_text(encoding="utf-8")
    assert "xmlns" not in text  # fatal for PIPE 5
    root = ET.fromstring(text)
    assert root.tag == "pnml"
    nets = root.findall("net")
    assert len(nets) == 1 and nets[0].get("type") == "P/T net"


def test_children_in_the_order_pipe_resolves_references(pipe_file: Path) -> None:
    net = ET.parse(pipe_file).getroot().find("net")
    assert net is not None
    order = {"token": 0, "labels": 1, "definition": 2, "place": 3, "transition": 4, "arc": 5}
    ranks = [order[child.tag] for child in net]
    assert ranks == sorted(ranks)


def test_token_class_with_integer_colours(pipe_file: Path) -> None:
    net = ET.parse(pipe_file).getroot().find("net")
    assert net is not None
    token = net.find("token")
    assert token is not None and token.get("id") == "Default" and token.get("enabled") == "true"
    for colour in ("red", "green", "blue"):
        assert int(token.get(colour, "x")) == 0


def test_places(pipe_file: Path) -> None:
    net = ET.parse(pipe_file).getroot().find("net")
    assert net is not None
    for place in net.findall("place"):
        pos = place.find("graphics/position")
        assert pos is not None, "a place without a position fails to import"
        float(pos.get("x", "x")), float(pos.get("y", "x"))
        assert _value(place, "name")
        marking = _value(place, "initialMarking")  # <text> would silently give 0 tokens
        token, count = marking.split(",")
        assert token == "Default" and int(count) >= 0
        assert int(_value(place, "capacity")) == 0


def test_transitions(pipe_file: Path) -> None:
    net = ET.parse(pipe_file).getroot().find("net")
    assert net is not None
    for t in net.findall("transition"):
        assert t.find("graphics/position") is not None
        assert _value(t, "name")
        timed = _value(t, "timed")  # a missing <timed> silently makes it immediate
        assert timed in ("true", "false")
        assert float(_value(t, "rate")) > 0  # for immediate ones the rate IS the weight
        assert t.find("weight") is None  # ignored by PIPE: never rely on it
        assert _value(t, "infiniteServer") == "false"  # ignored by PIPE's CTMC builder
        assert int(_value(t, "priority")) >= 1
        assert int(_value(t, "orientation")) == 0


def test_arcs_reference_declared_nodes_with_inscriptions(pipe_file: Path) -> None:
    net = ET.parse(pipe_file).getroot().find("net")
    assert net is not None
    ids = [e.get("id") for e in net if e.tag in ("place", "transition")]
    assert len(ids) == len(set(ids)), "PIPE silently merges duplicate ids"
    known = set(ids)
    arc_ids = []
    for arc in net.findall("arc"):
        assert arc.get("source") in known and arc.get("target") in known
        token, weight = _value(arc, "inscription").split(",")  # missing: an empty weight
        assert token == "Default" and int(weight) >= 1
        kind = arc.find("type")
        assert kind is not None and kind.get("value") in ("normal", "inhibitor")
        arc_ids.append(arc.get("id"))
    assert len(arc_ids) == len(set(arc_ids))


def test_ids_read_well(pipe_file: Path) -> None:
    """PIPE labels nodes by id: predicates appear under their own names."""
    net = ET.parse(pipe_file).getroot().find("net")
    assert net is not None
    ids = {p.get("id") for p in net.findall("place")}
    if pipe_file.name.startswith("team"):  # a team's: each robot's own, the world's plain
        assert {"Keeper.GKInGoal", "NOT_Keeper.GKInGoal", "action.Keeper.CatchBall",
                "task.Keeper.LeaveGoal", "Back.DefHasBall", "BallStopped"} <= ids
        return
    assert {"GKInGoal", "NOT_GKInGoal", "action.CatchBall", "task.LeaveGoal"} <= ids


@pytest.mark.skipif(not os.environ.get("GKDSL_PIPE_READ"),
                    reason="set GKDSL_PIPE_READ to a PIPE 5 reader command to run")
@pytest.mark.parametrize("root", TARGETS,
                         ids=lambda t: " ".join(t[1:]) or ("team" if t[0] == TEAM else "GKTask"))
def test_pipe_5_reader_loads_it(root: list[str], tmp_path: Path) -> None:
    """With PIPE 5 built beside the project, its own reader loads every file, the full
    net's and each layer's, with the right counts and every arc's bend points."""
    result = run_gkdsl("compile", *root, "-o", tmp_path, "--format", "pipe", "--layers")
    assert result.returncode == 0, result.stderr
    files = sorted(tmp_path.glob("*.pipe.xml"))
    # the full net and its layers: three for one robot; the world and two per robot of a team
    assert len(files) == (1 + 1 + 2 * 2 if root[0] == TEAM else 1 + 3)
    for path in files:
        _pipe_5_reads(path)


def _pipe_5_reads(pipe_file: Path) -> None:
    result = subprocess.run([os.environ["GKDSL_PIPE_READ"], str(pipe_file)],
                            capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert result.returncode == 0, result.stdout + result.stderr
    net = ET.parse(pipe_file).getroot().find("net")
    assert net is not None
    assert f"places: {len(net.findall('place'))}" in result.stdout
    assert f"transitions: {len(net.findall('transition'))}" in result.stdout
    assert f"arcs: {len(net.findall('arc'))}" in result.stdout
    # PIPE keeps every <arcpath> but the first and the last, which are the arc's ends
    read = {}
    for line in result.stdout.splitlines():
        if line.startswith("arcpoints "):
            arc_id, count = line.removeprefix("arcpoints ").rsplit(" ", 1)
            read[arc_id] = int(count)
    written = {a.get("id"): max(len(a.findall("arcpath")) - 2, 0) for a in net.findall("arc")}
    assert any(written.values()), f"{pipe_file.name}: no arc bends"
    assert {k: v for k, v in read.items() if v} == {k: v for k, v in written.items() if v}
