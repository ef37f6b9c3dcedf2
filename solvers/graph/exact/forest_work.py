"""What the forest DP (:mod:`solvers.graph.exact.forest`) will do, known before it runs.

Its merges are (min, +) products over (k, d): a partial's rows k1 (adversaries among the
children merged so far) against a child's rows k2, each pair of margins.  Only the rows
that the answer at the budget can need are computed (:meth:`RootedForest.first_rows`,
:meth:`RootedForest.partial_first_rows`): a partial's rows from its first, a child's from
its first, and the merged rows from the next partial's first up to the budget.  Near the
root these are a few rows of thousands (the root itself needs one row: the budget), so the
pairs are counted over that stretch, not over every row.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from .leaf_groups import leaf_runs
from .rooted import narrow_tables
from .tree_tables import RootedForest, ScaledGame, margin_window, offer_range, partial_windows

__all__ = [
    "MAX_TABLE_BYTES",
    "THREADED_SUBTREE",
    "THREADS_ENV",
    "ForestCost",
    "forest_cost",
    "forest_threads",
    "pair_count",
]

MAX_TABLE_BYTES = 1 << 30
"""The most memory the forest DP's tables may take (kept for the read-back, plus the widest
partial); a larger forest goes to the portfolio and the MILP, or is refused for
``method="exact"``.  A path of 6000 agents at α = 3/10, γ = 3/5 needs about 1.6 GiB
(int32 tables; twice that where the welfare needs int64)."""


THREADED_SUBTREE = 256
"""Agents whose subtree holds at least this many agents compute their two tables (a = x, y)
in two threads, when :func:`forest_threads` allows two."""

THREADS_ENV = "ADVCOORD_FOREST_THREADS"


def forest_threads() -> int:
    """The forest DP's threads: ``ADVCOORD_FOREST_THREADS`` (1 or 2), else 2 where the
    process may run on two cores or more."""
    fixed = os.environ.get(THREADS_ENV)
    if fixed:
        if fixed not in ("1", "2"):
            raise ValueError(f"{THREADS_ENV} must be 1 or 2, not {fixed!r}")
        return int(fixed)
    affinity = getattr(os, "sched_getaffinity", None)  # Linux; elsewhere the machine's count
    cores = len(affinity(0)) if affinity is not None else os.cpu_count() or 1
    return 2 if cores >= 2 else 1


@dataclass(frozen=True)
class ForestCost:
    """What the DP will do: ``pairs``, Σ over merges of the row pairs it computes × margins
    of both sides (the convolutions' worst case); ``columns``, Σ over merges of the
    partial's rows × margins × the child's margins (each pair of columns passes over the
    partial's column, however few rows the child has: a hub's many small subtrees);
    ``volume``, Σ over agents and actions of rows × margins (the passes every table takes);
    ``table_bytes``, the tables kept for the read-back plus the largest partial table."""

    pairs: float
    columns: float
    volume: float
    table_bytes: float
    agent_work: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)), compare=False, repr=False)
    """(pairs, columns, volume) of each agent, in the DP's order (its tables and partials)."""


def pair_count(first1: int, last1: int, first2: int, last2: int, lo: int, hi: int) -> int:
    """#{(k1, k2): first1 ≤ k1 ≤ last1, first2 ≤ k2 ≤ last2, lo ≤ k1 + k2 ≤ hi}."""
    if last1 < first1 or last2 < first2 or hi < lo:
        return 0
    return _at_most(first1, last1, last2 - first2, hi - first2) - _at_most(
        first1, last1, last2 - first2, lo - 1 - first2
    )


def _at_most(a: int, b: int, m: int, t: int) -> int:
    """#{(k1, k2): a ≤ k1 ≤ b, 0 ≤ k2 ≤ m, k1 + k2 ≤ t}: m + 1 for each k1 ≤ t − m, then
    t − k1 + 1 for t − m < k1 ≤ t."""
    full = max(0, min(b, t - m) - a + 1)
    lo, hi = max(a, t - m + 1), min(b, t)
    part = (hi - lo + 1) * (t + 1) - (lo + hi) * (hi - lo + 1) // 2 if hi >= lo else 0
    return full * (m + 1) + part


def forest_cost(
    graph: Graph,
    alpha: Fraction,
    budget: int,
    weights: np.ndarray | None = None,
    denominator: int = 1,
    threads: int | None = None,
) -> ForestCost:
    """:class:`ForestCost` of ``graph`` (a forest) at ``alpha`` and ``budget``: the margin
    windows of every partial as :func:`~solvers.graph.exact.tree_tables.merged_children`
    sets them (an agent with many children has wide ones), the rows as the module says.
    With two ``threads`` (default :func:`forest_threads`) an agent of a large subtree counts
    the larger of its two tables' work (the two run at once), others the sum."""
    game = ScaledGame(graph, alpha, weights, denominator, False)
    rooted = RootedForest(graph)
    rows = np.minimum(rooted.size, budget) + 1
    first = rooted.first_rows(budget)
    both = (forest_threads() if threads is None else threads) > 1
    by_agent = np.zeros((len(rooted.order), 3))
    kept = widest = 0.0
    for t, v in enumerate(rooted.order):
        starts = rooted.partial_first_rows(v, int(first[v]))
        work = np.zeros((2, 3))
        for a in (0, 1):
            lo, hi = margin_window(game, rooted, v, a)
            table = float(rows[v]) * (hi - lo + 1)
            kept += table
            work[a], peak = _action_work(game, rooted, v, a, budget, rows, first, starts, lo, hi)
            work[a, 2] += table
            widest = max(widest, peak)
        by_agent[t] = work.max(axis=0) if both and rooted.size[v] >= THREADED_SUBTREE else work.sum(axis=0)
    total = by_agent.sum(axis=0)
    entry = 4.0 if narrow_tables(game.X) else 8.0
    return ForestCost(float(total[0]), float(total[1]), float(total[2]), entry * (kept + widest), by_agent)


def _action_work(game, rooted, v, a, budget, rows, first, starts, lo, hi) -> tuple[np.ndarray, float]:
    """(pairs, columns, volume) of v's table at action a, and its largest partial's size."""
    children = rooted.children[v]
    pairs = columns = volume = widest = 0.0
    acc, width = 1, 1
    windows = partial_windows(game, rooted, v, a, lo, hi, True)
    for start, end in leaf_runs(rooted, game, v):
        big, small, _, _ = offer_range(game, rooted, children[start], a)
        count = end - start
        nlo, nhi = windows[end - 1]
        if count == 1:
            c = children[start]
            offer_first, offer_rows, offer_width = int(first[c]), int(rows[c]), big + small + 1
        else:
            offer_first, offer_rows = 0, min(count, budget) + 1
            offer_width = min(count * (big + small), nhi - nlo + width) + 1
        p_rows = min(acc, budget + 1)
        out_last = min(p_rows + offer_rows - 2, budget)
        held = pair_count(starts[start], p_rows - 1, offer_first, offer_rows - 1, starts[end], out_last)
        pairs += float(held) * width * offer_width
        columns += max(p_rows - starts[start], 1) * width * float(offer_width)
        pairs += offer_rows * offer_rows / 2 if count > 1 else 0.0  # the group's counts
        acc += int(rooted.size[children[start:end]].sum())
        width = nhi - nlo + 1
        widest = max(widest, min(acc, budget + 1) * float(width))
        volume += min(acc, budget + 1) * float(width)
    return np.array([pairs, columns, volume]), widest
