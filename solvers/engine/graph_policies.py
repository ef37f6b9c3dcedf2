"""A DI policy on any graph for the jump chain: the frontier policy aimed at a target, compiled.

The rule of :func:`solvers.graph.dynamic.constructed.frontier_policy`, computed from the
state alone so that it runs on graphs far beyond the exact evaluation's 2ⁿ states: agent
i with d_i neighbours, n_x of them at x, has Δ = (q+p)·n_x − q·(d_i − n_x) at x and
Δ = q·(d_i − n_x) − (q+p)·n_x at y, resistance r⁰ = [Δ]₊ to move, and with an adversary
of the other action attacking it r⁻ = [Δ − q]₊ at x, [Δ − (q+p)]₊ at y.  In a state
other than the target one adversary of the target's action attacks the agent off target
of least (r⁻, r⁰, index) and the other B − 1 defend the agents on target of least (r⁰,
index), each with an adversary of its action; in the target the B adversaries defend the
agents of least (r⁰, index).  Unweighted graphs (the jump chain's kernel); the placement
equals the exact module's state by state (tests), so what is evaluated exactly on small
graphs is what is simulated.
"""

from __future__ import annotations

import numba as nb
import numpy as np

__all__ = ["GRAPH_FRONTIER", "frontier_place"]

GRAPH_FRONTIER = 5
"""The placement code of this policy (after the ring's :data:`solvers.ring.policies.KINDS`)."""


@nb.njit(cache=True)
def frontier_place(state, kx, indptr, p, q, budget, target, out_x, out_y):
    """Write the policy's S_x and S_y (0/1 per agent) in ``state`` aimed at ``target``
    (both 1 = x), given each agent's number of x neighbours ``kx`` and the CSR row starts
    ``indptr``."""
    n = state.size
    out_x[:] = 0
    out_y[:] = 0
    if budget <= 0:
        return
    key = np.empty(n, np.int64)
    attack, best_m, best_z = -1, np.int64(0), np.int64(0)
    top = np.iinfo(np.int64).max
    for i in range(n):
        ny = indptr[i + 1] - indptr[i] - kx[i]
        if state[i] == 1:
            delta, bonus = (q + p) * kx[i] - q * ny, q
        else:
            delta, bonus = q * ny - (q + p) * kx[i], q + p
        z = max(delta, 0)
        if state[i] != target[i]:
            m = max(delta - bonus, 0)
            if attack < 0 or m < best_m or (m == best_m and z < best_z):
                attack, best_m, best_z = i, m, z
            key[i] = top
        else:
            key[i] = z
    defend = budget
    if attack >= 0:
        if target[attack] == 1:
            out_x[attack] = 1
        else:
            out_y[attack] = 1
        defend -= 1
    order = np.argsort(key, kind="mergesort")  # stable: ties by index
    for j in range(min(defend, n)):
        i = order[j]
        if key[i] == top:
            break
        if target[i] == 1:
            out_x[i] = 1
        else:
            out_y[i] = 1
