import math
from fractions import Fraction

import pytest

from solvers.ring.segments import (
    min_x_length,
    min_y_length,
    pattern_cost,
    pattern_half_welfare,
    x_segment_cost,
    y_segment_cost,
)


def test_si_costs_follow_step_1(alpha, ties):
    for ly in range(1, 60):
        z = alpha * (ly + 1)
        need = math.ceil(z) + 2 if ties == "adversary" else math.floor(z) + 3
        assert y_segment_cost("SI", ly, alpha, ties) == (need if need <= ly else None)
    for lx in range(1, 60):
        slack = 2 - alpha * (lx - 1)
        if ties == "adversary":
            need = math.ceil(max(slack, 0) / (1 + alpha))
        else:
            need = math.floor(slack / (1 + alpha)) + 1 if slack >= 0 else 0
        assert x_segment_cost("SI", lx, alpha, ties) == (need if need <= lx else None)


def test_di_costs_follow_spec_section_4(alpha, ties):
    bound = (2 + alpha) / (1 - alpha)
    for ly in range(1, 60):
        ok = ly >= bound if ties == "adversary" else ly > bound
        assert y_segment_cost("DI", ly, alpha, ties) == (2 if ok else None)
    for lx in range(2, 60):
        fall = alpha * (lx - 1)
        defend = fall <= 1 - alpha  # several segments: defended at the tie (resistance trees)
        alone = fall < 1 - alpha if ties == "adversary" else defend  # the ring's only x-segment
        held = not (alpha == 0 and ties == "strict")  # symmetric game: never unique
        assert x_segment_cost("DI", lx, alpha, ties) == ((2 if defend else 0) if held else None)
        assert x_segment_cost("DI", lx, alpha, ties, single=True) == ((2 if alone else 0) if held else None)
    assert x_segment_cost("DI", 1, alpha, ties) is None


@pytest.mark.parametrize(
    "alpha, lx, alone, several",
    [
        (Fraction(1, 2), 2, 0, 2),  # α = 1/2: an x-segment of 2 alone holds undefended (tied)
        (Fraction(1, 3), 3, 0, 2),  # α = 1/m: length m is a tie point
        (Fraction(1, 3), 2, 2, 2),
        (Fraction(1, 3), 4, 0, 0),
    ],
)
def test_di_defence_at_tie_points(alpha, lx, alone, several):
    assert x_segment_cost("DI", lx, alpha, "adversary", single=True) == alone
    assert x_segment_cost("DI", lx, alpha, "adversary") == several
    assert x_segment_cost("DI", lx, alpha, "strict") == several
    assert x_segment_cost("DI", lx, alpha, "strict", single=True) == several


def test_min_lengths(alpha, ties):
    star = (2 + alpha) / (1 - alpha)
    expected = math.ceil(star) if ties == "adversary" else math.floor(star) + 1
    for model in ("SI", "DI"):
        assert min_y_length(model, alpha, ties) == expected
    assert min_x_length("DI", alpha, ties) == (None if alpha == 0 and ties == "strict" else 2)
    assert min_x_length("SI", alpha, ties) == (3 if alpha == 0 and ties == "strict" else 2)


def test_pattern_welfare_and_cost():
    a = Fraction(1, 4)
    assert pattern_half_welfare(2, 9, a) == Fraction(5, 2) + 9 - Fraction(9, 4)
    pc = pattern_cost("SI", 2, 9, a, "adversary")
    assert (pc.x_adversaries, pc.y_adversaries, pc.adversaries, pc.length) == (2, 5, 7, 11)
    assert pattern_cost("SI", 2, 2, a, "adversary") is None  # ℓ* = 3
