"""Up to 64 chains ("lanes") of log-linear learning bit-packed: word X[i] holds agent i's
action in every lane (bit l set iff agent i plays x in lane l).  Every revision simulated.

A step is one revision in every lane: the revising agent i is drawn once for all lanes
(:func:`.rng.index`, exactly uniform), then each lane chooses independently.  Lane l's
neighbour count k_l is read bit-sliced from the neighbours' words (a ripple counter of 4
bit planes, degree ≤ 15), and lane l plays x with probability P_l = P(d_i, k_l, t_i)
(:mod:`.tables`), drawn bit-sliced: lane l's uniform u_l = 0.b₁b₂… takes bit l of
successive random words, and u_l < P_l is decided at the first bit where u_l and P_l's
expansion differ (bits 1..64 from ``thr``, the rest by :func:`.rng.bernoulli_tail`).  All
64 lanes are decided after about log₂64 + 2 words.  So each lane, alone, follows
log-linear learning exactly (a uniform agent, then a Bernoulli(P) choice, independent of
the past given the state); the lanes of a replica are independent given the shared
revision schedule but not independent: a replica's mean over its lanes is one sample, and
replicas (independent seeds) give the standard error.

Kept across chunks: X, counts = [Σ_lanes x–x edges, Σ_lanes y–y edges], the generator and
``planes`` (each lane's mismatch with the target, a bit-sliced counter).  sums = [Σ_t Σ_l
W_t·q/2, Σ_t lanes at the target]; ``occ`` as in :mod:`.scalar`, summed over lanes.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from .rng import bernoulli_tail, index, one_draw, popcount

__all__ = ["MAX_PACKED_DEGREE", "pack", "packed"]

MAX_PACKED_DEGREE = 15
_ONE, _ZERO = np.uint64(1), np.uint64(0)


def pack(states: np.ndarray) -> np.ndarray:
    """(lanes, n) uint8 actions → n words, bit l = lane l."""
    bits = states.astype(np.uint64) << np.arange(states.shape[0], dtype=np.uint64)[:, None]
    return np.bitwise_or.reduce(bits, axis=0)


@nb.njit(cache=True, inline="always")
def _class_masks(X, indptr, indices, i, mask, mk):
    """mk[k] = the lanes where k of i's neighbours play x; returns the 4 count planes."""
    c0, c1, c2, c3 = _ZERO, _ZERO, _ZERO, _ZERO
    for e in range(indptr[i], indptr[i + 1]):
        w = X[indices[e]]
        t0 = c0 & w
        c0 ^= w
        t1 = c1 & t0
        c1 ^= t0
        t2 = c2 & t1
        c2 ^= t1
        c3 ^= t2
    for k in range(indptr[i + 1] - indptr[i] + 1):
        m = mask & (c0 if k & 1 else ~c0) & (c1 if k & 2 else ~c1)
        mk[k] = m & (c2 if k & 4 else ~c2) & (c3 if k & 8 else ~c3)
    return c0, c1, c2, c3


@nb.njit(cache=True, inline="always")
def _choose(mk, d, base, thr, frac, sure, undecided, s0, s1, s2, s3):
    """The lanes that choose x: u_l < P_l bit by bit (module docstring)."""
    res = _ZERO
    for k in range(d + 1):
        if sure[base + 3 * k]:
            res |= mk[k] if sure[base + 3 * k] == 1 else _ZERO
            undecided &= ~mk[k]
    shift = 63
    while undecided != _ZERO and shift >= 0:
        r, s0, s1, s2, s3 = one_draw(s0, s1, s2, s3)
        sh = np.uint64(shift)
        pb = _ZERO
        for k in range(d + 1):
            pb |= mk[k] & (_ZERO - ((thr[base + 3 * k] >> sh) & _ONE))
        res |= undecided & pb & ~r
        undecided &= ~(pb ^ r)
        shift -= 1
    for k in range(d + 1):  # u_l = thr in all 64 bits (probability 2⁻⁶⁴ a lane): the tail
        left = undecided & mk[k]
        while left != _ZERO:
            b = left & (~left + _ONE)
            hit, s0, s1, s2, s3 = bernoulli_tail(frac[base + 3 * k], s0, s1, s2, s3)
            res |= b if hit else _ZERO
            left ^= b
    return res, s0, s1, s2, s3


