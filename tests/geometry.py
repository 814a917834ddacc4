"""How readable a PIPE file is, measured with PIPE's own geometry.

A position is a node's top-left corner. A place is a 30 px circle; a
transition is a box 30 px tall, 10 px wide, centred in the 30 px square its
position starts (so every centre is position + 15). An arc runs from its
source's centre through the arc points PIPE keeps (all but the first and the
last ``<arcpath>``, which stand for the ends) to its target's centre.

PIPE writes a node's name (here: its id, which is what PIPE shows) with the
text's top-left corner at position + name offset. Label boxes are estimated
from the text length: 7 px per character (PIPE's 12 px sans-serif averages
6-7 px), 14 px tall. A label over its own node counts too.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

SIZE = 30.0
HALF = SIZE / 2
BAR = 10.0  # a transition's drawn width
CHAR = 7.0
LINE = 14.0
EPS = 0.5  # touching is not crossing


@dataclass(frozen=True)
class Node:
    id: str
    place: bool
    x: float
    y: float
    label_dx: float = 0.0
    label_dy: float = 0.0

    @property
    def centre(self) -> tuple[float, float]:
        return (self.x + HALF, self.y + HALF)

    def label_box(self) -> tuple[float, float, float, float]:
        x0, y0 = self.x + self.label_dx, self.y + self.label_dy
        return (x0, y0, x0 + CHAR * len(self.id), y0 + LINE)

    def box(self) -> tuple[float, float, float, float]:
        if self.place:
            return (self.x, self.y, self.x + SIZE, self.y + SIZE)
        cx = self.x + HALF
        return (cx - BAR / 2, self.y, cx + BAR / 2, self.y + SIZE)


@dataclass(frozen=True)
class Edge:
    source: str
    target: str
    points: tuple[tuple[float, float], ...]  # the whole route, centre to centre


@dataclass(frozen=True)
class Drawing:
    nodes: dict[str, Node]
    edges: tuple[Edge, ...]


def _offset(elem: ET.Element) -> tuple[float, float]:
    off = elem.find("name/graphics/offset")
    if off is None:
        return (0.0, 0.0)
    return (float(off.get("x", "0")), float(off.get("y", "0")))


def read_pipe(path: Path) -> Drawing:
    net = ET.parse(path).getroot().find("net")
    assert net is not None
    nodes: dict[str, Node] = {}
    for elem in net:
        if elem.tag in ("place", "transition"):
            pos = elem.find("graphics/position")
            assert pos is not None
            dx, dy = _offset(elem)
            nid = elem.get("id", "")
            nodes[nid] = Node(nid, elem.tag == "place", float(pos.get("x", "0")),
                              float(pos.get("y", "0")), dx, dy)
    edges = []
    for arc in net.findall("arc"):
        s, t = arc.get("source", ""), arc.get("target", "")
        kept = [(float(p.get("x", "0")), float(p.get("y", "0"))) for p in arc.findall("arcpath")]
        inner = tuple(kept[1:-1])
        edges.append(Edge(s, t, (nodes[s].centre, *inner, nodes[t].centre)))
    return Drawing(nodes, tuple(edges))


# -- segments ------------------------------------------------------------------

def _segments(d: Drawing) -> tuple[np.ndarray, np.ndarray]:
    """All segments as an (n, 4) array, and the index of the arc each belongs to."""
    rows, owner = [], []
    for i, e in enumerate(d.edges):
        for a, b in zip(e.points, e.points[1:], strict=False):
            if a != b:
                rows.append((*a, *b))
                owner.append(i)
    return np.array(rows, dtype=float).reshape(-1, 4), np.array(owner, dtype=int)


def _seg_hits_box(seg: np.ndarray, box: tuple[float, float, float, float]) -> np.ndarray:
    """Liang-Barsky: does each segment enter the box shrunk by EPS?"""
    x0, y0, x1, y1 = box[0] + EPS, box[1] + EPS, box[2] - EPS, box[3] - EPS
    px, py = seg[:, 0], seg[:, 1]
    dx, dy = seg[:, 2] - px, seg[:, 3] - py
    lo = np.zeros(len(seg))
    hi = np.ones(len(seg))
    ok = np.ones(len(seg), dtype=bool)
    for p, q in ((-dx, px - x0), (dx, x1 - px), (-dy, py - y0), (dy, y1 - py)):
        parallel = np.abs(p) < 1e-12
        ok &= ~(parallel & (q < 0))
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.where(parallel, 0.0, q / np.where(parallel, 1.0, p))
        lo = np.where(~parallel & (p < 0), np.maximum(lo, r), lo)
        hi = np.where(~parallel & (p > 0), np.minimum(hi, r), hi)
    return ok & (lo < hi)


def _seg_hits_circle(seg: np.ndarray, centre: tuple[float, float], r: float) -> np.ndarray:
    px, py = seg[:, 0], seg[:, 1]
    dx, dy = seg[:, 2] - px, seg[:, 3] - py
    length2 = dx * dx + dy * dy
    t = np.clip(((centre[0] - px) * dx + (centre[1] - py) * dy) / length2, 0.0, 1.0)
    cx, cy = px + t * dx - centre[0], py + t * dy - centre[1]
    return cx * cx + cy * cy < (r - EPS) ** 2


def arcs_over_nodes(d: Drawing) -> int:
    """(arc, node) pairs where the arc's route passes over a node it does not join."""
    seg, owner = _segments(d)
    count = 0
    for node in d.nodes.values():
        if node.place:
            hit = _seg_hits_circle(seg, node.centre, HALF)
        else:
            hit = _seg_hits_box(seg, node.box())
        arcs = {int(i) for i in owner[hit]}
        count += sum(1 for i in arcs if node.id not in (d.edges[i].source, d.edges[i].target))
    return count


