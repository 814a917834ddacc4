"""The merge of layer nets, on hand-built nets: fusion by label and every GK501 clash.

From a spec, GK501 is reached only through a label collision
(tests/data/errors/gk501_label_clash.gk); the clashes the layers never produce
(a place marked differently in two layers, two rates, two arc weights) are
tested here directly.
"""

from __future__ import annotations

import pytest

from gkdsl.compile.merge import merge
from gkdsl.net.model import Arc, Kind, Layer, Net, Origin, Place, Server, Transition
from gkdsl.source.diagnostics import GkError
from gkdsl.source.span import Span


def span(line: int) -> Span:
    return Span("spec.gk", line, 5, line, 9)


def place(pid: str, label: str, initial: int = 0, line: int = 1,
          layer: Layer = Layer.ENVIRONMENT) -> Place:
    return Place(pid, label, initial, layer, Origin(f"place {label}", span(line)))


def trans(tid: str, label: str, kind: Kind = Kind.EXPONENTIAL, rate: float = 1.0,
          line: int = 1, layer: Layer = Layer.ENVIRONMENT, priority: int = 1,
          server: Server = Server.SINGLE) -> Transition:
    return Transition(tid, label, kind, rate, priority, server, layer,
                      Origin(f"transition {label}", span(line)))


def env_net() -> Net:
    return Net("env", (place("A", "predicate.A", 1, 1), place("NOT_A", "predicate.NOT_A", 0, 1)),
               (trans("E", "E", rate=0.5, line=2),),
               (Arc("A", "E"), Arc("E", "NOT_A")))


def test_equal_labels_fuse_and_ids_stay_unique() -> None:
    other = Net("coord",
                (place("p1", "predicate.A", 1, 3, Layer.COORDINATOR),  # same label: fused
                 place("E", "task.T", 1, 4, Layer.COORDINATOR)),  # id taken by a transition
                (trans("t1", "T.start", Kind.IMMEDIATE, 1.0, 5, Layer.COORDINATOR),),
                (Arc("p1", "t1"), Arc("t1", "p1"), Arc("E", "t1")))
    net = merge([env_net(), other], "full")
    assert [p.label for p in net.places] == ["predicate.A", "predicate.NOT_A", "task.T"]
    assert [t.label for t in net.transitions] == ["E", "T.start"]
    ids = [n.id for n in (*net.places, *net.transitions)]
    assert len(ids) == len(set(ids))
    task = net.place_by_label("task.T")
    assert task is not None and task.id == "E_2"
    # arcs follow the renaming: the coordinator's p1 is the environment's A
    assert set((a.source, a.target) for a in net.arcs) == {
        ("A", "E"), ("E", "NOT_A"), ("A", "t1"), ("t1", "A"), ("E_2", "t1")}
    fused = net.place_by_label("predicate.A")
    assert fused is not None and fused.layer is Layer.ENVIRONMENT


def test_merging_a_net_with_itself_changes_nothing() -> None:
    net = env_net()
    fused = merge([net, net], "full")
    assert (fused.places, fused.transitions, fused.arcs) == (net.places, net.transitions, net.arcs)


def _clash(nets: list[Net]) -> GkError:
    with pytest.raises(GkError) as info:
        merge(nets, "full")
    assert all(d.code == "GK501" for d in info.value.diagnostics)
    return info.value


def test_places_marked_differently_clash() -> None:
    other = Net("exec", (place("A", "predicate.A", 0, 7, Layer.EXECUTOR),), (), ())
    d, = _clash([env_net(), other]).diagnostics
    assert d.message == "cannot merge place 'predicate.A': initial marking 1 vs 0"
    assert d.span == span(7)  # the second one, where it was written
    assert d.notes == ("the other one: spec.gk:1:5",)


@pytest.mark.parametrize(("second", "detail"), [
    (trans("E", "E", Kind.IMMEDIATE, 0.5, 8, Layer.COORDINATOR),
     "exponential in environment, immediate in coordinator"),
    (trans("E", "E", Kind.EXPONENTIAL, 2.0, 8, Layer.EXECUTOR),
     "rate 0.5 in environment, 2 in executor"),
    (trans("E", "E", Kind.EXPONENTIAL, 0.5, 8, Layer.EXECUTOR, priority=2),
     "different priority or server semantics"),
    (trans("E", "E", Kind.EXPONENTIAL, 0.5, 8, Layer.EXECUTOR, server=Server.INFINITE),
     "different priority or server semantics"),
], ids=["kind", "rate", "priority", "server"])
def test_transitions_that_differ_clash(second: Transition, detail: str) -> None:
    d, = _clash([env_net(), Net("other", (), (second,), ())]).diagnostics
    assert d.message == f"cannot merge transition 'E': {detail}"
    assert d.span == span(8)
    assert d.notes == ("the other one: spec.gk:2:5",)


def test_immediate_weights_clash_as_weights() -> None:
    a = Net("a", (), (trans("t", "T.choose", Kind.IMMEDIATE, 0.3, 1),), ())
    b = Net("b", (), (trans("t", "T.choose", Kind.IMMEDIATE, 0.7, 2),), ())
    d, = _clash([a, b]).diagnostics
    assert d.message == "cannot merge transition 'T.choose': weight 0.3 in environment, " \
        "0.7 in environment"


def test_arcs_of_different_weight_clash() -> None:
    other = Net("exec", (place("A", "predicate.A", 1),), (trans("E", "E", rate=0.5),),
                (Arc("A", "E", weight=2),))
    d, = _clash([env_net(), other]).diagnostics
    assert d.message == "cannot merge arc A -> E: different weights or types in two layers"


def test_every_clash_is_reported_at_once() -> None:
    other = Net("exec", (place("A", "predicate.A", 0, 7), place("NOT_A", "predicate.NOT_A", 1, 7)),
                (trans("E", "E", Kind.IMMEDIATE, 0.5, 8),), ())
    assert len(_clash([env_net(), other]).diagnostics) == 3
