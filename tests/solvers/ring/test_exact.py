"""The asymptotic envelope against the paper's theorems and an all-pairs enumeration."""

from fractions import Fraction

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solvers import worst_case
from solvers.ring.exact import asymptotic_envelope, candidate_patterns
from solvers.ring.segments import min_y_length, pattern_cost, pattern_half_welfare

GAMMAS = [Fraction(i, 40) for i in range(41)]


def test_theorem_3_3_si_against_du(alpha):
    for g in GAMMAS[1:]:
        si = worst_case("SI", alpha=alpha, gamma=g).efficiency
        du = worst_case("DU", alpha=alpha, gamma=g).efficiency
        if g < alpha:
            assert du < si
        elif g == alpha:
            assert du == si
        else:
            assert si < du


def test_si_low_budget_regime_is_linear(alpha):
    for g in GAMMAS:
        if g <= alpha:
            assert worst_case("SI", alpha=alpha, gamma=g).efficiency == 1 - g / (1 + alpha)


def test_si_high_budget_upper_bound(alpha):
    ell = min_y_length("SI", alpha, "adversary")
    for g in GAMMAS:
        if g > alpha:
            bound = (g - alpha) * (ell + alpha) / ((1 + alpha) * (1 - alpha) * (ell + 2)) + (1 - g) / (
                (1 + alpha) * (1 - alpha)
            )
            assert worst_case("SI", alpha=alpha, gamma=g).efficiency <= bound


def _all_pairs_value(model, alpha, gamma, ties, max_lx, max_ly):
    """Independent referee: every single point and every pair over a large enumeration."""
    pts = [(Fraction(0), 1 + alpha), (alpha if model == "SI" else Fraction(0), Fraction(1))]
    for lx in range(1, max_lx + 1):
        for ly in range(1, max_ly + 1):
            pc = pattern_cost(model, lx, ly, alpha, ties)
            if pc is not None:
                pts.append((Fraction(pc.adversaries, pc.length), pattern_half_welfare(lx, ly, alpha) / pc.length))
    best = min(y for x, y in pts if x <= gamma)
    for xa, ya in pts:
        if xa > gamma:
            continue
        for xb, yb in pts:
            if xb > gamma:
                w = (xb - gamma) / (xb - xa)
                best = min(best, w * ya + (1 - w) * yb)
    return best / (1 + alpha)


@settings(max_examples=60, deadline=None)
@given(
    p=st.integers(0, 11),
    q=st.integers(1, 12),
    g=st.fractions(0, 1, max_denominator=30),
    model=st.sampled_from(["SI", "DI"]),
    ties=st.sampled_from(["adversary", "strict"]),
)
def test_envelope_equals_all_pairs_enumeration(p, q, g, model, ties):
    alpha = Fraction(p, q)
    if alpha >= 1 or g == 0:
        return
    ell = min_y_length(model, alpha, ties)
    max_lx = 2 * q + 4 if alpha == 0 else int(2 / alpha) + 4
    ref = _all_pairs_value(model, alpha, g, ties, max_lx, ell + 2 * q + 3)
    if model == "DI":  # a static placement is a dynamic policy
        ref = min(ref, _all_pairs_value("SI", alpha, g, ties, max_lx, ell + 2 * q + 3))
    assert worst_case(model, alpha=alpha, gamma=g, ties=ties).efficiency == ref


def test_shares_and_budget_are_consistent(alpha, ties):
    for model in ("SI", "DI"):
        for g in GAMMAS[1:]:
            wc = worst_case(model, alpha=alpha, gamma=g, ties=ties)
            assert sum(p.share for p in wc.patterns) == 1
            assert wc.adversaries_per_agent <= g and wc.adversaries_used is None
            assert len(wc.patterns) <= 2
            per_agent = []
            for p in wc.patterns:
                if p.kind == "pattern":
                    per_agent.append(p.share * pattern_half_welfare(p.lx, p.ly, alpha) / (p.lx + p.ly))
                else:
                    per_agent.append(p.share * (1 + alpha if p.kind == "long-x" else 1))
            assert sum(per_agent) / (1 + alpha) == wc.efficiency


@pytest.mark.parametrize(
    "alpha, gamma, expected",
    [
        # Table 1's "fundamental lower bound" (γ = 0.6) under the strict convention
        ("0.3", "0.6", Fraction(43, 65)),
        ("0.5", "0.6", Fraction(16, 25)),
        ("0.7", "0.6", Fraction(11, 17)),
    ],
)
def test_table_1_si_bounds_strict(alpha, gamma, expected):
    assert worst_case("SI", alpha=alpha, gamma=gamma, ties="strict").efficiency == expected


@pytest.mark.parametrize(
    "alpha, expected", [("0.3", Fraction(37, 65)), ("0.5", Fraction(13, 24)), ("0.7", Fraction(107, 204))]
)
def test_table_1_di_bounds_strict(alpha, expected):
    assert worst_case("DI", alpha=alpha, gamma="0.6", ties="strict").efficiency == expected


def test_exact_beats_paper_bounded_search_at_one_half():
    # With ties allowed, the long-y limit the paper's bound of 100 cannot reach lowers SI.
    assert worst_case("SI", alpha="0.5", gamma="0.6").efficiency == Fraction(47, 75)


@pytest.mark.parametrize("alpha", [Fraction(1, 10**4), Fraction(9999, 10**4), Fraction(3333, 10**4)])
def test_large_denominators_stay_small(alpha):
    assert len(candidate_patterns("SI", alpha, "adversary")) <= 6 * alpha.denominator
    assert len(candidate_patterns("DI", alpha, "strict")) <= 2
    env = asymptotic_envelope("SI", alpha, "adversary")
    assert all(a.value > b.value for a, b in zip(env.vertices, env.vertices[1:]))
