"""Ground truth for small rings: every static placement × every profile (SPEC §6).

For a ring of n agents and α = p/q, q·φ(a;S) is an integer for every profile a and every
placement S ∈ {none, x, y}ⁿ.  For each profile we record the fewest adversaries of any
placement under which it maximizes φ (ties allowed) and under which it is the unique
maximizer; the worst case at budget B is then the least efficiency over profiles whose
count is ≤ B.  This shares no code with solvers.ring.finite.
"""

from __future__ import annotations

import itertools
from fractions import Fraction
from functools import lru_cache

import numpy as np


@lru_cache(maxsize=64)
def stabilizing_counts(n: int, alpha: Fraction) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(half-welfare·q per profile, min count with ties, min count unique) for all 2ⁿ profiles."""
    p, q = alpha.numerator, alpha.denominator
    profiles = np.array(list(itertools.product((0, 1), repeat=n)), dtype=np.int64)  # 1 = x
    right = np.roll(profiles, -1, axis=1)
    xx = ((profiles == 1) & (right == 1)).sum(1)
    yy = ((profiles == 0) & (right == 0)).sum(1)
    base = (q + p) * xx + q * yy
    placements = np.array(list(itertools.product((0, 1, 2), repeat=n)), dtype=np.int64)
    sx, sy = (placements == 1).astype(np.int64), (placements == 2).astype(np.int64)
    count = (placements > 0).sum(1)
    big = n + 1
    best_tie = np.full(profiles.shape[0], big)
    best_unique = np.full(profiles.shape[0], big)
    for lo in range(0, placements.shape[0], 2048):
        phi = base[None, :] + (q + p) * sx[lo : lo + 2048] @ profiles.T + q * sy[lo : lo + 2048] @ (1 - profiles).T
        top = phi.max(axis=1, keepdims=True)
        is_max = phi == top
        unique = is_max & (is_max.sum(axis=1, keepdims=True) == 1)
        c = count[lo : lo + 2048, None]
        best_tie = np.minimum(best_tie, np.where(is_max, c, big).min(axis=0))
        best_unique = np.minimum(best_unique, np.where(unique, c, big).min(axis=0))
    return base, best_tie, best_unique


def brute_force_si(n: int, alpha: Fraction, budget: int, ties: str) -> Fraction:
    """The least efficiency of a profile some placement of ≤ budget adversaries stabilizes.

    With ``ties="strict"`` the profile must be the unique maximizer; doing nothing
    (efficiency 1: all-x, or all-x/all-y tied at α = 0) is always available.
    """
    base, tie, unique = stabilizing_counts(n, alpha)
    counts = tie if ties == "adversary" else unique
    ok = counts <= budget
    if not ok.any():
        return Fraction(1)
    p, q = alpha.numerator, alpha.denominator
    return min(Fraction(1), Fraction(int(base[ok].min()), (q + p) * n))
