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

import math
from collections import defaultdict

from gkdsl.compile.layout.geometry import LINE
from gkdsl.compile.layout.order import Ordering
from gkdsl.compile.layout.place import NAME_X, ROW, Columns, note, row_top

NAME_Y = 8.0  # the name's top, below the node's top: beside the node's middle
BELOW = NAME_Y + 2 * LINE + 10.0  # bottom ports, under two lines of name
ABOVE = -8.0  # top ports
SPREAD = 24.0  # the width over which one side's ports are spread
STEP = 6.0  # between two ports, where there is room
FLAT = 300.0  # a stretch reaching further sideways than this takes a level track
TRACK = 4.0  # between two level tracks
CROWD = 200  # with more long stretches in one gap, all take tracks (pairs cost k^2)

Point = tuple[float, float]


def label_offset(node_id: str) -> tuple[float, float]:
    """The name right of the node, clear of the ports under and above it."""
    return (NAME_X, NAME_Y)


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


def _columns(ordering: Ordering, rank: dict[str, int], cols: Columns) -> list[list[float]]:
    """Each link's x on every row it touches, top to bottom: its port, slots, port."""
    ports = _ports(ordering, rank, cols)
    out = []
    for i, link in enumerate(ordering.links):
        top, bottom = rank[link.upper], rank[link.lower]
        xs = [cols.node[link.upper] + ports[(i, link.upper)]]
        xs += [cols.passing[(i, row)] for row in range(top + 1, bottom)]
        xs.append(cols.node[link.lower] + ports[(i, link.lower)])
        out.append(xs)
    return out


def _close(a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Would two stretches across one gap (x at its top, x at its bottom) look like one?

    Judged at the least row pitch, where they are flattest: within a pixel of
    each other's line at both ends, along a shared stretch.
    """
    height = ROW - BELOW + ABOVE
    for p, q in ((a, b), (b, a)):
        length = math.hypot(p[1] - p[0], height)
        if max(abs(q[e] - p[e]) * height / length for e in (0, 1)) > 1.0:
            return False
    return min(max(a), max(b)) > max(min(a), min(b))


def _crowded(stretches: list[tuple[float, float, int]]) -> set[int]:
    """The links whose stretch would look like one with another's."""
    out: set[int] = set()
    for n, (a0, a1, i) in enumerate(stretches):
        for b0, b1, j in stretches[n + 1:]:
            if _close((a0, a1), (b0, b1)):
                out.update((i, j))
    return out


def _tracks(ordering: Ordering, rank: dict[str, int],
            xs: list[list[float]]) -> dict[tuple[int, int], int]:
    """(link, gap) -> its level track, for each long, nearly level stretch that
    would lie on top of another one in the same gap: it goes down to a track of
    its own instead, across, and down again. Other stretches cross straight."""
    flats: dict[int, list[tuple[float, float, int]]] = defaultdict(list)
    for i, link in enumerate(ordering.links):
        top = rank[link.upper]
        for k in range(len(xs[i]) - 1):
            if abs(xs[i][k + 1] - xs[i][k]) > FLAT:
                flats[top + k].append((xs[i][k], xs[i][k + 1], i))
    tracks = {}
    for gap, stretches in flats.items():
        stretches.sort()
        crowded = _crowded(stretches) if len(stretches) <= CROWD else {i for *_, i in stretches}
        for j, (*_, i) in enumerate(s for s in stretches if s[2] in crowded):
            tracks[(i, gap)] = j
    return tracks


def routes(ordering: Ordering, rank: dict[str, int],
           cols: Columns) -> tuple[list[tuple[Point, ...]], float]:
    """Each link's bend points, from its upper node down to its lower node, and the
    row pitch they need (taller when a gap holds many level tracks)."""
    xs = _columns(ordering, rank, cols)
    tracks = _tracks(ordering, rank, xs)
    on_tracks = {i for i, _ in tracks}
    busiest = max(tracks.values(), default=-1) + 1
    pitch = max(ROW, BELOW - ABOVE + TRACK * (busiest + 1))
    out = []
    for i, link in enumerate(ordering.links):
        top, bottom = rank[link.upper], rank[link.lower]
        x = xs[i]
        if i in on_tracks:
            out.append(_with_tracks(i, x, top, bottom, tracks, pitch))
            continue
        points: list[Point] = [(x[0], row_top(top, pitch) + BELOW)]
        for k in range(1, bottom - top):  # straight down each row the link passes
            y = row_top(top + k, pitch)
            points += [(x[k], y + ABOVE), (x[k], y + BELOW)]
        points.append((x[-1], row_top(bottom, pitch) + ABOVE))
        out.append(tuple(points))
    return out, pitch


def _with_tracks(i: int, x: list[float], top: int, bottom: int,
                 tracks: dict[tuple[int, int], int], pitch: float) -> tuple[Point, ...]:
    points: list[Point] = [(x[0], row_top(top, pitch) + BELOW)]
    for k, row in enumerate(range(top + 1, bottom + 1)):
        track = tracks.get((i, row - 1))
        if track is not None:
            level = row_top(row - 1, pitch) + BELOW + TRACK * (track + 1)
            points += [(x[k], level), (x[k + 1], level)]
        points.append((x[k + 1], row_top(row, pitch) + ABOVE))
        if row < bottom:
            points.append((x[k + 1], row_top(row, pitch) + BELOW))
    return tuple(points)


__all__ = ["label_offset", "note", "routes"]
