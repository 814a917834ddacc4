"""Property tests of the compiler on generated and on mutated spec text.

(a) Specs drawn from a strategy that only writes valid specs (predicates,
    exclusive groups with one initial member, constants, events, actions, tasks
    with do/choose/branch/repeat, a root) compile, and in the net every predicate's
    pair of places and every exclusive group's positive places are P-invariants
    holding exactly one token: y^T C = 0 for the incidence matrix C, y . M0 = 1.
(a') Team specs: a generated role that reads a world file, played by one to three
    robots, with team lines (restrict, a team event, a check, a terminal) naming
    the robots' predicates, compile, and every robot's copy of every pair and
    group, the world's pairs and each robot's plan tokens are such invariants.
(b) Mutated text (the goalkeeper, field, defender and team specs, generated specs, with
    characters, tokens or lines deleted, duplicated or swapped and keywords,
    numbers and braces inserted) either compiles or raises GkError whose
    diagnostics all point inside the file they name -- never another exception.

Example counts are modest (150 valid specs, 450 mutants) so that the file
runs in well under a minute on two cores; GKDSL_FUZZ_EXAMPLES raises them for a
long run by hand. With CI set in the environment the examples are derandomized,
so a CI run is reproducible.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from util import ROOT

from gkdsl.compile.emit import Format, render
from gkdsl.compile.pipeline import compile_spec
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import Diagnostic, GkError

CI = bool(os.environ.get("CI"))
# GKDSL_FUZZ_EXAMPLES=5000 for a long hunt by hand; the default keeps the file fast
EXAMPLES = int(os.environ.get("GKDSL_FUZZ_EXAMPLES", "150"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize=CI,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
MUTATED = settings(FUZZ, max_examples=3 * EXAMPLES)  # most mutants stop in the parser: cheap

# Three constructs the compiler once got wrong (each pinned by a test below); the
# generator includes them now. Set one to True to leave it out while hunting.
AVOID_NEGATIVE_MEMBER_EFFECT_IN_ACTIONS = False  # layers.executor_layer, see below
AVOID_EFFECT_ALREADY_REQUIRED = False  # GK903 effects, see below
AVOID_TWO_MEMBERS_MADE_FALSE = False  # `then not A, not B, C` in one group, see below

Draw = Callable[[st.SearchStrategy[Any]], Any]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("fuzz")


# -- (a) valid specs -------------------------------------------------------------


@dataclass(frozen=True)
class Generated:
    text: str
    predicates: tuple[str, ...]
    groups: tuple[tuple[str, ...], ...]


Lit = tuple[str, bool]  # (predicate, positive)


def _show(lit: Lit) -> str:
    return lit[0] if lit[1] else f"not {lit[0]}"


def _cond(lits: list[Lit]) -> str:
    return ", ".join(_show(x) for x in lits)


class _Writer:
    """Draws the parts of one spec, keeping every name it has declared."""

    def __init__(self, draw: Draw) -> None:
        self.draw = draw
        self.plain: list[str] = []
        self.groups: list[list[str]] = []
        self.group_of: dict[str, int] = {}
        self.consts: list[str] = []
        self.actions: list[str] = []
        self.tasks: list[str] = []
        self.choices = 0

    @property
    def predicates(self) -> list[str]:
        return self.plain + [m for g in self.groups for m in g]

    def number(self) -> str:
        return str(self.draw(st.sampled_from(
            ["1", "2", "0.5", "2.0", ".25", "+1.5", "1e-1", "3E2", "0.000833", "10"])))

    def value(self) -> str:
        if self.consts and self.draw(st.booleans()):
            return str(self.draw(st.sampled_from(self.consts)))
        return self.number()

    def condition(self, max_size: int = 3) -> list[Lit]:
        """Distinct predicates; at most one positive member per group."""
        names = self.draw(st.lists(st.sampled_from(self.predicates), unique=True,
                                   max_size=max_size))
        lits: list[Lit] = []
        positive_group: set[int] = set()
        for name in names:
            positive = bool(self.draw(st.booleans()))
            group = self.group_of.get(name)
            if group is not None and positive:
                if group in positive_group:
                    positive = False
                positive_group.add(group)
            lits.append((name, positive))
        return lits

    def effects(self, condition: list[Lit], in_action: bool) -> list[Lit]:
        """1-3 effects: consistent, never emptying a group, maybe avoiding the known bugs."""
        required = set(condition)
        for _ in range(20):
            lits = self.condition(max_size=3)
            if AVOID_EFFECT_ALREADY_REQUIRED:
                lits = [x for x in lits if x not in required]
            if in_action and AVOID_NEGATIVE_MEMBER_EFFECT_IN_ACTIONS:
                lits = [(n, pos) for n, pos in lits if pos or n not in self.group_of]
            # a member made false needs another member of its group made true (GK203)
            true_groups = {self.group_of[n] for n, pos in lits if pos and n in self.group_of}
            lits = [(n, pos) for n, pos in lits
                    if pos or n not in self.group_of or self.group_of[n] in true_groups]
            if AVOID_TWO_MEMBERS_MADE_FALSE:
                false_groups: set[int] = set()
                kept = []
                for n, pos in lits:
                    if not pos and n in self.group_of:
                        if self.group_of[n] in false_groups:
                            continue
                        false_groups.add(self.group_of[n])
                    kept.append((n, pos))
                lits = kept
            if lits:
                return lits
        # a plain predicate's opposite of what the condition requires is always fine
        name = self.plain[0]
        return [(name, (name, True) not in required)]

    def declarations(self) -> list[str]:
        draw = self.draw
        out: list[str] = []
        if draw(st.booleans()):
            out.append("model Fuzz  # a name for the net")
        self.plain = [f"P{i}" for i in range(draw(st.integers(1, 5)))]
        flags = [draw(st.booleans()) for _ in self.plain]
        items = [p + (" = true" if f else (" = false" if draw(st.booleans()) else ""))
                 for p, f in zip(self.plain, flags, strict=True)]
        out.append("predicate " + ", ".join(items))
        for g in range(draw(st.integers(0, 2))):
            members = [f"Z{g}_{j}" for j in range(draw(st.integers(2, 4)))]
            self.groups.append(members)
            self.group_of.update((m, g) for m in members)
            holds = draw(st.sampled_from(members))
            if draw(st.booleans()):  # by `= true` on the member ...
                out.append("predicate " + ", ".join(
                    m + (" = true" if m == holds else "") for m in members))
            else:  # ... or by an `initial` declaration
                out.append("predicate " + ", ".join(members))
                out.append(f"initial {holds}")
            comma = "," if len(members) > 2 else ""  # a trailing comma is allowed
            out.append(f"exclusive Zone{g} {{ {', '.join(members)}{comma} }}")
        for c in range(draw(st.integers(0, 2))):
            value = self.value() if c else self.number()
            self.consts.append(f"K{c}")
            out.append(f"const K{c} = {value}")
        return out

    def events(self) -> list[str]:
        out = []
        for e in range(self.draw(st.integers(0, 3))):
            when = self.condition()
            then = self.effects(when, in_action=False)
            head = f"event E{e} {{ " + (f"when {_cond(when)} " if when else "")
            out.append(head + f"then {_cond(then)} rate {self.value()} }}")
        return out

    def action_decls(self) -> list[str]:
        out = []
        self.actions = [f"A{i}" for i in range(self.draw(st.integers(1, 4)))]
        for a in self.actions:
            running = self.condition()
            effects = self.effects(running, in_action=True)
            text = f"action {a} {{\n"
            if running:
                text += f"    running {_cond(running)}\n"
            text += f"    effects {_cond(effects)}\n"
            if len(effects) > 1 and self.draw(st.booleans()):
                rates = [f"{_show(x)}: {self.value()}"
                         for x in self.draw(st.permutations(effects))]
                text += f"    rate {{ {', '.join(rates)} }}\n}}"
            else:
                text += f"    rate {self.value()}\n}}"
            out.append(text)
        return out

    def steps(self, task: int, depth: int, min_size: int = 1) -> list[str]:
        return [self.step(task, depth)
                for _ in range(self.draw(st.integers(min_size, 3 if depth < 2 else 1)))]

    def block(self, task: int, depth: int) -> str:
        body = self.steps(task, depth + 1)
        if len(body) == 1 and self.draw(st.booleans()):
            return body[0]
        return "{ " + " ".join(body) + " }"

    def step(self, task: int, depth: int) -> str:
        callable_tasks = self.tasks[task + 1:]
        kinds = ["action", "action"]
        if callable_tasks:
            kinds.append("task")
        if depth < 3:
            kinds += ["choose", "branch", "repeat"]
        kind = self.draw(st.sampled_from(kinds))
        if kind == "action":
            until = self.condition(max_size=2) if self.draw(st.booleans()) else []
            name = self.draw(st.sampled_from(self.actions))
            return f"do {name}" + (f" until {_cond(until)}" if until else "")
        if kind == "task":
            return f"do {self.draw(st.sampled_from(callable_tasks))}"
        if kind == "choose":
            self.choices += 1
            options = [f"O{j} weight {self.value()}: {self.block(task, depth)}"
                       for j in range(self.draw(st.integers(2, 3)))]
            return f"choose C{self.choices} {{ " + " ".join(options) + " }"
        if kind == "branch":
            arms = []
            for _ in range(self.draw(st.integers(1, 3))):
                guard = self.condition(max_size=2) or [(self.plain[0], True)]
                arms.append(f"when {_cond(guard)}: {self.block(task, depth)}")
            return "branch {\n    " + "\n    ".join(arms) + "\n}"
        until = self.condition(max_size=2) if self.draw(st.booleans()) else []
        body = " ".join(self.steps(task, depth + 1))
        return f"repeat {{ {body} }}" + (f" until {_cond(until)}" if until else "")

    def task_decls(self) -> list[str]:
        self.tasks = [f"T{i}" for i in range(self.draw(st.integers(1, 3)))]
        return [f"task {t} {{\n    " + "\n    ".join(self.steps(i, 0)) + "\n}"
                for i, t in enumerate(self.tasks)]


@st.composite
def valid_specs(draw: Draw) -> Generated:
    w = _Writer(draw)
    parts = [*w.declarations(), *w.events(), *w.action_decls(), *w.task_decls(), "root T0"]
    if draw(st.booleans()):
        parts.append(f"terminal {_cond(w.condition(max_size=2)) or w.plain[0]}")
    if draw(st.booleans()):
        parts.append("check safe")
    if draw(st.booleans()):
        parts.append(f"reward {w.number()} when {w.plain[0]}")
    order = draw(st.permutations(parts)) if draw(st.booleans()) else parts  # any order is fine
    return Generated("\n".join(order) + "\n", tuple(w.predicates),
                     tuple(tuple(g) for g in w.groups))


def _indicator(net: Net, labels: list[str]) -> np.ndarray:
    y = np.zeros(len(net.places), dtype=np.int64)
    for label in labels:
        place = net.place_by_label(label)
        assert place is not None, f"no place {label}"
        y[net.place_index[place.id]] = 1
    return y


def assert_invariant(net: Net, labels: list[str]) -> None:
    y = _indicator(net, labels)
    moves = net.incidence @ y
    broken = [net.transitions[i].label for i in np.flatnonzero(moves)]
    assert not broken, f"{' + '.join(labels)} is changed by {broken}"
    tokens = int(y @ net.initial_marking)
    assert tokens == 1, f"{' + '.join(labels)} starts with {tokens} tokens"


def assert_predicate_invariants(net: Net, predicates: tuple[str, ...],
                                groups: tuple[tuple[str, ...], ...]) -> None:
    for p in predicates:
        assert_invariant(net, [f"predicate.{p}", f"predicate.NOT_{p}"])
    for members in groups:
        assert_invariant(net, [f"predicate.{m}" for m in members])


@FUZZ
@given(spec=valid_specs())
def test_valid_specs_compile_with_one_token_per_predicate_and_group(
        spec: Generated, workdir: Path) -> None:
    path = workdir / "valid.gk"
    path.write_text(spec.text, encoding="utf-8")
    try:
        unit = compile_spec(path)
    except GkError as exc:
        pytest.fail("a valid spec was refused:\n" + "\n".join(d.message for d in exc.diagnostics)
                    + "\n" + spec.text)
    assert isinstance(unit.net, Net)
    assert {w.code for w in unit.warnings} <= {"GK901", "GK902", "GK903", "GK904", "GK906"}, \
        unit.warnings
    assert_predicate_invariants(unit.net, spec.predicates, spec.groups)
    render(unit.net, Format.PNML)


def test_the_goalkeeper_keeps_the_invariants() -> None:
    unit = compile_spec(ROOT / "specs" / "goalkeeper.gk")
    assert unit.spec is not None and unit.net is not None
    groups = tuple(g.members for g in unit.spec.groups)
    assert len(groups) == 2
    assert_predicate_invariants(unit.net, tuple(p.name for p in unit.spec.predicates), groups)


def test_an_invariant_check_that_fails_when_an_effect_is_lost(workdir: Path) -> None:
    """The check itself can fail: drop one arc and the pair is no longer conserved."""
    path = workdir / "lost.gk"
    path.write_text("predicate A\naction Go { effects A rate 1 }\ntask T { do Go }\nroot T\n",
                    encoding="utf-8")
    net = compile_spec(path).net
    assert net is not None
    assert_invariant(net, ["predicate.A", "predicate.NOT_A"])
    lossy = net.with_nodes(arcs=tuple(a for a in net.arcs if a.target != "A"))
    with pytest.raises(AssertionError, match="is changed by"):
        assert_invariant(lossy, ["predicate.A", "predicate.NOT_A"])


def test_action_leaving_one_member_for_another_keeps_the_group(workdir: Path) -> None:
    path = workdir / "leave.gk"
    path.write_text("predicate A = true, B, C\nexclusive G { A, B, C }\n"
                    "action Go { effects not A, B rate 1 }\ntask T { do Go }\nroot T\n",
                    encoding="utf-8")
    net = compile_spec(path).net
    assert net is not None
    assert_invariant(net, ["predicate.A", "predicate.B", "predicate.C"])


def test_effect_already_required_keeps_the_pair(workdir: Path) -> None:
    path = workdir / "holds.gk"
    path.write_text("predicate A, B\naction Go { running B effects A, B rate 1 }\n"
                    "task T { do Go until A }\nroot T\n", encoding="utf-8")
    unit = compile_spec(path)
    assert [w.code for w in unit.warnings] == ["GK903"]
    assert unit.net is not None
    assert_invariant(unit.net, ["predicate.B", "predicate.NOT_B"])


def test_event_making_two_members_false_keeps_the_group(workdir: Path) -> None:
    path = workdir / "two.gk"
    path.write_text("predicate A = true, B, C\nexclusive G { A, B, C }\n"
                    "event E { then not A, not B, C rate 1 }\n"
                    "action Go { effects A rate 1 }\ntask T { do Go }\nroot T\n",
                    encoding="utf-8")
    net = compile_spec(path).net
    assert net is not None
    assert_invariant(net, ["predicate.A", "predicate.B", "predicate.C"])


# -- (a') valid team specs -------------------------------------------------------


@dataclass(frozen=True)
class GeneratedTeam:
    files: dict[str, str]  # name -> text: world.gk, role.gk, team.gk
    robots: tuple[str, ...]
    role: Generated


WORLD = ("model FuzzWorld\npredicate W0 = true, W1\n"
         "event WE { when W0, not W1 then W1 rate 1 }\n")


@st.composite
def valid_teams(draw: Draw) -> GeneratedTeam:
    """A generated role (as valid_specs writes it, reading the world too), played by
    one to three robots, with team lines naming the robots' predicates."""
    role = draw(valid_specs())
    role_text = 'import "world.gk"\naction AW { running W1 effects P0 rate 1 }\n' + role.text
    robots = tuple(f"R{i}" for i in range(draw(st.integers(1, 3))))
    lines = ["team FuzzTeam", 'role Role from "role.gk"', 'world "world.gk"']
    lines += [f"robot {r} plays Role" for r in robots]
    first, last = robots[0], robots[-1]
    if draw(st.booleans()):
        lines.append(f"restrict WE when not {first}.P0")
    if draw(st.booleans()):
        lines.append(f"event TE {{ when {first}.P0, not W0 then W0, not {last}.P0 rate 2 }}")
    if draw(st.booleans()):
        lines.append(f"check never {first}.P0, {last}.P0")
    if draw(st.booleans()):
        lines.append(f"terminal W1, {last}.P0")
    order = draw(st.permutations(lines[1:]))
    files = {"world.gk": WORLD, "role.gk": role_text,
             "team.gk": "\n".join([lines[0], *order]) + "\n"}
    return GeneratedTeam(files, robots, role)


