"""Quantitative analysis of a GSPN: its tangible CTMC and what that chain says.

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

On the tangible chain: the long-run distribution (bottom components, absorption
into each, stationary distribution within each), transient distributions,
probabilities and times of reaching a condition, expected tokens and throughputs.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Literal

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import breadth_first_order, connected_components

from gkdsl.analysis.graph import Condition, ReachabilityGraph, Semantics
from gkdsl.net.model import Net, Server, Transition
from gkdsl.source.diagnostics import error
from gkdsl.source.span import Span

# Systems up to this size are solved by sparse LU. The limit is low because the
# chains of closed nets are grid-like and LU fill-in grows fast on them: a
# 6-queue ring takes 0.1 s at 3,000 states but 5 s at 12,000.
DIRECT_LIMIT = 3_000
# Largest ||a x - b||_inf / ||b||_inf accepted from an iterative solver.
ITERATIVE_TOLERANCE = 1e-9

Method = Literal["auto", "direct", "iterative"]


# -- the tangible chain -------------------------------------------------------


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
    edges = _edges(graph, absorbing)
    alive = _alive(graph, edges.keep) if edges.restricted else np.ones(graph.states, dtype=bool)
    keep = edges.keep & alive[graph.src]
    tangible = np.flatnonzero(~edges.vanishing & alive)
    vanishing = np.flatnonzero(edges.vanishing & alive)
    parts = _Parts.of(graph, keep, edges.value, tangible, vanishing)
    exits = _absorption(graph, vanishing, parts.p_vv, parts.p_vt)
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
            return _sparse(rows[src[mask]], cols[dst[mask]], val[mask], *shape)

        return _Parts(
            index=index,
            vindex=vindex,
            r_tt=block(from_t & into_t, index, index),
            r_tv=block(from_t & ~into_t, index, vindex),
            p_vt=block(~from_t & into_t, vindex, index),
            p_vv=block(~from_t & ~into_t, vindex, vindex),
            exit_rate=np.bincount(index[src[from_t]], weights=val[from_t], minlength=n),
        )


@dataclass(frozen=True)
class _Edges:
    keep: np.ndarray  # (edges,) the edge is a firing under GSPN semantics
    value: np.ndarray  # (edges,) its rate or branching probability
    vanishing: np.ndarray  # (states,) the state is left by immediate firings
    restricted: bool  # some edges were dropped, so some states may be unreachable


def _edges(graph: ReachabilityGraph, absorbing: np.ndarray | None) -> _Edges:
    """Which edges are GSPN firings, with their rates or probabilities."""
    net = graph.net
    _check_rates(graph)
    immediate = np.array([t.immediate for t in net.transitions], dtype=bool)
    priority = np.array([t.priority for t in net.transitions], dtype=np.int64)
    edge_immediate = immediate[graph.transition] if graph.edges else np.zeros(0, dtype=bool)
    # A state is vanishing when an immediate transition leaves it; deriving this
    # from the edges (rather than trusting a flag) also makes a PT graph usable.
    vanishing = np.zeros(graph.states, dtype=bool)
    vanishing[graph.src[edge_immediate]] = True
    if absorbing is not None:
        vanishing &= ~absorbing
    keep = np.where(vanishing[graph.src], edge_immediate, ~edge_immediate)
    keep &= _top_priority(graph, priority, edge_immediate)
    if absorbing is not None:
        keep &= ~absorbing[graph.src]
    value = np.where(vanishing[graph.src], _branching(graph, keep), _rates(graph, edge_immediate))
    restricted = absorbing is not None or graph.semantics is not Semantics.GSPN
    return _Edges(keep=keep, value=value, vanishing=vanishing, restricted=restricted)


def _check_rates(graph: ReachabilityGraph) -> None:
    used = np.unique(graph.transition)
    for t in (graph.net.transitions[i] for i in used):
        if not (math.isfinite(t.rate) and t.rate > 0):
            what = "weight" if t.immediate else "rate"
            raise error("GK301", f"transition {t.label!r} has {what} {t.rate!r}", _span(t))


def _top_priority(graph: ReachabilityGraph, priority: np.ndarray, imm: np.ndarray) -> np.ndarray:
    """Immediate edges of a lower priority than another immediate edge of the same
    state do not fire (only in PT graphs; a GSPN graph has none)."""
    if not graph.edges:
        return np.zeros(0, dtype=bool)
    edge_priority = np.where(imm, priority[graph.transition], np.iinfo(np.int64).min)
    best = np.full(graph.states, np.iinfo(np.int64).min)
    np.maximum.at(best, graph.src, edge_priority)
    return np.asarray(~imm | (edge_priority == best[graph.src]), dtype=bool)


def _branching(graph: ReachabilityGraph, keep: np.ndarray) -> np.ndarray:
    """Weight of each kept edge over the total weight kept at its source."""
    weight = np.array([t.rate for t in graph.net.transitions], dtype=float)
    w = np.where(keep, weight[graph.transition], 0.0) if graph.edges else np.zeros(0)
    total = np.bincount(graph.src, weights=w, minlength=graph.states)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(keep, w / total[graph.src], 0.0)


def _rates(graph: ReachabilityGraph, imm: np.ndarray) -> np.ndarray:
    """Rate of each exponential edge, times the enabling degree under infinite server."""
    return np.where(imm, 0.0, edge_values(graph))


def edge_values(graph: ReachabilityGraph) -> np.ndarray:
    """(edges,) the weight of each immediate edge, the rate of each exponential one
    (times its enabling degree under infinite server). GK301 for a rate or weight
    that is not a positive number, as a net read from PNML may have."""
    _check_rates(graph)
    net = graph.net
    base = np.array([t.rate for t in net.transitions], dtype=float)
    value = base[graph.transition] if graph.edges else np.zeros(0)
    for i, t in enumerate(net.transitions):
        if t.immediate or t.server is not Server.INFINITE:
            continue
        mask = graph.transition == i
        if mask.any():
            value[mask] *= _enabling_degree(net, i, graph.markings[graph.src[mask]])
    return value


def _enabling_degree(net: Net, t: int, markings: np.ndarray) -> np.ndarray:
    """min over input places of floor(M[p] / pre[t, p]); 1 for a transition
    without input places, which would otherwise have an infinite rate."""
    inputs = np.flatnonzero(net.pre[t])
    if inputs.size == 0:
        return np.ones(markings.shape[0])
    tokens = markings[:, inputs].astype(np.int64)
    return np.asarray(np.min(tokens // net.pre[t, inputs], axis=1), dtype=float)


def _alive(graph: ReachabilityGraph, keep: np.ndarray) -> np.ndarray:
    """States reachable from state 0 through kept edges."""
    adjacency = _sparse(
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


def _sparse(rows: np.ndarray, cols: np.ndarray, vals: np.ndarray, n: int, m: int) -> sp.csr_matrix:
    """A csr matrix, summing duplicates (two transitions to the same marking)."""
    matrix = sp.csr_matrix((vals, (rows, cols)), shape=(n, m))
    matrix.sum_duplicates()
    return matrix


def _generator(rates: sp.csr_matrix) -> sp.csr_matrix:
    """Drop self-loops (they do not change the marking) and set the diagonal."""
    rates = rates.tocoo()
    off = rates.row != rates.col
    n = rates.shape[0]
    q = _sparse(rates.row[off], rates.col[off], rates.data[off], n, n)
    out = np.asarray(q.sum(axis=1)).ravel()
    return (q - sp.diags(out, format="csr")).tocsr()


def _initial(index: np.ndarray, vindex: np.ndarray, exits: sp.csr_matrix, n: int) -> np.ndarray:
    if index[0] >= 0:
        start = np.zeros(n)
        start[index[0]] = 1.0
        return start
    return np.asarray(exits[int(vindex[0])].toarray(), dtype=float).ravel()


# -- vanishing elimination ----------------------------------------------------


def _absorption(
    graph: ReachabilityGraph, vanishing: np.ndarray, p_vv: sp.csr_matrix, p_vt: sp.csr_matrix
) -> sp.csr_matrix:
    """X = (I - P_VV)^-1 P_VT, component by component from the tangible side.

    The components of the vanishing subgraph form a DAG; a component's level is
    the length of the longest path from it to the tangible markings. Levels are
    solved in order, each from the levels below: single markings (the common
    case) all at once, loops of vanishing markings by sparse LU, small loops
    batched into one block-diagonal LU.
    """
    v, n = p_vt.shape
    if v == 0:
        return sp.csr_matrix((0, n))
    count, labels = connected_components(p_vv, directed=True, connection="strong")
    _refuse_traps(graph, vanishing, p_vv, p_vt, count, labels)
    level = _levels(p_vv, count, labels)
    sizes = np.bincount(labels, minlength=count)
    kind = np.where(sizes == 1, _SINGLE, np.where(sizes <= SMALL_LOOP, _SMALL, _LARGE))
    # Order: by level, then by kind, each component's markings contiguous.
    order = np.lexsort((labels, kind[labels], level[labels]))
    p = p_vv[order][:, order].tocsr()
    b = p_vt[order].tocsr()
    lv = level[labels[order]]
    blocks: list[sp.csr_matrix] = []
    done = 0
    for k in range(int(lv.max()) + 1):
        end = int(np.searchsorted(lv, k, side="right"))
        below = sp.vstack(blocks, format="csr") if blocks else sp.csr_matrix((0, n))
        rhs = (b[done:end] + p[done:end, :done] @ below).tocsr()
        level_kinds = kind[labels[order[done:end]]]
        blocks.append(
            _solve_level(p[done:end, done:end], rhs, level_kinds, labels[order[done:end]])
        )
        done = end
    solved = sp.vstack(blocks, format="csr")
    inverse = np.empty(v, dtype=np.int64)
    inverse[order] = np.arange(v)
    return solved[inverse].tocsr()


# Component kinds, in the order they are laid out within a level.
_SINGLE, _SMALL, _LARGE = 0, 1, 2
# Loops of up to this many vanishing markings are solved together, in chunks
# whose dense block inverses hold about LOOP_CHUNK numbers.
SMALL_LOOP = 16
LOOP_CHUNK = 4_000_000


def _solve_level(
    inner: sp.csr_matrix, rhs: sp.csr_matrix, kinds: np.ndarray, labels: np.ndarray
) -> sp.csr_matrix:
    """The rows of X for one level: (I - P_level)^-1 rhs, where rhs already holds
    the exits to tangible markings and to lower levels. Components of one level
    never connect to each other, so P_level is block-diagonal."""
    small, large = (int(np.searchsorted(kinds, k)) for k in (_SMALL, _LARGE))
    # A single marking may loop on itself (an immediate transition that changes
    # nothing): divide by the probability of leaving.
    stay = inner[:small, :small].diagonal()
    parts = [sp.diags(1.0 / (1.0 - stay)) @ rhs[:small]]
    if large > small:
        parts.append(
            _solve_small_loops(
                inner[small:large, small:large], rhs[small:large], labels[small:large]
            )
        )
    rows = large
    while rows < kinds.size:
        last = int(np.searchsorted(labels[rows:], labels[rows], side="right")) + rows
        parts.append(_solve_loop(inner[rows:last, rows:last], rhs[rows:last]))
        rows = last
    return sp.vstack(parts, format="csr")


def _solve_loop(inner: sp.csr_matrix, rhs: sp.csr_matrix) -> sp.csr_matrix:
    """(I - P_CC)^-1 rhs for one strongly connected set of vanishing markings."""
    size = inner.shape[0]
    cols = np.unique(rhs.indices)
    lu = spla.splu((sp.identity(size, format="csc") - inner).tocsc())
    dense = lu.solve(np.asarray(rhs[:, cols].toarray(), dtype=float))
    rows, at = np.nonzero(dense)
    return sp.csr_matrix((dense[rows, at], (rows, cols[at])), shape=rhs.shape)


def _solve_small_loops(
    inner: sp.csr_matrix, rhs: sp.csr_matrix, labels: np.ndarray
) -> sp.csr_matrix:
    """(I - P)^-1 rhs for many small loops at once, P block-diagonal.

    One LU of the whole block-diagonal matrix, solved for ``width`` unit columns
    (column c has a 1 at the c-th marking of every loop), yields every block's
    inverse side by side; a sparse product then applies them. Chunked so that
    the dense solution stays near LOOP_CHUNK numbers.
    """
    m = inner.shape[0]
    first = np.flatnonzero(np.r_[True, labels[1:] != labels[:-1]])
    width = int(np.max(np.diff(np.r_[first, m])))
    budget = max(width, LOOP_CHUNK // width)
    parts = []
    begin = 0
    while begin < m:
        end = int(first[np.searchsorted(first, begin + budget, side="right") - 1])
        end = m if begin + budget >= m else max(end, begin + 1)
        inverse = _block_inverse(inner[begin:end, begin:end], labels[begin:end], width)
        parts.append(inverse @ rhs[begin:end])
        begin = end
    return sp.vstack(parts, format="csr")


def _block_inverse(inner: sp.csr_matrix, labels: np.ndarray, width: int) -> sp.csr_matrix:
    m = inner.shape[0]
    index = np.arange(m)
    start = np.maximum.accumulate(np.where(np.r_[True, labels[1:] != labels[:-1]], index, 0))
    size = np.bincount(labels - labels.min())[labels - labels.min()]
    unit = np.zeros((m, width))
    unit[index, index - start] = 1.0
    lu = spla.splu((sp.identity(m, format="csc") - inner).tocsc())
    z = np.asarray(lu.solve(unit), dtype=float)
    rows = np.repeat(index, width)
    offset = np.tile(np.arange(width), m)
    keep = offset < size[rows]
    return sp.csr_matrix(
        (z.ravel()[keep], (rows[keep], start[rows[keep]] + offset[keep])), shape=(m, m)
    )


def _levels(p_vv: sp.csr_matrix, count: int, labels: np.ndarray) -> np.ndarray:
    """Longest path (in components) from each component to the tangible side,
    by peeling components whose successors are all done (Kahn, vectorised)."""
    coo = p_vv.tocoo()
    cross = labels[coo.row] != labels[coo.col]
    pairs = np.unique(labels[coo.row[cross]].astype(np.int64) * count + labels[coo.col[cross]])
    upper, lower = pairs // count, pairs % count
    pending = np.bincount(upper, minlength=count)
    into = _sparse(lower, upper, np.ones(pairs.shape[0]), count, count)
    level = np.full(count, -1, dtype=np.int64)
    frontier = np.flatnonzero(pending == 0)
    k = 0
    while frontier.size:
        level[frontier] = k
        preds = into[frontier].indices
        pending -= np.bincount(preds, minlength=count)
        frontier = np.unique(preds[pending[preds] == 0])
        k += 1
    return level


def _refuse_traps(
    graph: ReachabilityGraph,
    vanishing: np.ndarray,
    p_vv: sp.csr_matrix,
    p_vt: sp.csr_matrix,
    count: int,
    labels: np.ndarray,
) -> None:
    """GK504 when a vanishing component has no firing that leaves it."""
    coo = p_vv.tocoo()
    leaves = np.zeros(count, dtype=bool)
    leaves[labels[coo.row[labels[coo.row] != labels[coo.col]]]] = True
    leaves[labels[np.flatnonzero(np.diff(p_vt.indptr))]] = True
    traps = np.flatnonzero(~leaves)
    if traps.size:
        raise _trap_error(graph, vanishing[labels == traps[0]])


def _trap_error(graph: ReachabilityGraph, states: np.ndarray) -> Exception:
    net = graph.net
    inside = np.isin(graph.src, states) & np.isin(graph.dst, states)
    fired = [net.transitions[i] for i in np.unique(graph.transition[inside])]
    names = ", ".join(
        f"{t.label!r}" + (f" ({t.origin.text})" if t.origin is not None else "") for t in fired
    )
    marking = graph.markings[states[0]]
    where = ", ".join(f"{p.label}={int(k)}" for p, k in zip(net.places, marking, strict=True) if k)
    notes = tuple(
        f"{t.label!r} comes from {t.origin.span}" for t in fired if t.origin and t.origin.span
    )
    span = next((_span(t) for t in fired if _span(t) is not None), None)
    return error(
        "GK504",
        f"timeless trap: immediate transitions {names} fire forever among "
        f"{states.shape[0]} vanishing marking(s) and never let time pass "
        f"(e.g. at marking {{{where}}})",
        span,
        *notes,
    )


def _span(t: Transition) -> Span | None:
    return t.origin.span if t.origin is not None else None


# -- linear algebra -----------------------------------------------------------


class _Solver:
    """Repeated solves a x = b for one nonsingular M-matrix ``a`` (positive
    diagonal, non-positive off-diagonal): the systems every question here reduces to.

    Small systems get a sparse LU. Larger ones get GMRES preconditioned by a
    Gauss-Seidel sweep (a solve with the lower triangle of ``a``): chains of closed
    nets are grid-like, where LU and even ILU fill in badly (SuperLU's ILU takes
    30 s at 10^5 states), while this converges in a few dozen sweeps. If the true
    residual is not small enough it falls back to LU.
    """

    def __init__(self, a: sp.csr_matrix, method: Method) -> None:
        self.matrix = a.tocsr()
        self.direct = method == "direct" or (method == "auto" and a.shape[0] <= DIRECT_LIMIT)
        self.method = "direct (sparse LU)" if self.direct else "Gauss-Seidel-preconditioned GMRES"
        self._lu: spla.SuperLU | None = None
        self._sweep: spla.SuperLU | None = None

    def _factor(self) -> spla.SuperLU:
        if self._lu is None:
            self._lu = spla.splu(self.matrix.tocsc())
        return self._lu

    def _precondition(self, v: np.ndarray) -> np.ndarray:
        if self._sweep is None:
            # LU of a triangular matrix in its own order, pivoting on the diagonal:
            # no fill, and each solve is one clean forward substitution.
            lower = sp.tril(self.matrix, format="csc")
            self._sweep = spla.splu(
                lower, permc_spec="NATURAL", diag_pivot_thresh=0.0, options={"SymmetricMode": True}
            )
        return np.asarray(self._sweep.solve(v), dtype=float)

    def __call__(self, b: np.ndarray) -> np.ndarray:
        if not np.any(b):
            return np.zeros_like(b, dtype=float)
        if self.direct:
            return np.asarray(self._factor().solve(b), dtype=float)
        x = _gmres(self.matrix, self._precondition, b)
        if _relative_residual(self.matrix, x, b) < ITERATIVE_TOLERANCE:
            return x
        self.method = "direct (sparse LU) after GMRES stalled"
        return np.asarray(self._factor().solve(b), dtype=float)


def _dot(x: np.ndarray, y: np.ndarray) -> float:
    # einsum's own loops, not BLAS: OpenBLAS threads spin on a busy two-core
    # machine and made scipy's GMRES fifteen times slower here.
    return float(np.einsum("i,i->", x, y))


def _gmres(
    a: sp.csr_matrix,
    precondition: Callable[[np.ndarray], np.ndarray],
    b: np.ndarray,
    restart: int = 40,
    cycles: int = 60,
    rtol: float = 1e-13,
) -> np.ndarray:
    """Right-preconditioned restarted GMRES, classical Gram-Schmidt done twice."""
    x = np.zeros_like(b, dtype=float)
    target = rtol * math.sqrt(_dot(b, b))
    for _ in range(cycles):
        r = b - a @ x
        beta = math.sqrt(_dot(r, r))
        if beta <= target:
            break
        x += precondition(_arnoldi_cycle(a, precondition, r / beta, beta, restart, target))
    return x


def _arnoldi_cycle(
    a: sp.csr_matrix,
    precondition: Callable[[np.ndarray], np.ndarray],
    v0: np.ndarray,
    beta: float,
    restart: int,
    target: float,
) -> np.ndarray:
    """One GMRES cycle from residual beta * v0; returns the update before
    preconditioning, V y, with y minimising the residual over the Krylov space."""
    basis = np.empty((restart + 1, v0.size))
    basis[0] = v0
    h = np.zeros((restart + 1, restart))
    g = np.zeros(restart + 1)
    g[0] = beta
    cs, sn = np.zeros(restart), np.zeros(restart)
    k = 0
    for j in range(restart):
        w = a @ precondition(basis[j])
        for _ in range(2):
            coef = np.einsum("kn,n->k", basis[: j + 1], w)
            w -= np.einsum("kn,k->n", basis[: j + 1], coef)
            h[: j + 1, j] += coef
        norm = math.sqrt(_dot(w, w))
        h[j + 1, j] = norm
        _rotate(h, g, cs, sn, j)
        k = j + 1
        if norm == 0.0 or abs(g[j + 1]) <= target:
            break
        basis[j + 1] = w / norm
    y = np.linalg.solve(np.triu(h[:k, :k]), g[:k])
    return np.asarray(np.einsum("kn,k->n", basis[:k], y), dtype=float)


def _rotate(h: np.ndarray, g: np.ndarray, cs: np.ndarray, sn: np.ndarray, j: int) -> None:
    """Apply the earlier Givens rotations to column j of h, then one that zeroes h[j+1, j]."""
    for i in range(j):
        upper, lower = h[i, j], h[i + 1, j]
        h[i, j] = cs[i] * upper + sn[i] * lower
        h[i + 1, j] = -sn[i] * upper + cs[i] * lower
    norm = math.hypot(h[j, j], h[j + 1, j])
    cs[j], sn[j] = (1.0, 0.0) if norm == 0.0 else (h[j, j] / norm, h[j + 1, j] / norm)
    h[j, j], h[j + 1, j] = norm, 0.0
    g[j + 1] = -sn[j] * g[j]
    g[j] = cs[j] * g[j]


def _relative_residual(a: sp.csr_matrix, x: np.ndarray, b: np.ndarray) -> float:
    if not np.all(np.isfinite(x)):
        return math.inf
    return float(np.max(np.abs(a @ x - b)) / np.max(np.abs(b)))


def _solver(a: sp.csr_matrix, method: Method) -> _Solver:
    return _Solver(a, method)


def _stationary(q: sp.csr_matrix, method: Method) -> tuple[np.ndarray, str]:
    """pi Q = 0, sum pi = 1 for an irreducible generator.

    Fixing pi[0] = 1 and dropping the balance equation of state 0 (implied by the
    others, as the rows of Q sum to zero) leaves a nonsingular M-matrix system.
    """
    n = q.shape[0]
    if n == 1:
        return np.ones(1), "trivial"
    qt = q.T.tocsr()
    solve = _solver(-qt[1:, 1:], method)
    rest = solve(np.asarray(qt[1:, 0].toarray(), dtype=float).ravel())
    pi = np.concatenate(([1.0], np.clip(rest, 0.0, None)))
    return pi / pi.sum(), solve.method


def _reachable(adjacency: sp.csr_matrix, sources: np.ndarray) -> np.ndarray:
    """States reachable from any state in the boolean mask ``sources``."""
    n = adjacency.shape[0]
    roots = np.flatnonzero(sources)
    # A virtual root pointing at every source turns this into one search.
    extra = sp.csr_matrix(
        (np.ones(roots.size), (np.full(roots.size, n), roots)), shape=(n + 1, n + 1)
    )
    grown = sp.bmat([[adjacency, None], [None, sp.csr_matrix((1, 1))]], format="csr") + extra
    order = breadth_first_order(grown, n, directed=True, return_predecessors=False)
    seen = np.zeros(n + 1, dtype=bool)
    seen[order] = True
    return seen[:n]


# -- steady state -------------------------------------------------------------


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
        z = _solver(-qn[:, transient].T.tocsr(), method)(initial[transient])
        mass = mass + np.asarray(qn.T @ z).ravel()
    recurrent = ~transient
    totals = np.bincount(component[recurrent], weights=mass[recurrent], minlength=bottoms)
    return totals / totals.sum()


# -- measures -------------------------------------------------------------------


def holds(graph: ReachabilityGraph, condition: Condition) -> np.ndarray:
    """Boolean mask over the graph's states: the markings where ``condition`` holds."""
    mask = np.ones(graph.states, dtype=bool)
    for test in condition:
        where = graph.net.place_index.get(test.place)
        if where is None:
            raise error("GK101", f"condition names an unknown place {test.place!r}")
        marked = graph.markings[:, where] > 0
        mask &= marked if test.positive else ~marked
    return mask


