"""Read PNML files -- ISO/IEC 15909-2 P/T nets and PIPE's dialect -- into a :class:`Net`.

Both dialects end up in the same model, so everything after this module is
indifferent to where a net came from. The XML is parsed with expat into a
tiny element tree that remembers where each start tag is, so that every
complaint about the input (GK502) points at the offending element.

ISO files may carry gkdsl's GSPN annotations under ``<toolspecific
tool="gkdsl">``; without them a transition is exponential with rate 1.0,
which is what a plain P/T net means to the analysers. PIPE files follow
PIPE 5's reader (the facts are in the project's ``pipe-pnml.md`` notes): a missing
``<timed>`` means immediate, the ``<rate>`` of an immediate transition is
its weight, and a rate ``#(P)*r`` on a transition whose single input place
is ``P`` is an infinite-server rate ``r``.
"""

from __future__ import annotations

import bisect
import math
import re
import xml.parsers.expat
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar

from gkdsl.net.model import Arc, Kind, Layer, Net, Origin, Place, Server, Transition
from gkdsl.source.diagnostics import GkError, error
from gkdsl.source.span import Span

ISO_NAMESPACE = "http://www.pnml.org/version-2009/grammar/pnml"
PT_NET_TYPE = "http://www.pnml.org/version-2009/grammar/ptnet"
GKDSL_TOOL = "gkdsl"
GKDSL_TOOL_VERSION = "1"

_NATURAL = re.compile(r"[0-9]+")
_INTEGER = re.compile(r"[+-]?[0-9]+")
# Plain decimal numbers only: float() would also take "nan", "inf" and "1_0".
_NUM = r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
_NUMBER = re.compile(rf"[+-]?{_NUM}")
_PLACE_COUNT = r"#\(\s*(?P<place>[^()]+?)\s*\)"
_MARKING_DEPENDENT = (
    re.compile(rf"{_PLACE_COUNT}\s*\*\s*(?P<factor>{_NUM})"),
    re.compile(rf"(?P<factor>{_NUM})\s*\*\s*{_PLACE_COUNT}"),
    re.compile(_PLACE_COUNT),  # "#(P)" alone: rate 1 per token
)
_E = TypeVar("_E", Kind, Server)
# A start tag up to its closing '>', skipping '>' inside quoted attribute values.
_START_TAG = re.compile(rb"<[^>\"']*(?:(?:\"[^\"]*\"|'[^']*')[^>\"']*)*>")


# -- a small element tree with positions ---------------------------------------


@dataclass(eq=False)
class _Element:
    tag: str  # local name, namespace stripped
    namespace: str
    attrs: dict[str, str]
    span: Span
    children: list[_Element] = field(default_factory=list)
    parts: list[str] = field(default_factory=list)

    @property
    def text(self) -> str:
        return "".join(self.parts).strip()

    def child(self, tag: str) -> _Element | None:
        return next((c for c in self.children if c.tag == tag), None)

    def all(self, tag: str) -> Iterator[_Element]:
        return (c for c in self.children if c.tag == tag)


class _Positions:
    """Turns expat's byte offsets into 1-based line and character columns."""

    def __init__(self, data: bytes, file: str) -> None:
        self._data = data
        self._file = file
        self._starts = [0] + [m.end() for m in re.finditer(rb"\n", data)]

    def at(self, offset: int) -> tuple[int, int]:
        line = bisect.bisect_right(self._starts, offset) - 1
        start = self._starts[line]
        column = len(self._data[start:offset].decode("utf-8", errors="replace")) + 1
        return line + 1, column

    def start_tag(self, offset: int) -> Span:
        """The span of the start tag at ``offset`` (or of its first character)."""
        line, column = self.at(offset)
        match = _START_TAG.match(self._data, offset)
        if match is None:
            return Span.point(self._file, line, column)
        end_line, end_column = self.at(match.end())
        return Span(self._file, line, column, end_line, end_column)


