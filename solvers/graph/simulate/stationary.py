"""The exact stationary law of log-linear learning at a finite β, on small graphs.

Stochastic stability (the paper's η, β → ∞) and a simulation (a finite β) answer different
questions.  This module computes the finite-β answer exactly, for the dynamics the engine
simulates: at every step a uniform agent i revises; it has a static x- or y-adversary
(``x_static``, ``y_static``), and, off those, each of ``random_count`` y-adversaries lands
on it with probability c/m (m the agents without a static one: the DU policy of the proof
of Theorem 2.2 with c = 1); it then plays c with probability ∝ exp(β·Ũ_i(c)), Ũ_i the
payoff of the game (edge weights w·(1+α) at x–x, w at y–y; an adversary link 1+α at x,
1 at y).  That is a Markov chain on the 2ⁿ profiles whose only moves flip one agent; its
stationary law π is found by the Grassmann–Taksar–Heyman state reduction, which never
subtracts, so probabilities as small as e^(−β·resistance) keep their relative accuracy
(in extended precision).  E_π[W]/W_opt is what a long simulation at β measures: it
checks the engine, and it shows where a β → ∞ value is out of a simulation's reach.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ...errors import InvalidInput
from ..read.graphs import Graph

__all__ = ["MAX_STATIONARY_AGENTS", "StationaryLaw", "stationary_law"]

MAX_STATIONARY_AGENTS = 10


@dataclass(frozen=True, eq=False)
class StationaryLaw:
    """π over the profiles (index: bit i set iff agent i plays y, as the engine's occupancy)
    and the mean efficiency E_π[W]/W_opt."""

    beta: float
    probabilities: np.ndarray  # float, sums to 1
    mean_efficiency: float


def _flip_rates(graph: Graph, alpha: Fraction, beta: float, sx, sy, random_count: int) -> np.ndarray:
    """(2ⁿ, n) longdouble: the probability that a step flips agent i in each state."""
    n = graph.n
    states = np.arange(1 << n)
    y = ((states[:, None] >> np.arange(n)) & 1).astype(np.longdouble)
    w = np.zeros((n, n), np.longdouble)
    scale = np.longdouble(graph.weight_scale)
    w[graph.edges[:, 0], graph.edges[:, 1]] = graph.edge_weights / scale
    w += w.T
    a = np.longdouble(alpha.numerator) / alpha.denominator
    ux = (1 + a) * ((1 - y) @ w + sx)
    uy = y @ w + sy
    gap = np.where(y == 1, uy - ux, ux - uy)  # the current action's lead

    def other(bonus: np.ndarray) -> np.ndarray:  # bonus: a y-adversary's payoff added at y
        lead = gap + np.where(y == 1, bonus, -bonus)
        return 1 / (1 + np.exp(np.longdouble(beta) * lead))

    rates = other(np.zeros(n, np.longdouble))
    free = (sx == 0) & (sy == 0)
    if random_count:
        share = np.where(free, random_count / max(int(free.sum()), 1), 0.0).astype(np.longdouble)
        rates = share * other(np.ones(n, np.longdouble)) + (1 - share) * rates
    return rates / n


def _gth(rates: np.ndarray) -> np.ndarray:
    """The stationary law of the chain moving s → s ⊕ 2^i at ``rates[s, i]`` (GTH reduction)."""
    size, n = rates.shape
    p = np.zeros((size, size), np.longdouble)
    s = np.arange(size)
    for i in range(n):
        p[s, s ^ (1 << i)] = rates[:, i]
    for k in range(size - 1, 0, -1):
        out = p[k, :k].sum()
        p[:k, k] /= out
        p[:k, :k] += np.outer(p[:k, k], p[k, :k])
    pi = np.zeros(size, np.longdouble)
    pi[0] = 1
    for k in range(1, size):
        pi[k] = pi[:k] @ p[:k, k]
    return pi / pi.sum()


def stationary_law(
    graph: Graph, alpha: Fraction, beta: float, *, x_static=(), y_static=(), random_count: int = 0
) -> StationaryLaw:
    """π of log-linear learning at ``beta`` on ``graph`` (at most MAX_STATIONARY_AGENTS
    agents) under static adversaries on the agents ``x_static``, ``y_static`` (indices) and
    ``random_count`` y-adversaries re-drawn at every step (module docstring)."""
    n = graph.n
    if n > MAX_STATIONARY_AGENTS:
        raise InvalidInput("graph", f"the exact stationary law is computed on at most {MAX_STATIONARY_AGENTS} agents")
    if not 0 < beta <= 1000:
        raise InvalidInput("beta", f"must lie in (0, 1000], got {beta!r}")
    sx, sy = np.zeros(n, np.longdouble), np.zeros(n, np.longdouble)
    sx[list(x_static)], sy[list(y_static)] = 1, 1
    if (sx * sy).any():
        raise InvalidInput("y_static", "an agent has an x- and a y-adversary")
    pi = _gth(_flip_rates(graph, alpha, beta, sx, sy, random_count))
    states = np.arange(1 << n)
    y = (states[:, None] >> np.arange(n)) & 1
    yu, yv = y[:, graph.edges[:, 0]], y[:, graph.edges[:, 1]]
    per_edge = np.where((yu == 0) & (yv == 0), 1 + float(alpha), np.where((yu == 1) & (yv == 1), 1.0, 0.0))
    welfare = per_edge @ (graph.edge_weights / graph.weight_scale)
    top = (1 + float(alpha)) * float(graph.total_weight)
    return StationaryLaw(beta, pi.astype(float), float((pi.astype(float) * welfare).sum() / top))
