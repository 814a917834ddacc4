"""Nets in several pieces: each connected piece is laid out as a block of its own,
and the blocks are packed in shelves, left to right, a new shelf below when a
shelf is full.

The environment layer is such a net: each group of predicates with the events
that move its tokens is a piece. Drawn as one block it is two endless rows
(the events, the predicates); packed, each piece reads on its own and the
picture stays about as wide as a page of PIPE. No arc joins two blocks, so
packing changes no crossing.
"""

from __future__ import annotations

from gkdsl.compile.layout.geometry import LINE, SIZE, label_width, nodes_of
from gkdsl.compile.layout.place import MARGIN, NAME_X
from gkdsl.net.model import Arc, Net, Place, Transition

SHELF = 2000.0  # px: a shelf takes blocks until it is this wide
BLOCK_GAP = 60.0


def pieces(net: Net) -> list[Net]:
    """The net's connected pieces, each in the net's own order, first node first."""
    parent: dict[str, str] = {}

    def find(x: str) -> str:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for n in nodes_of(net):
        parent[n.id] = n.id
    for a in net.arcs:
        ra, rb = find(a.source), find(a.target)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    first: dict[str, int] = {}
    for i, n in enumerate(nodes_of(net)):
        first.setdefault(find(n.id), i)
    if len(first) == 1:
        return [net]
    # One pass over each kind of node, not one per piece: a net of thousands of lone
    # predicates has thousands of pieces.
    roots = sorted(first, key=first.__getitem__)
    places: dict[str, list[Place]] = {r: [] for r in roots}
    transitions: dict[str, list[Transition]] = {r: [] for r in roots}
    arcs: dict[str, list[Arc]] = {r: [] for r in roots}
    for p in net.places:
        places[find(p.id)].append(p)
    for t in net.transitions:
        transitions[find(t.id)].append(t)
    for a in net.arcs:
        arcs[find(a.source)].append(a)
    return [net.with_nodes(places=tuple(places[r]), transitions=tuple(transitions[r]),
                           arcs=tuple(arcs[r]))
            for r in roots]


def extent(net: Net) -> tuple[float, float]:
    """Right and bottom edge of a laid-out block: nodes, names, arc points."""
    right = bottom = 0.0
    for n in nodes_of(net):
        assert n.position is not None
        x, y = n.position
        right = max(right, x + NAME_X + label_width(n.id) + 2 * LINE, x + SIZE)
        bottom = max(bottom, y + SIZE + 2 * LINE)
    for a in net.arcs:
        for x, y in a.points:
            right, bottom = max(right, x), max(bottom, y)
    return right, bottom


def shelves(sizes: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Where each block (laid out from MARGIN, MARGIN) moves to: its (dx, dy)."""
    shifts = []
    x = y = 0.0
    tallest = 0.0
    for width, height in sizes:
        w, h = width - MARGIN + BLOCK_GAP, height - MARGIN + BLOCK_GAP
        if x > 0 and x + w > SHELF:
            x, y, tallest = 0.0, y + tallest, 0.0
        shifts.append((x, y))
        x += w
        tallest = max(tallest, h)
    return shifts
