"""The defender's problem: which K agents to protect so that the informed static adversary's
worst case is as good as possible, solved exactly by column-and-constraint generation.

**Problem.**  Graph G, α, adversary budget B, protection budget K.  The defender picks
P ⊆ N, |P| ≤ K; the adversary then picks S_x, S_y ⊆ N ∖ P with |S_x| + |S_y| ≤ B, and
the efficiency is that of the least-welfare (``strict``: the unique) stochastically stable
state.  V(K) = max_P wc(P), wc(P) the worst case under P (:func:`~solvers.graph.solve.solve_si` with
``protected=P``).  Protecting more only removes attacks, so V is non-decreasing in K.

**Master.**  Over a pool 𝒜 of attacks, each with its adversary sites s(A) and efficiency
η_A, in the scaled welfare w = q·(half-welfare) (integers; w_max = (q+p)|E|):

    max θ   s.t.  θ ≤ w_A + (w_max − w_A)·Σ_{i∈s(A)} p_i  (A ∈ 𝒜),   Σ p_i ≤ K,  p ∈ {0,1}ⁿ.

An attack is available to the adversary exactly when P misses its sites; when P touches
one the row reads θ ≤ w_max, which the efficiency never exceeds.  For every P the rows
available under P are attacks the adversary can make, so the master's value is ≥
min_{A available} η_A ≥ wc(P): the master optimum is an upper bound on V(K).

**Best response.**  For the master's P, the attacker MILP with P protected and the cutoff
θ* (only attacks with η < θ* are sought) either proves wc(P) ≥ θ* — then wc(P) ≥ θ* ≥ V(K)
≥ wc(P), P is optimal — or returns an attack with η < θ* which, added to the pool, cuts P
off.  A P seen again meets its own row, so the loop is finite.  Every wc(P) proven along
the way is a lower bound on V(K); the answer is optimal when the two bounds meet, which
is exact because both are on the integer lattice of w.

**Attack families.**  An answer of the attacker enters the pool with its variants
(:func:`attack_family`): the same kind of hold with one adversary moved at a time, each
validated by a minimum cut.  Every row is an attack the adversary can make whenever P
misses its sites, so the bound stays valid, and one answer now cuts off every P that
misses any variant: on Florentine (α = 3/10, 6 adversaries) the all-y hold has so many
site sets that without them no 6 protected families were proven in a minute.

**Symmetry.**  Each attack enters the pool with its images under the automorphisms found
(:mod:`solvers.graph.exact.automorphisms`); on a vertex-transitive graph an optimal P can be
rotated to hold agent 0, so p_0 = 1 when K ≥ 1.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

import highspy
import numpy as np

from ...certificate import Status
from ...highs_banner import silence_highs_banner
from ..exact.automorphisms import automorphisms
from ..read.graphs import Graph
from ..solve import solve_si
from ..validate.attack import GraphAttack, attack_from, no_attack
from ..exact.symmetry import is_vertex_transitive

__all__ = ["ProtectionRound", "ProtectionSolution", "solve_protection", "AttackPool", "attack_family"]

FAMILY_CUTS_PER_NODE = 16  # minimum cuts spent on an answer's variants, per agent (bench_protect.py)
FAMILY_SHARE = 0.05  # of the time left, at most, for one answer's variants
FAMILY_ROWS = 5000  # master rows, at most, that one answer's variants add (images under symmetry included)
FAMILY_CUTS_PER_ROOM = 4  # minimum cuts per variant the rows leave room for
ATTACKER_SHARE = 0.8  # of the time left, for the attacker's search on the master's P


@dataclass(frozen=True)
class ProtectionRound:
    """One round: the master's P and bound, the attacker's answer to it, the bounds after."""

    protected: tuple[int, ...]
    upper_bound: Fraction  # the master's value: V(K) ≤ it
    response: Fraction | None  # η of the best response found (None: none below the cutoff)
    lower_bound: Fraction  # the best wc(P) proven so far: V(K) ≥ it
    pool: int  # attacks in the master after the round
    seconds: float


@dataclass(frozen=True)
class ProtectionSolution:
    k: int
    protected: tuple[int, ...]  # agent indices, the best P found
    value: Fraction  # proven: wc(protected) ≥ value (equal when status is optimal)
    upper_bound: Fraction  # V(K) ≤ upper_bound
    attack: GraphAttack  # the worst attack left against ``protected``
    status: Status
    rounds: tuple[ProtectionRound, ...]
    seconds: float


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
        """:func:`_scaled` of ``eta``, remembered (the master asks for every row each round)."""
        w = self._scaled.get(eta)
        if w is None:
            w = self._scaled[eta] = _scaled(eta, self.graph, alpha)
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


def _scaled(eta: Fraction, graph: Graph, alpha: Fraction) -> int:
    w = eta * (1 + alpha) * graph.total_weight * alpha.denominator * graph.weight_scale
    assert w.denominator == 1
    return int(w)


def _add_attack_rows(h, pool: AttackPool, alpha: Fraction, n: int, w_max: int) -> None:
    """θ − (w_max − w_A)·Σ_{i∈s(A)} p_i ≤ w_A for every attack of the pool, in one call."""
    items = list(pool.best.items())
    w = np.array([pool.scaled(eta, alpha) for _, eta in items], dtype=np.float64)
    rows = [np.append(pool.sites(s), n) for s, _ in items]
    sizes = np.array([r.size for r in rows], dtype=np.int64)
    starts = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int32)
    index = np.concatenate(rows).astype(np.int32)
    value = np.repeat(-(w_max - w), sizes)
    value[np.cumsum(sizes) - 1] = 1.0  # θ's coefficient, last in each row
    h.addRows(len(items), np.full(len(items), -np.inf), w, index.size, starts, index, value)


def _master(
    pool: AttackPool, graph: Graph, alpha: Fraction, k: int, fix_zero: bool, time_limit: float
) -> tuple[int, frozenset] | None:
    """The master MILP's optimum (scaled θ*, P), or None if it was not proven in time."""
    silence_highs_banner()
    n = graph.n
    w_max = (alpha.denominator + alpha.numerator) * int(graph.edge_weights.sum())
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("threads", 1)
    h.setOptionValue("mip_abs_gap", 0.5)
    h.setOptionValue("mip_rel_gap", 0.0)
    h.setOptionValue("time_limit", max(time_limit, 1e-3))
    lb = np.zeros(n + 1)
    ub = np.concatenate([np.ones(n), [w_max]])
    if fix_zero:
        lb[0] = 1.0
    h.addVars(n + 1, lb, ub)
    h.changeColsIntegrality(
        n + 1, np.arange(n + 1, dtype=np.int32), np.array([highspy.HighsVarType.kInteger] * (n + 1))
    )
    h.changeColsCost(n + 1, np.arange(n + 1, dtype=np.int32), np.concatenate([np.zeros(n), [-1.0]]))
    h.addRow(-np.inf, float(k), n, np.arange(n, dtype=np.int32), np.ones(n))
    if pool.best:
        _add_attack_rows(h, pool, alpha, n, w_max)
    h.run()
    if h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
        return None
    col = np.array(h.getSolution().col_value)
    theta = int(round(col[n]))
    return theta, frozenset(int(i) for i in np.flatnonzero(col[:n] > 0.5))


