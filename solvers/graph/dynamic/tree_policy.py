"""A DI policy built on a tree into the target: the attacked least tree, its exits defended.

Given a tree T into t (one move out of every state s ≠ t), the policy of the reduced form
of :mod:`.levels` that T suggests: in s ≠ t one adversary attacks T's move where that
lowers it (r⁻ < r⁰), and the other adversaries defend the moves of s whose defence raises
them (r⁺ > r⁰), the cheapest first (least r⁰, then the largest r⁺, then by index): those
are the exits a rival's tree would take; in t all B defend in the same order.  Under it
γ(t) ≤ w(T) with every move of T at its least level, and every exit that a few
adversaries can raise is raised where it is cheapest.

The tree used (:func:`.starts.aimed_policy`) is the least tree into t with every move
attacked (the tree of :func:`.bounds.tree_floor`): its weight L(t) is a floor on γ(t)
under every policy, so under this one γ(t) = L(t), the least any policy allows, and the
defenders raise the rivals where they can.
The policy is judged exactly before it is used, so it is a certificate where it holds t
and costs one evaluation where it does not.
"""

from __future__ import annotations

import numpy as np

from ...resistance_trees import recurrent_classes
from .cuts import least_tree
from .levels import Levels

__all__ = ["attacked_tree", "tree_policy"]


def attacked_tree(levels: Levels, t: int) -> np.ndarray:
    """Successor per state (−1 at t) of a least tree into t with every move at r⁻."""
    res = levels.minus.copy()
    res[t] = int(res.sum()) + 1  # no move out of t is used
    classes = recurrent_classes(res)
    root = next(k for k, c in enumerate(classes) if t in c)
    return least_tree(res, root, classes, root=t)[1]


def tree_policy(levels: Levels, t: int, budget: int, succ: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(defend, attack) (bool (2ⁿ, n)) of the module docstring's policy on the tree
    ``succ`` (successor per state, −1 at t)."""
    size, n = levels.zero.shape
    defend, attack = np.zeros((size, n), bool), np.zeros((size, n), bool)
    raisable = levels.plus > levels.zero
    states = np.flatnonzero(np.arange(size) != t)
    move = (np.asarray(succ)[states] ^ states).astype(np.int64)
    move = np.log2(np.maximum(move, 1)).astype(np.int64)
    hit = levels.minus[states, move] < levels.zero[states, move]
    if budget:
        attack[states[hit], move[hit]] = True
    raisable[states, move] = False
    room = np.full(size, budget, np.int64)
    room[states[hit]] -= 1
    big = np.iinfo(np.int64).max
    zero = np.where(raisable, levels.zero, big)
    plus = np.where(raisable, -levels.plus, big)
    rank = np.lexsort((np.broadcast_to(np.arange(n), (size, n)), plus, zero), axis=-1)
    chosen = np.arange(n)[None, :] < np.minimum(room, raisable.sum(axis=1))[:, None]
    rows = np.repeat(np.arange(size), n).reshape(size, n)
    defend[rows[chosen], rank[chosen]] = True
    return defend, attack
