"""The rows that keep a DI master's x a tree into t, shared by both masters.

The x columns (one per move e = (s, i), index s·n + i, from column ``X``) choose one move
out of every state s ≠ t.  They form a tree into t iff every set S ∌ t is left by some
chosen move, x(δ⁺(S)) ≥ 1 (Edmonds' cut description of arborescences, whose LP is
integral): the masters add these sets when a candidate breaks them, forbid two moves that
undo each other from the start, and for a target whose candidates keep breaking them add
one unit of flow from every state to t (:meth:`TreeRows.add_flow`).
"""

from __future__ import annotations

import highspy
import numpy as np

from ...highs_run import run_highs

__all__ = ["TreeRows"]

_INF = highspy.kHighsInf


class TreeRows:
    """Mixin of the tree rows; the master sets ``h``, ``n``, ``size``, ``E``, ``t``,
    ``out_t`` (bool per move: out of t) and ``X`` (the first x column)."""

    h: highspy.Highs
    n: int
    size: int
    E: int
    t: int
    out_t: np.ndarray
    X: int

    def _init_tree(self) -> None:
        self.subtours: set[bytes] = set()
        self.flow = False
        n, X, t = self.n, self.X, self.t
        pairs = [
            (np.array([X + s * n + i, X + (s ^ (1 << i)) * n + i]), np.ones(2))
            for s in range(self.size)
            if s != t
            for i in range(n)
            if s < s ^ (1 << i) != t
        ]
        self._rows(np.full(len(pairs), -_INF), np.ones(len(pairs)), pairs)

    def _rows(self, lower, upper, rows: list[tuple[np.ndarray, np.ndarray]]) -> None:
        """Add ``rows`` ((columns, values) each) with their bounds, in one call to HiGHS."""
        starts = np.cumsum([0] + [len(c) for c, _ in rows[:-1]]).astype(np.int32)
        index = np.concatenate([c for c, _ in rows]).astype(np.int32)
        value = np.concatenate([v for _, v in rows]).astype(np.float64)
        self.h.addRows(len(rows), np.asarray(lower, float), np.asarray(upper, float), index.size, starts, index, value)

    def add_flow(self) -> None:
        """One unit of flow from every state s ≠ t to t along the x: g_e ≤ (2ⁿ − 1) x_e and
        out − in = 1 at s.  With one x out of every state, x is then a tree into t: the
        subtour sets all at once."""
        if self.flow:
            return
        self.flow = True
        n, E, size, t, X = self.n, self.E, self.size, self.t, self.X
        g0, cap = self.h.getNumCol(), float(size - 1)
        self.h.addVars(E, np.zeros(E), np.where(self.out_t, 0.0, cap))
        e = np.flatnonzero(~self.out_t)
        rows = [(np.array([g0 + j, X + j]), np.array([1.0, -cap])) for j in e]
        self._rows(np.full(e.size, -_INF), np.zeros(e.size), rows)
        agents, rows = np.arange(n), []
        for s in (s for s in range(size) if s != t):
            into = (s ^ (1 << agents)) * n + agents
            rows.append((np.concatenate([g0 + s * n + agents, g0 + into]), np.r_[np.ones(n), -np.ones(n)]))
        self._rows(np.ones(len(rows)), np.ones(len(rows)), rows)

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
        self._rows([1.0], [_INF], [(self.X + leave, np.ones(leave.size))])
        return True

    def _solved(self, time_limit: float) -> tuple[str, np.ndarray | None]:
        """Run the master within ``time_limit``: (HiGHS's status name, the column values
        when it is optimal, else None)."""
        run_highs(self.h, time_limit)
        status = self.h.getModelStatus().name
        if status != "kOptimal":
            return status, None
        return status, np.asarray(self.h.getSolution().col_value)
