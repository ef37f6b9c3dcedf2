"""The forest dynamic program (solvers.graph.exact.forest) against brute force and the MILP."""

import random
import time
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import worst_case
from solvers.errors import InvalidInput
from solvers.graph.read.graphs import parse_graph
from solvers.graph.validate.mincut import graph_static_stability
from solvers.graph.exact.forest import MAX_TABLE_BYTES, forest_cost, is_forest, solve_forest_dp
from solvers.graph.exact import rooted
from solvers.graph.exact.rooted import ScaledGame

from ..brute_force import worst_cases

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(7, 10), Fraction(2, 3)]


def _random_forest(n: int, rng: random.Random) -> nx.Graph:
    """A random tree, or a forest (some agents left alone) when the draw says so."""
    if rng.random() < 0.6:
        return nx.random_labeled_tree(n, seed=rng.randrange(10**6))
    g = nx.Graph()
    g.add_nodes_from(range(n))
    for v in range(1, n):
        if rng.random() < 0.75:
            g.add_edge(v, rng.randrange(v))
    if g.number_of_edges() == 0:
        g.add_edge(0, 1)
    return g


def _cases(count: int, seed: int):
    rng = random.Random(seed)
    return [(parse_graph(_random_forest(rng.randint(2, 8), rng)), rng.choice(ALPHAS)) for _ in range(count)]


def _check_against_brute_force(graph, alpha):
    truth = worst_cases(graph, alpha)
    for ties in ("adversary", "strict"):
        for b in range(graph.n + 1):
            att = solve_forest_dp(graph, alpha, b, ties)
            assert att.efficiency == truth[ties][b], (ties, b)
            assert int(att.sx.sum() + att.sy.sum()) <= b
            if att.welfare < att.total or ties == "adversary":
                st = graph_static_stability(graph, alpha, att.sx, att.sy)
                assert st.efficiency == att.efficiency and (ties == "adversary" or st.unique), (ties, b)
                assert not np.any(att.sx & (1 - att.profile)) and not np.any(att.sy & att.profile)


@pytest.mark.parametrize("graph, alpha", _cases(40, 1))
def test_random_forests_equal_brute_force(graph, alpha):
    _check_against_brute_force(graph, alpha)


@pytest.mark.slow
@pytest.mark.parametrize("graph, alpha", _cases(200, 2))
def test_two_hundred_random_forests_equal_brute_force(graph, alpha):
    _check_against_brute_force(graph, alpha)


@pytest.mark.parametrize("seed", range(12))
def test_int64_tables_give_what_int32_tables_give(seed, monkeypatch):
    """With every table int64 (as for a welfare past NARROW_WELFARE: huge weights or
    graphs) the DP gives the same η and adversaries as with int32 tables; trees of 20–120
    agents, a third weighted, both conventions, budgets up to the whole tree."""
    rng = random.Random(seed)
    tree = nx.random_labeled_tree(rng.randint(20, 120), seed=seed)
    weights = None
    if seed % 3 == 0:
        weights = np.array([rng.randint(1, 4) for _ in range(tree.number_of_edges())], dtype=np.int64)
    g = parse_graph(tree)
    cases = [(rng.choice(ALPHAS), rng.randint(0, g.n), rng.choice(["adversary", "strict"])) for _ in range(3)]
    assert ScaledGame(g, Fraction(1, 2), weights, 1, False, narrow=True).dtype == np.int32
    narrow = [solve_forest_dp(g, a, b, t, weights=weights, denominator=1) for a, b, t in cases]
    monkeypatch.setattr(rooted, "NARROW_WELFARE", 0)
    assert ScaledGame(g, Fraction(1, 2), weights, 1, False, narrow=True).dtype == np.int64
    for (a, b, t), n32 in zip(cases, narrow):
        n64 = solve_forest_dp(g, a, b, t, weights=weights, denominator=1)
        assert (n64.welfare, n64.total) == (n32.welfare, n32.total), (a, b, t)
        assert np.array_equal(n64.sx, n32.sx) and np.array_equal(n64.sy, n32.sy)


@pytest.mark.parametrize("spec", [{"family": "ring", "n": 6}, {"family": "grid", "rows": 2, "cols": 3}])
def test_graphs_with_a_cycle_are_not_forests(spec):
    assert not is_forest(parse_graph(spec))


def test_a_forest_with_isolated_agents_is_a_forest():
    assert is_forest(parse_graph({"edges": [[0, 1], [1, 2]], "nodes": [0, 1, 2, 3, 4]}))


def test_strict_needs_an_adversary_on_every_isolated_agent():
    g = parse_graph({"edges": [[0, 1]], "nodes": [0, 1, 2]})  # agent 2 alone: x and y tie without help
    alpha = Fraction(1, 2)
    assert solve_forest_dp(g, alpha, 0, "strict").efficiency == 1  # no unique maximizer: counted as η = 1
    one = solve_forest_dp(g, alpha, 1, "strict")
    assert one.sx[2] + one.sy[2] == 1 and one.efficiency == 1  # all-x, agent 2 decided


