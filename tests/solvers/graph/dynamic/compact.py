"""A second exact method for the DI worst case, independent of the product's search
(issue 22: two independent exact methods must agree on every case they both reach).

**The characterization.**  Let each state v choose one *row*: the resistances of its n moves
under one support (a deterministic policy: one placement; a randomized one: the least, move
by move, over a set of placements).  Resistances are integers, and ρ(s) is the least weight
of a tree into s.  The target t is stable for some policy iff some choice of rows and some
tree T into t have ρ(s) ≥ w(T) for every rival s (``strict``: ≥ w(T) + 1).  (Take T to be
t's least tree for one direction; ρ(t) ≤ w(T) gives the other.)

**One MILP, no generated trees.**  ρ(s) is the optimum of the multicommodity-flow LP: every
state sends one unit to s, through arc capacities x.  Its projection onto x is the directed
cut relaxation of arborescences, which is integral (Edmonds, 1967), so the LP's optimum is
exactly ρ(s).  Its dual — potentials p^v (one per commodity) and arc prices μ^v ≥ 0 with
p^v_a − p^v_b ≤ μ^v_ab and Σ_v μ^v_ab ≤ r_ab — has value Σ_v p^v_v.  It is linear in the
chosen rows, and so it certifies ρ(s) ≥ w(T) inside the MILP.  T is a single-commodity flow
tree with w(T) linearized exactly: one variable per (row, move) pair.

Two reductions, both without loss.  At a state v ≠ t whose move i is in T, a row that
another row beats (no higher on i, no lower on any other move) is not chosen: the swap
lowers w(T) by some δ ≥ 0 and any rival's ρ by at most δ.  At t only the maximal rows
(move by move) are kept: t's exits do not enter ρ(t), and raising them cannot lower a
rival's ρ.

**Rivals on demand.**  The MILP holds only the rivals that a policy it found has lost to,
judged by networkx's own Edmonds; so a "possible" answer is checked outside the MILP, and
an "impossible" one holds for all rivals a fortiori.  Targets are tried by welfare, one per
orbit of the graph's automorphisms; the ``strict`` search starts where the ``adversary``
one stopped, since a target that is the only stable state is stable.

Shared with the product: the resistances of one placement (``resistance_table``) and the
welfare (``state_welfare``).  The model is solved by scipy's ``milp``.
"""

from __future__ import annotations

import itertools
from fractions import Fraction

import networkx as nx
import numpy as np
import scipy.sparse as sp
from scipy.optimize import Bounds, LinearConstraint, milp

from solvers.graph.dynamic import DIPolicy, resistance_table, state_welfare
from solvers.graph.read.graphs import Graph

Row = tuple[int, ...]


def placements(n: int, budget: int) -> list[tuple[tuple[int, int], ...]]:
    """Every placement of at most ``budget`` adversaries: (agent, 1 = x / 2 = y) pairs."""
    out: list[tuple[tuple[int, int], ...]] = [()]
    for k in range(1, budget + 1):
        for agents in itertools.combinations(range(n), k):
            out += [tuple(zip(agents, kinds)) for kinds in itertools.product((1, 2), repeat=k)]
    return out


def state_rows(graph: Graph, alpha: Fraction, budget: int, randomized: bool) -> list[list[Row]]:
    """For each state, its distinct rows; randomized: closed under the least, move by move."""
    n, states = graph.n, 1 << graph.n
    rows: list[set[Row]] = [set() for _ in range(states)]
    for pl in placements(n, budget):
        adv = np.zeros((states, 1, n), np.uint8)
        for i, kind in pl:
            adv[:, 0, i] = kind
        table = resistance_table(graph, alpha, DIPolicy(adv, budget))
        for s in range(states):
            rows[s].add(tuple(int(r) for r in table[s]))
    if randomized:
        rows = [_min_closure(r) for r in rows]
    return [sorted(r) for r in rows]


def _min_closure(base: set[Row]) -> set[Row]:
    closed = set(base)
    while new := {tuple(map(min, a, b)) for a in closed for b in base} - closed:
        closed |= new
    return closed


