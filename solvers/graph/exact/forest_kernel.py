"""Compiled inner loops of the forest dynamic program (:mod:`solvers.graph.exact.forest`).

Tables are integer arrays ``T[k, d - lo]``: the welfare of a partial solution that spends at
most k adversaries and whose potential margin is d (clipped into [lo, hi]); ``INF`` (int64
tables) or ``INF32`` (int32 tables, used when every welfare is below ``NARROW_WELFARE``: half
the memory, and twice the lanes of the vector units, which for int32 also have a minimum
instruction) marks the impossible, :func:`inf_of` says which.  A sum of two entries fits
either type, and no entry is ever above its marker.  Every use of a table is monotone in
the margin, so what counts is the least welfare over margins ≥ d: that is exact from a
table's first needed row on, and so is every entry no other dominates (fewer adversaries,
no less margin, no more welfare); a dominated entry may hold more.  ``merge`` is the
(min, +) product of two tables over k and d, ``find_split`` recovers one pair of entries
behind a least merged entry.
"""

from __future__ import annotations

import numba as nb
import numpy as np

__all__ = [
    "INF",
    "INF32",
    "NARROW_WELFARE",
    "inf_of",
    "merge",
    "find_split",
    "contribution_table",
    "add_own",
    "find_own",
]

INF = np.int64(1) << np.int64(60)
INF32 = np.int32((1 << 30) - 1)
NARROW_WELFARE = 1 << 29
"""Tables whose welfare stays below this are int32 (the DP's total welfare Σ X_e decides)."""


@nb.njit(inline="always")
def inf_of(T):
    """The impossible marker of table ``T``: ``INF32`` for int32, ``INF`` for int64."""
    return INF32 if T.itemsize == 4 else INF


@nb.njit(cache=True, nogil=True)
def merge(P, plo, G, glo, kcap, nlo, nhi, olo=0):
    """out[k1 + k2, clip(d1 + c) − nlo] = min P[k1, d1 − plo] + G[k2, c − glo]; sums
    below ``nlo`` are dropped, above ``nhi`` clipped to it; olo ≤ k1 + k2 ≤ kcap (the rows
    below ``olo`` are left INF).  Entries at or above ``INF`` are impossible.

    Column pair by column pair, a (min, +) convolution over k (:func:`_convolve`) on the
    transposed tables, so that its inner loop runs over contiguous rows of adversaries
    (5–19× the row-by-row loop on the largest merges of a 10⁴-agent tree), and over the
    stretch of each column that holds its undominated entries (:func:`_columns`).  An
    entry the result holds is therefore no lower than the least over the pairs that give
    it, and no lower than it needs to be: an entry dominated in the result may be larger
    than that least (or INF), which no use of the table can tell apart."""
    k1n, w1 = P.shape
    k2n, w2 = G.shape
    kn = min(k1n + k2n - 1, kcap + 1)
    olo = min(olo, kn - 1)  # a row past the end reads as the last: that one is computed
    width = nhi - nlo + 1
    if k1n == 1 and w1 == 1:  # a first child: its offer, shifted into the window
        return _shifted(P[0, 0], plo, G, glo, kn, nlo, nhi, olo)
    Pt, p_first, p_last = _columns(P)
    Gt, g_first, g_last = _columns(G)
    out = np.full((width, kn), inf_of(P), dtype=P.dtype)
    for i1 in range(w1):
        if p_last[i1] < 0:  # no entry of the column counts
            continue
        f = Pt[i1, : p_last[i1] + 1]
        for i2 in range(w2):
            col = i1 + plo + i2 + glo - nlo
            if col < 0 or g_last[i2] < 0:
                continue
            _convolve(f, p_first[i1], Gt[i2, g_first[i2] : g_last[i2] + 1], g_first[i2], olo, out[min(col, width - 1)])
    res = np.empty((kn, width), dtype=P.dtype)
    for i in range(width):
        for k in range(kn):
            v = out[i, k]
            if k > 0 and res[k - 1, i] < v:  # at most k adversaries
                v = res[k - 1, i]
            res[k, i] = v
    return res


@nb.njit(cache=True, nogil=True)
def _shifted(v, plo, G, glo, kn, nlo, nhi, olo):
    """:func:`merge` of the one-entry table [v] at margin ``plo`` with G: G's entries plus v,
    their margins moved by ``plo`` into [nlo, nhi] (rows from ``olo``; G is nonincreasing in
    k, so its row ``olo`` holds the least over the rows up to it)."""
    width = nhi - nlo + 1
    inf = inf_of(G)
    out = np.full((kn, width), inf, dtype=G.dtype)
    if v >= inf:
        return out
    for k in range(olo, kn):
        for i in range(G.shape[1]):
            col = plo + i + glo - nlo
            g = G[k, i]
            if col < 0 or g >= inf:
                continue
            col = min(col, width - 1)
            if v + g < out[k, col]:
                out[k, col] = v + g
    return out


