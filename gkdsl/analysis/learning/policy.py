"""Policies on the decision MDP and their exact figures: value, end probabilities and
expected visits (:func:`evaluate`), and the greedy policy of a Q-table.

**Value.** Discounting is per decision epoch: V(s) = max_a r(s, a) + gamma
E[V(s')], V(end) = 0, equation (3) in expectation. The value of a policy is its
expected discounted reward from the first decision on, averaged over where the
first decision happens. What is collected before the first decision does not depend
on the policy and is reported apart (``reward_before_first_decision``).

**Probability of a goal.** P(the episode ends in a marking where the goal condition
holds), the goal being a terminal condition (the spec's first ``terminal``, e.g.
BallInGoal, or ``--goal``). Under a policy it is an absorption probability of the
MDP's chain; under the spec's weights it is also computed by the ctmc package on the net
with the terminal and never-ending markings made dead, and the two must agree. A
Monte Carlo estimate (:func:`gkdsl.analysis.learning.montecarlo.simulate`) walks the
reachability graph itself, marking by marking, and needs no LU: an independent check
of both the probability and the value.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from gkdsl.analysis.learning.mdp import ENDS, GOAL_COLUMN, NEVER_COLUMN, DecisionMDP


@dataclass(frozen=True)
class Evaluation:
    """A policy's exact figures on the MDP."""

    values: np.ndarray  # (D,) V(s)
    value: float  # from the first decision on
    ends: np.ndarray  # (4,) P(episode ends so), by ENDS
    visits: np.ndarray  # (D,) expected visits (discounted when some are infinite)
    visits_discounted: bool

    @property
    def p_goal(self) -> float:
        return float(self.ends[GOAL_COLUMN])


def deterministic(mdp: DecisionMDP, chosen: np.ndarray) -> np.ndarray:
    """(rows,) probabilities of the policy choosing row ``chosen[d]`` at each d."""
    probs = np.zeros(mdp.rows)
    probs[chosen] = 1.0
    return probs


def _policy_rows(mdp: DecisionMDP, probs: np.ndarray) -> sp.csr_matrix:
    return sp.csr_matrix((probs, (mdp.row_state, np.arange(mdp.rows))),
                         shape=(mdp.size, mdp.rows))


def small_lu(a: np.ndarray) -> spla.SuperLU:
    """Sparse LU of a small dense system. The MDP's matrices are small and mostly
    sparse, and a sparse LU avoids the BLAS thread start-up that makes a dense solve
    of 100 unknowns take milliseconds on a busy machine."""
    return spla.splu(sp.csc_matrix(a))


def lu_solve(lu: spla.SuperLU, b: np.ndarray, trans: str = "N") -> np.ndarray:
    return np.asarray(lu.solve(np.ascontiguousarray(b, dtype=float), trans=trans), dtype=float)


def evaluate(mdp: DecisionMDP, probs: np.ndarray, gamma: float) -> Evaluation:
    """Exact value, end probabilities and expected visits of a (stochastic) policy."""
    pi = _policy_rows(mdp, probs)
    t = np.asarray(pi @ mdp.next_state)
    r = np.asarray(pi @ mdp.reward).ravel()
    e = np.asarray(pi @ mdp.end)
    size = mdp.size
    eye = np.eye(size)
    discounted_lu = small_lu(eye - gamma * t)
    values = lu_solve(discounted_lu, r)
    # Absorption: only states that can still end take part; the others loop for ever.
    ok = _can_end(t, e.sum(axis=1) > 0)
    ends = np.zeros((size, len(ENDS)))
    ends[~ok, NEVER_COLUMN] = 1.0
    lu = small_lu(eye[np.ix_(ok, ok)] - t[np.ix_(ok, ok)]) if ok.any() else None
    if lu is not None:
        ends[ok] = lu_solve(lu, e[ok])
    total = mdp.start_end + mdp.start_state @ ends
    discounted = bool(np.any(mdp.start_state[~ok] > 0)) or _reaches_loop(t, ok, mdp.start_state)
    if discounted:
        visits = lu_solve(discounted_lu, mdp.start_state, trans="T")
    else:
        visits = np.zeros(size)
        if lu is not None:
            visits[ok] = lu_solve(lu, mdp.start_state[ok], trans="T")
    return Evaluation(values=values, value=float(mdp.start_state @ values),
                      ends=np.clip(total, 0.0, 1.0), visits=np.clip(visits, 0.0, None),
                      visits_discounted=discounted)


def _can_end(t: np.ndarray, ending: np.ndarray) -> np.ndarray:
    reach = ending.copy()
    step = t > 0
    while True:
        grown = reach | step[:, reach].any(axis=1)
        if np.array_equal(grown, reach):
            return reach
        reach = grown


def _reaches_loop(t: np.ndarray, ok: np.ndarray, start: np.ndarray) -> bool:
    """Whether a state that never ends is reachable from the start distribution."""
    if ok.all():
        return False
    seen = start > 0
    step = t > 0
    while True:
        grown = seen | step[seen].any(axis=0)
        if np.array_equal(grown, seen):
            return bool(np.any(seen & ~ok))
        seen = grown


def greedy(mdp: DecisionMDP, q: np.ndarray) -> np.ndarray:
    """The row of each state with the largest Q; exact ties go to the spec's preference."""
    order = np.lexsort((mdp.preference, -q, mdp.row_state))
    return order[mdp.first[:-1]]  # rows sorted by state: each state's first is its best


def state_max(mdp: DecisionMDP, q: np.ndarray) -> np.ndarray:
    return np.maximum.reduceat(q, mdp.first[:-1])
