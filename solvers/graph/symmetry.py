"""Is a graph vertex-transitive (every agent mapped to every other by an automorphism)?

Used by the graph MILP to fix agent 0 at y (any attack leaving an agent at y can be moved
there).  Checked exactly with VF2 for graphs of at most ``MAX_CHECK`` agents: for each v,
is there an automorphism sending agent 0 to v (agent 0 and v marked alike)?  Larger
graphs are treated as not transitive (no symmetry is used: always correct, maybe slower).
"""

from __future__ import annotations

import networkx as nx
from networkx.algorithms.isomorphism import GraphMatcher

from .graphs import Graph

__all__ = ["MAX_CHECK", "is_vertex_transitive"]

MAX_CHECK = 200


def is_vertex_transitive(graph: Graph) -> bool:
    if graph.n > MAX_CHECK:
        return False
    deg = graph.degrees
    if deg.min() != deg.max():
        return False
    g = graph.to_networkx()
    if not nx.is_connected(g):
        return False
    for v in range(1, graph.n):
        a, b = g.copy(), g.copy()
        nx.set_node_attributes(a, {0: 1}, "mark")
        nx.set_node_attributes(b, {v: 1}, "mark")
        matcher = GraphMatcher(a, b, node_match=lambda x, y: x.get("mark") == y.get("mark"))
        if not matcher.is_isomorphic():
            return False
    return True
