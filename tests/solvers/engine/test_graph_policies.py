"""The frontier DI policy on any graph, compiled for the jump chain (solvers.engine.graph_policies)."""

import itertools
import random
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import simulate
from solvers.engine.graph_policies import frontier_place
from solvers.errors import InvalidInput
from solvers.graph.dynamic.constructed import frontier_policy
from solvers.graph.dynamic.levels import move_levels
from solvers.graph.read.graphs import parse_graph

GRAPH = {"edges": [[0, 1], [1, 2], [2, 3], [3, 0], [0, 2], [3, 4], [4, 5]]}


def _placement(g, alpha: Fraction, budget: int, state: np.ndarray, goal: np.ndarray | None = None) -> np.ndarray:
    """The compiled rule's adversaries in ``state`` (1 = x) aimed at ``goal`` (1 = x; None:
    all-y): 0 none, 1 x, 2 y per agent."""
    indptr, nbrs = g.csr
    kx = np.array([int(state[nbrs[indptr[i] : indptr[i + 1]]].sum()) for i in range(g.n)], np.int64)
    ox, oy = np.zeros(g.n, np.uint8), np.zeros(g.n, np.uint8)
    goal = np.zeros(g.n, np.uint8) if goal is None else goal
    frontier_place(state, kx, indptr.astype(np.int64), alpha.numerator, alpha.denominator, budget, goal, ox, oy)
    assert not (ox & oy).any()
    return ox + 2 * oy


def _graphs(count: int, seed: int):
    rng = random.Random(seed)
    out = []
    for t in range(count):
        n = rng.randint(2, 9)
        g = nx.gnp_random_graph(n, rng.choice([0.3, 0.5, 0.8]), seed=seed * 1000 + t)
        g.add_edge(0, 1)
        out.append((parse_graph(g), Fraction(rng.choice([0, 1, 3, 5, 7]), 10), rng.randint(0, n)))
    return out


@pytest.mark.parametrize("graph, alpha, budget", _graphs(40, 1))
def test_the_compiled_rule_is_the_exact_modules_policy_in_every_state(graph, alpha, budget):
    levels = move_levels(graph, alpha)
    table = frontier_policy(levels, budget).adv[:, 0]
    for s in range(2**graph.n):
        state = (1 - levels.y[s]).astype(np.uint8)
        assert np.array_equal(_placement(graph, alpha, budget, state), table[s]), s
        assert not np.any(table[s] == 1)  # all-y: y-adversaries only


@pytest.mark.parametrize("graph, alpha, budget", _graphs(40, 2))
def test_aimed_at_any_target_the_compiled_rule_is_the_exact_modules_policy(graph, alpha, budget):
    rng = random.Random(graph.n * 31 + budget)
    goal_y = np.array([rng.random() < 0.5 for _ in range(graph.n)])
    levels = move_levels(graph, alpha)
    table = frontier_policy(levels, budget, goal_y).adv[:, 0]
    goal = (~goal_y).astype(np.uint8)  # 1 = x
    for s in range(2**graph.n):
        state = (1 - levels.y[s]).astype(np.uint8)
        assert np.array_equal(_placement(graph, alpha, budget, state, goal), table[s]), s


def _stationary(graph, alpha: Fraction, beta: float, budget: int, goal: np.ndarray | None = None) -> np.ndarray:
    """The law of log-linear learning under the policy, from its transition matrix; states
    indexed by the bits of the agents at y, as ``occupancy``."""
    g = parse_graph(graph)
    n, a = g.n, float(alpha)
    indptr, nbrs = g.csr
    size = 2**n
    T = np.zeros((size, size))
    for code in range(size):
        y = np.array([(code >> i) & 1 for i in range(n)])
        state = (1 - y).astype(np.uint8)
        adv = _placement(g, alpha, budget, state, goal)
        for i in range(n):
            nb = nbrs[indptr[i] : indptr[i + 1]]
            ux = (1 + a) * (int(state[nb].sum()) + (adv[i] == 1))
            uy = float(len(nb) - int(state[nb].sum())) + (adv[i] == 2)
            stay, move = (ux, uy) if state[i] == 1 else (uy, ux)
            flip = 1.0 / (1.0 + np.exp(beta * (stay - move)))
            T[code, code ^ (1 << i)] += flip / n
            T[code, code] += (1 - flip) / n
    vals, vecs = np.linalg.eig(T.T)
    pi = np.real(vecs[:, np.argmin(np.abs(vals - 1))])
    return pi / pi.sum()


