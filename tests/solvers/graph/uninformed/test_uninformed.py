"""SU and DU on a graph (issue 22, item 5): the law of η over the uninformed adversary's draws.

SU against brute force (every placement × every profile) on small random graphs, both tie
rules; DU against the ring's own resistance trees for the same random policy; both against
Theorems 2.1 and 2.2 on k-rings; seeds, limits and input errors."""

import itertools
import math
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import InvalidInput, uninformed
from solvers.graph.read.graphs import parse_graph
from solvers.graph.uninformed.static import placements
from solvers.ring.closed_form import su_efficiency
from solvers.ring.policies import Policy
from solvers.ring.resistance import dynamic_stability
from tests.solvers.graph.brute_force import scaled_potentials

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _small_graph(seed: int):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, 9))
    G = nx.gnm_random_graph(n, int(rng.integers(n - 1, min(2 * n, n * (n - 1) // 2) + 1)), seed=seed)
    if seed % 4 == 0:
        for u, v in G.edges:
            G[u][v]["w"] = str(rng.choice(["1", "2", "3/2", "1/2"]))
    return G, "w" if seed % 4 == 0 else None, int(rng.integers(0, n + 1)), ALPHAS[seed % len(ALPHAS)]


def _brute_su(g, alpha: Fraction, budget: int, ties: str) -> list[Fraction]:
    """η of every B-subset of y-adversaries: least (adversary) or greatest (strict) welfare
    over the maximizers of φ."""
    total = (alpha.numerator + alpha.denominator) * int(g.edge_weights.sum())
    out = []
    for agents in itertools.combinations(range(g.n), budget):
        sy = np.zeros(g.n, np.int64)
        sy[list(agents)] = 1
        phi, welfare = scaled_potentials(g, alpha, np.zeros(g.n, np.int64), sy)
        top = welfare[phi == phi.max()]
        out.append(Fraction(int(top.max() if ties == "strict" else top.min()), total))
    return sorted(out)


@pytest.mark.parametrize("ties", ["adversary", "strict"])
@pytest.mark.parametrize("seed", range(100))
def test_su_enumerates_every_placement_as_brute_force_does(seed, ties):
    G, weight, budget, alpha = _small_graph(seed)
    r = uninformed("SU", alpha=alpha, graph=G, budget=budget, ties=ties, samples=100, weight=weight)
    g = parse_graph(G, weight=weight)
    truth = _brute_su(g, alpha, budget, ties)
    law = r.law
    assert r.complete and law.exhaustive and law.draws == len(truth) == math.comb(g.n, budget)
    assert law.mean == sum(truth, Fraction(0)) / len(truth) and law.interval == (float(law.mean),) * 2
    assert law.worst.efficiency == truth[0] and law.best.efficiency == truth[-1]
    assert dict(law.quantiles)[Fraction(1, 2)] == truth[math.ceil(len(truth) / 2) - 1]
    assert r.method == "min-cut" and r.budget == budget


@pytest.mark.parametrize("seed", range(30))
def test_random_draws_are_seeded_subsets_of_the_placements(seed):
    G, weight, _, alpha = _small_graph(seed)
    n = G.number_of_nodes()
    budget = n // 2
    a = uninformed("SU", alpha=alpha, graph=G, budget=budget, samples=5, seed=seed, weight=weight)
    b = uninformed("SU", alpha=alpha, graph=G, budget=budget, samples=5, seed=seed, weight=weight)
    assert a.law == b.law
    if math.comb(n, budget) > 5:
        truth = set(_brute_su(parse_graph(G, weight=weight), alpha, budget, "adversary"))
        assert not a.law.exhaustive and a.law.draws == 5
        assert {a.law.worst.efficiency, a.law.best.efficiency} <= truth
        lo, hi = a.law.interval
        assert lo <= float(a.law.mean) <= hi
    sets, _ = placements(n, budget, 5, seed)
    assert all(len(set(s.tolist())) == budget for s in sets)


@pytest.mark.parametrize("k", [1, 2])
@pytest.mark.parametrize("n", [9, 11])
@pytest.mark.parametrize("alpha", [Fraction(1, 10), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2)])
def test_no_placement_on_a_k_ring_beats_theorem_2_1(k, n, alpha):
    """Theorem 2.1's value is the best case over allocations for the network: no placement
    of the finite ring does better, and where the theorem says no damage, none is done."""
    G = nx.circulant_graph(n, list(range(1, k + 1)))
    for budget in range(0, n + 1, 3):
        law = uninformed("SU", alpha=alpha, graph=G, budget=budget, samples=10**5).law
        assert law.exhaustive and law.best.efficiency <= su_efficiency(alpha, Fraction(budget, n), k)
        if budget == 0:
            assert law.worst.efficiency == 1


@pytest.mark.parametrize("alpha", [Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(3, 5)])
@pytest.mark.parametrize("n", [6, 8, 10])
@pytest.mark.parametrize("budget", [1, 2, 3])
def test_du_equals_the_rings_own_resistance_trees(alpha, n, budget):
    """Every draw of the static set T: the graph's DU equals the ring's random-uninformed
    policy with the same T, evaluated by the ring's resistance tables."""
    G = nx.cycle_graph(n)
    r = uninformed("DU", alpha=alpha, graph=G, budget=budget, samples=100)
    assert r.law.exhaustive and r.law.draws == math.comb(n, budget - 1) and r.method == "resistance-trees"
    values = []
    for T in itertools.combinations(range(n), budget - 1):
        v = dynamic_stability(alpha, "y" * n, Policy("random-uninformed", n, (), T, budget=budget, random_count=1))
        values.append(v.efficiency)
    assert r.law.worst.efficiency == min(values) and r.law.best.efficiency == max(values)
    assert r.law.mean == sum(values, Fraction(0)) / len(values)


@pytest.mark.parametrize("k", [1, 2])
@pytest.mark.parametrize("alpha", [Fraction(1, 10), Fraction(1, 5)])
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_du_holds_all_y_on_k_rings_as_theorem_2_2_says(k, alpha, ties):
    """α < 1/(2k): one random adversary stabilizes all-y whatever the budget, η = 1/(1+α)."""
    for n in (8, 10):
        G = nx.circulant_graph(n, list(range(1, k + 1)))
        for budget in (1, 2, 4):
            law = uninformed("DU", alpha=alpha, graph=G, budget=budget, ties=ties, samples=200).law
            assert law.worst.efficiency == law.best.efficiency == 1 / (1 + alpha)
            assert law.worst.profile == "y" * n and law.unique_share == 1


def test_a_time_limit_stops_the_draws_and_says_so():
    G = nx.random_labeled_tree(400, seed=3)
    r = uninformed("SU", alpha="3/10", graph=G, gamma="3/5", samples=10**5, time_limit=0.2)
    assert not r.complete and 1 <= r.law.draws < 10**5 and "time limit" in r.note


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        (dict(model="SI"), "model"),
        (dict(samples=0), "samples"),
        (dict(samples=True), "samples"),
        (dict(confidence=1), "confidence"),
        (dict(confidence="nine"), "confidence"),
        (dict(time_limit=0), "time_limit"),
        (dict(seed=-1), "seed"),
        (dict(budget=9), "budget"),
        (dict(model="DU", graph=nx.path_graph(17), budget=2), "graph"),
    ],
)
def test_bad_input_names_its_field(kwargs, field):
    args = dict(model="SU", alpha="1/2", graph=nx.path_graph(8), budget=2) | kwargs
    with pytest.raises(InvalidInput) as err:
        uninformed(args.pop("model"), **args)
    assert err.value.field == field


@pytest.mark.parametrize("n", [1, 5, 12, 30])
def test_counting_placements_stops_early_and_agrees_with_the_binomial(n):
    from solvers.graph.uninformed.static import subsets_at_most

    for size in range(n + 1):
        for limit in (0, 1, 7, 100, 10**6):
            assert subsets_at_most(n, size, limit) == (math.comb(n, size) <= limit)
    assert not subsets_at_most(10**6, 5 * 10**5, 10**5)  # answered without the 300 000-digit binomial


@pytest.mark.parametrize("ties", ["adversary", "strict"])
@pytest.mark.parametrize("seed", range(6))
def test_on_a_forest_the_recursion_gives_the_law_the_cut_gives(seed, ties, monkeypatch):
    import solvers.graph.uninformed.static as static

    G = nx.random_labeled_tree(60, seed=seed)
    kwargs = dict(alpha=ALPHAS[seed % len(ALPHAS)], graph=G, budget=10 + 7 * seed, ties=ties, samples=40, seed=seed)
    fast = uninformed("SU", **kwargs).law
    monkeypatch.setattr(static, "is_forest", lambda graph: False)
    slow = uninformed("SU", **kwargs).law
    assert (fast.mean, fast.quantiles, fast.unique_share) == (slow.mean, slow.quantiles, slow.unique_share)
    for a, b in ((fast.worst, slow.worst), (fast.best, slow.best)):  # the same draws (a tied profile may differ)
        assert (a.y_adversaries, a.efficiency, a.unique) == (b.y_adversaries, b.efficiency, b.unique)
