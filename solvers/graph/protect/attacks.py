"""The attacks the defender's master knows (:mod:`solvers.graph.protect.search`): the pool
with its images under symmetry, cheap repairs of blocked attacks, and attack families."""

from __future__ import annotations

import time
from fractions import Fraction

import numpy as np

from ..exact.automorphisms import automorphisms
from ..read.graphs import Graph
from ..validate.attack import GraphAttack, attack_from

__all__ = ["AttackPool", "attack_family", "repaired_attacks", "scaled_welfare"]


class AttackPool:
    """Attacks found so far (with their images), one row per distinct site set, the least
    efficiency kept; shared across protection budgets."""

    def __init__(self, graph: Graph, *, seconds: float = 1.0):
        self.graph = graph
        self.perms = automorphisms(graph, seconds=seconds)  # the search for them stops after ``seconds``
        self.best: dict[frozenset, Fraction] = {}  # site set → least efficiency of an attack on it
        self._source: dict[frozenset, tuple[GraphAttack, int]] = {}  # … and that attack: (original, image)
        self._sites: dict[frozenset, np.ndarray] = {}  # … and its agents, sorted (the master's rows)
        self._scaled: dict[Fraction, int] = {}

    def add(self, att: GraphAttack) -> None:
        """``att`` and its images under the automorphisms; an image's profile is only built
        when it is asked for (a ring of 800 has 1600 of them)."""
        sites_of = np.asarray(att.x_adversaries + att.y_adversaries, dtype=np.int64)
        for k, perm in enumerate(self.perms):
            sites = frozenset(perm[sites_of].tolist())
            old = self.best.get(sites)
            if old is None or att.efficiency < old:
                self.best[sites] = att.efficiency
                self._source[sites] = (att, k)
                if old is None:
                    self._sites[sites] = np.sort(perm[sites_of])

    def sites(self, sites: frozenset) -> np.ndarray:
        """The agents of ``sites``, sorted, as an array."""
        return self._sites[sites]

    def attack(self, sites: frozenset) -> GraphAttack:
        """The pool's attack on ``sites``, its profile built from the original it images."""
        att, k = self._source[sites]
        return att if k == 0 and _is_identity(self.perms[0]) else _image(att, self.perms[k])

    def scaled(self, eta: Fraction, alpha: Fraction) -> int:
        """:func:`scaled_welfare` of ``eta``, remembered (the master asks for every row each round)."""
        w = self._scaled.get(eta)
        if w is None:
            w = self._scaled[eta] = scaled_welfare(eta, self.graph, alpha)
        return w

    def touched(self, protected: frozenset, below: Fraction, most: int) -> list[GraphAttack]:
        """Up to ``most`` of the least-efficiency attacks below ``below`` that ``protected`` blocks."""
        hit = sorted(((eta, s) for s, eta in self.best.items() if s & protected and eta < below), key=lambda t: t[0])
        return [self.attack(s) for _, s in hit[:most]]

    def available(self, protected: frozenset) -> GraphAttack | None:
        """The least-efficiency attack in the pool that misses ``protected``."""
        ok = [(eta, s) for s, eta in self.best.items() if not (s & protected)]
        return self.attack(min(ok, key=lambda t: t[0])[1]) if ok else None


def _is_identity(perm: np.ndarray) -> bool:
    return bool(np.array_equal(perm, np.arange(perm.size)))


def _image(att: GraphAttack, perm: np.ndarray) -> GraphAttack:
    profile = [""] * len(att.profile)
    for i, c in enumerate(att.profile):
        profile[int(perm[i])] = c
    return GraphAttack(
        tuple(profile),
        tuple(sorted(int(perm[i]) for i in att.x_adversaries)),
        tuple(sorted(int(perm[i]) for i in att.y_adversaries)),
        att.efficiency,
        att.unique,
    )


def repaired_attacks(
    graph: Graph, alpha: Fraction, ties: str, pool: AttackPool, protected: frozenset, below: Fraction, *, most: int = 20
) -> list[GraphAttack]:
    """Cheap answers to P before the MILP: blocked attacks of the pool with their blocked
    adversaries dropped, or moved to a free neighbour, each validated by a minimum cut;
    those below ``below`` (each cuts P off the master, no proof needed)."""
    indptr, nbrs = graph.csr
    out = []
    for att in pool.touched(protected, below, most):
        sx = np.zeros(graph.n, dtype=np.int64)
        sy = np.zeros(graph.n, dtype=np.int64)
        sx[list(att.x_adversaries)], sy[list(att.y_adversaries)] = 1, 1
        blocked = [i for i in att.x_adversaries + att.y_adversaries if i in protected]
        dropped_x, dropped_y = sx.copy(), sy.copy()
        dropped_x[blocked], dropped_y[blocked] = 0, 0
        moved_x, moved_y = dropped_x.copy(), dropped_y.copy()
        for i in blocked:
            free = [
                j
                for j in nbrs[indptr[i] : indptr[i + 1]].tolist()
                if j not in protected and not moved_x[j] and not moved_y[j]
            ]
            if free:
                (moved_x if sx[i] else moved_y)[free[0]] = 1
        for cx, cy in ((dropped_x, dropped_y), (moved_x, moved_y)):
            cand = attack_from(graph, alpha, cx, cy, ties)
            if cand is not None and cand.efficiency < below:
                out.append(cand)
    return out


def attack_family(
    graph: Graph,
    alpha: Fraction,
    ties: str,
    att: GraphAttack,
    below: Fraction,
    *,
    most: int,
    deadline: float = float("inf"),
) -> list[GraphAttack]:
    """Attacks like ``att`` with other sites: one adversary moved at a time to another agent
    of the same action in the target (a y-adversary to a y-agent, an x- to an x-agent),
    depth first from ``att`` (so the variants drift apart), each validated by a minimum
    cut, kept when below ``below``.  One answer of the attacker thus rules out every
    protected set that misses one of the variants, not only those that miss ``att``'s own
    sites (an all-y hold has many site sets).  At most ``most`` minimum cuts, and none
    after ``deadline`` (``time.perf_counter()``)."""
    profile = np.array([c == "x" for c in att.profile])
    seen = {frozenset(att.x_adversaries + att.y_adversaries)}
    queue, out, cuts = [att], [], 0
    while queue and cuts < most and time.perf_counter() < deadline:
        cur = queue.pop()
        sx = np.zeros(graph.n, dtype=np.int64)
        sy = np.zeros(graph.n, dtype=np.int64)
        sx[list(cur.x_adversaries)], sy[list(cur.y_adversaries)] = 1, 1
        for i in cur.x_adversaries + cur.y_adversaries:
            side = sx if sx[i] else sy
            for j in np.flatnonzero((profile == bool(sx[i])) & (sx == 0) & (sy == 0)).tolist():
                sites = frozenset(set(cur.x_adversaries + cur.y_adversaries) - {i} | {j})
                if sites in seen or cuts >= most or time.perf_counter() >= deadline:
                    continue
                seen.add(sites)
                side[i], side[j] = 0, 1
                cand = attack_from(graph, alpha, sx, sy, ties)
                side[i], side[j] = 1, 0
                cuts += 1
                if cand is not None and cand.efficiency < below:
                    out.append(cand)
                    queue.append(cand)
    return out


def scaled_welfare(eta: Fraction, graph: Graph, alpha: Fraction) -> int:
    """w = q·s·(half-welfare) of an efficiency η, an integer (the master's lattice)."""
    w = eta * (1 + alpha) * graph.total_weight * alpha.denominator * graph.weight_scale
    assert w.denominator == 1
    return int(w)