def probability(steady: SteadyState, condition: Condition) -> float:
    """Long-run fraction of time the condition holds. Vanishing markings take no
    time, so a condition true only in vanishing markings has probability 0."""
    chain = steady.chain
    return float(steady.distribution @ holds(chain.graph, condition)[chain.tangible])


def expected_tokens(steady: SteadyState) -> np.ndarray:
    """(places,) long-run mean number of tokens in each place, in net order."""
    chain = steady.chain
    tokens = chain.graph.markings[chain.tangible].astype(float)
    return np.asarray(steady.distribution @ tokens, dtype=float)


def throughput(steady: SteadyState) -> np.ndarray:
    """(transitions,) long-run firings per unit time, in net order.

    An exponential transition fires at sum pi(m) rate(t, m); an immediate one at
    the rate of visits to each vanishing marking times its branching probability
    there, the visits counting those passed on along chains of vanishing markings.
    """
    return np.bincount(
        steady.chain.graph.transition,
        weights=_edge_flow(steady),
        minlength=len(steady.chain.graph.net.transitions),
    ).astype(float)


def _edge_flow(steady: SteadyState) -> np.ndarray:
    """(edges,) long-run firings per unit time along each edge."""
    chain = steady.chain
    graph = chain.graph
    at_state = np.zeros(graph.states)
    at_state[chain.tangible] = steady.distribution
    at_state[chain.vanishing] = steady.vanishing_visits
    return at_state[graph.src] * chain.edge_value


