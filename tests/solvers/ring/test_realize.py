"""realize → validate round trips (issue 4): the attack built on the ring is stable under its
tie convention (the unique SSS under ``strict``) and its exact η is the finite worst case."""

from fractions import Fraction

import pytest

from solvers import InvalidInput, worst_case
from solvers.ring.realize import realize
from solvers.ring.stability import validate

ALPHAS = [
    Fraction(0),
    Fraction(1, 5),
    Fraction(3, 10),
    Fraction(1, 2),
    Fraction(2, 3),
    Fraction(7, 10),
    Fraction(9, 10),
]
GAMMAS = [Fraction(1, 5), Fraction(2, 5), Fraction(3, 5), Fraction(4, 5), Fraction(1)]


def _round_trip(model, alpha, gamma, n, ties):
    at = realize(model, alpha=alpha, gamma=gamma, n=n, ties=ties)
    v = validate(alpha=alpha, profile=at.profile, policy=at.policy)
    exact = worst_case(model, alpha=alpha, gamma=gamma, n=n, ties=ties, method="exact").efficiency
    assert v.efficiency == at.efficiency == exact
    assert v.target_stable and at.adversaries_used <= at.budget
    if ties == "strict" and at.profile != "x" * n:
        assert v.target_unique, (at.profile, v)


@pytest.mark.parametrize("ties", ["adversary", "strict"])
@pytest.mark.parametrize("alpha", ALPHAS, ids=str)
@pytest.mark.parametrize("n", [5, 10, 20, 30, 57, 200])
def test_si_round_trip(alpha, n, ties):
    for gamma in GAMMAS:
        _round_trip("SI", alpha, gamma, n, ties)


@pytest.mark.parametrize("ties", ["adversary", "strict"])
@pytest.mark.parametrize("alpha", ALPHAS, ids=str)
@pytest.mark.parametrize("n", [3, 5, 8, 10, 12])
def test_di_round_trip_by_resistance_trees(alpha, n, ties):
    for gamma in GAMMAS:
        _round_trip("DI", alpha, gamma, n, ties)


@pytest.mark.parametrize("alpha", [Fraction(1, 5), Fraction(1, 2), Fraction(7, 10), Fraction(9, 10)], ids=str)
@pytest.mark.parametrize("n", [4, 7, 10])
@pytest.mark.parametrize("ties", ["adversary", "strict"])
def test_du_rule_matches_resistance_trees(alpha, n, ties):
    for b in range(1, n + 1):
        at = realize("DU", alpha=alpha, gamma=Fraction(b, n), n=n, ties=ties)
        v = validate(alpha=alpha, profile="y" * n, policy=at.policy)
        if ties == "adversary":
            assert v.target_stable == (at.efficiency == 1 / (1 + alpha))
        else:
            assert v.target_unique == (at.efficiency == 1 / (1 + alpha))


@pytest.mark.parametrize("alpha", [Fraction(3, 10), Fraction(1, 2), Fraction(7, 10)], ids=str)
def test_su_arrangement_is_validated_and_harmless_below_alpha(alpha):
    for n in (10, 20, 30):
        for gamma in GAMMAS + [alpha / 2]:
            at = realize("SU", alpha=alpha, gamma=gamma, n=n)
            v = validate(alpha=alpha, profile=at.profile, policy=at.policy)
            assert v.target_stable and v.efficiency == at.efficiency
            if gamma * n < alpha * n - 1:
                assert at.efficiency == 1


def test_table1_finite_cells_are_realized():
    at = realize("SI", alpha="0.5", gamma="0.6", n=30, ties="strict")
    assert at.efficiency == Fraction(29, 45) and len(at.profile) == 30  # paper: 0.6444
    at = realize("DI", alpha="0.5", gamma="0.6", n=10, ties="strict")
    assert at.efficiency == Fraction(17, 30) and at.policy.kind == "aggressive"  # paper: 0.5666


@pytest.mark.parametrize(
    "kwargs, field",
    [
        (dict(model="SX", alpha="0.3", gamma="0.5", n=10), "model"),
        (dict(model="SI", alpha="1", gamma="0.5", n=10), "alpha"),
        (dict(model="SI", alpha="0.3", gamma="0.5", n=2), "n"),
        (dict(model="SI", alpha="0.3", gamma="0.5", n=10**9), "n"),
        (dict(model="SI", alpha="0.3", gamma="0.5", n=10, ties="loose"), "ties"),
    ],
)
def test_bad_input(kwargs, field):
    model = kwargs.pop("model")
    with pytest.raises(InvalidInput, match=f"^{field}: "):
        realize(model, **kwargs)


@pytest.mark.parametrize("alpha", [Fraction(3, 10), Fraction(1, 2), Fraction(7, 10)], ids=str)
@pytest.mark.parametrize("n", [6, 9, 12])
def test_su_arrangement_is_the_best_placement_for_the_system(alpha, n):
    """Uninformed: the damage is the least over every placement of ⌊γn⌋ y-adversaries
    (proof of Thm 2.1); brute force over all of them (agent 0 carries one, by rotation)."""
    from itertools import combinations

    from solvers.ring.stability import static_stability

    for b in range(1, n + 1):
        best = max(static_stability(n, alpha, [], (0,) + rest).efficiency for rest in combinations(range(1, n), b - 1))
        assert realize("SU", alpha=alpha, gamma=Fraction(b, n), n=n).efficiency == best


# The one family the exact check refutes (n ≤ 14, every budget): with `strict`, α = 1/3,
# the 14-ring x²y⁴x⁴y⁴ is stochastically stable but ties with the profile that lost its
# second y-segment (two segment pairs share the one offensive adversary).  Reported, not hidden.
KNOWN_NOT_UNIQUE = {(14, Fraction(1, 3), 7, "strict"), (14, Fraction(1, 3), 8, "strict")}


@pytest.mark.slow
@pytest.mark.parametrize("ties", ["adversary", "strict"])
@pytest.mark.parametrize("n", [13, 14])
def test_di_round_trip_at_the_largest_checked_rings_every_budget(n, ties):
    for alpha in ALPHAS + [Fraction(1, 4), Fraction(1, 3)]:
        for b in range(1, n + 1):
            if (n, alpha, b, ties) in KNOWN_NOT_UNIQUE:
                at = realize("DI", alpha=alpha, gamma=Fraction(b, n), n=n, ties=ties)
                v = validate(alpha=alpha, profile=at.profile, policy=at.policy)
                assert v.target_stable and not v.target_unique and v.efficiency == at.efficiency
                continue
            _round_trip("DI", alpha, Fraction(b, n), n, ties)


@pytest.mark.parametrize("ties", ["adversary", "strict"])
@pytest.mark.parametrize("alpha", [Fraction(1, 4), Fraction(1, 3), Fraction(1, 2)], ids=str)
def test_di_round_trip_at_tie_points_every_budget(alpha, ties):
    """α = 1/m: an x-segment of m agents falls at the tie α(lx−1) = 1−α."""
    for b in range(1, 13):
        _round_trip("DI", alpha, Fraction(b, 12), 12, ties)
