"""The analyze pass: exact quantitative measures of the full GSPN.

One :class:`ExactModel` per net holds the reachability graph and, built on
demand and kept, the tangible chain and its steady state, so that many
measures (a whole sweep point) cost one state-space exploration.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property, partial
from typing import Any

import numpy as np

from gkdsl.analysis.graph import Condition, ReachabilityGraph, Semantics
from gkdsl.analysis.qualitative.check import describe_marking
from gkdsl.analysis.quantitative.ctmc.chain import TangibleChain, tangible_chain
from gkdsl.analysis.quantitative.ctmc.longrun import expected_tokens, probability, throughput
from gkdsl.analysis.quantitative.ctmc.mixing import Mixed
from gkdsl.analysis.quantitative.ctmc.reach import reach, within_times
from gkdsl.analysis.quantitative.ctmc.steady import SteadyState, steady_state
from gkdsl.analysis.quantitative.ctmc.transient import Timed, at_times
from gkdsl.analysis.quantitative.measures import Measure, MeasureKind
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import GkError

STEADY_STATE_SHOWN = 10  # markings listed in the text report, most probable first


@dataclass(frozen=True)
class Value:
    measure: Measure
    value: float
    certain: bool | None = None  # for P(ever C): decided on the graph, not by rounding
    mixed: Mixed | None = None  # a time beyond mixing: the long run, within a bound


class ExactModel:
    """Exact measures of one net, sharing the graph, chain and steady state."""

    def __init__(self, net: Net, max_states: int = 10_000_000) -> None:
        self.net = net
        self.graph: ReachabilityGraph = build_graph(net, Semantics.GSPN, max_states)

    @cached_property
    def chain(self) -> TangibleChain:
        return tangible_chain(self.graph)

    @cached_property
    def steady(self) -> SteadyState:
        return steady_state(self.chain)

    @cached_property
    def _tokens(self) -> np.ndarray:
        return expected_tokens(self.steady)

    @cached_property
    def _throughput(self) -> np.ndarray:
        return throughput(self.steady)

    def value(self, m: Measure) -> Value:
        if m.kind is MeasureKind.EVER:
            r = reach(self.graph, m.condition)
            return Value(m, r.probability, r.certain)
        if m.kind is MeasureKind.TIME_TO:
            return Value(m, reach(self.graph, m.condition).conditional_mean_time)
        if m.kind is MeasureKind.STEADY:
            return Value(m, probability(self.steady, m.condition))
        if m.kind is MeasureKind.AT:
            assert m.time is not None
            return _timed(m, partial(self.at, m.condition, m.time))
        if m.kind is MeasureKind.WITHIN:
            assert m.time is not None
            return _timed(m, partial(within_times, self.graph, m.condition, [m.time]))
        if m.kind is MeasureKind.TOKENS:
            assert m.node is not None
            return Value(m, float(self._tokens[self.net.place_index[m.node]]))
        assert m.node is not None
        return Value(m, float(self._throughput[self.net.transition_index[m.node]]))

    def at(self, condition: Condition, t: float) -> Timed:
        """P(condition at t); a far time reuses the steady state already solved."""
        return at_times(self.chain, condition, [t], limit=lambda: self.steady.distribution)


def _timed(m: Measure, compute: Callable[[], Timed]) -> Value:
    """The value at m's one time; a time too far to compute is refused under m."""
    try:
        timed = compute()
    except GkError as refused:
        if m.span is None or any(d.span is not None for d in refused.diagnostics):
            raise
        raise GkError(*(replace(d, span=m.span) for d in refused.diagnostics)) from None
    return Value(m, float(timed.values[0]), mixed=timed.mixed[0])


@dataclass(frozen=True)
class AnalysisReport:
    file: str
    net: Net
    states: int
    tangible: int
    vanishing: int
    ergodic: bool
    bottom_components: tuple[tuple[str, float], ...]  # a marking of each, P(ending there)
    steady_state: tuple[tuple[str, float], ...]  # marking -> probability, most probable first
    residual: float
    method: str
    expected_tokens: tuple[tuple[str, float], ...]
    throughput: tuple[tuple[str, float], ...]
    values: tuple[Value, ...]
    transient: tuple[tuple[float, tuple[Value, ...]], ...] = field(default=())
    seconds: float = 0.0


