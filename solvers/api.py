"""Public entry points: ``worst_case``, ``curve`` (and ``saturation`` from closed_form).

Inputs are checked here, once, with messages that name the argument; the solver modules
below trust their arguments.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace
from fractions import Fraction
from typing import TypedDict

from .certificate import Status
from .defaults import DEFAULT_TIME_LIMIT, MAX_CURVE_POINTS, MAX_TIME_LIMIT
from .errors import InvalidInput
from .model import budget, parse_alpha, parse_gamma, parse_ring_size
from .results import Curve, Pattern, WorstCase
from .ring.answers import (
    RingFields,
    asymptotic_fields,
    checked_certificate,
    du_fields,
    finite_fields,
    finite_result_fields,
    su_fields,
)
from .ring.finite import MAX_FINITE_N, finite_worst_case, parse_offensive
from .ring.finite_curve import finite_efficiencies
from .ring.milp_finite import solve_finite
from .ring.segments import INFORMED_MODELS, parse_model, parse_ties

__all__ = ["METHODS", "MAX_CURVE_POINTS", "MAX_TIME_LIMIT", "Pattern", "WorstCase", "Curve", "worst_case", "curve"]

METHODS = ("auto", "milp", "exact")


class _Case(TypedDict):
    """A ring worst case's checked arguments, :class:`WorstCase`'s first fields."""

    model: str
    alpha: Fraction
    gamma: Fraction
    k: int
    n: int | None
    ties: str


def _check_k(k: object, model: str, n: int | None) -> int:
    if isinstance(k, bool) or not isinstance(k, int) or k < 1:
        raise InvalidInput("k", f"must be an integer >= 1, got {k!r}")
    if model in INFORMED_MODELS and k != 1:
        raise InvalidInput("k", f"{model} is solved on rings (k = 1) only, got k = {k}")
    if n is not None and k > n // 2:
        raise InvalidInput("k", f"a {n}-ring is at most {n // 2}-connected, got k = {k}")
    return k


def _check_method(method: object) -> str:
    if method not in METHODS:
        raise InvalidInput("method", f"must be one of {', '.join(METHODS)}, got {method!r}")
    return method


def _check_solver_options(time_limit: object, cross_check: object) -> tuple[float, bool]:
    if isinstance(time_limit, bool) or not isinstance(time_limit, (int, float)) or not 0 < time_limit <= MAX_TIME_LIMIT:
        raise InvalidInput("time_limit", f"must be a number of seconds in (0, {MAX_TIME_LIMIT:g}], got {time_limit!r}")
    if not isinstance(cross_check, bool):
        raise InvalidInput("cross_check", f"must be true or false, got {cross_check!r}")
    return float(time_limit), cross_check


def _check(
    model: object, alpha: object, gamma: object, k: object, n: object, ties: object, method: object
) -> tuple[str, Fraction, Fraction, int, int | None, str, str]:
    name = parse_model(model)
    a, g = parse_alpha(alpha), parse_gamma(gamma)
    ring = None
    if n is not None:
        ring = parse_ring_size(n, maximum=MAX_FINITE_N)
        if name not in INFORMED_MODELS:
            raise InvalidInput("n", f"finite-n worst cases are solved for SI and DI; {name} is asymptotic only")
    return name, a, g, _check_k(k, name, ring), ring, parse_ties(ties), _check_method(method)


def worst_case(
    model: str,
    *,
    alpha: object,
    gamma: object = None,
    k: int = 1,
    n: int | None = None,
    ties: str = "adversary",
    method: str = "auto",
    time_limit: float = DEFAULT_TIME_LIMIT,
    cross_check: bool = False,
    offensive: str = "counted",
    graph: object = None,
    budget: int | None = None,
    weight: str | None = None,
    protected: Iterable | None = None,
    randomized: bool | None = None,
) -> WorstCase:
    """The exact worst-case efficiency of log-linear learning under attack.

    ``model`` ∈ {SI, DI, SU, DU}; ``n=None`` gives the n → ∞ bound (Theorems 2.1, 2.2, 3.1,
    3.2, exact infimum), an integer n the exact minimum on the n-ring with budget ⌊γn⌋.
    SI and DI: ``method="auto"`` (default) runs the MILP (HiGHS, with a ``certificate``)
    and, if it does not prove optimality, answers by the exact method and says so in
    ``note``; ``"milp"`` returns the MILP's answer as it is (``proven=False`` with the best
    attack found and ``lower_bound`` when not optimal); ``"exact"`` runs the envelope / DP
    only.  SU and DU use their closed forms.  ``time_limit`` (seconds) bounds a MILP
    solve; ``cross_check=True`` also runs the exact method and records its value.
    ``offensive="free"`` (DI on an n-ring only) does not count Definition 3's offensive
    adversary in ⌊γn⌋ (see ``finite.dynamic_budget``).

    ``graph=`` (a networkx graph, an edge list or a family, see ``solvers.graph``) solves
    SI on that graph, with ``gamma`` or an integer ``budget``: a forest by its exact
    dynamic program (``method`` "exact"; "auto" when it fits the time limit), anything else
    by the bilevel MILP (``method`` "milp"); the result's ``attack`` gives the target and
    the adversaries by the agents' labels.  ``weight`` names the edge attribute holding
    edge weights (the networkx way; None: the unweighted game), see :mod:`solvers.graph`.
    ``protected`` (labels, on a graph) are agents no adversary can take: the worst case
    left when the defender protects them, equal to :func:`~solvers.protect`'s V for that set.

    ``"DI"`` with ``graph=`` (at most 10 agents) is the exact worst case over every
    stationary policy (``randomized=True``, the default) or the deterministic ones
    (``False``), the same value: randomizing never helps an informed adversary
    (:mod:`solvers.graph.dynamic.levels`); the result's ``dynamic`` holds the policy state by state
    (``dynamic.table``) and its target; ``proven`` and the certificate's ``lower_bound``
    say how far the search got within ``time_limit``.  On 11–16 agents it is an interval
    whose upper end a built policy achieves; past 16 agents the interval [0, η] of SI's
    static attack used in every state (``attack``; a static placement is a DI policy).
    """
    if randomized is not None and (graph is None or parse_model(model) != "DI"):
        raise InvalidInput("randomized", "applies to DI on a graph (deterministic or randomized policies)")
    if graph is not None:
        from .graph.read.graphs import parse_graph

        return _on_graph(
            model,
            alpha,
            gamma,
            budget,
            k,
            n,
            ties,
            method,
            time_limit,
            cross_check,
            offensive,
            parse_graph(graph, weight=weight),
            protected,
            randomized,
        )
    if weight is not None:
        raise InvalidInput("weight", "edge weights apply to a graph (give graph=)")
    if protected is not None:
        raise InvalidInput("protected", "protected agents apply to a graph (give graph=); on a ring see protect()")
    if budget is not None:
        raise InvalidInput("budget", "an integer budget is for graphs; on rings give gamma (and n)")
    if gamma is None:
        raise InvalidInput("gamma", "required: the fraction of agents the adversary may influence")
    model, alpha, gamma, k, n, ties, method = _check(model, alpha, gamma, k, n, ties, method)
    time_limit, cross_check = _check_solver_options(time_limit, cross_check)
    offensive = parse_offensive(offensive, model, n)
    args = _Case(model=model, alpha=alpha, gamma=gamma, k=k, n=n, ties=ties)
    if offensive == "free":
        return _worst_case_free(args, method, time_limit, cross_check)
    if model == "SU":
        return WorstCase(**args, method="closed-form", **su_fields(alpha, gamma, k))
    if model == "DU":
        return WorstCase(**args, method="closed-form", **du_fields(alpha, gamma, k))
    if method == "exact":
        return WorstCase(**args, method="exact", **_ring_fields(args, "exact", time_limit, False))
    found = WorstCase(**args, method="milp", **_ring_fields(args, "milp", time_limit, cross_check))
    cert = found.certificate
    assert cert is not None  # the MILP ran
    if cert.status is Status.OPTIMAL:
        return found
    why = f"the MILP stopped with status {cert.status.value}" + (f" ({cert.message})" if cert.message else "")
    if method == "milp":
        bound = "none" if cert.lower_bound is None else f"{cert.lower_bound} ≈ {float(cert.lower_bound):.6f}"
        return replace(
            found,
            proven=False,
            note=f"NOT PROVEN: {why}; the attack shown is the best found, its "
            f"efficiency an upper bound on the worst case; proven lower bound: {bound}",
        )
    exact = WorstCase(**args, method="exact", **_ring_fields(args, "exact", time_limit, False))
    return replace(exact, certificate=cert, note=f"{why}; answered by the exact method instead")


def _ring_fields(args: _Case, method: str, time_limit: float, cross_check: bool) -> RingFields:
    """The fields of the n → ∞ bound (n None) or of the n-ring's minimum."""
    model, alpha, gamma, n, ties = args["model"], args["alpha"], args["gamma"], args["n"], args["ties"]
    if n is None:
        return asymptotic_fields(model, alpha, gamma, n, ties, method, time_limit, cross_check)
    return finite_fields(model, alpha, gamma, n, ties, method, time_limit, cross_check)


