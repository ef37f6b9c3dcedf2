"""Runs of identical leaves merged at once (solvers.graph.exact.leaf_groups) in the forest DP."""

import random
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import worst_case
from solvers.certificate import Status
from solvers.graph.exact.forest import forest_cost, solve_forest_dp
from solvers.graph.exact.forest_kernel import INF, INF32
from solvers.graph.exact.leaf_groups import group_counts, group_table, leaf_entries
from solvers.graph.exact.milp import solve_graph
from solvers.graph.read.graphs import parse_graph
from solvers.graph.validate.mincut import graph_static_stability

from ..brute_force import truth_and_mask

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]
WEIGHTS = ["1", "1", "2", "1/2"]


def _bushy(rng: random.Random, agents: int) -> dict:
    """A small tree whose agents carry bunches of leaves (a few edge weights among them)."""
    core = rng.randint(1, 3)
    edges = [[v, rng.randrange(v), rng.choice(WEIGHTS)] for v in range(1, core)]
    nxt = core
    while nxt < agents:
        hub = rng.randrange(core)
        weight = rng.choice(WEIGHTS)
        for _ in range(min(rng.randint(2, 5), agents - nxt)):
            edges.append([nxt, hub, weight])
            nxt += 1
    return {"edges": edges, "nodes": list(range(agents))}


def _cases(count: int, seed: int):
    rng = random.Random(seed)
    return [(parse_graph(_bushy(rng, rng.randint(3, 9))), rng.choice(ALPHAS)) for _ in range(count)]


def _check(graph, alpha, protected=None):
    truth, mask = truth_and_mask(graph, alpha, protected)
    for ties in ("adversary", "strict"):
        for b in range(graph.n + 1):
            att = solve_forest_dp(
                graph, alpha, b, ties, weights=graph.edge_weights, denominator=graph.weight_scale, protected=mask
            )
            assert att.efficiency == truth[ties][b], (ties, b)
            assert int(att.sx.sum() + att.sy.sum()) <= b
            if mask is not None:
                assert not np.any((att.sx | att.sy) & mask)
            if att.welfare < att.total or ties == "adversary":
                st = graph_static_stability(graph, alpha, att.sx, att.sy)
                assert st.efficiency == att.efficiency and (ties == "adversary" or st.unique), (ties, b)


@pytest.mark.parametrize("graph, alpha", _cases(60, 1))
def test_bushy_weighted_trees_equal_brute_force(graph, alpha):
    _check(graph, alpha)


@pytest.mark.slow
@pytest.mark.parametrize("graph, alpha", _cases(150, 2))
def test_more_bushy_weighted_trees_equal_brute_force(graph, alpha):
    _check(graph, alpha)


@pytest.mark.parametrize("graph, alpha", _cases(20, 3))
def test_bushy_trees_with_protected_leaves_equal_brute_force(graph, alpha):
    _check(graph, alpha, protected={graph.n - 1, graph.n - 2})  # part of a run of leaves


@pytest.mark.parametrize(
    "leaves, alpha, budget, ties",
    [
        (200, Fraction(3, 10), 120, "adversary"),
        (200, Fraction(1, 2), 130, "strict"),
        (200, Fraction(1, 10), 20, "adversary"),
        (150, Fraction(2, 3), 149, "strict"),
    ],
)
def test_stars_equal_the_plain_milp(leaves, alpha, budget, ties):
    """The plain bilevel MILP (no folding, no groups) proves stars quickly: the same value."""
    g = parse_graph(nx.star_graph(leaves))
    att = solve_forest_dp(g, alpha, budget, ties)
    sol = solve_graph(g, alpha, budget, ties, time_limit=300, strengthen=False)
    assert sol.certificate.status is Status.OPTIMAL and sol.attack.efficiency == att.efficiency


def test_a_spider_with_bunches_of_weighted_leaves_equals_the_plain_milp():
    rng = random.Random(5)
    edges = [[v, v - 1, "1"] for v in range(1, 6)]
    for hub in range(6):
        weight = rng.choice(["1", "2", "1/2"])
        edges += [[f"{hub}-{j}", hub, weight] for j in range(rng.randint(8, 20))]
    g = parse_graph({"edges": edges})
    for alpha, budget, ties in [(Fraction(3, 10), 30, "adversary"), (Fraction(1, 2), 12, "strict")]:
        att = solve_forest_dp(g, alpha, budget, ties, weights=g.edge_weights, denominator=g.weight_scale)
        sol = solve_graph(g, alpha, budget, ties, time_limit=300, strengthen=False)
        assert sol.certificate.status is Status.OPTIMAL and sol.attack.efficiency == att.efficiency


@pytest.mark.parametrize("alpha, gamma", [("1/2", "1/5"), ("3/10", "3/5")])
def test_a_star_of_ten_thousand_agents_is_exact(alpha, gamma):
    """The DP's former hard case (a hub's partial tables ≈ 10⁴ margins wide): now one group."""
    wc = worst_case("SI", alpha=alpha, gamma=gamma, graph=nx.star_graph(9999), time_limit=60)
    assert wc.proven and wc.certificate.method == "forest-dp"


def test_the_star_cost_is_one_group():
    star = parse_graph(nx.star_graph(9999))
    assert forest_cost(star, Fraction(3, 10), 6000).pairs < 10**8


def test_a_leaf_offers_one_free_entry_and_at_most_two_paid_ones():
    # a = x, X = 13, Y = 10 (α = 3/10): free p = 3 at welfare 13, paid 13 at 13
    G = np.full((2, 24), INF, dtype=np.int64)
    G[0, 3 + 10], G[1, 3 + 10], G[1, 13 + 10] = 13, 13, 13
    assert leaf_entries(G, -10).tolist() == [[0, 3, 13], [1, 13, 13]]
    G[0, 0] = 0  # a second free entry: not the grouped shape
    assert leaf_entries(G, -10) is None


@pytest.mark.parametrize(("dtype", "inf"), [(np.int64, INF), (np.int32, INF32)])
def test_the_group_table_is_the_power_of_one_leaf_and_reads_back(dtype, inf):
    """Of the tables' dtype (int32 tables mark the impossible with INF32)."""
    entries = np.array([[0, -3, 10], [1, 7, 10], [1, -13, 0]], dtype=np.int64)
    count, kcap, lo, hi = 5, 3, -40, 20
    table = group_table(entries, count, kcap, lo, hi, np.zeros((1, 1), dtype=dtype))
    assert table.dtype == dtype
    best = np.full((kcap + 1, hi - lo + 1), inf, dtype=dtype)
    for choice in np.ndindex(*(3,) * count):
        k = sum(int(entries[t, 0]) for t in choice)
        c = sum(int(entries[t, 1]) for t in choice)
        w = sum(int(entries[t, 2]) for t in choice)
        if k <= kcap and c >= lo:
            for kk in range(k, kcap + 1):
                best[kk, min(c, hi) - lo] = min(best[kk, min(c, hi) - lo], w)
    assert np.array_equal(table, best)
    for k in range(kcap + 1):
        for j in np.flatnonzero(table[k] < inf).tolist():
            n0, n1, n2 = group_counts(entries, count, k, j + lo, int(table[k, j]), lo, hi)
            assert n0 + n1 + n2 == count and n1 + n2 <= k
            assert n0 * 10 + n1 * 10 == table[k, j] and min(-3 * n0 + 7 * n1 - 13 * n2, hi) >= j + lo
