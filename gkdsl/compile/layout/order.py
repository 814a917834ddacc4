"""Crossing reduction: the order of the nodes within each row, by igraph's Sugiyama layout.

The rows are ours (rank.py); igraph's ``layout_sugiyama`` only orders each
row (barycentre sweeps) and adds a dummy vertex wherever a link passes a row
without stopping, which is where that link's route will pass it. igraph is a
C library: deterministic for a given input, and fast enough to run over the
whole net (its sweeps are linear in the vertices and links per iteration).

A test arc pair (to a place and back) is one link: both arcs share its route.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from functools import cache
from typing import Any

# Barycentre sweeps: 10, 30, 100 and 300 gave the same crossings on every goalkeeper
# net and layer; the rows (rank.py) decide more than the sweeps do.
SWEEPS = 10


@dataclass(frozen=True)
class Link:
    """One route between two nodes, ``upper`` on the lower-numbered row."""

    upper: str
    lower: str
    dummies: tuple[float, ...]  # igraph x on each row strictly between the two


@dataclass(frozen=True)
class Ordering:
    x: dict[str, float]  # each node's igraph x (its order within its row)
    links: tuple[Link, ...]
    link_of: dict[tuple[str, str], int]  # (upper, lower) -> index in links
    back: frozenset[tuple[str, str]]  # arcs that go back up (a loop's way back)


def order(nodes: list[str], rank: dict[str, int], arcs: list[tuple[str, str]],
          back: frozenset[tuple[str, str]] = frozenset()) -> Ordering:
    index = {n: i for i, n in enumerate(nodes)}
    pairs: dict[tuple[str, str], int] = {}
    for s, t in arcs:
        key = (s, t) if rank[s] < rank[t] else (t, s)
        pairs.setdefault(key, len(pairs))
    edges = [(index[u], index[v]) for u, v in pairs]
    x: dict[str, float] = {}
    routing: list[list[list[float]]] = [[] for _ in edges]
    width = 0.0
    for members, mine in _connected(len(nodes), edges):
        local = {v: j for j, v in enumerate(members)}
        coords, routes = _sugiyama([rank[nodes[i]] for i in members],
                                   [(local[edges[k][0]], local[edges[k][1]]) for k in mine])
        for i, (cx, _) in zip(members, coords, strict=True):
            x[nodes[i]] = width + float(cx)
        for k, route in zip(mine, routes, strict=True):
            routing[k] = [[width + float(px), float(py)] for px, py in route]
        width += max((float(c[0]) for c in coords), default=0.0) + 1.0
    links = tuple(Link(u, v, _per_row((x[u], rank[u]), route, (x[v], rank[v])))
                  for (u, v), route in zip(pairs, routing, strict=True))
    return Ordering(x, links, pairs, back)


def _connected(count: int, edges: list[tuple[int, int]]
               ) -> list[tuple[list[int], list[int]]]:
    """The graph's connected pieces, each (its vertices, its edges' indices), in the
    order of their first vertex. igraph 1.0's Sugiyama layout crashes (a segmentation
    fault) on some graphs of several pieces, a team's net laid out as one block."""
    parent = list(range(count))

    def find(v: int) -> int:
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for u, v in edges:
        parent[find(u)] = find(v)
    pieces: dict[int, tuple[list[int], list[int]]] = {}
    for v in range(count):
        pieces.setdefault(find(v), ([], []))[0].append(v)
    for k, (u, _) in enumerate(edges):
        pieces[find(u)][1].append(k)
    return list(pieces.values())


def _sugiyama(layers: list[int], edges: list[tuple[int, int]]) -> tuple[Any, Any]:
    """igraph's Sugiyama order of one piece: its vertices' coordinates, its edges' routes.

    igraph's C core directly: Graph() imports numpy (0.1 s of every compile) only to
    ask whether the edges are an array; Graph.layout_sugiyama calls the same method
    with these arguments (hgap 1, vgap 1, no weights) and wraps it in a Layout."""
    base = _igraph().GraphBase
    return base._layout_sugiyama(base(len(layers), edges, True), layers, None, 1, 1, SWEEPS)


@cache
def _igraph() -> Any:
    """igraph, imported when the first net is laid out, without matplotlib.

    At import, igraph's drawing code imports ``matplotlib.pyplot`` whenever
    matplotlib is installed (the ``plot`` extra): 0.7 s of every compile, and of
    ``check`` on a PNML file, for plotting that gkdsl never asks igraph for. A
    ``None`` in ``sys.modules`` makes that import fail, so igraph falls back to its
    stand-in; the entry is taken out again at once, so a later ``import matplotlib``
    (the experiments' plots) works as usual.
    """
    if "matplotlib" in sys.modules:
        import igraph
        return igraph
    sys.modules["matplotlib"] = None  # type: ignore[assignment]
    try:
        import igraph
    finally:
        del sys.modules["matplotlib"]
    return igraph


def _per_row(start: tuple[float, int], route: list[list[float]],
             end: tuple[float, int]) -> tuple[float, ...]:
    """igraph leaves out the dummies in line with their neighbours: put one back per row."""
    path = [(start[0], float(start[1])), *((float(p[0]), float(p[1])) for p in route),
            (end[0], float(end[1]))]
    out: list[float] = []
    k = 0
    for row in range(start[1] + 1, end[1]):
        while path[k + 1][1] < row:
            k += 1
        (x0, y0), (x1, y1) = path[k], path[k + 1]
        out.append(x0 + (x1 - x0) * (row - y0) / (y1 - y0))
    return tuple(out)
