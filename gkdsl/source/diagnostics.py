"""Every diagnostic gkdsl can give, in one table, and how they are shown.

Each code has a severity and an explanation (``gkdsl explain GKnnn``). A
diagnostic is rendered as ``file:line:col: error[GKnnn]: message`` followed
by the source line and carets under the whole span, the way compilers show
errors to people.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from enum import StrEnum

from gkdsl.source.span import Span


class Severity(StrEnum):
    ERROR = "error"
    WARNING = "warning"


@dataclass(frozen=True, slots=True)
class Code:
    code: str
    severity: Severity
    title: str
    explanation: str


def _e(code: str, title: str, explanation: str) -> Code:
    return Code(code, Severity.ERROR, title, explanation)


def _w(code: str, title: str, explanation: str) -> Code:
    return Code(code, Severity.WARNING, title, explanation)


# fmt: off
CODES: dict[str, Code] = {c.code: c for c in (
    # -- input and syntax: GK0xx
    _e("GK001", "cannot read file",
       "The file named on the command line or in an import does not exist, is a directory, "
       "or cannot be read (permissions, encoding). Check the path; imports are relative to "
       "the importing file."),
    _e("GK002", "syntax error",
       "The text does not follow the .gk grammar. The message names what was found and what "
       "the parser expected there. See docs/language.md for the grammar."),
    _e("GK003", "import cycle",
       "A file imports itself, directly or through other imports. Move the shared "
       "declarations into a file that both import."),
    _e("GK004", "bad command-line argument",
       "A flag or its value is not what the command accepts (an unknown format, a malformed "
       "weight range, a negative state limit). `gkdsl COMMAND --help` lists the flags."),
    _e("GK006", "bad measure",
       "A --measure is not one of: P(ever C), P(C), P(C at T), P(C within T), time(ever C), "
       "E(place), X(transition), where C is a condition such as `BallInGoal, not GKHasBall` "
       "and T a time. Names are predicates, place ids or labels, transition ids or labels. "
       "Also: a time T so far that the chain, too large to square, has not come within "
       "1e-12 of its long run when the work allowed is spent; ask P(C) instead."),
    _e("GK007", "nested too deeply",
       "Sub-tasks call each other in a chain hundreds deep, deeper than the compiler "
       "expands. Flatten the chain: a task may run several sub-tasks in sequence."),
    _e("GK005", "unknown diagnostic code",
       "`gkdsl explain` was given a code that is not in the table. `gkdsl explain` without "
       "a code lists them all."),
    # -- names: GK1xx
    _e("GK101", "undefined name",
       "A predicate, action, task, constant or choice point is used but never declared "
       "(in this file or an imported one). Check the spelling; names are case-sensitive."),
    _e("GK102", "duplicate name",
       "Two declarations share a name. Predicates, actions, tasks, events and constants live "
       "in one namespace so that every place and transition label in the net is unambiguous."),
    _e("GK103", "wrong kind of name",
       "A name is used where another kind of declaration is needed: `do` takes an action or "
       "a task, conditions take predicates, rates take numbers or constants."),
    _e("GK104", "unknown root task",
       "The task to build (`root` in the spec, or --root) is not declared. Every task in "
       "the spec can serve as a root."),
    _e("GK105", "no root task",
       "The spec declares no `root` and no --root was given, so there is no plan to build. "
       "Add `root TaskName` to the spec or pass --root."),
    # -- conditions and effects: GK2xx
    _e("GK201", "contradictory condition",
       "A condition requires both X and not X (or two members of one exclusive group), so "
       "it can never hold and the transitions it guards can never fire."),
    _e("GK202", "contradictory effects",
       "The effects make X both true and false, or make two members of one exclusive group "
       "true at once. No marking can result from such a firing."),
    _e("GK203", "effect empties an exclusive group",
       "An effect makes a member of an exclusive group false without making another member "
       "true, so no member would hold: \"exactly one of\" would break. Name the member that "
       "becomes true instead."),
    _e("GK204", "initial state breaks an exclusive group",
       "In the initial state an exclusive group must have exactly one true member; the "
       "message says how many hold. Mark exactly one member true (`= true` or `initial`)."),
    _e("GK205", "empty effects",
       "An action or event has no effects, so its transitions would change nothing."),
    # -- numbers: GK3xx
    _e("GK301", "rate or weight is not a positive number",
       "Rates of exponential transitions and weights of choices must be finite numbers "
       "greater than zero. A zero weight would remove an alternative: delete it instead."),
    _e("GK302", "rate for an unknown effect",
       "A per-effect rate names a literal that is not among the action's effects."),
    _e("GK303", "missing rate",
       "An action has several effects but per-effect rates for only some of them. Give one "
       "rate for all effects, or one per effect."),
    # -- tasks: GK4xx
    _e("GK401", "task contains itself",
       "A task runs itself, directly or through sub-tasks. Task places are macro places "
       "expanded into the sub-task's net, so recursion would expand forever; use `repeat`."),
    _e("GK402", "empty block",
       "A task, loop, branch arm or choice alternative has no steps."),
    _e("GK403", "choice with one alternative",
       "A choice point needs at least two alternatives to be a decision."),
    # -- nets: GK5xx
    _e("GK501", "merge clash",
       "Two layer nets carry a transition with the same label but a different kind, rate or "
       "weight, or a place with the same label but a different initial marking, so they "
       "cannot be fused."),
    _e("GK502", "bad PNML",
       "The PNML file is not well-formed XML, is of an unknown dialect, or has arcs whose "
       "ends are missing, negative markings or weights, or values that are not numbers."),
    _e("GK503", "state-space limit reached",
       "Exploration stopped at --max-states before the reachability graph was complete. "
       "No verdict is given on a partial graph; raise the limit. A note 'the net may be "
       "unbounded' names a firing sequence that adds tokens and could repeat, but changes a "
       "place an inhibitor arc, a capacity or an immediate transition tests, so that is no "
       "proof: such nets can count, and their boundedness is undecidable in general."),
    _e("GK504", "timeless trap",
       "A cycle of immediate transitions can fire forever without time passing and never "
       "leaves to a tangible marking. Break the loop with a timed step or a condition."),
    _e("GK505", "unbounded net",
       "A place can hold arbitrarily many tokens, so the reachability graph is infinite. "
       "The message shows a firing sequence that pumps the place."),
    # -- teams: GK6xx
    _e("GK601", "robot name outside a team",
       "`Robot.Name` names a robot's own predicate, and only a team spec places robots. A "
       "role's file (a one-robot spec) reaches another robot's predicate through the team: "
       "declare a predicate of its own and bind it, `robot R plays Role with Mine = "
       "Other.Theirs`."),
    _e("GK602", "unknown robot",
       "A qualified name `Robot.Name` or a binding names a robot the team does not place. "
       "Robots are declared with `robot NAME plays ROLE`."),
    _e("GK603", "unknown role",
       "A robot plays a role that the team does not declare, or a role is declared twice. "
       "Declare it with `role NAME from \"file.gk\"`."),
    _e("GK604", "action changes another robot's predicate",
       "A robot's actions change the world's predicates and its own, never another robot's: "
       "that robot's own plan is the only thing that moves it. Change a world predicate that "
       "the other robot reacts to instead (a pass in flight, say), or model the change as a "
       "team-level event."),
    _e("GK605", "world event of a role played by several robots",
       "An event of a role changes the world and so exists once in the team, but it reads "
       "or changes a predicate each robot of that role has its own copy of, and several "
       "robots play the role: which one's is meant? Declare the event in the team file, "
       "naming `Robot.Name` for each robot it is about."),
    _e("GK606", "declaration out of place in a team",
       "A team spec starts with `team NAME`, names roles, the world and robots, and may add "
       "events, exclusive groups, predicates of the world, constants, `initial`, `restrict`, "
       "`terminal`, `check` and `reward`. Actions, tasks, `root` and imports belong to the "
       "roles; `role`, `robot`, `world` and `restrict` belong to a team file only."),
    # -- learning: GK7xx
    _e("GK701", "no choice point to learn",
       "`gkdsl learn` tunes the weights of `choose` blocks, and the task it builds (--root, "
       "or the innermost task holding every choice point) has none. Pick a task that "
       "contains a choice point."),
    _e("GK702", "no rewards declared",
       "Learning needs something to maximise: add `reward VALUE when CONDITION` lines to "
       "the spec (a reward is paid each time its condition becomes true)."),
    _e("GK703", "no decision reachable",
       "The task has choice points, but no marking reachable from the initial marking opens "
       "two of a choice point's alternatives, so there is nothing to decide. Check the "
       "guards and the initial state (`gkdsl check` shows what is reachable)."),
    _e("GK704", "two choice points in one marking",
       "A marking opens alternatives of two choice points at once; `gkdsl learn` decides one "
       "choice point per marking. Sequence the two choices in the plan."),
    _e("GK705", "choice point in an imported file",
       "`gkdsl learn -o` writes one file: the spec given on the command line, with new "
       "weights. A choice point declared in an imported file would need that file rewritten "
       "too; move the choice into the main spec."),
    _e("GK706", "no goal to measure",
       "`gkdsl learn` reports the probability of an outcome that ends an episode (a goal "
       "against): the spec's first `terminal` condition, or --goal. Declare one, and make "
       "sure it can hold in the task's net."),
    # -- warnings: GK9xx
    _w("GK901", "unused predicate",
       "A predicate is declared but no event, action, task, property or exclusive group "
       "reads or sets it."),
    _w("GK902", "unused action",
       "An action is declared but no task runs it, so the root's net does not contain it."),
    _w("GK903", "effect already holds",
       "An effect sets a literal that its own condition already requires, so that effect "
       "transition can never fire."),
    _w("GK905", "spec root replaced",
       "The spec's `root` names no task, but --root chose another one, so the build goes "
       "on. Fix or remove the spec's `root` line."),
    _w("GK906", "rate not used",
       "A per-effect rate is given for `not Y` where Y leaves an exclusive group because the "
       "same action makes another member true: that is one move of the group's token, at "
       "the rate of the member made true, so the rate for `not Y` is never used."),
    _w("GK904", "overlapping branch guards",
       "Two arms of a branch can be enabled at once; the choice between them is then made by "
       "equal weights. Make the guards exclusive, or use a choice point to say so."),
)}
# fmt: on


@dataclass(frozen=True, slots=True)
class Diagnostic:
    code: str
    message: str
    span: Span | None = None
    notes: tuple[str, ...] = ()

    @property
    def severity(self) -> Severity:
        return CODES[self.code].severity

    @property
    def is_error(self) -> bool:
        return self.severity is Severity.ERROR


class GkError(Exception):
    """Raised by any pass that cannot go on; carries one or more diagnostics."""

    def __init__(self, *diagnostics: Diagnostic) -> None:
        super().__init__("; ".join(d.message for d in diagnostics))
        self.diagnostics = diagnostics


def error(code: str, message: str, span: Span | None = None, *notes: str) -> GkError:
    assert CODES[code].severity is Severity.ERROR, code
    return GkError(Diagnostic(code, message, span, notes))


class SourceCache:
    """The texts of the files gkdsl parsed as specs, so that carets can be drawn under
    any span.

    Only files added here are ever quoted: a span may name any file (a PNML file's
    gkdsl origin block names one), and quoting what it names would print a line
    of a file the user never gave as a spec (in CI: /proc/self/environ).
    """

    def __init__(self) -> None:
        self._lines: dict[str, list[str]] = {}

    def add(self, name: str, text: str) -> None:
        # Split once per file, not once per diagnostic: 20,000 warnings stay linear.
        # Only \n ends a line, as for the parser: splitlines() would also break at
        # form feeds and U+2028 and show the wrong line.
        self._lines[name] = text.split("\n")

    def names(self) -> tuple[str, ...]:
        return tuple(self._lines)

    def end(self, name: str) -> Span | None:
        """Just past the last text of a file (line 1, column 1 when it is blank): where a
        missing declaration would go."""
        lines = self._lines.get(name)
        if lines is None:
            return None
        number = next((i for i in range(len(lines), 0, -1) if lines[i - 1].strip()), 1)
        return Span.point(name, number, len(lines[number - 1].rstrip()) + 1)

    def line(self, name: str, number: int) -> str | None:
        lines = self._lines.get(name)
        if lines is None or not 0 < number <= len(lines):
            return None
        return lines[number - 1].rstrip("\r")


def _visible(c: str) -> str:
    """A character as it may reach a terminal: control characters (ESC, NUL, DEL,
    the C1 set, bidi overrides) escaped, so a spec cannot drive the terminal."""
    if c == "\t":
        return " "
    if c.isprintable():
        return c
    return f"\\x{ord(c):02x}" if ord(c) < 256 else f"\\u{ord(c):04x}"


def visible(text: str) -> str:
    """``text`` with every control character escaped (tabs shown as one space)."""
    return text if text.isprintable() else "".join(_visible(c) for c in text)


def render(diagnostic: Diagnostic, sources: SourceCache) -> str:
    """``file:line:col: severity[code]: message``, the line, and carets under the span."""
    head = f"{diagnostic.severity.value}[{diagnostic.code}]: {visible(diagnostic.message)}"
    out: list[str] = []
    span = diagnostic.span
    if span is None:
        out.append(f"gkdsl: {head}")
    else:
        out.append(f"{visible(span.file)}:{span.line}:{span.column}: {head}")
        text = sources.line(span.file, span.line)
        if text is not None:
            out.extend(_quoted(text, span))
    out.extend(f"  note: {visible(n)}" for n in diagnostic.notes)
    return "\n".join(out)


def _quoted(text: str, span: Span) -> list[str]:
    """The source line, escaped, and carets under the span's characters (an escaped
    character is as wide as its escape)."""
    shown = list(text) if text.isprintable() else [_visible(c) for c in text]
    end = span.end_column if span.end_line == span.line else len(shown) + 1
    first = min(max(span.column, 1), len(shown) + 1)
    last = max(first + 1, min(end, len(shown) + 1))
    # A line of 100,000 characters (a generated file, a hostile number) is shown as a
    # window around the span, so one diagnostic stays one screen.
    long = len(shown) > _LONG_LINE
    low = max(0, first - 1 - _CONTEXT) if long else 0
    high = min(len(shown), max(last - 1, first) + _CONTEXT) if long else len(shown)
    head = "..." if low > 0 else ""
    tail = "..." if high < len(shown) else ""
    before = len(head) + sum(len(s) for s in shown[low:first - 1])
    width = max(1, min(sum(len(s) for s in shown[first - 1:last - 1]), _LONG_LINE))
    gutter = f"{span.line:>4} | "
    return [f"{gutter}{head}{''.join(shown[low:high])}{tail}",
            " " * (len(gutter) + before) + "^" * width]


_LONG_LINE = 1000  # longer quoted lines are cut to a window around the span,
_CONTEXT = 200  # of this many characters on each side


def emit(diagnostics: tuple[Diagnostic, ...] | list[Diagnostic], sources: SourceCache) -> None:
    for d in diagnostics:
        print(render(d, sources), file=sys.stderr)


def explain(code: str) -> str:
    c = CODES[code.upper()]
    return f"{c.code} ({c.severity.value}): {c.title}\n\n{c.explanation}\n"
