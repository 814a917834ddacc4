"""The ISO/IEC 15909-2 dialect: P/T nets on (nested) pages, with gkdsl's own toolspecific data.

ISO files may carry gkdsl's GSPN annotations under ``<toolspecific tool="gkdsl">``;
without them a transition is exponential with rate 1.0, which is what a plain P/T
net means to the analysers.
"""

from __future__ import annotations

from typing import TypeVar

from gkdsl.net.model import Kind, Layer, Net, Origin, Place, Server, Transition
from gkdsl.net.pnml.draft import Draft, Ids
from gkdsl.net.pnml.values import (
    arc_ends,
    bad,
    iso_bends,
    name_offset,
    natural,
    node_id_of,
    position_of,
    rate_of,
    within_capacity,
)
from gkdsl.net.pnml.xmltree import Element
from gkdsl.source.span import Span

ISO_NAMESPACE = "http://www.pnml.org/version-2009/grammar/pnml"
PT_NET_TYPE = "http://www.pnml.org/version-2009/grammar/ptnet"
GKDSL_TOOL = "gkdsl"
GKDSL_TOOL_VERSION = "1"

_E = TypeVar("_E", Kind, Server)


def _iso_text(node: Element, tag: str) -> tuple[str, Element] | None:
    """The ``<tag><text>..</text></tag>`` value of an annotation, if it is there."""
    annotation = node.child(tag)
    if annotation is None:
        return None
    text = annotation.child("text")
    if text is None:
        raise bad(f"<{tag}> has no <text> (ISO PNML writes values as <text>)", annotation)
    return text.text, text


def read_iso(net: Element, file: str) -> Net:
    net_type = net.attrs.get("type", PT_NET_TYPE).strip()
    if net_type.rstrip("/").rsplit("/", 1)[-1] != "ptnet":
        raise bad(f"net type '{net_type}' is not supported: gkdsl reads P/T nets", net)
    draft = Draft()
    ids = Ids()
    _read_iso_page(net, draft, ids, 0)
    name = _iso_text(net, "name")
    return draft.net(name[0] if name and name[0] else node_id_of(net), "iso", file)


# Pages are read by recursion; no tool nests them more than a few levels, and a
# file nesting thousands would otherwise end in Python's recursion limit.
MAX_PAGE_DEPTH = 64


def _read_iso_page(page: Element, draft: Draft, ids: Ids, depth: int) -> None:
    """Places, transitions and arcs of a net or page, nested pages in document order."""
    for node in page.children:
        if node.tag == "page":
            if depth >= MAX_PAGE_DEPTH:
                raise bad(f"pages nested more than {MAX_PAGE_DEPTH} deep", node)
            _read_iso_page(node, draft, ids, depth + 1)
        elif node.tag == "place":
            draft.places.append(_iso_place(node, ids.claim(node)))
        elif node.tag == "transition":
            draft.transitions.append(_iso_transition(node, ids.claim(node)))
        elif node.tag == "arc":
            draft.arcs.append(_iso_arc(node, ids.claim(node)))
            draft.keep_bends(iso_bends(node))
        elif node.tag in ("referencePlace", "referenceTransition"):
            draft.aliases[ids.claim(node)] = (node.attrs.get("ref", "").strip(), node)


def _gkdsl_values(node: Element) -> dict[str, Element]:
    """The children of gkdsl's own toolspecific blocks on a node, by tag."""
    values: dict[str, Element] = {}
    for block in node.all("toolspecific"):
        if block.attrs.get("tool") != GKDSL_TOOL:
            continue  # other tools' data (nupn units in the MCC files) is not ours to read
        version = block.attrs.get("version", GKDSL_TOOL_VERSION).strip()
        if version != GKDSL_TOOL_VERSION:
            raise bad(f"gkdsl toolspecific version '{version}' is not supported", block)
        values.update((c.tag, c) for c in block.children)
    return values


