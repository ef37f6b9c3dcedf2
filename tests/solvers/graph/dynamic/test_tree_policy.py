"""The policies on a tree into the target (solvers/graph/dynamic/tree_policy.py): within the
budget and the reduced form, judged as the exact evaluation judges them, and holding
targets the frontier policy does not."""

from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.graph.dynamic.constructed import frontier_policy
from solvers.graph.dynamic.evaluate import evaluate_policy, state_welfare
from solvers.graph.dynamic.levels import move_levels, policy_from_levels
from solvers.graph.dynamic.policy import state_profile
from solvers.graph.dynamic.search import di_search
from solvers.graph.dynamic.starts import aimed_policy
from solvers.graph.dynamic.tree_policy import attacked_tree, learned_policy, tree_policy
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


@pytest.mark.parametrize("seed", range(24))
def test_a_learned_policy_holds_its_target_by_the_exact_evaluation(seed):
    """Every policy :func:`learned_policy` returns (random graphs of 3–6 agents, every
    target, both surcharges, both tie rules) holds t when judged from scratch; and some
    do (the test would pass vacuously otherwise)."""
    g, alpha, budget, levels, _ = _instance(seed)
    held = 0
    for t in range(1 << g.n):
        for surcharge in (0, 1):
            succ = attacked_tree(levels, t, surcharge)
            for strict in (False, True):
                found = learned_policy(levels, t, budget, succ, strict, 3)
                if found is None:
                    continue
                v = evaluate_policy(g, alpha, policy_from_levels(levels, *found, budget), state_profile(t, g.n))
                assert v.target_stable and (v.target_unique or not strict)
                held += 1
    assert held >= 1


G12 = nx.gnm_random_graph(8, 13, seed=12)  # the benchmark's random graphs of seeds 12, 13 and 1
G13 = nx.gnm_random_graph(8, 15, seed=13)
G1 = nx.gnm_random_graph(8, 11, seed=1)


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


def test_learned_defenders_hold_a_target_the_plain_tree_policy_does_not():
    """G(8, 15) of seed 13, α = 3/10, two adversaries, ``strict``: the target xyyyyyyy
    (η = 28/39, the answer) is held neither by the frontier policy nor by the plain policy
    on its tree (surcharge 1), and is once the defenders are learned; the masters had taken
    26 s to find a policy."""
    g, alpha = parse_graph(G13), Fraction(3, 10)
    levels = move_levels(g, alpha)
    t = sum(1 << i for i, a in enumerate("xyyyyyyy") if a == "y")
    succ = attacked_tree(levels, t, 1)
    plain = evaluate_policy(g, alpha, policy_from_levels(levels, *tree_policy(levels, t, 2, succ), 2), "xyyyyyyy")
    assert not (plain.target_stable and plain.target_unique)
    assert learned_policy(levels, t, 2, succ, True, 0) is None
    found = learned_policy(levels, t, 2, succ, True, 20)
    assert found is not None
    v = evaluate_policy(g, alpha, policy_from_levels(levels, *found, 2), "xyyyyyyy")
    assert v.target_unique and v.efficiency == Fraction(28, 39)
    result = di_search(g, alpha, 2, ties="strict", time_limit=60)
    assert (result.efficiency, result.proven, result.cut_rounds) == (Fraction(28, 39), True, 0)


def test_an_interval_closes_when_a_learned_policy_holds_the_first_target_left():
    """G(8, 11) of seed 1 (α = 3/10, two adversaries, ``strict``) was [9/13, 10/13] after
    60 s: a learned policy holds its first target left, xyyyyyxx, so 9/13 is proven."""
    g = parse_graph(G1)
    result = di_search(g, Fraction(3, 10), 2, ties="strict", time_limit=60)
    assert (result.efficiency, result.proven, result.profile) == (Fraction(9, 13), True, "xyyyyyxx")
