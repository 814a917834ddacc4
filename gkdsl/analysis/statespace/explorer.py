"""The breadth-first explorer: packed store, batched steps, lane widening, and ``build_graph``.

The queue is the store itself: states are numbered in discovery order, so the
unexplored ones are a contiguous block. Each step takes a chunk of it (about a
BFS level), tests every (state, transition) pair at once on the packed words and
fires all enabled pairs; unseen successors are numbered and appended. A BFS tree
(parent state, parent transition) is kept for shortest paths and pumping
sequences. Exploration stops at ``max_states`` (GK503) or on a proof of
unboundedness (GK505).
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from gkdsl.analysis.graph import ReachabilityGraph, Semantics
from gkdsl.analysis.statespace.bounds import ProvedBounds, place_bounds, repeated_firings
from gkdsl.analysis.statespace.index import (
    EMPTY,
    Index,
    bits_for,
    group_rows,
    hash_rows,
    rebuilt,
)
from gkdsl.analysis.statespace.kernel import build_kernel, enabled_in, enabling_tests, fired_pairs
from gkdsl.analysis.statespace.packing import (
    MAX_WIDTH,
    TOKEN_CEILING,
    bits_needed,
    lane_layout,
    too_many_tokens,
)
from gkdsl.analysis.statespace.timing import select_firings, timing_of
from gkdsl.analysis.statespace.unbounded import (
    find_pumping,
    near_pumping_note,
    pumping_error,
    sensitive_places,
)
from gkdsl.net.model import Net
from gkdsl.source.diagnostics import GkError, error

ProgressFn = Callable[[int, int], None]

_PROGRESS_SECONDS = 0.25
_TARGET_PAIRS = 1 << 18  # (state, transition) successors per chunk: enough to amortise numpy
_MAX_CELLS = 1 << 24  # cap on chunk states * (places + transitions * tests)
_UNPACK_ROWS = 1 << 14  # rows unpacked at a time: keeps the temporaries in cache
_MARKING_ROWS = 1 << 12  # rows unpacked at a time into the markings: the fastest here
_HINT_STATES = 4096  # the latest markings searched for a covering path when the limit stops


class _Grower:
    """A 1-D or 2-D array whose first axis doubles as rows are appended.

    Rows past those written are garbage: every reader stops at the explorer's count,
    and not filling them spares touching (page-faulting) memory nobody reads."""

    def __init__(self, dtype: type, width: int | None = None) -> None:
        shape = (1024,) if width is None else (1024, width)
        self.data: np.ndarray = np.empty(shape, dtype=dtype)

    def reserve(self, rows: int) -> None:
        if rows <= self.data.shape[0]:
            return
        size = self.data.shape[0]
        while size < rows:
            size *= 2
        bigger = np.empty((size, *self.data.shape[1:]), dtype=self.data.dtype)
        bigger[: self.data.shape[0]] = self.data
        self.data = bigger


class Explorer:
    def __init__(
        self,
        net: Net,
        semantics: Semantics,
        max_states: int,
        progress: ProgressFn | None,
        proved: ProvedBounds | None = None,
    ) -> None:
        self.net = net
        self.semantics = semantics
        self.max_states = max_states
        self.progress = progress
        self.places = len(net.places)
        self.transitions = len(net.transitions)
        self.tests = enabling_tests(net)
        self.timing = timing_of(net.transitions)
        self.bounds = place_bounds(net) if proved is None else proved.per_place
        self.index_type: type[np.signedinteger] = np.int32 if max_states < 2**31 else np.int64
        self.parent = _Grower(self.index_type)
        self.parent_t = _Grower(np.int32)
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
        # Covering an ancestor proves unboundedness if the path between them can be
        # repeated: it must leave alone every place an inhibitor arc, a capacity or
        # the immediate-first rule tests (unbounded.py says why).
        self.monotone = self.bounds is None
        self.sensitive = sensitive_places(net, semantics is Semantics.GSPN)
        m0 = self._initial()
        # Lanes start as wide as the fullest initial place (tokens tend to move between
        # places rather than multiply) and widen on demand, never beyond the proven bound.
        self.cap = (
            bits_needed(self.bounds) if self.bounds is not None else np.full(m0.size, MAX_WIDTH)
        )
        widths = np.minimum(max(1, int(m0.max(initial=0)).bit_length()), self.cap)
        self.kernel = build_kernel(net, self.tests, lane_layout(widths), self.bounds)
        self.store = _Grower(np.uint64, self.kernel.layout.words)
        self.index = Index(bits_for(1), self.index_type)
        self._append(self.kernel.layout.pack(m0[None, :]), np.array([EMPTY]), np.array([EMPTY]))
        self.index.insert(np.array([0]), hash_rows(self.store.data[:1]))
        self.last_report = time.monotonic()

    # -- layout ------------------------------------------------------------------

    def _initial(self) -> np.ndarray:
        counts = [p.initial for p in self.net.places]
        if any(c >= TOKEN_CEILING for c in counts):
            raise too_many_tokens()
        return np.array(counts, dtype=np.int64)

    def _widen(self, source: np.ndarray, t: np.ndarray) -> None:
        """Give the lanes that some firing of ``t`` from ``source`` overflows room for it."""
        old = self.kernel.layout
        need = np.zeros(self.places, dtype=np.int64)
        for lo in range(0, t.size, _UNPACK_ROWS):  # bounded temporaries
            after = old.unpack(source[lo : lo + _UNPACK_ROWS]).astype(np.int64)
            after += self.net.incidence[t[lo : lo + _UNPACK_ROWS]]
            need = np.maximum(need, after.max(axis=0, initial=0))
        if int(need.max(initial=0)) >= TOKEN_CEILING:
            raise too_many_tokens()
        grow = need > old.lane_max
        widths = old.width.copy()
        # Doubling keeps the number of re-packings logarithmic in the counts.
        wider = np.maximum(2 * widths[grow], bits_needed(need[grow]))
        widths[grow] = np.minimum(wider, self.cap[grow])
        self.kernel = build_kernel(self.net, self.tests, lane_layout(widths), self.bounds)
        store = _Grower(np.uint64, self.kernel.layout.words)
        store.reserve(self.n)
        for lo in range(0, self.n, _UNPACK_ROWS):
            hi = min(self.n, lo + _UNPACK_ROWS)
            store.data[lo:hi] = self.kernel.layout.pack(old.unpack(self.store.data[lo:hi]))
        self.store = store
        self._reindex(bits_for(self.n))

    def _reindex(self, bits: int) -> None:
        if bits > 32:  # beyond the (slot, state) keys of rebuilt: in batches as they come
            self.index = Index(bits, self.index_type)
            for lo in range(0, self.n, _UNPACK_ROWS):
                hi = min(self.n, lo + _UNPACK_ROWS)
                self.index.insert(np.arange(lo, hi), hash_rows(self.store.data[lo:hi]))
            return
        self.index = rebuilt(bits, self.index_type, self.store.data, self.n, _UNPACK_ROWS)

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
        enabled = enabled_in(k, chunk, self.transitions)
        self.vanishing.data[lo:hi] = select_firings(enabled, self.timing, self.semantics)
        s_loc, t = fired_pairs(enabled)
        src = s_loc + lo if hi < 2**31 else s_loc.astype(np.int64) + lo
        words = np.take(self.store.data, src, axis=0)
        if (k.overflow is not None and not k.overflow.none_near(k.layout, chunk)
                and k.overflow.any(words, t)):
            self._widen(words, t)
            return lo  # expand the same chunk again in the wider layout
        self.outdeg.data[lo:hi] = np.count_nonzero(enabled, axis=1)
        words += np.take(k.change_words, t, axis=0)
        hashes = hash_rows(words)
        grouped = group_rows(words, hashes)
        if grouped is None:  # a truncated-hash collision in the batch: probe every row
            dst = self.index.lookup(words, hashes, self.store.data)
            fresh = np.flatnonzero(dst == EMPTY)
            if fresh.size:
                self._admit(fresh, words, hashes, dst, src, t)
        else:
            leaders, group = grouped
            known = self._settle_groups(leaders, words, hashes, src, t)
            dst = np.take(known, group)
        self.dst.append(dst)
        self.fired.append(t.astype(self.fired_type))
        self.edges += dst.size
        self._report()
        return hi

    def _settle_groups(
        self,
        leaders: np.ndarray,
        words: np.ndarray,
        hashes: np.ndarray,
        src: np.ndarray,
        t: np.ndarray,
    ) -> np.ndarray:
        """The state number of each group's row, ``leaders`` (the first row of each group
        of equal ``words``): looked up, or numbered in order of first appearance."""
        known = self.index.lookup(np.take(words, leaders, axis=0), hashes[leaders],
                                  self.store.data)
        fresh = np.flatnonzero(known == EMPTY)
        if not fresh.size:
            return known
        fresh = fresh[np.argsort(np.take(leaders, fresh))]  # in order of first appearance
        first = np.take(leaders, fresh)
        found = self.n + fresh.size
        if found > self.max_states:
            raise self._limit(found)
        ids = np.arange(self.n, found, dtype=self.index_type)
        known[fresh] = ids
        start = self.n
        new_words = np.take(words, first, axis=0)
        self._append(new_words, np.take(src, first), np.take(t, first))
        if 4 * self.n > self.index.slots.size:  # at most a quarter full: short probes
            self._reindex(bits_for(self.n))
        else:  # in order of hash, as the groups come: sequential slots
            by_hash = np.sort(fresh)
            self.index.insert(known[by_hash], np.take(hashes, np.take(leaders, by_hash)))
        if self.monotone:
            self._check_pumping(start, new_words)
        return known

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
            self._reindex(bits_for(self.n + fresh.size // 2))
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
            raise self._limit(found)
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
            self._reindex(bits_for(self.n))
        if self.monotone:
            self._check_pumping(start, new_words)

    def _check_pumping(self, lo: int, mine: np.ndarray) -> None:
        """GK505 if a new marking covers one on its tree path (then the path pumps)."""
        layout, store = self.kernel.layout, self.store.data
        fixed = None
        if self.sensitive.any():
            full = np.where(self.sensitive, layout.lane_max, 0)[None, :]
            fixed = layout.pack(full)[0]
        pair = find_pumping(layout, store, self.parent.data, lo, mine, fixed)
        if pair is not None:
            parent, via = self.parent.data[: self.n], self.parent_t.data[: self.n]
            raise pumping_error(self.net, layout, store, parent, via, pair)

    def _limit(self, found: int) -> GkError:
        """GK503, with a hint when a covering path was found that proves nothing only
        because it changes a place an inhibitor, a capacity or a priority tests."""
        limit = _limit(self.max_states, found, self.expanded)
        if not (self.monotone and self.sensitive.any() and self.n):
            return limit
        layout, store = self.kernel.layout, self.store.data
        pair = None
        # the first markings (short paths, the clearest hint), else the last ones
        for lo in dict.fromkeys((1, max(1, self.n - _HINT_STATES))):
            hi = min(self.n, lo + _HINT_STATES)
            pair = pair or find_pumping(layout, store, self.parent.data, lo, store[lo:hi], None)
        if pair is None:
            return limit
        parent, via = self.parent.data[: self.n], self.parent_t.data[: self.n]
        hint = near_pumping_note(self.net, layout, store, parent, via, pair, self.sensitive)
        if hint is None:
            return limit
        (d,) = limit.diagnostics
        return error(d.code, d.message, d.span, *d.notes, hint)

    def _report(self) -> None:
        if self.progress is None:
            return
        now = time.monotonic()
        if now - self.last_report >= _PROGRESS_SECONDS:
            self.last_report = now
            self.progress(self.n, self.edges)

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
        for lo in range(0, self.n, _MARKING_ROWS):
            hi = min(self.n, lo + _MARKING_ROWS)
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
        # State numbers in 32 bits whenever they fit, transitions in 16: 10 bytes an edge
        # instead of 20.
        index = np.int32 if n < 2**31 else np.int64
        src = np.repeat(np.arange(n, dtype=index), self.outdeg.data[:n])
        dst = _join(self.dst, self.edges, index)
        fired = _join(self.fired, self.edges, self.fired_type)  # int16 below 2**15 transitions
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


def _limit(limit: int, found: int, explored: int) -> GkError:
    return error(
        "GK503",
        f"state-space limit reached: the net has more than {limit:,} reachable markings "
        f"(the limit); {found:,} were found after expanding {explored:,}",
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
    proved: ProvedBounds | None = None,
) -> ReachabilityGraph:
    """Explore every reachable marking of ``net`` breadth-first.

    State 0 is the initial marking; states are numbered in BFS order, so the
    recorded tree gives shortest firing sequences. There is one edge per
    (state, fired transition), ordered by source then transition; a dead marking
    has none. ``progress(states, edges)`` is called a few times a second at most.
    Raises GK503 past ``max_states`` states and GK505 when the net is shown unbounded.
    ``proved``: the net's place bounds when the caller already has them.
    """
    if max_states < 1:
        raise _limit(max_states, 1, 0)
    _validate(net)
    _too_many_at_once(net, semantics, max_states)
    return Explorer(net, semantics, max_states, progress, proved).run()


def _too_many_at_once(net: Net, semantics: Semantics, max_states: int) -> None:
    """GK503 before exploring when the net provably has more markings than the limit
    (tokens near 2**62 would otherwise be explored a few thousand a second)."""
    shown = repeated_firings(net, semantics is Semantics.PT)
    if shown is not None and shown[0] > max_states:
        count, label = shown
        raise error("GK503", f"state-space limit reached before exploring: firing "
                    f"'{label}' again and again from the initial marking already reaches "
                    f"{count:,} markings, more than the limit of {max_states:,}")
