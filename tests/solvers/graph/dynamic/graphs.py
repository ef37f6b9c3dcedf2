"""Random small graphs for the DI tests: G(n, m) with n − 1 to 2n edges, isolated agents
dropped, weighted (1, 2, 3/2 or 1/2 per edge) for every third seed."""

import networkx as nx
import numpy as np

from solvers.graph.read.graphs import Graph, parse_graph


def random_graph(rng: np.random.Generator, seed: int, low: int, high: int) -> Graph:
    """A graph of ``low`` to ``high`` − 1 agents drawn from ``rng``."""
    n = int(rng.integers(low, high))
    G = nx.gnm_random_graph(n, int(rng.integers(n - 1, min(2 * n, n * (n - 1) // 2) + 1)), seed=seed)
    G.remove_nodes_from([v for v in list(G) if G.degree(v) == 0])
    if G.number_of_nodes() < 2:
        G = nx.path_graph(3)
    weighted = seed % 3 == 0
    if weighted:
        for u, v in G.edges:
            G[u][v]["w"] = str(rng.choice(["1", "2", "3/2", "1/2"]))
    return parse_graph(G, weight="w" if weighted else None)
