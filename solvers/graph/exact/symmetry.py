"""Is a graph vertex-transitive (every agent mapped to every other by an automorphism)?

Used by the graph MILP to fix agent 0 at y next to an x (any mixed attack can be moved
there).  Known exactly without a search: the families ring, k-ring (circulant) and torus
are vertex-transitive by construction, and so is any connected 2-regular graph (a cycle).
Anything else is treated as not transitive: no symmetry is used, which is always correct
and at worst slower.
"""

from __future__ import annotations

import networkx as nx

from ..read.graphs import Graph

__all__ = ["TRANSITIVE_FAMILIES", "is_vertex_transitive"]

TRANSITIVE_FAMILIES = ("ring", "k-ring", "torus")


def is_vertex_transitive(graph: Graph) -> bool:
    """Known vertex-transitive: a ring, k-ring or torus family, or one cycle; never a
    weighted graph (its weights need not be symmetric)."""
    if graph.weighted:
        return False
    if graph.transitive:
        return True
    deg = graph.degrees
    return bool(graph.m == graph.n and (deg == 2).all() and nx.is_connected(graph.to_networkx()))
