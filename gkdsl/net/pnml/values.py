"""Values inside PNML elements -- counts, rates, booleans, positions, ids -- checked as GK502.

Both dialects read their numbers through these, so that a bad value gets the
same message, pointing at its element, whichever dialect the file is in.
"""

from __future__ import annotations

import math
import re

from gkdsl.net.pnml.xmltree import Element
from gkdsl.source.diagnostics import GkError, error

_NATURAL = re.compile(r"[0-9]+")
_INTEGER = re.compile(r"[+-]?[0-9]+")
# Plain decimal numbers only: float() would also take "nan", "inf" and "1_0".
NUM = r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
NUMBER = re.compile(rf"[+-]?{NUM}")


# Counts (markings, capacities, arc weights, priorities) stay below 2**62, the
# explorer's token ceiling, so that int64 arithmetic on them (sums, deltas, the
# token game's counts) cannot wrap; larger ones are refused where they are written.
MAX_COUNT = 2**62 - 1
# Rates and weights are summed and multiplied: past this a few of them overflow a
# float to infinity (1e308 + 1e308), and every probability becomes NaN.
MAX_RATE = 1e100


def shown(text: str) -> str:
    """A value as a message quotes it: a 100,000-digit number is cut."""
    return text if len(text) <= 40 else f"{text[:20]}...{text[-10:]} ({len(text):,} characters)"


def bad(message: str, element: Element) -> GkError:
    return error("GK502", message, element.span)


def natural(text: str, element: Element, what: str, *, positive: bool = False) -> int:
    """A non-negative (or, with ``positive``, strictly positive) integer."""
    if _NATURAL.fullmatch(text) is None:
        if _INTEGER.fullmatch(text) is not None and text.startswith("-") and text.strip("-0"):
            raise bad(f"{what} is negative: '{shown(text)}'", element)
        raise bad(f"{what} is not an integer: '{shown(text)}'", element)
    # Decide by length first: int() of a 100,000-digit string is slow, and refused
    # by Python's own digit limit.
    if len(text.lstrip("0")) > len(str(MAX_COUNT)) or int(text) > MAX_COUNT:
        raise bad(f"{what} {shown(text)} is too large: gkdsl counts up to 2**62 - 1",
                  element)
    value = int(text)
    if positive and value == 0:
        raise bad(f"{what} must be at least 1, not 0", element)
    return value


def rate_of(text: str, element: Element, what: str) -> float:
    if NUMBER.fullmatch(text) is None:
        raise bad(f"{what} is not a number: '{shown(text)}'", element)
    value = float(text)
    if math.isnan(value) or value <= 0:
        raise bad(f"{what} must be a positive number, not '{shown(text)}'", element)
    if value > MAX_RATE:  # inf too: a decimal beyond 1.8e308 reads as inf
        raise bad(f"{what} {shown(text)} is too large: gkdsl takes rates and weights up to "
                  f"{MAX_RATE:g}", element)
    return value


def within_capacity(initial: int, capacity: int, element: Element) -> None:
    """A place may not start above its capacity (0: unlimited): no marking of such a
    net respects the capacity, so every answer about it would be about another net."""
    if 0 < capacity < initial:
        raise bad(f"initial marking {initial:,} is above the place's capacity {capacity:,}",
                  element)


def boolean(text: str, element: Element, what: str) -> bool:
    lowered = text.lower()
    if lowered not in ("true", "false"):
        raise bad(f"{what} must be 'true' or 'false', not '{text}'", element)
    return lowered == "true"


def position_of(node: Element) -> tuple[float, float] | None:
    """``<graphics><position x y/>``; absent is fine, present but broken is not."""
    graphics = node.child("graphics")
    position = graphics.child("position") if graphics is not None else None
    return None if position is None else point(position)


def node_id_of(node: Element) -> str:
    node_id = node.attrs.get("id", "").strip()
    if not node_id:
        raise bad(f"<{node.tag}> has no id", node)
    return node_id


def arc_ends(node: Element) -> tuple[str, str]:
    ends = (node.attrs.get("source", "").strip(), node.attrs.get("target", "").strip())
    for end, value in zip(("source", "target"), ends, strict=True):
        if not value:
            raise bad(f"arc '{node.attrs.get('id', '')}' has no {end}", node)
    return ends


# -- drawing: name offsets and arc bend points ---------------------------------
# PIPE writes an arc's route as <arcpath> points whose first and last stand for the
# arc's ends (PIPE 5 keeps the others); ISO PNML writes the bend points alone, as
# <graphics><position/>... of the arc. Both write a name's offset as
# <name><graphics><offset x y/>.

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
