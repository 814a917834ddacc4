"""Unboundedness: a new marking covering an ancestor on its tree path, and the GK505 it raises.

Where no place bound is proved, a marking that covers an ancestor on its BFS
tree path proves the net unbounded when the path between them can be repeated:
always if firing is monotone, and with inhibitor arcs, capacities or the
immediate-first rule when the path leaves unchanged every place those test (the
places with an inhibitor arc or a capacity, and the inputs of immediate
transitions): then each firing of the repeated path meets the same tests as the
first time, with more tokens only where nothing tests for fewer.
"""

from __future__ import annotations

import numpy as np

from gkdsl.analysis.statespace.index import EMPTY
from gkdsl.analysis.statespace.packing import Layout
from gkdsl.analysis.statespace.paths import path_from_parents
from gkdsl.net.model import Net, Transition
from gkdsl.source.diagnostics import GkError, error

_NARROW = 64  # below this many new states, check covering path by path


def sensitive_places(net: Net, immediate_first: bool) -> np.ndarray:
    """(P,) bool: places whose count a pumping path must leave unchanged."""
    places = np.asarray(net.inhibit.any(axis=0), dtype=bool) if net.transitions else \
        np.zeros(len(net.places), dtype=bool)
    places |= np.array([p.capacity > 0 for p in net.places], dtype=bool)
    immediate = np.array([t.immediate for t in net.transitions], dtype=bool)
    if immediate_first and immediate.any():
        places |= np.asarray(net.pre[immediate].any(axis=0), dtype=bool)
    return places


def _unchanged(mine: np.ndarray, theirs: np.ndarray, fixed: np.ndarray | None) -> np.ndarray:
    if fixed is None:
        return np.ones(mine.shape[0], dtype=bool)
    return np.asarray(~((mine ^ theirs) & fixed[None, :]).any(axis=1), dtype=bool)


def find_pumping(
    layout: Layout, store: np.ndarray, parent: np.ndarray, lo: int, mine: np.ndarray,
    fixed: np.ndarray | None = None,
) -> tuple[int, int] | None:
    """A (state, ancestor) pair where new state ``lo + i`` (packed ``mine[i]``) covers an
    ancestor on its tree path, or None. Then the path between them pumps.

    Markings of distinct states differ, so covering is strict covering. Many new
    states: walk all their paths up together, one ancestor generation per numpy
    step. Few (deep, narrow graphs): list each path and compare it in one step, so
    that the numpy calls do not grow with the depth.
    """
    if mine.shape[0] < _NARROW:
        for i in range(mine.shape[0]):
            found = _on_path(layout, store, parent, lo + i, mine[i : i + 1], fixed)
            if found is not None:
                return found
        return None
    who = np.arange(mine.shape[0])
    anc = parent[lo : lo + mine.shape[0]].astype(np.int64)
    while who.size:
        rows, theirs = np.take(mine, who, axis=0), np.take(store, anc, axis=0)
        above = layout.covers(rows, theirs) & _unchanged(rows, theirs, fixed)
        if above.any():
            i = int(np.argmax(above))
            return lo + int(who[i]), int(anc[i])
        anc = parent[anc].astype(np.int64)
        up = anc != EMPTY
        who, anc = who[up], anc[up]
    return None


def _on_path(
    layout: Layout, store: np.ndarray, parent: np.ndarray, state: int, mine: np.ndarray,
    fixed: np.ndarray | None,
) -> tuple[int, int] | None:
    path: list[int] = []
    a = int(parent[state])
    while a != EMPTY:
        path.append(a)
        a = int(parent[a])
    theirs = np.take(store, path, axis=0)
    rows = np.broadcast_to(mine, theirs.shape)
    above = layout.covers(rows, theirs) & _unchanged(rows, theirs, fixed)
    if above.any():
        return state, path[int(np.argmax(above))]
    return None


