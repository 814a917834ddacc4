"""The reachability-graph engine behind ``gkdsl check``: breadth-first, batched with numpy.

Design, all of it for speed and memory on nets of millions of markings:

* A marking is *bit-packed*: place p gets a lane of a few bits, lanes are packed
  into 64-bit words (lanes never straddle words) and the store keeps the words --
  one word for most robot nets. Lanes start as wide as the fullest initial place
  and widen, store and index rebuilt, as soon as some enabled firing would
  overflow one, but never past the bound a positive sub-invariant proves.
* Firing is word arithmetic: ``word - pre + post`` is exact lane by lane, because
  enabledness rules out borrows and the lane widths rule out carries.
* The queue is the store itself: states are numbered in discovery order, so the
  unexplored ones are a contiguous block. Each step takes a chunk of it (about a
  BFS level), tests every (state, transition) pair at once on the packed words
  (bit tests folded into one mask per transition) and fires all enabled pairs.
* Markings are deduplicated by a hash table of state numbers (open addressing,
  linear probing, vectorized over the batch); a hit is confirmed against the stored
  words, so a hash collision costs time, never correctness. Unseen successors
  claim provisional slots, which deduplicates them without sorting the batch.
* A BFS tree (parent state, parent transition) is kept: it gives shortest firing
  sequences from state 0, and the pumping sequence of an unbounded net.

Boundedness: a vector y >= 1 with ``C y <= 0`` (a positive sub-invariant; a
P-invariant covering every place is one) bounds every reachable marking by
``y.M0 / y_p``. Without one, where firing is monotone (no inhibitor arcs, no
capacities, no immediate-first rule), a marking that covers an ancestor on its
tree path proves the net unbounded (GK505). Everything else stops at
``max_states`` (GK503).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from gkdsl.analysis.graph import ReachabilityGraph, Semantics
from gkdsl.net.model import Net, Transition
from gkdsl.source.diagnostics import GkError, error

__all__ = ["build_graph", "path_from_parents", "place_bounds", "shortest_path"]

ProgressFn = Callable[[int, int], None]

_LANE_TYPES: tuple[type[np.unsignedinteger], ...] = (np.uint8, np.uint16, np.uint32, np.uint64)
# Counts stay below 2**62 so that int64 arithmetic on them (bounds, deltas) is exact.
_TOKEN_CEILING = 2**62
_MAX_WIDTH = 62
_PROGRESS_SECONDS = 0.25
_TARGET_PAIRS = 1 << 18  # (state, transition) successors per chunk: enough to amortise numpy
_MAX_CELLS = 1 << 24  # cap on chunk states * (places + transitions * tests)
_UNPACK_ROWS = 1 << 14  # rows unpacked at a time: keeps the temporaries in cache
_EMPTY = -1
_NARROW = 64  # below this many new states, check covering path by path

# splitmix64 constants: the multiply mixes upwards, the shifts fold high bits back down,
# so that the low bits used as the table index depend on every lane.
_MIX1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX2 = np.uint64(0x94D049BB133111EB)
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_S30, _S27, _S31 = np.uint64(30), np.uint64(27), np.uint64(31)


# -- boundedness ---------------------------------------------------------------


def place_bounds(net: Net) -> np.ndarray | None:
    """Upper bounds on every place over all reachable markings, or None if unproved.

    Looks for y >= 1 with ``incidence @ y <= 0`` (no transition increases the
    weighted token count y.M); then ``M[p] <= y.M0 / y[p]``. The LP answer is
    rationalised and checked in exact integer arithmetic, so a solver tolerance
    can never make an unbounded net look bounded. Inhibitor arcs and capacities
    only remove firings, so the bounds hold for them too.
    """
    if not net.places:
        return np.zeros(0, dtype=np.int64)
    y = _subinvariant(net)
    if y is None:
        return None
    total = sum(w * int(p.initial) for w, p in zip(y, net.places, strict=True))
    return np.array([min(total // w, _TOKEN_CEILING) for w in y], dtype=np.int64)


def _subinvariant(net: Net) -> list[int] | None:
    """An integer y >= 1 with C y <= 0, checked exactly; None if the LP finds none."""
    incidence = net.incidence
    places = incidence.shape[1]
    if incidence.shape[0] == 0 or not incidence.any():
        return [1] * places
    from scipy.optimize import linprog  # deferred: scipy's import is slow and often unneeded
    from scipy.sparse import csr_matrix

    result = linprog(
        c=np.ones(places),
        A_ub=csr_matrix(incidence.astype(np.float64)),
        b_ub=np.zeros(incidence.shape[0]),
        bounds=[(1, None)] * places,
        method="highs",
    )
    if result.status != 0 or result.x is None:
        return None
    y = _integral(result.x)
    if y is None or min(y) < 1:
        return None
    exact = incidence.astype(object) @ np.array(y, dtype=object)
    return y if all(v <= 0 for v in exact) else None


def _integral(values: np.ndarray) -> list[int] | None:
    """Scale an LP vertex (rational, with small denominators) to integers."""
    fractions = [Fraction(float(v)).limit_denominator(1 << 20) for v in values]
    scale = math.lcm(*(f.denominator for f in fractions))
    if scale > 1 << 40:
        return None
    return [int(f * scale) for f in fractions]


# -- the net in array form -------------------------------------------------------


@dataclass(frozen=True)
class _Tests:
    """Enabling tests ``M[col] >= thr`` (lower) or ``M[col] < thr`` (upper), sorted by trans."""

    trans: np.ndarray
    cols: np.ndarray
    thr: np.ndarray  # int64
    upper: np.ndarray  # bool
    dead: np.ndarray  # (T,) bool: can never fire, whatever the marking


def _tests(net: Net) -> _Tests:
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
    return _Tests(
        trans=trans[order],
        cols=np.concatenate([x[1] for x in parts]).astype(np.intp)[order],
        thr=np.concatenate([x[2] for x in parts]).astype(np.int64)[order],
        upper=np.concatenate([np.full(x[0].size, x[3], dtype=bool) for x in parts])[order],
        dead=dead,
    )


@dataclass(frozen=True)
class _Layout:
    """Where each place's lane sits: word, shift and width in bits. Lanes never straddle."""

    width: np.ndarray  # (P,) int64
    word: np.ndarray  # (P,) intp
    shift: np.ndarray  # (P,) uint64
    words: int
    starts: np.ndarray  # first place of each word (places fill words in order)

    @property
    def lane_max(self) -> np.ndarray:
        return (np.int64(1) << self.width) - 1

    @property
    def lane_type(self) -> type[np.unsignedinteger]:
        top = int(self.lane_max.max(initial=0))
        return next(d for d in _LANE_TYPES if top <= np.iinfo(d).max)

    def pack(self, counts: np.ndarray) -> np.ndarray:
        """(rows, P) non-negative counts that fit their lanes -> (rows, words) uint64."""
        out = np.zeros((counts.shape[0], self.words), dtype=np.uint64)
        if counts.shape[1]:
            lanes = counts.astype(np.uint64) << self.shift
            out[:, np.unique(self.word)] = np.bitwise_or.reduceat(lanes, self.starts, axis=1)
        return out

    @property
    def tops(self) -> np.ndarray:
        """(words,) uint64: the top bit of every lane (width-0 lanes have none)."""
        out = np.zeros(self.words, dtype=np.uint64)
        wide = self.width > 0
        top = np.uint64(1) << (self.shift[wide] + (self.width[wide] - 1).astype(np.uint64))
        np.bitwise_or.at(out, self.word[wide], top)
        return out

    @property
    def lanes_mask(self) -> np.ndarray:
        """(words,) uint64: every bit that belongs to some lane."""
        out = np.zeros(self.words, dtype=np.uint64)
        np.bitwise_or.at(out, self.word, self.lane_max.astype(np.uint64) << self.shift)
        return out

    def covers(self, mine: np.ndarray, theirs: np.ndarray) -> np.ndarray:
        """Row-wise: every lane of ``mine`` >= the same lane of ``theirs``, on packed words.

        Per lane, with H its top bit and L the bits below: ``(m | H) - (t & L)`` keeps H
        set iff m's low part >= t's (no borrow leaves the lane), and the top bits
        decide the rest. No unpacking, so the pumping check stays cheap.
        """
        tops, inside = self.tops, self.lanes_mask
        low = inside & ~tops
        result = np.ones(mine.shape[0], dtype=bool)
        for w in range(self.words):
            m, t = mine[:, w], theirs[:, w]
            low_ok = (m | tops[w]) - (t & low[w])
            ge = ((m & ~t) | (~(m ^ t) & low_ok)) & tops[w]
            result &= ge == tops[w]
        return result

    def unpack(self, words: np.ndarray) -> np.ndarray:
        """(rows, words) uint64 -> (rows, P) counts in the narrowest unsigned dtype."""
        # One word (the usual case) broadcasts; more need a gather of each lane's word.
        source = words[:, :1] if self.words == 1 else np.take(words, self.word, axis=1)
        lanes = (source >> self.shift) & self.lane_max.astype(np.uint64)
        return lanes.astype(self.lane_type)


