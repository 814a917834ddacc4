"""Pass 4: resolved spec -> one net per layer of the framework.

- environment: predicate place pairs and one exponential transition per event;
- action executor: ``action.A`` places and the exponential effect transitions
  of every action the plan runs;
- action coordinator: the plan of the root task, as immediate transitions that
  start and stop actions, with weights at choice points; sub-tasks are macro
  places expanded in place.

docs/semantics.md states each rule with a picture. The nets share predicate
and action places by label; :mod:`gkdsl.merge` fuses them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass

from gkdsl.compile.expansion import check_expansion
from gkdsl.language import ir
from gkdsl.language.resolve import called_actions
from gkdsl.language.team import local
from gkdsl.net.build import NetBuilder, predicate_id, predicate_label
from gkdsl.net.model import Kind, Layer, Net, Origin
from gkdsl.source.diagnostics import error


@dataclass(frozen=True)
class Layers:
    """The layer nets in merge order: the environment, then an executor and a
    coordinator per robot (one robot for a one-robot spec)."""

    root: str
    nets: tuple[Net, ...]

    def all(self) -> tuple[Net, ...]:
        return self.nets

    def map(self, f: Callable[[Net], Net]) -> Layers:
        return Layers(self.root, tuple(f(n) for n in self.nets))


# -- predicates and literals --------------------------------------------------
def _predicate_pair(b: NetBuilder, p: ir.Predicate) -> None:
    origin = Origin(f"predicate {p.name}", p.span)
    b.place(predicate_label(p.name, True), predicate_id(p.name, True), int(p.initial), origin)
    b.place(predicate_label(p.name, False), predicate_id(p.name, False), int(not p.initial),
            Origin(f"predicate not {p.name}", p.span))


def _lit_place(b: NetBuilder, lit: ir.Literal) -> str:
    label = predicate_label(lit.predicate, lit.positive)
    return b.place(label, predicate_id(lit.predicate, lit.positive),
                   b.initial_marking.get(label, 0),
                   Origin(f"predicate {lit}", lit.span))


@dataclass(frozen=True)
class _Variant:
    """One way a set of effects can fire: the tokens it moves, the places it tests."""

    suffix: str
    moves: tuple[tuple[ir.Literal, ir.Literal], ...]  # (from, to) literal places
    note: str


def effect_variants(spec: ir.Spec, condition: ir.Condition,
                    effects: ir.Condition) -> list[_Variant]:
    """Making a literal true moves the token from its opposite place.

    Making a member of an exclusive group true also makes the member that
    currently holds false. Which one that is comes from the effects (`not Y`
    for the members it may be), else from the condition; when neither says,
    the transition is split into one variant per possible member, so that
    "exactly one of" is a P-invariant of the net.
    """
    said_false: dict[str, list[str]] = {}  # group -> members the effects make false
    made_true: dict[str, ir.Literal] = {}
    for lit in effects:
        group = spec.group_of(lit.predicate)
        if group is not None:
            if lit.positive:
                made_true[group.name] = lit
            else:
                said_false.setdefault(group.name, []).append(lit.predicate)
    handled = {m for g, members in said_false.items() if g in made_true for m in members}
    base = tuple((lit.negated, lit) for lit in effects if lit.predicate not in handled)
    variants = [_Variant("", base, "")]
    for group_name, lit in made_true.items():
        candidates = _leaving_members(spec, condition, lit, said_false.get(group_name, []))
        variants = [
            _Variant(f"{v.suffix}.from_{m}" if len(candidates) > 1 else v.suffix,
                     (*v.moves, (ir.Literal(m, True, lit.span), ir.Literal(m, False, lit.span))),
                     f"{v.note} (from {m})" if len(candidates) > 1 else v.note)
            for v in variants for m in candidates
        ]
    return variants


def _leaving_members(spec: ir.Spec, condition: ir.Condition, made_true: ir.Literal,
                     said_false: list[str]) -> list[str]:
    """The members of made_true's group that may be the one holding before it."""
    group = spec.group_of(made_true.predicate)
    assert group is not None
    known = [c.predicate for c in condition
             if c.positive and c.predicate in group.members and c.predicate != made_true.predicate]
    excluded = {c.predicate for c in condition if not c.positive}
    possible = known or [m for m in group.members
                         if m != made_true.predicate and m not in excluded]
    # `not Y` in the effects narrows the candidates to Y; when Y cannot be the one
    # holding (the condition names another), `not Y` holds already and the
    # member that does hold is the one moved
    return [m for m in said_false if m in possible] or possible


