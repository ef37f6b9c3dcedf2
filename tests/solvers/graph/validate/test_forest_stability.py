"""The forest recursion (solvers.graph.validate.forest) against the minimum cut: the same
uniqueness, least-welfare maximizer and greatest-welfare maximizer on random forests."""

from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.graph.read.graphs import parse_graph
from solvers.graph.validate.forest import forest_stability, rooted_arrays
from solvers.graph.validate.mincut import best_maximizer, graph_static_stability, potential_scaled, profile_welfare

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(7, 10)]


def _forest(seed: int):
    rng = np.random.default_rng(seed)
    G = nx.random_labeled_tree(int(rng.integers(2, 40)), seed=seed)
    if seed % 3 == 1:  # a forest: another tree and an agent alone
        G = nx.disjoint_union(G, nx.random_labeled_tree(int(rng.integers(1, 10)), seed=seed + 1))
        G.add_node("alone")
    weight = None
    if seed % 4 == 0:
        for u, v in G.edges:
            G[u][v]["w"] = str(rng.choice(["1", "2", "3/2", "1/3"]))
        weight = "w"
    g = parse_graph(G, weight=weight)
    assign = rng.choice(3, g.n, p=[0.5, 0.2, 0.3])
    return g, (assign == 1).astype(np.int64), (assign == 2).astype(np.int64), ALPHAS[seed % len(ALPHAS)]


@pytest.mark.parametrize("seed", range(150))
def test_the_recursion_equals_the_minimum_cut(seed):
    g, sx, sy, alpha = _forest(seed)
    arrays = rooted_arrays(g)
    st = graph_static_stability(g, alpha, sx, sy)

    def is_maximizer(b):
        return Fraction(potential_scaled(g, b, alpha, sx, sy), alpha.denominator * g.weight_scale) == st.maximum

    eff, unique, b = forest_stability(g, arrays, alpha, sx, sy, "adversary")
    assert unique == st.unique and eff == st.efficiency
    assert profile_welfare(g, b, alpha) == profile_welfare(g, st.worst_profile, alpha) and is_maximizer(b)
    eff, unique, b = forest_stability(g, arrays, alpha, sx, sy, "strict")
    best = best_maximizer(g, alpha, sx, sy)
    want = st.efficiency if st.unique else profile_welfare(g, best, alpha) / ((1 + alpha) * g.total_weight)
    assert eff == want and unique == st.unique and is_maximizer(b)
