"""JSON-ready views of results: exact rationals as {"exact": "p/q", "value": float}.

The CLI's ``--json`` and the HTTP API print these same shapes.
"""

from __future__ import annotations

from dataclasses import asdict
from fractions import Fraction
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the JSON shapes need no solver loaded
    from .api import Curve, Pattern, WorstCase
    from .certificate import Certificate
    from .ring.closed_form import Saturation
    from .ring.policies import Policy
    from .ring.realize import RingAttack
    from .ring.stability import Validation
    from .simulation import SimulationResult

__all__ = [
    "rational_json",
    "labels_json",
    "graph_info_json",
    "certificate_json",
    "worst_case_json",
    "saturation_json",
    "curve_json",
    "policy_json",
    "ring_attack_json",
    "simulation_json",
    "validation_json",
    "table1_cell_json",
    "protection_json",
    "protection_curve_json",
    "figure_data_json",
    "layout_json",
]


def rational_json(value: Fraction) -> dict:
    """{"exact": "p/q", "value": float}; integers print as "p"."""
    return {"exact": str(value), "value": float(value)}


def _pattern_json(p: Pattern) -> dict:
    out = asdict(p)
    out["cost_per_agent"] = rational_json(p.cost_per_agent)
    out["share"] = None if p.share is None else rational_json(p.share)
    return out


def _float_or_none(x: float) -> float | None:
    return x if x == x and abs(x) != float("inf") else None  # JSON has no inf/NaN


def certificate_json(cert: Certificate) -> dict:
    rounds = [
        {
            "mu": rational_json(r.mu),
            "pi": rational_json(r.pi),
            "entering": None if r.entering is None else {"lx": r.entering[0], "ly": r.entering[1]},
            "trace": [_step_json(s) for s in r.trace],
        }
        for r in cert.rounds
    ]
    return {
        "method": cert.method,
        "status": cert.status.value,
        "message": cert.message,
        "dinkelbach_trace": [_step_json(s) for s in cert.dinkelbach_trace],
        "rounds": rounds,
        "mip_gap": _float_or_none(cert.mip_gap),
        "nodes": cert.nodes,
        "solves": cert.solves,
        "build_seconds": cert.build_seconds,
        "solve_seconds": cert.solve_seconds,
        "cross_check": _optional(cert.cross_check),
        "lower_bound": _optional(cert.lower_bound),
    }


def _optional(value: Fraction | None) -> dict | None:
    return None if value is None else rational_json(value)


def _step_json(step) -> dict:
    return {"lambda": rational_json(step.lam), "F": rational_json(step.value), "source": step.source}


def worst_case_json(wc: WorstCase) -> dict:
    return {
        "model": wc.model,
        "alpha": rational_json(wc.alpha),
        "gamma": rational_json(wc.gamma),
        "k": wc.k,
        "n": wc.n,
        "ties": wc.ties,
        "method": wc.method,
        "proven": wc.proven,
        "note": wc.note,
        "efficiency": rational_json(wc.efficiency),
        "lower_bound": _optional(wc.lower_bound),
        "interval": {"lower": _optional(wc.lower_bound), "upper": rational_json(wc.efficiency)},
        "policy": wc.policy,
        "budget": wc.budget,
        "offensive": wc.offensive,
        "adversaries_per_agent": rational_json(wc.adversaries_per_agent),
        "adversaries_used": wc.adversaries_used,
        "offensive_adversaries": wc.offensive_adversaries,
        "patterns": [_pattern_json(p) for p in wc.patterns],
        "certificate": None if wc.certificate is None else certificate_json(wc.certificate),
        "graph": None if wc.graph is None else graph_info_json(wc.graph),
        "attack": None if wc.attack is None else graph_attack_json(wc.attack),
        "protected": None if wc.protected is None else labels_json(wc.protected),
        "dynamic": None if wc.dynamic is None else dynamic_attack_json(wc.dynamic),
    }


def dynamic_attack_json(d) -> dict:
    def placement(pl: dict) -> dict:
        return {k: labels_json(pl[k]) for k in ("x_adversaries", "y_adversaries")}

    return {
        "profile": d.profile,
        "deterministic": d.deterministic,
        "randomized": d.randomized,
        "static": d.static,
        "si_efficiency": rational_json(d.si_efficiency),
        "si_proven": d.si_proven,
        "targets_decided": d.targets_decided,
        "cut_rounds": d.cut_rounds,
        "table": {s: [placement(pl) for pl in support] for s, support in d.table.items()},
    }


def labels_json(labels) -> list:
    """Agents' labels in their JSON form (a tuple such as (0, 2) as "0,2")."""
    from .graph.read.graphs import label_text

    return [label_text(lab) for lab in labels]


def graph_info_json(info) -> dict:
    return {
        "name": info.name,
        "agents": info.agents,
        "edges": info.edges,
        "labels": labels_json(info.labels),
        "weighted": info.weighted,
    }


def graph_attack_json(att) -> dict:
    return {
        "profile": att.profile,
        "x_adversaries": labels_json(att.x_adversaries),
        "y_adversaries": labels_json(att.y_adversaries),
        "efficiency": rational_json(att.efficiency),
        "unique": att.unique,
    }


def saturation_json(s: Saturation) -> dict:
    return {
        "alpha": rational_json(s.alpha),
        "ell_star": s.ell_star,
        "value": rational_json(s.value),
        "gamma_sat_si": rational_json(s.gamma_sat_si),
        "gamma_sat_di": rational_json(s.gamma_sat_di),
    }


