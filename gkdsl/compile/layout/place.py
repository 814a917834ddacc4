"""Pixel columns of the nodes and of the routes passing a row, from igraph's order.

Each row is a strip ROW px tall: the nodes at its top with their names to
their right (as PIPE places them), then room for the arcs' ports. Within a row
the nodes keep igraph's order and, where there is room, its x; a node takes
its own width and its name's (PIPE writes the id), so no two names overlap.
A route passing a row takes a narrow slot of its own, so it never runs over a
node there. A loop's way back up keeps to the right of every row it passes.

In the full net the layers stand in bands, left to right: environment,
executor, coordinator (an action place stands with the plan that starts it).
Each predicate's NOT_X sits right of its X.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, replace

from gkdsl.compile.layout.geometry import SIZE, label_width
from gkdsl.compile.layout.order import Ordering
from gkdsl.compile.layout.rank import is_predicate, pair_key
from gkdsl.net.model import Layer, Net

ROW = 110.0  # px from one row's top to the next
MARGIN = 60.0
UNIT = 40.0  # px per unit of igraph's x, where the names leave room
GAP = 16.0  # between a name and the next node on its row
NAME_X = SIZE + 2.0  # a name starts this far right of its node's position
SLOT = 10.0  # width a passing route takes
BAND_GAP = 80.0
SIDE = 1e6  # igraph x given to a loop's way back: right of everything
BANDS = (Layer.ENVIRONMENT, Layer.EXECUTOR, Layer.COORDINATOR, Layer.EXTERNAL)


@dataclass(frozen=True)
class Item:
    key: str | tuple[int, int]  # a node id, or (link, row) for a route passing the row
    desired: float
    left: float  # extent left of the centre
    right: float  # extent right of the centre, name included


@dataclass(frozen=True)
class Columns:
    node: dict[str, float]  # centre x of each node
    passing: dict[tuple[int, int], float]  # x of each link on each row it passes


def row_top(row: int, pitch: float = ROW) -> float:
    return MARGIN + row * pitch


def note(net: Net, node_id: str) -> str:
    """The second line under a choice option's name: its option and weight."""
    if node_id in net.place_index:
        return ""
    t = net.transition(node_id)
    return f"{t.decision[1]}: w={t.rate:g}" if t.decision else ""


def _band(net: Net, node_id: str) -> int:
    if node_id in net.place_index:
        p = net.place(node_id)
        layer = Layer.COORDINATOR if p.label.startswith("action.") else p.layer
    else:
        layer = net.transition(node_id).layer
    return BANDS.index(layer)


def _rows(net: Net, rank: dict[str, int], ordering: Ordering) -> dict[tuple[int, int], list[Item]]:
    """(band, row) -> its items in order."""
    bands = {n: _band(net, n) for n in rank}
    if len(set(bands.values())) == 1:
        bands = dict.fromkeys(rank, 0)
    rows: dict[tuple[int, int], list[Item]] = defaultdict(list)
    for n in rank:
        name = max(label_width(n), label_width(note(net, n)))
        rows[(bands[n], rank[n])].append(Item(n, ordering.x[n], SIZE / 2 + GAP / 2,
                                              NAME_X - SIZE / 2 + name + GAP / 2))
    for i, link in enumerate(ordering.links):
        first = rank[link.upper] + 1
        # a way back up (a loop) keeps to the side, the outer loop outside the inner
        side = (SIDE + len(link.dummies)) if (link.lower, link.upper) in ordering.back else None
        for k, x in enumerate(link.dummies):
            rows[(bands[link.upper], first + k)].append(
                Item((i, first + k), x if side is None else side, SLOT / 2, SLOT / 2))
    for items in rows.values():
        items.sort(key=lambda it: (it.desired, str(it.key)))
        _pairs_together(net, items)
    return rows


def _pairs_together(net: Net, items: list[Item]) -> None:
    """Move each NOT_X right after its X (both are on one row by construction)."""
    negatives = {pair_key(net, it.key): it for it in items
                 if isinstance(it.key, str) and is_predicate(net, it.key)
                 and net.place(it.key).label.startswith("predicate.NOT_")}
    if not negatives:
        return
    moved = {it.key for it in negatives.values()}
    kept = [it for it in items if it.key not in moved]
    items.clear()
    for it in kept:
        items.append(it)
        if isinstance(it.key, str) and is_predicate(net, it.key):
            partner = negatives.pop(pair_key(net, it.key), None)
            if partner is not None:
                items.append(replace(partner, desired=it.desired))
    items.extend(negatives.values())  # a NOT_X without its X


def columns(net: Net, rank: dict[str, int], ordering: Ordering) -> Columns:
    rows = _rows(net, rank, ordering)
    centres: dict[str | tuple[int, int], float] = {}
    left = MARGIN
    for band in sorted({b for b, _ in rows}):
        mine = {r: items for (b, r), items in rows.items() if b == band}
        low = min(it.desired for items in mine.values() for it in items if it.desired < SIDE)
        right = left
        for items in mine.values():
            edge = left
            for it in items:  # keep igraph's x where the names leave room
                wanted = left + (it.desired - low) * UNIT if it.desired < SIDE else edge
                c = max(wanted + it.left, edge + it.left)
                centres[it.key] = c
                edge = c + it.right
            right = max(right, edge)
        left = right + BAND_GAP
    node = {k: v for k, v in centres.items() if isinstance(k, str)}
    passing = {k: v for k, v in centres.items() if isinstance(k, tuple)}
    return Columns(node, passing)
