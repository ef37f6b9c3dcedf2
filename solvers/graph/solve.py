"""The informed static worst case on a graph, by the exact method its structure allows.

- **A forest** (trees and lone agents): the dynamic program of
  :mod:`solvers.graph.exact.forest`, exact, when its estimated work fits the time limit.
  Its attack is re-validated by a minimum cut; a disagreement is reported as ``failed``.
- **Anything else**, or a forest too large for the limit: the bilevel MILP of
  :mod:`solvers.graph.exact.milp` (the heuristic first on large graphs), proven when
  HiGHS's bound meets the attack.

``method="milp"`` skips the dynamic program (the benchmark's and the tests' way to reach
the MILP on a forest); ``method="exact"`` runs only the dynamic program (a forest, checked
by the caller), whatever its estimate, until the time limit.
"""

from __future__ import annotations

import time
from fractions import Fraction

import numpy as np

from ..certificate import Certificate, Status
from .exact.forest import forest_work, is_forest, solve_forest_dp
from .exact.milp import GraphSolution, solve_graph
from .read.graphs import Graph
from .validate.attack import attack_from, no_attack

__all__ = ["FOREST_DP_RATE", "solve_si", "forest_fits"]

FOREST_DP_RATE = 2e8
"""Inner-loop steps per second the forest DP is budgeted at (measured 4–7·10⁸ on this
project's 2-core machine, bench/bench_graph.py); a forest whose estimate exceeds the time
limit at this rate goes to the MILP and the heuristic instead."""


def forest_fits(graph: Graph, alpha: Fraction, budget: int, time_limit: float) -> bool:
    """Is ``graph`` a forest whose dynamic program should finish within ``time_limit``?"""
    return is_forest(graph) and forest_work(graph, alpha, budget) <= FOREST_DP_RATE * time_limit


def solve_si(graph: Graph, alpha: Fraction, budget: int, ties: str, *, time_limit: float, method: str = "auto",
             protected: np.ndarray | None = None, cutoff: Fraction | None = None, target: Fraction | None = None,
             collect: bool = False) -> GraphSolution:
    """The worst-case SI attack on ``graph`` with its certificate (arguments checked).

    ``protected``, ``cutoff``, ``target`` and ``collect`` are those of
    :func:`~solvers.graph.exact.milp.solve_graph`; the dynamic program answers exactly, so
    for it ``cutoff`` and ``target`` change nothing (its value is the proven worst case)."""
    t0 = time.perf_counter()
    if method == "exact" or (method == "auto" and forest_fits(graph, alpha, budget, time_limit)):
        sol = _forest(graph, alpha, budget, ties, protected, t0 + time_limit)
        if sol is not None or method == "exact":
            return sol or _out_of_time(graph, alpha, ties, time.perf_counter() - t0)
    left = max(time_limit - (time.perf_counter() - t0), 1e-3)
    return solve_graph(graph, alpha, budget, ties, time_limit=left, protected=protected, cutoff=cutoff,
                       target=target, collect=collect)


def _forest(graph, alpha, budget, ties, protected, deadline) -> GraphSolution | None:
    """The forest DP's answer as a solution (None when it ran out of time)."""
    start = time.perf_counter()
    found = solve_forest_dp(graph, alpha, budget, ties, protected=protected, deadline=deadline)
    if found is None:
        return None
    seconds = time.perf_counter() - start
    value = found.efficiency
    if not found.sx.any() and not found.sy.any():
        attack = no_attack(graph, alpha, ties)
    else:
        attack = attack_from(graph, alpha, found.sx, found.sy, ties)
    status, message = Status.OPTIMAL, ""
    if attack is None or attack.efficiency != value:
        got = "no unique maximizer" if attack is None else attack.efficiency
        status, message = Status.FAILED, f"the dynamic program's value {value} differs from its attack's ({got})"
        attack = attack or no_attack(graph, alpha, ties)
    cert = Certificate("forest-dp", status, (), 0.0, 0, 0, 0.0, seconds, message,
                       lower_bound=value if status is Status.OPTIMAL else None)
    return GraphSolution(attack, cert)


def _out_of_time(graph, alpha, ties, seconds) -> GraphSolution:
    cert = Certificate("forest-dp", Status.TIME_LIMIT, (), float("inf"), 0, 0, 0.0, seconds,
                       "the dynamic program did not finish within the time limit", lower_bound=None)
    return GraphSolution(no_attack(graph, alpha, ties), cert)
