"""The attack portfolio: validated attacks at every size, tried before any MILP.

In order, each with a share of the time (and of ``max_evaluations`` when given):

1. attacks handed in (``start``: those a caller already knows, e.g. from a smaller budget);
2. **tilings** (:mod:`solvers.graph.portfolio.tiling`): periodic y- and x-blocks along a
   depth-first order, the shape of the ring's exact worst case (on graphs whose degrees
   stay within four times their mean: rings, lattices, geometric graphs; not hubs);
3. **holds** (:mod:`solvers.graph.portfolio.holds`) of the regions of
   :mod:`solvers.graph.portfolio.regions`: all-y held by hubs, balls around hubs, the
   densest core, communities, sampled balls, sweeps;
4. **local search** (:mod:`solvers.graph.portfolio.local`) from the best so far.

Every placement is judged by a minimum cut, so the attack returned is validated and its
efficiency an upper bound on the worst case.  With ``max_evaluations`` and no time limit the
result does not depend on the machine (the tests' mode).
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from ..validate.attack import GraphAttack, better, no_attack
from .holds import hold
from .judge import Judge
from .local import improve
from .regions import candidate_regions
from .tiling import tiling_attack

__all__ = ["heuristic_attack"]

_TILING_SHARE = 0.35  # of the portfolio's time
_HOLD_SHARE = 0.75  # of what is left after the tilings


def _placement(graph: Graph, att: GraphAttack) -> tuple[np.ndarray, np.ndarray]:
    sx, sy = np.zeros(graph.n, np.int64), np.zeros(graph.n, np.int64)
    sx[list(att.x_adversaries)], sy[list(att.y_adversaries)] = 1, 1
    return sx, sy


def _lattice_like(graph: Graph) -> bool:
    """Degrees close to their mean (rings, grids, lattices, geometric graphs): where the
    ring's periodic tilings are worth their time; not scale-free graphs with hubs."""
    deg = graph.degrees
    return int(deg.max(initial=0)) <= 4 * float(deg.mean()) + 2


def heuristic_attack(
    graph: Graph,
    alpha: Fraction,
    budget: int,
    ties: str,
    *,
    time_limit: float = 5.0,
    seed: int = 0,
    max_evaluations: int | None = None,
    protected: np.ndarray | None = None,
    start: Iterable[GraphAttack] = (),
    tilings: bool = True,
) -> GraphAttack:
    """The best validated attack the portfolio finds within ``time_limit`` seconds
    (``tilings=False`` leaves out the tilings, whose work is bounded by time only)."""
    base = no_attack(graph, alpha, ties)
    if budget == 0:
        return base
    judge = Judge(
        graph,
        alpha,
        budget,
        ties,
        deadline=time.perf_counter() + time_limit,
        max_evaluations=max_evaluations,
        protected=protected,
    )
    for att in start:
        judge.judge(*_placement(graph, att))
    if protected is None and tilings and _lattice_like(graph):
        with judge.phase(_TILING_SHARE) as j:
            found = tiling_attack(graph, alpha, budget, ties, deadline=j.deadline)
            if found is not None:
                judge.judge(found[1], found[2])
    with judge.phase(_HOLD_SHARE):
        for region in candidate_regions(graph, alpha, budget, seed=seed):
            if judge.done() or hold(judge, region) is None:
                break
    if judge.best is not None:
        improve(judge, *_placement(graph, judge.best))
    return better(base, judge.best)
