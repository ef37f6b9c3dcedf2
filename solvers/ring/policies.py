"""Adversary policies on an n-ring, as data plus one compiled placement function.

A state is a uint8 array (0 = x, 1 = y).  ``place(...)`` (compiled, in
:mod:`solvers.engine.placements`) writes the adversary placement S_x(a), S_y(a) a policy
uses in state a; the exact stability checks and the simulator call the same compiled code,
so what is proven is what is simulated.

Kinds:
- ``static``: fixed S_x, S_y (SI, SU).
- ``aggressive``: Definition 3 targeting a profile (DI): defensive y on the longest y run of
  every target y-segment, defensive x on a target x-segment that needs it (docs/model.md: segment patterns)
  once only two of its agents still play x, and one offensive adversary on the first
  misaligned segment.
- ``frontier``: one y-adversary on the first x agent next to a y agent (DI all-y, α ≤ 1/2).
- ``aggressive-all-y``: Definition 3 aimed at all-y: the longest y run's ends and one
  offensive adversary (DI all-y, three adversaries).
- ``random-uninformed``: the static y-set T plus ``random_count`` y-adversaries drawn
  uniformly among the other agents at every step (DU, a policy of Π* in Theorem 2.2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..engine.placements import place

__all__ = ["KINDS", "Policy", "target_segments", "place", "policy_arrays"]

KINDS = ("static", "aggressive", "frontier", "aggressive-all-y", "random-uninformed")
_CODE = {name: i for i, name in enumerate(KINDS)}


@dataclass(frozen=True)
class Policy:
    kind: str
    n: int
    x_adversaries: tuple[int, ...] = ()
    y_adversaries: tuple[int, ...] = ()
    target: str | None = None  # aggressive kinds: the target profile
    defend: tuple[bool, ...] = ()  # aggressive: per target segment (x-segments only matter)
    random_count: int = 0  # random-uninformed: y-adversaries re-drawn each step
    budget: int = 0  # adversaries needed


def target_segments(profile: str) -> list[tuple[int, int, int]]:
    """Maximal cyclic runs (start, length, type 0=x/1=y) of ``profile``, starting at the
    first index whose left neighbour differs (the whole ring if uniform)."""
    n = len(profile)
    starts = [i for i in range(n) if profile[i] != profile[i - 1]]
    if not starts:
        return [(0, n, 0 if profile[0] == "x" else 1)]
    out = []
    for k, s in enumerate(starts):
        nxt = starts[(k + 1) % len(starts)]
        out.append((s, (nxt - s) % n or n, 0 if profile[s] == "x" else 1))
    return out


def policy_arrays(
    policy: Policy,
) -> tuple[int, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, int]:
    """The policy as the arrays ``place`` reads."""
    n = policy.n
    sx, sy = np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    sx[list(policy.x_adversaries)] = 1
    sy[list(policy.y_adversaries)] = 1
    segs = target_segments(policy.target) if policy.target else []
    seg = np.array([s for s, _, _ in segs] or [0], np.int64), np.array([l for _, l, _ in segs] or [0], np.int64)
    types = np.array([t for *_, t in segs] or [0], np.int64)
    defend = np.array(list(policy.defend) or [False] * max(len(segs), 1), np.uint8)
    return _CODE[policy.kind], sx, sy, seg[0], seg[1], types, defend, len(segs)
