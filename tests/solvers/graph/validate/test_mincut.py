"""Min-cut validation (solvers.graph.validate.mincut) against brute force and the ring DP."""

from fractions import Fraction

import networkx as nx
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solvers.graph.read.graphs import parse_graph
from solvers.graph.validate.mincut import graph_static_stability, potential_scaled
from solvers.ring.stability import static_stability

from ..brute_force import profiles, scaled_potentials

rationals = st.builds(lambda q, p: Fraction(p % q, q), st.integers(1, 12), st.integers(0, 11))


@st.composite
def small_cases(draw):
    n = draw(st.integers(2, 8))
    g = nx.gnp_random_graph(n, draw(st.floats(0.2, 0.9)), seed=draw(st.integers(0, 10**6)))
    if g.number_of_edges() == 0:
        g.add_edge(0, 1)
    assign = draw(st.lists(st.integers(0, 2), min_size=n, max_size=n))
    return parse_graph(g), draw(rationals), assign


@settings(max_examples=400, deadline=None)
@given(small_cases())
def test_min_cut_equals_brute_force(case):
    graph, alpha, assign = case
    sx = np.array([a == 1 for a in assign], dtype=np.int64)
    sy = np.array([a == 2 for a in assign], dtype=np.int64)
    st_ = graph_static_stability(graph, alpha, sx, sy)
    phi, welfare = scaled_potentials(graph, alpha, sx, sy)
    q = alpha.denominator
    top = np.flatnonzero(phi == phi.max())
    assert st_.maximum == Fraction(int(phi.max()), q)
    assert st_.unique == (top.size == 1)
    assert st_.maximizers in (None, top.size)
    assert st_.efficiency == Fraction(int(welfare[top].min()), q) / ((1 + alpha) * graph.m)
    assert potential_scaled(graph, st_.worst_profile, alpha, sx, sy) == phi.max()
    forced_x = np.all(profiles(graph.n)[top] == 1, axis=0)
    forced_y = np.all(profiles(graph.n)[top] == 0, axis=0)
    assert (st_.forced_x == forced_x).all() and (st_.forced_y == forced_y).all()


@pytest.mark.parametrize("alpha", [Fraction(0), Fraction(3, 10), Fraction(1, 2), Fraction(7, 10)])
@pytest.mark.parametrize("n", [5, 12, 31])
def test_on_rings_it_equals_the_ring_dp(alpha, n):
    rng = np.random.default_rng(n)
    graph = parse_graph({"family": "ring", "n": n})
    for _ in range(20):
        assign = rng.integers(0, 3, n)
        xs, ys = np.flatnonzero(assign == 1).tolist(), np.flatnonzero(assign == 2).tolist()
        ring = static_stability(n, alpha, xs, ys)
        got = graph_static_stability(graph, alpha, (assign == 1).astype(np.int64), (assign == 2).astype(np.int64))
        assert got.maximum == ring.maximum and got.efficiency == ring.efficiency
        assert got.unique == (ring.maximizers == 1)


def test_many_tied_maximizers_are_counted_by_independent_groups_or_left_to_the_closure_milp():
    """An edgeless-like tie: 20 pendant pairs with no adversary at α = 0 tie 2^20 ways.  The
    pairs are independent groups, each enumerated; with no enumeration the MILP decides."""
    graph = parse_graph({"edges": [[2 * i, 2 * i + 1] for i in range(20)]})
    zero = np.zeros(graph.n, dtype=np.int64)
    st_ = graph_static_stability(graph, Fraction(0), zero, zero)
    assert not st_.unique and st_.maximizers == 2**20 and st_.efficiency == 1  # all ties have equal welfare
    st_ = graph_static_stability(graph, Fraction(0), zero, zero, enumerate_limit=0)
    assert not st_.unique and st_.maximizers is None and st_.efficiency == 1
    sy = zero.copy()
    sy[0] = 1
    st_ = graph_static_stability(graph, Fraction(1, 3), zero, sy)
    assert st_.unique and st_.efficiency == Fraction(19 * 4 + 3, 4 * 20)  # pair 0 at y: welfare 1 of 4/3


def test_capacities_beyond_int32_take_the_exact_integer_path(monkeypatch):
    import solvers.graph.validate.mincut as mc

    used = []
    real = mc._max_flow_exact
    monkeypatch.setattr(mc, "_max_flow_exact", lambda *a: used.append(1) or real(*a))
    n, alpha = 2000, Fraction(999_999, 1_000_000)  # source capacity about 2.7·10^9 in all
    graph = parse_graph({"family": "ring", "n": n})
    sy = np.zeros(n, dtype=np.int64)
    sy[::3] = 1
    big = graph_static_stability(graph, alpha, np.zeros(n, dtype=np.int64), sy)
    ring = static_stability(n, alpha, [], list(range(0, n, 3)))
    assert used and big.maximum == ring.maximum and big.efficiency == ring.efficiency