def _can_fire(b: NetBuilder, takes: list[str]) -> bool:
    """False when the places a transition needs can never be marked together:
    X and NOT_X, or two members of one exclusive group (their sum is 1)."""
    needed = {b.label_of[t] for t in takes if t in b.label_of}
    for label in needed:
        positive = label.replace("predicate.NOT_", "predicate.", 1)
        if label.startswith("predicate.NOT_") and positive in needed:
            return False
    groups = [b.group_of_label[label] for label in needed if label in b.group_of_label]
    return len(groups) == len(set(groups))  # at most one needed member per group


def _arcs_for(b: NetBuilder, condition: ir.Condition, variant: _Variant,
              extra_tests: Iterable[str] = ()) -> tuple[list[str], list[str]]:
    """Places taken and given for testing a condition and moving tokens.

    A literal both tested and moved is only moved: its token is consumed once.
    """
    sources = [_lit_place(b, src) for src, _ in variant.moves]
    targets = [_lit_place(b, dst) for _, dst in variant.moves]
    tests = [p for p in [*extra_tests, *(_lit_place(b, c) for c in condition)]
             if p not in sources]
    return [*tests, *sources], [*tests, *targets]


def _fire(b: NetBuilder, label: str, rate: float, origin: Origin, condition: ir.Condition,
          variant: _Variant, extra_tests: Iterable[str] = ()) -> None:
    """An exponential transition for one variant, unless it could never fire.

    A variant that needs X and NOT_X (an effect its condition already requires,
    GK903) is left out: it is dead, and its arcs would break the pair's
    P-invariant for nothing.
    """
    takes, gives = _arcs_for(b, condition, variant, extra_tests)
    if not _can_fire(b, takes):
        return
    tid = b.transition(label, Kind.EXPONENTIAL, rate, origin)
    b.connect(tid, takes, gives)


# -- environment layer --------------------------------------------------------
def environment_layer(spec: ir.Spec) -> Net:
    b = _builder(spec, "environment", Layer.ENVIRONMENT)
    for p in spec.predicates:
        _predicate_pair(b, p)
    for event in spec.events:
        for v in effect_variants(spec, event.condition, event.effects):
            origin = Origin(f"environment event {event.name}{v.note}", event.span)
            _fire(b, f"{event.name}{v.suffix}", event.rate.value, origin, event.condition, v)
    return b.build()


# -- action executor layer ----------------------------------------------------
def action_label(name: str) -> str:
    return f"action.{name}"


def executor_layer(spec: ir.Spec, actions: Iterable[str], robot: str | None = None) -> Net:
    b = _builder(spec, _layer_name("executor", robot), Layer.EXECUTOR)
    for name in actions:
        action = spec.action(name)
        running = b.place(action_label(name), action_label(name), 0,
                          Origin(f"action {name} running", action.span))
        for unit in effect_units(spec, action):
            lead = next((e for e in unit if e.literal.positive), unit[0])
            literals = tuple(e.literal for e in unit)
            what = ", ".join(str(lit) for lit in literals)
            for v in effect_variants(spec, action.running, literals):
                label = f"{name}.{local(robot, _literal_id(lead.literal) + v.suffix)}"
                origin = Origin(f"action {name} achieves {what}{v.note}", lead.rate.span)
                _fire(b, label, lead.rate.value, origin, action.running, v,
                      extra_tests=[running])
    return b.build()


def _literal_id(lit: ir.Literal) -> str:
    return predicate_id(lit.predicate, lit.positive)


