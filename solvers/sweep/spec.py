"""A sweep's specification: one operation over a list of cases or a grid.

``{"operation": "worst-case", "cases": [body, ...]}`` lists the cases; ``{"operation": ...,
"base": body, "grid": {"field": [values], ...}}`` is the Cartesian product of the grid's
fields over the base body (the first field varies slowest; a dotted field such as
``attack.gamma`` sets a nested value).  A body is the request body of that operation's
HTTP endpoint (the same fields, the same defaults).

:func:`expand` checks the shape and the size, :func:`library_case` turns a body into the
worker's payload for the command line (the service applies its own limits instead), and
:func:`case_field` names a case's field in an error the way the spec wrote it.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

from ..cost import curve_seconds, simulation_seconds, worst_case_seconds
from ..errors import InvalidInput
from ..model import parse_alpha, parse_gamma
from ..ring.segments import parse_model

__all__ = ["OPERATIONS", "MAX_SWEEP_CASES", "Case", "expand", "case_count", "case_field", "library_case"]

MAX_SWEEP_CASES = 1_000_000

# operation: (required fields, optional fields) of its request body
OPERATIONS: dict[str, tuple[frozenset, frozenset]] = {
    "worst-case": (
        frozenset({"model", "alpha"}),
        frozenset(
            {
                "gamma",
                "budget",
                "graph",
                "k",
                "n",
                "ties",
                "method",
                "time_limit",
                "cross_check",
                "offensive",
                "randomized",
            }
        ),
    ),
    "curve": (frozenset({"model", "alpha"}), frozenset({"gammas", "points", "k", "n", "ties", "method", "offensive"})),
    "realize": (frozenset({"model", "alpha", "gamma", "n"}), frozenset({"ties", "offensive"})),
    "validate": (frozenset({"alpha", "profile", "policy"}), frozenset({"graph"})),
    "simulate": (
        frozenset({"alpha"}),
        frozenset({"beta", "n", "graph", "steps", "replicas", "seed", "initial", "attack", "policy", "lanes"}),
    ),
    "protect": (frozenset({"alpha", "graph"}), frozenset({"gamma", "budget", "ties", "time_limit", "protect"})),
    "protection-curve": (
        frozenset({"alpha", "graph"}),
        frozenset({"gamma", "budget", "ties", "time_limit", "max_protect"}),
    ),
    "uninformed": (
        frozenset({"model", "alpha", "graph"}),
        frozenset({"gamma", "budget", "ties", "samples", "seed", "confidence", "time_limit"}),
    ),
    "compare": (
        frozenset({"alpha", "graph"}),
        frozenset({"points", "gammas", "ties", "samples", "seed", "time_limit", "models"}),
    ),
}


class Case:
    """One case of a sweep: its body and where it came from (for error messages)."""

    __slots__ = ("index", "body", "grid_fields")

    def __init__(self, index: int, body: dict, grid_fields: tuple[str, ...] | None):
        self.index, self.body, self.grid_fields = index, body, grid_fields


def _operation(spec) -> str:
    if not isinstance(spec, dict):
        raise InvalidInput("spec", "expected an object with operation and cases, or operation, base and grid")
    unknown = sorted(set(spec) - {"operation", "cases", "base", "grid"})
    if unknown:
        raise InvalidInput(unknown[0], "unknown field (a sweep has operation, and cases or base and grid)")
    op = spec.get("operation")
    if op not in OPERATIONS:
        raise InvalidInput("operation", f"expected one of {', '.join(OPERATIONS)}, got {op!r}")
    if ("cases" in spec) == ("grid" in spec or "base" in spec):
        raise InvalidInput("cases", "give either cases, or base and grid")
    return op


def case_count(spec) -> int:
    """How many cases ``spec`` describes (checked shape), without building them."""
    _operation(spec)
    if "cases" in spec:
        if not isinstance(spec["cases"], list) or not spec["cases"]:
            raise InvalidInput("cases", "expected a non-empty list of request bodies")
        return len(spec["cases"])
    grid = spec.get("grid", {})
    if not isinstance(grid, dict) or not grid:
        raise InvalidInput("grid", "expected an object of field: [values] (at least one field)")
    if not isinstance(spec.get("base", {}), dict):
        raise InvalidInput("base", "expected a request body (an object)")
    for name, values in grid.items():
        if not isinstance(values, list) or not values:
            raise InvalidInput(f"grid.{name}", "expected a non-empty list of values")
    return math.prod(len(v) for v in grid.values())


def _set(body: dict, dotted: str, value) -> None:
    *parents, last = dotted.split(".")
    for name in parents:
        child = body.get(name)
        body[name] = child = dict(child) if isinstance(child, dict) else {}
        body = child
    body[last] = value


def expand(spec, *, max_cases: int = MAX_SWEEP_CASES) -> tuple[str, list[Case]]:
    """The operation and the cases of ``spec``; InvalidInput naming the field when its
    shape is wrong or it has more than ``max_cases`` cases."""
    count = case_count(spec)
    op = _operation(spec)
    if count > max_cases:
        raise InvalidInput("grid" if "grid" in spec else "cases", f"at most {max_cases} cases, got {count}")
    if "cases" in spec:
        for i, body in enumerate(spec["cases"]):
            if not isinstance(body, dict):
                raise InvalidInput(f"cases[{i}]", "expected a request body (an object)")
        return op, [Case(i, dict(body), None) for i, body in enumerate(spec["cases"])]
    base, grid = spec.get("base", {}), spec["grid"]
    names = tuple(grid)
    cases = []
    for i, values in enumerate(itertools.product(*grid.values())):
        body = {k: (dict(v) if isinstance(v, dict) else v) for k, v in base.items()}
        for name, value in zip(names, values):
            _set(body, name, value)
        cases.append(Case(i, body, names))
    return op, cases


def case_field(case: Case, field: str) -> str:
    """``field`` of ``case`` as the spec wrote it: cases[i].field, grid.field or base.field."""
    if case.grid_fields is None:
        return f"cases[{case.index}].{field}" if field else f"cases[{case.index}]"
    for name in case.grid_fields:
        if field == name or field.startswith(name + ".") or name.startswith(field + "."):
            return f"grid.{name}"
    return f"base.{field}" if field else "base"


def _check_fields(op: str, body: dict) -> None:
    required, optional = OPERATIONS[op]
    for name in sorted(set(body) - required - optional):
        raise InvalidInput(name, f"unknown field for {op}")
    for name in sorted(required - set(body)):
        raise InvalidInput(name, f"required for {op}")


def _policy(p: dict, n: int | None) -> dict:
    if not isinstance(p, dict) or "kind" not in p:
        raise InvalidInput(
            "policy.kind", "required (static, aggressive, frontier, aggressive-all-y, random-uninformed)"
        )
    return {"x_adversaries": [], "y_adversaries": [], "target": None, "defend": [], "random_count": 0, **p, "n": n}


def _simulate(body: dict, time_limit: float) -> tuple[str, dict, float]:
    if ("attack" in body) == ("policy" in body):
        raise InvalidInput("attack", "give exactly one of 'attack' and 'policy'")
    payload = {
        "beta": 25,
        "steps": 1_000_000,
        "replicas": 1,
        "seed": 0,
        "initial": None,
        **body,
        "time_limit": time_limit,
    }
    estimate = simulation_seconds(payload["steps"], payload["replicas"])
    if "graph" in body:
        if "policy" in body:
            payload["policy"] = {"x_adversaries": [], "y_adversaries": [], **body["policy"]}
        else:
            payload["attack"] = {"ties": "adversary", **body["attack"]}
        return "simulate_graph", payload, estimate
    if "attack" in body:
        payload["attack"] = {"ties": "adversary", "offensive": "counted", **body["attack"]}
    else:
        payload["policy"] = _policy(body["policy"], body.get("n"))
    payload.setdefault("n", None)
    return "simulate", payload, estimate


def _estimate(op: str, body: dict) -> float:
    model = parse_model(body["model"])
    alpha = parse_alpha(body["alpha"])
    if op == "curve":
        points = body.get("points") or len(body.get("gammas") or [0])
        return curve_seconds(model, alpha, body.get("n"), body.get("method", "exact"), points)
    return worst_case_seconds(model, alpha, body.get("n"), body.get("method", "auto"), body.get("cross_check", False))


def library_case(op: str, body: dict, *, time_limit: float = 600.0) -> tuple[str, dict, float]:
    """(worker job, payload, estimated seconds) of one body of ``op``, for a sweep run by
    the library itself; the solvers check the values when the case runs."""
    _check_fields(op, body)
    parse_alpha(body["alpha"])
    if "gamma" in body and body["gamma"] is not None:
        parse_gamma(body["gamma"])
    if op == "simulate":
        return _simulate(body, time_limit)
    if op == "validate":
        if "graph" in body:
            policy = dict(body["policy"])
            if "table" not in policy:
                policy = {"x_adversaries": [], "y_adversaries": [], **policy}
            return "validate_graph", {**body, "policy": policy}, 0.01
        return "validate", {**body, "policy": _policy(body["policy"], len(str(body["profile"])))}, 0.01
    if op in ("uninformed", "compare"):
        return op, {"time_limit": 60.0, **body}, float(body.get("time_limit", 60.0))
    if op in ("protect", "protection-curve"):
        return op.replace("-", "_"), {"time_limit": 20.0, **body}, float(body.get("time_limit", 20.0))
    if op == "worst-case" and "graph" in body:
        return "worst_case", dict(body), float(body.get("time_limit", 10.0))
    estimate = _estimate(op, body)
    if op == "curve":
        payload = dict(body)
        points = payload.pop("points", None)
        if points is not None:
            payload["gammas"] = [str(Fraction(i, points - 1)) for i in range(points)]
        return "curve", payload, estimate
    return op.replace("-", "_"), dict(body), estimate