def visit_rates(steady: SteadyState) -> np.ndarray:
    """(states,) long-run firings per unit time out of each graph state: the
    stationary measure of the embedded jump chain over all markings, up to a
    constant (normalise it to compare with an embedded-chain solution)."""
    chain = steady.chain
    rates = np.zeros(chain.graph.states)
    rates[chain.tangible] = steady.distribution * chain.exit_rate
    rates[chain.vanishing] = steady.vanishing_visits
    return rates


def mean_recurrence_time(steady: SteadyState, state: int) -> float:
    """Mean time between successive entries into graph state ``state`` (infinite
    when it is not recurrent). For a tangible marking, a return through vanishing
    markings only, with no time passing, does not count as leaving it."""
    chain = steady.chain
    if chain.index[state] >= 0:
        k = int(chain.index[state])
        entries = steady.distribution[k] * -chain.generator[k, k]
    elif chain.vanishing_index[state] >= 0:
        entries = steady.vanishing_visits[int(chain.vanishing_index[state])]
    else:
        entries = 0.0
    return float(1.0 / entries) if entries > 0 else math.inf


# -- transient ----------------------------------------------------------------


def transient(chain: TangibleChain, times: Sequence[float]) -> np.ndarray:
    """(len(times), n) distribution over tangible markings at each time.

    Time 0 means just after the initial immediate firings, which take no time.
    """
    stamps = np.asarray(times, dtype=float)
    if stamps.size and (not np.all(np.isfinite(stamps)) or np.any(stamps < 0)):
        raise error("GK004", f"transient times must be finite and not negative, got {list(times)}")
    out = np.zeros((stamps.size, chain.size))
    qt = chain.generator.T.tocsc()
    now, current = 0.0, chain.initial.copy()
    for i in np.argsort(stamps, kind="stable"):
        if stamps[i] > now:
            current = np.asarray(spla.expm_multiply(qt * (stamps[i] - now), current), dtype=float)
            current = np.clip(current, 0.0, None)  # rounding leaves tiny negatives
            now = float(stamps[i])
        out[i] = current
    return out


