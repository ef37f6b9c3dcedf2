"""Exact evaluation of a DI policy on a graph: its stochastically stable states and η.

**Resistances.**  Under log-linear learning with the placement S drawn in state a, agent i
revising compares Ũ_i(x) = (1+α)(Σ_{j~i, a_j=x} w_ij + [i ∈ S_x]) and Ũ_i(y) =
Σ_{j~i, a_j=y} w_ij + [i ∈ S_y] (an adversary's link has weight 1).  The probability that i
flips is ≍ e^{−β r} with r = [Ũ_i(a_i) − Ũ_i(¬a_i)]₊; the placement is drawn with a
probability that does not depend on β, so the move's resistance is the least r over the
placements of π(a)'s support.  Scaled by q·s (α = p/q, weights r_e/s) every r is an
integer.

**Stability.**  The stochastically stable states are the roots of least stochastic
potential over the recurrent classes (:mod:`solvers.resistance_trees`), on all 2ⁿ states.
η is the least efficiency W(a)/W(all-x) over them (the ``adversary`` convention of the tie
rules); the target is *stable* when it is among them and *unique* when it is the only one
(``strict``).  For a static placement the resistances are [φ(a) − φ(a')]₊ of the potential
φ with the adversaries, so the stable states are exactly φ's maximizers: the min-cut
answer, which the tests check.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ...errors import InvalidInput
from ...resistance_trees import StochasticPotentials, potentials
from ..read.graphs import Graph
from .policy import MAX_DI_AGENTS, DIPolicy, profile_code, state_profile

__all__ = [
    "MAX_CLASSES",
    "state_bits",
    "weight_matrix",
    "resistance_table",
    "policy_potentials",
    "state_welfare",
    "evaluate_policy",
]

MAX_CLASSES = 400


def state_bits(n: int) -> np.ndarray:
    """(2ⁿ, n) uint8: bit i of every state code (1 = y)."""
    codes = np.arange(1 << n, dtype=np.int64)
    return ((codes[:, None] >> np.arange(n)) & 1).astype(np.uint8)


def weight_matrix(graph: Graph) -> np.ndarray:
    w = np.zeros((graph.n, graph.n), np.int64)
    e, r = graph.edges, graph.edge_weights
    w[e[:, 0], e[:, 1]] = r
    w[e[:, 1], e[:, 0]] = r
    return w


def resistance_table(graph: Graph, alpha: Fraction, policy: DIPolicy) -> np.ndarray:
    """R[s, i]: the resistance of agent i flipping in state s, scaled by q·s (int64)."""
    if policy.n != graph.n:
        raise InvalidInput("policy", f"the policy is for {policy.n} agents, the graph has {graph.n}")
    p, q, scale = alpha.numerator, alpha.denominator, graph.weight_scale
    y = state_bits(graph.n)
    w = weight_matrix(graph)
    ny = y.astype(np.int64) @ w
    nx = w.sum(axis=0)[None, :] - ny
    res = None
    for j in range(policy.adv.shape[1]):
        adv = policy.adv[:, j, :]
        ux = (q + p) * (nx + scale * (adv == 1))
        uy = q * (ny + scale * (adv == 2))
        r = np.maximum(np.where(y == 1, uy - ux, ux - uy), 0)
        res = r if res is None else np.minimum(res, r)
    assert res is not None
    return res


def state_welfare(graph: Graph, alpha: Fraction, codes: np.ndarray) -> np.ndarray:
    """Σ_E payoff of each state (scaled by q·s): (q+p)·r_e at x–x, q·r_e at y–y."""
    p, q = alpha.numerator, alpha.denominator
    codes = np.asarray(codes, np.int64)
    e, r = graph.edges, graph.edge_weights
    yi, yj = (codes[:, None] >> e[:, 0]) & 1, (codes[:, None] >> e[:, 1]) & 1
    return ((q + p) * r * ((yi == 0) & (yj == 0)) + q * r * ((yi == 1) & (yj == 1))).sum(axis=1)


def policy_potentials(graph: Graph, alpha: Fraction, policy: DIPolicy) -> StochasticPotentials:
    """The recurrent classes of ``policy`` and their stochastic potentials."""
    if graph.n > MAX_DI_AGENTS:
        raise InvalidInput("graph", f"DI policies are evaluated on graphs of at most {MAX_DI_AGENTS} agents")
    try:
        return potentials(resistance_table(graph, alpha, policy), MAX_CLASSES)
    except ValueError as err:
        raise InvalidInput("policy", str(err)) from None


def evaluate_policy(graph: Graph, alpha: Fraction, policy: DIPolicy, profile: str):
    """The verdict on ``profile`` under ``policy``: a :class:`solvers.graph.api.GraphValidation`
    with method ``resistance-trees``."""
    from ..api import GraphValidation

    sp = policy_potentials(graph, alpha, policy)
    states = sp.stable_states
    welfare = state_welfare(graph, alpha, states)
    worst = int(states[int(np.argmin(welfare))])
    total = (alpha.numerator + alpha.denominator) * int(graph.edge_weights.sum())
    target = profile_code(profile)
    stable = bool(np.isin(target, states))
    return GraphValidation(
        "resistance-trees",
        Fraction(int(welfare.min()), total),
        stable,
        stable and states.size == 1,
        int(states.size),
        state_profile(worst, graph.n),
    )
