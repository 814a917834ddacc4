"""Hypothesis fuzzing beyond the spec grammar: the PNML reader's numeric fields, and
every command's flags.

The properties are the hostile-input promises: the reader returns a net or raises
a positioned GK502 (never another exception, never a count past 2**62 or a rate
past 1e100); a command given any flag value ends in exit 0, 1 or 2 with GK
diagnostics, never an internal error (exit 70) or a traceback. In-process calls
keep this within seconds; the subprocess tests in tests/test_hostile_*.py cover
the real command.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from util import DATA

from gkdsl.cli.main import main
from gkdsl.net.pnml.read import read_pnml
from gkdsl.net.pnml.values import MAX_COUNT, MAX_RATE
from gkdsl.source.diagnostics import GkError

_ISO = ('<?xml version="1.0"?>\n<pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">\n'
        '<net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="pg">\n')

_NUMBERISH = st.one_of(
    st.integers(min_value=-(2**70), max_value=2**70).map(str),
    st.sampled_from(["4611686018427387903", "4611686018427387904", "9223372036854775808",
                     "9" * 5000, "0" * 30 + "7", "-0", "+3", "1e3", "0x10", "1_000", " 5 ",
                     "nan", "inf", "-inf", "1e308", "1e-320", "", "٣", "²", "1.5", ".5"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.text(alphabet="0123456789eE+-. x_", max_size=30),
)
_XML_SAFE = _NUMBERISH.map(lambda s: s.replace("&", "").replace("<", "").replace("]]>", ""))


def _net_text(marking: str, weight: str, priority: str, capacity: str, rate: str) -> str:
    gk = '<toolspecific tool="gkdsl" version="1">{}</toolspecific>'
    return (_ISO + f'<place id="p"><initialMarking><text>{marking}</text></initialMarking>'
            + gk.format(f"<capacity>{capacity}</capacity>") + "</place>"
            + '<transition id="t">'
            + gk.format(f"<kind>exponential</kind><rate>{rate}</rate><priority>{priority}"
                        "</priority>") + "</transition>"
            + f'<arc id="a" source="p" target="t"><inscription><text>{weight}</text>'
            "</inscription></arc>\n</page></net></pnml>\n")


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                  HealthCheck.function_scoped_fixture])
@given(marking=_XML_SAFE, weight=_XML_SAFE, priority=_XML_SAFE, capacity=_XML_SAFE,
       rate=_XML_SAFE)
def test_iso_numeric_fields_read_or_refuse_with_a_position(
        tmp_path: Path, marking: str, weight: str, priority: str, capacity: str,
        rate: str) -> None:
    path = tmp_path / "fuzz.pnml"
    path.write_text(_net_text(marking, weight, priority, capacity, rate), encoding="utf-8")
    try:
        net = read_pnml(path)
    except GkError as exc:
        assert all(d.code == "GK502" and d.span is not None for d in exc.diagnostics)
        assert all(len(d.message) < 400 for d in exc.diagnostics)  # long numbers are cut
        return
    place, transition, arc = net.places[0], net.transitions[0], net.arcs[0]
    assert 0 <= place.initial <= MAX_COUNT and 0 <= place.capacity <= MAX_COUNT
    assert place.capacity == 0 or place.initial <= place.capacity
    assert 1 <= arc.weight <= MAX_COUNT and 0 <= transition.priority <= MAX_COUNT
    assert math.isfinite(transition.rate) and 0 < transition.rate <= MAX_RATE


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                  HealthCheck.function_scoped_fixture])
@given(marking=_XML_SAFE, weight=_XML_SAFE)
def test_pipe_numeric_fields_read_or_refuse_with_a_position(tmp_path: Path, marking: str,
                                                           weight: str) -> None:
    path = tmp_path / "fuzz.xml"
    path.write_text('<?xml version="1.0"?>\n<pnml>\n<net id="n" type="P/T net">\n'
                    f'<place id="p"><initialMarking><value>Default,{marking}</value>'
                    '</initialMarking></place><transition id="t"/>'
                    f'<arc id="a" source="p" target="t"><inscription><value>Default,{weight}'
                    "</value></inscription></arc>\n</net></pnml>\n", encoding="utf-8")
    try:
        net = read_pnml(path)
    except GkError as exc:
        assert all(d.code == "GK502" and d.span is not None for d in exc.diagnostics)
        return
    assert 0 <= net.places[0].initial <= MAX_COUNT and 1 <= net.arcs[0].weight <= MAX_COUNT


# -- flags of every command -------------------------------------------------------
THREE_WAY = DATA / "hostile" / "three_way.gk"
_VALUES = st.one_of(
    st.sampled_from(["", " ", "-1", "0", "1", "2", "-0", "1e308", "nan", "inf", "-inf",
                     "9" * 40, "../x", "/dev/zero", "\x1b[2J", "Saved", "not Saved",
                     "P(ever Saved)", "P(Saved at 1e300)", "X(nope)", ",", "a=b", "Safe=2",
                     "Risky=0.5", "0:1:1e-9", "0:1:0.5", "1 when Saved", "text", "json"]),
    st.integers(min_value=-(2**66), max_value=2**66).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.text(max_size=12).filter(lambda s: "\x00" not in s),
)
# Flags that take a value, per command, with the fixed arguments each run needs; the
# run-size flags are kept small so that a valid draw runs in well under a second.
_COMMANDS = {
    "check": (["--root", "--never", "--always", "--reachable", "--terminal", "--bounded",
               "--max-states", "--set", "--semantics", "--format"], []),
    "analyze": (["--root", "--measure", "--time", "--max-states", "--set", "--format"], []),
    "simulate": (["--root", "--runs", "--seed", "--horizon", "--measure", "--set",
                  "--format"], ["--runs", "20", "--horizon", "5"]),
    "sweep": (["--option", "--weights", "--fix", "--seed", "--horizon", "--measure",
               "--runs"], ["--choice", "How", "--runs", "0", "--weights", "0.5"]),
    "learn": (["--episodes", "--repeats", "--gamma", "--alpha", "--epsilon", "--seed",
               "--temperature", "--max-steps", "--curve-every", "--runs", "--min-weight",
               "--reward", "--goal", "--format"],
              ["--episodes", "20", "--repeats", "1", "--runs", "0"]),
    "compile": (["--root", "--format", "--set"], ["-o", "{out}"]),
    "explain": ([], []),
}
# Values that would make a valid run long: the fuzzing is about refusals.
_SLOW = {"--episodes", "--repeats", "--runs", "--max-steps", "--horizon"}


@pytest.mark.parametrize("command", sorted(_COMMANDS))
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_any_flag_value_is_a_gk_error_or_a_result(tmp_path: Path, command: str,
                                                  capsys: pytest.CaptureFixture[str],
                                                  data: st.DataObject) -> None:
    flags, fixed = _COMMANDS[command]
    argv = [command, *([] if command == "explain" else [str(THREE_WAY)])]
    argv += [a.format(out=tmp_path / "out") for a in fixed]
    if command == "explain":
        argv.append(data.draw(_VALUES, label="code"))
    for flag in data.draw(st.lists(st.sampled_from(flags), max_size=3, unique=True),
                          label="flags") if flags else []:
        value = data.draw(_VALUES, label=flag)
        if flag in _SLOW:
            try:
                if float(value) > 50:
                    continue
            except ValueError:
                pass
        argv += [flag, value] if data.draw(st.booleans()) else [f"{flag}={value}"]
    status = main(argv)
    out, err = capsys.readouterr()
    _assert_a_clean_outcome(status, argv, err)


def _assert_a_clean_outcome(status: int, argv: list[str], err: str) -> None:
    """An exit of 0, 1 or 2, never an internal error or a traceback; 2 with a GK code."""
    assert status in (0, 1, 2), (argv, err)
    assert "internal error" not in err and "Traceback" not in err, (argv, err)
    if status == 2:
        assert "error[GK" in err, (argv, err)


# -- fmt and lsp ---------------------------------------------------------------------
_FILES = st.one_of(_VALUES, st.sampled_from(["/dev/stdin", "/dev/null", "/proc/self/environ",
                                             ".", "..", "copy.gk", "copy.gk/", "missing.gk",
                                             "--check", "-", "--", "\x00"]))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow,
                                                                 HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_fmt_of_any_file_argument_is_a_gk_error_with_a_caret_or_a_result(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
        data: st.DataObject) -> None:
    """Relative names are taken in a scratch folder holding one valid spec, copy.gk."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "copy.gk").write_text(THREE_WAY.read_text(encoding="utf-8"), encoding="utf-8")
    files = data.draw(st.lists(_FILES, min_size=1, max_size=3), label="files")
    argv = ["fmt", *(["--check"] if data.draw(st.booleans(), label="--check") else []), *files]
    status = main(argv)
    out, err = capsys.readouterr()
    _assert_a_clean_outcome(status, argv, err)
    if status == 2:
        assert "^" in err, (argv, err)  # under the argument at fault
    else:
        assert {f for f in files if f != "--check"} <= {"copy.gk"}, (argv, out, err)


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(extra=st.lists(st.one_of(_VALUES.map(lambda v: f"--stdio={v}"), _VALUES,
                                st.just("--stdio")), max_size=2))
