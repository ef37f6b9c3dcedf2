"""The path's segment DP (solvers.graph.exact.path and its two helpers) against brute force,
the ring's segment formulas and the forest DP."""

import itertools
import random
import time
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import worst_case
from solvers.graph.exact.forest import solve_forest_dp
from solvers.graph.exact.path import MAX_SCAN_CELLS, path_order, solve_path
from solvers.graph.exact.path_segments import COST_INF, SegmentGame, segment_costs, segment_placement
from solvers.segment_chains import Levels, grow_longest, grow_shortest, split_last
from solvers.graph.read.graphs import graph_from_networkx, parse_graph
from solvers.graph.validate.mincut import graph_static_stability
from solvers.ring.segments import x_segment_cost, y_segment_cost

from ..brute_force import worst_cases

ALPHAS = [Fraction(0), Fraction(1, 7), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3), Fraction(9, 10)]
CLASSES = [(True, True), (False, True), (True, False), (False, False)]


def _holds(game: SegmentGame, placed, left: bool, right: bool) -> bool:
    """Does no interval of the segment gain by flipping (the module's condition, directly)?"""
    n = len(placed)
    for i, j in itertools.combinations_with_replacement(range(n), 2):
        e_i = game.cut if i > 0 else (game.bonus if left else 0)
        e_j = game.cut if j < n - 1 else (game.bonus if right else 0)
        if (j - i) * game.delta + e_i + e_j - game.unit * int(sum(placed[i : j + 1])) > -game.st:
            return False
    return True


def _fewest(game: SegmentGame, length: int, left: bool, right: bool):
    best = None
    for placed in itertools.product((0, 1), repeat=length):
        if (best is None or sum(placed) < best) and _holds(game, placed, left, right):
            best = sum(placed)
    return best


@pytest.mark.parametrize("alpha", ALPHAS)
@pytest.mark.parametrize("strict", [False, True])
@pytest.mark.parametrize("kind", ["x", "y"])
def test_segment_costs_equal_brute_force_and_their_placements_hold(alpha, strict, kind):
    game = SegmentGame.of(kind, alpha.numerator, alpha.denominator, strict)
    costs = segment_costs(game, 10)
    table = {(True, True): costs.inner, (False, True): costs.end, (True, False): costs.end, (False, False): costs.whole}
    for length in range(1, 10):
        for left, right in CLASSES:
            got = table[left, right][length]
            assert (None if got >= COST_INF else int(got)) == _fewest(game, length, left, right)
            if got < COST_INF:
                placed = segment_placement(game, length, left, right)
                assert int(placed.sum()) == got and _holds(game, placed, left, right)


@pytest.mark.parametrize("alpha", ALPHAS)
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_inner_segments_cost_what_the_ring_formulas_say(alpha, ties):
    for kind, formula in (("x", x_segment_cost), ("y", y_segment_cost)):
        inner = segment_costs(SegmentGame.of(kind, alpha.numerator, alpha.denominator, ties == "strict"), 60).inner
        for length in range(1, 61):
            want = formula("SI", length, alpha, ties)
            assert (None if inner[length] >= COST_INF else int(inner[length])) == want, (kind, length)


def _convolved(prev: np.ndarray, start: int, cost: np.ndarray) -> np.ndarray:
    n = prev.size - 1
    out = np.full(n + 1, COST_INF, dtype=np.int64)
    for total in range(n + 1):
        for length in range(1, min(total - start, cost.size - 1) + 1):
            out[total] = min(out[total], prev[total - length] + cost[length])
    return np.minimum(out, COST_INF)


@pytest.mark.parametrize("alpha", [Fraction(3, 10), Fraction(1, 2), Fraction(2, 3), Fraction(9, 10), Fraction(2, 7)])
@pytest.mark.parametrize("strict", [False, True])
def test_periodic_steps_equal_the_plain_min_plus_convolution(alpha, strict):
    n, p, q = 90, alpha.numerator, alpha.denominator
    for kind in ("x", "y"):
        costs = segment_costs(SegmentGame.of(kind, p, q, strict), n + q + 2)
        for cost in (costs.inner, costs.end):
            levels = Levels.longest(cost, p, q, explicit_below=0) if kind == "y" else Levels.shortest(cost[: n + 1])
            assert kind == "x" or levels.periodic_from < len(levels.values)  # the period is found
            grow = grow_longest if kind == "y" else grow_shortest
            prev, start = cost[: n + 1].copy(), levels.first
            for _ in range(4):
                got = grow(prev, start, levels)
                want = _convolved(prev, start, cost[: n + 1])
                held = want < COST_INF
                assert np.array_equal(got[held], want[held]) and (got[~held] >= COST_INF).all()
                for total in np.nonzero(held)[0][::7]:
                    length = split_last(prev, start, cost[: n + 1], int(total), int(want[total]))
                    assert cost[length] + prev[total - length] == want[total]
                prev, start = got, start + levels.first


