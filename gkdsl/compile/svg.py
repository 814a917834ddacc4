"""What the SVG template draws: the PIPE file's positions and routes, as PIPE draws them.

Places are circles holding their initial tokens (dots up to four, else the
number); immediate transitions are black bars, timed ones white boxes; arcs
end in an arrow, inhibitor arcs in a small circle, and a weight above 1 is
written by the arc. Names sit where the PIPE file's name offsets put them; an
alternative of a choice point also shows its option weight under its name.
Everything is computed here, so the template only prints it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from gkdsl.compile.layout.geometry import BAR, HALF, LINE, SIZE, centre, label_width, node
from gkdsl.net.model import Arc, Net

MARGIN = 20.0
Point = tuple[float, float]


@dataclass(frozen=True)
class Line:
    points: str  # "x,y x,y ..." of the polyline, clipped at the nodes' outlines
    inhibitor: bool
    weight: str  # "" for weight 1
    weight_at: Point


@dataclass(frozen=True)
class Shape:
    x: float
    y: float
    place: bool
    immediate: bool
    tokens: tuple[Point, ...]  # dot centres
    count: str  # the number when there are too many tokens for dots


@dataclass(frozen=True)
class Label:
    x: float
    y: float  # baseline of the first line
    text: str
    note: str  # second line: a choice option's weight


@dataclass(frozen=True)
class Picture:
    width: float
    height: float
    title: str
    lines: tuple[Line, ...]
    shapes: tuple[Shape, ...]
    labels: tuple[Label, ...]


def _num(value: float) -> str:
    return f"{value:.1f}".rstrip("0").rstrip(".")


def _clip(net: Net, node_id: str, inside: Point, outside: Point) -> Point:
    """Where the stretch from a node's centre towards ``outside`` leaves the node."""
    dx, dy = outside[0] - inside[0], outside[1] - inside[1]
    length = math.hypot(dx, dy)
    if length == 0:
        return inside
    if node_id in net.place_index:
        t = HALF / length
    else:  # the bar: BAR / 2 either side, HALF above and below
        tx = (BAR / 2) / abs(dx) if dx else math.inf
        ty = HALF / abs(dy) if dy else math.inf
        t = min(tx, ty)
    t = min(t, 1.0)
    return (inside[0] + dx * t, inside[1] + dy * t)


def _line(net: Net, arc: Arc) -> Line:
    route = [centre(net, arc.source), *arc.points, centre(net, arc.target)]
    route[0] = _clip(net, arc.source, route[0], route[1])
    route[-1] = _clip(net, arc.target, route[-1], route[-2])
    a, b = route[-2], route[-1]
    mid = ((a[0] + b[0]) / 2 + 4, (a[1] + b[1]) / 2 - 4)
    return Line(" ".join(f"{_num(x)},{_num(y)}" for x, y in route), arc.inhibitor,
                "" if arc.weight == 1 else str(arc.weight), mid)


def _tokens(x: float, y: float, count: int) -> tuple[tuple[Point, ...], str]:
    cx, cy = x + HALF, y + HALF
    spots = {1: [(0, 0)], 2: [(-5, 0), (5, 0)], 3: [(-5, 4), (5, 4), (0, -5)],
             4: [(-5, -5), (5, -5), (-5, 5), (5, 5)]}
    if count in spots:
        return tuple((cx + dx, cy + dy) for dx, dy in spots[count]), ""
    return (), str(count) if count else ""


def picture(net: Net) -> Picture:
    shapes, labels = [], []
    right, bottom = 0.0, 0.0
    for nid in [*(p.id for p in net.places), *(t.id for t in net.transitions)]:
        n = node(net, nid)
        assert n.position is not None
        x, y = n.position
        is_place = nid in net.place_index
        dots, count = _tokens(x, y, getattr(n, "initial", 0)) if is_place else ((), "")
        shapes.append(Shape(x, y, is_place, not is_place and getattr(n, "immediate", False),
                            dots, count))
        decision = getattr(n, "decision", None)
        note = f"{decision[1]}: w={getattr(n, 'rate', 1.0):g}" if decision else ""
        lx, ly = x + n.label_offset[0], y + n.label_offset[1]
        labels.append(Label(lx, ly + LINE - 3, nid, note))
        width = max(label_width(nid), label_width(note))
        right = max(right, x + SIZE, lx + width)
        bottom = max(bottom, y + SIZE, ly + LINE * (2 if note else 1))
    lines = [_line(net, a) for a in net.arcs]
    for a in net.arcs:
        for px, py in a.points:
            right, bottom = max(right, px), max(bottom, py)
    return Picture(right + MARGIN, bottom + MARGIN, net.name, tuple(lines), tuple(shapes),
                   tuple(labels))
