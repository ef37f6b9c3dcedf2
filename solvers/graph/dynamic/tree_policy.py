"""DI policies built on a tree into the target, their defenders learned from the rivals.

**The policy on a tree.**  Given a tree T into t (one move out of every state s ≠ t), the
reduced form of :mod:`.levels` that T suggests: in s ≠ t one adversary attacks T's move
where that lowers it (r⁻ < r⁰), and the other adversaries defend moves of s whose defence
raises them (r⁺ > r⁰), ranked by a weight (the rivals' use of the move, below; none at
first), then the cheapest first (least r⁰, then the largest r⁺, then by index); in t all B
defend in the same order.  Under it γ(t) ≤ w(T) with every move of T at its least level.

**The trees** (:func:`attacked_tree`): a least tree into t with every move at r⁻, plus a
``surcharge`` on the moves that only an attack lowers (an attack spends an adversary that
could defend).  Without the surcharge its weight L(t) is the floor on γ(t) under every
policy (:func:`.bounds.tree_floor`), so there γ(t) = L(t).

**Learning the defenders** (:func:`learned_policy`).  The policy is judged exactly; where a
rival class's potential is below γ(t) (``strict``: not above it), the least trees into
the cheapest rivals (:mod:`.cuts`) show which exits the rivals use, every move they take
is counted, and the defenders are ranked again by those counts, most used first.  A few
rounds of this hold targets the frontier policy and the plain tree policy do not (on the
benchmark's random graphs: bench/RESULTS.md, sixteenth session).  Every policy returned
holds t by the exact potentials of :mod:`solvers.resistance_trees`, and the search judges
it again from scratch (:func:`.evaluate.evaluate_policy`) before it is an answer.
"""

from __future__ import annotations

import numpy as np

from ...resistance_trees import potentials, recurrent_classes
from .cuts import least_tree
from .evaluate import MAX_CLASSES
from .levels import Levels

__all__ = ["attacked_tree", "learned_policy", "tree_policy"]

_RIVALS = 3  # rival trees counted a round


def attacked_tree(levels: Levels, t: int, surcharge: int = 0) -> np.ndarray:
    """Successor per state (−1 at t) of a least tree into t with every move at
    min(r⁰, r⁻ + ``surcharge``) where r⁻ < r⁰, else at r⁰ (module docstring)."""
    lowered = levels.minus < levels.zero
    res = np.where(lowered, np.minimum(levels.minus + surcharge, levels.zero), levels.zero)
    res[t] = int(res.sum()) + 1  # no move out of t is used
    classes = recurrent_classes(res)
    root = next(k for k, c in enumerate(classes) if t in c)
    return least_tree(res, root, classes, root=t)[1]


def _tree_moves(t: int, succ: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(the states s ≠ t, the agent each one's tree move flips)."""
    states = np.flatnonzero(np.arange(succ.size) != t)
    flips = (np.asarray(succ)[states] ^ states).astype(np.int64)
    return states, np.log2(np.maximum(flips, 1)).astype(np.int64)


def tree_policy(
    levels: Levels, t: int, budget: int, succ: np.ndarray, weight: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """(defend, attack) (bool (2ⁿ, n)) of the module docstring's policy on the tree
    ``succ`` (successor per state, −1 at t), defenders ranked by ``weight`` ((2ⁿ, n),
    largest first) before their cost."""
    size, n = levels.zero.shape
    defend, attack = np.zeros((size, n), bool), np.zeros((size, n), bool)
    raisable = levels.plus > levels.zero
    states, move = _tree_moves(t, succ)
    hit = (levels.minus[states, move] < levels.zero[states, move]) & (budget > 0)
    attack[states[hit], move[hit]] = True
    raisable[states, move] = False
    room = np.full(size, budget, np.int64)
    room[states[hit]] -= 1
    big = np.iinfo(np.int64).max
    used = np.zeros((size, n), np.int64) if weight is None else -np.asarray(weight, np.int64)
    keys = [np.where(raisable, k, big) for k in (levels.zero, -levels.plus)]
    rank = np.lexsort(
        (np.broadcast_to(np.arange(n), (size, n)), keys[1], keys[0], np.where(raisable, used, big)), axis=-1
    )
    chosen = np.arange(n)[None, :] < np.minimum(room, raisable.sum(axis=1))[:, None]
    rows = np.repeat(np.arange(size), n).reshape(size, n)
    defend[rows[chosen], rank[chosen]] = True
    return defend, attack


def learned_policy(
    levels: Levels, t: int, budget: int, succ: np.ndarray, strict: bool, rounds: int
) -> tuple[np.ndarray, np.ndarray] | None:
    """(defend, attack) of a policy on the tree ``succ`` that makes t stochastically stable
    (``strict``: the only stable state), found within ``rounds`` rounds of learning its
    defenders (module docstring), or None."""
    size, n = levels.zero.shape
    counts = np.zeros((size, n), np.int64)
    states, move = _tree_moves(t, succ)
    for _ in range(rounds + 1):
        defend, attack = tree_policy(levels, t, budget, succ, counts)
        res = np.where(defend, levels.plus, np.where(attack, levels.minus, levels.zero))
        try:
            sp = potentials(res, MAX_CLASSES)
        except ValueError:  # too many classes to judge: no policy from here
            return None
        home = next((k for k, c in enumerate(sp.classes) if t in c), None)
        alone = home is not None and sp.classes[home].size == 1
        if home in sp.stable and (not strict or (alone and len(sp.stable) == 1)):
            return defend, attack
        gamma = min(int(res[states, move].sum()), sp.potential[home] if home is not None else np.inf)
        rivals = sorted((p, k) for k, p in enumerate(sp.potential) if k != home and p < gamma + strict)
        if home is not None and strict and not alone:
            rivals.append((sp.potential[home], home))
        for _, k in rivals[:_RIVALS]:
            root = next(int(s) for s in sp.classes[k] if s != t)
            tree = least_tree(res, k, list(sp.classes), root=root)[1]
            at = np.flatnonzero(tree >= 0)
            counts[at, np.log2(tree[at] ^ at).astype(np.int64)] += 1
    return None
