"""The Lagrangian lower bound on a forest's worst case (solvers.graph.exact.forest_lagrangian)."""

import random
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import worst_case
from solvers.graph.exact.forest import solve_forest_dp
from solvers.graph.exact.forest_lagrangian import forest_lagrangian
from solvers.graph.read.graphs import parse_graph
from solvers.graph.validate.mincut import graph_static_stability

from ..brute_force import truth_and_mask

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _forest(rng: random.Random) -> dict:
    n = rng.randint(2, 8)
    tree = nx.random_labeled_tree(n, seed=rng.randrange(10**6))
    weighted = rng.random() < 0.4
    return {"edges": [[u, v, rng.choice(["1", "2", "1/2"]) if weighted else "1"] for u, v in tree.edges()]}


def _cases(count: int, seed: int):
    rng = random.Random(seed)
    return [(parse_graph(_forest(rng)), rng.choice(ALPHAS)) for _ in range(count)]


def _check(graph, alpha, protected=None):
    truth, mask = truth_and_mask(graph, alpha, protected)
    for ties in ("adversary", "strict"):
        for b in range(graph.n + 1):
            lag = forest_lagrangian(
                graph, alpha, b, ties, weights=graph.edge_weights, denominator=graph.weight_scale, protected=mask
            )
            if lag is None:
                continue
            assert lag.bound <= truth[ties][b], (ties, b)
            if lag.sx is not None:
                assert int(lag.sx.sum() + lag.sy.sum()) <= b
                if mask is not None:
                    assert not np.any((lag.sx | lag.sy) & mask)
                st = graph_static_stability(graph, alpha, lag.sx, lag.sy)
                assert lag.efficiency >= truth[ties][b]
                if ties == "adversary":
                    assert st.efficiency == lag.efficiency
                else:
                    assert st.unique and st.efficiency == lag.efficiency


@pytest.mark.parametrize("graph, alpha", _cases(60, 1))
def test_the_bound_is_below_brute_force_and_its_attack_is_what_the_cut_says(graph, alpha):
    _check(graph, alpha)


@pytest.mark.slow
@pytest.mark.parametrize("graph, alpha", _cases(200, 2))
def test_two_hundred_more_forests(graph, alpha):
    _check(graph, alpha)


@pytest.mark.parametrize("graph, alpha", _cases(15, 3))
def test_protected_agents_take_no_adversary_and_the_bound_holds(graph, alpha):
    _check(graph, alpha, protected={0})


@pytest.mark.parametrize(
    "tree, alpha, budget",
    [
        (nx.path_graph(300), Fraction(3, 10), 180),
        (nx.random_labeled_tree(400, seed=21), Fraction(3, 10), 240),
        (nx.balanced_tree(2, 7), Fraction(1, 2), 60),
        (nx.barabasi_albert_graph(300, 1, seed=3), Fraction(3, 10), 90),
    ],
)
def test_the_bound_is_below_the_exact_dp_on_larger_trees(tree, alpha, budget):
    g = parse_graph(tree)
    exact = solve_forest_dp(g, alpha, budget, "adversary").efficiency
    lag = forest_lagrangian(g, alpha, budget, "adversary")
    assert lag.bound <= exact <= lag.efficiency


def test_on_a_3000_agent_path_the_bound_is_the_exact_worst_case():
    """No duality gap here: the best price (4, in the game's units) gives the DP's value."""
    g = parse_graph(nx.path_graph(3000))
    exact = solve_forest_dp(g, Fraction(3, 10), 1800, "adversary").efficiency
    lag = forest_lagrangian(g, Fraction(3, 10), 1800, "adversary")
    assert lag.bound == exact == Fraction(25787, 38987) and lag.price == 4


def test_solve_si_puts_the_bound_under_the_portfolios_attack(monkeypatch):
    """A forest the DP is not given (forced here) and no MILP (forced too): the answer is the
    portfolio's attack (a capped number of cuts, so no clock is involved) over the
    Lagrangian bound, which is at most the exact worst case (the DP, run apart)."""
    from solvers.graph import solve

    monkeypatch.setattr(solve, "forest_plan", lambda *args: None)
    monkeypatch.setattr(solve, "milp_fits", lambda *args: False)
    g, alpha = parse_graph(nx.random_labeled_tree(300, seed=4)), Fraction(3, 10)
    sol = solve.solve_si(g, alpha, 180, "adversary", time_limit=60, max_evaluations=40)
    exact = solve_forest_dp(g, alpha, 180, "adversary").efficiency
    lag = forest_lagrangian(g, alpha, 180, "adversary")
    assert "Lagrangian" in sol.certificate.message and sol.certificate.lower_bound == lag.bound
    assert lag.bound <= exact <= sol.attack.efficiency


