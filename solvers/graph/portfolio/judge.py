"""The portfolio's referee: every placement a construction proposes is judged by a minimum
cut (:mod:`solvers.graph.validate.mincut`), and the best one kept.

A placement is judged as it is: its efficiency is the least welfare over its
stochastically stable states (``strict``: 1 unless the maximizer is unique), so whatever
construction proposed it, the best judged efficiency is an upper bound on the worst case.
Constructions only propose placements within the budget, so the best within a budget B
is at most the best within any B' < B that the same constructions reach: a larger budget
never reports a weaker attack than one judged for a smaller one.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from fractions import Fraction

import numpy as np

from ..read.graphs import Graph
from ..validate.attack import GraphAttack
from ..validate.mincut import GraphStability, graph_static_stability

__all__ = ["Judge"]


class Judge:
    """Judges placements until ``deadline`` (``time.perf_counter()``) or ``max_evaluations``."""

    def __init__(
        self,
        graph: Graph,
        alpha: Fraction,
        budget: int,
        ties: str,
        *,
        deadline: float,
        max_evaluations: int | None = None,
        protected: np.ndarray | None = None,
    ):
        self.graph, self.alpha, self.budget, self.ties = graph, alpha, budget, ties
        self.deadline, self.max_evaluations = deadline, max_evaluations
        self.free = np.ones(graph.n, dtype=bool) if protected is None else ~np.asarray(protected, dtype=bool)
        self.evaluations = 0
        self.best: GraphAttack | None = None

    @contextmanager
    def phase(self, share: float):
        """Within the block, judging stops after ``share`` of the time and of the
        evaluations left (the portfolio splits its work between constructions)."""
        deadline, most = self.deadline, self.max_evaluations
        now = time.perf_counter()
        self.deadline = now + share * max(deadline - now, 0.0)
        if most is not None:
            self.max_evaluations = self.evaluations + int(share * max(most - self.evaluations, 0))
        try:
            yield self
        finally:
            self.deadline, self.max_evaluations = deadline, most

    def done(self) -> bool:
        if self.max_evaluations is not None and self.evaluations >= self.max_evaluations:
            return True
        return time.perf_counter() > self.deadline

    def judge(self, sx: np.ndarray, sy: np.ndarray) -> tuple[Fraction, GraphStability] | None:
        """(η, stability) of the placement (protected sites dropped), None once out of time
        or when it exceeds the budget."""
        if self.done():
            return None
        sx = (np.asarray(sx) & self.free).astype(np.int64)
        sy = (np.asarray(sy) & self.free & ~sx.astype(bool)).astype(np.int64)
        if int(sx.sum() + sy.sum()) > self.budget:
            return None
        self.evaluations += 1
        st = graph_static_stability(self.graph, self.alpha, sx, sy)
        eta = Fraction(1) if self.ties == "strict" and not st.unique else st.efficiency
        if (
            self.best is None
            or eta < self.best.efficiency
            or (
                eta == self.best.efficiency
                and sx.sum() + sy.sum() < len(self.best.x_adversaries) + len(self.best.y_adversaries)
            )
        ):
            if self.ties == "adversary" or st.unique or (sx.sum() + sy.sum() == 0):
                profile = tuple("x" if v else "y" for v in st.worst_profile.tolist())
                self.best = GraphAttack(
                    profile, tuple(np.flatnonzero(sx).tolist()), tuple(np.flatnonzero(sy).tolist()), eta, st.unique
                )
        return eta, st
