"""gkdsl compile: a .gk spec to PNML for PIPE, ISO/IEC 15909-2 PNML and dot."""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

from gkdsl.cli.common import (
    EXIT_BAD_INPUT,
    EXIT_OK,
    Parser,
    SubParsers,
    add_import_path,
    add_robot,
    add_root,
    add_set_flag,
    compile_target,
    file_name,
    inputs_of,
    report_warnings,
    span_of_argument,
)
from gkdsl.compile.emit import Format
from gkdsl.source.diagnostics import Diagnostic, GkError, SourceCache


def _formats(text: str) -> tuple[Format, ...]:
    choices = ", ".join(f.value for f in Format)
    try:
        formats = tuple(dict.fromkeys(Format(f.strip()) for f in text.split(",") if f.strip()))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"unknown format in '{text}'; choose from {choices}"
        ) from None
    if not formats:  # `--format ,` would compile and write nothing, successfully
        raise argparse.ArgumentTypeError(f"no format in '{text}'; choose from {choices}")
    return formats


def register(sub: SubParsers) -> None:
    c = sub.add_parser("compile", help="compile a .gk spec to PNML (PIPE and ISO) and dot")
    c.add_argument("spec", type=file_name)
    c.add_argument("-o", "--output", type=Path, default=Path("."), help="output directory")
    add_root(c)
    c.add_argument("--format", type=_formats, default=(Format.PIPE, Format.PNML),
                   help="comma-separated: pipe, pnml, dot, svg (default pipe,pnml)")
    c.add_argument("--layers", action="store_true",
                   help="also write each layer's net (of a team: each robot's)")
    add_robot(c, "of a team spec: compile this robot with the world only")
    c.add_argument("--werror", action="store_true", help="treat warnings as errors")
    add_set_flag(c)
    add_import_path(c)
    c.set_defaults(handler=run)


def _on_command_line(d: Diagnostic, args: argparse.Namespace) -> Diagnostic:
    """An unknown --root, or a spec file that cannot be read, has no place in any
    source file: point at the argument that named it instead."""
    if d.span is not None:
        return d
    argv = Parser.argv
    index = None
    if d.code == "GK104" and args.root is not None:
        index = max((i for i, a in enumerate(argv) if a in (args.root, f"--root={args.root}")),
                    default=None)
    elif d.code == "GK001":  # the only unplaced GK001 of a compile: the spec itself
        index = max((i for i, a in enumerate(argv) if a and Path(a) == args.spec),
                    default=None)
    if index is None:
        return d
    return replace(d, span=span_of_argument(index))


def _output_argument(args: argparse.Namespace) -> str:
    """What on the command line named the output folder: -o's value, else the spec."""
    given = any(a in ("-o", "--output") or a.startswith(("--output=", "-o"))
                for a in Parser.argv)
    return str(args.output) if given else str(args.spec)


def run(args: argparse.Namespace, sources: SourceCache) -> int:
    import gc

    # The nets and texts are many small objects that live until the command ends;
    # the cyclic collector would only sweep them again and again (1,000 actions:
    # 0.3 s of it, most when it is enabled again after the passes). Frozen at the
    # end, they stay out of its way if this runs inside a longer-lived process.
    enabled = gc.isenabled()
    gc.disable()
    try:
        return _run(args, sources)
    finally:
        gc.freeze()
        if enabled:
            gc.enable()


def _run(args: argparse.Namespace, sources: SourceCache) -> int:
    from gkdsl.cli.output import write_all
    from gkdsl.compile.emit import render as render_net
    from gkdsl.compile.layout.engine import layout
    from gkdsl.compile.pipeline import COMPILE

    try:
        unit = compile_target(args.spec, args.root, sources, args.set, args.import_path,
                              args.robot, COMPILE)
    except GkError as exc:
        raise GkError(*(_on_command_line(d, args) for d in exc.diagnostics)) from None
    if report_warnings(unit.warnings, sources, args.werror):
        return EXIT_BAD_INPUT
    assert unit.net is not None and unit.layers is not None
    nets = [(unit.stem, unit.net)]
    if args.layers:
        # net names are `Spec.layer` or, of a team, `Team.Robot.layer`
        nets += [(f"{unit.stem}.{n.name.split('.', 1)[-1]}", layout(n))
                 for n in unit.layers.all()]
    files = {args.output / f"{stem}{fmt.suffix}": render_net(net, fmt)
             for stem, net in nets for fmt in args.format}
    write_all(files, inputs_of(sources, args.spec),
              {path: _output_argument(args) for path in files})
    for path in files:
        print(path)
    return EXIT_OK
