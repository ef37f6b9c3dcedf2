from fractions import Fraction

import pytest

# 24 values of α in [0, 1), α = 0 included, with small and large denominators.
ALPHAS = [
    Fraction(0),
    Fraction(1, 100),
    Fraction(1, 20),
    Fraction(1, 10),
    Fraction(1, 7),
    Fraction(1, 5),
    Fraction(1, 4),
    Fraction(2, 7),
    Fraction(3, 10),
    Fraction(1, 3),
    Fraction(2, 5),
    Fraction(3, 7),
    Fraction(1, 2),
    Fraction(11, 20),
    Fraction(3, 5),
    Fraction(5, 8),
    Fraction(2, 3),
    Fraction(7, 10),
    Fraction(3, 4),
    Fraction(4, 5),
    Fraction(5, 6),
    Fraction(9, 10),
    Fraction(19, 20),
    Fraction(99, 100),
]


@pytest.fixture(params=ALPHAS, ids=str)
def alpha(request) -> Fraction:
    return request.param


@pytest.fixture(params=["adversary", "strict"])
def ties(request) -> str:
    return request.param
