"""What the two PNML templates print, prepared once: every string escaped, every number formatted.

The templates (``templates/pipe.xml.j2``, ``templates/pnml.xml.j2``) hold the
files' structure; they run without autoescape because everything they are given
comes from here, already text for XML. The views are named tuples so that a
template's loop unpacks each row into names (``for id, label, x, y ... in``)
instead of looking up attributes through jinja2, a call per field. On a net
of 1,000 actions autoescaping cost more than the whole layout: 400,000 calls
of markupsafe's escape, each making a Markup, while most strings are a node's
id written once per arc that touches it. Here each distinct string is escaped
once (:class:`Escaper`) and each coordinate formatted once (:func:`num`).

The escapes are markupsafe's (``&amp; &lt; &gt; &#34; &#39;``), so the text is
what the autoescaped templates wrote, byte for byte; a character XML 1.0 forbids
(a control byte from a hostile name) is written as ``\\xNN``, so that the file
stays well-formed.
"""

from __future__ import annotations

import re
from functools import cache, lru_cache
from typing import NamedTuple

from gkdsl.compile.layout.geometry import centre
from gkdsl.net.build import safe_id
from gkdsl.net.model import Arc, Net, Origin, Place, Server, Transition

# Characters XML 1.0 does not allow, not even as character references.
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")
_ESCAPES = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&#34;", "'": "&#39;"})
_TEXT = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;"})
_ATTR = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", "\n": "&#10;", "\r": "&#13;",
                       "\t": "&#9;"})


@lru_cache(maxsize=1 << 16)  # a layout's coordinates are few distinct numbers, many times
def num(value: float) -> str:
    """Python's shortest round-trip form: the same number on every machine."""
    return repr(float(value))


def _visible(match: re.Match[str]) -> str:
    return f"\\x{ord(match.group()):02x}" if ord(match.group()) < 0x100 \
        else f"\\u{ord(match.group()):04x}"


def legal(value: object) -> object:
    """A string with the characters XML 1.0 forbids written out; anything else as is."""
    if isinstance(value, str) and _NOT_XML.search(value) is not None:
        return _NOT_XML.sub(_visible, value)
    return value


class Escaper:
    """Escapes text for XML content and attributes, each distinct string once."""

    def __init__(self) -> None:
        self._seen: dict[str, str] = {}

    def __call__(self, value: object) -> str:
        key = str(value)
        done = self._seen.get(key)
        if done is None:
            done = str(legal(key)).translate(_ESCAPES)
            self._seen[key] = done
        return done


class PlaceView(NamedTuple):
    id: str
    label: str
    x: str
    y: str
    ox: str  # the name's offset
    oy: str
    moved: bool  # the name's offset is not (0, 0)
    initial: int
    capacity: int
    layer: str
    origin: str  # the <origin> element, or ''


class TransitionView(NamedTuple):
    id: str
    label: str
    x: str
    y: str
    ox: str
    oy: str
    moved: bool
    rate: str
    pipe_rate: str  # PIPE's rate expression: #(P)*rate for an infinite server
    immediate: bool
    priority: int
    kind: str
    server: str
    layer: str
    origin: str
    choice: tuple[str, str] | None  # (choice point, option)


class ArcView(NamedTuple):
    source: str
    target: str
    iso_id: str
    weight: int
    inhibitor: bool
    # The route, as ready-made XML (numbers only: nothing to escape), because a large
    # net has hundreds of thousands of points and a template pays several calls each:
    bends: str  # ISO: the <graphics> of the bend points, or ''
    path: str  # PIPE: the <arcpath> lines from the source's centre through the bends
    # to the target's, or ''


class NetView(NamedTuple):
    name: str
    iso_id: str
    places: tuple[PlaceView, ...]
    transitions: tuple[TransitionView, ...]
    arcs: tuple[ArcView, ...]


def _position(node: Place | Transition) -> tuple[str, str]:
    assert node.position is not None, "emit needs a laid-out net"
    return num(node.position[0]), num(node.position[1])


def _offset(node: Place | Transition) -> tuple[str, str, bool]:
    ox, oy = node.label_offset
    return num(ox), num(oy), (ox, oy) != (0.0, 0.0)


