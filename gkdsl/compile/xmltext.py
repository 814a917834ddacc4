"""The two PNML files (PIPE's dialect and ISO) written as text by plain Python.

These were jinja2 templates with autoescape; on a net of 1,000 actions they spent
more time escaping and joining than the whole layout took (400,000 calls of
markupsafe's escape, each making a Markup). Here every string value goes through
one function, :meth:`Escaper.text`, which escapes it once and remembers the result
(a node's id is written once per arc that touches it), and numbers are formatted
once per node. The text written is the templates' byte for byte: markupsafe's
escapes (``&amp; &lt; &gt; &#34; &#39;``), and a character XML 1.0 forbids
(a control byte from a hostile name) as ``\\xNN`` so that the file stays
well-formed.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from functools import cache, lru_cache

from gkdsl.compile.layout.geometry import centre
from gkdsl.net.build import safe_id
from gkdsl.net.model import Arc, Net, Origin, Place, Server, Transition

# Characters XML 1.0 does not allow, not even as character references.
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ud800-\udfff\ufffe\uffff]")
_ESCAPES = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&#34;", "'": "&#39;"})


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

    def text(self, value: object) -> str:
        key = str(value)
        done = self._seen.get(key)
        if done is None:
            done = key.translate(_ESCAPES) if _NOT_XML.search(key) is None \
                else _NOT_XML.sub(_visible, key).translate(_ESCAPES)
            self._seen[key] = done
        return done


def pipe_rate(t: Transition, inputs: list[Arc]) -> str:
    """PIPE 5 ignores infiniteServer when it builds the CTMC: write #(P)*rate instead."""
    if t.server is Server.INFINITE:
        normal = [a for a in inputs if not a.inhibitor]
        if len(normal) == 1 and normal[0].weight == 1:
            return f"#({normal[0].source})*{num(t.rate)}"
    return num(t.rate)


def _inputs(net: Net) -> dict[str, list[Arc]]:
    """The arcs into each transition with an infinite server (the only ones asked)."""
    wanted: dict[str, list[Arc]] = {t.id: [] for t in net.transitions
                                    if t.server is Server.INFINITE}
    for a in net.arcs:
        if a.target in wanted:
            wanted[a.target].append(a)
    return wanted


def _ids(net: Net, e: Callable[[object], str]) -> dict[str, str]:
    """Each node's id escaped, looked up by the arcs (two per arc)."""
    return {**{p.id: e(p.id) for p in net.places}, **{t.id: e(t.id) for t in net.transitions}}


def _position(node: Place | Transition) -> str:
    assert node.position is not None
    return f'<position x="{num(node.position[0])}" y="{num(node.position[1])}"/>'


def _pipe_node(node: Place | Transition, e: Callable[[object], str], tag: str,
               body: str) -> str:
    ox, oy = node.label_offset
    return (f'<{tag} id="{e(node.id)}">\n'
            f" <graphics>{_position(node)}</graphics>\n"
            f" <name><value>{e(node.label)}</value><graphics>"
            f'<offset x="{num(ox)}" y="{num(oy)}"/></graphics></name>\n'
            f"{body}</{tag}>\n")


def _pipe_arc(a: Arc, net: Net, ids: dict[str, str]) -> str:
    s, t = ids[a.source], ids[a.target]
    head = (f'<arc id="{s} to {t}" source="{s}" target="{t}"><inscription><value>'
            f'Default,{a.weight}</value></inscription><type value="'
            f'{"inhibitor" if a.inhibitor else "normal"}"/>\n')
    if not a.points:
        return head + "</arc>\n"
    path = [centre(net, a.source), *a.points, centre(net, a.target)]
    points = "\n".join([f' <arcpath id="{i:03d}" x="{num(x)}" y="{num(y)}" curvePoint="false"/>'
                        for i, (x, y) in enumerate(path)])
    return f"{head}{points}\n</arc>\n"


