"""The JSON shape of :class:`~solvers.graph.uninformed.api.Uninformed` (the CLI's ``--json``
and ``POST /v1/uninformed`` print it)."""

from __future__ import annotations

from ...report import graph_info_json, labels_json, rational_json

__all__ = ["uninformed_json"]


def _draw_json(d) -> dict:
    return {
        "y_adversaries": labels_json(d.y_adversaries),
        "efficiency": rational_json(d.efficiency),
        "profile": d.profile,
        "unique": d.unique,
    }


def uninformed_json(u) -> dict:
    law = u.law
    return {
        "model": u.model,
        "graph": graph_info_json(u.graph),
        "alpha": rational_json(u.alpha),
        "gamma": rational_json(u.gamma),
        "budget": u.budget,
        "ties": u.ties,
        "method": u.method,
        "samples": u.samples,
        "seed": u.seed,
        "complete": u.complete,
        "draws": law.draws,
        "exhaustive": law.exhaustive,
        "mean": rational_json(law.mean),
        "stderr": law.stderr,
        "confidence": rational_json(law.confidence),
        "interval": list(law.interval),
        "quantiles": [{"quantile": rational_json(q), "efficiency": rational_json(v)} for q, v in law.quantiles],
        "unique_share": rational_json(law.unique_share),
        "worst": _draw_json(law.worst),
        "best": _draw_json(law.best),
        "note": u.note,
    }
