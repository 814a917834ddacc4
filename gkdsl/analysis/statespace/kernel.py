"""The net in array form: enabling tests and overflow tests on packed words, pre/post words.

Each BFS step tests every (state, transition) pair of a chunk at once on the packed
words: bit tests fold into one mask per transition and word, the other tests sit in
slots of (K, T) arrays. A kernel is built for one lane layout and rebuilt on widening.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gkdsl.analysis.statespace.packing import Layout
from gkdsl.net.model import Net


@dataclass(frozen=True)
class Tests:
    """Enabling tests ``M[col] >= thr`` (lower) or ``M[col] < thr`` (upper), sorted by trans."""

    trans: np.ndarray
    cols: np.ndarray
    thr: np.ndarray  # int64
    upper: np.ndarray  # bool
    dead: np.ndarray  # (T,) bool: can never fire, whatever the marking


def enabling_tests(net: Net) -> Tests:
    pre, inhibit, incidence = net.pre, net.inhibit, net.incidence
    dead = np.zeros(len(net.transitions), dtype=bool)
    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray, bool]] = []
    t, p = np.nonzero(pre)
    parts.append((t, p, pre[t, p], False))
    t, p = np.nonzero(inhibit)
    parts.append((t, p, inhibit[t, p], True))
    cap = np.array([pl.capacity for pl in net.places], dtype=np.int64)
    over = np.array([0 < pl.capacity < pl.initial for pl in net.places], dtype=bool)
    # Capacity: firing may not leave more than cap tokens, i.e. M[p] < cap - C[t,p] + 1.
    # Where C[t,p] <= 0 that can only fail if the initial marking already exceeds cap.
    t, p = np.nonzero((cap > 0) & ((incidence > 0) | over))
    if t.size:
        k = cap[p] - incidence[t, p] + 1
        dead[t[k <= 0]] = True
        ok = k > 0
        parts.append((t[ok], p[ok], k[ok], True))
    trans = np.concatenate([x[0] for x in parts]).astype(np.intp)
    order = np.argsort(trans, kind="stable")
    return Tests(
        trans=trans[order],
        cols=np.concatenate([x[1] for x in parts]).astype(np.intp)[order],
        thr=np.concatenate([x[2] for x in parts]).astype(np.int64)[order],
        upper=np.concatenate([np.full(x[0].size, x[3], dtype=bool) for x in parts])[order],
        dead=dead,
    )


@dataclass(frozen=True)
class _Group:
    """Tests ``word[w] & mask == value`` on the transitions ``trans``, one per transition.

    A lane that must be full (``lane >= lane_max``) or empty (``lane < 1``) is a pure
    bit test, so all such tests of a transition on one word fold into one mask.
    """

    word: int
    trans: np.ndarray | None  # None: every transition, in order
    mask: np.ndarray  # uint64
    value: np.ndarray  # uint64


@dataclass(frozen=True)
class _Tester:
    """Enabling tests on packed words: folded bit tests, then general slots.

    Slot k holds the k-th remaining test of every transition as ``word[col] & mask``
    (the lane, still shifted) against a shifted threshold, ``>=`` or, flipped, ``<``;
    padding is ``0 >= 0``. K (states, T) comparisons are much faster in numpy than a
    ragged per-transition reduction.
    """

    groups: tuple[_Group, ...]
    word: np.ndarray  # (K, T) intp
    mask: np.ndarray  # (K, T) uint64
    thr: np.ndarray  # (K, T) uint64
    flip: np.ndarray | None  # (K, T) bool, None when no test is flipped
    single: bool  # every row is one word: broadcast it instead of gathering columns

    @property
    def depth(self) -> int:
        return len(self.groups) + self.word.shape[0]

    def all_hold(self, words: np.ndarray, transitions: int) -> np.ndarray:
        """(states, T) bool: every test of each transition holds."""
        result = np.ones((words.shape[0], transitions), dtype=bool) if not self.groups else None
        for g in self.groups:
            test = (words[:, g.word : g.word + 1] & g.mask) == g.value
            if g.trans is None:
                result = test if result is None else result & test
            else:
                if result is None:
                    result = np.ones((words.shape[0], transitions), dtype=bool)
                result[:, g.trans] &= test
        assert result is not None
        for k in range(self.word.shape[0]):
            lane = words[:, :1] if self.single else np.take(words, self.word[k], axis=1)
            test = (lane & self.mask[k]) >= self.thr[k]
            if self.flip is not None:
                test ^= self.flip[k]
            result &= test
        return result


def _tester(layout: Layout, tests: tuple[np.ndarray, ...], transitions: int) -> _Tester:
    """Fold the bit tests among (trans, col, thr, upper) and slot the rest."""
    trans, cols, thr, upper = tests
    lane_max = layout.lane_max[cols]
    full = ~upper & (thr == lane_max) & (thr > 0)
    empty = upper & (thr == 1)
    # A lane tested both full and empty by one transition would fold into one mask
    # and lose a test: keep the empty ones of such pairs as general tests.
    key = trans * max(1, layout.width.size) + cols
    empty &= ~np.isin(key, key[full])
    bit = full | empty
    groups = _groups(layout, trans[bit], cols[bit], full[bit], transitions)
    rest = ~bit
    trans, cols, thr, upper = trans[rest], cols[rest], thr[rest], upper[rest]
    depth, slot = _slot_layout(trans, transitions)
    word = np.zeros((depth, transitions), dtype=np.intp)
    mask = np.zeros((depth, transitions), dtype=np.uint64)
    shifted = np.zeros((depth, transitions), dtype=np.uint64)
    flip = np.zeros((depth, transitions), dtype=bool)
    shift = layout.shift[cols]
    word[slot, trans] = layout.word[cols]
    mask[slot, trans] = layout.lane_max[cols].astype(np.uint64) << shift
    shifted[slot, trans] = thr.astype(np.uint64) << shift
    flip[slot, trans] = upper
    return _Tester(groups, word, mask, shifted, flip if flip.any() else None, layout.words == 1)


def _groups(
    layout: Layout, trans: np.ndarray, cols: np.ndarray, full: np.ndarray, transitions: int
) -> tuple[_Group, ...]:
    lane = layout.lane_max[cols].astype(np.uint64) << layout.shift[cols]
    out: list[_Group] = []
    for w in np.unique(layout.word[cols]).tolist():
        here = layout.word[cols] == w
        mask = np.zeros(transitions, dtype=np.uint64)
        value = np.zeros(transitions, dtype=np.uint64)
        np.bitwise_or.at(mask, trans[here], lane[here])
        np.bitwise_or.at(value, trans[here & full], lane[here & full])
        if layout.words == 1:
            out.append(_Group(w, None, mask, value))
        else:
            touched = np.flatnonzero(mask)
            out.append(_Group(w, touched, mask[touched], value[touched]))
    return tuple(out)


@dataclass(frozen=True)
class _Overflow:
    """Which fired (state, transition) pairs would push a lane past its width.

    Firing t from lane value v overflows iff ``v >= lane_max - C[t,p] + 1``: a lane
    test on the source word, per edge. Thresholds of 1 fold into one bit mask per
    transition and word; the others are slots (padding ``0 >= 1`` never fires).
    """

    nonzero: tuple[tuple[int, np.ndarray], ...]  # (word, (T,) mask): any bit set overflows
    word: np.ndarray  # (K, T) intp
    mask: np.ndarray  # (K, T) uint64
    thr: np.ndarray  # (K, T) uint64
    # (words,) packed: per lane, the most tokens from which no firing overflows it;
    # None when some lane overflows from any count (a weight above its lane's range)
    quiet: np.ndarray | None

    def none_near(self, layout: Layout, states: np.ndarray) -> bool:
        """Whether no lane of any of ``states`` is close enough to full to overflow: one
        lane-wise comparison a state, where :meth:`any` tests every fired pair."""
        if self.quiet is None:
            return False
        limit = np.broadcast_to(self.quiet, states.shape)
        return bool(layout.covers(limit, states).all())

    def any(self, source: np.ndarray, t: np.ndarray) -> bool:
        """Whether firing ``t[i]`` from packed row ``source[i]`` overflows for some i."""
        for w, mask in self.nonzero:
            if np.any(source[:, w] & np.take(mask, t)):
                return True
        for k in range(self.word.shape[0]):
            if source.shape[1] == 1:
                lane = source[:, 0]
            else:
                column = np.take(self.word[k], t)
                lane = np.take_along_axis(source, column[:, None], axis=1)[:, 0]
            if np.any((lane & np.take(self.mask[k], t)) >= np.take(self.thr[k], t)):
                return True
        return False


def _overflow(
    net: Net, layout: Layout, live: np.ndarray, bounds: np.ndarray | None
) -> _Overflow | None:
    """Overflow tests for the lanes narrower than their place's proven bound."""
    incidence = net.incidence
    risky = (incidence > 0) & live[:, None]
    if bounds is not None:
        risky &= (layout.lane_max < bounds)[None, :]
    trans, cols = np.nonzero(risky)
    if not trans.size:
        return None
    transitions = len(net.transitions)
    thr = np.maximum(layout.lane_max[cols] - incidence[trans, cols] + 1, 0)
    lane = layout.lane_max[cols].astype(np.uint64) << layout.shift[cols]
    ones = thr == 1
    nonzero = []
    for w in np.unique(layout.word[cols[ones]]).tolist():
        here = ones & (layout.word[cols] == w)
        mask = np.zeros(transitions, dtype=np.uint64)
        np.bitwise_or.at(mask, trans[here], lane[here])
        nonzero.append((w, mask))
    rest = ~ones
    trans, cols, thr = trans[rest], cols[rest], thr[rest]
    depth, slot = _slot_layout(trans, transitions)
    word = np.zeros((depth, transitions), dtype=np.intp)
    mask = np.zeros((depth, transitions), dtype=np.uint64)
    shifted = np.ones((depth, transitions), dtype=np.uint64)
    word[slot, trans] = layout.word[cols]
    mask[slot, trans] = lane[rest]
    shifted[slot, trans] = thr.astype(np.uint64) << layout.shift[cols]
    return _Overflow(tuple(nonzero), word, mask, shifted, _quiet(layout, risky, incidence))


