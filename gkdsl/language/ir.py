"""The resolved model: what a spec means, independent of how it was written.

Produced by the resolve pass; every name is known to exist, every number is a
positive float, literals point at declared predicates. Spans are kept so that
the net's nodes can say where they came from.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from functools import cached_property

from gkdsl.source.span import Span


@dataclass(frozen=True, slots=True)
class Number:
    value: float
    span: Span


@dataclass(frozen=True, slots=True)
class Literal:
    predicate: str
    positive: bool
    span: Span

    def __str__(self) -> str:
        return self.predicate if self.positive else f"not {self.predicate}"

    @property
    def negated(self) -> Literal:
        return Literal(self.predicate, not self.positive, self.span)


Condition = tuple[Literal, ...]


Until = tuple[Condition, ...]  # holds when any of its conjunctions holds


def describe(condition: Condition) -> str:
    return ", ".join(str(lit) for lit in condition) if condition else "always"


def negate(until: Until) -> list[Condition]:
    """not (C1 or C2 or ...) as conjunctions: one literal of each Ci negated, every
    combination, leaving out those that need X and not X (they never hold)."""
    out: list[Condition] = []
    for pick in itertools.product(*until):
        lits = tuple(dict.fromkeys((lit.predicate, not lit.positive) for lit in pick))
        names = [name for name, _ in lits]
        if len(names) != len(set(names)):
            continue
        conj = tuple(Literal(name, pos, pick[0].span) for name, pos in lits)
        if conj not in out:
            out.append(conj)
    return out


@dataclass(frozen=True, slots=True)
class Predicate:
    name: str
    initial: bool
    span: Span


@dataclass(frozen=True, slots=True)
class Group:
    """An exclusive group: exactly one member holds in every marking."""

    name: str
    members: tuple[str, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class Event:
    name: str
    condition: Condition
    effects: Condition
    rate: Number
    span: Span


@dataclass(frozen=True, slots=True)
class Effect:
    literal: Literal
    rate: Number


@dataclass(frozen=True, slots=True)
class Action:
    name: str
    running: Condition
    effects: tuple[Effect, ...]
    span: Span

    @property
    def desired(self) -> Condition:
        return tuple(e.literal for e in self.effects)


@dataclass(frozen=True, slots=True)
class RunAction:
    action: str
    until: Until  # by default the action's desired effects (one conjunction)
    span: Span


@dataclass(frozen=True, slots=True)
class RunTask:
    task: str
    span: Span


@dataclass(frozen=True, slots=True)
class Option:
    name: str
    weight: Number
    body: tuple[Step, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class Choice:
    name: str
    options: tuple[Option, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class Arm:
    guard: Condition
    body: tuple[Step, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class Branch:
    arms: tuple[Arm, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class Loop:
    body: tuple[Step, ...]
    until: Until | None  # None: repeat forever
    span: Span


Step = RunAction | RunTask | Choice | Branch | Loop


def walk(steps: Iterable[Step]) -> Iterator[Step]:
    """Every step, nested ones included, in the order written (depth first)."""
    for step in steps:
        yield step
        if isinstance(step, Choice):
            for opt in step.options:
                yield from walk(opt.body)
        elif isinstance(step, Branch):
            for arm in step.arms:
                yield from walk(arm.body)
        elif isinstance(step, Loop):
            yield from walk(step.body)


@dataclass(frozen=True, slots=True)
class Task:
    name: str
    body: tuple[Step, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class Check:
    kind: str
    bound: int | None
    condition: Condition | None
    text: str
    span: Span


@dataclass(frozen=True, slots=True)
class Reward:
    value: float
    condition: Condition
    span: Span


@dataclass(frozen=True, slots=True)
class Robot:
    """A robot of a team: its role's declarations, renamed `Robot.Name`, are its own."""

    name: str
    role: str
    root: str  # its plan: the role's root task, as `Robot.Task`
    span: Span


@dataclass(frozen=True, slots=True)
class Team:
    name: str
    robots: tuple[Robot, ...]

    def robot_of(self, name: str) -> str | None:
        """The robot owning a declared name (`Keeper.GKHasBall`), None for the world's."""
        head, dot, _ = name.partition(".")
        return head if dot and any(r.name == head for r in self.robots) else None


@dataclass(frozen=True)
class Spec:
    name: str
    file: str
    predicates: tuple[Predicate, ...]
    groups: tuple[Group, ...]
    events: tuple[Event, ...]
    actions: tuple[Action, ...]
    tasks: tuple[Task, ...]
    root: str | None
    root_span: Span | None
    terminals: tuple[Condition, ...]
    checks: tuple[Check, ...]
    rewards: tuple[Reward, ...]
    team: Team | None = None  # a team spec: every robot's declarations, renamed, and the world

    # Indexes, built once: the layer passes look names up per effect and step.
    @cached_property
    def _tasks(self) -> dict[str, Task]:
        return {t.name: t for t in self.tasks}

    @cached_property
    def _actions(self) -> dict[str, Action]:
        return {a.name: a for a in self.actions}

    @cached_property
    def _groups(self) -> dict[str, Group]:
        return {m: g for g in self.groups for m in g.members}

    def task(self, name: str) -> Task:
        return self._tasks[name]

    def action(self, name: str) -> Action:
        return self._actions[name]

    def group_of(self, predicate: str) -> Group | None:
        return self._groups.get(predicate)
