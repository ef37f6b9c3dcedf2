"""The exact stationary law at a finite β: the engine's long runs agree with it, it tends to
the potential maximizer as β grows, and it shows the DU finding (docs/uninformed.md): at
every β a simulation can reach, the random adversary of Theorem 2.2 does far less than its
β → ∞ value."""

from fractions import Fraction

import networkx as nx
import pytest

from solvers import InvalidInput, simulate, validate
from solvers.graph.read.graphs import parse_graph
from solvers.graph.simulate.stationary import stationary_law
from solvers.graph.uninformed.api import uninformed


@pytest.mark.parametrize(
    ("graph", "policy", "alpha", "beta"),
    [
        (nx.path_graph(6), {"y_adversaries": [0], "random_adversaries": 1}, "1/5", 2),
        (nx.cycle_graph(8), {"y_adversaries": [6], "random_adversaries": 1}, "3/10", 4),
        (nx.star_graph(5), {"y_adversaries": [1, 2]}, "1/2", 3),
        (nx.complete_graph(4), {"x_adversaries": [0], "y_adversaries": [1, 2]}, "1/4", 1),
    ],
    ids=["path6-DU", "ring8-DU", "star6-static", "K4-static"],
)
def test_the_engine_agrees_with_the_exact_stationary_mean(graph, policy, alpha, beta):
    law = stationary_law(
        parse_graph(graph),
        Fraction(alpha),
        beta,
        x_static=policy.get("x_adversaries", ()),
        y_static=policy["y_adversaries"],
        random_count=policy.get("random_adversaries", 0),
    )
    run = simulate(
        alpha=alpha, beta=beta, graph=graph, policy=policy, steps=10**6, replicas=8, seed=5, initial="random"
    )
    assert abs(law.probabilities.sum() - 1) < 1e-12
    assert abs(run.mean_efficiency - law.mean_efficiency) < 4 * run.stderr + 2e-3


def test_as_beta_grows_the_law_concentrates_on_the_potential_maximizer():
    G = nx.path_graph(7)
    policy = {"x_adversaries": [6], "y_adversaries": [0, 2]}
    v = validate(alpha="3/10", profile="yyyxxxx", policy=policy, graph=G)
    assert v.target_unique and v.efficiency == Fraction(59, 78)
    law = stationary_law(parse_graph(G), Fraction(3, 10), 200, x_static=[6], y_static=[0, 2])
    assert abs(law.mean_efficiency - 59 / 78) < 1e-6
    assert law.probabilities[0b0000111] > 1 - 1e-6  # agents 0, 1, 2 at y


def test_the_random_adversary_of_theorem_2_2_needs_a_beta_no_simulation_mixes_at():
    """8-ring, α = 3/10, T = {6} and one random adversary: the stochastically stable state is
    all-y (10/13, resistance trees, every T), but the stationary mean is above 0.99 at β = 8
    and 12 (all-x holds 97 % of the time) and reaches 10/13 only past β = 40."""
    G = nx.cycle_graph(8)
    assert uninformed("DU", alpha="3/10", budget=2, graph=G).law.mean == Fraction(10, 13)
    g = parse_graph(G)
    means = {
        b: stationary_law(g, Fraction(3, 10), b, y_static=[6], random_count=1).mean_efficiency for b in (8, 12, 60)
    }
    assert means[8] > 0.99 and means[12] > 0.99
    assert abs(means[60] - 10 / 13) < 1e-4


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        (dict(graph=nx.cycle_graph(11)), "graph"),
        (dict(beta=0), "beta"),
        (dict(x_static=[1], y_static=[1]), "y_static"),
    ],
)
def test_bad_input_is_named(kwargs, field):
    base = dict(graph=nx.cycle_graph(4), beta=2.0)
    args = {**base, **kwargs}
    with pytest.raises(InvalidInput, match=f"^{field}: "):
        stationary_law(parse_graph(args.pop("graph")), Fraction(1, 2), args.pop("beta"), random_count=0, **args)
