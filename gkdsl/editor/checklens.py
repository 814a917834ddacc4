"""The "check this spec" lens: `gkdsl check` run in the background, its failures shown
on the `check` lines they are about, each trace step pointing at the spec line it
came from (the event, the action's effect, the choice).

The check runs in a worker thread with a state limit. Cancelling it sets an event
that the state-space exploration sees through its progress callback, which it calls
a few times a second; the exploration then stops with :class:`Cancelled`.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from lsprotocol import types as lsp

from gkdsl.editor.convert import path_to_uri, to_location, to_range
from gkdsl.editor.diagnostics import explain_link
from gkdsl.editor.workspace import Analysis
from gkdsl.source.diagnostics import Diagnostic, GkError
from gkdsl.source.span import Span

CHECK_COMMAND = "gkdsl.check"
CANCEL_COMMAND = "gkdsl.cancelCheck"
SOURCE = "gkdsl check"
DEFAULT_MAX_STATES = 200_000


class Cancelled(Exception):
    pass


@dataclass(frozen=True, slots=True)
class Step:
    text: str  # the event, action effect or choice, in the spec's words
    span: Span | None


@dataclass(frozen=True, slots=True)
class Failure:
    name: str  # the property as written
    span: Span | None  # its `check` line
    message: str
    trace: tuple[Step, ...]


@dataclass(frozen=True, slots=True)
class Outcome:
    file: str
    states: int
    holding: int
    failures: tuple[Failure, ...]
    problems: tuple[Diagnostic, ...] = ()  # the check could not run (state limit, ...)


def lenses(analysis: Analysis, file: str, running: bool) -> list[lsp.CodeLens]:
    """One lens above the first `check` line (or the first line): run, or cancel."""
    uri = path_to_uri(file)
    spans = [c.span for c in analysis.spec.checks] if analysis.spec is not None else []
    first = next((s for s in spans if s.file == file), None)
    where = to_range(first) if first is not None else to_range(None)
    command = lsp.Command("gkdsl: checking... (cancel)", CANCEL_COMMAND,
                          arguments=[uri]) if running \
        else lsp.Command("\u25b6 check this spec", CHECK_COMMAND, arguments=[uri])
    return [lsp.CodeLens(where, command)]


def _steps(net: object, trace: Sequence[int]) -> tuple[Step, ...]:
    from gkdsl.net.model import Net

    assert isinstance(net, Net)
    out = []
    for t in trace:
        tr = net.transitions[t]
        if tr.origin is None:
            out.append(Step(f"'{tr.label}'", None))
        else:
            out.append(Step(tr.origin.text, tr.origin.span))
    return tuple(out)


def run(analysis: Analysis, max_states: int, cancel: threading.Event) -> Outcome:
    """Compile the analysed spec to its net and check it; raises Cancelled."""
    from gkdsl.analysis.graph import Semantics
    from gkdsl.analysis.qualitative.check import run_check, target_from_spec
    from gkdsl.compile.layers import build_layers
    from gkdsl.compile.merge import merge

    file = str(analysis.main)
    spec = analysis.spec
    if spec is None:
        return Outcome(file, 0, 0, (), tuple(d for d in analysis.diagnostics if d.is_error))

    def progress(states: int, edges: int) -> None:
        if cancel.is_set():
            raise Cancelled

    try:
        layers = build_layers(spec, None)
        net = merge(layers.all(), f"{spec.name}.{layers.root}")
        report = run_check(target_from_spec(spec, net), Semantics.GSPN, max_states, progress)
    except GkError as exc:
        return Outcome(file, 0, 0, (), exc.diagnostics)
    if cancel.is_set():
        raise Cancelled
    failures = tuple(
        Failure(r.property.name, r.property.span, r.message or "does not hold",
                _steps(net, r.trace or ()))
        for r in report.results if not r.holds)
    traps = tuple(
        Failure("no timeless trap", None, f"immediate transitions loop forever at {marking} "
                f"(looping: {', '.join(names)})", _steps(net, trace))
        for marking, trace, names in report.timeless_traps)
    holding = sum(1 for r in report.results if r.holds)
    return Outcome(file, report.states, holding, failures + traps)


def to_diagnostics(outcome: Outcome, path: Path) -> list[lsp.Diagnostic]:
    out = []
    for f in outcome.failures:
        related = [lsp.DiagnosticRelatedInformation(
            to_location(s.span) if s.span is not None else
            lsp.Location(path_to_uri(path), to_range(f.span)), f"{i}. {s.text}")
            for i, s in enumerate(f.trace, start=1)]
        trace = "; trace: " + " -> ".join(s.text for s in f.trace) if f.trace else ""
        out.append(lsp.Diagnostic(
            range=to_range(f.span), message=f"check {f.name} FAILS: {f.message}{trace}",
            severity=lsp.DiagnosticSeverity.Error, source=SOURCE,
            related_information=related or None))
    for d in outcome.problems:
        mine = d.span is None or Path(d.span.file).resolve() == path
        out.append(lsp.Diagnostic(range=to_range(d.span if mine else None),
                                  message=d.message, severity=lsp.DiagnosticSeverity.Error,
                                  code=d.code, code_description=explain_link(d.code),
                                  source=SOURCE))
    return out


def summary(outcome: Outcome) -> str:
    if outcome.problems:
        return f"gkdsl check: could not check: {outcome.problems[0].message}"
    verdict = "all declared properties hold" if not outcome.failures else \
        f"{len(outcome.failures)} FAIL"
    return f"gkdsl check: {outcome.states:,} markings; {outcome.holding} hold; {verdict}"
