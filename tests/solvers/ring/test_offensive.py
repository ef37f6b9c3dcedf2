"""The offensive-adversary convention of finite DI (issue 9 item 8): the paper's Table 1
cell DI α = 0.3, n = 20 (0.5730) is the finite worst case when Definition 3's offensive
adversary is not counted in ⌊γn⌋; every other cell is unchanged under that reading."""

from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solvers import InvalidInput, realize, validate, worst_case
from solvers.ring.milp_finite import solve_finite
from solvers.ring.table1 import ALPHAS, PAPER, SIZES


def test_the_paper_cell_is_the_free_reading():
    counted = worst_case("DI", alpha="0.3", gamma="0.6", n=20, ties="strict")
    free = worst_case("DI", alpha="0.3", gamma="0.6", n=20, ties="strict", offensive="free")
    assert counted.efficiency == Fraction(31, 52) and counted.adversaries_used == 11
    assert free.efficiency == Fraction(149, 260) and free.adversaries_used == 13 == free.budget + 1
    assert abs(float(free.efficiency) - PAPER["DI"][1][0]) < 1e-4 < abs(float(counted.efficiency) - PAPER["DI"][1][0])


@pytest.mark.parametrize("ai, alpha", list(enumerate(ALPHAS)))
@pytest.mark.parametrize("ni, n", list(enumerate(SIZES)))
def test_other_di_cells_do_not_change(ai, alpha, ni, n):
    values = {
        o: worst_case("DI", alpha=alpha, gamma="0.6", n=n, ties="strict", offensive=o, method="exact").efficiency
        for o in ("counted", "free")
    }
    if (alpha, n) == (Fraction(3, 10), 20):
        assert values["counted"] != values["free"]
    else:
        assert values["counted"] == values["free"]
        assert abs(float(values["counted"]) - PAPER["DI"][ni][ai]) < 1e-4


@settings(max_examples=80, deadline=None)
@given(
    st.builds(lambda q, p: Fraction(p % q, q), st.integers(1, 20), st.integers(0, 19)),
    st.integers(3, 30),
    st.integers(0, 30),
    st.sampled_from(["adversary", "strict"]),
)
def test_milp_equals_dp_with_the_offensive_free(alpha, n, b, ties):
    from solvers.ring.finite import finite_worst_case

    b = min(b, n)
    res, cert = solve_finite("DI", alpha, b, n, ties, offensive="free")
    assert res.efficiency == finite_worst_case("DI", alpha, b, n, ties, "free").efficiency
    assert (
        res.efficiency <= finite_worst_case("DI", alpha, b, n, ties).efficiency
    )  # one more adversary never helps the system


@pytest.mark.parametrize("alpha", ["1/3", "1/2", "7/10"])
@pytest.mark.parametrize("n", [8, 10, 12])
def test_free_attacks_validate_by_resistance_trees(alpha, n, ties):
    for b in range(1, n + 1):
        at = realize("DI", alpha=alpha, gamma=Fraction(b, n), n=n, ties=ties, offensive="free")
        v = validate(alpha=alpha, profile=at.profile, policy=at.policy)
        assert v.target_stable and v.efficiency == at.efficiency
        assert ties == "adversary" or v.target_unique
        assert at.adversaries_used <= b + 1


@pytest.mark.parametrize("kwargs", [dict(model="SI", n=20), dict(model="DI"), dict(model="DI", n=20, offensive="x")])
def test_offensive_is_refused_where_it_means_nothing(kwargs):
    kwargs = {"offensive": "free", **kwargs}
    with pytest.raises(InvalidInput, match="^offensive: "):
        worst_case(alpha="0.3", gamma="0.6", **kwargs)