def curve_json(c: Curve) -> dict:
    unproven = set(c.unproven)
    return {
        "model": c.model,
        "alpha": rational_json(c.alpha),
        "k": c.k,
        "n": c.n,
        "ties": c.ties,
        "method": c.method,
        "points": [
            {"gamma": rational_json(g), "efficiency": rational_json(e), "proven": i not in unproven}
            for i, (g, e) in enumerate(zip(c.gammas, c.efficiencies))
        ],
    }


def policy_json(p: Policy) -> dict:
    return {
        "kind": p.kind,
        "n": p.n,
        "x_adversaries": list(p.x_adversaries),
        "y_adversaries": list(p.y_adversaries),
        "target": p.target,
        "defend": list(p.defend),
        "random_count": p.random_count,
        "budget": p.budget,
    }


def ring_attack_json(a: RingAttack) -> dict:
    return {
        "model": a.model,
        "alpha": rational_json(a.alpha),
        "gamma": rational_json(a.gamma),
        "n": a.n,
        "ties": a.ties,
        "offensive": a.offensive,
        "profile": a.profile,
        "placement_at_target": {"x_adversaries": list(a.x_at_target), "y_adversaries": list(a.y_at_target)},
        "policy": policy_json(a.policy),
        "budget": a.budget,
        "adversaries_used": a.adversaries_used,
        "efficiency": rational_json(a.efficiency),
    }


def simulation_json(r: SimulationResult) -> dict:
    out = {
        k: getattr(r, k)
        for k in (
            "mean_efficiency",
            "stderr",
            "time_at_target",
            "steps_per_second",
            "flips_per_second",
            "flips",
            "steps",
            "replicas",
            "beta",
            "seed",
            "lanes",
        )
    }
    out["replica_means"] = list(r.replica_means)
    out["trace"] = (
        None if r.trace is None else [{"start": w.start, "end": w.end, "efficiency": w.efficiency} for w in r.trace]
    )
    return out


def validation_json(v: Validation) -> dict:
    return {
        "method": v.method,
        "efficiency": rational_json(v.efficiency),
        "target_stable": v.target_stable,
        "target_unique": v.target_unique,
        "stable_states": v.stable_states,
        "worst_profile": v.worst_profile,
    }


def table1_cell_json(c) -> dict:
    return {
        "model": c.model,
        "alpha": rational_json(c.alpha),
        "n": c.n,
        "simulated": simulation_json(c.simulated),
        "exact": rational_json(c.exact),
        "exact_offensive_free": _optional(c.exact_free),
        "bound": rational_json(c.bound),
        "paper": c.paper,
        "reproduces_paper": list(c.reproduces),
    }


def _protection_step_json(r) -> dict:
    return {
        "protected": labels_json(r.protected),
        "upper_bound": rational_json(r.upper_bound),
        "response": _optional(r.response),
        "lower_bound": rational_json(r.lower_bound),
        "attacks": r.attacks,
        "seconds": r.seconds,
    }


def protection_json(p) -> dict:
    """A :class:`~solvers.graph.protect.api.Protection` as JSON."""
    return {
        "graph": graph_info_json(p.graph),
        "alpha": rational_json(p.alpha),
        "gamma": rational_json(p.gamma),
        "budget": p.budget,
        "protect": p.protect,
        "ties": p.ties,
        "protected": labels_json(p.protected),
        "efficiency": rational_json(p.efficiency),
        "upper_bound": rational_json(p.upper_bound),
        "gap": rational_json(p.gap),
        "proven": p.proven,
        "status": p.status.value,
        "unprotected": rational_json(p.unprotected),
        "unprotected_proven": p.unprotected_proven,
        "attack": graph_attack_json(p.attack),
        "rounds": [_protection_step_json(r) for r in p.rounds],
        "seconds": p.seconds,
        "note": p.note,
    }


def protection_curve_json(c) -> dict:
    """A :class:`~solvers.graph.protect.api.ProtectionCurve` as JSON: one entry per K."""
    return {"steps": [protection_json(s) for s in c.steps], "csv": c.csv()}


def _series_json(s) -> dict:
    jump = (
        None
        if s.jump_from is None
        else {"gamma": "0", "value": rational_json(s.jump_from), "limit": rational_json(s.points[0][1])}
    )
    return {
        "model": s.model,
        "label": s.label,
        "steps": s.steps,
        "jump": jump,
        "points": [{"gamma": rational_json(g), "efficiency": rational_json(e)} for g, e in s.points],
    }


def figure_data_json(series, *, alpha: Fraction, n: int | None, k: int, ties: str) -> dict:
    """Figure 1's data (``solvers.ring.figure.figure_series``), with γ_sat when ties count."""
    from .ring.closed_form import saturation

    return {
        "alpha": rational_json(alpha),
        "n": n,
        "k": k,
        "ties": ties,
        "saturation": saturation_json(saturation(alpha)) if ties == "adversary" else None,
        "series": [_series_json(s) for s in series],
    }


def layout_json(graph, positions) -> dict:
    """Agents' positions (in agent order) and the edges by agent index."""
    from .graph.api import GraphInfo

    return {
        "graph": graph_info_json(GraphInfo(graph.name, graph.n, graph.m, graph.labels, graph.weighted)),
        "positions": [[round(float(x), 6), round(float(y), 6)] for x, y in positions],
        "edges": [[int(u), int(v)] for u, v in graph.edges],
    }
