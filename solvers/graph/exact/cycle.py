"""A graph that is one cycle is a ring: the ring's exact finite dynamic program answers it
(SI: a cycle of up to ``MAX_CYCLE_AGENTS``, beyond the ring API's ``MAX_FINITE_N``).

The n-ring's finite SI worst case (:func:`solvers.ring.finite.finite_worst_case`, exact over
every profile and checked against brute force) is laid out along the cycle
(:func:`solvers.ring.placement.static_placement`); the caller re-validates the placement
by a minimum cut on the graph itself.
"""

from __future__ import annotations

from fractions import Fraction

import networkx as nx
import numpy as np

from ...ring.finite import MAX_FINITE_N, finite_worst_case
from ...ring.placement import static_placement
from ..read.graphs import Graph

__all__ = ["MAX_CYCLE_AGENTS", "MAX_CYCLE_NUMERATOR", "cycle_order", "ring_cycle", "solve_cycle"]

MAX_CYCLE_AGENTS = 10_000
MAX_CYCLE_NUMERATOR = 100
"""A cycle of more than the ring API's ``MAX_FINITE_N`` agents (up to ``MAX_CYCLE_AGENTS``)
is taken when α's numerator is at most ``MAX_CYCLE_NUMERATOR``: each step of the ring DP's
tables then costs O(p·n) (:mod:`solvers.segment_chains`), 0.6 s for 10⁴ agents at α = 3/10,
and its tables (≈ n²/6 · 16 bytes at γ = 3/5) stay within a few hundred MB."""


def cycle_order(graph: Graph) -> list[int] | None:
    """The agents in cycle order when the graph is one cycle of 3 or more agents, else None."""
    if graph.n < 3 or graph.m != graph.n or not (graph.degrees == 2).all():
        return None
    g = graph.to_networkx()
    if not nx.is_connected(g):
        return None
    return [int(u) for u, _ in nx.find_cycle(g, source=0)]


def ring_cycle(graph: Graph, alpha: Fraction | None = None) -> bool:
    """Is ``graph`` one unweighted cycle the ring solver takes (3 to MAX_FINITE_N agents, or
    to MAX_CYCLE_AGENTS at an α whose numerator is at most MAX_CYCLE_NUMERATOR)?"""
    small = graph.n <= MAX_FINITE_N
    large = alpha is not None and graph.n <= MAX_CYCLE_AGENTS and alpha.numerator <= MAX_CYCLE_NUMERATOR
    return not graph.weighted and (small or large) and cycle_order(graph) is not None


def solve_cycle(
    graph: Graph, alpha: Fraction, budget: int, ties: str
) -> tuple[np.ndarray, np.ndarray, Fraction] | None:
    """(sx, sy, η) of the worst case when ``graph`` is one unweighted cycle the ring solver
    takes, else None."""
    if not ring_cycle(graph, alpha):
        return None
    order = cycle_order(graph)
    assert order is not None  # ring_cycle
    res = finite_worst_case("SI", alpha, budget, graph.n, ties)
    _, xs, ys = static_placement(alpha, graph.n, ties, res)
    sx, sy = np.zeros(graph.n, np.int64), np.zeros(graph.n, np.int64)
    sx[[order[i] for i in xs]] = 1
    sy[[order[i] for i in ys]] = 1
    return sx, sy, res.efficiency
