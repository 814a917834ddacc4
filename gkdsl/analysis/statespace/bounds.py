"""Place bounds from a positive sub-invariant, found by LP and checked in exact arithmetic.

A vector y >= 1 with ``C y <= 0`` (a P-invariant covering every place is one)
bounds every reachable marking by ``y.M0 / y_p``; the explorer never widens a
lane past that bound, and without one it looks for a pumping sequence instead.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from gkdsl.analysis.statespace.packing import TOKEN_CEILING
from gkdsl.net.model import Net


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
