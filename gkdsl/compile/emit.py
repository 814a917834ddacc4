"""Pass 7: net -> text, through jinja2 templates (one per output format).

The two PNML templates run without autoescape: they print a view of the net
(xmlview.py) whose every value is already escaped, each distinct string once,
because escaping value by value in the template cost more than the layout on a
large net. The SVG template escapes as it goes (its values are few).

Output depends only on the net: nodes in net order, numbers in Python's
shortest round-trip form, no dates or paths of the machine. So output is
byte-identical run to run and machine to machine.
"""

from __future__ import annotations

import json
from enum import StrEnum
from functools import cache
from typing import TYPE_CHECKING

from gkdsl.compile.svg import picture
from gkdsl.compile.xmlview import legal, num, view
from gkdsl.net.model import Layer, Net, Place, Transition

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
    return num(value)


def _dotid(text: str) -> str:
    return json.dumps(str(text), ensure_ascii=False)


@cache
def _env() -> Environment:
    from jinja2 import Environment, PackageLoader, StrictUndefined

    env = Environment(loader=PackageLoader("gkdsl.compile", "templates"), autoescape=False,
                      undefined=StrictUndefined, trim_blocks=True, lstrip_blocks=True,
                      keep_trailing_newline=True)
    env.filters.update(num=_num, dotid=_dotid, dotstr=_dotid)
    return env


@cache
def _xml_env() -> Environment:
    """The SVG template escapes every value, and writes out what XML forbids."""
    return _env().overlay(autoescape=True, finalize=legal)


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
    return _env().get_template(name).render(net=view(net))
