"""Entry points on any graph: the worst case of the informed static adversary (SI) and the
exact validation of a static attack, with their input checks (fields named)."""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..certificate import Status
from ..errors import InvalidInput
from ..model import parse_alpha, parse_gamma
from .read.graphs import Graph, parse_graph
from .validate.mincut import graph_static_stability
from ..ring.finite import MAX_FINITE_N
from .exact.cycle import MAX_CYCLE_AGENTS, ring_cycle
from .exact.forest import MAX_TABLE_BYTES, is_forest
from .exact.path import path_order
from .solve import solve_si
from .structure import forest_seconds

__all__ = [
    "GraphInfo",
    "LabelledAttack",
    "GraphValidation",
    "graph_budget",
    "labelled_attack",
    "graph_worst_case",
    "validate_on_graph",
    "with_weight_note",
]


@dataclass(frozen=True)
class GraphInfo:
    name: str
    agents: int
    edges: int
    labels: tuple  # the agents' labels in agent order (given nodes first, then as edges name them)
    weighted: bool = False  # the edges' weights are part of the game


@dataclass(frozen=True)
class LabelledAttack:
    """An attack on a graph with the agents' own labels."""

    profile: str  # the target (the least-welfare stable state): x/y per agent, in agent order
    x_adversaries: tuple  # labels
    y_adversaries: tuple
    efficiency: Fraction  # η of this placement, proven by a minimum cut
    unique: bool  # the target is the unique stochastically stable state


@dataclass(frozen=True)
class GraphValidation:
    method: str  # "min-cut"
    efficiency: Fraction  # least efficiency over the stochastically stable states
    target_stable: bool
    target_unique: bool
    stable_states: int | None  # None: more than could be counted
    worst_profile: str  # x/y per agent, in agent order


def graph_budget(gamma: object, budget: object, graph: Graph) -> tuple[Fraction, int]:
    """(γ, B): exactly one of them given; B = ⌊γ|N|⌋ from γ, γ = B/|N| from B."""
    if (gamma is None) == (budget is None):
        raise InvalidInput("budget", "give exactly one of gamma and budget")
    if budget is not None:
        if isinstance(budget, bool) or not isinstance(budget, int) or not 0 <= budget <= graph.n:
            raise InvalidInput("budget", f"must be an integer in [0, {graph.n}] (the number of agents), got {budget!r}")
        return Fraction(budget, graph.n), budget
    g = parse_gamma(gamma)
    return g, int(g * graph.n)


def labelled_attack(graph: Graph, att) -> LabelledAttack:
    labels = graph.labels
    return LabelledAttack(
        "".join(att.profile),
        tuple(labels[i] for i in att.x_adversaries),
        tuple(labels[i] for i in att.y_adversaries),
        att.efficiency,
        att.unique,
    )


