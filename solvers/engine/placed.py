"""State-dependent placements for the jump chain (:mod:`.jump`): DI, DU and random policies.

What the chain adds for them (a static placement is the special case code −1, no share):

- **Re-placement.** After every flip the policy places its adversaries again for the new
  state (:func:`.placements.place`, on a mirror of the state in the ring's convention,
  0 = x), and every agent whose adversary changed gets its new flip probability.
- **A random share.** Agent i also carries a y-adversary drawn afresh at every step with
  probability s_i (DU's random adversaries: s_i = count/(n − |T|) off the static set T).
  Placements are redrawn every step independently of the revising agent, so i's flip
  probability is the mixture (1 − s_i)·f_i(its own adversary) + s_i·f_i(y-adversary).
- **A policy table** (``GRAPH_TABLE``, graphs of at most 16 agents): in state s the
  placement is drawn at every step, uniformly from the state's support; agent i's flip
  probability is the mixture Σ_c m_c·f_i(c) over its adversary c ∈ {none, x, y}, m the
  shares of the support (``mixes[s, i]``), which re-placement copies into ``mix``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np

from .graph_policies import GRAPH_FRONTIER, frontier_place
from .placements import place

__all__ = ["GRAPH_TABLE", "Placer", "static_placer", "placed_rate", "re_place"]

GRAPH_TABLE = 6
"""The placement code of a policy given state by state (after :data:`.graph_policies.GRAPH_FRONTIER`)."""

_NO_MIXES = np.zeros((0, 0, 3))


@dataclass(frozen=True)
class Placer:
    """A policy as the arrays :func:`.placements.place` reads, and each agent's random share."""

    code: int
    sx: np.ndarray
    sy: np.ndarray
    seg_start: np.ndarray
    seg_len: np.ndarray
    seg_type: np.ndarray
    seg_defend: np.ndarray
    nseg: int
    share: np.ndarray  # float64 per agent
    budget: int = 0  # the graph policies' adversaries (:mod:`.graph_policies`)
    goal: np.ndarray | None = None  # the graph policies' target (uint8 per agent, 1 = x)
    mixes: np.ndarray | None = None  # a policy table's shares (2ⁿ, n, 3), GRAPH_TABLE

    @property
    def arrays(self) -> tuple:
        """What :func:`.jump.jump` takes: the share, then the arrays of ``place``."""
        return (
            self.share,
            self.code,
            self.sx,
            self.sy,
            self.seg_start,
            self.seg_len,
            self.seg_type,
            self.seg_defend,
            self.nseg,
            self.budget,
            np.zeros(0, np.uint8) if self.goal is None else self.goal,
            _NO_MIXES if self.mixes is None else self.mixes,
        )


def static_placer(n: int, share: np.ndarray | None = None) -> Placer:
    """No re-placement (code −1): the jump chain of a static placement, with each agent's
    random share (none by default)."""
    z, one = np.zeros(n, np.uint8), np.zeros(1, np.int64)
    return Placer(-1, z, z, one, one, one, np.zeros(1, np.uint8), 0, np.zeros(n) if share is None else share)


@nb.njit(cache=True)
def placed_rate(i, state, kx, adv, share, offset, to_x, to_y, mix):
    """Agent i's flip probability with its adversary and its random share, or (a policy
    table: ``mix`` has a row per agent) the mixture over its adversaries."""
    j = offset[i] + 3 * kx[i]
    table = to_y if state[i] == 1 else to_x
    if mix.shape[0]:
        return mix[i, 0] * table[j] + mix[i, 1] * table[j + 1] + mix[i, 2] * table[j + 2]
    f = table[j + adv[i]]
    return f if share[i] <= 0.0 else (1.0 - share[i]) * f + share[i] * table[j + 2]


@nb.njit(cache=True)
def _table_place(state, mixes, mix, ox) -> int:
    """``mix`` ← the shares of the state's support (bit i of the state code: agent i at y);
    the agents whose shares changed are marked in ``ox`` and counted."""
    code = 0
    for i in range(state.size):
        if state[i] == 0:
            code |= 1 << i
    changed = 0
    for i in range(state.size):
        ox[i] = 0
        for c in range(3):
            if mix[i, c] != mixes[code, i, c]:
                ox[i] = 1
            mix[i, c] = mixes[code, i, c]
        changed += ox[i]
    return changed


@nb.njit(cache=True)
def re_place(state, ring, kx, indptr, p, q, code, sx, sy, s0, s1, st, sd, nseg, budget, goal, mixes, mix, ox, oy, adv):
    """adv (0 none, 1 x, 2 y) of the policy in ``state`` (1 = x; ``ring`` its mirror, 0 = x):
    the agents whose adversary changed are marked in ``ox`` (reused as scratch) and their
    count returned.  A ring policy reads the mirror, a graph policy the state, each agent's
    x neighbours ``kx``, the graph's row starts and its target ``goal``; a policy table
    sets ``mix`` from ``mixes`` instead."""
    if code == GRAPH_TABLE:
        return _table_place(state, mixes, mix, ox)
    if code == GRAPH_FRONTIER:
        frontier_place(state, kx, indptr, p, q, budget, goal, ox, oy)
    else:
        place(ring, code, sx, sy, s0, s1, st, sd, nseg, ox, oy)
    changed = 0
    for i in range(adv.size):
        a = 1 if ox[i] else (2 if oy[i] else 0)
        ox[i] = a != adv[i]
        changed += ox[i]
        adv[i] = a
    return changed
