"""A heuristic informed static attack for graphs the MILP cannot prove in time.

**Tilings** (first, any size; :mod:`solvers.graph.portfolio.tiling`): periodic y- and x-blocks along
a depth-first order with their adversaries, the shape of the ring's exact worst case.

**Regions** (small graphs): hold a set T of agents at y: put y-adversaries on T's boundary (its agents with an
x-neighbour), evaluate the placement by a minimum cut, and while part of T still turns to
x in the least-welfare stable state, add y-adversaries where it turns (those with the most
x-neighbours first), within the budget.  Redundant adversaries are then dropped one by one
when the efficiency does not rise.  The candidate sets T are balls around agents (every
agent on small graphs, a sample on large ones) and, up to 2000 agents, the communities of a
Louvain partition (which takes minutes on a 10⁴-ring).
Every returned attack is validated by :mod:`solvers.graph.validate.mincut`, so its efficiency is an
upper bound on the worst case.  It is weak (on the 30-ring at α = 3/10 it finds 10/13
where the optimum is 87/130) and, tried as the MILP's warm start, cost more time than it
saved (bench/RESULTS.md), so the MILP runs without it; it is kept for graphs too large for
the MILP, where any validated attack is an upper bound.
"""

from __future__ import annotations

import time
from fractions import Fraction

import networkx as nx
import numpy as np
from scipy.sparse.csgraph import breadth_first_order

from ..read.graphs import Graph
from ..validate.attack import attack_from, no_attack
from ..validate.mincut import graph_static_stability
from .tiling import tiling_attack

__all__ = ["heuristic_attack"]


def _balls(graph: Graph, adj, budget: int, centers) -> list[np.ndarray]:
    """BFS balls around ``centers``, of every size up to about 3·budget agents."""
    out = []
    for c in centers:
        order = breadth_first_order(adj, int(c), directed=False, return_predecessors=False)
        sizes = sorted({max(2, int(s)) for s in np.linspace(2, min(order.size, 3 * budget + 2), 8)})
        out += [order[:s] for s in sizes if s < graph.n]
    return out


def _communities(graph: Graph, seed: int) -> list[np.ndarray]:
    comms = nx.community.louvain_communities(graph.to_networkx(), seed=seed)
    return [np.array(sorted(c)) for c in comms if 1 < len(c) < graph.n]


def _evaluate(graph, alpha, sx, sy, ties):
    st = graph_static_stability(graph, alpha, sx, sy)
    if ties == "strict" and not st.unique:
        return Fraction(1), st
    return st.efficiency, st


def _hold(graph, alpha, budget, ties, target: np.ndarray, indptr, nbrs, deadline):
    """Greedy y-adversaries holding ``target`` at y; (η, sx, sy)."""
    n = graph.n
    in_t = np.zeros(n, dtype=bool)
    in_t[target] = True
    x_nbrs = np.array([np.count_nonzero(~in_t[nbrs[indptr[i]:indptr[i + 1]]]) for i in range(n)])
    sx, sy = np.zeros(n, np.int64), np.zeros(n, np.int64)
    boundary = target[x_nbrs[target] > 0]
    boundary = boundary[np.argsort(-x_nbrs[boundary], kind="stable")][:budget]
    sy[boundary] = 1
    eff, st = _evaluate(graph, alpha, sx, sy, ties)
    while sy.sum() < budget and time.perf_counter() < deadline:
        lost = target[(st.worst_profile[target] == 1) & (sy[target] == 0)]
        if lost.size == 0:
            break
        add = lost[np.argsort(-x_nbrs[lost], kind="stable")][: max(1, (budget - int(sy.sum())) // 4)]
        sy[add[: budget - int(sy.sum())]] = 1
        eff, st = _evaluate(graph, alpha, sx, sy, ties)
    return eff, sx, sy


def _prune(graph, alpha, ties, eff, sx, sy, deadline):
    """Drop adversaries that do not help (efficiency unchanged or lower without them)."""
    for i in np.flatnonzero(sy):
        if time.perf_counter() > deadline:
            break
        sy[i] = 0
        e2, _ = _evaluate(graph, alpha, sx, sy, ties)
        if e2 <= eff:
            eff = e2
        else:
            sy[i] = 1
    return eff, sx, sy


def heuristic_attack(graph: Graph, alpha: Fraction, budget: int, ties: str, *, time_limit: float = 5.0,
                     seed: int = 0):
    """The best attack the heuristic finds (a validated :class:`~solvers.graph.validate.attack.GraphAttack`)."""
    deadline = time.perf_counter() + time_limit
    best = no_attack(graph, alpha, ties)
    if budget == 0:
        return best
    adj = graph.adjacency
    indptr, nbrs = graph.csr
    rng = np.random.default_rng(seed)
    best_s = tiling_attack(graph, alpha, budget, ties, deadline=time.perf_counter() + 0.8 * time_limit)
    centers = np.arange(graph.n) if graph.n <= 60 else rng.choice(graph.n, size=30, replace=False)
    candidates = _balls(graph, adj, budget, centers)
    if graph.n <= 2000:
        candidates += _communities(graph, seed)
    for target in candidates:
        if time.perf_counter() > deadline:
            break
        eff, sx, sy = _hold(graph, alpha, budget, ties, target, indptr, nbrs, deadline)
        if best_s is None or eff < best_s[0]:
            best_s = (eff, sx.copy(), sy.copy())
    if best_s is None:
        return best
    eff, sx, sy = _prune(graph, alpha, ties, *best_s, deadline) if graph.n <= 2000 else best_s
    found = attack_from(graph, alpha, sx, sy, ties)
    return found if found is not None and found.efficiency < best.efficiency else best
