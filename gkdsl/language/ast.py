"""The syntax tree of one .gk file, as written, every node with its span.

Values stay text here (``Value.text``); the resolve pass turns them into
numbers and reports the ones that are not.
"""

from __future__ import annotations

from dataclasses import dataclass

from gkdsl.source.span import Span


@dataclass(frozen=True, slots=True)
class Name:
    text: str
    span: Span


@dataclass(frozen=True, slots=True)
class Value:
    text: str
    span: Span
    is_name: bool  # a constant's name rather than a number literal


@dataclass(frozen=True, slots=True)
class Literal:
    name: Name
    positive: bool
    span: Span


Condition = tuple[Literal, ...]
Until = tuple[Condition, ...]  # a disjunction of conjunctions: `until A, B or C`


@dataclass(frozen=True, slots=True)
class Import:
    path: str
    span: Span


@dataclass(frozen=True, slots=True)
class ModelName:
    name: Name


@dataclass(frozen=True, slots=True)
class Const:
    name: Name
    value: Value


@dataclass(frozen=True, slots=True)
class PredicateDecl:
    name: Name
    initial: bool | None  # None: not given, false by default


@dataclass(frozen=True, slots=True)
class Exclusive:
    name: Name
    members: tuple[Name, ...]


@dataclass(frozen=True, slots=True)
class Event:
    name: Name
    when: Condition
    then: Condition
    rate: Value


@dataclass(frozen=True, slots=True)
class EffectRate:
    literal: Literal
    rate: Value


@dataclass(frozen=True, slots=True)
class Action:
    name: Name
    running: Condition
    effects: Condition
    rate: Value | None  # one rate for every effect, or ...
    effect_rates: tuple[EffectRate, ...]  # ... one per effect


@dataclass(frozen=True, slots=True)
class Do:
    target: Name
    until: Until | None
    span: Span


@dataclass(frozen=True, slots=True)
class Option:
    name: Name
    weight: Value
    body: tuple[Step, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class Choose:
    name: Name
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
class Repeat:
    body: tuple[Step, ...]
    until: Until | None
    span: Span


Step = Do | Choose | Branch | Repeat


@dataclass(frozen=True, slots=True)
class Task:
    name: Name
    body: tuple[Step, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class Initial:
    literals: Condition
    span: Span


@dataclass(frozen=True, slots=True)
class Root:
    name: Name


@dataclass(frozen=True, slots=True)
class Terminal:
    condition: Condition
    span: Span


@dataclass(frozen=True, slots=True)
class Reward:
    value: Value
    condition: Condition
    span: Span


@dataclass(frozen=True, slots=True)
class Check:
    kind: str  # safe, live, quasi_live, deadlock_free, reversible, bounded, always, ...
    bound: Value | None
    condition: Condition | None
    text: str  # as written, for reports
    span: Span


# -- teams (docs/language.md, "Teams") -----------------------------------------
@dataclass(frozen=True, slots=True)
class TeamName:
    name: Name


@dataclass(frozen=True, slots=True)
class Role:
    name: Name
    path: str  # the role's one-robot spec, relative to the team file
    span: Span


@dataclass(frozen=True, slots=True)
class World:
    path: str | None  # `world "field_world.gk"`: every declaration of that file ...
    names: tuple[Name, ...]  # ... or `world BallZone, BallStopped`: these of the roles
    span: Span


@dataclass(frozen=True, slots=True)
class Binding:
    """`with KeeperHasBall = Keeper.GKHasBall`: the role's predicate is that robot's."""

    name: Name
    target: Name


@dataclass(frozen=True, slots=True)
class Robot:
    name: Name
    role: Name
    bindings: tuple[Binding, ...]
    span: Span


@dataclass(frozen=True, slots=True)
class Restrict:
    """`restrict E, F when C`: the events fire only while C also holds."""

    events: tuple[Name, ...]
    condition: Condition
    span: Span


TEAM_ONLY = (TeamName, Role, World, Robot, Restrict)

Item = (
    Import | ModelName | Const | PredicateDecl | Exclusive | Event | Action | Task | Initial
    | Root | Terminal | Reward | Check | TeamName | Role | World | Robot | Restrict
)


@dataclass(frozen=True, slots=True)
class Module:
    """One parsed file."""

    file: str
    items: tuple[Item, ...]
