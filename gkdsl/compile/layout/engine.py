"""Pass 6: draw the net the way the paper's figures are drawn, so it reads in PIPE.

Four steps, each its own module:

- rank.py: rows; the plan top to bottom in step order, choices on one row,
  loops back up, actions beside their steps, each predicate pair on a row of
  its own next to the transitions that test it (a net from a file without
  gkdsl's layers gets a plain longest-path layering);
- order.py: the order within each row, by igraph's Sugiyama crossing
  reduction (compared with grandalf in the commit that chose it);
- owner.py: whose each node is (a team's robot, a task's plan), read from labels;
- place.py: pixel columns, wide enough for the names, layers in bands, each
  called task's plan a column of its own; a team's robots in rows of their own;
- route.py: arc routes as PIPE arc points, so no arc runs over a node or
  along another, and name offsets, so no name covers a node or a name.

Output is a function of the net alone (igraph is deterministic), and every
step is linear in the net's size but igraph's sweeps, which are linear per sweep.
"""

from __future__ import annotations

from gkdsl.compile.layout.blocks import extent, pieces, shelves
from gkdsl.compile.layout.geometry import HALF
from gkdsl.compile.layout.order import order
from gkdsl.compile.layout.owner import owners
from gkdsl.compile.layout.place import columns, row_top
from gkdsl.compile.layout.rank import ranks
from gkdsl.compile.layout.route import label_offset, routes
from gkdsl.net.model import Arc, Net, Place, Transition

Point = tuple[float, float]
Placed = tuple[dict[str, Point], dict[tuple[str, str], tuple[Point, ...]]]


def layout(net: Net) -> Net:
    # A team's robots stand in rows of their own (rank.py): the whole net is one
    # block, so that no piece packed in a shelf lands in another robot's rows.
    parts = [net] if max(owners(net).group.values(), default=0) else pieces(net)
    if len(parts) == 1:
        return _placed(net, *_block(net))
    laid = [(part, _block(part)) for part in parts]
    shifts = shelves([extent(_placed(part, *placed)) for part, placed in laid])
    where: dict[str, Point] = {}
    bends: dict[tuple[str, str], tuple[Point, ...]] = {}
    for (_, (at, bent)), (dx, dy) in zip(laid, shifts, strict=True):
        for n, (x, y) in at.items():
            where[n] = (x + dx, y + dy)
        for key, points in bent.items():
            bends[key] = tuple((x + dx, y + dy) for x, y in points)
    return _placed(net, where, bends)


def _placed(net: Net, where: dict[str, Point],
            bends: dict[tuple[str, str], tuple[Point, ...]]) -> Net:
    """The net with its positions, name offsets and arc points, each node made once
    with its constructor (dataclasses.replace, once per node and piece, took a tenth
    of a large compile; test_layout checks that no other field is lost)."""
    if not where:
        return net
    return net.with_nodes(
        places=tuple(Place(id=p.id, label=p.label, initial=p.initial, layer=p.layer,
                           origin=p.origin, position=where[p.id], capacity=p.capacity,
                           label_offset=label_offset(p.id)) for p in net.places),
        transitions=tuple(Transition(id=t.id, label=t.label, kind=t.kind, rate=t.rate,
                                     priority=t.priority, server=t.server, layer=t.layer,
                                     origin=t.origin, position=where[t.id],
                                     decision=t.decision, label_offset=label_offset(t.id))
                          for t in net.transitions),
        arcs=tuple(Arc(a.source, a.target, a.weight, a.inhibitor, bends[(a.source, a.target)])
                   for a in net.arcs),
    )


def _block(net: Net) -> Placed:
    """One connected piece: rows, order, columns, routes; its positions and bends."""
    nodes = [*(p.id for p in net.places), *(t.id for t in net.transitions)]
    if not nodes:
        return {}, {}
    who = owners(net)
    rank, back = ranks(net, who)
    ordering = order(nodes, rank, [(a.source, a.target) for a in net.arcs], frozenset(back))
    cols = columns(net, rank, ordering, who)
    paths, pitch = routes(ordering, rank, cols)
    where = {n: (cols.node[n] - HALF, row_top(rank[n], pitch)) for n in nodes}
    bends: dict[tuple[str, str], tuple[Point, ...]] = {}
    for a in net.arcs:
        key = (a.source, a.target)
        down = key in ordering.link_of
        path = paths[ordering.link_of[key] if down else ordering.link_of[(a.target, a.source)]]
        bends[key] = path if down else path[::-1]
    return where, bends