PATH_CASES = [(n, alpha) for n in range(2, 9) for alpha in ALPHAS]


@pytest.mark.parametrize("n, alpha", PATH_CASES)
def test_paths_equal_brute_force_at_every_budget(n, alpha):
    graph = graph_from_networkx(nx.path_graph(n))
    truth = worst_cases(graph, alpha)
    for ties in ("adversary", "strict"):
        for budget in range(n + 1):
            att = solve_path(n, alpha, budget, ties)
            assert att.efficiency == truth[ties][budget], (ties, budget, att.segments)
            assert int(att.sx.sum() + att.sy.sum()) <= budget
            if att.welfare < att.total:
                st = graph_static_stability(graph, alpha, att.sx, att.sy)
                assert st.efficiency == att.efficiency and (ties == "adversary" or st.unique)


def _random_cases(count: int, seed: int, low: int, high: int):
    rng = random.Random(seed)
    out = []
    for _ in range(count):
        n = rng.randint(low, high)
        alpha = Fraction(rng.randint(0, 9), 10) if rng.random() < 0.7 else Fraction(rng.randint(1, 6), 7)
        out.append((n, alpha, rng.randint(0, n), rng.choice(["adversary", "strict"])))
    return out


@pytest.mark.parametrize("n, alpha, budget, ties", _random_cases(40, 3, 9, 120))
def test_paths_equal_the_forest_dp(n, alpha, budget, ties):
    graph = graph_from_networkx(nx.path_graph(n))
    att = solve_path(n, alpha, budget, ties)
    assert att.efficiency == solve_forest_dp(graph, alpha, budget, ties).efficiency
    st = graph_static_stability(graph, alpha, att.sx, att.sy)
    assert att.welfare == att.total or (st.efficiency == att.efficiency and (ties == "adversary" or st.unique))


@pytest.mark.slow
@pytest.mark.parametrize("n, alpha, budget, ties", _random_cases(12, 4, 300, 2500))
def test_long_paths_equal_the_forest_dp(n, alpha, budget, ties):
    graph = graph_from_networkx(nx.path_graph(n))
    assert solve_path(n, alpha, budget, ties).efficiency == solve_forest_dp(graph, alpha, budget, ties).efficiency


def test_budget_never_raises_the_value():
    values = [solve_path(200, Fraction(3, 10), b, "adversary").efficiency for b in range(0, 201, 5)]
    assert values == sorted(values, reverse=True) and values[0] == 1 and values[-1] < Fraction(2, 3)


def test_path_order_reads_paths_only():
    labels = {i: f"v{(i * 37) % 50}" for i in range(50)}
    shuffled = graph_from_networkx(nx.relabel_nodes(nx.path_graph(50), labels))
    order = path_order(shuffled)
    assert order is not None and sorted(order) == list(range(50))
    assert all(shuffled.adjacency[order[i], order[i + 1]] for i in range(49))
    assert path_order(graph_from_networkx(nx.cycle_graph(6))) is None
    assert path_order(graph_from_networkx(nx.star_graph(3))) is None
    assert path_order(parse_graph({"edges": [["a", "b", "1"], ["b", "c", "1"]]})) is not None
    assert path_order(parse_graph({"edges": [["a", "b", "2"], ["b", "c", "2"]]})) is None  # not the plain game
    assert path_order(parse_graph({"edges": [["a", "b", "2"], ["b", "c", "1"]]})) is None


def test_refusals_are_none():
    big_q = Fraction(1, 10**4)
    assert (10**4 + big_q.denominator) * 3 * big_q.denominator > MAX_SCAN_CELLS
    assert solve_path(10**4, big_q, 10, "adversary") is None
    assert solve_path(3000, Fraction(3, 10), 1800, "adversary", deadline=time.perf_counter()) is None


def test_worst_case_answers_a_long_path_exactly():
    n = 4000
    labels = {i: f"a{(i * 7919) % n}" for i in range(n)}
    graph = nx.relabel_nodes(nx.path_graph(n), labels)
    wc = worst_case("SI", alpha="3/10", gamma="3/5", graph=graph, time_limit=60)
    assert wc.proven and wc.certificate.method == "path-dp"
    assert wc.efficiency == solve_path(n, Fraction(3, 10), 2400, "adversary").efficiency
    assert wc.efficiency == Fraction(34387, 51987)
    wc_exact = worst_case("SI", alpha="3/10", gamma="3/5", graph=graph, method="exact", time_limit=60)
    assert wc_exact.efficiency == wc.efficiency
