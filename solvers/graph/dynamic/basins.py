"""Free basins and their forest floors: what a tree into t must pay to leave a basin.

**Free basin.**  A move with r⁺ = 0 costs nothing under every policy (no level exceeds
r⁺).  The free basin D(m) of a state m is the set of states that reach m by such moves.
Every state of D(m) has a free move toward m inside D(m), so they form a tree into m that
costs 0 whatever the policy.

**Forest floor.**  Let t ∉ D.  In any tree T into t every state of D follows T out of D, so
the moves of D's states form a forest whose roots leave D: an in-tree into a node z that
stands for every state outside D.  Each move costs at least its attacked level r⁻, so
Σ_{v ∈ D} w_T(v) ≥ F(D), the least such forest at r⁻.  F(D) is computed as Young computes
a stochastic potential (:mod:`solvers.resistance_trees`): the closed classes of the
zero-cost moves inside D, the least path cost from each to each and to z (Dijkstra), and
Edmonds' arborescence over the classes into z.  :mod:`.game` uses the pair: a rival tree
into m re-points all of D along its free tree (cost 0) and so drops at least F(D).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_array
from scipy.sparse.csgraph import breadth_first_order, connected_components, dijkstra

from ...resistance_trees import min_arborescence
from .levels import Levels

__all__ = ["Basins", "forest_floor", "free_basins"]


@dataclass(frozen=True, eq=False)
class Basins:
    """Distinct free basins of two states or more (bool (K, 2ⁿ)) and their positive
    floors F (int64, K)."""

    inside: np.ndarray
    floor: np.ndarray

    def bonus(self, t: int) -> np.ndarray:
        """Per state u, the largest F(D) over the basins D ∋ u that leave out t (0 if none)."""
        keep = ~self.inside[:, t]
        if not keep.any():
            return np.zeros(self.inside.shape[1], np.int64)
        return np.where(self.inside[keep], self.floor[keep, None], 0).max(axis=0)


def _moves(size: int, n: int, keep: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(source, destination, agent) of the moves marked in ``keep`` ((2ⁿ, n))."""
    s, i = np.nonzero(keep)
    return s, s ^ (1 << i), i


def forest_floor(minus: np.ndarray, inside: np.ndarray) -> int:
    """F(D) of the module docstring for D = ``inside`` (bool, 2ⁿ), moves at ``minus``."""
    size, n = minus.shape
    src, dst, agent = _moves(size, n, np.repeat(inside[:, None], n, axis=1))
    cost = minus[src, agent]
    if float(cost.max(initial=0) + 1) * (size + 1) * size >= 2.0**53:
        return 0  # path sums not exact in doubles: the trivial floor, still a bound
    zero = cost == 0
    graph = csr_array((np.ones(int(zero.sum())), (src[zero], dst[zero])), shape=(size, size))
    _, label = connected_components(graph, directed=True, connection="strong")
    leaky = np.unique(label[src[zero]][label[src[zero]] != label[dst[zero]]])
    closed = [c for c in np.unique(label[inside]) if c not in set(leaky.tolist())]
    members = [np.flatnonzero(inside & (label == c)) for c in closed]
    weighted = csr_array(((cost * (size + 1) + 1).astype(np.float64), (src, dst)), shape=(size, size))
    dist = dijkstra(weighted, directed=True, indices=[int(m[0]) for m in members])
    dist = np.atleast_2d(dist)
    k = len(members)
    w: list[list[int | None]] = [[None] * (k + 1) for _ in range(k + 1)]
    for a in range(k):
        for b in range(k):
            if a != b:
                w[a][b] = int(dist[a, members[b]].min()) // (size + 1)
        w[a][k] = int(dist[a, ~inside].min()) // (size + 1)
    return min_arborescence(w, k)


def free_basins(levels: Levels, deadline: float = float("inf")) -> Basins:
    """Every distinct free basin of two states or more whose floor is positive, with it;
    basins the ``deadline`` leaves no time for are left out (each is a valid bound alone)."""
    size, n = levels.zero.shape
    src, dst, _ = _moves(size, n, levels.plus == 0)
    backward = csr_array((np.ones(src.size), (dst, src)), shape=(size, size))
    seen: set[bytes] = set()
    inside, floor = [], []
    for m in range(size):
        if time.perf_counter() > deadline:
            break
        mask = np.zeros(size, bool)
        mask[breadth_first_order(backward, m, directed=True, return_predecessors=False)] = True
        key = np.packbits(mask).tobytes()
        if mask.sum() < 2 or mask.all() or key in seen:
            continue
        seen.add(key)
        f = forest_floor(levels.minus, mask)
        if f > 0:  # a floor of 0 bounds nothing
            inside.append(mask)
            floor.append(f)
    return Basins(np.array(inside, bool).reshape(-1, size), np.array(floor, np.int64))
