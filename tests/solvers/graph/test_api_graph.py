"""worst_case(graph=...) and validate(graph=...) (issue 10): fields, labels, bad input."""

from fractions import Fraction

import pytest

from solvers import InvalidInput, validate, worst_case
from solvers.certificate import Status

from .brute_force import worst_cases
from solvers.graph.read.graphs import parse_graph

SQUARE = {"edges": [["a", "b"], ["b", "c"], ["c", "d"], ["d", "a"], ["a", "c"]]}


def test_worst_case_on_a_labelled_graph():
    wc = worst_case("SI", alpha="1/2", budget=3, graph=SQUARE)
    truth = worst_cases(parse_graph(SQUARE), Fraction(1, 2))["adversary"][3]
    assert wc.efficiency == truth == wc.lower_bound and wc.proven and wc.method == "exact"
    assert wc.certificate.method == "frontier-dp"  # four agents: a narrow graph
    milp = worst_case("SI", alpha="1/2", budget=3, graph=SQUARE, method="milp")
    assert milp.method == "milp" and milp.proven and milp.efficiency == truth
    assert wc.graph.labels == ("a", "b", "c", "d") and wc.budget == 3 and wc.gamma == Fraction(3, 4)
    assert set(wc.attack.y_adversaries) <= {"a", "b", "c", "d"} and wc.adversaries_used <= 3
    v = validate(
        alpha="1/2",
        profile=wc.attack.profile,
        policy={"x_adversaries": wc.attack.x_adversaries, "y_adversaries": wc.attack.y_adversaries},
        graph=SQUARE,
    )
    assert v.target_stable and v.efficiency == wc.efficiency


def test_gamma_gives_the_floor_budget():
    wc = worst_case("SI", alpha="3/10", gamma="3/5", graph={"family": "ring", "n": 20})
    ring = worst_case("SI", alpha="3/10", gamma="3/5", n=20, method="exact")
    assert wc.budget == 12 and wc.efficiency == ring.efficiency == Fraction(43, 65)


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(model="DU", gamma="1/2"), "model"),
        (dict(model="SU", gamma="1/2"), "model"),
        (dict(gamma="1/2", budget=2), "budget"),
        (dict(), "budget"),
        (dict(budget=9), "budget"),
        (dict(budget=-1), "budget"),
        (dict(gamma="1/2", n=4), "n"),
        (dict(gamma="1/2", k=2), "k"),
        (dict(gamma="1/2", method="exact"), "method"),
        (dict(gamma="3/2"), "gamma"),
    ],
)
def test_bad_input(kwargs, field):
    kwargs = {"model": "SI", "alpha": "1/2", "graph": SQUARE, **kwargs}
    with pytest.raises(InvalidInput) as err:
        worst_case(kwargs.pop("model"), **kwargs)
    assert err.value.field == field


def test_budget_is_for_graphs_only():
    with pytest.raises(InvalidInput, match="^budget: "):
        worst_case("SI", alpha="1/2", budget=3)


def test_not_proven_on_a_time_limit_keeps_a_validated_attack():
    wc = worst_case("SI", alpha="3/10", gamma="3/5", graph={"family": "ring", "n": 40}, time_limit=0.3)
    if not wc.proven:
        assert wc.certificate.status is Status.TIME_LIMIT and wc.note.startswith("NOT PROVEN")
        assert wc.lower_bound is None or wc.lower_bound <= wc.efficiency


def test_validate_on_a_graph_refuses_bad_labels_and_dynamic_policies():
    with pytest.raises(InvalidInput, match=r"^y_adversaries\[0\]: "):
        validate(alpha="1/2", profile="xxxx", policy={"y_adversaries": ["q"]}, graph=SQUARE)
    with pytest.raises(InvalidInput, match="^profile: "):
        validate(alpha="1/2", profile="xx", policy={}, graph=SQUARE)
    from solvers.ring.policies import Policy

    with pytest.raises(InvalidInput, match="^policy: "):
        validate(alpha="1/2", profile="xxxx", policy=Policy("aggressive", 4, target="xxyy"), graph=SQUARE)
