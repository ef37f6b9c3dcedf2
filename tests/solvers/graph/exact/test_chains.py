"""Chains of degree-2 agents folded into the branches' MILP (solvers.graph.exact.chains,
solvers.graph.exact.folded) against brute force."""

import random
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.certificate import Status
from solvers.graph.exact.chains import split_chains
from solvers.graph.exact.milp import solve_graph
from solvers.graph.read.graphs import parse_graph

from .folding import check_milp, spy_on_folds
from ..brute_force import protected_worst_cases, worst_cases

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _chorded_cycle(n: int, rng: random.Random) -> nx.Graph:
    g = nx.cycle_graph(n)
    for _ in range(rng.randint(1, 2)):
        i, j = rng.sample(range(n), 2)
        g.add_edge(i, j)
    return g


def _theta(n: int, rng: random.Random) -> nx.Graph:
    """Two branches joined by three paths (or two cycles sharing an agent)."""
    g = nx.Graph()
    if rng.random() < 0.3:
        nx.add_cycle(g, [0, *range(1, n // 2 + 1)])
        nx.add_cycle(g, [0, *range(n // 2 + 1, n)])
        return g
    inner = list(range(2, n))
    cuts = sorted(rng.choices(range(len(inner) + 1), k=2))  # a path may be one edge
    for path in (inner[: cuts[0]], inner[cuts[0] : cuts[1]], inner[cuts[1] :]):
        nx.add_path(g, [0, *path, 1])
    return g


def _ladder(n: int, rng: random.Random) -> nx.Graph:
    return nx.ladder_graph(n // 2)


def _shape(n: int, rng: random.Random) -> nx.Graph:
    """A 2-core with chains (chorded cycle, theta, figure eight, ladder), sometimes a pendant."""
    build = rng.choice([_chorded_cycle, _theta, _ladder])
    g = build(n - (1 if rng.random() < 0.3 else 0), rng)
    g = nx.convert_node_labels_to_integers(g)
    if g.number_of_nodes() < n:
        g.add_edge(g.number_of_nodes(), rng.randrange(g.number_of_nodes()))
    return g


def _cases(count: int, seed: int):
    rng = random.Random(seed)
    out = []
    for _ in range(count):
        g = _shape(rng.randint(5, 8), rng)
        weight = None
        if rng.random() < 0.3:
            for u, v in g.edges:
                g.edges[u, v]["weight"] = rng.choice(["1", "2", "1/2", "3/2"])
            weight = "weight"
        out.append((parse_graph(g, weight=weight), rng.choice(ALPHAS)))
    return out


@pytest.fixture
def chains_used(monkeypatch):
    """Fails the test unless every MILP built here folded at least one chain."""
    yield from spy_on_folds(monkeypatch, lambda model: bool(model.chains.chain_menus))


@pytest.mark.parametrize("graph, alpha", _cases(30, 11))
def test_chain_folded_graphs_equal_brute_force(graph, alpha, chains_used):
    check_milp(graph, alpha, worst_cases(graph, alpha))


@pytest.mark.slow
@pytest.mark.parametrize("graph, alpha", _cases(120, 12))
def test_more_chain_folded_graphs_equal_brute_force(graph, alpha, chains_used):
    check_milp(graph, alpha, worst_cases(graph, alpha))


@pytest.mark.parametrize("graph, alpha", _cases(8, 13))
def test_chain_folded_graphs_with_protected_agents_equal_brute_force(graph, alpha, chains_used):
    protected = {1, graph.n - 1}
    mask = np.zeros(graph.n, dtype=np.int64)
    mask[list(protected)] = 1
    check_milp(graph, alpha, protected_worst_cases(graph, alpha, protected), protected=mask)


def test_split_chains_finds_branches_and_each_chain_once():
    g = nx.cycle_graph(6)
    g.add_edge(0, 3)
    nx.add_cycle(g, [10, 11, 12])
    branch, chains = split_chains(parse_graph(g))
    labels = parse_graph(g).labels
    assert [labels[i] for i in np.flatnonzero(branch)] == [0, 3, 10]
    found = sorted((labels[c.u], tuple(labels[i] for i in c.interior), labels[c.v]) for c in chains)
    assert found == [(0, (1, 2), 3), (0, (5, 4), 3), (10, (11, 12), 10)]
    assert all(len(c.weights) == len(c.interior) + 1 for c in chains)


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 2])
def test_the_chain_fold_equals_the_plain_formulation_on_larger_graphs(seed):
    rng = random.Random(seed)
    g = nx.cycle_graph(40)
    for _ in range(3):
        g.add_edge(*rng.sample(range(40), 2))
    graph = parse_graph(g)
    for alpha, b in [(Fraction(1, 2), 8), (Fraction(3, 10), 12)]:
        folded = solve_graph(graph, alpha, b, "adversary", time_limit=60)
        plain = solve_graph(graph, alpha, b, "adversary", time_limit=60, strengthen=False)
        assert folded.certificate.status is plain.certificate.status is Status.OPTIMAL
        assert folded.attack.efficiency == plain.attack.efficiency


@pytest.mark.parametrize("n", [3, 4, 5, 7, 10, 13, 17, pytest.param(22, marks=pytest.mark.slow)])
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_a_cycle_folded_as_one_loop_gives_the_finite_ring_values(n, ties, chains_used):
    from solvers.ring.finite import finite_worst_case

    graph = parse_graph(nx.cycle_graph(n))
    for alpha in (Fraction(0), Fraction(3, 10), Fraction(1, 2)):
        for b in range(0, n + 1, max(1, n // 4)):
            sol = solve_graph(graph, alpha, b, ties, time_limit=30)
            assert sol.certificate.status is Status.OPTIMAL, (alpha, b, sol.certificate.message)
            assert sol.attack.efficiency == finite_worst_case("SI", alpha, b, n, ties).efficiency, (alpha, b)


@pytest.mark.parametrize("graph, alpha", _cases(10, 14))
def test_chains_with_large_menus_stay_in_the_milp_and_agree_with_brute_force(graph, alpha, monkeypatch):
    from solvers.graph.exact import folded

    monkeypatch.setattr(folded, "MAX_CHAIN_OPTIONS", 12)  # most chains here have more options
    check_milp(graph, alpha, worst_cases(graph, alpha))
