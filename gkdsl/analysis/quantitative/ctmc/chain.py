"""The tangible CTMC of a GSPN reachability graph, built by eliminating its vanishing markings.

The reachability graph (GSPN semantics) has tangible markings, where time passes
and exponential transitions race, and vanishing markings, left at once by one of
the enabled immediate transitions of the highest priority, chosen by weight.
:func:`tangible_chain` eliminates the vanishing markings: for every vanishing
marking it solves for the probability of ending in each tangible marking (the
absorption matrix ``X``), so a tangible marking whose firing enters a vanishing
marking gets that rate spread over the tangible markings where the immediate
firings end. Loops of vanishing markings are solved as linear systems (sparse LU
per strongly connected component, small ones batched), never by enumerating
paths; a vanishing component that no firing leaves is a timeless trap (GK504).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import breadth_first_order

from gkdsl.analysis.graph import ReachabilityGraph
from gkdsl.analysis.quantitative.ctmc.firing import firing_edges
from gkdsl.analysis.quantitative.ctmc.linalg import sparse_matrix
from gkdsl.analysis.quantitative.ctmc.vanishing import vanishing_exits


@dataclass(frozen=True)
class TangibleChain:
    """The CTMC over the tangible markings of a GSPN reachability graph.

    ``n`` tangible and ``v`` vanishing markings; ``index`` and ``vanishing_index``
    map a graph state to its position in either set (-1 when it is not there:
    the other kind, or not reachable under the semantics used).
    """

    graph: ReachabilityGraph
    generator: sp.csr_matrix  # Q (n, n): off-diagonal rates, rows sum to zero
    initial: np.ndarray  # (n,) distribution just after time 0
    tangible: np.ndarray  # (n,) graph state of each tangible marking
    index: np.ndarray  # (states,) tangible position of a state, or -1
    vanishing: np.ndarray  # (v,) graph state of each vanishing marking
    vanishing_index: np.ndarray  # (states,) vanishing position of a state, or -1
    to_vanishing: sp.csr_matrix  # R_TV (n, v): rates from tangible into vanishing
    among_vanishing: sp.csr_matrix  # P_VV (v, v): branching probabilities
    exits: sp.csr_matrix  # X (v, n): where the immediate firings from each end
    edge_value: np.ndarray  # (edges,) rate from tangible, probability from vanishing
    exit_rate: np.ndarray  # (n,) total firing rate out of each tangible marking

    @property
    def size(self) -> int:
        return int(self.tangible.shape[0])

    @cached_property
    def _vanishing_lu(self) -> spla.SuperLU | None:
        """LU of (I - P_VV)^T, for the rates of visits to vanishing markings."""
        v = self.vanishing.shape[0]
        if v == 0:
            return None
        system = (sp.identity(v, format="csr") - self.among_vanishing).T.tocsc()
        return spla.splu(system)

    def vanishing_visits(self, distribution: np.ndarray) -> np.ndarray:
        """Rate of visits to each vanishing marking when tangible markings have
        probabilities ``distribution``: what enters from tangible markings plus
        what the immediate firings pass on, nu = (pi R_TV)(I - P_VV)^-1."""
        lu = self._vanishing_lu
        if lu is None:
            return np.zeros(0)
        inflow = np.asarray(self.to_vanishing.T @ distribution, dtype=float).ravel()
        return np.asarray(lu.solve(inflow), dtype=float)


def tangible_chain(graph: ReachabilityGraph, absorbing: np.ndarray | None = None) -> TangibleChain:
    """Eliminate the vanishing markings of ``graph`` into a CTMC.

    ``absorbing`` (a boolean mask over the graph's states) turns those states into
    tangible markings with no way out: reachability questions use it.
    """
    edges = firing_edges(graph, absorbing)
    alive = _alive(graph, edges.keep) if edges.restricted else np.ones(graph.states, dtype=bool)
    keep = edges.keep & alive[graph.src]
    tangible = np.flatnonzero(~edges.vanishing & alive)
    vanishing = np.flatnonzero(edges.vanishing & alive)
    parts = _Parts.of(graph, keep, edges.value, tangible, vanishing)
    exits = vanishing_exits(graph, vanishing, parts.p_vv, parts.p_vt)
    value = np.zeros(graph.edges)
    value[keep] = edges.value[keep]
    return TangibleChain(
        graph=graph,
        generator=_generator(parts.r_tt + parts.r_tv @ exits),
        initial=_initial(parts.index, parts.vindex, exits, tangible.size),
        tangible=tangible,
        index=parts.index,
        vanishing=vanishing,
        vanishing_index=parts.vindex,
        to_vanishing=parts.r_tv,
        among_vanishing=parts.p_vv,
        exits=exits,
        edge_value=value,
        exit_rate=parts.exit_rate,
    )


@dataclass(frozen=True)
class _Parts:
    """The kept edges split by the kinds of their ends: rates out of tangible
    markings (into tangible or vanishing ones), probabilities out of vanishing ones."""

    index: np.ndarray
    vindex: np.ndarray
    r_tt: sp.csr_matrix
    r_tv: sp.csr_matrix
    p_vt: sp.csr_matrix
    p_vv: sp.csr_matrix
    exit_rate: np.ndarray

    @staticmethod
    def of(
        graph: ReachabilityGraph,
        keep: np.ndarray,
        value: np.ndarray,
        tangible: np.ndarray,
        vanishing: np.ndarray,
    ) -> _Parts:
        index = _positions(graph.states, tangible)
        vindex = _positions(graph.states, vanishing)
        src, dst, val = graph.src[keep], graph.dst[keep], value[keep]
        from_t, into_t = index[src] >= 0, index[dst] >= 0
        n, v = tangible.size, vanishing.size

        def block(mask: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> sp.csr_matrix:
            shape = (n if rows is index else v, n if cols is index else v)
            return sparse_matrix(rows[src[mask]], cols[dst[mask]], val[mask], *shape)

        return _Parts(
            index=index,
            vindex=vindex,
            r_tt=block(from_t & into_t, index, index),
            r_tv=block(from_t & ~into_t, index, vindex),
            p_vt=block(~from_t & into_t, vindex, index),
            p_vv=block(~from_t & ~into_t, vindex, vindex),
            exit_rate=np.bincount(index[src[from_t]], weights=val[from_t], minlength=n),
        )


def _alive(graph: ReachabilityGraph, keep: np.ndarray) -> np.ndarray:
    """States reachable from state 0 through kept edges."""
    adjacency = sparse_matrix(
        graph.src[keep], graph.dst[keep], np.ones(int(keep.sum())), graph.states, graph.states
    )
    order = breadth_first_order(adjacency, 0, directed=True, return_predecessors=False)
    alive = np.zeros(graph.states, dtype=bool)
    alive[order] = True
    return alive


def _positions(states: int, members: np.ndarray) -> np.ndarray:
    where = np.full(states, -1, dtype=np.int64)
    where[members] = np.arange(members.shape[0])
    return where


def _generator(rates: sp.csr_matrix) -> sp.csr_matrix:
    """Drop self-loops (they do not change the marking) and set the diagonal."""
    rates = rates.tocoo()
    off = rates.row != rates.col
    n = rates.shape[0]
    q = sparse_matrix(rates.row[off], rates.col[off], rates.data[off], n, n)
    out = np.asarray(q.sum(axis=1)).ravel()
    return (q - sp.diags(out, format="csr")).tocsr()


def _initial(index: np.ndarray, vindex: np.ndarray, exits: sp.csr_matrix, n: int) -> np.ndarray:
    if index[0] >= 0:
        start = np.zeros(n)
        start[index[0]] = 1.0
        return start
    return np.asarray(exits[int(vindex[0])].toarray(), dtype=float).ravel()
