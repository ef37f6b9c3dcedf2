"""The dynamic uninformed adversary (DU) on a graph: the policy of the proof of Theorem 2.2.

Not knowing G, the adversary (y-adversaries only) keeps B − 1 of them on agents T drawn
uniformly once, and attaches the last one to a uniformly random agent afresh at every step.
As a stationary policy its support in every state is {T ∪ {i} : i ∉ T}, so by the DI
resistances (:mod:`solvers.graph.dynamic.evaluate`: the least over the support) every agent
moves toward y as if it had an adversary, and toward x as if it had one only when it is in T.
That is how a random adversary stabilizes all-y on k-rings whatever the budget (α < 1/k).

A draw of T is evaluated exactly by resistance trees on graphs of up to
:data:`~solvers.graph.dynamic.policy.MAX_DI_AGENTS` agents: its η is the least efficiency
of the stochastically stable states (``adversary``) or the greatest (``strict``).  Larger
graphs run the same policy by simulation (``simulate(graph=..., policy={"y_adversaries": T,
"random_adversaries": 1})``).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ..dynamic.evaluate import policy_potentials, state_welfare
from ..dynamic.policy import DIPolicy, state_profile
from ..read.graphs import Graph
from .law import Draw, Tally
from .static import tally_sets

__all__ = ["du_policy", "du_value", "du_draws", "du_label"]


def du_policy(n: int, static: np.ndarray, budget: int) -> DIPolicy:
    """The DU policy with its static y-adversaries on ``static`` (indices, B − 1 of them)."""
    base = np.zeros(n, np.uint8)
    base[static] = 2
    if budget == 0:
        return DIPolicy(np.zeros((1 << n, 1, n), np.uint8), 0)
    rows = []
    for i in np.flatnonzero(base == 0).tolist():
        row = base.copy()
        row[i] = 2
        rows.append(row)
    return DIPolicy(np.broadcast_to(np.array(rows), (1 << n, len(rows), n)).copy(), budget)


def du_value(graph: Graph, alpha: Fraction, static: np.ndarray, budget: int, ties: str) -> tuple[Fraction, bool, int]:
    """(η, unique, the stable state read as a state code) of the DU policy with static
    agents ``static``, exactly (module docstring)."""
    sp = policy_potentials(graph, alpha, du_policy(graph.n, static, budget))
    states = sp.stable_states
    welfare = state_welfare(graph, alpha, states)
    pick = int(np.argmax(welfare) if ties == "strict" else np.argmin(welfare))
    total = (alpha.numerator + alpha.denominator) * int(graph.edge_weights.sum())
    return Fraction(int(welfare[pick]), total), int(states.size) == 1, int(states[pick])


def du_draws(
    graph: Graph, alpha: Fraction, budget: int, ties: str, samples: int, seed: int, deadline: float
) -> tuple[Tally, bool]:
    """The draws of T (B − 1 agents) made before ``deadline`` (at least one), and whether
    they enumerate every set."""
    size = max(budget - 1, 0)
    return tally_sets(
        graph.n, size, samples, seed, deadline, lambda static: du_value(graph, alpha, static, budget, ties)
    )


def du_label(graph: Graph):
    """The :class:`Draw` of a tallied DU draw (its static agents T)."""

    def label(efficiency: Fraction, unique: bool, raw) -> Draw:
        static, code = raw
        labels = graph.labels
        return Draw(tuple(labels[i] for i in static.tolist()), efficiency, state_profile(code, graph.n), unique)

    return label
