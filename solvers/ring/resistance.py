"""Stochastic stability of state-dependent policies by resistance trees (Lemma 5.1, Young).

Under log-linear learning with placement S(a), agent i moving from a to a' (its action
flipped) has resistance r = [Ũ_i(a_i) − Ũ_i(a'_i)]₊, Ũ including the adversaries S(a)
(§5).  For a random policy the resistance of a move is the least over the placements with
positive probability.  On all 2ⁿ states (n ≤ MAX_DYNAMIC_N), exactly (integers scaled by q):
1. recurrent classes = closed strongly connected components of the zero-resistance graph
   (all of them: no lemma on their shape is assumed, docs/model.md);
2. r(A → B) = least total resistance of a path from A to B (Dijkstra; a path may cross
   other classes);
3. stochastic potential of A = minimum arborescence into A over the classes (Chu–Liu /
   Edmonds); the SSS are the classes of least potential.
"""

from __future__ import annotations

from fractions import Fraction

import numba as nb
import numpy as np
from scipy.sparse import csr_array
from scipy.sparse.csgraph import connected_components, dijkstra

from ..errors import InvalidInput
from .policies import Policy, place, policy_arrays

__all__ = ["MAX_DYNAMIC_N", "MAX_CLASSES", "resistance_table", "dynamic_stability"]

MAX_DYNAMIC_N = 14
MAX_CLASSES = 100


@nb.njit(cache=True)
def _utility(state, i, c, has_x, has_y, p, q):
    n = state.size
    u = 0
    for j in ((i - 1) % n, (i + 1) % n):
        if state[j] == c:
            u += q + p if c == 0 else q
    if c == 0 and has_x:
        u += q + p
    if c == 1 and has_y:
        u += q
    return u


@nb.njit(cache=True)
def _table(n, p, q, code, sx, sy, s0, s1, st, sd, nseg, random_ok):
    size = 1 << n
    res = np.zeros((size, n), np.int64)
    state = np.zeros(n, np.uint8)
    ox, oy = np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    for s in range(size):
        for i in range(n):
            state[i] = (s >> i) & 1
        place(state, code, sx, sy, s0, s1, st, sd, nseg, ox, oy)
        for i in range(n):
            c, b = state[i], 1 - state[i]
            r = _utility(state, i, c, ox[i], oy[i], p, q) - _utility(state, i, b, ox[i], oy[i], p, q)
            if random_ok[i] and ox[i] == 0 and oy[i] == 0:
                alt = _utility(state, i, c, 0, 1, p, q) - _utility(state, i, b, 0, 1, p, q)
                r = min(r, alt)
            res[s, i] = max(r, 0)
    return res


def resistance_table(alpha: Fraction, policy: Policy) -> np.ndarray:
    """R[s, i]: q·resistance of agent i flipping in state s (bit i of s: 1 = y)."""
    code, sx, sy, s0, s1, st, sd, nseg = policy_arrays(policy)
    random_ok = np.zeros(policy.n, np.uint8)
    if policy.kind == "random-uninformed" and policy.random_count > 0:
        random_ok[:] = 1
        random_ok[list(policy.y_adversaries)] = 0
    return _table(policy.n, alpha.numerator, alpha.denominator, code, sx, sy, s0, s1, st, sd, nseg, random_ok)


def _graph(res: np.ndarray, weights: np.ndarray) -> csr_array:
    size, n = res.shape
    src = np.repeat(np.arange(size), n)
    dst = (src ^ (1 << np.tile(np.arange(n), size))).astype(np.int64)
    return csr_array((weights.ravel(), (src, dst)), shape=(size, size))


def _recurrent_classes(res: np.ndarray) -> list[np.ndarray]:
    size, n = res.shape
    zero = res == 0
    src = np.repeat(np.arange(size), n)[zero.ravel()]
    dst = src ^ (1 << np.tile(np.arange(n), size)[zero.ravel()])
    graph = csr_array((np.ones(src.size), (src, dst)), shape=(size, size))
    count, label = connected_components(graph, directed=True, connection="strong")
    leaves = np.ones(count, bool)
    leaves[np.unique(label[src][label[src] != label[dst]])] = False
    return [np.flatnonzero(label == c) for c in np.flatnonzero(leaves)]


