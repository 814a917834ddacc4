"""Arc routes as PIPE arc points, and name offsets.

A route leaves its upper node through a port under the node's name and
enters its lower node through a port just above it; on every row it passes
it runs straight down its own slot. So between the rows, where no node is, a
route is one straight stretch from a port or slot to the next; within a row
it is vertical in a slot no node uses, or inside its own node's column. Two
routes never share a stretch: every stretch starts at its own port or slot.
The ports of one side of a node are spread under it in the order of where
their routes go, so they do not cross there.

An arc from a lower row to an upper one (a loop's way back, the return half
of a test arc) takes the same kind of route, upwards; a test arc pair shares
one route.
"""

from __future__ import annotations

from collections import defaultdict

from gkdsl.compile.layout.geometry import HALF, LINE, label_width
from gkdsl.compile.layout.order import Ordering
from gkdsl.compile.layout.place import Columns, note, row_top

NAME_Y = 32.0  # the name's top, below the node's top (the node is 30 px)
BELOW = NAME_Y + 2 * LINE + 4.0  # bottom ports, under two lines of name
ABOVE = -8.0  # top ports
SPREAD = 24.0  # the width over which one side's ports are spread
STEP = 6.0  # between two ports, where there is room

Point = tuple[float, float]


def label_offset(node_id: str) -> tuple[float, float]:
    """The name centred under the node."""
    return (HALF - label_width(node_id) / 2, NAME_Y)


def _ports(ordering: Ordering, rank: dict[str, int],
           cols: Columns) -> dict[tuple[int, str], float]:
    """(link, node) -> the port's x offset from the node's centre."""
    sides: dict[tuple[str, bool], list[tuple[float, int]]] = defaultdict(list)
    for i, link in enumerate(ordering.links):
        down = cols.passing[(i, rank[link.upper] + 1)] if link.dummies else cols.node[link.lower]
        up = cols.passing[(i, rank[link.lower] - 1)] if link.dummies else cols.node[link.upper]
        sides[(link.upper, True)].append((down, i))
        sides[(link.lower, False)].append((up, i))
    offsets: dict[tuple[int, str], float] = {}
    for (node, _below), ends in sides.items():
        ends.sort()
        k = len(ends)
        step = min(STEP, SPREAD / (k - 1)) if k > 1 else 0.0
        for j, (_, i) in enumerate(ends):
            offsets[(i, node)] = (j - (k - 1) / 2) * step
    return offsets


def routes(ordering: Ordering, rank: dict[str, int], cols: Columns) -> list[tuple[Point, ...]]:
    """Each link's bend points, from its upper node down to its lower node."""
    ports = _ports(ordering, rank, cols)
    out = []
    for i, link in enumerate(ordering.links):
        top, bottom = rank[link.upper], rank[link.lower]
        points: list[Point] = [(cols.node[link.upper] + ports[(i, link.upper)],
                                row_top(top) + BELOW)]
        for row in range(top + 1, bottom):
            x = cols.passing[(i, row)]
            points += [(x, row_top(row) + ABOVE), (x, row_top(row) + BELOW)]
        points.append((cols.node[link.lower] + ports[(i, link.lower)], row_top(bottom) + ABOVE))
        out.append(tuple(points))
    return out


__all__ = ["label_offset", "note", "routes"]
