from fractions import Fraction

import pytest

from solvers import InvalidInput
from solvers.model import (
    efficiency,
    parse_alpha,
    parse_gamma,
    parse_profile,
    parse_ring_size,
    potential,
    to_rational,
    welfare,
)


@pytest.mark.parametrize(
    "raw, expected",
    [
        ("3/10", Fraction(3, 10)),
        ("0.3", Fraction(3, 10)),
        (0.3, Fraction(3, 10)),
        (" 1/2 ", Fraction(1, 2)),
        (0, Fraction(0)),
        (1, Fraction(1)),
        ("1e-2", Fraction(1, 100)),
        (Fraction(2, 3), Fraction(2, 3)),
        (0.1 + 0.2, Fraction(30000000000000004, 100000000000000000)),
        ("-0.5", Fraction(-1, 2)),
    ],
)
def test_to_rational_reads_exact_decimals(raw, expected):
    assert to_rational(raw, field="x") == expected


@pytest.mark.parametrize("raw", ["abc", "1/0", "nan", "inf", float("nan"), float("inf"), True, None, [1], "1/x", ""])
def test_to_rational_rejects_non_rationals(raw):
    with pytest.raises(InvalidInput, match=r"^x: "):
        to_rational(raw, field="x")


@pytest.mark.parametrize("raw", [1, "1", -0.1, "-1/10", 1.5])
def test_alpha_range(raw):
    with pytest.raises(InvalidInput, match=r"^alpha: "):
        parse_alpha(raw)


@pytest.mark.parametrize("raw", [1.5, "-0.01", "11/10"])
def test_gamma_range(raw):
    with pytest.raises(InvalidInput, match=r"^gamma: "):
        parse_gamma(raw)


def test_gamma_closed_interval():
    assert parse_gamma(0) == 0 and parse_gamma("1") == 1


@pytest.mark.parametrize("raw", [2, 0, -5, 3.0, "10", True])
def test_ring_size_rejected(raw):
    with pytest.raises(InvalidInput, match=r"^n: "):
        parse_ring_size(raw)


@pytest.mark.parametrize("raw", ["xyz", "xy", 5, "xxY"])
def test_profile_rejected(raw):
    with pytest.raises(InvalidInput, match=r"^profile: "):
        parse_profile(raw)


def test_welfare_and_efficiency_by_hand():
    # xxyyy on a 5-ring: links xx, xy, yy, yy, yx → W/2 = (1+α) + 2
    a = Fraction(1, 2)
    assert welfare("xxyyy", a) == 2 * (Fraction(3, 2) + 2)
    assert efficiency("xxyyy", a) == Fraction(7, 2) / (Fraction(3, 2) * 5)
    assert efficiency("xxxx", a) == 1
    assert efficiency("yyyy", a) == Fraction(2, 3)


def test_potential_counts_adversaries():
    a = Fraction(1, 4)
    base = potential("xxyy", a)
    assert base == Fraction(5, 4) + 1
    assert potential("xxyy", a, x_adversaries=[0], y_adversaries=[2, 3]) == base + Fraction(5, 4) + 2
    assert potential("xxyy", a, x_adversaries=[2]) == base  # an x-adversary on a y agent adds nothing


@pytest.mark.parametrize(
    "xs, ys, field", [([4], [], "x_adversaries"), ([], [0, 0], "y_adversaries"), ([1], [1], "y_adversaries")]
)
def test_potential_rejects_bad_placements(xs, ys, field):
    with pytest.raises(InvalidInput, match=f"^{field}: "):
        potential("xxyy", "1/4", x_adversaries=xs, y_adversaries=ys)
