"""A proven lower bound on a forest's worst case by Lagrangian relaxation of the budget.

The forest DP (:mod:`solvers.graph.exact.forest`) keeps, per agent, a row per number of
adversaries: on a long path or under a hub with many subtrees those rows are its cost.
Pricing each adversary at λ instead removes them: with W(a) the welfare of a feasible
attack (a profile a that maximizes φ(·; S), uniquely under ``strict``) and |S| its
adversaries,

    L(λ) = min over feasible attacks of W(a) + λ|S|,   and   W* ≥ L(λ) − λB  for every λ ≥ 0,

since an attack within the budget pays at most λB for its adversaries.  L is computed by
the same dynamic program with one row (an own adversary adds λ to the welfare instead of a
row), and g(λ) = L(λ) − λB is concave and piecewise linear: the minimizer read back at λ
uses k adversaries, and g(λ) + (μ − λ)(k − B) ≥ g(μ) for every μ.  So the best λ is found
as the crossing of the tangents at two points whose minimizers use more and fewer than B
adversaries (Kelley's cutting planes), each λ a rational p/d evaluated exactly by scaling
the welfare by d.  A minimizer with k ≤ B adversaries is a feasible attack (re-validated by
a minimum cut by the caller); one with exactly B meets the bound, which proves it optimal.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import numba as nb
import numpy as np

from ..read.graphs import Graph
from .forest import KEPT_PARTIAL_BYTES
from .forest_kernel import INF
from .rooted import RootedForest, ScaledGame
from .tree_tables import merged_children, split_children

__all__ = ["LagrangianBound", "forest_lagrangian"]

MAX_ROUNDS = 40


@dataclass(frozen=True)
class LagrangianBound:
    """``bound``: a proven lower bound on the worst-case η; ``sx``, ``sy``: the best
    minimizer found within the budget (None if none), ``efficiency`` its η as the DP counts
    it; ``price``: the λ of the bound (per adversary, in welfare units of the game)."""

    bound: Fraction
    sx: np.ndarray | None
    sy: np.ndarray | None
    efficiency: Fraction | None
    price: Fraction
    rounds: int


@nb.njit(cache=True)
def _priced_own(P, plo, shift, allowed, price, lo, hi):
    """One-row :func:`~.forest_kernel.add_own`: the own adversary moves the margin by
    ``shift`` and costs ``price`` welfare."""
    out = np.full((1, hi - lo + 1), INF, dtype=np.int64)
    for i in range(P.shape[1]):
        v = P[0, i]
        if v >= INF:
            continue
        d = i + plo
        if d >= lo and v < out[0, min(d, hi) - lo]:
            out[0, min(d, hi) - lo] = v
        if allowed and d + shift >= lo and v + price < out[0, min(d + shift, hi) - lo]:
            out[0, min(d + shift, hi) - lo] = v + price
    return out


@nb.njit(cache=True)
def _find_priced_own(P, plo, shift, allowed, price, d, value, lo, hi):
    """(d1, s): the entry of P and own adversary s ∈ {0, 1} behind (margin ≥ d) = value."""
    for i in range(P.shape[1]):
        d1 = i + plo
        if P[0, i] == value and d1 >= lo and min(d1, hi) >= d:
            return d1, 0
        if allowed and P[0, i] + price == value and d1 + shift >= lo and min(d1 + shift, hi) >= d:
            return d1, 1
    return 0, -1


class _Priced:
    """The one-row DP at one price (``prices``: one per agent instead): tables, L, and the
    minimizer read back."""

    def __init__(
        self, game: ScaledGame, rooted: RootedForest, price: int, deadline: float | None, prices=None
    ):  # fmt: skip
        self.game, self.rooted = game, rooted
        self.prices = np.full(len(rooted.parent), price, np.int64) if prices is None else prices
        self.tables: list = [None] * len(rooted.parent)
        self.kept: list = [None] * len(rooted.parent)  # each agent's partials, for the read-back
        self.room = KEPT_PARTIAL_BYTES
        for v in rooted.order:
            if deadline is not None and time.perf_counter() > deadline:
                raise TimeoutError
            self.tables[v] = [self._table(v, a) for a in (0, 1)]
        self.roots = [(r, int(np.argmin([self.tables[r][a][0, 0] for a in (0, 1)]))) for r in rooted.roots]
        self.value = sum(int(self.tables[r][a][0, 0]) for r, a in self.roots)

    def _table(self, v: int, a: int) -> np.ndarray:
        keep = self.room > 0 and len(self.rooted.children[v]) > 0
        merged = merged_children(self.game, self.rooted, self.tables, v, a, 0, keep=keep)
        if keep:
            if self.kept[v] is None:
                self.kept[v] = [None, None]
            self.kept[v][a] = merged
            self.room -= merged[0].nbytes + sum(s[0].nbytes + s[2].nbytes for s in merged[2])
        P, plo, _, (lo, hi) = merged
        return _priced_own(P, plo, self.game.U[a], bool(self.game.allowed[v]), int(self.prices[v]), lo, hi)

    def minimizer(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """(sx, sy) of an attack behind L (0/1 per agent)."""
        game, rooted, tables = self.game, self.rooted, self.tables
        sx, sy = np.zeros(n, np.int64), np.zeros(n, np.int64)
        stack = [(r, a, game.st, int(tables[r][a][0, 0])) for r, a in self.roots]
        while stack:
            v, a, d, value = stack.pop()
            if self.kept[v] is not None and self.kept[v][a] is not None:
                P, plo, steps, (lo, hi) = self.kept[v][a]
            else:
                P, plo, steps, (lo, hi) = merged_children(game, rooted, tables, v, a, 0)
            price = int(self.prices[v])
            d1, own = _find_priced_own(P, plo, game.U[a], bool(game.allowed[v]), price, d, value, lo, hi)
            if own < 0:
                raise AssertionError("Lagrangian forest DP: no own choice behind a table entry")
            if own:
                (sx if a == 1 else sy)[v] = 1
            rest = value - own * price
            for c, ca, _, cd, cvalue in split_children(game, rooted, tables, v, a, steps, 0, d1, rest):
                stack.append((c, ca, cd, cvalue))
        return sx, sy


def _evaluate(graph, alpha, ties, weights, denominator, protected, rooted, price: Fraction, deadline, cheaper=None):
    """(L(λ) in welfare units, the minimizer's (sx, sy)) at λ = ``price``.  ``cheaper``
    (bool per agent) breaks the ties among the minimizers toward adversaries on those agents
    and away from the others: each agent's price moves by ∓1/M of a welfare unit, M > 2n,
    so the minimizer found is still one at λ."""
    game = ScaledGame(graph, alpha, weights, denominator, ties == "strict", protected)
    scale = 1 if cheaper is None else 2 * graph.n + 2
    game.welfare_scale = price.denominator * scale
    prices = None
    if cheaper is not None:
        prices = np.where(cheaper, price.numerator * scale - 1, price.numerator * scale + 1).astype(np.int64)
        game.price_class = np.asarray(cheaper, np.int64)  # identical leaves group only within a class
    dp = _Priced(game, rooted, price.numerator * scale, deadline, prices)
    if dp.value >= INF:
        return None, None
    sx, sy = dp.minimizer(graph.n)
    used = (sx + sy).astype(bool)
    welfare = dp.value - int(dp.prices[used].sum())  # the minimizer's welfare, in units of 1/(d·M)
    return Fraction(welfare, game.welfare_scale) + price * int(used.sum()), (sx, sy)


def forest_lagrangian(
    graph: Graph,
    alpha: Fraction,
    budget: int,
    ties: str,
    *,
    weights: np.ndarray | None = None,
    denominator: int = 1,
    protected: np.ndarray | None = None,
    deadline: float | None = None,
) -> LagrangianBound | None:
    """The best Lagrangian bound found before ``deadline`` (module docstring), or None when
    no λ was evaluated in time or no placement gives a feasible attack (``strict``)."""
    rooted = RootedForest(graph)
    p, q = alpha.numerator, alpha.denominator
    r = np.ones(graph.m, np.int64) if weights is None else np.asarray(weights, np.int64)
    total = int(r.sum()) * (q + p)  # all-x welfare in the game's units
    best = None  # (bound, price)
    attack = None  # (welfare, sx, sy)
    points: list[tuple[Fraction, Fraction, int]] = []  # (λ, g(λ), k − B)
    rounds = 0

    def probe(price: Fraction, cheaper=None) -> int | None:
        """Evaluate λ = ``price``: the minimizer's k (None: nothing feasible)."""
        nonlocal best, attack, rounds
        value, found = _evaluate(graph, alpha, ties, weights, denominator, protected, rooted, price, deadline, cheaper)
        rounds += 1
        if value is None or found is None:
            return None
        sx, sy = found
        k = int(sx.sum() + sy.sum())
        g = value - price * budget
        if best is None or g > best[0]:
            best = (g, price)
        if k <= budget and (attack is None or value - price * k < attack[0]):
            attack = (value - price * k, sx, sy)
        if cheaper is None:
            points.append((price, g, k - budget))
        return k

    try:
        if probe(Fraction(0)) is None or points[-1][2] <= 0:
            return _result(best, attack, total, rounds)
        top = Fraction(total + 1)  # dearer than all the welfare: no adversary is worth it
        if alpha > 0 or ties == "adversary":  # then L(top) = the welfare of all-x, known
            points.append((top, total - top * budget, -budget))
        elif probe(top) is None:
            return _result(best, attack, total, rounds)
        while rounds < MAX_ROUNDS:
            left = max((pt for pt in points if pt[2] > 0), key=lambda pt: pt[0])
            right = min((pt for pt in points if pt[2] < 0), key=lambda pt: pt[0], default=None)
            if right is None or any(pt[2] == 0 for pt in points):
                break
            (la, ga, sa), (lb, gb, sb) = left, right
            cross = (gb - ga + la * sa - lb * sb) / (sa - sb)  # where the two tangents meet
            if cross <= la or cross >= lb or any(pt[0] == cross for pt in points):
                break
            probe(_simple(cross, la, lb, {pt[0] for pt in points}))
        if best is not None and (attack is None or attack[0] > best[0]):
            price = best[1]
            below = max((pt[2] for pt in points if pt[2] < 0 and pt[0] > price), default=None)
            above = min((pt[2] for pt in points if pt[2] > 0 and pt[0] < price), default=None)
            ends = None if below is None or above is None else (below + budget, above + budget)
            _steer(lambda t: probe(price, _prefix(rooted, t)), len(rooted.order), budget, ends)
    except TimeoutError:
        pass
    return _result(best, attack, total, rounds)


def _simple(cross: Fraction, low: Fraction, high: Fraction, seen: set) -> Fraction:
    """The simplest price near the tangents' crossing: the first of its approximations with
    denominators 1, 2, 5, 10, 100 within a quarter of the bracket (low, high) of it, not yet
    probed; the crossing itself otherwise.  The best price is often a small integer in the
    game's units (4 or 5 at α = 3/10, 2 at α = 1/2), and any price inside the bracket keeps
    the cutting planes valid."""
    for d in (1, 2, 5, 10, 100):
        near = cross.limit_denominator(d)
        if low < near < high and abs(near - cross) <= (high - low) / 4 and near not in seen:
            return near
    return cross


def _prefix(rooted: RootedForest, t: int) -> np.ndarray:
    """The first t agents of ``rooted.order`` (children before parents), as a mask."""
    out = np.zeros(len(rooted.parent), bool)
    out[rooted.order[:t]] = True
    return out


def _steer(k_of, n: int, budget: int, ends: tuple[int, int] | None = None) -> None:
    """At the best price, minimizers that break ties toward adversaries on the first t
    agents: k_of(0) uses the fewest adversaries among them, k_of(n) the most.  Search t for
    a minimizer with exactly B (it meets the bound: proven), or the most within B, by
    regula falsi on a bracket k(t_lo) < B < k(t_hi) (Illinois: an end that stays twice
    counts half in the interpolation).  ``ends``: estimates of k(0) and k(n) (the k of
    the probes just above and below the price: k(0) is at least the first, k(n) at most
    the second), so the search starts inside the bracket without probing its ends."""
    if ends is None:
        k_hi = k_of(n)
        if k_hi is None or k_hi <= budget:
            return
        k_lo = k_of(0)
        if k_lo is None or k_lo >= budget:
            return
    else:
        k_lo, k_hi = ends
    t_lo, t_hi = 0, n
    f_lo, f_hi = Fraction(k_lo - budget), Fraction(k_hi - budget)  # the ends' weights, < 0 < weights
    side = 0
    while t_hi - t_lo > 1:
        t = t_lo + int(-f_lo * (t_hi - t_lo) / (f_hi - f_lo))
        t = min(max(t, t_lo + 1), t_hi - 1)
        k = k_of(t)
        if k is None or k == budget:
            return
        if k < budget:
            t_lo, f_lo = t, Fraction(k - budget)
            f_hi = f_hi / 2 if side < 0 else f_hi
            side = -1
        else:
            t_hi, f_hi = t, Fraction(k - budget)
            f_lo = f_lo / 2 if side > 0 else f_lo
            side = 1


def _result(best, attack, total: int, rounds: int) -> LagrangianBound | None:
    if best is None:
        return None
    bound = min(max(best[0], Fraction(0)) / total, Fraction(1))
    if attack is None:
        return LagrangianBound(bound, None, None, None, best[1], rounds)
    welfare, sx, sy = attack
    return LagrangianBound(bound, sx, sy, welfare / total, best[1], rounds)
