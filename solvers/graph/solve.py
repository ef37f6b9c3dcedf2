"""The informed static worst case on a graph, by the exact method its structure allows.

- **A forest** (trees and lone agents): the dynamic program of
  :mod:`solvers.graph.exact.forest`, exact, when its estimated work fits the time limit.
  Its attack is re-validated by a minimum cut; a disagreement is reported as ``failed``.
- **One cycle** (up to 2000 agents, unweighted): a ring, answered by the ring's exact finite
  dynamic program laid out along the cycle, re-validated by a minimum cut.
- **One path** (unweighted, no protected agent): the segment dynamic program of
  :mod:`solvers.graph.exact.path` (a few seconds for 10⁴ agents), re-validated by a
  minimum cut; if it has not ended within the forest DP's share, the forest's methods follow.
- **A narrow graph** (ladders, strips, cycles with nearby chords: a greedy linear order of
  the agents whose frontier never exceeds ``MAX_WIDTH``, up to ``FRONTIER_MAX_AGENTS``
  agents): the frontier dynamic program of :mod:`solvers.graph.exact.frontier`, exact, if
  it ends within ``FRONTIER_DP_SHARE`` of the limit; re-validated by a minimum cut.
  (These four, and their shares of the limit, are in :mod:`solvers.graph.structure`.)
- **Anything else**, or a forest too large for the limit:
  1. the attack portfolio (:mod:`solvers.graph.portfolio.heuristic`) with a share of the
     limit;
  2. the bilevel MILP (:mod:`solvers.graph.exact.milp`) with what is left, searching only
     below the portfolio's efficiency, when its model can be built in time;
  3. the proven lower bound: HiGHS's, or the all-x comparison
     (:mod:`solvers.graph.portfolio.bounds`), whichever is higher.
  4. when that is not proven, the attacks remembered for this graph with at most B
     adversaries (:mod:`solvers.graph.portfolio.memory`) where they are better, so that a
     larger budget never answers worse than a smaller one did in this process.
  The answer is ``optimal`` when the bound meets the attack, else the interval
  [bound, attack].

Agents without edges are set aside first (they change no welfare; under ``strict`` each
takes one adversary to be decided), and the rest is solved as above.

Everything counts against ``time_limit``: reading is done by the caller, but the
portfolio, the model, HiGHS and the validations are inside it (a reserve is kept for the
last validation).  ``method="milp"`` skips the dynamic program; ``method="exact"`` runs
only the dynamic program (a forest, checked by the caller) until the time limit.
"""

from __future__ import annotations

import time
from dataclasses import replace
from fractions import Fraction

import numpy as np

from ..certificate import Certificate, Status
from .exact.forest import is_forest
from .exact.milp import MILP_ROWS_PER_SECOND, GraphSolution, model_rows, solve_graph
from .portfolio.bounds import all_x_bound
from .portfolio.heuristic import heuristic_attack
from .portfolio.memory import MEMORY
from .read.graphs import Graph
from .structure import (
    FOREST_DP_REACH,
    FOREST_DP_SHARE,
    LAGRANGIAN_SHARE,
    cycle_solution,
    forest_bound,
    forest_fits,
    forest_plan,
    forest_solution,
    frontier_solution,
    path_solution,
    out_of_time,
    with_lagrangian,
)
from .validate.attack import attack_from, better, no_attack

__all__ = ["MILP_ROWS_PER_SECOND", "PORTFOLIO_SHARE", "solve_si", "forest_fits", "milp_fits"]

"""Model rows the MILP is budgeted to build and solve per second of its time; a graph whose
model would need more than its time at this rate keeps the portfolio's answer and bound."""

PORTFOLIO_SHARE = 0.1
"""Of the time limit, for the portfolio before the MILP (at least min(1 s, half the limit));
``LARGE_SHARE`` from ``LARGE_GRAPH`` agents on, where the MILP rarely proves in time and the
portfolio's attack is the answer (bench/RESULTS.md: a 40×40 grid's attack went from 0.82 to
0.78 with the larger share)."""

LARGE_GRAPH = 1000
LARGE_SHARE = 0.3

SMALL_GRAPH = 100
"""Below this many agents the portfolio holds regions only, judging at most 4 placements per
agent (the MILP proves such graphs quickly; the portfolio only gives it an incumbent), so
the attack found does not depend on the machine's speed."""


def milp_fits(graph: Graph, seconds: float) -> bool:
    """Can the bilevel model of ``graph`` (about 5|E| + 8|N| rows) be built and searched in ``seconds``?"""
    return model_rows(graph) <= MILP_ROWS_PER_SECOND * max(seconds, 0.0)


