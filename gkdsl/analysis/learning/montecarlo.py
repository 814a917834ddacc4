"""The Monte Carlo check: episodes played on the reachability graph itself, marking by
marking, independent of the epoch construction (:func:`simulate`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gkdsl.analysis.learning.mdp import DecisionMDP

WALK_LIMIT = 1_000_000  # markings per simulated episode before it counts as censored
Z95 = 1.959963984540054


@dataclass(frozen=True)
class Simulated:
    runs: int
    goals: int
    censored: int  # episodes still running after WALK_LIMIT markings (counted as no goal)
    low: float  # 95% Wilson interval of P(goal)
    high: float
    value: float  # mean discounted reward from the first decision on
    value_half_width: float  # of its 95% normal interval

    @property
    def estimate(self) -> float:
        return self.goals / self.runs


def simulate(mdp: DecisionMDP, probs: np.ndarray, runs: int, gamma: float,
             rng: np.random.Generator, limit: int = WALK_LIMIT) -> Simulated:
    """Play ``runs`` episodes on the reachability graph itself: the token game of the
    embedded chain, marking by marking, the policy choosing at decision markings,
    rewards paid on the firings that make their conditions true, discounted by
    ``gamma`` per decision. Counts goals (95% Wilson interval) and estimates the
    value (95% normal interval). Independent of the epoch construction (no LU)."""
    w = mdp.walk
    n = w.stop.size
    policy_cum = mdp.row_state + _within_cumsum(probs, mdp.first)
    at = np.zeros(runs, dtype=np.int64)
    discount = np.zeros(runs)  # 0 until the first decision, then gamma^decisions
    total = np.zeros(runs)
    active = np.arange(runs)
    goals = 0
    for _ in range(limit):
        here = at[active]
        done = w.stop[here]
        goals += int(np.count_nonzero(w.goal[here[done]]))
        active, here = active[~done], here[~done]
        if not active.size:
            break
        row = here.copy()
        dec = w.decision[here]
        chooser = dec >= 0
        if chooser.any():
            d = dec[chooser]
            who = active[chooser]
            discount[who] = np.where(discount[who] > 0, discount[who] * gamma, 1.0)
            pick = np.searchsorted(policy_cum, d + rng.random(d.size), side="right")
            pick = np.clip(pick, mdp.first[d], mdp.first[d + 1] - 1)
            row[chooser] = n + pick
        k = np.searchsorted(w.cum, row + rng.random(row.size), side="right")
        k = np.clip(k, w.ptr[row], w.ptr[row + 1] - 1)
        total[active] += discount[active] * w.gain[k]
        at[active] = w.dst[k]
    censored = int(np.count_nonzero(~w.stop[at[active]])) if active.size else 0
    low, high = _wilson(goals, runs)
    spread = float(total.std(ddof=1)) if runs > 1 else math.inf
    return Simulated(runs=runs, goals=goals, censored=censored, low=low, high=high,
                     value=float(total.mean()), value_half_width=Z95 * spread / math.sqrt(runs))


def _within_cumsum(values: np.ndarray, first: np.ndarray) -> np.ndarray:
    out = np.empty_like(values, dtype=float)
    for d in range(first.size - 1):
        lo, hi = int(first[d]), int(first[d + 1])
        c = np.cumsum(values[lo:hi])
        out[lo:hi] = c / c[-1]
        out[hi - 1] = 1.0
    return out


def _wilson(k: int, n: int) -> tuple[float, float]:
    if n == 0:
        return 0.0, 1.0
    p = k / n
    z2 = Z95 * Z95
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = Z95 * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return max(0.0, centre - half), min(1.0, centre + half)
