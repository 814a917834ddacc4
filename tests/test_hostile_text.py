"""Hostile input, class 3: what a spec's text can do to the terminal and to the time
diagnostics take, and errors that used to have no position.

Raw control bytes from a spec (ESC, NUL, DEL, C1, bidi overrides) are escaped in
quoted lines, messages and file names; 20,000 warnings are rendered in linear
time; an empty spec, a spec without a root, a call chain too deep and a plan that
expands exponentially each get a positioned diagnostic, before any expansion.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hostile import BODY, assert_clean, assert_error, run_capped, spec

CONTROLS = ["\x1b[2J\x1b[31m", "\x00", "\x7f", "\x9b", "\u202e", "\x07", "\r", "\x08"]


@pytest.mark.parametrize("control", CONTROLS)
def test_control_bytes_in_a_quoted_line_are_escaped(tmp_path: Path, control: str) -> None:
    path = tmp_path / "c.gk"
    path.write_text(f"predicate A {control} oops\n" + "\n".join(BODY[1:]) + "\n",
                    encoding="utf-8")
    result = run_capped("check", path)
    assert result.returncode == 2, result.stderr
    assert "   1 | predicate A " in result.stderr  # the line is still shown
    assert_clean(result)


@pytest.mark.parametrize("control", CONTROLS[:3])
def test_control_bytes_in_a_comment_do_not_reach_a_warning(tmp_path: Path,
                                                           control: str) -> None:
    """A warning quotes the line of an unused predicate with a control byte after it."""
    path = tmp_path / "w.gk"
    path.write_text(f"predicate Unused # {control}\n" + "\n".join(BODY) + "\n",
                    encoding="utf-8")
    result = run_capped("compile", path, "-o", tmp_path / "out")
    assert result.returncode == 0, result.stderr
    assert "warning[GK901]" in result.stderr
    assert_clean(result)


def test_caret_stays_under_the_token_after_an_escape(tmp_path: Path) -> None:
    path = tmp_path / "c.gk"
    path.write_text("predicate \x1b\x1b A B C\n", encoding="utf-8")
    result = run_capped("check", path)
    line, carets = result.stderr.splitlines()[1:3]
    assert line.endswith("predicate \\x1b\\x1b A B C")
    assert_clean(result)
    assert carets.rstrip().endswith("^") and len(carets.rstrip()) <= len(line)


def test_control_bytes_in_a_file_name_are_escaped(tmp_path: Path) -> None:
    path = spec(tmp_path, "evil\x1b[2J.gk", ["predicate A", "task T {"])
    result = run_capped("check", path.name, cwd=tmp_path)
    assert result.returncode == 2
    assert "evil\\x1b[2J.gk:" in result.stderr
    assert_clean(result)


def test_control_bytes_in_a_pnml_label_are_escaped(tmp_path: Path) -> None:
    path = tmp_path / "n.pnml"
    path.write_text(
        '<?xml version="1.0"?>\n<pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">'
        '<net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="g">'
        '<place id="p"><name><text>bad\u202e[2Jname\x9b</text></name></place>'
        '<transition id="t"/><arc id="a" source="t" target="p"/></page></net></pnml>\n',
        encoding="utf-8")
    result = run_capped("check", path)
    assert result.returncode == 2
    assert "bad\\u202e[2Jname\\x9b" in result.stderr
    assert_clean(result)


# -- many diagnostics ---------------------------------------------------------------
def test_twenty_thousand_warnings_are_linear(tmp_path: Path) -> None:
    """Each warning quotes its line; the file is split once, not once per warning.
    (A cap, not a timing: a quadratic renderer took 15 s on a quiet machine.)"""
    lines = [f"predicate Unused{i}" for i in range(20_000)] + list(BODY)
    path = spec(tmp_path, "many.gk", lines)
    result = run_capped("compile", path, "-o", tmp_path / "out", timeout=90)
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stderr.count("warning[GK901]") == 20_000
    assert "19999 | predicate Unused19998" in result.stderr
    assert_clean(result)


# -- positions for errors that had none ---------------------------------------------
@pytest.mark.parametrize("text", ["", "\n\n\n", "# only a comment\n", "   \t\n"])
def test_empty_spec_points_at_the_file(tmp_path: Path, text: str) -> None:
    path = tmp_path / "empty.gk"
    path.write_text(text, encoding="utf-8")
    result = run_capped("check", path)
    assert_error(result, "GK105", "declares no root task")
    assert f"{path}:1:" in result.stderr


def test_spec_without_root_points_where_it_would_go(tmp_path: Path) -> None:
    path = spec(tmp_path, "noroot.gk", [*BODY[:3], "", ""])
    result = run_capped("check", path)
    assert_error(result, "GK105", "declares no root task")
    assert f"{path}:3:17:" in result.stderr  # after `task T {{ do Go }}`


@pytest.mark.parametrize("depth", [150, 400, 2000])
def test_deep_task_chain_is_a_positioned_gk007(tmp_path: Path, depth: int) -> None:
    lines = ["predicate A", "action Go { effects A rate 1 }"]
    lines += [f"task T{i} {{ do T{i + 1} }}" for i in range(depth)]
    lines += [f"task T{depth} {{ do Go }}", "root T0"]
    path = spec(tmp_path, "deep.gk", lines)
    result = run_capped("compile", path, "-o", tmp_path / "out", timeout=90)
    assert_error(result, "GK007", f"sub-tasks call each other {depth + 1} deep")
    assert f"{path}:102:" in result.stderr  # the `do` at level 100 of the chain
    assert "the spec nests" not in result.stderr
    assert not (tmp_path / "out").exists()


def test_doubling_plan_is_refused_before_expanding(tmp_path: Path) -> None:
    """Each task calls the next twice: 2^40 copies of the last one."""
    lines = ["predicate A", "action Go { effects A rate 1 }"]
    lines += [f"task T{i} {{ do T{i + 1} do T{i + 1} }}" for i in range(40)]
    lines += ["task T40 { do Go }", "root T0"]
    path = spec(tmp_path, "double.gk", lines)
    result = run_capped("check", path, timeout=60, memory=768 * 1024 * 1024)
    assert_error(result, "GK007", "expands to more than")
    assert f"{path}:3:" in result.stderr  # at the root task
