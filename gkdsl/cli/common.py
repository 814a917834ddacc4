"""What every command shares: exit codes, the argument parser that reports through
diagnostics, carets under arguments, flag types, and loading a target as a net.

Heavy stages (numpy, scipy, the compiler) are imported inside the functions that
use them, so that registering the commands stays cheap.
"""

from __future__ import annotations

import argparse
import contextlib
import math
import re
import sys
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, NoReturn

from gkdsl.source.diagnostics import Diagnostic, GkError, SourceCache
from gkdsl.source.span import Span

if TYPE_CHECKING:
    from gkdsl.analysis.fanout import Workers
    from gkdsl.analysis.graph import Condition
    from gkdsl.compile.pipeline import Pass, Unit
    from gkdsl.net.model import Net

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 70
COMMAND_LINE = "<command line>"

Handler = Callable[[argparse.Namespace, SourceCache], int]
SubParsers = argparse._SubParsersAction  # type: ignore[type-arg]


class Parser(argparse.ArgumentParser):
    """argparse that reports through GK004 instead of its own usage error."""

    argv: list[str] = []

    def error(self, message: str) -> NoReturn:
        d = flag_diagnostic(message, self.argv)
        help_hint = f"`{self.prog} --help` lists what it takes"
        raise GkError(replace(d, notes=(*d.notes, help_hint)))


def argv() -> list[str]:
    """The arguments of this run, as main() received them."""
    return Parser.argv


# -- carets under arguments ---------------------------------------------------------
def flag_diagnostic(message: str, args: Sequence[str], culprit: str | None = None,
                    code: str = "GK004") -> Diagnostic:
    """A diagnostic with a caret under the argument it is about, when there is one."""
    return Diagnostic(code, message, argument_span(message, args, culprit))


def _argument_starts(args: Sequence[str]) -> list[int]:
    """The column of each argument on the line `gkdsl ARGS...`."""
    return [len("gkdsl ") + sum(len(a) + 1 for a in args[:i]) + 1 for i in range(len(args))]


def argument_span(message: str, args: Sequence[str], culprit: str | None = None
                  ) -> Span | None:
    """Where on the command line the culprit is: the argument given, else the one
    the message quotes, else the part of an argument it quotes (`--format=x`), else
    the longest argument it names. Columns are counted from the argument's place in
    argv, so that an argument that is also a substring of another one (`-o o`,
    `gkdsl explain k`) is found where it really is."""
    starts = _argument_starts(args)
    if message.startswith("the following arguments are required"):
        end = len("gkdsl ") + sum(len(a) + 1 for a in args) + 1  # where it should have been
        return Span(COMMAND_LINE, 1, end, 1, end + 1)
    extras = message.partition("unrecognized arguments: ")[2]
    if message.startswith("unrecognized arguments: ") and not extras.strip():
        culprit = max((a for a in args if not a.strip()), key=len, default=None)  # '' or ' '
    if culprit is not None:
        index = max((i for i, a in enumerate(args) if a == culprit), default=None)
        if index is not None:
            return Span(COMMAND_LINE, 1, starts[index], 1, starts[index] + max(len(culprit), 1))
        fragments = [culprit]
    elif "''" in message and "" in args:  # an empty argument: a caret where it stands
        index = max(i for i, a in enumerate(args) if a == "")
        return Span(COMMAND_LINE, 1, starts[index], 1, starts[index] + 1)
    else:
        quoted = [i for i, a in enumerate(args) if a and f"'{a}'" in message]
        if quoted:
            index = max(quoted, key=lambda i: len(args[i]))
            return Span(COMMAND_LINE, 1, starts[index], 1, starts[index] + len(args[index]))
        fragments = re.findall(r"'([^']+)'", message)
    for fragment in fragments:
        index = max((i for i, a in enumerate(args) if fragment in a), default=None)
        if index is not None:
            column = starts[index] + args[index].rfind(fragment)
            return Span(COMMAND_LINE, 1, column, 1, column + len(fragment))
    flag = re.match(r"argument ([^:\s]+):", message)  # argparse's own messages
    if culprit is None and flag is not None:
        names = flag.group(1).split("/")
        index = max((i for i, a in enumerate(args)
                     if a in names or a.partition("=")[0] in names), default=None)
        if index is not None:  # `--stdio=`: "ignored explicit argument ''"
            return Span(COMMAND_LINE, 1, starts[index], 1, starts[index] + len(args[index]))
    if culprit is None:
        named = [i for i, a in enumerate(args) if a and a in message]
        if named:
            index = max(named, key=lambda i: len(args[i]))
            return Span(COMMAND_LINE, 1, starts[index], 1, starts[index] + len(args[index]))
    return None