def _layout(widths: np.ndarray) -> _Layout:
    word = np.zeros(widths.size, dtype=np.intp)
    shift = np.zeros(widths.size, dtype=np.uint64)
    w, offset = 0, 0
    for p, bits in enumerate(widths.tolist()):
        if offset + bits > 64:
            w, offset = w + 1, 0
        word[p], shift[p] = w, offset
        offset += bits
    starts = np.flatnonzero(np.r_[True, word[1:] != word[:-1]]) if widths.size else word
    return _Layout(widths.astype(np.int64), word, shift, w + 1, starts.astype(np.intp))


def _bits(values: np.ndarray) -> np.ndarray:
    """Bits needed to hold each non-negative value (0 for 0)."""
    return np.array([int(v).bit_length() for v in values.tolist()], dtype=np.int64)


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


def _tester(layout: _Layout, tests: tuple[np.ndarray, ...], transitions: int) -> _Tester:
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
    layout: _Layout, trans: np.ndarray, cols: np.ndarray, full: np.ndarray, transitions: int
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
    net: Net, layout: _Layout, live: np.ndarray, bounds: np.ndarray | None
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
    return _Overflow(tuple(nonzero), word, mask, shifted)


@dataclass(frozen=True)
class _Kernel:
    """Everything the inner loop needs for one layout."""

    layout: _Layout
    enabling: _Tester
    overflow: _Overflow | None  # None: no firing can overflow a lane
    dead: np.ndarray  # (T,) bool under this layout
    pre_words: np.ndarray  # (T, words) uint64
    post_words: np.ndarray


