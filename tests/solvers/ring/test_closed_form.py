from fractions import Fraction

import pytest

from solvers import saturation, worst_case
from solvers.ring.closed_form import du_efficiency, su_efficiency

GAMMAS = [Fraction(i, 20) for i in range(21)]


@pytest.mark.parametrize("k", [1, 2, 3])
def test_su_theorem_2_1(alpha, k):
    for g in GAMMAS:
        if k * alpha >= 1 or g < k * alpha:
            expected = Fraction(1)
        else:
            expected = ((1 - (k - 1) * alpha) - alpha * g) / ((1 + alpha) * (1 - k * alpha))
        assert worst_case("SU", alpha=alpha, gamma=g, k=k).efficiency == expected


def test_su_is_continuous_at_threshold_and_ends_at_all_y(alpha):
    if alpha == 0:
        return
    assert su_efficiency(alpha, alpha, 1) == 1
    assert su_efficiency(alpha, Fraction(1), 1) == 1 / (1 + alpha)


def test_su_shares_reproduce_its_efficiency(alpha):
    for g in GAMMAS:
        wc = worst_case("SU", alpha=alpha, gamma=g)
        per_agent = {"long-y": Fraction(1), "long-x": 1 + alpha}
        assert sum(p.share for p in wc.patterns) == 1
        assert sum(p.share * per_agent[p.kind] for p in wc.patterns) / (1 + alpha) == wc.efficiency


@pytest.mark.parametrize("k", [1, 2, 4])
def test_du_theorem_2_2(alpha, k):
    for g in GAMMAS:
        expected = 1 / (1 + alpha) if (g != 0 and alpha < Fraction(1, k)) else Fraction(1)
        assert worst_case("DU", alpha=alpha, gamma=g, k=k).efficiency == expected
        assert du_efficiency(alpha, g, k) == expected


@pytest.mark.parametrize("model", ["SI", "DI"])
def test_theorem_3_4_saturation_reached_exactly(alpha, model):
    sat = saturation(alpha)
    g_sat = sat.gamma_sat_si if model == "SI" else sat.gamma_sat_di
    at = worst_case(model, alpha=alpha, gamma=g_sat).efficiency
    assert at == sat.value
    assert worst_case(model, alpha=alpha, gamma=1).efficiency == sat.value
    below = worst_case(model, alpha=alpha, gamma=g_sat - Fraction(1, 10**6)).efficiency
    assert below > sat.value


def test_theorem_3_4_closed_forms():
    s = saturation("1/4")
    assert (s.ell_star, s.value, s.gamma_sat_si, s.gamma_sat_di) == (
        3,
        Fraction(13, 4) / (Fraction(5, 4) * 5),
        Fraction(5, 5),
        Fraction(4, 5),
    )
    s = saturation("0.7")
    assert s.ell_star == 9 and s.gamma_sat_di == Fraction(2, 11) and s.gamma_sat_si == Fraction(10, 11)


def test_static_saturates_only_at_full_budget_below_one_half(alpha):
    sat = saturation(alpha)
    assert (sat.gamma_sat_si == 1) == (alpha < Fraction(1, 2))
    assert sat.gamma_sat_di <= sat.gamma_sat_si
    assert (sat.gamma_sat_di == sat.gamma_sat_si) == (alpha == 0)
