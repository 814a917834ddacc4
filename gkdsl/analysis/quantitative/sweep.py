"""Sweeping the weights of one choice point: the paper's Figs. 7-9 as a command.

The swept option gets weight w; the other options of the choice point share
1 - w in the ratio of their weights in the spec (or as fixed with --fix). A
weight of 0 removes that alternative from the net, as a choice the robot never
makes; every instance of the choice point (a sub-task expanded twice) changes
together.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

from gkdsl.analysis.fanout import SERIAL, Workers, fan_out
from gkdsl.analysis.quantitative.measures import Measure
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import error


def options_of(net: Net, choice: str) -> dict[str, float]:
    """The options of a choice point and their weights in the net, in net order."""
    found: dict[str, float] = {}
    for t in net.transitions:
        if t.decision is not None and t.decision[0] == choice:
            found.setdefault(t.decision[1], t.rate)
    if not found:
        known = sorted({t.decision[0] for t in net.transitions if t.decision is not None})
        raise error("GK101", f"no choice point '{choice}' in net {net.name}", None,
                    f"choice points: {', '.join(known) or 'none'}")
    return found


def with_choice_weights(net: Net, choice: str, weights: Mapping[str, float]) -> Net:
    """The net with the choice point's weights replaced; zero-weight options removed."""
    removed = {t.id for t in net.transitions if t.decision is not None
               and t.decision[0] == choice and weights.get(t.decision[1], t.rate) == 0}
    transitions = tuple(
        replace(t, rate=weights[t.decision[1]])
        if t.decision is not None and t.decision[0] == choice and t.decision[1] in weights
        else t
        for t in net.transitions if t.id not in removed
    )
    arcs = tuple(a for a in net.arcs if a.source not in removed and a.target not in removed)
    return net.with_nodes(transitions=transitions, arcs=arcs)


def weights_at(options: Mapping[str, float], swept: str, w: float,
               fixed: Mapping[str, float]) -> dict[str, float]:
    """Weight w for ``swept``; the rest, less what is fixed, shared by the spec's ratio."""
    free = [o for o in options if o != swept and o not in fixed]
    rest = 1.0 - w - sum(fixed.values())
    base = sum(options[o] for o in free)
    shares = {o: (rest * options[o] / base if base > 0 else 0.0) for o in free}
    return {swept: w, **fixed, **shares}


# Each point is a full exact analysis (and a simulation): a thousand is already
# hours for a large net, and `0:1:1e-9` must not try to build a billion.
MAX_POINTS = 1000


def parse_range(text: str) -> tuple[float, ...]:
    """'start:stop:step' (inclusive of stop) or a comma-separated list of weights."""
    try:
        if ":" in text:
            start, stop, step = (float(x) for x in text.split(":"))
            if not (step > 0 and math.isfinite(step) and start <= stop):
                raise ValueError
            span = (stop - start) / step
            if not span < MAX_POINTS:  # also catches NaN and inf
                raise OverflowError
            count = int(math.floor(span + 1e-9)) + 1
            values = tuple(round(start + i * step, 12) for i in range(count))
        else:
            values = tuple(float(x) for x in text.split(","))
    except OverflowError:
        raise ValueError(f"'{text}' has more than {MAX_POINTS:,} points; use a larger "
                         "step") from None
    except ValueError:
        raise ValueError(f"'{text}' is not start:stop:step nor a list of weights") from None
    if len(values) > MAX_POINTS:
        raise ValueError(f"'{text}' has more than {MAX_POINTS:,} points")
    if not values or any(not (0.0 <= v <= 1.0) for v in values):
        raise ValueError(f"weights must lie in [0, 1], got '{text}'")
    return values


@dataclass(frozen=True)
class SweepRow:
    weight: float
    weights: tuple[tuple[str, float], ...]
    exact: tuple[float, ...]
    simulated: tuple[tuple[float, float, float], ...]  # mean, low, high per measure
    # The exact figure the simulation estimates, where it differs from ``exact``:
    # P(C within horizon) for P(ever C), since a run stops at the horizon.
    exact_simulated: tuple[float | None, ...] = ()


@dataclass(frozen=True)
class SweepPoint:
    """One point of a sweep, a task of its own: the net at these weights, measured
    exactly and, with ``runs``, by simulation (every point from the same seed, so
    that the points differ by their weights, not by their random numbers)."""

    weight: float
    weights: tuple[tuple[str, float], ...]
    net: Net
    measures: tuple[Measure, ...]
    within: tuple[Measure | None, ...]  # exact counterparts of the simulated figures
    max_states: int
    runs: int
    seed: int
    horizon: float | None


def measure_point(point: SweepPoint) -> SweepRow:
    from gkdsl.analysis.quantitative.estimate import estimate
    from gkdsl.analysis.quantitative.exact import ExactModel

    model = ExactModel(point.net, point.max_states)
    exact = tuple(model.value(m).value for m in point.measures)
    if not point.runs:
        return SweepRow(point.weight, point.weights, exact, ())
    simulated = tuple((e.mean, e.low, e.high) for e in
                      estimate(point.net, point.measures, point.runs, point.seed, point.horizon))
    within = tuple(model.value(h).value if h is not None else None for h in point.within)
    return SweepRow(point.weight, point.weights, exact, simulated, within)


def measure_points(points: Sequence[SweepPoint], workers: Workers = SERIAL) -> list[SweepRow]:
    """The rows of a sweep, in order, the points shared among ``workers``."""
    return fan_out(measure_point, points, workers)


def to_csv(choice: str, swept: str, measures: Sequence[str], rows: Sequence[SweepRow]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    options = [o for o, _ in rows[0].weights] if rows else []
    header = [f"{choice}.{swept}", *(f"weight {o}" for o in options if o != swept)]
    for i, m in enumerate(measures):
        header.append(f"{m} exact")
        if rows and rows[0].simulated:
            if rows[0].exact_simulated and rows[0].exact_simulated[i] is not None:
                header.append(f"{m} exact within horizon")
            header += [f"{m} simulated", f"{m} low", f"{m} high"]
    writer.writerow(header)
    for row in rows:
        line: list[object] = [row.weight, *(round(w, 12) for o, w in row.weights if o != swept)]
        for i, value in enumerate(row.exact):
            line.append(repr(value))
            if row.simulated:
                if row.exact_simulated and row.exact_simulated[i] is not None:
                    line.append(repr(row.exact_simulated[i]))
                line += [repr(x) for x in row.simulated[i]]
        writer.writerow(line)
    return out.getvalue()


def plot_png(choice: str, swept: str, measures: Sequence[str],
             rows: Sequence[SweepRow]) -> bytes | None:
    """A PNG of the sweep when matplotlib (the `plot` extra) is installed, else None."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=100)
    xs = [r.weight for r in rows]
    for i, m in enumerate(measures):
        ax.plot(xs, [r.exact[i] for r in rows], marker="o", label=f"{m} (exact)")
        if rows and rows[0].simulated:
            lows = [r.simulated[i][1] for r in rows]
            highs = [r.simulated[i][2] for r in rows]
            ax.fill_between(xs, lows, highs, alpha=0.25, label=f"{m} (simulated, 95% CI)")
    ax.set_xlabel(f"weight of {swept} at choice point {choice}")
    ax.set_ylabel("probability")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", metadata={"Software": None})
    plt.close(fig)
    return buffer.getvalue()
