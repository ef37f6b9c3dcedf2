"""Compiled log-linear learning on any graph (CSR adjacency) under a static attack.

An agent i with d neighbours, k of them at x, and adversary t (0 none, 1 x, 2 y) revises to
x with probability P = 1/(1 + exp(β(U_y − U_x))), U_x = (1+α)(k + [t=1]),
U_y = (d − k) + [t=2].  P depends only on (d, k, t): a table per degree class, written as
64-bit integer thresholds ⌊P·2⁶⁴⌋, so a step compares one 64-bit uniform with one entry
(the law of a step is off by at most 2⁻⁶⁴ in total variation, plus the rounding of P).

Two kernels, the same chain:
- ``per_step``: every revision simulated (β ≈ 1, where a good share of steps flip): two
  draws of xoshiro256** per step, x-neighbour counts kept up to date on each flip.
- ``jump``: the number of steps to the next flip drawn exactly (geometric), the flipping
  agent by a sum tree of flip probabilities, so probabilities of 1e-22 at β = 25 are
  sampled correctly and idle steps cost nothing (as the ring kernel).
A weighted graph runs :func:`solvers.graph.simulate.kernel_weighted.jump_weighted`.
All accumulate Σ_t W_t (scaled by q) and the steps spent at the target, and stop after
``max_flips`` flips so that a run can be cut into chunks (the same run: the state, the
counts and the generator carry over).
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from ...jump_chain import new_tree, steps_to_flip, tree_pick, tree_set

__all__ = ["SMALL_DEGREE", "prob_tables", "per_step", "per_step_small", "jump", "seed_state"]

SMALL_DEGREE = 8  # per_step_small below this maximum degree

_TWO64 = 18446744073709551616.0


def prob_tables(degrees: np.ndarray, p: int, q: int, beta: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(offset per agent, P(x) table, 64-bit thresholds): entry offset[i] + 3k + t."""
    classes = np.unique(degrees)
    start = {}
    size = 0
    for d in classes.tolist():
        start[d] = size
        size += 3 * (d + 1)
    prob = np.zeros(size)
    alpha = p / q
    for d in classes.tolist():
        for k in range(d + 1):
            for t in range(3):
                ux = (1 + alpha) * (k + (t == 1))
                uy = (d - k) + (t == 2)
                z = beta * (uy - ux)
                prob[start[d] + 3 * k + t] = 1.0 / (1.0 + math.exp(z)) if z < 700 else 0.0
    thr = np.array([min(int(v * _TWO64), 2**64 - 1) for v in prob], dtype=np.uint64)
    return np.array([start[d] for d in degrees.tolist()], dtype=np.int64), prob, thr


@nb.njit(cache=True, inline="always")
def _rotl(x, k):
    return (x << np.uint64(k)) | (x >> np.uint64(64 - k))


@nb.njit(cache=True, inline="always")
def _one_draw(s0, s1, s2, s3):
    result = _rotl(s1 * np.uint64(5), 7) * np.uint64(9)
    t = s1 << np.uint64(17)
    s2 ^= s0
    s3 ^= s1
    s1 ^= s2
    s0 ^= s3
    s2 ^= t
    return result, s0, s1, s2, _rotl(s3, 45)


@nb.njit(cache=True, inline="always")
def _two_draws(s0, s1, s2, s3):
    """Two xoshiro256** outputs, the state kept in registers."""
    r, s0, s1, s2, s3 = _one_draw(s0, s1, s2, s3)
    u, s0, s1, s2, s3 = _one_draw(s0, s1, s2, s3)
    return r, u, s0, s1, s2, s3


@nb.njit(cache=True, inline="always")
def _store(counts, xx, yy, mism, rng, s0, s1, s2, s3, sums, acc, hits):
    """Write a per-step kernel's locals back (the chunk's successor continues from them)."""
    counts[0], counts[1], counts[2] = xx, yy, mism
    rng[0], rng[1], rng[2], rng[3] = s0, s1, s2, s3
    sums[0] += acc
    sums[1] += hits


def seed_state(seed: int) -> np.ndarray:
    """xoshiro256** state from a seed by splitmix64."""
    out = np.zeros(4, dtype=np.uint64)
    x = seed & (2**64 - 1)
    for i in range(4):
        x = (x + 0x9E3779B97F4A7C15) & (2**64 - 1)
        z = x
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & (2**64 - 1)
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & (2**64 - 1)
        out[i] = z ^ (z >> 31)
    return out


@nb.njit(cache=True)
def _flip(i, state, kx, indptr, indices, counts, target, p, q):
    """Flip agent i; update its neighbours' x-counts, the x–x / y–y edge counts and the
    mismatch with the target."""
    d = indptr[i + 1] - indptr[i]
    k = kx[i]
    if state[i] == 1:  # x → y
        counts[0] -= k
        counts[1] += d - k
        delta = -1
    else:
        counts[0] += k
        counts[1] -= d - k
        delta = 1
    state[i] = 1 - state[i]
    for e in range(indptr[i], indptr[i + 1]):
        kx[indices[e]] += delta
    if target.size:
        counts[2] += 1 if state[i] != target[i] else -1


