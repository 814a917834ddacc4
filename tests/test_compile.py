"""The compile rules, pinned: golden nets for each construct, the goalkeeper
spec against Table 1, layout spacing, determinism and the P-invariants."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest
from util import DATA, ROOT, run_gkdsl

from gkdsl.compile.emit import Format, render
from gkdsl.compile.layout.engine import layout
from gkdsl.compile.pipeline import compile_spec
from gkdsl.language import ir
from gkdsl.net.model import Kind, Layer, Net

GOLDEN = DATA / "golden"
GOALKEEPER = ROOT / "specs" / "goalkeeper.gk"


def _rel(path: Path) -> str:
    return str(path.relative_to(ROOT))


@pytest.mark.parametrize("case", sorted(GOLDEN.glob("*.gk")), ids=lambda p: p.stem)
def test_golden_pnml(case: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Each construct compiles to exactly the net in its .pnml golden file.

    To accept a deliberate change: gkdsl compile tests/data/golden/X.gk
    -o tests/data/golden --format pnml (from the repository root).
    """
    monkeypatch.chdir(ROOT)
    net = compile_spec(_rel(case)).net
    assert net is not None
    expected = case.with_suffix(".pnml").read_text(encoding="utf-8")
    assert render(net, Format.PNML) == expected


def _arcs(net: Net, transition: str) -> tuple[set[str], set[str]]:
    ins = {a.source for a in net.arcs if a.target == transition}
    outs = {a.target for a in net.arcs if a.source == transition}
    return ins, outs


def test_literal_read_is_a_test_arc_and_effect_moves_the_token(monkeypatch: pytest.MonkeyPatch
                                                               ) -> None:
    monkeypatch.chdir(ROOT)
    net = compile_spec(_rel(GOLDEN / "event.gk")).net
    assert net is not None
    ins, outs = _arcs(net, "SwitchOn")
    assert ins == {"Door", "NOT_Light"}
    assert outs == {"Door", "Light"}
    t = net.transition("SwitchOn")
    assert t.kind is Kind.EXPONENTIAL and t.rate == 2.5
    assert t.origin is not None and t.origin.span is not None
    assert (t.origin.span.line, t.origin.span.column) == (3, 7)


def test_exclusive_member_effect_splits_by_current_member(monkeypatch: pytest.MonkeyPatch
                                                          ) -> None:
    monkeypatch.chdir(ROOT)
    net = compile_spec(_rel(GOLDEN / "exclusive.gk")).net
    assert net is not None
    jumps = sorted(t.id for t in net.transitions if t.label.startswith("Jump"))
    assert jumps == ["Jump.from_Left", "Jump.from_Right"]
    assert _arcs(net, "Jump.from_Left") == ({"Left", "NOT_Middle"}, {"NOT_Left", "Middle"})
    # the condition names the member that holds: no split
    assert _arcs(net, "StepRight") == ({"Middle", "NOT_Right"}, {"NOT_Middle", "Right"})


def test_choice_point_is_conflicting_immediate_transitions(monkeypatch: pytest.MonkeyPatch
                                                           ) -> None:
    monkeypatch.chdir(ROOT)
    net = compile_spec(_rel(GOLDEN / "choice.gk")).net
    assert net is not None
    options = [t for t in net.transitions if ".AorB." in t.label]
    assert [(t.label, t.kind, t.rate, t.decision) for t in options] == [
        ("Pick.AorB.first", Kind.IMMEDIATE, 0.25, ("AorB", "first")),
        ("Pick.AorB.second", Kind.IMMEDIATE, 0.75, ("AorB", "second"))]
    # both take the token of the same control place: they conflict
    inputs = [_arcs(net, t.id)[0] for t in options]
    assert inputs[0] == inputs[1] == {"Pick.begin"}


