"""Pass 2: syntax trees -> resolved model (:mod:`gkdsl.ir`).

Checks everything that can be checked without building a net: names, kinds,
numbers, contradictions, exclusive groups, task recursion. All errors found
are reported together; warnings are returned beside the spec.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field

from gkdsl.language import ast, ir
from gkdsl.language.calls import components
from gkdsl.source.diagnostics import Diagnostic, GkError
from gkdsl.source.span import Span

_KIND_WORDS = {
    ast.PredicateDecl: "predicate", ast.Action: "action", ast.Task: "task",
    ast.Event: "event", ast.Const: "constant", ast.Exclusive: "exclusive group",
}


@dataclass
class _Scope:
    """Declarations by name, and the diagnostics found so far."""

    decls: dict[str, ast.Item] = field(default_factory=dict)
    overrides: dict[str, float] = field(default_factory=dict)  # --set NAME=VALUE
    errors: list[Diagnostic] = field(default_factory=list)
    warnings: list[Diagnostic] = field(default_factory=list)
    used: set[str] = field(default_factory=set)
    # Some text is resolved twice (a bad constant used twice, an action's effects
    # again as the default `until` of each `do`): each problem is reported once.
    reported: set[Diagnostic] = field(default_factory=set)

    def err(self, code: str, message: str, span: Span | None, *notes: str) -> None:
        self._add(self.errors, Diagnostic(code, message, span, notes))

    def warn(self, code: str, message: str, span: Span | None, *notes: str) -> None:
        self._add(self.warnings, Diagnostic(code, message, span, notes))

    def _add(self, found: list[Diagnostic], d: Diagnostic) -> None:
        if d not in self.reported:
            self.reported.add(d)
            found.append(d)

    def kind_of(self, name: str) -> str | None:
        decl = self.decls.get(name)
        return None if decl is None else _KIND_WORDS[type(decl)]

    def a_kind_of(self, name: str) -> str:
        """'a predicate', 'an action', 'an event', ..."""
        kind = self.kind_of(name) or "undeclared name"
        return f"{'an' if kind[0] in 'aeiou' else 'a'} {kind}"


def _decl_name(item: ast.Item) -> ast.Name | None:
    if isinstance(item, ast.PredicateDecl | ast.Action | ast.Task | ast.Event | ast.Const
                  | ast.Exclusive):
        return item.name
    return None


def _declare(scope: _Scope, items: Iterable[ast.Item]) -> None:
    _declare_names(scope, items)
    _negation_clashes(scope, items)


def _negation_clashes(scope: _Scope, items: Iterable[ast.Item]) -> None:
    """A predicate NOT_X would share the place predicate.NOT_X with X's negation."""
    predicates = {i.name.text for i in items if isinstance(i, ast.PredicateDecl)}
    for item in items:
        if isinstance(item, ast.PredicateDecl) and item.name.text.startswith("NOT_") \
                and item.name.text[4:] in predicates:
            scope.err("GK102", f"predicate {item.name.text} would share its place with the "
                      f"negation of predicate {item.name.text[4:]} (predicate.NOT_"
                      f"{item.name.text[4:]}); rename it", item.name.span)


def _declare_names(scope: _Scope, items: Iterable[ast.Item]) -> None:
    for item in items:
        name = _decl_name(item)
        if name is None:
            continue
        first = scope.decls.get(name.text)
        if first is not None:
            first_name = _decl_name(first)
            where = f"first declared here: {first_name.span}" if first_name else ""
            scope.err("GK102", f"'{name.text}' is declared twice "
                      f"(as {_KIND_WORDS[type(first)]} and {_KIND_WORDS[type(item)]})",
                      name.span, where)
            continue
        scope.decls[name.text] = item


# -- numbers ------------------------------------------------------------------
# Rates, weights and rewards are summed and multiplied (exit rates, normalised
# weights, discounted returns): two of 1e308 already overflow to inf and make
# every probability NaN. Past this they are refused where they are written.
MAX_NUMBER = 1e100


