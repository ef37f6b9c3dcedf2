"""The tables of the forest dynamic program, shared by the forest solver and the pendant folding.

See :mod:`solvers.graph.exact.forest` for the mathematics: a rooted subtree's table
T[a][k][d] is the least welfare of the subtree with its root at action a, at most k
adversaries and potential margin d; children are merged into their parent one at a time,
a run of identical leaves at once (:mod:`solvers.graph.exact.forest_kernel`,
:mod:`solvers.graph.exact.leaf_groups`), and :func:`descend` writes back the choices
behind an entry.
"""

from __future__ import annotations

import time

import numpy as np

from .forest_kernel import INF, add_own, contribution_table, find_own, find_split, merge, inf_of
from .leaf_groups import group_counts, group_table, leaf_entries, leaf_runs
from .rooted import RootedForest, ScaledGame

__all__ = [
    "RootedForest",
    "ScaledGame",
    "child_offer",
    "child_state",
    "descend",
    "margin_window",
    "merged_children",
    "offer_range",
    "partial_windows",
    "root_values",
    "split_children",
    "trim_rows",
    "with_own",
]


def margin_window(game: ScaledGame, rooted: RootedForest, v: int, a: int) -> tuple[int, int]:
    """[lo, hi] of v's margin when it plays a (the root: D ≥ st, nothing above matters)."""
    e = rooted.parent_edge[v]
    if e < 0:
        return game.st, game.st
    X, Y = int(game.X[e]), int(game.Y[e])
    return (-X + game.st, Y + game.st) if a == 1 else (-Y + game.st, X + game.st)


def offer_range(game: ScaledGame, rooted: RootedForest, c: int, a: int) -> tuple[int, int, int, int]:
    """(big, small, edge welfare, −small): child c's offer to a parent at action a spans the
    margins [−small, big] (:func:`tree_kernel.contribution_table`)."""
    e = rooted.parent_edge[c]
    X, Y = int(game.X[e]), int(game.Y[e])
    big, small, edge = (X, Y, X) if a == 1 else (Y, X, Y)
    return big, small, edge * game.welfare_scale, -small


def child_offer(game: ScaledGame, rooted: RootedForest, tables, c: int, a: int):
    """(G, lo): what child c offers a parent playing a (:func:`tree_kernel.contribution_table`)."""
    big, small, edge, g_lo = offer_range(game, rooted, c, a)
    same_lo = margin_window(game, rooted, c, a)[0]
    other = tables[c][1 - a]
    return contribution_table(tables[c][a], same_lo, other, other.shape[1] - 1, big, small, edge), g_lo


def partial_windows(game: ScaledGame, rooted: RootedForest, v: int, a: int, lo: int, hi: int, own: bool):
    """[(nlo, nhi)]: the margin window of each of v's partials (children 1…j merged) when v's
    table spans [lo, hi]: what the rest can still repair or spoil, within what these
    children can reach."""
    ranges = []
    for c in rooted.children[v]:
        big, _, _, g_lo = offer_range(game, rooted, c, a)
        ranges.append((g_lo, big))
    rem_lo = sum(r[0] for r in ranges)
    rem_hi = sum(r[1] for r in ranges) + (game.U[a] if own and game.allowed[v] else 0)
    done_lo = done_hi = 0
    out = []
    for c_lo, c_hi in ranges:
        rem_lo, rem_hi, done_lo, done_hi = rem_lo - c_lo, rem_hi - c_hi, done_lo + c_lo, done_hi + c_hi
        nlo = max(lo - rem_hi, done_lo)
        out.append((nlo, max(min(hi - rem_lo, done_hi), nlo)))
    return out


