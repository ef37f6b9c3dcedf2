"""The DI worst case on 100 random graphs of 3–7 agents (issue 22, proofs in tests: η_DI ≤
η_SI, and the returned policy evaluated again gives η): a third weighted, α from 1/5 to 2/3,
one or two adversaries, both conventions in turn.  A quarter second per search: a search the
limit stops still answers a policy's value, which must be what the policy achieves, and a
proven lower bound below it."""

from fractions import Fraction

import numpy as np
import pytest

from solvers import worst_case
from solvers.graph.dynamic import DIPolicy, evaluate_policy

from .graphs import random_graph

ALPHAS = [Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


@pytest.mark.parametrize("seed", range(100))
def test_di_is_at_most_si_and_its_policy_achieves_what_it_answers(seed):
    rng = np.random.default_rng(1000 + seed)
    g = random_graph(rng, seed, 3, 8)
    alpha, budget, ties = ALPHAS[seed % 4], int(rng.integers(1, 3)), ("adversary", "strict")[seed % 2]
    wc = worst_case("DI", alpha=alpha, budget=budget, graph=g, ties=ties, time_limit=0.25)
    si = worst_case("SI", alpha=alpha, budget=budget, graph=g, ties=ties)
    assert wc.lower_bound <= wc.efficiency <= si.efficiency == wc.dynamic.si_efficiency
    if wc.dynamic.static and wc.efficiency == 1:
        return  # strict with no placement holding a unique state: η = 1, as for SI
    v = evaluate_policy(g, alpha, DIPolicy.from_table(g, wc.dynamic.table, budget), wc.dynamic.profile)
    assert v.target_stable and (ties == "adversary" or v.target_unique)
    assert v.efficiency == wc.efficiency
    assert wc.proven == (wc.lower_bound == wc.efficiency)
