"""Pass 6: give every node a position so the net reads well when opened in PIPE.

Layers stand apart, left to right: predicate pairs, environment events, actions
with their effect transitions, then the plan, one column per task instance in
the order it was compiled. Every node sits on its own grid cell, so no two
overlap (tests pin a minimum spacing).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import replace

from gkdsl.net.model import Layer, Net, Place, Transition

CELL = 80.0  # grid pitch in PIPE pixels; a place is 30 px wide
MARGIN = 60.0
ROWS_PER_COLUMN = 24


def _grid(x0: float, count: int, columns: int = 1) -> Iterator[tuple[float, float]]:
    """Cells in ``columns``-wide groups, top to bottom, wrapping into new groups."""
    for i in range(count):
        row, col = divmod(i, columns)
        group, row = divmod(row, ROWS_PER_COLUMN)
        yield (x0 + (group * columns + col) * CELL, MARGIN + row * CELL)


def _width(cells: list[tuple[float, float]], x0: float) -> float:
    return (max(x for x, _ in cells) - x0 + CELL) if cells else 0.0


def layout(net: Net) -> Net:
    positions: dict[str, tuple[float, float]] = {}
    x = MARGIN
    x = _predicates(net, positions, x)
    x = _column_band(net, positions, x, [t for t in net.transitions
                                         if t.layer is Layer.ENVIRONMENT])
    x = _actions(net, positions, x)
    x = _coordinator(net, positions, x)
    every: list[Place | Transition] = [*net.places, *net.transitions]
    leftover = [n for n in every if n.id not in positions]
    _column_band(net, positions, x, leftover)
    return net.with_nodes(
        places=tuple(replace(p, position=positions[p.id]) for p in net.places),
        transitions=tuple(replace(t, position=positions[t.id]) for t in net.transitions),
    )


def _predicates(net: Net, pos: dict[str, tuple[float, float]], x0: float) -> float:
    """X and NOT_X side by side, one pair per row."""
    ordered: list[Place] = []
    for p in net.places:
        if p.label.startswith("predicate.") and not p.label.startswith("predicate.NOT_"):
            ordered.append(p)
            negative = net.place_by_label(p.label.replace("predicate.", "predicate.NOT_", 1))
            if negative is not None:
                ordered.append(negative)
    return _column_band(net, pos, x0, ordered)


def _column_band(net: Net, pos: dict[str, tuple[float, float]], x0: float,
                 nodes: Sequence[Place | Transition]) -> float:
    cells = list(_grid(x0, len(nodes), columns=2))
    for node, cell in zip(nodes, cells, strict=True):
        pos[node.id] = cell
    return x0 + _width(cells, x0) + (CELL if cells else 0.0)


def _actions(net: Net, pos: dict[str, tuple[float, float]], x0: float) -> float:
    """Each action place on a row with its effect transitions to its right."""
    actions = [p for p in net.places if p.label.startswith("action.")]
    effects = [t for t in net.transitions if t.layer is Layer.EXECUTOR]
    by_action: dict[str, list[Transition]] = {}  # grouped once: layout stays linear
    for t in effects:
        by_action.setdefault(t.label.split(".", 1)[0], []).append(t)
    width = 0.0
    y = MARGIN
    for p in actions:
        mine = by_action.get(p.label.removeprefix("action."), [])
        pos[p.id] = (x0, y)
        for i, t in enumerate(mine, start=1):
            pos[t.id] = (x0 + i * CELL, y)
        width = max(width, (len(mine) + 1) * CELL)
        y += CELL
    leftover = [t for t in effects if t.id not in pos]
    for t, (x, yy) in zip(leftover, _grid(x0, len(leftover)), strict=True):
        pos[t.id] = (x, yy + y)
    return x0 + width + (CELL if actions else 0.0)


def _coordinator(net: Net, pos: dict[str, tuple[float, float]], x0: float) -> float:
    """Task status places on top, then the plan's nodes column by column."""
    every: list[Place | Transition] = [*net.places, *net.transitions]
    nodes = [n for n in every if n.id not in pos and n.layer is Layer.COORDINATOR
             and not n.label.startswith(("predicate.", "action."))]
    status = [n for n in nodes if n.label.startswith("task.")]
    rest = [n for n in nodes if not n.label.startswith("task.")]
    for i, n in enumerate(status):
        pos[n.id] = (x0 + i * CELL, MARGIN)
    cells = [(x, y + CELL) for x, y in _grid(x0, len(rest))]
    for n, cell in zip(rest, cells, strict=True):
        pos[n.id] = cell
    used = cells + [(x0 + i * CELL, MARGIN) for i in range(len(status))]
    return x0 + _width(used, x0) + (CELL if used else 0.0)
