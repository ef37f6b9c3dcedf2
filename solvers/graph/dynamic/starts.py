"""The policies the DI search starts from and tries before each target's master: the static
worst case (a static placement is a DI policy), the frontier policy built for the graph
(aimed at all-y), and aimed at a target the frontier policy (:mod:`.constructed`) and the
policies on its attacked least trees, their defenders learned from the rivals
(:mod:`.tree_policy`), each judged exactly by :func:`~.evaluate.evaluate_policy`."""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from ..solve import solve_si
from .constructed import frontier_policy
from .evaluate import evaluate_policy
from .levels import Levels, policy_from_levels
from .policy import DIPolicy, state_profile
from .tree_policy import attacked_tree, learned_policy

__all__ = ["SURCHARGES", "aimed_policy", "frontier_start", "static_start"]

# The attacked trees tried, by the surcharge on a move only an attack lowers: 0 gives the
# floor L(t); 1 (one unit of the integer resistances) prefers moves that need no attack.
SURCHARGES = (0, 1)


def static_start(graph: Graph, alpha: Fraction, budget: int, ties: str, limit: float):
    """SI's worst case as a DI policy: its η, its profile, the placement used in every state,
    and whether SI was proven within ``limit``.  Unproven, the placement is still a DI policy
    and its η (validated by a minimum cut) is what it achieves: an upper bound on SI's."""
    sol = solve_si(graph, alpha, budget, ties, time_limit=limit)
    lower = sol.certificate.lower_bound
    att = sol.attack
    sx, sy = np.zeros(graph.n, np.int64), np.zeros(graph.n, np.int64)
    sx[list(att.x_adversaries)], sy[list(att.y_adversaries)] = 1, 1
    proven = lower is None or lower >= att.efficiency
    return att.efficiency, "".join(att.profile), DIPolicy.static(graph.n, sx, sy), proven


def frontier_start(graph, alpha, levels: Levels, budget: int, ties: str, si_eta: Fraction):
    """The frontier policy built for the graph (aimed at all-y), with its η and worst stable
    state, when judged exactly it makes all-y stable (``strict``: uniquely) below SI's value."""
    built = frontier_policy(levels, budget)
    v = evaluate_policy(graph, alpha, built, "y" * graph.n)
    if v.target_stable and (ties != "strict" or v.target_unique) and v.efficiency < si_eta:
        return v.efficiency, v.worst_profile, built
    return None


def aimed_policy(
    graph, alpha, levels: Levels, budget: int, t: int, eta: Fraction, ties: str, rounds: int = 0
) -> DIPolicy | None:
    """The first of these policies aimed at target t that, judged exactly, makes t
    stochastically stable (``strict``: uniquely) with η the welfare of t: the frontier
    policy (:mod:`.constructed`), then the policies on t's attacked least trees with each
    of :data:`SURCHARGES`, their defenders learned for up to ``rounds`` rounds
    (:mod:`.tree_policy`)."""
    target, strict = state_profile(t, graph.n), ties == "strict"
    for policy in _aimed(levels, t, budget, strict, rounds):
        v = evaluate_policy(graph, alpha, policy, target)
        if v.target_stable and (not strict or v.target_unique) and v.efficiency == eta:
            return policy
    return None


def _aimed(levels: Levels, t: int, budget: int, strict: bool, rounds: int):
    yield frontier_policy(levels, budget, levels.y[t].astype(bool))
    for surcharge in SURCHARGES:
        found = learned_policy(levels, t, budget, attacked_tree(levels, t, surcharge), strict, rounds)
        if found is not None:
            yield policy_from_levels(levels, *found, budget)
