"""Load the Model Checking Contest nets for the state-space tests and benchmarks.

The project's PNML reader (``gkdsl.net.pnml.read.read_pnml``) is used when it is
there; until then a minimal reader of ISO PNML P/T nets stands in. It knows
only what the MCC P/T files use: places with an initial marking, transitions,
and arcs with an optional weight, all on pages of one net.
"""

from __future__ import annotations

import csv
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from gkdsl.net.model import Arc, Kind, Net, Place, Transition

MCC_DIR = Path(__file__).parent / "data" / "mcc"


def _local(tag: str) -> str:
    """The tag without its XML namespace: PNML files differ in the one they declare."""
    return tag.rsplit("}", 1)[-1]


def _text_of(element: ET.Element, child: str) -> str | None:
    for sub in element:
        if _local(sub.tag) == child:
            for leaf in sub:
                if _local(leaf.tag) == "text" and leaf.text is not None:
                    return leaf.text.strip()
    return None


def _minimal_read(path: Path) -> Net:
    root = ET.parse(path).getroot()
    net_el = next(e for e in root.iter() if _local(e.tag) == "net")
    places: list[Place] = []
    transitions: list[Transition] = []
    arcs: list[Arc] = []
    for el in net_el.iter():
        kind = _local(el.tag)
        ident = el.get("id", "")
        if kind == "place":
            label = _text_of(el, "name") or ident
            places.append(Place(ident, label, int(_text_of(el, "initialMarking") or 0)))
        elif kind == "transition":
            label = _text_of(el, "name") or ident
            transitions.append(Transition(ident, label, Kind.EXPONENTIAL, 1.0))
        elif kind == "arc":
            weight = int(_text_of(el, "inscription") or 1)
            arcs.append(Arc(el.get("source", ""), el.get("target", ""), weight))
    return Net(net_el.get("id", path.stem), tuple(places), tuple(transitions), tuple(arcs))


def load(path: Path) -> Net:
    """The net in ``path``, read by the project's reader when it exists."""
    try:
        from gkdsl.net.pnml.read import read_pnml  # type: ignore[import-not-found,unused-ignore]
    except ImportError:
        return _minimal_read(path)
    net: Net = read_pnml(path)
    return net


@dataclass(frozen=True)
class Expected:
    model: str
    states: int
    rg_edges: int
    max_token_in_place: int
    max_token_per_marking: int
    deadlock: bool  # ReachabilityDeadlock: some reachable marking enables nothing


def expected() -> list[Expected]:
    """The contest's figures for every net in tests/data/mcc/expected.csv."""
    with (MCC_DIR / "expected.csv").open(newline="") as f:
        rows: list[dict[str, Any]] = list(csv.DictReader(f))
    return [
        Expected(
            r["model"],
            int(r["states"]),
            int(r["rg_edges"]),
            int(r["max_token_in_place"]),
            int(r["max_token_per_marking"]),
            r["ReachabilityDeadlock"].strip().upper() == "TRUE",
        )
        for r in rows
    ]
