"""Automorphisms of a graph, used to multiply attacks: the image of an attack under an
automorphism π (every adversary and every agent's action moved by π) is an attack with
the same efficiency, since φ and the welfare are sums over edges and agents that π
permutes.  Any subset of the group is correct to use; more images only make the
defender's master problem (:mod:`solvers.graph.protect.search`) tighter sooner.

Cycles (the ring family and any connected 2-regular graph) get their dihedral group
(2n rotations and reflections) directly; other graphs a VF2 search (networkx's
``GraphMatcher``) stopped after ``limit`` automorphisms or ``seconds``.
"""

from __future__ import annotations

import time

import numpy as np
from networkx.algorithms.isomorphism import GraphMatcher

from ..read.graphs import Graph
from .cycle import cycle_order

__all__ = ["automorphisms"]


def automorphisms(graph: Graph, *, limit: int | None = None, seconds: float = 1.0) -> np.ndarray:
    """Permutations π (rows; agent i ↦ π[i]) preserving the edges (and their weights), the
    identity first."""
    n = graph.n
    limit = 4 * n if limit is None else limit
    order = None if graph.weighted else cycle_order(graph)
    if order is not None:
        pos = np.empty(n, dtype=np.int64)
        pos[order] = np.arange(n)
        cyc = np.array(order)
        rows = [cyc[(pos + s) % n] for s in range(n)] + [cyc[(s - pos) % n] for s in range(n)]
        return np.array(rows[: max(limit, 1)], dtype=np.int64)
    rows = [np.arange(n, dtype=np.int64)]
    g = graph.to_networkx()
    match = None
    if graph.weighted:
        for (i, j), r in zip(graph.edges.tolist(), graph.edge_weights.tolist()):
            g.edges[i, j]["r"] = r
        match = lambda a, b: a["r"] == b["r"]  # noqa: E731
    start = time.perf_counter()
    for mapping in GraphMatcher(g, g, edge_match=match).isomorphisms_iter():
        perm = np.array([mapping[i] for i in range(n)], dtype=np.int64)
        if not np.array_equal(perm, rows[0]):
            rows.append(perm)
        if len(rows) >= limit or time.perf_counter() - start > seconds:
            break
    return np.array(rows, dtype=np.int64)