def pipe(net: Net) -> str:
    """PIPE 5's dialect of PNML (see docs/pipe-dialect in the reference)."""
    e = Escaper().text
    inputs = _inputs(net)
    out = ['<?xml version="1.0" encoding="UTF-8"?>\n<pnml>\n'
           f'<net id="{e(net.name)}" type="P/T net">\n'
           '<token id="Default" enabled="true" red="0" green="0" blue="0"/>\n']
    out += [_pipe_node(p, e, "place",
                       f" <initialMarking><value>Default,{p.initial}</value><graphics>"
                       '<offset x="0.0" y="0.0"/></graphics></initialMarking>\n'
                       f" <capacity><value>{p.capacity}</value></capacity>\n")
            for p in net.places]
    out += [_pipe_node(t, e, "transition",
                       " <orientation><value>0</value></orientation>\n"
                       f" <rate><value>{e(pipe_rate(t, inputs.get(t.id, [])))}</value></rate>\n"
                       f' <timed><value>{"false" if t.immediate else "true"}</value></timed>\n'
                       " <infiniteServer><value>false</value></infiniteServer>\n"
                       f" <priority><value>{t.priority}</value></priority>\n")
            for t in net.transitions]
    ids = _ids(net, e)
    out += [_pipe_arc(a, net, ids) for a in net.arcs]
    out.append("</net>\n</pnml>\n")
    return "".join(out)


_TEXT = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;"})
_ATTR = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", "\n": "&#10;", "\r": "&#13;",
                       "\t": "&#9;"})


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
    """The spec's words for a node, escaped as xml.sax.saxutils escapes them."""
    if origin is None:
        return ""
    attrs = ""
    if origin.span is not None:
        s = origin.span
        attrs = (f" file={_quoteattr(s.file)} line=\"{s.line}\" column=\"{s.column}\""
                 f" end_line=\"{s.end_line}\" end_column=\"{s.end_column}\"")
    text = f"<origin{attrs}>{origin.text.translate(_TEXT)}</origin>"
    return f"          {legal(text)}\n"


def _iso_name(node: Place | Transition, e: Callable[[object], str]) -> str:
    ox, oy = node.label_offset
    offset = "" if (ox, oy) == (0.0, 0.0) else \
        f'<graphics><offset x="{num(ox)}" y="{num(oy)}"/></graphics>'
    return (f'        <name><text>{e(node.label)}</text>{offset}</name>\n'
            f"        <graphics>{_position(node)}</graphics>\n")


def _iso_place(p: Place, e: Callable[[object], str]) -> str:
    marking = f"        <initialMarking><text>{p.initial}</text></initialMarking>\n" \
        if p.initial else ""
    return (f'      <place id="{e(p.id)}">\n{_iso_name(p, e)}{marking}'
            '        <toolspecific tool="gkdsl" version="1">\n'
            f"          <layer>{e(p.layer.value)}</layer>\n{_origin(p.origin)}"
            "        </toolspecific>\n      </place>\n")


def _iso_transition(t: Transition, e: Callable[[object], str]) -> str:
    choice = f'          <choice point="{e(t.decision[0])}" option="{e(t.decision[1])}"/>\n' \
        if t.decision else ""
    return (f'      <transition id="{e(t.id)}">\n{_iso_name(t, e)}'
            '        <toolspecific tool="gkdsl" version="1">\n'
            f"          <kind>{e(t.kind.value)}</kind>\n"
            f"          <rate>{num(t.rate)}</rate>\n"
            f"          <priority>{t.priority}</priority>\n"
            f"          <server>{e(t.server.value)}</server>\n"
            f"          <layer>{e(t.layer.value)}</layer>\n{choice}{_origin(t.origin)}"
            "        </toolspecific>\n      </transition>\n")


def _iso_arc(a: Arc, ids: dict[str, str]) -> str:
    s, t = ids[a.source], ids[a.target]
    out = (f'      <arc id="{safe_id(f"{a.source}-{a.target}")}" source="{s}" target="{t}">\n'
           f"        <inscription><text>{a.weight}</text></inscription>\n")
    if a.points:
        inner = "".join([f'<position x="{num(x)}" y="{num(y)}"/>' for x, y in a.points])
        out += f"        <graphics>{inner}</graphics>\n"
    if a.inhibitor:
        out += '        <toolspecific tool="gkdsl" version="1"><inhibitor/></toolspecific>\n'
    return out + "      </arc>\n"


def iso(net: Net) -> str:
    """ISO/IEC 15909-2 PNML, with gkdsl's own annotations under <toolspecific>."""
    e = Escaper().text
    out = ['<?xml version="1.0" encoding="UTF-8"?>\n'
           '<pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">\n'
           f'  <net id="{safe_id(net.name)}" type="http://www.pnml.org/version-2009/grammar/ptnet">\n'
           f"    <name><text>{e(net.name)}</text></name>\n"
           '    <page id="page0">\n']
    out += [_iso_place(p, e) for p in net.places]
    out += [_iso_transition(t, e) for t in net.transitions]
    ids = _ids(net, e)
    out += [_iso_arc(a, ids) for a in net.arcs]
    out.append("    </page>\n  </net>\n</pnml>\n")
    return "".join(out)
