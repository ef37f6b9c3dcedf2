"""The defender's question on any graph: which K agents to protect (no adversary can take
them), the worst case that remains, and what each extra protected agent buys.

``protect`` answers one K; ``protection_curve`` answers K = 0..K_max in one call, the
attacks found for one K kept for the next (the method: :mod:`solvers.graph.protect.search`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from fractions import Fraction

from ...certificate import Status
from ...errors import InvalidInput
from ...model import parse_alpha
from ...ring.segments import parse_ties
from ..api import GraphInfo, LabelledAttack, graph_budget, labelled_attack, with_weight_note
from ..read.graphs import Graph, parse_graph
from .search import AttackPool, solve_protection

__all__ = ["Protection", "ProtectionStep", "ProtectionCurve", "protect", "protection_curve", "MAX_PROTECT_TIME"]

MAX_PROTECT_TIME = 3600.0  # seconds, the most one call may be given (HTTP caps it lower)


@dataclass(frozen=True)
class ProtectionStep:
    """One round of the defender's loop, with the agents' labels."""

    protected: tuple  # the master's candidate P
    upper_bound: Fraction  # V(K) ≤ this after the master
    response: Fraction | None  # the attacker's answer to P (None: none below the bound, P proven)
    lower_bound: Fraction  # the best proven worst case over the candidates so far: V(K) ≥ this
    attacks: int  # attacks (with their images) in the master
    seconds: float


@dataclass(frozen=True)
class Protection:
    """V(K): the best K agents to protect and the worst case left."""

    graph: GraphInfo
    alpha: Fraction
    gamma: Fraction
    budget: int  # adversaries
    protect: int  # K, the protection budget
    ties: str
    protected: tuple  # labels of the agents to protect (at most K)
    efficiency: Fraction  # V(K) when proven; else a proven lower bound: wc(protected) ≥ it
    upper_bound: Fraction  # V(K) ≤ this (= efficiency when proven)
    unprotected: Fraction  # V(0): the worst case with nobody protected (a bound when not proven)
    unprotected_proven: bool
    attack: LabelledAttack  # the worst attack left against ``protected``
    status: Status  # optimal, time_limit or failed
    rounds: tuple[ProtectionStep, ...]
    seconds: float
    note: str = ""

    @property
    def proven(self) -> bool:
        return self.status is Status.OPTIMAL

    @property
    def gap(self) -> Fraction:
        return self.upper_bound - self.efficiency


@dataclass(frozen=True)
class ProtectionCurve:
    """V(K) for K = 0..K_max: the price of protection."""

    steps: tuple[Protection, ...]

    def csv(self) -> str:
        """One row per K: exact values as p/q beside floats, the protected labels (their text,
        a grid's "0,2") joined by ';', quoted as CSV needs; a newline after every row."""
        import csv
        import io

        from ..read.graphs import label_text

        out = io.StringIO()
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(["protect", "efficiency", "efficiency_float", "upper_bound", "proven", "protected", "seconds"])
        for s in self.steps:
            writer.writerow(
                [
                    s.protect,
                    s.efficiency,
                    f"{float(s.efficiency):.6f}",
                    s.upper_bound,
                    str(s.proven).lower(),
                    ";".join(str(label_text(v)) for v in s.protected),
                    f"{s.seconds:.3f}",
                ]
            )
        return out.getvalue()


def _check_protect(value: object, graph: Graph, field: str = "protect") -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= graph.n:
        raise InvalidInput(field, f"must be an integer in [0, {graph.n}] (the number of agents), got {value!r}")
    return value


def _check_time(value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value <= MAX_PROTECT_TIME:
        raise InvalidInput("time_limit", f"must be a number of seconds in (0, {MAX_PROTECT_TIME:g}], got {value!r}")
    return float(value)


def _checked(alpha, gamma, budget, graph, ties, time_limit, weight=None):
    a = parse_alpha(alpha)
    g = parse_graph(graph, weight=weight)
    gam, b = graph_budget(gamma, budget, g)
    return a, g, gam, b, parse_ties(ties), _check_time(time_limit)


def _steps(g: Graph, sol) -> tuple[ProtectionStep, ...]:
    return tuple(
        ProtectionStep(
            tuple(g.labels[i] for i in r.protected), r.upper_bound, r.response, r.lower_bound, r.pool, r.seconds
        )
        for r in sol.rounds
    )


def _result(g, a, gam, b, ties, sol, unprotected) -> Protection:
    note = ""
    if sol.status is not Status.OPTIMAL:
        note = (
            f"NOT PROVEN: stopped with status {sol.status.value}; protecting the agents shown leaves a worst "
            f"case of at least {sol.value} (proven), and no choice of {sol.k} agents does better than "
            f"{sol.upper_bound}"
        )
    elif sol.k > 0 and sol.value == unprotected.value and unprotected.status is Status.OPTIMAL:
        note = (
            f"protection does not help here: every choice of {sol.k} agents leaves the unprotected worst "
            f"case {sol.value}"
        )
    note = with_weight_note(note, g)
    return Protection(
        GraphInfo(g.name, g.n, g.m, g.labels, g.weighted),
        a,
        gam,
        b,
        sol.k,
        ties,
        tuple(g.labels[i] for i in sol.protected),
        sol.value,
        sol.upper_bound,
        unprotected.value,
        unprotected.status is Status.OPTIMAL,
        labelled_attack(g, sol.attack),
        sol.status,
        _steps(g, sol),
        sol.seconds,
        note,
    )


def _curve(a, g, gam, b, ties, time_limit, ks) -> list[Protection]:
    t0 = time.perf_counter()
    pool, start, out, zero = AttackPool(g, seconds=min(1.0, 0.1 * time_limit)), None, [], None
    for k in sorted(ks):
        left = max(time_limit - (time.perf_counter() - t0), 1e-3)
        sol = solve_protection(g, a, b, k, ties, time_limit=left, pool=pool, start=start)
        zero = sol if zero is None else zero
        if k in ks:
            out.append(_result(g, a, gam, b, ties, sol, zero))
        start = (frozenset(sol.protected), sol.value, sol.attack)
    return out


def protect(
    *,
    alpha: object,
    gamma: object = None,
    budget: object = None,
    graph: object,
    protect: object = 1,
    ties: str = "adversary",
    time_limit: float = 60.0,
    weight: str | None = None,
) -> Protection:
    """The best ``protect`` = K agents to protect against the informed static adversary with
    budget γ (B = ⌊γ|N|⌋) or ``budget`` on ``graph``, and the worst case V(K) that remains.

    V(0) is solved first (its attacks seed the search); ``time_limit`` covers the whole call.
    On a time limit the result keeps the best protected set found with both bounds."""
    a, g, gam, b, ties, limit = _checked(alpha, gamma, budget, graph, ties, time_limit, weight)
    k = _check_protect(protect, g)
    return _curve(a, g, gam, b, ties, limit, {0, k})[-1]


def protection_curve(
    *,
    alpha: object,
    gamma: object = None,
    budget: object = None,
    graph: object,
    max_protect: object = 3,
    ties: str = "adversary",
    time_limit: float = 120.0,
    weight: str | None = None,
) -> ProtectionCurve:
    """V(K) for K = 0..``max_protect`` in one call (the attacks found reused across K)."""
    a, g, gam, b, ties, limit = _checked(alpha, gamma, budget, graph, ties, time_limit, weight)
    k = _check_protect(max_protect, g, "max_protect")
    return ProtectionCurve(tuple(_curve(a, g, gam, b, ties, limit, set(range(k + 1)))))