def _quiet(layout: Layout, risky: np.ndarray, incidence: np.ndarray) -> np.ndarray | None:
    """Packed per-lane counts below which no risky firing overflows (see _Overflow)."""
    rise = np.where(risky, incidence, 0).max(axis=0, initial=0)
    limit = layout.lane_max - rise
    if bool((limit < 0).any()):
        return None
    result: np.ndarray = layout.pack(limit[None, :])[0]
    return result


@dataclass(frozen=True)
class Kernel:
    """Everything the inner loop needs for one layout."""

    layout: Layout
    enabling: _Tester
    overflow: _Overflow | None  # None: no firing can overflow a lane
    dead: np.ndarray  # (T,) bool under this layout
    # (T, words) uint64: post - pre, wrapping. Adding it to an enabled marking's words
    # gives the same bits as subtracting pre then adding post (arithmetic mod 2**64),
    # and those are exact lane by lane: one gather an edge instead of two.
    change_words: np.ndarray


def _slot_layout(trans: np.ndarray, transitions: int) -> tuple[int, np.ndarray]:
    """For entries sorted by transition: how many rows the densest transition needs,
    and each entry's row within its transition's column."""
    counts = np.bincount(trans, minlength=transitions)
    slot = np.arange(trans.size) - np.repeat(np.cumsum(counts) - counts, counts)
    return int(counts.max(initial=0)), slot


