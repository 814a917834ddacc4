"""P- and T-semiflows of a net, in exact integer arithmetic.

A P-semiflow is a vector y >= 0, y != 0, with y^T C = 0: the weighted token
count y.M is the same in every reachable marking (it equals y.M0). A
T-semiflow is x >= 0, x != 0, with C x = 0: firing each transition x_t times
brings a marking back to itself. (Here C is the place-by-transition incidence
matrix; :attr:`Net.incidence` stores its transpose.) Inhibitor arcs do not
move tokens, so they play no part.

The minimal-support semiflows are computed with the Farkas algorithm as
refined by Martinez and Silva: eliminate one column of C at a time by
combining rows of opposite sign, and keep only rows whose support is minimal.
The rows kept after each step are exactly the minimal-support solutions for
the columns eliminated so far, so two rows never share a support and no row
contains another's. Python integers keep the arithmetic exact. The number of
minimal semiflows can grow exponentially with the net, so the row count is
capped and an incomplete result says so instead of running for hours.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from math import gcd

import numpy as np

from gkdsl.net.model import Net

DEFAULT_MAX_ROWS = 20_000
_PAIRS_PER_ROW = 50  # combinations tried per allowed row before giving up

_Sparse = dict[int, int]  # index -> non-zero integer


@dataclass(frozen=True, slots=True)
class Semiflow:
    vector: tuple[int, ...]  # a weight per place (P) or per transition (T), in net order
    support: tuple[str, ...]  # ids of the nodes with a non-zero weight, in net order
    constant: int | None  # y.M0, the conserved weighted token count; None for T-semiflows

    @property
    def weights(self) -> dict[str, int]:
        """Node id -> weight for the support, the form conserved() takes."""
        return dict(zip(self.support, (w for w in self.vector if w), strict=True))


@dataclass(frozen=True, slots=True)
class Semiflows:
    kind: str  # "P" or "T"
    flows: tuple[Semiflow, ...]
    complete: bool  # False: the row limit was hit and ``flows`` may miss some
    message: str = ""


@dataclass(frozen=True, slots=True)
class InvariantCheck:
    conserved: bool  # y^T C = 0 exactly
    constant: int  # y.M0
    breaking: tuple[str, ...]  # ids of the transitions that change y.M


@dataclass(slots=True)
class _Row:
    rest: _Sparse  # the part of y^T C (or C x) not yet eliminated
    flow: _Sparse  # the semiflow being built: weight per row index
    mask: np.ndarray  # (words,) uint64: the support of ``flow`` as a bit set


class _Supports:
    """Supports as rows of 64-bit words, so that "is a stored support inside this one?"
    is one vectorised test over all stored rows rather than a Python loop per row:
    that test is where the Farkas algorithm spends its time."""

    _BATCH_WORDS = 1 << 22  # words compared at once in inside_any_of: bounds the memory

    def __init__(self, words: int, masks: Iterable[np.ndarray] = ()) -> None:
        rows = list(masks)
        self._bits = np.array(rows, dtype=np.uint64).reshape(len(rows), words)
        self._alive = np.ones(len(rows), dtype=bool)
        self._size = len(rows)

    def contains_inside(self, mask: np.ndarray) -> bool:
        """Some live stored support is a subset of ``mask``."""
        bits = self._bits[: self._size]
        inside = np.all((bits & mask) == bits, axis=1) & self._alive[: self._size]
        return bool(inside.any())

    def inside_any_of(self, masks: np.ndarray) -> np.ndarray:
        """(len(masks),) bool: some live stored support is a subset of each mask."""
        bits = self._bits[: self._size][self._alive[: self._size]]
        found = np.zeros(len(masks), dtype=bool)
        if bits.size == 0:
            return found
        step = max(1, self._BATCH_WORDS // bits.size)
        for lo in range(0, len(masks), step):
            chunk = masks[lo : lo + step]
            inside = np.all((bits[None, :, :] & chunk[:, None, :]) == bits[None, :, :], axis=2)
            found[lo : lo + step] = inside.any(axis=1)
        return found

    def drop_supersets(self, mask: np.ndarray) -> np.ndarray:
        """Forget the live supports that contain ``mask``; return their indices."""
        bits = self._bits[: self._size]
        hits = np.all((bits & mask) == mask, axis=1) & self._alive[: self._size]
        self._alive[: self._size][hits] = False
        return np.flatnonzero(hits)

    def add(self, mask: np.ndarray) -> None:
        if self._size == len(self._bits):
            grown = max(16, 2 * len(self._bits))
            self._bits = np.resize(self._bits, (grown, self._bits.shape[1]))
            self._alive = np.resize(self._alive, grown)
        self._bits[self._size] = mask
        self._alive[self._size] = True
        self._size += 1


# -- the Farkas algorithm ------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Outcome:
    flows: tuple[_Sparse, ...]
    complete: bool
    eliminated: int
    columns: int


def _unit_mask(index: int, words: int) -> np.ndarray:
    mask = np.zeros(words, dtype=np.uint64)
    mask[index // 64] = np.uint64(1) << np.uint64(index % 64)
    return mask


def _farkas(matrix: list[_Sparse], columns: int, max_rows: int) -> _Outcome:
    """Minimal-support y >= 0 with sum_i y_i * matrix[i] = 0, rows given sparsely."""
    words = max(1, -(-len(matrix) // 64))
    rows = [_Row(dict(r), {i: 1}, _unit_mask(i, words)) for i, r in enumerate(matrix)]
    remaining = set(range(columns))
    eliminated = 0
    while remaining:
        column = _cheapest_column(rows, remaining)
        remaining.discard(column)
        next_rows = _eliminate(rows, column, max_rows, words)
        if next_rows is None:
            done = tuple(r.flow for r in rows if not r.rest)
            return _Outcome(done, False, eliminated, columns)
        rows = next_rows
        eliminated += 1
    return _Outcome(tuple(r.flow for r in rows), True, eliminated, columns)


def _cheapest_column(rows: list[_Row], remaining: set[int]) -> int:
    """The column whose elimination adds the fewest rows: the usual heuristic that
    keeps the intermediate matrices small on nets built from state machines."""
    positive = dict.fromkeys(remaining, 0)
    negative = dict.fromkeys(remaining, 0)
    for row in rows:
        for column, value in row.rest.items():
            if value > 0:
                positive[column] += 1
            else:
                negative[column] += 1
    return min(
        sorted(remaining),
        key=lambda c: positive[c] * negative[c] - positive[c] - negative[c],
    )


def _eliminate(rows: list[_Row], column: int, max_rows: int, words: int) -> list[_Row] | None:
    """Rows with a zero in ``column``: the old zero ones and minimal combinations."""
    zero = [r for r in rows if column not in r.rest]
    positive = [r for r in rows if r.rest.get(column, 0) > 0]
    negative = [r for r in rows if r.rest.get(column, 0) < 0]
    if len(positive) * len(negative) > max_rows * _PAIRS_PER_ROW:
        return None  # even if most pairs were pruned, trying them all would take too long
    old = _Supports(words, (r.mask for r in zero))
    new = _Supports(words)
    negative_masks = np.array([r.mask for r in negative], dtype=np.uint64).reshape(-1, words)
    combined: list[_Row | None] = []
    live = 0
    for a in positive:
        masks = negative_masks | a.mask
        # An old row cannot have a support strictly inside a new one's (it was minimal
        # for fewer columns), so the only pruning is of new rows containing old ones.
        keep = ~old.inside_any_of(masks)
        for j in np.flatnonzero(keep):
            b, mask = negative[j], masks[j].copy()
            if new.contains_inside(mask):
                continue
            for index in new.drop_supersets(mask):
                combined[index] = None
                live -= 1
            combined.append(_combine(a, b, column, mask))
            new.add(mask)
            live += 1
            if len(zero) + live > max_rows:
                return None
    return zero + [r for r in combined if r is not None]


def _combine(a: _Row, b: _Row, column: int, mask: np.ndarray) -> _Row:
    """|b_j| * a + a_j * b, divided by the gcd of its entries: zero in ``column``."""
    ka, kb = -b.rest[column], a.rest[column]
    rest = _add(a.rest, ka, b.rest, kb)
    flow = _add(a.flow, ka, b.flow, kb)
    divisor = 0
    for value in (*rest.values(), *flow.values()):
        divisor = gcd(divisor, value)
    if divisor > 1:
        rest = {k: v // divisor for k, v in rest.items()}
        flow = {k: v // divisor for k, v in flow.items()}
    return _Row(rest, flow, mask)


def _add(x: _Sparse, kx: int, y: _Sparse, ky: int) -> _Sparse:
    out = {k: kx * v for k, v in x.items()}
    for k, v in y.items():
        total = out.get(k, 0) + ky * v
        if total:
            out[k] = total
        else:
            out.pop(k, None)
    return out


# -- public API ------------------------------------------------------------------------


def _incidence(net: Net) -> list[list[int]]:
    """C[t][p] as Python integers, so that nothing below can overflow."""
    return [[int(v) for v in row] for row in net.incidence.tolist()]


def p_semiflows(net: Net, max_rows: int = DEFAULT_MAX_ROWS) -> Semiflows:
    """Minimal P-semiflows y (y^T C = 0), each with its constant y.M0."""
    incidence = _incidence(net)
    by_place = [
        {t: row[p] for t, row in enumerate(incidence) if row[p]} for p in range(len(net.places))
    ]
    outcome = _farkas(by_place, len(net.transitions), max_rows)
    initial = [p.initial for p in net.places]
    ids = [p.id for p in net.places]
    flows = [_semiflow(f, ids, initial) for f in outcome.flows]
    return _result("P", flows, outcome, max_rows, "transitions")


def t_semiflows(net: Net, max_rows: int = DEFAULT_MAX_ROWS) -> Semiflows:
    """Minimal T-semiflows x (C x = 0): firing counts that reproduce a marking."""
    by_transition = [{p: v for p, v in enumerate(row) if v} for row in _incidence(net)]
    outcome = _farkas(by_transition, len(net.places), max_rows)
    ids = [t.id for t in net.transitions]
    flows = [_semiflow(f, ids, None) for f in outcome.flows]
    return _result("T", flows, outcome, max_rows, "places")


def _semiflow(flow: _Sparse, ids: list[str], initial: list[int] | None) -> Semiflow:
    vector = tuple(flow.get(i, 0) for i in range(len(ids)))
    support = tuple(ids[i] for i in sorted(flow))
    constant = None
    if initial is not None:
        constant = sum(w * m for w, m in zip(vector, initial, strict=True))
    return Semiflow(vector, support, constant)


def _result(
    kind: str, flows: list[Semiflow], outcome: _Outcome, max_rows: int, columns: str
) -> Semiflows:
    # Sorted by support, so that the output does not depend on the elimination order.
    ordered = tuple(sorted(flows, key=lambda f: ([w == 0 for w in f.vector], f.vector)))
    if outcome.complete:
        return Semiflows(kind, ordered, True)
    message = (
        f"stopped computing {kind}-semiflows after eliminating {outcome.eliminated} of "
        f"{outcome.columns} {columns}: more than {max_rows} candidate vectors (their number "
        f"can grow exponentially with the net); the {len(ordered)} listed are minimal "
        "semiflows but others may be missing. Raise the limit, or check a given "
        "invariant with conserved()"
    )
    return Semiflows(kind, ordered, False, message)


def _weight_vector(net: Net, weights: Mapping[str, int]) -> list[int]:
    unknown = sorted(set(weights) - set(net.place_index))
    if unknown:
        raise ValueError(f"not places of the net: {', '.join(unknown)}")
    return [int(weights.get(p.id, 0)) for p in net.places]


def check_invariant(net: Net, weights: Mapping[str, int]) -> InvariantCheck:
    """Whether sum_p w_p M(p) is conserved by every transition, and its value y.M0."""
    y = _weight_vector(net, weights)
    breaking = tuple(
        t.id
        for t, row in zip(net.transitions, _incidence(net), strict=True)
        if sum(w * c for w, c in zip(y, row, strict=True)) != 0
    )
    constant = sum(w * p.initial for w, p in zip(y, net.places, strict=True))
    return InvariantCheck(not breaking, constant, breaking)


def conserved(net: Net, weights: Mapping[str, int]) -> bool:
    """y^T C = 0 exactly: e.g. an exclusive group {a: 1, b: 1, c: 1} is a P-invariant."""
    return check_invariant(net, weights).conserved


def invariant_constant(net: Net, weights: Mapping[str, int]) -> int:
    """y.M0: the value the weighted token count keeps if the weights are conserved."""
    return check_invariant(net, weights).constant
