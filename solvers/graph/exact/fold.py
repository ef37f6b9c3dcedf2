"""Pendant trees folded into the agents they hang from: the bilevel MILP on the 2-core.

**Reduction.**  Peeling agents of degree ≤ 1 until none is left leaves the 2-core C; every
other agent lies in a *pendant tree* hanging from one core agent v (its attachment) or in
a tree with no core agent at all.  For the pendant forest P_v at v the follower's best
potential on P_v given b_v is h_v(b_v), a function of one binary, so a maximizes φ(·;S) iff
(i) a restricted to P_v maximizes φ on P_v given a_v, for every v, and (ii) a restricted
to C maximizes φ_C(b) + Σ_v h_v(b_v) — a minimum cut on C with one more unary term per
attachment.  Strict: a is the unique maximizer iff both are unique (another maximizer
differs from a only inside some P_v, contradicting (i), or on C, contradicting (ii)).

With the margin g_v = h_v(a_v) − h_v(¬a_v), the unary term is Δh_v·b_v, Δh_v = g_v if
a_v = x and −g_v if a_v = y (constants cancel), and φ(a) gains g_v·a_v: in the single-level
MILP of :mod:`solvers.graph.exact.bilevel` ρ_v gets + Δh_v and the optimality row + g_v a_v.

**Menus.**  The forest DP's tables (:mod:`solvers.graph.exact.tree_tables`) give, per
attachment v and action a, the least welfare f of P_v (its edges to v included) with at most
k adversaries in P_v and margin g.  A larger margin only helps the adversary (in (ii) the
follower's best with b_v ≠ a_v falls as g grows, the value at a does not), so only options
undominated in (k smaller, g larger, f smaller) are kept.  Margins at or above hi_v =
(1+α)q·s·Σ_{core e∋v} w_e + 1 are all alike (leaving a_v then loses in every profile), and
below −(hi_v − 1 + own adversary) no profile holds.  Each option is a binary y_o with
Σ_o y_o = 1 per menu and Σ_{a_o = x} y_o = a_v; the budget row counts k_o, the objective
f_o.  A tree with no core agent is a menu of (k, f) alone, its root's condition inside.

The MILP's placement is lifted back by the DP's read-back (:meth:`PendantFold.placement`)
and re-validated by a minimum cut on the whole graph by the caller.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..read.graphs import Graph
from .forest_kernel import INF
from .tree_tables import (
    RootedForest,
    ScaledGame,
    descend,
    merged_children,
    root_values,
    split_children,
    trim_rows,
    with_own,
)

__all__ = ["Menu", "PendantFold", "two_core"]

MAX_MENU_OPTIONS = 50_000
"""More options than this in all menus together: the fold is not used (the plain model is)."""


def two_core(graph: Graph) -> np.ndarray:
    """The 2-core as a 0/1 mask: agents left after peeling those of degree ≤ 1 repeatedly."""
    indptr, nbrs = graph.csr
    degree = graph.degrees.copy()
    alive = np.ones(graph.n, dtype=bool)
    stack = np.flatnonzero(degree <= 1).tolist()
    while stack:
        v = stack.pop()
        if not alive[v]:
            continue
        alive[v] = False
        for u in nbrs[indptr[v] : indptr[v + 1]].tolist():
            if alive[u]:
                degree[u] -= 1
                if degree[u] == 1:
                    stack.append(u)
    return alive


@dataclass(frozen=True)
class Menu:
    """The options of one pendant forest (``agent`` its attachment in the core graph) or of one
    tree without core agents (``agent`` −1); ``root`` is the agent in the whole graph."""

    agent: int
    root: int
    action: np.ndarray
    k: np.ndarray
    gain: np.ndarray
    welfare: np.ndarray

    def __len__(self) -> int:
        return int(self.k.size)


def _undominated(P: np.ndarray, plo: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(k, margin, welfare) of the entries of a table P[k, d − plo] (at most k adversaries,
    margin d) that no entry with fewer adversaries and a larger margin matches or beats."""
    F = np.minimum.accumulate(P[:, ::-1], axis=1)[:, ::-1]  # the least welfare with margin ≥ d
    keep = F < INF
    keep[:, :-1] &= F[:, :-1] < F[:, 1:]
    keep[1:, :] &= F[1:, :] < F[:-1, :]
    k, i = np.nonzero(keep)
    return k, i + plo, F[k, i]