def least_trees(rows: list[list[Row]], n: int, choice: list[int]) -> list[int]:
    """ρ of every state under the chosen rows, by networkx's Edmonds (a tree into the root
    is an arborescence out of it once every move is reversed)."""
    out = []
    for root in range(1 << n):
        D = nx.DiGraph()
        for a in range(1 << n):
            if a != root:
                for i in range(n):
                    D.add_edge(a ^ (1 << i), a, weight=rows[a][choice[a]][i])
        tree = nx.minimum_spanning_arborescence(D, preserve_attrs=True)
        out.append(sum(d["weight"] for _, _, d in tree.edges(data=True)))
    return out


class _Model:
    """Columns and sparse rows for scipy's milp."""

    def __init__(self) -> None:
        self.lo: list[float] = []
        self.hi: list[float] = []
        self.integral: list[int] = []
        self.entries: tuple[list[int], list[int], list[float]] = ([], [], [])
        self.row_lo: list[float] = []
        self.row_hi: list[float] = []

    def var(self, k: int, lo: float = 0.0, hi: float = np.inf, integral: bool = False) -> np.ndarray:
        first = len(self.lo)
        self.lo += [lo] * k
        self.hi += [hi] * k
        self.integral += [int(integral)] * k
        return np.arange(first, first + k)

    def row(self, cols, coefs, lo: float = -np.inf, hi: float = np.inf) -> None:
        r, c, v = self.entries
        r += [len(self.row_lo)] * len(cols)
        c += [int(j) for j in cols]
        v += [float(a) for a in coefs]
        self.row_lo.append(lo)
        self.row_hi.append(hi)

    def least_point(self, column: int) -> np.ndarray | None:
        """A point least in ``column``, or None when there is none."""
        r, c, v = self.entries
        A = sp.csr_matrix((v, (r, c)), shape=(len(self.row_lo), len(self.lo)))
        res = milp(
            np.eye(1, len(self.lo), column)[0],
            constraints=LinearConstraint(A, self.row_lo, self.row_hi),
            integrality=np.array(self.integral),
            bounds=Bounds(self.lo, self.hi),
        )
        if res.status == 2:
            return None
        assert res.status == 0, res.message
        return res.x


def _resistance(z: np.ndarray, rows: list[Row], i: int) -> tuple[list[int], list[float]]:
    """Columns and coefficients of the resistance of move i under the row chosen by z."""
    return list(z), [float(r[i]) for r in rows]


def _tree_weight(m: _Model, z: list[np.ndarray], rows: list[list[Row]], n: int, t: int) -> int:
    """A tree into t as a single-commodity flow; returns the column of its weight w(T)."""
    states = 1 << n
    others = [v for v in range(states) if v != t]
    x = {v: m.var(n, 0, 1, True) for v in others}
    f = {v: m.var(n, 0, states - 1) for v in others}
    weight = m.var(1)[0]
    terms: list[int] = []
    coefs: list[float] = []
    for v in others:
        g = m.var(len(rows[v]) * n, 0, 1).reshape(len(rows[v]), n)  # row o chosen and move i in T
        m.row(x[v], [1] * n, 1, 1)
        for o in range(len(rows[v])):
            m.row([*g[o], z[v][o]], [1] * n + [-1], 0, 0)
        for i in range(n):
            m.row([*g[:, i], x[v][i]], [1] * len(rows[v]) + [-1], 0, 0)
            m.row([f[v][i], x[v][i]], [1, -(states - 1)], hi=0)
            for o in _dominated(rows[v], i):
                m.row([g[o, i]], [1], hi=0)
        out_flow = [*f[v]] + [f[v ^ (1 << i)][i] for i in range(n) if v ^ (1 << i) != t]
        m.row(out_flow, [1] * n + [-1] * (len(out_flow) - n), 1, 1)
        terms += list(g.ravel())
        coefs += [-float(rows[v][o][i]) for o in range(len(rows[v])) for i in range(n)]
    m.row([weight, *terms], [1, *coefs], 0, 0)
    return int(weight)


def _dominated(rows: list[Row], i: int) -> list[int]:
    """The rows another row beats when move i is the tree's: no higher on i, no lower elsewhere."""
    return [
        o
        for o, r in enumerate(rows)
        if any(q != r and q[i] <= r[i] and all(q[j] >= r[j] for j in range(len(r)) if j != i) for q in rows)
    ]


