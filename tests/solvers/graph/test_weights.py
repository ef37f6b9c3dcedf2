"""Weighted edges (issue 20): read exactly, and every method against brute force."""

import itertools
import math
import random
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers import InvalidInput, protect, simulate, worst_case
from solvers.certificate import Status
from solvers.graph.exact.forest import solve_forest_dp
from solvers.graph.exact.milp import solve_graph
from solvers.graph.read.files import read_graph_file
from solvers.graph.read.graphs import parse_graph
from solvers.graph.solve import solve_si
from solvers.graph.validate.mincut import graph_static_stability

from .brute_force import protection_values, scaled_potentials, worst_cases

WEIGHTS = ["1", "3/2", "1/3", "2", "5/4", 0.5]
ALPHAS = [Fraction(0), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)]


def _shape(kind: str, n: int, rng: random.Random) -> nx.Graph:
    if kind == "tree":
        return nx.random_labeled_tree(n, seed=rng.randrange(10**6))
    if kind == "chorded cycle":
        g = nx.cycle_graph(n)
        g.add_edge(0, n // 2)
        return g
    if kind == "ladder":
        return nx.ladder_graph(max(2, n // 2))
    g = nx.gnp_random_graph(n, 0.6, seed=rng.randrange(10**6))
    if g.number_of_edges() == 0:
        g.add_edge(0, 1)
    return g


def _weighted(count: int, seed: int):
    rng = random.Random(seed)
    out = []
    for k in range(count):
        kind = ("tree", "chorded cycle", "ladder", "general")[k % 4]
        g = _shape(kind, rng.randint(4, 7), rng)
        edges = [[u, v, rng.choice(WEIGHTS)] for u, v in g.edges()]
        out.append((kind, parse_graph({"edges": edges, "nodes": sorted(g.nodes)}), rng.choice(ALPHAS)))
    return out


def _check(graph, alpha):
    truth = worst_cases(graph, alpha)
    for ties in ("adversary", "strict"):
        for b in range(graph.n + 1):
            milp = solve_graph(graph, alpha, b, ties, time_limit=60)
            assert milp.certificate.status is Status.OPTIMAL and milp.attack.efficiency == truth[ties][b], (ties, b)
            best = solve_si(graph, alpha, b, ties, time_limit=60)
            assert best.certificate.status is Status.OPTIMAL and best.attack.efficiency == truth[ties][b], (ties, b)


@pytest.mark.parametrize("kind, graph, alpha", _weighted(24, 1))
def test_weighted_graphs_equal_brute_force(kind, graph, alpha):
    _check(graph, alpha)


@pytest.mark.slow
@pytest.mark.parametrize("kind, graph, alpha", _weighted(100, 2))
def test_a_hundred_more_weighted_graphs_equal_brute_force(kind, graph, alpha):
    _check(graph, alpha)


@pytest.mark.parametrize("seed", range(6))
def test_the_forest_dp_on_weighted_trees_equals_brute_force(seed):
    rng = random.Random(seed)
    tree = nx.random_labeled_tree(rng.randint(3, 8), seed=seed)
    g = parse_graph({"edges": [[u, v, rng.choice(WEIGHTS)] for u, v in tree.edges()]})
    alpha = rng.choice(ALPHAS)
    truth = worst_cases(g, alpha)
    for ties in ("adversary", "strict"):
        for b in range(g.n + 1):
            dp = solve_forest_dp(g, alpha, b, ties, weights=g.edge_weights, denominator=g.weight_scale)
            assert dp.efficiency == truth[ties][b], (ties, b)


def test_the_weighted_min_cut_equals_brute_force_on_random_placements():
    rng = random.Random(3)
    for t in range(150):
        kind, g, alpha = _weighted(1, 100 + t)[0]
        assign = [rng.randrange(3) for _ in range(g.n)]
        sx = np.array([a == 1 for a in assign], np.int64)
        sy = np.array([a == 2 for a in assign], np.int64)
        phi, welfare = scaled_potentials(g, alpha, sx, sy)
        top = np.flatnonzero(phi == phi.max())
        least = Fraction(int(welfare[top].min()), alpha.denominator * g.weight_scale) / ((1 + alpha) * g.total_weight)
        st = graph_static_stability(g, alpha, sx, sy)
        assert (st.efficiency, st.unique) == (least, top.size == 1), (kind, assign)
        assert st.maximum == Fraction(int(phi.max()), alpha.denominator * g.weight_scale)


def test_weights_of_one_are_the_unweighted_game():
    g = nx.petersen_graph()
    ones = {"edges": [[u, v, 1] for u, v in g.edges()]}
    for b in (2, 4, 6):
        assert (
            worst_case("SI", alpha="3/10", budget=b, graph=ones).efficiency
            == worst_case("SI", alpha="3/10", budget=b, graph=g).efficiency
        )


def test_reading_weights_the_networkx_way():
    g = nx.Graph()
    g.add_edge("a", "b", weight=1.5)
    g.add_edge("b", "c", weight="1/3")
    g.add_edge("c", "d")  # no attribute: weighs 1, as in networkx
    graph = parse_graph(g, weight="weight")
    assert graph.weighted and [graph.weight(e) for e in range(graph.m)] == [Fraction(3, 2), Fraction(1, 3), 1]
    with pytest.raises(InvalidInput) as err:
        parse_graph(g, weight="capacity")
    assert err.value.field == "weight" and "no edge has the attribute 'capacity'" in str(err.value)
    assert parse_graph(g).unused_weight == "weight" and not parse_graph(g).weighted


@pytest.mark.parametrize(
    "edges, field, words",
    [
        ([["a", "b", "-1"]], "graph.edges[0]", "positive"),
        ([["a", "b", "0"]], "graph.edges[0]", "positive"),
        ([["a", "b", "1"], ["b", "c", "x/y"]], "graph.edges[1]", "positive rational"),
        ([["a", "b", "2"], ["b", "c"]], "graph.edges[1]", "every edge needs its weight"),
    ],
)
def test_a_malformed_weight_is_refused_naming_the_edge(edges, field, words):
    with pytest.raises(InvalidInput) as err:
        parse_graph({"edges": edges})
    assert err.value.field == field and words in str(err.value)


def test_an_unused_weight_attribute_is_said_in_the_note():
    wc = worst_case("SI", alpha="1/2", budget=10, graph={"family": "les-miserables"})
    assert "'weight' attribute that this unweighted call does not use" in wc.note
    weighted = worst_case("SI", alpha="1/2", budget=10, graph={"family": "les-miserables"}, weight="weight")
    assert "weight" not in weighted.note and weighted.graph.weighted and weighted.proven


def test_an_edge_list_file_has_a_weight_column_only_with_weight(tmp_path):
    path = tmp_path / "net.edgelist"
    path.write_text("# a weighted triangle\na b 3/2\nb c 1\n'c c2' a 2\nloner\n")
    g = read_graph_file(path, weight="weight")
    assert g.weighted and g.n == 5 and "c c2" in g.labels and "loner" in g.labels and g.total_weight == Fraction(9, 2)
    with pytest.raises(InvalidInput) as err:
        read_graph_file(path)
    assert "net.edgelist line 2" in str(err.value) and "--weight" in str(err.value)


def test_a_weighted_simulation_follows_the_gibbs_law():
    """Stationary law ∝ exp(β·φ); the time-average of η equals its Gibbs mean within 4 σ."""
    spec = {"edges": [["a", "b", "3/2"], ["b", "c", "1/2"], ["c", "a", "2"], ["c", "d", "1"]]}
    g, alpha, beta = parse_graph(spec), Fraction(3, 10), 1.0
    res = simulate(
        alpha=alpha,
        beta=beta,
        graph=spec,
        policy={"y_adversaries": ["d"]},
        steps=400_000,
        replicas=16,
        initial="random",
        seed=2,
    )
    r = g.edge_weights / g.weight_scale
    total, num, den = float((1 + alpha) * g.total_weight), 0.0, 0.0
    for b in itertools.product((0, 1), repeat=g.n):
        b = np.array(b)
        bi, bj = b[g.edges[:, 0]], b[g.edges[:, 1]]
        w = float(1 + alpha) * float(np.sum(r * (bi & bj))) + float(np.sum(r * ((1 - bi) & (1 - bj))))
        e = math.exp(beta * (w + (1 - b[g.index("d")])))
        num, den = num + e * w / total, den + e
    assert abs(res.mean_efficiency - num / den) < 4 * res.stderr


def test_protection_on_a_weighted_graph_equals_brute_force():
    spec = {"edges": [[0, 1, "2"], [1, 2, "1/2"], [2, 3, "3/2"], [3, 0, 1], [0, 2, "1/3"]]}
    g, alpha = parse_graph(spec), Fraction(3, 10)
    truth = protection_values(g, alpha, 2, "adversary")
    for k in range(g.n + 1):
        res = protect(alpha=alpha, budget=2, graph=spec, protect=k, time_limit=60)
        assert res.status is Status.OPTIMAL and res.efficiency == truth[k], k


def test_capacities_past_32_bits_take_the_exact_flow_and_equal_brute_force():
    g = parse_graph({"edges": [["a", "b", "100000000"], ["b", "c", "1"], ["c", "d", "3/2"]]})
    alpha = Fraction(3, 10)
    truth = worst_cases(g, alpha)
    for b in range(g.n + 1):
        assert solve_si(g, alpha, b, "adversary", time_limit=30).attack.efficiency == truth["adversary"][b]


def test_tiny_weights_keep_the_forest_dp_fast_and_exact():
    """Small weights make the adversary's step s(q+p) wide (s = 1000 here); the DP's tables
    stay as narrow as the edges' payoffs (this took 43 s on a 100-leaf star before)."""
    star = {"edges": [[0, i, "1/1000"] for i in range(1, 6)] + [[5, 6, "1/1000"]]}
    g, alpha = parse_graph(star), Fraction(3, 10)
    truth = worst_cases(g, alpha)
    for ties in ("adversary", "strict"):
        for b in range(g.n + 1):
            sol = solve_si(g, alpha, b, ties, time_limit=30)
            assert sol.certificate.method == "forest-dp" and sol.attack.efficiency == truth[ties][b], (ties, b)


def test_weights_beyond_exact_arithmetic_and_exact_on_weighted_cycles_are_refused():
    primes = [101, 103, 107, 109, 113, 127, 131, 137, 139, 149, 151]
    with pytest.raises(InvalidInput) as err:
        parse_graph({"edges": [[i, i + 1, f"1/{p}"] for i, p in enumerate(primes)]})
    assert err.value.field == "graph.edges" and "common denominator" in str(err.value)
    assert "of 97728428966475514440913 (" not in str(err.value)  # the primes' product, 23 digits
    assert "a common denominator of about 10^22 (scaled weights up to about 10^20)" in str(err.value)
    with pytest.raises(InvalidInput) as err:
        parse_graph({"edges": [[0, 1, 1e-300], [1, 2, 1]]})
    assert "denominator of about 10^300 (scaled weights up to about 10^300)" in str(err.value)
    assert len(str(err.value)) < 200
    cycle = {"edges": [[0, 1, "2"], [1, 2, 1], [2, 3, 1], [3, 4, 1], [4, 0, "1/2"]]}
    with pytest.raises(InvalidInput) as err:
        worst_case("SI", alpha="3/10", budget=1, graph=cycle, method="exact")
    assert err.value.field == "method"
    assert worst_case("SI", alpha="3/10", budget=1, graph=cycle).proven  # auto: the MILP
