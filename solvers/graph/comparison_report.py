"""The JSON shape of :class:`~solvers.graph.comparison.Comparison` (the CLI's ``--json`` and
``POST /v1/compare`` print it)."""

from __future__ import annotations

from fractions import Fraction
from types import SimpleNamespace

from ..report import graph_info_json, rational_json

__all__ = ["comparison_json", "comparison_from_json"]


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


def _value_from_json(v: dict):
    from .comparison import ClassValue

    def exact(r):
        return None if r is None else Fraction(r["exact"])

    interval = None if v["interval"] is None else (float(v["interval"][0]), float(v["interval"][1]))
    return ClassValue(exact(v["efficiency"]), exact(v["lower"]), bool(v["proven"]), interval, v["note"])


def comparison_from_json(d: dict):
    """What :func:`~solvers.graph.draw.comparison_figure.render_comparison` reads, from
    :func:`comparison_json`'s output (a stored job result is drawn without recomputing)."""
    points = [
        SimpleNamespace(
            gamma=Fraction(p["gamma"]["exact"]),
            budget=p["budget"],
            order=p["order"],
            **{name: _value_from_json(p[name]) for name in ("si", "di", "su", "du")},
        )
        for p in d["points"]
    ]
    crossings = [(Fraction(a["exact"]), Fraction(b["exact"])) for a, b in d["crossings"]]
    graph = SimpleNamespace(name=d["graph"]["name"])
    return SimpleNamespace(
        graph=graph, alpha=Fraction(d["alpha"]["exact"]), ties=d["ties"], points=points, crossings=crossings
    )
