"""The master MILP of the DI search for one target t: a policy and a tree into t.

Edge e = (s, i) is agent i flipping in state s (index s·n + i).  By the reduction of
:mod:`.levels` (randomizing never helps, and a state off t attacks at most the move its
tree into t takes) the columns are ``zp``/``zm`` (defend / attack at e), ``x`` (e in the
tree T into t), all binary, and λ.  The resistance of e is w_e = r⁰ + (r⁺ − r⁰) zp −
(r⁰ − r⁻) zm, and with zm ≤ x and zp ≤ 1 − x the tree's weight is linear:
C = Σ r⁰ x − (r⁰ − r⁻) zm.

- **Policy**: zp + x ≤ 1, zm ≤ x, Σ_{e out of s} (zp + zm) ≤ B in every state; no attack
  out of t (an exit of t only enters other roots' trees).
- **Tree into t**: one x out of every state s ≠ t, none out of t, and (added when a
  solution breaks them) x(δ⁺(S)) ≥ 1 for sets S ∌ t: Edmonds' cut description of
  arborescences, whose LP is integral.
- **Cuts** (added by the search): for a tree T' into another state, w(T') − C ≥ λ.

λ is fixed at the threshold (0, or 1 for ``strict``): the master is a feasibility problem.
t can be made stochastically stable (uniquely) by a policy satisfying the cuts iff the
master is feasible; with only some of the trees into other states as cuts, and some of
the sets S, the master is a relaxation, so infeasibility proves that no policy makes t
stable; the search checks a feasible candidate exactly.
"""

from __future__ import annotations

import highspy
import numpy as np

from ...highs_banner import silence_highs_banner
from ...highs_run import run_highs
from .levels import Levels

__all__ = ["Master"]

_INF = highspy.kHighsInf


class Master:
    """The MILP of the module docstring for target ``t``, kept across cut rounds."""

    def __init__(self, levels: Levels, t: int, budget: int, threshold: int):
        silence_highs_banner()
        self.lv, self.t = levels, t
        self.size, self.n = levels.zero.shape
        self.E = E = self.size * self.n
        self.h = h = highspy.Highs()
        for key, val in (("output_flag", False), ("threads", 1), ("mip_rel_gap", 0.0), ("mip_abs_gap", 0.5)):
            h.setOptionValue(key, val)
        self.up = (levels.plus - levels.zero).ravel().astype(float)
        self.down = (levels.zero - levels.minus).ravel().astype(float)
        self.zero = levels.zero.ravel().astype(float)
        out_t = np.zeros(E, bool)
        out_t[t * self.n : (t + 1) * self.n] = True
        self.out_t = out_t
        hi = np.concatenate([self.up > 0, (self.down > 0) & ~out_t, ~out_t, [True]]).astype(float)
        lo = np.zeros(hi.size)
        lo[-1] = hi[-1] = float(threshold)
        self.cols = hi.size
        h.addVars(self.cols, lo, hi)
        ints = np.arange(3 * E, dtype=np.int32)
        h.changeColsIntegrality(ints.size, ints, np.array([highspy.HighsVarType.kInteger] * ints.size))
        self.subtours: set[bytes] = set()
        self._policy_rows(budget)
        self._tree_rows()

    def _rows(self, lower, upper, rows: list[tuple[np.ndarray, np.ndarray]]) -> None:
        starts = np.cumsum([0] + [len(c) for c, _ in rows[:-1]]).astype(np.int32)
        index = np.concatenate([c for c, _ in rows]).astype(np.int32)
        value = np.concatenate([v for _, v in rows]).astype(np.float64)
        self.h.addRows(len(rows), np.asarray(lower, float), np.asarray(upper, float), index.size, starts, index, value)

    def _policy_rows(self, budget: int) -> None:
        E, n = self.E, self.n
        k = np.flatnonzero(~self.out_t)
        pair = [(np.array([j, 2 * E + j]), np.ones(2)) for j in k]  # zp + x ≤ 1
        self._rows(np.full(k.size, -_INF), np.ones(k.size), pair)
        pair = [(np.array([E + j, 2 * E + j]), np.array([1.0, -1.0])) for j in k]  # zm ≤ x
        self._rows(np.full(k.size, -_INF), np.zeros(k.size), pair)
        per = np.arange(E).reshape(self.size, n)
        rows = [(np.concatenate([per[s], E + per[s]]), np.ones(2 * n)) for s in range(self.size)]
        self._rows(np.full(self.size, -_INF), np.full(self.size, float(budget)), rows)

    def _tree_rows(self) -> None:
        n, X = self.n, 2 * self.E
        others = [s for s in range(self.size) if s != self.t]
        self._rows(np.ones(len(others)), np.ones(len(others)), [(X + s * n + np.arange(n), np.ones(n)) for s in others])

    def add_subtour(self, states: np.ndarray) -> bool:
        """x(δ⁺(S)) ≥ 1 for the set S of ``states`` (t ∉ S); False if it was there already."""
        key = np.sort(states).tobytes()
        if key in self.subtours:
            return False
        self.subtours.add(key)
        n, member = self.n, np.zeros(self.size, bool)
        member[states] = True
        edges = (states[:, None] * n + np.arange(n)).ravel()
        leave = edges[~member[(states[:, None] ^ (1 << np.arange(n))).ravel()]]
        self._rows([1.0], [_INF], [(2 * self.E + leave, np.ones(leave.size))])
        return True

    def add_cut(self, succ: np.ndarray) -> None:
        """w(T') − C ≥ λ for the tree T' given by successors (−1 at its root)."""
        n, E = self.n, self.E
        s = np.flatnonzero(succ >= 0)
        edges = s * n + np.log2((s ^ succ[s]).astype(np.float64)).astype(np.int64)
        coef = np.zeros(self.cols)
        coef[2 * E : 3 * E] = -self.zero  # − C
        coef[E : 2 * E] = self.down
        coef[edges] += self.up[edges]  # + w(T')
        coef[E + edges] -= self.down[edges]
        coef[-1] = -1.0
        index = np.flatnonzero(coef)
        self._rows([-float(self.zero[edges].sum())], [_INF], [(index, coef[index])])

    def solve(self, time_limit: float):
        """(status name, defend, attack (bool (2ⁿ, n)), successor per state in the tree
        (−1 at t), C) of the current master."""
        run_highs(self.h, time_limit)
        status = self.h.getModelStatus().name
        if status != "kOptimal":
            return status, None, None, None, float("nan")
        col = np.asarray(self.h.getSolution().col_value)
        E, shape = self.E, (self.size, self.n)
        defend, attack = (col[:E] > 0.5).reshape(shape), (col[E : 2 * E] > 0.5).reshape(shape)
        x = (col[2 * E : 3 * E] > 0.5).reshape(shape)
        succ = np.full(self.size, -1, np.int64)
        s, i = np.nonzero(x)
        succ[s] = s ^ (1 << i)
        cost = float(self.zero @ col[2 * E : 3 * E] - self.down @ col[E : 2 * E])
        return status, defend, attack, succ, cost
