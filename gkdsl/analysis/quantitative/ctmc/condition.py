"""Which states of a reachability graph satisfy a condition (a conjunction of place tests)."""

from __future__ import annotations

import numpy as np

from gkdsl.analysis.graph import Condition, ReachabilityGraph
from gkdsl.source.diagnostics import error


def holds(graph: ReachabilityGraph, condition: Condition) -> np.ndarray:
    """Boolean mask over the graph's states: the markings where ``condition`` holds."""
    mask = np.ones(graph.states, dtype=bool)
    for test in condition:
        where = graph.net.place_index.get(test.place)
        if where is None:
            raise error("GK101", f"condition names an unknown place {test.place!r}")
        marked = graph.markings[:, where] > 0
        mask &= marked if test.positive else ~marked
    return mask