def analyze(net: Net, file: str, measures: Sequence[Measure], times: Sequence[float] = (),
            max_states: int = 10_000_000) -> AnalysisReport:
    started = time.perf_counter()
    model = ExactModel(net, max_states)
    steady, chain, graph = model.steady, model.chain, model.graph
    markings = graph.markings[chain.tangible]
    order = np.argsort(-steady.distribution, kind="stable")
    shown = [(describe_marking(net, markings[i].tolist()), float(steady.distribution[i]))
             for i in order if steady.distribution[i] > 0]
    bottoms = []
    for k, p in enumerate(steady.absorption):
        member = int(np.flatnonzero(steady.component == k)[0])
        bottoms.append((describe_marking(net, markings[member].tolist()), float(p)))
    values = tuple(model.value(m) for m in measures)
    transient = _transient(model, measures, times)
    return AnalysisReport(
        file=file, net=net, states=graph.states, tangible=chain.size,
        vanishing=graph.states - chain.size, ergodic=steady.ergodic,
        bottom_components=tuple(bottoms), steady_state=tuple(shown),
        residual=steady.residual, method=steady.method,
        expected_tokens=tuple((p.id, float(v)) for p, v in zip(net.places, model._tokens,
                                                                strict=True)),
        throughput=tuple((t.id, float(v)) for t, v in zip(net.transitions, model._throughput,
                                                           strict=True)),
        values=values, transient=transient, seconds=time.perf_counter() - started,
    )


def _transient(model: ExactModel, measures: Sequence[Measure], times: Sequence[float]
               ) -> tuple[tuple[float, tuple[Value, ...]], ...]:
    """P(C at t) for every condition among the measures, at each --time (each a
    Value whose measure text is the condition C)."""
    conditions = {m.condition_text: m for m in measures
                  if m.kind in (MeasureKind.EVER, MeasureKind.STEADY)}
    out = []
    for t in times:
        row = tuple(_timed(replace(m, text=text, span=None), partial(model.at, m.condition, t))
                    for text, m in conditions.items())
        out.append((t, row))
    return tuple(out)


def _num(x: float) -> float | str | None:
    """Strict JSON: an infinite mean time is "inf", an undefined figure null."""
    if math.isfinite(x):
        return x
    return "inf" if x > 0 else None


def to_json(r: AnalysisReport) -> dict[str, Any]:
    return {
        "target": r.file, "net": r.net.name, "states": r.states,
        "tangible": r.tangible, "vanishing": r.vanishing, "ergodic": r.ergodic,
        "bottom_components": [{"marking": m, "probability": p} for m, p in r.bottom_components],
        "steady_state": dict(r.steady_state), "residual": r.residual, "solver": r.method,
        "expected_tokens": dict(r.expected_tokens), "throughput": dict(r.throughput),
        "conditions": {v.measure.text: _num(v.value) for v in r.values},
        "certain": {v.measure.text: v.certain for v in r.values if v.certain is not None},
        "beyond_mixing": _mixed_json(r.values),
        "transient": [{"time": t, "conditions": {v.measure.text: v.value for v in row},
                       "beyond_mixing": _mixed_json(row)} for t, row in r.transient],
        "seconds": round(r.seconds, 6),
    }


def _mixed_json(values: Sequence[Value]) -> dict[str, dict[str, float]]:
    """Each value of a time beyond mixing: it is the long-run value, and the value
    at that time is within ``error_bound`` of it (proved once ``reached_at``)."""
    return {v.measure.text: {"error_bound": v.mixed.distance, "reached_at": v.mixed.reached}
            for v in values if v.mixed is not None}


def _mixed_text(v: Value) -> str:
    if v.mixed is None:
        return ""
    return (f" (T beyond mixing: within {v.mixed.distance:.2g} of the long-run value, "
            f"reached at t = {v.mixed.reached:g})")


def render_text(r: AnalysisReport) -> str:
    lines = [
        f"{r.file}: net {r.net.name}: {r.states:,} markings, {r.tangible:,} tangible, "
        f"{r.vanishing:,} vanishing",
        f"steady state ({r.method}, residual {r.residual:.1e}): " + (
            "ergodic" if r.ergodic else f"{len(r.bottom_components)} bottom components"),
    ]
    if not r.ergodic:
        for marking, p in r.bottom_components[:STEADY_STATE_SHOWN]:
            lines.append(f"  ends in [{marking}] with probability {p:.6f}")
    lines.append(f"most probable markings in the long run (of {len(r.steady_state):,}):")
    for marking, p in r.steady_state[:STEADY_STATE_SHOWN]:
        lines.append(f"  {p:.6f}  {marking}")
    if r.values:
        lines.append("measures:")
        for v in r.values:
            certain = "" if v.certain is None else (" (certain)" if v.certain else "")
            lines.append(f"  {v.measure.text} = {v.value:.6g}{certain}{_mixed_text(v)}")
    for t, row in r.transient:
        lines.append(f"at time {t:g}: " + ", ".join(
            f"P({v.measure.text} at {t:g}) = {v.value:.6g}{_mixed_text(v)}" for v in row))
    busy = sorted(r.throughput, key=lambda kv: -kv[1])[:STEADY_STATE_SHOWN]
    lines.append("highest throughputs (firings per unit time):")
    lines += [f"  {v:.6g}  {tid}" for tid, v in busy]
    lines.append(f"({r.seconds:.2f} s)")
    return "\n".join(lines) + "\n"
