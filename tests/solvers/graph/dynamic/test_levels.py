"""The reduction behind the DI search (:mod:`solvers.graph.dynamic.levels`): randomizing
never helps an informed adversary, and one attack per state, on the move of a least tree
into the target, suffices.  Checked on random randomized policies by the exact evaluator,
which knows nothing of the reduction."""

from fractions import Fraction

import numpy as np
import pytest

from solvers.graph.dynamic import DIPolicy, evaluate_policy, resistance_table, state_welfare
from solvers.graph.dynamic.cuts import least_tree
from solvers.graph.dynamic.evaluate import state_bits
from solvers.graph.dynamic.policy import state_profile
from solvers.resistance_trees import potentials
from tests.solvers.graph.dynamic.graphs import random_graph

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _randomized_policy(seed: int):
    """A graph of 3–6 agents (a third weighted) and a policy drawing, in every state, from
    a support of 1–3 random placements of at most B adversaries."""
    rng = np.random.default_rng(seed)
    g = random_graph(rng, seed, 3, 7)
    budget = int(rng.integers(1, 4))
    adv = np.zeros((1 << g.n, 3, g.n), np.uint8)
    for s in range(1 << g.n):
        for j in range(int(rng.integers(1, 4))):
            agents = rng.choice(g.n, size=int(rng.integers(0, min(budget, g.n) + 1)), replace=False)
            adv[s, j, agents] = rng.integers(1, 3, size=agents.size)
        adv[s, j + 1 :] = adv[s, 0]
    return g, ALPHAS[seed % len(ALPHAS)], DIPolicy(adv, budget)


def _derandomized(policy: DIPolicy, succ: np.ndarray, t: int) -> DIPolicy:
    """The proof's π': in s ≠ t the agents every placement defends, and an attacker on the
    agent of the tree's move out of s if some placement attacks it; in t the defenders."""
    y = state_bits(policy.n)
    own, other = np.where(y == 1, 2, 1), np.where(y == 1, 1, 2)
    defended = (policy.adv == own[:, None, :]).all(axis=1)
    attacked = (policy.adv == other[:, None, :]).any(axis=1)
    adv = np.where(defended, own, 0).astype(np.uint8)
    for s in np.flatnonzero(succ >= 0):
        i = int(np.log2(s ^ succ[s]))
        if attacked[s, i]:
            adv[s, i] = other[s, i]
    return DIPolicy(adv[:, None, :], policy.budget)


@pytest.mark.parametrize("seed", range(100))
def test_a_deterministic_policy_does_at_least_as_well_as_any_randomized_one(seed):
    g, alpha, policy = _randomized_policy(seed)
    res = resistance_table(g, alpha, policy)
    sp = potentials(res)
    stable = sp.stable_states
    t = int(stable[np.argmin(state_welfare(g, alpha, stable))])
    k = next(c for c, members in enumerate(sp.classes) if t in members)
    weight, succ = least_tree(res, k, list(sp.classes), root=t)
    assert weight == sp.potential[k]
    det = _derandomized(policy, succ, t)
    assert det.deterministic and int(det.adv.astype(bool).sum(axis=2).max()) <= policy.budget
    res_det = resistance_table(g, alpha, det)
    assert (res_det >= res).all()  # only attacks are dropped
    moves = np.flatnonzero(succ >= 0)
    tree_moves = np.log2(moves ^ succ[moves]).astype(int)
    assert (res_det[moves, tree_moves] == res[moves, tree_moves]).all()  # the tree keeps its weight
    before = evaluate_policy(g, alpha, policy, state_profile(t, g.n))
    after = evaluate_policy(g, alpha, det, state_profile(t, g.n))
    assert after.target_stable and after.efficiency <= before.efficiency
    assert after.target_unique or not before.target_unique
