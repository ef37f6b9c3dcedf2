"""A target ruled out before its master MILP: by its class alone (:func:`impossible`), or by a
floor on its trees and a ceiling on a rival's (:func:`outpriced`).

If t is stochastically stable under some policy then γ(t) ≤ γ(u) for every other state u
(``strict``: <, on the integer lattice γ(t) + 1 ≤ γ(u)), γ the stochastic potential.

- **Floor.**  Every move costs at least r⁻ (attacked) whatever the policy, so γ(t) is at
  least L(t), the least tree into t when every move is attacked.  A tree into t uses no
  move out of t: with those priced out of reach t is a recurrent class alone, and L(t) is
  its potential over the classes of the attacked moves (Young; :mod:`solvers.resistance_trees`).
- **Ceiling.**  Rank the states by their Hamming distance to u: a choice of one move per
  state s ≠ u that flips an agent on which s and u differ (the set A_s) is a tree into u.
  The policy raises at most B moves of s, and a move to at most r⁺: so the rival's
  cheapest move in A_s costs at most min(min r⁺ over A_s, the (B+1)-th least r⁰ over A_s),
  the second term only where |A_s| > B.  Their sum U(u) bounds γ(u) under every policy.

So L(t) > U(u) (``strict``: L(t) ≥ U(u)) for some u ≠ t proves that no policy makes t
stable.  U is computed once for all states; L per target that reaches this test.
"""

from __future__ import annotations

import numpy as np

from ...resistance_trees import class_weights, min_arborescence, recurrent_classes
from .levels import Levels

__all__ = ["impossible", "move_caps", "outpriced", "rival_ceilings", "tree_floor"]


def move_caps(plus: np.ndarray, zero: np.ndarray, allowed: np.ndarray, budget: int) -> np.ndarray:
    """An upper bound on min_{e ∈ A_s} w_e per row of ``allowed`` (r⁺, r⁰ of the same
    states) that every policy of budget B keeps: each w_e ≤ r⁺_e, and of any B + 1 moves
    of s one is not defended (w_e ≤ r⁰_e), so the min is at most the (B + 1)-th least r⁰
    of A_s.  A move whose w_e cannot fall below the bound never decides the min."""
    big = np.iinfo(np.int64).max
    cap = np.where(allowed, plus, big).min(axis=1)
    if budget < allowed.shape[1]:
        kth = np.sort(np.where(allowed, zero, big), axis=1)[:, budget]
        cap = np.minimum(cap, kth)
    return cap


def rival_ceilings(levels: Levels, budget: int) -> np.ndarray:
    """U(u) for every state u (int64, 2ⁿ): the module docstring's ceiling."""
    size, n = levels.zero.shape
    codes = np.arange(size)
    out = np.empty(size, np.int64)
    for u in range(size):
        differ = ((codes[:, None] ^ u) >> np.arange(n)) & 1 == 1  # A_s, (2ⁿ, n)
        least = move_caps(levels.plus, levels.zero, differ, budget)
        least[u] = 0
        out[u] = int(least.sum())
    return out


def tree_floor(levels: Levels, t: int) -> int:
    """L(t): the least tree into t with every move at its attacked resistance r⁻."""
    res = levels.minus.copy()
    res[t] = int(res.sum()) + 1  # beyond any tree: no move out of t is used
    classes = recurrent_classes(res)
    root = next(k for k, c in enumerate(classes) if t in c)
    if len(classes) == 1:
        return 0
    return min_arborescence(class_weights(res, classes), root)


def outpriced(levels: Levels, t: int, ceilings: np.ndarray, strict: bool) -> bool:
    """Does L(t) exceed U(u) for some u ≠ t (``strict``: reach it)?  Then no policy makes t stable."""
    rivals = np.delete(ceilings, t)
    if not rivals.size:
        return False
    return tree_floor(levels, t) + (1 if strict else 0) > int(rivals.min())


def _reach(edges: np.ndarray, start: np.ndarray, backward: bool) -> np.ndarray:
    """States reached from ``start`` (bool) along moves marked in ``edges`` ((2ⁿ, n)),
    or (``backward``) the states that reach it."""
    codes = np.arange(edges.shape[0], dtype=np.int64)
    seen = start.copy()
    while True:
        grown = seen.copy()
        for i in range(edges.shape[1]):
            dest = codes ^ (1 << i)
            if backward:
                grown |= edges[:, i] & seen[dest]
            else:
                grown[dest[seen & edges[:, i]]] = True
        if (grown == seen).all():
            return seen
        seen = grown


def impossible(levels: Levels, t: int, budget: int, strict: bool) -> bool:
    """A target no policy makes stable, by its class alone.  A move with r⁺ = 0 happens at
    no cost whatever the policy, so every state it leads to from t's class is in that
    class, and every state of the class must come back to t by moves that can cost 0
    (r⁻ = 0); a move out of t that costs 0 undefended and cannot come back must be
    defended, at most B of them.  ``strict`` (t alone in its class): no forced move out of
    t, and at most B moves out of t that cost 0 unless defended."""
    forced, free = levels.plus == 0, levels.minus == 0
    if strict:
        return bool(forced[t].any()) or int((levels.zero[t] == 0).sum()) > budget
    start = np.zeros(forced.shape[0], bool)
    start[t] = True
    back = _reach(free, start, backward=True)
    if not back[_reach(forced, start, backward=False)].all():
        return True
    exits = t ^ (1 << np.arange(forced.shape[1]))
    stuck = (levels.zero[t] == 0) & ~back[exits]  # a costless exit of no return must be defended
    return int(stuck.sum()) > budget
