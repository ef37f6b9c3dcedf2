"""``worst_case("DI", graph=...)``: the search of :mod:`.search` as a WorstCase's fields."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ...certificate import Certificate, Status
from ...errors import InvalidInput
from ..api import GraphInfo, graph_budget, with_weight_note
from ..read.graphs import Graph
from .policy import MAX_DI_AGENTS, DIPolicy
from .search import MAX_SEARCH_AGENTS, di_search

__all__ = ["DynamicAttack", "di_worst_case_fields"]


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
    targets_decided: int
    cut_rounds: int


def di_worst_case_fields(
    alpha: Fraction, gamma, budget, graph: Graph, ties: str, method: str, time_limit: float, randomized: bool
) -> dict:
    if method not in ("auto", "exact"):
        raise InvalidInput("method", f"DI on a graph is searched exactly (auto or exact), got {method!r}")
    if graph.n > MAX_DI_AGENTS:
        raise InvalidInput(
            "graph",
            f"DI on a graph is searched exactly on at most {MAX_SEARCH_AGENTS} agents and answered by built "
            f"policies, judged exactly, on at most {MAX_DI_AGENTS}; got {graph.n}",
        )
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
    used = int(found.policy.adv.astype(bool).sum(axis=2).max(initial=0))
    attack = DynamicAttack(
        found.profile,
        found.policy,
        found.policy.table(graph),
        found.policy.deterministic,
        randomized,
        found.static,
        found.si_efficiency,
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
