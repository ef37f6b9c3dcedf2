"""Chains of degree-2 agents folded into pairwise menus between the agents they join.

**Reduction.**  In the 2-core C (:mod:`solvers.graph.exact.fold`) an agent is a *branch* if
its degree in C is at least 3; a cycle of C without one gets one.  The other agents lie on
chains u – c_1 – … – c_L – v between branches (u = v: a loop).  With the ends' actions
fixed, the follower's best potential on a chain — its edges, its interior agents'
adversaries and their pendant margins — minus its value at the target a is
h(b_u, b_v) = max over b_{c_1..c_L}, and h(a_u, a_v) ≥ 0.  Hence a maximizes φ(·;S) iff
(i) h(a_u, a_v) = 0 for every chain (its interior is a best reply to its ends), and
(ii) a restricted to the branches maximizes φ_B(b) + Σ_chains h(b_u, b_v) + the pendant
terms.  h is a partial maximum of a supermodular function, so it is supermodular:
λ = h(x,x) + h(y,y) − h(x,y) − h(y,x) ≥ 0, and (ii) is still a minimum cut — a chain acts
as an edge of weight λ between its ends with unary terms, all linear in the chain's
option (:mod:`solvers.graph.exact.folded`).  A loop's h is a function of b_u alone: a unary
margin like a pendant tree's.  Strict: a is the unique maximizer iff (i) has the unique
best reply and (ii) the unique maximizer (another maximizer agrees with a on the branches
or not; either contradicts one of them).

**The dynamic program** runs along the chain from u.  After c_j the state is c_j's target
action A_j and R(b_u, b_j) = the best potential difference over b_{c_1..c_{j−1}} of the
chain so far (its edges up to c_j, the unary terms of c_1..c_j), for b_u ∈ {a_u, ¬a_u},
b_j ∈ {A_j, ¬A_j}.  R(a_u, A_j) = 0 is required (a prefix beating the target between the
same actions could replace it in any profile), so three numbers remain; per state the
least welfare for each number k of adversaries is kept.  R(b_u, ¬A_j) below
R(b_u, A_j) − (1+α)q·s·w_{j,j+1} never wins a later maximum and is cut to −∞.  Strict: every best reply off the target
between ends on target must lose by a lattice step; those are the replies that leave the
target at c_j, so each step checks them (the others were checked before).

**Menus.**  One option per (a_u, a_v, k, h) that no option with the same ends, at most as
many adversaries, at most its welfare and margins h at most its own matches: a lower h
only lowers the follower's alternatives in (ii).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..read.graphs import Graph

__all__ = ["Chain", "ChainMenu", "chain_menu", "split_chains", "staircase"]

NEG = -(1 << 60)  # −∞ for the cut values of R
MAX_CHAIN_STATES = 200_000  # more (key, k) entries at one agent of a chain: the chain is not folded


@dataclass(frozen=True)
class Chain:
    """u – interior – v in the core graph's indices; ``weights`` the L + 1 scaled edge weights."""

    u: int
    interior: tuple[int, ...]
    v: int
    weights: tuple[int, ...]

    @property
    def loop(self) -> bool:
        return self.u == self.v


def split_chains(core: Graph) -> tuple[np.ndarray, list[Chain]]:
    """(branch mask, chains) of a graph whose agents all have degree ≥ 2 (a 2-core): the
    agents of degree ≥ 3, one more agent on each cycle without such an agent, and the
    chains of the other agents between them (each chain once)."""
    indptr, nbrs = core.csr
    w = core.csr_weights
    branch = core.degrees >= 3
    covered = branch.copy()
    chains: list[Chain] = []
    used: set[tuple[int, int]] = set()
    for start in [*np.flatnonzero(branch).tolist(), *range(core.n)]:
        if covered[start] and not branch[start]:
            continue
        branch[start] = covered[start] = True
        for slot in range(int(indptr[start]), int(indptr[start + 1])):
            chain = _walk(start, slot, branch, indptr, nbrs, w, used)
            if chain is not None:
                covered[list(chain.interior)] = True
                chains.append(chain)
    return branch, chains


