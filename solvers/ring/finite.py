"""Exact worst case on a finite n-ring with budget B = ⌊γn⌋ (SI and DI).

A profile with m ≥ 1 x-segments and m y-segments has half-welfare
Σg = (1+α)X + (n−X) − (2+α)m, where X is the number of x agents, and its cost is the sum
of its segments' costs (segments.py), whatever their order: on a ring any lists of m
x-lengths and m y-lengths interleave into one profile.  So, with α = p/q,

    min q·Σg = q·n + min_m [ p·X_m − (2q+p)·m ],
    X_m = min{ X : CX_m(X) + CY_m(n−X) ≤ B' },

where CX_m(X) (CY_m(Y)) is the least cost of m x- (y-)segments of total length X (Y) and
B' = B for SI, B − 1 for DI (the offensive adversary).  CX_m is non-increasing on its
domain (lengthening an x-segment never costs more) and CY_m non-decreasing (shortening a
y-segment never costs more), so each min-plus step reads one entry per run of equal
segment cost.  The profiles without segments are all-x (η = 1) and all-y (η = 1/(1+α));
all-y costs ⌈αn⌉ static y-adversaries (⌊αn⌋+1 strictly).

DI is a superset of SI (a static placement is a stationary policy), so its value is the
least of: the aggressive policies above, every static placement (the SI value), and all-y
held dynamically.  Under any policy that keeps a y-adversary on an x agent next to the
longest y run, every state but all-x has a zero-resistance path to all-y, so all-x and
all-y are the only recurrent classes; leaving all-x costs 1+2α (one flip with help, then
zero), so all-y is stochastically stable iff leaving all-y costs ≥ 1+2α (> strictly):
- one adversary (no defenders): leaving all-y costs exactly 2, so α ≤ 1/2 (α < 1/2);
- three (Definition 3 targeting all-y: two defenders on the ends of the longest y run
  plus the offensive one): leaving all-y costs exactly 2 + (n−2)(1−α) when that is below
  4.  The first flip costs 2; a path with no second step of cost ≥ 2 keeps one x run and
  one y run whose two ends are defended, so it needs n−2 flips of cost 1−α; any other path
  costs ≥ 4 > 1+2α.  So all-y is stable iff (n−2)(1−α) ≥ 2α−1 (unique iff >), which
  holds on every ring for α ≤ 2/3 and on rings long enough for any α < 1.
Both rules are checked against an exact resistance computation on small rings.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from typing import TYPE_CHECKING

from ..errors import InvalidInput
from .segments import (
    PatternCost,
    feasible_pattern_cost,
    pattern_half_welfare,
    si_all_y_cost,
    x_segment_cost,
    y_segment_cost,
)

__all__ = [
    "MAX_FINITE_N",
    "OFFENSIVE",
    "FiniteWorstCase",
    "all_y_option",
    "dynamic_budget",
    "single_pair_option",
    "finite_worst_case",
    "y_levels",
    "parse_offensive",
]

if TYPE_CHECKING:
    from ..segment_chains import Levels

OFFENSIVE = ("counted", "free")

PERIODIC_FROM_N = 600
"""Rings from this size take each y step as p running minima (:func:`y_levels`); smaller
ones run by run, which is as fast there and keeps numba out of a small query's start-up."""

MAX_FINITE_N = 2000
_INF = np.int64(1 << 40)


@dataclass(frozen=True)
class FiniteWorstCase:
    """The worst ring profile found: its shape, patterns and the adversaries it uses."""

    efficiency: Fraction
    shape: str  # "all-x", "all-y" or "patterns"
    patterns: tuple[tuple[PatternCost, int], ...]  # (pattern, repetitions)
    adversaries: int
    policy: str  # "none", "static", "aggressive", "frontier"


def _runs(cost: list[int | None], n: int) -> list[tuple[int, int, int]]:
    """Maximal runs (first, last, cost) of equal finite cost over lengths 1..n."""
    runs: list[tuple[int, int, int]] = []
    for length in range(1, n + 1):
        c = cost[length]
        if c is None:
            continue
        if runs and runs[-1][2] == c and runs[-1][1] == length - 1:
            runs[-1] = (runs[-1][0], length, c)
        else:
            runs.append((length, length, c))
    return runs


def _x_step(prev: np.ndarray, runs, start: int) -> np.ndarray:
    """CX_m from CX_{m−1} (INF below ``start``, non-increasing above): l = run's first."""
    n1 = prev.size
    new = np.full(n1, _INF, dtype=np.int64)
    for a, _b, v in runs:
        if start + a < n1:
            seg = prev[start : n1 - a] + v
            np.minimum(new[start + a :], seg, out=new[start + a :])
    return new


