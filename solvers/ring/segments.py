"""Segment patterns and the adversaries they need (paper §4 Step 1, Thm 3.2; docs/model.md: segment patterns).

A ring profile is a cyclic sequence of pairs (x-segment of lx agents, y-segment of ly
agents).  A pattern p = (lx, ly) has length ℓ = lx + ly and half-welfare
g = (1+α)lx + ly − (2+α) (its lx−1 x–x links, ly−1 y–y links and two mixed links).

Costs, with ``ties="adversary"`` (the target may tie with another maximizer) and
``ties="strict"`` (the target must be the unique stochastically stable state):

SI (static informed, eqs. y_nec / x_nec):
  y-segment  ⌈α(ly+1)⌉ + 2          | ⌊α(ly+1)⌋ + 3
  x-segment  ⌈[2 − α(lx−1)]₊/(1+α)⌉ | ⌊(2 − α(lx−1))/(1+α)⌋ + 1 if 2 − α(lx−1) ≥ 0, else 0
  a segment is feasible iff its count fits in it (one adversary per agent).
  all-y ring ⌈αn⌉                    | ⌊αn⌋ + 1
DI (dynamic informed, aggressive policy, Definition 3):
  y-segment  2, feasible iff ly ≥ (2+α)/(1−α)   | ly > (2+α)/(1−α)
  x-segment  lx ≥ 2 (Lemma 5.2); 2 defenders iff α(lx−1) ≤ 1−α, else 0 (both conventions,
             except a ring's only x-segment with ties allowed: iff α(lx−1) < 1−α, as in
             docs/model.md; see x_segment_cost)
  plus one offensive adversary for the whole ring (finite n only).
  At α = 0 x and y are symmetric and, with ``strict``, no segment profile is the unique
  SSS of Definition 3's policy (shifted profiles tie; found by the exact resistance-tree
  check of solvers.ring.stability on every ring tried), so DI strict has no segment patterns
  at α = 0.

All arithmetic is on integers: α = p/q in lowest terms.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..errors import InvalidInput

__all__ = [
    "MODELS",
    "INFORMED_MODELS",
    "TIES",
    "PatternCost",
    "parse_model",
    "parse_ties",
    "pattern_half_welfare",
    "y_segment_cost",
    "x_segment_cost",
    "pattern_cost",
    "min_y_length",
    "min_x_length",
    "si_all_y_cost",
]

MODELS = ("SI", "DI", "SU", "DU")
INFORMED_MODELS = ("SI", "DI")
TIES = ("adversary", "strict")


@dataclass(frozen=True)
class PatternCost:
    """A feasible pattern (lx, ly) and the adversaries one occurrence of it needs."""

    lx: int
    ly: int
    x_adversaries: int
    y_adversaries: int

    @property
    def length(self) -> int:
        return self.lx + self.ly

    @property
    def adversaries(self) -> int:
        return self.x_adversaries + self.y_adversaries


def parse_model(model: object, *, allowed: tuple[str, ...] = MODELS) -> str:
    if not isinstance(model, str) or model.upper() not in allowed:
        raise InvalidInput("model", f"must be one of {', '.join(allowed)}, got {model!r}")
    return model.upper()


def parse_ties(ties: object) -> str:
    if ties not in TIES:
        raise InvalidInput("ties", f"must be 'adversary' or 'strict', got {ties!r}")
    return ties


def pattern_half_welfare(lx: int, ly: int, alpha: Fraction) -> Fraction:
    """g = (1+α)lx + ly − (2+α): the half-welfare of one occurrence of (lx, ly)."""
    return (1 + alpha) * lx + ly - (2 + alpha)


def _ceil_div(a: int, b: int) -> int:
    return -((-a) // b)


def y_segment_cost(model: str, ly: int, alpha: Fraction, ties: str) -> int | None:
    """Adversaries one y-segment of ``ly`` agents needs, or None if it cannot be held."""
    p, q = alpha.numerator, alpha.denominator
    if model == "SI":
        if ties == "adversary":
            need = _ceil_div(p * (ly + 1), q) + 2
        else:
            need = (p * (ly + 1)) // q + 3
        return need if need <= ly else None
    lhs, rhs = ly * (q - p), 2 * q + p  # ly(1−α) vs 2+α, scaled by q
    ok = lhs >= rhs if ties == "adversary" else lhs > rhs
    return 2 if ok else None


def x_segment_cost(model: str, lx: int, alpha: Fraction, ties: str, *, single: bool = False) -> int | None:
    """Adversaries one x-segment of ``lx`` agents needs, or None if it cannot be held.

    DI: at the tie α(lx−1) = 1−α an undefended x-segment is held (ties allowed) only when it
    is the ring's only x-segment (``single=True``); with two or more, the exact
    resistance-tree check found the target losing a y-segment (n = 13, 14), so several
    segments are defended at the tie, as with ``strict``.
    """
    p, q = alpha.numerator, alpha.denominator
    if model == "SI":
        slack = 2 * q - p * (lx - 1)  # q·(2 − α(lx−1))
        if ties == "adversary":
            need = _ceil_div(max(slack, 0), q + p)
        else:
            need = slack // (q + p) + 1 if slack >= 0 else 0
        return need if need <= lx else None
    if lx < 2 or (p == 0 and ties == "strict"):
        return None  # α = 0, strict: see the module docstring
    falls = p * (lx - 1), q - p  # α(lx−1) vs 1−α, scaled by q
    defend = falls[0] < falls[1] if (ties == "adversary" and single) else falls[0] <= falls[1]
    return 2 if defend else 0


def pattern_cost(model: str, lx: int, ly: int, alpha: Fraction, ties: str) -> PatternCost | None:
    """The cost of one occurrence of (lx, ly) for SI or DI, or None if infeasible."""
    if lx < 1 or ly < 1:
        return None
    cx = x_segment_cost(model, lx, alpha, ties)
    cy = y_segment_cost(model, ly, alpha, ties)
    if cx is None or cy is None:
        return None
    return PatternCost(lx, ly, cx, cy)


def feasible_pattern_cost(model: str, lx: int, ly: int, alpha: Fraction, ties: str) -> PatternCost:
    """:func:`pattern_cost` of a pattern a solver chose (one with finite costs)."""
    pc = pattern_cost(model, lx, ly, alpha, ties)
    assert pc is not None, f"({lx}, {ly}) is not a feasible {model} pattern"
    return pc


def min_y_length(model: str, alpha: Fraction, ties: str) -> int:
    """The shortest y-segment that can be held (feasibility is monotone in ly).

    SI and DI agree: ly(1−α) ≥ 2+α (adversary) or > (strict), i.e. ⌈(2+α)/(1−α)⌉.
    """
    p, q = alpha.numerator, alpha.denominator
    num, den = 2 * q + p, q - p
    ly = _ceil_div(num, den)
    if ties == "strict" and ly * den == num:
        ly += 1
    assert y_segment_cost(model, ly, alpha, ties) is not None
    assert y_segment_cost(model, ly - 1, alpha, ties) is None
    return ly


def min_x_length(model: str, alpha: Fraction, ties: str) -> int | None:
    """The shortest x-segment that can be held (feasibility is monotone in lx), or None."""
    for lx in range(1, 4):
        if x_segment_cost(model, lx, alpha, ties) is not None:
            return lx
    return None


def si_all_y_cost(n: int, alpha: Fraction, ties: str) -> int:
    """Static y-adversaries that hold the all-y ring: ⌈αn⌉, or ⌊αn⌋+1 strictly.

    all-y beats all-x iff |S_y| ≥ αn (> αn strictly); spreading them at spacing ≤ ⌈1/α⌉
    also beats every partial flip, exactly as in the proof of Step 1.
    """
    p, q = alpha.numerator, alpha.denominator
    return _ceil_div(p * n, q) if ties == "adversary" else (p * n) // q + 1
