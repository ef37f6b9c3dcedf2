"""A target ruled out by the path cuts of every path at once: a game on the states.

**The cuts.**  If t is stochastically stable under a policy π (uniquely, ``strict``) and T
is a least tree into t, every simple path P = (t = v₀, v₁, …, v_k = u) out of t has

    w(P) − Σ_{j ≥ 1} w_T(v_j) ≥ λ        (λ = 0, or 1 for ``strict``),

since rerooting T along P gives a tree into u of weight γ(t) + w(P) − Σ_{j≥1} w_T(v_j)
(:mod:`.paths`).  Regroup the left side by the state whose choice sets each term: the move
out of t weighs R(t → v₁); a move out of v_j (0 < j < k) weighs R(v_j → v_{j+1}) − w_T(v_j);
the end u pays −w_T(u).  Each of these is fixed by the *option* of its state alone
(:mod:`.options`: the tree move, its attack, the defended set).

**The game.**  The adversary picks an option in every state; then a path-finder, seeing
them, walks from t and stops at any u ≠ t.  A move out of v ≠ t costs
c(v → v') = max(0, R(v → v') − w_T(v)) and the move out of t costs R(t → v'), so no cost
is negative, and a walk's cost is at least that of the simple path it contains, which is at
least the left side above.  Drop the condition that the options' tree moves form a tree:
the adversary only gains.  The value of the game,

    V(v) = max_o min( −w_o(v) [v ≠ t],  min_i c_o(v → v^i) + V(v^i) ),

is reached from V ≡ +∞ by value iteration, each iterate being the value when the walk has
at most as many moves as iterations done, so every iterate bounds the true V from above.
V(t) < λ proves that under every policy some path breaks its cut: no policy makes t
stable.  Options are the undominated ones of :mod:`.options` (defending more raises every
c; an attack that lowers nothing is as good as a defender), so the maximum over them is
the maximum over all deterministic policies, and by :mod:`.levels` over randomized ones.

**Basins.**  The walker may also stop at a state u of a free basin D ∌ t
(:mod:`.basins`) and pay −F(D).  Take the walk up to its first state in D and the simple
path inside that part; re-point the path's states along it, every state of D along D's
free tree into its state m (cost 0 under every policy), and leave the rest on T: a tree
into m, of weight at most γ(t) + (the walk's terms) − Σ_{v ∈ D} w_T(v) ≤ γ(t) + (the
walk's terms) − F(D).  So that stop keeps the argument, and it sees what one path does not:
that T must climb out of a basin, at least F(D), all of which a rival rooted in the basin
saves.

The test sees every path at once, where the master adds paths one by one
(bench/RESULTS.md, fourteenth session).
"""

from __future__ import annotations

import numpy as np

from .basins import Basins
from .levels import Levels
from .options import option_table

__all__ = ["path_game_value", "rerooted"]

_BIG = np.int64(1) << 60


def path_game_value(
    levels: Levels, t: int, budget: int, *, basins: Basins | None = None, rounds: int | None = None
) -> int:
    """V(t) of the module docstring, after at most ``rounds`` iterations (default: until
    it settles, or 4 · 2ⁿ); with ``basins``, the walker may also stop at u for −F(D)."""
    size, n = levels.zero.shape
    table = option_table(levels, t, budget)
    at_t = table.state == t
    step = np.where(at_t[:, None], table.level, np.maximum(table.level - table.cost[:, None], 0))
    dest = table.state[:, None] ^ (1 << np.arange(n))[None, :]
    stop = -table.cost
    if basins is not None:
        stop = np.minimum(stop, -basins.bonus(t)[table.state])
    stop = np.where(at_t, _BIG, stop)
    value = np.full(size, _BIG, np.int64)
    for _ in range(rounds or 4 * size):
        best = np.maximum.reduceat(np.minimum(stop, (step + value[dest]).min(axis=1)), table.first[:-1])
        if (best == value).all():
            break
        value = best
    return int(value[t])


def rerooted(levels: Levels, t: int, budget: int, strict: bool, basins: Basins | None = None) -> bool:
    """Does the game prove that no policy makes t stable (``strict``: uniquely)?"""
    return path_game_value(levels, t, budget, basins=basins) < (1 if strict else 0)