def test_lsp_with_any_flag_value_exits_with_a_gk_error_or_at_the_end_of_input(
        extra: list[str]) -> None:
    """stdin is empty (closed at once), so a server that starts must stop by itself."""
    from hostile import assert_clean, run_capped

    result = run_capped("lsp", *extra, timeout=60)
    assert result.returncode in (0, 2), (extra, result.stderr)
    assert_clean(result)
    if result.returncode == 2:
        assert "error[GK" in result.stderr and "^" in result.stderr, (extra, result.stderr)
    else:
        assert set(extra) <= {"--stdio"}, (extra, result.stderr)


@pytest.mark.parametrize("stdin", [b'Content-Length: 5\r\n\r\n{"a":',
                                   b"Content-Length: 2\r\n\r\n[]",
                                   b"Content-Length: 99999999999\r\n\r\nxx",
                                   b"\x1b[2J\x00garbage without headers\r\n\r\n"],
                         ids=["bad-json", "not-an-object", "huge-length", "no-headers"])
def test_lsp_given_garbage_on_stdin_ends_without_a_traceback(tmp_path: Path,
                                                             stdin: bytes) -> None:
    from hostile import assert_clean, run_capped

    (tmp_path / "in").write_bytes(stdin)
    with (tmp_path / "in").open("rb") as given:
        result = run_capped("lsp", "--stdio", stdin=given.fileno(), timeout=60)
    assert result.returncode in (0, 2), result.stderr
    assert_clean(result)
