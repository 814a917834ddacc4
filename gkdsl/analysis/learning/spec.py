"""What learning reads from a spec: its choose blocks, the default task to learn on,
and spec conditions as place tests of a net."""

from __future__ import annotations

from gkdsl.analysis.graph import Condition, PlaceTest
from gkdsl.language import ir
from gkdsl.net.build import predicate_label
from gkdsl.net.model import Net


def spec_choices(spec: ir.Spec) -> list[ir.Choice]:
    """Every choose block of the spec, in declaration order."""
    return [s for task in spec.tasks for s in ir.walk(task.body) if isinstance(s, ir.Choice)]


def default_root(spec: ir.Spec) -> str:
    """The innermost task whose net contains every choice point of the spec (the one
    no other such task is a sub-task of; declaration order breaks ties): for
    specs/goalkeeper.gk, BallInterception. The spec's root if it declares no choice."""
    calls = {t.name: {s.task for s in ir.walk(t.body) if isinstance(s, ir.RunTask)}
             for t in spec.tasks}
    own = {t.name: {s.name for s in ir.walk(t.body) if isinstance(s, ir.Choice)}
           for t in spec.tasks}
    below: dict[str, set[str]] = {}

    def subtasks(name: str) -> set[str]:
        if name not in below:
            below[name] = {name}
            for child in calls.get(name, ()):
                below[name] |= subtasks(child)
        return below[name]

    every = set().union(*own.values()) if own else set()
    if not every:
        return spec.root or (spec.tasks[0].name if spec.tasks else "")
    covers = {t.name: set().union(*(own[s] for s in subtasks(t.name))) for t in spec.tasks}
    most = max(len(c) for c in covers.values())
    candidates = [t.name for t in spec.tasks if len(covers[t.name]) == most]
    innermost = [t for t in candidates
                 if not any(c != t and c in subtasks(t) for c in candidates)]
    return innermost[0]


def literal_condition(net: Net, spec: ir.Spec, condition: ir.Condition) -> Condition | None:
    """Spec literals as place tests; None when a literal can never hold in this net
    (its predicate has no place here and its constant initial value contradicts it)."""
    tests: list[PlaceTest] = []
    initial = {p.name: p.initial for p in spec.predicates}
    for lit in condition:
        pos = net.place_by_label(predicate_label(lit.predicate, lit.positive))
        neg = net.place_by_label(predicate_label(lit.predicate, not lit.positive))
        if pos is not None:
            tests.append(PlaceTest(pos.id, True))
        elif neg is not None:
            tests.append(PlaceTest(neg.id, False))
        elif initial.get(lit.predicate, False) != lit.positive:
            return None  # never set in this net, and false from the start
    return tuple(tests)
