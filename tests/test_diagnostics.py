"""Golden diagnostics: every code gkdsl compile can give, as users see it.

The cases are files, the test is generic (as in black's and sqlglot's test
helpers): each ``tests/data/errors/*.gk`` starts with a comment header saying
what the real command must print for it::

    # expect: LINE:COL-END_LINE:END_COL SEVERITY[GKnnn]: MESSAGE PREFIX
    # expect: FILE:LINE:COL-END_LINE:END_COL SEVERITY[GKnnn]: MESSAGE PREFIX
    # expect: SEVERITY[GKnnn]: MESSAGE PREFIX
    # note: TEXT
    # args: EXTRA ARGUMENTS

A span is half-open, as :class:`gkdsl.source.Span` is: ``5:10-5:12`` is the two
characters at columns 10 and 11 of line 5. FILE, relative to tests/data/errors,
is for a diagnostic in an imported file (the case's own file when omitted); a
diagnostic without a position (GK105) is written without one. ``note`` lines
must be printed as ``  note: TEXT``. Files whose names start with ``_`` and the
files under ``sub/`` are imported by cases and are not cases themselves.

For every case ``python -m gkdsl compile CASE -o OUT`` must print exactly the
expected diagnostics, in order, each with its source line and carets exactly
under its span; exit 2 and write nothing when an error is expected; exit 0 and
write the nets when only warnings are, and exit 2 and write nothing with
--werror. Never a traceback.
"""

from __future__ import annotations

import re
import shlex
from dataclasses import dataclass
from pathlib import Path

import pytest
from util import DATA, run_gkdsl

from gkdsl.cli import main as cli
from gkdsl.source.diagnostics import CODES, Severity, explain

ERRORS = DATA / "errors"
CASES = sorted(p for p in ERRORS.glob("*.gk") if not p.name.startswith("_"))

# Codes with no case file here, and why: codes of the command line, codes that
# belong to later commands (check, analyze, learn), and one that nothing raises.
# A new code must get a case file or a line here; a code listed here that gains
# a case file fails the meta-test below, so the list cannot go stale.
NO_CASE_FILE = {
    "GK004": "bad command-line argument: no spec can cause it; CLI_CASES below",
    "GK005": "unknown code for `gkdsl explain`: not a compile diagnostic; CLI_CASES below",
    "GK205": "empty effects: never raised -- the grammar requires a literal after "
             "`then` and `effects`, so resolve has no path to it",
    "GK501": "merge clash: layer labels are unique by construction (expansions are "
             "labelled T#2, which no spec name can be; tests/data/golden/expansion_names.gk); "
             "merge() itself is tested in tests/test_merge.py",
    "GK502": "bad PNML: a `gkdsl check` input problem (tests/test_check_cli.py, "
             "tests/test_pnml_read.py)",
    "GK503": "state-space limit: `gkdsl check --max-states` (tests/test_check_cli.py)",
    "GK504": "timeless trap: found by the state-space analysis of check/analyze",
    "GK505": "unbounded net: found by the state-space analysis (tests/test_check_cli.py)",
    "GK007": "nesting too deep for the expansion: a 400-task chain, generated in "
             "tests/test_compile.py::test_a_very_deep_task_chain_is_a_diagnostic",
    "GK905": "a bad spec root replaced by --root: needs the flag, so it is tested in "
             "tests/test_compile.py::test_root_flag_replaces_a_bad_spec_root",
    "GK006": "bad --measure: an argument of `gkdsl analyze`, not a compile diagnostic",
    "GK701": "`gkdsl learn`: no choice point in the task to learn",
    "GK702": "`gkdsl learn`: no reward declared",
    "GK703": "`gkdsl learn`: no decision marking reachable",
    "GK704": "`gkdsl learn`: two choice points open in one marking",
    "GK705": "`gkdsl learn`: a choice point in an imported file",
    "GK706": "`gkdsl learn`: no goal to measure",
}

_EXPECT = re.compile(
    r"^(?:(?:(?P<file>[^\s:]+):)?(?P<line>\d+):(?P<col>\d+)-(?P<end_line>\d+):(?P<end_col>\d+) )?"
    r"(?P<severity>error|warning)\[(?P<code>GK\d{3})\]: (?P<message>.+)$")
_RENDERED = re.compile(
    r"^(?:(?P<file>.+?):(?P<line>\d+):(?P<col>\d+)|gkdsl): "
    r"(?P<severity>error|warning)\[(?P<code>GK\d{3})\]: (?P<message>.*)$")


