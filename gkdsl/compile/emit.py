"""Pass 7: net -> text, through jinja2 templates (one per output format).

Output depends only on the net: nodes in net order, numbers in Python's
shortest round-trip form, no dates or paths of the machine. So output is
byte-identical run to run and machine to machine.
"""

from __future__ import annotations

import json
from enum import StrEnum
from functools import cache
from typing import TYPE_CHECKING

from markupsafe import Markup  # small, and jinja2's own: the markup filters return it

from gkdsl.compile.svg import centre, picture
from gkdsl.net.build import safe_id
from gkdsl.net.model import Arc, Layer, Net, Origin, Place, Server, Transition

if TYPE_CHECKING:  # jinja2 is imported when a net is rendered, not when `compile` registers
    from jinja2 import Environment


class Format(StrEnum):
    PIPE = "pipe"
    PNML = "pnml"
    DOT = "dot"
    SVG = "svg"

    @property
    def suffix(self) -> str:
        return {"pipe": ".pipe.xml", "pnml": ".pnml", "dot": ".dot", "svg": ".svg"}[self.value]


def _num(value: float) -> str:
    return repr(float(value))


def _pipe_rate(t: Transition, net: Net) -> str:
    """PIPE 5 ignores infiniteServer when it builds the CTMC: write #(P)*rate instead."""
    if t.server is Server.INFINITE:
        inputs = [a for a in net.arcs if a.target == t.id and not a.inhibitor]
        if len(inputs) == 1 and inputs[0].weight == 1:
            return f"#({inputs[0].source})*{_num(t.rate)}"
    return _num(t.rate)


def _origin(origin: Origin) -> str:
    from xml.sax.saxutils import escape, quoteattr  # it imports urllib.request: not at start-up

    attrs = ""
    if origin.span is not None:
        s = origin.span
        attrs = (f" file={quoteattr(s.file)} line=\"{s.line}\" column=\"{s.column}\""
                 f" end_line=\"{s.end_line}\" end_column=\"{s.end_column}\"")
    return f"<origin{attrs}>{escape(origin.text)}</origin>"


def _iso_offset(offset: tuple[float, float]) -> Markup:
    """ISO PNML's annotation offset; left out at (0, 0), where it says nothing."""
    if offset == (0.0, 0.0):
        return Markup("")
    return Markup(f'<graphics><offset x="{_num(offset[0])}" y="{_num(offset[1])}"/></graphics>')


def _arcpath(arc: Arc, net: Net) -> Markup:
    """PIPE's <arcpath>s: the source's centre, the bend points, the target's centre.

    Numbers only, so nothing to escape; built here, not in the template, because a
    large net has hundreds of thousands of them."""
    path = [centre(net, arc.source), *arc.points, centre(net, arc.target)]
    return Markup("\n".join(
        f' <arcpath id="{i:03d}" x="{_num(x)}" y="{_num(y)}" curvePoint="false"/>'
        for i, (x, y) in enumerate(path)))


def _iso_points(points: tuple[tuple[float, float], ...]) -> Markup:
    """An ISO arc's bend points, in order (numbers only: nothing to escape)."""
    inner = "".join(f'<position x="{_num(x)}" y="{_num(y)}"/>' for x, y in points)
    return Markup(f"<graphics>{inner}</graphics>")


def _dotid(text: str) -> str:
    return json.dumps(str(text), ensure_ascii=False)


@cache
def _env() -> Environment:
    from jinja2 import Environment, PackageLoader, StrictUndefined

    env = Environment(loader=PackageLoader("gkdsl.compile", "templates"), autoescape=False,
                      undefined=StrictUndefined, trim_blocks=True, lstrip_blocks=True,
                      keep_trailing_newline=True)
    env.filters.update(num=_num, pipe_rate=_pipe_rate, xmlid=safe_id, dotid=_dotid,
                       dotstr=_dotid)
    return env


@cache
def _xml_env() -> Environment:
    """The XML templates escape every value; origins are already markup."""
    env = _env().overlay(autoescape=True)
    env.filters["origin"] = lambda o: Markup(_origin(o))
    env.filters.update(iso_offset=_iso_offset, arcpath=_arcpath, iso_points=_iso_points)
    return env


def _clusters(net: Net) -> list[tuple[str, list, list]]:  # type: ignore[type-arg]
    out = []
    for layer in Layer:
        places = [p for p in net.places if p.layer is layer]
        transitions = [t for t in net.transitions if t.layer is layer]
        if places or transitions:
            out.append((layer.value, places, transitions))
    return out


def render(net: Net, fmt: Format) -> str:
    nodes: tuple[Place | Transition, ...] = (*net.places, *net.transitions)
    if any(n.position is None for n in nodes):
        raise ValueError("render needs a laid-out net (gkdsl.layout.layout)")
    if fmt is Format.DOT:
        return _env().get_template("net.dot.j2").render(net=net, clusters=_clusters(net))
    if fmt is Format.SVG:
        return _xml_env().get_template("svg.j2").render(picture=picture(net))
    name = "pipe.xml.j2" if fmt is Format.PIPE else "pnml.xml.j2"
    return _xml_env().get_template(name).render(net=net)
