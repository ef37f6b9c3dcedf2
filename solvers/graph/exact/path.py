"""The informed static adversary on an unweighted path, exactly, by its segments.

A profile of the path 1..n is a sequence of segments of alternating action; by the
decomposition of :mod:`solvers.graph.exact.path_segments` it is held iff each segment is,
by adversaries of its own, so its cost is the sum of its segments' costs.  A segment's cost
depends on its action, its length and its class: *inner* (both neighbours of the other
action), *end* (the path's end on one side) or *whole*.  Its welfare is that of its inner
edges; with X agents at x in m_x x-segments and m_y y-segments the scaled welfare is

    q·n + p·X − (q + p)·m_x − q·m_y          (α = p/q, all-x: (q + p)(n − 1)),

so, as on the ring (:mod:`solvers.ring.finite`), for each count of segments the adversary
wants the fewest x agents its budget allows:

    X* = min{X : CX(X) + CY(n − X) ≤ B},

CX (CY) the least cost of the x- (y-) segments of total length X (n − X), the (min, +)
power of the inner cost seeded with the end segments (:mod:`solvers.segment_chains`).
A path with ≥ 2 segments starts and ends with an end segment: x…y (m x- and m y-segments),
x…x (m + 1 and m), y…y (m and m + 1); one segment is all-x or all-y.  Every count m is
tried; the least welfare wins (ties: fewer adversaries).  The segments' lengths are read
back from the chains (recomputed from checkpoints every ``CHECKPOINT`` counts), each
segment's adversaries from its scan.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from .path_segments import COST_INF, SegmentGame, segment_costs, segment_placement
from ...segment_chains import Levels, grow_longest, grow_shortest, split_last

__all__ = ["CELL_RATE", "MAX_SCAN_CELLS", "PathAttack", "path_order", "path_seconds", "solve_path"]

MAX_SCAN_CELLS = 5 * 10**7
"""Largest (path length + q) × scan window a segment scan may take; α with a larger
denominator on a long path is left to the other methods."""

CHECKPOINT = 64

CELL_RATE = 8e8
"""Cells a second the chains' steps are budgeted at (measured on this project's 2-core
machine: bench/RESULTS.md); a path whose budget exceeds its deadline is left to the others."""


@dataclass(frozen=True)
class PathAttack:
    """The optimum in path order: segments as (action "x"/"y", length), adversaries 0/1."""

    segments: tuple[tuple[str, int], ...]
    sx: np.ndarray
    sy: np.ndarray
    welfare: int  # scaled by q
    total: int  # (q + p)(n − 1)

    @property
    def efficiency(self) -> Fraction:
        return Fraction(self.welfare, self.total)


def path_order(graph: Graph) -> list[int] | None:
    """The agents in path order when ``graph`` is one unweighted path of 2 or more agents
    (every weight 1: a weight scales an edge's payoffs but not the adversaries' bonus), else
    None."""
    n = graph.n
    if n < 2 or graph.m != n - 1 or graph.degrees.max() > 2:
        return None
    if graph.weighted and (graph.edge_weights != graph.weight_scale).any():
        return None
    indptr, indices = graph.csr
    ends = np.nonzero(graph.degrees == 1)[0]
    if ends.size != 2:
        return None
    order, prev, cur = [int(ends[0])], -1, int(ends[0])
    while len(order) < n:
        nxt = [int(u) for u in indices[indptr[cur] : indptr[cur + 1]] if u != prev]
        if not nxt:
            return None
        prev, cur = cur, nxt[0]
        order.append(cur)
    return order if len(set(order)) == n else None


class _Side:
    """One action's segment costs by class (inner, end), as :class:`Levels`."""

    def __init__(self, kind: str, n: int, p: int, q: int, strict: bool):
        self.kind, self.n = kind, n
        self.game = SegmentGame.of(kind, p, q, strict)
        costs = segment_costs(self.game, n + q + 2 if kind == "y" else n)
        self.whole = int(costs.whole[n])
        if kind == "y":
            self.inner, self.end = Levels.longest(costs.inner, p, q), Levels.longest(costs.end, p, q)
        else:
            self.inner, self.end = Levels.shortest(costs.inner), Levels.shortest(costs.end)

    def grow(self, prev: np.ndarray, start: int, levels: Levels) -> np.ndarray:
        fit = grow_longest if self.kind == "y" else grow_shortest
        return fit(prev, start, levels)

    def cost(self, levels: Levels) -> np.ndarray:
        return levels.cost[: self.n + 1]

    def monotone(self) -> bool:
        """Are both costs monotone (y up, x down) on one interval of lengths that can be held?"""
        for levels in (self.inner, self.end):
            held = np.nonzero(levels.cost < COST_INF)[0]
            if held.size == 0:
                continue
            steps = np.diff(levels.cost[held])
            if held[-1] - held[0] + 1 != held.size or (steps < 0 if self.kind == "y" else steps > 0).any():
                return False
        return True


