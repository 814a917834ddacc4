"""The check pass: a compiled spec or a read PNML net -> a verdict on its properties.

Builds the reachability graph (gkdsl.analysis.statespace), reads every behavioural
property off it (gkdsl.properties), computes the exact P- and T-invariants
(gkdsl.invariants) and proves that each predicate pair and exclusive group is
conserved. Reports speak the spec's language: markings by their true
predicates, traces by the event, action effect or choice each firing came from.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from gkdsl.analysis.graph import (
    Condition,
    NetProperty,
    PlaceTest,
    PropertyKind,
    ReachabilityGraph,
    Semantics,
)
from gkdsl.analysis.qualitative.invariants import (
    InvariantCheck,
    Semiflows,
    check_invariant,
    p_semiflows,
    t_semiflows,
)
from gkdsl.analysis.qualitative.properties import (
    Analysis,
    Bounds,
    DeadMarking,
    DeadMarkings,
    Liveness,
    PropertyResult,
    bounds,
    dead_markings,
    evaluate,
    liveness,
    reversibility,
    stable_places,
)
from gkdsl.analysis.statespace.bounds import ProvedBounds, marking_bound, place_bounds
from gkdsl.analysis.statespace.explorer import build_graph
from gkdsl.net.build import predicate_id, predicate_label
from gkdsl.net.model import Layer, Net, Transition

if TYPE_CHECKING:  # a PNML check does not pay the language's import
    from gkdsl.language import ir

REPORTED_DEAD_MARKINGS = 20  # with a shortest trace each; the count is always exact
TERMINAL_SHOWN = 3  # terminal markings named in the text report


@dataclass(frozen=True)
class Claim:
    """A weighted token sum the model promises to keep, e.g. X + NOT_X = 1."""

    name: str
    weights: tuple[tuple[str, int], ...]  # place id -> weight
    expected: int


@dataclass(frozen=True)
class CheckTarget:
    net: Net
    file: str
    properties: tuple[NetProperty, ...] = ()
    terminals: tuple[Condition, ...] = ()
    claims: tuple[Claim, ...] = ()


@dataclass(frozen=True)
class CheckReport:
    target: CheckTarget
    semantics: Semantics
    states: int
    edges: int
    tangible: int
    vanishing: int
    bounds: Bounds
    dead: DeadMarkings
    liveness: Liveness
    reversible: bool
    home_states: int | None
    stable: tuple[str, ...]
    p_invariants: Semiflows
    t_invariants: Semiflows
    claims: tuple[tuple[Claim, InvariantCheck], ...]
    results: tuple[PropertyResult, ...]
    dead_marking_text: tuple[str, ...]
    seconds: float
    # GSPN only: groups of vanishing markings that immediate transitions never leave,
    # each as (a marking of it, a shortest trace to it, the transitions that loop)
    timeless_traps: tuple[tuple[str, tuple[int, ...], tuple[str, ...]], ...] = ()
    # at most this many markings by the P-invariant bounds, known before exploring;
    # None when some place has no proven bound
    marking_bound: int | None = None

    @property
    def ok(self) -> bool:
        return not self.timeless_traps and all(r.holds for r in self.results) and all(
            c.conserved and c.constant == claim.expected for claim, c in self.claims)


# -- targets --------------------------------------------------------------------
def _literal_test(net: Net, lit: ir.Literal) -> PlaceTest:
    place = net.place_by_label(predicate_label(lit.predicate, lit.positive))
    if place is not None:
        return PlaceTest(place.id, True)
    # The plan never touches this predicate's place of this sign: test the other one.
    other = net.place_by_label(predicate_label(lit.predicate, not lit.positive))
    assert other is not None, lit
    return PlaceTest(other.id, False)


def spec_condition(net: Net, condition: ir.Condition) -> Condition:
    return tuple(_literal_test(net, lit) for lit in condition)


_CHECK_KINDS = {k.value: k for k in PropertyKind}


def target_from_spec(spec: ir.Spec, net: Net) -> CheckTarget:
    props = tuple(
        NetProperty(c.text, _CHECK_KINDS[c.kind], c.bound,
                    None if c.condition is None else spec_condition(net, c.condition), c.span)
        for c in spec.checks
    )
    terminals = tuple(spec_condition(net, t) for t in spec.terminals)
    return CheckTarget(net, spec.file, props, terminals, _spec_claims(spec, net))


def _spec_claims(spec: ir.Spec, net: Net) -> tuple[Claim, ...]:
    claims = [Claim(f"predicate {p.name}: {p.name} + NOT_{p.name} = 1",
                    ((predicate_id(p.name, True), 1), (predicate_id(p.name, False), 1)), 1)
              for p in spec.predicates]
    claims += [Claim(f"exclusive group {g.name}: {' + '.join(g.members)} = 1",
                     tuple((m, 1) for m in g.members), 1) for g in spec.groups]
    claims += _plan_claims(spec, net)
    ids = {p.id for p in net.places}
    return tuple(c for c in claims if all(pid in ids for pid, _ in c.weights))


def _plan_claims(spec: ir.Spec, net: Net) -> list[Claim]:
    """A team: each robot's plan holds one control token (its coordinator's places
    but the `task.` and `action.` ones, which mark what runs), so no robot's plan
    loses or copies a step, whatever the other robots do."""
    if spec.team is None:
        return []
    claims = []
    for robot in spec.team.robots:
        places = [p.id for p in net.places if p.layer is Layer.COORDINATOR
                  and p.label.startswith(f"{robot.name}.")]
        if places:
            claims.append(Claim(f"robot {robot.name}: one plan token in {len(places)} control "
                                "places", tuple((pid, 1) for pid in places), 1))
    return claims


def target_from_net(net: Net, file: str) -> CheckTarget:
    """A net read from PNML: predicate pairs are recognised by their labels."""
    claims = []
    for p in net.places:
        if p.label.startswith("predicate.") and not p.label.startswith("predicate.NOT_"):
            other = net.place_by_label(p.label.replace("predicate.", "predicate.NOT_", 1))
            if other is not None:
                name = p.label.removeprefix("predicate.")
                claims.append(Claim(f"predicate {name}: {name} + NOT_{name} = 1",
                                    ((p.id, 1), (other.id, 1)), 1))
    return CheckTarget(net, file, claims=tuple(claims))


# -- running --------------------------------------------------------------------
ProgressFn = Callable[[int, int], None]
EstimateFn = Callable[[int | None], None]


def estimate_markings(net: Net, semiflows: Semiflows) -> tuple[int | None, ProvedBounds]:
    """At most how many markings the net has by its P-invariant bounds (None if some
    place is unbounded by them), before exploring; and the place bounds it used."""
    proved = ProvedBounds(place_bounds(net))
    flows = [(f.vector, f.constant or 0) for f in semiflows.flows]
    return marking_bound(net, proved.per_place, flows), proved


def run_check(target: CheckTarget, semantics: Semantics = Semantics.GSPN,
              max_states: int = 10_000_000, progress: ProgressFn | None = None,
              on_estimate: EstimateFn | None = None) -> CheckReport:
    """Raises GkError GK503 at the state limit and GK505 for an unbounded net.
    ``on_estimate`` hears the bound on the markings before exploring starts."""
    started = time.perf_counter()
    net = target.net
    p_flows = p_semiflows(net)
    estimate, proved = estimate_markings(net, p_flows)
    if on_estimate is not None:
        on_estimate(estimate)
    graph = build_graph(net, semantics, max_states, progress, proved)
    analysis = Analysis(graph)  # the tree and the components, computed once for all checks
    dead = dead_markings(analysis, target.terminals, limit=REPORTED_DEAD_MARKINGS)
    live = liveness(analysis)
    rev = reversibility(analysis)
    results = evaluate(analysis, target.properties, target.terminals)
    claims = tuple((c, check_invariant(net, dict(c.weights))) for c in target.claims)
    vanishing = int(np.count_nonzero(graph.vanishing))
    shown = tuple(describe_marking(net, d.marking) for d in (*dead.deadlocks, *dead.terminal))
    traps = timeless_traps(analysis) if semantics is Semantics.GSPN else ()
    return CheckReport(
        target=target, semantics=semantics, states=graph.states, edges=graph.edges,
        tangible=graph.states - vanishing, vanishing=vanishing, bounds=bounds(graph),
        dead=dead, liveness=live, reversible=rev.reversible,
        home_states=None if rev.home_states is None else int(rev.home_states.size),
        stable=stable_places(graph), p_invariants=p_flows,
        t_invariants=t_semiflows(net), claims=claims, results=results,
        dead_marking_text=shown, seconds=time.perf_counter() - started,
        timeless_traps=traps, marking_bound=estimate,
    )


def timeless_traps(of: ReachabilityGraph | Analysis
                   ) -> tuple[tuple[str, tuple[int, ...], tuple[str, ...]], ...]:
    """Bottom strongly connected components made only of vanishing markings: once
    there, immediate transitions fire forever and time never passes."""
    from gkdsl.analysis.statespace.paths import shortest_path

    analysis = of if isinstance(of, Analysis) else Analysis(of)
    graph = analysis.graph
    if graph.states == 0 or not graph.vanishing.any():
        return ()
    components = analysis.components
    count, labels = components.count, components.labels
    leaves = ~components.bottom
    has_edge = np.zeros(count, dtype=bool)
    has_edge[labels[graph.src]] = True
    all_vanishing = np.ones(count, dtype=bool)
    np.logical_and.at(all_vanishing, labels, graph.vanishing)
    traps = []
    for k in np.flatnonzero(~leaves & has_edge & all_vanishing)[:REPORTED_DEAD_MARKINGS]:
        members = np.flatnonzero(labels == k)
        state = int(members.min())
        inside = np.isin(graph.src, members)
        names = tuple(sorted({graph.net.transitions[t].id
                              for t in np.unique(graph.transition[inside])}))
        traps.append((describe_marking(graph.net, graph.markings[state].tolist()),
                      tuple(shortest_path(graph, state)), names))
    return tuple(traps)


# -- words ----------------------------------------------------------------------
def describe_marking(net: Net, marking: Sequence[int]) -> str:
    """A marking by what it means: true predicates, active tasks, running actions.

    Negative predicate places and plan-internal places are left out unless the
    net is not a gkdsl net, where every marked place is named.
    """
    words = []
    for place, tokens in zip(net.places, marking, strict=True):
        if not tokens or place.label.startswith("predicate.NOT_"):
            continue
        label = place.label.removeprefix("predicate.")
        words.append(label if tokens == 1 else f"{label}={tokens}")
    return ", ".join(words) or "no token anywhere"


def describe_transition(t: Transition) -> str:
    if t.origin is None:
        return f"'{t.label}'"
    where = f" at {t.origin.span}" if t.origin.span is not None else ""
    return f"{t.origin.text} [{t.id}{where}]"


def trace_lines(net: Net, trace: Sequence[int], indent: str = "      ") -> list[str]:
    if not trace:
        return [f"{indent}(the initial marking)"]
    return [f"{indent}{i}. {describe_transition(net.transitions[t])}"
            for i, t in enumerate(trace, start=1)]


def _dead_section(report: CheckReport) -> list[str]:
    net, dead = report.target.net, report.dead
    lines = [f"deadlocks: {dead.deadlock_count}" + (
        f" (and {dead.terminal_count} terminal markings)" if dead.terminal_count else "")]
    texts = list(report.dead_marking_text)
    for i, d in enumerate(dead.deadlocks, start=1):
        lines.append(f"  deadlock {i}: {texts[i - 1]}")
        lines.append(f"    reached by {len(d.trace)} firings:")
        lines += trace_lines(net, d.trace)
    if dead.deadlock_count > len(dead.deadlocks):
        lines.append(f"  ({dead.deadlock_count - len(dead.deadlocks)} more deadlocks not shown)")
    # Terminal markings are intended ends: named, without traces (--format json has them).
    for i, text in enumerate(texts[len(dead.deadlocks):][:TERMINAL_SHOWN], start=1):
        lines.append(f"  terminal {i}: {text}")
    if dead.terminal_count > TERMINAL_SHOWN:
        lines.append(f"  ({dead.terminal_count - TERMINAL_SHOWN} more terminal markings)")
    return lines


def _traps_section(report: CheckReport) -> list[str]:
    if not report.timeless_traps:
        return []
    net = report.target.net
    lines = [f"TIMELESS TRAPS: {len(report.timeless_traps)} (immediate transitions fire "
             "forever and time never passes; give the looping steps an `until` that lasts)"]
    for i, (marking, trace, names) in enumerate(report.timeless_traps, start=1):
        lines.append(f"  trap {i}: {marking}")
        lines.append(f"    looping: {', '.join(names)}")
        lines.append(f"    reached by {len(trace)} firings:")
        lines += trace_lines(net, trace)
    return lines


def _liveness_section(report: CheckReport) -> list[str]:
    net, live = report.target.net, report.liveness
    lines = [f"quasi-live (every transition fires somewhere, L1): {_yes(live.quasi_live)}",
             f"live (every transition can always fire again, L4): {_yes(live.live_net)}"]
    if live.dead_transitions:
        lines.append(f"  transitions that never fire ({len(live.dead_transitions)}):")
        for tid in live.dead_transitions:
            lines.append(f"    {describe_transition(net.transition(tid))}")
    return lines


def _claims_section(report: CheckReport) -> list[str]:
    if not report.claims:
        return []
    kept = [c for c, r in report.claims if r.conserved and r.constant == c.expected]
    lines = [f"conserved (P-invariants proved on the net): {len(kept)} of {len(report.claims)}"]
    for claim, result in report.claims:
        if not (result.conserved and result.constant == claim.expected):
            lines.append(f"  NOT conserved: {claim.name} (initially {result.constant}; "
                         f"changed by {', '.join(result.breaking) or 'nothing'})")
    return lines


def _properties_section(report: CheckReport) -> list[str]:
    if not report.results:
        return ["declared properties: none"]
    lines = ["declared properties:"]
    for r in report.results:
        where = f"  ({r.property.span})" if r.property.span else ""
        lines.append(f"  [{'ok' if r.holds else 'FAIL'}] {r.property.name}{where}")
        if r.message:
            lines.append(f"      {r.message}")
        if r.trace is not None and (not r.holds or r.property.kind is PropertyKind.REACHABLE):
            if r.state is not None:
                lines.append(f"      marking: {_marking_of(report, r.state)}")
            lines += trace_lines(report.target.net, r.trace, "        ")
    return lines


def _marking_of(report: CheckReport, state: int) -> str:
    # Only the few reported states are looked up, via the trace from the initial marking.
    net = report.target.net
    result = next(r for r in report.results if r.state == state)
    marking = net.initial_marking.copy()
    for t in result.trace or ():
        marking += net.incidence[t]
    return describe_marking(net, marking.tolist())


def bound_words(bound: int | None) -> str:
    """The estimate as the reports say it."""
    if bound is None:
        return "no bound on the markings from the P-invariants (some place is unbounded by them)"
    return f"at most {big_number(bound)} markings by the P-invariant bounds"


def big_number(n: int) -> str:
    """Digits with separators up to 10**15, then a power of ten (bounds can be huge)."""
    if n < 10**15:
        return f"{n:,}"
    exponent = len(str(n)) - 1
    head = -(-n // 10 ** (exponent - 2))  # three digits, rounded up: still an upper bound
    if head == 1000:
        head, exponent = 100, exponent + 1
    return f"{head / 100:.2f}e{exponent}"


def _yes(flag: bool) -> str:
    return "yes" if flag else "no"


def render_text(report: CheckReport) -> str:
    b = report.bounds
    net = report.target.net
    head = [
        f"{report.target.file}: net {net.name}: {len(net.places)} places, "
        f"{len(net.transitions)} transitions, {len(net.arcs)} arcs",
        f"reachability graph ({report.semantics.value} semantics): {report.states:,} markings "
        f"({report.tangible:,} tangible, {report.vanishing:,} vanishing), {report.edges:,} edges",
        f"before exploring: {bound_words(report.marking_bound)}",
        f"bounded: yes, at most {b.max_in_place} token(s) in a place and "
        f"{b.max_per_marking} in a marking",
        f"safe (at most one token per place): {_yes(b.safe)}",
        f"reversible (the initial marking can always be reached again): "
        f"{_yes(report.reversible)}"
        + ("" if report.home_states is None else f"; home markings: {report.home_states:,}"),
        f"stable places (same tokens in every marking): {len(report.stable)}",
        f"P-invariants: {len(report.p_invariants.flows)} minimal"
        + ("" if report.p_invariants.complete else f" ({report.p_invariants.message})")
        + f"; T-invariants: {len(report.t_invariants.flows)} minimal"
        + ("" if report.t_invariants.complete else f" ({report.t_invariants.message})"),
    ]
    body = [*_claims_section(report), *_dead_section(report), *_traps_section(report),
            *_liveness_section(report), *_properties_section(report)]
    verdict = "all declared properties hold" if report.ok else "some properties FAIL"
    return "\n".join([*head, *body, f"{verdict} ({report.seconds:.2f} s)"]) + "\n"


def _dead_json(net: Net, d: DeadMarking, text: str) -> dict[str, Any]:
    return {"marking": text, "terminal": d.terminal,
            "trace": [net.transitions[t].id for t in d.trace],
            "trace_text": [describe_transition(net.transitions[t]) for t in d.trace]}


def to_json(report: CheckReport) -> dict[str, Any]:
    net, b, live = report.target.net, report.bounds, report.liveness
    texts = iter(report.dead_marking_text)
    dead = [_dead_json(net, d, next(texts)) for d in (*report.dead.deadlocks,
                                                      *report.dead.terminal)]
    return {
        "target": report.target.file, "net": net.name, "semantics": report.semantics.value,
        "states": report.states, "edges": report.edges, "tangible": report.tangible,
        "vanishing": report.vanishing, "marking_bound": report.marking_bound,
        "bounded": True, "safe": b.safe,
        "max_tokens_in_place": b.max_in_place, "max_tokens_per_marking": b.max_per_marking,
        "place_bounds": {p.id: n for p, n in zip(net.places, b.per_place, strict=True)},
        "deadlock": report.dead.deadlock_count > 0,
        "deadlocks": report.dead.deadlock_count, "terminal_markings": report.dead.terminal_count,
        "dead_markings": dead,
        "quasi_live": live.quasi_live, "live": live.live_net,
        "dead_transitions": list(live.dead_transitions),
        "non_live_transitions": list(live.non_live_transitions),
        "reversible": report.reversible, "stable_place": bool(report.stable),
        "stable_places": list(report.stable),
        "p_invariants": _flows(report.p_invariants), "t_invariants": _flows(report.t_invariants),
        "conserved": [{"claim": c.name, "holds": r.conserved and r.constant == c.expected}
                      for c, r in report.claims],
        "properties": [{"name": r.property.name, "kind": r.property.kind.value,
                        "holds": r.holds, "message": r.message,
                        "trace": None if r.trace is None
                        else [net.transitions[t].id for t in r.trace]}
                       for r in report.results],
        "timeless_traps": [{"marking": m, "looping": list(names),
                            "trace": [net.transitions[t].id for t in trace]}
                           for m, trace, names in report.timeless_traps],
        "ok": report.ok, "seconds": round(report.seconds, 6),
    }


def _flows(flows: Semiflows) -> list[dict[str, int]]:
    return [dict(zip(f.support, (v for v in f.vector if v), strict=True)) for f in flows.flows]


def junit_xml(reports: Sequence[CheckReport]) -> str:
    """A test suite per target; a test case per declared property and per claim."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', "<testsuites>"]
    for report in reports:
        lines += _junit_suite(report)
    lines.append("</testsuites>")
    return "\n".join(lines) + "\n"


def _junit_suite(report: CheckReport) -> list[str]:
    from xml.sax.saxutils import escape, quoteattr

    cases = [(r.property.name, r.holds, r.message) for r in report.results]
    cases += [(c.name, r.conserved and r.constant == c.expected, "not conserved")
              for c, r in report.claims]
    failures = sum(1 for _, ok, _ in cases if not ok)
    suite = quoteattr(f"gkdsl check {report.target.file}")
    lines = [f"<testsuite name={suite} tests=\"{len(cases)}\" failures=\"{failures}\" "
             f"time=\"{report.seconds:.3f}\">"]
    for name, ok, message in cases:
        failure = "" if ok else (f"<failure message={quoteattr(message)}>"
                                 f"{escape(message)}</failure>")
        lines.append(f"<testcase classname={suite} name={quoteattr(name)}>{failure}</testcase>")
    lines.append("</testsuite>")
    return lines
