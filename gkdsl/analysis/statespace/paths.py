"""Shortest firing sequences: along the recorded BFS tree, or by a BFS over a graph's edges.

The explorer numbers states in BFS order and keeps, per state, its parent state
and the transition fired from it, so the tree path from state 0 is a shortest one.
"""

from __future__ import annotations

import numpy as np

from gkdsl.analysis.graph import ReachabilityGraph


def path_from_parents(parent: np.ndarray, parent_transition: np.ndarray, state: int) -> list[int]:
    """Transition indices along the BFS tree from state 0 to ``state`` (a shortest path)."""
    steps: list[int] = []
    while state > 0:
        steps.append(int(parent_transition[state]))
        state = int(parent[state])
    steps.reverse()
    return steps


def shortest_path(graph: ReachabilityGraph, state: int) -> list[int]:
    """A shortest firing sequence (transition indices) from the initial marking to ``state``.

    Uses the BFS tree that :func:`build_graph` records; for a graph built elsewhere it
    searches the edges breadth-first. Empty if ``state`` is 0 or unreachable.
    """
    if graph.parent is not None and graph.parent_transition is not None:
        return path_from_parents(graph.parent, graph.parent_transition, state)
    return _bfs_path(graph, state)


def _bfs_path(graph: ReachabilityGraph, state: int) -> list[int]:
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import breadth_first_order

    n = graph.states
    adjacency = csr_matrix((np.ones(graph.edges), (graph.src, graph.dst)), shape=(n, n))
    _, pred = breadth_first_order(adjacency, 0, directed=True, return_predecessors=True)
    if state != 0 and pred[state] < 0:
        return []
    # The lowest-numbered transition on each tree edge, as build_graph would choose.
    key = graph.src.astype(np.int64) * n + graph.dst
    order = np.lexsort((graph.transition, key))
    keys = key[order]
    steps: list[int] = []
    while state != 0:
        before = int(pred[state])
        at = int(np.searchsorted(keys, before * n + state))
        steps.append(int(graph.transition[order[at]]))
        state = before
    steps.reverse()
    return steps