def span_of_argument(index: int) -> Span:
    """The whole of argument ``index`` of this run."""
    column = _argument_starts(Parser.argv)[index]
    return Span(COMMAND_LINE, 1, column, 1, column + max(len(Parser.argv[index]), 1))


def argv_span(text: str) -> Span | None:
    """Where ``text`` stands on the command line (its last occurrence), for carets."""
    if not text.strip() and text in argv():  # an empty (or blank) argument of its own
        return span_of_argument(max(i for i, a in enumerate(argv()) if a == text))
    line = " ".join(["gkdsl", *argv()])
    col = line.rfind(text) + 1
    return Span(COMMAND_LINE, 1, col, 1, col + len(text)) if text and col > 0 else None


def cli_error(message: str, culprit: str | None = None, code: str = "GK004") -> Diagnostic:
    return Diagnostic(code, message, argv_span(culprit) if culprit is not None else None)


# Codes whose unplaced diagnostics are about something named on the command line
# (a file, --root, --set): a caret under that argument is the best place to show.
# (GK105, a spec without a root, is about what the file lacks: no caret.)
_ABOUT_ARGUMENTS = {"GK001", "GK101", "GK103", "GK104", "GK301"}


def placed(d: Diagnostic, args: Sequence[str]) -> Diagnostic:
    """``d`` with a caret under the argument it names, when it has no place of its own."""
    if d.span is not None or d.code not in _ABOUT_ARGUMENTS:
        return d
    span = argument_span(d.message, args)
    return d if span is None else replace(d, span=span)


# -- flag types -------------------------------------------------------------------
def file_name(text: str) -> Path:
    """A file or folder named on the command line: not empty (Path('') is the
    current folder, which nobody means by an empty argument)."""
    if not text:
        raise argparse.ArgumentTypeError("'' is not a file name: the argument is empty")
    if "\x00" in text:  # only from a caller in-process: argv itself cannot hold NUL
        raise argparse.ArgumentTypeError(f"'{text}' is not a file name: it holds a NUL")
    return Path(text)


def positive_int(text: str) -> int:
    try:
        value = int(text.replace("_", ""))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, got {text}")
    return value


_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_TASK = re.compile(r"(?:[A-Za-z_][A-Za-z0-9_]*\.)?[A-Za-z_][A-Za-z0-9_]*")


def task_name(text: str) -> str:
    """--root: a task's name as the grammar writes it, or of a team Robot.Task (not
    empty, no path characters: the name becomes part of output file names)."""
    if not _TASK.fullmatch(text):
        raise argparse.ArgumentTypeError(f"'{text}' is not a task name (letters, digits "
                                         "and _, not starting with a digit; of a team, "
                                         "Robot.Task)")
    return text


def seed(text: str) -> int:
    """--seed: a whole number >= 0 (numpy's generators take no negative seed)."""
    try:
        value = int(text.replace("_", ""))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if not 0 <= value < 2**63:
        raise argparse.ArgumentTypeError(f"a seed must be between 0 and 2**63 - 1, "
                                         f"got '{text}'")
    return value


