"""Times beyond a chain's mixing: the long-run distribution, with a proved error bound.

Let mu be the initial distribution, P^t the chain's transition semigroup and
pi = lim mu P^t its long-run distribution from mu (each bottom component's
stationary distribution weighted by the probability of ending there; a CTMC is
never periodic, so the limit exists). Then pi P^s = pi, and P^s, a stochastic
matrix, does not increase total-variation distances, so for every s >= 0

    ||mu P^(t+s) - pi||_TV = ||(mu P^t - pi) P^s||_TV <= ||mu P^t - pi||_TV.

The distance to the limit never grows. Once uniformisation has taken mu to a time
t0 where that distance d is below :data:`EPSILON`, every T >= t0 has
|P(C at T) - pi(C)| <= d for every set C of markings. The doubling t0 = 1, 2, 4, ...
costs about as much as uniformising to the last t0 alone; a chain that mixes too
slowly runs out of :data:`WORK` and is refused with the distance it reached.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gkdsl.source.diagnostics import error

# The distance at which a far time is answered by the limit: the error of the
# limit's own solve, and of uniformisation, is of this order or below.
EPSILON = 1e-12
# Work allowed for one doubling: uniformisation steps times (nonzeros + a
# per-step overhead equal to this many nonzeros), about ten seconds at the
# speed scipy's expm_multiply runs here on chains of 10^3 to 10^4 markings.
WORK = 4e9
_STEP_OVERHEAD = 8_000

Advance = Callable[[np.ndarray, float], np.ndarray]


@dataclass(frozen=True, slots=True)
class Mixed:
    """A far time answered by the long-run distribution: ``distance`` bounds the
    total-variation distance to it at ``reached`` and at every later time."""

    reached: float
    distance: float


def distance(a: np.ndarray, b: np.ndarray) -> float:
    """Total-variation distance: the largest difference in probability of any set."""
    return 0.5 * float(np.abs(a - b).sum())


def first_time(norm: float) -> float:
    """Where the doubling starts: 1, or less when one time unit is many steps."""
    return 1.0 if norm <= 1.0 else math.ldexp(1.0, -math.ceil(math.log2(norm)))


class TooSlow(Exception):
    """The work ran out before the chain mixed: at ``reached`` (about ``steps``
    uniformisation steps) it was still ``distance`` from the limit."""

    def __init__(self, reached: float, distance: float, steps: float) -> None:
        super().__init__(reached, distance, steps)
        self.reached, self.distance, self.steps = reached, distance, steps

    def diagnostic(self, horizon: float, size: int) -> Exception:
        return error(
            "GK006",
            f"time {horizon:g} is too far for a chain of {size:,} markings that mixes this "
            f"slowly: at t = {self.reached:g} (about {self.steps:.3g} uniformisation steps) "
            f"the distribution is still {self.distance:.3g} from the long run (total "
            f"variation), above {EPSILON:g}; use P(C) for the long run, or a shorter time")


def far_distribution(advance: Advance, current: np.ndarray, now: float, limit: np.ndarray,
                     horizon: float, norm: float, work: float
                     ) -> tuple[np.ndarray, Mixed | None]:
    """The distribution at ``horizon`` from ``current`` at time ``now``: uniformised
    all the way when the doubling gets there before mixing (then ``None``), else
    ``limit`` with its bound. ``work`` is in uniformisation steps (raises TooSlow)."""
    start, target = now, first_time(norm)
    while target <= now:
        target *= 2.0
    while True:
        target = min(target, horizon)
        if norm * (target - start) > work:
            raise TooSlow(now, distance(current, limit), norm * (now - start))
        current = advance(current, target - now)
        now = target
        if now >= horizon:
            return current, None
        d = distance(current, limit)
        if d <= EPSILON:
            return limit, Mixed(now, d)
        target = 2.0 * now


def steps_allowed(nonzeros: int) -> float:
    """Uniformisation steps that :data:`WORK` buys on a generator with these nonzeros."""
    return WORK / (nonzeros + _STEP_OVERHEAD)