class _Chain:
    """C_m for m = ``count``, ``count`` + 1, …: one action's segments with ``ends`` end
    segments and the rest inner; every ``CHECKPOINT``-th table kept for the read-back."""

    def __init__(self, side: _Side, ends: int):
        self.side, self.ends = side, ends
        n = side.n
        if ends == 0:
            self.C, self.start, self.count = side.cost(side.inner).copy(), side.inner.first, 1
        elif ends == 1:
            self.C, self.start, self.count = side.cost(side.end).copy(), side.end.first, 1
        else:
            self.C = side.grow(side.cost(side.end), side.end.first, side.end)
            self.start, self.count = 2 * side.end.first, 2
        self.seed_count = self.count
        self.C = self.C[: n + 1]
        self.kept = {self.count: (self.C, self.start)}

    @property
    def least(self) -> int:
        return int(self.C.min()) if self.start <= self.side.n else int(COST_INF)

    def advance(self) -> None:
        self.C = self.side.grow(self.C, self.start, self.side.inner)
        self.start += self.side.inner.first
        self.count += 1
        if (self.count - self.seed_count) % CHECKPOINT == 0:
            self.kept[self.count] = (self.C, self.start)

    def table(self, count: int) -> tuple[np.ndarray, int]:
        """(C_count, its start), recomputed with its block from the checkpoint before it."""
        base = max(c for c in self.kept if c <= count)
        if getattr(self, "_block_base", None) != base:
            C, start = self.kept[base]
            block = [(C, start)]
            for _ in range(CHECKPOINT - 1):
                C = self.side.grow(C, start, self.side.inner)
                start += self.side.inner.first
                block.append((C, start))
            self._block_base, self._block = base, block
        return self._block[count - base]

    def lengths(self, count: int, total: int) -> tuple[list[int], list[int]]:
        """(end lengths, inner lengths) of a least-cost set of ``count`` segments of ``total``."""
        side, inner = self.side, []
        want = int(self.table(count)[0][total])
        for c in range(count, self.seed_count, -1):
            prev, start = self.table(c - 1)
            length = split_last(prev, start, side.cost(side.inner), total, want)
            inner.append(length)
            want -= int(side.inner.cost[length])
            total -= length
        if self.ends == 0:
            return [], inner + [total]
        if self.ends == 1:
            return [total], inner
        first = split_last(side.cost(side.end), side.end.first, side.cost(side.end), total, want)
        return [first, total - first], inner


_SHAPES = {"xy": (1, 1, 0, 0), "xx": (2, 0, 1, 0), "yy": (0, 2, 0, 1)}
"""Per shape (first and last action): end segments of x and of y, and how many more x-
and y-segments than m it has."""


def solve_path(n: int, alpha: Fraction, budget: int, ties: str, *, deadline: float | None = None) -> PathAttack | None:
    """The worst-case attack on the unweighted path 1..n (module docstring), or None when its
    scans would exceed ``MAX_SCAN_CELLS``, a segment cost is not monotone, or ``deadline``
    (``time.perf_counter()``) passes first or would by the chains' budgeted time."""
    p, q = alpha.numerator, alpha.denominator
    sides = _sides(n, alpha, ties)
    if sides is None:
        return None
    if deadline is not None and time.perf_counter() + _seconds(sides, n, p, budget) > deadline:
        return None
    best = _single_segments(sides, n, p, q, budget)
    chains = {(k, e): _Chain(sides[k], e) for k in "xy" for e in (0, 1, 2)}
    m = 1
    while True:
        if deadline is not None and time.perf_counter() > deadline:
            return None
        alive = False
        for shape, (ex, ey, dx, dy) in _SHAPES.items():
            cx, cy = chains["x", ex], chains["y", ey]
            if cx.start + cy.start > n or cx.least + cy.least > budget:
                continue
            alive = True
            total = cx.C + cy.C[::-1]
            ok = np.nonzero(total <= budget)[0]
            if ok.size:
                X = int(ok[0])
                key = (p * X - (q + p) * (m + dx) - q * (m + dy), int(total[X]))
                if best is None or key < best[0]:
                    best = (key, shape, m, X)
        if not alive:
            break
        for c in chains.values():
            c.advance()
        m += 1
    return _read_back(sides, chains, best, n, p, q)


