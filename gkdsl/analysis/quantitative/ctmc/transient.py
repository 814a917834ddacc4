"""Transient distributions of a tangible chain, and a condition's probability at given times."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import scipy.sparse.linalg as spla

from gkdsl.analysis.graph import Condition
from gkdsl.analysis.quantitative.ctmc.chain import TangibleChain
from gkdsl.analysis.quantitative.ctmc.condition import holds
from gkdsl.source.diagnostics import error


def transient(chain: TangibleChain, times: Sequence[float]) -> np.ndarray:
    """(len(times), n) distribution over tangible markings at each time.

    Time 0 means just after the initial immediate firings, which take no time.
    """
    stamps = np.asarray(times, dtype=float)
    if stamps.size and (not np.all(np.isfinite(stamps)) or np.any(stamps < 0)):
        raise error("GK004", f"transient times must be finite and not negative, got {list(times)}")
    out = np.zeros((stamps.size, chain.size))
    qt = chain.generator.T.tocsc()
    now, current = 0.0, chain.initial.copy()
    norm = float(abs(qt).sum(axis=0).max()) if chain.size else 0.0
    for i in np.argsort(stamps, kind="stable"):
        if stamps[i] > now:
            current = _advance(qt, current, float(stamps[i]) - now, norm)
            now = float(stamps[i])
        out[i] = current
    return out


# expm_multiply takes about norm * t steps: P(C at 10**6) of a 3-state chain would
# not finish in a minute. Past this, a small chain's exponential is taken whole by
# scaling and squaring (time logarithmic in t, error near machine precision); a
# chain too large to hold densely is refused rather than left to run for hours.
_STEPS = 50_000.0
_DENSE = 1000


def _advance(qt: object, current: np.ndarray, dt: float, norm: float) -> np.ndarray:
    """The distribution ``dt`` after ``current``."""
    import scipy.linalg as la
    import scipy.sparse as sp

    assert isinstance(qt, sp.spmatrix | sp.sparray)
    if norm * dt <= _STEPS:
        step = np.asarray(spla.expm_multiply(qt * dt, current), dtype=float)
    elif current.size <= _DENSE:
        # P(dt) = P(dt / 2**k) ** (2**k): k squarings of a stochastic matrix, whose
        # entries stay in [0, 1], so even t = 1e300 costs only a thousand products.
        k = max(0, math.ceil(math.log2(norm) + math.log2(dt) - math.log2(_STEPS)))
        with np.errstate(all="ignore"):
            p = la.expm(qt.toarray() * math.ldexp(dt, -k))
            for _ in range(k):
                # kept column-stochastic (it is expm of Q transposed): rounding that
                # grew the sums by 1e-16 per product would compound to inf
                p = np.clip(p @ p, 0.0, None)
                p /= np.maximum(p.sum(axis=0), 1e-300)
            step = np.asarray(p @ current, dtype=float)
    else:
        raise error("GK006", f"time {dt:g} is too far for a chain of {current.size:,} "
                    f"markings (about {norm * dt:.3g} uniformisation steps); use P(C) for "
                    "the long run, or a shorter time")
    if not np.all(np.isfinite(step)):
        raise error("GK006", f"time {dt:g} is too far to compute for this chain; use P(C) "
                    "for the long run")
    step = np.clip(step, 0.0, None)  # rounding leaves tiny negatives
    total = step.sum()
    return step / total * current.sum() if total > 0 else step


def probability_at(
    chain: TangibleChain, condition: Condition, times: Sequence[float]
) -> np.ndarray:
    """P(condition holds at time t) for each t."""
    mask = holds(chain.graph, condition)[chain.tangible]
    return np.asarray(transient(chain, times)[:, mask].sum(axis=1), dtype=float)
