"""DU on a graph by simulation: random y-adversaries re-drawn at every step on the graph's
jump chain are the ring's random-uninformed policy, run for run; and the input checks."""

import networkx as nx
import pytest

from solvers import InvalidInput, simulate
from solvers.ring.policies import Policy


@pytest.mark.parametrize("static", [(), (0, 5), (0, 1, 2)])
@pytest.mark.parametrize("beta", [1, 4])
@pytest.mark.parametrize("count", [1, 2])
def test_random_adversaries_on_a_cycle_are_the_rings_random_policy(static, beta, count):
    n = 12
    on_graph = simulate(
        alpha="1/5",
        beta=beta,
        graph=nx.cycle_graph(n),
        policy={"y_adversaries": list(static), "random_adversaries": count},
        steps=100_000,
        replicas=2,
        initial="all-x",
        seed=3,
    )
    ring = Policy("random-uninformed", n, (), static, budget=len(static) + count, random_count=count)
    on_ring = simulate(alpha="1/5", beta=beta, n=n, policy=ring, steps=100_000, replicas=2, initial="all-x", seed=3)
    assert on_graph.flips == on_ring.flips and on_graph.mean_efficiency == on_ring.mean_efficiency


def test_a_random_adversary_moves_the_chain():
    """Off the ring: with one random adversary the all-x start is left (β = 1), without none is drawn."""
    G = nx.petersen_graph()
    base = dict(alpha="1/5", beta=1, graph=G, steps=50_000, initial="all-x", seed=1)
    with_one = simulate(policy={"y_adversaries": [0], "random_adversaries": 1}, **base)
    without = simulate(policy={"y_adversaries": [0]}, **base)
    assert with_one.mean_efficiency < without.mean_efficiency < 1


@pytest.mark.parametrize(
    ("graph", "policy", "extra", "field"),
    [
        (nx.path_graph(5), {"random_adversaries": 6}, {}, "random_adversaries"),
        (nx.path_graph(5), {"random_adversaries": -1}, {}, "random_adversaries"),
        (nx.path_graph(5), {"y_adversaries": [0, 1, 2, 3], "random_adversaries": 2}, {}, "random_adversaries"),
        (nx.path_graph(5), {"random_adversaries": 1}, {"lanes": 4}, "random_adversaries"),
        (nx.path_graph(5), {"random": 1}, {}, "policy.random"),
    ],
)
def test_bad_random_adversaries_are_named(graph, policy, extra, field):
    with pytest.raises(InvalidInput) as err:
        simulate(alpha="1/5", beta=1, graph=graph, policy=policy, steps=100, **extra)
    assert err.value.field == field


def test_random_adversaries_need_an_unweighted_graph():
    G = nx.path_graph(4)
    nx.set_edge_attributes(G, 2, "w")
    with pytest.raises(InvalidInput) as err:
        simulate(alpha="1/5", beta=1, graph=G, weight="w", policy={"random_adversaries": 1}, steps=100)
    assert err.value.field == "random_adversaries"