def _parse_xml(data: bytes, file: str) -> _Element:
    positions = _Positions(data, file)
    parser = xml.parsers.expat.ParserCreate(namespace_separator=" ")
    parser.buffer_text = True
    stack: list[_Element] = []
    roots: list[_Element] = []

    def start(name: str, attrs: dict[str, str]) -> None:
        namespace, _, local = name.rpartition(" ")
        element = _Element(local, namespace, attrs, positions.start_tag(parser.CurrentByteIndex))
        (stack[-1].children if stack else roots).append(element)
        stack.append(element)

    def end(_name: str) -> None:
        stack.pop()

    def characters(text: str) -> None:
        if stack:
            stack[-1].parts.append(text)

    def entity(name: str, *_args: object) -> None:
        # Entities can blow a small file up to gigabytes; PNML never needs them.
        line, column = positions.at(parser.CurrentByteIndex)
        raise error(
            "GK502",
            f"entity declaration '{name}' is not allowed in PNML",
            Span.point(file, line, column),
        )

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = characters
    parser.EntityDeclHandler = entity
    try:
        parser.Parse(data, True)
    except xml.parsers.expat.ExpatError as exc:
        raise _xml_error(exc, parser, positions, file) from None
    except (LookupError, UnicodeError) as exc:  # an XML declaration naming a bad encoding
        raise error("GK502", f"cannot decode the file: {exc}", Span.point(file, 1, 1)) from None
    return roots[0]


def _xml_error(
    exc: xml.parsers.expat.ExpatError,
    parser: xml.parsers.expat.XMLParserType,
    positions: _Positions,
    file: str,
) -> GkError:
    reason = xml.parsers.expat.errors.messages[exc.code]
    if parser.ErrorByteIndex >= 0:
        line, column = positions.at(parser.ErrorByteIndex)
    else:
        line, column = exc.lineno, exc.offset + 1
    return error("GK502", f"not well-formed XML: {reason}", Span.point(file, line, column))


# -- values --------------------------------------------------------------------


def _bad(message: str, element: _Element) -> GkError:
    return error("GK502", message, element.span)


def _natural(text: str, element: _Element, what: str, *, positive: bool = False) -> int:
    """A non-negative (or, with ``positive``, strictly positive) integer."""
    if _NATURAL.fullmatch(text) is None:
        if _INTEGER.fullmatch(text) is not None and int(text) < 0:
            raise _bad(f"{what} is negative: '{text}'", element)
        raise _bad(f"{what} is not an integer: '{text}'", element)
    value = int(text)
    if positive and value == 0:
        raise _bad(f"{what} must be at least 1, not 0", element)
    return value


def _rate(text: str, element: _Element, what: str) -> float:
    if _NUMBER.fullmatch(text) is None:
        raise _bad(f"{what} is not a number: '{text}'", element)
    value = float(text)
    if not math.isfinite(value) or value <= 0:
        raise _bad(f"{what} must be a positive number, not '{text}'", element)
    return value


def _boolean(text: str, element: _Element, what: str) -> bool:
    lowered = text.lower()
    if lowered not in ("true", "false"):
        raise _bad(f"{what} must be 'true' or 'false', not '{text}'", element)
    return lowered == "true"


def _position(node: _Element) -> tuple[float, float] | None:
    """``<graphics><position x y/>``; absent is fine, present but broken is not."""
    graphics = node.child("graphics")
    position = graphics.child("position") if graphics is not None else None
    if position is None:
        return None
    coordinates: list[float] = []
    for axis in ("x", "y"):
        text = position.attrs.get(axis, "").strip()
        if _NUMBER.fullmatch(text) is None:
            raise _bad(f"position {axis} is not a number: '{text}'", position)
        coordinates.append(float(text))
    return coordinates[0], coordinates[1]


def _node_id(node: _Element) -> str:
    node_id = node.attrs.get("id", "").strip()
    if not node_id:
        raise _bad(f"<{node.tag}> has no id", node)
    return node_id


class _Ids:
    """Node and arc ids must be unique: PIPE silently merges duplicates, gkdsl refuses.

    Net and page ids are left out: tools reuse the net id for the page, harmlessly.
    """

    def __init__(self) -> None:
        self._seen: dict[str, _Element] = {}

    def claim(self, node: _Element) -> str:
        node_id = _node_id(node)
        first = self._seen.get(node_id)
        if first is not None:
            raise _bad(f"duplicate id '{node_id}' (first used on line {first.span.line})", node)
        self._seen[node_id] = node
        return node_id


