"""PIPE's dialect, read as PIPE 5 reads it (the facts are in the project's ``pipe-pnml.md`` notes).

A missing ``<timed>`` means immediate, the ``<rate>`` of an immediate transition
is its weight, and a rate ``#(P)*r`` on a transition whose single input place is
``P`` is an infinite-server rate ``r``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from gkdsl.net.model import Kind, Net, Place, Server, Transition
from gkdsl.net.pnml.draft import Draft, Ids
from gkdsl.net.pnml.values import (
    MAX_COUNT,
    NUM,
    NUMBER,
    arc_ends,
    bad,
    boolean,
    name_offset,
    natural,
    pipe_bends,
    position_of,
    rate_of,
    shown,
    within_capacity,
)
from gkdsl.net.pnml.xmltree import Element

_PLACE_COUNT = r"#\(\s*(?P<place>[^()]+?)\s*\)"
_MARKING_DEPENDENT = (
    re.compile(rf"{_PLACE_COUNT}\s*\*\s*(?P<factor>{NUM})"),
    re.compile(rf"(?P<factor>{NUM})\s*\*\s*{_PLACE_COUNT}"),
    re.compile(_PLACE_COUNT),  # "#(P)" alone: rate 1 per token
)


@dataclass(frozen=True)
class _Functional:
    """A rate ``#(place) * factor`` awaiting the check that place is the only input."""

    place: str
    factor: float
    element: Element


def _pipe_value(node: Element, tag: str) -> tuple[str, Element] | None:
    """The ``<tag><value>..</value></tag>`` of a PIPE node, if it is there."""
    annotation = node.child(tag)
    if annotation is None:
        return None
    value = annotation.child("value")
    if value is None:
        if annotation.child("text") is not None:
            # PIPE reads <text> here as nothing (0 tokens, no weight): say so, do not guess.
            raise bad(f"<{tag}> holds <text>; PIPE files write <value>", annotation)
        return None
    return value.text, value


class _TokenCounts:
    """Reads PIPE's ``Default,1`` token lists; only the one black token class is supported."""

    def __init__(self, net: Element) -> None:
        declared = [
            t.attrs.get("id", "").strip()
            for t in net.all("token")
            if t.attrs.get("enabled", "true").strip().lower() != "false"
        ]
        self._declared = set(declared)
        if not declared or "Default" in declared:
            self._black = "Default"
        else:
            self._black = declared[0]

    def count(self, text: str, element: Element, what: str, *, positive: bool = False) -> int:
        items = [item.strip() for item in text.split(",")]
        if len(items) == 1:
            return natural(items[0], element, what, positive=positive)
        if len(items) % 2:
            raise bad(f"{what} '{text}' is not a list of token class and count", element)
        total = 0
        for token, number in zip(items[::2], items[1::2], strict=True):
            value = natural(number, element, what)
            if token == self._black:
                total += value
                if total > MAX_COUNT:
                    raise bad(f"{what} '{shown(text)}' is too large: gkdsl counts up to "
                              "2**62 - 1", element)
            elif value and token in self._declared:
                raise bad(
                    f"{what} uses token class '{token}': coloured nets are not supported", element
                )
            elif value:
                raise bad(f"{what} uses undeclared token class '{token}'", element)
        if positive and total == 0:
            raise bad(f"{what} must be at least 1, not 0", element)
        return total


def read_pipe(net: Element, file: str) -> Net:
    draft = Draft()
    ids = Ids()
    tokens = _TokenCounts(net)
    definitions = _pipe_definitions(net)
    functional: dict[str, _Functional] = {}
    for node in net.children:
        if node.tag == "place":
            draft.places.append(_pipe_place(node, ids.claim(node), tokens))
        elif node.tag == "transition":
            transition, dependent = _pipe_transition(node, ids.claim(node), definitions)
            draft.transitions.append(transition)
            if dependent is not None:
                functional[transition.id] = dependent
        elif node.tag == "arc":
            draft.arcs.append(_pipe_arc(node, ids.claim(node), tokens))
            draft.keep_bends(pipe_bends(node))
    result = draft.net(net.attrs.get("id", "").strip() or Path(file).stem, "pipe", file)
    return _apply_functional(result, functional)


def _pipe_definitions(net: Element) -> dict[str, str]:
    """Rate parameters (``<definition id expression>``) that a ``<rate>`` may name."""
    found: dict[str, str] = {}
    for definition in net.all("definition"):
        expression = definition.attrs.get("expression", "").strip()
        for key in ("id", "name"):
            if definition.attrs.get(key):
                found.setdefault(definition.attrs[key].strip(), expression)
    return found


