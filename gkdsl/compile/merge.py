"""Pass 5: layer nets -> the single full net, by fusing equal labels.

Places with the same label are one place (their initial markings must agree);
transitions with the same label are one transition (their kind, rate and
priority must agree). Any disagreement is a GK501 clash, reported with the
spec positions of both sides.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import TypeVar

from gkdsl.net.model import Arc, Net, Place, Transition
from gkdsl.source.diagnostics import Diagnostic, GkError

N = TypeVar("N", Place, Transition)


def _clash(what: str, label: str, first: Place | Transition, second: Place | Transition,
           detail: str) -> Diagnostic:
    span = second.origin.span if second.origin else None
    notes = [f"the other one: {first.origin.span}"] if first.origin and first.origin.span else []
    return Diagnostic("GK501", f"cannot merge {what} '{label}': {detail}", span, tuple(notes))


def _transition_clash(a: Transition, b: Transition) -> str | None:
    if a.kind != b.kind:
        return f"{a.kind.value} in {a.layer.value}, {b.kind.value} in {b.layer.value}"
    if a.rate != b.rate:
        word = "weight" if a.immediate else "rate"
        return f"{word} {a.rate:g} in {a.layer.value}, {b.rate:g} in {b.layer.value}"
    if a.priority != b.priority or a.server != b.server:
        return "different priority or server semantics"
    return None


def merge(nets: Sequence[Net], name: str) -> Net:
    """Fuse ``nets`` by label, keeping first-seen order and ids."""
    places: dict[str, Place] = {}
    transitions: dict[str, Transition] = {}
    arcs: dict[tuple[str, str], Arc] = {}
    used_ids: set[str] = set()
    problems: list[Diagnostic] = []
    for net in nets:
        rename: dict[str, str] = {}
        for p in net.places:
            kept = places.get(p.label)
            if kept is None:
                kept = places[p.label] = _unique(p, used_ids)
            elif kept.initial != p.initial:
                problems.append(_clash("place", p.label, kept, p,
                                       f"initial marking {kept.initial} vs {p.initial}"))
            rename[p.id] = kept.id
        for t in net.transitions:
            kept_t = transitions.get(t.label)
            if kept_t is None:
                kept_t = transitions[t.label] = _unique(t, used_ids)
            else:
                detail = _transition_clash(kept_t, t)
                if detail:
                    problems.append(_clash("transition", t.label, kept_t, t, detail))
            rename[t.id] = kept_t.id
        for arc in net.arcs:
            fused = Arc(rename[arc.source], rename[arc.target], arc.weight, arc.inhibitor,
                        arc.points)  # not replace(): 20,000 arcs in a large net
            key = (fused.source, fused.target)
            if key in arcs and arcs[key] != fused:
                problems.append(Diagnostic("GK501", f"cannot merge arc {key[0]} -> {key[1]}: "
                                           "different weights or types in two layers"))
            arcs.setdefault(key, fused)
    if problems:
        raise GkError(*problems)
    return Net(name, tuple(places.values()), tuple(transitions.values()), tuple(arcs.values()))


def _unique(node: N, used: set[str]) -> N:
    """Ids must be unique across places and transitions of the merged net."""
    candidate, n = node.id, 2
    while candidate in used:
        candidate, n = f"{node.id}_{n}", n + 1
    used.add(candidate)
    return node if candidate == node.id else replace(node, id=candidate)