def _slot_layout(trans: np.ndarray, transitions: int) -> tuple[int, np.ndarray]:
    """For entries sorted by transition: how many rows the densest transition needs,
    and each entry's row within its transition's column."""
    counts = np.bincount(trans, minlength=transitions)
    slot = np.arange(trans.size) - np.repeat(np.cumsum(counts) - counts, counts)
    return int(counts.max(initial=0)), slot


def _kernel(net: Net, tests: _Tests, layout: _Layout, bounds: np.ndarray | None) -> _Kernel:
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
    return _Kernel(
        layout=layout,
        enabling=enabling,
        overflow=_overflow(net, layout, live, bounds),
        dead=dead,
        pre_words=layout.pack(pre),
        post_words=layout.pack(post),
    )


def _enabled(k: _Kernel, words: np.ndarray, transitions: int) -> np.ndarray:
    """(states, transitions) bool: which transitions each marking enables."""
    enabled = k.enabling.all_hold(words, transitions)
    if k.dead.any():
        enabled[:, k.dead] = False
    return enabled


@dataclass(frozen=True)
class _Timing:
    """The GSPN annotations as arrays."""

    immediate: np.ndarray  # (T,) bool
    priority: np.ndarray  # (T,) int64
    graded: bool  # immediate transitions have more than one priority level


def _timing(transitions: tuple[Transition, ...]) -> _Timing:
    immediate = np.array([t.immediate for t in transitions], dtype=bool)
    priority = np.array([t.priority for t in transitions], dtype=np.int64)
    levels = np.unique(priority[immediate]) if immediate.any() else priority[:0]
    return _Timing(immediate, priority, levels.size > 1)


def _select(enabled: np.ndarray, timing: _Timing, semantics: Semantics) -> np.ndarray:
    """Apply GSPN precedence in place of PT interleaving; return the vanishing flags."""
    if not timing.immediate.any():
        return np.zeros(enabled.shape[0], dtype=bool)
    instant = enabled & timing.immediate
    vanishing: np.ndarray = instant.any(axis=1)
    if semantics is not Semantics.GSPN or not vanishing.any():
        return vanishing
    if timing.graded:
        floor = np.iinfo(np.int64).min
        level = np.where(instant, timing.priority, floor)
        instant &= level == level.max(axis=1, keepdims=True)
    enabled[vanishing] = instant[vanishing]
    return vanishing


