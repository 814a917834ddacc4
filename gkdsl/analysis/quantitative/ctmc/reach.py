"""Reaching a condition: probability and mean time, and probability of reaching it by a time."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from gkdsl.analysis.graph import Condition, ReachabilityGraph
from gkdsl.analysis.quantitative.ctmc.chain import tangible_chain
from gkdsl.analysis.quantitative.ctmc.condition import holds
from gkdsl.analysis.quantitative.ctmc.linalg import Method, reachable, solver
from gkdsl.analysis.quantitative.ctmc.transient import Timed, distributions


@dataclass(frozen=True, slots=True)
class Reach:
    """Reaching a condition from the initial marking, vanishing markings included.

    ``mean_time`` is the unconditional expectation: finite only when reaching is
    certain (``certain``, decided on the graph, not by rounding), else infinite.
    ``conditional_mean_time`` is the mean over the runs that do reach it (nan when
    none does).
    """

    probability: float
    certain: bool
    mean_time: float
    conditional_mean_time: float


def reach(graph: ReachabilityGraph, condition: Condition, method: Method = "auto") -> Reach:
    target = holds(graph, condition)
    if target[0]:
        return Reach(1.0, True, 0.0, 0.0)
    chain = tangible_chain(graph, absorbing=target)
    goal = target[chain.tangible]
    q = chain.generator
    hopeful = reachable(q.T.tocsr(), goal) & ~goal  # can still get there
    h = goal.astype(float)
    u = np.zeros(chain.size)  # E[time until reaching, 0 when never]
    if np.any(hopeful):
        qs = q[hopeful].tocsr()
        solve = solver(-qs[:, hopeful].tocsr(), method)
        h[hopeful] = solve(np.asarray(qs[:, goal].sum(axis=1), dtype=float).ravel())
        # u = h / q_s + sum_j (q_sj / q_s) u_j, i.e. -Q_SS u_S = h_S.
        u[hopeful] = solve(h[hopeful])
    p = float(min(1.0, chain.initial @ h))
    expected = float(chain.initial @ u)
    started = reachable(q, chain.initial > 0)
    certain = bool(np.all(hopeful[started] | goal[started]))
    conditional = expected / p if p > 0 else math.nan
    return Reach(p, certain, conditional if certain else math.inf, conditional)


def reach_within(
    graph: ReachabilityGraph, condition: Condition, times: Sequence[float]
) -> np.ndarray:
    """P(condition held at some moment in [0, t]) for each t."""
    return within_times(graph, condition, times).values


def within_times(graph: ReachabilityGraph, condition: Condition, times: Sequence[float]
                 ) -> Timed:
    """P(condition held at some moment in [0, t]) for each t, vanishing markings
    included: the mass absorbed by the condition's markings made absorbing. A time
    beyond that chain's mixing gets its long run, P(ever C), with a bound."""
    target = holds(graph, condition)
    if target[0]:
        return Timed(np.ones(len(times)), (None,) * len(times))
    chain = tangible_chain(graph, absorbing=target)
    goal = target[chain.tangible]
    at, mixed = distributions(chain, times)
    return Timed(np.clip(at[:, goal].sum(axis=1), 0.0, 1.0), mixed)
