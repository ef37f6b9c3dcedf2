"""Tilings: periodic attacks for large graphs, the shape of the ring's exact worst case.

Order the agents along a depth-first search from a peripheral agent (on a ring: around it,
so that consecutive agents are neighbours; a breadth-first order would alternate sides)
and cut the order into y-blocks of s agents and x-blocks of g agents, repeated.  The
adversaries: a y-adversary on each y-block agent with an x-neighbour and on every k_y-th
of the other y-block agents (k_y = 0: none of them); x-adversaries on no x-block agent,
on those with a y-neighbour, or on all of them (short x-blocks need them); as many whole
periods as the budget pays for.  The target is not imposed: each tiling is judged by the
minimum cut of its placement (:mod:`solvers.graph.validate.mincut`); g = 0 is the all-y
attack, so the efficiency reported is exactly that placement's.

Every (s, g, k_y, x-mode) is tried first on a proxy — the graph induced by the first
agents of the order, with the budget in proportion — and the best few on the whole graph.
"""

from __future__ import annotations

import itertools
import time
from fractions import Fraction

import numpy as np
from scipy.sparse.csgraph import breadth_first_order, depth_first_order

from ..read.graphs import Graph, parse_graph
from ..validate.mincut import graph_static_stability

__all__ = ["tiling_attack"]

SIZES = (1, 2, 3, 4, 5, 6, 8, 10, 12)
X_SIZES = (0,) + SIZES  # g = 0: everyone at y
Y_STEPS = (0, 2, 3, 1)
X_MODES = (2, 0, 1)  # x-adversaries on all x-block agents, on none, on its boundary
PROXY_AGENTS = 400
FINALISTS = 8


def search_order(graph: Graph) -> np.ndarray:
    """Every agent, component by component: a depth-first order from the far end of a
    breadth-first search from the component's first agent (agents alone as they come)."""
    adj = graph.adjacency
    seen = np.zeros(graph.n, dtype=bool)
    degree = graph.degrees
    parts = []
    for start in range(graph.n):
        if seen[start]:
            continue
        if degree[start] == 0:
            seen[start] = True
            parts.append(np.array([start]))
            continue
        first = breadth_first_order(adj, start, directed=False, return_predecessors=False)
        order = depth_first_order(adj, int(first[-1]), directed=False, return_predecessors=False)
        seen[order] = True
        parts.append(order)
    return np.concatenate(parts)


def tiling_placement(
    graph: Graph, order: np.ndarray, budget: int, s: int, g: int, ky: int, xmode: int
) -> tuple[np.ndarray, np.ndarray] | None:
    """(sx, sy) of one tiling within the budget, or None when it places nobody."""
    n = graph.n
    rank = np.empty(n, dtype=np.int64)
    rank[order] = np.arange(n)
    pos, block = rank % (s + g), rank // (s + g)
    is_y = pos < s
    u, v = graph.edges[:, 0], graph.edges[:, 1]
    mixed = is_y[u] != is_y[v]
    boundary = np.zeros(n, dtype=bool)
    boundary[u[mixed]] = True
    boundary[v[mixed]] = True
    want_y = is_y & (boundary | ((pos % ky == 0) if ky else False))
    want_x = ~is_y & (boundary if xmode == 1 else (xmode == 2))
    cost = np.bincount(block, weights=(want_y | want_x).astype(float))
    periods = int(np.searchsorted(np.cumsum(cost), budget + 0.5))
    if periods == 0:
        return None
    paid = block < periods
    return (want_x & paid).astype(np.int64), (want_y & paid).astype(np.int64)


def _efficiency(graph, alpha, sx, sy, ties) -> Fraction:
    st = graph_static_stability(graph, alpha, sx, sy)
    return Fraction(1) if ties == "strict" and not st.unique else st.efficiency


def _proxy(graph: Graph, order: np.ndarray) -> tuple[Graph, np.ndarray]:
    keep = order[:PROXY_AGENTS]
    index = {int(a): i for i, a in enumerate(keep)}
    pairs = [[index[int(a)], index[int(b)]] for a, b in graph.edges.tolist() if a in index and b in index]
    if not pairs:
        return graph, order
    sub = parse_graph({"edges": pairs, "nodes": list(range(len(keep)))})
    return sub, np.arange(len(keep))


def tiling_attack(graph: Graph, alpha: Fraction, budget: int, ties: str, *, deadline: float):
    """The best tiling found before ``deadline``: (η, sx, sy), or None."""
    order = search_order(graph)
    configs = list(itertools.product(SIZES, X_SIZES, Y_STEPS, X_MODES))
    if graph.n > PROXY_AGENTS:
        sub, sub_order = _proxy(graph, order)
        sub_budget = round(budget * sub.n / graph.n)
        scored = []
        for cfg in configs:
            if time.perf_counter() > deadline:
                break
            placed = tiling_placement(sub, sub_order, sub_budget, *cfg)
            if placed is not None:
                scored.append((_efficiency(sub, alpha, *placed, ties), cfg))
        configs = [cfg for _, cfg in sorted(scored)[:FINALISTS]]
    best = None
    for cfg in configs:
        if time.perf_counter() > deadline:
            break
        placed = tiling_placement(graph, order, budget, *cfg)
        if placed is not None:
            eff = _efficiency(graph, alpha, *placed, ties)
            if best is None or eff < best[0]:
                best = (eff, *placed)
    return best
