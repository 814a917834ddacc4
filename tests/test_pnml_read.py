"""The PNML reader: both dialects, the MCC files as published, and every kind of bad input."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gkdsl.net.model import Kind, Layer, Net, Server
from gkdsl.net.pnml.read import read_pnml
from gkdsl.source.diagnostics import GkError

DATA = Path(__file__).parent / "data"
REFERENCE_MCC = Path("/work/shared/reference/mcc")
MCC = DATA / "mcc" if (DATA / "mcc" / "expected.csv").exists() else REFERENCE_MCC
ISO = 'xmlns="http://www.pnml.org/version-2009/grammar/pnml"'
PT = 'type="http://www.pnml.org/version-2009/grammar/ptnet"'


def write(tmp_path: Path, text: str, name: str = "net.pnml") -> Path:
    path = tmp_path / name
    path.write_text(text.lstrip("\n"), encoding="utf-8")
    return path


def iso(body: str) -> str:
    """An ISO file; the body starts on line 4."""
    head = f'<?xml version="1.0"?>\n<pnml {ISO}>\n<net id="n" {PT}><page id="pg">\n'
    return f"{head}{body}\n</page></net></pnml>\n"


def pipe(body: str) -> str:
    """A PIPE file; the body starts on line 4."""
    return f'<?xml version="1.0"?>\n<pnml>\n<net id="n" type="P/T net">\n{body}\n</net></pnml>\n'


def failure(path: Path) -> tuple[str, int | None, str]:
    with pytest.raises(GkError) as info:
        read_pnml(path)
    (diagnostic,) = info.value.diagnostics
    line = diagnostic.span.line if diagnostic.span else None
    return diagnostic.code, line, diagnostic.message


# -- the Model Checking Contest files ------------------------------------------


def mcc_files() -> list[Path]:
    return sorted(MCC.glob("*.pnml"))


@pytest.mark.parametrize("path", mcc_files(), ids=lambda p: p.stem)
def test_every_mcc_file_reads(path: Path) -> None:
    net = read_pnml(path)
    assert net.name == path.stem
    assert 10 <= len(net.places) <= 100 and 8 <= len(net.transitions) <= 200
    assert all(t.kind is Kind.EXPONENTIAL and t.rate == 1.0 for t in net.transitions)
    assert all(p.layer is Layer.EXTERNAL for p in net.places)
    assert net.initial_marking.sum() > 0
    # Every arc joins a place and a transition, so the dense views build.
    assert net.pre.shape == (len(net.transitions), len(net.places))


def test_mcc_counts_match_the_nupn_sizes() -> None:
    # The MCC files state their own sizes in a nupn toolspecific block.
    net = read_pnml(MCC / "Dekker-PT-010.pnml")
    assert (len(net.places), len(net.transitions), len(net.arcs)) == (50, 120, 820)
    net = read_pnml(MCC / "ERK-PT-000001.pnml")
    assert (len(net.places), len(net.transitions), len(net.arcs)) == (11, 11, 34)


def test_mcc_node_order_is_document_order() -> None:
    net = read_pnml(MCC / "RobotManipulation-PT-00001.pnml")
    assert [p.id for p in net.places[:4]] == ["initialize", "move", "moved", "off"]
    assert net.place("r_stopped").initial == 2


def test_expected_csv_names_files_that_exist() -> None:
    with (MCC / "expected.csv").open() as f:
        models = [row["model"] for row in csv.DictReader(f)]
    assert all((MCC / f"{m}.pnml").exists() for m in models)


# -- ISO -----------------------------------------------------------------------


def test_iso_nested_pages_positions_and_names(tmp_path: Path) -> None:
    body = """
<place id="p1"><name><text>Ready</text></name><initialMarking><text> 3 </text></initialMarking>
  <graphics><position x="10" y="20.5"/></graphics></place>
<page id="inner">
  <transition id="t1"/>
  <page id="deeper"><place id="p2"/></page>
