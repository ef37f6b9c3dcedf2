"""The jump chain's shared kernels (the engine's jump chains and the ring kernel of dynamic
policies): a sum tree of per-agent flip probabilities to pick the next flipping agent in
O(log n), and the exact number of idle steps before the next flip (geometric), so that
idle steps cost nothing at any β."""

from __future__ import annotations

import math

import numba as nb
import numpy as np

__all__ = ["new_tree", "tree_set", "tree_pick", "steps_to_flip"]


@nb.njit(cache=True)
def new_tree(n):
    """An empty sum tree over n leaves: (tree, size), size the power of two ≥ n."""
    size = 1
    while size < n:
        size *= 2
    return np.zeros(2 * size), size


@nb.njit(cache=True)
def tree_set(tree, size, i, value):
    k = size + i
    tree[k] = value
    k //= 2
    while k >= 1:
        tree[k] = tree[2 * k] + tree[2 * k + 1]
        k //= 2


@nb.njit(cache=True)
def tree_pick(tree, size, r):
    k = 1
    while k < size:
        if r < tree[2 * k]:
            k = 2 * k
        else:
            r -= tree[2 * k]
            k = 2 * k + 1
    return k - size


@nb.njit(cache=True)
def steps_to_flip(total, n, remaining):
    """Steps that pass before the next flip (at most ``remaining``): geometric with the
    per-step flip probability total/n, drawn exactly (the idle steps are skipped)."""
    if total <= 0.0:
        return remaining
    rate = total / n
    u = 1.0 - np.random.random()
    k = 1.0 if rate >= 1.0 else 1.0 + math.floor(math.log(u) / math.log1p(-rate))
    return min(remaining, np.int64(min(k - 1.0, 9.0e18)))
