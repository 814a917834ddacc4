"""Pass 6: draw the net the way the paper's figures are drawn, so it reads in PIPE.

Four steps, each its own module:

- rank.py: rows; the plan top to bottom in step order, choices on one row,
  loops back up, actions beside their steps, each predicate pair on a row of
  its own next to the transitions that test it (a net from a file without
  gkdsl's layers gets a plain longest-path layering);
- order.py: the order within each row, by igraph's Sugiyama crossing
  reduction (compared with grandalf in the commit that chose it);
- place.py: pixel columns, wide enough for the names, layers in bands;
- route.py: arc routes as PIPE arc points, so no arc runs over a node or
  along another, and name offsets, so no name covers a node or a name.

Output is a function of the net alone (igraph is deterministic), and every
step is linear in the net's size but igraph's sweeps, which are linear per sweep.
"""

from __future__ import annotations

from dataclasses import replace

from gkdsl.compile.layout.blocks import extent, pieces, shelves
from gkdsl.compile.layout.geometry import HALF, nodes_of
from gkdsl.compile.layout.order import order
from gkdsl.compile.layout.place import columns, row_top
from gkdsl.compile.layout.rank import ranks
from gkdsl.compile.layout.route import label_offset, routes
from gkdsl.net.model import Arc, Net


def layout(net: Net) -> Net:
    parts = pieces(net)
    if len(parts) == 1:
        return _block(net)
    laid = [_block(part) for part in parts]
    shifts = shelves([extent(part) for part in laid])
    where: dict[str, tuple[float, float]] = {}
    bends: dict[tuple[str, str], tuple[tuple[float, float], ...]] = {}
    for part, (dx, dy) in zip(laid, shifts, strict=True):
        for n in nodes_of(part):
            assert n.position is not None
            where[n.id] = (n.position[0] + dx, n.position[1] + dy)
        for a in part.arcs:
            bends[(a.source, a.target)] = tuple((x + dx, y + dy) for x, y in a.points)
    return net.with_nodes(
        places=tuple(replace(p, position=where[p.id], label_offset=label_offset(p.id))
                     for p in net.places),
        transitions=tuple(replace(t, position=where[t.id], label_offset=label_offset(t.id))
                          for t in net.transitions),
        arcs=tuple(replace(a, points=bends[(a.source, a.target)]) for a in net.arcs),
    )


def _block(net: Net) -> Net:
    """One connected piece: rows, order, columns, routes."""
    nodes = [*(p.id for p in net.places), *(t.id for t in net.transitions)]
    if not nodes:
        return net
    rank, back = ranks(net)
    ordering = order(nodes, rank, [(a.source, a.target) for a in net.arcs], frozenset(back))
    cols = columns(net, rank, ordering)
    paths, pitch = routes(ordering, rank, cols)

    def where(n: str) -> tuple[float, float]:
        return (cols.node[n] - HALF, row_top(rank[n], pitch))

    def bend(a: Arc) -> Arc:
        key = (a.source, a.target)
        down = key in ordering.link_of
        path = paths[ordering.link_of[key] if down else ordering.link_of[(a.target, a.source)]]
        return Arc(a.source, a.target, a.weight, a.inhibitor, path if down else path[::-1])

    return net.with_nodes(
        places=tuple(replace(p, position=where(p.id), label_offset=label_offset(p.id))
                     for p in net.places),
        transitions=tuple(replace(t, position=where(t.id), label_offset=label_offset(t.id))
                          for t in net.transitions),
        arcs=tuple(bend(a) for a in net.arcs),
    )
