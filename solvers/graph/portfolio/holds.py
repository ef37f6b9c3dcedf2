"""Holding a set of agents at y: the portfolio's main construction.

To hold T at y, put y-adversaries on T's boundary (its agents with a neighbour outside T,
those with the most outside neighbours first), judge the placement, and while part of T
still turns to x in the least-welfare stable state, add y-adversaries where it turns
(those with the most x-neighbours there first, a quarter of them at a time) until T holds
or the budget is spent.  T = every agent is the all-y attack held by hubs: with nobody
outside, the repairs go to the agents with the most x-neighbours, the hubs first.
Every step is judged (:class:`~solvers.graph.portfolio.judge.Judge`), so the best
intermediate placement counts too.
"""

from __future__ import annotations

import numpy as np

from .judge import Judge

__all__ = ["hold"]


def _count_in(mask: np.ndarray, indptr: np.ndarray, nbrs: np.ndarray) -> np.ndarray:
    """Per agent, how many of its neighbours are in ``mask``."""
    owner = np.repeat(np.arange(indptr.size - 1), np.diff(indptr))
    return np.bincount(owner, weights=mask[nbrs], minlength=indptr.size - 1).astype(np.int64)


def _ranked(candidates: np.ndarray, score: np.ndarray, degree: np.ndarray) -> np.ndarray:
    """``candidates`` by descending score, then degree, then index (deterministic)."""
    order = np.lexsort((candidates, -degree[candidates], -score[candidates]))
    return candidates[order]


def hold(judge: Judge, target: np.ndarray, *, sx: np.ndarray | None = None) -> np.ndarray | None:
    """Hold the agents of the 0/1 mask ``target`` at y within the judge's budget; the last
    y-placement judged (None when nothing could be judged).  ``sx`` adds fixed x-adversaries."""
    g = judge.graph
    indptr, nbrs = g.csr
    degree = g.degrees
    in_t = target.astype(bool) & judge.free
    sx = np.zeros(g.n, np.int64) if sx is None else sx
    budget = judge.budget - int(sx.sum())
    outside = _count_in(~target.astype(bool), indptr, nbrs)
    boundary = np.flatnonzero(in_t & (outside > 0))
    sy = np.zeros(g.n, np.int64)
    sy[_ranked(boundary, outside, degree)[: max(budget, 0)]] = 1
    result = judge.judge(sx, sy)
    while result is not None and int(sy.sum()) < budget:
        _, st = result
        lost = np.flatnonzero(in_t & (st.worst_profile == 1) & (sy == 0))
        if lost.size == 0:
            break
        pulled = _count_in(st.worst_profile == 1, indptr, nbrs)
        step = min(max(1, lost.size // 4), budget - int(sy.sum()))
        sy[_ranked(lost, pulled, degree)[:step]] = 1
        result = judge.judge(sx, sy)
    return sy if result is not None else None