def graph_worst_case(
    alpha: Fraction, gamma, budget, graph, ties: str, method: str, time_limit: float, protected=None
) -> dict:
    """The fields of a WorstCase for SI on ``graph`` (model and options already checked);
    ``protected``: labels of agents no adversary may take."""
    g = parse_graph(graph)
    gam, b = graph_budget(gamma, budget, g)
    mask = None
    if protected is not None:
        if isinstance(protected, (str, bytes)) or not hasattr(protected, "__iter__"):
            raise InvalidInput("protected", f"expected a list of agent labels, got {protected!r}")
        mask = g.indicator(list(protected), "protected")
    cycle_ok = ring_cycle(g, alpha) and mask is None
    if method == "exact" and not (is_forest(g) or cycle_ok):
        raise InvalidInput(
            "method",
            "exact on a graph is a dynamic program for forests and single unweighted cycles "
            f"of at most {MAX_FINITE_N} agents ({MAX_CYCLE_AGENTS} when α's numerator is at most 100; "
            "with protected agents: forests), and this "
            "graph is neither: use auto or milp",
        )
    path_ok = (mask is None or not mask.any()) and path_order(g) is not None
    if method == "exact" and not (cycle_ok or path_ok) and forest_seconds(g, alpha, b, measure=False) is None:
        raise InvalidInput(
            "method",
            f"exact on this forest would keep more than {MAX_TABLE_BYTES >> 20} MiB of dynamic-program "
            "tables (long paths and agents with many children take the most): use auto for a proven interval",
        )
    sol = solve_si(g, alpha, b, ties, time_limit=time_limit, method=method, protected=mask)
    cert, att = sol.certificate, sol.attack
    proven = cert.status is Status.OPTIMAL
    used = len(att.x_adversaries) + len(att.y_adversaries)
    note = ""
    if not proven:
        bound = "none" if cert.lower_bound is None else f"{cert.lower_bound} ≈ {float(cert.lower_bound):.6f}"
        solver = {
            "forest-dp": "dynamic program",
            "frontier-dp": "dynamic program",
            "portfolio": "search (no MILP fits the time left)",
        }.get(cert.method, "MILP")
        note = (
            f"NOT PROVEN: the {solver} stopped with status {cert.status.value}; the attack shown is the best found "
            f"(validated by a minimum cut), its efficiency an upper bound on the worst case; proven lower "
            f"bound: {bound}"
        )
    exact = {"forest-dp": "exact", "frontier-dp": "exact", "ring-dp": "exact", "path-dp": "exact"}
    method = {**exact, "portfolio": "portfolio"}.get(cert.method, "milp")
    note = with_weight_note(note, g)
    return dict(
        method=method,
        gamma=gam,
        efficiency=att.efficiency,
        budget=b,
        adversaries_used=used,
        adversaries_per_agent=Fraction(used, g.n),
        certificate=cert,
        proven=proven,
        note=note,
        graph=GraphInfo(g.name, g.n, g.m, g.labels, g.weighted),
        attack=labelled_attack(g, att),
        protected=None if mask is None else tuple(g.labels[i] for i in np.flatnonzero(mask)),
    )


def with_weight_note(note: str, graph: Graph) -> str:
    """``note``, plus a remark when the graph's edges carry weights the call did not use."""
    if graph.unused_weight is None:
        return note
    extra = (
        f"the edges carry a {graph.unused_weight!r} attribute that this unweighted call does not use (name it "
        f"as the weight to weigh the edges: weight={graph.unused_weight!r} in Python, --weight "
        f'{graph.unused_weight} on the command line, "weight": "{graph.unused_weight}" over HTTP)'
    )
    return f"{note}; {extra}" if note else extra


def _profile(graph: Graph, profile) -> np.ndarray:
    if isinstance(profile, str):
        if len(profile) != graph.n or set(profile) - {"x", "y"}:
            raise InvalidInput("profile", f"expected {graph.n} letters x or y (one per agent, in agent order)")
        return np.array([1 if c == "x" else 0 for c in profile], dtype=np.int64)
    if not isinstance(profile, dict):
        raise InvalidInput("profile", "expected a string of x/y or a mapping label → 'x' | 'y'")
    out = np.full(graph.n, -1, dtype=np.int64)
    for lab, act in profile.items():
        if act not in ("x", "y"):
            raise InvalidInput(f"profile.{lab}", f"must be 'x' or 'y', got {act!r}")
        out[graph.index(lab)] = 1 if act == "x" else 0
    if (out < 0).any():
        missing = graph.labels[int(np.flatnonzero(out < 0)[0])]
        raise InvalidInput("profile", f"every agent needs an action; {missing!r} has none")
    return out


def validate_on_graph(*, alpha: object, profile, x_adversaries=(), y_adversaries=(), graph) -> GraphValidation:
    """Exact stochastic stability of ``profile`` under a static placement on ``graph``."""
    a = parse_alpha(alpha)
    g = parse_graph(graph)
    prof = _profile(g, profile)
    sx, sy = g.indicator(x_adversaries, "x_adversaries"), g.indicator(y_adversaries, "y_adversaries")
    if (sx & sy).any():
        both = g.labels[int(np.flatnonzero(sx & sy)[0])]
        raise InvalidInput("y_adversaries", f"agent {both!r} has an x- and a y-adversary (one per agent)")
    st = graph_static_stability(g, a, sx, sy)
    from .validate.mincut import potential_scaled

    stable = Fraction(potential_scaled(g, prof, a, sx, sy), a.denominator * g.weight_scale) == st.maximum
    worst = "".join("x" if v else "y" for v in st.worst_profile.tolist())
    return GraphValidation("min-cut", st.efficiency, stable, stable and st.unique, st.maximizers, worst)