@nb.njit(cache=True)
def _columns(T):
    """T's columns, contiguous, and in each the first and last row of an entry that no other
    entry dominates ((first, last) = (rows, −1) when there is none).  (k', d') dominates
    (k, d) when k' ≤ k, d' ≥ d and T[k', d'] ≤ T[k, d]: every use of a table is monotone in
    the margin (a parent's acceptance, a contribution, the root's test), so the dominated
    entry can only give merged entries that others match or beat."""
    kn, w = T.shape
    inf = inf_of(T)
    Tt = np.ascontiguousarray(T.T)
    first = np.full(w, kn, dtype=np.int64)
    last = np.full(w, -1, dtype=np.int64)
    right = np.full(kn, inf, dtype=T.dtype)  # right[k] = min over the columns right of i
    for i in range(w - 1, -1, -1):
        col = Tt[i]
        above = inf  # min over rows k' < k of the columns ≥ i
        for k in range(kn):
            v = col[k]
            if v < inf and v < right[k] and v < above:
                if first[i] == kn:
                    first[i] = k
                last[i] = k
            above = min(above, min(v, right[k]))
        for k in range(kn):
            right[k] = min(right[k], col[k])
    return Tt, first, last


@nb.njit(cache=True)
def _convolve(f, f0, g, g0, olo, out):
    """out[j + g0 + i] ← min(out[…], f[j] + g[i]) for f0 ≤ j < len(f) and olo ≤ j + g0 + i <
    len(out): the (min, +) convolution of two finite stretches of columns.

    f is cut into maximal runs of equal differences.  Over a run f(j) = a + σj, so the run's
    share of out[t] is a + σ(t − g0) + min of g[i] − σi over a window of i that slides with
    t (:func:`_linear_run`): |run| + |g| steps, not |run|·|g|.  The columns of the forest's
    tables are mostly such runs (each adversary more lowers the welfare by the same amount
    over long stretches).  Short runs go entry by entry (:func:`_rows`).

    Rows below ``olo`` are not computed, so the pairs landing there must reach out[olo]
    another way: each such pair can be moved up its columns (nonincreasing) until it lands
    on out[olo] or reaches both columns' ends, so the one pair of ends is the only one to
    add, into row ``olo``."""
    n = f.shape[0]
    corner = n - 1 + g0 + g.shape[0] - 1
    if corner < olo < out.shape[0] and f[n - 1] + g[g.shape[0] - 1] < out[olo]:
        out[olo] = f[n - 1] + g[g.shape[0] - 1]
    j = f0
    short = -1  # the first of the short runs not yet done (they go together)
    while j < n:
        e = j + 1
        if e < n:
            step = f[e] - f[j]
            while e + 1 < n and f[e + 1] - f[e] == step:
                e += 1
            e += 1  # the run is f[j:e]
        length = e - j
        if length * g.shape[0] > 24 * (length + g.shape[0]):
            if short >= 0:
                _rows(f, short, j, g, g0, olo, out)
                short = -1
            _linear_run(f[j], f[j + 1] - f[j], j, e, g, g0, olo, out)
        elif short < 0:
            short = j
        j = e
    if short >= 0:
        _rows(f, short, n, g, g0, olo, out)


@nb.njit(cache=True)
def _rows(f, j0, j1, g, g0, olo, out):
    """out[j + g0 + i] ← min(…, f[j] + g[i]) for j0 ≤ j < j1, out rows from ``olo``; the
    loop over i runs from 0 over contiguous views and stores its minimum unconditionally,
    so that it vectorizes (a conditional store does not, without masked stores)."""
    kn = out.shape[0]
    for j in range(max(j0, olo - g0 - g.shape[0] + 1), j1):
        m = min(g.shape[0], kn - j - g0)
        if m <= 0:
            break
        i0 = max(0, olo - j - g0)
        v = f[j]
        o = out[j + g0 + i0 : j + g0 + m]
        h = g[i0:m]
        for i in range(m - i0):
            o[i] = min(o[i], v + h[i])


