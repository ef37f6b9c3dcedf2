"""The jump chain on an unweighted graph (compiled): exact at any β, idle steps free.

With f_i the probability that a revision of agent i flips it (``to_y`` of its class when it
plays x, ``to_x`` when it plays y) and F = (1/n) Σ f_i the probability that a step flips
someone, the number of steps to the next flip is geometric with parameter F
(:func:`.tree.steps_to_flip`, drawn exactly), and the flipping agent is i with probability
f_i / Σ f (:func:`.tree.tree_pick`).  So a switching probability of 1e-22 at β = 25 is
sampled correctly, and the steps in between, in which nothing changes, are accounted for
in one addition.  After a flip only i and its neighbours change rate — and, under a
state-dependent policy, the agents whose adversary the policy moved (:mod:`.placed`).
"""

from __future__ import annotations

import numba as nb
import numpy as np

from .placed import placed_rate, re_place
from .scalar import state_code
from .tree import new_tree, steps_to_flip, tree_pick, tree_set

__all__ = ["flip", "jump"]


@nb.njit(cache=True)
def flip(i, state, kx, indptr, indices, counts, target):
    """Flip agent i; update its neighbours' x-counts, the x–x / y–y edge counts and the
    mismatch with the target."""
    d = indptr[i + 1] - indptr[i]
    k = kx[i]
    delta = -1 if state[i] == 1 else 1
    counts[0] += delta * k
    counts[1] -= delta * (d - k)
    state[i] = 1 - state[i]
    for e in range(indptr[i], indptr[i + 1]):
        kx[indices[e]] += delta
    if target.size:
        counts[2] += 1 if state[i] != target[i] else -1


@nb.njit(cache=True)
def jump(
    state, kx, indptr, indices, adv, offset, to_x, to_y, steps, max_flips, seed, reseed,
    counts, target, p, q, sums, occ, share, code, sx, sy, s0, s1, st, sd, nseg, budget, goal, mixes,
):  # fmt: skip
    """The jump chain (module docstring); the contract of :func:`.scalar.per_step`.  With a
    state-dependent policy (``code`` ≥ 0, :mod:`.placed`) ``adv`` is its current placement,
    re-placed after each flip, ``share`` each agent's random y-adversary, and ``mixes`` a
    policy table's shares by state (empty otherwise)."""
    if reseed:
        np.random.seed(seed)
    n = state.size
    dynamic = code >= 0
    ring, ox, oy = (1 - state).astype(np.uint8), np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    mix = np.full((n if mixes.shape[0] else 0, 3), -1.0)  # a policy table's current shares
    if dynamic:
        policy = (code, sx, sy, s0, s1, st, sd, nseg, budget, goal, mixes, mix)
        re_place(state, ring, kx, indptr, p, q, *policy, ox, oy, adv)
    tree, size = new_tree(n)
    for i in range(n):
        tree_set(tree, size, i, placed_rate(i, state, kx, adv, share, offset, to_x, to_y, mix))
    remaining, flips, acc, hits = steps, 0, 0.0, 0
    code_now = state_code(state) if occ.size else 0
    while remaining > 0:
        total = tree[1]
        stay = steps_to_flip(total, n, remaining)
        acc += stay * ((q + p) * counts[0] + q * counts[1])
        hits += stay if target.size and counts[2] == 0 else 0
        if occ.size:
            occ[code_now] += stay
        remaining -= stay
        if remaining == 0:
            break
        i = tree_pick(tree, size, np.random.random() * total)
        while i >= n or tree[size + i] <= 0.0:  # rounding at a boundary: draw again
            i = tree_pick(tree, size, np.random.random() * total)
        flip(i, state, kx, indptr, indices, counts, target)
        ring[i] = 1 - ring[i]
        flips += 1
        remaining -= 1
        acc += (q + p) * counts[0] + q * counts[1]
        hits += 1 if target.size and counts[2] == 0 else 0
        if occ.size:
            code_now ^= np.int64(1) << i
            occ[code_now] += 1
        moved = 0
        if dynamic:
            moved = re_place(
                state, ring, kx, indptr, p, q, code, sx, sy, s0, s1, st, sd, nseg, budget, goal, mixes, mix, ox, oy, adv
            )
        if moved:
            for j in range(n):
                if ox[j]:
                    tree_set(tree, size, j, placed_rate(j, state, kx, adv, share, offset, to_x, to_y, mix))
        tree_set(tree, size, i, placed_rate(i, state, kx, adv, share, offset, to_x, to_y, mix))
        for e in range(indptr[i], indptr[i + 1]):
            j = indices[e]
            tree_set(tree, size, j, placed_rate(j, state, kx, adv, share, offset, to_x, to_y, mix))
        if flips >= max_flips:
            break
    sums[0] += acc
    sums[1] += hits
    return flips, steps - remaining
