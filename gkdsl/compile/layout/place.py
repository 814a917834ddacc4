"""Pixel columns of the nodes and of the routes passing a row, from igraph's order.

Each row is a strip ROW px tall: the nodes at its top, their names under
them, then room for the arcs' ports. Within a row the nodes keep igraph's
order and, where there is room, its x; a node takes the width of its name
(PIPE writes the id), so no two names overlap. A route passing a row takes a
narrow slot of its own, so it never runs over a node there.

In the full net the layers stand in bands, left to right: environment,
executor, coordinator (an action place stands with the plan that starts it).
Each predicate's NOT_X sits right of its X.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass

from gkdsl.compile.layout.geometry import SIZE, label_width
from gkdsl.compile.layout.order import Ordering
from gkdsl.compile.layout.rank import is_predicate, pair_key
from gkdsl.net.model import Layer, Net

ROW = 130.0  # px from one row's top to the next
MARGIN = 60.0
UNIT = 40.0  # px per unit of igraph's x, where the names leave room
GAP = 14.0  # between two names on a row
SLOT = 10.0  # width a passing route takes
BAND_GAP = 80.0
BANDS = (Layer.ENVIRONMENT, Layer.EXECUTOR, Layer.COORDINATOR, Layer.EXTERNAL)


@dataclass(frozen=True)
class Item:
    key: str | tuple[int, int]  # a node id, or (link, row) for a route passing the row
    desired: float
    width: float


@dataclass(frozen=True)
class Columns:
    node: dict[str, float]  # centre x of each node
    passing: dict[tuple[int, int], float]  # x of each link on each row it passes


def row_top(row: int) -> float:
    return MARGIN + row * ROW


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
        width = max(SIZE, label_width(n), label_width(note(net, n))) + GAP
        rows[(bands[n], rank[n])].append(Item(n, ordering.x[n], width))
    for i, link in enumerate(ordering.links):
        first = rank[link.upper] + 1
        for k, x in enumerate(link.dummies):
            rows[(bands[link.upper], first + k)].append(Item((i, first + k), x, SLOT))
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
                items.append(Item(partner.key, it.desired, partner.width))
    items.extend(negatives.values())  # a NOT_X without its X


def columns(net: Net, rank: dict[str, int], ordering: Ordering) -> Columns:
    rows = _rows(net, rank, ordering)
    centres: dict[str | tuple[int, int], float] = {}
    left = MARGIN
    for band in sorted({b for b, _ in rows}):
        mine = {r: items for (b, r), items in rows.items() if b == band}
        low = min(it.desired for items in mine.values() for it in items) * UNIT
        right = left
        for items in mine.values():
            edge = left
            for it in items:  # keep igraph's x where the names leave room
                c = max(left + (it.desired * UNIT - low) + it.width / 2, edge + it.width / 2)
                centres[it.key] = c
                edge = c + it.width / 2
            right = max(right, edge)
        left = right + BAND_GAP
    node = {k: v for k, v in centres.items() if isinstance(k, str)}
    passing = {k: v for k, v in centres.items() if isinstance(k, tuple)}
    return Columns(node, passing)
