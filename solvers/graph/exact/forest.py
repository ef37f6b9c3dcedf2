"""The informed static adversary on a forest, exactly, by dynamic programming.

**Game** (scaled by q·s, α = p/q, edge weights w_e = r_e/s): an x–x edge pays X_e =
r_e(q+p), a y–y edge Y_e = r_e·q, an x-adversary adds U_x = s(q+p) to its agent's x, a
y-adversary U_y = s·q to its y.  The adversary picks a profile a and disjoint S_x ⊆ {a = x},
S_y ⊆ {a = y} (an adversary on an agent of the other action only raises competitors),
|S| ≤ B, such that a maximizes the potential φ(·;S) (``strict``: uniquely), and minimizes
the welfare Σ_E payoff(a).

**Decomposition.**  Root each tree.  For the subtree of v let A_v be φ of a on it and
M_v(c) the follower's best φ on it with b_v = c.  a is a maximizer iff (i) every subtree is
optimal given its root's action, M_v(a_v) = A_v, and (ii) at the root A_r ≥ M_r(¬a_r); a
subtree interacts with the rest only through v, so a better subtree assignment would be a
better global one.  With the **margin** D_v = A_v − M_v(¬a_v), (i) at the edge v–c (child
c) reads D_c ≥ need(a_v, a_c) = W(a_v, ¬a_c) − W(a_v, a_c), and

    D_v = s_v·U(a_v) + Σ_c [W(a_v, a_c) − max(W(¬a_v, a_c), W(¬a_v, ¬a_c) − D_c)].

``strict`` (a the unique maximizer): every inequality strict, i.e. + 1 on the integer
lattice (the maximizers are traced from the root through the argmax at each edge, so ties
anywhere give a second one, and none gives only a).  A child of the parent's action has a
contribution min(W_same, W_same − W_other + D_c), a child of the other action contributes
the constant −W(¬a_v, ¬a_v)-side payoff and only needs its margin; so a margin matters in
the window [−X_e + st, Y_e + st] for an x-child and [−Y_e + st, X_e + st] for a y-child
(st = 1 for strict): below it no parent accepts it, above it nothing changes.

**Tables.**  T_v[a][k][d]: the least welfare of the subtree with a_v = a, at most k
adversaries and margin d.  Children are merged one at a time by a (min, +) product over
(k, d) (:mod:`solvers.graph.exact.forest_kernel`), partial margins pruned below what the remaining
children can still repair and clipped above what they can still spoil.  Trees of a
forest are combined by a (min, +) product over k.  The attack is read back from the
tables, and :func:`solve_forest` re-validates it by a minimum cut.

Cost: Σ over merges of (rows × margins)², rows ≤ min(subtree size, B) + 1; the margin
window has r_e(2q+p) + 1 values.  :func:`forest_work` estimates it before anything runs.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
from scipy.sparse.csgraph import connected_components

from ..read.graphs import Graph
from .forest_kernel import INF, add_own, contribution_table, find_own, find_split, merge

__all__ = ["ForestAttack", "is_forest", "forest_work", "solve_forest_dp"]


@dataclass(frozen=True)
class ForestAttack:
    """The DP's optimum: profile (1 = x), adversaries (0/1 per agent) and scaled welfare."""

    profile: np.ndarray
    sx: np.ndarray
    sy: np.ndarray
    welfare: int  # Σ_E payoff(a), scaled by q·s
    total: int  # Σ_E X_e: the welfare of all-x, same scale

    @property
    def efficiency(self) -> Fraction:
        return Fraction(self.welfare, self.total)


def is_forest(graph: Graph) -> bool:
    ncomp, _ = connected_components(graph.adjacency, directed=False)
    return graph.m == graph.n - ncomp


