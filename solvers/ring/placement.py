"""Where the static adversaries of a finite ring worst case sit (the proof of Step 1).

SI: the worst profile's x^lx y^ly blocks in order from agent 0, the W1 ∪ W2 placement of
the proof of Step 1 on every y-segment (W1 = {t : ⌊α(t+1)⌋ > ⌊αt⌋}, W2 = {first, w, last},
padded to the count the pattern needs) and x-adversaries on the ends of x-segments; all-y:
the W1 spread over the ring, padded.  Shared by :mod:`solvers.ring.realize` and the graph
solvers, which answer a cycle graph with the ring's dynamic program.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from fractions import Fraction

from .segments import PatternCost, si_all_y_cost

__all__ = ["spread", "y_segment_placement", "layout_patterns", "static_placement"]


def spread(count: int, start: int, length: int) -> list[int]:
    """``count`` indices evenly spread over [start, start+length)."""
    return [start + (k * length) // count for k in range(count)] if count else []


def y_segment_placement(start: int, length: int, need: int, alpha: Fraction) -> list[int]:
    """W1 ∪ W2 on the y-segment [start, start+length), padded to ``need`` agents.

    |W1| = ⌊α·length⌋, so |W1 ∪ W2| ≤ ⌊α·length⌋ + 3 ≤ need under both conventions when
    α > 0; at α = 0 (need 2 with ties allowed) the two ends suffice and w is left out.
    """
    w1 = {t for t in range(length) if math.floor(alpha * (t + 1)) > math.floor(alpha * t)}
    rest = [t for t in range(length) if t not in w1 and t != length - 1]
    chosen = w1 | {0, length - 1}
    if rest and len(chosen) < need:
        chosen.add(max(rest))  # w
    pad = [t for t in range(length) if t not in chosen]
    chosen |= set(pad[: max(0, need - len(chosen))])
    assert len(chosen) == need, (length, need, alpha)
    return sorted(start + t for t in chosen)


def _all_y_placement(n: int, need: int, alpha: Fraction) -> list[int]:
    """W1 around the whole ring (spacing ≤ ⌈1/α⌉), padded to ``need`` agents."""
    chosen = [t for t in range(n) if math.floor(alpha * (t + 1)) > math.floor(alpha * t)][:need]
    pad = [t for t in range(n) if t not in set(chosen)]
    return sorted(chosen + pad[: need - len(chosen)])


def _x_segment_placement(start: int, length: int, need: int) -> list[int]:
    order = [0, length - 1] + [t for t in range(1, length - 1)]
    return sorted({start + t for t in order[:need]})


def layout_patterns(patterns: Iterable[tuple[PatternCost, int]]) -> tuple[str, list[tuple[int, PatternCost]]]:
    """The profile of the patterns laid out in order from agent 0, and each occurrence's
    (first agent, pattern)."""
    profile: list[str] = []
    blocks: list[tuple[int, PatternCost]] = []
    for pc, reps in patterns:
        for _ in range(reps):
            blocks.append((len(profile), pc))
            profile += ["x"] * pc.lx + ["y"] * pc.ly
    return "".join(profile), blocks


def static_placement(alpha, n, ties, res) -> tuple[str, list[int], list[int]]:
    """(profile, x-adversaries, y-adversaries) of a finite SI worst case on the n-ring:
    its patterns laid out from agent 0 (:func:`solvers.ring.finite.finite_worst_case`)."""
    if res.shape == "all-x":
        return "x" * n, [], []
    if res.shape == "all-y":
        return "y" * n, [], _all_y_placement(n, si_all_y_cost(n, alpha, ties), alpha)
    profile, blocks = layout_patterns(res.patterns)
    xs, ys = [], []
    for start, pc in blocks:
        xs += _x_segment_placement(start, pc.lx, pc.x_adversaries)
        ys += y_segment_placement(start + pc.lx, pc.ly, pc.y_adversaries, alpha)
    return profile, xs, ys
