"""Exact rational pricing for the column generation of :mod:`solvers.ring.milp`.

The pricing objective of a Dinkelbach step, F(λ) = min N − λD over the length box of
``milp.length_bounds``, is *separable*:

    N − λD = [(1+α−λ)·lx + μ·c_x(lx)] + [(1−λ)·ly + μ·c_y(ly)] − (2+α),

because a pattern's x-count depends on lx only and its y-count on ly only (docs/model.md: segment patterns), and
feasibility is a condition on each length alone (c_x(lx) ≤ lx, c_y(ly) ≤ ly, monotone).
So F(λ) is the sum of two one-dimensional minima.  On a run of lengths where a count is
constant the term is linear in the length, so its minimum over the run is at one of the
run's two ends: the candidates are the ends of the runs of equal count, at most 6 for x
(the x-count takes at most three values) and at most 2(p+1) for y (the y-count rises by
p over the q lengths of the box, α = p/q).

The minimum over the candidates is found in exact rationals.  A float pre-filter keeps it
fast for q up to 10⁶: every candidate value a·l + b·c is computed in doubles with an
error below 8u·M (u = 2⁻⁵³, M = max |a|·l + |b|·c over the candidates: two roundings of
the coefficients, two products and one sum, each relative error ≤ u), so every candidate
within 16u·M of the float minimum is compared exactly and the others cannot be the
minimum.  The oracle therefore proves F(λ) exactly, whatever the size of the
coefficients; :mod:`solvers.ring.milp` uses it where HiGHS's integer-scaled objective would
exceed 2⁵³ and to confirm every F(λ) = 0 that ends a Dinkelbach loop.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import gcd

import numpy as np

__all__ = ["count_arrays", "ExactPricer", "PricingPoint"]

_U = 2.0**-53


def _ceil_div(a: np.ndarray, b: int) -> np.ndarray:
    return -((-a) // b)


def count_arrays(model: str, alpha: Fraction, ties: str, lengths: np.ndarray, side: str) -> np.ndarray:
    """Vectorized ``segments.x_segment_cost`` / ``y_segment_cost`` (−1 where infeasible)."""
    p, q = alpha.numerator, alpha.denominator
    lengths = lengths.astype(np.int64)
    if side == "y":
        if model == "SI":
            need = _ceil_div(p * (lengths + 1), q) + 2 if ties == "adversary" else (p * (lengths + 1)) // q + 3
            return np.where(need <= lengths, need, -1)
        lhs, rhs = lengths * (q - p), 2 * q + p
        ok = lhs >= rhs if ties == "adversary" else lhs > rhs
        return np.where(ok, 2, -1)
    if model == "SI":
        slack = 2 * q - p * (lengths - 1)
        if ties == "adversary":
            need = _ceil_div(np.maximum(slack, 0), q + p)
        else:
            need = np.where(slack >= 0, slack // (q + p) + 1, 0)
        return np.where(need <= lengths, need, -1)
    if p == 0 and ties == "strict":
        return np.full(lengths.shape, -1, dtype=np.int64)
    defend = p * (lengths - 1) <= q - p  # several segments: defended at the tie (segments.py)
    return np.where(lengths < 2, -1, np.where(defend, 2, 0))


def _run_ends(lengths: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The first and last length of every maximal run of equal feasible count."""
    ok = counts >= 0
    lengths, counts = lengths[ok], counts[ok]
    if lengths.size == 0:
        return lengths, counts
    change = np.flatnonzero((np.diff(counts) != 0) | (np.diff(lengths) != 1))
    starts = np.concatenate([[0], change + 1])
    ends = np.concatenate([change, [lengths.size - 1]])
    idx = np.unique(np.concatenate([starts, ends]))
    return lengths[idx], counts[idx]


def _exact_min(a: Fraction, b: Fraction, lengths: np.ndarray, counts: np.ndarray) -> tuple[Fraction, int, int]:
    """(min a·l + b·c, l, c) over the candidates, exact; ties broken by the least l."""
    af, bf = float(a), float(b)
    approx = af * lengths.astype(np.float64) + bf * counts.astype(np.float64)
    scale = float(np.max(abs(af) * lengths + abs(bf) * counts))
    keep = np.flatnonzero(approx <= approx.min() + 16 * _U * scale + 1e-300)
    den = a.denominator * b.denominator // gcd(a.denominator, b.denominator)
    ai, bi = a.numerator * (den // a.denominator), b.numerator * (den // b.denominator)
    best = None
    for i in keep.tolist():
        l, c = int(lengths[i]), int(counts[i])
        key = (ai * l + bi * c, l, c)
        if best is None or key < best:
            best = key
    assert best is not None  # keep holds the least approximation at least
    value, l, c = best
    return Fraction(value, den), l, c


@dataclass(frozen=True)
class PricingPoint:
    """The minimizer of N − λD: lengths, least counts, and F(λ) exactly."""

    lx: int
    ly: int
    cx: int
    cy: int
    value: Fraction


class ExactPricer:
    """min N − λD over the box (x_lo..x_hi) × (y_lo..y_hi), exactly (module docstring)."""

    def __init__(self, model: str, alpha: Fraction, ties: str, box: tuple[int, int, int, int]):
        x_lo, x_hi, y_lo, y_hi = box
        self.alpha = alpha
        xs = np.arange(x_lo, x_hi + 1, dtype=np.int64)
        ys = np.arange(y_lo, y_hi + 1, dtype=np.int64)
        self.x = _run_ends(xs, count_arrays(model, alpha, ties, xs, "x"))
        self.y = _run_ends(ys, count_arrays(model, alpha, ties, ys, "y"))

    @property
    def feasible(self) -> bool:
        return self.x[0].size > 0 and self.y[0].size > 0

    def solve(self, mu: Fraction, lam: Fraction) -> PricingPoint:
        """The exact minimizer of F(λ) = N − λD at dual price ``mu``."""
        alpha = self.alpha
        fx, lx, cx = _exact_min(1 + alpha - lam, mu, *self.x)
        fy, ly, cy = _exact_min(1 - lam, mu, *self.y)
        return PricingPoint(lx, ly, cx, cy, fx + fy - (2 + alpha))
