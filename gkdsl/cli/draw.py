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
    add_set_flag,
    cli_error,
    file_name,
    report_warnings,
)
from gkdsl.net.model import Layer, Net
from gkdsl.source.diagnostics import GkError, SourceCache

LAYERS = (Layer.ENVIRONMENT.value, Layer.EXECUTOR.value, Layer.COORDINATOR.value)


def register(sub: SubParsers) -> None:
    d = sub.add_parser("draw", help="draw a spec's net, a layer or a PNML file as SVG")
    d.add_argument("target", type=file_name, help="a .gk spec or a PNML file (PIPE or ISO)")
    d.add_argument("--root", help="task to build instead of the spec's root")
    d.add_argument("--layer", choices=LAYERS, help="draw this layer's net, not the full net")
    d.add_argument("-o", "--output", type=Path, required=True, help="the SVG file to write")
    d.add_argument("--relayout", action="store_true",
                   help="lay a PNML file out afresh instead of using its positions")
    d.add_argument("--werror", action="store_true", help="treat spec warnings as errors")
    add_set_flag(d)
    d.set_defaults(handler=run)


def _spec_net(args: argparse.Namespace, sources: SourceCache) -> Net | None:
    from gkdsl.compile.pipeline import compile_spec

    unit = compile_spec(args.target, args.root, sources, args.set)
    if report_warnings(unit.warnings, sources, args.werror):
        return None
    assert unit.net is not None and unit.layers is not None
    if args.layer is None:
        return unit.net
    from gkdsl.compile.layout.engine import layout

    return layout({n.name.rsplit(".", 1)[-1]: n for n in unit.layers.all()}[args.layer])


def _file_net(args: argparse.Namespace) -> Net:
    from gkdsl.compile.layout.engine import layout
    from gkdsl.net.pnml.read import read_pnml

    for flag, value in (("--root", args.root), ("--layer", args.layer)):
        if value is not None:
            raise GkError(cli_error(f"{flag} applies to .gk specs, not to PNML files", flag))
    if args.set:
        raise GkError(cli_error("--set applies to .gk specs, not to PNML files", "--set"))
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