def effect_units(spec: ir.Spec, action: ir.Action) -> list[tuple[ir.Effect, ...]]:
    """Effects that must happen in one firing: those within one exclusive group.

    Each other desired effect is a transition of its own. Within a group,
    making one member false and another true is one move of the group's token,
    at the rate of the member made true.
    """
    units: dict[str, list[ir.Effect]] = {}
    for effect in action.effects:
        group = spec.group_of(effect.literal.predicate)
        key = f"group {group.name}" if group is not None else f"literal {effect.literal}"
        units.setdefault(key, []).append(effect)
    return [tuple(u) for u in units.values()]


# -- action coordinator layer -------------------------------------------------
class _Coordinator:
    """Compiles a task tree into immediate transitions between control places."""

    def __init__(self, spec: ir.Spec, b: NetBuilder, robot: str | None = None) -> None:
        self.spec = spec
        self.b = b
        self.instances: dict[str, int] = {}
        self.robot = robot  # a team's robot: its names lose their prefix inside labels

    def _n(self, text: str) -> str:
        return local(self.robot, text)

    def _prefix(self, task: str) -> str:
        n = self.instances.get(task, 0) + 1
        self.instances[task] = n
        # '#' cannot occur in a spec name, so an expansion's labels never meet a
        # declared name's (an action Run_2 beside the second expansion of Run).
        return task if n == 1 else f"{task}#{n}"

    def _control(self, label: str, origin: Origin, initial: int = 0) -> str:
        return self.b.place(self.b.fresh_label(label), None, initial, origin)

    def _immediate(self, label: str, weight: float, origin: Origin, takes: list[str],
                   gives: list[str], tests: ir.Condition = (),
                   decision: tuple[str, str] | None = None) -> str:
        tid = self.b.transition(label, Kind.IMMEDIATE, weight, origin, decision=decision)
        tested = [_lit_place(self.b, lit) for lit in tests]
        self.b.connect(tid, [*takes, *tested], [*gives, *tested])
        return tid

    def root(self, name: str) -> None:
        task = self.spec.task(name)
        prefix = self._prefix(name)
        status = self._status(task, initial=1)
        begin = self._control(f"{prefix}.begin", Origin(f"task {name} begins", task.span), 1)
        done_label = "plan.done" if self.robot is None else f"{self.robot}.plan.done"
        done = self.b.place(done_label, done_label, 0,
                            Origin(f"the plan {name} has finished", task.span))
        self._body(task, prefix, begin, done, status)

    def _status(self, task: ir.Task, initial: int = 0) -> str:
        label = f"task.{task.name}"
        return self.b.place(label, label, initial, Origin(f"task {task.name} active", task.span))

    def _body(self, task: ir.Task, prefix: str, begin: str, exit_: str, status: str) -> None:
        end = self._control(f"{prefix}.end", Origin(f"task {task.name} ends", task.span))
        self._block(task.body, prefix, begin, end)
        self._immediate(f"{prefix}.finish", 1.0, Origin(f"task {task.name} finishes", task.span),
                        [end, status], [exit_])

    def _block(self, steps: tuple[ir.Step, ...], prefix: str, entry: str, exit_: str) -> None:
        here = entry
        for i, step in enumerate(steps):
            last = i == len(steps) - 1
            after = exit_ if last else self._control(
                f"{prefix}.after.{self._n(_step_name(step))}",
                Origin(f"{prefix}: after {_describe_step(step)}", step.span))
            self._step(step, prefix, here, after)
            here = after

    def _step(self, step: ir.Step, prefix: str, entry: str, exit_: str) -> None:
        if isinstance(step, ir.RunAction):
            self._run_action(step, prefix, entry, exit_)
        elif isinstance(step, ir.RunTask):
            self._run_task(step, prefix, entry, exit_)
        elif isinstance(step, ir.Choice):
            self._choice(step, prefix, entry, exit_)
        elif isinstance(step, ir.Branch):
            self._branch(step, prefix, entry, exit_)
        else:
            self._loop(step, prefix, entry, exit_)

    def _run_action(self, step: ir.RunAction, prefix: str, entry: str, exit_: str) -> None:
        action = self.b.place(action_label(step.action), action_label(step.action), 0,
                              Origin(f"action {step.action} running", step.span))
        act = self._n(step.action)
        running = self._control(f"{prefix}.{act}.running",
                                Origin(f"{prefix} runs {step.action}", step.span))
        self._immediate(f"{prefix}.start.{act}", 1.0,
                        Origin(f"{prefix} starts {step.action}", step.span),
                        [entry], [action, running])
        for conj in step.until:  # `until C or D`: one way to stop for each
            self._immediate(f"{prefix}.stop.{act}", 1.0,
                            Origin(f"{prefix} stops {step.action} ({ir.describe(conj)} holds)",
                                   step.span),
                            [action, running], [exit_], tests=conj)

    def _run_task(self, step: ir.RunTask, prefix: str, entry: str, exit_: str) -> None:
        task = self.spec.task(step.task)
        child = self._prefix(step.task)
        status = self._status(task)
        begin = self._control(f"{child}.begin", Origin(f"task {task.name} begins", step.span))
        self._immediate(f"{prefix}.call.{self._n(child)}", 1.0,
                        Origin(f"{prefix} calls task {step.task}", step.span),
                        [entry], [status, begin])
        self._body(task, child, begin, exit_, status)

    def _choice(self, step: ir.Choice, prefix: str, entry: str, exit_: str) -> None:
        for opt in step.options:
            start = self._control(f"{prefix}.{step.name}.{opt.name}.taken",
                                  Origin(f"{prefix} took {opt.name} at {step.name}", opt.span))
            origin = Origin(f"{prefix} chooses {opt.name} at choice point {step.name} "
                            f"(weight {opt.weight.value:g})", opt.weight.span)
            self._immediate(f"{prefix}.{step.name}.{opt.name}", opt.weight.value, origin,
                            [entry], [start], decision=(self._choice_name(step), opt.name))
            self._block(opt.body, prefix, start, exit_)

    def _choice_name(self, step: ir.Choice) -> str:
        """A team's robots may play one role: each one's choice point is its own."""
        return step.name if self.robot is None else f"{self.robot}.{step.name}"

    def _branch(self, step: ir.Branch, prefix: str, entry: str, exit_: str) -> None:
        for arm in step.arms:
            guard = ir.describe(arm.guard)
            name = self._n("_".join(str(lit).replace("not ", "NOT_") for lit in arm.guard))
            start = self._control(f"{prefix}.when.{name}.held",
                                  Origin(f"{prefix}: {guard} held", arm.span))
            self._immediate(f"{prefix}.when.{name}", 1.0,
                            Origin(f"{prefix} branches on {guard}", arm.span),
                            [entry], [start], tests=arm.guard)
            self._block(arm.body, prefix, start, exit_)

    def _loop(self, step: ir.Loop, prefix: str, entry: str, exit_: str) -> None:
        if step.until is None:
            self._block(step.body, prefix, entry, entry)  # forever: the body ends where it began
            return
        check = self._control(f"{prefix}.loop", Origin(f"{prefix}: loop body done", step.span))
        self._block(step.body, prefix, entry, check)
        for conj in step.until:
            self._immediate(f"{prefix}.loop.exit", 1.0,
                            Origin(f"{prefix} leaves the loop ({ir.describe(conj)} holds)",
                                   step.span),
                            [check], [exit_], tests=conj)
        # not (C1 or C2): one transition per way of breaking every Ci, so that exactly
        # the markings where no exit holds go round again
        for conj in ir.negate(step.until):
            self._immediate(f"{prefix}.loop.again", 1.0,
                            Origin(f"{prefix} repeats the loop ({ir.describe(conj)} holds)",
                                   step.span),
                            [check], [entry], tests=conj)