class PendantFold:
    """The 2-core of ``graph``, its pendant forests' DP tables and their menus."""

    def __init__(self, graph, alpha, budget, ties, protected=None, deadline=None):
        self.graph, self.budget = graph, budget
        core = two_core(graph)
        self.core_agents = np.flatnonzero(core)
        index = np.full(graph.n, -1, dtype=np.int64)
        index[self.core_agents] = np.arange(self.core_agents.size)
        inner = core[graph.edges[:, 0]] & core[graph.edges[:, 1]]
        w = graph.weights
        self.core_graph = Graph(
            tuple(graph.labels[i] for i in self.core_agents),
            index[graph.edges[inner]],
            graph.name,
            weights=None if w is None else w[inner],
            weight_scale=graph.weight_scale,
        )
        pend = Graph(graph.labels, graph.edges[~inner], weights=None if w is None else w[~inner])
        self.pendant_weight = int(graph.edge_weights[~inner].sum())
        attach = sorted({int(v) for v in graph.edges[~inner].ravel() if core[v]})
        self.rooted = RootedForest(pend, roots=attach)
        self.game = ScaledGame(
            pend, alpha, None if w is None else w[~inner], graph.weight_scale, ties == "strict", protected
        )
        self.protected = protected
        self.complete = self._tables(core, deadline)
        if self.complete:
            core_weight = self.core_graph.weighted_degrees
            p, q = alpha.numerator, alpha.denominator
            self.reach = {v: (q + p) * int(core_weight[index[v]]) for v in attach}
            self.menus = [self._menu(v, int(index[v])) for v in attach]
            self.menus += [self._free_menu(r) for r in self.rooted.roots if not core[r]]

    def _tables(self, core, deadline) -> bool:
        game, rooted = self.game, self.rooted
        self.tables: list = [None] * self.graph.n
        for v in rooted.order:
            if core[v]:
                continue
            if deadline is not None and time.perf_counter() > deadline:
                return False
            P = [merged_children(game, rooted, self.tables, v, a, self.budget, keep=False) for a in (0, 1)]
            self.tables[v] = [self._own(P[a], v, a) for a in (0, 1)]
        return True

    def _own(self, partial, v: int, a: int) -> np.ndarray:
        """v's table at action a: its children's merged partial with its own adversary or none."""
        P, plo, _, (lo, hi) = partial
        return trim_rows(with_own(self.game, P, plo, a, self.budget, lo, hi, bool(self.game.allowed[v])))

    @property
    def options(self) -> int:
        return sum(len(m) for m in self.menus)

    def _window(self, v: int, a: int) -> tuple[int, int]:
        return -(self.reach[v] + self.game.U[a]), self.reach[v] + 1

    def _partial(self, v: int, a: int, keep: bool = True):
        window = self._window(v, a)
        return merged_children(
            self.game, self.rooted, self.tables, v, a, self.budget, window=window, own=False, keep=keep
        )

    def _menu(self, v: int, agent: int) -> Menu:
        parts = []
        for a in (0, 1):
            P, plo, _, _ = self._partial(v, a, keep=False)
            k, g, f = _undominated(P, plo)
            parts.append((np.full(k.size, a), k, g, f))
        action, k, g, f = (np.concatenate(c) for c in zip(*parts))
        return Menu(agent, v, action, k, g, f)

    def _free_menu(self, root: int) -> Menu:
        """A tree without core agents: its least welfare per budget k, and the root's action."""
        best = root_values(self.tables, root, self.budget)
        action = (best[1] < best[0]).astype(np.int64)
        f = best.min(axis=0)
        keep = f < INF
        keep[1:] &= f[1:] < f[:-1]
        k = np.flatnonzero(keep)
        return Menu(-1, root, action[k], k, np.zeros(k.size, dtype=np.int64), f[k])

    def lift(self, chosen: list[int], core_sx: np.ndarray, core_sy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The whole graph's placement: the core's, and each menu's option ``chosen[i]`` read back."""
        n = self.graph.n
        sx, sy, profile = np.zeros(n, np.int64), np.zeros(n, np.int64), np.ones(n, np.int64)
        sx[self.core_agents] = core_sx
        sy[self.core_agents] = core_sy
        game, rooted, tables = self.game, self.rooted, self.tables
        for menu, o in zip(self.menus, chosen):
            a, k = int(menu.action[o]), int(menu.k[o])
            if menu.agent < 0:
                t = tables[menu.root][a]
                value = int(t[min(k, t.shape[0] - 1), 0])
                descend(game, rooted, tables, menu.root, a, k, game.st, value, self.budget, profile, sx, sy)
                continue
            d = int(menu.gain[o])
            P, plo, steps, _ = self._partial(menu.root, a)
            states = split_children(game, rooted, tables, menu.root, a, steps, k, d, int(P[k, d - plo]))
            for c, ca, ck, cd, cvalue in states:
                descend(game, rooted, tables, c, ca, ck, cd, cvalue, self.budget, profile, sx, sy)
        return sx, sy
