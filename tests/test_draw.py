"""gkdsl draw: valid SVG for every root and layer and for a PNML file from elsewhere,
drawn where the PIPE file puts the nodes and along its arc routes."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from geometry import read_pipe
from util import ROOT, run_gkdsl

from gkdsl.net.pnml.read import read_pnml

SVG = "{http://www.w3.org/2000/svg}"
ROOTS = [[], ["--root", "LeaveGoal"], ["--root", "BallInterception"]]
LAYERS = [[], ["--layer", "environment"], ["--layer", "executor"], ["--layer", "coordinator"]]


def _draw(tmp_path: Path, *args: str | Path) -> ET.Element:
    out = tmp_path / "net.svg"
    result = run_gkdsl("draw", *args, "-o", out)
    assert result.returncode == 0, result.stderr
    root = ET.parse(out).getroot()
    assert root.tag == f"{SVG}svg"
    return root


def _shapes(svg: ET.Element) -> tuple[list[tuple[float, float]], int, int]:
    places = [(float(c.get("cx", "0")), float(c.get("cy", "0")))
              for c in svg.iter(f"{SVG}circle") if c.get("r") == "15"]
    bars = [r for r in svg.iter(f"{SVG}rect") if r.get("width") == "10"]
    lines = list(svg.iter(f"{SVG}polyline"))
    return places, len(bars), len(lines)


@pytest.mark.parametrize("root", ROOTS, ids=lambda r: " ".join(r) or "GKTask")
@pytest.mark.parametrize("layer", LAYERS, ids=lambda lay: " ".join(lay) or "full")
def test_draw_matches_the_pipe_file(root: list[str], layer: list[str], tmp_path: Path) -> None:
    svg = _draw(tmp_path, "specs/goalkeeper.gk", *root, *layer)
    result = run_gkdsl("compile", "specs/goalkeeper.gk", *root, "--layers", "-o", tmp_path,
                       "--format", "pipe")
    assert result.returncode == 0, result.stderr
    stem = "goalkeeper" + (f".{root[1]}" if root else "") + (f".{layer[1]}" if layer else "")
    pipe = read_pipe(tmp_path / f"{stem}.pipe.xml")
    places, bars, lines = _shapes(svg)
    assert sorted(places) == sorted(n.centre for n in pipe.nodes.values() if n.place)
    assert bars == sum(1 for n in pipe.nodes.values() if not n.place)
    assert lines == len(pipe.edges)


def test_draw_marks_tokens_weights_and_kinds(tmp_path: Path) -> None:
    svg = _draw(tmp_path, "specs/goalkeeper.gk", "--root", "LeaveGoal", "--layer", "coordinator")
    texts = [t.text or "" for t in svg.iter(f"{SVG}text")]
    assert "T1: w=0.5" in texts and "T2: w=0.5" in texts  # the choice point's options
    tokens = [c for c in svg.iter(f"{SVG}circle") if c.get("r") == "3"]
    assert len(tokens) >= 2  # task.LeaveGoal and LeaveGoal.begin are marked
    fills = {r.get("fill") for r in svg.iter(f"{SVG}rect") if r.get("width") == "10"}
    assert fills == {"black"}  # the coordinator's transitions are all immediate
    svg = _draw(tmp_path, "specs/goalkeeper.gk", "--layer", "environment")
    fills = {r.get("fill") for r in svg.iter(f"{SVG}rect") if r.get("width") == "10"}
    assert fills == {"white"}  # events are timed


def test_draw_a_net_from_elsewhere(tmp_path: Path) -> None:
    mcc = ROOT / "tests" / "data" / "mcc" / "Philosophers-PT-000005.pnml"
    svg = _draw(tmp_path, mcc)
    places, bars, lines = _shapes(svg)
    net = read_pnml(mcc)
    assert (len(places), bars, lines) == (len(net.places), len(net.transitions), len(net.arcs))
    first = (tmp_path / "net.svg").read_bytes()
    _draw(tmp_path, ROOT / "tests" / "data" / "mcc" / "Philosophers-PT-000005.pnml")
    assert (tmp_path / "net.svg").read_bytes() == first  # byte-identical run to run


def test_draw_refuses_a_layer_of_a_pnml_file(tmp_path: Path) -> None:
    result = run_gkdsl("draw", ROOT / "tests" / "data" / "mcc" / "Philosophers-PT-000005.pnml",
                       "--layer", "executor", "-o", tmp_path / "x.svg")
    assert result.returncode == 2
    assert "error[GK004]: --layer applies to .gk specs" in result.stderr
    assert "Traceback" not in result.stderr and not (tmp_path / "x.svg").exists()
