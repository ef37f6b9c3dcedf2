"""Pendant trees folded into the 2-core's MILP (solvers.graph.exact.fold) against brute force."""

import random
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.certificate import Status
from solvers.graph.exact.fold import PendantFold, two_core
from solvers.graph.exact.milp import solve_graph
from solvers.graph.read.graphs import parse_graph

from .folding import check_milp, spy_on_folds
from ..brute_force import protected_worst_cases, worst_cases

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _with_pendants(n: int, rng: random.Random) -> nx.Graph:
    """A core (a cycle, or a cycle with a chord) and trees hung from it; sometimes a tree apart."""
    size = rng.randint(3, max(3, n - 2))
    g = nx.cycle_graph(size)
    if size >= 4 and rng.random() < 0.4:
        g.add_edge(0, 2)
    apart = n - size >= 3 and rng.random() < 0.3
    last = n - 2 if apart else n
    for v in range(size, last):
        g.add_edge(v, rng.randrange(v))
    if apart:
        g.add_edge(n - 2, n - 1)
    return g


def _weighted(g: nx.Graph, rng: random.Random) -> nx.Graph:
    for u, v in g.edges:
        g.edges[u, v]["weight"] = rng.choice(["1", "2", "1/2", "3/2"])
    return g


def _cases(count: int, seed: int):
    rng = random.Random(seed)
    out = []
    for _ in range(count):
        g = _with_pendants(rng.randint(5, 8), rng)
        weight = None
        if rng.random() < 0.3:
            g, weight = _weighted(g, rng), "weight"
        out.append((parse_graph(g, weight=weight), rng.choice(ALPHAS)))
    return out


@pytest.fixture
def fold_used(monkeypatch):
    """Fails the test unless every MILP built here was the folded one."""
    yield from spy_on_folds(monkeypatch, lambda model: True)


@pytest.mark.parametrize("graph, alpha", _cases(30, 1))
def test_folded_graphs_equal_brute_force(graph, alpha, fold_used):
    check_milp(graph, alpha, worst_cases(graph, alpha))


@pytest.mark.slow
@pytest.mark.parametrize("graph, alpha", _cases(120, 2))
def test_more_folded_graphs_equal_brute_force(graph, alpha, fold_used):
    check_milp(graph, alpha, worst_cases(graph, alpha))


@pytest.mark.parametrize("graph, alpha", _cases(8, 3))
def test_folded_graphs_with_protected_agents_equal_brute_force(graph, alpha, fold_used):
    protected = {0, graph.n - 1}  # a core agent and a pendant one
    mask = np.zeros(graph.n, dtype=np.int64)
    mask[list(protected)] = 1
    check_milp(graph, alpha, protected_worst_cases(graph, alpha, protected), protected=mask)


def _bushy_core(rng: random.Random) -> nx.Graph:
    """A cycle of 3–4 agents whose agents carry bunches of 2–3 identical leaves (one weight
    per bunch): runs of identical leaves folded at once (solvers.graph.exact.leaf_groups)."""
    core = rng.randint(3, 4)
    g = nx.cycle_graph(core)
    for u, v in g.edges:
        g.edges[u, v]["weight"] = "1"
    nxt = core
    while nxt < 9:
        hub, weight = rng.randrange(core), rng.choice(["1", "2", "1/2"])
        for _ in range(min(rng.randint(2, 3), 9 - nxt)):
            g.add_edge(hub, nxt, weight=weight)
            nxt += 1
    return g


@pytest.mark.parametrize("seed", range(6))
def test_cores_with_bunches_of_leaves_equal_brute_force(seed, fold_used):
    rng = random.Random(seed)
    graph = parse_graph(_bushy_core(rng), weight="weight")
    alpha = rng.choice(ALPHAS)
    check_milp(graph, alpha, worst_cases(graph, alpha))


def test_the_two_core_peels_trees_and_keeps_cycles():
    g = nx.cycle_graph(4)
    g.add_edges_from([(0, 4), (4, 5), (4, 6), (7, 8)])
    assert two_core(parse_graph(g)).tolist() == [True] * 4 + [False] * 5


def test_menus_keep_only_undominated_options():
    g = nx.cycle_graph(5)
    g.add_edges_from([(0, 5), (5, 6), (5, 7), (1, 8)])
    fold = PendantFold(parse_graph(g), Fraction(3, 10), 4, "adversary")
    for menu in fold.menus:
        for o in range(len(menu)):
            same = (menu.action == menu.action[o]) & (np.arange(len(menu)) != o)
            dominated = same & (menu.k <= menu.k[o]) & (menu.gain >= menu.gain[o]) & (menu.welfare <= menu.welfare[o])
            assert not dominated.any()


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_fold_equals_the_plain_formulation_on_larger_graphs(seed):
    rng = random.Random(seed)
    g = nx.random_labeled_tree(30, seed=seed)
    while g.number_of_edges() < 32:
        g.add_edge(*rng.sample(range(30), 2))
    graph = parse_graph(g)
    for alpha, b in [(Fraction(1, 2), 6), (Fraction(3, 10), 9)]:
        folded = solve_graph(graph, alpha, b, "adversary", time_limit=60)
        plain = solve_graph(graph, alpha, b, "adversary", time_limit=60, strengthen=False)
        assert folded.certificate.status is plain.certificate.status is Status.OPTIMAL
        assert folded.attack.efficiency == plain.attack.efficiency