def _pairs(enabled: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(row, column) of every True, row-major; flat indices beat np.nonzero on 2-D."""
    columns = enabled.shape[1]
    flat = np.flatnonzero(enabled)
    if columns == 0:
        return flat, flat
    if enabled.size < 2**31:
        flat = flat.astype(np.int32)  # 32-bit division is markedly faster
    rows = flat // columns
    return rows, flat - rows * columns


# -- hashing and the index -------------------------------------------------------


def _hash(words: np.ndarray) -> np.ndarray:
    """A 64-bit hash of each row of a (rows, words) uint64 array."""
    h = np.full(words.shape[0], _GOLDEN, dtype=np.uint64)
    for j in range(words.shape[1]):
        h ^= words[:, j]
        h *= _MIX1
        h ^= h >> _S30
    h *= _MIX2
    h ^= h >> _S27
    h *= _MIX1
    h ^= h >> _S31
    return h


def _rows_equal(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row-wise equality of two (rows, words) arrays, a column at a time (faster than all())."""
    same: np.ndarray = a[:, 0] == b[:, 0]
    for j in range(1, a.shape[1]):
        same &= a[:, j] == b[:, j]
    return same


def _matches(store: np.ndarray, held: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Whether stored row ``held[i]`` equals ``rows[i]``; one-word rows take a 1-D path."""
    if store.shape[1] == 1:
        same: np.ndarray = np.take(store[:, 0], held) == rows[:, 0]
        return same
    return _rows_equal(np.take(store, held, axis=0), rows)


class _Index:
    """Open-addressing hash set of state numbers: a quarter full, half while claiming."""

    def __init__(self, bits: int, index_type: type[np.signedinteger]) -> None:
        self.bits = bits
        self.index_type = index_type
        self.slots = np.full(1 << bits, _EMPTY, dtype=index_type)

    @property
    def mask(self) -> np.uint64:
        return np.uint64((1 << self.bits) - 1)

    def lookup(self, words: np.ndarray, hashes: np.ndarray, store: np.ndarray) -> np.ndarray:
        """The state number of each row, or -1 where the row is not stored."""
        mask = int(self.mask)
        pos = hashes.view(np.int64) & mask
        # First probe for every row at once, without bookkeeping: most rows end here.
        held = np.take(self.slots, pos)
        taken = held != _EMPTY
        same = _matches(store, held, words)
        same &= taken  # an empty slot read some junk row
        found = np.where(same, held, self.index_type(_EMPTY))
        who = np.flatnonzero(taken & ~same)
        pos = (pos[who] + 1) & mask
        while who.size:
            held = np.take(self.slots, pos)
            taken = held != _EMPTY
            who, pos, held = who[taken], pos[taken], held[taken]
            same = _matches(store, held, np.take(words, who, axis=0))
            found[who[same]] = held[same]
            other = ~same
            who, pos = who[other], (pos[other] + 1) & mask
        return found

    def insert(self, ids: np.ndarray, hashes: np.ndarray) -> None:
        """Add state numbers whose rows are known to be absent and pairwise distinct."""
        pos = hashes.view(np.int64) & int(self.mask)
        ids = ids.astype(self.index_type)
        mask = int(self.mask)
        while ids.size:
            free = np.take(self.slots, pos) == _EMPTY
            fp, fid = pos[free], ids[free]
            # Rivals for one empty slot: one write wins, the others probe on.
            self.slots[fp] = fid
            won = np.zeros(ids.size, dtype=bool)
            won[np.flatnonzero(free)[np.take(self.slots, fp) == fid]] = True
            ids, pos = ids[~won], (pos[~won] + 1) & mask

    def claim(self, rows: np.ndarray, hashes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Give each distinct row among ``rows`` (none of them stored) a provisional slot.

        Returns ``rep``, the row whose slot row i shares (equal rows share one), and
        ``where``, that slot. The slots hold ``-(rep + 2)`` until :meth:`settle` puts
        state numbers there. Deduplicating while inserting saves sorting the batch.
        """
        mask = int(self.mask)
        mark = -2 - np.arange(rows.shape[0], dtype=self.index_type)
        where = hashes.view(np.int64) & mask
        rep = self._claim_round(rows, rows, mark, where)
        who = np.flatnonzero(rep < 0)
        pos = (where[who] + 1) & mask
        while who.size:
            got = self._claim_round(rows, np.take(rows, who, axis=0), mark[who], pos)
            done = got >= 0
            rep[who[done]] = got[done]
            where[who[done]] = pos[done]
            who, pos = who[~done], (pos[~done] + 1) & mask
        return rep, where

    def _claim_round(
        self, rows: np.ndarray, mine: np.ndarray, mark: np.ndarray, pos: np.ndarray
    ) -> np.ndarray:
        """One probe: claim empty slots, then match provisional ones. -1 where unresolved."""
        held = np.take(self.slots, pos)
        empty = held == _EMPTY
        self.slots[pos[empty]] = mark[empty]  # rivals for a slot: one write wins
        owner = -2 - np.take(self.slots, pos)  # a real state (owner < 0) never matches
        provisional = owner >= 0
        same = _matches(rows, np.maximum(owner, 0), mine)
        same &= provisional
        return np.where(same, owner, -1)

    def settle(self, where: np.ndarray, ids: np.ndarray) -> None:
        """Replace provisional entries by the state numbers finally given to them."""
        self.slots[where] = ids


def _bits_for(states: int) -> int:
    """Table size (log2) that keeps ``states`` at most a quarter full."""
    return max(10, (4 * max(states, 1) - 1).bit_length())


# -- the explorer ----------------------------------------------------------------


class _Grower:
    """A 1-D or 2-D array whose first axis doubles as rows are appended."""

    def __init__(self, dtype: type, width: int | None = None, fill: int = 0) -> None:
        shape = (1024,) if width is None else (1024, width)
        self.data: np.ndarray = np.full(shape, fill, dtype=dtype)
        self.fill = fill

    def reserve(self, rows: int) -> None:
        if rows <= self.data.shape[0]:
            return
        size = self.data.shape[0]
        while size < rows:
            size *= 2
        bigger = np.full((size, *self.data.shape[1:]), self.fill, dtype=self.data.dtype)
        bigger[: self.data.shape[0]] = self.data
        self.data = bigger


class _Explorer:
    def __init__(
        self, net: Net, semantics: Semantics, max_states: int, progress: ProgressFn | None
    ) -> None:
        self.net = net
        self.semantics = semantics
        self.max_states = max_states
        self.progress = progress
        self.places = len(net.places)
        self.transitions = len(net.transitions)
        self.tests = _tests(net)
        self.timing = _timing(net.transitions)
        self.bounds = place_bounds(net)
        self.index_type: type[np.signedinteger] = np.int32 if max_states < 2**31 else np.int64
        self.parent = _Grower(self.index_type, fill=_EMPTY)
        self.parent_t = _Grower(np.int32, fill=_EMPTY)
        self.outdeg = _Grower(np.int32)
        self.vanishing = _Grower(np.bool_)
        self.dst: list[np.ndarray] = []
        self.fired: list[np.ndarray] = []
        # Fired transitions wait in the narrowest type until the graph is assembled.
        self.fired_type = np.int16 if self.transitions < 2**15 else np.int32
        self.n = 0
        self.edges = 0
        self.expanded = 0
        self.footprint = 0
        # Covering an ancestor proves unboundedness only if more tokens never disable.
        self.monotone = (
            self.bounds is None
            and not self.tests.upper.any()
            and not (semantics is Semantics.GSPN and self.timing.immediate.any())
        )
        m0 = self._initial()
        # Lanes start as wide as the fullest initial place (tokens tend to move between
        # places rather than multiply) and widen on demand, never beyond the proven bound.
        self.cap = _bits(self.bounds) if self.bounds is not None else np.full(m0.size, _MAX_WIDTH)
        widths = np.minimum(max(1, int(m0.max(initial=0)).bit_length()), self.cap)
        self.kernel = _kernel(net, self.tests, _layout(widths), self.bounds)
        self.store = _Grower(np.uint64, self.kernel.layout.words)
        self.index = _Index(_bits_for(1), self.index_type)
        self._append(self.kernel.layout.pack(m0[None, :]), np.array([_EMPTY]), np.array([_EMPTY]))
        self.index.insert(np.array([0]), _hash(self.store.data[:1]))
        self.last_report = time.monotonic()

    # -- layout ------------------------------------------------------------------

    def _initial(self) -> np.ndarray:
        counts = [p.initial for p in self.net.places]
        if any(c >= _TOKEN_CEILING for c in counts):
            raise _too_many_tokens()
        return np.array(counts, dtype=np.int64)

    def _widen(self, source: np.ndarray, t: np.ndarray) -> None:
        """Give the lanes that some firing of ``t`` from ``source`` overflows room for it."""
        old = self.kernel.layout
        need = np.zeros(self.places, dtype=np.int64)
        for lo in range(0, t.size, _UNPACK_ROWS):  # bounded temporaries
            after = old.unpack(source[lo : lo + _UNPACK_ROWS]).astype(np.int64)
            after += self.net.incidence[t[lo : lo + _UNPACK_ROWS]]
            need = np.maximum(need, after.max(axis=0, initial=0))
        if int(need.max(initial=0)) >= _TOKEN_CEILING:
            raise _too_many_tokens()
        grow = need > old.lane_max
        widths = old.width.copy()
        # Doubling keeps the number of re-packings logarithmic in the counts.
        widths[grow] = np.minimum(np.maximum(2 * widths[grow], _bits(need[grow])), self.cap[grow])
        self.kernel = _kernel(self.net, self.tests, _layout(widths), self.bounds)
        store = _Grower(np.uint64, self.kernel.layout.words)
        store.reserve(self.n)
        for lo in range(0, self.n, _UNPACK_ROWS):
            hi = min(self.n, lo + _UNPACK_ROWS)
            store.data[lo:hi] = self.kernel.layout.pack(old.unpack(self.store.data[lo:hi]))
        self.store = store
        self._reindex(_bits_for(self.n))

    def _reindex(self, bits: int) -> None:
        self.index = _Index(bits, self.index_type)
        for lo in range(0, self.n, _UNPACK_ROWS):  # bounded temporaries while rehashing
            hi = min(self.n, lo + _UNPACK_ROWS)
            self.index.insert(np.arange(lo, hi), _hash(self.store.data[lo:hi]))

    def _append(self, words: np.ndarray, parents: np.ndarray, via: np.ndarray) -> None:
        lo, hi = self.n, self.n + words.shape[0]
        for g in (self.store, self.parent, self.parent_t, self.outdeg, self.vanishing):
            g.reserve(hi)
        self.store.data[lo:hi] = words
        self.parent.data[lo:hi] = parents
        self.parent_t.data[lo:hi] = via
        self.n = hi

    # -- one BFS step ----------------------------------------------------------------

    def _chunk_size(self, lo: int) -> int:
        degree = max(1.0, self.edges / max(lo, 1))
        by_pairs = int(_TARGET_PAIRS / degree)
        k = self.kernel
        cells = self.places + self.transitions * (1 + k.enabling.depth)
        return max(64, min(by_pairs, _MAX_CELLS // max(1, cells)))

    def step(self, lo: int) -> int:
        """Expand states lo.. up to one chunk; return the next unexplored state."""
        hi = min(self.n, lo + self._chunk_size(lo))
        self.expanded = hi
        k = self.kernel
        chunk = self.store.data[lo:hi]
        enabled = _enabled(k, chunk, self.transitions)
        self.vanishing.data[lo:hi] = _select(enabled, self.timing, self.semantics)
        s_loc, t = _pairs(enabled)
        src = s_loc + lo if hi < 2**31 else s_loc.astype(np.int64) + lo
        words = np.take(self.store.data, src, axis=0)
        if k.overflow is not None and k.overflow.any(words, t):
            self._widen(words, t)
            return lo  # expand the same chunk again in the wider layout
        self.outdeg.data[lo:hi] = np.count_nonzero(enabled, axis=1)
        words -= np.take(k.pre_words, t, axis=0)
        words += np.take(k.post_words, t, axis=0)
        hashes = _hash(words)
        dst = self.index.lookup(words, hashes, self.store.data)
        fresh = np.flatnonzero(dst == _EMPTY)
        if fresh.size:
            self._admit(fresh, words, hashes, dst, src, t)
        self.dst.append(dst)
        self.fired.append(t.astype(self.fired_type))
        self.edges += dst.size
        self._report()
        return hi

    def _admit(
        self,
        fresh: np.ndarray,
        words: np.ndarray,
        hashes: np.ndarray,
        dst: np.ndarray,
        src: np.ndarray,
        t: np.ndarray,
    ) -> None:
        """Number the unseen successors in order of first appearance and store them."""
        if 2 * (self.n + fresh.size) > self.index.slots.size:
            # Room for every fresh row to be distinct: probing needs free slots to stop.
            self._reindex(_bits_for(self.n + fresh.size // 2))
        rep, where = self.index.claim(np.take(words, fresh, axis=0), hashes[fresh])
        everyone = np.arange(fresh.size)
        reps = np.flatnonzero(rep == everyone)
        # The table picked some member of each group; BFS order needs the earliest.
        earliest = np.full(fresh.size, fresh.size, dtype=np.intp)
        np.minimum.at(earliest, rep, everyone)
        order = np.argsort(earliest[reps])  # distinct values: no need for a stable sort
        reps = reps[order]
        found = self.n + reps.size
        if found > self.max_states:
            raise _limit(self.max_states, found, self.expanded)
        ids = np.arange(self.n, found, dtype=self.index_type)
        number = np.empty(fresh.size, dtype=self.index_type)
        number[reps] = ids
        dst[fresh] = number[rep]
        self.index.settle(where[reps], ids)
        first_pos = fresh[earliest[reps]]
        new_words = np.take(words, first_pos, axis=0)
        start = self.n
        self._append(new_words, src[first_pos], t[first_pos])
        if 4 * self.n > self.index.slots.size:  # keep lookups short: at most a quarter full
            self._reindex(_bits_for(self.n))
        if self.monotone:
            self._check_pumping(start, new_words)

    def _report(self) -> None:
        if self.progress is None:
            return
        now = time.monotonic()
        if now - self.last_report >= _PROGRESS_SECONDS:
            self.last_report = now
            self.progress(self.n, self.edges)

    # -- unboundedness -----------------------------------------------------------------

    def _check_pumping(self, lo: int, mine: np.ndarray) -> None:
        """GK505 if a new marking covers one on its tree path (then the path pumps).

        Markings of distinct states differ, so covering is strict covering. Many new
        states: walk all their paths up together, one ancestor generation per numpy
        step. Few (deep, narrow graphs): list each path and compare it in one step, so
        that the numpy calls do not grow with the depth.
        """
        if mine.shape[0] < _NARROW:
            for i in range(mine.shape[0]):
                self._check_path(lo + i, mine[i : i + 1])
            return
        layout, parent = self.kernel.layout, self.parent.data
        who = np.arange(mine.shape[0])
        anc = parent[lo : lo + mine.shape[0]].astype(np.int64)
        while who.size:
            above = layout.covers(np.take(mine, who, axis=0), np.take(self.store.data, anc, axis=0))
            if above.any():
                i = int(np.argmax(above))
                raise self._pumping_error(lo + int(who[i]), int(anc[i]))
            anc = parent[anc].astype(np.int64)
            up = anc != _EMPTY
            who, anc = who[up], anc[up]

    def _check_path(self, state: int, mine: np.ndarray) -> None:
        parent = self.parent.data
        path: list[int] = []
        a = int(parent[state])
        while a != _EMPTY:
            path.append(a)
            a = int(parent[a])
        theirs = np.take(self.store.data, path, axis=0)
        above = self.kernel.layout.covers(np.broadcast_to(mine, theirs.shape), theirs)
        if above.any():
            raise self._pumping_error(state, path[int(np.argmax(above))])

    def _pumping_error(self, state: int, ancestor: int) -> GkError:
        both = self.kernel.layout.unpack(self.store.data[[state, ancestor]]).astype(np.int64)
        grow = both[0] - both[1]
        p = int(np.argmax(grow > 0))
        place = self.net.places[p]
        parent, via = self.parent.data[: self.n], self.parent_t.data[: self.n]
        prefix = path_from_parents(parent, via, ancestor)
        loop = path_from_parents(parent, via, state)[len(prefix) :]
        lead = _sequence([self.net.transitions[i].label for i in prefix])
        cycle = _sequence([self.net.transitions[i].label for i in loop])
        message = (
            f"the net is unbounded: place '{place.label}' can hold arbitrarily many tokens; "
            f"from the initial marking fire {lead}, then {cycle} can repeat forever and adds "
            f"{int(grow[p])} token(s) to '{place.label}' each time"
        )
        notes = [_step_note(n + 1, self.net.transitions[i]) for n, i in enumerate(prefix + loop)]
        notes.insert(len(prefix), f"the pumping loop starts here ({len(loop)} firing(s))")
        origins = [place.origin] + [self.net.transitions[i].origin for i in loop]
        span = next((o.span for o in origins if o is not None and o.span is not None), None)
        return error("GK505", message, span, *notes)

    # -- the whole run -----------------------------------------------------------------

    def run(self) -> ReachabilityGraph:
        lo = 0
        while lo < self.n:
            lo = self.step(lo)
        if self.progress is not None:
            self.progress(self.n, self.edges)
        return self._graph()

    def _markings(self) -> np.ndarray:
        layout = self.kernel.layout
        out = np.empty((self.n, self.places), dtype=layout.lane_type)
        for lo in range(0, self.n, _UNPACK_ROWS):
            hi = min(self.n, lo + _UNPACK_ROWS)
            out[lo:hi] = layout.unpack(self.store.data[lo:hi])
        return out

    def _graph(self) -> ReachabilityGraph:
        n = self.n
        # Bytes held per state by the exploration (packed store, index, tree, flags),
        # as allocated, for the benchmarks.
        held = (self.store, self.parent, self.parent_t, self.outdeg, self.vanishing)
        self.footprint = sum(g.data.nbytes for g in held) + self.index.slots.nbytes
        markings = self._markings()
        self.store = _Grower(np.uint64, 1)  # let the packed store go before edges are joined
        src = np.repeat(np.arange(n, dtype=np.int64), self.outdeg.data[:n])
        dst = _join(self.dst, self.edges, np.int64)
        fired = _join(self.fired, self.edges, np.int32)
        return ReachabilityGraph(
            net=self.net,
            semantics=self.semantics,
            markings=markings,
            src=src,
            dst=dst,
            transition=fired,
            vanishing=self.vanishing.data[:n].copy(),
            parent=self.parent.data[:n].astype(np.int64),
            parent_transition=self.parent_t.data[:n].copy(),
        )


def _join(chunks: list[np.ndarray], size: int, dtype: type) -> np.ndarray:
    """Concatenate and empty ``chunks``, freeing each as it is copied (a lower peak)."""
    out: np.ndarray = np.empty(size, dtype=dtype)
    at = 0
    chunks.reverse()
    while chunks:
        part = chunks.pop()
        out[at : at + part.size] = part
        at += part.size
    return out


# -- traces and errors -------------------------------------------------------------------


def path_from_parents(parent: np.ndarray, parent_transition: np.ndarray, state: int) -> list[int]:
    """Transition indices along the BFS tree from state 0 to ``state`` (a shortest path)."""
    steps: list[int] = []
    while state > 0:
        steps.append(int(parent_transition[state]))
        state = int(parent[state])
    steps.reverse()
    return steps


def shortest_path(graph: ReachabilityGraph, state: int) -> list[int]:
    """A shortest firing sequence (transition indices) from the initial marking to ``state``.

    Uses the BFS tree that :func:`build_graph` records; for a graph built elsewhere it
    searches the edges breadth-first. Empty if ``state`` is 0 or unreachable.
    """
    if graph.parent is not None and graph.parent_transition is not None:
        return path_from_parents(graph.parent, graph.parent_transition, state)
    return _bfs_path(graph, state)


def _bfs_path(graph: ReachabilityGraph, state: int) -> list[int]:
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import breadth_first_order

    n = graph.states
    adjacency = csr_matrix((np.ones(graph.edges), (graph.src, graph.dst)), shape=(n, n))
    _, pred = breadth_first_order(adjacency, 0, directed=True, return_predecessors=True)
    if state != 0 and pred[state] < 0:
        return []
    # The lowest-numbered transition on each tree edge, as build_graph would choose.
    key = graph.src * n + graph.dst
    order = np.lexsort((graph.transition, key))
    keys = key[order]
    steps: list[int] = []
    while state != 0:
        before = int(pred[state])
        at = int(np.searchsorted(keys, before * n + state))
        steps.append(int(graph.transition[order[at]]))
        state = before
    steps.reverse()
    return steps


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


def _limit(limit: int, found: int, explored: int) -> GkError:
    return error(
        "GK503",
        f"state-space limit reached: the net has more than {limit:,} reachable markings "
        f"(the limit); {found:,} were found after expanding {explored:,}",
    )


def _too_many_tokens() -> GkError:
    return error(
        "GK503",
        f"state-space limit reached: a place would hold {_TOKEN_CEILING:,} tokens or more, "
        "beyond what the explorer represents",
    )


def _validate(net: Net) -> None:
    """Negative counts would wrap around in the unsigned lanes: refuse them."""
    place = next((p for p in net.places if p.initial < 0), None)
    if place is not None:
        where = place.origin.span if place.origin else None
        raise error("GK502", f"place '{place.label}' has a negative initial marking", where)
    arc = next((a for a in net.arcs if a.weight < 0), None)
    if arc is not None:
        raise error("GK502", f"the arc {arc.source} -> {arc.target} has a negative weight")


def build_graph(
    net: Net,
    semantics: Semantics = Semantics.PT,
    max_states: int = 10_000_000,
    progress: ProgressFn | None = None,
) -> ReachabilityGraph:
    """Explore every reachable marking of ``net`` breadth-first.

    State 0 is the initial marking; states are numbered in BFS order, so the
    recorded tree gives shortest firing sequences. There is one edge per
    (state, fired transition), ordered by source then transition; a dead marking
    has none. ``progress(states, edges)`` is called a few times a second at most.
    Raises GK503 past ``max_states`` states and GK505 when the net is shown unbounded.
    """
    if max_states < 1:
        raise _limit(max_states, 1, 0)
    _validate(net)
    return _Explorer(net, semantics, max_states, progress).run()