</page>
<arc id="a1" source="p1" target="t1"><inscription><text>2</text></inscription></arc>
<arc id="a2" source="t1" target="p2"/>
"""
    net = read_pnml(write(tmp_path, iso(body)))
    assert [p.id for p in net.places] == ["p1", "p2"]
    assert net.place("p1").label == "Ready" and net.place("p2").label == "p2"
    assert net.place("p1").initial == 3 and net.place("p1").position == (10.0, 20.5)
    assert net.place("p2").position is None
    t1 = net.transition("t1")
    assert t1.kind is Kind.EXPONENTIAL and t1.rate == 1.0 and t1.server is Server.SINGLE
    assert [(a.source, a.target, a.weight) for a in net.arcs] == [("p1", "t1", 2), ("t1", "p2", 1)]


def test_iso_gkdsl_toolspecific(tmp_path: Path) -> None:
    body = """
<place id="p_ball"><name><text>BallInGoal</text></name>
  <toolspecific tool="gkdsl" version="1"><label>BallInGoal.true</label>
    <layer>environment</layer><origin>predicate BallInGoal</origin></toolspecific></place>
<place id="p_idle"/>
<transition id="t_kick"><toolspecific tool="gkdsl" version="1"><kind>immediate</kind>
  <rate>0.25</rate><priority>3</priority><server>single</server><layer>coordinator</layer>
  </toolspecific></transition>
<transition id="t_move"><toolspecific tool="gkdsl" version="1"><kind>exponential</kind>
  <rate>2.5</rate><server>infinite</server></toolspecific>
  <toolspecific tool="other"><kind>nonsense</kind></toolspecific></transition>
<arc id="a1" source="p_ball" target="t_kick"><toolspecific tool="gkdsl" version="1"><inhibitor/>
  </toolspecific></arc>
<arc id="a2" source="p_idle" target="t_move"/>
"""
    net = read_pnml(write(tmp_path, iso(body)))
    ball = net.place("p_ball")
    assert ball.label == "BallInGoal.true" and ball.layer is Layer.ENVIRONMENT
    assert ball.origin is not None and ball.origin.text == "predicate BallInGoal"
    kick = net.transition("t_kick")
    assert (kick.kind, kick.rate, kick.priority, kick.layer) == (
        Kind.IMMEDIATE,
        0.25,
        3,
        Layer.COORDINATOR,
    )
    move = net.transition("t_move")
    assert (move.kind, move.rate, move.server) == (Kind.EXPONENTIAL, 2.5, Server.INFINITE)
    assert net.arcs[0].inhibitor and not net.arcs[1].inhibitor
    assert net.inhibit[0, 0] == 1 and net.pre[0, 0] == 0


def test_iso_reference_nodes(tmp_path: Path) -> None:
    body = """
<page id="a"><place id="p"><initialMarking><text>1</text></initialMarking></place></page>
<page id="b"><referencePlace id="rp" ref="p"/><transition id="t"/>
  <arc id="x" source="rp" target="t"/></page>
"""
    net = read_pnml(write(tmp_path, iso(body)))
    assert [(a.source, a.target) for a in net.arcs] == [("p", "t")]


def test_iso_without_namespace_but_with_pages(tmp_path: Path) -> None:
    text = (
        '<pnml><net id="n"><page id="g"><place id="p"><initialMarking><text>2</text>'
        "</initialMarking></place></page></net></pnml>"
    )
    net = read_pnml(write(tmp_path, text))
    assert net.place("p").initial == 2


# -- PIPE ----------------------------------------------------------------------


def test_pipe_minimal_example() -> None:
    net = read_pnml(DATA / "pipe" / "minimal.xml")
    assert net.name == "demo"
    assert [(p.id, p.initial, p.position) for p in net.places] == [
        ("Idle", 1, (100.0, 100.0)),
        ("Busy", 0, (300.0, 100.0)),
    ]
    start, finish = net.transitions
    assert (start.id, start.kind, start.rate) == ("start", Kind.EXPONENTIAL, 1.0)
    assert (finish.id, finish.kind, finish.rate) == ("finish", Kind.EXPONENTIAL, 2.0)
    assert all(t.server is Server.SINGLE and t.priority == 1 for t in net.transitions)
    assert [(a.source, a.target, a.weight) for a in net.arcs] == [
        ("Idle", "start", 1),
        ("start", "Busy", 1),
        ("Busy", "finish", 1),
        ("finish", "Idle", 1),
    ]
    assert dict(net.meta)["dialect"] == "pipe"


PIPE_BODY = """
<place id="P0"><name><value>Waiting robots</value></name>
  <initialMarking><value>3</value></initialMarking></place>
