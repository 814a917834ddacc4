"""The compile pipeline, its order declared once.

Each pass is a plain function of the unit so far; ``COMPILE`` lists them in
order. A unit is a frozen record that each pass extends, so any stage's
result (the IR, the layer nets, the merged net) can be inspected by tests.
"""

from __future__ import annotations

import gc
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path

from gkdsl.compile.layers import Layers, build_layers, build_team_layers
from gkdsl.compile.layout.engine import layout
from gkdsl.compile.merge import merge
from gkdsl.language import ast, ir
from gkdsl.language.parse import parse
from gkdsl.language.resolve import resolve
from gkdsl.language.team import flatten, is_team, team_items_outside
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import Diagnostic, GkError, SourceCache, error


@dataclass(frozen=True)
class Unit:
    path: Path
    root: str | None  # None: the spec's own `root`
    sources: SourceCache
    modules: tuple[ast.Module, ...] = ()
    spec: ir.Spec | None = None
    warnings: tuple[Diagnostic, ...] = ()
    layers: Layers | None = None
    net: Net | None = None
    constants: tuple[tuple[str, float], ...] = ()  # --set overrides of `const`s
    search: tuple[Path, ...] = ()  # --import-path folders imports may also come from
    robot: str | None = None  # --robot: of a team, this robot with the world
    team: ir.Team | None = None

    @property
    def stem(self) -> str:
        """Output file stem: the spec's file name, plus the root when overridden."""
        base = self.path.name.removesuffix(".gk")
        base = base if self.robot is None else f"{base}.{self.robot}"
        return base if self.root is None else f"{base}.{self.root}"


def parse_pass(u: Unit) -> Unit:
    modules = parse(u.path, u.sources, u.search)
    if is_team(modules[-1]):
        # --root Robot.Task: that robot's plan is that task of its role
        flat, team = flatten(modules[-1], u.sources, u.robot, u.root)
        return replace(u, modules=flat, team=team)
    if u.robot is not None:
        raise error("GK602", f"--robot {u.robot}: {u.path} is not a team spec")
    problems = [d for m in modules for d in team_items_outside(m)]
    if problems:
        raise GkError(*problems)
    return replace(u, modules=modules)


def resolve_pass(u: Unit) -> Unit:
    spec, warnings = resolve(u.modules, u.constants, root_given=u.root is not None)
    if u.team is not None:
        spec = replace(spec, team=u.team)
    return replace(u, spec=spec, warnings=warnings)


def layers_pass(u: Unit) -> Unit:
    assert u.spec is not None
    if u.spec.team is not None:
        _known_team_root(u.spec, u.spec.team)
        return replace(u, layers=build_team_layers(u.spec, u.spec.team))
    if u.root is None and u.spec.root is None:
        # Point where the missing `root` line would go: the end of the spec.
        raise error("GK105", f"{u.spec.file} declares no root task; add `root TaskName` "
                    "or pass --root", u.sources.end(u.spec.file))
    return replace(u, layers=build_layers(u.spec, u.root))


def _known_team_root(spec: ir.Spec, team: ir.Team) -> None:
    tasks = [t.name for t in spec.tasks]  # a list: the note's order is the spec's
    for robot in team.robots:
        if robot.root not in tasks:
            known = ", ".join(t for t in tasks if t.startswith(f"{robot.name}.")) or "none"
            raise error("GK104", f"unknown root task '{robot.root}' for robot {robot.name}",
                        None, f"tasks of {robot.name}: {known}")


def merge_pass(u: Unit) -> Unit:
    assert u.spec is not None and u.layers is not None
    return replace(u, net=merge(u.layers.all(), _net_name(u.spec, u.layers.root)))


def layout_pass(u: Unit) -> Unit:
    """The full net's drawing. The layer nets are laid out where they are written
    (``compile --layers``, ``draw --layer``): a compile that writes only the full net
    does not pay for three more layouts."""
    assert u.net is not None
    return replace(u, net=layout(u.net))


def _net_name(spec: ir.Spec, root: str) -> str:
    return spec.name if spec.team is not None else f"{spec.name}.{root}"


Pass = Callable[[Unit], Unit]

COMPILE: tuple[Pass, ...] = (parse_pass, resolve_pass, layers_pass, merge_pass, layout_pass)
# The analysers need the full net but not its drawing: no layout.
ANALYSE: tuple[Pass, ...] = COMPILE[:-1]


def run(path: str | Path, root: str | None = None, passes: tuple[Pass, ...] = COMPILE,
        sources: SourceCache | None = None,
        constants: Sequence[tuple[str, float]] = (), search: Sequence[Path] = (),
        robot: str | None = None) -> Unit:
    unit = Unit(Path(path), root, sources if sources is not None else SourceCache(),
                constants=tuple(constants), search=tuple(search), robot=robot)
    with _no_cyclic_gc():
        for step in passes:
            unit = step(unit)
    return unit


@contextmanager
def _no_cyclic_gc() -> Iterator[None]:
    """The passes build many small objects and free them by reference counting;
    the cyclic collector's full sweeps over the growing heap would make a large
    spec's compile time grow faster than its size (measured: 10,000 actions)."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def compile_spec(path: str | Path, root: str | None = None,
                 sources: SourceCache | None = None,
                 constants: Sequence[tuple[str, float]] = (),
                 passes: tuple[Pass, ...] = COMPILE, search: Sequence[Path] = (),
                 robot: str | None = None) -> Unit:
    """Parse, resolve, build layers, merge and lay out; raises GkError."""
    return run(path, root, passes, sources, constants, search, robot)
