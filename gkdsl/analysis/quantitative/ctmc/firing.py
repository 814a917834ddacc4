"""Which edges of a reachability graph fire under GSPN semantics, and their rates or weights."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gkdsl.analysis.graph import ReachabilityGraph, Semantics
from gkdsl.net.model import Net, Server, Transition
from gkdsl.source.diagnostics import error
from gkdsl.source.span import Span


@dataclass(frozen=True)
class FiringEdges:
    """The edges of a graph that fire under GSPN semantics, and which states are vanishing."""

    keep: np.ndarray  # (edges,) the edge is a firing under GSPN semantics
    value: np.ndarray  # (edges,) its rate or branching probability
    vanishing: np.ndarray  # (states,) the state is left by immediate firings
    restricted: bool  # some edges were dropped, so some states may be unreachable


def firing_edges(graph: ReachabilityGraph, absorbing: np.ndarray | None) -> FiringEdges:
    """Which edges are GSPN firings, with their rates or probabilities."""
    net = graph.net
    _check_rates(graph)
    immediate = np.array([t.immediate for t in net.transitions], dtype=bool)
    priority = np.array([t.priority for t in net.transitions], dtype=np.int64)
    edge_immediate = immediate[graph.transition] if graph.edges else np.zeros(0, dtype=bool)
    # A state is vanishing when an immediate transition leaves it; deriving this
    # from the edges (rather than trusting a flag) also makes a PT graph usable.
    vanishing = np.zeros(graph.states, dtype=bool)
    vanishing[graph.src[edge_immediate]] = True
    if absorbing is not None:
        vanishing &= ~absorbing
    keep = np.where(vanishing[graph.src], edge_immediate, ~edge_immediate)
    keep &= _top_priority(graph, priority, edge_immediate)
    if absorbing is not None:
        keep &= ~absorbing[graph.src]
    value = np.where(vanishing[graph.src], _branching(graph, keep), _rates(graph, edge_immediate))
    restricted = absorbing is not None or graph.semantics is not Semantics.GSPN
    return FiringEdges(keep=keep, value=value, vanishing=vanishing, restricted=restricted)


def _check_rates(graph: ReachabilityGraph) -> None:
    used = np.unique(graph.transition)
    for t in (graph.net.transitions[i] for i in used):
        if not (math.isfinite(t.rate) and t.rate > 0):
            what = "weight" if t.immediate else "rate"
            raise error(
                "GK301", f"transition {t.label!r} has {what} {t.rate!r}", transition_span(t)
            )


def _top_priority(graph: ReachabilityGraph, priority: np.ndarray, imm: np.ndarray) -> np.ndarray:
    """Immediate edges of a lower priority than another immediate edge of the same
    state do not fire (only in PT graphs; a GSPN graph has none)."""
    if not graph.edges:
        return np.zeros(0, dtype=bool)
    edge_priority = np.where(imm, priority[graph.transition], np.iinfo(np.int64).min)
    best = np.full(graph.states, np.iinfo(np.int64).min)
    np.maximum.at(best, graph.src, edge_priority)
    return np.asarray(~imm | (edge_priority == best[graph.src]), dtype=bool)


def _branching(graph: ReachabilityGraph, keep: np.ndarray) -> np.ndarray:
    """Weight of each kept edge over the total weight kept at its source."""
    weight = np.array([t.rate for t in graph.net.transitions], dtype=float)
    w = np.where(keep, weight[graph.transition], 0.0) if graph.edges else np.zeros(0)
    total = np.bincount(graph.src, weights=w, minlength=graph.states)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(keep, w / total[graph.src], 0.0)


def _rates(graph: ReachabilityGraph, imm: np.ndarray) -> np.ndarray:
    """Rate of each exponential edge, times the enabling degree under infinite server."""
    return np.where(imm, 0.0, edge_values(graph))


def edge_values(graph: ReachabilityGraph) -> np.ndarray:
    """(edges,) the weight of each immediate edge, the rate of each exponential one
    (times its enabling degree under infinite server). GK301 for a rate or weight
    that is not a positive number, as a net read from PNML may have."""
    _check_rates(graph)
    net = graph.net
    base = np.array([t.rate for t in net.transitions], dtype=float)
    value = base[graph.transition] if graph.edges else np.zeros(0)
    for i, t in enumerate(net.transitions):
        if t.immediate or t.server is not Server.INFINITE:
            continue
        mask = graph.transition == i
        if mask.any():
            value[mask] *= _enabling_degree(net, i, graph.markings[graph.src[mask]])
    return value


def _enabling_degree(net: Net, t: int, markings: np.ndarray) -> np.ndarray:
    """min over input places of floor(M[p] / pre[t, p]); 1 for a transition
    without input places, which would otherwise have an infinite rate."""
    inputs = np.flatnonzero(net.pre[t])
    if inputs.size == 0:
        return np.ones(markings.shape[0])
    tokens = markings[:, inputs].astype(np.int64)
    return np.asarray(np.min(tokens // net.pre[t, inputs], axis=1), dtype=float)


def transition_span(t: Transition) -> Span | None:
    """Where in the spec a transition comes from, for diagnostics that point at it."""
    return t.origin.span if t.origin is not None else None
