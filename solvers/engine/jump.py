"""The jump chain on an unweighted graph (compiled): exact at any β, idle steps free.

With f_i the probability that a revision of agent i flips it (``to_y`` of its class when it
plays x, ``to_x`` when it plays y) and F = (1/n) Σ f_i the probability that a step flips
someone, the number of steps to the next flip is geometric with parameter F
(:func:`.tree.steps_to_flip`, drawn exactly), and the flipping agent is i with probability
f_i / Σ f (:func:`.tree.tree_pick`).  So a switching probability of 1e-22 at β = 25 is
sampled correctly, and the steps in between, in which nothing changes, are accounted for
in one addition.  After a flip only i and its neighbours change rate.
"""

from __future__ import annotations

import numba as nb
import numpy as np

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
def _rate(i, state, kx, adv, offset, to_x, to_y):
    j = offset[i] + 3 * kx[i] + adv[i]
    return to_y[j] if state[i] == 1 else to_x[j]


@nb.njit(cache=True)
def jump(
    state, kx, indptr, indices, adv, offset, to_x, to_y, steps, max_flips, seed, reseed, counts, target, p, q, sums, occ
):  # noqa: E501
    """The jump chain (module docstring); the contract of :func:`.scalar.per_step`."""
    if reseed:
        np.random.seed(seed)
    n = state.size
    tree, size = new_tree(n)
    for i in range(n):
        tree_set(tree, size, i, _rate(i, state, kx, adv, offset, to_x, to_y))
    remaining, flips, acc, hits = steps, 0, 0.0, 0
    code = state_code(state) if occ.size else 0
    while remaining > 0:
        total = tree[1]
        stay = steps_to_flip(total, n, remaining)
        acc += stay * ((q + p) * counts[0] + q * counts[1])
        hits += stay if target.size and counts[2] == 0 else 0
        if occ.size:
            occ[code] += stay
        remaining -= stay
        if remaining == 0:
            break
        i = tree_pick(tree, size, np.random.random() * total)
        while i >= n or tree[size + i] <= 0.0:  # rounding at a boundary: draw again
            i = tree_pick(tree, size, np.random.random() * total)
        flip(i, state, kx, indptr, indices, counts, target)
        flips += 1
        remaining -= 1
        acc += (q + p) * counts[0] + q * counts[1]
        hits += 1 if target.size and counts[2] == 0 else 0
        if occ.size:
            code ^= np.int64(1) << i
            occ[code] += 1
        tree_set(tree, size, i, _rate(i, state, kx, adv, offset, to_x, to_y))
        for e in range(indptr[i], indptr[i + 1]):
            j = indices[e]
            tree_set(tree, size, j, _rate(j, state, kx, adv, offset, to_x, to_y))
        if flips >= max_flips:
            break
    sums[0] += acc
    sums[1] += hits
    return flips, steps - remaining
