"""The policy on a tree into the target (solvers/graph/dynamic/tree_policy.py): within the
budget and the reduced form, and it holds targets the frontier policy does not."""

from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.graph.dynamic.constructed import frontier_policy
from solvers.graph.dynamic.evaluate import evaluate_policy, state_welfare
from solvers.graph.dynamic.levels import move_levels
from solvers.graph.dynamic.search import di_search
from solvers.graph.dynamic.starts import aimed_policy
from solvers.graph.dynamic.tree_policy import attacked_tree, tree_policy
from solvers.graph.read.graphs import parse_graph

from .graphs import random_graph

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _instance(seed: int):
    rng = np.random.default_rng(700 + seed)
    g = random_graph(rng, seed, 3, 7)
    alpha, budget = ALPHAS[seed % len(ALPHAS)], seed % 3
    levels = move_levels(g, alpha)
    return g, alpha, budget, levels, int(rng.integers(1 << g.n))


@pytest.mark.parametrize("seed", range(20))
def test_the_policy_keeps_the_budget_and_the_reduced_form(seed):
    """In s ≠ t at most one attack, on the tree's move and only where it lowers it; the
    defenders on raisable moves off the tree's move; at most B adversaries, and as many as
    the raisable moves allow; in t defenders only."""
    _, _, budget, levels, t = _instance(seed)
    succ = attacked_tree(levels, t)
    defend, attack = tree_policy(levels, t, budget, succ)
    size, n = levels.zero.shape
    raisable = levels.plus > levels.zero
    assert succ[t] == -1 and not attack[t].any()
    assert (~defend | raisable).all()
    for s in range(size):
        if s != t:
            i = int(succ[s] ^ s).bit_length() - 1
            assert succ[s] ^ s == 1 << i
            assert attack[s].sum() == (budget > 0 and levels.minus[s, i] < levels.zero[s, i])
            assert not attack[s, np.arange(n) != i].any() and not defend[s, i]
        free = raisable[s].sum() - (s != t and raisable[s, int(succ[s] ^ s).bit_length() - 1])
        assert defend[s].sum() == min(budget - attack[s].sum(), free)


G12 = nx.gnm_random_graph(8, 13, seed=12)  # the benchmark's random graph of seed 12


def test_the_attacked_tree_holds_a_target_the_frontier_policy_does_not():
    """G(8, 13) of seed 12, α = 3/10, two adversaries, ``strict``: the target yyyyxyyy
    (η = 120/169) is held by the policy on its attacked least tree, not by the frontier
    policy, so the search proves it without a master solve (it took 20 before)."""
    g, alpha = parse_graph(G12), Fraction(3, 10)
    levels = move_levels(g, alpha)
    t = sum(1 << i for i, a in enumerate("yyyyxyyy") if a == "y")
    total = (alpha.numerator + alpha.denominator) * int(g.edge_weights.sum())
    eta = Fraction(int(state_welfare(g, alpha, np.array([t]))[0]), total)
    assert eta == Fraction(120, 169)
    frontier = evaluate_policy(g, alpha, frontier_policy(levels, 2, levels.y[t].astype(bool)), "yyyyxyyy")
    assert not (frontier.target_stable and frontier.target_unique)
    policy = aimed_policy(g, alpha, levels, 2, t, eta, "strict")
    assert policy is not None
    v = evaluate_policy(g, alpha, policy, "yyyyxyyy")
    assert v.target_unique and v.efficiency == eta
    found = di_search(g, alpha, 2, ties="strict", time_limit=60)
    assert (found.efficiency, found.proven, found.cut_rounds, found.profile) == (eta, True, 0, "yyyyxyyy")