def _read_pair(a: Edge, b: Edge) -> bool:
    """A test arc pair to a predicate and back may share one route."""
    return a.source == b.target and a.target == b.source and a.points == b.points[::-1]


def overlapping_arcs(d: Drawing) -> int:
    """Pairs of arcs with collinear segments that share a stretch longer than EPS."""
    seg, owner = _segments(d)
    p, q = seg[:, None, :], seg[None, :, :]
    ux, uy = p[..., 2] - p[..., 0], p[..., 3] - p[..., 1]
    length = np.hypot(ux, uy)
    # q's ends at distance < EPS from p's line
    cross1 = np.abs(ux * (q[..., 1] - p[..., 1]) - uy * (q[..., 0] - p[..., 0])) / length
    cross2 = np.abs(ux * (q[..., 3] - p[..., 1]) - uy * (q[..., 2] - p[..., 0])) / length
    t1 = (ux * (q[..., 0] - p[..., 0]) + uy * (q[..., 1] - p[..., 1])) / length
    t2 = (ux * (q[..., 2] - p[..., 0]) + uy * (q[..., 3] - p[..., 1])) / length
    shared = np.minimum(np.maximum(t1, t2), length) - np.maximum(np.minimum(t1, t2), 0.0)
    hit = (cross1 < EPS) & (cross2 < EPS) & (shared > EPS)
    pairs = set()
    for i, j in zip(*np.nonzero(hit), strict=True):
        a, b = int(owner[i]), int(owner[j])
        if a < b and not _read_pair(d.edges[a], d.edges[b]):
            pairs.add((a, b))
    return len(pairs)


def crossings(d: Drawing) -> int:
    """Points where segments of two different arcs cross properly (not at a shared end)."""
    seg, owner = _segments(d)
    a, b = seg[:, None, :], seg[None, :, :]

    def orient(px, py, qx, qy, rx, ry):  # type: ignore[no-untyped-def]
        return (qx - px) * (ry - py) - (qy - py) * (rx - px)

    o1 = orient(a[..., 0], a[..., 1], a[..., 2], a[..., 3], b[..., 0], b[..., 1])
    o2 = orient(a[..., 0], a[..., 1], a[..., 2], a[..., 3], b[..., 2], b[..., 3])
    o3 = orient(b[..., 0], b[..., 1], b[..., 2], b[..., 3], a[..., 0], a[..., 1])
    o4 = orient(b[..., 0], b[..., 1], b[..., 2], b[..., 3], a[..., 2], a[..., 3])
    tol = 1e-6
    proper = (o1 * o2 < -tol) & (o3 * o4 < -tol)
    upper = np.triu(np.ones(proper.shape, dtype=bool), 1)
    different = owner[:, None] != owner[None, :]
    return int(np.count_nonzero(proper & upper & different))


def _overlap(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    return a[0] < b[2] - EPS and b[0] < a[2] - EPS and a[1] < b[3] - EPS and b[1] < a[3] - EPS


def overlapping_labels(d: Drawing) -> int:
    """Label pairs that overlap, plus (label, node) pairs that do (own node included)."""
    nodes = sorted(d.nodes.values(), key=lambda n: n.id)
    labels = [n.label_box() for n in nodes]
    order = sorted(range(len(labels)), key=lambda i: labels[i][0])
    count = 0
    for k, i in enumerate(order):  # sweep in x: only neighbours in x can overlap
        for j in order[k + 1:]:
            if labels[j][0] >= labels[i][2]:
                break
            count += _overlap(labels[i], labels[j])
    boxes = [(n.x, n.y, n.x + SIZE, n.y + SIZE) if n.place else n.box() for n in nodes]
    for lab in labels:
        count += sum(_overlap(lab, box) for box in boxes)
    return count


def measure(d: Drawing) -> dict[str, int]:
    return {"nodes": len(d.nodes), "arcs over a node": arcs_over_nodes(d),
            "arcs on top of each other": overlapping_arcs(d), "crossings": crossings(d),
            "labels on top of each other": overlapping_labels(d)}


def plain_layered(d: Drawing, hgap: float = 60.0, vgap: float = 80.0) -> Drawing:
    """The same graph drawn by a plain Sugiyama layout (igraph's, no knowledge of the
    nodes' meaning): routes through its dummy vertices, labels centred below nodes."""
    import igraph

    ids = sorted(d.nodes)
    index = {n: i for i, n in enumerate(ids)}
    g = igraph.Graph(n=len(ids), edges=[(index[e.source], index[e.target]) for e in d.edges],
                     directed=True)
    layout = g.layout_sugiyama(maxiter=100)
    routes = layout.edge_routing
    xy = {n: (layout[index[n]][0] * hgap, layout[index[n]][1] * vgap) for n in ids}
    nodes = {n: Node(n, d.nodes[n].place, x, y, HALF - CHAR * len(n) / 2, SIZE + 2)
             for n, (x, y) in xy.items()}
    edges = []
    for e, route in zip(d.edges, routes, strict=True):
        inner = tuple((float(px) * hgap + HALF, float(py) * vgap + HALF) for px, py in route)
        edges.append(Edge(e.source, e.target,
                          (nodes[e.source].centre, *inner, nodes[e.target].centre)))
    return Drawing(nodes, tuple(edges))