@dataclass
class _Draft:
    """What both dialects collect before the net is assembled."""

    places: list[Place] = field(default_factory=list)
    transitions: list[Transition] = field(default_factory=list)
    # (source id, target id, weight, inhibitor, element) as written, resolved at the end
    arcs: list[tuple[str, str, int, bool, _Element]] = field(default_factory=list)
    aliases: dict[str, tuple[str, _Element]] = field(default_factory=dict)  # reference nodes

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
                raise _bad(f"reference '{alias}' points at unknown node '{target}'", element)
        arcs = tuple(self._arc(a, places, transitions) for a in self.arcs)
        return Net(
            name,
            tuple(self.places),
            tuple(self.transitions),
            arcs,
            (("dialect", dialect), ("source", file)),
        )

    def _arc(
        self, arc: tuple[str, str, int, bool, _Element], places: set[str], transitions: set[str]
    ) -> Arc:
        source, target, weight, inhibitor, element = arc
        source, target = self.resolve(source), self.resolve(target)
        for end, node in (("source", source), ("target", target)):
            if node not in places and node not in transitions:
                raise _bad(f"arc {end} '{node}' is not a place or transition of the net", element)
        if (source in places) == (target in places):
            kind = "places" if source in places else "transitions"
            raise _bad(f"arc joins two {kind} ('{source}' -> '{target}')", element)
        if inhibitor and source not in places:
            raise _bad("an inhibitor arc must go from a place to a transition", element)
        return Arc(source, target, weight, inhibitor)


# -- entry point -----------------------------------------------------------------


def read_pnml(path: str | Path) -> Net:
    """Read an ISO 15909-2 P/T net or a PIPE file; GK001 if unreadable, GK502 if bad."""
    file = str(path)
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise error("GK001", f"cannot read '{file}': {exc.strerror or exc}") from None
    root = _parse_xml(data, file)
    if root.tag != "pnml":
        raise _bad(f"root element is <{root.tag}>, not <pnml>: this is not a PNML file", root)
    net = _single_net(root)
    if root.namespace == ISO_NAMESPACE or (not root.namespace and net.child("page") is not None):
        # A namespace-less file with pages is ISO PNML written by a careless tool; PIPE
        # never writes pages, so this guess cannot take a PIPE file for an ISO one.
        return _read_iso(net, file)
    if not root.namespace:
        return _read_pipe(net, file)
    raise _bad(
        f"unknown PNML dialect (namespace '{root.namespace}'); gkdsl reads ISO PNML "
        f"({ISO_NAMESPACE}) and PIPE's namespace-less <pnml>",
        root,
    )


def _single_net(root: _Element) -> _Element:
    nets = list(root.all("net"))
    if not nets:
        raise _bad("<pnml> holds no <net>", root)
    if len(nets) > 1:
        raise _bad("the file holds more than one <net>; gkdsl reads one net per file", nets[1])
    return nets[0]


# -- ISO 15909-2 -----------------------------------------------------------------


def _iso_text(node: _Element, tag: str) -> tuple[str, _Element] | None:
    """The ``<tag><text>..</text></tag>`` value of an annotation, if it is there."""
    annotation = node.child(tag)
    if annotation is None:
        return None
    text = annotation.child("text")
    if text is None:
        raise _bad(f"<{tag}> has no <text> (ISO PNML writes values as <text>)", annotation)
    return text.text, text


def _read_iso(net: _Element, file: str) -> Net:
    net_type = net.attrs.get("type", PT_NET_TYPE).strip()
    if net_type.rstrip("/").rsplit("/", 1)[-1] != "ptnet":
        raise _bad(f"net type '{net_type}' is not supported: gkdsl reads P/T nets", net)
    draft = _Draft()
    ids = _Ids()
    _read_iso_page(net, draft, ids)
    name = _iso_text(net, "name")
    return draft.net(name[0] if name and name[0] else _node_id(net), "iso", file)


def _read_iso_page(page: _Element, draft: _Draft, ids: _Ids) -> None:
    """Places, transitions and arcs of a net or page, nested pages in document order."""
    for node in page.children:
        if node.tag == "page":
            _read_iso_page(node, draft, ids)
        elif node.tag == "place":
            draft.places.append(_iso_place(node, ids.claim(node)))
        elif node.tag == "transition":
            draft.transitions.append(_iso_transition(node, ids.claim(node)))
        elif node.tag == "arc":
            draft.arcs.append(_iso_arc(node, ids.claim(node)))
        elif node.tag in ("referencePlace", "referenceTransition"):
            draft.aliases[ids.claim(node)] = (node.attrs.get("ref", "").strip(), node)


def _gkdsl_values(node: _Element) -> dict[str, _Element]:
    """The children of gkdsl's own toolspecific blocks on a node, by tag."""
    values: dict[str, _Element] = {}
    for block in node.all("toolspecific"):
        if block.attrs.get("tool") != GKDSL_TOOL:
            continue  # other tools' data (nupn units in the MCC files) is not ours to read
        version = block.attrs.get("version", GKDSL_TOOL_VERSION).strip()
        if version != GKDSL_TOOL_VERSION:
            raise _bad(f"gkdsl toolspecific version '{version}' is not supported", block)
        values.update((c.tag, c) for c in block.children)
    return values


