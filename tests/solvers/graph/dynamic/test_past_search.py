"""DI on graphs past the policies judged state by state (more than 16 agents): the interval
[bound, η] of a DI policy that is evaluated exactly — SI's static attack, or on a cycle the
paper's aggressive policy when it goes lower — over the held bound under ``strict``
(:mod:`solvers.graph.dynamic.held`), 0 under ``adversary``."""

from fractions import Fraction

import networkx as nx
import pytest

from solvers import InvalidInput, validate, worst_case
from solvers.graph.comparison import compare
from solvers.graph.dynamic.held import held_bound
from solvers.graph.read.graphs import parse_graph


@pytest.mark.parametrize("ties", ["adversary", "strict"])
@pytest.mark.parametrize("n", [17, 20, 24, 31])
@pytest.mark.parametrize("gamma", ["1/5", "2/5", "3/5", "4/5"])
def test_a_cycle_is_answered_by_the_lower_of_the_aggressive_policy_and_si(n, gamma, ties):
    di = worst_case("DI", alpha="3/10", gamma=gamma, graph=nx.cycle_graph(n), ties=ties)
    b = int(Fraction(gamma) * n)
    ring_di = worst_case("DI", alpha="3/10", gamma=Fraction(b, n), n=n, ties=ties).efficiency
    ring_si = worst_case("SI", alpha="3/10", gamma=Fraction(b, n), n=n, ties=ties).efficiency
    assert di.efficiency == min(ring_di, ring_si) and di.budget == b
    bound = held_bound(parse_graph(nx.cycle_graph(n)), Fraction(3, 10), b) if ties == "strict" else 0
    assert not di.proven and di.lower_bound == min(bound, di.efficiency) and di.model == "DI"
    assert di.method == ("ring-aggressive" if ring_di < ring_si else "si-placement")
    assert f"[{di.lower_bound}, efficiency]" in di.note
    assert (di.policy == "aggressive") == (di.attack is None)


@pytest.mark.parametrize(
    "graph",
    [
        nx.random_labeled_tree(30, seed=4),
        nx.gnm_random_graph(20, 34, seed=7),
        nx.path_graph(40),
        nx.grid_2d_graph(5, 4),
    ],
    ids=["tree30", "gnm20", "path40", "grid5x4"],
)
@pytest.mark.parametrize("budget", [1, 6, 12])
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_past_16_agents_the_answer_is_the_si_attack_validated_by_a_minimum_cut(graph, budget, ties):
    di = worst_case("DI", alpha="1/2", budget=budget, graph=graph, ties=ties)
    si = worst_case("SI", alpha="1/2", budget=budget, graph=graph, ties=ties)
    assert di.efficiency == si.efficiency and si.proven  # these SI cases are exact
    bound = held_bound(parse_graph(graph), Fraction(1, 2), budget) if ties == "strict" else 0
    assert not di.proven and di.lower_bound == min(bound, si.efficiency)
    assert di.method == "si-placement" and di.policy == "static"
    att = di.attack
    v = validate(
        alpha="1/2",
        profile=att.profile,
        policy={"x_adversaries": att.x_adversaries, "y_adversaries": att.y_adversaries},
        graph=graph,
    )
    assert v.target_stable and v.efficiency == di.efficiency
    assert f"[{di.lower_bound}, efficiency]" in di.note


def test_no_adversary_is_the_unattacked_game_and_proven():
    di = worst_case("DI", alpha="1/2", budget=0, graph=nx.cycle_graph(20))
    assert di.proven and di.efficiency == 1 == di.lower_bound


@pytest.mark.parametrize("method", ["exact", "milp"])
def test_only_auto_answers_past_the_search(method):
    with pytest.raises(InvalidInput, match="^method: "):
        worst_case("DI", alpha="1/2", budget=2, graph=nx.cycle_graph(17), method=method)


@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_the_comparison_takes_di_from_the_same_si_answer(ties):
    c = compare(
        alpha="3/10", graph=nx.cycle_graph(20), gammas=["0", "1/2", "4/5"], samples=20, models=["SI", "DI"], ties=ties
    )
    zero, half, most = c.points
    assert zero.di == zero.si and zero.di.proven and zero.di.efficiency == 1
    for p in (half, most):
        ring = worst_case("DI", alpha="3/10", gamma=Fraction(p.budget, 20), n=20, ties=ties).efficiency
        bound = held_bound(parse_graph(nx.cycle_graph(20)), Fraction(3, 10), p.budget) if ties == "strict" else 0
        assert p.di.efficiency == min(ring, p.si.efficiency) and p.di.lower == min(bound, p.di.efficiency)
        assert not p.di.proven and (p.di.lower > 0) == (ties == "strict")
    assert "[lower," in c.note and "DU is not available" in c.note
