"""Elimination of vanishing markings: where their immediate firings end, and timeless traps."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import connected_components

from gkdsl.analysis.graph import ReachabilityGraph
from gkdsl.analysis.quantitative.ctmc.firing import transition_span
from gkdsl.analysis.quantitative.ctmc.linalg import sparse_matrix
from gkdsl.source.diagnostics import error

# Component kinds, in the order they are laid out within a level.
_SINGLE, _SMALL, _LARGE = 0, 1, 2
# Loops of up to this many vanishing markings are solved together, in chunks
# whose dense block inverses hold about LOOP_CHUNK numbers.
SMALL_LOOP = 16
LOOP_CHUNK = 4_000_000


def vanishing_exits(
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
    into = sparse_matrix(lower, upper, np.ones(pairs.shape[0]), count, count)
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
    span = next((transition_span(t) for t in fired if transition_span(t) is not None), None)
    return error(
        "GK504",
        f"timeless trap: immediate transitions {names} fire forever among "
        f"{states.shape[0]} vanishing marking(s) and never let time pass "
        f"(e.g. at marking {{{where}}})",
        span,
        *notes,
    )