def _step_name(step: ir.Step) -> str:
    if isinstance(step, ir.RunAction):
        return step.action
    if isinstance(step, ir.RunTask):
        return step.task
    if isinstance(step, ir.Choice):
        return step.name
    return "branch" if isinstance(step, ir.Branch) else "loop"


def _describe_step(step: ir.Step) -> str:
    kinds = {ir.RunAction: "action", ir.RunTask: "task", ir.Choice: "choice point"}
    return f"{kinds.get(type(step), '')} {_step_name(step)}".strip()


def _prune_unreachable(net: Net) -> Net:
    """Drop control places that can never be marked, and what needs them.

    The steps after a `repeat` without `until` are never reached; leaving their
    transitions in would only add dead transitions that no spec text could fix.
    """
    places, transitions, arcs = net.places, net.transitions, net.arcs
    while True:
        fed = {a.target for a in arcs} | {p.id for p in places if p.initial}
        starved = {p.id for p in places
                   if p.id not in fed and not p.label.startswith(("predicate.", "action."))}
        dead = {a.target for a in arcs if a.source in starved}
        if not starved and not dead:
            return net.with_nodes(places, transitions, arcs)
        transitions = tuple(t for t in transitions if t.id not in dead)
        arcs = tuple(a for a in arcs if a.source not in dead | starved
                     and a.target not in dead | starved)
        places = tuple(p for p in places if p.id not in starved)