def path_seconds(n: int, alpha: Fraction, budget: int, ties: str) -> float | None:
    """:func:`solve_path`'s budgeted seconds (None when it would decline)."""
    sides = _sides(n, alpha, ties)
    return None if sides is None else _seconds(sides, n, alpha.numerator, budget)


def _sides(n: int, alpha: Fraction, ties: str) -> dict[str, _Side] | None:
    """Both actions' segment costs, or None when their scans would exceed ``MAX_SCAN_CELLS``
    or a cost is not monotone."""
    p, q = alpha.numerator, alpha.denominator
    if (n + q + 3) * (3 * q + 2 * p + 2) > MAX_SCAN_CELLS:
        return None
    sides = {k: _Side(k, n, p, q, ties == "strict") for k in "xy"}
    return sides if all(s.monotone() for s in sides.values()) else None


def _seconds(sides, n: int, p: int, budget: int) -> float:
    """The chains' budgeted time: counts × (cells a count's six steps touch) at ``CELL_RATE``."""
    x, y = sides["x"].inner, sides["y"].inner
    if not len(x.values) or not len(y.values):
        return 0.0
    counts = min(n // (x.first + y.first), budget // max(1, int(x.values[0] + y.values[0])) + 2)
    levels_y = y.periodic_from + 2 * min(p, len(y.values) - y.periodic_from)
    return counts * (n + 1) * (3 * levels_y + 3 * len(x.values) + 9) / CELL_RATE


def _single_segments(sides, n, p, q, budget):
    """The one-segment profiles within the budget: all-x, all-y (as the best's record)."""
    best = None
    for kind, welfare in (("x", (q + p) * (n - 1)), ("y", q * (n - 1))):
        cost = sides[kind].whole
        if cost <= budget:
            key = (welfare - q * n, cost)
            if best is None or key < best[0]:
                best = (key, kind, 0, n if kind == "x" else 0)
    return best


def _read_back(sides, chains, best, n, p, q) -> PathAttack:
    """The segments of ``best`` laid along the path, each with its scan's placement."""
    total = (q + p) * (n - 1)
    if best is None:  # strict and nothing holds a unique maximizer: counted as η = 1
        zero = np.zeros(n, dtype=np.int64)
        return PathAttack((("x", n),), zero, zero.copy(), total, total)
    (score, _), shape, m, X = best
    if m == 0:
        segments = [(shape, n, False, False)]
    else:
        ex, ey, dx, dy = _SHAPES[shape]
        x_ends, x_inner = chains["x", ex].lengths(m + dx, X)
        y_ends, y_inner = chains["y", ey].lengths(m + dy, n - X)
        segments = _lay_out(shape, x_ends, x_inner, y_ends, y_inner)
    sx, sy = np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64)
    at, cache = 0, {}
    for kind, length, left, right in segments:
        key = (kind, length, left, right)
        if key not in cache:
            cache[key] = segment_placement(sides[kind].game, length, left, right)
        (sx if kind == "x" else sy)[at : at + length] = cache[key]
        at += length
    welfare = sum((q + p if kind == "x" else q) * (length - 1) for kind, length, _, _ in segments)
    assert at == n and welfare == score + q * n, "the path's segments do not add up"
    return PathAttack(tuple((k, ln) for k, ln, _, _ in segments), sx, sy, welfare, total)


def _lay_out(shape, x_ends, x_inner, y_ends, y_inner) -> list[tuple[str, int, bool, bool]]:
    """(action, length, neighbour on the left, on the right) along the path."""
    first, last = shape[0], shape[1]
    ends = {"x": list(x_ends), "y": list(y_ends)}
    inner = {"x": list(x_inner), "y": list(y_inner)}
    out = [(first, ends[first].pop(), False, True)]
    kind = "y" if first == "x" else "x"
    while inner[kind]:
        out.append((kind, inner[kind].pop(), True, True))
        kind = "y" if kind == "x" else "x"
    assert kind == last and len(ends[last]) == 1 and not inner["x"] and not inner["y"]
    out.append((last, ends[last].pop(), True, False))
    return out
