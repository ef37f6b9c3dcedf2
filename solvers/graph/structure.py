"""The exact methods chosen by a graph's structure, as :class:`GraphSolution` s: the ring DP
on one cycle, the segment DP on one path, the forest DP on a forest, the frontier DP on a narrow graph; each attack is
re-validated by a minimum cut (``failed`` when its value differs).  :func:`solvers.graph.solve.solve_si`
tries them before the portfolio and the MILP.  A forest too large for its DP gets the
Lagrangian bound of :mod:`solvers.graph.exact.forest_lagrangian` (:func:`forest_bound`)
beside the portfolio's answer (:func:`with_lagrangian`).
"""

from __future__ import annotations

import time
from dataclasses import replace
from fractions import Fraction

import numpy as np

from ..certificate import Certificate, Status
from .exact.cycle import solve_cycle
from .exact.forest import MAX_TABLE_BYTES, forest_cost, is_forest, solve_forest_dp
from .exact.forest_lagrangian import LagrangianBound, forest_lagrangian
from .exact.forest_speed import speed_factor
from .exact.frontier import MAX_WIDTH, frontier_order, solve_frontier_dp
from .exact.milp import GraphSolution
from .exact.path import path_order, path_seconds, solve_path
from .read.graphs import Graph
from .validate.attack import attack_from, better, no_attack

__all__ = [
    "FOREST_AGENT_SECONDS",
    "FOREST_COLUMN_RATE",
    "FOREST_PAIR_RATE",
    "FOREST_VOLUME_RATE",
    "FOREST_DP_REACH",
    "FOREST_DP_SHARE",
    "FOREST_STRETCH",
    "FRONTIER_DP_SHARE",
    "FRONTIER_MAX_AGENTS",
    "LAGRANGIAN_SHARE",
    "MEASURE_ABOVE",
    "cycle_solution",
    "exact_solution",
    "forest_bound",
    "forest_fits",
    "forest_pace",
    "forest_plan",
    "forest_seconds",
    "forest_solution",
    "frontier_solution",
    "out_of_time",
    "path_fits",
    "path_solution",
    "with_lagrangian",
]

FOREST_PAIR_RATE = 9.26e9
FOREST_COLUMN_RATE = 8.51e8
FOREST_VOLUME_RATE = 9.3e7
FOREST_AGENT_SECONDS = 1.72e-4
"""The forest DP's time, budgeted before it runs from its :class:`ForestCost`: pairs at
``FOREST_PAIR_RATE`` a second (its merges, mostly in runs of equal steps), column passes at
``FOREST_COLUMN_RATE``, volume at ``FOREST_VOLUME_RATE`` and ``FOREST_AGENT_SECONDS`` an
agent; fitted on one of this project's 2-core machines (``bench/fit_forest_rates.py``:
non-negative least squares on random, balanced, caterpillar and Barabási–Albert trees,
stars and paths with a leaf of 2000–10⁴ agents, then 25 % added; bench/RESULTS.md), and
multiplied by this machine's speed against that one
(:func:`~solvers.graph.exact.forest_speed.speed_factor`) when it exceeds
``MEASURE_ABOVE`` seconds.  A forest whose budget exceeds ``FOREST_DP_SHARE`` of the time
limit, or whose tables exceed ``MAX_TABLE_BYTES``, goes to the portfolio and the MILP."""

MEASURE_ABOVE = 0.2
"""Smaller forests' budgets are not worth measuring the machine for (about 0.3 s, once)."""

FOREST_DP_SHARE = 0.8
"""Of the time limit, the forest DP's budget admitted (times ``FOREST_STRETCH``); the path's
segment DP stops there."""

FOREST_DP_REACH = 0.9
"""Of the time limit, the latest end of a forest DP's forward pass, its pace judged against
it: an exact answer then still fits the limit with its read-back and its minimum cut
(0.4–0.6 s on 10⁴ agents).  A DP stopped there leaves the portfolio the rest (with the
all-x bound); one that gives up early by its pace, the Lagrangian bound too."""

FOREST_STRETCH = 1.5
"""A forest DP whose budget exceeds its share by up to this factor is started all the same
(the runs take 0.58–1.25 of their budget, bench/RESULTS.md) and given up as soon as its
pace shows it cannot end within ``FOREST_DP_REACH`` of the limit (:func:`solve_forest_dp`'s ``pace``): then the
Lagrangian bound and the portfolio take the rest."""

FRONTIER_DP_SHARE = 0.3
"""Of the time limit, for the frontier DP; past it the portfolio and the MILP take over."""

