"""The frontier dynamic program (solvers.graph.exact.frontier) against brute force."""

import random
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.certificate import Status
from solvers.graph.exact.frontier import MAX_WIDTH, frontier_order, solve_frontier_dp
from solvers.graph.exact.milp import solve_graph
from solvers.graph.read.graphs import parse_graph
from solvers.graph.solve import solve_si

from ..brute_force import protected_worst_cases, worst_cases

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _narrow(n: int, rng: random.Random) -> nx.Graph:
    """A ladder, a cycle with a nearby chord, a path of triangles or a sparse random graph."""
    kind = rng.randrange(4)
    if kind == 0:
        return nx.ladder_graph(n // 2)
    if kind == 1:
        g = nx.cycle_graph(n)
        g.add_edge(0, rng.randint(2, 3))
        return g
    if kind == 2:
        g = nx.path_graph(n)
        g.add_edges_from((i, i + 2) for i in range(0, n - 2, 2))
        return g
    return nx.gnp_random_graph(n, 0.35, seed=rng.randrange(10**6))


def _cases(count: int, seed: int):
    rng = random.Random(seed)
    out = []
    while len(out) < count:
        g = _narrow(rng.randint(4, 8), rng)
        if g.number_of_edges() == 0:
            continue
        weight = None
        if rng.random() < 0.3:
            for u, v in g.edges:
                g.edges[u, v]["weight"] = rng.choice(["1", "2", "1/2", "3/2"])
            weight = "weight"
        graph = parse_graph(g, weight=weight)
        if frontier_order(graph, MAX_WIDTH)[1] <= MAX_WIDTH:
            out.append((graph, rng.choice(ALPHAS)))
    return out


def _check(graph, alpha, truth, protected=None):
    for ties in ("adversary", "strict"):
        for b in range(graph.n + 1):
            found = solve_frontier_dp(graph, alpha, b, ties, protected=protected)
            assert found is not None
            assert found.efficiency == truth[ties][b], (ties, b)
            assert int(found.sx.sum() + found.sy.sum()) <= b
            if protected is not None:
                assert not np.any((found.sx + found.sy) & protected)


@pytest.mark.parametrize("graph, alpha", _cases(30, 21))
def test_the_frontier_dp_equals_brute_force(graph, alpha):
    _check(graph, alpha, worst_cases(graph, alpha))


@pytest.mark.slow
@pytest.mark.parametrize("graph, alpha", _cases(200, 22))
def test_the_frontier_dp_equals_brute_force_on_two_hundred_graphs(graph, alpha):
    _check(graph, alpha, worst_cases(graph, alpha))


@pytest.mark.parametrize("graph, alpha", _cases(8, 23))
def test_the_frontier_dp_with_protected_agents_equals_brute_force(graph, alpha):
    protected = {0, graph.n - 1}
    mask = np.zeros(graph.n, dtype=np.int64)
    mask[list(protected)] = 1
    _check(graph, alpha, protected_worst_cases(graph, alpha, protected), protected=mask)


def test_a_ladder_is_taken_rung_by_rung():
    order, width = frontier_order(parse_graph(nx.ladder_graph(10)))
    assert width == 3 and sorted(order) == list(range(20))
    assert frontier_order(parse_graph(nx.grid_2d_graph(5, 5)), MAX_WIDTH)[1] > MAX_WIDTH


def test_solve_si_answers_a_ladder_by_the_frontier_dp():
    graph = parse_graph(nx.ladder_graph(4))
    alpha = Fraction(3, 10)
    truth = worst_cases(graph, alpha)
    for b in (2, 5):
        sol = solve_si(graph, alpha, b, "adversary", time_limit=10)
        assert sol.certificate.method == "frontier-dp" and sol.certificate.status is Status.OPTIMAL
        assert sol.attack.efficiency == truth["adversary"][b]


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2])
def test_the_frontier_dp_equals_the_milp_on_larger_narrow_graphs(seed):
    rng = random.Random(seed)
    g = nx.ladder_graph(15)
    g.remove_edges_from(rng.sample(list(g.edges), 3))
    graph = parse_graph(g)
    for alpha, b in [(Fraction(1, 2), 9), (Fraction(3, 10), 6)]:
        milp = solve_graph(graph, alpha, b, "adversary", time_limit=60)
        found = solve_frontier_dp(graph, alpha, b, "adversary")
        assert milp.certificate.status is Status.OPTIMAL and found is not None
        assert found.efficiency == milp.attack.efficiency


@pytest.mark.parametrize("n", [3, 4, 6, 9, 14, pytest.param(20, marks=pytest.mark.slow)])
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_a_path_and_a_cycle_give_the_ring_values(n, ties):
    """A cycle through the frontier DP is the ring; a path's value matches the forest DP's."""
    from solvers.graph.exact.forest import solve_forest_dp
    from solvers.ring.finite import finite_worst_case

    cycle, path = parse_graph(nx.cycle_graph(n)), parse_graph(nx.path_graph(n))
    for alpha in (Fraction(0), Fraction(3, 10), Fraction(1, 2)):
        for b in range(0, n + 1, max(1, n // 4)):
            found = solve_frontier_dp(cycle, alpha, b, ties)
            assert found is not None
            assert found.efficiency == finite_worst_case("SI", alpha, b, n, ties).efficiency, (alpha, b)
            along = solve_frontier_dp(path, alpha, b, ties)
            assert along is not None and along.efficiency == solve_forest_dp(path, alpha, b, ties).efficiency