def _worst_case_free(args: _Case, method: str, time_limit: float, cross_check: bool) -> WorstCase:
    """DI on an n-ring with the offensive adversary not counted (method as in worst_case)."""
    n = args["n"]
    assert n is not None  # parse_offensive allows "free" on an n-ring only
    b = budget(args["gamma"], n)
    exact = finite_worst_case("DI", args["alpha"], b, n, args["ties"], "free")
    if method == "exact":
        return WorstCase(**args, method="exact", **finite_result_fields(exact, n, b, None), offensive="free")
    res, cert = solve_finite("DI", args["alpha"], b, n, args["ties"], time_limit=time_limit, offensive="free")
    cert = checked_certificate(cert, exact.efficiency if cross_check else None, res.efficiency)
    found = WorstCase(**args, method="milp", **finite_result_fields(res, n, b, cert), offensive="free")
    if cert.status is Status.OPTIMAL or method == "milp":
        return (
            found
            if cert.status is Status.OPTIMAL
            else replace(found, proven=False, note=f"NOT PROVEN: MILP status {cert.status.value}")
        )
    return WorstCase(
        **args,
        method="exact",
        **finite_result_fields(exact, n, b, cert),
        offensive="free",
        note=f"the MILP stopped with status {cert.status.value}; answered by the exact method instead",
    )


