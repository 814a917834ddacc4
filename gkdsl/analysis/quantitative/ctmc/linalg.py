"""Sparse linear algebra for the chain: csr building, graph search, and the M-matrix solver."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Literal

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import breadth_first_order

# Systems up to this size are solved by sparse LU. The limit is low because the
# chains of closed nets are grid-like and LU fill-in grows fast on them: a
# 6-queue ring takes 0.1 s at 3,000 states but 5 s at 12,000.
DIRECT_LIMIT = 3_000
# Largest ||a x - b||_inf / ||b||_inf accepted from an iterative solver.
ITERATIVE_TOLERANCE = 1e-9

Method = Literal["auto", "direct", "iterative"]


def sparse_matrix(
    rows: np.ndarray, cols: np.ndarray, vals: np.ndarray, n: int, m: int
) -> sp.csr_matrix:
    """A csr matrix, summing duplicates (two transitions to the same marking)."""
    matrix = sp.csr_matrix((vals, (rows, cols)), shape=(n, m))
    matrix.sum_duplicates()
    return matrix


def reachable(adjacency: sp.csr_matrix, sources: np.ndarray) -> np.ndarray:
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


class Solver:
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


def solver(a: sp.csr_matrix, method: Method) -> Solver:
    return Solver(a, method)