@FUZZ
@given(team=valid_teams())
def test_valid_teams_compile_with_one_token_per_predicate_group_and_plan(
        team: GeneratedTeam, workdir: Path) -> None:
    for name, text in team.files.items():
        (workdir / name).write_text(text, encoding="utf-8")
    try:
        unit = compile_spec(workdir / "team.gk")
    except GkError as exc:
        pytest.fail("a valid team was refused:\n" + "\n".join(
            d.message for d in exc.diagnostics) + "\n" + "\n".join(team.files.values()))
    assert isinstance(unit.net, Net)
    assert_predicate_invariants(unit.net, ("W0", "W1"), ())
    for robot in team.robots:
        assert_predicate_invariants(
            unit.net, tuple(f"{robot}.{p}" for p in team.role.predicates),
            tuple(tuple(f"{robot}.{m}" for m in g) for g in team.role.groups))
        plan = [p.label for p in unit.net.places
                if p.layer.value == "coordinator" and p.label.startswith(f"{robot}.")]
        assert_invariant(unit.net, plan)  # one plan token per robot
    render(unit.net, Format.PIPE)


# -- (b) mutated text ------------------------------------------------------------

SEEDS = {name: (ROOT / "specs" / name).read_text(encoding="utf-8")
         for name in ("goalkeeper.gk", "field.gk", "field_world.gk", "defender.gk",
                      "team.gk")}
