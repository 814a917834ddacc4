"""How big and how deep a root's plan expands, measured before it is expanded.

Task places are macro places: every `do Task` is a copy of that task's net. A
chain of calls hundreds deep would exhaust Python's recursion in the layer
builder, and a chain where each task calls the next twice doubles the net at
every level (2^40 copies from a 40-line spec). Both are found here, on the
call graph alone and without recursion, and reported at the `do` step where the
limit is passed.
"""

from __future__ import annotations

from gkdsl.language import ir
from gkdsl.source.diagnostics import error
from gkdsl.source.span import Span

# The layer builder uses about five Python frames per level of calls; 100
# levels stay far below the interpreter's limit of 1000.
MAX_CALL_DEPTH = 100
# Steps of the expanded plan: each becomes a few places and transitions.
MAX_EXPANDED_STEPS = 1_000_000


def _calls(task: ir.Task) -> list[ir.RunTask]:
    return [s for s in ir.walk(task.body) if isinstance(s, ir.RunTask)]


def _measures(spec: ir.Spec, root: str) -> dict[str, tuple[int, int]]:
    """(depth, expanded steps) of every task reachable from ``root``, iteratively.

    Tasks do not call themselves (GK401 is checked before), so the call graph is
    a DAG and each task is measured once, after its callees."""
    done: dict[str, tuple[int, int]] = {}
    stack: list[tuple[str, bool]] = [(root, False)]
    while stack:
        name, ready = stack.pop()
        if name in done:
            continue
        task = spec.task(name)
        calls = _calls(task)
        if not ready:
            stack.append((name, True))
            stack.extend((c.task, False) for c in calls if c.task not in done)
            continue
        depth = 1 + max((done[c.task][0] for c in calls), default=0)
        own = sum(1 for _ in ir.walk(task.body))
        size = own + sum(done[c.task][1] for c in calls)
        done[name] = (depth, min(size, MAX_EXPANDED_STEPS + 1))
    return done


def check_expansion(spec: ir.Spec, root: str) -> None:
    """GK007 when the plan of ``root`` calls too deep or expands too large."""
    measures = _measures(spec, root)
    depth, size = measures[root]
    if depth > MAX_CALL_DEPTH:
        span = _deepest_call(spec, root, measures)
        raise error("GK007", f"sub-tasks call each other {depth} deep; gkdsl expands at most "
                    f"{MAX_CALL_DEPTH} levels", span)
    if size > MAX_EXPANDED_STEPS:
        raise error("GK007", f"the plan of {root} expands to more than "
                    f"{MAX_EXPANDED_STEPS:,} steps (sub-tasks called several times at "
                    "each level multiply); call shared tasks fewer times",
                    spec.task(root).span)


def _deepest_call(spec: ir.Spec, root: str, measures: dict[str, tuple[int, int]]
                  ) -> Span:
    """The `do` step at level MAX_CALL_DEPTH of the deepest chain from ``root``."""
    name = root
    step: ir.RunTask | None = None
    for _ in range(MAX_CALL_DEPTH):
        calls = _calls(spec.task(name))
        step = max(calls, key=lambda c: measures[c.task][0])
        name = step.task
    assert step is not None
    return step.span
