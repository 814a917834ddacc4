"""Transient distributions of a tangible chain, and a condition's probability at given times."""

from __future__ import annotations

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
    for i in np.argsort(stamps, kind="stable"):
        if stamps[i] > now:
            current = np.asarray(spla.expm_multiply(qt * (stamps[i] - now), current), dtype=float)
            current = np.clip(current, 0.0, None)  # rounding leaves tiny negatives
            now = float(stamps[i])
        out[i] = current
    return out


def probability_at(
    chain: TangibleChain, condition: Condition, times: Sequence[float]
) -> np.ndarray:
    """P(condition holds at time t) for each t."""
    mask = holds(chain.graph, condition)[chain.tangible]
    return np.asarray(transient(chain, times)[:, mask].sum(axis=1), dtype=float)