@dataclass(frozen=True)
class Expected:
    file: str | None  # None: no position
    line: int
    col: int
    end_line: int
    end_col: int
    severity: str
    code: str
    message: str  # a prefix of the printed message

    def head(self) -> str:
        where = f"{self.file}:{self.line}:{self.col}" if self.file else "gkdsl"
        return f"{where}: {self.severity}[{self.code}]: {self.message}"


@dataclass(frozen=True)
class Case:
    path: Path
    expected: tuple[Expected, ...]
    notes: tuple[str, ...]
    args: tuple[str, ...]

    @property
    def errors(self) -> bool:
        return any(e.severity == "error" for e in self.expected)


def read_case(path: Path) -> Case:
    expected: list[Expected] = []
    notes: list[str] = []
    args: list[str] = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.startswith("#"):
            break
        body = line[1:].strip()
        if body.startswith("expect:"):
            m = _EXPECT.match(body.removeprefix("expect:").strip())
            assert m, f"{path.name}: malformed header line: {line}"
            at = [int(m[k] or 0) for k in ("line", "col", "end_line", "end_col")]
            expected.append(Expected((m["file"] or path.name) if m["line"] else None,
                                     at[0], at[1], at[2], at[3],
                                     m["severity"], m["code"], m["message"]))
        elif body.startswith("note:"):
            notes.append(body.removeprefix("note:").strip())
        elif body.startswith("args:"):
            args += shlex.split(body.removeprefix("args:"))
    assert expected, f"{path.name} has no '# expect:' line"
    return Case(path, tuple(expected), tuple(notes), tuple(args))


def caret_columns(source_line: str, e: Expected) -> tuple[int, int]:
    """The columns (first, last + 1) the carets must cover, from the span alone."""
    shown = source_line.expandtabs(1)  # the renderer shows a tab as one column
    end = e.end_col if e.end_line == e.line else len(shown) + 1
    return e.col, max(e.col + 1, min(end, len(shown) + 1))


def assert_rendered(stderr: str, case: Case) -> None:
    lines = stderr.splitlines()
    printed = [(i, m) for i, line in enumerate(lines) if (m := _RENDERED.match(line))]
    got = [m.group(0) for _, m in printed]
    assert len(printed) == len(case.expected), f"expected {len(case.expected)}, got:\n" + \
        "\n".join(got)
    for (i, m), e in zip(printed, case.expected, strict=True):
        assert m.group(0).startswith(e.head()), f"\nexpected: {e.head()}\n     got: {m.group(0)}"
        if e.file is None:
            continue
        source = (ERRORS / e.file).read_text(encoding="utf-8").split("\n")
        assert 1 <= e.line <= len(source) and e.end_line >= e.line, e  # a sane header
        gutter = f"{e.line:>4} | "
        assert lines[i + 1] == gutter + source[e.line - 1].expandtabs(1), "source line"
        first, stop = caret_columns(source[e.line - 1], e)
        carets = lines[i + 2]
        assert re.fullmatch(r" *\^+", carets), f"not a caret line: {carets!r}"
        assert carets.index("^") == len(gutter) + first - 1, "carets start off the span"
        assert carets.count("^") == stop - first, "carets do not cover the span"
    for note in case.notes:
        assert f"  note: {note}" in lines


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_case(path: Path, tmp_path: Path) -> None:
    case = read_case(path)
    out = tmp_path / "out"
    out.mkdir()
    result = run_gkdsl("compile", path.name, "-o", out, *case.args, cwd=ERRORS)
    assert "Traceback" not in result.stdout + result.stderr
    assert_rendered(result.stderr, case)
    if case.errors:
        assert result.returncode == 2, result.stderr
        assert list(out.iterdir()) == [], "a failed compile wrote files"
        assert result.stdout == ""
    else:
        assert result.returncode == 0, result.stderr
        written = [Path(p) for p in result.stdout.split()]
        assert written and all(p.is_file() and p.parent == out for p in written)


@pytest.mark.parametrize("path", [p for p in CASES if not read_case(p).errors],
                         ids=lambda p: p.stem)
