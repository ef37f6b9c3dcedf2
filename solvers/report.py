"""JSON-ready views of results: exact rationals as {"exact": "p/q", "value": float}.

The CLI's ``--json`` and the HTTP API print these same shapes.
"""

from __future__ import annotations

from dataclasses import asdict
from fractions import Fraction

from .api import Curve, Pattern, WorstCase
from .closed_form import Saturation

__all__ = ["rational_json", "worst_case_json", "saturation_json", "curve_json"]


def rational_json(value: Fraction) -> dict:
    """{"exact": "p/q", "value": float}; integers print as "p"."""
    return {"exact": str(value), "value": float(value)}


def _pattern_json(p: Pattern) -> dict:
    out = asdict(p)
    out["cost_per_agent"] = rational_json(p.cost_per_agent)
    out["share"] = None if p.share is None else rational_json(p.share)
    return out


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
    }


def saturation_json(s: Saturation) -> dict:
    return {"alpha": rational_json(s.alpha), "ell_star": s.ell_star, "value": rational_json(s.value),
            "gamma_sat_si": rational_json(s.gamma_sat_si), "gamma_sat_di": rational_json(s.gamma_sat_di)}


def curve_json(c: Curve) -> dict:
    return {"model": c.model, "alpha": rational_json(c.alpha), "k": c.k, "n": c.n, "ties": c.ties,
            "points": [{"gamma": rational_json(g), "efficiency": rational_json(e)}
                       for g, e in zip(c.gammas, c.efficiencies)]}