def test_subtask_is_expanded_once_per_call(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    net = compile_spec(_rel(GOLDEN / "subtask.gk")).net
    assert net is not None
    calls = [t.label for t in net.transitions if ".call." in t.label]
    assert calls == ["Day.call.Rest", "Day.call.Rest#2"]
    assert [p.label for p in net.places if p.label.startswith("task.")] == ["task.Day",
                                                                            "task.Rest"]


# -- the goalkeeper -----------------------------------------------------------
TABLE_1 = {  # Gholami & Sadeghi Bigham (2018), Table 1: running-conditions, desired-effects
    "StopGK": ((), ("GKStopped",)),
    "Go2HomePosition": (("not GKInPosition",), ("GKInPosition",)),
    "DefendOnGoalLine": (("GKSeeBall", "GKInPosition"), ("GKInGoal", "BallStopped")),
    "GoTowardsTheBall": (("GKSeeBall",), ("GKClose2Ball",)),
    "CloseTheShotAngle": (("GKSeeBall",), ("GKClose2Ball", "BallStopped")),
    "CatchBall": (("GKSeeBall", "GKClose2Ball"), ("GKHasBall",)),
    "KickBall": (("GKSeeBall", "GKHasBall"), ("not GKHasBall",)),
}
TASKS = {"GKStop", "GKDefend", "LeaveGoal", "BallInterception", "DistributeBall2Teammates",
         "GKTask"}


@pytest.fixture(scope="module")
def goalkeeper() -> ir.Spec:
    spec = compile_spec(GOALKEEPER).spec
    assert spec is not None
    return spec


def test_table_1_verbatim(goalkeeper: ir.Spec) -> None:
    got = {a.name: (tuple(map(str, a.running)), tuple(map(str, a.desired)))
           for a in goalkeeper.actions}
    assert got == TABLE_1


def test_six_tasks_and_both_base_tasks_compile_as_roots(goalkeeper: ir.Spec) -> None:
    assert {t.name for t in goalkeeper.tasks} == TASKS
    for root in ("LeaveGoal", "BallInterception"):
        unit = compile_spec(GOALKEEPER, root=root)
        assert unit.net is not None and unit.layers is not None
        assert unit.net.place_by_label(f"task.{root}") is not None
        assert unit.net.place_by_label(f"task.{root}").initial == 1  # type: ignore[union-attr]


def test_full_net_shows_predicates_actions_and_tasks_by_name(goalkeeper: ir.Spec) -> None:
    net = compile_spec(GOALKEEPER).net
    assert net is not None
    labels = {p.label for p in net.places}
    for p in goalkeeper.predicates:
        assert {f"predicate.{p.name}", f"predicate.NOT_{p.name}"} <= labels
    assert {f"action.{a}" for a in TABLE_1} <= labels
    assert {f"task.{t}" for t in TASKS} <= labels


def _p_invariant_holds(net: Net, place_ids: list[str], total: int) -> bool:
    y = np.zeros(len(net.places), dtype=np.int64)
    for pid in place_ids:
        y[net.place_index[pid]] = 1
    return bool((net.incidence @ y == 0).all()) and int(y @ net.initial_marking) == total


@pytest.mark.parametrize("root", [None, "LeaveGoal", "BallInterception"])
def test_predicate_pairs_and_groups_are_p_invariants(goalkeeper: ir.Spec,
                                                     root: str | None) -> None:
    unit = compile_spec(GOALKEEPER, root=root)
    net = unit.net
    assert net is not None
    for p in goalkeeper.predicates:
        assert _p_invariant_holds(net, [p.name, f"NOT_{p.name}"], 1), p.name
    for g in goalkeeper.groups:
        assert _p_invariant_holds(net, list(g.members), 1), g.name


# -- layout -------------------------------------------------------------------
MIN_SPACING = 40.0  # PIPE draws places 30 px wide and transitions 30 px tall


def _too_close(net: Net) -> list[tuple[str, str, float]]:
    nodes = [(n.id, n.position) for n in (*net.places, *net.transitions)]
    bad = []
    for (a, pa), (b, pb) in itertools.combinations(nodes, 2):
        assert pa is not None and pb is not None
        d = math.dist(pa, pb)
        if d < MIN_SPACING:
            bad.append((a, b, d))
    return bad


@pytest.mark.parametrize("root", [None, "LeaveGoal", "BallInterception"])
def test_no_two_nodes_overlap(root: str | None) -> None:
    unit = compile_spec(GOALKEEPER, root=root)
    assert unit.net is not None and unit.layers is not None
    for net in (unit.net, *(layout(n) for n in unit.layers.all())):
        assert _too_close(net) == []
        assert all(n.position is not None and n.position[0] >= 0 and n.position[1] >= 0
                   for n in (*net.places, *net.transitions))


def test_layers_stand_apart_left_to_right() -> None:
    """Bands: environment (predicates, events), executor (effects), coordinator (the
    plan, with the action places it starts)."""
    net = compile_spec(GOALKEEPER).net
    assert net is not None
    def xs(layer: Layer) -> list[float]:
        return [n.position[0] for n in (*net.places, *net.transitions)  # type: ignore[index]
                if n.layer is layer and not n.label.startswith("action.")]
    env, executor = xs(Layer.ENVIRONMENT), xs(Layer.EXECUTOR)
    assert max(env) < min(executor) and max(executor) < min(xs(Layer.COORDINATOR))
    actions = [p.position[0] for p in net.places if p.label.startswith("action.")]  # type: ignore[index]
    assert min(actions) > max(executor)


# -- determinism and atomic output -------------------------------------------
def test_output_is_byte_identical_across_processes(tmp_path: Path) -> None:
    """Different hash seeds, same bytes: nothing depends on set or dict order."""
    for run in ("a", "b"):
        result = run_gkdsl("compile", "specs/goalkeeper.gk", "-o", tmp_path / run,
                           "--format", "pipe,pnml,dot", "--layers")
        assert result.returncode == 0, result.stderr
    names = sorted(p.name for p in (tmp_path / "a").iterdir())
    assert len(names) == 12
    for name in names:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()


def test_python_dash_m_and_console_script_agree(tmp_path: Path) -> None:
    result = run_gkdsl("compile", "specs/goalkeeper.gk", "-o", tmp_path, "--format", "dot")
    assert result.returncode == 0
    assert result.stdout.strip() == str(tmp_path / "goalkeeper.dot")


def test_outputs_get_the_usual_file_mode(tmp_path: Path) -> None:
    """Written through a temporary file, but not left 0600 as mkstemp makes it."""
    import os

    umask = os.umask(0)
    os.umask(umask)
    result = run_gkdsl("compile", "specs/goalkeeper.gk", "-o", tmp_path, "--format", "pnml")
    assert result.returncode == 0
    mode = (tmp_path / "goalkeeper.pnml").stat().st_mode & 0o777
    assert mode == 0o666 & ~umask


def test_a_very_deep_task_chain_is_a_diagnostic(tmp_path: Path) -> None:
    lines = ["predicate A", "action Go { effects A rate 1 }"]
    lines += [f"task T{i} {{ do T{i + 1} }}" for i in range(400)]
    lines += ["task T400 { do Go }", "root T0"]
    (tmp_path / "deep.gk").write_text("\n".join(lines) + "\n", encoding="utf-8")
    result = run_gkdsl("compile", "deep.gk", "-o", "out", cwd=tmp_path)
    assert result.returncode == 2
    assert "error[GK007]" in result.stderr and "Traceback" not in result.stderr
    assert not (tmp_path / "out").exists()


def test_root_flag_replaces_a_bad_spec_root(tmp_path: Path) -> None:
    (tmp_path / "r.gk").write_text("predicate A\naction Go { effects A rate 1 }\n"
                                   "task T { do Go }\nroot Nope\n", encoding="utf-8")
    plain = run_gkdsl("compile", "r.gk", "-o", "out", cwd=tmp_path)
    assert plain.returncode == 2 and "r.gk:4:6: error[GK104]" in plain.stderr
    given = run_gkdsl("compile", "r.gk", "--root", "T", "-o", "out", cwd=tmp_path)
    assert given.returncode == 0, given.stderr
    assert "r.gk:4:6: warning[GK905]: root 'Nope' is not a declared task" in given.stderr
    assert (tmp_path / "out" / "r.T.pnml").exists()


def test_until_or_stops_on_either_and_loops_only_when_neither(
        monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    net = compile_spec(_rel(GOLDEN / "until_or.gk")).net
    assert net is not None
    stops = [t for t in net.transitions if ".stop.Catch" in t.label]
    assert [sorted(_arcs(net, t.id)[0]) for t in stops] == [
        ["Held", "Keeper.Catch.running", "action.Catch"],
        ["Keeper.Catch.running", "NOT_Close", "action.Catch"]]
    exits = [sorted(_arcs(net, t.id)[0]) for t in net.transitions if ".loop.exit" in t.label]
    assert exits == [["Held", "Keeper.loop"], ["Keeper.loop", "Late"]]
    again = [sorted(_arcs(net, t.id)[0]) for t in net.transitions if ".loop.again" in t.label]
    assert again == [["Keeper.loop", "NOT_Held", "NOT_Late"]]


def test_a_group_effect_naming_a_member_that_cannot_hold_moves_the_one_that_does(
        tmp_path: Path) -> None:
    """`running A effects B, not C`: C cannot hold (A does), so `not C` holds
    already and the move is A -> B (it was once silently dropped)."""
    (tmp_path / "e.gk").write_text(
        "predicate A = true, B, C\nexclusive G { A, B, C }\n"
        "action Mv { running A effects B, not C rate 1 }\ntask T { do Mv }\nroot T\n",
        encoding="utf-8")
    net = compile_spec(tmp_path / "e.gk").net
    assert net is not None
    assert _arcs(net, "Mv.B") == ({"action.Mv", "A", "NOT_B"}, {"action.Mv", "NOT_A", "B"})


# -- hostile names in the written files ---------------------------------------------

HOSTILE = "a<&\"'>\x1b\x00z\x9b"


def _hostile_net() -> Net:
    from gkdsl.net.model import Arc, Origin, Place, Server, Transition

    p = Place("p" + HOSTILE, "label" + HOSTILE, 2, Layer.COORDINATOR, Origin("o" + HOSTILE),
              (1.5, 2.0), label_offset=(3.0, 4.0))
    t = Transition("t" + HOSTILE, "t" + HOSTILE, Kind.EXPONENTIAL, 0.25, server=Server.INFINITE,
                   position=(95.0, 2.0), decision=("c" + HOSTILE, "o'"))
    arcs = (Arc(p.id, t.id, points=((50.0, 60.0),)), Arc(t.id, p.id, 3, points=((50.0, 90.0),)))
    return Net("n" + HOSTILE, (p,), (t,), arcs)


@pytest.mark.parametrize("fmt", [Format.PIPE, Format.PNML, Format.SVG])
def test_hostile_names_come_out_well_formed(fmt: Format) -> None:
    """<&"' are escaped, and a control byte XML forbids is written out as \\xNN."""
    import xml.etree.ElementTree as ET

    text = render(_hostile_net(), fmt)
    root = ET.fromstring(text)
    seen = {el.text for el in root.iter() if el.text} | \
        {v for el in root.iter() for v in el.attrib.values()}
    shown = "a<&\"'>\\x1b\\x00z\x9b"
    assert ("label" + shown in seen) if fmt is not Format.SVG else ("p" + shown in seen)
    if fmt is Format.PIPE:
        assert f"#(p{shown})*0.25" in seen  # the infinite server's rate names its place
    if fmt is Format.PNML:
        assert "c" + shown in seen and "o'" in seen
        assert any(v.startswith("o" + "a<&\"'>") for v in seen)  # the origin's text
