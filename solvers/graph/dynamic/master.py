"""The master MILP of the DI search for one target t: a policy and a tree into t.

Edge e = (s, i) is agent i flipping in state s (index s·n + i).  By the reduction of
:mod:`.levels` (randomizing never helps, and a state off t attacks at most the move its
tree into t takes) the columns are ``zp``/``zm`` (defend / attack at e), ``x`` (e in the
tree T into t), all binary, and λ.  The resistance of e is w_e = r⁰ + (r⁺ − r⁰) zp −
(r⁰ − r⁻) zm, and with zm ≤ x and zp ≤ 1 − x the tree's weight is linear:
C = Σ r⁰ x − (r⁰ − r⁻) zm.

- **Policy**: zp + x ≤ 1, zm ≤ x, Σ_{e out of s} (zp + zm) ≤ B in every state; no attack
  out of t (an exit of t only enters other roots' trees).
- **Tree into t**: one x out of every state s ≠ t, none out of t, and the rows of
  :mod:`.tree_rows` (no move undone, the sets S ∌ t left, the flow).
- **Cuts** (added by the search), one per tree T' into another state u: rank the states
  by their depth in T' (then by code); any choice of one move per state s ≠ u into a
  state ranked before s is a tree into u (ranks fall along every path, so it ends at u),
  and every tree into u must weigh at least C + λ.  So Σ_s min_{e ∈ A_s} w_e − C ≥ λ,
  with A_s the moves of s into earlier states, written with a column m_s per state:
  m_s ≤ w_e for e ∈ A_s.  T' is one such choice: the cut covers it and every tree that
  swaps moves along the ranking — the defended move of T' and its alternatives at once.
  Each m_s is bounded by c_s of :func:`move_caps` (no policy of budget B lifts the min
  past it); a move whose w_e cannot fall below c_s gets no row, a state with no such move
  enters as the constant c_s, and each row is written with its levels cut at c_s
  (m_s ≤ min(r⁰, c_s) + … : the same integer points, a tighter LP).  On the benchmark's
  8-agent graphs that leaves 8–23 % of the rows.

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
from .bounds import move_caps
from .levels import Levels
from .tree_rows import TreeRows

__all__ = ["Master", "cut_values", "ranked_moves"]

_INF = highspy.kHighsInf
# Most masters are infeasible, and a proof is what is asked: HiGHS's primal heuristics
# only cost time there (bench/RESULTS.md, ninth session: the 7-path 48 s → 25 s).
_HEURISTICS_OFF = tuple(
    (f"mip_heuristic_run_{name}", False)
    for name in ("feasibility_jump", "rins", "rens", "root_reduced_cost", "zi_round", "shifting")
)
# HiGHS 1.16's presolve cycled, past its time limit, on an option master of the 8-agent
# random tree with two adversaries (bench/RESULTS.md, fourteenth session: over 150 s of a
# 7.8 s limit); with its rules "parallel rows and columns" (13) or "sparsify" (14) off it
# ends in 3–4 s.  Both are off.
_PRESOLVE_RULES_OFF = (1 << 13) | (1 << 14)
_OPTIONS = (
    ("output_flag", False),
    ("threads", 1),
    ("mip_rel_gap", 0.0),
    ("mip_abs_gap", 0.5),
    ("mip_heuristic_effort", 0.0),
    ("presolve_rule_off", _PRESOLVE_RULES_OFF),
    *_HEURISTICS_OFF,
)


def ranked_moves(succ: np.ndarray) -> np.ndarray:
    """A_s for the tree given by successors (−1 at its root), bool (2ⁿ, n): the moves of s
    into states ranked before s, by depth in the tree and then by code."""
    size = succ.size
    n = size.bit_length() - 1
    depth = np.full(size, -1, np.int64)
    depth[succ < 0] = 0
    while (depth < 0).any():
        todo = np.flatnonzero((depth < 0) & (depth[np.maximum(succ, 0)] >= 0))
        depth[todo] = depth[succ[todo]] + 1
    rank = np.empty(size, np.int64)
    rank[np.lexsort((np.arange(size), depth))] = np.arange(size)
    codes = np.arange(size)
    return rank[codes[:, None] ^ (1 << np.arange(n))] < rank[:, None]


def cut_values(allowed: np.ndarray, res: np.ndarray) -> np.ndarray:
    """Σ_s min_{e ∈ A_s} w_e of each cut (``allowed`` (k, 2ⁿ, n)) under resistances ``res``:
    the least weight of the trees the cut stands for."""
    least = np.where(allowed, res[None], np.iinfo(np.int64).max).min(axis=2)
    return np.where(allowed.any(axis=2), least, 0).sum(axis=1)


class Master(TreeRows):
    """The MILP of the module docstring for target ``t``, kept across cut rounds."""

    def __init__(self, levels: Levels, t: int, budget: int, threshold: int):
        silence_highs_banner()
        self.lv, self.t, self.threshold = levels, t, float(threshold)
        self.size, self.n = levels.zero.shape
        self.E = E = self.size * self.n
        self.h = h = highspy.Highs()
        for key, val in _OPTIONS:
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
        self.X, self.budget = 2 * E, budget
        self._policy_rows(budget)
        self._tree_rows()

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
        n, X, t = self.n, self.X, self.t
        others = [s for s in range(self.size) if s != t]
        self._rows(np.ones(len(others)), np.ones(len(others)), [(X + s * n + np.arange(n), np.ones(n)) for s in others])
        self._init_tree()

    def add_cuts(self, cuts: list[np.ndarray]) -> None:
        """Σ_s m_s − C ≥ λ, m_s ≤ w_e for e ∈ A_s (each of ``cuts``, from
        :func:`ranked_moves`): the module docstring's cut, with each m_s bounded by
        :func:`move_caps` and only the rows of the moves that can fall below that bound.
        All in one call to HiGHS (each call costs about the model's size)."""
        m0, caps, lower, upper = self.h.getNumCol(), list[np.ndarray](), list[float](), list[float]()
        rows = list[tuple[np.ndarray, np.ndarray]]()
        for allowed in cuts:
            cap, rows_lo, rows_up, cut_rows = self._cut(allowed, m0)
            m0 += cap.size
            caps.append(cap)
            lower += rows_lo
            upper += rows_up
            rows += cut_rows
        if rows:
            cap = np.concatenate(caps).astype(float)
            self.h.addVars(cap.size, np.zeros(cap.size), cap)
            self._rows(lower, upper, rows)

    def _cut(self, allowed: np.ndarray, m0: int):
        """(the bounds of the cut's m columns, numbered from ``m0``, and its rows)."""
        n, E = self.n, self.E
        states = np.flatnonzero(allowed.any(axis=1))
        cap = move_caps(self.lv.plus[states], self.lv.zero[states], allowed[states], self.budget)
        low = np.where(self.out_t.reshape(self.size, n), self.lv.zero, self.lv.minus)[states]
        free = allowed[states] & (low < cap[:, None])
        has_rows = free.any(axis=1)  # a state without such a move has m_s = its bound: a constant
        k, i = np.nonzero(free[has_rows])
        e = states[has_rows][k] * n + i
        bound = cap[has_rows][k].astype(float)  # the row at each level, no higher than the bound
        top = np.minimum(self.zero[e], bound)
        up, down = np.minimum(self.zero[e] + self.up[e], bound) - top, top - (self.zero[e] - self.down[e])
        rows = [
            (np.array([m0 + kk, ee, E + ee]), np.array([1.0, -u, d * (not self.out_t[ee])]))
            for kk, ee, u, d in zip(k, e, up, down)
        ]
        index = np.concatenate([m0 + np.arange(int(has_rows.sum())), np.arange(E, 3 * E), [self.cols - 1]])
        value = np.concatenate([np.ones(int(has_rows.sum())), self.down, -self.zero, [-1.0]])
        keep = value != 0
        rows.append((index[keep], value[keep]))
        lower = [-_INF] * e.size + [-float(cap[~has_rows].sum())]
        return cap[has_rows], lower, list(top) + [_INF], rows

    def add_paths(self, paths: list[list[int]]) -> None:
        """The path cuts of :meth:`.options.OptionMaster.add_paths`: w(P) − Σ_{v ∈ P, v ≠ t} w_T(v) ≥ λ,
        with w_e = r⁰ + (r⁺ − r⁰) zp − (r⁰ − r⁻) zm and w_T(v) = Σ_i r⁰ x − (r⁰ − r⁻) zm over v's moves."""
        E, n, rows, lower = self.E, self.n, [], []
        for path in paths:
            coef: dict[int, float] = {}
            const = 0.0
            for a, b in zip(path[:-1], path[1:]):
                e = a * n + int(a ^ b).bit_length() - 1
                const += self.zero[e]
                coef[e] = coef.get(e, 0.0) + self.up[e]
                coef[E + e] = coef.get(E + e, 0.0) - self.down[e]
                for f in range(b * n, (b + 1) * n):
                    coef[2 * E + f] = coef.get(2 * E + f, 0.0) - self.zero[f]
                    coef[E + f] = coef.get(E + f, 0.0) + self.down[f]
            k = np.array([j for j, v in coef.items() if v], np.int64)
            rows.append((k, np.array([coef[j] for j in k])))
            lower.append(self.threshold - const)
        self._rows(lower, [_INF] * len(rows), rows)

    def solve(self, time_limit: float):
        """(status name, defend, attack (bool (2ⁿ, n)), successor per state in the tree
        (−1 at t), C) of the current master."""
        status, col = self._solved(time_limit)
        if col is None:
            return status, None, None, None, float("nan")
        E, shape = self.E, (self.size, self.n)
        defend, attack = (col[:E] > 0.5).reshape(shape), (col[E : 2 * E] > 0.5).reshape(shape)
        x = (col[2 * E : 3 * E] > 0.5).reshape(shape)
        succ = np.full(self.size, -1, np.int64)
        s, i = np.nonzero(x)
        succ[s] = s ^ (1 << i)
        cost = float(self.zero @ col[2 * E : 3 * E] - self.down @ col[E : 2 * E])
        return status, defend, attack, succ, cost