def _label(node: Element, node_id: str, extra: dict[str, Element]) -> str:
    if "label" in extra:
        return extra["label"].text
    name = _iso_text(node, "name")
    return name[0] if name and name[0] else node_id


def _layer(extra: dict[str, Element]) -> Layer:
    element = extra.get("layer")
    if element is None:
        return Layer.EXTERNAL
    try:
        return Layer(element.text)
    except ValueError:
        known = ", ".join(layer.value for layer in Layer)
        raise bad(f"unknown layer '{element.text}' (expected one of {known})", element) from None


def _origin(extra: dict[str, Element]) -> Origin | None:
    """gkdsl's own origin: the spec text a node came from, with its span when given."""
    element = extra.get("origin")
    if element is None or not element.text:
        return None
    return Origin(element.text, _origin_span(element))


def _origin_span(element: Element) -> Span | None:
    a = element.attrs
    if "file" not in a:
        return None
    try:
        numbers = [int(a[k]) for k in ("line", "column", "end_line", "end_column")]
    except (KeyError, ValueError):
        raise bad("an <origin> span needs whole-number line, column, end_line and "
                  "end_column attributes", element) from None
    return Span(a["file"], *numbers)


def _iso_place(node: Element, node_id: str) -> Place:
    extra = _gkdsl_values(node)
    marking = _iso_text(node, "initialMarking")
    initial = natural(marking[0], marking[1], "initial marking") if marking else 0
    capacity_element = extra.get("capacity")
    capacity = (
        natural(capacity_element.text, capacity_element, "capacity") if capacity_element else 0
    )
    within_capacity(initial, capacity, marking[1] if marking else node)
    return Place(
        id=node_id,
        label=_label(node, node_id, extra),
        initial=initial,
        layer=_layer(extra),
        origin=_origin(extra),
        position=position_of(node),
        label_offset=name_offset(node),
        capacity=capacity,
    )


def _choice(extra: dict[str, Element], tag: str, enum: type[_E], default: _E) -> _E:
    element = extra.get(tag)
    if element is None:
        return default
    try:
        return enum(element.text)
    except ValueError:
        known = " or ".join(e.value for e in enum)
        raise bad(f"{tag} must be {known}, not '{element.text}'", element) from None


def _iso_transition(node: Element, node_id: str) -> Transition:
    extra = _gkdsl_values(node)
    kind = _choice(extra, "kind", Kind, Kind.EXPONENTIAL)
    rate_element = extra.get("rate")
    what = "weight" if kind is Kind.IMMEDIATE else "rate"
    rate = rate_of(rate_element.text, rate_element, what) if rate_element else 1.0
    priority_element = extra.get("priority")
    priority = (
        natural(priority_element.text, priority_element, "priority") if priority_element else 1
    )
    return Transition(
        id=node_id,
        label=_label(node, node_id, extra),
        kind=kind,
        rate=rate,
        priority=priority,
        server=_choice(extra, "server", Server, Server.SINGLE),
        layer=_layer(extra),
        origin=_origin(extra),
        position=position_of(node),
        decision=_decision(extra),
        label_offset=name_offset(node),
    )


def _decision(extra: dict[str, Element]) -> tuple[str, str] | None:
    """gkdsl's mark on an alternative of a choice point: <choice point=.. option=../>."""
    element = extra.get("choice")
    if element is None:
        return None
    point, option = element.attrs.get("point"), element.attrs.get("option")
    if not point or not option:
        raise bad("<choice> needs 'point' and 'option' attributes", element)
    return (point, option)


def _iso_arc(node: Element, node_id: str) -> tuple[str, str, int, bool, Element]:
    source, target = arc_ends(node)
    inscription = _iso_text(node, "inscription")
    weight = (
        natural(inscription[0], inscription[1], "arc weight", positive=True) if inscription else 1
    )
    return source, target, weight, "inhibitor" in _gkdsl_values(node), node
