"""gkdsl draw: a spec's net, one of its layers, or a PNML file, as an SVG picture.

The picture has the PIPE file's positions and routes, drawn as PIPE draws
them, so what a user sees in a README is what PIPE shows. A PNML file from
elsewhere is drawn where it puts its nodes; without positions (most MCC nets)
or with --relayout it gets gkdsl's layout, a plain layered one for a net that
has no gkdsl layers. No Graphviz needed.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from gkdsl.cli.common import (
    EXIT_BAD_INPUT,
    EXIT_OK,
    SubParsers,
    add_robot,
    add_set_flag,
    cli_error,
    compile_target,
    file_name,
    pnml_refuses,
    report_warnings,
)
from gkdsl.net.model import Layer, Net
from gkdsl.source.diagnostics import GkError, SourceCache

LAYERS = (Layer.ENVIRONMENT.value, Layer.EXECUTOR.value, Layer.COORDINATOR.value)


def register(sub: SubParsers) -> None:
    d = sub.add_parser("draw", help="draw a spec's net, a layer or a PNML file as SVG")
    d.add_argument("target", type=file_name, help="a .gk spec or a PNML file (PIPE or ISO)")
    d.add_argument("--root", help="task to build instead of the spec's root")
    add_robot(d)
    d.add_argument("--layer", choices=LAYERS, help="draw this layer's net, not the full net")
    d.add_argument("-o", "--output", type=Path, required=True, help="the SVG file to write")
    d.add_argument("--relayout", action="store_true",
                   help="lay a PNML file out afresh instead of using its positions")
    d.add_argument("--werror", action="store_true", help="treat spec warnings as errors")
    add_set_flag(d)
    d.set_defaults(handler=run)


def _spec_net(args: argparse.Namespace, sources: SourceCache) -> Net | None:
    from gkdsl.compile.pipeline import COMPILE

    unit = compile_target(args.target, args.root, sources, args.set, robot=args.robot,
                          passes=COMPILE)
    if report_warnings(unit.warnings, sources, args.werror):
        return None
    assert unit.net is not None and unit.layers is not None
    if args.layer is None:
        return unit.net
    from gkdsl.compile.layout.engine import layout

    layers = unit.layers.all()
    team = unit.spec.team if unit.spec is not None else None
    if team is not None and args.robot is None and args.layer != Layer.ENVIRONMENT.value:
        # each robot has its own: drawing the last one's would be a silent pick
        robots = ", ".join(r.name for r in team.robots)
        raise GkError(cli_error(f"a team has one {args.layer} layer per robot; name it with "
                                f"--robot (robots: {robots})", args.layer))
    return layout({n.name.rsplit(".", 1)[-1]: n for n in layers}[args.layer])


def _file_net(args: argparse.Namespace) -> Net:
    from gkdsl.compile.layout.engine import layout
    from gkdsl.net.pnml.read import read_pnml

    pnml_refuses((("--root", args.root), ("--layer", args.layer), ("--set", args.set),
                  ("--robot", args.robot)))
    net = read_pnml(args.target)
    unplaced = [p.id for p in net.places if p.position is None]
    unplaced += [t.id for t in net.transitions if t.position is None]
    if args.relayout or unplaced:
        net = layout(net)
    return net


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl.cli.output import write_all
    from gkdsl.compile.emit import Format, render

    if args.target.suffix == ".gk":
        net = _spec_net(args, sources)
        if net is None:
            return EXIT_BAD_INPUT
    else:
        net = _file_net(args)
    write_all({args.output: render(net, Format.SVG)})
    print(args.output)
    return EXIT_OK
