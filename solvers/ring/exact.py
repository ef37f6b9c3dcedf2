"""Exact asymptotic worst case (n → ∞) for SI and DI: a lower convex envelope.

A profile mixing patterns p with agent shares w_p sits, per agent, at the point
(Σ w_p c_p/ℓ_p, Σ w_p g_p/ℓ_p) (cost, half-welfare), i.e. in the convex hull of the pattern
points P_p = (c_p/ℓ_p, g_p/ℓ_p).  Arbitrarily long segments add two limit points:
long-x L_x = (0, 1+α) and long-y L_y = (α, 1) for SI, (0, 1) for DI (docs/model.md: what "worst case" means).  The exact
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

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import numpy as np

from .pricing_exact import count_arrays
from .segments import PatternCost, min_y_length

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


def _x_candidates(model: str, alpha: Fraction, ties: str) -> np.ndarray:
    """The first feasible lx of each run of equal x-count (point 3 of the docstring)."""
    p, q = alpha.numerator, alpha.denominator
    if p == 0:
        end = 3
    elif model == "SI":
        end = 2 * q // p + 2
    else:
        end = (q - p) // p + 2
    lengths = np.arange(1, end + 1, dtype=np.int64)
    counts = count_arrays(model, alpha, ties, lengths, "x")
    ok = counts >= 0
    lengths, counts = lengths[ok], counts[ok]
    first = np.concatenate([[True], np.diff(counts) != 0]) if lengths.size else np.zeros(0, bool)
    return lengths[first]


def _y_candidates(model: str, alpha: Fraction, ties: str) -> np.ndarray:
    """Both ends of each run of equal y-count over one period (points 1 and 2)."""
    first = min_y_length(model, alpha, ties)
    if model == "DI":
        return np.array([first], dtype=np.int64)
    last = first + alpha.denominator - 1
    cost = count_arrays(model, alpha, ties, np.arange(first - 1, last + 2, dtype=np.int64), "y")
    mid = cost[1:-1]
    keep = (mid != cost[:-2]) | (mid != cost[2:])
    keep[0] = keep[-1] = True
    return np.arange(first, last + 1, dtype=np.int64)[keep]


def candidate_patterns(model: str, alpha: Fraction, ties: str) -> list[PatternCost]:
    """The finite pattern set proven sufficient in the module docstring."""
    lx, ly, cx, cy = _candidate_arrays(model, alpha, ties)
    return [PatternCost(int(a), int(b), int(c), int(d)) for a, b, c, d in zip(lx, ly, cx, cy)]


def _candidate_arrays(model: str, alpha: Fraction, ties: str) -> tuple[np.ndarray, ...]:
    """(lx, ly, cx, cy) of the candidate set, feasible patterns only."""
    xs, ys = _x_candidates(model, alpha, ties), _y_candidates(model, alpha, ties)
    lx, ly = np.repeat(xs, ys.size), np.tile(ys, xs.size)
    cx, cy = count_arrays(model, alpha, ties, lx, "x"), count_arrays(model, alpha, ties, ly, "y")
    ok = (cx >= 0) & (cy >= 0)
    return lx[ok], ly[ok], cx[ok], cy[ok]


_HULL_TOLERANCE = 1e-13


def _near_lower_hull(cost: np.ndarray, value: np.ndarray) -> np.ndarray:
    """Indices of the points within 1e-13 of a lower hull computed in floats.

    The float hull's vertices are input points, so the chain through them lies on or
    above the exact lower hull up to rounding.  Coordinates are ≤ 2 and each is one
    correctly rounded quotient of integers below 2^53 (error ≤ 2^-52), and the chain's
    interpolation adds a few ulps, so the rounding is below 1e-14: every exact hull vertex
    passes the test, and the exact hull of the survivors equals the exact hull of all."""
    if cost.size < 64:
        return np.arange(cost.size)
    from scipy.spatial import ConvexHull, QhullError  # scipy.spatial takes 0.4 s to import

    order = np.lexsort((value, cost))
    c, v = cost[order], value[order]
    try:
        hull = ConvexHull(np.column_stack([c, v]))
    except QhullError:  # degenerate (collinear) input: no pre-filter
        return np.arange(cost.size)
    idx = np.sort(hull.vertices)
    chain: list[int] = []
    for i in idx:  # lower chain of the float hull vertices, by cost
        while (
            len(chain) >= 2
            and (
                (c[chain[-1]] - c[chain[-2]]) * (v[i] - v[chain[-2]])
                - (v[chain[-1]] - v[chain[-2]]) * (c[i] - c[chain[-2]])
            )
            <= 0
        ):
            chain.pop()
        chain.append(int(i))
    envelope = np.interp(c, c[chain], v[chain])
    keep = v <= envelope + _HULL_TOLERANCE
    keep[chain] = True
    return np.sort(order[keep])


def _sorted_by_cost_then_value(
    points_h: list[tuple[int, int, int, int | str]],
) -> list[tuple[int, int, int, int | str]]:
    """Sorted by (c/l, G/l) exactly.  The float quotient c/l (both below 2^53, correctly
    rounded) orders distinct costs exactly: two of them differ by at least 1/(l·l') > 1e-14
    (l < 10^7 here), far above the spacing of doubles below 1; equal costs give equal
    floats, and those groups (few points) are ordered by exact value."""
    pts = sorted(points_h, key=lambda t: t[0] / t[2])
    out, i = [], 0
    while i < len(pts):
        j = i + 1
        while j < len(pts) and pts[j][0] * pts[i][2] == pts[i][0] * pts[j][2]:
            j += 1
        out += pts[i:j] if j == i + 1 else sorted(pts[i:j], key=lambda t: Fraction(t[1], t[2]))
        i = j
    return out


def _homogeneous(points_h: list[tuple[int, int, int, int | str]]) -> list[tuple[int, int, int, int | str]]:
    """Lower hull of points given as (c, G, l): the point (c/l, G/l), l > 0, exact."""

    def cross(o, a, b) -> int:
        # sign of the 2-D cross product (a−o)×(b−o), scaled by the positive l_o·l_a·l_b
        return (
            o[0] * (a[1] * b[2] - a[2] * b[1]) - o[1] * (a[0] * b[2] - a[2] * b[0]) + o[2] * (a[0] * b[1] - a[1] * b[0])
        )

    pts = _sorted_by_cost_then_value(points_h)
    hull: list[tuple[int, int, int, int | str]] = []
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
    rows: list[tuple[int, int, int, int | str]] = [(0, q + p, q, "long-x")]  # (c, G, l, a candidate or a limit)
    rows.append((p, q, q, "long-y") if model == "SI" else (0, q, q, "long-y"))
    lx, ly, cx, cy = _candidate_arrays(model, alpha, ties)
    adv, length = cx + cy, lx + ly
    g_scaled = (q + p) * lx + q * ly - (2 * q + p)  # q·g
    keep = _near_lower_hull(adv / length, g_scaled / (q * length))
    rows += zip((q * adv[keep]).tolist(), g_scaled[keep].tolist(), (q * length[keep]).tolist(), keep.tolist())
    hull = _homogeneous(rows)
    vertices = []
    for c, g, l, src in hull:
        kind = src if isinstance(src, str) else "pattern"
        pattern = None if isinstance(src, str) else PatternCost(int(lx[src]), int(ly[src]), int(cx[src]), int(cy[src]))
        vertices.append(HullPoint(kind, Fraction(c, l), Fraction(g, l), pattern))
    # Keep the decreasing part: beyond the minimum, more budget buys nothing.
    best = min(range(len(vertices)), key=lambda i: (vertices[i].value, vertices[i].cost))
    return Envelope(alpha, tuple(vertices[: best + 1]))
