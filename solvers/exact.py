"""Exact asymptotic worst case (n → ∞) for SI and DI: a lower convex envelope.

A profile mixing patterns p with agent shares w_p sits, per agent, at the point
(Σ w_p c_p/ℓ_p, Σ w_p g_p/ℓ_p) (cost, half-welfare), i.e. in the convex hull of the pattern
points P_p = (c_p/ℓ_p, g_p/ℓ_p).  Arbitrarily long segments add two limit points:
long-x L_x = (0, 1+α) and long-y L_y = (α, 1) for SI, (0, 1) for DI (SPEC §5).  The exact
infimum of the efficiency over all ring sizes at budget γ is

    η*(γ) = E(γ)/(1+α),   E(γ) = min{ y : (c, y) ∈ hull, c ≤ γ },

attained by at most two hull vertices (property 2B), and E(0) = 1+α (no adversary at all).

**Why a finite candidate set is exact.**  Write a pattern as the vector v = (ℓ, c, g);
its point is (c/ℓ, g/ℓ) and v + v' mixes the two points with weights ℓ, ℓ'.
Let α = p/q in lowest terms.

1. SI y-cost is periodic: c_y(ly+q) = c_y(ly) + p (both conventions), so
   v(lx, ly+q) = v(lx, ly) + q·(1, α, 1) and P(lx, ly+q) lies on the segment from
   P(lx, ly) to L_y.  Feasibility is monotone in ly (ly ≥ ℓ*), so ly ∈ [ℓ*, ℓ*+q−1].
2. Where c_y is constant on a run ly ∈ [a, b], v(lx, ly+1) = v(lx, ly) + (1, 0, 1): the
   points of the run are collinear and ordered, so only the run's ends a and b can be hull
   vertices.  For DI c_y ≡ 2, the direction (1, 0, 1) is L_y itself and ly = ℓ* suffices.
3. c_x is non-increasing in lx and constant on runs; inside a run
   v(lx+1, ly) = v(lx, ly) + (1, 0, 1+α), the direction of L_x, so only the first feasible
   lx of each run matters.  c_x takes at most three values, and is constant beyond
   lx = ⌊2/α⌋ + 2 (SI) or ⌊(1−α)/α⌋ + 2 (DI).

Hence the candidate set has at most 3·2q patterns (SI) or 2 (DI); the envelope is a
convex hull computed in exact integer arithmetic.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

from .segments import PatternCost, min_y_length, pattern_cost, x_segment_cost, y_segment_cost

__all__ = ["HullPoint", "Envelope", "candidate_patterns", "asymptotic_envelope"]


@dataclass(frozen=True)
class HullPoint:
    """A point of the per-agent (cost, half-welfare) plane: a pattern or a limit."""

    kind: str  # "pattern", "long-x", "long-y"
    cost: Fraction  # adversaries per agent
    value: Fraction  # half-welfare per agent
    pattern: PatternCost | None = None


@dataclass(frozen=True)
class Envelope:
    """The lower hull of all achievable per-agent points for one (model, α, ties)."""

    alpha: Fraction
    vertices: tuple[HullPoint, ...]  # sorted by cost, value strictly decreasing

    def evaluate(self, gamma: Fraction) -> tuple[Fraction, tuple[tuple[HullPoint, Fraction], ...]]:
        """E(γ) and the hull vertices used with their agent shares (summing to 1)."""
        verts = self.vertices
        if gamma == 0 or len(verts) == 1:
            return verts[0].value, ((verts[0], Fraction(1)),)
        for left, right in zip(verts, verts[1:]):
            if gamma < right.cost:
                if gamma == left.cost:
                    return left.value, ((left, Fraction(1)),)
                w_left = (right.cost - gamma) / (right.cost - left.cost)
                value = w_left * left.value + (1 - w_left) * right.value
                return value, ((left, w_left), (right, 1 - w_left))
        return verts[-1].value, ((verts[-1], Fraction(1)),)


def _first_of_each_run(cost: Callable[[int], int | None], start: int, end: int) -> list[int]:
    """The first feasible length of each run of equal cost in [start, end]."""
    firsts: list[int] = []
    seen: set[int] = set()
    for length in range(start, end + 1):
        c = cost(length)
        if c is not None and c not in seen:
            seen.add(c)
            firsts.append(length)
    return firsts


def _x_candidates(model: str, alpha: Fraction, ties: str) -> list[int]:
    p, q = alpha.numerator, alpha.denominator
    if p == 0:
        end = 3
    elif model == "SI":
        end = 2 * q // p + 2
    else:
        end = (q - p) // p + 2
    return _first_of_each_run(lambda lx: x_segment_cost(model, lx, alpha, ties), 1, end)


def _y_candidates(model: str, alpha: Fraction, ties: str) -> list[int]:
    first = min_y_length(model, alpha, ties)
    if model == "DI":
        return [first]
    last = first + alpha.denominator - 1
    cost = [y_segment_cost(model, ly, alpha, ties) for ly in range(first - 1, last + 2)]
    keep = []
    for i, ly in enumerate(range(first, last + 1), start=1):
        if ly in (first, last) or cost[i] != cost[i - 1] or cost[i] != cost[i + 1]:
            keep.append(ly)
    return keep


def candidate_patterns(model: str, alpha: Fraction, ties: str) -> list[PatternCost]:
    """The finite pattern set proven sufficient in the module docstring."""
    out = []
    for lx in _x_candidates(model, alpha, ties):
        for ly in _y_candidates(model, alpha, ties):
            pc = pattern_cost(model, lx, ly, alpha, ties)
            if pc is not None:
                out.append(pc)
    return out


def _homogeneous(points_h: list[tuple[int, int, int, object]]) -> list[tuple[int, int, int, object]]:
    """Lower hull of points given as (c, G, l): the point (c/l, G/l), l > 0, exact."""
    def cross(o, a, b) -> int:
        # sign of the 2-D cross product (a−o)×(b−o), scaled by the positive l_o·l_a·l_b
        return (o[0] * (a[1] * b[2] - a[2] * b[1]) - o[1] * (a[0] * b[2] - a[2] * b[0])
                + o[2] * (a[0] * b[1] - a[1] * b[0]))

    pts = sorted(points_h, key=lambda t: (Fraction(t[0], t[2]), Fraction(t[1], t[2])))
    hull: list[tuple[int, int, int, object]] = []
    for pt in pts:
        if hull and hull[-1][0] * pt[2] == pt[0] * hull[-1][2]:
            continue  # same cost, larger value: never on the lower hull
        while len(hull) >= 2 and cross(hull[-2], hull[-1], pt) <= 0:
            hull.pop()
        hull.append(pt)
    return hull


@lru_cache(maxsize=512)
def asymptotic_envelope(model: str, alpha: Fraction, ties: str) -> Envelope:
    """The lower envelope for SI or DI; E(γ) of the result is the exact infimum."""
    p, q = alpha.numerator, alpha.denominator
    rows: list[tuple[int, int, int, object]] = [(0, q + p, q, "long-x")]
    rows.append((p, q, q, "long-y") if model == "SI" else (0, q, q, "long-y"))
    for pc in candidate_patterns(model, alpha, ties):
        g_scaled = (q + p) * pc.lx + q * pc.ly - (2 * q + p)  # q·g
        rows.append((q * pc.adversaries, g_scaled, q * pc.length, pc))
    hull = _homogeneous(rows)
    vertices = []
    for c, g, l, src in hull:
        kind = src if isinstance(src, str) else "pattern"
        pattern = None if isinstance(src, str) else src
        vertices.append(HullPoint(kind, Fraction(c, l), Fraction(g, l), pattern))
    # Keep the decreasing part: beyond the minimum, more budget buys nothing.
    best = min(range(len(vertices)), key=lambda i: (vertices[i].value, vertices[i].cost))
    return Envelope(alpha, tuple(vertices[: best + 1]))