@pytest.mark.parametrize(
    "tree, alpha, budget",
    [
        (nx.path_graph(16), Fraction(3, 10), 8),
        (nx.random_labeled_tree(20, seed=7), Fraction(1, 2), 6),
        (nx.star_graph(12), Fraction(3, 10), 4),
        (nx.balanced_tree(3, 2), Fraction(3, 10), 5),
        (nx.random_labeled_tree(22, seed=3), Fraction(1, 2), 7),
    ],
)
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_larger_trees_equal_the_bilevel_milp(tree, alpha, budget, ties):
    """Trees beyond brute force that the MILP proves within its limit: the same value."""
    from solvers.certificate import Status
    from solvers.graph.exact.milp import solve_graph

    g = parse_graph(tree)
    att = solve_forest_dp(g, alpha, budget, ties)
    sol = solve_graph(g, alpha, budget, ties, time_limit=300)  # a second here; the margin is for a stalled machine
    assert sol.certificate.status is Status.OPTIMAL and sol.attack.efficiency == att.efficiency


@pytest.mark.parametrize(
    "alpha, budget, expected",
    [
        (Fraction(3, 10), 12, Fraction(53, 62)),
        (Fraction(3, 10), 37, Fraction(263, 403)),
        (Fraction(1, 2), 37, Fraction(59, 93)),
    ],
)
def test_the_binary_tree_the_milp_did_not_prove_keeps_its_values(alpha, budget, expected):
    """The 63-agent binary tree of issue 20 (regression values; the method is checked
    against brute force and the MILP above, and its attack by a minimum cut here)."""
    g = parse_graph(nx.balanced_tree(2, 5))
    att = solve_forest_dp(g, alpha, budget, "adversary")
    assert att.efficiency == expected
    assert graph_static_stability(g, alpha, att.sx, att.sy).efficiency == expected


def test_the_cost_estimate_grows_with_the_budget_the_denominator_and_the_children():
    g = parse_graph(nx.random_labeled_tree(300, seed=1))
    cost = [
        forest_cost(g, Fraction(1, 2), 10),
        forest_cost(g, Fraction(1, 2), 100),
        forest_cost(g, Fraction(3, 10), 100),
    ]
    assert all(
        a.pairs < b.pairs and a.volume < b.volume and a.table_bytes < b.table_bytes for a, b in zip(cost, cost[1:])
    )
    star, path = parse_graph(nx.star_graph(299)), parse_graph(nx.path_graph(300))
    assert forest_cost(star, Fraction(1, 2), 100).pairs < forest_cost(path, Fraction(1, 2), 100).pairs / 10  # one group