def _label(node: _Element, node_id: str, extra: dict[str, _Element]) -> str:
    if "label" in extra:
        return extra["label"].text
    name = _iso_text(node, "name")
    return name[0] if name and name[0] else node_id


def _layer(extra: dict[str, _Element]) -> Layer:
    element = extra.get("layer")
    if element is None:
        return Layer.EXTERNAL
    try:
        return Layer(element.text)
    except ValueError:
        known = ", ".join(layer.value for layer in Layer)
        raise _bad(f"unknown layer '{element.text}' (expected one of {known})", element) from None


def _origin(extra: dict[str, _Element]) -> Origin | None:
    """gkdsl's own origin: the spec text a node came from, with its span when given."""
    element = extra.get("origin")
    if element is None or not element.text:
        return None
    return Origin(element.text, _origin_span(element))


def _origin_span(element: _Element) -> Span | None:
    a = element.attrs
    if "file" not in a:
        return None
    try:
        numbers = [int(a[k]) for k in ("line", "column", "end_line", "end_column")]
    except (KeyError, ValueError):
        raise _bad("an <origin> span needs whole-number line, column, end_line and "
                   "end_column attributes", element) from None
    return Span(a["file"], *numbers)


def _iso_place(node: _Element, node_id: str) -> Place:
    extra = _gkdsl_values(node)
    marking = _iso_text(node, "initialMarking")
    initial = _natural(marking[0], marking[1], "initial marking") if marking else 0
    capacity_element = extra.get("capacity")
    capacity = (
        _natural(capacity_element.text, capacity_element, "capacity") if capacity_element else 0
    )
    return Place(
        id=node_id,
        label=_label(node, node_id, extra),
        initial=initial,
        layer=_layer(extra),
        origin=_origin(extra),
        position=_position(node),
        capacity=capacity,
    )


def _choice(extra: dict[str, _Element], tag: str, enum: type[_E], default: _E) -> _E:
    element = extra.get(tag)
    if element is None:
        return default
    try:
        return enum(element.text)
    except ValueError:
        known = " or ".join(e.value for e in enum)
        raise _bad(f"{tag} must be {known}, not '{element.text}'", element) from None


def _iso_transition(node: _Element, node_id: str) -> Transition:
    extra = _gkdsl_values(node)
    kind = _choice(extra, "kind", Kind, Kind.EXPONENTIAL)
    rate_element = extra.get("rate")
    what = "weight" if kind is Kind.IMMEDIATE else "rate"
    rate = _rate(rate_element.text, rate_element, what) if rate_element else 1.0
    priority_element = extra.get("priority")
    priority = (
        _natural(priority_element.text, priority_element, "priority") if priority_element else 1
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
        position=_position(node),
        decision=_decision(extra),
    )


def _decision(extra: dict[str, _Element]) -> tuple[str, str] | None:
    """gkdsl's mark on an alternative of a choice point: <choice point=.. option=../>."""
    element = extra.get("choice")
    if element is None:
        return None
    point, option = element.attrs.get("point"), element.attrs.get("option")
    if not point or not option:
        raise _bad("<choice> needs 'point' and 'option' attributes", element)
    return (point, option)


def _iso_arc(node: _Element, node_id: str) -> tuple[str, str, int, bool, _Element]:
    source, target = _arc_ends(node)
    inscription = _iso_text(node, "inscription")
    weight = (
        _natural(inscription[0], inscription[1], "arc weight", positive=True) if inscription else 1
    )
    return source, target, weight, "inhibitor" in _gkdsl_values(node), node


def _arc_ends(node: _Element) -> tuple[str, str]:
    ends = (node.attrs.get("source", "").strip(), node.attrs.get("target", "").strip())
    for end, value in zip(("source", "target"), ends, strict=True):
        if not value:
            raise _bad(f"arc '{node.attrs.get('id', '')}' has no {end}", node)
    return ends


# -- PIPE ------------------------------------------------------------------------


@dataclass(frozen=True)
class _Functional:
    """A rate ``#(place) * factor`` awaiting the check that place is the only input."""

    place: str
    factor: float
    element: _Element


def _pipe_value(node: _Element, tag: str) -> tuple[str, _Element] | None:
    """The ``<tag><value>..</value></tag>`` of a PIPE node, if it is there."""
    annotation = node.child(tag)
    if annotation is None:
        return None
    value = annotation.child("value")
    if value is None:
        if annotation.child("text") is not None:
            # PIPE reads <text> here as nothing (0 tokens, no weight): say so, do not guess.
            raise _bad(f"<{tag}> holds <text>; PIPE files write <value>", annotation)
        return None
    return value.text, value


