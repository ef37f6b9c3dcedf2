"""One chain of log-linear learning on an unweighted graph (CSR adjacency), every revision
simulated: the per-step kernels for β ≈ 1, where a good share of revisions flip.

A step: an agent i uniform on 0..n−1 (:func:`.rng.index`, exact), then a 64-bit uniform u:
i plays x iff u < thr, or u = thr and the tail draw succeeds (:mod:`.tables`), so i moves to
x with probability P(d_i, k_i, t_i) exactly (P the double).  The x-neighbour counts k are
kept up to date on each flip, as are the x–x and y–y edge counts and the mismatch with the
target; Σ_t W_t (scaled by q) and the steps at the target accumulate.  Both kernels stop
after ``max_flips`` flips so that a run can be cut into chunks (the same run: the state,
counts and generator carry over).  ``occ`` (size 2ⁿ or 0) accumulates the steps spent in
each state, bit i of a state's code set iff agent i plays y.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from .rng import bernoulli_tail, index, one_draw

__all__ = ["SMALL_DEGREE", "per_step", "per_step_small", "state_code"]

SMALL_DEGREE = 8  # per_step_small at or below this maximum degree (without occupancy)


@nb.njit(cache=True)
def state_code(state):
    """Bit i set iff agent i plays y (state 0)."""
    code = np.int64(0)
    for i in range(state.size):
        code |= np.int64(state[i] == 0) << i
    return code


@nb.njit(cache=True, inline="always")
def _revise(state_i, j, thr, frac, nn, reject, s0, s1, s2, s3):
    """(agent, to_x, state): one revision's agent and choice (module docstring)."""
    while True:
        r, s0, s1, s2, s3 = one_draw(s0, s1, s2, s3)
        i, ok = index(r, nn, reject)
        if ok:
            break
    u, s0, s1, s2, s3 = one_draw(s0, s1, s2, s3)
    t = thr[j[i]]
    to_x = u < t
    if u == t:
        to_x, s0, s1, s2, s3 = bernoulli_tail(frac[j[i]], s0, s1, s2, s3)
    return i, to_x, s0, s1, s2, s3


@nb.njit(cache=True, inline="always")
def _store(counts, xx, yy, mism, rng, s0, s1, s2, s3, sums, acc, hits):
    """Write a kernel's locals back (the chunk's successor continues from them)."""
    counts[0], counts[1], counts[2] = xx, yy, mism
    rng[0], rng[1], rng[2], rng[3] = s0, s1, s2, s3
    sums[0] += acc
    sums[1] += hits


@nb.njit(cache=True)
def per_step(
    state, kx, indptr, indices, adv, offset, thr, frac, steps, max_flips, rng, counts, target, p, q, sums, occ, reject
):  # noqa: E501
    """Simulate up to ``steps`` revisions; sums = [Σ W_t·q/2, steps at target]; returns
    (flips, steps done).  counts = [x–x edges, y–y edges, mismatches with the target].
    The sums are added at each flip for the steps since the last (W only changes there)."""
    nn = np.uint64(state.size)
    j = offset + adv + 3 * kx  # the class entry of every agent, kept up to date
    flips, done, last, acc, hits = 0, 0, 0, 0.0, 0
    track, tally = target.size > 0, occ.size > 0
    code = state_code(state) if tally else 0
    xx, yy, mism = counts[0], counts[1], counts[2]
    w = (q + p) * xx + q * yy
    s0, s1, s2, s3 = rng[0], rng[1], rng[2], rng[3]
    while done < steps:
        i, to_x, s0, s1, s2, s3 = _revise(state, j, thr, frac, nn, reject, s0, s1, s2, s3)
        done += 1
        if to_x == (state[i] == 1):
            continue
        gap = done - 1 - last
        acc += w * gap
        hits += gap if track and mism == 0 else 0
        if tally:
            occ[code] += gap
            code ^= np.int64(1) << i
            occ[code] += 1
        last = done
        k, d = kx[i], indptr[i + 1] - indptr[i]
        sign = 1 if to_x else -1  # y → x: k more x–x edges, d − k fewer y–y
        xx += sign * k
        yy -= sign * (d - k)
        state[i] = 1 if to_x else 0
        for e in range(indptr[i], indptr[i + 1]):
            kx[indices[e]] += sign
            j[indices[e]] += 3 * sign
        if track:
            mism += 1 if state[i] != target[i] else -1
        w = (q + p) * xx + q * yy
        acc += w
        hits += 1 if track and mism == 0 else 0
        flips += 1
        if flips >= max_flips:
            break
    acc += w * (done - last)
    hits += done - last if track and mism == 0 else 0
    if tally:
        occ[code] += done - last
    _store(counts, xx, yy, mism, rng, s0, s1, s2, s3, sums, acc, hits)
    return flips, done


@nb.njit(cache=True)
def per_step_small(
    state, kx, indptr, indices, adv, offset, thr, frac, steps, max_flips, rng, counts, target, p, q, sums, occ, reject
):  # noqa: E501
    """:func:`per_step` without branches on the flip (graphs of small degree, where updating
    the neighbours every step costs less than a mispredicted branch); no occupancy."""
    nn = np.uint64(state.size)
    j = offset + adv + 3 * kx
    flips, done = 0, 0
    xx, yy, mism = counts[0], counts[1], counts[2]
    w = (q + p) * xx + q * yy
    acc = np.int64(0)  # Σ W_t·q/2 in integers: the caller keeps steps·(q+p)m below 2^62
    hits = 0
    track = target.size > 0
    s0, s1, s2, s3 = rng[0], rng[1], rng[2], rng[3]
    while done < steps:
        i, to_x, s0, s1, s2, s3 = _revise(state, j, thr, frac, nn, reject, s0, s1, s2, s3)
        done += 1
        cur = np.int64(state[i])
        f = np.int64(to_x) ^ cur  # 1 iff the agent flips
        sign = f * (2 * np.int64(to_x) - 1)  # +1 y→x, −1 x→y, 0 no flip
        k = kx[i]
        d = indptr[i + 1] - indptr[i]
        xx += sign * k
        yy -= sign * (d - k)
        state[i] = np.uint8(cur ^ f)
        for e in range(indptr[i], indptr[i + 1]):
            kx[indices[e]] += sign
            j[indices[e]] += 3 * sign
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
