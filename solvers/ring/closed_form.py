"""Closed forms: SU and DU on k-connected rings (Theorems 2.1, 2.2), saturation (Thm 3.4)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

from ..model import parse_alpha
from .segments import min_y_length

__all__ = ["su_efficiency", "su_converted_share", "du_efficiency", "Saturation", "saturation"]


def su_converted_share(alpha: Fraction, gamma: Fraction, k: int) -> Fraction:
    """f = (γ − kα)/(1 − kα): the share of agents an SU adversary turns to y (proof of Thm 2.1).

    Zero when γ < kα or kα ≥ 1 (adversaries spread at density ≤ kα convert nobody).
    """
    if k * alpha >= 1 or gamma < k * alpha:
        return Fraction(0)
    return (gamma - k * alpha) / (1 - k * alpha)


def su_efficiency(alpha: Fraction, gamma: Fraction, k: int) -> Fraction:
    """Theorem 2.1: 1 if γ < kα, else ((1 − (k−1)α) − αγ)/((1+α)(1 − kα)).

    At kα ≥ 1 no damage is possible (the theorem's remark); we return 1 there, which is
    also the limit of the formula (it equals 1 at γ = kα).
    """
    if k * alpha >= 1 or gamma < k * alpha:
        return Fraction(1)
    return ((1 - (k - 1) * alpha) - alpha * gamma) / ((1 + alpha) * (1 - k * alpha))


def du_efficiency(alpha: Fraction, gamma: Fraction, k: int) -> Fraction:
    """Theorem 2.2: 1/(1+α) if α < 1/k and γ ≠ 0, else 1."""
    if gamma != 0 and k * alpha < 1:
        return 1 / (1 + alpha)
    return Fraction(1)


@dataclass(frozen=True)
class Saturation:
    """Theorem 3.4: the saturation value and the budgets that reach it."""

    alpha: Fraction
    ell_star: int
    value: Fraction
    gamma_sat_si: Fraction
    gamma_sat_di: Fraction


def saturation(alpha: object) -> Saturation:
    """ℓ* = ⌈(2+α)/(1−α)⌉, value (ℓ*+α)/((1+α)(ℓ*+2)),
    γ_sat^SI = (ℓ* + ⌈(2−α)/(1+α)⌉)/(ℓ*+2), γ_sat^DI = (2 + 2·1[α ≤ 1/2])/(ℓ*+2).

    The theorem prints 1[α < 1/2]: at α = 1/2 the x-segments of 2 of the repeated pattern
    x²y^ℓ* fall at resistance α = 1−α, a tie, and the exact resistance-tree check shows the
    ring x²y⁵x²y⁵ losing a y-segment without defenders (segments.x_segment_cost), so they
    are defended there."""
    a = parse_alpha(alpha)
    ell = min_y_length("SI", a, "adversary")
    x_need = math.ceil((2 - a) / (1 + a))
    value = (ell + a) / ((1 + a) * (ell + 2))
    si = Fraction(ell + x_need, ell + 2)
    di = Fraction(2 + (2 if a <= Fraction(1, 2) else 0), ell + 2)
    return Saturation(a, ell, value, si, di)