LAGRANGIAN_SHARE = 0.8
"""Of the time limit, for the Lagrangian bound on a forest too large for its DP (each price
is one pass of the one-row DP: 0.6–1.5 s on 10⁴ agents, 5–7 prices to the best one, then a
few more to steer its minimizer to the budget, which is the better attack); the portfolio
has the rest."""

FRONTIER_MAX_AGENTS = 5000
"""Larger graphs skip the frontier DP (their greedy order alone would take a share of the limit)."""


def forest_seconds(graph: Graph, alpha: Fraction, budget: int, *, measure: bool = True) -> float | None:
    """The forest DP's budgeted seconds on ``graph`` (None when it is not a forest or its
    tables would exceed ``MAX_TABLE_BYTES``); ``measure=False``: at the reference machine's
    speed, never measuring this one's (a quick admission check)."""
    pace = forest_pace(graph, alpha, budget, measure=measure)
    return None if pace is None else float(pace[-1]) if pace.size else 0.0


def forest_pace(graph: Graph, alpha: Fraction, budget: int, *, measure: bool = True) -> np.ndarray | None:
    """The forest DP's budgeted seconds after each agent of its order, cumulative (the last
    is :func:`forest_seconds`), or None as there."""
    if not is_forest(graph):
        return None
    weights = graph.edge_weights if graph.weighted else None
    cost = forest_cost(graph, alpha, budget, weights, graph.weight_scale)
    if cost.table_bytes > MAX_TABLE_BYTES:
        return None
    return _paced(cost, measure)


def _paced(cost, measure: bool = True) -> np.ndarray:
    """The budgeted seconds after each agent of ``cost`` (a :class:`ForestCost`), cumulative,
    at this machine's speed when ``measure`` and the whole exceeds ``MEASURE_ABOVE``."""
    rates = np.array([1 / FOREST_PAIR_RATE, 1 / FOREST_COLUMN_RATE, 1 / FOREST_VOLUME_RATE])
    pace = np.cumsum(cost.agent_work @ rates + FOREST_AGENT_SECONDS)
    seconds = float(pace[-1]) if pace.size else 0.0
    return pace * speed_factor() if measure and seconds > MEASURE_ABOVE else pace


def forest_fits(graph: Graph, alpha: Fraction, budget: int, time_limit: float, *, measure: bool = True) -> bool:
    """Is ``graph`` a forest whose dynamic program may finish within ``time_limit``: its
    budget within ``FOREST_STRETCH`` × ``FOREST_DP_SHARE`` of it?"""
    return forest_plan(graph, alpha, budget, time_limit, measure=measure) is not None


def forest_plan(
    graph: Graph, alpha: Fraction, budget: int, time_limit: float, *, measure: bool = True
) -> np.ndarray | None:
    """:func:`forest_pace` where :func:`forest_fits` holds, else None."""
    pace = forest_pace(graph, alpha, budget, measure=measure)
    if pace is None or (pace.size and pace[-1] > time_limit * FOREST_DP_SHARE * FOREST_STRETCH):
        return None
    return pace


def cycle_solution(graph, alpha, budget, ties) -> GraphSolution | None:
    """The ring DP's answer on a cycle graph (None when the graph is not one cycle)."""
    start = time.perf_counter()
    found = solve_cycle(graph, alpha, budget, ties)
    if found is None:
        return None
    return exact_solution(graph, alpha, ties, *found, "ring-dp", time.perf_counter() - start)


def path_fits(graph: Graph, alpha: Fraction, budget: int, ties: str, time_limit: float) -> bool:
    """Is ``graph`` a path whose segment DP should finish within ``time_limit``?"""
    if path_order(graph) is None:
        return False
    seconds = path_seconds(graph.n, alpha, budget, ties)
    return seconds is not None and seconds <= time_limit * FOREST_DP_SHARE


def path_solution(graph, alpha, budget, ties, protected, deadline) -> GraphSolution | None:
    """The path's segment DP (:mod:`solvers.graph.exact.path`) on an unweighted path with no
    protected agent (None otherwise, or when it passes ``deadline``)."""
    if protected is not None and protected.any():
        return None
    start = time.perf_counter()
    order = path_order(graph)
    if order is None:
        return None
    found = solve_path(graph.n, alpha, budget, ties, deadline=deadline)
    if found is None:
        return None
    sx, sy = np.zeros(graph.n, dtype=np.int64), np.zeros(graph.n, dtype=np.int64)
    sx[order], sy[order] = found.sx, found.sy
    return exact_solution(graph, alpha, ties, sx, sy, found.efficiency, "path-dp", time.perf_counter() - start)


