"""A proven lower bound on the DI worst case under ``ties="strict"`` on a graph of any size.

**Necessary condition.**  Under ``strict`` the target t must be the only stochastically
stable state, so t is a recurrent class alone: every move out of t has a positive
resistance under the placement the policy uses in t.  Agent i's move depends only on its
neighbours' actions and on the adversary on i, and only an adversary of i's own action
(a defender) raises it; so t is a *strict equilibrium held by at most B defenders*: with
Δ_i = Ũ_i(t_i) − Ũ_i(¬t_i) as in :mod:`.levels` (scaled by q·s, α = p/q, weights r_e/s),
every agent has Δ_i ≥ 1, a defended one counting (q+p)s (at x) or q·s (at y) more.

**Per agent.**  With R_i = Σ_{j~i} r_ij and X_i, Y_i the weight of i's x and y neighbours,
an x agent needs (2q+p)·X_i ≥ q·R_i + 1 − (q+p)s·[defended], a y agent
(2q+p)·Y_i ≥ (q+p)·R_i + 1 − q·s·[defended].  The welfare counts every x–x edge from both
ends and every y–y edge too: W = Σ_{i at x} (q+p)X_i/2 + Σ_{i at y} q·Y_i/2.  So W is at
least Σ_i c_i, c_i the least of i's two terms at their least weights, and the adversary's
B defenders lower it at most by the B largest gains c_i(undefended) − c_i(defended) (an
agent that holds no action undefended, one alone, takes a defender first).  The bound is
that sum over the welfare of all-x, (q+p)Σ r_e: exact, in O(|E| + n log n).

A state that no policy holds alone has no such placement, so the bound is at most the
welfare of the first target the search's quick test leaves (:func:`.search.impossible`),
checked against it on small graphs in the tests; it is weaker than that test (which looks
at every state) and is used where states cannot be listed, past ``MAX_DI_AGENTS`` agents.
Under ``ties="adversary"`` a policy may keep a class of several states, and no bound
above 0 is known.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np

from ..read.graphs import Graph

__all__ = ["held_bound"]


def _least_weight(need: np.ndarray, cap: np.ndarray, width: int) -> np.ndarray:
    """The least neighbour weight w ≥ 0 with width·w ≥ need, or −1 where it exceeds ``cap``."""
    least = np.maximum(-(-need // width), 0)
    return np.where(least <= cap, least, -1)


def _cheapest(q: int, p: int, s: int, total: np.ndarray, defended: bool) -> np.ndarray:
    """2·c_i: the least of (q+p)·X_i and q·Y_i over the actions an agent can hold, by
    itself or ``defended`` (−1: neither)."""
    width = 2 * q + p
    x_need = q * total + 1 - ((q + p) * s if defended else 0)
    y_need = (q + p) * total + 1 - (q * s if defended else 0)
    x_least, y_least = _least_weight(x_need, total, width), _least_weight(y_need, total, width)
    x_term = np.where(x_least >= 0, (q + p) * x_least, -1)
    y_term = np.where(y_least >= 0, q * y_least, -1)
    return np.where((x_term >= 0) & (y_term >= 0), np.minimum(x_term, y_term), np.maximum(x_term, y_term))


def held_bound(graph: Graph, alpha: Fraction, budget: int) -> Fraction:
    """The module docstring's bound: a lower bound on η_DI under ``ties="strict"``.  An agent
    that holds neither action undefended (one without neighbours) takes a defender first;
    when the budget cannot hold every agent, no state is stable alone and the bound is 1
    (the product counts ``strict`` with no state stable alone as η = 1)."""
    p, q, s = alpha.numerator, alpha.denominator, graph.weight_scale
    total = graph.weighted_degrees.astype(np.int64)
    free, held = _cheapest(q, p, s, total, defended=False), _cheapest(q, p, s, total, defended=True)
    forced = free < 0
    all_x = (q + p) * int(graph.edge_weights.sum())
    if (held < 0).any() or int(forced.sum()) > budget or all_x == 0:
        return Fraction(1)
    gains = np.sort((free - np.minimum(held, free))[~forced])[::-1]
    spare = budget - int(forced.sum())
    twice = int(held[forced].sum()) + int(free[~forced].sum()) - int(gains[:spare].sum())
    return min(Fraction(max(twice, 0), 2 * all_x), Fraction(1))
