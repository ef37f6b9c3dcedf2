"""The exact DI search against a second exact method (issue 22, item 2): the compact MILP of
:mod:`tests.solvers.graph.dynamic.compact`, one multicommodity-flow dual per rival.  The cases
are the ones the exhaustive search of ``test_exhaustive.py`` cannot reach: two adversaries on
three agents, and four agents.  ``bench/bench_di_crosscheck.py`` runs a wider grid of four-agent
graphs."""

from fractions import Fraction

import networkx as nx
import pytest

from solvers import worst_case
from solvers.graph.read.graphs import parse_graph

from .compact import worst_di


def _weighted_triangle() -> nx.Graph:
    G = nx.Graph()
    G.add_weighted_edges_from([(0, 1, "2"), (1, 2, "1/2"), (0, 2, "1")], weight="w")
    return G


GRAPHS = {
    "path3": (nx.path_graph(3), None),
    "triangle": (nx.cycle_graph(3), None),
    "weighted triangle": (_weighted_triangle(), "w"),
    "cycle4": (nx.cycle_graph(4), None),
    "K4": (nx.complete_graph(4), None),
    "path4": (nx.path_graph(4), None),
    "paw": (nx.Graph([(0, 1), (1, 2), (2, 0), (2, 3)]), None),
}

# graph, α, budget, randomized, η under "adversary", η under "strict"
CASES = [
    ("path3", "1/2", 2, False, "1/3", "2/3"),
    ("path3", "3/10", 2, True, "5/13", "5/13"),
    ("triangle", "3/10", 2, False, "10/13", "10/13"),
    ("weighted triangle", "1/2", 2, True, "2/3", "2/3"),
    ("cycle4", "1/2", 1, False, "2/3", "1"),
    ("cycle4", "1/2", 1, True, "2/3", "1"),
    ("cycle4", "3/10", 1, False, "10/13", "10/13"),
    ("K4", "3/10", 1, False, "10/13", "10/13"),
    ("K4", "1/2", 2, False, "1", "1"),
    ("path4", "9/10", 1, True, "10/19", "10/19"),
    ("paw", "1/2", 1, False, "1/2", "2/3"),
]


@pytest.mark.parametrize(("name", "alpha", "budget", "randomized", "adversary", "strict"), CASES)
def test_the_search_equals_the_compact_milp(name, alpha, budget, randomized, adversary, strict):
    G, weight = GRAPHS[name]
    alpha = Fraction(alpha)
    expected = {"adversary": Fraction(adversary), "strict": Fraction(strict)}
    assert worst_di(parse_graph(G, weight=weight), alpha, budget, randomized) == expected
    options = dict(alpha=alpha, budget=budget, graph=G, weight=weight, randomized=randomized, time_limit=60)
    for ties, eta in expected.items():
        wc = worst_case("DI", ties=ties, **options)
        assert wc.proven and wc.efficiency == eta, ties