def coordinator_layer(spec: ir.Spec, root: str, robot: str | None = None,
                      priority: int = 1) -> Net:
    b = _builder(spec, _layer_name("coordinator", robot), Layer.COORDINATOR)
    b.priority = priority
    _Coordinator(spec, b, robot).root(root)
    return _prune_unreachable(b.build())


def _layer_name(layer: str, robot: str | None) -> str:
    return layer if robot is None else f"{robot}.{layer}"


def _builder(spec: ir.Spec, layer_name: str, layer: Layer) -> NetBuilder:
    """A builder that knows every predicate place's initial marking.

    Each layer marks the predicate places it uses exactly as the environment
    does, so that the merge fuses them without a clash.
    """
    initial = {predicate_label(p.name, pos): int(p.initial == pos)
               for p in spec.predicates for pos in (True, False)}
    groups = {predicate_label(m, True): g.name for g in spec.groups for m in g.members}
    return NetBuilder(f"{spec.name}.{layer_name}", layer, initial_marking=initial,
                      group_of_label=groups)


def _actions_of(spec: ir.Spec, root: str) -> list[str]:
    """Actions the root's plan runs, in first-use order, sub-tasks expanded."""
    seen: dict[str, None] = {}
    visited: set[str] = set()  # a task called twice adds no new action the second time

    def visit(task: str) -> None:
        visited.add(task)
        body = spec.task(task).body
        for step in ir.walk(body):
            if isinstance(step, ir.RunAction):
                seen.setdefault(step.action, None)
            elif isinstance(step, ir.RunTask) and step.task not in visited:
                visit(step.task)

    visit(root)
    return list(seen)


def build_layers(spec: ir.Spec, root: str | None = None) -> Layers:
    """The three layer nets of the plan rooted at ``root`` (default: the spec's)."""
    chosen = root or spec.root
    if chosen is None:
        raise error("GK105", f"{spec.file} declares no root task; add `root TaskName` "
                    "or pass --root")
    if chosen not in {t.name for t in spec.tasks}:
        known = ", ".join(t.name for t in spec.tasks) or "none"
        raise error("GK104", f"unknown root task '{chosen}'",
                    spec.root_span if root is None else None, f"tasks in the spec: {known}")
    check_expansion(spec, chosen)
    return Layers(chosen, (environment_layer(spec),
                           executor_layer(spec, _actions_of(spec, chosen)),
                           coordinator_layer(spec, chosen)))


def build_team_layers(spec: ir.Spec, team: ir.Team) -> Layers:
    """One environment layer for the world and every event; an executor and a
    coordinator layer per robot, each robot's plan rooted at its role's root.

    Plan steps take no time and two robots' steps never compete for a token (each
    moves its own control tokens and only tests predicates, which only timed
    transitions change), so the order in which the robots take them changes no
    probability. The team fixes one, the robot declared first moving first (a
    higher priority): the vanishing markings are then a sum over the robots
    instead of a product of every interleaving.
    """
    for robot in team.robots:  # each robot's plan is measured before any is expanded
        check_expansion(spec, robot.root)
    nets = [environment_layer(spec)]
    for i, robot in enumerate(team.robots):
        nets.append(executor_layer(spec, _actions_of(spec, robot.root), robot.name))
        nets.append(coordinator_layer(spec, robot.root, robot.name,
                                      priority=len(team.robots) - i))
    return Layers(team.name, tuple(nets))


__all__ = ["Layers", "build_layers", "build_team_layers", "called_actions", "effect_variants"]
