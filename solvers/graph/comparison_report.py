"""The JSON shape of :class:`~solvers.graph.comparison.Comparison` (the CLI's ``--json`` and
``POST /v1/compare`` print it)."""

from __future__ import annotations

from ..report import graph_info_json, rational_json

__all__ = ["comparison_json"]


def _value_json(v) -> dict:
    return {
        "efficiency": None if v.efficiency is None else rational_json(v.efficiency),
        "lower": None if v.lower is None else rational_json(v.lower),
        "proven": v.proven,
        "interval": None if v.interval is None else list(v.interval),
        "note": v.note,
    }


def comparison_json(c) -> dict:
    return {
        "graph": graph_info_json(c.graph),
        "alpha": rational_json(c.alpha),
        "ties": c.ties,
        "samples": c.samples,
        "seed": c.seed,
        "points": [
            {
                "gamma": rational_json(p.gamma),
                "budget": p.budget,
                **{name: _value_json(getattr(p, name)) for name in ("si", "di", "su", "du")},
                "order": p.order,
            }
            for p in c.points
        ],
        "crossings": [[rational_json(a), rational_json(b)] for a, b in c.crossings],
        "note": c.note,
    }