def test_warnings_fail_with_werror(path: Path, tmp_path: Path) -> None:
    case = read_case(path)
    out = tmp_path / "out"
    out.mkdir()
    result = run_gkdsl("compile", path.name, "-o", out, "--werror", *case.args, cwd=ERRORS)
    assert "Traceback" not in result.stdout + result.stderr
    assert result.returncode == 2
    assert_rendered(result.stderr, case)
    assert f"gkdsl: {len(case.expected)} warning(s) treated as errors (--werror)" \
        in result.stderr
    assert list(out.iterdir()) == []


# -- every code is explained and tested ------------------------------------------


def test_case_headers_use_known_codes_with_their_severity() -> None:
    for path in CASES:
        for e in read_case(path).expected:
            assert e.code in CODES, f"{path.name}: {e.code}"
            assert CODES[e.code].severity is Severity(e.severity), f"{path.name}: {e.code}"


@pytest.mark.parametrize("code", sorted(CODES))
def test_every_code_has_an_explanation(code: str, capsys: pytest.CaptureFixture[str]) -> None:
    c = CODES[code]
    assert c.code == code and len(c.title) > 5 and len(c.explanation) > 40
    assert cli.main(["explain", code.lower()]) == 0
    assert capsys.readouterr().out == explain(code)
    assert explain(code).startswith(f"{code} ({c.severity.value}): {c.title}\n\n")


def test_explain_without_a_code_lists_every_code(capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["explain"]) == 0
    listed = [line.split()[0] for line in capsys.readouterr().out.splitlines()]
    assert listed == list(CODES)


def test_every_code_has_a_case() -> None:
    covered = {e.code for p in CASES for e in read_case(p).expected}
    covered |= {c.code for c in CLI_CASES}
    missing = set(CODES) - covered - set(NO_CASE_FILE)
    assert not missing, f"codes without a case in tests/data/errors: {sorted(missing)}"
    assert set(NO_CASE_FILE) <= set(CODES), "exempt codes that do not exist"
    file_codes = {e.code for p in CASES for e in read_case(p).expected}
    stale = set(NO_CASE_FILE) & file_codes
    assert not stale, f"codes exempted but now with a case file: {sorted(stale)}"
    cli_only = {"GK004", "GK005"}
    assert cli_only <= {c.code for c in CLI_CASES}, "CLI codes need a CLI case"


# -- command-line cases ----------------------------------------------------------

GOOD = """\
predicate A, B
action Go { effects A rate 1 }
action Back { running A effects not A, B rate 2 }
task Helper { do Back }
task T { do Go do Helper }
root T
"""


@dataclass(frozen=True)
class CliCase:
    id: str
    argv: tuple[str, ...]
    code: str
    message: str
    culprit: str  # the argument the carets must sit under
    note: str | None = None


CLI_CASES = (
    CliCase("unknown_format", ("compile", "ok.gk", "-o", "out", "--format", "pipe,xyz"),
            "GK004", "argument --format: unknown format in 'pipe,xyz'; choose from pipe, pnml, "
            "dot", "pipe,xyz"),
    CliCase("no_format", ("compile", "ok.gk", "-o", "out", "--format", ","),
            "GK004", "argument --format: no format in ','", ","),
    CliCase("short_argument_elsewhere", ("compile", "ok.gk", "-o", "o", "--format", "xyz"),
            "GK004", "argument --format: unknown format in 'xyz'", "xyz"),
    CliCase("unknown_flag", ("compile", "ok.gk", "-o", "out", "--frobnicate"),
            "GK004", "unrecognized arguments: --frobnicate", "--frobnicate"),
    CliCase("unknown_command", ("compiel", "ok.gk"),
            "GK004", "argument command: invalid choice: 'compiel'", "compiel"),
    CliCase("unknown_root", ("compile", "ok.gk", "-o", "out", "--root", "Nope"),
            "GK104", "unknown root task 'Nope'", "Nope", note="tasks in the spec: Helper, T"),
    CliCase("missing_spec", ("compile", "missing.gk", "-o", "out"),
            "GK001", "no such file: missing.gk", "missing.gk"),
    CliCase("directory_as_spec", ("compile", "specs", "-o", "out"),
            "GK001", "is a directory, not a .gk file: specs", "specs"),
    CliCase("unknown_code", ("explain", "GK999"),
            "GK005", "unknown diagnostic code 'GK999'", "GK999"),
    CliCase("unknown_code_inside_gkdsl", ("explain", "k"),  # 'k' is also in 'gkdsl'
            "GK005", "unknown diagnostic code 'k'", "k"),
)


