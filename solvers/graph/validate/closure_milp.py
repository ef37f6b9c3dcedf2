"""The least-welfare maximizer when many maximizers tie: a small exact MILP over the closed
sets of the residual graph (see :mod:`solvers.graph.validate.mincut`).

Variables y_c ∈ {0, 1} per free component (1: its agents play x), closure y_c ≤ y_d along
residual arcs, and for an edge between two different free components t_e ≥ y_c + y_d − 1,
t_e ≥ 0, standing for the product (the objective's coefficient of t_e is positive, so t_e
takes the product's value at an optimum).  The half-welfare of an edge is
w_e·(1 − x_i − x_j + (2+α)·x_i·x_j); scaled by qs it is an integer, so HiGHS's absolute gap ½
proves the exact minimum, which is then recomputed in rationals.
"""

from __future__ import annotations

import highspy
import numpy as np

from ...highs_banner import silence_highs_banner
from .closures import free_edge_terms

__all__ = ["least_welfare_closure"]


def least_welfare_closure(graph, alpha, base, succ, members) -> np.ndarray:
    """The maximizer (1 = x) of least welfare among the closed sets (exact)."""

    p, q = alpha.numerator, alpha.denominator
    _, _, pairs = free_edge_terms(graph, base, members)
    ncomp = len(succ)
    silence_highs_banner()
    h = highspy.Highs()
    for key, val in {"output_flag": False, "threads": 1, "mip_rel_gap": 0.0, "mip_abs_gap": 0.5}.items():
        h.setOptionValue(key, val)
    cost = np.zeros(ncomp)
    products: dict[tuple[int, int], float] = {}
    for a, b, w in pairs:  # each edge's terms times its weight r_e
        ends = [e for e in (a, b) if e >= 0]
        fixed_x = sum(1 for e in (a, b) if e == -2)
        for e in ends:  # −x_i − x_j, plus (2+α) x_i x_j with a fixed x end
            cost[e] += w * (-q + ((2 * q + p) if fixed_x else 0))
        if len(ends) == 2:
            if ends[0] == ends[1]:
                cost[ends[0]] += w * (2 * q + p)
            else:
                pair = (min(ends), max(ends))
                products[pair] = products.get(pair, 0.0) + w * (2 * q + p)
    nvar = ncomp + len(products)
    h.addVars(nvar, np.zeros(nvar), np.ones(nvar))
    h.changeColsIntegrality(ncomp, np.arange(ncomp, dtype=np.int32), np.array([highspy.HighsVarType.kInteger] * ncomp))
    h.changeColsCost(nvar, np.arange(nvar, dtype=np.int32), np.concatenate([cost, list(products.values())]))
    inf = highspy.kHighsInf
    for c in range(ncomp):
        for d in succ[c]:
            h.addRow(-inf, 0.0, 2, np.array([c, d], dtype=np.int32), np.array([1.0, -1.0]))
    for k, (c, d) in enumerate(products):
        t = ncomp + k
        h.addRow(-1.0, inf, 3, np.array([t, c, d], dtype=np.int32), np.array([1.0, -1.0, -1.0]))
    h.run()
    values = np.rint(np.array(h.getSolution().col_value[:ncomp])).astype(np.int64)
    b = base.copy()
    for c in range(ncomp):
        if values[c]:
            b[members[c]] = 1
    return b