@nb.njit(cache=True)
def _linear_run(fj0, step, j0, j1, g, g0, olo, out):
    """out[t] ← min(out[t], f(j) + g[t − g0 − j]) over j0 ≤ j < j1 with f(j) = fj0 + step·(j − j0):
    out[t] = fj0 + step·(t − g0 − j0) + min of g[i] − step·i over i ∈ [t − g0 − j1 + 1,
    t − g0 − j0], by a monotone queue of the window's candidates."""
    ng, kn = g.shape[0], out.shape[0]
    t_lo, t_hi = max(j0 + g0, olo), min(j1 - 1 + g0 + ng - 1, kn - 1)
    if t_lo > t_hi:
        return
    queue = np.empty(ng, dtype=np.int64)
    head, tail = 0, 0
    nxt = 0  # the next i to enter the window
    for t in range(t_lo, t_hi + 1):
        top = min(t - g0 - j0, ng - 1)
        while nxt <= top:
            h = g[nxt] - step * nxt
            while tail > head and g[queue[tail - 1]] - step * queue[tail - 1] >= h:
                tail -= 1
            queue[tail] = nxt
            tail += 1
            nxt += 1
        bottom = t - g0 - j1 + 1
        while queue[head] < bottom:
            head += 1
        i = queue[head]
        s = fj0 + step * (t - g0 - j0 - i) + g[i]
        if s < out[t]:
            out[t] = s


@nb.njit(cache=True)
def find_split(P, plo, G, glo, k, d, value, nlo, nhi):
    """(k1, d1, k2, c) with k1 + k2 ≤ k, clip(d1 + c) ≥ d and P + G ≤ ``value``; (−1, …)
    when there is none.  As in :func:`find_own` the sum found is ``value``; G's columns are
    nonincreasing, so k2 = k − k1 (or G's last row) is the one to try."""
    k1n, w1 = P.shape
    k2n, w2 = G.shape
    for i1 in range(w1):
        for i2 in range(w2):
            s = i1 + plo + i2 + glo
            if s < nlo or min(s, nhi) < d:
                continue
            for k1 in range(min(k1n, k + 1)):
                k2 = min(k - k1, k2n - 1)
                if P[k1, i1] < inf_of(P) and G[k2, i2] < inf_of(G) and P[k1, i1] + G[k2, i2] <= value:
                    return k1, i1 + plo, k2, i2 + glo
    return -1, 0, -1, 0


@nb.njit(cache=True, nogil=True)
def contribution_table(same, same_lo, opposite, opp_top, big, small, edge_same):
    """What a child offers its parent of action A (module :mod:`tree_dp`): from the child's
    table at A (margins d ≥ same_lo), contribution min(big, big − small + d) and the edge's
    welfare ``edge_same``; from its table at the other action, only the top margin
    (``opp_top``, its column) counts, contributing −small with no edge welfare.  Returned
    over c ∈ [−small, big]."""
    ks = max(same.shape[0], opposite.shape[0])
    inf = inf_of(same)
    out = np.full((ks, big + small + 1), inf, dtype=same.dtype)
    for k in range(ks):
        ka = min(k, same.shape[0] - 1)
        for i in range(same.shape[1]):
            v = same[ka, i]
            if v >= inf:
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


@nb.njit(cache=True, nogil=True)
def add_own(P, plo, shift, allowed, kcap, lo, hi, first=0):
    """The node's own adversary: out[k, clip(d) − lo] from P[k, d − plo] (none) and from
    P[k − 1, d + shift − plo] (one, if ``allowed``); margins below ``lo`` dropped, above
    ``hi`` clipped; at most k adversaries, first ≤ k ≤ kcap (rows below ``first`` are left
    INF; a row past the end of P reads as its last)."""
    kn, w = P.shape
    rows = min(kn + (1 if allowed else 0), kcap + 1)
    first = min(first, rows - 1)
    inf = inf_of(P)
    out = np.full((rows, hi - lo + 1), inf, dtype=P.dtype)
    for k in range(first, rows):
        for i in range(w):
            d = i + plo
            v = P[min(k, kn - 1), i]
            if v < inf and d >= lo:
                j = min(d, hi) - lo
                if v < out[k, j]:
                    out[k, j] = v
            if allowed and k >= 1:
                v = P[min(k - 1, kn - 1), i]
                if v < inf and d + shift >= lo:
                    j = min(d + shift, hi) - lo
                    if v < out[k, j]:
                        out[k, j] = v
        if k > first:
            for j in range(hi - lo + 1):
                if out[k - 1, j] < out[k, j]:
                    out[k, j] = out[k - 1, j]
    return out


@nb.njit(cache=True)
def find_own(P, plo, shift, allowed, k, d, value, lo, hi):
    """(k1, d1, s): an entry of P and the own adversary s ∈ {0, 1} that give at most
    ``value`` with at most k adversaries and margin at least d (:func:`add_own`); (−1, 0, 0)
    when there is none.  The read-back asks for the least value there is, so the entry found
    gives exactly ``value`` (the tables' dominated entries may hold more: :func:`merge`)."""
    kn, w = P.shape
    for k1 in range(min(kn, k + 1)):
        for i in range(w):
            if P[k1, i] > value:
                continue
            d1 = i + plo
            if d1 >= lo and min(d1, hi) >= d:
                return k1, d1, 0
            if allowed and k1 + 1 <= k and d1 + shift >= lo and min(d1 + shift, hi) >= d:
                return k1, d1, 1
    return -1, 0, 0
