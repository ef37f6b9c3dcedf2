"""What an adversary can do to one move: the three resistances of agent i flipping in state s.

In state s agent i has, without an adversary, the resistance r⁰ = [Δ]₊ to flip, with
Δ = Ũ_i(a_i) − Ũ_i(¬a_i) (scaled by q·s).  An adversary on i of i's own action **defends**
(r⁺ = [Δ + b(a_i)]₊, b(x) = (q+p)s, b(y) = q·s); one of the other action **attacks**
(r⁻ = [Δ − b(¬a_i)]₊).  So r⁻ ≤ r⁰ ≤ r⁺, and a placement sets every move of its state to
one of the three levels by its adversary there.

A state's support sets the least level over its placements (:mod:`.evaluate`): a move is
at r⁺ iff every placement defends it (the set D), at r⁻ iff some placement attacks it
(the set O), else at r⁰; a placement attacking o holds D ∪ {o}, so |D| ≤ B − 1 when O ≠ ∅.

**Randomizing never helps, and one attack per state suffices.**  Let π make t
stochastically stable (uniquely), and T a least tree into t under π (Young: γ(t) = w(T)).
Let π' be deterministic: in s ≠ t the placement D_s, with an attacker on the agent whose
move T takes out of s if some placement of π(s) attacks it (|D_s| + 1 ≤ B, that
placement holds both); in t the placement D_t.  Every move keeps its level under π' or
rises (attacks are dropped), and the moves of T keep theirs, so γ'(t) ≤ w'(T) = w(T) = γ(t)
and γ'(u) ≥ γ(u) for every u.  Hence t is stable (uniquely) under π' too, and the DI
worst case over randomized stationary policies equals the one over deterministic ones.
The search (:mod:`.master`) looks among such π' only: per state s ≠ t a tree move, an
optional attack on it and defenders elsewhere; in t defenders only.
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


def policy_from_levels(levels: Levels, defend: np.ndarray, attack: np.ndarray, budget: int) -> DIPolicy:
    """The deterministic DI policy that defends ``defend`` and attacks ``attack`` (bool
    (2ⁿ, n)) in each state: one placement D ∪ O."""
    y = levels.y
    own, other = np.where(y == 1, 2, 1).astype(np.uint8), np.where(y == 1, 1, 2).astype(np.uint8)
    adv = np.where(defend, own, 0).astype(np.uint8) + np.where(attack, other, 0).astype(np.uint8)
    return DIPolicy(adv[:, None, :], budget)
