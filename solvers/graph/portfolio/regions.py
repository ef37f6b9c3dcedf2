"""Sets of agents worth holding at y, in the order the portfolio tries them.

1. every agent (all-y, held by hubs);
2. breadth-first balls around the agents of highest degree, then around a seeded sample;
3. the densest core (the k-core of largest k), component by component;
4. the communities of a Louvain partition (up to 2000 agents, seeded);
5. breadth-first sweeps from a peripheral agent (the prefixes of its distance order).

Ball and sweep sizes grow geometrically up to the number of agents a budget B can hold
along a path at y (about B/α plus the ends), so small budgets try small sets first.
Everything is deterministic for a given seed.
"""

from __future__ import annotations

from collections.abc import Iterator
from fractions import Fraction

import networkx as nx
import numpy as np
from scipy.sparse.csgraph import breadth_first_order, connected_components

from ..read.graphs import Graph

__all__ = ["candidate_regions"]

HUBS = 8
SAMPLED = 12
SIZES = 8
LOUVAIN_AGENTS = 2000


def _mask(n: int, members) -> np.ndarray:
    out = np.zeros(n, dtype=bool)
    out[np.asarray(members, dtype=np.int64)] = True
    return out


def _sizes(graph: Graph, alpha: Fraction, budget: int) -> list[int]:
    reach = graph.n - 1 if alpha == 0 else min(graph.n - 1, int(budget / alpha) + 2)
    if reach < 2:
        return []
    return sorted({int(round(s)) for s in np.geomspace(2, reach, SIZES)})


def _prefixes(graph: Graph, start: int, sizes: list[int]) -> Iterator[np.ndarray]:
    order = breadth_first_order(graph.adjacency, int(start), directed=False, return_predecessors=False)
    for s in sizes:
        if s < order.size:
            yield _mask(graph.n, order[:s])


def _core(graph: Graph) -> Iterator[np.ndarray]:
    g = graph.to_networkx()
    core = nx.k_core(g)
    if 0 < core.number_of_nodes() < graph.n:
        for comp in nx.connected_components(core):
            yield _mask(graph.n, sorted(comp))


def _communities(graph: Graph, seed: int) -> Iterator[np.ndarray]:
    if graph.n > LOUVAIN_AGENTS:
        return
    for comm in nx.community.louvain_communities(graph.to_networkx(), seed=seed):
        if 1 < len(comm) < graph.n:
            yield _mask(graph.n, sorted(comm))


def _peripheral(graph: Graph, most: int = 4) -> list[int]:
    """A far agent of each of the ``most`` largest components (the last of a breadth-first
    order from its first agent)."""
    _, comp = connected_components(graph.adjacency, directed=False)
    sizes = np.bincount(comp)
    out = []
    for c in np.argsort(-sizes, kind="stable")[:most]:
        if sizes[c] < 2:
            break
        first = int(np.argmax(comp == c))
        out.append(int(breadth_first_order(graph.adjacency, first, directed=False, return_predecessors=False)[-1]))
    return out


def candidate_regions(graph: Graph, alpha: Fraction, budget: int, *, seed: int = 0) -> Iterator[np.ndarray]:
    """Boolean masks of the sets to hold at y, in the order of the module docstring."""
    yield np.ones(graph.n, dtype=bool)
    sizes = _sizes(graph, alpha, budget)
    hubs = np.lexsort((np.arange(graph.n), -graph.degrees))[:HUBS]
    for h in hubs:
        yield from _prefixes(graph, int(h), sizes)
    yield from _core(graph)
    yield from _communities(graph, seed)
    rng = np.random.default_rng(seed)
    for c in rng.choice(graph.n, size=min(SAMPLED, graph.n), replace=False):
        yield from _prefixes(graph, int(c), sizes)
    for far in _peripheral(graph):
        yield from _prefixes(graph, far, sizes)
