"""The maximizers of a static placement that the minimum cut leaves free, as closed sets.

After a maximum flow the free agents' strongly connected components (of the residual graph
restricted to them) are decided together, and a set of components playing x is a maximizer
iff it is *closed*: an x component's residual successors are x (Picard and Queyranne).  The
welfare couples two components only through an edge between them, so the components split
into independent *groups*, connected by residual arcs or by edges: the least welfare is the
sum over groups of each group's least, and the number of maximizers the product of each
group's count.  A group is enumerated when it has at most ``limit`` components; otherwise
the small exact MILP of :mod:`.closure_milp` takes the whole free part.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ..read.graphs import Graph

__all__ = ["free_edge_terms", "closure_groups", "enumerate_closed"]


def free_edge_terms(graph: Graph, base: np.ndarray, members: list[np.ndarray]):
    """(constant weight of x–x edges, of y–y edges, [(end_i, end_j, r_e)] of the edges
    touching free agents), each end a component index or −1/−2 for an agent fixed at y/x."""
    owner = np.where(base == 1, -2, -1).astype(np.int64)
    for c, agents in enumerate(members):
        owner[agents] = c
    ei, ej = owner[graph.edges[:, 0]], owner[graph.edges[:, 1]]
    r = graph.edge_weights
    touching = (ei >= 0) | (ej >= 0)
    fixed = ~touching
    xx = int(r[fixed & (ei == -2) & (ej == -2)].sum())
    yy = int(r[fixed & (ei == -1) & (ej == -1)].sum())
    return xx, yy, list(zip(ei[touching].tolist(), ej[touching].tolist(), r[touching].tolist()))


def closure_groups(succ: list[set], pairs: list[tuple[int, int, int]]) -> list[list[int]]:
    """The components in independent groups (module docstring), each sorted."""
    root = list(range(len(succ)))

    def find(c: int) -> int:
        while root[c] != c:
            root[c] = root[root[c]]
            c = root[c]
        return c

    links = [(c, d) for c in range(len(succ)) for d in succ[c]] + [(a, b) for a, b, _ in pairs if a >= 0 and b >= 0]
    for c, d in links:
        root[find(c)] = find(d)
    groups: dict[int, list[int]] = {}
    for c in range(len(succ)):
        groups.setdefault(find(c), []).append(c)
    return list(groups.values())


def _least_in_group(alpha: Fraction, group: list[int], succ: list[set], pairs) -> tuple[int, int]:
    """(the group's closed set of least welfare as a bit mask over ``group``, how many closed sets)."""
    local = {c: k for k, c in enumerate(group)}
    arcs = [(local[c], [local[d] for d in succ[c]]) for c in group]
    mine = [(a, b, w) for a, b, w in pairs if a in local or b in local]
    best, count = None, 0
    for mask in range(1 << len(group)):
        if any((mask >> k) & 1 and any(not (mask >> j) & 1 for j in nxt) for k, nxt in arcs):
            continue
        count += 1
        xx = yy = 0
        for a, b, w in mine:
            va = 1 if a == -2 else 0 if a == -1 else (mask >> local[a]) & 1
            vb = 1 if b == -2 else 0 if b == -1 else (mask >> local[b]) & 1
            xx += w * (va & vb)
            yy += w * ((1 - va) & (1 - vb))
        welfare = (1 + alpha) * xx + yy
        if best is None or welfare < best[0]:
            best = (welfare, mask)
    assert best is not None  # the empty set is closed
    return best[1], count


def enumerate_closed(graph: Graph, alpha: Fraction, base: np.ndarray, succ: list[set], members, limit: int):
    """(the least-welfare maximizer, 1 = x, and the number of maximizers), or None when a
    group has more than ``limit`` components."""
    _, _, pairs = free_edge_terms(graph, base, members)
    groups = closure_groups(succ, pairs)
    if max(len(g) for g in groups) > limit:
        return None
    b, count = base.copy(), 1
    for group in groups:
        mask, closed = _least_in_group(alpha, group, succ, pairs)
        count *= closed
        for k, c in enumerate(group):
            if (mask >> k) & 1:
                b[members[c]] = 1
    return b, count
