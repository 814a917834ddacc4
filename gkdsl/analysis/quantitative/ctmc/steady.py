"""Long-run distribution: bottom components, absorption into each, stationary distributions."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from gkdsl.analysis.quantitative.ctmc.chain import TangibleChain
from gkdsl.analysis.quantitative.ctmc.linalg import Method, solver


@dataclass(frozen=True)
class SteadyState:
    """The long-run behaviour of a tangible chain.

    ``component[s]`` numbers the bottom strongly connected component (recurrent
    class) of tangible marking ``s``, -1 for a transient marking. ``within`` is
    the stationary distribution inside each component; ``absorption[k]`` the
    probability, from the initial distribution, of ending in component ``k``;
    ``distribution`` their mixture, the limit of the time-average distribution.
    """

    chain: TangibleChain
    distribution: np.ndarray  # (n,)
    component: np.ndarray  # (n,) bottom component of each marking, or -1
    absorption: np.ndarray  # (components,)
    within: np.ndarray  # (n,) stationary distribution inside each component
    residual: float  # ||distribution Q||_inf
    method: str

    @property
    def ergodic(self) -> bool:
        """One recurrent class (transient markings may lead into it)."""
        return int(self.absorption.shape[0]) == 1

    @cached_property
    def vanishing_visits(self) -> np.ndarray:
        return self.chain.vanishing_visits(self.distribution)


def steady_state(chain: TangibleChain, method: Method = "auto") -> SteadyState:
    """Long-run distribution: solved per bottom component, mixed by absorption."""
    q = chain.generator
    n = chain.size
    component = _bottom_components(q)
    bottoms = int(component.max()) + 1
    absorption = _absorption_into(q, chain.initial, component, bottoms, method)
    within = np.zeros(n)
    methods: set[str] = set()
    sizes = np.bincount(component[component >= 0], minlength=bottoms)
    within[(component >= 0) & (sizes[component] == 1)] = 1.0
    for k in np.flatnonzero(sizes > 1):
        members = np.flatnonzero(component == k)
        pi, used = _stationary(q[members][:, members].tocsr(), method)
        within[members] = pi
        methods.add(used)
    distribution = np.where(component >= 0, within * absorption[component], 0.0)
    residual = float(np.max(np.abs(q.T @ distribution))) if n else 0.0
    return SteadyState(
        chain=chain,
        distribution=distribution,
        component=component,
        absorption=absorption,
        within=within,
        residual=residual,
        method=", ".join(sorted(methods)) or "trivial",
    )


def _bottom_components(q: sp.csr_matrix) -> np.ndarray:
    """Number the bottom SCCs 0..k-1; -1 for markings in other components."""
    count, labels = connected_components(q, directed=True, connection="strong")
    coo = q.tocoo()
    cross = labels[coo.row] != labels[coo.col]
    leaves = np.zeros(count, dtype=bool)
    leaves[labels[coo.row[cross]]] = True
    number = np.full(count, -1, dtype=np.int64)
    bottom = np.flatnonzero(~leaves)
    number[bottom] = np.arange(bottom.size)
    return number[labels]


def _absorption_into(
    q: sp.csr_matrix, initial: np.ndarray, component: np.ndarray, bottoms: int, method: Method
) -> np.ndarray:
    """P(end in component k) = initial mass in k + flow from transient markings.

    z = alpha_N (-Q_NN)^-1 is the expected time spent in each transient marking;
    z Q_{N,k} 1 is then the flow into component k.
    """
    transient = component < 0
    mass = initial.copy()
    if np.any(initial[transient] > 0):
        qn = q[transient].tocsr()
        z = solver(-qn[:, transient].T.tocsr(), method)(initial[transient])
        mass = mass + np.asarray(qn.T @ z).ravel()
    recurrent = ~transient
    totals = np.bincount(component[recurrent], weights=mass[recurrent], minlength=bottoms)
    return totals / totals.sum()


def _stationary(q: sp.csr_matrix, method: Method) -> tuple[np.ndarray, str]:
    """pi Q = 0, sum pi = 1 for an irreducible generator.

    Fixing pi[0] = 1 and dropping the balance equation of state 0 (implied by the
    others, as the rows of Q sum to zero) leaves a nonsingular M-matrix system.
    """
    n = q.shape[0]
    if n == 1:
        return np.ones(1), "trivial"
    qt = q.T.tocsr()
    solve = solver(-qt[1:, 1:], method)
    rest = solve(np.asarray(qt[1:, 0].toarray(), dtype=float).ravel())
    pi = np.concatenate(([1.0], np.clip(rest, 0.0, None)))
    return pi / pi.sum(), solve.method