def solve_si(
    graph: Graph,
    alpha: Fraction,
    budget: int,
    ties: str,
    *,
    time_limit: float,
    method: str = "auto",
    protected: np.ndarray | None = None,
    cutoff: Fraction | None = None,
    target: Fraction | None = None,
    collect: bool = False,
    max_evaluations: int | None = None,
) -> GraphSolution:
    """The worst-case SI attack on ``graph`` with its certificate (arguments checked).

    ``protected``, ``cutoff``, ``target`` and ``collect`` are those of
    :func:`~solvers.graph.exact.milp.solve_graph`; the dynamic program answers exactly, so
    for it ``cutoff`` and ``target`` change nothing.  ``max_evaluations`` caps the
    portfolio's minimum cuts (deterministic answers for tests)."""
    t0 = time.perf_counter()
    reduced = _without_lone_agents(graph, alpha, budget, ties, protected)
    if reduced is not None:
        return reduced(
            lambda sub, b, prot: solve_si(
                sub,
                alpha,
                b,
                ties,
                time_limit=time_limit,
                method=method,
                protected=prot,
                cutoff=cutoff,
                target=target,
                collect=collect,
                max_evaluations=max_evaluations,
            )
        )
    if method != "milp" and protected is None and (ring := cycle_solution(graph, alpha, budget, ties)) is not None:
        return ring
    if method != "milp":
        share = 1.0 if method == "exact" else FOREST_DP_SHARE
        if (path := path_solution(graph, alpha, budget, ties, protected, t0 + share * time_limit)) is not None:
            return path
    pace = forest_plan(graph, alpha, budget, time_limit) if method == "auto" else None
    if (method == "exact" and is_forest(graph)) or pace is not None:
        share = 1.0 if method == "exact" else FOREST_DP_REACH
        sol = forest_solution(graph, alpha, budget, ties, protected, t0 + share * time_limit, pace)
        if sol is not None or method == "exact":
            return sol or out_of_time(graph, alpha, ties, time.perf_counter() - t0)
    forest = is_forest(graph)  # here too large for its DP: the frontier DP would not do better
    if (
        method == "auto"
        and not forest
        and (sol := frontier_solution(graph, alpha, budget, ties, protected, t0, time_limit)) is not None
    ):
        return sol
    lag = None
    if method == "auto" and budget > 0 and forest:
        lag = forest_bound(graph, alpha, budget, ties, protected, t0 + LAGRANGIAN_SHARE * time_limit)
    sol = _search(graph, alpha, budget, ties, t0, time_limit, protected, cutoff, target, collect, max_evaluations)
    if lag is not None and cutoff is None and target is None:
        sol = with_lagrangian(sol, lag, graph, alpha, ties)
    if sol.certificate.status is Status.FAILED:
        return sol
    if sol.certificate.status is not Status.OPTIMAL:
        sol = _recalled(sol, MEMORY.recall(graph, alpha, ties, budget, protected))
    MEMORY.remember(graph, alpha, ties, sol.attack)
    return sol


def _recalled(sol: GraphSolution, known) -> GraphSolution:
    """An unproven solution with the best remembered attack of at most B adversaries where
    it is better (so a larger budget never answers worse than a smaller one did); optimal
    if that meets the bound.  Proven answers never depend on what was remembered."""
    best = sol.attack
    for att in known:
        best = better(best, att)
    if best is sol.attack:
        return sol
    cert = sol.certificate
    message = f"{cert.message}; the attack shown was found for this graph with a smaller budget".lstrip("; ")
    status = Status.OPTIMAL if cert.lower_bound == best.efficiency else cert.status
    return replace(sol, attack=best, certificate=replace(cert, status=status, message=message))


def _portfolio_seconds(graph: Graph, time_limit: float, left: float) -> float:
    share = LARGE_SHARE if graph.n >= LARGE_GRAPH else PORTFOLIO_SHARE
    return min(max(share * time_limit, min(1.0, time_limit / 2)), 0.9 * left)


