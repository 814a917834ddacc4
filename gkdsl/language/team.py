"""Team specs: several robots, each playing a role, on one shared world.

A team file (``team NAME`` first) names roles (ordinary one-robot specs, read from
their own files), the world (the declarations of a world file, or a list of the
roles' predicates and groups) and robots. This pass flattens it into modules the
resolve pass reads like any spec: each robot gets a copy of everything its role
owns, renamed ``Robot.Name``; the world's declarations appear once, unrenamed; the
team's own declarations come last. docs/language.md ("Teams") is the user's view,
docs/semantics.md what the flattened spec compiles to.

Rules checked here, each a positioned error: qualified names only in the team
file (GK601), robots and roles that exist (GK602, GK603), a robot's actions
never change another robot's predicate (GK604), a role's world event names a
robot-own predicate only when one robot plays the role (GK605), and each kind of
declaration in its place (GK606).
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from gkdsl.language import ast, ir
from gkdsl.language.parse import parse
from gkdsl.source.diagnostics import Diagnostic, GkError, SourceCache
from gkdsl.source.span import Span

# What a team file may declare besides its own team constructs.
_TEAM_ITEMS = (ast.TeamName, ast.Role, ast.World, ast.Robot, ast.Restrict, ast.Const,
               ast.PredicateDecl, ast.Exclusive, ast.Event, ast.Initial, ast.Terminal,
               ast.Check, ast.Reward)
# Dropped from a role in a team: the team states its own ends, properties and rewards.
_ROLE_ONLY = (ast.ModelName, ast.Import, ast.Root, ast.Terminal, ast.Check, ast.Reward)


def is_team(module: ast.Module) -> bool:
    return bool(module.items) and isinstance(module.items[0], ast.TeamName)


def team_items_outside(module: ast.Module) -> list[Diagnostic]:
    """GK606 for team constructs, GK601 for `Robot.Name`, in a file that is no team."""
    found = [Diagnostic("GK606", f"'{_keyword(item)}' belongs in a team file (one that "
                        "starts with `team NAME`)", _item_span(item))
             for item in module.items if isinstance(item, ast.TEAM_ONLY)]
    for item in module.items:
        for name in _names(item):
            if "." in name.text:
                found.append(Diagnostic(
                    "GK601", f"'{name.text}' names a robot's predicate, but this file is "
                    "not a team", name.span,
                    ("a role reaches another robot through the team: `robot R plays Role "
                     "with Mine = Other.Theirs`",)))
    return found


def _keyword(item: ast.Item) -> str:
    words = {ast.TeamName: "team", ast.Role: "role", ast.World: "world",
             ast.Robot: "robot", ast.Restrict: "restrict", ast.Action: "action",
             ast.Task: "task", ast.Root: "root", ast.Import: "import",
             ast.ModelName: "model"}
    return words.get(type(item), type(item).__name__.lower())


def _item_span(item: ast.Item) -> Span | None:
    span = getattr(item, "span", None)
    if isinstance(span, Span):
        return span
    name = getattr(item, "name", None)
    return name.span if isinstance(name, ast.Name) else None


# -- walking and renaming names --------------------------------------------------
def _names(node: Any) -> Iterable[ast.Name]:
    """Every Name in a syntax node (not the names of choice points and alternatives)."""
    if isinstance(node, ast.Name):
        yield node
    elif isinstance(node, tuple):
        for x in node:
            yield from _names(x)
    elif dataclasses.is_dataclass(node) and not isinstance(node, ast.Value | Span | type):
        for f in dataclasses.fields(node):
            if not (isinstance(node, ast.Option | ast.Choose) and f.name == "name"):
                yield from _names(getattr(node, f.name))


def _rename(node: Any, new: Callable[[str], str]) -> Any:
    """A copy of ``node`` with every declared name passed through ``new``; spans kept.

    Constants used as rates are renamed too; choice points and their alternatives
    keep their names (the coordinator qualifies the choice point with the robot).
    """
    if isinstance(node, ast.Name):
        return ast.Name(new(node.text), node.span)
    if isinstance(node, ast.Value):
        return ast.Value(new(node.text), node.span, True) if node.is_name else node
    if isinstance(node, tuple):
        return tuple(_rename(x, new) for x in node)
    if dataclasses.is_dataclass(node) and not isinstance(node, Span | type):
        changes = {f.name: _rename(getattr(node, f.name), new)
                   for f in dataclasses.fields(node)
                   if not (isinstance(node, ast.Option | ast.Choose) and f.name == "name")}
        return dataclasses.replace(node, **changes)
    return node


def _declared(item: ast.Item) -> str | None:
    if isinstance(item, ast.PredicateDecl | ast.Exclusive | ast.Event | ast.Action
                  | ast.Task | ast.Const):
        return item.name.text
    return None


def _qualified(robot: str, name: str) -> str:
    return f"{robot}.{name}"


_ROBOT_PREFIX = re.compile(r"(?<![A-Za-z0-9_])(NOT_)?([A-Za-z_][A-Za-z0-9_]*)\.")


def local(robot: str | None, text: str) -> str:
    """A label part without its own robot's prefix: `Keeper.GKHasBall` -> `GKHasBall`."""
    if robot is None:
        return text
    return _ROBOT_PREFIX.sub(
        lambda m: (m.group(1) or "") if m.group(2) == robot else m.group(0), text)