class _Scaled:
    """The integer game of the module docstring."""

    def __init__(
        self,
        graph: Graph,
        alpha: Fraction,
        weights: np.ndarray | None,
        denominator: int,
        strict: bool,
        protected: np.ndarray | None = None,
    ):
        p, q = alpha.numerator, alpha.denominator
        r = np.ones(graph.m, dtype=np.int64) if weights is None else np.asarray(weights, dtype=np.int64)
        self.X = r * (q + p)
        self.Y = r * q
        self.U = (denominator * q, denominator * (q + p))  # U[a]: a = 0 (y), 1 (x)
        self.st = 1 if strict else 0
        self.allowed = np.ones(graph.n, dtype=bool) if protected is None else ~np.asarray(protected, dtype=bool)


class _Rooted:
    """Each tree rooted at a centre; children lists and the weight index of the parent edge
    (each component searched on its own, in time linear in its size)."""

    def __init__(self, graph: Graph):
        n = graph.n
        indptr, nbrs = graph.csr
        eid = _edge_ids(graph)
        self.roots: list[int] = []
        self.parent = np.full(n, -1, dtype=np.int64)
        self.parent_edge = np.full(n, -1, dtype=np.int64)
        self.order: list[int] = []  # children before parents
        seen = np.zeros(n, dtype=bool)
        for start in range(n):
            if seen[start]:
                continue
            if indptr[start] == indptr[start + 1]:  # an agent alone
                seen[start] = True
                self.roots.append(start)
                self.order.append(start)
                continue
            far = _bfs(indptr, nbrs, start)[0][-1]
            order, pred = _bfs(indptr, nbrs, far)
            path = [order[-1]]
            while pred[path[-1]] >= 0:
                path.append(pred[path[-1]])
            root = path[len(path) // 2]  # a centre: the middle of a longest path
            order, pred = _bfs(indptr, nbrs, root)
            for v in order[1:]:
                self.parent[v] = pred[v]
            seen[order] = True
            self.roots.append(root)
            self.order.extend(reversed(order))
        self.children: list[list[int]] = [[] for _ in range(n)]
        for v in range(n):
            u = self.parent[v]
            if u >= 0:
                self.children[u].append(v)
                self.parent_edge[v] = eid[(min(u, v), max(u, v))]
        self.indptr, self.nbrs = indptr, nbrs


def _bfs(indptr: np.ndarray, nbrs: np.ndarray, start: int) -> tuple[list[int], dict]:
    """(breadth-first order from ``start``, predecessor of each agent reached; −1 at start)."""
    order, pred = [int(start)], {int(start): -1}
    head = 0
    while head < len(order):
        u = order[head]
        head += 1
        for v in nbrs[indptr[u] : indptr[u + 1]].tolist():
            if v not in pred:
                pred[v] = u
                order.append(v)
    return order, pred


def _edge_ids(graph: Graph) -> dict:
    return {(int(i), int(j)): e for e, (i, j) in enumerate(graph.edges.tolist())}


def _window(game: _Scaled, rooted: _Rooted, v: int, a: int) -> tuple[int, int]:
    """[lo, hi] of v's margin when it plays a (the root: D ≥ st, nothing above matters)."""
    e = rooted.parent_edge[v]
    if e < 0:
        return game.st, game.st
    X, Y = int(game.X[e]), int(game.Y[e])
    return (-X + game.st, Y + game.st) if a == 1 else (-Y + game.st, X + game.st)


def _offer(game: _Scaled, rooted: _Rooted, tables, c: int, a: int):
    """(G, lo): what child c offers a parent playing a (:func:`tree_kernel.contribution_table`)."""
    e = rooted.parent_edge[c]
    X, Y = int(game.X[e]), int(game.Y[e])
    big, small, edge = (X, Y, X) if a == 1 else (Y, X, Y)
    same_lo = _window(game, rooted, c, a)[0]
    other = tables[c][1 - a]
    return contribution_table(tables[c][a], same_lo, other, other.shape[1] - 1, big, small, edge), -small


def _chain(game: _Scaled, rooted: _Rooted, tables, v: int, a: int, kcap: int):
    """The partial tables of v at action a, child by child: [(P, lo, hi, G, glo)], and the
    final window (lo, hi)."""
    lo, hi = _window(game, rooted, v, a)
    offers = [_offer(game, rooted, tables, c, a) for c in rooted.children[v]]
    ranges = [(g_lo, g_lo + G.shape[1] - 1) for G, g_lo in offers]
    rem_lo = sum(r[0] for r in ranges)
    rem_hi = sum(r[1] for r in ranges) + (game.U[a] if game.allowed[v] else 0)
    P = np.zeros((1, 1), dtype=np.int64)
    plo, done_lo, done_hi = 0, 0, 0
    steps = []
    for (G, g_lo), (c_lo, c_hi) in zip(offers, ranges):
        rem_lo -= c_lo
        rem_hi -= c_hi
        done_lo += c_lo
        done_hi += c_hi
        # what the rest can still repair or spoil, within what these children can reach
        nlo, nhi = max(lo - rem_hi, done_lo), min(hi - rem_lo, done_hi)
        nhi = max(nhi, nlo)
        nxt = merge(P, plo, G, g_lo, kcap, nlo, nhi)
        steps.append((P, plo, G, g_lo, nlo, nhi))
        P, plo = nxt, nlo
    return P, plo, steps, (lo, hi)


def _with_own(game: _Scaled, P, plo, a: int, kcap: int, lo: int, hi: int, allowed: bool):
    """The node's table: its own adversary (or none; none if it is protected) added to the
    children's partial."""
    return add_own(P, plo, game.U[a], allowed, kcap, lo, hi)


def _trim(T: np.ndarray) -> np.ndarray:
    """Drop trailing rows equal to the one before (a row past the end reads as the last)."""
    k = T.shape[0]
    while k > 1 and np.array_equal(T[k - 1], T[k - 2]):
        k -= 1
    return T[:k]


def forest_work(graph: Graph, alpha: Fraction, budget: int, weights: np.ndarray | None = None) -> float:
    """An estimate of the DP's inner-loop count (Σ rows·margins of both sides per merge)."""
    p, q = alpha.numerator, alpha.denominator
    r = 1 if weights is None else int(np.max(weights))
    width = r * (2 * q + p) + 1
    rooted = _Rooted(graph)
    size = np.ones(graph.n, dtype=np.int64)
    work = 0.0
    for v in rooted.order:
        acc = 1
        for c in rooted.children[v]:
            work += min(acc, budget + 1) * min(int(size[c]), budget + 1) * (width * width) * 2.0
            acc += int(size[c])
        size[v] = acc
    return work


class _Timeout(Exception):
    pass


def solve_forest_dp(
    graph: Graph,
    alpha: Fraction,
    budget: int,
    ties: str,
    *,
    weights: np.ndarray | None = None,
    denominator: int = 1,
    protected: np.ndarray | None = None,
    deadline: float | None = None,
) -> ForestAttack | None:
    """The worst-case attack on a forest (checked by the caller to be one), or None when
    ``deadline`` (``time.perf_counter()``) passes first.  ``protected`` (0/1 per agent)
    takes no adversary.  Strict with no placement holding a unique maximizer: the empty
    attack is returned with its all-x welfare (the product counts such a case as η = 1)."""
    game = _Scaled(graph, alpha, weights, denominator, ties == "strict", protected)
    rooted = _Rooted(graph)
    tables: list = [None] * graph.n
    try:
        for v in rooted.order:
            if deadline is not None and time.perf_counter() > deadline:
                raise _Timeout
            tables[v] = [None, None]
            for a in (0, 1):
                P, plo, _, (lo, hi) = _chain(game, rooted, tables, v, a, budget)
                tables[v][a] = _trim(_with_own(game, P, plo, a, budget, lo, hi, bool(game.allowed[v])))
    except _Timeout:
        return None
    return _read_back(game, rooted, tables, graph, budget)


def _root_values(tables, root: int, budget: int) -> np.ndarray:
    """best[k] (at most k adversaries) over both root actions, and the action giving it."""
    rows = budget + 1
    out = np.full((2, rows), INF, dtype=np.int64)
    for a in (0, 1):
        t = tables[root][a][:, 0]
        out[a, :] = t[np.minimum(np.arange(rows), t.size - 1)]
    return out


def _read_back(game, rooted, tables, graph, budget) -> ForestAttack:
    total = int(game.X.sum())
    roots = rooted.roots
    per = [_root_values(tables, r, budget) for r in roots]
    best = [np.minimum(v[0], v[1]) for v in per]
    # (min, +) over the trees' budgets, with the split kept for reading back
    acc = best[0].copy()
    splits = []
    for b in best[1:]:
        new = np.full(budget + 1, INF, dtype=np.int64)
        arg = np.zeros(budget + 1, dtype=np.int64)
        for k1 in range(budget + 1):
            if acc[k1] >= INF:
                continue
            cand = acc[k1] + b[: budget + 1 - k1]
            sl = slice(k1, budget + 1)
            better = cand < new[sl]
            new[sl] = np.where(better, cand, new[sl])
            arg[sl] = np.where(better, k1, arg[sl])
        splits.append(arg)
        acc = new
    profile = np.ones(graph.n, dtype=np.int64)
    sx = np.zeros(graph.n, dtype=np.int64)
    sy = np.zeros(graph.n, dtype=np.int64)
    if acc[budget] >= INF:  # strict and no placement gives a unique maximizer
        return ForestAttack(profile, sx, sy, total, total)
    k = budget
    for t in range(len(roots) - 1, -1, -1):
        k_t = k if t == 0 else k - int(splits[t - 1][k])
        if t > 0:
            k = int(splits[t - 1][k])
        a = 0 if per[t][0][k_t] <= per[t][1][k_t] else 1
        _descend(game, rooted, tables, roots[t], a, k_t, game.st, int(per[t][a][k_t]), budget, profile, sx, sy)
    return ForestAttack(profile, sx, sy, int(acc[budget]), total)


def _descend(game, rooted, tables, root, a, k, d, value, kcap, profile, sx, sy) -> None:
    """Write the choices behind entry (k, d) = ``value`` of the root's table at action a."""
    stack = [(root, a, k, d, value)]
    while stack:
        v, a, k, d, value = stack.pop()
        profile[v] = a
        P, plo, steps, (lo, hi) = _chain(game, rooted, tables, v, a, kcap)
        k1, d1, own = find_own(P, plo, game.U[a], bool(game.allowed[v]), k, d, value, lo, hi)
        if k1 < 0:
            raise AssertionError("forest DP: no split behind a table entry")
        if own == 1:
            (sx if a == 1 else sy)[v] = 1
        k, d, value = k1, d1, int(P[k1, d1 - plo])
        for child, (Pp, pp_lo, G, g_lo, nlo, nhi) in zip(reversed(rooted.children[v]), reversed(steps)):
            k1, d1, kc, cc = find_split(Pp, pp_lo, G, g_lo, k, d, value, nlo, nhi)
            if k1 < 0:
                raise AssertionError("forest DP: no split behind a partial entry")
            stack.append(_child_state(game, rooted, tables, child, a, kc, cc, int(G[kc, cc - g_lo])))
            k, d, value = k1, d1, int(Pp[k1, d1 - pp_lo])


def _child_state(game, rooted, tables, c, a, k, contribution, value):
    """(child, its action, k, margin, its table value) behind the offer (k, contribution)."""
    e = rooted.parent_edge[c]
    X, Y = int(game.X[e]), int(game.Y[e])
    big, small, edge = (X, Y, X) if a == 1 else (Y, X, Y)
    same = tables[c][a]
    lo, _ = _window(game, rooted, c, a)
    ka = min(k, same.shape[0] - 1)
    for i in range(same.shape[1]):
        d = i + lo
        if min(big, big - small + d) == contribution and same[ka, i] + edge == value:
            return c, a, ka, d, value - edge
    other = tables[c][1 - a]
    kb = min(k, other.shape[0] - 1)
    top = other.shape[1] - 1
    if contribution == -small and other[kb, top] == value:
        return c, 1 - a, kb, _window(game, rooted, c, 1 - a)[1], value
    raise AssertionError("forest DP: no child state behind an offer")
