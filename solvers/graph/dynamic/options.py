"""The DI master with one column per state's option: the cuts exact and linear.

An *option* of a state s ≠ t is what the reduced policy of :mod:`.levels` does there: the
move i its tree into t takes, whether it attacks that move, and the set D of defended
moves (i ∉ D).  t's options are its defended sets.  A column z_o per option, one option
per state (Σ_{o of s} z_o = 1), and every move's level is fixed by the option chosen.
Two dominance rules keep the columns few without losing a policy:

- D is as large as the budget allows (B, or B − 1 with the attack), among the moves whose
  defence raises them (r⁺ > r⁰): defending more never lowers a rival's tree and leaves
  the tree into t alone, which uses no defended move;
- a move is attacked only where that lowers it (r⁻ < r⁰); otherwise the option without
  the attack and with one more defender is as good.

The tree's weight is C = Σ_o cost_o z_o (the level of the option's tree move), and
x_e = Σ of the options of s whose tree move is e, which the rows of :mod:`.tree_rows`
(no move undone, the sets S ∌ t left, the flow) keep a tree into t.  A cut (a ranking of
a tree into u, :func:`.master.ranked_moves`) asks Σ_s min_{e ∈ A_s} w_e ≥ C + λ; under
option o of s the min is a number c_o, so the cut is the single row Σ_o c_o z_o − C ≥ λ.
Per state and cut this is the convex hull of the options' values, where the compact
master relaxes each min by its own binaries: the same integer points, a tighter
relaxation.  Written sparse: c_o = b_s + δ_o with b_s the min
at r⁰, and Σ_s b_s moved to the right-hand side.  The path cuts of :mod:`.paths` are
linear in the same columns, and so is the whole path game of :mod:`.game`, each term
being fixed by one state's option (:meth:`OptionMaster.add_game`).

On the benchmark's 8-agent graphs with one adversary the master has about 13 600 option
columns and 3 300 rows before its cuts, where the compact one has 6 100 columns and 5 600
rows; a cut is one row here and a few hundred there.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from itertools import combinations
from math import comb

import highspy
import numpy as np

from ...highs_banner import silence_highs_banner
from .levels import Levels
from .master import _OPTIONS
from .tree_rows import TreeRows

__all__ = ["OptionMaster", "OptionTable", "option_count", "option_table"]

_INF = highspy.kHighsInf
_BIG = np.iinfo(np.int64).max


def _state_options(levels: Levels, s: int, t: int, budget: int) -> list[tuple[int, bool, tuple[int, ...]]]:
    """(tree move or −1 at t, attacked, defended set) for every undominated option of s."""
    n = levels.zero.shape[1]
    raise_ok = [j for j in range(n) if levels.plus[s, j] > levels.zero[s, j]]
    if s == t:
        return [(-1, False, d) for d in combinations(raise_ok, min(budget, len(raise_ok)))]
    out = []
    for i in range(n):
        others = [j for j in raise_ok if j != i]
        out += [(i, False, d) for d in combinations(others, min(budget, len(others)))]
        if budget and levels.minus[s, i] < levels.zero[s, i]:
            out += [(i, True, d) for d in combinations(others, min(budget - 1, len(others)))]
    return out


@dataclass(frozen=True, eq=False)
class OptionTable:
    """Every undominated option, by state: its state, tree move (−1 at t), whether it
    attacks that move, the defended moves (bool (K, n)), the level of each move of its
    state under it (int64 (K, n)), the level of its tree move (0 at t), and ``first``:
    state s has the options first[s] … first[s + 1] − 1."""

    state: np.ndarray
    move: np.ndarray
    attack: np.ndarray
    defend: np.ndarray
    level: np.ndarray
    cost: np.ndarray
    first: np.ndarray


def option_table(levels: Levels, t: int, budget: int) -> OptionTable:
    """The :class:`OptionTable` of target ``t`` (the module docstring's options)."""
    size, n = levels.zero.shape
    rows = [(s, *o) for s in range(size) for o in _state_options(levels, s, t, budget)]
    state = np.array([r[0] for r in rows], np.int64)
    move = np.array([r[1] for r in rows], np.int64)
    attack = np.array([r[2] for r in rows], bool)
    defend = np.zeros((len(rows), n), bool)
    for k, r in enumerate(rows):
        defend[k, list(r[3])] = True
    level = np.where(defend, levels.plus[state], levels.zero[state])
    hit = np.flatnonzero((move >= 0) & attack)
    level[hit, move[hit]] = levels.minus[state[hit], move[hit]]
    cost = np.where(move >= 0, level[np.arange(state.size), np.maximum(move, 0)], 0)
    first = np.searchsorted(state, np.arange(size + 1))
    return OptionTable(state, move, attack, defend, level, cost, first)


def option_count(levels: Levels, t: int, budget: int) -> int:
    """The number of option columns the master for ``t`` would have, counted without
    listing them: C(k, min(B, k)) defended sets among k raisable moves, per tree move."""
    per_state, raisable = _tree_move_options(levels, budget)
    at_t = comb(int(raisable[t]), min(budget, int(raisable[t])))
    return int(sum(per_state) - per_state[t]) + at_t


@lru_cache(maxsize=4)
def _tree_move_options(levels: Levels, budget: int) -> tuple[tuple[int, ...], np.ndarray]:
    """Per state, its options as a state off the target (all tree moves), and its number
    of raisable moves; kept for the last few searches (``levels`` hashes by identity)."""
    raisable = levels.plus > levels.zero
    k = raisable.sum(axis=1)[:, None] - raisable  # raisable moves other than the tree move
    count = np.vectorize(lambda m, b: comb(m, min(b, m)), otypes=[object])
    plain = count(k, budget)
    attacked = np.where(levels.minus < levels.zero, count(k, max(budget - 1, 0)), 0) if budget else 0
    total = plain + attacked
    return tuple(int(v) for v in total.sum(axis=1)), raisable.sum(axis=1)


class OptionMaster(TreeRows):
    """The master of the module docstring for target ``t``; the interface of
    :class:`.master.Master`."""

    def __init__(self, levels: Levels, t: int, budget: int, threshold: int, bonus: np.ndarray | None = None):
        silence_highs_banner()
        self.lv, self.t, self.threshold, self.bonus, self.game = levels, t, float(threshold), bonus, False
        self.size, self.n = size, n = levels.zero.shape
        self.E = E = size * n
        table = option_table(levels, t, budget)
        self.state, self.move, self.attack, self.defend = table.state, table.move, table.attack, table.defend
        self.level, self.cost, self.first = table.level, table.cost, table.first
        K = self.K = self.state.size
        self.h = h = highspy.Highs()
        for key, val in _OPTIONS:
            h.setOptionValue(key, val)
        self.X, self.C = K, K + E  # first x column, the C column
        out_t = np.zeros(E, bool)
        out_t[t * n : (t + 1) * n] = True
        self.out_t = out_t
        h.addVars(K + E + 1, np.zeros(K + E + 1), np.concatenate([np.ones(K), np.where(out_t, 0.0, 1.0), [_INF]]))
        ints = np.arange(K, dtype=np.int32)
        h.changeColsIntegrality(K, ints, np.array([highspy.HighsVarType.kInteger] * K))
        self._structure_rows()
        self._init_tree()

    def _structure_rows(self) -> None:
        n, X, t, size = self.n, self.X, self.t, self.size
        ks = [np.arange(self.first[s], self.first[s + 1]) for s in range(size)]
        self._rows(np.ones(size), np.ones(size), [(k, np.ones(k.size)) for k in ks])
        rows = []
        for s in (s for s in range(size) if s != t):
            for i in range(n):
                k = ks[s][self.move[ks[s]] == i]
                rows.append((np.r_[X + s * n + i, k], np.r_[1.0, -np.ones(k.size)]))
        self._rows(np.zeros(len(rows)), np.zeros(len(rows)), rows)
        has = np.flatnonzero(self.move >= 0)
        self._rows([0.0], [0.0], [(np.r_[self.C, has], np.r_[1.0, -self.cost[has].astype(float)])])

    def add_cuts(self, cuts: list[np.ndarray]) -> None:
        """Σ_o δ_o z_o − C ≥ λ − Σ_s b_s for each of ``cuts`` (the module docstring), in one call."""
        lower, rows = [], []
        for allowed in cuts:
            at = allowed[self.state]
            c = np.where(at, self.level, _BIG).min(axis=1)
            base = np.where(allowed, self.lv.zero, _BIG).min(axis=1)
            base[~allowed.any(axis=1)] = 0
            c[~at.any(axis=1)] = 0
            delta = c - base[self.state]
            k = np.flatnonzero(delta)
            rows.append((np.r_[k, self.C], np.r_[delta[k].astype(float), -1.0]))
            lower.append(self.threshold - float(base.sum()))
        if rows:
            self._rows(lower, [_INF] * len(rows), rows)

    def add_paths(self, paths: list[list[int]]) -> None:
        """w(P) − Σ_{v ∈ P, v ≠ t} w_T(v) ≥ λ for each simple path P out of t (a list of
        states): the rerooting cut of :mod:`.paths`.  Under option o of a state the move
        a → b weighs ``level[o, i]`` and the state's tree move ``cost[o]``."""
        rows = []
        for path in paths:
            coef = np.zeros(self.K)
            for a, b in zip(path[:-1], path[1:]):
                i = int(a ^ b).bit_length() - 1
                ka, kb = slice(self.first[a], self.first[a + 1]), slice(self.first[b], self.first[b + 1])
                coef[ka] += self.level[ka, i]
                coef[kb] -= self.cost[kb]
            k = np.flatnonzero(coef)
            rows.append((k, coef[k]))
        if rows:
            self._rows([self.threshold] * len(rows), [_INF] * len(rows), rows)

    def add_game(self) -> None:
        """The path game of :mod:`.game` as rows: every path cut at once, linear in the z.

        A column φ_v per state, the least cost of a walk from v under the chosen options:
        φ_v ≤ c_o(v → v^i) + φ_{v^i} for every move (c_o summed over v's options times
        their z: the level out of t, max(0, level − cost) elsewhere), φ_u ≤ −cost_o(u) at
        every u ≠ t (the walk stops there) and φ_u ≤ −``bonus``[u] where a free basin pays
        (the constructor's ``bonus``, :meth:`.basins.Basins.bonus`), and φ_t ≥ λ.  Under a
        policy making t stable with this master's tree a least one, the walks' least costs
        satisfy every row (:mod:`.game`), so the rows cut off no such point; they ask all
        paths of the game, where :meth:`add_paths` adds some of them unclipped.  Added
        once; a second call does nothing."""
        if self.game:
            return
        self.game = True
        size, n, t, f0, bonus = self.size, self.n, self.t, self.h.getNumCol(), self.bonus
        self.h.addVars(size, np.full(size, -_INF), np.full(size, _INF))
        self._rows([self.threshold], [_INF], [(np.array([f0 + t]), np.ones(1))])
        rows, upper = [], []
        for v in range(size):
            ks = np.arange(self.first[v], self.first[v + 1])
            if v != t:
                rows.append((np.r_[f0 + v, ks], np.r_[1.0, self.cost[ks].astype(float)]))
                upper.append(0.0)
                if bonus is not None and bonus[v] > 0:
                    rows.append((np.array([f0 + v]), np.ones(1)))
                    upper.append(-float(bonus[v]))
            for i in range(n):
                c = self.level[ks, i] if v == t else np.maximum(self.level[ks, i] - self.cost[ks], 0)
                k = c != 0
                rows.append((np.r_[f0 + v, f0 + (v ^ (1 << i)), ks[k]], np.r_[1.0, -1.0, -c[k].astype(float)]))
                upper.append(0.0)
        self._rows(np.full(len(rows), -_INF), upper, rows)

    def solve(self, time_limit: float):
        """(status name, defend, attack (bool (2ⁿ, n)), successor per state in the tree
        (−1 at t), C) of the current master."""
        status, col = self._solved(time_limit)
        if col is None:
            return status, None, None, None, float("nan")
        z = col[: self.K] > 0.5
        shape = (self.size, self.n)
        defend, attack = np.zeros(shape, bool), np.zeros(shape, bool)
        defend[self.state[z]] = self.defend[z]
        k = np.flatnonzero(z & self.attack)
        attack[self.state[k], self.move[k]] = True
        succ = np.full(self.size, -1, np.int64)
        k = np.flatnonzero(z & (self.move >= 0))
        succ[self.state[k]] = self.state[k] ^ (1 << self.move[k])
        return status, defend, attack, succ, float(self.cost[z].sum())