@nb.njit(cache=True, inline="always")
def _weighted_count(s, c0, c1, c2, c3):
    """Σ over the lanes of s of their x-neighbour counts k_l."""
    return np.int64(popcount(s & c0) + 2 * popcount(s & c1) + 4 * popcount(s & c2) + 8 * popcount(s & c3))


@nb.njit(cache=True, inline="always")
def _count_lanes(planes, nplanes, inc, dec):
    """Add 1 to the counters of lanes ``inc`` and subtract 1 from those of ``dec``; return
    the lanes whose counter is 0."""
    b = 0
    while inc != _ZERO:
        carry = planes[b] & inc
        planes[b] ^= inc
        inc, b = carry, b + 1
    b = 0
    while dec != _ZERO:
        borrow = ~planes[b] & dec
        planes[b] ^= dec
        dec, b = borrow, b + 1
    nonzero = _ZERO
    for b in range(nplanes):
        nonzero |= planes[b]
    return ~nonzero


@nb.njit(cache=True)
def _lane_codes(X, lanes):
    codes = np.zeros(64, np.int64)
    for i in range(X.size):
        for l in range(lanes):
            codes[l] |= np.int64(((X[i] >> np.uint64(l)) & _ONE) == _ZERO) << i
    return codes


@nb.njit(cache=True)
def _tally(occ, codes, last, changed, i, done):
    """Occupancy of the lanes that changed at step ``done`` (their earlier steps, then this one)."""
    while changed != _ZERO:
        b = changed & (~changed + _ONE)
        l = popcount(b - _ONE)
        occ[codes[l]] += done - 1 - last[l]
        codes[l] ^= np.int64(1) << i
        occ[codes[l]] += 1
        last[l] = done
        changed ^= b


@nb.njit(cache=True)
def packed(
    X,
    indptr,
    indices,
    adv,
    offset,
    thr,
    frac,
    sure,
    steps,
    max_flips,
    rng,
    counts,
    planes,
    target,
    lanes,
    p,
    q,
    sums,
    occ,
    reject,
):  # noqa: E501
    """Up to ``steps`` steps (each a revision in every lane); returns (flips, steps done)."""
    nn, nplanes = np.uint64(X.size), 0
    while (1 << nplanes) <= X.size:
        nplanes += 1
    mask = _ZERO - _ONE if lanes == 64 else (_ONE << np.uint64(lanes)) - _ONE
    mk = np.zeros(MAX_PACKED_DEGREE + 1, np.uint64)
    xx, yy, acc, hits, flips, done = counts[0], counts[1], np.int64(0), np.int64(0), 0, 0
    track, tally = target.size > 0, occ.size > 0
    at_target = _count_lanes(planes, nplanes, _ZERO, _ZERO) & mask if track else _ZERO
    codes, last = _lane_codes(X, lanes) if tally else np.zeros(0, np.int64), np.zeros(64, np.int64)
    s0, s1, s2, s3 = rng[0], rng[1], rng[2], rng[3]
    while done < steps:
        r, s0, s1, s2, s3 = one_draw(s0, s1, s2, s3)
        i, ok = index(r, nn, reject)
        if not ok:
            continue
        done += 1
        d = indptr[i + 1] - indptr[i]
        c0, c1, c2, c3 = _class_masks(X, indptr, indices, i, mask, mk)
        new, s0, s1, s2, s3 = _choose(mk, d, offset[i] + adv[i], thr, frac, sure, mask, s0, s1, s2, s3)
        old = X[i]
        X[i] = new
        up, down = new & ~old, old & ~new  # y → x, x → y
        k_up, k_down = _weighted_count(up, c0, c1, c2, c3), _weighted_count(down, c0, c1, c2, c3)
        n_up, n_down = np.int64(popcount(up)), np.int64(popcount(down))
        xx += k_up - k_down
        yy += d * n_down - k_down - (d * n_up - k_up)
        acc += (q + p) * xx + q * yy
        changed = up | down
        if track and changed != _ZERO:
            goal = mask if target[i] == 1 else _ZERO
            at_target = _count_lanes(planes, nplanes, changed & (new ^ goal), changed & ~(new ^ goal)) & mask
        hits += np.int64(popcount(at_target))
        if tally:
            _tally(occ, codes, last, changed, i, done)
        flips += n_up + n_down
        if flips >= max_flips:
            break
    for l in range(lanes if tally else 0):
        occ[codes[l]] += done - last[l]
    counts[0], counts[1] = xx, yy
    rng[0], rng[1], rng[2], rng[3] = s0, s1, s2, s3
    sums[0] += acc
    sums[1] += hits
    return flips, done
