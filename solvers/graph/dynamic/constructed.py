"""A DI policy built for any graph: the frontier policy aimed at all-y, judged exactly.

The ring's frontier policy (one y-adversary on the first x agent next to a y agent)
generalized: in a state other than all-y, one y-adversary *attacks* the x agent whose move
to y costs least (with the attack, then without it; ties by index), and the
other B − 1 *defend* the y agents whose move back to x costs least; in all-y the B
adversaries defend the agents whose exits cost least.  It is a deterministic DI policy, so
its exact value (:func:`.evaluate.evaluate_policy`) is an upper bound on the DI worst case
wherever it holds all-y; the search starts from it when it beats the static worst case.
"""

from __future__ import annotations

import numpy as np

from .levels import Levels
from .policy import DIPolicy

__all__ = ["frontier_policy"]


def frontier_policy(levels: Levels, budget: int) -> DIPolicy:
    """The policy of the module docstring (agents ranked by their moves' resistances r⁰,
    ties by index)."""
    size, n = levels.zero.shape
    adv = np.zeros((size, 1, n), np.uint8)
    y = levels.y.astype(bool)
    for s in range(size):
        if budget == 0:
            break
        if y[s].all():
            adv[s, 0, np.argsort(levels.zero[s], kind="stable")[:budget]] = 2
            continue
        xs = np.flatnonzero(~y[s])
        attack = int(xs[np.argmin(levels.minus[s, xs] * (n + 1) + levels.zero[s, xs])])
        adv[s, 0, attack] = 2
        ys = np.flatnonzero(y[s])
        defend = ys[np.argsort(levels.zero[s, ys], kind="stable")[: budget - 1]]
        adv[s, 0, defend] = 2
    return DIPolicy(adv, budget)