def _number(scope: _Scope, value: ast.Value, what: str, seen: tuple[str, ...] = ()) -> ir.Number:
    """A positive finite number, from a literal or a constant."""
    if value.is_name:
        decl = scope.decls.get(value.text)
        if decl is None:
            scope.err("GK101", f"undefined constant '{value.text}' used as {what}", value.span)
            return ir.Number(1.0, value.span)
        if not isinstance(decl, ast.Const):
            scope.err("GK103", f"'{value.text}' is {scope.a_kind_of(value.text)}, "
                      f"not a number, but is used as {what}", value.span)
            return ir.Number(1.0, value.span)
        scope.used.add(value.text)
        if value.text in scope.overrides:  # the command line's value wins
            return ir.Number(scope.overrides[value.text], value.span)
        if value.text in seen:
            scope.err("GK103", f"constant '{value.text}' is defined in terms of itself",
                      value.span)
            return ir.Number(1.0, value.span)
        inner = _number(scope, decl.value, what, (*seen, value.text))
        return ir.Number(inner.value, value.span)
    try:
        number = float(value.text)
    except ValueError:
        scope.err("GK301", f"{what} '{value.text}' is not a number", value.span)
        return ir.Number(1.0, value.span)
    if not math.isfinite(number):  # 1e999 overflows to inf: positive, but not a rate
        scope.err("GK301", f"{what} must be a finite number, got {value.text}", value.span)
        return ir.Number(1.0, value.span)
    if number <= 0:
        scope.err("GK301", f"{what} must be a positive number, got {value.text}", value.span)
        return ir.Number(1.0, value.span)
    if number > MAX_NUMBER:
        scope.err("GK301", f"{what} {value.text} is too large: gkdsl takes numbers up to "
                  f"{MAX_NUMBER:g} (sums of larger ones overflow)", value.span)
        return ir.Number(1.0, value.span)
    return ir.Number(number, value.span)


def _reward_value(scope: _Scope, value: ast.Value) -> float:
    """Rewards may be negative (a penalty, e.g. for a goal against) but not zero."""
    if not value.is_name and value.text.startswith("-"):
        magnitude = ast.Value(value.text[1:], value.span, is_name=False)
        return -_number(scope, magnitude, "reward").value
    return _number(scope, value, "reward").value


# -- conditions ---------------------------------------------------------------
def _literal(scope: _Scope, lit: ast.Literal) -> ir.Literal | None:
    name = lit.name.text
    kind = scope.kind_of(name)
    if kind is None:
        scope.err("GK101", f"undefined predicate '{name}'", lit.name.span)
        return None
    if kind != "predicate":
        scope.err("GK103", f"'{name}' is {scope.a_kind_of(name)}, not a predicate",
                  lit.name.span)
        return None
    scope.used.add(name)
    return ir.Literal(name, lit.positive, lit.span)


def _group_index(groups: Iterable[ir.Group]) -> dict[str, ir.Group]:
    return {m: g for g in groups for m in g.members}


def _condition(scope: _Scope, cond: ast.Condition, groups: dict[str, ir.Group],
               what: str) -> ir.Condition:
    lits = tuple(x for x in (_literal(scope, c) for c in cond) if x is not None)
    seen: dict[str, ir.Literal] = {}
    true_in_group: dict[str, ir.Literal] = {}
    for lit in lits:
        before = seen.get(lit.predicate)
        if before is not None and before.positive != lit.positive:
            scope.err("GK201", f"{what} requires both {lit.predicate} and not {lit.predicate}",
                      lit.span)
        seen[lit.predicate] = lit
        group = groups.get(lit.predicate)
        if lit.positive and group is not None:
            other = true_in_group.get(group.name)
            if other is not None and other.predicate != lit.predicate:
                scope.err("GK201", f"{what} requires both {other.predicate} and "
                          f"{lit.predicate}, but exclusive group {group.name} allows only one",
                          lit.span)
            true_in_group[group.name] = lit
    return lits


