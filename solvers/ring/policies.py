"""Adversary policies on an n-ring, as data plus one compiled placement function.

A state is a uint8 array (0 = x, 1 = y).  ``place(...)`` writes the adversary placement
S_x(a), S_y(a) a policy uses in state a; the exact stability checks and the simulator call
the same compiled code, so what is proven is what is simulated.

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

import numba as nb
import numpy as np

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


@nb.njit(cache=True)
def _longest_run(state, start, length, t, n):
    """(offset, run length) of the first longest run of action t inside the segment."""
    best_off, best_len, cur = 0, 0, 0
    for k in range(length):
        if state[(start + k) % n] == t:
            cur += 1
            if cur > best_len:
                best_len, best_off = cur, k - cur + 1
        else:
            cur = 0
    return best_off, best_len


@nb.njit(cache=True)
def _aggressive(state, seg_start, seg_len, seg_type, seg_defend, nseg, out_x, out_y):
    n = state.size
    offended = False
    for s in range(nseg):
        u, length, t = seg_start[s], seg_len[s], seg_type[s]
        off, run = _longest_run(state, u, length, t, n)
        p, q = (u + off) % n, (u + off + run - 1) % n
        if t == 1 and run >= 2:
            left_x, right_x = state[(p - 1) % n] == 0, state[(q + 1) % n] == 0
            if left_x:
                out_y[p] = 1
            if right_x:
                out_y[q] = 1
        elif t == 0 and seg_defend[s] and run == 2:
            out_x[p] = 1
            out_x[q] = 1
        if offended or run == length:
            continue
        offended = True
        out = out_y if t == 1 else out_x
        if run >= 1:
            out[(p - 1) % n if off >= 1 else (q + 1) % n] = 1
        else:
            v = (u + length - 1) % n
            left, right = state[(u - 1) % n] == t, state[(v + 1) % n] == t
            out[v if (right and not left) else u] = 1


@nb.njit(cache=True)
def _frontier(state, out_y):
    n = state.size
    for i in range(n):
        if state[i] == 0 and (state[(i - 1) % n] == 1 or state[(i + 1) % n] == 1):
            out_y[i] = 1
            return
    out_y[0] = 1


@nb.njit(cache=True)
def _aggressive_all_y(state, out_y):
    n = state.size
    best_start, best_len = -1, 0
    for s in range(n):
        if state[s] == 1 and state[(s - 1) % n] == 0:
            length = 0
            while length < n and state[(s + length) % n] == 1:
                length += 1
            if length > best_len:
                best_start, best_len = s, length
    if best_len == 0:
        if state.sum() == 0:
            out_y[0] = 1
        return
    out_y[(best_start - 1) % n] = 1
    if best_len >= 2:
        out_y[best_start] = 1
        out_y[(best_start + best_len - 1) % n] = 1


@nb.njit(cache=True)
def place(state, code, sx, sy, seg_start, seg_len, seg_type, seg_defend, nseg, out_x, out_y):
    """Write S_x(a), S_y(a) (0/1 per agent) of the policy in state a; random parts excluded."""
    out_x[:] = 0
    out_y[:] = 0
    if code == 0 or code == 4:
        out_x[:] = sx
        out_y[:] = sy
    elif code == 1:
        _aggressive(state, seg_start, seg_len, seg_type, seg_defend, nseg, out_x, out_y)
    elif code == 2:
        _frontier(state, out_y)
    else:
        _aggressive_all_y(state, out_y)
