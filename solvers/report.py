"""JSON-ready views of results: exact rationals as {"exact": "p/q", "value": float}.

The CLI's ``--json`` and the HTTP API print these same shapes.
"""

from __future__ import annotations

from dataclasses import asdict
from fractions import Fraction

from .api import Curve, Pattern, WorstCase
from .certificate import Certificate
from .closed_form import Saturation

__all__ = ["rational_json", "certificate_json", "worst_case_json", "saturation_json", "curve_json"]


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
    rounds = [{"mu": rational_json(r.mu), "pi": rational_json(r.pi),
               "entering": None if r.entering is None else {"lx": r.entering[0], "ly": r.entering[1]},
               "trace": [{"lambda": rational_json(s.lam), "F": rational_json(s.value)} for s in r.trace]}
              for r in cert.rounds]
    return {
        "method": cert.method,
        "status": cert.status.value,
        "message": cert.message,
        "dinkelbach_trace": [{"lambda": rational_json(s.lam), "F": rational_json(s.value)}
                             for s in cert.dinkelbach_trace],
        "rounds": rounds,
        "mip_gap": _float_or_none(cert.mip_gap),
        "nodes": cert.nodes,
        "solves": cert.solves,
        "build_seconds": cert.build_seconds,
        "solve_seconds": cert.solve_seconds,
        "cross_check": None if cert.cross_check is None else rational_json(cert.cross_check),
    }


def worst_case_json(wc: WorstCase) -> dict:
    return {
        "model": wc.model,
        "alpha": rational_json(wc.alpha),
        "gamma": rational_json(wc.gamma),
        "k": wc.k,
        "n": wc.n,
        "ties": wc.ties,
        "method": wc.method,
        "efficiency": rational_json(wc.efficiency),
        "policy": wc.policy,
        "budget": wc.budget,
        "adversaries_used": rational_json(wc.adversaries_used),
        "patterns": [_pattern_json(p) for p in wc.patterns],
        "certificate": None if wc.certificate is None else certificate_json(wc.certificate),
    }


def saturation_json(s: Saturation) -> dict:
    return {"alpha": rational_json(s.alpha), "ell_star": s.ell_star, "value": rational_json(s.value),
            "gamma_sat_si": rational_json(s.gamma_sat_si), "gamma_sat_di": rational_json(s.gamma_sat_di)}


def curve_json(c: Curve) -> dict:
    return {"model": c.model, "alpha": rational_json(c.alpha), "k": c.k, "n": c.n, "ties": c.ties,
            "points": [{"gamma": rational_json(g), "efficiency": rational_json(e)}
                       for g, e in zip(c.gammas, c.efficiencies)]}