# -- loading ---------------------------------------------------------------------
@dataclass
class _Role:
    decl: ast.Role
    modules: tuple[ast.Module, ...]
    robots: list[ast.Robot] = field(default_factory=list)

    def items(self) -> Iterable[tuple[ast.Module, ast.Item]]:
        return ((m, i) for m in self.modules for i in m.items)


@dataclass
class _Flattener:
    team: ast.Module
    sources: SourceCache
    only: str | None  # --robot: this robot with the world
    errors: list[Diagnostic] = field(default_factory=list)
    roles: dict[str, _Role] = field(default_factory=dict)
    world_files: set[str] = field(default_factory=set)
    world: set[str] = field(default_factory=set)  # world names
    world_modules: list[ast.Module] = field(default_factory=list)
    robots: dict[str, ast.Robot] = field(default_factory=dict)

    def err(self, code: str, message: str, span: Span | None, *notes: str) -> None:
        self.errors.append(Diagnostic(code, message, span, notes))

    def base(self) -> Path:
        return Path(self.team.file).parent

    # -- the team's own declarations -------------------------------------------
    def read_header(self) -> None:
        for item in self.team.items[1:]:
            if isinstance(item, ast.TeamName):
                self.err("GK606", "a team file names its team once, first", item.name.span)
            elif not isinstance(item, _TEAM_ITEMS):
                self.err("GK606", f"a team file declares no '{_keyword(item)}': actions, "
                         "tasks, roots and imports belong to the roles", _item_span(item))
        for item in self.team.items:
            if isinstance(item, ast.Role):
                self._role(item)
        for item in self.team.items:
            if isinstance(item, ast.World):
                self._world(item)
            elif isinstance(item, ast.Robot):
                self._robot(item)

    def _role(self, item: ast.Role) -> None:
        if item.name.text in self.roles:
            self.err("GK603", f"role {item.name.text} is declared twice", item.name.span)
            return
        modules = parse(self.base() / item.path, self.sources)  # GK001/GK002/GK003 raise
        for m in modules:
            self.errors.extend(team_items_outside(m))
        self.roles[item.name.text] = _Role(item, modules)

    def _world(self, item: ast.World) -> None:
        if item.path is not None:
            modules = parse(self.base() / item.path, self.sources)
            for m in modules:
                self.errors.extend(team_items_outside(m))
                key = str(Path(m.file).resolve())
                if key not in self.world_files:
                    self.world_files.add(key)
                    self.world_modules.append(m)
                    self.world.update(n for n in map(_declared, m.items) if n)
            return
        for name in item.names:
            self.world.add(name.text)
            for role in self.roles.values():
                for _, decl in role.items():
                    if isinstance(decl, ast.Exclusive) and decl.name.text == name.text:
                        self.world.update(m.text for m in decl.members)

    def _robot(self, item: ast.Robot) -> None:
        name = item.name.text
        if name in self.robots:
            self.err("GK102", f"robot {name} is declared twice", item.name.span)
            return
        role = self.roles.get(item.role.text)
        if role is None:
            known = ", ".join(self.roles) or "none"
            self.err("GK603", f"robot {name} plays role {item.role.text}, which the team "
                     "does not declare", item.role.span, f"roles of the team: {known}")
            return
        self.robots[name] = item
        if self.only is None or self.only == name:
            role.robots.append(item)

    # -- a role's declarations, per robot ----------------------------------------
    def own_predicates(self, role: _Role) -> set[str]:
        return {i.name.text for m, i in role.items() if isinstance(i, ast.PredicateDecl)
                and not self._is_world(m, i.name.text)}

    def _is_world(self, module: ast.Module, name: str) -> bool:
        return str(Path(module.file).resolve()) in self.world_files or name in self.world

    def _bindings(self, role: _Role, robot: ast.Robot) -> dict[str, str]:
        own = self.own_predicates(role)
        bound: dict[str, str] = {}
        for b in robot.bindings:
            if b.name.text not in own:
                self.err("GK101", f"role {role.decl.name.text} declares no predicate of its "
                         f"own named '{b.name.text}' to bind", b.name.span)
                continue
            other, _, theirs = b.target.text.partition(".")
            target = self.robots.get(other)
            if target is None:
                self.err("GK602", f"unknown robot '{other}' in {b.target.text}", b.target.span)
                continue
            if self.only is not None and other != self.only:
                continue  # --robot: the other robot is not there; the role's own copy stays
            if theirs not in self.own_predicates(self.roles[target.role.text]):
                self.err("GK101", f"robot {other} has no predicate of its own named "
                         f"'{theirs}'", b.target.span)
                continue
            bound[b.name.text] = b.target.text
        return bound

    def flatten_role(self, role: _Role, out: list[ast.Module], world_events: set[str]) -> None:
        for robot in role.robots:
            rname = robot.name.text
            bound = self._bindings(role, robot)

            def new(name: str, rname: str = rname, bound: dict[str, str] = bound) -> str:
                if name in bound:
                    return bound[name]
                return name if name in self.world else _qualified(rname, name)

            for module in role.modules:
                if str(Path(module.file).resolve()) in self.world_files:
                    continue
                items = []
                for item in module.items:
                    if isinstance(item, _ROLE_ONLY) or _declared(item) in bound:
                        continue
                    name = _declared(item)
                    if name is not None and name in self.world:
                        if name not in world_events:  # a world declaration: one copy
                            world_events.add(name)
                            items.append(item)
                        continue
                    if isinstance(item, ast.Event) and self._changes_world(item):
                        if item.name.text in world_events:
                            continue
                        world_events.add(item.name.text)
                        self.world.add(item.name.text)  # the world's event: its plain name
                        self._single_player(role, item)
                    elif isinstance(item, ast.Action):
                        self._changes_no_other(role, robot, item, bound)
                    items.append(_rename(item, new))
                out.append(ast.Module(module.file, tuple(items)))

    def _changes_world(self, event: ast.Event) -> bool:
        return any(lit.name.text in self.world for lit in event.then)

    def _single_player(self, role: _Role, event: ast.Event) -> None:
        if len(role.robots) < 2:
            return
        mine = [n for n in _names((event.when, event.then)) if n.text not in self.world]
        if mine:
            players = ", ".join(r.name.text for r in role.robots)
            self.err("GK605", f"event {event.name.text} changes the world, so the team has "
                     f"it once, but it names '{mine[0].text}', which each of {players} "
                     f"(role {role.decl.name.text}) has its own copy of", mine[0].span,
                     "declare the event in the team file, naming Robot.Name for each robot")

    def _changes_no_other(self, role: _Role, robot: ast.Robot, action: ast.Action,
                          bound: dict[str, str]) -> None:
        for lit in action.effects:
            if lit.name.text in bound:
                self.err("GK604", f"action {action.name.text} of {robot.name.text} changes "
                         f"{lit.name.text}, which the team binds to {bound[lit.name.text]}: a "
                         "robot changes only the world's predicates and its own", lit.span)

    # -- the team file's items -------------------------------------------------
    def team_items(self) -> list[ast.Item]:
        items: list[ast.Item] = [ast.ModelName(self.team.items[0].name)]  # type: ignore[union-attr]
        for item in self.team.items:
            if isinstance(item, ast.TEAM_ONLY) or not isinstance(item, _TEAM_ITEMS):
                continue
            if self.only is not None and self._names_other_robot(item):
                continue  # --robot: what is about the robots left out goes with them
            for name in _names(item):
                self._known_robot(name)
            if isinstance(item, ast.PredicateDecl | ast.Exclusive | ast.Const):
                self.world.add(item.name.text)
            items.append(item)
        return items

    def _names_other_robot(self, item: ast.Item) -> bool:
        return any(n.text.partition(".")[0] in self.robots
                   and n.text.partition(".")[0] != self.only for n in _names(item))

    def _known_robot(self, name: ast.Name) -> None:
        head, dot, _ = name.text.partition(".")
        if dot and head not in self.robots:
            known = ", ".join(self.robots) or "none"
            self.err("GK602", f"unknown robot '{head}' in {name.text}", name.span,
                     f"robots of the team: {known}")

    def restrict(self, modules: list[ast.Module]) -> list[ast.Module]:
        """Add each `restrict` condition to the events it names."""
        extra: dict[str, list[ast.Literal]] = {}
        for r in (i for i in self.team.items if isinstance(i, ast.Restrict)):
            if self.only is not None and self._names_other_robot(r):
                continue
            for n in _names(r.condition):
                self._known_robot(n)
            events = {_declared(i): i for m in modules for i in m.items if _declared(i)}
            for e in r.events:
                self._known_robot(e)
                found = events.get(e.text)
                if found is None:
                    self.err("GK101", f"restrict: undefined event '{e.text}'", e.span)
                elif not isinstance(found, ast.Event | ast.Action):
                    self.err("GK103", f"restrict: '{e.text}' is not an event or an action",
                             e.span)
                else:
                    extra.setdefault(e.text, []).extend(r.condition)
        return [ast.Module(m.file, tuple(_restricted(i, extra) for i in m.items))
                for m in modules]

    def robot_plans(self, override: str | None) -> tuple[ir.Robot, ...]:
        """Each robot's plan: its role's root, or `--root Robot.Task`."""
        plans = []
        head, _, task = (override or "").partition(".")
        if override is not None and (head not in self.robots or not task):
            known = ", ".join(self.robots) or "none"
            self.err("GK104", f"--root {override}: a team's root is Robot.Task, one of "
                     f"its robots' tasks", None, f"robots of the team: {known}")
        for role in self.roles.values():
            own = next((i.name.text for m in role.modules[-1:] for i in m.items
                        if isinstance(i, ast.Root)), None)
            for robot in role.robots:
                root = task if head == robot.name.text and task else own
                if root is None:
                    self.err("GK105", f"role {role.decl.name.text} declares no root task, so "
                             f"robot {robot.name.text} has no plan", role.decl.span)
                    continue
                plans.append(ir.Robot(robot.name.text, role.decl.name.text,
                                      _qualified(robot.name.text, root), robot.span))
        order = list(self.robots)
        return tuple(sorted(plans, key=lambda r: order.index(r.name)))


