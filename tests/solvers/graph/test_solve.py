"""solvers.graph.solve: a forest goes to its dynamic program, anything else to the MILP."""

import random
from fractions import Fraction

import networkx as nx
import pytest

from solvers import InvalidInput, protect, worst_case
from solvers.certificate import Status
from solvers.graph.read.graphs import parse_graph
from solvers.graph.solve import forest_fits, solve_si

from .brute_force import protection_values


@pytest.mark.parametrize(
    "tree, alpha, budget",
    [
        (nx.balanced_tree(2, 3), "3/10", 4),
        (nx.random_labeled_tree(14, seed=3), "1/2", 5),
        (nx.path_graph(12), "1/5", 6),
        (nx.star_graph(9), "3/10", 3),
    ],
)
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_a_tree_is_answered_by_the_dp_and_equals_the_milp(tree, alpha, budget, ties):
    auto = worst_case("SI", alpha=alpha, budget=budget, graph=tree, ties=ties)
    milp = worst_case("SI", alpha=alpha, budget=budget, graph=tree, ties=ties, method="milp", time_limit=60)
    dp = "path-dp" if nx.is_isomorphic(tree, nx.path_graph(len(tree))) else "forest-dp"
    assert auto.method == "exact" and auto.certificate.method == dp and auto.proven
    assert milp.method == "milp" and milp.certificate.method == "milp" and milp.proven
    assert auto.efficiency == milp.efficiency == auto.lower_bound == auto.attack.efficiency


def test_exact_on_a_graph_neither_forest_nor_cycle_is_refused_naming_method():
    with pytest.raises(InvalidInput) as err:
        worst_case("SI", alpha="1/2", budget=2, graph={"family": "grid", "rows": 3, "cols": 3}, method="exact")
    assert err.value.field == "method" and "forests and single unweighted cycles" in str(err.value)


def test_a_binary_tree_the_milp_does_not_prove_in_a_minute_is_exact_at_once():
    wc = worst_case("SI", alpha="3/10", budget=12, graph=nx.balanced_tree(2, 5), time_limit=5)
    assert wc.proven and wc.efficiency == Fraction(53, 62) and wc.certificate.method == "forest-dp"


def test_a_forest_too_large_for_the_limit_gets_the_portfolio_and_a_bound():
    g = parse_graph(nx.random_labeled_tree(3000, seed=1))
    assert forest_fits(g, Fraction(1, 2), 50, 60) and not forest_fits(g, Fraction(3, 10), 1800, 0.01)
    sol = solve_si(g, Fraction(3, 10), 1800, "adversary", time_limit=0.01)
    assert sol.certificate.method == "portfolio" and sol.certificate.lower_bound <= sol.attack.efficiency


def _small_trees(count, seed):
    rng = random.Random(seed)
    return [
        (
            nx.random_labeled_tree(rng.randint(3, 6), seed=rng.randrange(10**6)),
            rng.choice(["0", "3/10", "1/2"]),
            rng.choice(["adversary", "strict"]),
        )
        for _ in range(count)
    ]


@pytest.mark.parametrize("tree, alpha, ties", _small_trees(12, 4))
def test_protection_on_trees_uses_the_dp_and_equals_brute_force(tree, alpha, ties):
    g = parse_graph(tree)
    budget = max(1, g.n // 2)
    truth = protection_values(g, Fraction(alpha), budget, ties)
    for k in range(g.n + 1):
        res = protect(alpha=alpha, budget=budget, graph=tree, protect=k, ties=ties, time_limit=60)
        assert res.status is Status.OPTIMAL and res.efficiency == truth[k], k


@pytest.mark.parametrize("n", range(3, 31))
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_a_cycle_through_the_graph_path_gives_the_finite_ring_values(n, ties):
    from solvers.ring.finite import finite_worst_case

    perm = random.Random(n).sample(range(n), n)
    g = parse_graph(nx.relabel_nodes(nx.cycle_graph(n), {i: f"a{perm[i]}" for i in range(n)}))  # shuffled labels
    for alpha in (Fraction(0), Fraction(3, 10), Fraction(1, 2)):
        for b in range(0, n + 1, max(1, n // 5)):
            sol = solve_si(g, alpha, b, ties, time_limit=10)
            assert sol.certificate.method == "ring-dp" and sol.certificate.status is Status.OPTIMAL
            assert sol.attack.efficiency == finite_worst_case("SI", alpha, b, n, ties).efficiency, (alpha, b)
            assert len(sol.attack.x_adversaries) + len(sol.attack.y_adversaries) <= b


def test_the_forty_ring_through_the_graph_path_is_exact():
    wc = worst_case("SI", alpha="3/10", budget=16, graph={"family": "ring", "n": 40}, time_limit=5)
    assert wc.proven and wc.method == "exact" and wc.certificate.method == "ring-dp"


@pytest.mark.parametrize("alpha", ["0", "3/10"])
@pytest.mark.parametrize(
    "spec",
    [
        {"edges": [[0, 1], [1, 2], [2, 0], [2, 3]], "nodes": list(range(7))},  # agents 4, 5, 6 alone
        {"edges": [[1, 3]], "nodes": [0, 1, 2, 3]},  # at α = 0 the edge alone has no unique maximizer
    ],
)
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_lone_agents_are_set_aside_and_decided_under_strict(ties, spec, alpha):
    """Agents without edges change no welfare; under strict each takes an adversary, unless
    the rest is not attacked at all."""
    from .brute_force import worst_cases

    g = parse_graph(spec)
    truth = worst_cases(g, Fraction(alpha))
    for b in range(g.n + 1):
        wc = worst_case("SI", alpha=alpha, budget=b, graph=spec, ties=ties)
        assert wc.proven and wc.efficiency == truth[ties][b], b


def test_many_lone_agents_cost_nothing():
    spec = {"edges": [[0, 1], [1, 2], [2, 0]], "nodes": list(range(20_000))}
    wc = worst_case("SI", alpha="3/10", budget=3, graph=spec, time_limit=5)
    assert (
        wc.proven
        and wc.efficiency == worst_case("SI", alpha="3/10", budget=3, graph={"family": "ring", "n": 3}).efficiency
    )
