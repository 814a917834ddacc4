"""The exact optimum of the decision MDP: policy iteration, checked by value iteration."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from gkdsl.analysis.learning.mdp import DecisionMDP
from gkdsl.analysis.learning.policy import greedy, lu_solve, small_lu, state_max

VALUE_TOLERANCE = 1e-10  # value iteration stops when no value moves more than this
TIE_TOLERANCE = 1e-9  # options within this (relative) of the best are all optimal


@dataclass(frozen=True)
class Optimum:
    chosen: np.ndarray  # (D,) an optimal row per state
    values: np.ndarray  # (D,) V*
    q: np.ndarray  # (rows,) Q*
    optimal_rows: np.ndarray  # (rows,) bool: within TIE_TOLERANCE of the best
    policy_iterations: int
    value_iterations: int
    value_iteration_gap: float  # max |V_vi - V_pi|
    residual: float  # max |V - max_a Q(V)|, the Bellman residual of the answer
    seconds: float


def solve_optimal(mdp: DecisionMDP, gamma: float) -> Optimum:
    """Policy iteration (exact), checked by value iteration to VALUE_TOLERANCE."""
    started = time.perf_counter()
    chosen = greedy(mdp, np.zeros(mdp.rows))  # the spec's favourite everywhere
    iterations = 0
    while True:
        iterations += 1
        values = evaluate_values(mdp, chosen, gamma)
        q = mdp.reward + gamma * (mdp.next_state @ values)
        best = state_max(mdp, q)
        scale = 1.0 + np.abs(best)
        improved = chosen.copy()
        for d in range(mdp.size):
            if q[chosen[d]] < best[d] - 1e-12 * scale[d]:
                # among the (near-)best rows, the spec's favourite: rounding must not
                # pick between options that are exactly as good
                lo, hi = int(mdp.first[d]), int(mdp.first[d + 1])
                near = [r for r in range(lo, hi) if q[r] >= best[d] - TIE_TOLERANCE * scale[d]]
                improved[d] = min(near, key=lambda r: int(mdp.preference[r]))
        if np.array_equal(improved, chosen) or iterations > 10 * mdp.rows + 100:
            break
        chosen = improved
    v = np.zeros(mdp.size)
    sweeps = 0
    while True:
        sweeps += 1
        new = state_max(mdp, mdp.reward + gamma * (mdp.next_state @ v))
        moved = float(np.max(np.abs(new - v)))
        v = new
        if moved < VALUE_TOLERANCE or sweeps > 1_000_000:
            break
    residual = float(np.max(np.abs(values - best)))
    tolerance = TIE_TOLERANCE * (1.0 + np.abs(best[mdp.row_state]))
    return Optimum(chosen=chosen, values=values, q=q,
                   optimal_rows=q >= best[mdp.row_state] - tolerance,
                   policy_iterations=iterations, value_iterations=sweeps,
                   value_iteration_gap=float(np.max(np.abs(v - values))), residual=residual,
                   seconds=time.perf_counter() - started)


def evaluate_values(mdp: DecisionMDP, chosen: np.ndarray, gamma: float) -> np.ndarray:
    """V of a deterministic policy (rows ``chosen``): one dense solve."""
    t = mdp.next_state[chosen]
    return lu_solve(small_lu(np.eye(mdp.size) - gamma * t), mdp.reward[chosen])
