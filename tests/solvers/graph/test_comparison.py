"""The four classes compared on one graph (issue 22, item 6): each value is its own solver's
answer, the order of SI and DU and their crossings follow, the figure draws, input errors."""

from fractions import Fraction

import networkx as nx
import pytest

from solvers import InvalidInput, compare, uninformed, worst_case
from solvers.graph.draw.comparison_figure import render_comparison

RING8 = dict(alpha="3/10", graph=nx.cycle_graph(8), points=9, samples=60, models=["SI", "SU", "DU"], time_limit=600)


@pytest.fixture(scope="module")
def ring8():
    return compare(**RING8)


def test_each_value_is_its_own_solvers_answer(ring8):
    G = RING8["graph"]
    for p in ring8.points:
        assert p.budget == int(p.gamma * 8)
        si = worst_case("SI", alpha="3/10", budget=p.budget, graph=G)
        assert p.si.efficiency == si.efficiency and p.si.proven and p.si.lower == si.efficiency
        for model, value in (("SU", p.su), ("DU", p.du)):
            law = uninformed(model, alpha="3/10", budget=p.budget, graph=G, samples=60).law
            assert value.efficiency == law.mean and value.proven == law.exhaustive
        assert p.di.efficiency is None and "not asked" in p.di.note


def test_the_order_flips_from_sophistication_to_information_as_theorem_3_3_says(ring8):
    """On the 8-ring at α = 3/10 one random adversary already holds all-y (10/13) while the
    informed static one needs 3; with 5 and more the informed one goes lower."""
    orders = {p.budget: p.order for p in ring8.points}
    assert orders[1] == orders[2] == "sophistication"
    assert orders[3] == orders[4] == "tie"
    assert all(orders[b] == "information" for b in range(5, 9))
    assert ring8.crossings == ((Fraction(1, 4), Fraction(5, 8)),)


def test_di_is_at_most_si_where_it_is_searched():
    c = compare(alpha="1/2", graph=nx.path_graph(3), gammas=["1/3", "2/3"], samples=20, time_limit=60)
    for p in c.points:
        assert p.di.efficiency is not None and p.di.efficiency <= p.si.efficiency
        assert p.di.lower is None or p.di.lower <= p.di.efficiency


def test_the_time_limit_leaves_later_classes_out_and_says_so():
    c = compare(alpha="3/10", graph=nx.cycle_graph(30), points=101, samples=1000, models=["SI", "SU"], time_limit=1)
    late = [p for p in c.points if p.su.efficiency is None]
    assert late and all("time limit" in p.su.note for p in late)
    assert all(p.order == "undecided" for p in c.points)  # DU is not available on 30 agents
    assert "DU" in c.note and "16" in c.note


def test_the_figure_draws_every_class(ring8):
    svg = render_comparison(ring8, fmt="svg")
    assert b"SI: informed, static" in svg and b"DU: uninformed, dynamic" in svg and b"SI and DU cross" in svg
    assert render_comparison(ring8).startswith(b"\x89PNG")


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        (dict(points=1), "points"),
        (dict(points=3, gammas=["1/2"]), "points"),
        (dict(gammas=[]), "gammas"),
        (dict(gammas=["1/2", "3/2"]), "gammas[1]"),
        (dict(gammas="1/2"), "gammas"),
        (dict(models=["XI"]), "models"),
        (dict(models="SI"), "models"),
        (dict(samples=0), "samples"),
        (dict(time_limit=0), "time_limit"),
    ],
)
def test_bad_input_names_its_field(kwargs, field):
    with pytest.raises(InvalidInput) as err:
        compare(alpha="1/2", graph=nx.path_graph(4), **kwargs)
    assert err.value.field == field
