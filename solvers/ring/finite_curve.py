"""Exact finite-n worst cases for many budgets at once (a curve along γ on one n-ring).

:mod:`solvers.ring.finite` minimizes q·Σg = q·n + min_m [p·X_m − (2q+p)·m] for one budget B',
with X_m(B') = min{X : T_m(X) ≤ B'} and T_m(X) = CX_m(X) + CY_m(n−X).  The tables CX_m,
CY_m do not depend on the budget, so they are built once.  With P_m(X) = min_{X' ≤ X}
T_m(X') (non-increasing), X_m(B') is the first X with P_m(X) ≤ B': one binary search per
(m, budget).  The least score over m (the least m among equal scores, as in finite.py)
gives the segment value for every budget; the other options (all-x, all-y, DI's static
placements and single-pair profiles) are added as in :func:`finite.finite_worst_case`.
Only the efficiencies are returned (the patterns of one budget come from finite.py).
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from .finite import _INF, _runs, _tables, all_y_option, dynamic_budget, y_levels
from .segments import pattern_half_welfare, x_segment_cost, y_segment_cost

__all__ = ["finite_efficiencies"]


def _segment_scores(model, n, alpha, ties, avail: np.ndarray) -> list[Fraction | None]:
    """Least efficiency of segment profiles within each budget of ``avail`` (None: none)."""
    p, q = alpha.numerator, alpha.denominator
    xr = _runs([None, *(x_segment_cost(model, l, alpha, ties) for l in range(1, n + 1))], n)
    yr = _runs([None, *(y_segment_cost(model, l, alpha, ties) for l in range(1, n + 1))], n)
    out: list[Fraction | None] = [None] * avail.size
    if not xr or not yr or avail.max(initial=0) <= 0:
        return out
    min_pair_cost = max(min(v for *_, v in xr) + min(v for *_, v in yr), 1)
    m_max = min(n // (xr[0][0] + yr[0][0]), int(avail.max()) // min_pair_cost)
    if m_max < 1:
        return out
    CX, CY = _tables(xr, yr, n, m_max, y_levels(model, alpha, ties, n))
    best = np.full(avail.size, np.iinfo(np.int64).max, dtype=np.int64)
    for m in range(1, m_max + 1):
        prefix = np.minimum.accumulate(CX[m - 1] + CY[m - 1][::-1])
        X = np.searchsorted(-prefix, -avail, side="left")  # first X with prefix[X] ≤ avail
        ok = (X <= n) & (avail > 0)
        ok[ok] &= prefix[X[ok]] < _INF
        score = np.where(ok, p * X - (2 * q + p) * m, np.iinfo(np.int64).max)
        best = np.minimum(best, score)
    for i, s in enumerate(best.tolist()):
        if s != np.iinfo(np.int64).max:
            out[i] = Fraction(q * n + s, q) / ((1 + alpha) * n)
    return out


def _single_pair_scores(model, alpha, ties, n, avail: np.ndarray) -> list[Fraction | None]:
    """finite.single_pair_option's efficiency for every budget of ``avail``."""
    entries = []
    for lx in range(1, n):
        cx = x_segment_cost(model, lx, alpha, ties, single=True)
        cy = y_segment_cost(model, n - lx, alpha, ties)
        if cx is not None and cy is not None:
            entries.append((pattern_half_welfare(lx, n - lx, alpha), cx + cy))
    if not entries:
        return [None] * avail.size
    entries.sort()
    cheapest = np.minimum.accumulate(np.array([c for _, c in entries], dtype=np.int64))
    first = np.searchsorted(-cheapest, -avail, side="left")
    return [entries[i][0] / ((1 + alpha) * n) if i < len(entries) else None for i in first.tolist()]


def finite_efficiencies(
    model: str, alpha: Fraction, budgets: list[int], n: int, ties: str, offensive: str = "counted"
) -> list[Fraction]:
    """``finite_worst_case(model, alpha, b, n, ties, offensive).efficiency`` for every b."""
    b = np.array(budgets, dtype=np.int64)
    dyn = np.array([dynamic_budget(x, offensive) for x in budgets], dtype=np.int64)
    rows = [_segment_scores("SI", n, alpha, ties, b)]
    if model == "DI":
        rows.append(_segment_scores("DI", n, alpha, ties, dyn - 1))
        rows.append(_single_pair_scores("DI", alpha, ties, n, dyn - 1))
    out = []
    for i, budget in enumerate(budgets):
        options = [Fraction(1)] + [v for row in rows if (v := row[i]) is not None]
        all_y = all_y_option(model, n, alpha, ties, budget, int(dyn[i]))
        if all_y is not None:
            options.append(all_y.efficiency)
        out.append(min(options))
    return out