def _restricted(item: ast.Item, extra: dict[str, list[ast.Literal]]) -> ast.Item:
    """An event's `when`, an action's `running`, with the team's conditions added."""
    more = tuple(extra.get(_declared(item) or "", ()))
    if not more:
        return item
    if isinstance(item, ast.Event):
        return dataclasses.replace(item, when=(*item.when, *more))
    if isinstance(item, ast.Action):
        return dataclasses.replace(item, running=(*item.running, *more))
    return item


def flatten(team: ast.Module, sources: SourceCache, only: str | None = None,
            root: str | None = None) -> tuple[tuple[ast.Module, ...], ir.Team]:
    """The modules resolve reads for a team file, and its robots; raises GkError."""
    f = _Flattener(team, sources, only)
    f.read_header()
    if only is not None and only not in f.robots:
        known = ", ".join(f.robots) or "none"
        raise GkError(Diagnostic("GK602", f"--robot {only}: the team places no robot "
                                 f"'{only}'", None, (f"robots of the team: {known}",)))
    out: list[ast.Module] = list(f.world_modules)
    seen: set[str] = set()
    for role in f.roles.values():
        f.flatten_role(role, out, seen)
    out.append(ast.Module(team.file, tuple(f.team_items())))
    out = f.restrict(out)
    robots = f.robot_plans(root)
    if f.errors:
        raise GkError(*f.errors)
    return tuple(out), ir.Team(team.items[0].name.text, robots)  # type: ignore[union-attr]
