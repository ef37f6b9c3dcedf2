"""The static uninformed adversary (SU) on a graph: η over placements drawn without knowing G.

An SU adversary chooses how many adversaries to use, not where they go.  As in the proof of
Theorem 2.1 it uses y-adversaries only (an x-adversary only strengthens the efficient
action), and a draw puts its B adversaries on B distinct agents chosen uniformly at random.
A draw is a static placement, so its stochastically stable states are the maximizers of the
potential φ(·;S), found exactly by one minimum cut (:mod:`solvers.graph.validate.mincut`),
or on a forest by a linear recursion (:mod:`solvers.graph.validate.forest`).
Its η is the least efficiency among them under the ``adversary`` tie rule and the greatest
under ``strict`` (a tie goes to the system; a lexicographic cut finds that maximizer).

The paper's SU value on k-rings (Theorem 2.1) is the damage the adversary is sure of: the
best case over allocations for the network, so every draw's η lies at or below the greatest
η over all placements; with few enough placements every one is enumerated and the law is
exact.
"""

from __future__ import annotations

import time
from fractions import Fraction
from itertools import combinations
from typing import Iterator

import numpy as np

from ..read.graphs import Graph
from ..exact.forest import is_forest
from ..validate.cut_network import CutNetwork
from ..validate.forest import RootedArrays, fits_int64, forest_stability, rooted_arrays
from ..validate.mincut import best_maximizer, graph_static_stability, profile_welfare
from .law import Draw, Tally

__all__ = ["placements", "subsets_at_most", "tally_sets", "su_value", "su_draws", "su_label"]


def subsets_at_most(n: int, size: int, limit: int) -> bool:
    """Are there at most ``limit`` subsets of ``size`` of n agents?  (C(n, k) built up factor
    by factor, stopped once past ``limit``: C(10⁶, 5·10⁵) is never computed.)"""
    k, count = min(size, n - size), 1
    for i in range(k):
        count = count * (n - i) // (i + 1)
        if count > limit:
            return False
    return count <= limit


def placements(n: int, budget: int, samples: int, seed: int) -> tuple[Iterator[np.ndarray], bool]:
    """(the drawn sets of agents, exhaustive): every B-subset once when there are at most
    ``samples`` of them, else ``samples`` uniform B-subsets from ``default_rng(seed)``."""
    if subsets_at_most(n, budget, samples):
        return (np.array(c, dtype=np.int64) for c in combinations(range(n), budget)), True
    rng = np.random.default_rng(seed)
    return (np.sort(rng.choice(n, size=budget, replace=False)) for _ in range(samples)), False


def su_value(
    graph: Graph,
    alpha: Fraction,
    agents: np.ndarray,
    ties: str,
    forest: RootedArrays | None = None,
    network: CutNetwork | None = None,
) -> tuple[Fraction, bool, np.ndarray]:
    """(η, unique, the stable state read, 1 = x) of y-adversaries on ``agents`` (indices),
    exactly (module docstring); on a forest (``forest``: its rooted arrays) by the linear
    recursion of :mod:`solvers.graph.validate.forest` instead of a cut; with ``network``
    (the graph's, built once) a unique maximizer is found on it first."""
    sx = np.zeros(graph.n, dtype=np.int64)
    sy = np.zeros(graph.n, dtype=np.int64)
    sy[agents] = 1
    if forest is not None:
        return forest_stability(graph, forest, alpha, sx, sy, ties)
    if network is not None:
        b = network.unique_maximizer(sx, sy)
        if b is not None:
            return profile_welfare(graph, b, alpha) / ((1 + alpha) * graph.total_weight), True, b
    st = graph_static_stability(graph, alpha, sx, sy)
    if ties == "strict" and not st.unique:
        b = best_maximizer(graph, alpha, sx, sy)
        return profile_welfare(graph, b, alpha) / ((1 + alpha) * graph.total_weight), False, b
    return st.efficiency, st.unique, st.worst_profile


def su_draws(
    graph: Graph, alpha: Fraction, budget: int, ties: str, samples: int, seed: int, deadline: float
) -> tuple[Tally, bool]:
    """The draws made before ``deadline`` (``time.perf_counter()``; at least one), and
    whether they enumerate every placement."""
    forest = rooted_arrays(graph) if is_forest(graph) and fits_int64(graph, alpha) else None
    network = CutNetwork(graph, alpha) if forest is None else None
    return tally_sets(
        graph.n, budget, samples, seed, deadline, lambda agents: su_value(graph, alpha, agents, ties, forest, network)
    )


def tally_sets(n: int, size: int, samples: int, seed: int, deadline: float, value) -> tuple[Tally, bool]:
    """``value(agents)`` = (η, unique, raw) tallied over the sets of :func:`placements` made
    before ``deadline`` (at least one; a draw's raw data is (agents, raw)), and whether they
    enumerate every set."""
    sets, exhaustive = placements(n, size, samples, seed)
    tally = Tally()
    for agents in sets:
        eff, unique, raw = value(agents)
        tally.add(eff, unique, (agents, raw))
        if time.perf_counter() > deadline:
            return tally, exhaustive and subsets_at_most(n, size, len(tally.values))
    return tally, exhaustive


def su_label(graph: Graph):
    """The :class:`Draw` of a tallied SU draw."""

    def label(efficiency: Fraction, unique: bool, raw) -> Draw:
        agents, b = raw
        labels = graph.labels
        profile = "".join("x" if v else "y" for v in b.tolist())
        return Draw(tuple(labels[i] for i in agents.tolist()), efficiency, profile, unique)

    return label