def build_kernel(net: Net, tests: Tests, layout: Layout, bounds: np.ndarray | None) -> Kernel:
    transitions = len(net.transitions)
    top = layout.lane_max[tests.cols]
    # A lower test above its lane's range cannot hold for any stored marking and an
    # upper test above it always holds: exact, because stored counts fit their lanes.
    dead = tests.dead.copy()
    dead[tests.trans[~tests.upper & (tests.thr > top)]] = True
    keep = (tests.thr <= top) & ~dead[tests.trans]
    enabling = _tester(
        layout,
        (tests.trans[keep], tests.cols[keep], tests.thr[keep], tests.upper[keep]),
        transitions,
    )
    live = ~dead
    # Clipping only touches firings that overflow, which are caught and redone wider.
    pre = np.where(live[:, None], np.minimum(net.pre, layout.lane_max), 0)
    post = np.where(live[:, None], np.minimum(net.post, layout.lane_max), 0)
    return Kernel(
        layout=layout,
        enabling=enabling,
        overflow=_overflow(net, layout, live, bounds),
        dead=dead,
        change_words=layout.pack(post) - layout.pack(pre),
    )


def enabled_in(k: Kernel, words: np.ndarray, transitions: int) -> np.ndarray:
    """(states, transitions) bool: which transitions each marking enables."""
    enabled = k.enabling.all_hold(words, transitions)
    if k.dead.any():
        enabled[:, k.dead] = False
    return enabled


def fired_pairs(enabled: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(row, column) of every True, row-major; flat indices beat np.nonzero on 2-D."""
    columns = enabled.shape[1]
    flat = np.flatnonzero(enabled)
    if columns == 0:
        return flat, flat
    if enabled.size < 2**31:
        flat = flat.astype(np.int32)  # 32-bit division is markedly faster
    rows = flat // columns
    return rows, flat - rows * columns
