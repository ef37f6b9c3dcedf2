"""A DI policy built for any graph: the frontier policy aimed at a target profile, judged exactly.

The ring's frontier policy (one y-adversary on the first x agent next to a y agent)
generalized to a target profile t (all-y by default): in a state other than t, one
adversary of the target's action *attacks* the agent off target whose move to it costs
least (with the attack, then without it; ties by index), and the other B − 1 *defend* the
agents on target whose move away costs least (an adversary of their action); in t the B
adversaries defend the agents whose exits cost least.  It is a deterministic DI policy, so
its exact value (:func:`.evaluate.evaluate_policy`) is an upper bound on the DI worst case
wherever it holds t; the search starts from it when it beats the static worst case.
"""

from __future__ import annotations

import numpy as np

from .levels import Levels
from .policy import DIPolicy

__all__ = ["frontier_policy"]


def frontier_policy(levels: Levels, budget: int, target: np.ndarray | None = None) -> DIPolicy:
    """The policy of the module docstring aimed at ``target`` (1 = y per agent, as
    ``levels.y``; None: all-y), agents ranked by their moves' resistances, ties by index."""
    size, n = levels.zero.shape
    goal = np.ones(n, bool) if target is None else np.asarray(target, bool)
    kind = np.where(goal, 2, 1).astype(np.uint8)  # the target's adversary on each agent
    adv = np.zeros((size, 1, n), np.uint8)
    y = levels.y.astype(bool)
    for s in range(size):
        if budget == 0:
            break
        on = y[s] == goal
        if on.all():
            chosen = np.argsort(levels.zero[s], kind="stable")[:budget]
            adv[s, 0, chosen] = kind[chosen]
            continue
        off = np.flatnonzero(~on)
        attack = int(off[np.lexsort((off, levels.zero[s, off], levels.minus[s, off]))[0]])
        adv[s, 0, attack] = kind[attack]
        ons = np.flatnonzero(on)
        defend = ons[np.argsort(levels.zero[s, ons], kind="stable")[: budget - 1]]
        adv[s, 0, defend] = kind[defend]
    return DIPolicy(adv, budget)
