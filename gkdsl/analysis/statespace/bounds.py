"""Place bounds from a positive sub-invariant, found by LP and checked in exact arithmetic.

A vector y >= 1 with ``C y <= 0`` (a P-invariant covering every place is one)
bounds every reachable marking by ``y.M0 / y_p``; the explorer never widens a
lane past that bound, and without one it looks for a pumping sequence instead.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from gkdsl.analysis.statespace.packing import TOKEN_CEILING
from gkdsl.net.model import Net


@dataclass(frozen=True, eq=False)
class ProvedBounds:
    """place_bounds' answer, computed once for both the explorer and marking_bound."""

    per_place: np.ndarray | None  # None: no positive sub-invariant was found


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
    return np.array([min(total // w, TOKEN_CEILING) for w in y], dtype=np.int64)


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


def repeated_firings(net: Net, plain: bool) -> tuple[int, str] | None:
    """A proved lower bound on the reachable markings, and the transition that shows it.

    Firing one transition t again and again from the initial marking reaches
    M0 + i * C[t] for i = 0..k, all different when C[t] != 0, where k is how
    often t stays enabled. With tokens near 2**62 that is astronomically many
    markings, known before exploring a single one. The argument needs t's
    enabling to depend on its inputs alone: no inhibitor arcs, no capacities, and
    (unless ``plain``, the P/T semantics) no immediate transitions to preempt it.
    Returns None when no transition gives a finite bound above 1.
    """
    if net.inhibit.any() or any(p.capacity for p in net.places):
        return None
    if not plain and any(t.immediate for t in net.transitions):
        return None
    m0 = [int(p.initial) for p in net.places]
    best: tuple[int, str] | None = None
    for i, t in enumerate(net.transitions):
        pre = [int(v) for v in net.pre[i]]
        change = [int(v) for v in net.incidence[i]]
        if any(c < 0 for c in change) and all(m >= w for m, w in zip(m0, pre, strict=True)):
            # enabled at M0 + j*C while M0[p] + j*C[p] >= pre[p] for every p with C[p] < 0
            k = min((m - w) // -c + 1 for m, w, c in zip(m0, pre, change, strict=True) if c < 0)
            if best is None or k + 1 > best[0]:
                best = (k + 1, t.label)
    return best


_COUNT_WORK = 200_000  # big-integer additions one support's exact count may take


def marking_bound(
    net: Net, bounds: np.ndarray | None, flows: Sequence[tuple[Sequence[int], int]]
) -> int | None:
    """An upper bound on the reachable markings, known before exploring; None if unproved.

    ``flows`` are P-semiflows (y, y.M0): every reachable marking keeps y.M = y.M0. A
    place's count is at most its proven bound (``bounds``, from place_bounds), at most
    y.M0 // y_p for each semiflow y through it, and at most its capacity (or its initial
    count, if above). Places are split into blocks: the supports of some pairwise
    disjoint semiflows, and one block per remaining place. A marking is its counts on
    each block, so the product over blocks of the counts each can take is a bound: on a
    semiflow's support, the vectors with y.v = y.M0 within the place bounds (counted
    exactly, C(k + |S| - 1, |S| - 1) for unit weights and no tighter place bound), on a
    lone place, its bound + 1. Semiflows are picked greedily, the largest saving first.
    """
    places = len(net.places)
    cap = _place_caps(net, bounds, flows)
    if cap is None:
        return None
    lone = [c + 1 for c in cap]
    picks: list[tuple[float, list[int], int]] = []
    for y, k in flows:
        support = [p for p in range(places) if y[p]]
        count = _solutions([y[p] for p in support], [cap[p] for p in support], k)
        if count is None or not support:
            continue
        saving = sum(math.log(lone[p]) for p in support) - math.log(max(count, 1))
        if saving > 0:
            picks.append((-saving, support, count))
    picks.sort(key=lambda pick: (pick[0], pick[1]))
    taken = [False] * places
    total = 1
    for _, support, count in picks:
        if not any(taken[p] for p in support):
            for p in support:
                taken[p] = True
            total *= count
    for p in range(places):
        if not taken[p]:
            total *= lone[p]
    return total


def _place_caps(
    net: Net, bounds: np.ndarray | None, flows: Sequence[tuple[Sequence[int], int]]
) -> list[int] | None:
    """The most tokens each place can hold by the bounds, the semiflows, the capacities."""
    unknown = -1
    cap = [unknown] * len(net.places) if bounds is None else [int(b) for b in bounds.tolist()]

    def tighten(p: int, most: int) -> None:
        cap[p] = most if cap[p] == unknown else min(cap[p], most)

    for y, k in flows:
        for p, w in enumerate(y):
            if w:
                tighten(p, k // w)
    for p, place in enumerate(net.places):
        if place.capacity > 0:
            tighten(p, max(place.capacity, place.initial))
    return None if unknown in cap else cap


def _solutions(weights: list[int], caps: list[int], total: int) -> int | None:
    """How many v with 0 <= v_i <= caps[i] have sum(weights[i] * v_i) == total.

    Unit weights with no cap below the total: stars and bars. Otherwise a count by
    dynamic programming over the partial sums, or None when that would be too long."""
    if all(w == 1 for w in weights) and all(c >= total for c in caps):
        return math.comb(total + len(weights) - 1, len(weights) - 1) if weights else int(
            total == 0)
    if (total + 1) * len(weights) > _COUNT_WORK:
        return None
    ways = [1] + [0] * total
    for w, c in zip(weights, caps, strict=True):
        # add v copies of w for v = 0..c: a sliding sum over each residue class of w
        new = [0] * (total + 1)
        for r in range(min(w, total + 1)):
            window = 0
            chain = list(range(r, total + 1, w))
            for i, j in enumerate(chain):
                window += ways[j]
                if i > c:
                    window -= ways[chain[i - c - 1]]
                new[j] = window
        ways = new
    return ways[total]
