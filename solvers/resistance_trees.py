"""Stochastically stable states from a resistance table (Young; the paper's Lemma 5.1).

A table R[s, i] ≥ 0 (integers: resistances scaled to a common denominator) gives the
resistance of the move from state s to s with agent i's action flipped (bit i of the state
code).  The states that keep positive probability as the noise vanishes are the roots of
the in-arborescences of least total resistance (the Markov chain tree theorem); computed
over the recurrent classes (Young 1993), exactly:

1. recurrent classes = closed strongly connected components of the zero-resistance graph
   (all of them: no lemma on their shape is assumed);
2. r(A → B) = least total resistance of a path from A to B (Dijkstra; a path may cross
   other classes);
3. stochastic potential of A = minimum arborescence into A over the classes (Chu–Liu /
   Edmonds); the stochastically stable states are the classes of least potential.

Shared by the ring's state-dependent policies (:mod:`solvers.ring.resistance`) and the
dynamic adversary on a graph (:mod:`solvers.graph.dynamic`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.sparse import csr_array
from scipy.sparse.csgraph import connected_components, dijkstra

__all__ = [
    "StochasticPotentials",
    "recurrent_classes",
    "class_distances",
    "class_weights",
    "min_arborescence",
    "arborescence_edges",
    "potentials",
]


@dataclass(frozen=True)
class StochasticPotentials:
    """The recurrent classes (arrays of state codes), each class's stochastic potential
    (scaled like the table), and the indices of the classes of least potential."""

    classes: tuple[np.ndarray, ...]
    potential: tuple[int, ...]
    stable: tuple[int, ...]

    @property
    def stable_states(self) -> np.ndarray:
        return np.concatenate([self.classes[c] for c in self.stable])


def _moves(res: np.ndarray, keep: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    size, n = res.shape
    src = np.repeat(np.arange(size, dtype=np.int64), n)[keep.ravel()]
    dst = src ^ (np.int64(1) << np.tile(np.arange(n, dtype=np.int64), size)[keep.ravel()])
    return src, dst


def recurrent_classes(res: np.ndarray) -> list[np.ndarray]:
    """The closed strongly connected components of the zero-resistance moves."""
    size = res.shape[0]
    src, dst = _moves(res, res == 0)
    graph = csr_array((np.ones(src.size), (src, dst)), shape=(size, size))
    count, label = connected_components(graph, directed=True, connection="strong")
    leaves = np.ones(count, bool)
    leaves[np.unique(label[src][label[src] != label[dst]])] = False
    return [np.flatnonzero(label == c) for c in np.flatnonzero(leaves)]


def class_distances(res: np.ndarray, classes: list[np.ndarray]) -> list[list[int]]:
    """r(A → B) for every pair of classes.  Edge weight R·(N+1) + 1 keeps zero-resistance
    edges (scipy drops explicit zeros) and, as paths have < N+1 edges, ⌊d/(N+1)⌋ is exact
    (doubles hold the sums exactly below 2⁵³, checked)."""
    size = res.shape[0]
    if float(res.max(initial=0) + 1) * (size + 1) * size >= 2.0**53:
        raise OverflowError("resistances too large for exact path sums in doubles")
    src, dst = _moves(res, np.ones(res.shape, bool))
    graph = csr_array(((res.ravel() * (size + 1) + 1).astype(np.float64), (src, dst)), shape=(size, size))
    dist = dijkstra(graph, directed=True, indices=[int(c[0]) for c in classes])
    return [[int(min(row[c])) // (size + 1) for c in classes] for row in dist]


def class_weights(res: np.ndarray, classes: list[np.ndarray]) -> list[list[int | None]]:
    """The class distances as arc weights for :func:`min_arborescence` (no arc a → a)."""
    dist = class_distances(res, classes)
    k = len(classes)
    return [[None if a == b else dist[a][b] for b in range(k)] for a in range(k)]


def min_arborescence(w: list[list[int | None]], root: int) -> int:
    """Least total weight of edges u→v (w[u][v]; None: no edge) forming a tree in which
    every node reaches ``root`` (Chu–Liu/Edmonds on the reversed graph)."""
    return sum(w[u][v] for u, v in arborescence_edges(w, root).items())  # type: ignore[misc]


def arborescence_edges(w: list[list[int | None]], root: int) -> dict[int, int]:
    """A least-weight in-arborescence into ``root``: each other node's out-neighbour.

    Every node picks its cheapest out-edge; a cycle of picks is contracted into one node
    (an edge leaving the cycle from u costs w − w(u's pick)), the rest solved recursively,
    and the cycle opened where the contracted node's pick leaves it."""
    n = len(w)
    best_out: list[tuple[int, int] | None] = [None] * n
    for u in range(n):
        if u != root:
            best_out[u] = min((wuv, v) for v in range(n) if v != u and (wuv := w[u][v]) is not None)
    cycle = _find_cycle(best_out, root)
    if cycle is None:
        return {u: e[1] for u, e in enumerate(best_out) if e is not None}
    inside = set(cycle)
    keep = [u for u in range(n) if u not in inside]
    idx = {u: k for k, u in enumerate(keep)}
    c = len(keep)
    nw: list[list[int | None]] = [[None] * (c + 1) for _ in range(c + 1)]
    origin: dict[tuple[int, int], tuple[int, int]] = {}
    for u in range(n):
        for v in range(n):
            weight = w[u][v]
            if u == v or weight is None or (u in inside and v in inside):
                continue
            a = c if u in inside else idx[u]
            b = c if v in inside else idx[v]
            cost = weight - best_out[u][0] if u in inside else weight  # type: ignore[index]
            old = nw[a][b]
            if old is None or cost < old:
                nw[a][b] = cost
                origin[(a, b)] = (u, v)
    sub = arborescence_edges(nw, idx[root])
    out = {u: best_out[u][1] for u in cycle}
    for a, b in sub.items():
        u, v = origin[(a, b)]
        out[u] = v  # the contracted node's pick opens the cycle at u
    return out


def _find_cycle(best_out, root):
    n = len(best_out)
    color = [0] * n
    for start in range(n):
        path, u = [], start
        while u != root and color[u] == 0:
            color[u] = 1
            path.append(u)
            u = best_out[u][1]
        if u != root and color[u] == 1 and u in path:
            return path[path.index(u) :]
        for v in path:
            color[v] = 2
    return None


def potentials(res: np.ndarray, max_classes: int | None = None) -> StochasticPotentials:
    """Steps 1–3 of the module docstring; ``max_classes``: raise ValueError past it."""
    classes = recurrent_classes(res)
    if max_classes is not None and len(classes) > max_classes:
        raise ValueError(f"{len(classes)} recurrent classes; at most {max_classes} are handled")
    k = len(classes)
    if k == 1:
        return StochasticPotentials(tuple(classes), (0,), (0,))
    weights = class_weights(res, classes)
    pot = [min_arborescence(weights, r) for r in range(k)]
    least = min(pot)
    return StochasticPotentials(tuple(classes), tuple(pot), tuple(c for c in range(k) if pot[c] == least))
