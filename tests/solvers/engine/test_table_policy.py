"""A DI policy given state by state, simulated on a graph (solvers.engine.placed GRAPH_TABLE)."""

from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import simulate, worst_case
from solvers.errors import InvalidInput
from solvers.graph.dynamic.constructed import frontier_policy
from solvers.graph.dynamic.levels import move_levels
from solvers.graph.dynamic.policy import DIPolicy
from solvers.graph.read.graphs import parse_graph
from solvers.graph.simulate.engine import support_shares

RUN = {"alpha": "3/10", "beta": 2, "steps": 30_000, "seed": 5}


def test_support_shares_weigh_each_distinct_placement_once():
    adv = np.zeros((4, 3, 2), np.uint8)
    adv[1] = [[1, 0], [0, 2], [1, 0]]  # two distinct placements, the first repeated
    adv[2] = [[2, 2], [2, 2], [2, 2]]
    shares = support_shares(adv)
    assert np.allclose(shares[0], [[1, 0, 0], [1, 0, 0]])
    assert np.allclose(shares[1], [[0.5, 0.5, 0], [0.5, 0, 0.5]])
    assert np.allclose(shares[2], [[0, 0, 1], [0, 0, 1]])
    assert np.allclose(shares.sum(axis=2), 1)


@pytest.mark.parametrize("budget", [1, 2, 3])
def test_a_table_of_the_frontier_policy_runs_as_the_compiled_frontier_policy(budget):
    """The same policy two ways (the exact module's table, the compiled rule): the same
    flip probabilities, so the same chain step by step under one seed."""
    g = nx.Graph([(0, 1), (1, 2), (2, 3), (3, 0), (0, 2), (3, 4), (4, 5)])
    graph = parse_graph(g)
    table = frontier_policy(move_levels(graph, Fraction(3, 10)), budget).table(graph)
    ours = simulate(graph=g, policy={"table": table, "target": "y" * 6}, initial="all-x", **RUN)
    compiled = simulate(graph=g, policy={"kind": "frontier", "budget": budget}, initial="all-x", **RUN)
    assert ours.flips == compiled.flips > 0
    assert ours.mean_efficiency == compiled.mean_efficiency and ours.time_at_target == compiled.time_at_target


def test_the_di_worst_case_on_a_graph_simulated_at_large_beta_sits_at_its_target():
    """Strict: the target is the only stochastically stable state of the policy found, so
    at large β the chain stays there and its welfare is the worst case's."""
    g = nx.path_graph(4)
    wc = worst_case("DI", alpha="3/10", budget=2, graph=g, ties="strict", time_limit=60)
    assert wc.proven and wc.dynamic is not None
    run = simulate(graph=g, policy=wc, alpha="3/10", beta=12, steps=200_000, seed=2)
    assert run.time_at_target > 0.95
    assert abs(run.mean_efficiency - float(wc.efficiency)) < 0.03


def test_with_ties_the_target_shares_the_time_with_stable_states_of_more_welfare():
    g = nx.path_graph(4)
    wc = worst_case("DI", alpha="3/10", budget=2, graph=g, ties="adversary", time_limit=60)
    run = simulate(graph=g, policy=wc, alpha="3/10", beta=12, steps=200_000, seed=2)
    assert run.time_at_target > 0.02 and run.mean_efficiency > float(wc.efficiency) - 0.02


def test_a_randomized_table_mixes_its_placements():
    """Agent 0 attacked in one placement of two in every state (x-adversary when it plays y,
    y when x): it moves at a rate between never attacked and always attacked."""
    g = nx.path_graph(3)
    graph = parse_graph(g)

    def table(support):
        out = {}
        for s in range(8):
            prof = "".join("y" if (s >> i) & 1 else "x" for i in range(3))
            attack = {"x_adversaries": [0]} if prof[0] == "y" else {"y_adversaries": [0]}
            out[prof] = [attack, {}] if support == "mixed" else ([attack] if support == "always" else [{}])
        return out

    flips = {
        k: simulate(graph=g, policy={"table": table(k)}, initial="all-x", **RUN).flips
        for k in ("never", "mixed", "always")
    }
    assert flips["never"] < flips["mixed"] < flips["always"]
    assert DIPolicy.from_table(graph, table("mixed")).budget == 1


@pytest.mark.parametrize(
    "policy, field",
    [
        ({"table": {"xy": [{}]}}, "policy.table.xy"),
        ({"table": {"xxx": [{"y_adversaries": ["z"]}]}}, "policy.table.xxx[0].y_adversaries[0]"),
        ({"table": {"xxx": [{"y_adversaries": [0, 1]}]}, "budget": 1}, "policy.table.xxx[0]"),
        ({"table": {}, "target": "xx"}, "policy.target"),
        ({"table": {}, "colour": "red"}, "policy.colour"),
    ],
)
def test_bad_tables_are_refused_naming_the_entry(policy, field):
    with pytest.raises(InvalidInput) as err:
        simulate(graph=nx.path_graph(3), policy=policy, **RUN)
    assert err.value.field == field, err.value


def test_a_weighted_graph_is_refused_for_tables():
    g = {"edges": [["a", "b", "2"], ["b", "c", "1"]]}
    with pytest.raises(InvalidInput) as err:
        simulate(graph=g, policy={"table": {"xxx": [{}]}}, **RUN)
    assert err.value.field == "policy.table"