def merged_children(
    game: ScaledGame,
    rooted: RootedForest,
    tables,
    v: int,
    a: int,
    kcap: int,
    window: tuple[int, int] | None = None,
    own: bool = True,
    first: int = 0,
    keep: bool = True,
    deadline: float | None = None,
):
    """The partial tables of v at action a, child by child (a run of identical leaves at
    once: :mod:`solvers.graph.exact.leaf_groups`): [(P, lo, hi, G, glo, members, entries)],
    and the final window (lo, hi): :func:`margin_window`'s unless ``window`` is given;
    ``own=False`` when no own adversary of v follows (v's adversary is decided elsewhere).
    Rows of v's table below ``first`` are not needed: the partials are computed from the
    rows that :meth:`RootedForest.partial_first_rows` says row ``first`` needs (INF below).
    With ``keep=False`` the partials are not kept (the steps come back empty): an agent
    with thousands of children would hold them all.  Past ``deadline``
    (``time.perf_counter()``) it raises :class:`TimeoutError` between two merges."""
    lo, hi = margin_window(game, rooted, v, a) if window is None else window
    children = rooted.children[v]
    if not children:  # a leaf: the empty partial
        return np.zeros((1, 1), dtype=game.dtype), 0, [], (lo, hi)
    windows = partial_windows(game, rooted, v, a, lo, hi, own)
    rows = rooted.partial_first_rows(v, first + (0 if own else 1))
    P = np.zeros((1, 1), dtype=game.dtype)
    plo = 0
    steps = []
    for start, end, entries in _units(game, rooted, tables, v, a):
        if deadline is not None and time.perf_counter() > deadline:
            raise TimeoutError
        nlo, nhi = windows[end - 1]
        if entries is None:
            G, g_lo = child_offer(game, rooted, tables, children[start], a)
        else:
            G, g_lo = _group_offer(entries, end - start, kcap, plo, P, nlo, nhi)
        nxt = merge(P, plo, G, g_lo, kcap, nlo, nhi, rows[end])
        if keep:
            steps.append((P, plo, G, g_lo, nlo, nhi, tuple(children[start:end]), entries))
        P, plo = nxt, nlo
    return P, plo, steps, (lo, hi)


def _units(game, rooted, tables, v, a) -> list[tuple[int, int, np.ndarray | None]]:
    """(start, end, entries) over ``rooted.children[v]``: a run of identical leaves merged as
    a group (its leaf's offer ``entries``), or one child (None)."""
    out: list[tuple[int, int, np.ndarray | None]] = []
    for start, end in leaf_runs(rooted, game, v):
        entries = None
        if end - start > 1:
            entries = leaf_entries(*child_offer(game, rooted, tables, rooted.children[v][start], a))
        if entries is None:
            out.extend((t, t + 1, None) for t in range(start, end))
        else:
            out.append((start, end, entries))
    return out


def _group_offer(entries, count, kcap, plo, P, nlo, nhi):
    """(G, g_lo): ``count`` identical leaves' group table over the contributions that can
    land in [nlo, nhi] after the partial P (margins from ``plo``)."""
    lo = max(nlo - (plo + P.shape[1] - 1), count * int(entries[:, 1].min()))
    hi = max(min(nhi - plo, count * int(entries[:, 1].max())), lo)
    return group_table(entries, count, kcap, lo, hi, P), lo


def with_own(game: ScaledGame, P, plo, a: int, kcap: int, lo: int, hi: int, allowed: bool, first: int = 0):
    """The node's table: its own adversary (or none; none if it is protected) added to the
    children's partial (rows from ``first``)."""
    return add_own(P, plo, game.U[a], allowed, kcap, lo, hi, first)


def trim_rows(T: np.ndarray) -> np.ndarray:
    """Drop trailing rows equal to the one before (a row past the end reads as the last)."""
    k = T.shape[0]
    while k > 1 and np.array_equal(T[k - 1], T[k - 2]):
        k -= 1
    return T[:k]


