"""The option master's columns (solvers/graph/dynamic/options.py)."""

from fractions import Fraction

import networkx as nx
import pytest

from solvers.graph.dynamic.levels import move_levels
from solvers.graph.dynamic.options import option_count, option_table
from solvers.graph.read.graphs import parse_graph

GRAPHS = [nx.path_graph(5), nx.star_graph(6), nx.cycle_graph(7), nx.gnm_random_graph(8, 11, seed=2)]


@pytest.mark.parametrize("G", GRAPHS, ids=["P5", "star7", "C7", "G(8,11)"])
@pytest.mark.parametrize("budget", [0, 1, 2, 3])
def test_the_count_equals_the_options_listed(G, budget):
    levels = move_levels(parse_graph(G), Fraction(3, 10))
    for t in (0, 5):
        assert option_count(levels, t, budget) == option_table(levels, t, budget).state.size
