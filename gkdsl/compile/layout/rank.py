"""Which row (rank) each node goes in: the plan reads top to bottom in step order.

The *skeleton* is every node but the predicate places: the plan's control
places and transitions, the action places and their effect transitions, and
the environment's events. A depth-first walk from the initially marked places,
arcs in net order, meets the steps in the order the spec wrote them; the arcs
it finds going back to a node still on its path (a loop's way back up, an
effect's test of its action place) are the back arcs. Longest-path ranking of
the rest puts every step below the one before it, the options of a choice on
one row, an action place beside the running place of its step.

Predicate places are then put where their test arcs stay short: each pair X /
NOT_X on one row of its own between the skeleton rows, at the median row of
the transitions that use it. Events, whose only neighbours are predicates,
go just below their predicates. A net read from a file without gkdsl's layers
has no predicates: its ranking is the plain longest-path one. Of a team, the
world's rows come first, then each robot's (owner.py), so no row holds two robots.

Everything is one pass over the arcs and a sort per row: linear in the net.
"""

from __future__ import annotations

from collections import defaultdict

from gkdsl.compile.layout.geometry import SIZE, label_width
from gkdsl.compile.layout.owner import Owners
from gkdsl.net.model import Layer, Net

WRAP = 1500.0  # px: a plan-less net's predicates wrap into rows about this wide


def is_predicate(net: Net, node_id: str) -> bool:
    if node_id not in net.place_index:
        return False
    p = net.place(node_id)
    return p.layer is not Layer.EXTERNAL and p.label.startswith("predicate.")


def pair_key(net: Net, node_id: str) -> str:
    """X and NOT_X share a key: the positive predicate's label."""
    return net.place(node_id).label.replace("predicate.NOT_", "predicate.", 1)


def _back_arcs(order: list[str], succ: dict[str, list[str]],
               roots: list[str]) -> set[tuple[str, str]]:
    """Arcs to a node on the current depth-first path (iterative: plans nest deep)."""
    state: dict[str, int] = {}  # 1 on the path, 2 finished
    back: set[tuple[str, str]] = set()
    for root in [*roots, *order]:
        if root in state:
            continue
        state[root] = 1
        stack = [(root, iter(succ[root]))]
        while stack:
            node, children = stack[-1]
            child = next(children, None)
            if child is None:
                state[node] = 2
                stack.pop()
            elif state.get(child) == 1:
                back.add((node, child))
            elif child not in state:
                state[child] = 1
                stack.append((child, iter(succ[child])))
    return back


def _longest_path(order: list[str], succ: dict[str, list[str]],
                  back: set[tuple[str, str]]) -> dict[str, int]:
    indegree = dict.fromkeys(order, 0)
    for u in order:
        for v in succ[u]:
            if (u, v) not in back:
                indegree[v] += 1
    rank = dict.fromkeys(order, 0)
    ready = [u for u in reversed(order) if indegree[u] == 0]  # popped in net order
    while ready:
        u = ready.pop()
        for v in succ[u]:
            if (u, v) in back:
                continue
            rank[v] = max(rank[v], rank[u] + 1)
            indegree[v] -= 1
            if indegree[v] == 0:
                ready.append(v)
    return rank


def _median(values: list[int]) -> int:
    ordered = sorted(values)
    return ordered[(len(ordered) - 1) // 2]


def ranks(net: Net, who: Owners) -> tuple[dict[str, int], set[tuple[str, str]]]:
    """Each node's row, from 0 at the top, and the skeleton's back arcs."""
    every = [*(p.id for p in net.places), *(t.id for t in net.transitions)]
    predicates = {n for n in every if is_predicate(net, n)}
    neighbours: dict[str, list[str]] = defaultdict(list)
    succ: dict[str, list[str]] = {n: [] for n in every if n not in predicates}
    for a in net.arcs:
        neighbours[a.source].append(a.target)
        neighbours[a.target].append(a.source)
        if a.source in succ and a.target in succ:
            succ[a.source].append(a.target)
    # events and other nodes that touch only predicates are placed after them
    satellites = {n for n in succ if neighbours[n]
                  and all(m in predicates for m in neighbours[n])}
    order = [n for n in succ if n not in satellites]
    roots = [p.id for p in net.places if p.initial and p.id in succ and p.id not in satellites]
    back = _back_arcs(order, succ, roots)
    rank = {n: 2 * r for n, r in _longest_path(order, succ, back).items()}
    _place_predicates(net, predicates, neighbours, rank)
    for n in satellites:
        rank[n] = _median([rank[m] for m in neighbours[n]]) + 1
    return _stacked(every, rank, who.group), back


def _stacked(every: list[str], rank: dict[str, int], group: dict[str, int]) -> dict[str, int]:
    """Rows numbered from 0 without gaps; of a team, the world's rows first, then
    each robot's, so that each robot's plan stands in a band of its own."""
    used = sorted({(group[n], r) for n, r in rank.items()})
    compact = {gr: i for i, gr in enumerate(used)}
    return {n: compact[(group[n], rank[n])] for n in every}


def _place_predicates(net: Net, predicates: set[str], neighbours: dict[str, list[str]],
                      rank: dict[str, int]) -> None:
    """One odd row per pair, at the median row of the skeleton nodes that use it."""
    users: dict[str, list[int]] = defaultdict(list)
    members: dict[str, list[str]] = defaultdict(list)
    for p in net.places:
        if p.id in predicates:
            key = pair_key(net, p.id)
            members[key].append(p.id)
            users[key].extend(rank[m] for m in neighbours[p.id] if m in rank)
    wrap = _wrapped(members) if not any(users.values()) else {}
    for key, ids in members.items():
        row = _median(users[key]) + 1 if users[key] else wrap.get(key, 1)
        for pid in ids:
            rank[pid] = row


def _wrapped(members: dict[str, list[str]]) -> dict[str, int]:
    """Of a net with no plan (the environment layer): the predicate pairs in rows of
    about WRAP px, in net order, each row with its events under it (odd rows)."""
    row, width, out = 1, 0.0, {}
    for key, ids in members.items():
        wide = sum(SIZE + label_width(pid) + 2 * SIZE for pid in ids)
        if width and width + wide > WRAP:
            row, width = row + 4, 0.0
        out[key] = row
        width += wide
    return out
