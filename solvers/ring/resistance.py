"""Stochastic stability of state-dependent policies by resistance trees (Lemma 5.1, Young).

Under log-linear learning with placement S(a), agent i moving from a to a' (its action
flipped) has resistance r = [Ũ_i(a_i) − Ũ_i(a'_i)]₊, Ũ including the adversaries S(a)
(§5).  For a random policy the resistance of a move is the least over the placements with
positive probability.  On all 2ⁿ states (n ≤ MAX_DYNAMIC_N), exactly (integers scaled by
q), the stochastically stable states follow by :mod:`solvers.resistance_trees` (recurrent
classes, least resistances between them, minimum arborescences; all classes, no lemma on
their shape assumed, docs/model.md).
"""

from __future__ import annotations

from fractions import Fraction

import numba as nb
import numpy as np

from ..errors import InvalidInput
from ..resistance_trees import potentials
from .policies import Policy, place, policy_arrays

__all__ = ["MAX_DYNAMIC_N", "MAX_CLASSES", "resistance_table", "dynamic_stability"]

MAX_DYNAMIC_N = 14
MAX_CLASSES = 100


@nb.njit(cache=True)
def _utility(state, i, c, has_x, has_y, p, q):
    n = state.size
    u = 0
    for j in ((i - 1) % n, (i + 1) % n):
        if state[j] == c:
            u += q + p if c == 0 else q
    if c == 0 and has_x:
        u += q + p
    if c == 1 and has_y:
        u += q
    return u


@nb.njit(cache=True)
def _table(n, p, q, code, sx, sy, s0, s1, st, sd, nseg, random_ok):
    size = 1 << n
    res = np.zeros((size, n), np.int64)
    state = np.zeros(n, np.uint8)
    ox, oy = np.zeros(n, np.uint8), np.zeros(n, np.uint8)
    for s in range(size):
        for i in range(n):
            state[i] = (s >> i) & 1
        place(state, code, sx, sy, s0, s1, st, sd, nseg, ox, oy)
        for i in range(n):
            c, b = state[i], 1 - state[i]
            r = _utility(state, i, c, ox[i], oy[i], p, q) - _utility(state, i, b, ox[i], oy[i], p, q)
            if random_ok[i] and ox[i] == 0 and oy[i] == 0:
                alt = _utility(state, i, c, 0, 1, p, q) - _utility(state, i, b, 0, 1, p, q)
                r = min(r, alt)
            res[s, i] = max(r, 0)
    return res


def resistance_table(alpha: Fraction, policy: Policy) -> np.ndarray:
    """R[s, i]: q·resistance of agent i flipping in state s (bit i of s: 1 = y)."""
    code, sx, sy, s0, s1, st, sd, nseg = policy_arrays(policy)
    random_ok = np.zeros(policy.n, np.uint8)
    if policy.kind == "random-uninformed" and policy.random_count > 0:
        random_ok[:] = 1
        random_ok[list(policy.y_adversaries)] = 0
    return _table(policy.n, alpha.numerator, alpha.denominator, code, sx, sy, s0, s1, st, sd, nseg, random_ok)


def dynamic_stability(alpha: Fraction, profile: str, policy: Policy):
    """The stochastically stable states of ``policy`` and η (arguments checked)."""
    from .stability import Validation

    res = resistance_table(alpha, policy)
    try:
        states = potentials(res, MAX_CLASSES).stable_states
    except ValueError as err:
        raise InvalidInput("policy", str(err)) from None
    n, p, q = policy.n, alpha.numerator, alpha.denominator
    effs = [(_half_welfare_scaled(int(s), n, p, q), int(s)) for s in states]
    worst_w, worst_s = min(effs)
    target = sum(1 << i for i, c in enumerate(profile) if c == "y")
    target_stable = bool(np.isin(target, states))
    return Validation(
        "resistance-trees",
        Fraction(worst_w, (q + p) * n),
        target_stable,
        target_stable and states.size == 1,
        int(states.size),
        "".join("y" if (worst_s >> i) & 1 else "x" for i in range(n)),
    )


def _half_welfare_scaled(s: int, n: int, p: int, q: int) -> int:
    total = 0
    for i in range(n):
        a, b = (s >> i) & 1, (s >> ((i + 1) % n)) & 1
        if a == b:
            total += q + p if a == 0 else q
    return total
