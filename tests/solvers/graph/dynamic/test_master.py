"""The master's bounds on a cut's terms (solvers/graph/dynamic/master.py)."""

from fractions import Fraction

import numpy as np
import pytest

from solvers.graph.dynamic.cuts import least_tree
from solvers.graph.dynamic.levels import move_levels
from solvers.graph.dynamic.bounds import move_caps
from solvers.graph.dynamic.master import ranked_moves
from solvers.resistance_trees import recurrent_classes

from .graphs import random_graph


def _policy(rng, levels, budget: int) -> np.ndarray:
    """Resistances of a random policy of budget B: per state up to B agents, each
    defended or attacked."""
    size, n = levels.zero.shape
    res = levels.zero.copy()
    for s in range(size):
        for i in rng.permutation(n)[: int(rng.integers(0, budget + 1))]:
            res[s, i] = levels.plus[s, i] if rng.random() < 0.5 else levels.minus[s, i]
    return res


@pytest.mark.parametrize("seed", range(30))
def test_no_policy_of_the_budget_lifts_a_states_least_move_past_its_cap(seed):
    """min_{e ∈ A_s} w_e ≤ c_s for 20 random policies of budget B on a random graph, A_s
    from the ranking of a least tree under random resistances."""
    rng = np.random.default_rng(seed)
    g = random_graph(rng, seed, 2, 7)
    levels = move_levels(g, Fraction(int(rng.integers(0, 5)), 4))
    budget = int(rng.integers(1, 3))
    shuffled = rng.integers(0, 5, levels.zero.shape)
    classes = recurrent_classes(shuffled)
    allowed = ranked_moves(least_tree(shuffled, int(rng.integers(len(classes))), classes)[1])
    states = np.flatnonzero(allowed.any(axis=1))
    cap = move_caps(levels.plus[states], levels.zero[states], allowed[states], budget)
    for _ in range(20):
        res = _policy(rng, levels, budget)
        least = np.where(allowed[states], res[states], np.iinfo(np.int64).max).min(axis=1)
        assert (least <= cap).all()


def test_a_cap_is_the_least_raised_move_or_the_next_unraised_one():
    """By hand: r⁰ = (1, 2, 5), r⁺ = (4, 3, 9) over A_s of three moves; B = 1: min(3, 2);
    B = 2: min(3, 5); B = 3: 3 (every move may be raised)."""
    plus, zero, allowed = np.array([[4, 3, 9]]), np.array([[1, 2, 5]]), np.ones((1, 3), bool)
    assert [int(move_caps(plus, zero, allowed, b)[0]) for b in (1, 2, 3)] == [2, 3, 3]