<place id="P1"><initialMarking><value>Default,0</value></initialMarking></place>
<transition id="T0"><rate><value>{rate}</value></rate>
  <timed><value>true</value></timed></transition>
<transition id="T1"><rate><value>0.3</value></rate><timed><value>false</value></timed>
  <priority><value>2</value></priority></transition>
<transition id="T2"><rate><value>0.7</value></rate></transition>
<arc id="a0" source="P0" target="T0"><inscription><value>Default,1</value></inscription></arc>
<arc id="a1" source="T0" target="P1"><inscription><value>1</value></inscription></arc>
<arc id="a2" source="P1" target="T1"><inscription><value>Default,1</value></inscription></arc>
<arc id="a3" source="P1" target="T2"><inscription><value>Default,2</value></inscription>
  <type value="inhibitor"/></arc>
"""


def test_pipe_immediate_weights_and_missing_timed(tmp_path: Path) -> None:
    net = read_pnml(write(tmp_path, pipe(PIPE_BODY.format(rate="4.0"))))
    assert net.place("P0").label == "Waiting robots" and net.place("P1").label == "P1"
    assert net.place("P0").initial == 3 and net.place("P0").position is None
    t0, t1, t2 = net.transitions
    assert (t0.kind, t0.rate, t0.server) == (Kind.EXPONENTIAL, 4.0, Server.SINGLE)
    assert (t1.kind, t1.rate, t1.priority) == (Kind.IMMEDIATE, 0.3, 2)
    assert (t2.kind, t2.rate) == (Kind.IMMEDIATE, 0.7)  # no <timed>: immediate, as in PIPE
    assert net.arcs[3].inhibitor and net.arcs[3].weight == 2


@pytest.mark.parametrize("expression", ["#(P0)*1.5", "1.5*#(P0)", " #( P0 ) * 1.5 "])
def test_pipe_marking_dependent_rate_is_infinite_server(tmp_path: Path, expression: str) -> None:
    net = read_pnml(write(tmp_path, pipe(PIPE_BODY.format(rate=expression))))
    t0 = net.transition("T0")
    assert (t0.rate, t0.server) == (1.5, Server.INFINITE)


def test_pipe_infinite_server_flag_and_rate_parameter(tmp_path: Path) -> None:
    body = """
<definition defType="real" expression="0.5" id="slow" name="slow" type="real"/>
<place id="P"/>
<transition id="T"><rate><value>slow</value></rate><timed><value>true</value></timed>
  <infiniteServer><value>true</value></infiniteServer></transition>
