"""One graph's minimum-cut network, built once and re-solved for many placements.

The network of :mod:`.mincut` has the graph's edges (both ways, capacity λ_e = (2q+p)·r_e)
and, per agent, an arc from the source or to the sink carrying its unary term; only those
change from one placement to the next.  :class:`CutNetwork` lays out every arc once
(edges, s → i, i → s, i → t, t → i; the unused ones at capacity 0, so that the structure
is symmetric: each arc's reverse is an arc) and, per placement, fills the capacities, runs
a compiled Dinic on them (int64: exact for any capacities) and finds the agents the source
reaches in the residual network and those that reach the sink by two compiled searches.  When they cover every
agent the maximizer of φ is unique (:func:`.mincut.graph_static_stability`, whose
reasoning this follows): the agents the source reaches play x.  Otherwise the caller goes
to :mod:`.mincut` for the maximizers' structure.  What it saves is scipy's sparse algebra
around its flow (building, sorting, transposing, subtracting) and the flow's own set-up:
the uninformed adversary's thousands of draws on one graph.  The sets found do not depend
on which maximum flow is found (the source's residual reach is the least minimum cut).
"""

from __future__ import annotations

from fractions import Fraction

import numba as nb
import numpy as np
import scipy.sparse as sp

from ..read.graphs import Graph

__all__ = ["CutNetwork"]

_INT63 = 2**62  # capacities and their sums stay far below int64's overflow


class CutNetwork:
    """The network of ``graph`` at ``alpha`` (module docstring)."""

    def __init__(self, graph: Graph, alpha: Fraction):
        n = graph.n
        self.graph, self.alpha, self.n = graph, alpha, n
        p, q = alpha.numerator, alpha.denominator
        e = graph.edges
        agents = np.arange(n)
        s, t = np.full(n, n), np.full(n, n + 1)
        rows = np.concatenate([e[:, 0], e[:, 1], s, agents, agents, t])
        cols = np.concatenate([e[:, 1], e[:, 0], agents, s, t, agents])
        lam = (2 * q + p) * graph.edge_weights
        self.base = np.concatenate([lam, lam, np.zeros(4 * n, np.int64)]).astype(np.int64)
        order = sp.csr_array((np.arange(1, rows.size + 1), (rows, cols)), shape=(n + 2, n + 2))
        self.slot = order.data - 1  # CSR slot → the arc laid out above
        self.indptr, self.indices = order.indptr.astype(np.int32), order.indices.astype(np.int32)
        keys = rows[self.slot].astype(np.int64) * (n + 2) + cols[self.slot]
        self.rev = np.searchsorted(keys, cols[self.slot].astype(np.int64) * (n + 2) + rows[self.slot])
        m2 = 2 * graph.m
        self.to_agent, self.from_agent = m2 + agents, m2 + 2 * n + agents  # s → i, i → t
        q_scale = 2 * q * graph.weight_scale
        self.d1_edges = -(p * graph.weighted_degrees).astype(np.int64)
        self.x_bonus, self.y_bonus = 2 * (q + p) * graph.weight_scale, q_scale
        self.fits = int(lam.sum()) + int(np.abs(self.d1_edges).sum()) + n * (self.x_bonus + self.y_bonus) <= _INT63

    def unique_maximizer(self, sx: np.ndarray, sy: np.ndarray) -> np.ndarray | None:
        """The unique maximizer of φ(·;S) (1 = x), or None when there are several (or the
        capacities are too large for int64: then :mod:`.mincut` decides)."""
        if not self.fits:
            return None
        n = self.n
        delta = (self.d1_edges - self.x_bonus * sx) + self.y_bonus * sy  # D(1) − D(0), as .mincut
        caps = self.base.copy()
        caps[self.to_agent] = np.where(delta < 0, -delta, 0)
        caps[self.from_agent] = np.where(delta > 0, delta, 0)
        residual = caps[self.slot]
        _dinic(self.indptr, self.indices, self.rev, residual, n, n + 1)
        source_side = _reach(self.indptr, self.indices, residual, self.rev, n, False)
        sink_side = _reach(self.indptr, self.indices, residual, self.rev, n + 1, True)
        if not np.all(source_side[:n] | sink_side[:n]):
            return None
        return source_side[:n].astype(np.int64)


@nb.njit(cache=True)
def _reach(indptr, indices, residual, rev, start, backward):
    """The nodes reachable from ``start`` along arcs of positive residual capacity
    (``backward``: the nodes from which ``start`` is reachable, through the reverse arcs)."""
    seen = np.zeros(indptr.size - 1, dtype=np.bool_)
    stack = np.empty(indptr.size - 1, dtype=np.int64)
    seen[start] = True
    stack[0], top = start, 1
    while top:
        top -= 1
        u = stack[top]
        for a in range(indptr[u], indptr[u + 1]):
            v = indices[a]
            if seen[v] or (residual[rev[a]] if backward else residual[a]) <= 0:
                continue
            seen[v] = True
            stack[top] = v
            top += 1
    return seen


@nb.njit(cache=True)
def _levels(indptr, indices, residual, s, level, queue):
    """Breadth-first distances from s along arcs of positive residual (−1: not reached)."""
    level[:] = -1
    level[s] = 0
    queue[0], head, tail = s, 0, 1
    while head < tail:
        u = queue[head]
        head += 1
        for a in range(indptr[u], indptr[u + 1]):
            v = indices[a]
            if residual[a] > 0 and level[v] < 0:
                level[v] = level[u] + 1
                queue[tail] = v
                tail += 1


@nb.njit(cache=True)
def _dinic(indptr, indices, rev, residual, s, t):
    """A maximum flow from s to t by Dinic's algorithm, in place: ``residual`` holds the
    capacities on entry and the residual capacities on return; the flow value returned."""
    n = indptr.size - 1
    level = np.empty(n, np.int64)
    queue = np.empty(n, np.int64)
    nxt = np.empty(n, np.int64)
    path = np.empty(n, np.int64)  # the arcs of the current path from s
    total = 0
    while True:
        _levels(indptr, indices, residual, s, level, queue)
        if level[t] < 0:
            return total
        nxt[:] = indptr[:-1]
        depth, u = 0, s
        while True:
            if u == t:
                push = residual[path[0]]
                for k in range(1, depth):
                    push = min(push, residual[path[k]])
                cut = depth
                for k in range(depth - 1, -1, -1):
                    residual[path[k]] -= push
                    residual[rev[path[k]]] += push
                    if residual[path[k]] == 0:
                        cut = k
                total += push
                depth = cut  # back to the tail of the first saturated arc
                u = s if depth == 0 else indices[path[depth - 1]]
                continue
            advanced = False
            while nxt[u] < indptr[u + 1]:
                a = nxt[u]
                v = indices[a]
                if residual[a] > 0 and level[v] == level[u] + 1:
                    path[depth] = a
                    depth += 1
                    u = v
                    advanced = True
                    break
                nxt[u] += 1
            if advanced:
                continue
            if u == s:
                break
            level[u] = -1  # a dead end for this phase
            depth -= 1
            u = s if depth == 0 else indices[path[depth - 1]]
            nxt[u] += 1
