"""A graph MILP reports HiGHS's incumbent and bound as efficiencies while it searches."""

from fractions import Fraction

from solvers.graph.read.graphs import parse_graph
from solvers.graph.exact.milp import MILP_PROGRESS, solve_graph


def test_the_reported_incumbent_and_bound_bracket_the_answer():
    g, alpha = parse_graph({"family": "ring", "n": 40}), Fraction(3, 10)
    reports = []
    token = MILP_PROGRESS.set(lambda **r: reports.append(r))
    try:
        sol = solve_graph(g, alpha, 16, "adversary", time_limit=3)
    finally:
        MILP_PROGRESS.reset(token)
    assert len(reports) >= 2
    incumbents = [r["incumbent"] for r in reports if r["incumbent"] is not None]
    assert incumbents == sorted(incumbents, reverse=True)  # an incumbent only improves
    last = reports[-1]
    # the answer's attack is at least as good as the last incumbent reported; the proven
    # lower bound is HiGHS's bound rounded up (the objective is an integer)
    assert float(sol.attack.efficiency) <= last["incumbent"] + 1e-9
    assert last["bound"] <= float(sol.certificate.lower_bound) + 1e-9
    assert [r["seconds"] for r in reports] == sorted(r["seconds"] for r in reports)


def test_nothing_is_reported_without_a_reporter():
    g = parse_graph({"family": "ring", "n": 12})
    assert MILP_PROGRESS.get() is None
    assert solve_graph(g, Fraction(1, 2), 5, "adversary", time_limit=5).certificate.status.value == "optimal"
