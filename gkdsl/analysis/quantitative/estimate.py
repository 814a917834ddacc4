"""Measures by simulation: the measure language on top of gkdsl.simulate.

Each measure gets an estimate with its confidence interval, from the same
seeded runs, so that every exact figure of analyze and sweep can be checked
against a simulated one.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

from gkdsl.analysis.fanout import SERIAL, Workers
from gkdsl.analysis.quantitative.measures import Measure, MeasureKind
from gkdsl.analysis.quantitative.tokengame import Estimate, Simulation, simulate
from gkdsl.net.model import Net

DEFAULT_HORIZON = 1000.0
UNSUPPORTED = Estimate(math.nan, math.nan, math.nan)


def estimate(net: Net, measures: Sequence[Measure], runs: int, seed: int,
             horizon: float | None = None, workers: Workers = SERIAL) -> list[Estimate]:
    """One estimate per measure, NaN for those a finite simulation cannot give.

    ``P(ever C)`` is estimated as reaching C within the horizon (the exact figure
    is over unbounded time: choose a horizon past the time the chain settles);
    ``P(C)`` and ``E(p)`` as time averages and ``X(t)`` as firings per unit time
    over the second half of the horizon; ``P(C within T)`` with horizon T.
    ``workers`` share each simulation's batches of runs.
    """
    span = DEFAULT_HORIZON if horizon is None else horizon
    plain: Simulation | None = None
    out = []
    for m in measures:
        if m.kind in (MeasureKind.EVER, MeasureKind.STEADY):
            sim = simulate(net, runs, span, seed, m.condition, warmup=_warmup(m, span),
                           workers=workers)
            result = sim.reach if m.kind is MeasureKind.EVER else sim.probability
            out.append(result or UNSUPPORTED)
        elif m.kind is MeasureKind.WITHIN:
            assert m.time is not None
            sim = simulate(net, runs, max(m.time, 1e-12), seed, m.condition, workers=workers)
            out.append(sim.reach or UNSUPPORTED)
        elif m.kind in (MeasureKind.TOKENS, MeasureKind.THROUGHPUT):
            plain = plain or simulate(net, runs, span, seed, warmup=span / 2, workers=workers)
            assert m.node is not None
            if m.kind is MeasureKind.TOKENS:
                out.append(plain.tokens[net.place_index[m.node]])
            else:
                out.append(plain.throughput[net.transition_index[m.node]])
        else:
            out.append(UNSUPPORTED)
    return out


def within_horizon(m: Measure, horizon: float | None) -> Measure | None:
    """The exact counterpart of what simulation estimates for ``m``, where they differ:
    a run stops at the horizon, so P(ever C) is estimated as P(C within horizon)."""
    if m.kind is not MeasureKind.EVER:
        return None
    span = DEFAULT_HORIZON if horizon is None else horizon
    return replace(m, text=f"P({m.condition_text} within {span:g})", kind=MeasureKind.WITHIN,
                   time=span)


def _warmup(m: Measure, horizon: float) -> float:
    return horizon / 2 if m.kind is MeasureKind.STEADY else 0.0
