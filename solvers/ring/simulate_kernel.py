"""The compiled log-linear learning kernel (docs/methods.md: simulation), exact at any β.

One step: a uniform agent i revises, choosing action c with probability ∝ exp(β Ũ_i(c))
(Ũ with the adversaries the policy places now).  Let f_i be the probability that a
revision of i flips it.  Instead of testing u < f_i every step (wrong when f_i ≈ 1e-22 and
u has 53 bits), the kernel runs the jump chain: with P = (1/n) Σ f_i, the number of steps to
the next flip is geometric, K = 1 + ⌊ln U / ln(1−P)⌋, and the flipping agent is i with
probability f_i / Σ f.  Every step in between is skipped exactly, so the time spent in
each state, not a sample of it, is accumulated.  f_i changes only at i and its neighbours
after a flip under static and random policies; state-dependent policies recompute all.
Random policies use the placement's marginal: a non-T agent carries the random adversary
with probability random_count/(n − |T|) at each step (placements are redrawn every step).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from ..engine.tree import new_tree, steps_to_flip, tree_pick, tree_set
from .policies import place

__all__ = ["run_replica"]


@nb.njit(cache=True)
def _flip_probability(state, i, has_x, has_y, p, q, beta):
    n = state.size
    c = state[i]
    u_c, u_b = 0, 0
    for j in ((i - 1) % n, (i + 1) % n):
        if state[j] == c:
            u_c += q + p if c == 0 else q
        else:
            u_b += q + p if c == 1 else q
    if has_x:
        if c == 0:
            u_c += q + p
        else:
            u_b += q + p
    if has_y:
        if c == 1:
            u_c += q
        else:
            u_b += q
    z = beta * (u_c - u_b) / q
    if z > 0:
        e = math.exp(-z)
        return e / (1.0 + e)
    return 1.0 / (1.0 + math.exp(z))


@nb.njit(cache=True)
def _rate_table(p, q, beta):
    """f for (own action, neighbours sharing it, x-adversary, y-adversary): 24 values."""
    table = np.zeros((2, 3, 2, 2))
    probe = np.zeros(3, np.uint8)
    for c in range(2):
        for same in range(3):
            probe[1] = c
            probe[0] = c if same >= 1 else 1 - c
            probe[2] = c if same == 2 else 1 - c
            for hx in range(2):
                for hy in range(2):
                    table[c, same, hx, hy] = _flip_probability(probe, 1, hx, hy, p, q, beta)
    return table


@nb.njit(cache=True)
def _agent_rate(state, i, ox, oy, rand_share, table):
    n = state.size
    c = state[i]
    same = (state[(i - 1) % n] == c) + (state[(i + 1) % n] == c)
    f = table[c, same, ox[i], oy[i]]
    if rand_share[i] > 0.0:
        f = (1.0 - rand_share[i]) * f + rand_share[i] * table[c, same, 0, 1]
    return f


@nb.njit(cache=True)
def _half_welfare(state, p, q):
    n, w = state.size, 0
    for i in range(n):
        if state[i] == state[(i + 1) % n]:
            w += q + p if state[i] == 0 else q
    return w


@nb.njit(cache=True)
def run_replica(
    state,
    steps,
    beta,
    p,
    q,
    code,
    sx,
    sy,
    s0,
    s1,
    st,
    sd,
    nseg,
    rand_share,
    target,
    seed,
    occupancy,
    max_flips,
    eff_sum,
    reseed,
):
    """Simulate up to ``steps`` steps from ``state`` (modified in place), stopping early
    after ``max_flips`` flips; ``eff_sum`` is the running Σ_t W_t/W_opt to add to.

    Returns (Σ_t W_t/W_opt, steps at ``target`` (if target.size), flips, steps done).
    ``occupancy`` (size 2ⁿ or 0) accumulates the steps spent in every state.  The random
    stream is seeded only when ``reseed``: a run cut into chunks (each continuing the
    stream, the sum passed on, the rates rebuilt from the state as a fresh start would)
    is the same run, bit for bit.
    """
    if reseed:
        np.random.seed(seed)
    n = state.size
    tree, size = new_tree(n)
    table = _rate_table(p, q, beta)
    ox, oy = np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    dynamic = code == 1 or code == 2 or code == 3
    place(state, code, sx, sy, s0, s1, st, sd, nseg, ox, oy)
    for i in range(n):
        tree_set(tree, size, i, _agent_rate(state, i, ox, oy, rand_share, table))
    w = _half_welfare(state, p, q)
    w_opt = (q + p) * n
    mismatch = 0
    for i in range(target.size):
        mismatch += state[i] != target[i]
    code_now = 0
    if occupancy.size:
        for i in range(n):
            code_now |= np.int64(state[i]) << i
    at_target, flips, remaining = 0, 0, steps
    while remaining > 0:
        total = tree[1]
        stay = steps_to_flip(total, n, remaining)
        eff_sum += stay * (w / w_opt)
        if target.size and mismatch == 0:
            at_target += stay
        if occupancy.size:
            occupancy[code_now] += stay
        remaining -= stay
        if remaining == 0:
            break
        i = tree_pick(tree, size, np.random.random() * total)
        while i >= n or tree[size + i] <= 0.0:  # rounding at a boundary: draw again
            i = tree_pick(tree, size, np.random.random() * total)
        for j in ((i - 1) % n, (i + 1) % n):  # welfare change of the flip at i
            link_old = (q + p if state[i] == 0 else q) if state[j] == state[i] else 0
            link_new = (q + p if state[i] == 1 else q) if state[j] == 1 - state[i] else 0
            w += link_new - link_old
        if target.size:
            mismatch += 1 if state[i] == target[i] else -1
        if occupancy.size:
            code_now ^= np.int64(1) << i
        state[i] = 1 - state[i]
        flips += 1
        remaining -= 1
        eff_sum += w / w_opt
        if target.size and mismatch == 0:
            at_target += 1
        if occupancy.size:
            occupancy[code_now] += 1
        if dynamic:
            place(state, code, sx, sy, s0, s1, st, sd, nseg, ox, oy)
            for j in range(n):
                tree_set(tree, size, j, _agent_rate(state, j, ox, oy, rand_share, table))
        else:
            for j in ((i - 1) % n, i, (i + 1) % n):
                tree_set(tree, size, j, _agent_rate(state, j, ox, oy, rand_share, table))
        if flips >= max_flips:
            break
    return eff_sum, at_target, flips, steps - remaining