def _effects(scope: _Scope, effects: ir.Condition, groups: dict[str, ir.Group],
             owner: str) -> None:
    """Effects may not contradict each other nor leave an exclusive group empty."""
    by_name: dict[str, ir.Literal] = {}
    set_true: dict[str, ir.Literal] = {}
    for lit in effects:
        before = by_name.get(lit.predicate)
        if before is not None and before.positive != lit.positive:
            scope.err("GK202", f"{owner} makes {lit.predicate} both true and false", lit.span)
        by_name[lit.predicate] = lit
        group = groups.get(lit.predicate)
        if group is not None and lit.positive:
            other = set_true.get(group.name)
            if other is not None and other.predicate != lit.predicate:
                scope.err("GK202", f"{owner} makes both {other.predicate} and {lit.predicate} "
                          f"true, but exclusive group {group.name} allows only one", lit.span)
            set_true[group.name] = lit
    for lit in effects:
        group = groups.get(lit.predicate)
        if group is not None and not lit.positive and group.name not in set_true:
            scope.err("GK203", f"{owner} makes {lit.predicate} false but no other member of "
                      f"exclusive group {group.name} true", lit.span,
                      f"members: {', '.join(group.members)}")


def _already_holds(scope: _Scope, condition: ir.Condition, effects: ir.Condition,
                   owner: str) -> None:
    required = {(lit.predicate, lit.positive) for lit in condition}
    for lit in effects:
        if (lit.predicate, lit.positive) in required:
            scope.warn("GK903", f"{owner} sets {lit} but its condition already requires it, "
                       "so this effect can never fire", lit.span)


# -- declarations -------------------------------------------------------------
def _groups(scope: _Scope, items: Iterable[ast.Item]) -> tuple[ir.Group, ...]:
    groups: list[ir.Group] = []
    owner: dict[str, str] = {}
    for item in items:
        if not isinstance(item, ast.Exclusive):
            continue
        members: list[str] = []
        for m in item.members:
            lit = _literal(scope, ast.Literal(m, True, m.span))
            if lit is None:
                continue
            if lit.predicate in owner:
                scope.err("GK102", f"{lit.predicate} is already in exclusive group "
                          f"{owner[lit.predicate]}", m.span)
                continue
            owner[lit.predicate] = item.name.text
            members.append(lit.predicate)
        if len(item.members) < 2:  # as written: a member refused above is reported already
            scope.err("GK402", f"exclusive group {item.name.text} needs at least two members",
                      item.name.span)
        groups.append(ir.Group(item.name.text, tuple(members), item.name.span))
    return tuple(groups)


def _event(scope: _Scope, e: ast.Event, groups: dict[str, ir.Group]) -> ir.Event:
    owner = f"event {e.name.text}"
    cond = _condition(scope, e.when, groups, owner)
    effects = _condition_for_effects(scope, e.then)
    _effects(scope, effects, groups, owner)
    _already_holds(scope, cond, effects, owner)
    return ir.Event(e.name.text, cond, effects, _number(scope, e.rate, "rate"), e.name.span)


def _condition_for_effects(scope: _Scope, cond: ast.Condition) -> ir.Condition:
    return tuple(x for x in (_literal(scope, c) for c in cond) if x is not None)


def _action(scope: _Scope, a: ast.Action, groups: dict[str, ir.Group]) -> ir.Action:
    owner = f"action {a.name.text}"
    running = _condition(scope, a.running, groups, f"running condition of {a.name.text}")
    desired = _condition_for_effects(scope, a.effects)
    _effects(scope, desired, groups, owner)
    _already_holds(scope, running, desired, owner)
    return ir.Action(a.name.text, running, _effect_rates(scope, a, desired), a.name.span)


def _moved_by_a_member(scope: _Scope, desired: ir.Condition) -> dict[tuple[str, bool], str]:
    """Effects `not Y` whose group has a member made true by the same effects:
    they are part of that member's move, at its rate (layers.effect_units)."""
    groups: dict[str, str] = {}
    for item in scope.decls.values():
        if isinstance(item, ast.Exclusive):
            groups.update((m.text, item.name.text) for m in item.members)
    made_true = {groups[lit.predicate] for lit in desired
                 if lit.positive and lit.predicate in groups}
    return {(lit.predicate, False): groups[lit.predicate] for lit in desired
            if not lit.positive and groups.get(lit.predicate) in made_true}


