"""The measure language of analyze, simulate and sweep.

    P(ever C)       probability of ever reaching C, from the initial marking
    time(ever C)    mean time to reach C, over the runs that do
    P(C)            long-run probability that C holds
    P(C at T)       probability that C holds at time T
    P(C within T)   probability of reaching C by time T
    E(p)            long-run mean tokens in place p (a predicate means its place)
    X(t)            long-run throughput of transition t (firings per unit time)

C is a condition: literals ``X`` / ``not X`` separated by commas, over
predicate names, place ids or place labels.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from enum import StrEnum

from gkdsl.analysis.graph import Condition, PlaceTest
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import error
from gkdsl.source.span import Span


class MeasureKind(StrEnum):
    EVER = "ever"
    TIME_TO = "time"
    STEADY = "steady"
    AT = "at"
    WITHIN = "within"
    TOKENS = "tokens"
    THROUGHPUT = "throughput"


@dataclass(frozen=True, slots=True)
class Measure:
    text: str  # as the user wrote it, for reports and CSV headers
    kind: MeasureKind
    condition: Condition = ()
    time: float | None = None
    node: str | None = None  # place or transition id
    condition_text: str = ""  # C as written
    span: Span | None = field(default=None, compare=False)  # where it was written


_FORMS = [
    (re.compile(r"^P\(\s*ever\s+(?P<c>.+?)\s*\)$"), MeasureKind.EVER),
    (re.compile(r"^time\(\s*ever\s+(?P<c>.+?)\s*\)$"), MeasureKind.TIME_TO),
    (re.compile(r"^P\(\s*(?P<c>.+?)\s+at\s+(?P<t>\S+)\s*\)$"), MeasureKind.AT),
    (re.compile(r"^P\(\s*(?P<c>.+?)\s+within\s+(?P<t>\S+)\s*\)$"), MeasureKind.WITHIN),
    (re.compile(r"^P\(\s*(?P<c>.+?)\s*\)$"), MeasureKind.STEADY),
    (re.compile(r"^E\(\s*(?P<n>[^()]+?)\s*\)$"), MeasureKind.TOKENS),
    (re.compile(r"^X\(\s*(?P<n>[^()]+?)\s*\)$"), MeasureKind.THROUGHPUT),
]


def condition_of(net: Net, text: str, span: Span | None = None) -> Condition:
    """'X, not Y' over predicate names, place ids or place labels.

    ``span`` is where ``text`` stands (on the command line); an unknown name is
    reported with carets under that name alone.
    """
    tests = []
    offset = 0
    for raw in text.split(","):
        part = raw.strip()
        positive = not part.startswith("not ")
        name = part.removeprefix("not ").strip()
        if not name:
            raise error("GK006", f"empty literal in condition '{text}'", span)
        at = text.find(name, offset)
        tests.append(PlaceTest(_place(net, name, _sub_span(span, at, len(name))), positive))
        offset += len(raw) + 1
    return tuple(tests)


def _sub_span(span: Span | None, offset: int, width: int) -> Span | None:
    """The part of a one-line span that starts ``offset`` characters into it."""
    if span is None or offset < 0 or span.line != span.end_line:
        return span
    column = span.column + offset
    return Span(span.file, span.line, column, span.line, column + width)


def _place(net: Net, name: str, span: Span | None) -> str:
    place = net.place_by_label(f"predicate.{name}") or net.place_by_label(name)
    if place is None and name in net.place_index:
        place = net.place(name)
    if place is None:
        raise error("GK101", f"no predicate or place named '{name}' in net {net.name}", span)
    return place.id


def _transition(net: Net, name: str, span: Span | None) -> str:
    if name in net.transition_index:
        return name
    found = [t.id for t in net.transitions if t.label == name]
    if not found:
        raise error("GK101", f"no transition named '{name}' in net {net.name}", span)
    return found[0]


def _time(text: str, span: Span | None) -> float:
    try:
        value = float(text)
    except ValueError:
        raise error("GK006", f"'{text}' is not a time", span) from None
    if not math.isfinite(value) or value < 0:
        raise error("GK006", f"a time must be finite and not negative, got {text}", span)
    return value


def parse_measure(net: Net, text: str, span: Span | None = None) -> Measure:
    stripped = text.strip()
    for pattern, kind in _FORMS:
        match = pattern.match(stripped)
        if match is None:
            continue
        groups = match.groupdict()
        if kind in (MeasureKind.TOKENS, MeasureKind.THROUGHPUT):
            name = groups["n"].strip()
            node = _place(net, name, span) if kind is MeasureKind.TOKENS \
                else _transition(net, name, span)
            return Measure(stripped, kind, node=node, span=span)
        time = _time(groups["t"], span) if "t" in groups else None
        return Measure(stripped, kind, condition_of(net, groups["c"], span), time,
                       condition_text=groups["c"].strip(), span=span)
    raise error("GK006", f"cannot read measure '{text}'", span,
                "forms: P(ever C), time(ever C), P(C), P(C at T), P(C within T), E(p), X(t)")