def _path_with_a_leaf(n: int) -> nx.Graph:
    graph = nx.path_graph(n)
    graph.add_edge(n // 2, n)
    return graph


def test_a_forest_whose_tables_exceed_the_memory_limit_is_not_given_to_the_dp():
    """A 6000-agent path with a leaf on its middle (a path alone goes to the segment DP)
    keeps 1.6 GiB of tables (int32) at α = 3/10, γ = 3/5: exact is refused naming the
    method, auto answers a proven interval."""
    graph = _path_with_a_leaf(6000)
    assert forest_cost(parse_graph(graph), Fraction(3, 10), 3600).table_bytes > MAX_TABLE_BYTES
    with pytest.raises(InvalidInput) as err:
        worst_case("SI", alpha="3/10", gamma="3/5", graph=graph, method="exact")
    assert err.value.field == "method" and "MiB" in str(err.value)
    wc = worst_case("SI", alpha="3/10", gamma="3/5", graph=graph, time_limit=2)
    assert wc.certificate.method != "forest-dp" and wc.lower_bound <= wc.efficiency


def test_a_long_path_stops_the_dp_at_its_limit():
    """A 4000-agent path's tables (with a leaf on its middle: not a path) are long (≈ 2.8 s
    of budgeted work at α = 3/10, γ = 3/5, 2.4 s taken on the AMD VM): auto does not start
    the DP within 1 s (its budget exceeds 1.5 × its share), exact stops it between two
    merges at the limit."""
    graph = _path_with_a_leaf(4000)
    auto = worst_case("SI", alpha="3/10", gamma="3/5", graph=graph, time_limit=1)
    assert auto.certificate.method != "forest-dp" and auto.lower_bound <= auto.efficiency
    start = time.perf_counter()
    exact = worst_case("SI", alpha="3/10", gamma="3/5", graph=graph, method="exact", time_limit=0.5)
    assert time.perf_counter() - start < 3 and not exact.proven


def test_children_are_merged_leaves_first_then_subtrees_from_the_smallest():
    """The order that keeps a hub's partials narrow when its largest subtrees come
    (solvers.graph.exact.rooted); the tree is a Barabási–Albert tree with large hubs."""
    from solvers.graph.exact.rooted import RootedForest

    graph = parse_graph(nx.barabasi_albert_graph(400, 1, seed=2))
    forest = RootedForest(graph)
    hubs = 0
    for v, children in enumerate(forest.children):
        sizes = [int(forest.size[c]) for c in children]
        assert sizes == sorted(sizes), v
        hubs += sum(s > 1 for s in sizes) >= 3
    assert hubs >= 5
    cost = forest_cost(graph, Fraction(3, 10), 240)
    assert cost.columns > 0 and cost.pairs >= cost.columns


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_the_read_back_from_kept_partials_equals_the_one_that_merges_again(seed, ties, monkeypatch):
    """The forward pass keeps its partials for the read-back (``KEPT_PARTIAL_BYTES``); with
    none kept, or only the first agents' (a small allowance), every agent is merged again.
    All three give the same welfare and an attack whose min-cut value is that welfare."""
    from solvers.graph.exact import forest

    rng = random.Random(seed)
    graph = parse_graph(nx.barabasi_albert_graph(rng.randint(60, 160), 1, seed=seed))
    alpha, budget = rng.choice(ALPHAS[1:]), rng.randint(1, 60)
    found = []
    for allowance in (forest.KEPT_PARTIAL_BYTES, 0, 20_000):
        monkeypatch.setattr(forest, "KEPT_PARTIAL_BYTES", allowance)
        att = solve_forest_dp(graph, alpha, budget, ties)
        assert int(att.sx.sum() + att.sy.sum()) <= budget
        check = graph_static_stability(graph, alpha, att.sx, att.sy)
        assert check.efficiency == att.efficiency
        found.append(att.welfare)
    assert found[0] == found[1] == found[2]


@pytest.mark.parametrize("seed", range(3))
def test_two_threads_give_the_tables_of_one(seed, monkeypatch):
    """Agents of large subtrees compute their two tables in two threads: the same attack."""
    from solvers.graph.exact import forest, forest_work

    graph = parse_graph(nx.barabasi_albert_graph(400, 1, seed=seed))
    monkeypatch.setattr(forest, "THREADED_SUBTREE", 8)
    found = []
    for threads in ("1", "2"):
        monkeypatch.setenv(forest_work.THREADS_ENV, threads)
        assert forest_work.forest_threads() == int(threads)
        att = solve_forest_dp(graph, Fraction(3, 10), 240, "adversary")
        found.append((att.welfare, att.sx.tolist(), att.sy.tolist(), att.profile.tolist()))
    assert found[0] == found[1]


def test_the_thread_count_is_one_or_two(monkeypatch):
    from solvers.graph.exact import forest_work

    monkeypatch.setenv(forest_work.THREADS_ENV, "3")
    with pytest.raises(ValueError, match="ADVCOORD_FOREST_THREADS must be 1 or 2"):
        forest_work.forest_threads()


def test_a_dp_behind_its_pace_gives_up_before_its_deadline(monkeypatch):
    """A pace that says the first agents should have taken no time at all: past
    ``PACE_AFTER`` the DP projects the rest far past the deadline and gives up (None) long
    before the deadline itself."""
    from solvers.graph.exact import forest

    graph = parse_graph(nx.barabasi_albert_graph(3000, 1, seed=4))
    monkeypatch.setattr(forest, "PACE_AFTER", 0.0)
    pace = np.full(graph.n, 1e-9)
    pace[-1] = 1e3
    start = time.perf_counter()
    assert solve_forest_dp(graph, Fraction(3, 10), 1800, "adversary", deadline=start + 60, pace=pace) is None
    assert time.perf_counter() - start < 30
    honest = np.linspace(1e-6, 1e-3, graph.n)  # a pace it keeps: the answer comes
    assert solve_forest_dp(graph, Fraction(3, 10), 100, "adversary", deadline=start + 600, pace=honest) is not None


def test_the_kernels_are_warmed_before_the_pace_is_timed(monkeypatch):
    """Compiling the kernels (seconds on a fresh install) is not the DP's rate: with a
    warm-up that takes a second and a pace of a few milliseconds, the 60-agent tree is
    still solved (before, such DPs gave up and the MILP answered)."""
    from solvers.graph.exact import forest

    graph = parse_graph(nx.random_labeled_tree(60, seed=11))
    monkeypatch.setattr(forest, "warm_kernels", lambda dtype: time.sleep(1.0))
    pace = np.linspace(1e-5, 1e-2, graph.n)
    found = solve_forest_dp(graph, Fraction(3, 10), 12, "adversary", deadline=time.perf_counter() + 60, pace=pace)
    assert found is not None and found.efficiency == Fraction(647, 767)


@pytest.mark.parametrize("dtype", [np.int32, np.int64])
def test_the_warm_up_runs_once_per_table_type(monkeypatch, dtype):
    from solvers.graph.exact import forest

    monkeypatch.setattr(forest, "_warmed", set())
    calls = []
    real = forest.solve_forest_dp
    monkeypatch.setattr(forest, "solve_forest_dp", lambda *a, **k: calls.append(k["narrow"]) or real(*a, **k))
    forest.warm_kernels(dtype)
    forest.warm_kernels(dtype)
    assert calls == [dtype is np.int32] * 2  # both tie rules, once
