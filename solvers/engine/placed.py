"""The jump chain under a state-dependent placement (compiled): DI, DU and random policies.

The chain of :mod:`.jump` (exact at any β, idle steps skipped) with two additions.

- **Re-placement.** After every flip the policy places its adversaries again for the new
  state (:func:`.placements.place`, on a mirror of the state in the ring's convention,
  0 = x), and every agent whose adversary changed gets its new flip probability.
- **A random share.** Agent i also carries a y-adversary drawn afresh at every step with
  probability s_i (DU's random adversaries: s_i = count/(n − |T|) off the static set T).
  Placements are redrawn every step independently of the revising agent, so i's flip
  probability is the mixture (1 − s_i)·f_i(its own adversary) + s_i·f_i(y-adversary).
"""

from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np

from .jump import flip
from .placements import place
from .scalar import state_code
from .tree import new_tree, steps_to_flip, tree_pick, tree_set

__all__ = ["Placer", "jump_placed"]


@dataclass(frozen=True)
class Placer:
    """A policy as the arrays :func:`.placements.place` reads, and each agent's random share."""

    code: int
    sx: np.ndarray
    sy: np.ndarray
    seg_start: np.ndarray
    seg_len: np.ndarray
    seg_type: np.ndarray
    seg_defend: np.ndarray
    nseg: int
    share: np.ndarray  # float64 per agent

    @property
    def arrays(self) -> tuple:
        return (self.code, self.sx, self.sy, self.seg_start, self.seg_len, self.seg_type, self.seg_defend, self.nseg)


@nb.njit(cache=True)
def _rate(i, state, kx, adv, share, offset, to_x, to_y):
    j = offset[i] + 3 * kx[i]
    table = to_y if state[i] == 1 else to_x
    f = table[j + adv[i]]
    return f if share[i] <= 0.0 else (1.0 - share[i]) * f + share[i] * table[j + 2]


@nb.njit(cache=True)
def _placement(ring, code, sx, sy, s0, s1, st, sd, nseg, ox, oy, adv):
    """adv (0 none, 1 x, 2 y) of the policy in state ``ring``: the agents whose adversary
    changed are marked in ``ox`` (reused as scratch) and their count returned."""
    place(ring, code, sx, sy, s0, s1, st, sd, nseg, ox, oy)
    changed = 0
    for i in range(adv.size):
        a = 1 if ox[i] else (2 if oy[i] else 0)
        ox[i] = a != adv[i]
        changed += ox[i]
        adv[i] = a
    return changed


@nb.njit(cache=True)
def jump_placed(
    state, kx, indptr, indices, adv, share, offset, to_x, to_y, steps, max_flips, seed, reseed,
    counts, target, p, q, sums, occ, code, sx, sy, s0, s1, st, sd, nseg,
):  # fmt: skip
    """The contract of :func:`.jump.jump` (state 1 = x, ``adv`` kept as the current
    placement), with the policy re-placed after each flip (module docstring)."""
    if reseed:
        np.random.seed(seed)
    n = state.size
    ring, ox, oy = (1 - state).astype(np.uint8), np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    _placement(ring, code, sx, sy, s0, s1, st, sd, nseg, ox, oy, adv)
    tree, size = new_tree(n)
    for i in range(n):
        tree_set(tree, size, i, _rate(i, state, kx, adv, share, offset, to_x, to_y))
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
        if _placement(ring, code, sx, sy, s0, s1, st, sd, nseg, ox, oy, adv):
            for j in range(n):
                if ox[j]:
                    tree_set(tree, size, j, _rate(j, state, kx, adv, share, offset, to_x, to_y))
        tree_set(tree, size, i, _rate(i, state, kx, adv, share, offset, to_x, to_y))
        for e in range(indptr[i], indptr[i + 1]):
            j = indices[e]
            tree_set(tree, size, j, _rate(j, state, kx, adv, share, offset, to_x, to_y))
        if flips >= max_flips:
            break
    sums[0] += acc
    sums[1] += hits
    return flips, steps - remaining