@pytest.mark.slow
def test_the_bound_meets_the_long_paths_exact_value():
    """The 10⁴-agent path at α = 3/10, γ = 3/5: its worst case is 7817/11817 by the path's
    segment DP (and by the forest DP with no memory cap, 92 s and 13.6 GiB,
    bench/RESULTS.md); the Lagrangian bound of the forest's one-row DP reaches it."""
    path = nx.path_graph(10_000)
    wc = worst_case("SI", alpha="3/10", gamma="3/5", graph=path, time_limit=30)
    assert wc.proven and wc.certificate.method == "path-dp" and wc.efficiency == Fraction(7817, 11817)
    assert forest_lagrangian(parse_graph(path), Fraction(3, 10), 6000, "adversary").bound == wc.efficiency


@pytest.mark.slow
def test_a_long_path_with_a_leaf_gets_a_tight_proven_interval():
    """With one leaf on its middle the path is a tree the forest DP cannot hold in memory:
    the product's interval starts at the Lagrangian bound."""
    tree = nx.path_graph(10_000)
    tree.add_edge(5000, 10_000)
    wc = worst_case("SI", alpha="3/10", gamma="3/5", graph=tree, time_limit=10)
    assert Fraction(3, 5) < wc.lower_bound <= wc.efficiency
    assert "Lagrangian" in wc.certificate.message


def _random_tree(rng: random.Random):
    n = rng.randint(20, 120)
    tree = nx.random_labeled_tree(n, seed=rng.randrange(10**6))
    if rng.random() < 0.3:
        return parse_graph({"edges": [[u, v, rng.choice(["1", "2", "3/2"])] for u, v in tree.edges()]})
    return parse_graph(tree)


@pytest.mark.parametrize("seed", range(12))
def test_breaking_ties_toward_some_agents_keeps_a_minimizer_at_the_same_price(seed):
    """The steered evaluation (prices moved by ∓1/M per agent) returns the same L(λ) and a
    minimizer of it: W + λk = L, with W what a minimum cut says of its attack."""
    from solvers.graph.exact.forest_lagrangian import _evaluate
    from solvers.graph.exact.rooted import RootedForest

    rng = random.Random(seed)
    g, alpha = _random_tree(rng), rng.choice(ALPHAS[1:])
    rooted = RootedForest(g)
    total = (1 + alpha) * g.total_weight
    weights, scale = (g.edge_weights, g.weight_scale) if g.weighted else (None, 1)
    for price in (Fraction(rng.randint(1, 12), rng.randint(1, 4)), Fraction(5)):
        plain, _ = _evaluate(g, alpha, "adversary", weights, scale, None, rooted, price, None)
        for t in (0, g.n // 3, g.n):
            cheaper = np.zeros(g.n, bool)
            cheaper[rooted.order[:t]] = True
            value, (sx, sy) = _evaluate(g, alpha, "adversary", weights, scale, None, rooted, price, None, cheaper)
            assert value == plain
            st = graph_static_stability(g, alpha, sx, sy)
            welfare = st.efficiency * total * alpha.denominator * scale  # in the game's units
            assert welfare + price * int(sx.sum() + sy.sum()) == value


@pytest.mark.parametrize(
    "tree, alpha, budget",
    [
        (nx.path_graph(300), Fraction(3, 10), 180),
        (nx.barabasi_albert_graph(300, 1, seed=3), Fraction(3, 10), 90),
        (nx.random_labeled_tree(1000, seed=9), Fraction(1, 5), 100),
    ],
)
def test_steering_the_minimizer_to_the_budget_proves_the_worst_case(tree, alpha, budget):
    """At the best price the tie-break is steered until a minimizer uses exactly B
    adversaries: its welfare meets the bound, so the bound is the worst case (the DP's)."""
    g = parse_graph(tree)
    exact = solve_forest_dp(g, alpha, budget, "adversary").efficiency
    lag = forest_lagrangian(g, alpha, budget, "adversary")
    assert lag.bound == exact == lag.efficiency and int(lag.sx.sum() + lag.sy.sum()) == budget