def _y_step(prev: np.ndarray, runs, start: int) -> np.ndarray:
    """CY_m from CY_{m−1} (INF below ``start``, non-decreasing above): l as long as allowed."""
    n1 = prev.size
    new = np.full(n1, _INF, dtype=np.int64)
    for a, b, v in runs:
        if start + a >= n1:
            continue
        total = np.arange(start + a, n1)
        cand = prev[np.maximum(total - b, start)] + v
        np.minimum(new[start + a :], cand, out=new[start + a :])
    return new


def y_levels(model: str, alpha: Fraction, ties: str, n: int) -> Levels | None:
    """The y-segment cost by its levels (:class:`solvers.segment_chains.Levels`), lengths up
    to n + q + 2 so that the period p of its levels (c_y(l + q) = c_y(l) + p) is seen past n;
    None below ``PERIODIC_FROM_N``."""
    if n < PERIODIC_FROM_N:
        return None
    from ..segment_chains import Levels

    top = n + alpha.denominator + 2
    cost = np.full(top + 1, _INF, dtype=np.int64)
    for length in range(1, top + 1):
        c = y_segment_cost(model, length, alpha, ties)
        cost[length] = _INF if c is None else c
    return Levels.longest(cost, alpha.numerator, alpha.denominator)


def _tables(xr, yr, n: int, m_max: int, ylv: Levels | None = None) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """CX_m and CY_m for m = 1..m_max (index m−1), from the runs of segment costs; with
    ``ylv`` (:func:`y_levels`) each CY step is :func:`solvers.segment_chains.grow_longest`,
    O(p·n) instead of O(runs·n)."""
    if ylv is not None:
        from ..segment_chains import grow_longest
    CX, CY = [_run_array(xr, n)], [_run_array(yr, n)]
    for m in range(2, m_max + 1):
        CX.append(_x_step(CX[-1], xr, (m - 1) * xr[0][0]))
        start = (m - 1) * yr[0][0]  # CY_{m−1} is infinite below
        CY.append(_y_step(CY[-1], yr, start) if ylv is None else grow_longest(CY[-1], start, ylv))
    return CX, CY


def _run_array(runs, n: int) -> np.ndarray:
    arr = np.full(n + 1, _INF, dtype=np.int64)
    for a, b, v in runs:
        arr[a : b + 1] = v
    return arr


def _backtrack_x(CX, runs, m, X) -> list[int]:
    lengths = []
    while m > 1:
        prev, target = CX[m - 2], CX[m - 1][X]
        a = next(a for a, _b, v in runs if X - a >= 0 and prev[X - a] + v == target)
        lengths.append(a)
        X -= a
        m -= 1
    return lengths + [X]


def _backtrack_y(CY, runs, m, Y, ly_min) -> list[int]:
    lengths = []
    while m > 1:
        prev, target, start = CY[m - 2], CY[m - 1][Y], (m - 1) * ly_min
        for a, b, v in runs:
            idx = max(Y - b, start)
            if idx <= Y - a and prev[idx] + v == target:
                lengths.append(Y - idx)
                Y = idx
                break
        m -= 1
    return lengths + [Y]