def test_the_simulated_chain_follows_the_policys_exact_law():
    alpha, beta, budget = Fraction(3, 10), 1.0, 2
    res = simulate(
        alpha="3/10",
        beta=beta,
        graph=GRAPH,
        policy={"kind": "frontier", "budget": budget},
        steps=4_000_000,
        seed=2,
        initial="random",
        occupancy=True,
    )
    law = np.array(res.occupancy, dtype=float)
    law /= law.sum()
    exact = _stationary(GRAPH, alpha, beta, budget)
    unattacked = _stationary(GRAPH, alpha, beta, 0)
    assert 0.5 * np.abs(law - exact).sum() < 0.02
    assert 0.5 * np.abs(exact - unattacked).sum() > 0.2  # the policy's effect is far above the tolerance
    assert res.time_at_target == pytest.approx(law[-1])  # the target defaults to all-y


def test_aimed_at_a_target_the_simulated_chain_follows_the_policys_exact_law():
    target = "xyyxyx"
    goal = np.array([1 if c == "x" else 0 for c in target], np.uint8)
    policy = {"kind": "frontier", "budget": 2, "target": target}
    res = simulate(
        alpha="3/10", beta=1.0, graph=GRAPH, policy=policy, steps=4_000_000, seed=5, initial="random", occupancy=True
    )
    law = np.array(res.occupancy, dtype=float)
    law /= law.sum()
    exact = _stationary(GRAPH, Fraction(3, 10), 1.0, 2, goal)
    assert 0.5 * np.abs(law - exact).sum() < 0.02
    assert 0.5 * np.abs(exact - _stationary(GRAPH, Fraction(3, 10), 1.0, 2)).sum() > 0.2  # not the all-y policy
    code = sum(1 << i for i, c in enumerate(target) if c == "y")
    assert res.time_at_target == pytest.approx(law[code])


def test_the_frontier_policy_runs_on_a_graph_beyond_exact_reach():
    res = simulate(
        alpha="3/10",
        beta=1,
        graph=nx.random_regular_graph(3, 200, seed=4),
        policy={"kind": "frontier", "budget": 20},
        steps=200_000,
        seed=1,
        initial="all-x",
    )
    plain = simulate(
        alpha="3/10", beta=1, graph=nx.random_regular_graph(3, 200, seed=4), policy={}, steps=200_000, seed=1
    )
    assert res.flips > 0 and res.mean_efficiency < plain.mean_efficiency


@pytest.mark.parametrize(
    "policy, field",
    [
        ({"kind": "frontier"}, "policy.budget"),
        ({"kind": "frontier", "budget": 7}, "policy.budget"),
        ({"kind": "frontier", "budget": 1, "y_adversaries": [0]}, "policy.y_adversaries"),
        ({"kind": "frontier", "budget": 1, "target": "xy"}, "policy.target"),
    ],
)
def test_bad_frontier_policies_are_refused_naming_the_field(policy, field):
    with pytest.raises(InvalidInput) as err:
        simulate(alpha="1/2", beta=1, graph=GRAPH, policy=policy, steps=100)
    assert err.value.field == field


def test_the_frontier_policy_is_refused_on_a_weighted_graph():
    weighted = {"edges": [[0, 1, "2"], [1, 2, "1"]]}
    with pytest.raises(InvalidInput) as err:
        simulate(alpha="1/2", beta=1, graph=weighted, policy={"kind": "frontier", "budget": 1}, steps=100)
    assert err.value.field == "policy.kind"


def test_the_exact_law_helper_is_a_distribution():
    pi = _stationary(GRAPH, Fraction(1, 2), 0.5, 1)
    assert (
        pi.min() >= -1e-12
        and pi.sum() == pytest.approx(1.0)
        and len(pi) == 2 ** len(set(itertools.chain(*GRAPH["edges"])))
    )