"""
    t = read_pnml(write(tmp_path, pipe(body))).transition("T")
    assert (t.rate, t.server) == (0.5, Server.INFINITE)


# -- bad input -------------------------------------------------------------------


def test_missing_file_is_gk001(tmp_path: Path) -> None:
    assert failure(tmp_path / "absent.pnml")[:2] == ("GK001", None)
    assert failure(tmp_path)[0] == "GK001"  # a directory


@pytest.mark.parametrize(
    ("text", "line", "words"),
    [
        ("", 1, "not well-formed"),
        ("just text\n", 1, "not well-formed"),
        ("<pnml>\n<net id='n'>\n<place id='p'>\n</net></pnml>", 4, "mismatched tag"),
        ("<?xml version='1.0'?>\n<html/>", 2, "not a PNML file"),
        ("<pnml xmlns='urn:other'>\n<net id='n'/></pnml>", 1, "unknown PNML dialect"),
        ("<pnml/>", 1, "no <net>"),
        (
            "<!DOCTYPE pnml [<!ENTITY a 'aaaa'>]>\n<pnml><net id='n'/></pnml>",
            1,
            "entity",
        ),
    ],
)
def test_not_pnml(tmp_path: Path, text: str, line: int, words: str) -> None:
    code, at, message = failure(write(tmp_path, text))
    assert (code, at) == ("GK502", line) and words in message


ISO_CASES = [
    ('<place id="p">\n<initialMarking><text>-2</text></initialMarking></place>', 5, "negative"),
    ('<place id="p">\n<initialMarking><text>1.5</text></initialMarking></place>', 5, "integer"),
    ('<place id="p"><initialMarking>\n<value>1</value></initialMarking></place>', 4, "<text>"),
    ('<place id="p"/>\n<place id="p"/>', 5, "duplicate id 'p' (first used on line 4)"),
    ("<place/>", 4, "no id"),
    ('<place id="p"/><transition id="t"/>\n<arc id="a" source="p" target="q"/>', 5, "'q'"),
    ('<place id="p"/><transition id="t"/>\n<arc id="a" source="p"/>', 5, "no target"),
    ('<place id="p"/><place id="q"/>\n<arc id="a" source="p" target="q"/>', 5, "two places"),
    (
        '<place id="p"/><transition id="t"/>\n<arc id="a" source="p" target="t">'
        "<inscription>\n<text>two</text></inscription></arc>",
        6,
        "arc weight is not an integer",
    ),
    (
        '<place id="p"/><transition id="t"/>\n<arc id="a" source="p" target="t">'
        "<inscription><text>0</text></inscription></arc>",
        5,
        "at least 1",
    ),
    (
        '<transition id="t"><toolspecific tool="gkdsl" version="1">\n<rate>fast</rate>'
        "</toolspecific></transition>",
        5,
        "rate is not a number",
    ),
    (
        '<transition id="t"><toolspecific tool="gkdsl" version="1">\n<rate>nan</rate>'
        "</toolspecific></transition>",
        5,
        "not a number",
    ),
    (
        '<transition id="t"><toolspecific tool="gkdsl" version="1">\n<rate>-1</rate>'
        "</toolspecific></transition>",
        5,
        "positive",
    ),
    (
        '<transition id="t"><toolspecific tool="gkdsl" version="1">\n<kind>timed</kind>'
        "</toolspecific></transition>",
        5,
        "kind must be immediate or exponential",
    ),
    (
        '<place id="p"><toolspecific tool="gkdsl" version="1">\n<layer>robot</layer>'
        "</toolspecific></place>",
        5,
        "unknown layer",
    ),
    ('<place id="p">\n<toolspecific tool="gkdsl" version="7"/></place>', 5, "version"),
    ('<place id="p"><graphics>\n<position x="a" y="1"/></graphics></place>', 5, "position x"),
    ('<page id="q">\n<referencePlace id="r" ref="nowhere"/></page>', 5, "unknown node"),
    (
        '<place id="p"/><transition id="t"/>\n<arc id="a" source="t" target="p">'
        '<toolspecific tool="gkdsl" version="1"><inhibitor/></toolspecific></arc>',
        5,
        "inhibitor",
    ),
]


@pytest.mark.parametrize(("body", "line", "words"), ISO_CASES)
def test_bad_iso(tmp_path: Path, body: str, line: int, words: str) -> None:
    code, at, message = failure(write(tmp_path, iso(body)))
    assert (code, at) == ("GK502", line), message
    assert words in message


def test_iso_net_type_must_be_pt(tmp_path: Path) -> None:
    text = (
        f'<pnml {ISO}>\n<net id="n" type="http://www.pnml.org/version-2009/grammar/symmetricnet">'
    )
    code, at, message = failure(write(tmp_path, text + "</net></pnml>"))
    assert (code, at) == ("GK502", 2) and "P/T nets" in message


PIPE_CASES = [
    (
        '<place id="P">\n<initialMarking><value>Default,-1</value></initialMarking></place>',
        5,
        "negative",
    ),
    ('<place id="P"><initialMarking>\n<text>1</text></initialMarking></place>', 4, "<value>"),
    ('<place id="P">\n<initialMarking><value>Red,1</value></initialMarking></place>', 5, "Red"),
    ('<transition id="T"/>\n<transition id="T"/>', 5, "duplicate id 'T'"),
    ('<transition id="T">\n<timed><value>yes</value></timed></transition>', 5, "'true' or 'false'"),
    ('<transition id="T">\n<rate><value>quick</value></rate></transition>', 5, "not supported"),
    (
        '<transition id="T"><timed><value>true</value></timed>\n<rate><value>'
        "#(P)*2+1</value></rate></transition>",
        5,
        "not supported",
    ),
    (
        '<place id="P"/><place id="Q"/><transition id="T"><timed><value>true</value></timed>\n'
        "<rate><value>#(P)*2</value></rate></transition>\n"
        '<arc id="a" source="P" target="T"/><arc id="b" source="Q" target="T"/>',
        5,
        "single input place",
    ),
    (
        '<place id="P"/><transition id="T">\n<rate><value>#(P)*2</value></rate></transition>'
        '<arc id="a" source="P" target="T"/>',
        5,
        "immediate",
    ),
    (
        '<place id="P"/><transition id="T"/>\n<arc id="a" source="P" target="T">'
        '<inscription><value>Default,1</value></inscription><type value="reset"/></arc>',
        5,
        "arc type 'reset'",
    ),
    ('<place id="P"/><transition id="T"/>\n<arc id="a" source="P" target="X"/>', 5, "'X'"),
    ('<transition id="T">\n<rate><value>0</value></rate></transition>', 5, "positive"),
]


@pytest.mark.parametrize(("body", "line", "words"), PIPE_CASES)
def test_bad_pipe(tmp_path: Path, body: str, line: int, words: str) -> None:
    code, at, message = failure(write(tmp_path, pipe(body)))
    assert (code, at) == ("GK502", line), message
    assert words in message


def test_span_covers_the_start_tag(tmp_path: Path) -> None:
    path = write(tmp_path, iso('  <place id="p"/>\n  <place id="p" />'))
    with pytest.raises(GkError) as info:
        read_pnml(path)
    span = info.value.diagnostics[0].span
    assert span is not None and str(path) == span.file
    assert (span.line, span.column, span.end_line, span.end_column) == (5, 3, 5, 19)  # half-open


def test_net_is_deterministic(tmp_path: Path) -> None:
    path = MCC / "TokenRing-PT-005.pnml"
    first: Net = read_pnml(path)
    assert read_pnml(str(path)) == first


@settings(
    max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(st.data())
def test_mangled_files_give_diagnostics_not_tracebacks(tmp_path: Path, data: st.DataObject) -> None:
    original = (DATA / "pipe" / "minimal.xml").read_bytes()
    if data.draw(st.booleans()):
        original = write(tmp_path, iso(ISO_CASES[0][0] + ISO_CASES[-1][0])).read_bytes()
    start = data.draw(st.integers(0, len(original)))
    end = data.draw(st.integers(start, min(len(original), start + 40)))
    junk = data.draw(st.sampled_from([b"", b"<", b">", b'"', b"-", b"x", b"1.5", b"&", b"/>"]))
    path = tmp_path / "mangled.pnml"
    path.write_bytes(original[:start] + junk + original[end:])
    try:
        read_pnml(path)
    except GkError as exc:
        assert exc.diagnostics[0].code == "GK502"
