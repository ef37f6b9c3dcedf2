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

Cost: Σ over merges of (rows × margins)² at worst, rows ≤ min(subtree size, B) + 1 (the
margin window has r_e(2q+p) + 1 values), much less where the tables' columns run in equal
steps (:mod:`solvers.graph.exact.forest_kernel`); every table is kept for the read-back,
and the partials behind them as far as ``KEPT_PARTIAL_BYTES`` allows (the rest are merged
again there).  :func:`forest_cost` gives both before anything runs.
"""

from __future__ import annotations

import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from fractions import Fraction

import numpy as np
from scipy.sparse.csgraph import connected_components

from ..read.graphs import Graph
from .allocator import keep_freed_blocks
from .forest_kernel import INF
from .forest_work import MAX_TABLE_BYTES, THREADED_SUBTREE, ForestCost, forest_cost, forest_threads
from .tree_tables import RootedForest, ScaledGame, descend, merged_children, root_values, trim_rows, with_own

__all__ = [
    "KEPT_PARTIAL_BYTES",
    "PACE_AFTER",
    "MAX_TABLE_BYTES",
    "ForestAttack",
    "ForestCost",
    "is_forest",
    "forest_cost",
    "solve_forest_dp",
    "warm_kernels",
]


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


KEPT_PARTIAL_BYTES = 1 << 29
"""The most memory the forward pass may keep of its partials (agent by agent, in its order,
until this is spent) so that the read-back need not merge them again: the read-back took a
quarter of the DP on trees of 10⁴ agents (bench/RESULTS.md)."""


PACE_AFTER = 0.5
"""Seconds of the DP before its pace is judged (earlier the rate so far is mostly noise)."""

_WARM_EDGES = ((0, 1), (0, 2), (0, 3), (0, 4), (4, 5), (4, 6), (6, 7))
_warmed: set[str] = set()


def warm_kernels(dtype) -> None:
    """Compile the DP's kernels for tables of ``dtype`` (or load them from numba's cache)
    once per process, by the DP on a fixed 8-agent tree (a run of leaves, a subtree, both
    tie rules): a paced DP's rate must be its work, not its kernels' compilation, which
    takes seconds on a fresh install and made 60-agent trees give up on their pace."""
    key = np.dtype(dtype).name
    if key in _warmed:
        return
    _warmed.add(key)
    tree = Graph(tuple(range(8)), np.array(_WARM_EDGES, dtype=np.int64), "warm-up")
    for ties in ("adversary", "strict"):
        solve_forest_dp(tree, Fraction(3, 10), 3, ties, narrow=key == "int32")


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
    pace: np.ndarray | None = None,
    narrow: bool = True,
) -> ForestAttack | None:
    """The worst-case attack on a forest (checked by the caller to be one), or None when
    ``deadline`` (``time.perf_counter()``) passes first, or when ``pace`` (the budgeted
    seconds after each agent of the DP's order, cumulative) shows it will: past
    ``PACE_AFTER`` seconds, the rest of the budget at the rate so far would end past the
    deadline.  ``protected`` (0/1 per agent) takes no adversary.  ``narrow=False``: int64
    tables even where int32 would hold every welfare.  Strict with no placement
    holding a unique maximizer: the empty attack is returned with its all-x welfare (the
    product counts such a case as η = 1)."""
    keep_freed_blocks()
    game = ScaledGame(graph, alpha, weights, denominator, ties == "strict", protected, narrow=narrow)
    if pace is not None:
        warm_kernels(game.dtype)
    rooted = RootedForest(graph)
    first = rooted.first_rows(budget)
    tables: list = [None] * graph.n
    kept: list = [None] * graph.n
    room = KEPT_PARTIAL_BYTES
    pool = ThreadPoolExecutor(1) if forest_threads() > 1 else None
    start = time.perf_counter()
    try:
        for t, v in enumerate(rooted.order):
            now = time.perf_counter()
            if deadline is not None and (now > deadline or _behind(pace, t, now - start, deadline - now)):
                raise TimeoutError
            keep = room > 0 and len(rooted.children[v]) > 0
            both = pool is not None and rooted.size[v] >= THREADED_SUBTREE
            merged = _agent_tables(
                game, rooted, tables, v, budget, int(first[v]), keep, deadline, pool if both else None
            )
            tables[v] = [m[4] for m in merged]
            if keep:
                kept[v] = [m[:4] for m in merged]
                room -= sum(m[0].nbytes + sum(s[0].nbytes + s[2].nbytes for s in m[2]) for m in merged)
    except TimeoutError:
        return None
    finally:
        if pool is not None:
            pool.shutdown()
    return _read_back(game, rooted, tables, graph, budget, kept)


def _behind(pace: np.ndarray | None, t: int, elapsed: float, left: float) -> bool:
    """Would the rest of the budget, at the rate so far, take more than ``left`` seconds?"""
    if pace is None or elapsed < PACE_AFTER or t == 0 or pace[t - 1] <= 0:
        return False
    return elapsed / pace[t - 1] * (pace[-1] - pace[t - 1]) > left


def _agent_tables(game, rooted, tables, v, budget, first, keep, deadline, pool):
    """v's two tables (a = 0, 1), each with its merged partial (P, plo, steps, window); a = 1
    in ``pool``'s thread while a = 0 runs here, when a pool is given (the kernels release the
    interpreter's lock)."""

    def one(a):
        P, plo, steps, (lo, hi) = merged_children(
            game, rooted, tables, v, a, budget, first=first, keep=keep, deadline=deadline
        )
        table = trim_rows(with_own(game, P, plo, a, budget, lo, hi, bool(game.allowed[v]), first))
        return P, plo, steps, (lo, hi), table

    if pool is None:
        return [one(0), one(1)]
    other = pool.submit(one, 1)
    try:
        mine = one(0)
    finally:
        theirs = other.result()
    return [mine, theirs]


def _read_back(game, rooted, tables, graph, budget, kept=None) -> ForestAttack:
    total = int(game.X.sum())
    roots = rooted.roots
    per = [root_values(tables, r, budget) for r in roots]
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
        descend(game, rooted, tables, roots[t], a, k_t, game.st, int(per[t][a][k_t]), budget, profile, sx, sy, kept)
    return ForestAttack(profile, sx, sy, int(acc[budget]), total)
