"""The forest DP's work, counted before it runs (solvers.graph.exact.forest_work)."""

import itertools
from fractions import Fraction

import networkx as nx
import pytest

from solvers.graph.exact.forest_work import forest_cost, pair_count
from solvers.graph.read.graphs import parse_graph


@pytest.mark.parametrize("first1, last1", [(0, 6), (2, 6), (3, 2), (0, 0)])
@pytest.mark.parametrize("first2, last2", [(0, 4), (1, 5), (0, -1)])
@pytest.mark.parametrize("lo, hi", [(0, 20), (3, 7), (8, 8), (-2, 1), (9, 4)])
def test_pair_count_counts_the_pairs_of_the_stretch(first1, last1, first2, last2, lo, hi):
    pairs = itertools.product(range(first1, last1 + 1), range(first2, last2 + 1))
    assert pair_count(first1, last1, first2, last2, lo, hi) == sum(lo <= a + b <= hi for a, b in pairs)


def test_a_budget_near_the_forest_size_counts_fewer_pairs_than_every_row():
    """At B = n − 1 the root needs its last rows only (every agent but one holds an
    adversary), so far fewer pairs than at B = n / 2, where every row can be needed."""
    graph = parse_graph(nx.random_labeled_tree(400, seed=3))
    near = forest_cost(graph, Fraction(3, 10), 399)
    half = forest_cost(graph, Fraction(3, 10), 200)
    assert near.pairs < half.pairs / 2


def test_two_threads_count_the_larger_table_of_a_large_subtree():
    """With two threads an agent of a large subtree counts max, not sum, of its two tables'
    work: never more than with one thread, and less on a tree of hubs."""
    graph = parse_graph(nx.barabasi_albert_graph(2000, 1, seed=3))
    one = forest_cost(graph, Fraction(3, 10), 1200, threads=1)
    two = forest_cost(graph, Fraction(3, 10), 1200, threads=2)
    assert two.pairs < one.pairs and two.columns <= one.columns and two.volume <= one.volume
    assert two.table_bytes == one.table_bytes


def test_the_pace_ends_at_the_budget():
    """The cumulative pace's last entry is the DP's budgeted seconds, and it never falls."""
    from solvers.graph.structure import forest_pace, forest_seconds

    graph = parse_graph(nx.random_labeled_tree(500, seed=8))
    pace = forest_pace(graph, Fraction(3, 10), 300, measure=False)
    assert pace is not None and pace.size == graph.n and (pace[1:] >= pace[:-1]).all()
    assert pace[-1] == pytest.approx(forest_seconds(graph, Fraction(3, 10), 300, measure=False))
    assert forest_pace(parse_graph(nx.cycle_graph(5)), Fraction(3, 10), 2) is None