def _effect_rates(scope: _Scope, a: ast.Action, desired: ir.Condition) -> tuple[ir.Effect, ...]:
    if a.rate is not None:
        rate = _number(scope, a.rate, "rate")
        return tuple(ir.Effect(lit, rate) for lit in desired)
    given: dict[tuple[str, bool], ir.Number] = {}
    moved = _moved_by_a_member(scope, desired)
    for er in a.effect_rates:
        key = (er.literal.name.text, er.literal.positive)
        rate = _number(scope, er.rate, "rate")
        if key in given:
            scope.err("GK102", f"two rates for effect {'' if key[1] else 'not '}{key[0]}",
                      er.literal.span)
        if key in moved:
            scope.warn("GK906", f"the rate for 'not {key[0]}' is not used: within exclusive "
                       f"group {moved[key]} the move happens at the rate of the member made "
                       "true", er.literal.span)
        if not any((d.predicate, d.positive) == key for d in desired):
            scope.err("GK302", f"rate given for '{'' if key[1] else 'not '}{key[0]}', which is "
                      f"not an effect of {a.name.text}", er.literal.span)
        given[key] = rate
    effects = []
    for lit in desired:
        found = given.get((lit.predicate, lit.positive))
        if found is None and (lit.predicate, lit.positive) in moved:
            found = ir.Number(1.0, lit.span)  # unused: the member made true sets the rate
        if found is None:
            scope.err("GK303", f"no rate for effect {lit} of action {a.name.text}", lit.span)
            found = ir.Number(1.0, lit.span)
        effects.append(ir.Effect(lit, found))
    return tuple(effects)


# -- tasks --------------------------------------------------------------------
def _steps(scope: _Scope, steps: tuple[ast.Step, ...], groups: dict[str, ir.Group],
           where: str, span: Span) -> tuple[ir.Step, ...]:
    if not steps:
        scope.err("GK402", f"{where} has no steps", span)
    return tuple(_step(scope, s, groups) for s in steps)


def _step(scope: _Scope, step: ast.Step, groups: dict[str, ir.Group]) -> ir.Step:
    if isinstance(step, ast.Do):
        return _do(scope, step, groups)
    if isinstance(step, ast.Choose):
        return _choice(scope, step, groups)
    if isinstance(step, ast.Branch):
        arms = tuple(
            ir.Arm(_condition(scope, arm.guard, groups, "branch guard"),
                   _steps(scope, arm.body, groups, "branch arm", arm.span), arm.span)
            for arm in step.arms
        )
        _overlapping_guards(scope, arms, groups)
        return ir.Branch(arms, step.span)
    until = None if step.until is None else tuple(
        _condition(scope, c, groups, "loop exit") for c in step.until)
    return ir.Loop(_steps(scope, step.body, groups, "repeat", step.span), until, step.span)


def _do(scope: _Scope, step: ast.Do, groups: dict[str, ir.Group]) -> ir.Step:
    name = step.target.text
    decl = scope.decls.get(name)
    scope.used.add(name)
    if isinstance(decl, ast.Task):
        if step.until is not None:
            scope.err("GK103", f"'until' applies to actions; {name} is a task, which ends "
                      "when its own steps end", step.target.span)
        return ir.RunTask(name, step.span)
    if isinstance(decl, ast.Action):
        if step.until is None:
            until: ir.Until = (_condition_for_effects(scope, decl.effects),)
        else:
            until = tuple(_condition(scope, c, groups, f"'until' of {name}")
                          for c in step.until)
        return ir.RunAction(name, until, step.span)
    if decl is None:
        scope.err("GK101", f"undefined action or task '{name}'", step.target.span)
    else:
        scope.err("GK103", f"'{name}' is {scope.a_kind_of(name)}; 'do' takes an action or a "
                  "task", step.target.span)
    return ir.RunAction(name, ((),), step.span)


def _choice(scope: _Scope, step: ast.Choose, groups: dict[str, ir.Group]) -> ir.Choice:
    if len(step.options) < 2:
        scope.err("GK403", f"choice point {step.name.text} has one alternative", step.name.span)
    names: dict[str, ast.Option] = {}
    options = []
    for opt in step.options:
        if opt.name.text in names:
            scope.err("GK102", f"choice point {step.name.text} has two alternatives named "
                      f"{opt.name.text}", opt.name.span)
        names[opt.name.text] = opt
        weight = _number(scope, opt.weight, "weight")
        body = _steps(scope, opt.body, groups, f"alternative {opt.name.text}", opt.span)
        options.append(ir.Option(opt.name.text, weight, body, opt.span))
    return ir.Choice(step.name.text, tuple(options), step.name.span)