def _pipe_place(node: Element, node_id: str, tokens: _TokenCounts) -> Place:
    name = _pipe_value(node, "name")
    marking = _pipe_value(node, "initialMarking")
    capacity = _pipe_value(node, "capacity")
    initial = tokens.count(marking[0], marking[1], "initial marking") if marking else 0
    limit = natural(capacity[0], capacity[1], "capacity") if capacity else 0
    within_capacity(initial, limit, marking[1] if marking else node)
    return Place(
        id=node_id,
        label=name[0] if name and name[0] else node_id,
        initial=initial,
        position=position_of(node),
        label_offset=name_offset(node),
        capacity=limit,
    )


def _pipe_transition(
    node: Element, node_id: str, definitions: dict[str, str]
) -> tuple[Transition, _Functional | None]:
    name = _pipe_value(node, "name")
    timed = _pipe_value(node, "timed")
    # PIPE makes a transition without <timed> immediate; so does gkdsl, to read the same net.
    kind = Kind.EXPONENTIAL if timed and boolean(*timed, "timed") else Kind.IMMEDIATE
    infinite = _pipe_value(node, "infiniteServer")
    server = (
        Server.INFINITE if infinite and boolean(*infinite, "infiniteServer") else Server.SINGLE
    )
    priority = _pipe_value(node, "priority")
    rate, dependent = _pipe_rate(node, kind, definitions)
    if dependent is not None:
        server = Server.INFINITE
    transition = Transition(
        id=node_id,
        label=name[0] if name and name[0] else node_id,
        kind=kind,
        rate=rate,
        priority=natural(priority[0], priority[1], "priority") if priority else 1,
        server=server if kind is Kind.EXPONENTIAL else Server.SINGLE,
        position=position_of(node),
        label_offset=name_offset(node),
    )
    return transition, dependent


def _pipe_rate(
    node: Element, kind: Kind, definitions: dict[str, str]
) -> tuple[float, _Functional | None]:
    found = _pipe_value(node, "rate")
    if found is None or not found[0]:
        return 1.0, None  # PIPE's default rate
    text, element = found
    text = definitions.get(text, text)
    what = "weight" if kind is Kind.IMMEDIATE else "rate"
    if NUMBER.fullmatch(text):
        return rate_of(text, element, what), None
    match = next((m for p in _MARKING_DEPENDENT if (m := p.fullmatch(text))), None)
    if match is not None:
        if kind is Kind.IMMEDIATE:
            raise bad(
                f"marking-dependent weight '{text}' of an immediate transition is not supported",
                element,
            )
        factor = rate_of(match.groupdict().get("factor") or "1", element, what)
        return factor, _Functional(match["place"], factor, element)
    raise bad(
        f"rate expression '{text}' is not supported: gkdsl reads numbers and "
        "#(P)*r where P is the transition's single input place",
        element,
    )


def _apply_functional(net: Net, functional: dict[str, _Functional]) -> Net:
    """Check each ``#(P)*r`` rate: it means infinite server only if P is the one input."""
    for transition_id, dependent in functional.items():
        inputs = [a for a in net.arcs if a.target == transition_id and not a.inhibitor]
        place = _place_named(net, dependent.place)
        if place is None:
            raise bad(f"rate names unknown place '{dependent.place}'", dependent.element)
        if {a.source for a in inputs} != {place} or sum(a.weight for a in inputs) != 1:
            # With other inputs, or weight w > 1, M(P)*r is not the enabling degree times r.
            raise bad(
                f"rate #({dependent.place})*r is supported only when "
                f"'{dependent.place}' is the transition's single input place, with "
                "weight 1",
                dependent.element,
            )
    return net


def _place_named(net: Net, name: str) -> str | None:
    if name in net.place_index:
        return name
    return next((p.id for p in net.places if p.label == name), None)


def _pipe_arc(
    node: Element, node_id: str, tokens: _TokenCounts
) -> tuple[str, str, int, bool, Element]:
    source, target = arc_ends(node)
    inscription = _pipe_value(node, "inscription")
    # PIPE 5 makes a missing inscription an empty weight (a dead arc); the weight 1 of
    # older PIPE and of ISO PNML is the likelier intent.
    weight = (
        tokens.count(inscription[0], inscription[1], "arc weight", positive=True)
        if inscription
        else 1
    )
    arc_type = node.child("type")
    kind = arc_type.attrs.get("value", "normal").strip() if arc_type is not None else "normal"
    if kind not in ("normal", "inhibitor"):
        assert arc_type is not None
        raise bad(f"arc type '{kind}' is not supported (normal or inhibitor)", arc_type)
    return source, target, weight, kind == "inhibitor", node
