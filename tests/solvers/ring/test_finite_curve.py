"""Many budgets at once (solvers.ring.finite_curve) equals one finite_worst_case per budget."""

from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solvers import curve
from solvers.ring.finite import finite_worst_case
from solvers.ring.finite_curve import finite_efficiencies

rationals_below_one = st.builds(lambda q, p: Fraction(p % q, q), st.integers(1, 30), st.integers(0, 29))


@settings(max_examples=150, deadline=None)
@given(st.sampled_from(["SI", "DI"]), rationals_below_one, st.integers(3, 40), st.sampled_from(["adversary", "strict"]))
def test_every_budget_equals_the_single_solve(model, alpha, n, ties):
    budgets = list(range(n + 1))
    want = [finite_worst_case(model, alpha, b, n, ties).efficiency for b in budgets]
    assert finite_efficiencies(model, alpha, budgets, n, ties) == want


@pytest.mark.parametrize("model", ["SI", "DI"])
def test_a_2000_ring_curve_agrees_at_spot_budgets(model):
    alpha = Fraction(3, 10)
    effs = finite_efficiencies(model, alpha, list(range(2001)), 2000, "adversary")
    for b in (0, 1, 7, 600, 1200, 2000):
        assert effs[b] == finite_worst_case(model, alpha, b, 2000, "adversary").efficiency


def test_curve_on_a_ring_uses_the_budget_of_each_gamma():
    c = curve("DI", alpha="1/2", gammas=["0", "3/5", "1"], n=10, ties="strict")
    assert c.efficiencies == (1, Fraction(17, 30), finite_worst_case("DI", Fraction(1, 2), 10, 10, "strict").efficiency)
    assert c.method == "exact" and c.unproven == ()
