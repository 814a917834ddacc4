"""Hostile input, class 5: nets and measures that would run for hours.

Unbounded nets with inhibitor arcs or immediate transitions are proved
unbounded (GK505) when the pumping path leaves every tested place unchanged,
and bounded ones with inhibitors still explore to their end; a net with
astronomically many markings stops at once (GK503) before exploring;
P(C at T) and P(C within T) for huge T finish and agree with the long run.
Every run is under a time cap far below what the old behaviour took.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hostile import assert_clean, assert_error, run_capped, spec, strict_json

_ISO = ('<?xml version="1.0"?>\n<pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">\n'
        '<net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="pg">\n')
_GK = '<toolspecific tool="gkdsl" version="1">{}</toolspecific>'
_INHIBITOR = _GK.format("<inhibitor/>")
_IMMEDIATE = _GK.format("<kind>immediate</kind>")


def _iso(folder: Path, body: str) -> Path:
    path = folder / "net.pnml"
    path.write_text(_ISO + body + "\n</page></net></pnml>\n", encoding="utf-8")
    return path


def _place(pid: str, tokens: int | str = 0) -> str:
    return f'<place id="{pid}"><initialMarking><text>{tokens}</text></initialMarking></place>'


def _arc(aid: str, source: str, target: str, weight: int = 1, extra: str = "") -> str:
    inscription = f"<inscription><text>{weight}</text></inscription>" if weight != 1 else ""
    return f'<arc id="{aid}" source="{source}" target="{target}">{inscription}{extra}</arc>'


_PUMP_WITH_INHIBITOR = (_place("c", 1) + _place("p") + _place("q") + '<transition id="t"/>'
                        + _arc("a", "c", "t") + _arc("b", "t", "c") + _arc("d", "t", "p")
                        + _arc("i", "q", "t", extra=_INHIBITOR))
_PUMP_WITH_IMMEDIATE = (_place("a", 1) + _place("b") + _place("p")
                        + f'<transition id="i">{_IMMEDIATE}</transition><transition id="t"/>'
                        + _arc("x", "a", "i") + _arc("y", "i", "b") + _arc("z", "b", "t")
                        + _arc("u", "t", "a") + _arc("v", "t", "p"))
_PUMP_PAST_INHIBITOR_OF_OTHER = (_PUMP_WITH_INHIBITOR + '<transition id="s"/>'
                                 + _arc("j", "p", "s", extra=_INHIBITOR) + _arc("k", "s", "q"))


@pytest.mark.parametrize("body", [_PUMP_WITH_INHIBITOR, _PUMP_WITH_IMMEDIATE,
                                  _PUMP_PAST_INHIBITOR_OF_OTHER],
                         ids=["inhibitor", "immediate", "inhibitor-on-growing-place"])
@pytest.mark.parametrize("semantics", ["gspn", "pt"])
def test_unbounded_net_with_inhibitors_or_immediates_is_proved(tmp_path: Path, body: str,
                                                               semantics: str) -> None:
    unproved = body is _PUMP_PAST_INHIBITOR_OF_OTHER
    limit = ["--max-states", "5000"] if unproved else []
    result = run_capped("check", _iso(tmp_path, body), "--semantics", semantics, *limit,
                        timeout=90)
    if unproved:
        # s is inhibited by p, the growing place: covering is no proof; the limit stops it,
        # and says which path would pump and why that proves nothing
        assert_error(result, "GK503", "state-space limit reached")
        assert ("note: the net may be unbounded: firing [t] adds 1 token(s) to 'p', but it "
                "changes 'p' (tested by an inhibitor arc), so repeating it is no proof"
                in result.stderr), result.stderr
    else:
        assert_error(result, "GK505", "the net is unbounded: place 'p'")
    assert_clean(result)


def test_limit_hint_names_an_immediate_transitions_input(tmp_path: Path) -> None:
    """GSPN: the pump t -> p also feeds w, an input of the immediate transition i (which
    would fire first once x is marked too): covering proves nothing, the hint says why."""
    body = (_place("c", 1) + _place("p") + _place("w") + _place("x")
            + f'<transition id="i">{_IMMEDIATE}</transition><transition id="t"/>'
            + _arc("a", "c", "t") + _arc("b", "t", "c") + _arc("d", "t", "p")
            + _arc("e", "t", "w") + _arc("f", "w", "i") + _arc("g", "x", "i"))
    result = run_capped("check", _iso(tmp_path, body), "--max-states", "3000", timeout=90)
    assert_error(result, "GK503", "state-space limit reached")
    assert "the net may be unbounded" in result.stderr
    assert "'w' (an input of an immediate transition)" in result.stderr, result.stderr


@pytest.mark.parametrize("inhibited", [False, True])
def test_limit_without_a_covering_path_has_no_hint(tmp_path: Path, inhibited: bool) -> None:
    """A bounded ring of 60 tokens (1,891 markings) stopped at 1,000: no marking covers
    another, so there is nothing to hint at, with or without an inhibitor arc."""
    extra = _arc("i", "r", "u1", extra=_INHIBITOR) if inhibited else ""
    body = (_place("p1", 60) + _place("p2") + _place("p3") + _place("r")
            + '<transition id="u1"/><transition id="u2"/><transition id="u3"/>'
            + _arc("a", "p1", "u1") + _arc("b", "u1", "p2") + _arc("c", "p2", "u2")
            + _arc("d", "u2", "p3") + _arc("e", "p3", "u3") + _arc("f", "u3", "p1") + extra)
    result = run_capped("check", _iso(tmp_path, body), "--max-states", "1000")
    assert_error(result, "GK503", "state-space limit reached")
    assert "may be unbounded" not in result.stderr


@pytest.mark.parametrize("limit", [10, 50, 200])
def test_bounded_counter_with_an_inhibitor_is_explored(tmp_path: Path, limit: int) -> None:
    body = (_place("c", 1) + _place("p") + '<transition id="t"/>' + _arc("a", "c", "t")
            + _arc("b", "t", "c") + _arc("d", "t", "p")
            + _arc("i", "p", "t", weight=limit, extra=_INHIBITOR))
    result = run_capped("check", _iso(tmp_path, body), "--format", "json")
    document = strict_json(result.stdout)
    assert isinstance(document, dict) and document["states"] == limit + 1, result.stderr
    assert_clean(result)


@pytest.mark.parametrize("tokens", ["4611686018427387903", "1000000000000", "20000001"])
@pytest.mark.parametrize("command", ["check", "analyze"])
def test_astronomical_state_count_stops_before_exploring(tmp_path: Path, tokens: str,
                                                         command: str) -> None:
    body = (_place("p", tokens) + _place("q") + '<transition id="t"/><transition id="u"/>'
            + _arc("a", "p", "t") + _arc("b", "t", "q") + _arc("c", "q", "u")
            + _arc("d", "u", "p"))
    result = run_capped(command, _iso(tmp_path, body), timeout=60)
    assert_error(result, "GK503", "before exploring")


def test_state_count_within_the_limit_is_explored(tmp_path: Path) -> None:
    body = (_place("p", 500) + _place("q") + '<transition id="t"/>' + _arc("a", "p", "t")
            + _arc("b", "t", "q"))
    result = run_capped("check", _iso(tmp_path, body), "--format", "json")
    document = strict_json(result.stdout)
    assert isinstance(document, dict) and document["states"] == 501


_CHAIN = ["predicate A, B", "event Flip { when not A then A rate 1 }",
          "event Flop { when A then not A rate 2 }", "action Go { effects B rate 1 }",
          "task T { repeat { do Go } until B }", "root T"]


@pytest.mark.parametrize("time", ["1e6", "123456789", "1e15", "1e300"])
def test_huge_times_finish_at_the_long_run(tmp_path: Path, time: str) -> None:
    path = spec(tmp_path, "chain.gk", _CHAIN)
    result = run_capped("analyze", path, "--measure", f"P(A at {time})", "--measure",
                        f"P(A within {time})", "--measure", "P(A)", "--format", "json",
                        timeout=90)
    assert result.returncode == 0, result.stderr
    document = strict_json(result.stdout)
    assert isinstance(document, dict)
    values = document["conditions"]
    assert values[f"P(A at {time})"] == pytest.approx(1 / 3, abs=1e-9)
    assert values["P(A)"] == pytest.approx(1 / 3, abs=1e-9)
    assert values[f"P(A within {time})"] == pytest.approx(1.0, abs=1e-9)
    assert_clean(result)


def test_moderate_time_still_matches_the_closed_form(tmp_path: Path) -> None:
    """P(A at t) from not A: (1 - exp(-3t)) / 3; taken by the dense path past 50,000 steps
    and by expm_multiply below, both must give the closed form."""
    import math

    path = spec(tmp_path, "chain.gk", _CHAIN)
    for t in (0.5, 2.0, 20000.0):
        result = run_capped("analyze", path, "--measure", f"P(A at {t})", "--format", "json")
        assert result.returncode == 0, result.stderr
        document = strict_json(result.stdout)
        assert isinstance(document, dict)
        expected = (1 - math.exp(-3 * t)) / 3
        assert document["conditions"][f"P(A at {t})"] == pytest.approx(expected, abs=1e-9)
