"""The held bound (:mod:`solvers.graph.dynamic.held`): a proven lower bound on the DI worst
case under ``strict`` on any graph, from the target being a strict equilibrium that at most
B defenders hold."""

from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.graph.dynamic.evaluate import state_welfare
from solvers.graph.dynamic.held import held_bound
from solvers.graph.dynamic.levels import move_levels
from solvers.graph.dynamic.search import di_search, impossible
from solvers.graph.read.graphs import parse_graph

from .graphs import random_graph

ALPHAS = [Fraction(0), Fraction(1, 10), Fraction(3, 10), Fraction(1, 2), Fraction(9, 10)]


def _held_targets(graph, alpha: Fraction, budget: int) -> Fraction:
    """The least efficiency of a state the search's quick test leaves under ``strict`` (every
    state listed): 1 when it leaves none."""
    levels = move_levels(graph, alpha)
    welfare = state_welfare(graph, alpha, np.arange(1 << graph.n))
    total = (alpha.numerator + alpha.denominator) * int(graph.edge_weights.sum())
    left = [int(welfare[t]) for t in range(1 << graph.n) if not impossible(levels, t, budget, True)]
    return Fraction(min(left), total) if left else Fraction(1)


@pytest.mark.parametrize("seed", range(240))
def test_the_bound_is_at_most_every_state_that_defenders_can_hold(seed):
    """≤ the least welfare of the states that the quick test (state by state) leaves, so ≤
    the exact DI worst case: random graphs of 2–9 agents, a third weighted, α from 0, every
    budget from 0 to n."""
    rng = np.random.default_rng(seed)
    graph = random_graph(rng, seed, 2, 10)
    alpha = ALPHAS[seed % len(ALPHAS)]
    for budget in range(graph.n + 1):
        bound = held_bound(graph, alpha, budget)
        assert 0 <= bound <= _held_targets(graph, alpha, budget)


@pytest.mark.parametrize("seed", range(12))
def test_the_bound_is_at_most_the_exact_di_worst_case(seed):
    rng = np.random.default_rng(1000 + seed)
    graph = random_graph(rng, seed, 3, 6)
    alpha, budget = ALPHAS[seed % len(ALPHAS)], int(rng.integers(1, 3))
    found = di_search(graph, alpha, budget, ties="strict", time_limit=30)
    assert held_bound(graph, alpha, budget) <= found.lower_bound <= found.efficiency


def test_the_twenty_ring_by_hand():
    """α = 3/10 (scaled: x–x 13, y–y 10, a defender 13 at x, 10 at y), degree 2: undefended, an
    agent at x needs one x neighbour (23·1 ≥ 21) and counts 13, at y two (23·2 ≥ 27), 20: so
    13; defended, at y one neighbour (23 ≥ 17): 10.  12 defenders: (20·13 − 12·3)/(2·260)."""
    ring = parse_graph(nx.cycle_graph(20))
    assert held_bound(ring, Fraction(3, 10), 12) == Fraction(20 * 13 - 12 * 3, 2 * 260) == Fraction(28, 65)
    assert held_bound(ring, Fraction(3, 10), 0) == Fraction(1, 2) * Fraction(13 * 20, 260)


def test_more_defenders_never_raise_the_bound():
    graph = parse_graph(nx.barabasi_albert_graph(300, 2, seed=5))
    values = [held_bound(graph, Fraction(3, 10), b) for b in range(0, 301, 25)]
    assert all(a >= b for a, b in zip(values, values[1:])) and values[-1] >= 0


@pytest.mark.parametrize("budget", range(0, 5))
def test_agents_alone_take_a_defender_first(budget):
    """Two agents alone beside an edge: each needs a defender to be held; with fewer than two
    no state is stable alone (the bound is 1, as the product counts it), else the bound is
    at most the quick test's, state by state."""
    G = nx.Graph([(0, 1)])
    G.add_nodes_from([2, 3])
    graph = parse_graph(G)
    bound = held_bound(graph, Fraction(3, 10), budget)
    assert bound == 1 if budget < 2 else bound <= _held_targets(graph, Fraction(3, 10), budget)
