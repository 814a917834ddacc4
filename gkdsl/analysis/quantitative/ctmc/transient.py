"""Transient distributions of a tangible chain, and a condition's probability at given times."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from gkdsl.analysis.graph import Condition
from gkdsl.analysis.quantitative.ctmc.chain import TangibleChain
from gkdsl.analysis.quantitative.ctmc.condition import holds
from gkdsl.analysis.quantitative.ctmc.mixing import (
    EPSILON,
    Mixed,
    TooSlow,
    distance,
    far_distribution,
    steps_allowed,
)
from gkdsl.source.diagnostics import error

Limit = Callable[[], np.ndarray]  # the long-run distribution, solved only when needed


@dataclass(frozen=True)
class Timed:
    """Probabilities at given times; ``mixed[i]`` says how a time beyond the chain's
    mixing was answered by the long run (None: uniformised up to it)."""

    values: np.ndarray
    mixed: tuple[Mixed | None, ...]


def transient(chain: TangibleChain, times: Sequence[float]) -> np.ndarray:
    """(len(times), n) distribution over tangible markings at each time (a time
    beyond mixing on a large chain: the long run, within mixing.EPSILON)."""
    return distributions(chain, times)[0]


def distributions(chain: TangibleChain, times: Sequence[float], limit: Limit | None = None
                  ) -> tuple[np.ndarray, tuple[Mixed | None, ...]]:
    """The distribution at each time, and how each far time was answered.

    Time 0 means just after the initial immediate firings, which take no time.
    ``limit`` gives the chain's long-run distribution (by default solved here).
    """
    stamps = np.asarray(times, dtype=float)
    if stamps.size and (not np.all(np.isfinite(stamps)) or np.any(stamps < 0)):
        raise error("GK004", f"transient times must be finite and not negative, got {list(times)}")
    out = np.zeros((stamps.size, chain.size))
    mixed: list[Mixed | None] = [None] * stamps.size
    qt = chain.generator.T.tocsc()
    now, current = 0.0, chain.initial.copy()
    settled: Mixed | None = None
    norm = float(abs(qt).sum(axis=0).max()) if chain.size else 0.0
    for i in np.argsort(stamps, kind="stable"):
        t = float(stamps[i])
        if settled is None and t > now:
            if norm * (t - now) <= _STEPS:
                current = _uniformised(qt, current, t - now)
            else:
                current, settled = _far(chain, qt, current, now, t, norm, limit)
            now = t
        # a later time than one beyond mixing is beyond it too, with the same bound
        out[i], mixed[i] = current, settled
    return out, tuple(mixed)


# expm_multiply takes about norm * t steps: P(C at 10**6) of a 3-state chain would
# not finish in a minute. Past this many, a small chain's exponential is taken whole
# by scaling and squaring (time logarithmic in t), a large one is uniformised by
# doubling; both stop as soon as the chain has mixed (mixing.py).
_STEPS = 50_000.0
_DENSE = 1000


def _far(chain: TangibleChain, qt: sp.csc_matrix, current: np.ndarray, now: float, t: float,
         norm: float, limit: Limit | None) -> tuple[np.ndarray, Mixed | None]:
    """The distribution at far time ``t`` from ``current`` at ``now``, with its bound."""
    goal = limit() if limit is not None else _limit(chain)
    if current.size <= _DENSE:
        return _squared(qt, current, now, t - now, _squarings(norm, t - now), goal)

    def advance(v: np.ndarray, dt: float) -> np.ndarray:
        return _uniformised(qt, v, dt)

    try:
        return far_distribution(advance, current, now, goal, t, norm,
                                steps_allowed(qt.nnz))
    except TooSlow as slow:
        raise slow.diagnostic(t, chain.size) from None


def _limit(chain: TangibleChain) -> np.ndarray:
    from gkdsl.analysis.quantitative.ctmc.steady import steady_state

    return steady_state(chain).distribution


def _uniformised(qt: sp.csc_matrix, current: np.ndarray, dt: float) -> np.ndarray:
    """The distribution ``dt`` after ``current``, by expm_multiply."""
    return _cleaned(np.asarray(_expm_multiply(qt * dt, current), dtype=float), current)


# Any fixed seed will do: it only has to be the same on every call.
_NORM_SEED = 20181215


def _expm_multiply(a: sp.csc_matrix, v: np.ndarray) -> np.ndarray:
    """scipy's expm_multiply, giving the same digits on every call.

    Its norm estimates (onenormest) draw random sign vectors from numpy's global
    generator, and the estimates choose how the exponential is split into steps.
    So the last digits depended on what had run before in the process: a sweep's
    point computed in another worker process gave other digits (1e-16 apart).
    The generator is seeded for the call, and the caller's state is restored.
    """
    state = np.random.get_state()
    np.random.seed(_NORM_SEED)
    try:
        return np.asarray(spla.expm_multiply(a, v), dtype=float)
    finally:
        np.random.set_state(state)


def _cleaned(step: np.ndarray, current: np.ndarray) -> np.ndarray:
    if not np.all(np.isfinite(step)):
        raise error("GK006", "the time is too far to compute for this chain; use P(C) "
                    "for the long run")
    step = np.clip(step, 0.0, None)  # rounding leaves tiny negatives
    total = step.sum()
    return step / total * current.sum() if total > 0 else step


def _squarings(norm: float, dt: float) -> int:
    """k such that dt / 2**k is within expm's easy range."""
    return max(0, math.ceil(math.log2(max(norm, 1e-300)) + math.log2(dt) - math.log2(_STEPS)))


def _squared(qt: sp.csc_matrix, current: np.ndarray, now: float, dt: float, k: int,
             limit: np.ndarray) -> tuple[np.ndarray, Mixed | None]:
    """P(dt) = P(dt / 2**k) ** (2**k): k squarings of a stochastic matrix, whose
    entries stay in [0, 1], so even t = 1e300 costs only a thousand products. Each
    squaring doubles the time reached; once the distribution there is within
    mixing.EPSILON of the limit, later times are too (mixing.py), and it stops."""
    import scipy.linalg as la

    step = math.ldexp(dt, -k)
    with np.errstate(all="ignore"):
        p = la.expm(qt.toarray() * step)
        for j in range(k):
            # kept column-stochastic (it is expm of Q transposed): rounding that
            # grew the sums by 1e-16 per product would compound to inf
            p = np.clip(p @ p, 0.0, None)
            p /= np.maximum(p.sum(axis=0), 1e-300)
            reached = _cleaned(np.asarray(p @ current, dtype=float), current)
            d = distance(reached, limit)
            if d <= EPSILON and j + 1 < k:
                return limit, Mixed(now + math.ldexp(step, j + 1), d)
        return _cleaned(np.asarray(p @ current, dtype=float), current), None


def at_times(chain: TangibleChain, condition: Condition, times: Sequence[float],
             limit: Limit | None = None) -> Timed:
    """P(condition holds at time t) for each t, with how far times were answered."""
    mask = holds(chain.graph, condition)[chain.tangible]
    at, mixed = distributions(chain, times, limit)
    return Timed(np.clip(at[:, mask].sum(axis=1), 0.0, 1.0), mixed)


def probability_at(
    chain: TangibleChain, condition: Condition, times: Sequence[float]
) -> np.ndarray:
    """P(condition holds at time t) for each t."""
    return at_times(chain, condition, times).values
