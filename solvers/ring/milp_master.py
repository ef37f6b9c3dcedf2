"""The restricted master LP of the column generation in :mod:`solvers.ring.milp`, in rationals.

    min Σ w_j·v_j  s.t.  Σ w_j·c_j ≤ γ,  Σ w_j = 1,  w ≥ 0      (columns j = (c_j, v_j))

Two rows: an optimal basis holds one column with c ≤ γ, or two with c_i < γ < c_j mixed
so that the budget is spent exactly; both are enumerated.  The dual
max π − μγ  s.t.  π − μ·c_j ≤ v_j, μ ≥ 0  is read off the optimal basis:
- a pair (i, j): the line through both, μ = (v_i − v_j)/(c_j − c_i);
- one column k: the least μ ≥ 0 with π = v_k + μ·c_k above no column right of γ,
  μ = max(0, max_{c_j > γ} (v_k − v_j)/(c_j − γ)) (a column left of γ lying below the
  line would contradict the optimality of k).
Dual feasibility is then checked exactly on every column.
"""

from __future__ import annotations

from fractions import Fraction

from ..errors import SolverFailure
from .exact import HullPoint
from .segments import PatternCost, pattern_half_welfare

__all__ = ["Master"]


class Master:
    """Columns found so far, starting with the long-x and long-y limits."""

    def __init__(self, model: str, alpha: Fraction):
        self.alpha = alpha
        long_y_cost = alpha if model == "SI" else Fraction(0)
        self.columns = [HullPoint("long-x", Fraction(0), 1 + alpha), HullPoint("long-y", long_y_cost, Fraction(1))]
        self._seen: set[tuple[int, int]] = set()

    def patterns(self) -> list[PatternCost]:
        return [col.pattern for col in self.columns if col.pattern is not None]

    def add(self, pc: PatternCost) -> bool:
        """Add a pattern column; False if it was already there."""
        if (pc.lx, pc.ly) in self._seen:
            return False
        self._seen.add((pc.lx, pc.ly))
        value = pattern_half_welfare(pc.lx, pc.ly, self.alpha) / pc.length
        self.columns.append(HullPoint("pattern", Fraction(pc.adversaries, pc.length), value, pc))
        return True

    def solve(self, gamma: Fraction):
        """(value, ((column, share), ...), μ, π) of the restricted master."""
        cols = self.columns
        best: tuple[Fraction, int, tuple[tuple[HullPoint, Fraction], ...]] | None = None
        for k in cols:
            if k.cost <= gamma and (best is None or (k.value, 1) < best[:2]):
                best = (k.value, 1, ((k, Fraction(1)),))
        assert best is not None  # the long-x column costs nothing
        for i in cols:
            if i.cost >= gamma:
                continue
            for j in cols:
                if j.cost <= gamma:
                    continue
                w = (j.cost - gamma) / (j.cost - i.cost)
                value = w * i.value + (1 - w) * j.value
                if value < best[0]:
                    best = (value, 2, ((i, w), (j, 1 - w)))
        value, size, mix = best
        if size == 2:
            (i, _), (j, _) = mix
            mu = (i.value - j.value) / (j.cost - i.cost)
            pi = i.value + mu * i.cost
        else:
            k = mix[0][0]
            mu = max([Fraction(0)] + [(k.value - j.value) / (j.cost - gamma) for j in cols if j.cost > gamma])
            pi = k.value + mu * k.cost
        if any(pi - mu * c.cost > c.value for c in cols) or pi - mu * gamma != value:
            raise SolverFailure("master duals are not optimal")
        return value, mix, mu, pi