def _pipe_rate(t: Transition, inputs: dict[str, list[Arc]]) -> str:
    """PIPE 5 ignores infiniteServer when it builds the CTMC: write #(P)*rate instead."""
    if t.server is Server.INFINITE:
        normal = [a for a in inputs.get(t.id, []) if not a.inhibitor]
        if len(normal) == 1 and normal[0].weight == 1:
            return f"#({normal[0].source})*{num(t.rate)}"
    return num(t.rate)


def _infinite_inputs(net: Net) -> dict[str, list[Arc]]:
    """The arcs into each transition with an infinite server (the only ones asked)."""
    wanted: dict[str, list[Arc]] = {t.id: [] for t in net.transitions
                                    if t.server is Server.INFINITE}
    for a in net.arcs:
        if a.target in wanted:
            wanted[a.target].append(a)
    return wanted


def _points(points: list[tuple[float, float]]) -> tuple[tuple[str, str], ...]:
    return tuple((num(x), num(y)) for x, y in points)


@cache
def _quoteattr(data: str) -> str:
    """xml.sax.saxutils.quoteattr, which would import urllib.request at start-up."""
    data = data.translate(_ATTR)
    if '"' not in data:
        return f'"{data}"'
    if "'" not in data:
        return f"'{data}'"
    return '"{}"'.format(data.replace('"', "&quot;"))


def _origin(origin: Origin | None) -> str:
    """The spec's words for a node, escaped as xml.sax.saxutils escapes them; '' if none."""
    if origin is None:
        return ""
    attrs = ""
    if origin.span is not None:
        s = origin.span
        attrs = (f" file={_quoteattr(s.file)} line=\"{s.line}\" column=\"{s.column}\""
                 f" end_line=\"{s.end_line}\" end_column=\"{s.end_column}\"")
    return str(legal(f"<origin{attrs}>{origin.text.translate(_TEXT)}</origin>"))


def _place(p: Place, e: Escaper) -> PlaceView:
    (x, y), (ox, oy, moved) = _position(p), _offset(p)
    return PlaceView(e(p.id), e(p.label), x, y, ox, oy, moved, p.initial, p.capacity,
                     e(p.layer.value), _origin(p.origin))


def _transition(t: Transition, e: Escaper, inputs: dict[str, list[Arc]]) -> TransitionView:
    choice = (e(t.decision[0]), e(t.decision[1])) if t.decision else None
    (x, y), (ox, oy, moved) = _position(t), _offset(t)
    return TransitionView(e(t.id), e(t.label), x, y, ox, oy, moved, num(t.rate),
                          e(_pipe_rate(t, inputs)), t.immediate, t.priority, e(t.kind.value),
                          e(t.server.value), e(t.layer.value), _origin(t.origin), choice)


def _iso_bends(points: tuple[tuple[str, str], ...]) -> str:
    inner = "".join([f'<position x="{x}" y="{y}"/>' for x, y in points])
    return f"<graphics>{inner}</graphics>"


def _pipe_path(points: tuple[tuple[str, str], ...]) -> str:
    return "\n".join([f' <arcpath id="{i:03d}" x="{x}" y="{y}" curvePoint="false"/>'
                      for i, (x, y) in enumerate(points)])


def _arc(a: Arc, net: Net, ids: dict[str, str]) -> ArcView:
    bends, path = "", ""
    if a.points:
        points = _points([centre(net, a.source), *a.points, centre(net, a.target)])
        bends, path = _iso_bends(points[1:-1]), _pipe_path(points)
    return ArcView(ids[a.source], ids[a.target], safe_id(f"{a.source}-{a.target}"), a.weight,
                   a.inhibitor, bends, path)


_last: list[tuple[Net, NetView]] = []  # compile writes a net in both dialects: one view


def view(net: Net) -> NetView:
    """The net as both PNML templates print it, every value ready for XML."""
    if _last and _last[0][0] is net:
        return _last[0][1]
    e = Escaper()
    inputs = _infinite_inputs(net)
    places = tuple(_place(p, e) for p in net.places)
    transitions = tuple(_transition(t, e, inputs) for t in net.transitions)
    ids = {**{p.id: v.id for p, v in zip(net.places, places, strict=True)},
           **{t.id: v.id for t, v in zip(net.transitions, transitions, strict=True)}}
    arcs = tuple(_arc(a, net, ids) for a in net.arcs)
    _last[:] = [(net, NetView(e(net.name), safe_id(net.name), places, transitions, arcs))]
    return _last[0][1]
