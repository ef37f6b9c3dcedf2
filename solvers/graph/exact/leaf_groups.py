"""Identical leaves under one agent, merged into its table at once.

A leaf c under a parent v at action a offers v entries (k, contribution, welfare): its
table at a with no adversary (margin 0) or with one of its own action (margin U(a)), and
its table at ¬a (contribution −small, no edge welfare), which needs margin W(a, a) −
W(a, ¬a) + st > 0 and so an adversary (:mod:`solvers.graph.exact.forest`).  Keeping each
row's undominated entries (no other with no more adversaries, no less contribution and no
more welfare) leaves one entry with k = 0 and at most two more with k = 1.

L leaves with the same parent edge and the same protection offer the same entries, so
merging them one by one (L (min, +) products over a partial whose margin window grows
with L: the hub of a star is the forest DP's hard case) computes their L-fold (min, +)
power.  That power is a choice of counts: n₁, n₂ leaves take the two entries with an
adversary, n₀ = L − n₁ − n₂ the free one; the group spends n₁ + n₂ adversaries,
contributes n₀c₀ + n₁c₁ + n₂c₂ and pays n₀w₀ + n₁w₁ + n₂w₂.  :func:`group_table`
enumerates the counts with n₁ + n₂ ≤ kcap straight into the window the merge needs:
O(min(L, kcap)²) steps, and no product at all.  The merge's clipping (sums above the
window's top read as its top, below its bottom dropped) is the same whether it happens
leaf by leaf or once for the group: :func:`~solvers.graph.exact.tree_tables.partial_windows`
clips only what no remaining child can bring back.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from .forest_kernel import inf_of

__all__ = ["MIN_GROUP", "leaf_entries", "group_table", "group_counts", "leaf_runs"]

MIN_GROUP = 2
"""The fewest identical leaves merged as a group."""


def leaf_runs(rooted, game, v: int) -> list[tuple[int, int]]:
    """[start, end) ranges of ``rooted.children[v]``: runs of at least :data:`MIN_GROUP`
    consecutive leaves with equal parent-edge payoffs and protection, and single children."""
    children = rooted.children[v]
    out: list[tuple[int, int]] = []
    i = 0
    while i < len(children):
        j = i + 1
        if rooted.size[children[i]] == 1:
            key = _leaf_key(rooted, game, children[i])
            while j < len(children) and rooted.size[children[j]] == 1 and _leaf_key(rooted, game, children[j]) == key:
                j += 1
        if j - i >= MIN_GROUP:
            out.append((i, j))
        else:
            out.extend((t, t + 1) for t in range(i, j))
        i = j
    return out


def _leaf_key(rooted, game, c: int) -> tuple[int, int, bool, int]:
    e = rooted.parent_edge[c]
    price = 0 if game.price_class is None else int(game.price_class[c])
    return int(game.X[e]), int(game.Y[e]), bool(game.allowed[c]), price


def leaf_entries(G: np.ndarray, g_lo: int) -> np.ndarray | None:
    """The undominated entries (k, contribution, welfare) of one leaf's offer table ``G``
    (rows k, columns c − g_lo), as rows of an int64 array: the free entry first, then those
    that need the leaf's adversary; None when the offer is not of that shape (then the
    leaves are merged one by one)."""
    found: list[tuple[int, int, int]] = []
    for k in range(G.shape[0]):
        for i in np.flatnonzero(G[k] < inf_of(G)).tolist():
            entry = (k, int(i) + g_lo, int(G[k, i]))
            if not any(f[0] <= entry[0] and f[1] >= entry[1] and f[2] <= entry[2] for f in found):
                found = [f for f in found if not (f[0] == k and f[1] <= entry[1] and f[2] >= entry[2])] + [entry]
    free = [f for f in found if f[0] == 0]
    paid = [f for f in found if f[0] == 1]
    if G.shape[0] > 2 or len(free) != 1 or len(paid) > 2:
        return None
    return np.array(free + paid, dtype=np.int64).reshape(-1, 3)


@nb.njit(cache=True)
def _sums(entries, count, n1, n2):
    """(contribution, welfare) of ``count`` leaves: n₁ and n₂ on the paid entries (those the
    offer has), the rest on the free one."""
    n0 = count - n1 - n2
    c, w = n0 * entries[0, 1], n0 * entries[0, 2]
    if entries.shape[0] >= 2:
        c += n1 * entries[1, 1]
        w += n1 * entries[1, 2]
    if entries.shape[0] == 3:
        c += n2 * entries[2, 1]
        w += n2 * entries[2, 2]
    return c, w


@nb.njit(cache=True, nogil=True)
def group_table(entries, count, kcap, lo, hi, like):
    """out[k, clip(c) − lo]: the least welfare of ``count`` leaves taking ``entries`` (free
    entry first) with at most k ≤ kcap adversaries and contribution c ≥ lo (clipped at hi);
    of the dtype of the table ``like``."""
    paid = entries.shape[0] - 1
    rows = min(count, kcap) + 1 if paid > 0 else 1
    out = np.full((rows, hi - lo + 1), inf_of(like), dtype=like.dtype)
    for n1 in range(rows if paid >= 1 else 1):
        top = min(count - n1, rows - 1 - n1) if paid == 2 else 0
        for n2 in range(top + 1):
            c, w = _sums(entries, count, n1, n2)
            if c < lo:
                continue
            j = min(c, hi) - lo
            if w < out[n1 + n2, j]:
                out[n1 + n2, j] = w
    for k in range(1, rows):
        for j in range(hi - lo + 1):
            if out[k - 1, j] < out[k, j]:
                out[k, j] = out[k - 1, j]
    return out


@nb.njit(cache=True)
def group_counts(entries, count, k, d, value, lo, hi):
    """(n₀, n₁, n₂) behind entry (k, d) = ``value`` of :func:`group_table`: at most k
    adversaries, clipped contribution ≥ d and welfare ≤ ``value``; (−1, 0, 0) if none."""
    paid = entries.shape[0] - 1
    for n1 in range(min(count, k) + 1 if paid >= 1 else 1):
        top = min(count - n1, k - n1) if paid == 2 else 0
        for n2 in range(top + 1):
            c, w = _sums(entries, count, n1, n2)
            if c >= lo and min(c, hi) >= d and w <= value:
                return count - n1 - n2, n1, n2
    return -1, 0, 0