def _walk(u, slot, branch, indptr, nbrs, w, used) -> Chain | None:
    """The chain leaving branch u through the edge at ``slot`` of the CSR arrays (None: a
    direct edge between branches, or a chain walked already)."""
    prev, cur = u, int(nbrs[slot])
    if (min(u, cur), max(u, cur)) in used or branch[cur]:
        return None
    interior, weights = [], [int(w[slot])]
    while not branch[cur]:
        used.add((min(prev, cur), max(prev, cur)))
        interior.append(cur)
        a = int(indptr[cur])
        nxt = a if int(nbrs[a]) != prev else a + 1
        prev, cur = cur, int(nbrs[nxt])
        weights.append(int(w[nxt]))
    used.add((min(prev, cur), max(prev, cur)))
    return Chain(u, tuple(interior), cur, tuple(weights))


@dataclass(frozen=True)
class ChainMenu:
    """The options of one chain: ends' actions ``au``, ``av``, adversaries ``k``, welfare of
    its edges and pendant trees ``welfare`` (q·s units) and ``h[o, b_u, b_v]`` (q·s units,
    0 at the option's own ends); ``back[o]`` finds its interior in the DP's history."""

    chain: Chain
    au: np.ndarray
    av: np.ndarray
    k: np.ndarray
    welfare: np.ndarray
    h: np.ndarray
    back: list
    history: dict

    def __len__(self) -> int:
        return int(self.k.size)

    def interior(self, o: int) -> list[tuple[int, int]]:
        """(action, local option index) of each interior agent in option o."""
        key, k = self.back[o]
        out = []
        for step in reversed(self.history[int(self.au[o])]):
            f, back = step[key][k]
            key, k, choice = back
            out.append(choice)
        return out[::-1]


class _Steps:
    """The chain's scaled integer game: edge payoffs X·r (x–x), Y·r (y–y); strict 1/0."""

    def __init__(self, X: int, Y: int, strict: int):
        self.X, self.Y, self.st = X, Y, strict

    def e(self, b: int, c: int, r: int) -> int:
        return (self.X if b else self.Y) * r if b == c else 0

    def step(self, A: int, R: tuple, A2: int, r: int, G: int, r_next: int | None):
        """R after the next agent (action A2, unary margin G when off target, edge r to it);
        None when the target stops being a best reply there (strict: the unique one)."""
        base = self.e(A, A2, r)
        if R[1] > NEG and R[1] + self.e(1 - A, A2, r) - base > -self.st:
            return None  # a best reply off target between the ends on target ties or wins
        out = []
        for b0 in (0, 1):  # 0: b_u on target, 1: off
            for off in (0, 1):
                b2 = A2 ^ off
                best = max(
                    R[2 * b0] + self.e(A, b2, r) - base if R[2 * b0] > NEG else NEG,
                    R[2 * b0 + 1] + self.e(1 - A, b2, r) - base if R[2 * b0 + 1] > NEG else NEG,
                )
                out.append(best - G * off if best > NEG else NEG)
        out[0] = 0
        if r_next is not None:
            reach = self.X * r_next
            if out[1] > reach - self.st:
                return None
            for b0 in (0, 1):
                if out[2 * b0 + 1] < out[2 * b0] - reach:
                    out[2 * b0 + 1] = NEG
        return tuple(out)


def chain_menu(chain: Chain, X: int, Y: int, strict: bool, local, budget: int, deadline=None) -> ChainMenu | None:
    """The chain's menu (module docstring); ``local[j][a]``: the options (k, margin G, welfare,
    tag) of interior agent j at action a (its own adversary and pendant forest); None when
    the tables grow past :data:`MAX_CHAIN_STATES` or ``deadline`` passes."""
    game = _Steps(X, Y, 1 if strict else 0)
    history, finals = {}, []
    for a0 in (0, 1):
        run = _run(game, chain, a0, local, budget, deadline)
        if run is None:
            return None
        history[a0] = run
        finals += _close(game, chain, a0, run[-1])
    return _menu(chain, finals, history)