def probability_at(
    chain: TangibleChain, condition: Condition, times: Sequence[float]
) -> np.ndarray:
    """P(condition holds at time t) for each t."""
    mask = holds(chain.graph, condition)[chain.tangible]
    return np.asarray(transient(chain, times)[:, mask].sum(axis=1), dtype=float)


# -- reaching a condition -----------------------------------------------------


@dataclass(frozen=True, slots=True)
class Reach:
    """Reaching a condition from the initial marking, vanishing markings included.

    ``mean_time`` is the unconditional expectation: finite only when reaching is
    certain (``certain``, decided on the graph, not by rounding), else infinite.
    ``conditional_mean_time`` is the mean over the runs that do reach it (nan when
    none does).
    """

    probability: float
    certain: bool
    mean_time: float
    conditional_mean_time: float


def reach(graph: ReachabilityGraph, condition: Condition, method: Method = "auto") -> Reach:
    target = holds(graph, condition)
    if target[0]:
        return Reach(1.0, True, 0.0, 0.0)
    chain = tangible_chain(graph, absorbing=target)
    goal = target[chain.tangible]
    q = chain.generator
    hopeful = _reachable(q.T.tocsr(), goal) & ~goal  # can still get there
    h = goal.astype(float)
    u = np.zeros(chain.size)  # E[time until reaching, 0 when never]
    if np.any(hopeful):
        qs = q[hopeful].tocsr()
        solve = _solver(-qs[:, hopeful].tocsr(), method)
        h[hopeful] = solve(np.asarray(qs[:, goal].sum(axis=1), dtype=float).ravel())
        # u = h / q_s + sum_j (q_sj / q_s) u_j, i.e. -Q_SS u_S = h_S.
        u[hopeful] = solve(h[hopeful])
    p = float(min(1.0, chain.initial @ h))
    expected = float(chain.initial @ u)
    started = _reachable(q, chain.initial > 0)
    certain = bool(np.all(hopeful[started] | goal[started]))
    conditional = expected / p if p > 0 else math.nan
    return Reach(p, certain, conditional if certain else math.inf, conditional)


def reach_within(
    graph: ReachabilityGraph, condition: Condition, times: Sequence[float]
) -> np.ndarray:
    """P(condition held at some moment in [0, t]) for each t, vanishing markings
    included: the mass absorbed by the condition's markings made absorbing."""
    target = holds(graph, condition)
    if target[0]:
        return np.ones(len(times))
    chain = tangible_chain(graph, absorbing=target)
    goal = target[chain.tangible]
    return np.asarray(transient(chain, times)[:, goal].sum(axis=1), dtype=float)
