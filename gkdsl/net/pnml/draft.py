"""The draft net both dialects fill: unique ids, places, transitions, arcs, then the Net."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from gkdsl.net.model import Arc, Net, Place, Transition
from gkdsl.net.pnml.values import bad, node_id_of
from gkdsl.net.pnml.xmltree import Element


class Ids:
    """Node and arc ids must be unique: PIPE silently merges duplicates, gkdsl refuses.

    Net and page ids are left out: tools reuse the net id for the page, harmlessly.
    """

    def __init__(self) -> None:
        self._seen: dict[str, Element] = {}

    def claim(self, node: Element) -> str:
        node_id = node_id_of(node)
        first = self._seen.get(node_id)
        if first is not None:
            raise bad(f"duplicate id '{node_id}' (first used on line {first.span.line})", node)
        self._seen[node_id] = node
        return node_id


@dataclass
class Draft:
    """What both dialects collect before the net is assembled."""

    places: list[Place] = field(default_factory=list)
    transitions: list[Transition] = field(default_factory=list)
    # (source id, target id, weight, inhibitor, element) as written, resolved at the end
    arcs: list[tuple[str, str, int, bool, Element]] = field(default_factory=list)
    bends: dict[int, tuple[tuple[float, float], ...]] = field(default_factory=dict)  # by arc
    aliases: dict[str, tuple[str, Element]] = field(default_factory=dict)  # reference nodes

    def keep_bends(self, bends: tuple[tuple[float, float], ...]) -> None:
        """The bend points of the arc appended last."""
        if bends:
            self.bends[len(self.arcs) - 1] = bends

    def resolve(self, node_id: str) -> str:
        seen: set[str] = set()
        while node_id in self.aliases and node_id not in seen:
            seen.add(node_id)
            node_id = self.aliases[node_id][0]
        return node_id

    def net(self, name: str, dialect: str, file: str) -> Net:
        places = {p.id for p in self.places}
        transitions = {t.id for t in self.transitions}
        for alias, (target, element) in self.aliases.items():
            if self.resolve(alias) not in places | transitions:
                raise bad(f"reference '{alias}' points at unknown node '{target}'", element)
        arcs = tuple(replace(self._arc(a, places, transitions), points=self.bends.get(i, ()))
                     for i, a in enumerate(self.arcs))
        return Net(
            name,
            tuple(self.places),
            tuple(self.transitions),
            arcs,
            (("dialect", dialect), ("source", file)),
        )

    def _arc(
        self, arc: tuple[str, str, int, bool, Element], places: set[str], transitions: set[str]
    ) -> Arc:
        source, target, weight, inhibitor, element = arc
        source, target = self.resolve(source), self.resolve(target)
        for end, node in (("source", source), ("target", target)):
            if node not in places and node not in transitions:
                raise bad(f"arc {end} '{node}' is not a place or transition of the net", element)
        if (source in places) == (target in places):
            kind = "places" if source in places else "transitions"
            raise bad(f"arc joins two {kind} ('{source}' -> '{target}')", element)
        if inhibitor and source not in places:
            raise bad("an inhibitor arc must go from a place to a transition", element)
        return Arc(source, target, weight, inhibitor)