def exact_solution(graph, alpha, ties, sx, sy, value, method: str, seconds: float) -> GraphSolution:
    """An exact method's placement re-validated by a minimum cut (``failed`` if its value differs)."""
    attack = no_attack(graph, alpha, ties) if not sx.any() and not sy.any() else attack_from(graph, alpha, sx, sy, ties)
    status, message = Status.OPTIMAL, ""
    if attack is None or attack.efficiency != value:
        got = "no unique maximizer" if attack is None else attack.efficiency
        status, message = Status.FAILED, f"the exact method's value {value} differs from its attack's ({got})"
        attack = better(attack, no_attack(graph, alpha, ties))
    cert = Certificate(
        method, status, (), 0.0, 0, 0, 0.0, seconds, message, lower_bound=value if status is Status.OPTIMAL else None
    )
    return GraphSolution(attack, cert)


def forest_solution(graph, alpha, budget, ties, protected, deadline, pace=None) -> GraphSolution | None:
    """The forest DP's answer as a solution (None when it ran out of time, or when its
    ``pace`` (:func:`forest_pace`) showed that it would)."""
    start = time.perf_counter()
    weights = graph.edge_weights if graph.weighted else None
    found = solve_forest_dp(
        graph,
        alpha,
        budget,
        ties,
        weights=weights,
        denominator=graph.weight_scale,
        protected=protected,
        deadline=deadline,
        pace=pace,
    )
    if found is None:
        return None
    return exact_solution(
        graph, alpha, ties, found.sx, found.sy, found.efficiency, "forest-dp", time.perf_counter() - start
    )


def frontier_solution(graph, alpha, budget, ties, protected, t0, time_limit) -> GraphSolution | None:
    """The frontier DP's answer (:mod:`solvers.graph.exact.frontier`) on a graph of width at
    most ``MAX_WIDTH`` (up to ``FRONTIER_MAX_AGENTS``), if it ends within its share of the limit."""
    if graph.n > FRONTIER_MAX_AGENTS:
        return None
    start = time.perf_counter()
    order, width = frontier_order(graph, MAX_WIDTH)
    if width > MAX_WIDTH:
        return None
    found = solve_frontier_dp(
        graph, alpha, budget, ties, protected=protected, deadline=t0 + FRONTIER_DP_SHARE * time_limit, order=order
    )
    if found is None:
        return None
    return exact_solution(
        graph, alpha, ties, found.sx, found.sy, found.efficiency, "frontier-dp", time.perf_counter() - start
    )


def out_of_time(graph, alpha, ties, seconds) -> GraphSolution:
    cert = Certificate(
        "forest-dp",
        Status.TIME_LIMIT,
        (),
        float("inf"),
        0,
        0,
        0.0,
        seconds,
        "the dynamic program did not finish within the time limit",
        lower_bound=None,
    )
    return GraphSolution(no_attack(graph, alpha, ties), cert)


def forest_bound(graph, alpha, budget, ties, protected, deadline) -> LagrangianBound | None:
    """The Lagrangian bound of a forest (and its best attack within the budget) by ``deadline``;
    None when one pass of its one-row DP would exceed ``MAX_TABLE_BYTES`` or the time left
    (budgeted as the DP's, :func:`forest_seconds`, with budget 0: wide weights make wide windows)."""
    weights = graph.edge_weights if graph.weighted else None
    scale = graph.weight_scale
    cost = forest_cost(graph, alpha, 0, weights, scale)
    pace = _paced(cost)
    seconds = float(pace[-1]) if pace.size else 0.0
    if cost.table_bytes > MAX_TABLE_BYTES or time.perf_counter() + seconds > deadline:
        return None
    return forest_lagrangian(
        graph, alpha, budget, ties, weights=weights, denominator=scale, protected=protected, deadline=deadline
    )


def with_lagrangian(sol: GraphSolution, lag: LagrangianBound, graph, alpha, ties) -> GraphSolution:
    """``sol`` with the Lagrangian bound where it is higher and its attack where it is better
    (re-validated by a minimum cut; an attack whose value differs is not used); optimal when
    the bound meets the attack."""
    cert = sol.certificate
    if cert.status is Status.FAILED or cert.status is Status.OPTIMAL:
        return sol
    attack = sol.attack
    if lag.sx is not None and lag.sy is not None:
        found = attack_from(graph, alpha, lag.sx, lag.sy, ties)
        if found is not None and found.efficiency == lag.efficiency:
            attack = better(attack, found)
    bound = cert.lower_bound
    note = cert.message
    if bound is None or lag.bound > bound:
        bound = lag.bound
        note = f"{note}; lower bound by pricing each adversary at {lag.price} (Lagrangian relaxation)".lstrip("; ")
    status = Status.OPTIMAL if bound == attack.efficiency else cert.status
    return replace(sol, attack=attack, certificate=replace(cert, lower_bound=bound, status=status, message=note))