def _rival_bound(
    m: _Model, z: list[np.ndarray], rows: list[list[Row]], n: int, s: int, weight: int, strict: bool
) -> None:
    """ρ(s) ≥ w(T) (+1 if strict), certified by the multicommodity-flow dual into s."""
    nodes = [u for u in range(1 << n) if u != s]
    at = {u: k for k, u in enumerate(nodes)}
    k = len(nodes)
    p = m.var(k * k, -np.inf, np.inf).reshape(k, k)  # p[commodity, state]
    mu = m.var(k * k * n).reshape(k, k, n)  # mu[commodity, state, move]
    m.row([p[c, c] for c in range(k)] + [weight], [1] * k + [-1], lo=1 if strict else 0)
    for a in nodes:
        for i in range(n):
            b = a ^ (1 << i)
            for c in range(k):
                cols, coefs = [p[c, at[a]], mu[c, at[a], i]], [1, -1]
                if b != s:
                    cols, coefs = cols + [p[c, at[b]]], coefs + [-1]
                m.row(cols, coefs, hi=0)
            cols, coefs = _resistance(z[a], rows[a], i)
            m.row([*mu[:, at[a], i], *cols], [1] * k + [-c for c in coefs], hi=0)


def _maximal(rows: list[Row]) -> list[Row]:
    return [r for r in rows if not any(o != r and all(a >= b for a, b in zip(o, r)) for o in rows)]


def _policy_for(rows: list[list[Row]], n: int, t: int, strict: bool, rivals: list[int]) -> list[int] | None:
    """A choice of rows (indices into ``rows``) making t beat ``rivals``, or None."""
    kept = [_maximal(r) if v == t else r for v, r in enumerate(rows)]
    m = _Model()
    z = [m.var(len(r), 0, 1, True) for r in kept]
    for zv in z:
        m.row(zv, [1] * len(zv), 1, 1)
    weight = _tree_weight(m, z, kept, n, t)
    for s in rivals:
        _rival_bound(m, z, kept, n, s, weight, strict)
    point = m.least_point(weight)
    if point is None:
        return None
    return [rows[v].index(kept[v][int(np.argmax(point[zv]))]) for v, zv in enumerate(z)]


def target_possible(rows: list[list[Row]], n: int, t: int, strict: bool) -> bool:
    """Whether some policy makes t stable (strict: the only stable state)."""
    rivals: list[int] = []
    while (choice := _policy_for(rows, n, t, strict, rivals)) is not None:
        rho = least_trees(rows, n, choice)
        beaten = [s for s in range(1 << n) if s != t and (rho[s] < rho[t] or (strict and rho[s] == rho[t]))]
        if not beaten:
            return True
        rival = min(beaten, key=lambda s: rho[s])
        assert rival not in rivals, "the MILP's certificate and networkx's Edmonds disagree"
        rivals.append(rival)
    return False


def state_orbits(graph: Graph) -> list[list[int]]:
    """The permutations of the states induced by the graph's (weight-preserving) automorphisms."""
    G = nx.Graph()
    G.add_nodes_from(range(graph.n))
    G.add_weighted_edges_from((int(a), int(b), int(w)) for (a, b), w in zip(graph.edges, graph.edge_weights))
    same = nx.algorithms.isomorphism.GraphMatcher(G, G, edge_match=lambda e, f: e["weight"] == f["weight"])
    states = range(1 << graph.n)
    return [[sum(((s >> i) & 1) << m[i] for i in range(graph.n)) for s in states] for m in same.isomorphisms_iter()]


def worst_di(graph: Graph, alpha: Fraction, budget: int, randomized: bool) -> dict[str, Fraction]:
    """min η over every DI policy (deterministic, or randomized), both conventions; a
    convention no policy can meet leaves η = 1."""
    states = 1 << graph.n
    rows = state_rows(graph, alpha, budget, randomized)
    welfare = state_welfare(graph, alpha, np.arange(states))
    total = (alpha.numerator + alpha.denominator) * int(graph.edge_weights.sum())
    perms = state_orbits(graph)
    order = sorted(range(states), key=lambda s: (int(welfare[s]), s))
    out, start = {}, 0
    for ties in ("adversary", "strict"):
        out[ties], tried = Fraction(1), set()
        for k in range(start, states):
            t = order[k]
            if t in tried:
                continue
            tried |= {p[t] for p in perms}
            if target_possible(rows, graph.n, t, ties == "strict"):
                out[ties], start = Fraction(int(welfare[t]), total), k
                break
    return out
