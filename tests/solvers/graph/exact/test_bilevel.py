"""The graph MILP (solvers.graph.exact.bilevel / solve) against brute force and the ring solver."""

import importlib
import random
import time
from fractions import Fraction

import networkx as nx
import pytest

from solvers import worst_case
from solvers.certificate import Status
from solvers.graph.exact.bilevel import build_model
from solvers.graph.read.graphs import parse_graph
from solvers.graph.validate.mincut import graph_static_stability
from solvers.graph.exact.milp import solve_graph

from ..brute_force import worst_cases

solve_module = importlib.import_module("solvers.graph.exact.milp")

ALPHAS = [Fraction(0), Fraction(1, 5), Fraction(3, 10), Fraction(1, 2), Fraction(7, 10)]


def _check_every_budget(graph, alpha):
    truth = worst_cases(graph, alpha)
    for ties in ("adversary", "strict"):
        for b in range(graph.n + 1):
            sol = solve_graph(graph, alpha, b, ties)
            assert sol.certificate.status is Status.OPTIMAL, sol.certificate.message
            assert sol.attack.efficiency == truth[ties][b] == sol.certificate.lower_bound, (ties, b)
            att = sol.attack
            assert len(att.x_adversaries) + len(att.y_adversaries) <= b
            if att.x_adversaries or att.y_adversaries:  # re-validated by min cut
                import numpy as np

                sx, sy = np.zeros(graph.n, np.int64), np.zeros(graph.n, np.int64)
                sx[list(att.x_adversaries)], sy[list(att.y_adversaries)] = 1, 1
                st = graph_static_stability(graph, alpha, sx, sy)
                assert st.efficiency == att.efficiency and (ties == "adversary" or st.unique)


def _random_graphs(count, seed):
    rng = random.Random(seed)
    for k in range(count):
        n = rng.randint(2, 8)
        g = nx.gnp_random_graph(n, rng.uniform(0.25, 0.9), seed=seed * 1000 + k)
        if g.number_of_edges() == 0:
            g.add_edge(0, 1)
        yield parse_graph(g), rng.choice(ALPHAS)


@pytest.mark.parametrize("graph, alpha", list(_random_graphs(25, 1)))
def test_random_graphs_equal_brute_force(graph, alpha):
    _check_every_budget(graph, alpha)


@pytest.mark.slow
@pytest.mark.parametrize("graph, alpha", list(_random_graphs(120, 2)))
def test_more_random_graphs_equal_brute_force(graph, alpha):
    _check_every_budget(graph, alpha)


ATLAS_ALPHAS = [Fraction(0), Fraction(3, 10), Fraction(1, 2)]