_NOT_ON_A_GRAPH = {
    "n": "does not apply to a graph: the graph gives the agents",
    "k": "does not apply to a graph: k is a ring's connectivity, the graph gives the links",
    "offensive": "does not apply to a graph: it counts the offensive adversary of DI on a ring",
    "cross_check": "does not apply to a graph: every attack found there is re-validated by a minimum cut, and the "
    "certificate says how the answer was proven",
}


def _on_graph(
    model, alpha, gamma, budget, k, n, ties, method, time_limit, cross_check, offensive, graph, protected, randomized
):
    from .graph.api import graph_worst_case

    model = parse_model(model)
    if model not in ("SI", "DI"):
        raise InvalidInput(
            "model",
            f"{model} on a graph has no single worst case (the adversary does not know where its agents land): "
            "uninformed(...) gives the law of η over its placements (CLI: advcoord uninformed, HTTP: /v1/uninformed)",
        )
    for field, value, default in (
        ("n", n, None),
        ("k", k, 1),
        ("offensive", offensive, "counted"),
        ("cross_check", cross_check, False),
    ):
        if value != default:
            raise InvalidInput(field, _NOT_ON_A_GRAPH[field])
    method = _check_method(method)
    alpha, ties = parse_alpha(alpha), parse_ties(ties)
    time_limit, _ = _check_solver_options(time_limit, False)
    if model == "DI":
        from .graph.dynamic.api import di_worst_case_fields

        if protected is not None:
            raise InvalidInput("protected", "protected agents apply to SI on a graph so far")
        if randomized is not None and not isinstance(randomized, bool):
            raise InvalidInput("randomized", f"must be true or false, got {randomized!r}")
        fields = di_worst_case_fields(
            alpha, gamma, budget, graph, ties, method, time_limit, True if randomized is None else randomized
        )
        fields.setdefault("patterns", ())
        fields.setdefault("policy", "table" if fields.get("dynamic") is not None else "static")
        return WorstCase(model="DI", alpha=alpha, k=1, n=None, ties=ties, **fields)
    fields = graph_worst_case(alpha, gamma, budget, graph, ties, method, time_limit, protected)
    return WorstCase(model="SI", alpha=alpha, k=1, n=None, ties=ties, patterns=(), policy="static", **fields)


def curve(
    model: str,
    *,
    alpha: object,
    gammas: Iterable[object],
    k: int = 1,
    n: int | None = None,
    ties: str = "adversary",
    method: str = "exact",
    offensive: str = "counted",
) -> Curve:
    """``worst_case(...).efficiency`` at every γ of ``gammas`` (at most MAX_CURVE_POINTS).

    The default method is "exact": one envelope per (model, α, ties) serves every γ, and on
    an n-ring one set of dynamic-programming tables serves every budget
    (:mod:`solvers.ring.finite_curve`); "milp" and "auto" solve one MILP per point.
    """
    grid = list(gammas) if not isinstance(gammas, (str, bytes)) else None
    if grid is None or not grid:
        raise InvalidInput("gammas", "expected a non-empty list of rationals in [0, 1]")
    if len(grid) > MAX_CURVE_POINTS:
        raise InvalidInput("gammas", f"at most {MAX_CURVE_POINTS} points, got {len(grid)}")
    parsed = []
    for i, g in enumerate(grid):
        try:
            parsed.append(parse_gamma(g))
        except InvalidInput as err:
            raise InvalidInput(f"gammas[{i}]", err.reason) from None
    model, alpha, _, k, n, ties, method = _check(model, alpha, parsed[0], k, n, ties, method)
    offensive = parse_offensive(offensive, model, n)
    if method == "exact" and n is not None:
        effs = finite_efficiencies(model, alpha, [budget(g, n) for g in parsed], n, ties, offensive)
        return Curve(model, alpha, k, n, ties, "exact", tuple(parsed), tuple(effs))
    results = [
        worst_case(model, alpha=alpha, gamma=g, k=k, n=n, ties=ties, method=method, offensive=offensive) for g in parsed
    ]
    return Curve(
        model,
        alpha,
        k,
        n,
        ties,
        method,
        tuple(parsed),
        tuple(r.efficiency for r in results),
        tuple(i for i, r in enumerate(results) if not r.proven),
    )
