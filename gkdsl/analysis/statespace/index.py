"""The hash index of stored markings: splitmix64 row hashing and an open-addressing table.

Markings are deduplicated by a hash table of state numbers (open addressing, linear
probing, vectorized over the batch); a hit is confirmed against the stored words,
so a hash collision costs time, never correctness. Unseen successors claim
provisional slots, which deduplicates them without sorting the batch.
"""

from __future__ import annotations

import numpy as np

EMPTY = -1

# splitmix64 constants: the multiplies mix upwards, the shifts fold high bits back down,
# so that every bit, and the top ones used as the table index, depend on every lane.
_MIX1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX2 = np.uint64(0x94D049BB133111EB)
_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_S30, _S27, _S31 = np.uint64(30), np.uint64(27), np.uint64(31)


def hash_rows(words: np.ndarray) -> np.ndarray:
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


def group_rows(words: np.ndarray, hashes: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """Equal rows of a batch found by one sort, before any probe of the table.

    Returns ``leaders``, the first row of each group of equal rows (ordered by hash),
    and ``group``, each row's group. A batch of successors repeats each marking a few
    times, so the table then sees each distinct row once. The sort key is the hash
    with its low bits replaced by the row number: sorting plain integers is several
    times faster than an argsort, and each group comes out led by its first row. Every
    row is checked against its leader; None when two different rows share the
    truncated hash (rare), and the caller takes the exact probing path instead.
    """
    rows = hashes.size
    if rows == 0:
        return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp)
    bits = max(1, (rows - 1).bit_length())
    low = np.uint64((1 << bits) - 1)
    keys = (hashes & ~low) | np.arange(rows, dtype=np.uint64)
    keys.sort()
    at = (keys & low).astype(np.intp)
    top = keys >> np.uint64(bits)
    first = np.empty(rows, dtype=bool)
    first[0] = True
    np.not_equal(top[1:], top[:-1], out=first[1:])
    group = np.empty(rows, dtype=np.intp)
    group[at] = np.cumsum(first) - 1
    leaders = at[first]
    if not bool(_matches(words, np.take(leaders, group), words).all()):
        return None
    return leaders, group


class Index:
    """Open-addressing hash set of state numbers: a quarter full, half while claiming."""

    def __init__(self, bits: int, index_type: type[np.signedinteger]) -> None:
        self.bits = bits
        self.index_type = index_type
        self.slots = np.full(1 << bits, EMPTY, dtype=index_type)

    def slot_of(self, hashes: np.ndarray) -> np.ndarray:
        """A row's home slot: the top bits of its hash. Rows sorted by hash (as
        group_rows leaves them) then probe the table in address order, which keeps the
        memory traffic sequential instead of a cache miss a row."""
        home: np.ndarray = (hashes >> np.uint64(64 - self.bits)).view(np.int64)
        return home

    @property
    def mask(self) -> np.uint64:
        return np.uint64((1 << self.bits) - 1)

    def lookup(self, words: np.ndarray, hashes: np.ndarray, store: np.ndarray) -> np.ndarray:
        """The state number of each row, or -1 where the row is not stored."""
        mask = int(self.mask)
        pos = self.slot_of(hashes)
        # First probe for every row at once, without bookkeeping: most rows end here.
        held = np.take(self.slots, pos)
        taken = held != EMPTY
        same = _matches(store, held, words)
        same &= taken  # an empty slot read some junk row
        found = np.where(same, held, self.index_type(EMPTY))
        who = np.flatnonzero(taken & ~same)
        pos = (pos[who] + 1) & mask
        while who.size:
            held = np.take(self.slots, pos)
            taken = held != EMPTY
            who, pos, held = who[taken], pos[taken], held[taken]
            same = _matches(store, held, np.take(words, who, axis=0))
            found[who[same]] = held[same]
            other = ~same
            who, pos = who[other], (pos[other] + 1) & mask
        return found

    def insert(self, ids: np.ndarray, hashes: np.ndarray) -> None:
        """Add state numbers whose rows are known to be absent and pairwise distinct
        (fastest in order of hash: see slot_of)."""
        self.insert_at(ids, self.slot_of(hashes))

    def insert_at(self, ids: np.ndarray, pos: np.ndarray) -> None:
        """insert, given each row's home slot."""
        ids = ids.astype(self.index_type)
        mask = int(self.mask)
        while ids.size:
            free = np.take(self.slots, pos) == EMPTY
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
        where = self.slot_of(hashes)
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
        empty = held == EMPTY
        self.slots[pos[empty]] = mark[empty]  # rivals for a slot: one write wins
        owner = -2 - np.take(self.slots, pos)  # a real state (owner < 0) never matches
        provisional = owner >= 0
        same = _matches(rows, np.maximum(owner, 0), mine)
        same &= provisional
        return np.where(same, owner, -1)

    def settle(self, where: np.ndarray, ids: np.ndarray) -> None:
        """Replace provisional entries by the state numbers finally given to them."""
        self.slots[where] = ids


def rebuilt(bits: int, index_type: type[np.signedinteger], store: np.ndarray, rows: int,
            batch: int) -> Index:
    """A table of ``1 << bits`` slots holding states 0..rows-1 of ``store``, filled in
    order of home slot (a sort of (slot, state) keys): sequential writes, not a cache
    miss a state."""
    index = Index(bits, index_type)
    keys = np.empty(rows, dtype=np.uint64)
    shift = np.uint64(64 - bits)
    for lo in range(0, rows, batch):  # bounded temporaries while hashing
        hi = min(rows, lo + batch)
        keys[lo:hi] = (hash_rows(store[lo:hi]) >> shift) << np.uint64(32)
        keys[lo:hi] |= np.arange(lo, hi, dtype=np.uint64)
    keys.sort()
    for lo in range(0, rows, batch):
        part = keys[lo : lo + batch]
        index.insert_at(part & np.uint64(0xFFFFFFFF), (part >> np.uint64(32)).view(np.int64))
    return index


def bits_for(states: int) -> int:
    """Table size (log2) that keeps ``states`` at most a quarter full."""
    return max(10, (4 * max(states, 1) - 1).bit_length())