@pytest.mark.slow
@pytest.mark.parametrize("part", range(len(ATLAS_ALPHAS)))
def test_every_atlas_graph_up_to_six_agents(part):
    """Every graph of 2–5 agents at every α of ATLAS_ALPHAS; every graph of 6 agents at one
    of them in turn (the 156 six-agent graphs take most of the time)."""
    six = 0
    for index, g in enumerate(nx.graph_atlas_g()):
        if not (2 <= g.number_of_nodes() <= 6 and g.number_of_edges() > 0):
            continue
        if g.number_of_nodes() < 6:
            if index % len(ATLAS_ALPHAS) == part:
                for alpha in ATLAS_ALPHAS:
                    _check_every_budget(parse_graph(g), alpha)
            continue
        if six % len(ATLAS_ALPHAS) == part:
            _check_every_budget(parse_graph(g), ATLAS_ALPHAS[(six // len(ATLAS_ALPHAS)) % len(ATLAS_ALPHAS)])
        six += 1


RING_ALPHAS = [Fraction(0), Fraction(3, 10), Fraction(1, 2), Fraction(7, 10)]


@pytest.mark.parametrize("n", [6, 9, 12])
@pytest.mark.parametrize("alpha", RING_ALPHAS)
def test_rings_equal_the_ring_solver(n, alpha, ties):
    _ring_check(n, alpha, ties)


@pytest.mark.slow
@pytest.mark.parametrize("alpha", RING_ALPHAS)
def test_sixteen_rings_equal_the_ring_solver(alpha, ties):
    _ring_check(16, alpha, ties)


@pytest.mark.slow
@pytest.mark.parametrize("n", [20, 24])
@pytest.mark.parametrize("alpha", RING_ALPHAS)
def test_larger_rings_at_the_papers_budget(n, alpha, ties):
    _ring_check(n, alpha, ties, budgets=[int(Fraction(3, 5) * n)], time_limit=120)


def _ring_check(n, alpha, ties, budgets=None, time_limit=10.0):
    graph = parse_graph({"family": "ring", "n": n})
    for b in budgets or range(n + 1):
        sol = solve_graph(graph, alpha, b, ties, time_limit=time_limit)
        ring = worst_case("SI", alpha=alpha, gamma=Fraction(b, n), n=n, ties=ties, method="exact").efficiency
        assert sol.certificate.status is Status.OPTIMAL and sol.attack.efficiency == ring, b


@pytest.mark.parametrize("k", [2])
@pytest.mark.parametrize("n", [5, 7])
def test_k_rings_equal_brute_force(n, k):
    _check_every_budget(parse_graph({"family": "k-ring", "n": n, "k": k}), Fraction(3, 10))


def test_a_time_limit_keeps_the_best_attack_and_a_bound():
    graph = parse_graph({"family": "ring", "n": 30})
    sol = solve_graph(graph, Fraction(3, 10), 18, "adversary", time_limit=0.5)
    assert sol.certificate.status in (Status.TIME_LIMIT, Status.OPTIMAL)
    if sol.certificate.status is Status.TIME_LIMIT:
        lb = sol.certificate.lower_bound
        assert lb is None or lb <= sol.attack.efficiency


def test_the_torus_symmetry_is_exact():
    """The torus is taken as vertex-transitive (agent 0 fixed at y): brute force agrees."""
    _check_every_budget(parse_graph({"family": "torus", "rows": 3, "cols": 3}), Fraction(1, 2))


def test_past_the_build_deadline_no_group_rows_are_added():
    graph = parse_graph({"family": "ring", "n": 12})
    full = build_model(graph, Fraction(3, 10), 7, "adversary")
    cut = build_model(graph, Fraction(3, 10), 7, "adversary", deadline=0.0)  # a deadline long past
    assert len(cut.builder.rows) < len(full.builder.rows)


def test_without_the_group_rows_the_worst_cases_are_the_same(monkeypatch):
    """The group flip rows are valid cuts: a model built after its deadline proves the same values."""
    monkeypatch.setattr(solve_module, "_BUILD_SHARE", 0.0)
    for ties in ("adversary", "strict"):
        _ring_check(12, Fraction(3, 10), ties)
    _check_every_budget(parse_graph(nx.petersen_graph()), Fraction(1, 2))


def test_a_large_model_keeps_a_short_time_limit():
    """Building the optional rows of an 800-ring took about 6 s; they stop at a share of the limit."""
    graph = parse_graph({"family": "ring", "n": 800})
    start = time.perf_counter()
    sol = solve_graph(graph, Fraction(1, 2), 409, "adversary", time_limit=2.0)
    assert (
        time.perf_counter() - start < 2 * 2.0 + 2.0
    )  # the limit holds (it took 7 s before), with room for a busy machine
    assert sol.certificate.status in (Status.TIME_LIMIT, Status.OPTIMAL)


def test_a_large_model_keeps_its_time_limit():
    """A path of 10⁴ agents with a leaf (1.2·10⁵ rows): HiGHS's symmetry detection ignored the
    time limit (46 s of a 6 s limit, before any simplex iteration); without it on large
    models the solve ends within twice the limit (6.2 s alone on the development VM, 8.8 s
    once beside the suite's other worker, past the 8.6 s this test first allowed)."""
    from solvers.graph.exact.milp import solve_graph

    tree = nx.path_graph(10_000)
    tree.add_edge(5000, 10_000)
    start = time.perf_counter()
    sol = solve_graph(parse_graph(tree), Fraction(3, 10), 6000, "adversary", time_limit=6)
    assert time.perf_counter() - start <= 2 * 6
    assert sol.certificate.status in (Status.TIME_LIMIT, Status.OPTIMAL)
