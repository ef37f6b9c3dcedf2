"""What an adversary can do to one move: the three resistances of agent i flipping in state s.

In state s agent i has, without an adversary, the resistance r⁰ = [Δ]₊ to flip, with
Δ = Ũ_i(a_i) − Ũ_i(¬a_i) (scaled by q·s).  An adversary on i of i's own action **defends**
(r⁺ = [Δ + b(a_i)]₊, b(x) = (q+p)s, b(y) = q·s); one of the other action **attacks**
(r⁻ = [Δ − b(¬a_i)]₊).  So r⁻ ≤ r⁰ ≤ r⁺, and a placement sets every move of its state to
one of the three levels by its adversary there.

A state's support sets the least level over its placements (:mod:`.evaluate`), so what
matters in state s is the set D of defended agents and the set O of attacked ones:
- deterministic: one placement, |D| + |O| ≤ B;
- randomized: every placement holds D (a placement without d leaves d at r⁰), and O is
  covered by placements D ∪ {o}: |D| ≤ B, and |D| ≤ B − 1 when O ≠ ∅.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from .evaluate import state_bits, weight_matrix
from .policy import DIPolicy

__all__ = ["Levels", "move_levels", "policy_from_levels"]


@dataclass(frozen=True, eq=False)
class Levels:
    """r⁻, r⁰, r⁺ per (state, agent) (int64, (2ⁿ, n)) and each state's actions (1 = y)."""

    minus: np.ndarray
    zero: np.ndarray
    plus: np.ndarray
    y: np.ndarray


def move_levels(graph: Graph, alpha: Fraction) -> Levels:
    p, q, scale = alpha.numerator, alpha.denominator, graph.weight_scale
    y = state_bits(graph.n)
    w = weight_matrix(graph)
    ny = y.astype(np.int64) @ w
    nx = w.sum(axis=0)[None, :] - ny
    delta = np.where(y == 1, q * ny - (q + p) * nx, (q + p) * nx - q * ny)
    own = np.where(y == 1, q * scale, (q + p) * scale)
    other = np.where(y == 1, (q + p) * scale, q * scale)
    return Levels(np.maximum(delta - other, 0), np.maximum(delta, 0), np.maximum(delta + own, 0), y)


def policy_from_levels(levels: Levels, defend: np.ndarray, attack: np.ndarray, budget: int, randomized: bool):
    """The DI policy that defends ``defend`` and attacks ``attack`` (bool (2ⁿ, n)) in each
    state: one placement D ∪ O, or (randomized, O ≠ ∅) the placements D ∪ {o}, o ∈ O."""
    y = levels.y
    own, other = np.where(y == 1, 2, 1).astype(np.uint8), np.where(y == 1, 1, 2).astype(np.uint8)
    base = np.where(defend, own, 0).astype(np.uint8)
    if not randomized:
        return DIPolicy((base + np.where(attack, other, 0).astype(np.uint8))[:, None, :], budget)
    width = max(1, int(attack.sum(axis=1).max(initial=0)))
    adv = np.repeat(base[:, None, :], width, axis=1)
    for s in np.flatnonzero(attack.any(axis=1)):
        for j, o in enumerate(np.flatnonzero(attack[s])):
            adv[s, j, o] = other[s, o]
        adv[s, len(np.flatnonzero(attack[s])) :] = adv[s, 0]
    return DIPolicy(adv, budget)
