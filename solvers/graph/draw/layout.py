"""Positions of a graph's agents for drawing (the pictures and ``POST /v1/layout``).

A ring (one cycle through every agent) is drawn as a circle in cycle order.  Other graphs
use Fruchterman–Reingold's force model (Software: Practice and Experience 21, 1991):
neighbours attract with force d²/k, every pair repels with force k²/d, k = 1/√n, and each
agent moves at most the temperature, which cools linearly to 0.  Up to SMALL_GRAPH agents
this is networkx's ``spring_layout`` (seed 0, 100 iterations); above, a compiled all-pairs
kernel of the same model (O(n²) per iteration: about a second at 5000 agents, where
networkx's sparse variant takes about 40 s), 50 iterations from a pivot-MDS embedding of hop
distances, which unfolds grids and long cycles that a random start leaves folded.  Positions are centred
and scaled into [−1, 1]².
"""

from __future__ import annotations

import networkx as nx
import numba as nb
import numpy as np

from ...errors import InvalidInput
from ..read.graphs import Graph

__all__ = ["MAX_DRAW_AGENTS", "SMALL_GRAPH", "layout"]

MAX_DRAW_AGENTS = 5000
SMALL_GRAPH = 500
_ITERATIONS = 50


@nb.njit(cache=True)
def _forces(pos, indptr, indices, k, disp):
    n = pos.shape[0]
    disp[:] = 0.0
    for i in range(n):
        for j in range(i + 1, n):
            dx, dy = pos[i, 0] - pos[j, 0], pos[i, 1] - pos[j, 1]
            f = k * k / max(dx * dx + dy * dy, 1e-12)
            disp[i, 0] += dx * f
            disp[i, 1] += dy * f
            disp[j, 0] -= dx * f
            disp[j, 1] -= dy * f
        for e in range(indptr[i], indptr[i + 1]):
            j = indices[e]
            if j > i:
                dx, dy = pos[i, 0] - pos[j, 0], pos[i, 1] - pos[j, 1]
                f = np.sqrt(dx * dx + dy * dy) / k
                disp[i, 0] -= dx * f
                disp[i, 1] -= dy * f
                disp[j, 0] += dx * f
                disp[j, 1] += dy * f


@nb.njit(cache=True)
def _fruchterman_reingold(pos, indptr, indices, iterations):
    n = pos.shape[0]
    k = 1.0 / np.sqrt(n)
    t = 0.1
    cool = t / (iterations + 1)
    disp = np.zeros_like(pos)
    for _ in range(iterations):
        _forces(pos, indptr, indices, k, disp)
        for i in range(n):
            length = np.sqrt(disp[i, 0] ** 2 + disp[i, 1] ** 2)
            if length > 0.0:
                step = min(length, t) / length
                pos[i, 0] += disp[i, 0] * step
                pos[i, 1] += disp[i, 1] * step
        t -= cool
    return pos


def _rescale(pos: np.ndarray) -> np.ndarray:
    pos = pos - pos.mean(axis=0)
    reach = np.abs(pos).max()
    return pos / reach if reach > 0 else pos


def layout(graph: Graph) -> np.ndarray:
    """Positions (n × 2, in agent order; see the module doc), for at most MAX_DRAW_AGENTS agents."""
    if graph.n > MAX_DRAW_AGENTS:
        raise InvalidInput("graph", f"pictures are drawn for at most {MAX_DRAW_AGENTS} agents, got {graph.n}")
    if graph.n == 0:
        return np.zeros((0, 2))
    g = graph.to_networkx()
    if graph.m == graph.n and (graph.degrees == 2).all() and nx.is_connected(g):
        pos = nx.circular_layout(nx.cycle_graph(list(nx.cycle_basis(g)[0])))
        return np.array([pos[i] for i in range(graph.n)])
    if graph.n <= SMALL_GRAPH:
        pos = nx.spring_layout(g, seed=0, iterations=100)
        return np.array([pos[i] for i in range(graph.n)])
    indptr, indices = graph.csr
    return _rescale(_fruchterman_reingold(_pivot_mds_start(graph), indptr, indices, _ITERATIONS))


def _pivot_mds_start(graph: Graph, pivots: int = 50) -> np.ndarray:
    """Pivot MDS (Brandes & Pich, Graph Drawing 2006): hop distances from ``pivots`` agents
    chosen farthest-first from agent 0, double-centred, their two leading singular vectors
    (signs fixed); unreachable agents count as one hop beyond the farthest.  In [0, 1]²,
    jittered (seeded) so no two agents coincide."""
    from scipy.sparse.csgraph import shortest_path

    n = graph.n
    chosen, dist = [0], np.empty((n, min(pivots, n)))
    for c in range(dist.shape[1]):
        d = shortest_path(graph.adjacency, unweighted=True, indices=chosen[-1])
        dist[:, c] = d
        if c + 1 < dist.shape[1]:
            nearest = dist[:, : c + 1].min(axis=1)  # inf: no pivot reaches it yet
            nearest[chosen] = -1
            chosen.append(int(np.argmax(nearest)))
    finite = np.isfinite(dist)
    dist[~finite] = dist[finite].max() + 1
    sq = dist**2
    centred = -0.5 * (sq - sq.mean(axis=0) - sq.mean(axis=1, keepdims=True) + sq.mean())
    u, sing, _ = np.linalg.svd(centred, full_matrices=False)
    pos = u[:, :2] * sing[:2]
    pos *= np.sign(pos[np.abs(pos).argmax(axis=0), [0, 1]])
    pos = _rescale(pos) * 0.5 + 0.5
    return pos + np.random.default_rng(0).uniform(-1e-3, 1e-3, pos.shape)
