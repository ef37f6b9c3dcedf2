"""Worst cases, saturation and curves (thin: validate → estimate → worker → response)."""

from __future__ import annotations

import asyncio
from functools import partial

from fractions import Fraction

from fastapi import APIRouter, Query, Request

from solvers import InvalidInput, saturation
from solvers.cost import curve_seconds, worst_case_seconds
from solvers.report import saturation_json

from ..dispatch import (
    Limits,
    Prepared,
    alpha_text,
    cap_time_limit,
    check_ring,
    gamma_text,
    graph_spec,
    refuse_if_too_long,
    run_prepared,
    search_seconds,
    sync_limits,
)
from ..errors import PROBLEM_RESPONSES
from ..schemas.requests import CurveRequest, WorstCaseRequest
from ..schemas.responses import CurveResponse, SaturationResponse, WorstCaseResponse

router = APIRouter(prefix="/v1", tags=["worst cases"])

__all__ = ["router", "prepare_worst_case", "prepare_curve"]


def _proven(result: dict) -> bool:
    return result["proven"]


def _forest_dp_answers(body: WorstCaseRequest, alpha: str, seconds: float, spec: dict) -> bool:
    """Is the graph a forest (or, unprotected, a path or a cycle) whose dynamic program fits
    the time limit?  (Then its size is no reason to refuse it: no MILP runs.)  Unreadable
    input answers no and is refused."""
    from solvers.graph.api import graph_budget
    from solvers.graph.exact.cycle import ring_cycle
    from solvers.graph.read.graphs import parse_graph
    from solvers.graph.structure import forest_fits, path_fits

    try:
        g = parse_graph(spec)
        _, b = graph_budget(body.gamma, body.budget, g)
        a = Fraction(alpha)
        if body.protected is None and ring_cycle(g, a):
            return True
        path = not body.protected and path_fits(g, a, b, body.ties, seconds)
        return path or forest_fits(g, a, b, seconds, measure=False)  # no timing on the event loop
    except ValueError:
        return False


def prepare_worst_case(body: WorstCaseRequest, lim: Limits) -> Prepared:
    """A worst-case request checked against the limits, its payload and estimate."""
    cap_time_limit(body, lim)
    check_ring(lim, body.n)
    payload = body.model_dump()
    payload["alpha"] = alpha_text(lim, body.alpha)
    payload["gamma"] = None if body.gamma is None else gamma_text(body.gamma)
    if body.graph is not None:  # the MILP stops at time_limit: no estimate needed
        seconds = search_seconds(lim, body.time_limit)
        exact_forest = None
        if body.model in ("SI", "DI") and body.method != "milp":
            exact_forest = partial(_forest_dp_answers, body, payload["alpha"], seconds)
        payload["graph"] = graph_spec(lim, body.graph, agents_limit="max_graph_milp_agents", unless=exact_forest)
        payload["time_limit"] = seconds
        return Prepared("worst_case", payload, payload["time_limit"], keep=_proven)
    if body.gamma is None:
        raise InvalidInput("gamma", "required on a ring (budget is for graphs)")
    estimate = worst_case_seconds(body.model, Fraction(payload["alpha"]), body.n, body.method, body.cross_check)
    refuse_if_too_long(
        lim,
        estimate,
        "cross_check" if body.cross_check else "alpha",
        "use a smaller denominator or leave cross_check off",
    )
    return Prepared("worst_case", payload, estimate, keep=_proven)


@router.post(
    "/worst-case",
    operation_id="computeWorstCase",
    response_model=WorstCaseResponse,
    summary="Worst-case efficiency under attack, with the attack and its proof",
    responses={
        200: {
            "description": "The worst case, its patterns and (MILP) certificate; "
            "`proven` says whether the number is proven"
        },
        **PROBLEM_RESPONSES,
    },
)
async def post_worst_case(body: WorstCaseRequest, request: Request) -> dict:
    """The least efficiency an adversary of `model` can force (n → ∞, or on an n-ring with
    budget ⌊γn⌋).  The default method `auto` never returns an unproven number."""
    prepared = await asyncio.to_thread(prepare_worst_case, body, sync_limits(request))  # may read a large forest
    return await run_prepared(request, prepared)


@router.get(
    "/saturation",
    operation_id="getSaturation",
    response_model=SaturationResponse,
    summary="Saturation of the informed adversaries (Theorem 3.4)",
    responses={200: {"description": "ℓ*, the saturation value and γ_sat for SI and DI"}, **PROBLEM_RESPONSES},
)
def get_saturation(
    request: Request,
    alpha: str = Query(..., max_length=64, examples=["1/2"], description="payoff bonus α ∈ [0, 1), e.g. 1/2 or 0.5"),
) -> dict:
    """ℓ*, the saturation value and γ_sat for SI and DI (Theorem 3.4, with the DI
    correction at α = 1/2); computed in-process, it takes microseconds."""
    return saturation_json(saturation(alpha_text(sync_limits(request), alpha)))


def _curve_gammas(body: CurveRequest) -> list[str]:
    if (body.gammas is None) == (body.points is None):
        raise InvalidInput("gammas", "give exactly one of 'gammas' and 'points'")
    if body.points is not None:
        return [str(Fraction(i, body.points - 1)) for i in range(body.points)]
    assert body.gammas is not None  # exactly one of the two
    return [gamma_text(g, f"gammas[{i}]") for i, g in enumerate(body.gammas)]


def prepare_curve(body: CurveRequest, lim: Limits) -> Prepared:
    """A curve request checked against the limits, its payload and estimate."""
    cfg = lim.settings
    gammas = _curve_gammas(body)
    if len(gammas) > cfg.max_curve_points:
        raise InvalidInput(
            "points" if body.points else "gammas",
            f"at most {cfg.max_curve_points} points in this service, got {len(gammas)}",
        )
    check_ring(lim, body.n)
    payload = body.model_dump(exclude={"points"})
    payload["alpha"], payload["gammas"] = alpha_text(lim, body.alpha), gammas
    estimate = curve_seconds(body.model, Fraction(payload["alpha"]), body.n, body.method, len(gammas))
    refuse_if_too_long(lim, estimate, "points" if body.points else "gammas", "use method exact or fewer points")
    return Prepared("curve", payload, estimate)


@router.post(
    "/curve",
    operation_id="computeCurve",
    response_model=CurveResponse,
    summary="Worst-case efficiency along γ (Figure 1's data)",
    responses={200: {"description": "Worst-case efficiency at every γ asked"}, **PROBLEM_RESPONSES},
)
async def post_curve(body: CurveRequest, request: Request) -> dict:
    """`worst_case(...).efficiency` at every γ of `gammas`, or of an even grid of `points`."""
    return await run_prepared(request, prepare_curve(body, sync_limits(request)))