def _exclusive(a: ir.Condition, b: ir.Condition, groups: dict[str, ir.Group]) -> bool:
    """Can the two conjunctions never hold together?"""
    for x in a:
        for y in b:
            if x.predicate == y.predicate and x.positive != y.positive:
                return True
            gx, gy = groups.get(x.predicate), groups.get(y.predicate)
            if (x.positive and y.positive and gx is not None and gx is gy
                    and x.predicate != y.predicate):
                return True
    return False


def _overlapping_guards(scope: _Scope, arms: tuple[ir.Arm, ...],
                        groups: dict[str, ir.Group]) -> None:
    for i, a in enumerate(arms):
        for b in arms[i + 1:]:
            if not _exclusive(a.guard, b.guard, groups):
                scope.warn("GK904", f"branch guards '{ir.describe(a.guard)}' and "
                           f"'{ir.describe(b.guard)}' can hold at once", b.span)


def _called_tasks(steps: Iterable[ir.Step]) -> Iterator[ir.RunTask]:
    return (s for s in ir.walk(steps) if isinstance(s, ir.RunTask))


def called_actions(steps: Iterable[ir.Step]) -> Iterator[ir.RunAction]:
    return (s for s in ir.walk(steps) if isinstance(s, ir.RunAction))


def _recursion(scope: _Scope, tasks: tuple[ir.Task, ...]) -> None:
    by_name = {t.name: t for t in tasks}
    reported: set[str] = set()
    calls = {t.name: [c.task for c in _called_tasks(t.body) if c.task in by_name]
             for t in tasks}
    component = components(calls)
    sizes = Counter(component.values())
    cyclic = {n for n in calls if n in calls[n] or sizes[component[n]] > 1}
    if not cyclic:  # the usual case, and every deep or wide chain: nothing to report
        return

    def visit(name: str, path: tuple[str, ...]) -> None:
        for call in _called_tasks(by_name[name].body):
            if call.task in by_name and component[call.task] != component[name]:
                continue  # a call out of the component cannot lead back onto the path
            if call.task in path or call.task == name:
                cycle = (*path[path.index(call.task):], name, call.task) if call.task in path \
                    else (name, call.task)
                if call.task not in reported:
                    reported.add(call.task)
                    scope.err("GK401", f"task {call.task} contains itself: "
                              + " -> ".join(cycle), call.span)
            elif call.task in by_name:
                visit(call.task, (*path, name))

    for t in tasks:
        if t.name in cyclic:
            visit(t.name, ())


# -- the whole spec -----------------------------------------------------------
def _initial_values(scope: _Scope, items: list[ast.Item], groups: tuple[ir.Group, ...],
                    gindex: dict[str, ir.Group]) -> dict[str, bool]:
    values = {i.name.text: bool(i.initial) for i in items if isinstance(i, ast.PredicateDecl)}
    for init in (i for i in items if isinstance(i, ast.Initial)):
        cond = _condition(scope, init.literals, gindex, "the initial state")
        for lit in cond:
            values[lit.predicate] = lit.positive
            group = gindex.get(lit.predicate)
            if lit.positive and group is not None:  # naming one member clears the others
                for m in group.members:
                    if m != lit.predicate:
                        values[m] = False
    for g in groups:
        true = [m for m in g.members if values.get(m)]
        if len(true) != 1:
            held = ", ".join(true) if true else "none"
            scope.err("GK204", f"in the initial state exactly one member of exclusive group "
                      f"{g.name} must hold, but {len(true)} do ({held})", g.span)
    return values


def _checks(scope: _Scope, items: list[ast.Item], gindex: dict[str, ir.Group]
            ) -> tuple[ir.Check, ...]:
    checks = []
    for c in (i for i in items if isinstance(i, ast.Check)):
        bound = None
        if c.bound is not None:
            try:
                bound = int(c.bound.text)
            except ValueError:
                bound = -1
            if bound < 0:
                scope.err("GK301", f"a bound must be a whole number >= 0, got {c.bound.text}",
                          c.bound.span)
        cond = None if c.condition is None else _condition(scope, c.condition, gindex, "check")
        checks.append(ir.Check(c.kind, bound, cond, c.text, c.span))
    return tuple(checks)


