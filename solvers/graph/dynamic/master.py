"""The master MILP of the DI search for one target t: a policy and a tree into t.

Edge e = (s, i) is agent i flipping in state s (index s·n + i).  Columns: ``zp``/``zm``
(defend / attack at e, binary), ``x`` (e in the tree into t, binary), ``y`` = x·zp and
``u`` = x·zm (McCormick: y ≥ x + zp − 1, u ≤ x, u ≤ zm; exact for binaries, and only the
sides that bind are needed), ``a`` (randomized: state s attacks somewhere), and λ.  The
resistance of e is w_e = r⁰ + (r⁺ − r⁰) zp − (r⁰ − r⁻) zm (:mod:`.levels`), and the tree's
weight C = Σ r⁰x + (r⁺ − r⁰)y − (r⁰ − r⁻)u.

- **Policy**: zp + zm ≤ 1; per state the budget of :mod:`.levels` (deterministic
  Σ(zp + zm) ≤ B; randomized Σ zp + a_s ≤ B, zm ≤ a_s); no attack in t (an exit of t only
  enters other roots' trees, so raising it never hurts and lowering it never helps).
- **Tree into t**: one x out of every state s ≠ t, none out of t, and (added when a
  solution breaks them) x(δ⁺(S)) ≥ 1 for sets S ∌ t: Edmonds' cut description of
  arborescences, whose LP is integral.
- **Cuts** (added by the search): for a tree T' into another state, w(T') − C ≥ λ.

Maximizing λ (capped at the threshold 0, or 1 for ``strict``): t can be made stochastically
stable (uniquely) by a policy satisfying the cuts iff λ* reaches the threshold.  With only
some of the trees into other states as cuts, and some of the sets S, the master is a
relaxation, so λ* below the threshold proves that no policy makes t stable; the search
checks a candidate exactly.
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

    def __init__(self, levels: Levels, t: int, budget: int, randomized: bool, threshold: int):
        silence_highs_banner()
        self.lv, self.t, self.size, self.n = levels, t, levels.zero.shape[0], levels.zero.shape[1]
        size, n = self.size, self.n
        self.E = E = size * n
        self.h = h = highspy.Highs()
        for key, val in (("output_flag", False), ("threads", 1), ("mip_rel_gap", 0.0), ("mip_abs_gap", 0.5)):
            h.setOptionValue(key, val)
        up, down = (levels.plus - levels.zero).ravel(), (levels.zero - levels.minus).ravel()
        out_t = np.zeros(size * n, bool)
        out_t[t * n : (t + 1) * n] = True
        self.up, self.down, self.out_t = up, down, out_t
        zp_ub = (up > 0).astype(float)
        zm_ub = ((down > 0) & ~out_t).astype(float)
        extra = size if randomized else 0
        inside = (~out_t).astype(float)
        lo = np.zeros(5 * E + extra + 1)
        hi = np.concatenate([zp_ub, zm_ub, inside, zp_ub * inside, zm_ub, np.ones(extra), [float(threshold)]])
        lo[-1] = float(threshold)  # a feasibility problem: λ fixed at the threshold
        self.cols = lo.size
        h.addVars(self.cols, lo, hi)
        ints = np.concatenate([np.arange(3 * E), np.arange(5 * E, 5 * E + extra)]).astype(np.int32)
        h.changeColsIntegrality(ints.size, ints, np.array([highspy.HighsVarType.kInteger] * ints.size))
        zero = levels.zero.ravel().astype(float)
        # C as a row vector over the columns: r⁰ on x, up on y, −down on u
        self.tree_cost = (np.arange(2 * E, 5 * E), np.concatenate([zero, up.astype(float), -down.astype(float)]))
        self.subtours: set[bytes] = set()
        self._policy_rows(budget, randomized)
        self._tree_rows()

    def _rows(self, lower, upper, rows: list[tuple[np.ndarray, np.ndarray]]) -> None:
        starts = np.cumsum([0] + [len(c) for c, _ in rows[:-1]]).astype(np.int32)
        index = np.concatenate([c for c, _ in rows]).astype(np.int32)
        value = np.concatenate([v for _, v in rows]).astype(np.float64)
        self.h.addRows(len(rows), np.asarray(lower, float), np.asarray(upper, float), index.size, starts, index, value)

    def _policy_rows(self, budget: int, randomized: bool) -> None:
        E, n, size = self.E, self.n, self.size
        e = np.arange(E)
        both = np.flatnonzero((self.up > 0) & (self.down > 0) & ~self.out_t)
        if both.size:
            self._rows(
                np.full(both.size, -_INF), np.ones(both.size), [(np.array([k, E + k]), np.ones(2)) for k in both]
            )
        per = e.reshape(size, n)
        if not randomized:
            rows = [(np.concatenate([per[s], E + per[s]]), np.ones(2 * n)) for s in range(size)]
            self._rows(np.full(size, -_INF), np.full(size, float(budget)), rows)
            return
        a0 = 5 * E
        rows = [(np.concatenate([per[s], [a0 + s]]), np.ones(n + 1)) for s in range(size)]
        self._rows(np.full(size, -_INF), np.full(size, float(budget)), rows)
        rows = [(np.array([E + k, a0 + k // n]), np.array([1.0, -1.0])) for k in range(E)]
        self._rows(np.full(E, -_INF), np.zeros(E), rows)

    def _tree_rows(self) -> None:
        E, n, size, t = self.E, self.n, self.size, self.t
        X, Y, U = 2 * E, 3 * E, 4 * E
        others = [s for s in range(size) if s != t]
        self._rows(np.ones(len(others)), np.ones(len(others)), [(X + s * n + np.arange(n), np.ones(n)) for s in others])
        k = np.flatnonzero(~self.out_t)
        self._rows(  # y ≥ x + zp − 1
            np.full(k.size, -1.0),
            np.full(k.size, _INF),
            [(np.array([Y + j, X + j, j]), np.array([1.0, -1.0, -1.0])) for j in k],
        )
        self._rows(
            np.full(k.size, -_INF), np.zeros(k.size), [(np.array([U + j, X + j]), np.array([1.0, -1.0])) for j in k]
        )
        self._rows(
            np.full(k.size, -_INF), np.zeros(k.size), [(np.array([U + j, E + j]), np.array([1.0, -1.0])) for j in k]
        )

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
        agent = np.log2((s ^ succ[s]).astype(np.float64)).astype(np.int64)
        edges = s * n + agent
        index = np.concatenate([edges, E + edges, self.tree_cost[0], [self.cols - 1]])
        value = np.concatenate([self.up[edges], -self.down[edges], -self.tree_cost[1], [-1.0]])
        keep = value != 0
        lower = -float(self.lv.zero.ravel()[edges].sum())
        self._rows([lower], [_INF], [(index[keep], value[keep])])

    def solve(self, time_limit: float):
        """(status name, λ*, defend, attack (bool (2ⁿ, n)), successor per state in the tree
        (−1 at t), C) of the current master."""
        run_highs(self.h, time_limit)
        status = self.h.getModelStatus().name
        if status == "kInfeasible":
            return status, -float("inf"), None, None, None, float("nan")
        if status != "kOptimal":
            return status, float("nan"), None, None, None, float("nan")
        col = np.asarray(self.h.getSolution().col_value)
        E, shape = self.E, (self.size, self.n)
        defend, attack = (col[:E] > 0.5).reshape(shape), (col[E : 2 * E] > 0.5).reshape(shape)
        x = (col[2 * E : 3 * E] > 0.5).reshape(shape)
        succ = np.full(self.size, -1, np.int64)
        s, i = np.nonzero(x)
        succ[s] = s ^ (1 << i)
        cost = float(np.dot(self.tree_cost[1], col[2 * E : 5 * E]))
        return status, float(col[-1]), defend, attack, succ, cost