def _search(graph, alpha, budget, ties, t0, time_limit, protected, cutoff, target, collect, max_evaluations):
    """Portfolio, then the MILP below its attack, then the best bound (module docstring)."""
    evaluations = max_evaluations if max_evaluations is not None else (4 * graph.n if graph.n < SMALL_GRAPH else None)
    left = time_limit - (time.perf_counter() - t0)  # less than the limit after a forest DP ran out of time
    share = _portfolio_seconds(graph, time_limit, left)
    if not milp_fits(graph, 0.95 * left - share):  # no MILP will run: the portfolio takes the time
        share = 0.9 * left
    found = heuristic_attack(
        graph,
        alpha,
        budget,
        ties,
        time_limit=share,
        max_evaluations=evaluations,
        protected=protected,
        tilings=graph.n >= SMALL_GRAPH,
    )
    trivial = all_x_bound(graph, alpha, budget, ties)
    left = time_limit - (time.perf_counter() - t0)
    reserve = 0.05 * time_limit
    if budget == 0 or (protected is not None and np.all(protected)) or not milp_fits(graph, left - reserve):
        nobody = protected is not None and np.all(protected)
        return _without_milp(found, trivial, time.perf_counter() - t0, 0 if nobody else budget)
    limit = found.efficiency if cutoff is None else min(cutoff, found.efficiency)
    sol = solve_graph(
        graph,
        alpha,
        budget,
        ties,
        time_limit=max(left - reserve, 1e-3),
        warm=found,
        protected=protected,
        cutoff=limit,
        target=target,
        collect=collect,
    )
    if cutoff is None and sol.certificate.message.startswith("no attack below the cutoff"):
        sol = replace(sol, certificate=replace(sol.certificate, message=""))  # the cutoff was the portfolio's own
    return _with_bound(sol, trivial)


def _with_bound(sol: GraphSolution, trivial: Fraction) -> GraphSolution:
    """The MILP's solution with the all-x bound where it is higher; optimal when they meet."""
    cert = sol.certificate
    bound = cert.lower_bound
    if cert.status is Status.FAILED or (bound is not None and bound >= trivial):
        return sol
    bound = trivial
    status, message = cert.status, cert.message
    if bound == sol.attack.efficiency:
        status, message = Status.OPTIMAL, "the attack meets the all-x bound"
    return replace(sol, certificate=replace(cert, lower_bound=bound, status=status, message=message))


def _without_milp(found, trivial: Fraction, seconds: float, budget: int) -> GraphSolution:
    """The portfolio's answer with the all-x bound, when no MILP fits the time left (or no
    adversary can be placed: ``budget`` 0, passed as 0 when everyone is protected)."""
    proven = found.efficiency == trivial or budget == 0
    status = Status.OPTIMAL if proven else Status.TIME_LIMIT
    message = "" if proven else "the model is too large for the time left: the portfolio's attack and the all-x bound"
    cert = Certificate(
        "portfolio",
        status,
        (),
        float("inf") if not proven else 0.0,
        0,
        0,
        0.0,
        seconds,
        message,
        lower_bound=found.efficiency if budget == 0 else trivial,
    )
    return GraphSolution(found, cert)


def _without_lone_agents(graph: Graph, alpha: Fraction, budget: int, ties: str, protected):
    """Agents without edges change no welfare: solve the graph without them (``strict``: each
    needs an adversary, x or y alike, to decide it, so they take that much budget first).
    Returns a function of the solver for the rest that lifts its solution back, or None."""
    alone = graph.degrees == 0
    if not alone.any() or alone.all():
        return None
    keep = np.flatnonzero(~alone)
    index = np.full(graph.n, -1, dtype=np.int64)
    index[keep] = np.arange(keep.size)
    sub = Graph(
        tuple(graph.labels[i] for i in keep),
        index[graph.edges],
        graph.name,
        weights=graph.weights,
        weight_scale=graph.weight_scale,
    )
    strict = ties == "strict"
    need = int(alone.sum()) if strict else 0
    if strict and (need > budget or (protected is not None and np.any(np.asarray(protected)[alone]))):
        base = no_attack(graph, alpha, ties)  # some lone agent stays undecided: no unique maximizer
        return lambda solver: GraphSolution(
            base,
            Certificate(
                "milp",
                Status.OPTIMAL,
                (),
                0.0,
                0,
                0,
                0.0,
                0.0,
                "agents without edges cannot all be decided",
                lower_bound=base.efficiency,
            ),
        )

    def lift(solver):
        sol = solver(sub, budget - need, None if protected is None else np.asarray(protected)[keep])
        sx, sy = np.zeros(graph.n, np.int64), np.zeros(graph.n, np.int64)
        sx[keep[list(sol.attack.x_adversaries)]] = 1
        sy[keep[list(sol.attack.y_adversaries)]] = 1
        empty = not sx.any() and not sy.any()  # no attack on the rest: the lone agents need none either
        if strict and not empty:
            sy[alone] = 1
        attack = no_attack(graph, alpha, ties) if empty else attack_from(graph, alpha, sx, sy, ties)
        if attack is None or attack.efficiency != sol.attack.efficiency:
            cert = replace(
                sol.certificate,
                status=Status.FAILED,
                lower_bound=None,
                message="the attack lifted from the graph without its lone agents changed its value",
            )
            return GraphSolution(better(attack, no_attack(graph, alpha, ties)), cert)
        return GraphSolution(attack, sol.certificate)

    return lift
