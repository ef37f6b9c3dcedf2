"""``worst_case("DI", graph=...)``: the search of :mod:`.search` as a WorstCase's fields."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ...certificate import Certificate, Status
from ...errors import InvalidInput
from ..api import GraphInfo, graph_budget, with_weight_note
from ..read.graphs import Graph
from .held import held_bound
from .policy import MAX_DI_AGENTS, DIPolicy
from .search import MAX_SEARCH_AGENTS, di_search

__all__ = [
    "DynamicAttack",
    "di_past_bound",
    "di_past_search",
    "di_worst_case_fields",
    "di_static_fields",
    "ring_aggressive",
]


@dataclass(frozen=True, eq=False)
class DynamicAttack:
    """The DI policy found on a graph: its target and its placements in every state.

    ``table`` maps every profile (x/y per agent, in agent order) to the placements of that
    state's support by label; ``deterministic``: one placement per state.  ``static``: the
    static worst case (SI) was not beaten, and the policy is its placement in every state.
    """

    profile: str
    policy: DIPolicy
    table: dict
    deterministic: bool
    randomized: bool  # what was searched: all stationary policies, or deterministic ones
    static: bool
    si_efficiency: Fraction
    si_proven: bool  # false: SI was not proven in time; si_efficiency is its best placement's value
    targets_decided: int
    cut_rounds: int


def di_worst_case_fields(
    alpha: Fraction, gamma, budget, graph: Graph, ties: str, method: str, time_limit: float, randomized: bool
) -> dict:
    if method not in ("auto", "exact"):
        raise InvalidInput("method", f"DI on a graph is searched exactly (auto or exact), got {method!r}")
    if graph.n > MAX_DI_AGENTS:
        return di_static_fields(alpha, gamma, budget, graph, ties, method, time_limit)
    gam, b = graph_budget(gamma, budget, graph)
    found = di_search(graph, alpha, b, ties=ties, time_limit=time_limit)  # deterministic suffices (levels.py)
    status = Status.OPTIMAL if found.proven else Status.TIME_LIMIT
    cert = Certificate(
        "di-search", status, (), 0.0, 0, found.cut_rounds, 0.0, found.seconds, "", None, found.lower_bound
    )
    note = ""
    if not found.proven and graph.n > MAX_SEARCH_AGENTS:
        note = (
            f"NOT PROVEN: beyond the exact search ({MAX_SEARCH_AGENTS} agents) the answer is achieved by the better of "
            "the static worst case and the frontier policy built for the graph, each evaluated exactly (an upper "
            f"bound); proven lower bound, from the targets no policy can hold: {found.lower_bound}"
        )
    elif not found.proven:
        note = (
            f"NOT PROVEN: the DI search stopped at its time limit; the policy shown is the best found (evaluated "
            f"exactly), its efficiency an upper bound; proven lower bound: {found.lower_bound}"
        )
    elif found.static:
        note = "no dynamic policy beats the static worst case: the answer is SI's placement, used in every state"
    if not found.si_proven:
        note += (" " if note else "") + (
            "The static worst case that starts the search was not proven in time: si_efficiency is its best "
            "placement's value (an upper bound on SI's)."
        )
    used = int(found.policy.adv.astype(bool).sum(axis=2).max(initial=0))
    attack = DynamicAttack(
        found.profile,
        found.policy,
        found.policy.table(graph),
        found.policy.deterministic,
        randomized,
        found.static,
        found.si_efficiency,
        found.si_proven,
        found.targets_decided,
        found.cut_rounds,
    )
    return dict(
        method="exact" if found.proven else "di-search",
        gamma=gam,
        efficiency=found.efficiency,
        budget=b,
        adversaries_used=used,
        adversaries_per_agent=Fraction(used, graph.n),
        certificate=cert,
        proven=found.proven,
        note=with_weight_note(note, graph),
        graph=GraphInfo(graph.name, graph.n, graph.m, graph.labels, graph.weighted),
        dynamic=attack,
    )


def di_static_fields(alpha: Fraction, gamma, budget, graph: Graph, ties: str, method: str, time_limit: float) -> dict:
    """DI past :data:`MAX_DI_AGENTS` agents, where no policy is judged state by state: the
    informed static attack (SI's worst case or its best attack found, validated by a
    minimum cut), used in every state.  A static placement is a DI policy, so its η is an
    upper bound on the DI worst case, achieved; the lower bound is :func:`di_past_bound`.
    So the answer is the interval [bound, η_SI], never proven."""
    from ..api import graph_worst_case

    if method != "auto":
        raise InvalidInput(
            "method",
            f"DI is searched exactly on graphs of at most {MAX_SEARCH_AGENTS} agents; past {MAX_DI_AGENTS} it is "
            f"answered by the static attack (auto), got {method!r}",
        )
    si = graph_worst_case(alpha, gamma, budget, graph, ties, "auto", time_limit)
    if si["budget"] == 0:  # no adversary: DI and SI are the same unattacked game
        return si
    eta, ring = di_past_search(alpha, si["budget"], graph, ties, si["efficiency"])
    bound = min(di_past_bound(alpha, si["budget"], graph, ties), eta)
    if ring is not None:
        return _ring_fields(si, ring, graph, bound, ties)
    si_cert = si["certificate"]
    cert = Certificate(
        "si-placement", Status.TIME_LIMIT, (), 0.0, 0, 0, si_cert.build_seconds, si_cert.solve_seconds, "", None,
        bound,
    )  # fmt: skip
    proof = "SI's proven worst case" if si["proven"] else "the best static attack found (SI not proven)"
    note = (
        f"NOT PROVEN: past {MAX_DI_AGENTS} agents no DI policy is evaluated state by state; the answer is {proof}, "
        "a static placement used in every state (a DI policy, validated by a minimum cut), so the DI worst case "
        f"lies in [{bound}, efficiency] ({_BOUND_WHY[ties]}). simulate(graph=..., policy={{'kind': 'frontier', "
        f"'budget': {si['budget']}}}) measures the frontier policy built for the graph"
    )
    return {**si, "method": "si-placement", "certificate": cert, "proven": False, "note": with_weight_note(note, graph)}


_BOUND_WHY = {
    "strict": "the lower bound: the least welfare a strict equilibrium held by at most B defenders can have",
    "adversary": "no DI lower bound above 0 is known under ties='adversary'",
}


def di_past_bound(alpha: Fraction, budget: int, graph: Graph, ties: str) -> Fraction:
    """DI's proven lower bound past :data:`MAX_DI_AGENTS`: :func:`.held.held_bound` under
    ``strict`` (the target must be a strict equilibrium that B defenders hold), else 0."""
    return held_bound(graph, alpha, budget) if ties == "strict" else Fraction(0)


def di_past_search(alpha: Fraction, budget: int, graph: Graph, ties: str, si_efficiency: Fraction):
    """DI's achieved value past :data:`MAX_DI_AGENTS` from SI's at the same budget: (η, the
    ring solver's answer) where the paper's aggressive policy on this cycle is lower
    (:func:`ring_aggressive`), else (SI's η, None); an upper bound on the DI worst case."""
    ring = ring_aggressive(alpha, budget, graph, ties)
    if ring is not None and ring.efficiency < si_efficiency:
        return ring.efficiency, ring
    return si_efficiency, None


def ring_aggressive(alpha: Fraction, budget: int, graph: Graph, ties: str):
    """The ring solver's finite DI worst case (the paper's aggressive policies, Definition 3,
    offensive adversary counted) when ``graph`` is one unweighted cycle of at most
    MAX_FINITE_N agents, else None."""
    from ...api import worst_case
    from ...ring.finite import MAX_FINITE_N
    from ..exact.cycle import cycle_order

    if graph.weighted or graph.n > MAX_FINITE_N or cycle_order(graph) is None:
        return None
    return worst_case("DI", alpha=alpha, gamma=Fraction(budget, graph.n), n=graph.n, ties=ties)


def _ring_fields(si: dict, ring, graph: Graph, bound: Fraction, ties: str) -> dict:
    """DI on a cycle past MAX_DI_AGENTS: the aggressive policy's exact value on the ring, an
    achieved upper bound (the ring solver's patterns describe it), over ``bound``."""
    cert = Certificate("ring-aggressive", Status.TIME_LIMIT, (), 0.0, 0, 0, 0.0, 0.0, "", None, bound)
    note = (
        f"NOT PROVEN: past {MAX_DI_AGENTS} agents no DI policy is evaluated state by state; this cycle is answered "
        "by the paper's aggressive policy on the ring (Definition 3, its offensive adversary counted; the ring "
        "solver's exact value, below SI's static attack), a DI policy, so the DI worst case lies in "
        f"[{bound}, efficiency] ({_BOUND_WHY[ties]})"
    )
    return {
        **si,
        "method": "ring-aggressive",
        "efficiency": ring.efficiency,
        "adversaries_used": ring.adversaries_used,
        "adversaries_per_agent": ring.adversaries_per_agent,
        "certificate": cert,
        "proven": False,
        "note": with_weight_note(note, graph),
        "attack": None,
        "patterns": ring.patterns,
        "policy": "aggressive",
        "offensive_adversaries": ring.offensive_adversaries,
    }
