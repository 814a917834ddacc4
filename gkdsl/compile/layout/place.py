"""Pixel columns of the nodes and of the routes passing a row, from igraph's order.

Each row is a strip ROW px tall: the nodes at its top with their names to
their right (as PIPE places them), then room for the arcs' ports. Within a row
the nodes keep igraph's order and, where there is room, its x; a node takes
its own width and its name's (PIPE writes the id), so no two names overlap.
A route passing a row takes a narrow slot of its own, so it never runs over a
node there. A loop's way back up keeps to the right of every row it passes.

In the full net the layers stand in bands, left to right: environment,
executor, coordinator (an action place stands with the plan that starts it);
within the coordinator, each called task's plan is a column of its own, right
of its caller's, so a sub-task reads as a block. Of a team, each robot's bands
stand in rows of their own (rank.py), below the world's, from the left edge.
Each predicate's NOT_X sits right of its X.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass

from gkdsl.compile.layout.geometry import SIZE, label_width
from gkdsl.compile.layout.order import Ordering
from gkdsl.compile.layout.owner import Owners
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
# Of the gaps igraph's x leave in a column, the part kept. Measured on the goalkeeper's
# full net (crossings, width in px): all 5,599 and 37,380; none 5,809 and 15,915;
# a quarter 5,535 and 20,485 (before the sub-task columns: 5,635 and 16,687).
KEPT = 0.25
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


Band = tuple[int, int, int]  # (robot, layer, task column): sorted, the order left to right


def _layer(net: Net, node_id: str) -> int:
    if node_id in net.place_index:
        p = net.place(node_id)
        layer = Layer.COORDINATOR if p.label.startswith("action.") else p.layer
    else:
        layer = net.transition(node_id).layer
    return BANDS.index(layer)


def _bands(net: Net, rank: dict[str, int], who: Owners) -> dict[str, Band]:
    """Each node's band. A called task's plan is a column of its own, right of its
    caller's; a robot's bands start again at the left edge, in rows of its own."""
    coordinator = BANDS.index(Layer.COORDINATOR)
    bands = {}
    for n in rank:
        layer = _layer(net, n)
        bands[n] = (who.group[n], layer, who.task[n] if layer == coordinator else 0)
    if len({b[1:] for b in bands.values()}) == 1:
        bands = {n: (b[0], 0, 0) for n, b in bands.items()}
    return bands


def _rows(net: Net, rank: dict[str, int], ordering: Ordering,
          bands: dict[str, Band]) -> dict[tuple[Band, int], list[Item]]:
    """(band, row) -> its items in order."""
    group_of_row = {rank[n]: b[0] for n, b in bands.items()}
    rows: dict[tuple[Band, int], list[Item]] = defaultdict(list)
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
        _, layer, task = bands[link.upper]
        for k, x in enumerate(link.dummies):  # in the column of its upper end, of the row's robot
            band = (group_of_row[first + k], layer, task)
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


def columns(net: Net, rank: dict[str, int], ordering: Ordering, who: Owners) -> Columns:
    bands = _bands(net, rank, who)
    rows = _rows(net, rank, ordering, bands)
    centres: dict[str | tuple[int, int], float] = {}
    left = MARGIN
    robot = 0
    of_band: dict[Band, list[list[Item]]] = defaultdict(list)
    for (b, _), items in rows.items():
        of_band[b].append(items)
    for band in sorted(of_band):
        if band[0] != robot:  # each robot's rows start again at the left edge
            robot, left = band[0], MARGIN
        mine = of_band[band]
        # igraph orders whole rows, so one column's x leave gaps where the other
        # columns' nodes stand: keep a quarter of each gap (see KEPT)
        xs = sorted({it[0] for items in mine for it in items if it[0] < SIDE})
        dense = {x: i + KEPT * (x - xs[0] - i) for i, x in enumerate(xs)}
        right = left
        for items in mine:
            edge = left
            for desired, _, key, before, after in items:  # igraph's x where names leave room
                wanted = left + dense[desired] * UNIT if desired < SIDE else edge
                c = max(wanted, edge) + before
                centres[key] = c
                edge = c + after
            right = max(right, edge)
        left = right + BAND_GAP
    node = {k: v for k, v in centres.items() if isinstance(k, str)}
    passing = {k: v for k, v in centres.items() if isinstance(k, tuple)}
    row_right: dict[int, float] = defaultdict(float)  # the right edge of each row's items
    for (_, row), items in rows.items():
        for it in items:
            row_right[row] = max(row_right[row], centres[it[2]] + it[4])
    _straighten(ordering, rank, passing, row_right)
    return Columns(node, passing)


def _straighten(ordering: Ordering, rank: dict[str, int],
                passing: dict[tuple[int, int], float], row_right: dict[int, float]) -> None:
    """A loop's way back runs up in one straight line, right of the rows it passes.

    Only moves rightwards, where a row holds nothing but other ways back: the
    inner loops are done first, and an outer one keeps outside them. Pushed past
    its own column by an inner loop of another (a sub-task's), it keeps right of
    everything on the rows it passes, so that it runs over no node there.
    """
    used: dict[int, float] = {}  # row -> x of the last way back placed there
    loops = sorted((len(link.dummies), i) for i, link in enumerate(ordering.links)
                   if link.dummies and (link.lower, link.upper) in ordering.back)
    for _, i in loops:
        rows = range(rank[ordering.links[i].upper] + 1, rank[ordering.links[i].lower])
        own = max(passing[(i, r)] for r in rows)
        x = max(own, max((used[r] + SLOT for r in rows if r in used), default=0.0))
        if x > own:
            x = max(x, max(row_right[r] for r in rows) + SLOT)
        for r in rows:
            passing[(i, r)] = x
            used[r] = x