def _best_patterns(model, n, alpha, ties, avail):
    """min over m ≥ 1 of p·X − (2q+p)·m with the chosen segment lengths, or None."""
    p, q = alpha.numerator, alpha.denominator
    xr = _runs([None] + [x_segment_cost(model, l, alpha, ties) for l in range(1, n + 1)], n)
    yr = _runs([None] + [y_segment_cost(model, l, alpha, ties) for l in range(1, n + 1)], n)
    if avail <= 0 or not xr or not yr:
        return None
    min_pair_cost = min(v for *_, v in xr) + min(v for *_, v in yr)
    m_max = min(n // (xr[0][0] + yr[0][0]), avail // max(min_pair_cost, 1))
    if m_max < 1:
        return None
    CX, CY = _tables(xr, yr, n, m_max, y_levels(model, alpha, ties, n))
    best = None
    for m in range(1, m_max + 1):
        total = CX[m - 1] + CY[m - 1][::-1]  # total[X] = CX_m(X) + CY_m(n − X)
        ok = np.nonzero(total <= avail)[0]
        if ok.size == 0:
            continue
        X = int(ok[0])
        score = p * X - (2 * q + p) * m
        if best is None or score < best[0]:
            best = (score, m, X, int(total[X]))
    if best is None:
        return None
    _, m, X, used = best
    lxs = _backtrack_x(CX, xr, m, X)
    lys = _backtrack_y(CY, yr, m, n - X, yr[0][0])
    return best[0], used, lxs, lys


def _pattern_result(model, n, alpha, ties, avail, policy, extra) -> FiniteWorstCase | None:
    found = _best_patterns(model, n, alpha, ties, avail)
    if found is None:
        return None
    score, used, lxs, lys = found
    q = alpha.denominator
    eff = Fraction(q * n + score, q) / ((1 + alpha) * n)
    pairs = Counter(zip(sorted(lxs), sorted(lys)))
    pats = tuple((feasible_pattern_cost(model, lx, ly, alpha, ties), r) for (lx, ly), r in sorted(pairs.items()))
    assert sum(pc.adversaries * r for pc, r in pats) == used
    return FiniteWorstCase(eff, "patterns", pats, used + extra, policy)


def single_pair_option(model, alpha, ties, n, avail, policy, extra) -> FiniteWorstCase | None:
    """The best profile with one x- and one y-segment, costed as a ring's only segments
    (for DI an x-segment at the tie α(lx−1) = 1−α needs no defence then; segments.py)."""
    best = None
    for lx in range(1, n):
        cx = x_segment_cost(model, lx, alpha, ties, single=True)
        cy = y_segment_cost(model, n - lx, alpha, ties)
        if cx is None or cy is None or cx + cy > avail:
            continue
        key = (pattern_half_welfare(lx, n - lx, alpha), cx + cy)
        if best is None or key < best[0]:
            best = (key, PatternCost(lx, n - lx, cx, cy))
    if best is None:
        return None
    (half, used), pc = best
    return FiniteWorstCase(half / ((1 + alpha) * n), "patterns", ((pc, 1),), used + extra, policy)


def _dynamic_all_y_options(n, alpha, ties) -> list[tuple[int, str]]:
    """(adversaries, policy) of the dynamic policies that hold all-y (module docstring)."""

    def holds(slack: Fraction) -> bool:  # leaving all-y costs slack more than entering it
        return slack >= 0 if ties == "adversary" else slack > 0

    options = []
    if holds(1 - 2 * alpha):
        options.append((1, "frontier"))
    if holds((n - 2) * (1 - alpha) - (2 * alpha - 1)):
        options.append((3, "aggressive"))
    return options


def all_y_option(model, n, alpha, ties, budget, dynamic_budget=None) -> FiniteWorstCase | None:
    """The cheapest way to hold all-y within ``budget`` (static; DI also dynamic, within
    ``dynamic_budget``, by default the same), or None."""
    dynamic_budget = budget if dynamic_budget is None else dynamic_budget
    options = [(c, p) for c, p in [(si_all_y_cost(n, alpha, ties), "static")] if c <= budget]
    if model == "DI":
        options += [(c, p) for c, p in _dynamic_all_y_options(n, alpha, ties) if c <= dynamic_budget]
    if not options:
        return None
    cost, policy = min(options)
    return FiniteWorstCase(1 / (1 + alpha), "all-y", (), cost, policy)


def parse_offensive(offensive: object, model: str, n: int | None) -> str:
    """ "counted" (default) or "free"; "free" applies to DI on a finite ring only."""
    if offensive not in OFFENSIVE:
        raise InvalidInput("offensive", f"must be one of {', '.join(OFFENSIVE)}, got {offensive!r}")
    if offensive == "free" and (model != "DI" or n is None):
        raise InvalidInput("offensive", "'free' applies to DI on a finite ring (give n)")
    return offensive


def dynamic_budget(budget: int, offensive: str) -> int:
    """Adversaries a dynamic (DI) policy may use: ⌊γn⌋, or one more when the offensive
    adversary is not counted (``offensive="free"``, the reading under which the paper's
    Table 1 shows 0.5730 for DI α = 0.3, n = 20); never any at budget 0."""
    return budget + 1 if offensive == "free" and budget > 0 else budget


def finite_worst_case(
    model: str, alpha: Fraction, budget: int, n: int, ties: str, offensive: str = "counted"
) -> FiniteWorstCase:
    """The exact minimum efficiency over every profile of the n-ring (arguments checked).

    ``offensive="free"`` (DI) lets the dynamic policies use one adversary beyond
    ``budget`` (:func:`dynamic_budget`); static placements keep ``budget``."""
    options = [FiniteWorstCase(Fraction(1), "all-x", (), 0, "none")]
    dyn = dynamic_budget(budget, offensive)
    if model == "DI":
        options.append(finite_worst_case("SI", alpha, budget, n, ties))
        agg = _pattern_result("DI", n, alpha, ties, dyn - 1, "aggressive", 1)
        single = single_pair_option("DI", alpha, ties, n, dyn - 1, "aggressive", 1)
        options += [single] if single is not None else []
    else:
        agg = _pattern_result("SI", n, alpha, ties, budget, "static", 0)
    all_y = all_y_option(model, n, alpha, ties, budget, dyn)
    options += [o for o in (agg, all_y) if o is not None]
    return min(options, key=lambda o: (o.efficiency, o.adversaries))
