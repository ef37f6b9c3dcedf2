"""Path cuts of the DI master: a rival's tree built from the master's own tree into t.

**Rerooting.**  Let T be a tree into t of weight C and P = (t = v₀, v₁, …, v_k = u) a
simple path out of t.  Give each v_j (j < k) the move of P out of it instead of its move
in T, and leave every other state's move alone: every state not on P follows T until it
meets P or t, then P to u, so this is a tree into u, of weight
C + w(P) − Σ_{j ≥ 1} w_T(v_j), where w_T(v) is the weight of v's move in T.  If t is
stochastically stable and T is a least tree into t (C = γ(t)), then γ(u) ≥ C (``strict``:
C + 1), so

    w(P) − Σ_{v ∈ P, v ≠ t} w_T(v) ≥ λ        (λ = 0, or 1 for ``strict``).

Both sides are linear in the master's columns (:meth:`.options.OptionMaster.add_paths`,
:meth:`.master.Master.add_paths`).  Unlike the cuts of fixed trees into rivals, these
follow the master's choice of T: a state whose tree move is cheap can be reached from t
only along moves at least as costly as the tree moves they replace.  The master gets the
paths of one and two moves out of t at the start, and each candidate the paths to the
states whose least path from t (:func:`violated_paths`) breaks the inequality.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

__all__ = ["short_paths", "violated_paths"]

_EPS = 1e-7  # zero-resistance moves stay edges of the sparse graph


def short_paths(t: int, n: int, length: int = 2) -> list[list[int]]:
    """Every simple path out of t of 1 … ``length`` moves, as lists of states."""
    out: list[list[int]] = []
    frontier = [[t]]
    for _ in range(length):
        frontier = [p + [p[-1] ^ (1 << i)] for p in frontier for i in range(n) if p[-1] ^ (1 << i) not in p]
        out += frontier
    return out


def violated_paths(res: np.ndarray, succ: np.ndarray, t: int, threshold: int, limit: int) -> list[list[int]]:
    """Paths out of t that break the module docstring's cut under resistances ``res``
    ((2ⁿ, n)) and the candidate's tree ``succ`` (successor per state, −1 at t): the least
    path to each state (Dijkstra), the most violated first, at most ``limit``."""
    size, n = res.shape
    codes = np.arange(size)
    moves = codes[:, None] ^ (1 << np.arange(n))
    graph = csr_matrix((res.ravel() + _EPS, (np.repeat(codes, n), moves.ravel())), shape=(size, size))
    dist, pred = dijkstra(graph, indices=t, return_predecessors=True)
    has = succ >= 0
    tree = np.zeros(size)
    agent = np.zeros(size, np.int64)
    agent[has] = np.log2(succ[has] ^ codes[has]).round().astype(np.int64)
    tree[has] = res[codes[has], agent[has]]
    along = np.zeros(size)  # Σ w_T over the least path's states after t
    for u in np.argsort(dist, kind="stable"):
        if u != t and pred[u] >= 0:
            along[u] = along[pred[u]] + tree[u]
    slack = np.round(dist) - along
    worst = [int(u) for u in np.argsort(slack) if u != t and slack[u] < threshold - 0.5][:limit]
    paths = []
    for u in worst:
        path = [u]
        while path[-1] != t:
            path.append(int(pred[path[-1]]))
        paths.append(path[::-1])
    return paths
