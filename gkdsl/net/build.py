"""A small mutable helper the layer passes use to assemble one immutable Net.

Nodes are keyed by label (the merge fuses equal labels), ids are derived from
labels so that they read well in PIPE, and arcs are deduplicated. Insertion
order is kept: it is the order of the output files.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from gkdsl.net.model import Arc, Kind, Layer, Net, Origin, Place, Transition

_ID_UNSAFE = re.compile(r"[^A-Za-z0-9_.\-]")


def safe_id(text: str) -> str:
    """An id valid as an XML NCName and readable in PIPE."""
    cleaned = _ID_UNSAFE.sub("_", text)
    return cleaned if cleaned and (cleaned[0].isalpha() or cleaned[0] == "_") else f"_{cleaned}"


def predicate_label(name: str, positive: bool) -> str:
    return f"predicate.{name}" if positive else f"predicate.NOT_{name}"


def predicate_id(name: str, positive: bool) -> str:
    return name if positive else f"NOT_{name}"


@dataclass
class NetBuilder:
    name: str
    layer: Layer
    places: dict[str, Place] = field(default_factory=dict)  # by label
    transitions: dict[str, Transition] = field(default_factory=dict)  # by label
    arcs: dict[tuple[str, str], Arc] = field(default_factory=dict)
    initial_marking: dict[str, int] = field(default_factory=dict)  # by label
    # Positive place label of each exclusive-group member -> its group: at most one
    # member of a group is marked.
    group_of_label: dict[str, str] = field(default_factory=dict)
    # Priority of the immediate transitions built here: a team's robots move in turn
    # (docs/semantics.md, "Teams"); 1 everywhere else.
    priority: int = 1
    _ids: set[str] = field(default_factory=set)
    label_of: dict[str, str] = field(default_factory=dict)  # place id -> label

    def _fresh_id(self, wanted: str) -> str:
        base = safe_id(wanted)
        candidate, n = base, 2
        while candidate in self._ids:
            candidate, n = f"{base}_{n}", n + 1
        self._ids.add(candidate)
        return candidate

    def fresh_label(self, wanted: str) -> str:
        """A label not used yet by any place or transition of this net."""
        candidate, n = wanted, 2
        while candidate in self.places or candidate in self.transitions:
            candidate, n = f"{wanted}#{n}", n + 1  # '#' is never part of a spec name
        return candidate

    def place(self, label: str, wanted_id: str | None = None, initial: int = 0,
              origin: Origin | None = None) -> str:
        """The id of the place with this label, created on first use."""
        existing = self.places.get(label)
        if existing is not None:
            return existing.id
        pid = self._fresh_id(wanted_id or label)
        self.places[label] = Place(pid, label, initial, self.layer, origin)
        self.label_of[pid] = label
        return pid

    def transition(self, label: str, kind: Kind, rate: float, origin: Origin,
                   wanted_id: str | None = None,
                   decision: tuple[str, str] | None = None) -> str:
        label = self.fresh_label(label)
        tid = self._fresh_id(wanted_id or label)
        priority = self.priority if kind is Kind.IMMEDIATE else 1
        self.transitions[label] = Transition(tid, label, kind, rate, priority, layer=self.layer,
                                             origin=origin, decision=decision)
        return tid

    def arc(self, source: str, target: str) -> None:
        self.arcs.setdefault((source, target), Arc(source, target))

    def connect(self, transition: str, takes: Sequence[str], gives: Sequence[str]) -> None:
        """Arcs from every place in ``takes`` and to every place in ``gives``.

        Sequences, not sets: arc order is output order and must not depend on
        string hashing.
        """
        for p in dict.fromkeys(takes):
            self.arc(p, transition)
        for p in dict.fromkeys(gives):
            self.arc(transition, p)

    def build(self) -> Net:
        return Net(self.name, tuple(self.places.values()), tuple(self.transitions.values()),
                   tuple(self.arcs.values()))