@nb.njit(cache=True)
def per_step(state, kx, indptr, indices, adv, offset, thr, steps, max_flips, rng, counts, target, p, q, sums):
    """Simulate up to ``steps`` revisions; sums = [Σ W_t·q/2, steps at target]; returns
    (flips, steps done).  counts = [x–x edges, y–y edges, mismatches with the target].
    Σ W_t and the steps at the target are added at each flip for the steps since the last
    (the welfare only changes there)."""
    n = state.size
    nn = np.uint64(n)
    base = offset + adv
    flips = 0
    done = 0
    last = 0
    w = (q + p) * counts[0] + q * counts[1]
    acc = 0.0
    hits = 0
    track = target.size > 0
    xx, yy, mism = counts[0], counts[1], counts[2]
    s0, s1, s2, s3 = rng[0], rng[1], rng[2], rng[3]
    while done < steps:
        r, u, s0, s1, s2, s3 = _two_draws(s0, s1, s2, s3)
        i = np.int64(((r >> np.uint64(32)) * nn) >> np.uint64(32))
        done += 1
        to_x = u < thr[base[i] + 3 * kx[i]]
        if to_x != (state[i] == 1):
            acc += w * (done - 1 - last)
            if track and mism == 0:
                hits += done - 1 - last
            last = done
            k = kx[i]
            d = indptr[i + 1] - indptr[i]
            if to_x:  # y → x: k more x–x edges, d − k fewer y–y
                xx += k
                yy -= d - k
                state[i] = 1
                for e in range(indptr[i], indptr[i + 1]):
                    kx[indices[e]] += 1
            else:
                xx -= k
                yy += d - k
                state[i] = 0
                for e in range(indptr[i], indptr[i + 1]):
                    kx[indices[e]] -= 1
            if track:
                mism += 1 if state[i] != target[i] else -1
            w = (q + p) * xx + q * yy
            acc += w
            if track and mism == 0:
                hits += 1
            flips += 1
            if flips >= max_flips:
                break
    acc += w * (done - last)
    if track and mism == 0:
        hits += done - last
    _store(counts, xx, yy, mism, rng, s0, s1, s2, s3, sums, acc, hits)
    return flips, done


@nb.njit(cache=True)
def per_step_small(state, kx, indptr, indices, adv, offset, thr, steps, max_flips, rng, counts, target, p, q, sums):
    """:func:`per_step` without branches on the flip (for graphs of small degree, where
    updating the neighbours every step costs less than a mispredicted branch)."""
    n = state.size
    nn = np.uint64(n)
    base = offset + adv
    flips = 0
    done = 0
    xx, yy, mism = counts[0], counts[1], counts[2]
    w = (q + p) * xx + q * yy
    acc = np.int64(0)  # Σ W_t·q/2 in integers: the caller keeps steps·(q+p)m below 2^62
    hits = 0
    track = target.size > 0
    s0, s1, s2, s3 = rng[0], rng[1], rng[2], rng[3]
    while done < steps:
        r, u, s0, s1, s2, s3 = _two_draws(s0, s1, s2, s3)
        i = np.int64(((r >> np.uint64(32)) * nn) >> np.uint64(32))
        done += 1
        to_x = np.int64(u < thr[base[i] + 3 * kx[i]])
        cur = np.int64(state[i])
        f = to_x ^ cur  # 1 iff the agent flips
        sign = f * (2 * to_x - 1)  # +1 y→x, −1 x→y, 0 no flip
        k = kx[i]
        d = indptr[i + 1] - indptr[i]
        xx += sign * k
        yy -= sign * (d - k)
        state[i] = np.uint8(cur ^ f)
        for e in range(indptr[i], indptr[i + 1]):
            kx[indices[e]] += sign
        if track:
            mism += f * (1 - 2 * np.int64(cur != target[i]))
            hits += np.int64(mism == 0)
        w = (q + p) * xx + q * yy
        acc += w
        flips += f
        if flips >= max_flips:
            break
    _store(counts, xx, yy, mism, rng, s0, s1, s2, s3, sums, acc, hits)
    return flips, done


@nb.njit(cache=True)
def _flip_prob(i, state, kx, adv, offset, prob):
    px = prob[offset[i] + 3 * kx[i] + adv[i]]
    return 1.0 - px if state[i] == 1 else px


@nb.njit(cache=True)
def jump(state, kx, indptr, indices, adv, offset, prob, steps, max_flips, seed, reseed, counts, target, p, q, sums):
    """The jump chain (module docstring); same contract as :func:`per_step`."""
    if reseed:
        np.random.seed(seed)
    n = state.size
    tree, size = new_tree(n)
    for i in range(n):
        tree_set(tree, size, i, _flip_prob(i, state, kx, adv, offset, prob))
    remaining, flips = steps, 0
    acc, hits = 0.0, 0
    while remaining > 0:
        total = tree[1]
        stay = steps_to_flip(total, n, remaining)
        w = (q + p) * counts[0] + q * counts[1]
        acc += stay * w
        if target.size and counts[2] == 0:
            hits += stay
        remaining -= stay
        if remaining == 0:
            break
        i = tree_pick(tree, size, np.random.random() * total)
        while i >= n or tree[size + i] <= 0.0:
            i = tree_pick(tree, size, np.random.random() * total)
        _flip(i, state, kx, indptr, indices, counts, target, p, q)
        flips += 1
        remaining -= 1
        acc += (q + p) * counts[0] + q * counts[1]
        if target.size and counts[2] == 0:
            hits += 1
        tree_set(tree, size, i, _flip_prob(i, state, kx, adv, offset, prob))
        for e in range(indptr[i], indptr[i + 1]):
            j = indices[e]
            tree_set(tree, size, j, _flip_prob(j, state, kx, adv, offset, prob))
        if flips >= max_flips:
            break
    sums[0] += acc
    sums[1] += hits
    return flips, steps - remaining
