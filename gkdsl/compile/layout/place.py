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
from dataclasses import dataclass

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


# A row's item: (igraph x, sequence number, key, extent left of the centre, extent
# right of it, name included). The key is a node id, or (link, row) for a route
# passing the row. Plain tuples: there is one per node and per passing route.
Item = tuple[float, int, "str | tuple[int, int]", float, float]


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
    seq = 0
    for n in rank:
        name = max(label_width(n), label_width(note(net, n)))
        rows[(bands[n], rank[n])].append((ordering.x[n], seq, n, SIZE / 2 + GAP / 2,
                                          NAME_X - SIZE / 2 + name + GAP / 2))
        seq += 1
    for i, link in enumerate(ordering.links):
        first = rank[link.upper] + 1
        # a way back up (a loop) keeps to the side, the outer loop outside the inner
        side = (SIDE + len(link.dummies)) if (link.lower, link.upper) in ordering.back else None
        band = bands[link.upper]
        for k, x in enumerate(link.dummies):
            rows[(band, first + k)].append((x if side is None else side, seq, (i, first + k),
                                            SLOT / 2, SLOT / 2))
            seq += 1
    negatives = {p.id: pair_key(net, p.id) for p in net.places
                 if is_predicate(net, p.id) and p.label.startswith("predicate.NOT_")}
    positives = {p.id: pair_key(net, p.id) for p in net.places
                 if is_predicate(net, p.id) and p.id not in negatives}
    for items in rows.values():
        items.sort()
        if negatives:
            _pairs_together(items, negatives, positives)
    return rows


def _pairs_together(items: list[Item], negatives: dict[str, str],
                    positives: dict[str, str]) -> None:
    """Move each NOT_X right after its X (both are on one row by construction)."""
    here = {positives[it[2]] for it in items if isinstance(it[2], str) and it[2] in positives}
    mine = {negatives[it[2]]: it for it in items
            if isinstance(it[2], str) and it[2] in negatives and negatives[it[2]] in here}
    if not mine:
        return
    kept = [it for it in items if not (isinstance(it[2], str) and it[2] in negatives
                                       and negatives[it[2]] in mine)]
    items.clear()
    for it in kept:
        items.append(it)
        key = positives.get(it[2]) if isinstance(it[2], str) else None
        partner = mine.pop(key, None) if key is not None else None
        if partner is not None:
            items.append((it[0], partner[1], partner[2], partner[3], partner[4]))
    items.extend(mine.values())  # a NOT_X whose X is on another row


def columns(net: Net, rank: dict[str, int], ordering: Ordering) -> Columns:
    rows = _rows(net, rank, ordering)
    centres: dict[str | tuple[int, int], float] = {}
    left = MARGIN
    for band in sorted({b for b, _ in rows}):
        mine = [items for (b, _), items in rows.items() if b == band]
        low = min((it[0] for items in mine for it in items if it[0] < SIDE), default=0.0)
        right = left
        for items in mine:
            edge = left
            for desired, _, key, before, after in items:  # igraph's x where names leave room
                wanted = left + (desired - low) * UNIT if desired < SIDE else edge
                c = max(wanted, edge) + before
                centres[key] = c
                edge = c + after
            right = max(right, edge)
        left = right + BAND_GAP
    node = {k: v for k, v in centres.items() if isinstance(k, str)}
    passing = {k: v for k, v in centres.items() if isinstance(k, tuple)}
    _straighten(ordering, rank, passing)
    return Columns(node, passing)


def _straighten(ordering: Ordering, rank: dict[str, int],
                passing: dict[tuple[int, int], float]) -> None:
    """A loop's way back runs up in one straight line, right of the rows it passes.

    Only moves rightwards, where a row holds nothing but other ways back: the
    inner loops are done first, and an outer one keeps outside them.
    """
    used: dict[int, float] = {}  # row -> x of the last way back placed there
    loops = sorted((len(link.dummies), i) for i, link in enumerate(ordering.links)
                   if link.dummies and (link.lower, link.upper) in ordering.back)
    for _, i in loops:
        rows = range(rank[ordering.links[i].upper] + 1, rank[ordering.links[i].lower])
        x = max(max(passing[(i, r)] for r in rows),
                max((used[r] + SLOT for r in rows if r in used), default=0.0))
        for r in rows:
            passing[(i, r)] = x
            used[r] = x
