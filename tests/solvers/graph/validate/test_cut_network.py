"""One graph's cut network re-solved per placement (solvers.graph.validate.cut_network)."""

import random
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.graph.read.graphs import parse_graph
from solvers.graph.validate.cut_network import CutNetwork
from solvers.graph.validate.mincut import graph_static_stability

WEIGHTS = ["1", "2", "1/2", "3/2"]


def _graph(rng: random.Random, t: int):
    n = rng.randint(2, 40)
    kind = rng.choice(["gnp", "tree", "cycle", "grid", "weighted"])
    if kind == "tree":
        return parse_graph(nx.random_labeled_tree(n, seed=t))
    if kind == "cycle":
        return parse_graph(nx.cycle_graph(max(n, 3)))
    if kind == "grid":
        return parse_graph(nx.grid_2d_graph(rng.randint(1, 6), rng.randint(2, 6)))
    g = nx.gnp_random_graph(n, rng.choice([0.1, 0.3, 0.6]), seed=t)
    g.add_edge(0, 1)
    if kind == "weighted":
        return parse_graph({"edges": [[u, v, rng.choice(WEIGHTS)] for u, v in g.edges()]})
    return parse_graph(g)


@pytest.mark.parametrize("seed", range(8))
def test_the_unique_maximizer_is_the_min_cut_ones(seed):
    rng = random.Random(seed)
    found = {True: 0, False: 0}
    for t in range(25):
        g = _graph(rng, 100 * seed + t)
        alpha = Fraction(rng.choice([0, 1, 3, 5, 9]), 10)
        net = CutNetwork(g, alpha)
        for _ in range(6):
            assign = [rng.choice([0, 0, 1, 2]) for _ in range(g.n)]
            sx = np.array([a == 1 for a in assign], np.int64)
            sy = np.array([a == 2 for a in assign], np.int64)
            st = graph_static_stability(g, alpha, sx, sy)
            b = net.unique_maximizer(sx, sy)
            assert (b is not None) == st.unique
            if b is not None:
                assert np.array_equal(b, st.worst_profile)
            found[st.unique] += 1
    assert found[True] and found[False]  # both cases met


@pytest.mark.parametrize("seed", range(4))
def test_the_compiled_flow_is_scipys_maximum_flow(seed):
    from solvers.graph.validate.cut_network import _dinic
    from solvers.graph.validate.mincut import _max_flow, _network, _unary

    rng = random.Random(50 + seed)
    for t in range(25):
        g = _graph(rng, 1000 + 100 * seed + t)
        alpha = Fraction(rng.choice([0, 1, 3, 5, 9]), 10)
        sx = np.array([rng.random() < 0.2 for _ in range(g.n)], np.int64)
        sy = np.array([rng.random() < 0.3 for _ in range(g.n)], np.int64) * (1 - sx)
        d1, d0 = _unary(g, alpha, sx, sy)
        want, _ = _max_flow(_network(g, alpha, d1 - d0), g.n)
        net = CutNetwork(g, alpha)
        delta = d1 - d0
        caps = net.base.copy()
        caps[net.to_agent], caps[net.from_agent] = np.where(delta < 0, -delta, 0), np.where(delta > 0, delta, 0)
        residual = caps[net.slot]
        assert _dinic(net.indptr, net.indices, net.rev, residual, g.n, g.n + 1) == want
        assert residual.min() >= 0