def descend(game, rooted, tables, root, a, k, d, value, kcap, profile, sx, sy, kept=None) -> None:
    """Write the choices behind entry (k, d) = ``value`` of the root's table at action a.
    An agent's partials are those the forward pass kept (``kept[v][a]``, the
    :func:`merged_children` result, where given), or merged again with the rows its entry
    (k, ·) needs: from :meth:`RootedForest.partial_first_rows` up to k (no split of k uses
    more).  Kept partials hold more rows, each the same least welfare, so any split they
    show is one behind the entry."""
    stack = [(root, a, k, d, value)]
    while stack:
        v, a, k, d, value = stack.pop()
        profile[v] = a
        if kept is not None and kept[v] is not None:
            P, plo, steps, (lo, hi) = kept[v][a]
        else:
            P, plo, steps, (lo, hi) = merged_children(game, rooted, tables, v, a, min(kcap, k), first=k)
        k1, d1, own = find_own(P, plo, game.U[a], bool(game.allowed[v]), k, d, value, lo, hi)
        if k1 < 0 or P[k1, d1 - plo] != value:
            raise AssertionError("forest DP: no split behind a table entry")
        if own == 1:
            (sx if a == 1 else sy)[v] = 1
        stack.extend(split_children(game, rooted, tables, v, a, steps, k1, d1, int(P[k1, d1 - plo])))


def split_children(game, rooted, tables, v, a, steps, k, d, value) -> list[tuple]:
    """The children's states (child, action, k, margin, value) behind entry (k, d) = ``value``
    of v's merged partial (``steps`` from :func:`merged_children`)."""
    out = []
    for Pp, pp_lo, G, g_lo, nlo, nhi, members, entries in reversed(steps):
        k1, d1, kc, cc = find_split(Pp, pp_lo, G, g_lo, k, d, value, nlo, nhi)
        if k1 < 0 or Pp[k1, d1 - pp_lo] + G[kc, cc - g_lo] != value:
            raise AssertionError("forest DP: no split behind a partial entry")
        offer = int(G[kc, cc - g_lo])
        if entries is None:
            out.append(child_state(game, rooted, tables, members[0], a, kc, cc, offer))
        else:
            hi = g_lo + G.shape[1] - 1
            counts = group_counts(entries, len(members), kc, cc, offer, g_lo, hi)
            if counts[0] < 0:
                raise AssertionError("forest DP: no counts behind a group entry")
            kinds = [0] * counts[0] + [1] * counts[1] + [2] * counts[2]
            for c, t in zip(members, kinds):
                kt, ct, wt = (int(x) for x in entries[t])
                out.append(child_state(game, rooted, tables, c, a, kt, ct, wt))
        k, d, value = k1, d1, int(Pp[k1, d1 - pp_lo])
    return out


def child_state(game, rooted, tables, c, a, k, contribution, value):
    """(child, its action, k, margin, its table value) behind the offer (k, contribution)."""
    big, small, edge, _ = offer_range(game, rooted, c, a)
    same = tables[c][a]
    lo, _ = margin_window(game, rooted, c, a)
    ka = min(k, same.shape[0] - 1)
    for i in range(same.shape[1]):
        d = i + lo
        if min(big, big - small + d) == contribution and same[ka, i] + edge == value:
            return c, a, ka, d, value - edge
    other = tables[c][1 - a]
    kb = min(k, other.shape[0] - 1)
    top = other.shape[1] - 1
    if contribution == -small and other[kb, top] == value:
        return c, 1 - a, kb, margin_window(game, rooted, c, 1 - a)[1], value
    raise AssertionError("forest DP: no child state behind an offer")


def root_values(tables, root: int, budget: int) -> np.ndarray:
    """best[a, k]: the least welfare of the root's tree at root action a with at most k
    adversaries (int64, ``INF`` where impossible, whatever the tables' dtype)."""
    rows = budget + 1
    out = np.full((2, rows), INF, dtype=np.int64)
    for a in (0, 1):
        t = tables[root][a][:, 0].astype(np.int64)
        t[t >= inf_of(tables[root][a])] = INF
        out[a, :] = t[np.minimum(np.arange(rows), t.size - 1)]
    return out
