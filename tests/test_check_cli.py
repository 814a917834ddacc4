"""`gkdsl check` as users run it: verdicts, exit codes, reports, bad input."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from util import DATA, ROOT, run_gkdsl

CHECK = (DATA / "check").relative_to(ROOT)  # relative: reports quote the path given
JSON_KEYS = {"states", "edges", "tangible", "vanishing", "bounded", "safe",
             "max_tokens_in_place", "max_tokens_per_marking", "deadlock", "dead_markings",
             "quasi_live", "live", "dead_transitions", "reversible", "stable_place",
             "p_invariants", "t_invariants", "properties", "seconds"}


@pytest.fixture(scope="module")
def goalkeeper_json() -> dict[str, object]:
    result = run_gkdsl("check", "specs/goalkeeper.gk", "--format", "json")
    assert result.returncode == 0, result.stdout + result.stderr
    return json.loads(result.stdout)  # type: ignore[no-any-return]


def test_goalkeeper_is_safe_conserved_and_keeps_its_properties(
        goalkeeper_json: dict[str, object]) -> None:
    report = goalkeeper_json
    assert report.keys() >= JSON_KEYS
    assert report["safe"] is True and report["bounded"] is True
    assert report["max_tokens_in_place"] == 1
    assert report["deadlock"] is False
    conserved = report["conserved"]
    assert isinstance(conserved, list) and len(conserved) == 19  # 17 predicates, 2 groups
    assert all(c["holds"] for c in conserved)
    props = report["properties"]
    assert isinstance(props, list)
    assert {p["name"] for p in props} == {"safe", "deadlock_free", "reachable BallInGoal",
                                          "reachable GKHasBall", "never GKInOffGoal"}
    assert all(p["holds"] for p in props)


def test_goalkeeper_text_report_speaks_the_specs_words() -> None:
    result = run_gkdsl("check", "specs/goalkeeper.gk")
    assert result.returncode == 0
    out = result.stdout
    assert "safe (at most one token per place): yes" in out
    assert "conserved (P-invariants proved on the net): 19 of 19" in out
    assert "deadlocks: 0" in out
    # dead transitions are named by what they stand for, with the spec position
    assert "GKDefend branches on not GKSeeBall [GKDefend.when.NOT_GKSeeBall at " \
           "specs/goalkeeper.gk:" in out
    assert result.stderr == ""  # no progress output when stderr is not a terminal


@pytest.mark.parametrize("root", ["LeaveGoal", "BallInterception"])
def test_base_tasks_check_clean(root: str) -> None:
    result = run_gkdsl("check", "specs/goalkeeper.gk", "--root", root, "--format", "json")
    assert result.returncode == 0, result.stdout
    report = json.loads(result.stdout)
    assert report["safe"] and not report["deadlock"]


def test_failing_property_exits_1_with_a_trace_in_spec_words(tmp_path: Path) -> None:
    junit = tmp_path / "report.xml"
    result = run_gkdsl("check", CHECK / "deadlock.gk", "--junit", junit)
    assert result.returncode == 1
    out = result.stdout
    assert "deadlocks: 1" in out
    assert "[FAIL] deadlock_free" in out
    assert "1. Work starts Grab [Work.start.Grab at tests/data/check/deadlock.gk:7:5]" in out
    assert "2. action Grab achieves Holding" in out
    suite = ET.parse(junit).getroot().find("testsuite")
    assert suite is not None
    assert suite.get("tests") == "4" and suite.get("failures") == "2"  # 2 checks, 2 claims
    names = [c.get("name") for c in suite.findall("testcase")]
    assert names[:2] == ["deadlock_free", "never Holding"]


def test_terminal_condition_turns_a_deadlock_into_an_intended_end() -> None:
    result = run_gkdsl("check", CHECK / "deadlock.gk", "--terminal", "Holding",
                       "--format", "json")
    report = json.loads(result.stdout)
    assert report["deadlock"] is False and report["terminal_markings"] == 1
    assert [p["holds"] for p in report["properties"]] == [True, False]


def test_properties_from_flags_on_a_pnml_file() -> None:
    net = DATA / "mcc" / "ERK-PT-000001.pnml"
    result = run_gkdsl("check", net, "--semantics", "pt", "--safe", "--live",
                       "--deadlock-free", "--format", "json")
    assert result.returncode == 0, result.stdout + result.stderr
    report = json.loads(result.stdout)
    assert (report["states"], report["edges"]) == (13, 30)
    assert [p["holds"] for p in report["properties"]] == [True, True, True]


def test_state_limit_is_said_and_exits_2() -> None:
    result = run_gkdsl("check", "specs/goalkeeper.gk", "--max-states", "100")
    assert result.returncode == 2
    assert "error[GK503]: state-space limit reached" in result.stderr
    assert result.stdout == ""


def test_unbounded_net_gets_a_pumping_trace_not_an_endless_search() -> None:
    result = run_gkdsl("check", CHECK / "unbounded.pnml")
    assert result.returncode == 2
    assert "error[GK505]" in result.stderr and "'buffer'" in result.stderr
    assert "produce" in result.stderr


@pytest.mark.parametrize(("case", "where", "words"), [
    ("not_xml.pnml", "5:1", "not well-formed XML"),
    ("bad_arc.pnml", "7:7", "arc target 'nowhere'"),
    ("negative.pnml", "5:37", "initial marking is negative"),
    ("unknown_dialect.pnml", "2:1", "unknown PNML dialect"),
])
def test_bad_pnml_is_a_positioned_error(case: str, where: str, words: str) -> None:
    result = run_gkdsl("check", CHECK / case)
    assert result.returncode == 2
    assert f"tests/data/check/{case}:{where}: error[GK502]: " in result.stderr
    assert words in result.stderr
    assert "^" in result.stderr and "Traceback" not in result.stderr


def test_unknown_name_in_a_property_flag_points_at_it() -> None:
    result = run_gkdsl("check", "specs/goalkeeper.gk", "--never", "BallInGoall")
    assert result.returncode == 2
    assert "error[GK101]: no predicate or place named 'BallInGoall'" in result.stderr
    lines = result.stderr.splitlines()
    caret = next(line for line in lines if "^" in line)
    source = lines[lines.index(caret) - 1]
    start = caret.index("^")
    assert source[start:start + len("BallInGoall")] == "BallInGoall"


def test_the_pipe_file_checks_like_the_spec(tmp_path: Path) -> None:
    """A net edited in PIPE is checked as PIPE reads it: same graph as the spec's."""
    assert run_gkdsl("compile", "specs/goalkeeper.gk", "--root", "LeaveGoal", "-o", tmp_path,
                     "--format", "pipe").returncode == 0
    from_pipe = run_gkdsl("check", tmp_path / "goalkeeper.LeaveGoal.pipe.xml", "--format", "json")
    from_spec = run_gkdsl("check", "specs/goalkeeper.gk", "--root", "LeaveGoal", "--format",
                          "json")
    a, b = json.loads(from_pipe.stdout), json.loads(from_spec.stdout)
    for key in ("states", "edges", "tangible", "vanishing", "dead_transitions", "live"):
        assert a[key] == b[key], key