def bound(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a whole number") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"a bound must be >= 0, got {text}")
    return value


def runs_of(text: str) -> int:
    """--runs of a simulation: a confidence interval needs two."""
    value = positive_int(text)
    if value < 2:
        raise argparse.ArgumentTypeError("a confidence interval needs at least 2 runs")
    return value


def time_value(text: str) -> float:
    """A finite time, 0 or more (--time)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a time") from None
    if not (value >= 0 and value != float("inf")):
        raise argparse.ArgumentTypeError(f"a time must be finite and >= 0, got {text}")
    return value


def horizon(text: str) -> float:
    """--horizon: a positive, finite simulated time."""
    value = time_value(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"a horizon must be a positive time, got {text}")
    return value


def constant_setting(text: str) -> tuple[str, float]:
    """NAME=VALUE for --set."""
    name, sep, value = text.partition("=")
    try:
        number = float(value)
    except ValueError:
        number = math.nan
    if not sep or not name.strip() or not math.isfinite(number):
        raise argparse.ArgumentTypeError(f"'{text}' is not NAME=NUMBER")
    return name.strip(), number


def add_set_flag(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--set", type=constant_setting, action="append", default=[],
                        metavar="NAME=VALUE",
                        help="override a `const` of the spec (repeatable), e.g. --set shot=0.5")


def add_max_states(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--max-states", type=positive_int, default=10_000_000,
                        help="stop with exit 2 past this many markings (default 10,000,000)")


def add_import_path(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--import-path", type=file_name, action="append", default=[],
                        metavar="DIR", help="a folder imports may also come from (repeatable); "
                        "otherwise only the spec's own folder")


def add_root(parser: argparse.ArgumentParser, text: str = "task to build instead of the "
             "spec's root") -> None:
    parser.add_argument("--root", type=task_name, help=text)


def add_robot(parser: argparse.ArgumentParser, text: str = "of a team spec: this robot "
              "with the world only (its own view)") -> None:
    parser.add_argument("--robot", type=robot_name, help=text)


def robot_name(text: str) -> str:
    """--robot: a robot's name as a team writes it (it becomes part of file names)."""
    if not _NAME.fullmatch(text):
        raise argparse.ArgumentTypeError(f"'{text}' is not a robot name (letters, digits "
                                         "and _, not starting with a digit)")
    return text


def _robot_span(robot: str) -> Span | None:
    """Where --robot's value stands on the command line (`--robot R` or `--robot=R`)."""
    args = Parser.argv
    for i in range(len(args) - 1, -1, -1):
        if args[i] == f"--robot={robot}":
            column = _argument_starts(args)[i] + len("--robot=")
            return Span(COMMAND_LINE, 1, column, 1, column + len(robot))
        if args[i] == robot and i > 0 and args[i - 1] == "--robot":
            return span_of_argument(i)
    return None


def compile_target(target: Path, root: str | None, sources: SourceCache,
                   constants: Sequence[tuple[str, float]] = (), search: Sequence[Path] = (),
                   robot: str | None = None, passes: tuple[Pass, ...] | None = None) -> Unit:
    """compile_spec for a command (by default ANALYSE's passes: no drawing), with an
    unknown --robot, or --robot on a one-robot spec, shown with a caret under the
    robot's name. Every command that takes --robot compiles through here."""
    from gkdsl.compile.pipeline import ANALYSE, compile_spec

    try:
        return compile_spec(target, root, sources, constants,
                            ANALYSE if passes is None else passes, search, robot)
    except GkError as exc:
        if robot is None:
            raise
        span = _robot_span(robot)
        raise GkError(*(replace(d, span=span) if d.code == "GK602" and d.span is None else d
                        for d in exc.diagnostics)) from None


def pnml_refuses(flags: Sequence[tuple[str, object]]) -> None:
    """--root, --set, --robot, ... given (not None, not empty) with a PNML target: a
    GK004 under the flag."""
    for flag, value in flags:
        if value:
            raise GkError(cli_error(f"{flag} applies to .gk specs, not to PNML files", flag))


def add_worker_flags(parser: argparse.ArgumentParser, what: str) -> None:
    """--jobs and --scheduler, for the commands whose runs are independent."""
    parser.add_argument("--jobs", type=positive_int, default=None, metavar="N",
                        help=f"local processes sharing the {what} (default: the cores); "
                        "the figures do not depend on it")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help=f"run the {what} on this Dask cluster instead, e.g. "
                        "tcp://host:8786 (needs the dask extra)")


def without_worker_flags(args: Sequence[str]) -> list[str]:
    """The arguments less --jobs and --scheduler (and their values)."""
    out: list[str] = []
    skip = False
    for a in args:
        if skip:
            skip = False
        elif a in ("--jobs", "--scheduler"):
            skip = True
        elif not a.startswith(("--jobs=", "--scheduler=")):
            out.append(a)
    return out


def workers_of(args: argparse.Namespace) -> Workers:
    from gkdsl.analysis.fanout import Workers, default_jobs

    return Workers(args.jobs or default_jobs(), args.scheduler)


