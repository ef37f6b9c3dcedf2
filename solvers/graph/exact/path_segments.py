"""What one segment of an unweighted path needs: the fewest adversaries that hold it.

**Decomposition.**  Let a be a profile and S its adversaries.  Cut the graph into the
monochromatic components of a (on a path: its segments, maximal runs of one action).  An
edge between two components pays 0 at a; under another profile b it pays W(b_u, b_v), which
is positive only when exactly one of its ends changed.  So φ(b) − φ(a) ≤ Σ_C [φ(a with C set
to b|C) − φ(a)], the sum over the components b changes, each taken with the rest of a fixed:
a is a potential maximizer iff no component gains by changing alone, and the unique one
(``strict``) iff every change of one component loses.  The components' conditions are
independent, and so are their adversaries.

**One segment.**  Scaled by q (α = p/q): a y-segment of l agents, y-adversaries on some of
them, neighbours at x on the sides where the path goes on.  A change of the segment flips
a union of intervals; separated intervals add, so it suffices that flipping any interval
[i, j] of it gains ≤ 0 (≤ −1 strictly):

    gain = (j − i)·δ + e(i) + e(j) − u·|S ∩ [i, j]|

with, for a y-segment, δ = p (a y–y edge becomes x–x), u = q (a y-adversary's bonus),
e = −q at a cut inside the segment (the edge to the unflipped y agent is lost), e = q + p
where the segment meets its x neighbour, e = 0 at the path's end; for an x-segment δ = −p,
u = q + p, e = −(q + p) inside, q at a y neighbour, 0 at the end.  Scanning from the left,
s_j = max over i ≤ j of the gain of [i, j] without its right term obeys
s_j = max(e_cut, s_{j−1} + δ) − u·[j ∈ S] (s_1 = e of the left side), and the conditions
are s_j + e_cut ≤ −st for j < l and s_l + e(right side) ≤ −st.  A dynamic program over
(j, s_j), s in a window of about 3q + 2p values, gives the fewest adversaries for every
length l at once (:func:`segment_costs`) and, read back, where they go
(:func:`segment_placement`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np

from ...segment_chains import COST_INF

__all__ = ["COST_INF", "SegmentCosts", "SegmentGame", "segment_costs", "segment_placement"]


@dataclass(frozen=True)
class SegmentGame:
    """The scan's constants for one action (``kind`` "x" or "y") at α = p/q."""

    kind: str
    delta: int
    cut: int
    bonus: int
    unit: int
    st: int

    @classmethod
    def of(cls, kind: str, p: int, q: int, strict: bool) -> SegmentGame:
        if kind == "y":
            return cls("y", p, -q, q + p, q, int(strict))
        return cls("x", -p, -(q + p), q, q + p, int(strict))

    def window(self, left: int) -> tuple[int, int]:
        """The scan's states [lo, hi] when the segment's left side contributes ``left``."""
        return self.cut - self.unit, max(left, -self.st - self.cut + max(self.delta, 0))


@dataclass(frozen=True)
class SegmentCosts:
    """Fewest adversaries (``COST_INF``: none hold it) by length 0..N of one action's
    segments: ``inner`` with neighbours on both sides, ``end`` with the path's end on
    one side, ``whole`` the whole path."""

    inner: np.ndarray
    end: np.ndarray
    whole: np.ndarray


@nb.njit(cache=True)
def _scan(n, left, delta, cut, unit, st, bonus, lo, width, table):
    """ends[l] = (fewest adversaries for length l with a neighbour after it, with the path's
    end after it); ``table[j]`` keeps the states after agent j when it has n + 1 rows."""
    ends = np.full((n + 1, 2), COST_INF, dtype=np.int64)
    f = np.full(width, COST_INF, dtype=np.int64)
    g = np.empty(width, dtype=np.int64)
    keep = table.shape[0] > 1
    for j in range(1, n + 1):
        g[:] = COST_INF
        if j == 1:
            g[left - lo] = 0
        else:
            for i in range(width):
                if f[i] < COST_INF:
                    pre = max(cut, i + lo + delta) - lo
                    g[pre] = min(g[pre], f[i])
        f[:] = COST_INF
        for i in range(width):
            if g[i] < COST_INF:
                f[i] = min(f[i], g[i])
                f[i - unit] = min(f[i - unit], g[i] + 1)
        for i in range(width):
            if f[i] < COST_INF:
                if i + lo + bonus <= -st:
                    ends[j, 0] = min(ends[j, 0], f[i])
                if i + lo <= -st:
                    ends[j, 1] = min(ends[j, 1], f[i])
        if keep:
            table[j, :] = f
        for i in range(width):
            if i + lo + cut > -st:
                f[i] = COST_INF
    return ends


def _run(game: SegmentGame, n: int, left: int, keep: bool):
    lo, hi = game.window(left)
    table = np.empty((n + 1 if keep else 1, hi - lo + 1), dtype=np.int64)
    ends = _scan(n, left, game.delta, game.cut, game.unit, game.st, game.bonus, lo, hi - lo + 1, table)
    return ends, table, lo


def segment_costs(game: SegmentGame, length: int) -> SegmentCosts:
    """:class:`SegmentCosts` of ``game``'s action for lengths 0..``length``: two scans
    (left side a neighbour, left side the path's end); a segment read backwards needs the same."""
    inner, _, _ = _run(game, length, game.bonus, False)
    at_end, _, _ = _run(game, length, 0, False)
    return SegmentCosts(inner[:, 0].copy(), at_end[:, 0].copy(), at_end[:, 1].copy())


def segment_placement(game: SegmentGame, length: int, left: bool, right: bool) -> np.ndarray:
    """0/1 per agent of a least placement holding a segment of ``length`` agents; ``left``
    and ``right``: whether a neighbour (of the other action) is on that side."""
    lterm = game.bonus if left else 0
    ends, table, lo = _run(game, length, lterm, True)
    rterm = game.bonus if right else 0
    need = int(ends[length, 0 if right else 1])
    if need >= COST_INF:
        raise ValueError(f"no placement holds a {game.kind}-segment of {length} agents")
    row = table[length]
    s = next(i + lo for i in range(row.size) if row[i] == need and i + lo + rterm <= -game.st)
    placed = np.zeros(length, dtype=np.int64)
    for j in range(length, 0, -1):
        s, val = _step_back(game, table, lo, j, s, int(table[j, s - lo]), lterm, placed)
    return placed


def _step_back(game: SegmentGame, table, lo, j, s, val, lterm, placed) -> tuple[int, int]:
    """The state before agent j behind state s (value ``val``), marking j's adversary."""
    for a in (0, 1):
        pre = s + game.unit * a
        if j == 1:
            if pre == lterm and val - a == 0:
                placed[0] = a
                return 0, 0
            continue
        prev = table[j - 1]
        for i in range(prev.size):
            sp = i + lo
            if sp + game.cut > -game.st or prev[i] != val - a:
                continue
            if max(game.cut, sp + game.delta) == pre:
                placed[j - 1] = a
                return sp, val - a
    raise AssertionError("the segment's scan has no predecessor")