@pytest.mark.parametrize("case", CLI_CASES, ids=lambda c: c.id)
def test_command_line_case(case: CliCase, tmp_path: Path) -> None:
    (tmp_path / "ok.gk").write_text(GOOD, encoding="utf-8")
    (tmp_path / "specs").mkdir()
    result = run_gkdsl(*case.argv, cwd=tmp_path)
    assert "Traceback" not in result.stdout + result.stderr
    assert result.returncode == 2
    assert result.stdout == ""
    assert not (tmp_path / "out").exists()
    line = " ".join(["gkdsl", *case.argv])
    index = case.argv.index(case.culprit)
    col = len("gkdsl ") + sum(len(a) + 1 for a in case.argv[:index]) + 1
    lines = result.stderr.splitlines()
    assert lines[0].startswith(f"<command line>:1:{col}: error[{case.code}]: {case.message}"), \
        lines[0]
    assert lines[1] == f"   1 | {line}"
    assert lines[2] == " " * (len("   1 | ") + col - 1) + "^" * len(case.culprit)
    if case.note:
        assert f"  note: {case.note}" in lines


def test_explain_prints_the_explanation() -> None:
    result = run_gkdsl("explain", "GK301")
    assert result.returncode == 0 and result.stderr == ""
    assert result.stdout == explain("GK301")
    assert result.stdout.startswith("GK301 (error): rate or weight is not a positive number")


def test_root_flag_overrides_the_spec_root(tmp_path: Path) -> None:
    (tmp_path / "ok.gk").write_text(GOOD, encoding="utf-8")
    result = run_gkdsl("compile", "ok.gk", "-o", "out", "--root", "Helper", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == \
        ["ok.Helper.pipe.xml", "ok.Helper.pnml"]


def test_a_leading_byte_order_mark_is_not_text(tmp_path: Path) -> None:
    (tmp_path / "bom.gk").write_bytes("\ufeffpredicate A = maybe\n".encode())
    result = run_gkdsl("compile", "bom.gk", "-o", "out", cwd=tmp_path)
    assert result.returncode == 2
    assert result.stderr.startswith("bom.gk:1:15: error[GK002]: unexpected name 'maybe'")
    (tmp_path / "bom.gk").write_bytes(b"\xef\xbb\xbf" + GOOD.encode())
    assert run_gkdsl("compile", "bom.gk", "-o", "out", cwd=tmp_path).returncode == 0


def test_the_line_shown_is_the_line_of_the_span_after_a_form_feed(tmp_path: Path) -> None:
    (tmp_path / "ff.gk").write_text("predicate A\f\n# \u2028 pasted\naction Go { effects A "
                                    "rate -1 }\ntask T { do Go }\nroot T\n", encoding="utf-8")
    result = run_gkdsl("compile", "ff.gk", "-o", "out", cwd=tmp_path)
    assert result.stderr.splitlines()[:3] == [
        "ff.gk:3:28: error[GK301]: rate must be a positive number, got -1",
        "   3 | action Go { effects A rate -1 }",
        "                                  ^^"]


# -- a failed compile leaves earlier outputs alone -------------------------------

BROKEN = GOOD.replace("rate 2", "rate -2")
WARNS = GOOD.replace("predicate A, B", "predicate A, B, Unused")


@pytest.mark.parametrize(("text", "extra"), [(BROKEN, ()), (WARNS, ("--werror",))],
                         ids=["error", "werror"])
def test_failed_compile_leaves_existing_outputs_unchanged(
        tmp_path: Path, text: str, extra: tuple[str, ...]) -> None:
    spec = tmp_path / "plan.gk"
    spec.write_text(GOOD, encoding="utf-8")
    args = ("compile", "plan.gk", "-o", "out", "--format", "pipe,pnml,dot", "--layers")
    first = run_gkdsl(*args, cwd=tmp_path)
    assert first.returncode == 0, first.stderr
    out = tmp_path / "out"

    def snapshot() -> dict[str, tuple[bytes, int, int]]:
        return {p.name: (p.read_bytes(), p.stat().st_mtime_ns, p.stat().st_ino)
                for p in sorted(out.iterdir())}

    before = snapshot()
    assert len(before) == 12  # the net and its 3 layers, in 3 formats
    spec.write_text(text, encoding="utf-8")
    failed = run_gkdsl(*args, *extra, cwd=tmp_path)
    assert failed.returncode == 2
    assert "Traceback" not in failed.stderr
    assert failed.stdout == ""
    assert snapshot() == before  # same bytes, same mtime, same inode; no temporary files
