"""Bit-packed markings: each place's lane of bits in 64-bit words, packing, unpacking, covering.

Place p gets a lane of a few bits; lanes are packed into 64-bit words (lanes never
straddle words) and the explorer stores the words -- one word for most robot nets.
Lanes start as wide as the fullest initial place and widen as soon as some enabled
firing would overflow one, but never past the bound a positive sub-invariant proves.
Firing is word arithmetic: ``word - pre + post`` is exact lane by lane, because
enabledness rules out borrows and the lane widths rule out carries.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from gkdsl.source.diagnostics import GkError, error

_LANE_TYPES: tuple[type[np.unsignedinteger], ...] = (np.uint8, np.uint16, np.uint32, np.uint64)
# Counts stay below 2**62 so that int64 arithmetic on them (bounds, deltas) is exact.
TOKEN_CEILING = 2**62
MAX_WIDTH = 62


@dataclass(frozen=True)
class Layout:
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
        # Places fill words in order: each word's lanes are one slice of columns, cut
        # from the word by broadcasting (a gather of each lane's word is much slower).
        out = np.empty((words.shape[0], self.width.size), dtype=self.lane_type)
        lane_max = self.lane_max.astype(np.uint64)
        bounds = [*self.starts.tolist(), self.width.size]
        for a, b in itertools.pairwise(bounds):
            w = int(self.word[a])
            lanes = words[:, w : w + 1] >> self.shift[a:b]
            lanes &= lane_max[a:b]
            out[:, a:b] = lanes
        return out


def lane_layout(widths: np.ndarray) -> Layout:
    word = np.zeros(widths.size, dtype=np.intp)
    shift = np.zeros(widths.size, dtype=np.uint64)
    w, offset = 0, 0
    for p, bits in enumerate(widths.tolist()):
        if offset + bits > 64:
            w, offset = w + 1, 0
        word[p], shift[p] = w, offset
        offset += bits
    starts = np.flatnonzero(np.r_[True, word[1:] != word[:-1]]) if widths.size else word
    return Layout(widths.astype(np.int64), word, shift, w + 1, starts.astype(np.intp))


def bits_needed(values: np.ndarray) -> np.ndarray:
    """Bits needed to hold each non-negative value (0 for 0)."""
    return np.array([int(v).bit_length() for v in values.tolist()], dtype=np.int64)


def too_many_tokens() -> GkError:
    return error(
        "GK503",
        f"state-space limit reached: a place would hold {TOKEN_CEILING:,} tokens or more, "
        "beyond what the explorer represents",
    )