class _TokenCounts:
    """Reads PIPE's ``Default,1`` token lists; only the one black token class is supported."""

    def __init__(self, net: _Element) -> None:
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

    def count(self, text: str, element: _Element, what: str, *, positive: bool = False) -> int:
        items = [item.strip() for item in text.split(",")]
        if len(items) == 1:
            return _natural(items[0], element, what, positive=positive)
        if len(items) % 2:
            raise _bad(f"{what} '{text}' is not a list of token class and count", element)
        total = 0
        for token, number in zip(items[::2], items[1::2], strict=True):
            value = _natural(number, element, what)
            if token == self._black:
                total += value
            elif value and token in self._declared:
                raise _bad(
                    f"{what} uses token class '{token}': coloured nets are not supported", element
                )
            elif value:
                raise _bad(f"{what} uses undeclared token class '{token}'", element)
        if positive and total == 0:
            raise _bad(f"{what} must be at least 1, not 0", element)
        return total


def _read_pipe(net: _Element, file: str) -> Net:
    draft = _Draft()
    ids = _Ids()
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
    result = draft.net(net.attrs.get("id", "").strip() or Path(file).stem, "pipe", file)
    return _apply_functional(result, functional)


def _pipe_definitions(net: _Element) -> dict[str, str]:
    """Rate parameters (``<definition id expression>``) that a ``<rate>`` may name."""
    found: dict[str, str] = {}
    for definition in net.all("definition"):
        expression = definition.attrs.get("expression", "").strip()
        for key in ("id", "name"):
            if definition.attrs.get(key):
                found.setdefault(definition.attrs[key].strip(), expression)
    return found


def _pipe_place(node: _Element, node_id: str, tokens: _TokenCounts) -> Place:
    name = _pipe_value(node, "name")
    marking = _pipe_value(node, "initialMarking")
    capacity = _pipe_value(node, "capacity")
    return Place(
        id=node_id,
        label=name[0] if name and name[0] else node_id,
        initial=tokens.count(marking[0], marking[1], "initial marking") if marking else 0,
        position=_position(node),
        capacity=_natural(capacity[0], capacity[1], "capacity") if capacity else 0,
    )


def _pipe_transition(
    node: _Element, node_id: str, definitions: dict[str, str]
) -> tuple[Transition, _Functional | None]:
    name = _pipe_value(node, "name")
    timed = _pipe_value(node, "timed")
    # PIPE makes a transition without <timed> immediate; so does gkdsl, to read the same net.
    kind = Kind.EXPONENTIAL if timed and _boolean(*timed, "timed") else Kind.IMMEDIATE
    infinite = _pipe_value(node, "infiniteServer")
    server = (
        Server.INFINITE if infinite and _boolean(*infinite, "infiniteServer") else Server.SINGLE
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
        priority=_natural(priority[0], priority[1], "priority") if priority else 1,
        server=server if kind is Kind.EXPONENTIAL else Server.SINGLE,
        position=_position(node),
    )
    return transition, dependent


def _pipe_rate(
    node: _Element, kind: Kind, definitions: dict[str, str]
) -> tuple[float, _Functional | None]:
    found = _pipe_value(node, "rate")
    if found is None or not found[0]:
        return 1.0, None  # PIPE's default rate
    text, element = found
    text = definitions.get(text, text)
    what = "weight" if kind is Kind.IMMEDIATE else "rate"
    if _NUMBER.fullmatch(text):
        return _rate(text, element, what), None
    match = next((m for p in _MARKING_DEPENDENT if (m := p.fullmatch(text))), None)
    if match is not None:
        if kind is Kind.IMMEDIATE:
            raise _bad(
                f"marking-dependent weight '{text}' of an immediate transition is not supported",
                element,
            )
        factor = _rate(match.groupdict().get("factor") or "1", element, what)
        return factor, _Functional(match["place"], factor, element)
    raise _bad(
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
            raise _bad(f"rate names unknown place '{dependent.place}'", dependent.element)
        if {a.source for a in inputs} != {place} or sum(a.weight for a in inputs) != 1:
            # With other inputs, or weight w > 1, M(P)*r is not the enabling degree times r.
            raise _bad(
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
    node: _Element, node_id: str, tokens: _TokenCounts
) -> tuple[str, str, int, bool, _Element]:
    source, target = _arc_ends(node)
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
        raise _bad(f"arc type '{kind}' is not supported (normal or inhibitor)", arc_type)
    return source, target, weight, kind == "inhibitor", node
