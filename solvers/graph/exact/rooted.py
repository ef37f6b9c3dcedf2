"""The integer game and the rooted forest of the forest dynamic program.

:class:`ScaledGame` scales the payoffs by q·s (α = p/q, weights r_e/s) so that every table
entry is an integer (:mod:`solvers.graph.exact.forest`); :class:`RootedForest` roots each
tree and orders its agents children first, with the leaves of an agent first among its
children, sorted by edge weight (runs of identical leaves are merged at once:
:mod:`solvers.graph.exact.leaf_groups`), then its subtrees from the smallest.  A partial's
rows grow with the agents merged into it and its margins with the children still to come
(what they can repair or spoil), so merging the largest subtrees last meets them with
narrow partials: 14–17× fewer pairs on Barabási–Albert trees of 10⁴ agents, the same on
random, balanced and caterpillar trees (bench/RESULTS.md).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from .forest_kernel import NARROW_WELFARE

__all__ = ["RootedForest", "ScaledGame", "narrow_tables"]


def narrow_tables(X: np.ndarray) -> bool:
    """Whether int32 tables hold every welfare of a game whose x–x edges pay ``X``: none
    exceeds Σ X_e (at welfare scale 1)."""
    return int(X.sum()) < NARROW_WELFARE


class ScaledGame:
    """The integer game of the module docstring; the tables' welfare counts in units of
    ``welfare_scale`` (1: the game's own; the Lagrangian bound prices adversaries in
    fractions of it, :mod:`solvers.graph.exact.forest_lagrangian`).  ``narrow``: the tables
    are int32 when every welfare fits (:data:`~.forest_kernel.NARROW_WELFARE`), int64
    otherwise (``dtype``)."""

    def __init__(
        self,
        graph: Graph,
        alpha: Fraction,
        weights: np.ndarray | None,
        denominator: int,
        strict: bool,
        protected: np.ndarray | None = None,
        narrow: bool = False,
    ):
        p, q = alpha.numerator, alpha.denominator
        r = np.ones(graph.m, dtype=np.int64) if weights is None else np.asarray(weights, dtype=np.int64)
        self.X = r * (q + p)
        self.Y = r * q
        self.U = (denominator * q, denominator * (q + p))  # U[a]: a = 0 (y), 1 (x)
        self.st = 1 if strict else 0
        self.allowed = np.ones(graph.n, dtype=bool) if protected is None else ~np.asarray(protected, dtype=bool)
        self.welfare_scale = 1
        self.price_class: np.ndarray | None = None  # per agent, where adversaries are priced apart
        self.dtype = np.int32 if narrow and narrow_tables(self.X) else np.int64


class RootedForest:
    """Each tree rooted at a centre, or at the agent of ``roots`` it contains (at most one per
    tree); children lists and the weight index of the parent edge (each component searched
    on its own, in time linear in its size)."""

    def __init__(self, graph: Graph, roots: list[int] | None = None):
        n = graph.n
        indptr, nbrs = graph.csr
        eid = _edge_ids(graph)
        self.roots: list[int] = []
        self.parent = np.full(n, -1, dtype=np.int64)
        self.parent_edge = np.full(n, -1, dtype=np.int64)
        self.order: list[int] = []  # children before parents
        seen = np.zeros(n, dtype=bool)
        chosen = [] if roots is None else [int(r) for r in roots]
        for start in chosen + list(range(n)):
            if seen[start]:
                continue
            if indptr[start] == indptr[start + 1]:  # an agent alone
                seen[start] = True
                self.roots.append(start)
                self.order.append(start)
                continue
            root = start if chosen and start == chosen[0] else _centre(indptr, nbrs, start)
            if chosen and start == chosen[0]:
                chosen.pop(0)
            order, pred = _bfs(indptr, nbrs, root)
            for v in order[1:]:
                self.parent[v] = pred[v]
            seen[order] = True
            self.roots.append(root)
            self.order.extend(reversed(order))
        self.children: list[list[int]] = [[] for _ in range(n)]
        for v in range(n):
            u = self.parent[v]
            if u >= 0:
                self.children[u].append(v)
                self.parent_edge[v] = eid[(min(u, v), max(u, v))]
        self.indptr, self.nbrs = indptr, nbrs
        self.size = np.ones(n, dtype=np.int64)  # agents in each subtree
        for v in self.order:
            u = self.parent[v]
            if u >= 0:
                self.size[u] += self.size[v]
        weights = graph.edge_weights
        for v in range(n):  # leaves first, by edge weight (identical leaves are merged as runs),
            if len(self.children[v]) > 1:  # then subtrees from the smallest (module docstring)
                self.children[v].sort(key=lambda c: (int(self.size[c]), int(weights[self.parent_edge[c]])))

    def partial_first_rows(self, v: int, first: int) -> list[int]:
        """The first row of each of v's partial tables (children 1…j merged, j = 0…m) that
        row ``first`` of v's table can need.  A row past a table's end reads as its last, so
        a partial of S agents needs no row beyond S, and the j-th child (s_j agents) can take
        at most s_j adversaries: partial j − 1 needs rows from (partial j's first) − s_j."""
        sizes = [int(self.size[c]) for c in self.children[v]]
        held = [0]  # agents in partial j
        for size in sizes:
            held.append(held[-1] + size)
        rows = [0] * (len(sizes) + 1)
        rows[-1] = min(max(0, first - 1), held[-1])  # v's own adversary is one more
        for j in range(len(sizes), 0, -1):
            rows[j - 1] = min(max(0, rows[j] - sizes[j - 1]), held[j - 1])
        return rows

    def first_rows(self, budget: int) -> np.ndarray:
        """The first row of each agent's table that the answer at ``budget`` can need (root to
        leaves): a tree's root needs rows from budget − (agents of the other trees); the j-th
        child of v, rows from (partial j's first) − (agents of the children before it)."""
        n = int(self.size[self.roots].sum()) if self.roots else 0
        out = np.zeros(len(self.parent), dtype=np.int64)
        for r in self.roots:
            out[r] = min(max(0, budget - (n - int(self.size[r]))), int(self.size[r]))
        for v in reversed(self.order):
            children = self.children[v]
            if not children:
                continue
            rows = self.partial_first_rows(v, int(out[v]))
            before = 0
            for j, c in enumerate(children):
                out[c] = min(max(0, rows[j + 1] - before), int(self.size[c]))
                before += int(self.size[c])
        return out


def _centre(indptr: np.ndarray, nbrs: np.ndarray, start: int) -> int:
    """A centre of ``start``'s tree: the middle of a longest path."""
    far = _bfs(indptr, nbrs, start)[0][-1]
    order, pred = _bfs(indptr, nbrs, far)
    path = [order[-1]]
    while pred[path[-1]] >= 0:
        path.append(pred[path[-1]])
    return path[len(path) // 2]


def _bfs(indptr: np.ndarray, nbrs: np.ndarray, start: int) -> tuple[list[int], dict]:
    """(breadth-first order from ``start``, predecessor of each agent reached; −1 at start)."""
    order, pred = [int(start)], {int(start): -1}
    head = 0
    while head < len(order):
        u = order[head]
        head += 1
        for v in nbrs[indptr[u] : indptr[u + 1]].tolist():
            if v not in pred:
                pred[v] = u
                order.append(v)
    return order, pred


def _edge_ids(graph: Graph) -> dict:
    return {(int(i), int(j)): e for e, (i, j) in enumerate(graph.edges.tolist())}
