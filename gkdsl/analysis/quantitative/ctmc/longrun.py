"""Long-run measures: probability of a condition, tokens, throughputs, visits, recurrence."""

from __future__ import annotations

import math

import numpy as np

from gkdsl.analysis.graph import Condition
from gkdsl.analysis.quantitative.ctmc.condition import holds
from gkdsl.analysis.quantitative.ctmc.steady import SteadyState


def probability(steady: SteadyState, condition: Condition) -> float:
    """Long-run fraction of time the condition holds. Vanishing markings take no
    time, so a condition true only in vanishing markings has probability 0."""
    chain = steady.chain
    return float(steady.distribution @ holds(chain.graph, condition)[chain.tangible])


def expected_tokens(steady: SteadyState) -> np.ndarray:
    """(places,) long-run mean number of tokens in each place, in net order."""
    chain = steady.chain
    tokens = chain.graph.markings[chain.tangible].astype(float)
    return np.asarray(steady.distribution @ tokens, dtype=float)


def throughput(steady: SteadyState) -> np.ndarray:
    """(transitions,) long-run firings per unit time, in net order.

    An exponential transition fires at sum pi(m) rate(t, m); an immediate one at
    the rate of visits to each vanishing marking times its branching probability
    there, the visits counting those passed on along chains of vanishing markings.
    """
    return np.bincount(
        steady.chain.graph.transition,
        weights=_edge_flow(steady),
        minlength=len(steady.chain.graph.net.transitions),
    ).astype(float)


def _edge_flow(steady: SteadyState) -> np.ndarray:
    """(edges,) long-run firings per unit time along each edge."""
    chain = steady.chain
    graph = chain.graph
    at_state = np.zeros(graph.states)
    at_state[chain.tangible] = steady.distribution
    at_state[chain.vanishing] = steady.vanishing_visits
    return at_state[graph.src] * chain.edge_value


def visit_rates(steady: SteadyState) -> np.ndarray:
    """(states,) long-run firings per unit time out of each graph state: the
    stationary measure of the embedded jump chain over all markings, up to a
    constant (normalise it to compare with an embedded-chain solution)."""
    chain = steady.chain
    rates = np.zeros(chain.graph.states)
    rates[chain.tangible] = steady.distribution * chain.exit_rate
    rates[chain.vanishing] = steady.vanishing_visits
    return rates


def mean_recurrence_time(steady: SteadyState, state: int) -> float:
    """Mean time between successive entries into graph state ``state`` (infinite
    when it is not recurrent). For a tangible marking, a return through vanishing
    markings only, with no time passing, does not count as leaving it."""
    chain = steady.chain
    if chain.index[state] >= 0:
        k = int(chain.index[state])
        entries = steady.distribution[k] * -chain.generator[k, k]
    elif chain.vanishing_index[state] >= 0:
        entries = steady.vanishing_visits[int(chain.vanishing_index[state])]
    else:
        entries = 0.0
    return float(1.0 / entries) if entries > 0 else math.inf