def test_a_missing_target_is_pointed_at_on_the_command_line() -> None:
    result = run_gkdsl("check", "nothere.pnml")
    assert result.returncode == 2
    lines = result.stderr.splitlines()
    assert lines[0].startswith("<command line>:1:13: error[GK001]: no such file: nothere.pnml")
    assert lines[1].endswith("gkdsl check nothere.pnml")
    assert lines[2].strip() == "^" * len("nothere.pnml")


def test_no_command_says_where_help_is() -> None:
    result = run_gkdsl()
    assert result.returncode == 2
    assert "error[GK004]" in result.stderr and "`gkdsl --help`" in result.stderr


def test_a_timeless_trap_is_reported_and_fails_the_check() -> None:
    result = run_gkdsl("check", CHECK / "timeless.gk", "--format", "json")
    assert result.returncode == 1
    report = json.loads(result.stdout)
    (trap,) = report["timeless_traps"]
    assert trap["looping"] == ["T.start.Mv", "T.stop.Mv"]
    assert trap["trace"] == ["T.start.Mv", "Mv.B"]
    text = run_gkdsl("check", CHECK / "timeless.gk").stdout
    assert "TIMELESS TRAPS: 1" in text
    # plain P/T firing has no precedence, so no trap either
    assert run_gkdsl("check", CHECK / "timeless.gk", "--semantics", "pt").returncode == 0


def test_writing_onto_a_directory_is_a_positioned_error(tmp_path: Path) -> None:
    result = run_gkdsl("check", "specs/goalkeeper.gk", "--root", "LeaveGoal", "--junit", tmp_path)
    assert result.returncode == 2
    assert "error[GK001]" in result.stderr and "it is a directory" in result.stderr
