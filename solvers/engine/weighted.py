"""The jump chain on a weighted graph (compiled).

The same chain as :func:`solvers.engine.jump.jump` — idle steps drawn exactly
(geometric), the flipping agent by a sum tree of switching probabilities — but each
agent's probability is computed from its weighted x-neighbour sum, since no table fits
arbitrary weights: U_x − U_y = [(q+p)(kx + s[t=x]) − q(wdeg − kx + s[t=y])]/(qs) with kx
and wdeg in the weights' integer units r_e and s their common denominator.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from .tree import new_tree, steps_to_flip, tree_pick, tree_set

__all__ = ["jump_weighted"]


@nb.njit(cache=True)
def _flip_weighted(i, state, kx, wdeg, indptr, indices, weights, counts, target):
    """Flip agent i on a weighted graph: kx is Σ r_e over x-neighbours, counts the weight of
    x–x and y–y edges."""
    k = kx[i]
    if state[i] == 1:  # x → y
        counts[0] -= k
        counts[1] += wdeg[i] - k
        sign = -1
    else:
        counts[0] += k
        counts[1] -= wdeg[i] - k
        sign = 1
    state[i] = 1 - state[i]
    for e in range(indptr[i], indptr[i + 1]):
        kx[indices[e]] += sign * weights[e]
    if target.size:
        counts[2] += 1 if state[i] != target[i] else -1


@nb.njit(cache=True)
def _flip_prob_weighted(i, state, kx, wdeg, adv, p, q, scale, beta):
    """The probability that a revision of i flips it: U_x − U_y = [(q+p)(kx + s[t=x]) −
    q(wdeg − kx + s[t=y])] / (qs), the flip probability 1/(1 + exp(±z)), z = β(U_x − U_y)."""
    ux = (q + p) * (kx[i] + (scale if adv[i] == 1 else 0))
    uy = q * (wdeg[i] - kx[i] + (scale if adv[i] == 2 else 0))
    z = beta * (ux - uy) / (q * scale)
    if state[i] == 0:  # y → x with probability 1/(1 + e^{−z})
        z = -z
    if z > 0:  # 1/(1 + e^z), accurate at both ends
        e = math.exp(-z)
        return e / (1.0 + e)
    return 1.0 / (1.0 + math.exp(z))


@nb.njit(cache=True)
def jump_weighted(
    state,
    kx,
    wdeg,
    indptr,
    indices,
    weights,
    adv,
    p,
    q,
    scale,
    beta,
    steps,
    max_flips,
    seed,
    reseed,
    counts,
    target,
    sums,
):
    """The jump chain on a weighted graph (probabilities in floating point, computed per
    agent; the idle steps drawn exactly as in :func:`jump`)."""
    if reseed:
        np.random.seed(seed)
    n = state.size
    tree, size = new_tree(n)
    for i in range(n):
        tree_set(tree, size, i, _flip_prob_weighted(i, state, kx, wdeg, adv, p, q, scale, beta))
    remaining, flips = steps, 0
    acc, hits = 0.0, 0
    while remaining > 0:
        total = tree[1]
        stay = steps_to_flip(total, n, remaining)
        acc += stay * ((q + p) * counts[0] + q * counts[1])
        if target.size and counts[2] == 0:
            hits += stay
        remaining -= stay
        if remaining == 0:
            break
        i = tree_pick(tree, size, np.random.random() * total)
        while i >= n or tree[size + i] <= 0.0:
            i = tree_pick(tree, size, np.random.random() * total)
        _flip_weighted(i, state, kx, wdeg, indptr, indices, weights, counts, target)
        flips += 1
        remaining -= 1
        acc += (q + p) * counts[0] + q * counts[1]
        if target.size and counts[2] == 0:
            hits += 1
        tree_set(tree, size, i, _flip_prob_weighted(i, state, kx, wdeg, adv, p, q, scale, beta))
        for e in range(indptr[i], indptr[i + 1]):
            j = indices[e]
            tree_set(tree, size, j, _flip_prob_weighted(j, state, kx, wdeg, adv, p, q, scale, beta))
        if flips >= max_flips:
            break
    sums[0] += acc
    sums[1] += hits
    return flips, steps - remaining
