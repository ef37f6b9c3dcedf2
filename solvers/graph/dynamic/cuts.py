"""State-level least-resistance trees, built from the class-level ones.

For a policy's resistance table R, the stochastic potential of a recurrent class A is the
weight of a least in-arborescence into a state r of A over *all* states.  It is built
without an Edmonds run on the 2ⁿ states:

1. the least arborescence over the classes (:func:`solvers.resistance_trees.arborescence_edges`
   on the class distances), each class edge B → C realized by a least-resistance path
   from B's representative into C (Dijkstra's predecessors);
2. classes taken from the root down; a class's path is followed backwards from its end (a
   state already routed to r) and every state not yet routed takes its path edge; then
   every state with a zero-resistance move to a routed state takes it (in rounds), which
   routes the rest of the class and, at the end, every transient state.

Every edge taken points at a state already routed, so the result is an arborescence into
r; its weight is at most Σ of the class edges' distances = the potential of A, hence equal.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import csr_array
from scipy.sparse.csgraph import dijkstra

from ...resistance_trees import arborescence_edges, recurrent_classes

__all__ = ["least_tree"]


def _route_by_zero_moves(res: np.ndarray, succ: np.ndarray, routed: np.ndarray, within: np.ndarray | None) -> None:
    """Rounds of: every unrouted state (in ``within`` if given) with a zero-resistance move
    to a routed state takes it."""
    n = res.shape[1]
    codes = np.arange(res.shape[0], dtype=np.int64)
    while True:
        moved = False
        for i in range(n):
            dest = codes ^ (1 << i)
            take = (~routed) & (res[:, i] == 0) & routed[dest]
            if within is not None:
                take &= within
            if take.any():
                succ[take] = dest[take]
                routed |= take
                moved = True
        if not moved:
            return


def least_tree(res: np.ndarray, root_class: int, classes=None, root: int | None = None) -> tuple[int, np.ndarray]:
    """(weight, successor per state; −1 at the root) of a least in-arborescence into state
    ``root`` (default: the first) of recurrent class ``root_class`` (module docstring)."""
    size = res.shape[0]
    classes = recurrent_classes(res) if classes is None else classes
    root = int(classes[root_class][0]) if root is None else root
    succ = np.full(size, -1, dtype=np.int64)
    routed = np.zeros(size, dtype=bool)
    routed[root] = True
    member = np.full(size, -1, dtype=np.int64)
    for k, c in enumerate(classes):
        member[c] = k
    if len(classes) > 1:
        src = np.repeat(np.arange(size, dtype=np.int64), res.shape[1])
        dst = src ^ (np.int64(1) << np.tile(np.arange(res.shape[1], dtype=np.int64), size))
        graph = csr_array(((res.ravel() * (size + 1) + 1).astype(np.float64), (src, dst)), shape=(size, size))
        reps = [int(c[0]) for c in classes]
        dist, pred = dijkstra(graph, directed=True, indices=reps, return_predecessors=True)
        k = len(classes)
        ends = [[int(c[np.argmin(dist[a][c])]) for c in classes] for a in range(k)]
        w = [[None if a == b else int(dist[a][ends[a][b]]) // (size + 1) for b in range(k)] for a in range(k)]
        parent = arborescence_edges(w, root_class)
        children: dict[int, list[int]] = {}
        for a, b in parent.items():
            children.setdefault(b, []).append(a)
        order, frontier = [], [root_class]
        while frontier:
            b = frontier.pop()
            order.append(b)
            frontier.extend(children.get(b, []))
        _route_by_zero_moves(res, succ, routed, member == root_class)
        for a in order[1:]:
            state = ends[a][parent[a]]
            while state != reps[a]:
                prev = int(pred[a][state])
                if not routed[prev]:
                    succ[prev], routed[prev] = state, True
                state = prev
            _route_by_zero_moves(res, succ, routed, member == a)
    _route_by_zero_moves(res, succ, routed, None)
    assert routed.all()
    flipped = np.flatnonzero(succ >= 0)
    agent = np.log2((flipped ^ succ[flipped]).astype(np.float64)).astype(np.int64)
    return int(res[flipped, agent].sum()), succ
