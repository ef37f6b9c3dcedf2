"""The uninformed adversaries on a graph (the law of η over their random placements), and the
four classes compared on one graph."""

from __future__ import annotations

from typing import Literal

from fastapi import APIRouter, Request, Response
from fastapi import Path as PathParam

from solvers.defaults import DEFAULT_COMPARE_POINTS
from solvers.ring.figure import FORMATS

from ..dispatch import (
    graph_search_payload,
    Limits,
    Prepared,
    gamma_text,
    refuse_if_too_long,
    run_job,
    run_prepared,
    sync_limits,
)
from ..errors import PROBLEM_RESPONSES, picture_response
from ..schemas.uninformed import CompareRequest, CompareResponse, UninformedRequest, UninformedResponse

router = APIRouter(prefix="/v1", tags=["uninformed"])

__all__ = ["router", "prepare_uninformed", "prepare_compare"]


def prepare_uninformed(body: UninformedRequest, lim: Limits) -> Prepared:
    payload = graph_search_payload(body, lim)
    payload["confidence"] = str(body.confidence)
    return Prepared("uninformed", payload, payload["time_limit"], keep=lambda r: r["complete"])


@router.post(
    "/uninformed",
    operation_id="uninformedLaw",
    response_model=UninformedResponse,
    summary="SU or DU on a graph: the law of η over the adversary's random placements",
    responses={
        200: {"description": "Mean with its confidence interval, quantiles, the worst and best draws, all exact"},
        **PROBLEM_RESPONSES,
    },
)
async def post_uninformed(body: UninformedRequest, request: Request) -> dict:
    """An uninformed adversary does not know the graph, so where its adversaries land is
    random: each seeded draw is evaluated exactly (SU: one minimum cut; DU: resistance
    trees, graphs of up to 16 agents), and the answer is the law of those values."""
    return await run_prepared(request, prepare_uninformed(body, sync_limits(request)))


COMPARE_SECONDS_PER_BUDGET = 0.3
"""The least time one budget of a comparison takes (its four classes' floors): more budgets
than the request time limit allows are refused up front."""


def prepare_compare(body: CompareRequest, lim: Limits) -> Prepared:
    payload = graph_search_payload(body, lim, agents_limit="max_graph_milp_agents", reserve=0.5)
    payload["gammas"] = None if body.gammas is None else [gamma_text(g) for g in body.gammas]
    if body.gammas is None and body.points is None:
        payload["points"] = DEFAULT_COMPARE_POINTS
    budgets = len(body.gammas) if body.gammas is not None else payload["points"]
    refuse_if_too_long(lim, COMPARE_SECONDS_PER_BUDGET * budgets, "points", "use fewer points or gammas")
    return Prepared("compare", payload, payload["time_limit"])


@router.post(
    "/compare",
    operation_id="compareAdversaries",
    response_model=CompareResponse,
    summary="SI, DI, SU and DU on one graph along the budget: information or sophistication?",
    responses={200: {"description": "One entry per budget with the four classes and their order"}, **PROBLEM_RESPONSES},
)
async def post_compare(body: CompareRequest, request: Request) -> dict:
    """The paper's Theorem 3.3 asked of this network: at each budget the informed static
    worst case against the dynamic uninformed adversary's mean, and where their order flips."""
    return await run_prepared(request, prepare_compare(body, sync_limits(request)))


@router.post(
    "/compare-figure.{fmt}",
    operation_id="drawComparison",
    response_class=Response,
    summary="The four adversary classes on one graph against γ, drawn",
    responses={
        200: picture_response(
            "SI, DI, SU and DU against γ; unproven worst cases as intervals, means with their intervals"
        ),
        **PROBLEM_RESPONSES,
    },
)
async def post_compare_figure(
    body: CompareRequest,
    request: Request,
    fmt: Literal["png", "svg", "pdf"] = PathParam(description="file format: png, svg or pdf", examples=["png"]),
) -> Response:
    """The figure of `/v1/compare` for the same request body."""
    prepared = prepare_compare(body, sync_limits(request))
    result = await run_job(request, "compare_figure", {**prepared.payload, "fmt": fmt})
    return Response(result["data"], media_type=FORMATS[fmt])
