"""Finite rings: brute force over every placement and profile, convergence, properties."""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solvers import worst_case
from solvers.ring.finite import finite_worst_case
from solvers.model import budget

from .brute_force import brute_force_si

BRUTE_ALPHAS = [
    Fraction(0),
    Fraction(1, 10),
    Fraction(1, 4),
    Fraction(2, 7),
    Fraction(1, 3),
    Fraction(2, 5),
    Fraction(1, 2),
    Fraction(3, 5),
    Fraction(2, 3),
    Fraction(7, 10),
    Fraction(9, 10),
]


@pytest.mark.parametrize("n", range(3, 10))
@pytest.mark.parametrize("alpha", BRUTE_ALPHAS, ids=str)
def test_si_finite_equals_brute_force(n, alpha, ties):
    for b in range(n + 1):
        assert finite_worst_case("SI", alpha, b, n, ties).efficiency == brute_force_si(n, alpha, b, ties)


@pytest.mark.parametrize("gamma", ["1/5", "2/5", "3/5", "4/5", "1"])
def test_worst_case_api_uses_floor_budget(gamma):
    for n in (7, 8, 9):
        wc = worst_case("SI", alpha="1/3", gamma=gamma, n=n, ties="strict")
        assert wc.budget == budget(Fraction(gamma), n)
        assert wc.efficiency == brute_force_si(n, Fraction(1, 3), wc.budget, "strict")


def _profile_efficiency(wc):
    alpha, n = wc.alpha, wc.n
    if wc.patterns[0].kind != "pattern":
        return Fraction(1) if wc.patterns[0].kind == "long-x" else 1 / (1 + alpha)
    g = sum(r.repetitions * ((1 + alpha) * r.lx + r.ly - 2 - alpha) for r in wc.patterns)
    return g / ((1 + alpha) * n)


@pytest.mark.parametrize("model", ["SI", "DI"])
@pytest.mark.parametrize("alpha", ["0.3", "0.5", "0.7"])
@pytest.mark.parametrize("n", [10, 20, 30, 57])
def test_finite_patterns_fill_the_ring_within_budget(model, alpha, n, ties):
    wc = worst_case(model, alpha=alpha, gamma="0.6", n=n, ties=ties)
    if wc.patterns[0].kind == "pattern":
        assert sum(p.repetitions * (p.lx + p.ly) for p in wc.patterns) == n
        spent = sum(p.repetitions * p.adversaries for p in wc.patterns) + (wc.policy == "aggressive")
        assert spent == wc.adversaries_used
        assert wc.offensive_adversaries == (wc.policy == "aggressive")
    else:  # all-x or all-y: one limit pattern, the offensive adversary apart
        assert wc.patterns[0].adversaries + wc.offensive_adversaries == wc.adversaries_used
    assert wc.adversaries_used <= wc.budget and wc.adversaries_per_agent == Fraction(wc.adversaries_used, n)
    assert _profile_efficiency(wc) == wc.efficiency


@pytest.mark.parametrize(
    "model, alpha, n, expected",
    [
        # Table 1 (γ = 0.6, strict): the exact finite-n worst cases behind the simulated cells
        ("SI", "0.3", 10, Fraction(89, 130)),
        ("SI", "0.5", 20, Fraction(13, 20)),
        ("SI", "0.7", 30, Fraction(56, 85)),
        ("DI", "0.5", 10, Fraction(17, 30)),
        ("DI", "0.7", 30, Fraction(137, 255)),
        ("SI", "0.7", 10, Fraction(1)),
        ("DI", "0.7", 10, Fraction(10, 17)),  # all-y held by Definition 3 with 3 adversaries
    ],
)
def test_table_1_finite_cells(model, alpha, n, expected):
    assert worst_case(model, alpha=alpha, gamma="0.6", n=n, ties="strict").efficiency == expected


@pytest.mark.parametrize("model", ["SI", "DI"])
@pytest.mark.parametrize(
    "alpha, gamma", [("0.3", "0.6"), ("1/2", "2/5"), ("0.7", "0.3"), ("1/4", "9/10"), ("0.1", "0.05")]
)
def test_finite_approaches_asymptotic(model, alpha, gamma):
    limit = worst_case(model, alpha=alpha, gamma=gamma).efficiency
    gaps = []
    for n in (50, 100, 200, 400, 800):
        value = worst_case(model, alpha=alpha, gamma=gamma, n=n).efficiency
        assert value >= limit
        gaps.append(value - limit)
    assert gaps[-1] <= Fraction(30, 800)
    assert min(gaps[-2:]) <= min(gaps[:2])


