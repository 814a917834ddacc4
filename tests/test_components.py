"""The strongly connected components check uses (with its shortcuts for acyclic
and strongly connected graphs) against scipy's general algorithm on random graphs
of every shape: the same partition and the same bottom components, and liveness
against a transition-by-transition reading of the bottom components."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components
from util import make_net

from gkdsl.analysis.graph import ReachabilityGraph, Semantics
from gkdsl.analysis.qualitative.properties import Analysis, _components, liveness

TRANSITIONS = 4


def _graph(src: np.ndarray, dst: np.ndarray, n: int, rng: np.random.Generator
           ) -> ReachabilityGraph:
    order = np.lexsort((dst, src))  # listed by source, as build_graph lists them
    net = make_net({"p": 1}, {f"t{i}": ("p", "p") for i in range(TRANSITIONS)})
    return ReachabilityGraph(net, Semantics.PT, np.zeros((n, 1), dtype=np.uint8),
                             src[order].astype(np.int64), dst[order].astype(np.int64),
                             rng.integers(0, TRANSITIONS, src.size).astype(np.int32),
                             np.zeros(n, dtype=bool))


def _shape(kind: str, n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    # a spanning tree from state 0, so that every state is reachable as in a real graph
    parent = np.array([rng.integers(0, v) for v in range(1, n)], dtype=np.int64)
    src, dst = list(parent), list(range(1, n))
    extra = rng.integers(0, n, (2, 3 * n))
    if kind == "acyclic":  # forward edges and self-loops only
        keep = extra[1] >= extra[0]
        src += list(extra[0][keep])
        dst += list(extra[1][keep])
    elif kind == "strongly connected":  # every state leads back to 0
        src += list(range(1, n)) + list(extra[0])
        dst += [0] * (n - 1) + list(extra[1])
    else:  # anything, a few edges back
        src += list(extra[0][: n // 2])
        dst += list(extra[1][: n // 2])
    # parallel edges, as two transitions between the same markings give
    return np.array(src + src[:3]), np.array(dst + dst[:3])


def _reference(graph: ReachabilityGraph) -> tuple[np.ndarray, np.ndarray]:
    n = graph.states
    adjacency = csr_matrix((np.ones(graph.edges), (graph.src, graph.dst)), shape=(n, n))
    count, labels = connected_components(adjacency, directed=True, connection="strong")
    bottom = np.ones(count, dtype=bool)
    leaving = labels[graph.src] != labels[graph.dst]
    bottom[labels[graph.src[leaving]]] = False
    return labels, bottom


def _same_partition(a: np.ndarray, b: np.ndarray) -> bool:
    pairs = np.unique(np.stack([a, b]), axis=1)
    return bool(pairs.shape[1] == np.unique(a).size == np.unique(b).size)


@pytest.mark.parametrize("kind", ["acyclic", "strongly connected", "general"])
@pytest.mark.parametrize("seed", range(6))
def test_components_as_scipy_finds_them(kind: str, seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 60))
    graph = _graph(*_shape(kind, n, rng), n, rng)
    mine = _components(graph)
    labels, bottom = _reference(graph)
    assert mine.count == bottom.size
    assert _same_partition(mine.labels, labels)
    # a state is in a bottom component in both readings, or in neither
    assert np.array_equal(mine.bottom[mine.labels], bottom[labels])
    # liveness: t is live iff it labels an edge inside every bottom component
    inside = bottom[labels[graph.src]] & (labels[graph.src] == labels[graph.dst])
    expected = [all(np.any(inside & (graph.transition == t) & (labels[graph.src] == c))
                    for c in np.flatnonzero(bottom)) for t in range(TRANSITIONS)]
    assert list(liveness(Analysis(graph)).live) == expected
