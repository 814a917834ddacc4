"""Monte Carlo token game for a GSPN, with confidence intervals.

The semantics are those of :mod:`gkdsl.analysis.quantitative.ctmc`: enabled
immediate transitions fire first, in zero time, the highest priority only, chosen
by weight; otherwise the enabled exponential transitions race, an infinite-server
one at its rate times its enabling degree. A marking with nothing enabled keeps its
tokens to the horizon.

All runs advance together: each step updates every run that is still going, with
enabledness computed for all of them at once from the net's dense matrices, so the
Python loop runs once per firing of the busiest run, not once per firing overall.
Seeded with a numpy Generator, so a given seed gives the same figures every time.

The runs go in batches of ``BATCH``, each with its own generator seeded from the
seed and the batch's index (the first batch from the seed alone), so that batches
can run on other processes (:mod:`gkdsl.analysis.fanout`) and the figures stay the
same whatever the number of workers.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from statistics import NormalDist

import numpy as np

from gkdsl.analysis.fanout import SERIAL, Workers, fan_out
from gkdsl.analysis.graph import Condition
from gkdsl.net.model import Net, Server
from gkdsl.source.diagnostics import error


@dataclass(frozen=True, slots=True)
class Estimate:
    """A point estimate and its confidence interval."""

    mean: float
    low: float
    high: float

    def __contains__(self, value: float) -> bool:
        return self.low <= value <= self.high


@dataclass(frozen=True)
class Simulation:
    """Estimates from ``runs`` independent runs over [0, horizon].

    Time averages and throughputs use [warmup, horizon]; ``reach`` is the
    probability that the condition held at some moment in [0, horizon],
    vanishing markings included. Intervals are normal approximations over the
    runs, Wilson's for ``reach``.
    """

    runs: int
    horizon: float
    warmup: float
    confidence: float
    tokens: tuple[Estimate, ...]  # per place, in net order
    throughput: tuple[Estimate, ...]  # per transition, in net order
    probability: Estimate | None  # time-average P(condition)
    reach: Estimate | None  # P(condition reached within the horizon)
    firings: int  # total over all runs, including those before warmup


BATCH = 500  # runs per task: large enough to keep the steps vectorised, small enough to share


def simulate(
    net: Net,
    runs: int = 100,
    horizon: float = 100.0,
    seed: int = 0,
    condition: Condition | None = None,
    warmup: float = 0.0,
    confidence: float = 0.95,
    max_immediate: int = 100_000,
    workers: Workers = SERIAL,
) -> Simulation:
    """Simulate ``runs`` runs of ``net`` up to time ``horizon``.

    ``max_immediate`` consecutive immediate firings in one run without time
    passing are taken as a timeless trap (GK504). ``workers`` share the batches.
    """
    _check_arguments(runs, horizon, warmup, confidence, max_immediate)
    sizes = [min(BATCH, runs - start) for start in range(0, runs, BATCH)]
    batches = [_Batch(net, size, horizon, seed, index, condition, warmup, max_immediate)
               for index, size in enumerate(sizes)]
    samples = _Samples.joined(fan_out(_run_batch, batches, workers))
    return _summarise(net, samples, horizon, warmup, confidence, condition is not None)


@dataclass(frozen=True)
class _Batch:
    """One task: ``runs`` runs with the generator of batch ``index``."""

    net: Net
    runs: int
    horizon: float
    seed: int
    index: int
    condition: Condition | None
    warmup: float
    max_immediate: int


@dataclass(frozen=True)
class _Samples:
    """What the runs measured, one row per run (the estimates are made from these)."""

    token_time: np.ndarray
    holds_time: np.ndarray
    fired: np.ndarray
    reached: np.ndarray
    firings: int

    @staticmethod
    def joined(parts: list[_Samples]) -> _Samples:
        return _Samples(np.concatenate([p.token_time for p in parts]),
                        np.concatenate([p.holds_time for p in parts]),
                        np.concatenate([p.fired for p in parts]),
                        np.concatenate([p.reached for p in parts]),
                        sum(p.firings for p in parts))


def _run_batch(batch: _Batch) -> _Samples:
    net = batch.net
    game = _Game(net, batch.condition)
    state = _Runs(net, batch.runs, game.holds(np.tile(net.initial_marking, (batch.runs, 1))))
    # The first batch keeps the plain seed, so a run of at most BATCH runs gives the
    # figures it gave before runs were batched.
    rng = np.random.default_rng(batch.seed if batch.index == 0 else [batch.seed, batch.index])
    while True:
        active = np.flatnonzero(state.clock < batch.horizon)
        if active.size == 0:
            break
        _step(game, state, active, rng, batch.horizon, batch.warmup, batch.max_immediate)
    return _Samples(state.token_time, state.holds_time, state.fired, state.reached,
                    state.firings)


def _check_arguments(
    runs: int, horizon: float, warmup: float, confidence: float, max_immediate: int
) -> None:
    if runs < 1 or max_immediate < 1:
        raise error(
            "GK004", f"runs and max_immediate must be positive, got {runs}, {max_immediate}"
        )
    if not (math.isfinite(horizon) and 0 <= warmup < horizon):
        raise error("GK004", f"need 0 <= warmup < horizon < inf, got {warmup}, {horizon}")
    if not 0 < confidence < 1:
        raise error("GK004", f"confidence must lie strictly between 0 and 1, got {confidence}")


# Token counts stay below 2**62 (as in the explorer and the PNML reader), so that
# adding one firing's change to a count can never wrap an int64.
_TOKEN_CEILING = 2**62


class _Game:
    """The net as dense arrays, and enabledness for many markings at once."""

    def __init__(self, net: Net, condition: Condition | None) -> None:
        self.net = net
        self.pre = net.pre
        self.change = net.incidence
        self.inhibit = net.inhibit
        self.capacity = np.array([p.capacity for p in net.places], dtype=np.int64)
        self.immediate = np.array([t.immediate for t in net.transitions], dtype=bool)
        self.priority = np.array([t.priority for t in net.transitions], dtype=np.int64)
        self.rate = np.array([t.rate for t in net.transitions], dtype=float)
        self.infinite = np.array(
            [not t.immediate and t.server is Server.INFINITE for t in net.transitions], dtype=bool
        )
        self._tests = _tests(net, condition)
        for t in net.transitions:
            if not (math.isfinite(t.rate) and t.rate > 0):
                raise error("GK301", f"transition {t.label!r} has rate or weight {t.rate!r}")

    def enabled(self, m: np.ndarray) -> np.ndarray:
        ok = np.all(m[:, None, :] >= self.pre[None], axis=2)
        if np.any(self.inhibit):
            ok &= np.all((self.inhibit == 0) | (m[:, None, :] < self.inhibit), axis=2)
        if np.any(self.capacity):
            after = m[:, None, :] + self.change[None]
            ok &= np.all((self.capacity == 0) | (after <= self.capacity), axis=2)
        return np.asarray(ok, dtype=bool)

    def degree(self, m: np.ndarray) -> np.ndarray:
        """(runs, transitions) rate multiplier: the enabling degree for infinite
        servers (1 for one without input places), 1 otherwise."""
        if not np.any(self.infinite):
            return np.ones((m.shape[0], self.pre.shape[0]))
        safe = np.maximum(self.pre, 1)
        ratio = np.where(self.pre[None] > 0, m[:, None, :] // safe[None], np.iinfo(np.int64).max)
        deg = ratio.min(axis=2)
        deg = np.where(deg == np.iinfo(np.int64).max, 1, deg)
        return np.where(self.infinite[None], deg, 1).astype(float)

    def holds(self, m: np.ndarray) -> np.ndarray:
        ok = np.ones(m.shape[0], dtype=bool)
        for place, positive in self._tests:
            ok &= (m[:, place] > 0) == positive
        return ok


def _tests(net: Net, condition: Condition | None) -> tuple[tuple[int, bool], ...]:
    out = []
    for test in condition or ():
        where = net.place_index.get(test.place)
        if where is None:
            raise error("GK101", f"condition names an unknown place {test.place!r}")
        out.append((where, test.positive))
    return tuple(out)


class _Runs:
    """What every run has, side by side: marking, clock and what was measured."""

    def __init__(self, net: Net, runs: int, reached: np.ndarray) -> None:
        places, transitions = len(net.places), len(net.transitions)
        self.marking = np.tile(net.initial_marking.astype(np.int64), (runs, 1))
        self.clock = np.zeros(runs)
        self.token_time = np.zeros((runs, places))  # integral of tokens over [warmup, horizon]
        self.holds_time = np.zeros(runs)  # time the condition held in [warmup, horizon]
        self.fired = np.zeros((runs, transitions), dtype=np.int64)  # firings in (warmup, horizon]
        self.reached = reached.copy()
        self.streak = np.zeros(runs, dtype=np.int64)  # immediate firings since time last passed
        self.streak_fired = np.zeros((runs, transitions), dtype=bool)
        self.firings = 0


def _step(
    game: _Game,
    state: _Runs,
    active: np.ndarray,
    rng: np.random.Generator,
    horizon: float,
    warmup: float,
    max_immediate: int,
) -> None:
    """One firing (or the end) for every active run."""
    m = state.marking[active]
    enabled = game.enabled(m)
    imm = enabled & game.immediate
    vanishing = imm.any(axis=1)
    if np.any(vanishing):
        _fire_immediate(game, state, active[vanishing], imm[vanishing], rng, warmup, max_immediate)
    timed = ~vanishing
    if np.any(timed):
        rates = np.where(enabled[timed] & ~game.immediate, game.rate, 0.0) * game.degree(m[timed])
        _fire_timed(game, state, active[timed], rates, rng, horizon, warmup)


def _fire_immediate(
    game: _Game,
    state: _Runs,
    runs: np.ndarray,
    imm: np.ndarray,
    rng: np.random.Generator,
    warmup: float,
    max_immediate: int,
) -> None:
    top = np.where(imm, game.priority, np.iinfo(np.int64).min).max(axis=1)
    weights = np.where(imm & (game.priority == top[:, None]), game.rate, 0.0)
    chosen = _choose(weights, rng)
    state.streak[runs] += 1
    state.streak_fired[runs, chosen] = True
    if np.any(state.streak[runs] > max_immediate):
        raise _trap(game, state, runs[state.streak[runs] > max_immediate][0], max_immediate)
    _fire(game, state, runs, chosen, state.clock[runs] > warmup)


def _fire_timed(
    game: _Game,
    state: _Runs,
    runs: np.ndarray,
    rates: np.ndarray,
    rng: np.random.Generator,
    horizon: float,
    warmup: float,
) -> None:
    state.streak[runs] = 0
    state.streak_fired[runs] = False
    total = rates.sum(axis=1)
    live = total > 0
    # A dead marking keeps its tokens: it lasts until the horizon.
    wait = np.full(runs.size, np.inf)
    wait[live] = rng.exponential(1.0 / total[live])
    start = state.clock[runs]
    end = np.minimum(start + wait, horizon)
    _accumulate(game, state, runs, start, end, warmup)
    state.clock[runs] = end
    fires = start + wait <= horizon
    if np.any(fires):
        chosen = _choose(rates[fires], rng)
        _fire(game, state, runs[fires], chosen, end[fires] > warmup)


def _accumulate(
    game: _Game, state: _Runs, runs: np.ndarray, start: np.ndarray, end: np.ndarray, warmup: float
) -> None:
    """Add the sojourn in [start, end], clipped to [warmup, horizon], to the integrals."""
    length = np.maximum(end - np.maximum(start, warmup), 0.0)
    m = state.marking[runs]
    state.token_time[runs] += m * length[:, None]
    state.holds_time[runs] += game.holds(m) * length


def _fire(
    game: _Game, state: _Runs, runs: np.ndarray, chosen: np.ndarray, counted: np.ndarray
) -> None:
    after = state.marking[runs] + game.change[chosen]  # both below 2**62: no wrap here
    if int(after.max(initial=0)) >= _TOKEN_CEILING:
        place = game.net.places[int(np.argmax(after.max(axis=0)))]
        raise error("GK503", f"simulation stopped: place '{place.label}' would hold "
                    f"{_TOKEN_CEILING:,} tokens or more (int64 counts would wrap); the net "
                    "is unbounded or its weights are too large", place.origin.span
                    if place.origin is not None else None)
    state.marking[runs] = after
    state.fired[runs[counted], chosen[counted]] += 1
    state.reached[runs] |= game.holds(state.marking[runs])
    state.firings += int(runs.size)


def _choose(weights: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """One column per row, with probability proportional to its weight."""
    cumulative = np.cumsum(weights, axis=1)
    draw = rng.random(weights.shape[0]) * cumulative[:, -1]
    return np.asarray((cumulative > draw[:, None]).argmax(axis=1), dtype=np.int64)


def _trap(game: _Game, state: _Runs, run: int, limit: int) -> Exception:
    net = game.net
    fired = [net.transitions[i] for i in np.flatnonzero(state.streak_fired[run])]
    names = ", ".join(
        f"{t.label!r}" + (f" ({t.origin.text})" if t.origin is not None else "") for t in fired
    )
    span = next((t.origin.span for t in fired if t.origin is not None and t.origin.span), None)
    return error(
        "GK504",
        f"timeless trap: immediate transitions {names} fired {limit} times in a row "
        f"at time {state.clock[run]:g} without time passing",
        span,
    )


# -- estimates ----------------------------------------------------------------


def _summarise(
    net: Net, samples: _Samples, horizon: float, warmup: float, confidence: float,
    has_condition: bool
) -> Simulation:
    z = NormalDist().inv_cdf(0.5 + confidence / 2)
    span = horizon - warmup
    tokens = tuple(_normal(samples.token_time[:, p] / span, z) for p in range(len(net.places)))
    throughput = tuple(_normal(samples.fired[:, t] / span, z)
                       for t in range(len(net.transitions)))
    runs = samples.reached.shape[0]
    return Simulation(
        runs=runs,
        horizon=horizon,
        warmup=warmup,
        confidence=confidence,
        tokens=tokens,
        throughput=throughput,
        probability=_normal(samples.holds_time / span, z) if has_condition else None,
        reach=_wilson(int(samples.reached.sum()), runs, z) if has_condition else None,
        firings=samples.firings,
    )


def _normal(samples: np.ndarray, z: float) -> Estimate:
    mean = float(samples.mean())
    if samples.size < 2:
        return Estimate(mean, -math.inf, math.inf)
    half = z * float(samples.std(ddof=1)) / math.sqrt(samples.size)
    return Estimate(mean, mean - half, mean + half)


def _wilson(successes: int, n: int, z: float) -> Estimate:
    """Wilson's score interval: sensible also at 0 or n successes."""
    p = successes / n
    scale = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / scale
    half = z / scale * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return Estimate(p, max(0.0, centre - half), min(1.0, centre + half))