def test_di_all_y_with_one_dynamic_adversary():
    wc = worst_case("DI", alpha="0.3", gamma="0.1", n=10)  # budget 1
    assert wc.efficiency == 1 / Fraction(13, 10) and wc.policy == "frontier"
    assert worst_case("DI", alpha="0.5", gamma="0.1", n=10, ties="strict").efficiency == 1
    assert worst_case("DI", alpha="0.6", gamma="0.3", n=10).policy == "aggressive"


fractions = st.fractions(0, 1, max_denominator=20)
alphas = st.fractions(0, Fraction(19, 20), max_denominator=20)


@settings(max_examples=40, deadline=None)
@given(alpha=alphas, g1=fractions, g2=fractions, n=st.integers(3, 40), model=st.sampled_from(["SI", "DI"]))
def test_properties_finite(alpha, g1, g2, n, model):
    lo, hi = sorted((g1, g2))
    weak = worst_case(model, alpha=alpha, gamma=lo, n=n)
    strong = worst_case(model, alpha=alpha, gamma=hi, n=n)
    assert strong.efficiency <= weak.efficiency
    assert worst_case(model, alpha=alpha, gamma=hi, n=n, ties="strict").efficiency >= strong.efficiency
    assert (
        worst_case("DI", alpha=alpha, gamma=hi, n=n).efficiency
        <= worst_case("SI", alpha=alpha, gamma=hi, n=n).efficiency
    )


@settings(max_examples=60, deadline=None)
@given(alpha=alphas, g1=fractions, g2=fractions, ties=st.sampled_from(["adversary", "strict"]))
def test_properties_asymptotic(alpha, g1, g2, ties):
    lo, hi = sorted((g1, g2))
    for model in ("SI", "DI", "SU", "DU"):
        assert (
            worst_case(model, alpha=alpha, gamma=hi).efficiency <= worst_case(model, alpha=alpha, gamma=lo).efficiency
        )
    for model in ("SI", "DI"):
        assert (
            worst_case(model, alpha=alpha, gamma=hi, ties="strict").efficiency
            >= worst_case(model, alpha=alpha, gamma=hi).efficiency
        )
    di = worst_case("DI", alpha=alpha, gamma=hi, ties=ties).efficiency
    assert di <= worst_case("SI", alpha=alpha, gamma=hi, ties=ties).efficiency
    assert di <= worst_case("DU", alpha=alpha, gamma=hi).efficiency


@pytest.mark.parametrize("alpha", [Fraction(1, 4), Fraction(1, 2), Fraction(2, 3)], ids=str)
def test_si_finite_equals_brute_force_n10(alpha, ties):
    for b in range(11):
        assert finite_worst_case("SI", alpha, b, 10, ties).efficiency == brute_force_si(10, alpha, b, ties)


@pytest.mark.parametrize("model", ["SI", "DI"])
@pytest.mark.parametrize("ties", ["adversary", "strict"])
@pytest.mark.parametrize("alpha", [Fraction(0), Fraction(1, 7), Fraction(3, 10), Fraction(1, 2), Fraction(9, 10)])
def test_the_periodic_y_step_gives_the_run_by_run_tables(model, ties, alpha):
    """solvers.segment_chains.grow_longest (O(p·n) a step) against the run-by-run step."""
    from solvers.ring.finite import _runs, _tables, y_levels
    from solvers.ring.segments import x_segment_cost, y_segment_cost

    n = 700  # past PERIODIC_FROM_N
    xr = _runs([None, *(x_segment_cost(model, k, alpha, ties) for k in range(1, n + 1))], n)
    yr = _runs([None, *(y_segment_cost(model, k, alpha, ties) for k in range(1, n + 1))], n)
    if not xr or not yr:
        return
    plain = _tables(xr, yr, n, 30)[1]
    fast = _tables(xr, yr, n, 30, y_levels(model, alpha, ties, n))[1]
    assert all(np.array_equal(a, b) for a, b in zip(plain, fast))


@pytest.mark.slow
@pytest.mark.parametrize("alpha", [Fraction(3, 10), Fraction(1, 2), Fraction(2, 3)])
def test_a_long_ring_equals_the_run_by_run_tables(alpha, monkeypatch):
    from solvers.ring import finite

    fast = finite.finite_worst_case("SI", alpha, 1500, 2500, "adversary")
    monkeypatch.setattr(finite, "y_levels", lambda *args: None)
    assert finite.finite_worst_case("SI", alpha, 1500, 2500, "adversary").efficiency == fast.efficiency