INSERTS = ("task", "do", "choose", "branch", "repeat", "until", "when", "weight", "rate",
           "effects", "running", "then", "not", "predicate", "exclusive", "event", "action",
           "root", "initial", "terminal", "check", "bounded", "reward", "const", "model",
           "import", 'import "field.gk"', 'import "m.gk"', 'import "nowhere.gk"', '""',
           "{", "}", "{ }", ":", ",", "=", "true", "false", "0", "-1", "1.2.3", "1e999",
           "nan", "0.5", "GKHasBall", "GKTask", "BallZone", "KickBall", "\n", "\t", "\f",
           "team", "role", "robot", "plays", "world", "restrict", "with", "from",
           "Keeper.GKHasBall", "Back.DefHasBall", "Nobody.X", "Keeper.", ".",
           'role Goalkeeper from "goalkeeper.gk"', "robot Extra plays Defender",
           "#", "//", '"', "@", "é", "\x00", "\ufeff")
_TOKEN = re.compile(r"\s+|[^\s]+")


@dataclass(frozen=True)
class Mutation:
    unit: str  # char, token, line, insert
    op: str  # delete, duplicate, swap (insert: the text)
    at: int
    other: int

    def apply(self, text: str) -> str:
        if self.unit == "insert":
            i = self.at % (len(text) + 1)
            return text[:i] + self.op + text[i:]
        parts: list[str] = (list(text) if self.unit == "char"
                            else _TOKEN.findall(text) if self.unit == "token"
                            else text.split("\n"))
        if not parts:
            return text
        i, j = self.at % len(parts), self.other % len(parts)
        if self.op == "delete":
            del parts[i]
        elif self.op == "duplicate":
            parts.insert(i, parts[i])
        else:
            parts[i], parts[j] = parts[j], parts[i]
        return ("\n" if self.unit == "line" else "").join(parts)


