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
from ...highs_run import run_highs
from ..read.graphs import Graph
from ..solve import solve_si
from ..validate.attack import GraphAttack, no_attack
from .attacks import AttackPool, attack_family, repaired_attacks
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
    run_highs(h, time_limit)
    if h.getModelStatus() != highspy.HighsModelStatus.kOptimal:
        return None
    col = np.array(h.getSolution().col_value)
    theta = int(round(col[n]))
    return theta, frozenset(int(i) for i in np.flatnonzero(col[:n] > 0.5))


def _round(P, upper: Fraction, found: Fraction | None, lower: Fraction, pool: AttackPool, r0: float) -> ProtectionRound:
    """The record of one round: P, the bounds after it and the attack that cut P off (if any)."""
    return ProtectionRound(
        tuple(sorted(P)), upper, found, max(lower, Fraction(0)), len(pool.best), time.perf_counter() - r0
    )


def _attacker(graph: Graph, alpha: Fraction, budget: int, ties: str, P, limit: float, upper: Fraction, lower):
    """The attacker's best response to P: only attacks below ``upper`` are sought, and a proof
    that wc(P) ≥ ``lower`` is enough (the MILP stops there)."""
    mask = np.zeros(graph.n, dtype=np.int64)
    mask[list(P)] = 1
    return solve_si(
        graph,
        alpha,
        budget,
        ties,
        time_limit=limit,
        protected=mask,
        cutoff=upper,
        target=lower if lower >= 0 else None,
        collect=True,
    )


def _pool_answer(pool: AttackPool, graph: Graph, alpha: Fraction, ties: str, sol, upper: Fraction, deadline) -> bool:
    """Pool the attacker's answer with its variants (until ``deadline``) and every other attack it
    met below ``upper``; whether the answer cuts P off (its η is below ``upper``)."""
    att = sol.attack
    found = att.efficiency < upper
    if found:
        pool.add(att)
        room = FAMILY_ROWS // len(pool.perms)  # each variant enters with all its images
        most = min(FAMILY_CUTS_PER_NODE * graph.n, FAMILY_CUTS_PER_ROOM * room)
        for variant in attack_family(graph, alpha, ties, att, upper, most=most, deadline=deadline)[:room]:
            pool.add(variant)
    for other in sol.others:
        if other.efficiency < upper:
            pool.add(other)
    return found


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
            rounds.append(_round(P, upper, min(a.efficiency for a in cheap), lower, pool, r0))
            continue
        # the search may pass its limit a little; the attacker's call must hold
        sol = _attacker(graph, alpha, budget, ties, P, ATTACKER_SHARE * left, upper, lower)
        cert, att = sol.certificate, sol.attack
        family_end = time.perf_counter() + FAMILY_SHARE * max(time_limit - (time.perf_counter() - t0), 0.0)
        found = _pool_answer(pool, graph, alpha, ties, sol, upper, family_end)
        proven = cert.lower_bound  # wc(P) ≥ it, whatever the status
        if proven is not None and proven > lower:
            remaining = att if found else (pool.available(P) or base)
            best_p, lower, best_att = P, proven, remaining
        rounds.append(_round(P, upper, att.efficiency if found else None, lower, pool, r0))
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
