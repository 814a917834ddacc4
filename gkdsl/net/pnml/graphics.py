"""Drawing data both dialects carry: name offsets and arc bend points.

PIPE writes an arc's route as ``<arcpath>`` points whose first and last stand
for the arc's ends (PIPE 5 keeps the others); ISO PNML writes the bend points
alone, as ``<graphics><position/>...`` of the arc. Both write a name's offset
as ``<name><graphics><offset x y/>``.
"""

from __future__ import annotations

from gkdsl.net.pnml.values import NUMBER, bad
from gkdsl.net.pnml.xmltree import Element

Point = tuple[float, float]


def point(element: Element) -> Point:
    coordinates: list[float] = []
    for axis in ("x", "y"):
        text = element.attrs.get(axis, "").strip()
        if NUMBER.fullmatch(text) is None:
            raise bad(f"{element.tag} {axis} is not a number: '{text}'", element)
        coordinates.append(float(text))
    return coordinates[0], coordinates[1]


def name_offset(node: Element) -> Point:
    """Where the name is drawn, from the node's position; (0, 0) when not said."""
    name = node.child("name")
    graphics = name.child("graphics") if name is not None else None
    offset = graphics.child("offset") if graphics is not None else None
    return point(offset) if offset is not None else (0.0, 0.0)


def iso_bends(arc: Element) -> tuple[Point, ...]:
    graphics = arc.child("graphics")
    return tuple(point(p) for p in graphics.all("position")) if graphics is not None else ()


def pipe_bends(arc: Element) -> tuple[Point, ...]:
    return tuple(point(p) for p in arc.all("arcpath"))[1:-1]