def add_target_arguments(c: argparse.ArgumentParser) -> None:
    """TARGET, --root, --robot, --max-states, --werror, --set and --import-path, as analyze,
    simulate and sweep take."""
    c.add_argument("target", type=file_name, help="a .gk spec or a PNML file (PIPE or ISO)")
    add_root(c)
    add_robot(c)
    add_max_states(c)
    c.add_argument("--werror", action="store_true", help="treat spec warnings as errors")
    add_set_flag(c)
    add_import_path(c)


def inputs_of(sources: SourceCache, *paths: Path) -> list[Path]:
    """Every file this run read (specs, their imports, the targets): never an output."""
    return [*(Path(n) for n in sources.names() if n != COMMAND_LINE), *paths]


# -- targets: a spec or a PNML file ---------------------------------------------
def report_warnings(warnings: Sequence[Diagnostic], sources: SourceCache, werror: bool) -> bool:
    """Print warnings; True when --werror turns them into a failed build."""
    from gkdsl.source.diagnostics import render

    for w in warnings:
        print(render(w, sources), file=sys.stderr)
    if werror and warnings:
        print(f"gkdsl: {len(warnings)} warning(s) treated as errors (--werror)", file=sys.stderr)
        return True
    return False


def load_net(target: Path, root: str | None, sources: SourceCache,
             werror: bool = False, constants: Sequence[tuple[str, float]] = (),
             search: Sequence[Path] = (), robot: str | None = None) -> tuple[Net, object]:
    """The full net of TARGET and, for a spec, the compiled unit (else the path);
    of a team with ``robot``, that robot with the world."""
    from gkdsl.net.pnml.read import read_pnml
    from gkdsl.source.diagnostics import render

    if target.suffix == ".gk":
        unit = compile_target(target, root, sources, constants, search, robot)
        for w in unit.warnings:
            print(render(w, sources), file=sys.stderr)
        if werror and unit.warnings:
            raise GkError(Diagnostic("GK004", f"{len(unit.warnings)} warning(s) treated as "
                                     "errors (--werror)"))
        assert unit.net is not None
        return unit.net, unit
    pnml_refuses((("--root", root), ("--set", constants), ("--robot", robot)))
    return read_pnml(target, read_target(target, sources)), target


def read_target(target: Path, sources: SourceCache) -> bytes:
    """A PNML target read as untrusted input (a regular file, capped; never a FIFO or a
    device), and kept for quoting its lines in diagnostics."""
    from gkdsl.source.files import MAX_PNML_BYTES, read_capped

    data = read_capped(target, MAX_PNML_BYTES, what="PNML file")
    # In another encoding its diagnostics are shown without the line.
    with contextlib.suppress(UnicodeDecodeError):
        sources.add(str(target), data.decode("utf-8"))
    return data


def flag_condition(net: Net, text: str) -> Condition:
    """'X, not Y' from a flag, over predicate names, place ids or place labels."""
    from gkdsl.analysis.quantitative.measures import condition_of

    return condition_of(net, text, argv_span(text))


def default_measures(unit: object, net: Net) -> list[str]:
    """For a spec: reaching each terminal and reward condition, and its mean time."""
    from gkdsl.compile.pipeline import Unit
    from gkdsl.language import ir

    if not isinstance(unit, Unit) or unit.spec is None:
        return []
    conditions = [*unit.spec.terminals, *(r.condition for r in unit.spec.rewards)]
    texts = list(dict.fromkeys(ir.describe(c) for c in conditions))
    return [m for text in texts for m in (f"P(ever {text})", f"time(ever {text})")]


def reuse_freed_memory() -> None:
    """Let glibc keep freed blocks for the next allocation instead of unmapping them.

    By default a block above a dynamic threshold is mapped afresh on every allocation
    and unmapped on free, and the top of the heap is handed back; each 4 KB page of a
    new array then costs a page fault on first touch. Building a graph of millions of
    states allocates and frees hundreds of megabytes of arrays (the growing store and
    index, each batch's temporaries), so the faults cost a large share of the run
    (HouseConstruction-PT-00005: 120,000 faults and 0.8 s of system time, against
    38,000 and about 0.3 s with this; the same peak memory). Elsewhere than glibc
    this does nothing.
    """
    import ctypes

    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError, TypeError):  # no C library by that name, or no mallopt
        return
    mallopt(-3, 32 << 20)  # M_MMAP_THRESHOLD: blocks up to 32 MB come from the heap
    mallopt(-1, 1 << 30)  # M_TRIM_THRESHOLD: keep up to 1 GB of freed heap for reuse