def _warn_unused(scope: _Scope, items: list[ast.Item], tasks: tuple[ir.Task, ...]) -> None:
    run = {r.action for t in tasks for r in called_actions(t.body)}
    for item in items:
        if isinstance(item, ast.PredicateDecl) and item.name.text not in scope.used:
            scope.warn("GK901", f"predicate {item.name.text} is never used", item.name.span)
        if isinstance(item, ast.Action) and item.name.text not in run:
            scope.warn("GK902", f"action {item.name.text} is not run by any task",
                       item.name.span)


def resolve(modules: tuple[ast.Module, ...], constants: Sequence[tuple[str, float]] = (),
            root_given: bool = False) -> tuple[ir.Spec, tuple[Diagnostic, ...]]:
    """The resolved spec and its warnings; raises GkError with every error found.

    ``constants`` override `const` declarations by name (the CLI's --set);
    with ``root_given`` (--root), the spec's own `root` is not required to exist.
    """
    items = [item for m in modules for item in m.items]
    main = modules[-1]
    scope = _Scope(overrides=dict(constants))
    _declare(scope, items)
    _check_overrides(scope, constants)
    groups = _groups(scope, items)
    gindex = _group_index(groups)
    events = tuple(_event(scope, e, gindex) for e in items if isinstance(e, ast.Event))
    actions = tuple(_action(scope, a, gindex) for a in items if isinstance(a, ast.Action))
    tasks = tuple(
        ir.Task(t.name.text, _steps(scope, t.body, gindex, f"task {t.name.text}", t.name.span),
                t.name.span)
        for t in items if isinstance(t, ast.Task)
    )
    _recursion(scope, tasks)
    values = _initial_values(scope, items, groups, gindex)
    predicates = tuple(
        ir.Predicate(i.name.text, values[i.name.text], i.name.span)
        for i in items if isinstance(i, ast.PredicateDecl)
    )
    root, root_span = _root(scope, main, root_given)
    terminals = tuple(_condition(scope, t.condition, gindex, "terminal condition")
                      for t in items if isinstance(t, ast.Terminal))
    rewards = tuple(ir.Reward(_reward_value(scope, r.value),
                              _condition(scope, r.condition, gindex, "reward"), r.span)
                    for r in items if isinstance(r, ast.Reward))
    checks = _checks(scope, list(main.items), gindex)
    _warn_unused(scope, items, tasks)
    if scope.errors:
        raise GkError(*scope.errors)
    name = next((i.name.text for i in main.items if isinstance(i, ast.ModelName)), "")
    spec = ir.Spec(name or _stem(main.file), main.file, predicates, groups, events, actions,
                   tasks, root, root_span, terminals, checks, rewards)
    return spec, tuple(scope.warnings)


def _check_overrides(scope: _Scope, constants: Sequence[tuple[str, float]]) -> None:
    for name, value in constants:
        decl = scope.decls.get(name)
        if decl is None:
            scope.err("GK101", f"--set {name}: the spec declares no constant '{name}'", None)
        elif not isinstance(decl, ast.Const):
            scope.err("GK103", f"--set {name}: '{name}' is a {scope.kind_of(name)}, not a "
                      "constant", None)
        elif not (math.isfinite(value) and 0 < value <= MAX_NUMBER):
            scope.err("GK301", f"--set {name}: a rate or weight must be a positive number "
                      f"up to {MAX_NUMBER:g}, got {value:g}", None)


def _root(scope: _Scope, main: ast.Module, root_given: bool
          ) -> tuple[str | None, Span | None]:
    roots = [i for i in main.items if isinstance(i, ast.Root)]
    for extra in roots[1:]:
        scope.err("GK102", "the root task is declared twice", extra.name.span)
    if not roots:
        return None, None
    name = roots[0].name
    if scope.kind_of(name.text) != "task":
        if root_given:  # --root replaces it: a warning, so the user still hears of it
            scope.warn("GK905", f"root '{name.text}' is not a declared task (--root "
                       "replaces it)", name.span)
            return None, name.span
        scope.err("GK104", f"root '{name.text}' is not a declared task", name.span)
    return name.text, name.span


def _stem(file: str) -> str:
    base = file.replace("\\", "/").rsplit("/", 1)[-1]
    return base[:-3] if base.endswith(".gk") else base
