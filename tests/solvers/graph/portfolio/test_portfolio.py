"""The attack portfolio, the all-x bound and the memory that keeps answers monotone in B."""

import random
from fractions import Fraction

import networkx as nx
import numpy as np
import pytest

from solvers.graph.portfolio.bounds import all_x_bound
from solvers.graph.portfolio.heuristic import heuristic_attack
from solvers.graph.portfolio.memory import AttackMemory, MEMORY
from solvers.graph.read.graphs import parse_graph
from solvers.graph.solve import solve_si
from solvers.graph.validate.mincut import graph_static_stability

from ..brute_force import worst_cases


def _small(count, seed):
    rng = random.Random(seed)
    out = []
    for k in range(count):
        g = nx.gnp_random_graph(rng.randint(3, 7), rng.uniform(0.3, 0.9), seed=seed * 100 + k)
        if g.number_of_edges() == 0:
            g.add_edge(0, 1)
        out.append((parse_graph(g), rng.choice([Fraction(0), Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)])))
    return out


@pytest.mark.parametrize("graph, alpha", _small(30, 7))
def test_the_all_x_bound_is_below_brute_force_every_budget(graph, alpha):
    truth = worst_cases(graph, alpha)
    for ties in ("adversary", "strict"):
        for b in range(graph.n + 1):
            assert all_x_bound(graph, alpha, b, ties) <= truth[ties][b], (ties, b)


def test_the_all_x_bound_is_tight_for_all_y_held_by_about_alpha_times_edges():
    g = parse_graph({"family": "ring", "n": 30})  # all-y on the 30-ring: α·30 = 9 adversaries suffice to tie
    assert all_x_bound(g, Fraction(3, 10), 9, "adversary") == Fraction(10, 13)
    assert solve_si(g, Fraction(3, 10), 9, "adversary", time_limit=30).attack.efficiency >= Fraction(10, 13)


def _placement(g, att):
    sx, sy = np.zeros(g.n, np.int64), np.zeros(g.n, np.int64)
    sx[list(att.x_adversaries)], sy[list(att.y_adversaries)] = 1, 1
    return sx, sy


def test_hubs_hold_all_y_on_a_scale_free_graph():
    """Issue 20: 2000 Barabási–Albert agents at α = 3/10, γ = 3/5 answered η = 1; y-adversaries
    on the hubs hold all-y (10/13).  Evaluations are capped, so this does not race the clock."""
    g = parse_graph({"family": "barabasi-albert", "n": 2000, "m": 2, "seed": 1})
    att = heuristic_attack(g, Fraction(3, 10), 1200, "adversary", time_limit=1e6, max_evaluations=40, tilings=False)
    assert att.efficiency <= Fraction(10, 13)
    assert graph_static_stability(g, Fraction(3, 10), *_placement(g, att)).efficiency == att.efficiency
    assert len(att.x_adversaries) + len(att.y_adversaries) <= 1200


def test_a_capped_portfolio_gives_the_same_attack_twice():
    g = parse_graph({"family": "grid", "rows": 12, "cols": 12})
    runs = [
        heuristic_attack(g, Fraction(3, 10), 60, "adversary", time_limit=1e6, max_evaluations=300, tilings=False)
        for _ in range(2)
    ]
    assert runs[0] == runs[1] and runs[0].efficiency < 1


def test_protected_agents_never_get_an_adversary():
    g = parse_graph({"family": "barabasi-albert", "n": 300, "m": 2, "seed": 4})
    protected = np.zeros(g.n, np.int64)
    protected[np.argsort(-g.degrees)[:20]] = 1  # the hubs
    att = heuristic_attack(
        g, Fraction(3, 10), 150, "adversary", time_limit=1e6, max_evaluations=200, protected=protected, tilings=False
    )
    assert not set(att.x_adversaries + att.y_adversaries) & set(np.flatnonzero(protected).tolist())


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_answers_never_rise_with_the_budget_proven_or_not(seed):
    MEMORY.clear()
    g = parse_graph({"family": "erdos-renyi", "n": 120, "p": 0.04, "seed": seed})
    alpha = Fraction(1, 10)
    values = []
    for b in range(0, 60, 6):
        sol = solve_si(g, alpha, b, "adversary", time_limit=0.5)
        assert sol.certificate.lower_bound is None or sol.certificate.lower_bound <= sol.attack.efficiency
        values.append(sol.attack.efficiency)
    assert values == sorted(values, reverse=True)


def test_the_memory_keeps_the_best_attack_per_size_and_recalls_within_the_budget():
    g = parse_graph({"family": "grid", "rows": 6, "cols": 6})
    mem = AttackMemory()
    attacks = [
        heuristic_attack(g, Fraction(3, 10), b, "adversary", time_limit=1e6, max_evaluations=100, tilings=False)
        for b in (20, 24, 36)
    ]
    for att in attacks:
        mem.remember(g, Fraction(3, 10), "adversary", att)
    sizes = [len(a.x_adversaries) + len(a.y_adversaries) for a in attacks]
    recalled = mem.recall(g, Fraction(3, 10), "adversary", sizes[1])
    assert recalled and all(len(a.x_adversaries) + len(a.y_adversaries) <= sizes[1] for a in recalled)
    assert mem.recall(g, Fraction(1, 2), "adversary", 36) == [] and mem.recall(g, Fraction(3, 10), "strict", 36) == []
