"""Exact stochastic stability of a static attack on any graph, by one minimum cut.

With b_i = 1 for x, the potential of a placement S is φ(b;S) = Σ_E w(b_i, b_j) +
Σ_{S_x}(1+α)b_i + Σ_{S_y}(1 − b_i), and −φ = E is the energy

    E(b) = Σ_E [−1 + ((2+α)/2)·[b_i ≠ b_j]] − Σ_i [(α·deg_i/2 + (1+α)s^x_i)·b_i + s^y_i·(1 − b_i)]

(check an x–x edge: −1 − α/2 − α/2 = −(1+α); y–y: −1; mixed: 0).  The pairwise terms are
a cut cost, so min E is a minimum s–t cut (Greig, Porteous and Seheult): agent i on the
source side plays x; arcs i↔j of capacity (2+α)/2, s→i of capacity max(0, −δ_i) and i→t
of max(0, δ_i) with δ_i = D_i(1) − D_i(0) the unary difference.  Everything is scaled by
2q (α = p/q) to integers, so the cut is exact.  A weighted edge multiplies its terms by
w_e (deg_i becomes Σ_{e∋i} w_e); with the weights' common denominator s everything is
scaled by 2qs.

The maximizers of φ are exactly the minimum cuts.  After a maximum flow, the agents
reached from s in the residual graph are x in every maximizer, those reaching t are y in
every one, and the maximizer is **unique iff every agent is one of the two** (Picard and
Queyranne).  The other maximizers are the closed sets of the residual graph on the free
agents, so the least welfare among them (the placement's η) is found by enumerating the
closed sets of the condensed free part when it is small, and by a small exact MILP
otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import breadth_first_order, connected_components, maximum_flow

from ..read.graphs import Graph
from .closures import enumerate_closed

__all__ = ["GraphStability", "best_maximizer", "graph_static_stability", "profile_welfare", "potential_scaled"]

_INT32 = 2**31 - 1


@dataclass(frozen=True)
class GraphStability:
    maximum: Fraction  # max_b φ(b;S)
    unique: bool  # one maximizer only
    maximizers: int | None  # how many (None: more than enumerated)
    efficiency: Fraction  # least efficiency over the maximizers (η of the placement)
    worst_profile: np.ndarray  # a maximizer of least welfare (1 = x)
    forced_x: np.ndarray  # bool: x in every maximizer
    forced_y: np.ndarray  # bool: y in every maximizer


def _welfare_counts(graph: Graph, b: np.ndarray) -> tuple[int, int]:
    """(Σ r_e over x–x edges, Σ r_e over y–y edges) of the profile b (1 = x)."""
    bi, bj = b[graph.edges[:, 0]], b[graph.edges[:, 1]]
    r = graph.edge_weights
    return int(r[(bi == 1) & (bj == 1)].sum()), int(r[(bi == 0) & (bj == 0)].sum())


def profile_welfare(graph: Graph, b: np.ndarray, alpha: Fraction) -> Fraction:
    """Σ_E w_e·payoff(b_i, b_j) (half the welfare W), exact."""
    xx, yy = _welfare_counts(graph, b)
    return ((1 + alpha) * xx + yy) / graph.weight_scale


def potential_scaled(graph: Graph, b: np.ndarray, alpha: Fraction, sx: np.ndarray, sy: np.ndarray) -> int:
    """q·s·φ(b;S) as an integer (sx, sy: 0/1 arrays; s the weights' scale)."""
    p, q, scale = alpha.numerator, alpha.denominator, graph.weight_scale
    xx, yy = _welfare_counts(graph, b)
    return (q + p) * xx + q * yy + scale * ((q + p) * int(np.sum(sx * b)) + q * int(np.sum(sy * (1 - b))))


def _unary(graph: Graph, alpha: Fraction, sx, sy) -> tuple[np.ndarray, np.ndarray]:
    """(D(1), D(0)) per agent, scaled by 2qs."""
    p, q, scale = alpha.numerator, alpha.denominator, graph.weight_scale
    d1 = -(p * graph.weighted_degrees + 2 * (q + p) * scale * sx)
    d0 = -(2 * q * scale * sy)
    return d1.astype(np.int64), d0.astype(np.int64)


def _network(graph: Graph, alpha: Fraction, delta: np.ndarray, edge_factor: int = 1):
    """Capacity matrix on nodes 0..n−1, s = n, t = n+1 (int64); the edge arcs × ``edge_factor``."""
    p, q = alpha.numerator, alpha.denominator
    n = graph.n
    e = graph.edges
    lam = edge_factor * (2 * q + p) * graph.edge_weights
    src = np.flatnonzero(delta < 0)
    snk = np.flatnonzero(delta > 0)
    rows = np.concatenate([e[:, 0], e[:, 1], np.full(src.size, n), snk])
    cols = np.concatenate([e[:, 1], e[:, 0], src, np.full(snk.size, n + 1)])
    caps = np.concatenate([lam, lam, -delta[src], delta[snk]]).astype(np.int64)
    return sp.csr_array((caps, (rows, cols)), shape=(n + 2, n + 2))


def _max_flow(cap: sp.csr_array, n: int) -> tuple[int, sp.csr_array]:
    """(flow value, residual capacities) — scipy's Dinic when everything fits in int32,
    exact Python integers (networkx) otherwise."""
    total = int(cap[[n], :].sum())
    if int(cap.data.max(initial=0)) <= _INT32 and total <= _INT32:
        res = maximum_flow(cap.astype(np.int32), n, n + 1, method="dinic")
        flow = res.flow.astype(np.int64)
        residual = (cap - flow).tocsr()
        residual.eliminate_zeros()
        residual.data = np.maximum(residual.data, 0)
        residual.eliminate_zeros()
        return int(res.flow_value), residual
    return _max_flow_exact(cap, n)


def _max_flow_exact(cap: sp.csr_array, n: int) -> tuple[int, sp.csr_array]:
    import networkx as nx
    from networkx.algorithms.flow import boykov_kolmogorov

    g = nx.DiGraph()
    g.add_nodes_from(range(n + 2))  # the source and the sink even without arcs
    coo = cap.tocoo()
    for u, v, c in zip(coo.row.tolist(), coo.col.tolist(), coo.data.tolist()):
        g.add_edge(u, v, capacity=int(c))
    r = boykov_kolmogorov(g, n, n + 1)
    rows, cols, data = [], [], []
    for u, v, attrs in r.edges(data=True):
        left = attrs["capacity"] - attrs["flow"]
        if left > 0:
            rows.append(u)
            cols.append(v)
            data.append(left)
    residual = sp.csr_array((np.array(data, dtype=np.int64), (rows, cols)), shape=cap.shape)
    return int(r.graph["flow_value"]), residual


def graph_static_stability(
    graph: Graph, alpha: Fraction, sx: np.ndarray, sy: np.ndarray, *, enumerate_limit: int = 16
) -> GraphStability:
    """Max φ, uniqueness and the least-welfare maximizer of a static placement (checked)."""
    n = graph.n
    d1, d0 = _unary(graph, alpha, sx, sy)
    delta = d1 - d0
    cap = _network(graph, alpha, delta)
    flow, residual = _max_flow(cap, n)
    q = alpha.denominator
    min_energy = flow + int(np.minimum(d0, d1).sum()) - 2 * q * int(graph.edge_weights.sum())
    maximum = Fraction(-min_energy, 2 * q * graph.weight_scale)
    from_s = np.zeros(n + 2, dtype=bool)
    from_s[breadth_first_order(residual, n, directed=True, return_predecessors=False)] = True
    to_t = np.zeros(n + 2, dtype=bool)
    to_t[breadth_first_order(residual.T.tocsr(), n + 1, directed=True, return_predecessors=False)] = True
    fx, fy = from_s[:n], to_t[:n]
    free = ~(fx | fy)
    base = fx.astype(np.int64)
    if not free.any():
        eff = profile_welfare(graph, base, alpha) / ((1 + alpha) * graph.total_weight)
        return GraphStability(maximum, True, 1, eff, base, fx, fy)
    worst, count = _least_welfare(graph, alpha, residual, base, free, enumerate_limit)
    eff = profile_welfare(graph, worst, alpha) / ((1 + alpha) * graph.total_weight)
    return GraphStability(maximum, False, count, eff, worst, fx, fy)


def best_maximizer(graph: Graph, alpha: Fraction, sx: np.ndarray, sy: np.ndarray) -> np.ndarray:
    """A maximizer of φ(·;S) of greatest welfare (1 = x), by one lexicographic minimum cut.

    The energy splits as E = E_W + E_S: E_W = −(scaled) Σ_E w·payoff, the edges' part, and
    E_S the adversaries' unary terms.  E_W takes integer values in a range of width
    R = 2(q+p)·Σ r_e, so with M = R + 1 the energy F = M·E + E_W = (M+1)·E_W + M·E_S is
    minimized exactly by the maximizers of φ (they lower M·E by at least M > R) of least
    E_W, i.e. of greatest welfare.  F is a cut energy like E (both parts are)."""
    p, q, scale = alpha.numerator, alpha.denominator, graph.weight_scale
    big = 2 * (q + p) * int(graph.edge_weights.sum()) + 1
    d1 = -((big + 1) * p * graph.weighted_degrees + big * 2 * (q + p) * scale * sx)
    d0 = -(big * 2 * q * scale * sy)
    cap = _network(graph, alpha, (d1 - d0).astype(np.int64), big + 1)
    _, residual = _max_flow(cap, graph.n)
    reach = breadth_first_order(residual, graph.n, directed=True, return_predecessors=False)
    b = np.zeros(graph.n, dtype=np.int64)
    b[reach[reach < graph.n]] = 1
    return b


def _least_welfare(graph, alpha, residual, base, free, limit):
    """(least-welfare maximizer, number of maximizers or None) over the closed sets of the
    residual graph restricted to the free agents (closed: an x agent's residual
    successors are x).  A free agent without edges changes no welfare: it is left at y and
    counted as a factor 2 of the maximizers."""
    alone = free & (graph.degrees == 0)
    free = free & ~alone
    if not free.any():
        k = int(alone.sum())
        return base.copy(), (2**k if k <= 60 else None)
    idx = np.flatnonzero(free)
    sub = residual[idx][:, idx]
    ncomp, comp = connected_components(sub, directed=True, connection="strong")
    dag = sp.csr_array((np.ones(sub.nnz), (comp[sub.tocoo().row], comp[sub.tocoo().col])), shape=(ncomp, ncomp))
    succ = [set(dag[[c], :].indices.tolist()) - {c} for c in range(ncomp)]
    members = [idx[comp == c] for c in range(ncomp)]
    k = int(alone.sum())
    found = enumerate_closed(graph, alpha, base, succ, members, limit)
    if found is not None:
        worst, count = found
        return worst, (count * 2**k if k <= 60 and count < 2**60 else None)
    from .closure_milp import least_welfare_closure

    return least_welfare_closure(graph, alpha, base, succ, members), None
