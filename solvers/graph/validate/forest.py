"""Exact stochastic stability of a static placement on a forest, in linear time.

On a forest the potential φ(b;S) = Σ_E w(b_i, b_j) + Σ_{S_x}(1+α)b_i + Σ_{S_y}(1 − b_i) is
maximized by dynamic programming: root each tree; V_v(a), the best of v's subtree with v at
a, is v's own adversary term plus Σ_c max_b [V_c(b) + w(a, b)] (children before parents).
Scaled by q·s (α = p/q, weights r_e/s) every term is an integer: x–x pays (q+p)r_e, y–y
q·r_e, an x-adversary s(q+p), a y-adversary s·q.

- **Uniqueness**: the number of maximizers multiplies along the tree (a child whose two
  actions tie doubles it); counted up to 2.
- **Least (greatest) welfare among the maximizers**: the same recursion on the energy
  M·φ ∓ W with M = (q+p)·Σ r_e + 1, larger than the spread of the edges' welfare W, so the
  maximizers of φ come first and W breaks their ties.  φ's edge part *is* W, so the
  recursion weighs the edges by M ∓ 1 and the adversaries by M.

It gives what :func:`~solvers.graph.validate.mincut.graph_static_stability` and
:func:`~solvers.graph.validate.mincut.best_maximizer` give, without a flow (the tests check
them against each other); the uninformed adversary's Monte Carlo uses it on forests.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numba as nb
import numpy as np

from ..exact.rooted import RootedForest
from ..read.graphs import Graph

__all__ = ["RootedArrays", "rooted_arrays", "fits_int64", "forest_stability"]


@dataclass(frozen=True)
class RootedArrays:
    """A forest as the recursion reads it: agents children first, each one's parent (−1 at
    a root) and the weight of the edge to it (scaled integers)."""

    order: np.ndarray
    parent: np.ndarray
    weight: np.ndarray


def rooted_arrays(graph: Graph) -> RootedArrays:
    rooted = RootedForest(graph)
    weight = np.zeros(graph.n, dtype=np.int64)
    has = rooted.parent_edge >= 0
    weight[has] = graph.edge_weights[rooted.parent_edge[has]]
    return RootedArrays(np.asarray(rooted.order, dtype=np.int64), rooted.parent.copy(), weight)


@nb.njit(cache=True)
def _best(order, parent, weight, ux, uy, edge_x, edge_y, count, out):
    """out[v]: the action (1 = x) of a maximizer of Σ edges + unaries; returns the number of
    maximizers capped at 2 when ``count``.  ux, uy: each agent's unary term at x, at y;
    edge_x, edge_y: the factors of an x–x and a y–y edge's weight."""
    n = order.size
    val = np.empty((n, 2), dtype=np.int64)
    cnt = np.ones((n, 2), dtype=np.int64)
    pick = np.zeros((n, 2), dtype=np.int64)
    for v in range(n):
        val[v, 0] = uy[v]
        val[v, 1] = ux[v]
    for idx in range(n):
        c = order[idx]
        u = parent[c]
        if u < 0:
            continue
        for a in range(2):
            to_x = val[c, 1] + (edge_x * weight[c] if a == 1 else 0)
            to_y = val[c, 0] + (edge_y * weight[c] if a == 0 else 0)
            if to_x >= to_y:
                val[u, a] += to_x
                pick[c, a] = 1
                ways = cnt[c, 1] + (cnt[c, 0] if to_x == to_y else 0)
            else:
                val[u, a] += to_y
                ways = cnt[c, 0]
            cnt[u, a] = min(2, cnt[u, a] * ways)
    total = 1
    for idx in range(n - 1, -1, -1):
        v = order[idx]
        u = parent[v]
        if u < 0:
            out[v] = 1 if val[v, 1] >= val[v, 0] else 0
            ways = cnt[v, 1] if val[v, 1] > val[v, 0] else cnt[v, 0] if val[v, 0] > val[v, 1] else cnt[v, 0] + cnt[v, 1]
            total = min(2, total * ways)
        else:
            out[v] = pick[v, out[u]]
    return total if count else 0


def fits_int64(graph: Graph, alpha: Fraction) -> bool:
    """Does M·φ of every profile fit in an int64 (the recursion's integers)?"""
    p, q, s = alpha.numerator, alpha.denominator, graph.weight_scale
    most = (q + p) * (int(graph.edge_weights.sum()) + s * graph.n)
    return ((q + p) * int(graph.edge_weights.sum()) + 2) * most < 2**62


def _welfare(graph: Graph, b: np.ndarray, alpha: Fraction) -> Fraction:
    e, r = graph.edges, graph.edge_weights
    bi, bj = b[e[:, 0]], b[e[:, 1]]
    xx, yy = int(r[(bi == 1) & (bj == 1)].sum()), int(r[(bi == 0) & (bj == 0)].sum())
    return ((1 + alpha) * xx + yy) / ((1 + alpha) * int(r.sum()))


def forest_stability(
    graph: Graph, arrays: RootedArrays, alpha: Fraction, sx: np.ndarray, sy: np.ndarray, ties: str
) -> tuple[Fraction, bool, np.ndarray]:
    """(η, unique, the maximizer η is read from, 1 = x) of the placement on the forest
    ``graph``: the least-welfare maximizer (``adversary``), the greatest-welfare one when it
    is not unique and ``strict``."""
    p, q, s = alpha.numerator, alpha.denominator, graph.weight_scale
    if not fits_int64(graph, alpha):
        raise ValueError("forest_stability: the scaled energy does not fit in 64 bits (use the minimum cut)")
    ux = (s * (q + p) * np.asarray(sx, dtype=np.int64)).astype(np.int64)
    uy = (s * q * np.asarray(sy, dtype=np.int64)).astype(np.int64)
    b = np.zeros(graph.n, dtype=np.int64)
    ways = _best(arrays.order, arrays.parent, arrays.weight, ux, uy, q + p, q, True, b)
    big = (q + p) * int(graph.edge_weights.sum()) + 1
    tilt = 1 if ties == "strict" and ways > 1 else -1
    _best(
        arrays.order,
        arrays.parent,
        arrays.weight,
        big * ux,
        big * uy,
        (big + tilt) * (q + p),
        (big + tilt) * q,
        False,
        b,
    )
    return _welfare(graph, b, alpha), ways == 1, b