def pumping_error(
    net: Net,
    layout: Layout,
    store: np.ndarray,
    parent: np.ndarray,
    parent_t: np.ndarray,
    pair: tuple[int, int],
) -> GkError:
    """GK505 for ``pair`` = (state, covered ancestor), with the firing sequence that pumps."""
    grow, prefix, loop = _covering_path(layout, store, parent, parent_t, pair)
    p = int(np.argmax(grow > 0))
    place = net.places[p]
    lead = _sequence([net.transitions[i].label for i in prefix])
    cycle = _sequence([net.transitions[i].label for i in loop])
    message = (
        f"the net is unbounded: place '{place.label}' can hold arbitrarily many tokens; "
        f"from the initial marking fire {lead}, then {cycle} can repeat forever and adds "
        f"{int(grow[p])} token(s) to '{place.label}' each time"
    )
    notes = [_step_note(n + 1, net.transitions[i]) for n, i in enumerate(prefix + loop)]
    notes.insert(len(prefix), f"the pumping loop starts here ({len(loop)} firing(s))")
    origins = [place.origin] + [net.transitions[i].origin for i in loop]
    span = next((o.span for o in origins if o is not None and o.span is not None), None)
    return error("GK505", message, span, *notes)


def near_pumping_note(
    net: Net,
    layout: Layout,
    store: np.ndarray,
    parent: np.ndarray,
    parent_t: np.ndarray,
    pair: tuple[int, int],
    sensitive: np.ndarray,
) -> str | None:
    """A hint for GK503: ``pair`` covers, but the path between changes a tested place.

    Inhibitor arcs make nets as strong as counter machines, so boundedness is
    undecidable for them in general: a path that adds tokens and could repeat in a
    plain net proves nothing once it changes what an inhibitor arc (or a capacity,
    or the immediate-first rule) tests, since the next round may be disabled.
    """
    grow, prefix, loop = _covering_path(layout, store, parent, parent_t, pair)
    changed = np.flatnonzero((grow != 0) & sensitive)
    if not changed.size or not (grow > 0).any():
        return None
    p = int(np.argmax(grow > 0))
    cycle = _sequence([net.transitions[i].label for i in loop])
    lead = _sequence([net.transitions[i].label for i in prefix])
    tested = ", ".join(f"'{net.places[q].label}' ({_tested_by(net, int(q))})"
                       for q in changed[:3])
    after = f"after {lead}, " if prefix else ""
    return (f"the net may be unbounded: {after}firing {cycle} adds {int(grow[p])} token(s) to "
            f"'{net.places[p].label}', but it changes {tested}, so repeating it is no "
            "proof (with inhibitor arcs boundedness cannot be decided in general)")


def _covering_path(layout: Layout, store: np.ndarray, parent: np.ndarray,
                   parent_t: np.ndarray, pair: tuple[int, int]
                   ) -> tuple[np.ndarray, list[int], list[int]]:
    """For ``pair`` = (state, covered ancestor): the tokens the loop adds to each
    place, the firings from the initial marking to the ancestor, and the loop's."""
    state, ancestor = pair
    both = layout.unpack(store[[state, ancestor]]).astype(np.int64)
    prefix = path_from_parents(parent, parent_t, ancestor)
    loop = path_from_parents(parent, parent_t, state)[len(prefix) :]
    return both[0] - both[1], prefix, loop


def _tested_by(net: Net, place: int) -> str:
    """What makes a place's count matter to a repeated path."""
    if net.transitions and bool(net.inhibit[:, place].any()):
        return "tested by an inhibitor arc"
    if net.places[place].capacity > 0:
        return "it has a capacity"
    return "an input of an immediate transition"


def _sequence(labels: list[str]) -> str:
    if not labels:
        return "nothing"
    if len(labels) > 12:
        labels = [*labels[:5], f"... {len(labels) - 10} more ...", *labels[-5:]]
    return "[" + ", ".join(labels) + "]"


def _step_note(number: int, transition: Transition) -> str:
    where = ""
    if transition.origin is not None:
        where = f" ({transition.origin.text}"
        if transition.origin.span is not None:
            where += f", {transition.origin.span}"
        where += ")"
    return f"{number}. fire '{transition.label}'{where}"
