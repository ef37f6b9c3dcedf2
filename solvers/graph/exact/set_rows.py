"""Group flip inequalities for the graph MILP: no connected set of agents gains by flipping
together, with the adversaries it needs rounded up to an integer.

Let T be a set of agents, e(T) the edges inside it, ∂T its outside neighbours and
e(T, ∂T) the edges between.  If the target has T all at y and ∂T all at x, the competitor
with T flipped to x changes the potential by α·e(T) + (1+α)·e(T, ∂T) − s^y(T) (the inner
edges go from y–y to x–x, the boundary ones from mismatched to x–x, T's y-adversaries
lose their bonus; x-adversaries sit on x-agents only).  A maximizer needs this ≤ 0
(``strict``: < 0), so s^y(T) ≥ R_y = ⌈α·e(T) + (1+α)·e(T, ∂T)⌉ (strict: ⌊·⌋ + 1).
Likewise T all at x with ∂T all at y needs (1+α)·s^x(T) ≥ e(T, ∂T) − α·e(T), so
s^x(T) ≥ R_x.  Each is one linear row, void unless the profile condition holds; it is added only where
rounding gains something (R > the unrounded value: on a 0/1 profile the dual rows already
give that value, and measured, such rows only slow the LP — on the 30-ring at α = 1/2 with
agents protected, 2–5× — while at α = 3/10 the rows make it 2–4× faster):

    s^y(T) ≥ R_y·(1 − Σ_T a_i − Σ_∂T (1 − a_j)),     s^x(T) ≥ R_x·(1 − Σ_T (1 − a_i) − Σ_∂T a_j).

On a ring the connected sets are the arcs and the rows say that a y-run of length L
needs ⌈α(L−1) + 2(1+α)⌉ y-adversaries — the count the ring's dynamic program uses.
The single-agent rows (|T| = 1) are the rounded flip rows already in the model; these
add |T| ≥ 2.  Connected sets are enumerated by size until ``max_sets``.
"""

from __future__ import annotations

import math
import time
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph

__all__ = ["connected_sets", "add_set_rows"]


def connected_sets(graph: Graph, *, max_sets: int) -> list[tuple[int, ...]]:
    """Connected sets of 2 ≤ |T| ≤ n − 1 agents, smallest first, at most ``max_sets``
    (a size is taken whole or not at all)."""
    indptr, nbrs = graph.csr
    level = {frozenset((int(i),)) for i in range(graph.n)}
    out: list[tuple[int, ...]] = []
    for _size in range(2, graph.n):
        nxt = set()
        for t in level:
            for i in t:
                for j in nbrs[indptr[i] : indptr[i + 1]].tolist():
                    if j not in t:
                        nxt.add(t | {j})
            if len(nxt) + len(out) > max_sets:
                return out
        if not nxt:
            break
        out.extend(tuple(sorted(t)) for t in nxt)
        level = nxt
    return out


def _need(value: Fraction, strict: bool) -> int:
    return math.floor(value) + 1 if strict else math.ceil(value)


def add_set_rows(
    b,
    graph: Graph,
    alpha: Fraction,
    z,
    sx,
    sy,
    strict: bool,
    *,
    max_sets: int,
    max_boundary: int = 2,
    deadline: float | None = None,
) -> int:
    """The rows of the module docstring for the sets of :func:`connected_sets` with at most
    ``max_boundary`` outside neighbours (the runs of a ring, the chains of a sparse graph:
    the rows that can bind; measured, the others cost more LP time than they save); their count.
    The rows are valid inequalities, not needed for correctness: past ``deadline`` (a
    ``time.perf_counter()`` value) no more are added, so a short time limit is kept."""
    indptr, nbrs = graph.csr
    count = 0
    for seen, t in enumerate(connected_sets(graph, max_sets=max_sets)):
        if deadline is not None and seen % 64 == 0 and time.perf_counter() > deadline:
            break
        inside = set(t)
        outer = [int(j) for i in t for j in nbrs[indptr[i] : indptr[i + 1]].tolist() if j not in inside]
        bdry = sorted(set(outer))
        if len(bdry) > max_boundary:
            continue
        e_in = (sum(indptr[i + 1] - indptr[i] for i in t) - len(outer)) // 2
        T = np.array(t)
        B = np.array(bdry, dtype=np.int64)
        value_y = alpha * e_in + (1 + alpha) * len(outer)
        need_y = _need(value_y, strict)
        if (
            need_y > value_y
        ):  # where rounding gains nothing the row only weighs the LP down  # Σ_T s^y + R Σ_T a − R Σ_∂T a ≥ R(1 − |∂T|)
            b.add_row(
                np.concatenate([sy[T], z[T], z[B]]),
                np.concatenate([np.ones(T.size), np.full(T.size, float(need_y)), np.full(B.size, -float(need_y))]),
                float(need_y * (1 - B.size)),
                np.inf,
            )
            count += 1
        push = (len(outer) - alpha * e_in) / (1 + alpha)
        need_x = _need(push, strict) if push > 0 or (strict and push == 0) else 0
        if need_x > max(push, 0):  # Σ_T s^x − R Σ_T a + R Σ_∂T a ≥ R(1 − |T|)
            b.add_row(
                np.concatenate([sx[T], z[T], z[B]]),
                np.concatenate([np.ones(T.size), np.full(T.size, -float(need_x)), np.full(B.size, float(need_x))]),
                float(need_x * (1 - T.size)),
                np.inf,
            )
            count += 1
    return count