def _run(game: _Steps, chain: Chain, a0: int, local, budget: int, deadline):
    states = {(a0, (0, NEG, NEG, 0)): {0: (0, None)}}
    history = []
    L = len(chain.interior)
    for j in range(L):
        r, r_next = chain.weights[j], chain.weights[j + 1]
        new: dict = {}
        for count, (key, kmap) in enumerate(states.items()):
            if count % 64 == 63 and deadline is not None and time.perf_counter() > deadline:
                return None
            A, R = key
            for A2 in (0, 1):
                edge = game.e(A, A2, r)
                for oi, (ko, G, fo, _tag) in enumerate(local[j][A2]):
                    R2 = game.step(A, R, A2, r, G, r_next)
                    if R2 is None:
                        continue
                    slot = new.setdefault((A2, R2), {})
                    for k, (f, _) in kmap.items():
                        k2, f2 = k + ko, f + edge + fo
                        if k2 <= budget and (k2 not in slot or f2 < slot[k2][0]):
                            slot[k2] = (f2, (key, k, (A2, oi)))
        states = {key: staircase(kmap) for key, kmap in new.items()}
        if sum(len(v) for v in states.values()) > MAX_CHAIN_STATES:
            return None
        if deadline is not None and time.perf_counter() > deadline:
            return None
        history.append(states)
    return history


def staircase(kmap: dict) -> dict:
    """The entries (k → (welfare, …)) whose welfare is below that of every entry with fewer
    adversaries (shared with :mod:`solvers.graph.exact.frontier`)."""
    out, best = {}, None
    for k in sorted(kmap):
        if best is None or kmap[k][0] < best:
            out[k] = kmap[k]
            best = kmap[k][0]
    return out


def _close(game: _Steps, chain: Chain, a0: int, last: dict) -> list:
    """(a_u, a_v, k, welfare, h[b_u, b_v], back) of each end state that keeps the target a best reply."""
    out = []
    r = chain.weights[-1]
    for key, kmap in last.items():
        A, R = key
        for av in (a0,) if chain.loop else (0, 1):
            hh = game.step(A, R, av, r, 0, None)
            if hh is None:
                continue
            h = np.zeros((2, 2), dtype=np.int64)
            for b0 in (0, 1):
                for off in (0, 1):
                    h[a0 ^ b0, av ^ off] = hh[2 * b0 + off] if hh[2 * b0 + off] > NEG else NEG
            if chain.loop:  # only b_u = b_v means anything
                h[a0, 1 - a0] = h[1 - a0, a0] = 0
            edge = game.e(A, av, r)
            out += [(a0, av, k, f + edge, h, (key, k)) for k, (f, _) in kmap.items()]
    return out


def _menu(chain: Chain, finals: list, history: dict) -> ChainMenu:
    """The undominated options among ``finals``: same ends, at most the k, welfare and
    margins everywhere (of equal ones the first).  Swept in (k, welfare, Σh) order, so that
    a row's dominators come before it and only the front kept so far is searched."""
    order = sorted(range(len(finals)), key=lambda i: (*finals[i][:4], int(finals[i][4].sum())))
    fronts: dict = {}
    kept = []
    for i in order:
        au, av, k, f, h, _ = finals[i]
        row = np.concatenate([[k, f], h.ravel()])
        front = fronts.setdefault((au, av), _Front())
        if not front.dominates(row):
            front.add(row)
            kept.append(i)
    au, av, k, f = (np.array([finals[i][c] for i in kept], dtype=np.int64) for c in range(4))
    h = np.array([finals[i][4] for i in kept], dtype=np.int64).reshape(-1, 2, 2)
    return ChainMenu(chain, au, av, k, f, h, [finals[i][5] for i in kept], history)


class _Front:
    """Rows kept so far, in a growing array."""

    def __init__(self):
        self.rows = np.zeros((64, 6), dtype=np.int64)
        self.size = 0

    def dominates(self, row: np.ndarray) -> bool:
        return bool(np.any(np.all(self.rows[: self.size] <= row, axis=1)))

    def add(self, row: np.ndarray) -> None:
        if self.size == self.rows.shape[0]:
            self.rows = np.concatenate([self.rows, np.zeros_like(self.rows)])
        self.rows[self.size] = row
        self.size += 1