def solve_protection(
    graph: Graph,
    alpha: Fraction,
    budget: int,
    k: int,
    ties: str,
    *,
    time_limit: float,
    pool: AttackPool | None = None,
    start: tuple[frozenset, Fraction, GraphAttack] | None = None,
) -> ProtectionSolution:
    """V(K) by the loop of the module docstring (arguments checked).  ``pool`` and ``start``
    (a P known to achieve a value, with its attack) carry over from a smaller K."""
    t0 = time.perf_counter()
    pool = AttackPool(graph) if pool is None else pool
    scale = (1 + alpha) * graph.total_weight * alpha.denominator * graph.weight_scale
    base = no_attack(graph, alpha, ties)
    best_p, lower, best_att = start if start is not None else (frozenset(), Fraction(-1), base)
    fix_zero = k >= 1 and is_vertex_transitive(graph)
    rounds: list[ProtectionRound] = []
    status = Status.TIME_LIMIT
    upper = Fraction(1)
    while time.perf_counter() - t0 < time_limit:
        r0 = time.perf_counter()
        master = _master(pool, graph, alpha, k, fix_zero, time_limit - (r0 - t0))
        if master is None:
            break
        theta, P = master
        upper = min(upper, Fraction(theta) / scale)
        if lower >= upper:
            status = Status.OPTIMAL
            break
        left = time_limit - (time.perf_counter() - t0)
        if left <= 0:
            break
        cheap = repaired_attacks(graph, alpha, ties, pool, P, upper)
        if cheap:
            for att in cheap:
                pool.add(att)
            rounds.append(
                ProtectionRound(
                    tuple(sorted(P)),
                    upper,
                    min(a.efficiency for a in cheap),
                    max(lower, 0),
                    len(pool.best),
                    time.perf_counter() - r0,
                )
            )
            continue
        mask = np.zeros(graph.n, dtype=np.int64)
        mask[list(P)] = 1
        sol = solve_si(
            graph,
            alpha,
            budget,
            ties,
            time_limit=ATTACKER_SHARE * left,  # the search may pass its limit a little; the call's must hold
            protected=mask,
            cutoff=upper,
            target=lower if lower >= 0 else None,
            collect=True,
        )
        cert, att = sol.certificate, sol.attack
        found = att.efficiency < upper
        if found:
            pool.add(att)
            family_end = time.perf_counter() + FAMILY_SHARE * max(time_limit - (time.perf_counter() - t0), 0.0)
            room = FAMILY_ROWS // len(pool.perms)  # each variant enters with all its images
            most = min(FAMILY_CUTS_PER_NODE * graph.n, FAMILY_CUTS_PER_ROOM * room)
            for variant in attack_family(graph, alpha, ties, att, upper, most=most, deadline=family_end)[:room]:
                pool.add(variant)
        for other in sol.others:
            if other.efficiency < upper:
                pool.add(other)
        proven = cert.lower_bound  # wc(P) ≥ it, whatever the status
        if proven is not None and proven > lower:
            remaining = att if found else (pool.available(P) or base)
            best_p, lower, best_att = P, proven, remaining
        rounds.append(
            ProtectionRound(
                tuple(sorted(P)),
                upper,
                att.efficiency if found else None,
                max(lower, 0),
                len(pool.best),
                time.perf_counter() - r0,
            )
        )
        if cert.status is Status.FAILED:
            status = Status.FAILED
            break
        if lower >= upper:
            status = Status.OPTIMAL
            break
        if not found and cert.status is Status.TIME_LIMIT:
            break  # the attacker could neither cut P off nor prove it
    return ProtectionSolution(
        k,
        tuple(sorted(best_p)),
        max(lower, Fraction(0)),
        upper,
        best_att,
        status,
        tuple(rounds),
        time.perf_counter() - t0,
    )
