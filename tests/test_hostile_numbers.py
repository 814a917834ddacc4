"""Hostile input, class 4: numbers too large to compute with, and nesting too deep.

Counts (markings, capacities, arc weights, priorities) at or past 2**62 and
100,000-digit numbers in PNML are a positioned GK502; rates, weights and
rewards past 1e100 are refused where they are written (spec: GK301, PNML:
GK502, flags: GK004), because their sums overflow to inf and every probability
becomes NaN; the token game stops with GK503 before an int64 count can wrap;
an initial marking above capacity is a GK502; pages nested past 64 levels are a
GK502 that does not speak of sub-tasks.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hostile import BODY, assert_clean, assert_error, run_capped, spec, strict_json

_ISO = ('<?xml version="1.0"?>\n<pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">\n'
        '<net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="pg">\n')
_GK = '<toolspecific tool="gkdsl" version="1">{}</toolspecific>'


def _iso(folder: Path, body: str, name: str = "net.pnml") -> Path:
    path = folder / name
    path.write_text(_ISO + body + "\n</page></net></pnml>\n", encoding="utf-8")
    return path


def _pipe(folder: Path, body: str) -> Path:
    path = folder / "net.xml"
    path.write_text('<?xml version="1.0"?>\n<pnml>\n<net id="n" type="P/T net">\n'
                    f"{body}\n</net></pnml>\n", encoding="utf-8")
    return path


_HUGE = ["4611686018427387904", "9223372036854775807", "9223372036854775808",
         "18446744073709551616", "9" * 5000, "9" * 100_000, "0" * 50 + "4611686018427387904"]


@pytest.mark.parametrize("value", _HUGE)
@pytest.mark.parametrize("where", ["marking", "weight", "priority", "capacity"])
def test_huge_iso_counts_are_a_positioned_gk502(tmp_path: Path, value: str,
                                                where: str) -> None:
    marking = value if where == "marking" else "1"
    weight = value if where == "weight" else "1"
    priority = value if where == "priority" else "1"
    capacity = value if where == "capacity" else "0"
    body = (f'<place id="p"><initialMarking><text>{marking}</text></initialMarking>'
            + _GK.format(f"<capacity>{capacity}</capacity>") + "</place>\n"
            f'<transition id="t">{_GK.format(f"<priority>{priority}</priority>")}</transition>\n'
            f'<arc id="a" source="p" target="t"><inscription><text>{weight}</text>'
            "</inscription></arc>")
    result = run_capped("check", _iso(tmp_path, body), timeout=60)
    assert_error(result, "GK502", "is too large: gkdsl counts up to 2**62 - 1")
    assert "net.pnml:4:" in result.stderr or "net.pnml:5:" in result.stderr \
        or "net.pnml:6:" in result.stderr
    assert value * 2 not in result.stderr or len(value) < 50  # the number is cut


@pytest.mark.parametrize("value", ["4611686018427387904", "Default,9" + "9" * 30,
                                   "Default,4611686018427387903,Default,1"])
def test_huge_pipe_marking_is_a_positioned_gk502(tmp_path: Path, value: str) -> None:
    body = (f'<place id="p"><initialMarking><value>{value}</value></initialMarking></place>'
            '<transition id="t"/>')
    result = run_capped("check", _pipe(tmp_path, body))
    assert_error(result, "GK502", "too large")
    assert "net.xml:4:" in result.stderr


@pytest.mark.parametrize("rate", ["1e308", "1.7976931348623157e308", "1e101",
                                  "1" + "0" * 400])
@pytest.mark.parametrize("command", ["check", "analyze", "simulate"])
def test_huge_pnml_rate_is_refused(tmp_path: Path, rate: str, command: str) -> None:
    body = ('<place id="p"><initialMarking><text>1</text></initialMarking></place>'
            f'<transition id="t">{_GK.format(f"<kind>exponential</kind><rate>{rate}</rate>")}'
            '</transition><transition id="u"/><arc id="a" source="p" target="t"/>'
            '<arc id="b" source="p" target="u"/>')
    assert_error(run_capped(command, _iso(tmp_path, body)), "GK502", "is too large")


@pytest.mark.parametrize("value", ["1e308", "1.0e101", "1e300"])
@pytest.mark.parametrize("where", ["rate", "weight", "reward", "const"])
@pytest.mark.parametrize("command", ["check", "analyze", "simulate", "learn"])
def test_huge_spec_number_is_a_positioned_gk301(tmp_path: Path, value: str, where: str,
                                                command: str) -> None:
    rate = value if where == "rate" else "1"
    weight = value if where == "weight" else "0.5"
    reward = value if where == "reward" else "100"
    lines = [f"const big = {value if where == 'const' else '2'}",
             "predicate Saved, Goal", "event Score { when not Saved, not Goal then Goal "
             f"rate {rate} }}", "action Safe { effects Saved rate big }",
             "action Risky { effects Saved rate 1 }",
             f"task Defend {{ choose How {{ A weight {weight}: do Safe "
             "B weight 0.5: do Risky } }",
             "root Defend", "terminal Goal", f"reward {reward} when Saved"]
    path = spec(tmp_path, "big.gk", lines)
    result = run_capped(command, path, "--episodes", "10") if command == "learn" \
        else run_capped(command, path)
    assert_error(result, "GK301", "is too large")
    assert "big.gk:" in result.stderr


@pytest.mark.parametrize("args", [["--set", "big=1e308"], ["--set", "big=1e200"]])
def test_huge_set_value_is_refused(tmp_path: Path, args: list[str]) -> None:
    path = spec(tmp_path, "s.gk", ["const big = 1", "predicate A",
                                   "action Go { effects A rate big }", "task T { do Go }",
                                   "root T"])
    result = run_capped("analyze", path, *args)
    assert result.returncode == 2 and "error[GK" in result.stderr
    assert_clean(result)


@pytest.mark.parametrize("value", ["1e308 when Saved", "-1e308 when Saved",
                                   "1e101 when Saved"])
def test_huge_reward_flag_is_refused(tmp_path: Path, value: str) -> None:
    path = spec(tmp_path, "r.gk", ["predicate Saved", "action Go { effects Saved rate 1 }",
                                   "task T { choose C { A weight 1: do Go B weight 1: do Go } }",
                                   "root T", "terminal Saved", "reward 1 when Saved"])
    result = run_capped("learn", path, "--reward", value, "--episodes", "10")
    assert_error(result, "GK004", "up to 1e+100")


def test_large_but_allowed_reward_gives_strict_json(tmp_path: Path) -> None:
    path = spec(tmp_path, "r.gk", ["predicate Saved, Goal",
                                   "event Score { when not Saved, not Goal then Goal rate 1 }",
                                   "action Go { effects Saved rate 1 }",
                                   "task T { choose C { A weight 1: do Go B weight 1: do Go } }",
                                   "root T", "terminal Goal", "reward 1e100 when Saved",
                                   "reward -1e100 when Goal"])
    result = run_capped("learn", path, "--episodes", "200", "--repeats", "1", "--format",
                        "json", "--runs", "50")
    assert result.returncode == 0, result.stderr
    assert isinstance(strict_json(result.stdout), dict)
    assert_clean(result)


@pytest.mark.parametrize("weight", ["4611686018427387903", "2305843009213693952"])
def test_token_game_stops_before_int64_wraps(tmp_path: Path, weight: str) -> None:
    body = ('<place id="p"><initialMarking><text>1</text></initialMarking></place>'
            '<transition id="t"/><arc id="a" source="p" target="t"/>'
            f'<arc id="b" source="t" target="p"><inscription><text>{weight}</text>'
            "</inscription></arc>")
    result = run_capped("simulate", _iso(tmp_path, body), "--runs", "4", "--horizon", "50",
                        "--format", "json")
    assert_error(result, "GK503", "int64 counts would wrap")
    assert "-8" not in result.stdout.replace('"line"', "")  # no wrapped expectation
    assert strict_json(result.stdout)["code"] == "GK503"


@pytest.mark.parametrize(("initial", "capacity"), [("5", "2"), ("2", "1"),
                                                   ("4611686018427387903", "1")])
def test_initial_marking_above_capacity_is_refused(tmp_path: Path, initial: str,
                                                   capacity: str) -> None:
    iso = _iso(tmp_path, f'<place id="p"><initialMarking><text>{initial}</text>'
               f"</initialMarking>{_GK.format(f'<capacity>{capacity}</capacity>')}</place>")
    assert_error(run_capped("check", iso), "GK502", "above the place's capacity")
    pipe = _pipe(tmp_path, f'<place id="p"><initialMarking><value>{initial}</value>'
                 f"</initialMarking><capacity><value>{capacity}</value></capacity></place>")
    assert_error(run_capped("check", pipe), "GK502", "above the place's capacity")


@pytest.mark.parametrize("depth", [65, 1000, 20_000])
def test_pages_nested_too_deep_are_a_pnml_error(tmp_path: Path, depth: int) -> None:
    body = '<page id="x">' * depth + '<place id="p"/>' + "</page>" * depth
    result = run_capped("check", _iso(tmp_path, body), timeout=60)
    assert_error(result, "GK502", "pages nested more than 64 deep")
    assert "sub-task" not in result.stderr


def test_long_line_is_quoted_as_a_window(tmp_path: Path) -> None:
    body = '<place id="p"><initialMarking><text>' + "9" * 100_000 + "</text></initialMarking>"\
        "</place>"
    result = run_capped("check", _iso(tmp_path, body))
    assert_error(result, "GK502", "100,000 characters")
    assert len(result.stderr) < 2000


def test_ordinary_spec_is_unaffected(tmp_path: Path) -> None:
    result = run_capped("analyze", spec(tmp_path, "ok.gk", BODY), "--format", "json")
    assert result.returncode == 0, result.stderr
    assert isinstance(strict_json(result.stdout), dict)
