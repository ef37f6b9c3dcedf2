"""Compiled inner loops of the forest dynamic program (:mod:`solvers.graph.exact.forest`).

Tables are int64 arrays ``T[k, d - lo]``: the least welfare of a partial solution that
spends at most k adversaries and whose potential margin is d (clipped into [lo, hi]);
``INF`` marks the impossible.  ``merge`` is the (min, +) product of two tables over k and d,
``find_split`` recovers one pair of entries that gave a merged entry.
"""

from __future__ import annotations

import numba as nb
import numpy as np

__all__ = ["INF", "merge", "find_split", "contribution_table", "add_own", "find_own"]

INF = np.int64(1) << np.int64(60)


@nb.njit(cache=True)
def merge(P, plo, G, glo, kcap, nlo, nhi):
    """out[k1 + k2, clip(d1 + c) − nlo] = min P[k1, d1 − plo] + G[k2, c − glo]; sums
    below ``nlo`` are dropped, above ``nhi`` clipped to it; k1 + k2 ≤ kcap.  Entries at
    or above ``INF`` are impossible.

    Column pair by column pair, a (min, +) convolution over k (:func:`_convolve`) on the
    transposed tables, so that its inner loop runs over contiguous rows of adversaries
    (5–19× the row-by-row loop on the largest merges of a 10⁴-agent tree)."""
    k1n, w1 = P.shape
    k2n, w2 = G.shape
    kn = min(k1n + k2n - 1, kcap + 1)
    width = nhi - nlo + 1
    Pt, p_first = _columns(P)
    Gt, g_first = _columns(G)
    out = np.full((width, kn), INF, dtype=np.int64)
    for i1 in range(w1):
        if p_first[i1] == k1n:  # the column is INF throughout
            continue
        for i2 in range(w2):
            col = i1 + plo + i2 + glo - nlo
            if col < 0 or g_first[i2] == k2n:
                continue
            _convolve(Pt[i1], p_first[i1], Gt[i2, g_first[i2] :], g_first[i2], out[min(col, width - 1)])
    res = np.empty((kn, width), dtype=np.int64)
    for i in range(width):
        for k in range(kn):
            v = out[i, k]
            if k > 0 and res[k - 1, i] < v:  # at most k adversaries
                v = res[k - 1, i]
            res[k, i] = v
    return res


@nb.njit(cache=True)
def _columns(T):
    """T's columns, contiguous, and each one's first finite row (the tables are nonincreasing
    in k, so a column is INF before it and finite after; the row count when INF throughout)."""
    kn, w = T.shape
    Tt = np.ascontiguousarray(T.T)
    first = np.empty(w, dtype=np.int64)
    for i in range(w):
        r = 0
        while r < kn and Tt[i, r] >= INF:
            r += 1
        first[i] = r
    return Tt, first


@nb.njit(cache=True)
def _convolve(f, f0, g, g0, out):
    """out[j + g0 + i] ← min(out[…], f[j] + g[i]) for j ≥ f0 and j + g0 + i < len(out): the
    (min, +) convolution of two finite stretches of columns; the loop over i runs from 0
    over contiguous views, so that it vectorizes."""
    kn = out.shape[0]
    for j in range(f0, f.shape[0]):
        m = min(g.shape[0], kn - j - g0)
        if m <= 0:
            break
        v = f[j]
        o = out[j + g0 : j + g0 + m]
        for i in range(m):
            s = v + g[i]
            if s < o[i]:
                o[i] = s


@nb.njit(cache=True)
def find_split(P, plo, G, glo, k, d, value, nlo, nhi):
    """(k1, d1, k2, c) with k1 + k2 ≤ k, clip(d1 + c) = d and P + G = ``value``; (−1, …)
    when there is none.  ``value`` is :func:`merge`'s entry, the least such sum, and G's
    columns are nonincreasing, so k2 = k − k1 (or G's last row) is the one to try."""
    k1n, w1 = P.shape
    k2n, w2 = G.shape
    for i1 in range(w1):
        for i2 in range(w2):
            s = i1 + plo + i2 + glo
            if s < nlo or min(s, nhi) != d:
                continue
            for k1 in range(min(k1n, k + 1)):
                k2 = min(k - k1, k2n - 1)
                if P[k1, i1] < INF and P[k1, i1] + G[k2, i2] == value:
                    return k1, i1 + plo, k2, i2 + glo
    return -1, 0, -1, 0


@nb.njit(cache=True)
def contribution_table(same, same_lo, opposite, opp_top, big, small, edge_same):
    """What a child offers its parent of action A (module :mod:`tree_dp`): from the child's
    table at A (margins d ≥ same_lo), contribution min(big, big − small + d) and the edge's
    welfare ``edge_same``; from its table at the other action, only the top margin
    (``opp_top``, its column) counts, contributing −small with no edge welfare.  Returned
    over c ∈ [−small, big]."""
    ks = max(same.shape[0], opposite.shape[0])
    out = np.full((ks, big + small + 1), INF, dtype=np.int64)
    for k in range(ks):
        ka = min(k, same.shape[0] - 1)
        for i in range(same.shape[1]):
            v = same[ka, i]
            if v >= INF:
                continue
            c = big - small + i + same_lo
            if c > big:
                c = big
            if v + edge_same < out[k, c + small]:
                out[k, c + small] = v + edge_same
        kb = min(k, opposite.shape[0] - 1)
        v = opposite[kb, opp_top]
        if v < out[k, 0]:
            out[k, 0] = v
    return out


@nb.njit(cache=True)
def add_own(P, plo, shift, allowed, kcap, lo, hi):
    """The node's own adversary: out[k, clip(d) − lo] from P[k, d − plo] (none) and
    out[k + 1, clip(d + shift) − lo] (one, if ``allowed``); margins below ``lo`` dropped,
    above ``hi`` clipped; at most k adversaries, k ≤ kcap."""
    kn, w = P.shape
    rows = min(kn + (1 if allowed else 0), kcap + 1)
    out = np.full((rows, hi - lo + 1), INF, dtype=np.int64)
    for k in range(kn):
        for i in range(w):
            v = P[k, i]
            if v >= INF:
                continue
            d = i + plo
            if k < rows and d >= lo:
                j = min(d, hi) - lo
                if v < out[k, j]:
                    out[k, j] = v
            if allowed and k + 1 < rows and d + shift >= lo:
                j = min(d + shift, hi) - lo
                if v < out[k + 1, j]:
                    out[k + 1, j] = v
    for k in range(1, rows):
        for j in range(hi - lo + 1):
            if out[k - 1, j] < out[k, j]:
                out[k, j] = out[k - 1, j]
    return out


@nb.njit(cache=True)
def find_own(P, plo, shift, allowed, k, d, value, lo, hi):
    """(k1, d1, s): the entry of P and the own adversary s ∈ {0, 1} behind out[k, d] = value
    of :func:`add_own`; (−1, 0, 0) when there is none."""
    kn, w = P.shape
    for k1 in range(min(kn, k + 1)):
        for i in range(w):
            if P[k1, i] != value:
                continue
            d1 = i + plo
            if d1 >= lo and min(d1, hi) == d:
                return k1, d1, 0
            if allowed and k1 + 1 <= k and d1 + shift >= lo and min(d1 + shift, hi) == d:
                return k1, d1, 1
    return -1, 0, 0