def _class_distances(res: np.ndarray, classes: list[np.ndarray]) -> list[list[int]]:
    """r(A → B) in q-units.  Edge weight R·(N+1) + 1 keeps zero-resistance edges (scipy
    drops explicit zeros) and, as paths have < N+1 edges, floor(d/(N+1)) is exact."""
    size = res.shape[0]
    graph = _graph(res, res * (size + 1) + 1)
    reps = [int(c[0]) for c in classes]
    dist = dijkstra(graph, directed=True, indices=reps)
    out = []
    for row in dist:
        out.append([int(min(row[c])) // (size + 1) for c in classes])
    return out


def _min_arborescence(w: list[list[int | None]], root: int) -> int:
    """Least total weight of edges u→v (w[u][v]) forming a tree in which every node reaches
    ``root`` (Chu–Liu/Edmonds on the reversed graph)."""
    n = len(w)
    best_out: list[tuple[int, int] | None] = [None] * n
    for u in range(n):
        if u != root:
            cands = [(wuv, v) for v in range(n) if v != u and (wuv := w[u][v]) is not None]
            best_out[u] = min(cands)
    chosen = {u: edge for u, edge in enumerate(best_out) if edge is not None}  # every node's but the root's
    total = sum(c for c, _ in chosen.values())
    cycle = _find_cycle(best_out, root)
    if cycle is None:
        return total
    inside = set(cycle)
    cyc_cost = sum(chosen[u][0] for u in cycle)
    keep = [u for u in range(n) if u not in inside]
    idx = {u: k for k, u in enumerate(keep)}
    c = len(keep)
    nw: list[list[int | None]] = [[None] * (c + 1) for _ in range(c + 1)]
    for u in range(n):
        for v in range(n):
            weight = w[u][v]
            if u == v or weight is None or (u in inside and v in inside):
                continue
            a = c if u in inside else idx[u]
            b = c if v in inside else idx[v]
            cost = weight - chosen[u][0] if u in inside else weight
            old = nw[a][b]
            if old is None or cost < old:
                nw[a][b] = cost
    return cyc_cost + _min_arborescence(nw, idx[root])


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


def dynamic_stability(alpha: Fraction, profile: str, policy: Policy):
    """The stochastically stable states of ``policy`` and η (arguments checked)."""
    from .stability import Validation

    res = resistance_table(alpha, policy)
    classes = _recurrent_classes(res)
    if len(classes) > MAX_CLASSES:
        raise InvalidInput("policy", f"{len(classes)} recurrent classes; at most {MAX_CLASSES} are handled")
    dist = _class_distances(res, classes)
    k = len(classes)
    weights = [[None if a == b else dist[a][b] for b in range(k)] for a in range(k)]
    pot = [_min_arborescence(weights, r) for r in range(k)] if k > 1 else [0]
    least = min(pot)
    stable = [classes[c] for c in range(k) if pot[c] == least]
    states = np.concatenate(stable)
    n, p, q = policy.n, alpha.numerator, alpha.denominator
    effs = [(_half_welfare_scaled(int(s), n, p, q), int(s)) for s in states]
    worst_w, worst_s = min(effs)
    target = sum(1 << i for i, c in enumerate(profile) if c == "y")
    target_stable = bool(np.isin(target, states))
    return Validation(
        "resistance-trees",
        Fraction(worst_w, (q + p) * n),
        target_stable,
        target_stable and states.size == 1,
        int(states.size),
        "".join("y" if (worst_s >> i) & 1 else "x" for i in range(n)),
    )


def _half_welfare_scaled(s: int, n: int, p: int, q: int) -> int:
    total = 0
    for i in range(n):
        a, b = (s >> i) & 1, (s >> ((i + 1) % n)) & 1
        if a == b:
            total += q + p if a == 0 else q
    return total
