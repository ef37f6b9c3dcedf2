"""Least costs of m segments by their total length: (min, +) powers of a segment cost.

Shared by the ring's finite dynamic program (:mod:`solvers.ring.finite`) and the path's
(:mod:`solvers.graph.exact.path`).

C_m(L) = min Σ c(l_i) over m segments of total length L.  A y-segment's cost c is
non-decreasing in its length (a shorter one is held by fewer adversaries), an x-segment's
non-increasing, and so is C_m; so for each cost level v only one length counts: the longest
of cost ≤ v, b(v), for y (:func:`grow_longest`), the shortest, a(v), for x
(:func:`grow_shortest`):

    C_m(L) = min_v C_{m−1}'(L − b(v)) + v,   C' = C_{m−1} extended left by its least value,

(a term whose segment would be longer than L − start stands for the length L − start,
which costs no more).  y-costs grow like αl: past a few levels b(v + p) = b(v) + q
(α = p/q), so the levels split into p progressions, and along each the minimum over
j ≥ 0 of C'(Z − jq) + jp is one running minimum, h(Z) = min(C'(Z), h(Z − q) + p): a step
costs O(p·L) instead of O(levels·L) (:class:`Levels`).  :func:`split_last` reads back one
segment's length.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np

__all__ = ["COST_INF", "Levels", "grow_longest", "grow_shortest", "split_last"]

COST_INF = np.int64(1) << np.int64(40)
"""A cost no segment has: the length cannot be held."""


@dataclass(frozen=True)
class Levels:
    """One segment cost ``cost`` (by length, ``COST_INF`` where none holds) seen by levels:
    ``lengths[i]`` is b(v) (or a(v)) for v = ``values[i]``; the levels from ``periodic_from``
    on repeat with period ``p`` as b(v + p) = b(v) + ``q`` (none when ``periodic_from`` is
    the number of levels).  ``first`` is the shortest length that can be held."""

    cost: np.ndarray
    values: np.ndarray
    lengths: np.ndarray
    periodic_from: int
    p: int
    q: int
    first: int

    @classmethod
    def longest(cls, cost: np.ndarray, p: int, q: int, explicit_below: int = 16) -> Levels:
        """Levels of a non-decreasing cost; the period is looked for past ``explicit_below``
        levels when there are more than that."""
        ok = np.nonzero(cost < COST_INF)[0]
        if ok.size == 0:
            return cls.empty(cost, p, q)
        first = int(ok[0])
        values = np.arange(int(cost[first]), int(cost[-1]) + 1, dtype=np.int64)
        lengths = np.searchsorted(cost[first:], values, side="right") - 1 + first
        start = len(values)
        if p > 0 and len(values) > explicit_below + p:
            top = len(values) - p - 1  # b of the last levels is cut off by the table's end
            start = top
            while start > 0 and lengths[start - 1 + p] == lengths[start - 1] + q:
                start -= 1
            start = max(start, explicit_below) if start < top else len(values)
        return cls(cost, values, lengths.astype(np.int64), start, p, q, first)

    @classmethod
    def empty(cls, cost: np.ndarray, p: int, q: int) -> Levels:
        """No length can be held: ``first`` lies past the table."""
        none = np.zeros(0, dtype=np.int64)
        return cls(cost, none, none, 0, p, q, cost.size)

    @classmethod
    def shortest(cls, cost: np.ndarray) -> Levels:
        """Levels of a non-increasing cost (a few: x-segments need at most a handful)."""
        ok = np.nonzero(cost < COST_INF)[0]
        if ok.size == 0:
            return cls.empty(cost, 0, 1)
        first = int(ok[0])
        values = np.unique(cost[ok])
        lengths = np.array([int(np.nonzero(cost <= v)[0][0]) for v in values], dtype=np.int64)
        return cls(cost, values.astype(np.int64), lengths, len(values), 0, 1, first)


@nb.njit(cache=True)
def _longest(prev, start, n, values, lengths, periodic_from, p, q, first):
    out = np.full(n + 1, COST_INF, dtype=np.int64)
    if start + first > n:
        return out
    floor = prev[start]
    for t in range(periodic_from):
        b, v = lengths[t], values[t]
        for y in range(start + first, n + 1):
            z = y - b
            c = (prev[z] if z >= start else floor) + v
            if c < out[y]:
                out[y] = c
    h = np.empty(n + 1, dtype=np.int64)
    for r in range(min(p, len(values) - periodic_from)):
        b, v = lengths[periodic_from + r], values[periodic_from + r]
        for z in range(start, n + 1):
            back = h[z - q] if z - q >= start else floor
            h[z] = min(prev[z], back + p)
        for y in range(start + first, n + 1):
            z = y - b
            c = (h[z] if z >= start else floor) + v
            if c < out[y]:
                out[y] = c
    return out


@nb.njit(cache=True)
def _shortest(prev, start, n, values, lengths):
    out = np.full(n + 1, COST_INF, dtype=np.int64)
    for t in range(len(values)):
        a, v = lengths[t], values[t]
        for x in range(start + a, n + 1):
            c = prev[x - a] + v
            if c < out[x]:
                out[x] = c
    return out


def grow_longest(prev: np.ndarray, start: int, levels: Levels) -> np.ndarray:
    """C_m from C_{m−1} = ``prev`` (``COST_INF`` below ``start``, non-decreasing from it)."""
    lv = levels
    return _longest(prev, start, prev.size - 1, lv.values, lv.lengths, lv.periodic_from, lv.p, lv.q, lv.first)


def grow_shortest(prev: np.ndarray, start: int, levels: Levels) -> np.ndarray:
    """C_m from C_{m−1} = ``prev`` (``COST_INF`` below ``start``, non-increasing from it)."""
    return _shortest(prev, start, prev.size - 1, levels.values, levels.lengths)


def split_last(prev: np.ndarray, start: int, cost: np.ndarray, total: int, want: int) -> int:
    """A length l of one segment with cost[l] + prev[total − l] = ``want`` (the exact
    convolution, which the steps above must equal)."""
    ls = np.arange(1, total - start + 1)
    ls = ls[ls < cost.size]
    sums = cost[ls] + prev[total - ls]
    hit = np.nonzero(sums == want)[0]
    if hit.size == 0:
        raise AssertionError(f"no segment length gives the least cost {want} of length {total}")
    return int(ls[hit[0]])