_SPOT = st.integers(0, 1 << 16)
mutations = st.one_of(
    st.builds(Mutation, st.sampled_from(["char", "token", "line"]),
              st.sampled_from(["delete", "duplicate", "swap"]), _SPOT, _SPOT),
    st.builds(Mutation, st.just("insert"), st.sampled_from(INSERTS).map(lambda s: f" {s} "),
              _SPOT, st.just(0)),
)

seeds = st.one_of(st.sampled_from(sorted(SEEDS.values())), valid_specs().map(lambda g: g.text))


def _inside(d: Diagnostic, texts: dict[str, str]) -> bool:
    s = d.span
    if s is None:
        # nothing in any file to point at: no root at all, or a file that cannot be read
        return d.code in {"GK105", "GK001", "GK003"}
    text = texts.get(s.file)
    if text is None:
        text = Path(s.file).read_text(encoding="utf-8-sig")
    lines = text.split("\n")
    if not (1 <= s.line <= len(lines) and 1 <= s.column <= len(lines[s.line - 1]) + 1):
        return False
    return (s.end_line, s.end_column) >= (s.line, s.column) and s.end_line <= len(lines)


@MUTATED
@given(seed=seeds, changes=st.lists(mutations, min_size=1, max_size=4))
def test_mutated_specs_fail_only_with_positioned_diagnostics(
        seed: str, changes: list[Mutation], workdir: Path) -> None:
    for name, seed_text in SEEDS.items():  # the files the seeds import
        if name != "team.gk":
            (workdir / name).write_text(seed_text, encoding="utf-8")
    text = seed
    for change in changes:
        text = change.apply(text)
    path = workdir / "m.gk"
    path.write_text(text, encoding="utf-8")
    try:
        unit = compile_spec(path)
        assert unit.net is not None
        render(unit.net, Format.PNML)
        found = unit.warnings
    except GkError as exc:
        found = exc.diagnostics
        assert found, "GkError without a diagnostic"
    texts = {str(path): path.read_text(encoding="utf-8-sig"),
             **{str(workdir / n): t for n, t in SEEDS.items() if n != "team.gk"}}
    outside = [d for d in found if not _inside(d, texts)]
    assert not outside, outside


def test_mutation_operators_do_what_they_say() -> None:
    assert Mutation("char", "delete", 1, 0).apply("abc") == "ac"
    assert Mutation("char", "duplicate", 2, 0).apply("abc") == "abcc"
    assert Mutation("token", "swap", 0, 2).apply("do Go") == "Go do"
    assert Mutation("line", "delete", 1, 0).apply("a\nb\nc") == "a\nc"
    assert Mutation("line", "swap", 0, 5).apply("a\nb\nc") == "c\nb\na"
    assert Mutation("insert", " { ", 1, 0).apply("ab") == "a { b"
